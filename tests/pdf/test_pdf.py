"""The PDF editions (`make test-pdf`, after `make pdf` and `make pdf-student`).

Their text (poppler's pdftotext) must hold every chapter and page heading of the table of
contents, every equation number the chapter notebooks label, the captions of the live
figures, and no untypeset TeX; the instructor's edition prints every solution of the
sources, the student's none. Page counts must be those of a book, not of one screen.
"""

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PDF = ROOT / "_build" / "pdf"
INSTRUCTOR = PDF / "rocket-vehicle-dynamics.pdf"
STUDENT = PDF / "rocket-vehicle-dynamics-student.pdf"
EQUATION_LABEL = re.compile(r"\$\$\s*\((13\.\d+)\)")  # $$ ... $$ (13.38)
SOLUTION_DIRECTIVE = re.compile(r"^\s*(`{3,}|:{3,})\{solution(-start)?\}", re.MULTILINE)
RAW_TEX = re.compile(r"\\frac|\\\(|\\\[|\\begin\{|\$\$")

pytestmark = pytest.mark.skipif(not shutil.which("pdftotext"),
                                reason="poppler-utils (pdftotext) not installed")


def pdf_text(path):
    assert path.exists(), f"{path} missing: run `make pdf pdf-student`"
    text = subprocess.run(["pdftotext", str(path), "-"], capture_output=True, check=True,
                          text=True).stdout
    return " ".join(text.split())


def page_count(path):
    info = subprocess.run(["pdfinfo", str(path)], capture_output=True, check=True, text=True)
    return int(re.search(r"^Pages:\s+(\d+)", info.stdout, re.MULTILINE).group(1))


def markdown(path):
    """The Markdown of a page's source: a notebook's markdown cells, or a .md file."""
    if path.suffix != ".ipynb":
        return path.read_text()
    cells = json.loads(path.read_text())["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")


def toc_pages():
    """The pages of _toc.yml, each with its title (its first level-1 heading)."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    chapters = [c for part in toc["parts"] for c in part["chapters"]]
    # a chapter page's sections too (13.4's second page), not the API reference's pages
    files = [toc["root"]] + [page["file"] for c in chapters for page in [c, *(
        c.get("sections", []) if not c["file"].startswith("book/api") else [])]]
    titles = {}
    for name in files:
        path = next(ROOT.glob(name + ".*"))
        source = markdown(path)
        titles[name] = re.search(r"^# (.+)$", source, re.MULTILINE).group(1).strip()
    return titles


def chapter_equations():
    return sorted({label for path in (ROOT / "book").glob("13_*.ipynb")
                   for label in EQUATION_LABEL.findall(markdown(path))})


def solutions_in_sources():
    # the exercise pages' solutions, and the appendix's (its sections that state our answers)
    return sum(len(SOLUTION_DIRECTIVE.findall(markdown(path)))
               for path in sorted((ROOT / "book").glob("*.ipynb")) + sorted(
                   (ROOT / "book").glob("*.md")))


@pytest.fixture(scope="module", params=[INSTRUCTOR, STUDENT], ids=["instructor", "student"])
def edition(request):
    return request.param, pdf_text(request.param)


def test_every_heading_of_the_contents_is_printed(edition):
    _, text = edition
    for title in toc_pages().values():
        assert text.count(title) >= 2, f"{title!r}: not in both the contents and the text"


def test_every_chapter_equation_number_is_printed(edition):
    _, text = edition
    labels = chapter_equations()
    assert len(labels) > 50
    missing = [label for label in labels if f"({label})" not in text]
    assert not missing


def test_the_live_figures_and_no_raw_tex_are_printed(edition):
    _, text = edition
    for figure in ("Fig. 13.3", "Fig. 13.4", "Fig. 13.8"):
        assert figure in text
    assert not RAW_TEX.findall(text), "TeX that MathJax did not typeset"


def test_instructor_edition_prints_every_solution_the_student_edition_none():
    expected = solutions_in_sources()
    assert expected > 0
    assert pdf_text(INSTRUCTOR).count("Solution to Exercise") == expected
    assert "Solution to Exercise" not in pdf_text(STUDENT)


def test_page_counts_are_those_of_a_book():
    instructor, student = page_count(INSTRUCTOR), page_count(STUDENT)
    assert 60 <= student < instructor <= 400
