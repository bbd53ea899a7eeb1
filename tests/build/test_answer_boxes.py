"""Every exercise part has an answer box on its page, in both editions (book/_ext/live/answers.py).

Read from the built HTML, as an outside test finds them: ``input[data-answer="ID"]`` (with
``/part`` where an exercise has several parts), a ``[data-verdict]`` for each, a ``button
[data-check]`` per exercise, and on each page with exercises one ``input[data-student-id]``
and one ``button[data-download-answers]``. All of it is hidden until answers.js runs, and
the page says without JavaScript that the numbers are the book's. The question each box
replaces with a student's is the book's text of the exercise.

Run by `make test` (`make check-book`, `make check-student`) after the two builds.
"""

import json
from html.parser import HTMLParser
from pathlib import Path

import pytest

from rocketlib.exercises import EXERCISES

ROOT = Path(__file__).resolve().parents[2]
EDITIONS = {"book": ROOT / "_build" / "html", "student": ROOT / "_build" / "student" / "html"}


class _Page(HTMLParser):
    """The elements of one page (tag, attributes) and the text of each .rl-statement."""

    def __init__(self):
        super().__init__()
        self.elements = []
        self.course = None
        self.statements = []
        self._in = None  # "course" or "statement" while inside one

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.elements.append((tag, attrs))
        classes = (attrs.get("class") or "").split()
        if tag == "script" and "rl-course" in classes:
            self._in = "course"
        elif tag == "p" and "rl-statement" in classes:
            self._in = "statement"
            self.statements.append("")

    def handle_endtag(self, tag):
        if tag in ("script", "p"):
            self._in = None

    def handle_data(self, data):
        if self._in == "course":
            self.course = json.loads(data)
        elif self._in == "statement":
            self.statements[-1] += data


def _boxes(text):
    """Exercise id -> the HTML of its box (from its id to the end of its answer form)."""
    found = {}
    for exercise_id in EXERCISES:
        start = text.find(f'id="{_box_id(exercise_id)}"')
        if start >= 0:
            found[exercise_id] = text[start:text.index("</form>", start)]
    return found


def _pages(edition):
    found = {}
    for page in sorted(EDITIONS[edition].rglob("*.html")):
        text = page.read_text(encoding="utf-8")
        if "data-student-id" in text:
            parsed = _Page()
            parsed.feed(text)
            found[page.relative_to(EDITIONS[edition]).as_posix()] = (parsed, text)
    return found


def _box_id(exercise_id):
    return f"ex-{exercise_id.lower().replace('.', '-')}"


@pytest.mark.parametrize("edition", EDITIONS)
def test_every_part_of_every_exercise_has_its_box(edition):
    if not (EDITIONS[edition] / "_static" / "live" / "manifest.json").exists():
        pytest.skip("built without the live runtime: no answer boxes")
    answers, checks = {}, set()
    for name, (page, text) in _pages(edition).items():
        ids = [a for t, a in page.elements if t == "input" and "data-student-id" in a]
        downloads = [a for t, a in page.elements if "data-download-answers" in a]
        assert len(ids) == 1 and len(downloads) == 1, name
        assert "<noscript>" in text and "book's own numbers" in text, name
        forms = [a for t, a in page.elements if t == "form"
                 and {"rl-answers", "rl-student"} & set((a.get("class") or "").split())]
        assert forms and all("hidden" in a for a in forms), f"{name}: shown before the script"
        verdicts = {a["data-verdict"] for _, a in page.elements if "data-verdict" in a}
        for _, attrs in page.elements:
            if "data-answer" in attrs:
                answers[attrs["data-answer"]] = name
                assert attrs["data-answer"] in verdicts, attrs  # a verdict beside each part
            if "data-check" in attrs:
                checks.add(attrs["data-check"])
        assert set(page.course["ids"]) == set(_boxes(text)), name
        for exercise_id, box in _boxes(text).items():  # each part inside its own box
            for part in EXERCISES[exercise_id].parts:
                named = exercise_id if len(EXERCISES[exercise_id].parts) == 1 \
                    else f"{exercise_id}/{part.name}"
                assert f'data-answer="{named}"' in box, named
    expected = {e.id if len(e.parts) == 1 else f"{e.id}/{p.name}"
                for e in EXERCISES.values() for p in e.parts}
    assert set(answers) == expected
    assert checks == set(EXERCISES)


@pytest.mark.parametrize("edition", EDITIONS)
def test_each_box_replaces_the_books_question_of_its_exercise(edition):
    if not (EDITIONS[edition] / "_static" / "live" / "manifest.json").exists():
        pytest.skip("built without the live runtime: no answer boxes")
    quotes = str.maketrans({"\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"'})
    for _, text in _pages(edition).values():
        for exercise_id, box in _boxes(text).items():
            parsed = _Page()
            parsed.feed(box)
            (shown,) = parsed.statements  # one question per box, the book's
            question = EXERCISES[exercise_id].question
            assert " ".join(shown.translate(quotes).split()) == " ".join(question.split())
