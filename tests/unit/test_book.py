"""rocketlib.book: the book's helpers (gluing, printed-against-ours tables)."""

import numpy as np
import pytest

import rocketlib.exercises
from rocketlib import book, tables
from rocketlib.examples import EXAMPLE_13_5, Printed


@pytest.fixture
def glued(monkeypatch):
    """What glue_numbers hands to myst-nb's glue, recorded instead of displayed."""
    myst_nb = pytest.importorskip("myst_nb")  # the book's build tool (not in Pyodide)

    calls = []
    monkeypatch.setattr(myst_nb, "glue", lambda name, value, display: calls.append(
        (name, value, display)))
    return calls


def test_glue_numbers_glues_each_value_at_the_decimals_shown_and_hidden(glued):
    assert book.glue_numbers(digits=3, v_bo_kms=5.7367123456789, n=np.float64(7.0),
                             h=np.array(1.5), tiny=-1e-9) is None
    assert glued == [("v_bo_kms", 5.737, False), ("n", 7.0, False), ("h", 1.5, False),
                     ("tiny", 0.0, False)]
    assert all(type(v) is float for _, v, _ in glued)
    assert str(glued[-1][1]) == "0.0"  # never "-0.0"


@pytest.mark.parametrize("bad", ["5.7", [1.0, 2.0], True, None])
def test_glue_numbers_rejects_anything_but_one_number_and_glues_nothing(glued, bad):
    with pytest.raises(ValueError, match="x must be a real number"):
        book.glue_numbers(digits=1, ok=1.0, x=bad)
    assert glued == []


@pytest.mark.parametrize("digits", [1.5, "3", True, -1])
def test_glue_numbers_needs_whole_decimals(glued, digits):
    with pytest.raises(ValueError, match="digits must be an integer"):
        book.glue_numbers(digits=digits, x=1.0)
    assert glued == []


def test_glue_numbers_needs_a_value_and_its_decimals():
    with pytest.raises(ValueError, match="at least one"):
        book.glue_numbers(digits=1)
    with pytest.raises(TypeError):
        book.glue_numbers(x=1.0)


def test_printed_vs_ours_takes_printed_values_with_their_last_digit():
    # Example 13.5: m_p)1 = 107,370 kg printed to the ten (5 significant figures)
    printed = EXAMPLE_13_5.printed["propellant mass 1 [kg]"]
    assert (printed.value, printed.resolution) == (107_370.0, 10)
    t = book.printed_vs_ours([("m_p1 [kg]", printed, 107_374.0, ",.0f"),
                              ("m_p1 [kg]", printed, 107_376.0, ",.0f")])
    assert [row[3] for row in t.rows] == ["agrees", "off by +6"]
    assert t.rows[0][1] == "107,370"


def test_printed_text_must_be_a_number():
    assert str(Printed("0.4668")) == "0.4668" and float(Printed("0.4668")) == 0.4668
    with pytest.raises(ValueError):
        Printed("about 5")


def test_printed_vs_ours_judges_to_the_last_printed_digit():
    # Example 13.5: 7.928 km/s printed, 7.92850 km/s exact -> off by half a unit and more
    t = book.printed_vs_ours([
        ("v_bo [km/s]", "7.928", 7.928502, ".4f"),
        ("m_E)1 [kg]", "18,948", 18_947.9055, ",.0f"),
        ("m_p)1 [kg]", "131,990", 131_986.84, ",.0f", 10),
    ])
    assert [row[3] for row in t.rows] == ["off by +0.0005", "agrees", "agrees"]
    assert t.rows[1][2] == "18,948"


def test_printed_vs_ours_never_shows_negative_zero():
    # -0.0004 shown with 3 decimals, and off by -0.0006 shown with 2 (a coarser format)
    t = book.printed_vs_ours([("a", "0.00", -0.0004, ".3f"), ("b", "0.000", -0.0006, ".2f")])
    assert t.rows == (("a", "0.00", "0.000", "agrees"), ("b", "0.000", "0.00", "off by +0.00"))


def test_rounded_keeps_ten_significant_digits():
    assert book.rounded(5657.237606560632) == 5657.237607
    assert book.rounded(2 / 3, 3) == 0.667


@pytest.mark.parametrize(("value", "spec", "latex"), [
    (68_000.0, ",.0f", "68{,}000"), (9714.2857, ",.1f", "9{,}714.3"), (np.float64(244.1), ".2f",
                                                                        "244.10"),
    (-1e-9, ".3f", "0.000"), (-0.44498, ".5f", "-0.44498"), (0.05, "g", "0.05"),
    (np.array(3.5), "g", "3.5"),
])
def test_latex_number(value, spec, latex):
    assert book.latex_number(value, spec) == latex


@pytest.mark.parametrize("bad", ["68000", [1.0], True])
def test_latex_number_takes_one_number(bad):
    with pytest.raises(ValueError, match="value must be a real number"):
        book.latex_number(bad, ",.0f")


def test_display_math_one_line_and_several_aligned():
    assert book.display_math(r"c = 3825.9").data == "$$\nc = 3825.9\n$$"
    several = book.display_math(r"m_f = 9{,}714.3", r"t_{bo} &= 238.8", gap="6pt").data
    assert several == ("$$\n\\begin{aligned}m_f &= 9{,}714.3\\\\[6pt]t_{bo} &= 238.8"
                       "\\end{aligned}\n$$")


@pytest.mark.parametrize("lines", [(), ("",), ("x = 1", 2.0)])
def test_display_math_needs_lines_of_latex(lines):
    with pytest.raises(ValueError, match="display_math needs|lines\\[1\\]|lines\\[0\\]"):
        book.display_math(*lines)


def test_the_book_helpers_live_only_in_the_book():
    # the old re-exports of rocketlib.tables and rocketlib.exercises are gone
    for name in ("rounded", "printed_vs_ours", "glue_numbers"):
        assert not hasattr(tables, name), name
    assert not hasattr(rocketlib.exercises, "glue_exercises")


def test_without_myst_nb_nothing_is_glued_but_input_is_still_checked(monkeypatch):
    # plain Jupyter or JupyterLite: the reader notebooks carry the text already
    import sys

    monkeypatch.setitem(sys.modules, "myst_nb", None)  # import myst_nb -> ImportError
    assert book.glue_numbers(digits=1, x=2.5) is None
    with pytest.raises(ValueError, match="x must be a real number"):
        book.glue_numbers(digits=1, x="2.5")
    assert book.glue_exercises("13.3") == ("E13.3.1", "E13.3.2", "E13.3.3")
