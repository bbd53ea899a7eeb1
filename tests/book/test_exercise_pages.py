"""The exercise pages book/exercises_13_N.ipynb against the exercise registry.

Read from the committed notebooks (nbval re-runs them and checks that every stored
output is still true), each exercise of rocketlib.exercises.EXERCISES must appear
on its section's page exactly once:

* in an ``{exercise}`` box labelled ``ex-<id>`` whose question is the registry's
  own text, glued from the registry under the name ``<id>-question`` (so the
  page cannot drift from what ``check`` grades), or else typed in full;
* with a self-check cell outside the solution whose stored verdict gives
  nothing away (an open design's holds a vehicle to replace, not a number), and a
  gated solution (``{solution-start}`` ... ``{solution-end}``) that ends on a ``check``
  of its computed answer saying "Correct" for every part;
* a chapter problem (P13.n) says so in its title, shows the printed answer beside
  ours in its solution (``printed_vs_ours``), and P13.1 says why its data are ours;
* an exercise worked with an interactive figure has the live explorer cell next to
  it, tagged to be left out of the HTML and of nbval's comparison.

All five pages follow one pattern, checked here too: one set-up cell that glues the
section's texts with ``rocketlib.book.glue_exercises`` (no helper of the page's
own), under each box a hidden ``EXERCISES["<id>"]`` cell for readers in Jupyter, the
same placeholder self-check cell, and code lines that fit the book's width.
"""

import json
import re
from pathlib import Path

import pytest

from rocketlib.exercises import EXERCISES

MAX_CODE_LINE = 70  # characters: the book's code blocks cut longer lines

BOOK = Path(__file__).resolve().parents[2] / "book"
SECTIONS = sorted({exercise.section for exercise in EXERCISES.values()})
LABEL = re.compile(r"^:label:\s*(\S+)\s*$", re.M)
EXERCISE_BOX = re.compile(r"^(`{3,}|:{3,})\{exercise\}(.*)$", re.M)
SOLUTION_START = re.compile(r"\{solution-start\}\s+(\S+)")
CHECK_CALL = re.compile(r"""\bcheck\(\s*["']([^"']+)["']""")


# Sections whose exercises sit on a page of their own rather than on exercises_<section>.ipynb.
PAGES = {"orbit": "to_orbit.ipynb"}


def page_path(section):
    return BOOK / PAGES.get(section, f"exercises_{section.replace('.', '_')}.ipynb")


def label_of(exercise_id):
    return "ex-" + exercise_id.lower().replace(".", "-")


def source(cell):
    text = cell.get("source", "")
    return text if isinstance(text, str) else "".join(text)


def output_texts(cell):
    """The stored text of a code cell's outputs (Markdown preferred)."""
    texts = []
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        text = data.get("text/markdown", data.get("text/plain", output.get("text", "")))
        texts.append(text if isinstance(text, str) else "".join(text))
    return texts


def glued(cells):
    """Name -> stored Markdown (or text) of every value glued on the page."""
    values = {}
    for cell in cells:
        for output in cell.get("outputs", []):
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if name is None:
                continue
            data = output.get("data", {})
            text = data.get("application/papermill.record/text/markdown",
                            data.get("application/papermill.record/text/plain", ""))
            values[name] = text if isinstance(text, str) else "".join(text)
    return values


class Page:
    """A parsed exercise page: its cells, exercise boxes and solution spans."""

    def __init__(self, section):
        self.path = page_path(section)
        self.cells = json.loads(self.path.read_text(encoding="utf-8"))["cells"]
        self.glued = glued(self.cells)
        self.boxes = {}  # label -> (cell index, directive argument, source)
        self.solutions = {}  # label -> (start index, end index)
        start = None
        for k, cell in enumerate(self.cells):
            if cell["cell_type"] != "markdown":
                continue
            text = source(cell)
            box = EXERCISE_BOX.search(text)
            if box:
                label = LABEL.search(text)
                key = label.group(1).lower() if label else f"<unlabelled cell {k}>"
                assert key not in self.boxes, f"{self.path.name}: two exercises labelled {key}"
                self.boxes[key] = (k, box.group(2), text)
            opened = SOLUTION_START.search(text)
            if opened:
                assert start is None, f"{self.path.name}: solution opened inside a solution"
                start = (opened.group(1).lower(), k)
            if "{solution-end}" in text:
                assert start is not None, f"{self.path.name}: solution-end without a start"
                self.solutions[start[0]] = (start[1], k)
                start = None
        assert start is None, f"{self.path.name}: solution {start} is never closed"

    def in_solution(self, index):
        return any(low < index < high for low, high in self.solutions.values())

    def code_cells(self, low, high):
        return [(k, self.cells[k]) for k in range(low, high)
                if self.cells[k]["cell_type"] == "code"]


