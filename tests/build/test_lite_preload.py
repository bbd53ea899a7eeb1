"""JupyterLite's kernel starts with what it needs loaded in one batch, from the book's own files.

book/_ext/live/lite.py gives the Pyodide kernel ``loadPyodideOptions``: the packages its
worker would otherwise install one by one, and those every notebook's first cell installs
with rocketlib (its standard library: test_lite_bytecode.py). Each package must be one the
book ships (a name the shipped lock does not know is skipped with a warning, and the
kernel, told it is there, never installs it). Run by `make test` after `make book`.
"""

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
LITE = HTML / "_lite" / "jupyter-lite.json"
LIVE = HTML / "_static" / "live"
# what pyodide-kernel 0.6.1's worker installs before it starts, when loadPyodideOptions
# does not list it (its worker.ts): those of Pyodide's lock
KERNEL_INSTALLS = {"micropip", "ssl", "sqlite3", "jedi", "ipython"}

needs_lite = pytest.mark.skipif(not LITE.exists(), reason="the book was built without JupyterLite")


def _options():
    settings = json.loads(LITE.read_text())["jupyter-config-data"]["litePluginSettings"]
    return settings["@jupyterlite/pyodide-kernel-extension:kernel"]["loadPyodideOptions"]


@needs_lite
def test_the_kernel_preloads_its_own_packages_and_rocketlibs_each_one_the_book_ships():
    packages = set(_options()["packages"])
    assert KERNEL_INSTALLS <= packages
    assert {"numpy", "scipy", "matplotlib"} <= packages  # rocketlib's wheel requires them
    lock = json.loads((LIVE / "pyodide" / "pyodide-lock.json").read_text())["packages"]
    for name in packages:
        assert name in lock, f"{name}: not in the shipped lock"
        assert (LIVE / "pyodide" / lock[name]["file_name"]).is_file(), \
            f"{name}: {lock[name]['file_name']} is not shipped"
