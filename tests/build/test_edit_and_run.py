"""The worked examples' "Edit and run" cells as built: in both editions, on every chapter page.

Each chapter page carries its program (``<script id="live-program">``: the code cells of
its reader notebook) and a ``[data-live-cell]`` box under each code cell of a worked
example. The program must be the reader notebook's code, cell for cell (the student
edition's, without solutions), each box must sit under the code it runs, and every such
cell must run as the book has it from a fresh page: with only the earlier cells the live
book's dependency search (book/_ext/live/cells.py) picks for it.
"""

import json
from pathlib import Path

import pytest
from bs4 import BeautifulSoup
from live import cells  # book/_ext/live/cells.py

ROOT = Path(__file__).resolve().parents[2]
EDITIONS = {"instructor": (ROOT / "_build" / "html", ROOT / "_build" / "notebooks"),
            "student": (ROOT / "_build" / "student" / "html",
                        ROOT / "_build" / "student" / "notebooks")}
LIVE = (ROOT / "_build" / "html" / "_static" / "live" / "manifest.json").exists()
CHAPTER_PAGES = sorted(p.name for p in (ROOT / "book").glob("13_*.ipynb"))

pytestmark = pytest.mark.skipif(not LIVE, reason="the book was built without its live parts")


def _page(edition, notebook):
    html, _ = EDITIONS[edition]
    path = html / "book" / notebook.replace(".ipynb", ".html")
    soup = BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")
    program = json.loads(soup.find("script", id="live-program").string)
    return soup, program


@pytest.mark.parametrize("edition", EDITIONS)
@pytest.mark.parametrize("notebook", CHAPTER_PAGES)
def test_the_page_runs_its_reader_notebooks_code(edition, notebook):
    soup, program = _page(edition, notebook)
    reader = json.loads((EDITIONS[edition][1] / notebook).read_text(encoding="utf-8"))
    code = ["".join(c["source"]) for c in reader["cells"] if c["cell_type"] == "code"]
    assert [c["source"] for c in program] == code
    boxes = soup.select("[data-live-cell]")
    assert boxes, f"{notebook}: no worked example's cell can be edited and run"
    sources = {c["index"]: c["source"] for c in program}
    for box in boxes:
        cell = box.find_previous_sibling("div")
        assert "cell" in cell["class"]
        shown = cell.select_one(".cell_input pre").get_text()
        assert shown.strip() == sources[int(box["data-live-cell"])].strip()


@pytest.mark.parametrize("edition", EDITIONS)
def test_each_edition_ships_the_code_that_runs_the_cells(edition):
    live = EDITIONS[edition][0] / "_static" / "live"
    source = ROOT / "book" / "_ext" / "live"
    for name in ("cells.py", "host.py", "worker.js", "live.js"):
        assert (live / name).read_bytes() == (source / name).read_bytes(), name


def test_example_13_2s_cells_can_be_edited_and_run():
    soup, program = _page("student", "13_4_rocket_performance.ipynb")
    runnable = {int(box["data-live-cell"]) for box in soup.select("[data-live-cell]")}
    thrust = [c["index"] for c in program if c["source"].startswith("THRUST_13_2 =")]
    assert thrust and thrust[0] in runnable


@pytest.mark.parametrize("notebook", CHAPTER_PAGES)
def test_every_live_cell_runs_from_a_fresh_page_with_the_cells_it_picks(notebook):
    soup, program = _page("instructor", notebook)
    sources = {c["index"]: c["source"] for c in program}
    for box in soup.select("[data-live-cell]"):
        index = int(box["data-live-cell"])
        output, ran = cells.Page(program).run(index, sources[index])
        errors = [text for kind, text in output if kind == "error"]
        assert not errors, f"{notebook} cell {index} (after cells {ran}): {errors}"
