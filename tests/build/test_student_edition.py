"""The student edition holds no solution; the normal build holds every one.

Run by `make test` after `make book` and `make book-student`. The solutions are counted in
the sources ({solution} and {solution-start} directives in book/) and in the normal build
(div.solution); their text, where no other part of the book says the same, and the labels
of everything inside them must not appear in any file under _build/student/, the folder
that is published: not in a page, not in the search index, not in the decompressed
objects.inv, not in any asset or notebook, not in any member of an archive (a wheel, a zip)
it ships. That folder holds only what is served. A file byte for byte a third party's is not
read, since those bytes are not ours: one of the official Pyodide runtime (its sha256 that of
pins.toml or of the verified pyodide-lock.json), or one installed in this environment from
the hash-pinned lock (the theme's, MathJax's, JupyterLite's files).
"""

import hashlib
import io
import json
import os
import re
import sys
import tomllib
import zipfile
import zlib
from functools import cache
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "book"
HTML = ROOT / "_build" / "html"
PUBLISHED = ROOT / "_build" / "student"  # everything under it may be put on a web server
STUDENT = PUBLISHED / "html"
# What may sit in the published folder: the HTML and the student notebooks (issue 8).
SERVED = {"html", "notebooks"}
SOLUTION_DIRECTIVE = re.compile(r"^\s*(`{3,}|:{3,})\{solution(-start)?\}", re.MULTILINE)
MIN_LENGTH = 20  # shorter pieces of text (a number, "Solution") say nothing distinctive
LIVE = ROOT / "book" / "_ext" / "live"
LOCK = ROOT / ".cache" / "live" / "core" / "pyodide-lock.json"
ARCHIVES = (".whl", ".zip")
NAMED_IN = (".html", ".js", ".inv", ".ipynb", ".txt", ".py", ".json", ".md")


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


@cache
def normal_build():
    """The normal build's pages, each parsed once: (the text of each solution, cut at its
    lines; the ids of the solutions and of everything inside them; each page's text with its
    solutions taken out)."""
    in_solutions, labels, elsewhere = [], set(), []
    for page in sorted(HTML.rglob("*.html")):
        soup = BeautifulSoup(page.read_text(), "html.parser")
        for solution in soup.select("div.solution"):
            in_solutions.extend(solution.get_text("\n").split("\n"))
            labels.update(e["id"] for e in [solution, *solution.find_all(id=True)] if e.get("id"))
            solution.decompose()
        elsewhere.append(normalized(soup.get_text(" ")))
    return in_solutions, frozenset(labels), elsewhere


def solution_only_text():
    """Pieces of solution text in the normal build that nothing else in the book says: not
    another part of a page, and not rocketlib's own source, which the book ships (a solution's
    code printing a library table's column name gives no answer away)."""
    in_solutions, _, pages = normal_build()
    elsewhere = "\n".join(
        [*pages, *(normalized(p.read_text()) for p in (ROOT / "rocketlib").rglob("*.py"))])
    pieces = {normalized(piece) for piece in in_solutions if len(normalized(piece)) >= MIN_LENGTH}
    return sorted(piece for piece in pieces if piece not in elsewhere)


def inventory(path):
    """The entries of a Sphinx objects.inv, decompressed: one line each, the name first."""
    header, body = path.read_bytes().split(b"compressed using zlib.\n", 1)
    assert header.startswith(b"# Sphinx inventory version 2")
    return [line for line in zlib.decompress(body).decode().splitlines() if line]


def labels_in_solutions():
    """The ids of the solutions of the normal build and of everything inside them."""
    return set(normal_build()[1])


def published_text(path):
    """A file's text as a reader could get it (objects.inv decompressed)."""
    if path.name == "objects.inv":
        return "\n".join(inventory(path))
    return path.read_bytes().decode("utf-8", errors="replace")


def official_runtime():
    """The sha256 of every file of Pyodide's own release: its core files, as pins.toml pins
    them, and its packages, as the official pyodide-lock.json lists them (that lock read only
    when its own sha256 is the pinned one); none without the verified cache."""
    pins = tomllib.loads((LIVE / "pins.toml").read_text())["pyodide"]["files"]
    digests = set(pins.values())
    if LOCK.is_file() and hashlib.sha256(LOCK.read_bytes()).hexdigest() == pins[LOCK.name]:
        digests |= {p["sha256"] for p in json.loads(LOCK.read_text())["packages"].values()}
    return digests


