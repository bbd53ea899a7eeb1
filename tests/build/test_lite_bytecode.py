"""JupyterLite's kernel takes the bytecode built with the book, compiled from what it ships.

book/_ext/live/lite.py hands the kernel's Python ``lite-stdlib.zip``: Pyodide's standard
library, each file as shipped, with the bytecode of what the kernel's start and the
notebooks import, and a ``sitecustomize`` whose loader reads that bytecode. Started under
Pyodide in Node as the kernel's worker starts it (tests/pyodide/lite_start.mjs), Python
compiles none of the modules it imports from site-packages, but rocketlib.exercises' (left
out of the bytecode in every edition). Each ``.pyc`` is checked against its source, so in the
student edition this also shows that rocketlib's bytecode is that of the student's wheel.
Run by `make test` after `make book`.
"""

import json
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EDITIONS = [ROOT / "_build" / "html", ROOT / "_build" / "student" / "html"]
SITECUSTOMIZE = ROOT / "book" / "_ext" / "live" / "lite_sitecustomize.py"


def _options(html):
    config = json.loads((html / "_lite" / "jupyter-lite.json").read_text())
    settings = config["jupyter-config-data"]["litePluginSettings"]
    return settings["@jupyterlite/pyodide-kernel-extension:kernel"]["loadPyodideOptions"]


def _built(html):
    if not (html / "_lite" / "jupyter-lite.json").exists():
        pytest.skip("built without JupyterLite")
    if shutil.which("node") is None:
        pytest.skip("no Node: the kernel takes the live figures' standard library")


@pytest.mark.parametrize("html", EDITIONS, ids=["book", "student"])
def test_the_kernels_standard_library_is_pyodides_with_bytecode_and_the_loader(html):
    _built(html)
    library = (html / "_lite" / _options(html)["stdLibURL"]).resolve()
    assert library == (html / "_static" / "live" / "pyodide" / "lite-stdlib.zip").resolve()
    with zipfile.ZipFile(html / "_static" / "live" / "pyodide" / "python_stdlib.zip") as z:
        official = {name: z.read(name) for name in z.namelist()}
    with zipfile.ZipFile(library) as z:
        names = set(z.namelist())
        assert all(z.read(name) == data for name, data in official.items()), \
            "a file of Pyodide's standard library differs"
        assert z.read("sitecustomize.py") == SITECUSTOMIZE.read_bytes()
    for package in ("IPython", "pyodide_kernel", "numpy", "matplotlib", "rocketlib"):
        assert any(n.startswith(f"site-bytecode/lib/python3.12/site-packages/{package}/")
                   for n in names), f"no bytecode of {package}"


@pytest.mark.parametrize("html", EDITIONS, ids=["book", "student"])
def test_the_kernel_started_in_node_compiles_nothing_it_imports_from_site_packages(html):
    _built(html)
    done = subprocess.run(["node", str(ROOT / "tests" / "pyodide" / "lite_start.mjs"), str(html)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    found = json.loads(done.stdout.strip().splitlines()[-1])
    assert found["imported"] > 300  # the kernel (IPython), numpy, matplotlib, rocketlib
    # rocketlib.exercises is not compiled at build time (lite_bytecode.mjs)
    compiled = [p for p in found["compiled"]
                if not p.startswith("/lib/python3.12/site-packages/rocketlib/exercises/")]
    assert compiled == [], f"compiled from source: {compiled[:20]}"
