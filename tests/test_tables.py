"""The notebook table helper."""

import pytest

from rocketlib.tables import table


def test_markdown_and_text():
    t = table(["quantity", "chapter", "ours"], [["v_bo", "5.737 km/s", "5.737 km/s"]])
    assert t._repr_markdown_() == (
        "| quantity | chapter | ours |\n| --- | --- | --- |\n| v_bo | 5.737 km/s | 5.737 km/s |"
    )
    assert str(t).splitlines()[1] == "--------  ----------  ----------"


def test_ragged_rows_rejected():
    with pytest.raises(ValueError, match=r"rows\[0\] must have 2 cells"):
        table(["a", "b"], [["1"]])