def installed(sizes):
    """The sha256 of each file in this environment (sys.prefix: every package pip installed
    from the hash-pinned lock) whose size is one of ``sizes``: the theme's, MathJax's and
    JupyterLite's files, copied into the book unchanged."""
    digests = set()
    for folder, _, names in os.walk(sys.prefix):
        for name in names:
            path = Path(folder, name)
            if not path.is_symlink() and path.is_file() and path.stat().st_size in sizes:
                digests.add(hashlib.sha256(path.read_bytes()).hexdigest())
    return digests


def readable(path, official):
    """(name, text) of each thing a reader can read in a published file: the file itself, or
    every member of an archive (nested archives opened too); nothing of an official file."""
    data = path.read_bytes()
    if hashlib.sha256(data).hexdigest() in official:
        return
    yield from _readable(str(path.relative_to(PUBLISHED)), path.suffix, data, path)


def _readable(name, suffix, data, path=None):
    if suffix in ARCHIVES:
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            for member in archive.infolist():
                if not member.is_dir():
                    yield from _readable(f"{name}!{member.filename}",
                                         Path(member.filename).suffix, archive.read(member))
    elif path is not None:
        yield name, published_text(path)
    else:
        yield name, data.decode("utf-8", errors="replace")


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


def test_published_folder_holds_only_what_is_served(sources):
    assert {p.name for p in PUBLISHED.iterdir()} <= SERVED
    working = {"jupyter_execute", ".doctrees", ".jupyter_cache", "_sources", ".buildinfo"}
    assert not [p for p in PUBLISHED.rglob("*") if p.name in working]


def test_no_label_from_inside_a_solution_is_published(sources):
    labels = labels_in_solutions()
    full = {line.split(" ", 1)[0] for line in inventory(HTML / "objects.inv")}
    assert labels & full, "the normal build lists no label from inside a solution"
    student = {line.split(" ", 1)[0] for line in inventory(STUDENT / "objects.inv")}
    assert not sorted(labels & student)


def test_student_edition_has_no_solution(sources):
    pieces = solution_only_text()
    assert pieces, "no solution text to look for"
    files = sorted(p for p in PUBLISHED.rglob("*") if p.is_file())
    assert STUDENT / "searchindex.js" in files and STUDENT / "objects.inv" in files
    labels = sorted(labels_in_solutions())
    official = official_runtime() | installed({p.stat().st_size for p in files})
    read = []
    for path in files:
        for name, text in readable(path, official):
            read.append(name)
            if name.endswith(".html"):
                soup = BeautifulSoup(text, "html.parser")
                assert not soup.select("div.solution"), name
                text = soup.get_text(" ") + " " + " ".join(
                    e["id"] for e in soup.find_all(id=True))
            text = normalized(text)
            leaked = [piece for piece in pieces if piece in text]
            assert not leaked, f"{name} shows solution text"
            if name.endswith(NAMED_IN) or name.endswith("objects.inv"):
                # the plain substring test first: the regex alone costs a minute over the runtime
                named = [label for label in labels if label in text and re.search(
                    rf"(?<![\w-]){re.escape(label)}(?![\w-])", text)]
                assert not named, f"{name} names a solution's label"
    # the scan read the student wheel's code (a member of an archive), not its zipped bytes
    assert any("rocketlib/exercises/catalogue.py" in name for name in read)


def test_a_course_edition_ships_no_solver_of_an_assessed_exercise(sources):
    """Built for a course (`make book-student COURSE=course.toml`), every copy of rocketlib the
    edition ships (the live figures' wheel, JupyterLite's) has a stub for each assessed solver."""
    manifest = json.loads((STUDENT / "_static" / "live" / "manifest.json").read_text())
    assessed = manifest.get("assessed")
    if not assessed:
        pytest.skip("this student edition was built for no course (make book-student COURSE=...)")
    official = official_runtime()
    copies = [(name, text) for path in sorted(PUBLISHED.rglob("*.whl"))
              for name, text in readable(path, official)
              if name.endswith("rocketlib/exercises/catalogue.py")]
    assert len(copies) >= 2, [name for name, _ in copies]  # _static/live/wheels and _lite
    for name, text in copies:
        stubs = set(re.findall(r"raise GradedByInstructor\('([^']+)'\)", text))
        assert stubs == set(assessed), f"{name}: stubs for {sorted(stubs)}, assessed {assessed}"