_PAGES = {}


def page(section):
    if section not in _PAGES:
        path = page_path(section)
        if not path.exists():
            pytest.fail(f"no exercise page for section {section}: {path} is missing")
        _PAGES[section] = Page(section)
    return _PAGES[section]


def exercise_ids(keep=lambda exercise: True):
    return [pytest.param(e.id, id=e.id) for e in EXERCISES.values() if keep(e)]


@pytest.mark.parametrize("section", SECTIONS)
def test_page_has_exactly_its_sections_exercises(section):
    p = page(section)
    expected = {label_of(e.id) for e in EXERCISES.values() if e.section == section}
    assert set(p.boxes) == expected
    assert set(p.solutions) == expected


@pytest.mark.parametrize("exercise_id", exercise_ids())
def test_question_is_the_registrys(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    _, _, text = p.boxes[label_of(exercise_id)]
    name = f"{exercise_id}-question"
    if re.search(r"\{glue(:md)?\}`?\s*" + re.escape(name) + r"\b", text):
        assert p.glued.get(name, "").strip() == exercise.question.strip(), (
            f"the glued {name} is not the registry's question: re-execute the page")
    else:
        assert exercise.question in " ".join(text.split()), (
            f"{exercise_id}: the exercise box neither glues {name} nor holds the question")


@pytest.mark.parametrize("exercise_id", exercise_ids(lambda e: e.id.startswith("P")))
def test_chapter_problems_say_so(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    _, heading, text = p.boxes[label_of(exercise_id)]
    assert f"Problem {exercise_id[1:]}" in heading
    low, high = p.solutions[label_of(exercise_id)]
    solution_code = "\n".join(source(c) for _, c in p.code_cells(low, high))
    if exercise.printed is None:
        # our replacement problem: the box must say why the data are ours
        assert "missing" in text
    else:
        assert "printed_vs_ours" in solution_code, (
            f"{exercise_id}: the solution must show the printed answer beside ours")


@pytest.mark.parametrize("exercise_id", exercise_ids())
def test_self_check_gives_nothing_away(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    box, _, _ = p.boxes[label_of(exercise_id)]
    start, _ = p.solutions[label_of(exercise_id)]
    assert box < start, f"{exercise_id}: the solution comes before its exercise"
    checks = [(k, c) for k, c in p.code_cells(box + 1, start)
              if exercise_id in CHECK_CALL.findall(source(c))]
    assert checks, f"{exercise_id}: no self-check cell between the exercise and its solution"
    for k, cell in p.code_cells(0, len(p.cells)):
        if p.in_solution(k):
            continue
        for text in output_texts(cell):
            if text.lstrip("*").startswith(f"{exercise_id}"):
                assert "Correct" not in text and "Close" not in text, (
                    f"{exercise_id}: the stored self-check outside the solution "
                    f"reveals the answer: {text!r}")


@pytest.mark.parametrize("exercise_id", exercise_ids())
def test_solution_ends_on_a_correct_check(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    low, high = p.solutions[label_of(exercise_id)]
    checks = [c for _, c in p.code_cells(low, high)
              if exercise_id in CHECK_CALL.findall(source(c))]
    assert checks, f"{exercise_id}: the solution never checks its answer"
    verdict = "\n".join(output_texts(checks[-1]))
    assert verdict, f"{exercise_id}: the solution's check has no stored output: execute the page"
    assert "not checked yet" not in verdict, f"{exercise_id}: {verdict}"
    if len(exercise.parts) == 1:
        assert "Correct" in verdict, f"{exercise_id}: {verdict}"
    else:  # lines "- part, part: verdict"; parts with the same verdict share a line
        correct = {name.strip()
                   for line in verdict.splitlines()
                   if line.startswith("- ") and ": Correct" in line
                   for name in line[2:].partition(":")[0].split(",")}
        assert correct == set(exercise.part_names), f"{exercise_id}: {verdict}"


@pytest.mark.parametrize("exercise_id", exercise_ids(lambda e: e.figure is not None))
def test_figure_exercises_have_their_explorer(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    box, _, _ = p.boxes[label_of(exercise_id)]
    start, _ = p.solutions[label_of(exercise_id)]
    explorers = [c for _, c in p.code_cells(box + 1, start) if "_explorer(" in source(c)]
    assert explorers, f"{exercise_id}: no explorer cell between the exercise and its solution"
    for cell in explorers:
        tags = set(cell.get("metadata", {}).get("tags", []))
        assert {"remove-output", "nbval-ignore-output"} <= tags, (
            f"{exercise_id}: the explorer cell must be tagged remove-output and "
            f"nbval-ignore-output, has {sorted(tags)}")


def tags(cell):
    return set(cell.get("metadata", {}).get("tags", []))


@pytest.mark.parametrize("section", SECTIONS)
def test_page_glues_its_texts_with_the_library(section):
    p = page(section)
    setups = [c for _, c in p.code_cells(0, len(p.cells))
              if f'glue_exercises("{section}")' in source(c)]
    assert len(setups) == 1, f"{p.path.name}: one set-up cell must call glue_exercises"
    for _, cell in p.code_cells(0, len(p.cells)):
        assert "Markdown(" not in source(cell), (
            f"{p.path.name}: the exercise texts come from glue_exercises, not a page helper")
    for exercise in EXERCISES.values():
        if exercise.section == section:
            assert p.glued.get(f"{exercise.id}-title", "").strip() == exercise.heading
            assert (p.glued.get(f"{exercise.id}-parts", "").strip()
                    == exercise.self_check_markdown().strip())


@pytest.mark.parametrize("exercise_id", exercise_ids())
def test_jupyter_readers_see_the_exercise(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    box, _, _ = p.boxes[label_of(exercise_id)]
    start, _ = p.solutions[label_of(exercise_id)]
    shown = [c for _, c in p.code_cells(box + 1, start)
             if source(c).strip() == f'EXERCISES["{exercise_id}"]']
    assert len(shown) == 1, f"{exercise_id}: no EXERCISES[...] cell under the box"
    assert "remove-cell" in tags(shown[0])
    assert output_texts(shown[0]) == [exercise._repr_markdown_()], (
        f"{exercise_id}: the stored copy of the exercise is stale: re-execute the page")


@pytest.mark.parametrize("exercise_id", exercise_ids())
def test_placeholder_check_is_the_common_one(exercise_id):
    exercise = EXERCISES[exercise_id]
    p = page(exercise.section)
    box, _, _ = p.boxes[label_of(exercise_id)]
    start, _ = p.solutions[label_of(exercise_id)]
    (cell,) = [c for _, c in p.code_cells(box + 1, start)
               if exercise_id in CHECK_CALL.findall(source(c))]
    text = source(cell)
    if exercise.parts[0].kind == "vehicle design":  # an open design: a vehicle to replace
        assert text.startswith("# replace the stages by your design, stage 1 first\n")
        assert text.endswith(f'check("{exercise_id}", stages)')
    elif len(exercise.parts) == 1:
        assert text == f'check("{exercise_id}", 1.0)  # replace 1.0 by your answer'
    else:
        assert text.startswith(
            "# replace each 1.0 by your answer; parts left out are not checked\n")
        for name in exercise.part_names:
            assert f'"{name}": 1.0' in text, f"{exercise_id}: part {name} is missing"


@pytest.mark.parametrize("section", SECTIONS)
def test_code_lines_fit_the_page(section):
    p = page(section)
    for k, cell in p.code_cells(0, len(p.cells)):
        for line in source(cell).splitlines():
            assert len(line) <= MAX_CODE_LINE, (
                f"{p.path.name}, cell {k}: a code line of {len(line)} characters: {line!r}")
