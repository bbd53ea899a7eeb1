"""The test suite's own settings: each module-level constant is set once, each file in its layer.

`tests/browser/test_browser.py` once set ``PHONE`` from ``BOOK_PHONE`` and then overwrote it
with the phone's size, a tuple, which is always true: `make test` ran the phone checks meant
for `make test-pages`. A name assigned twice at module level hides the first value.
"""

import ast
from collections import Counter
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parents[1]
MODULES = sorted(p for p in TESTS.rglob("*.py") if "__pycache__" not in p.parts)


def _module_level_names(path):
    for node in ast.parse(path.read_text(encoding="utf-8")).body:
        targets = node.targets if isinstance(node, ast.Assign) else (
            [node.target] if isinstance(node, ast.AnnAssign) else [])
        for target in targets:
            for name in ast.walk(target):
                if isinstance(name, ast.Name):
                    yield name.id


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.relative_to(TESTS).as_posix())
def test_no_module_level_name_is_assigned_twice(path):
    twice = [name for name, count in Counter(_module_level_names(path)).items() if count > 1]
    assert not twice, f"{path.name} assigns {twice} more than once at module level"


# The suite's layers (CONTRIBUTING.md, "Tests by layer"), each a folder of tests/
LAYERS = {"unit", "chapter", "book", "build", "browser", "pdf"}


def test_every_test_module_sits_in_its_layer():
    loose = [p.relative_to(TESTS).as_posix() for p in MODULES
             if p.name.startswith("test_") and p.relative_to(TESTS).parts[0] not in LAYERS]
    assert not loose, f"{loose}: put each in one of tests/{sorted(LAYERS)}"
    assert {p.name for p in TESTS.iterdir() if p.is_dir() and p.name != "__pycache__"} == {
        *LAYERS, "pyodide"}  # tests/pyodide: the runner of tests/unit and tests/chapter there
