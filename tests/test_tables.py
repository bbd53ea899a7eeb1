"""The notebook table helper."""

import pytest

from rocketlib.tables import fixed, printed_vs_ours, rounded, table


def test_markdown_and_text():
    t = table(["quantity", "chapter", "ours"], [["v_bo", "5.737 km/s", "5.737 km/s"]])
    assert t._repr_markdown_() == (
        "| quantity | chapter | ours |\n| --- | ---: | ---: |\n| v_bo | 5.737 km/s | 5.737 km/s |"
    )
    assert str(t).splitlines()[1] == "--------  ----------  ----------"


def test_ragged_rows_rejected():
    with pytest.raises(ValueError, match=r"rows\[0\] must have 2 cells"):
        table(["a", "b"], [["1"]])


def test_printed_vs_ours_judges_to_the_last_printed_digit():
    # Example 13.5: 7.928 km/s printed, 7.92850 km/s exact -> off by half a unit and more
    t = printed_vs_ours([
        ("v_bo [km/s]", "7.928", 7.928502, ".4f"),
        ("m_E)1 [kg]", "18,948", 18_947.9055, ",.0f"),
        ("m_p)1 [kg]", "131,990", 131_986.84, ",.0f", 10),
    ])
    assert [row[3] for row in t.rows] == ["off by +0.0005", "agrees", "agrees"]
    assert t.rows[1][2] == "18,948"


def test_rounded_keeps_ten_significant_digits():
    assert rounded(5657.237606560632) == 5657.237607
    assert rounded(2 / 3, 3) == 0.667


def test_fixed_never_prints_negative_zero():
    assert fixed(-1e-9, 3) == "0.000"
    assert fixed(-0.0004, 3) == "0.000"
    assert fixed(-0.0006, 3) == "-0.001"
