"""The student edition holds no solution; the normal build holds every one.

Run by `make test` after `make book` and `make book-student`. The solutions are counted in
the sources ({solution} and {solution-start} directives in book/) and in the normal build
(div.solution); their text, where no other part of the book says the same, must not appear
anywhere in _build/student/html.
"""

import json
import re
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "book"
HTML = ROOT / "_build" / "html"
STUDENT = ROOT / "_build" / "student" / "html"
SOLUTION_DIRECTIVE = re.compile(r"^\s*(`{3,}|:{3,})\{solution(-start)?\}", re.MULTILINE)
TEXT_FILES = ("*.html", "*.js", "*.txt", "*.md", "*.ipynb")  # pages, search index, sources
MIN_LENGTH = 20  # shorter pieces of text (a number, "Solution") say nothing distinctive


def source_text(path):
    if path.suffix == ".ipynb":
        cells = json.loads(path.read_text())["cells"]
        return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    return path.read_text()


def solutions_in_sources():
    """{page: number of solutions} for every page of the book whose source has a solution."""
    counts = {}
    for path in sorted(BOOK.rglob("*")):
        page = path.relative_to(ROOT).with_suffix(".html").as_posix()
        if path.suffix in (".md", ".ipynb") and (HTML / page).exists():
            if n := len(SOLUTION_DIRECTIVE.findall(source_text(path))):
                counts[page] = n
    return counts


def normalized(text):
    return " ".join(text.split())


def solution_only_text():
    """Pieces of solution text in the normal build that nothing else in the book says."""
    in_solutions, elsewhere = set(), []
    for page in HTML.rglob("*.html"):
        soup = BeautifulSoup(page.read_text(), "html.parser")
        for solution in soup.select("div.solution"):
            for piece in solution.get_text("\n").split("\n"):
                if len(normalized(piece)) >= MIN_LENGTH:
                    in_solutions.add(normalized(piece))
            solution.decompose()
        elsewhere.append(normalized(soup.get_text(" ")))
    elsewhere = "\n".join(elsewhere)
    return sorted(piece for piece in in_solutions if piece not in elsewhere)


@pytest.fixture(scope="module")
def sources():
    assert (HTML / "index.html").exists(), "run `make book` first"
    assert (STUDENT / "index.html").exists(), "run `make book-student` first"
    if not (counts := solutions_in_sources()):
        pytest.skip("no {solution} in book/ yet")
    return counts


def test_normal_build_shows_every_solution(sources):
    for page, n in sources.items():
        soup = BeautifulSoup((HTML / page).read_text(), "html.parser")
        assert len(soup.select("div.solution")) == n, page


def test_student_edition_has_no_solution(sources):
    pieces = solution_only_text()
    assert pieces, "no solution text to look for"
    for path in sorted(p for pattern in TEXT_FILES for p in STUDENT.rglob(pattern)):
        if path.relative_to(STUDENT).parts[0] == "_static":
            continue  # the theme's, MathJax's and our own assets
        text = path.read_text(errors="replace")
        if path.suffix == ".html":
            soup = BeautifulSoup(text, "html.parser")
            assert not soup.select("div.solution"), path
            text = soup.get_text(" ")
        text = normalized(text)
        leaked = [piece for piece in pieces if piece in text]
        assert not leaked, f"{path.relative_to(STUDENT)} shows solution text"
