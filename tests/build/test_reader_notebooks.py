"""Every notebook a reader takes home runs top to bottom, and opens on physics.

The download buttons of the HTML, JupyterLite and `make lab` serve the reader notebooks that
`make book` writes to _build/notebooks/ (every cell but those the build removes); the student
edition's, without any solution, are in _build/student/notebooks/. Each is run here as a
student runs it, top to bottom (Run All), in CPython with this environment's kernel
(rocketlib installed), in a temporary folder outside the repository. Each notebook is a test
of its own, and `make check-student` runs two at a time (pytest-xdist). A student notebook
whose code cells are those of its reader notebook is run once for both.

Run by `make test` (`make check-student`) after `make book` and `make book-student`.
"""

import ast
import json
import re
import shutil
import time
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

ROOT = Path(__file__).resolve().parents[2]
READER = ROOT / "_build" / "notebooks"
STUDENT = ROOT / "_build" / "student" / "notebooks"
EDITIONS = {"reader": READER, "student": STUDENT}
NOTEBOOKS = [(edition, path) for edition, folder in EDITIONS.items()
             for path in sorted(folder.glob("*.ipynb"))]
TIMEOUT = 600  # s, per cell


def _code(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    return [("".join(c["source"])) for c in nb["cells"] if c["cell_type"] == "code"]


def _run(path, folder):
    """Execute the notebook at ``path`` in ``folder``: (seconds, error text or None).

    nbclient, as `jupyter nbconvert --execute` runs it, in this process (so nbformat and
    nbclient load once per worker), with a new kernel whose working folder is ``folder``.
    """
    shutil.copy2(path, folder / path.name)
    nb = nbformat.read(folder / path.name, as_version=4)
    started = time.perf_counter()
    try:
        NotebookClient(nb, timeout=TIMEOUT, kernel_name="python3",
                       resources={"metadata": {"path": str(folder)}}).execute()
        error = None
    except CellExecutionError as failure:
        error = str(failure)[-3000:]
    return time.perf_counter() - started, error


def _distinct(notebooks):
    """The notebooks to run: a student notebook whose code is its reader notebook's runs once."""
    first = {}
    for edition, path in notebooks:
        first.setdefault(tuple(_code(path)), (edition, path))
    return sorted(first.values())


RUNS = _distinct(NOTEBOOKS)


@pytest.mark.parametrize(("edition", "path"), RUNS,
                         ids=[f"{edition}-{path.stem}" for edition, path in RUNS])
def test_the_notebook_runs_top_to_bottom(edition, path, tmp_path):
    # one test a notebook: `make check-student` runs them on both cores (pytest-xdist)
    seconds, error = _run(path, tmp_path)
    print(f"{edition}/{path.name} ran in {seconds:.0f} s")
    assert error is None, f"{edition} notebook {path.name} stops on Run All:\n{error}"


def test_both_editions_have_their_notebooks():
    names = {edition: sorted(path.name for e, path in NOTEBOOKS if e == edition)
             for edition in EDITIONS}
    assert names["reader"], f"no reader notebooks in {READER}: run `make book`"
    assert names["student"] == names["reader"], f"run `make book-student`: {names}"


def _imports(source):
    modules = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            modules.add(node.module)
        elif isinstance(node, ast.Import):
            modules |= {alias.name for alias in node.names}
    return modules


@pytest.mark.parametrize(("edition", "path"), NOTEBOOKS,
                         ids=[f"{edition}-{path.stem}" for edition, path in NOTEBOOKS])
def test_the_notebook_opens_on_rocketlib_without_build_plumbing(edition, path):
    code = _code(path)
    assert code, f"{path.name} has no code"
    assert any(m.split(".")[0] == "rocketlib" for m in _imports(code[0])), (
        f"{edition} {path.name} does not open on rocketlib: {code[0][:300]}")
    plumbing = [source for source in code
                if "myst_nb" in source or re.search(r"\bglue\w*", source)]
    assert not plumbing, f"{edition} {path.name} shows the build's glue: {plumbing[0][:300]}"
