"""rocketlib.tables: formatted cells and the one rule for a number that shows as zero."""

import ast
from pathlib import Path

import pytest

import rocketlib
from rocketlib.tables import fixed, formatted, table


def test_markdown_and_text():
    t = table(["quantity", "chapter", "ours"], [["v_bo", "5.737 km/s", "5.737 km/s"]])
    assert t._repr_markdown_() == (
        "| quantity | chapter | ours |\n| --- | ---: | ---: |\n| v_bo | 5.737 km/s | 5.737 km/s |"
    )
    assert str(t).splitlines()[1] == "--------  ----------  ----------"


def test_ragged_rows_rejected():
    with pytest.raises(ValueError, match=r"rows\[0\] must have 2 cells"):
        table(["a", "b"], [["1"]])


def test_fixed_never_prints_negative_zero():
    assert fixed(-1e-9, 3) == "0.000"
    assert fixed(-0.0004, 3) == "0.000"
    assert fixed(-0.0006, 3) == "-0.001"


@pytest.mark.parametrize(("value", "spec", "text"), [
    (-1e-9, ".3f", "0.000"), (-0.0005001, ".3f", "-0.001"), (-0.4, ",.0f", "0"),
    (-0.4, "+,.0f", "+0"), (-2.5e-4, ".1%", "0.0%"), (-1e-9, ".2e", "-1.00e-09"),
    (-0.0, "g", "0"), (-1234.5, ",.1f", "-1,234.5"), (float("-inf"), ".1f", "-inf"),
])
def test_formatted_drops_the_sign_only_of_a_shown_zero(value, spec, text):
    assert formatted(value, spec) == text


def test_one_rule_for_negative_zero():
    # nowhere else in rocketlib is a rounded value made positive by hand (round(x) + 0.0)
    package = Path(rocketlib.__file__).parent
    for path in package.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add)
                    and isinstance(node.right, ast.Constant) and node.right.value == 0.0
                    and type(node.right.value) is float):
                raise AssertionError(f"{path.name}:{node.lineno}: '+ 0.0' (use tables.formatted)")
