"""The book's notebooks share their helpers and data through rocketlib, never by copying.

Read from the committed notebooks in book/: one way to show an equation with its numbers
(rocketlib.book.display_math, glued and shown with ``{glue:md}``), one LaTeX number
formatter (rocketlib.book.latex_number), the chapter's printed values taken from
rocketlib.examples rather than typed into a notebook, and removed cells that only glue:
what the reader reads is computed where the reader (and the downloaded notebook) has it.
"""

import ast
import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[2] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))


def cells(path, kind):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        if cell["cell_type"] == kind:
            text = cell["source"]
            yield text if isinstance(text, str) else "".join(text)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_one_way_to_show_an_equation(path):
    code = "\n".join(cells(path, "code"))
    assert not re.search(r"\bMath\b", code), f"{path.name}: IPython's Math (use display_math)"
    assert "{glue:math}" not in "\n".join(cells(path, "markdown")), (
        f"{path.name}: a {{glue:math}} block (glue display_math, show it with {{glue:md}})")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_one_latex_number_formatter(path):
    for source in cells(path, "code"):
        assert '"{,}"' not in source and "'{,}'" not in source, (
            f"{path.name}: a LaTeX thousands separator by hand (use latex_number)")


def _is_literal(node):
    if isinstance(node, ast.Constant):
        return isinstance(node.value, int | float | str) and not isinstance(node.value, bool)
    if isinstance(node, ast.UnaryOp):
        return _is_literal(node.operand)
    if isinstance(node, ast.Tuple | ast.List | ast.Set):
        return bool(node.elts) and all(_is_literal(e) for e in node.elts)
    if isinstance(node, ast.Dict):
        return bool(node.values) and all(_is_literal(v) for v in node.values)
    return False


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_printed_values_come_from_the_examples(path):
    # a name for the chapter's printed values is never given typed numbers: they are data
    # of rocketlib.examples (the `printed` of each example), which tests/chapter/test_examples.py
    # checks against our own results
    for source in cells(path, "code"):
        for node in ast.walk(ast.parse(source)):
            if not isinstance(node, ast.Assign):
                continue
            names = [t.id for t in node.targets if isinstance(t, ast.Name)]
            for name in names:
                if re.search(r"printed|chapter", name, re.I) and _is_literal(node.value):
                    raise AssertionError(f"{path.name}: {name} = {ast.unparse(node.value)} "
                                         "(put it in rocketlib.examples)")


def test_the_literal_finder():
    def first_value(text):
        return ast.parse(text).body[0].value

    assert _is_literal(first_value('PRINTED = {"x": "1.2", "y": "-0.6"}'))
    assert _is_literal(first_value("CHAPTER_KM = 322"))
    assert not _is_literal(first_value('printed = EXAMPLE_13_2.printed["x"]'))


# What a removed cell (remove-cell, remove-input) may call: glue and its formatting. Anything
# computing what the reader reads (rocketlib's physics, a function the page defines, the
# maths of math/numpy beyond unit conversion) belongs in a cell the reader sees.
GLUE_ONLY = {
    "glue", "glue_numbers", "glue_exercises", "display_math", "latex_number", "tex",
    "printed_vs_ours", "table", "fixed", "formatted", "str", "float", "int", "len", "sum",
    "abs", "max", "min", "round", "range", "zip", "enumerate", "list", "tuple", "dict",
    "sorted", "format", "join", "replace", "items", "keys", "values", "radians", "degrees",
    "ceil", "floor", "log10", "Markdown", "in_chapter_units", "append",
}


def _called(node):
    func = node.func
    if isinstance(func, ast.Name):
        return func.id
    if isinstance(func, ast.Attribute):
        return func.attr
    return None


def _removed_cells(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for k, cell in enumerate(nb["cells"]):
        tags = set(cell.get("metadata", {}).get("tags", []))
        if cell["cell_type"] == "code" and tags & {"remove-cell", "remove-input"}:
            text = cell["source"]
            yield k, text if isinstance(text, str) else "".join(text)


# Pages whose removed cells still compute, each with why it is not changed here.
REMOVED_CELLS_STILL_COMPUTE = {}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_removed_cells_only_glue(path):
    bad = []
    for k, source in _removed_cells(path):
        tree = ast.parse(source)
        bad += [f"cell {k}: def {n.name}" for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)]
        bad += [f"cell {k}: {_called(n)}()" for n in ast.walk(tree)
                if isinstance(n, ast.Call) and _called(n) not in GLUE_ONLY | {None}]
    if path.stem in REMOVED_CELLS_STILL_COMPUTE:
        assert bad, f"{path.name} only glues now: drop it from REMOVED_CELLS_STILL_COMPUTE"
        pytest.xfail(REMOVED_CELLS_STILL_COMPUTE[path.stem])
    assert not bad, f"{path.name}: a removed cell computes: {', '.join(bad)}"
