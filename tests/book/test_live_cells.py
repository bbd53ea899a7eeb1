"""The worked examples' "Edit and run" cells (book/_ext/live/cells.py), in CPython.

The live book runs a cell the reader edited after the earlier cells of the page it needs;
these tests run the same module on small programs and on the book's own notebooks.
"""

import json
from pathlib import Path

import pytest
from live import cells  # book/_ext/live/cells.py
from reader_notebooks import reader_code

from rocketlib import mass_flow_rate, sounding_rocket
from rocketlib.examples import EXAMPLE_13_2

BOOK = Path(__file__).resolve().parents[2] / "book"


def _program(*sources):
    return [{"index": i, "source": s} for i, s in enumerate(sources)]


def _page(name):
    notebook = json.loads((BOOK / name).read_text(encoding="utf-8"))
    return notebook, cells.Page([{"index": i, "source": s} for i, s in reader_code(notebook)])


def test_a_cell_runs_after_only_the_earlier_cells_it_needs():
    page = cells.Page(_program("x = 2", "y = x + 1", "z = undefined_name", "w = 10"))
    output, ran = page.run(4, "print(y * w)")
    assert output == [("text", "30\n")]
    assert ran == [0, 1, 3]  # not cell 2, which would fail


def test_a_name_rebound_from_itself_is_looked_for_before_it():
    page = cells.Page(_program("n = 1", "n = n + 1"))
    assert page.run(2, "n")[0] == [("text", "2")]


def test_the_cells_share_one_namespace_as_in_a_notebook():
    page = cells.Page(_program("a = 1", "b = a * 10"))
    page.run(0, "a = 5")  # the reader's edit of the first cell
    assert page.run(2, "b")[0] == [("text", "50")]
    assert page.run(2, "b")[1] == []  # nothing runs twice


def test_errors_are_one_line_with_the_line_of_the_reader_code():
    page = cells.Page(_program("x = 1"))
    assert page.run(1, "y = x\nz = y / 0") == (
        [("error", "ZeroDivisionError (line 2): division by zero")], [0])
    [(kind, text)] = page.run(1, "for\n")[0]
    assert kind == "error" and text.startswith("SyntaxError (line 1)")
    assert page.run(1, "print('before')\nmissing")[0] == [
        ("text", "before\n"), ("error", "NameError (line 2): name 'missing' is not defined")]


def test_a_failing_earlier_cell_is_named_not_run_over():
    page = cells.Page(_program("x = 1 / 0"))
    [(kind, text)] = page.run(1, "x")[0]
    assert kind == "error" and "earlier cell" in text and "ZeroDivisionError" in text


def test_example_13_2_edited_in_place_gives_the_new_flight():
    """Double Example 13.2's thrust in its cell, run the cell that prints the flight."""
    notebook, page = _page("13_4_rocket_performance.ipynb")
    code = {i: "".join(c["source"]) for i, c in enumerate(notebook["cells"])}
    [thrust_cell] = [i for i, s in code.items() if s.startswith("THRUST_13_2 =")]
    [summary_cell] = [i for i, s in code.items() if s.startswith("print(ex2.summary())")]
    edited = code[thrust_cell].replace("EXAMPLE_13_2.thrust", "2 * EXAMPLE_13_2.thrust")
    assert edited != code[thrust_cell]
    assert page.run(thrust_cell, edited)[0] == []
    [(kind, text)] = page.run(summary_cell, code[summary_cell])[0]
    ex = EXAMPLE_13_2
    flight = sounding_rocket(ex.m0, mf=ex.m0 / ex.mass_ratio,
                             mdot=mass_flow_rate(2 * ex.thrust, isp=ex.isp), isp=ex.isp)
    assert kind == "text" and text.startswith(flight.summary())


def test_a_figure_cell_shows_its_figure_as_png():
    notebook, page = _page("13_6_optimal_staging.ipynb")
    [cell] = [i for i, c in enumerate(notebook["cells"])
              if "".join(c["source"]).startswith("fig_13_9 = lagrange_figure()")]
    [(kind, png)] = page.run(cell, "fig_13_9 = lagrange_figure()\nfig_13_9")[0]
    assert kind == "image" and png.startswith(b"\x89PNG\r\n\x1a\n")


@pytest.mark.parametrize("value, shown", [(None, []), (3, [("text", "3")])])
def test_the_last_expression_is_shown_unless_none(value, shown):
    page = cells.Page([])
    assert page.run(0, repr(value))[0] == shown
