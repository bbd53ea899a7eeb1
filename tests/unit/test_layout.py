"""The library's layout: each module in its layer, every import pointing down, no circle.

The layers, bottom first, and within each its modules bottom first. A module may import
only modules listed before it (the modules of one package, ``figures`` or ``exercises``,
may also import each other, without a circle). CONTRIBUTING.md ("Library layout") draws
the same picture.
"""

import ast
import inspect
from pathlib import Path

import pytest

import rocketlib

PACKAGE = Path(rocketlib.__file__).parent

LAYERS = {
    # formatted cells and the one rule for a shown zero: a leaf, importing nothing of
    # rocketlib, used by the physics' results and by the book's helpers alike
    "format": ("tables",),
    # the chapter's physics, from its constants and input checks up to sizing for orbit
    "physics": ("constants", "_validation", "_roots", "atmosphere", "thrust", "orbits", "lagrange",
                "_dop853", "integrators", "staging", "performance", "_flight", "trajectory",
                "ascent", "sizing"),
    # the chapter's vehicles and data sets
    "data": ("examples",),
    # what the reader sees: figures, explorers, exercises, the book's helpers
    "presentation": ("figures", "widgets", "exercises", "book"),
    # the instructor's grader, on top of the exercises: nothing of rocketlib imports it
    "classroom": ("grade_notebooks", "grade", "instructor_pack"),
}
ORDER = tuple(name for modules in LAYERS.values() for name in modules)
RANK = {name: rank for rank, name in enumerate(ORDER)}

GUI = ("matplotlib", "ipywidgets", "IPython", "myst_nb")


def module_name(path):
    """'staging' for rocketlib/staging.py, 'figures.ascent', 'exercises' for a package."""
    parts = path.relative_to(PACKAGE).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in PACKAGE.rglob("*.py") if module_name(p)}


def imports(path):
    """Every module a file of rocketlib imports, at its top or inside a function."""
    package = "rocketlib." + module_name(path) if module_name(path) else "rocketlib"
    if path.name != "__init__.py":
        package = package.rpartition(".")[0]
    return imports_in(path.read_text(encoding="utf-8"), package)


def imports_in(source, package):
    """The absolute names of the modules imported anywhere in ``source`` (a file of ``package``).

    ``from rocketlib import trajectory`` gives ``rocketlib.trajectory``;
    ``from rocketlib.staging import Stage`` gives ``rocketlib.staging``.
    """
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative: from the file's package, up level - 1
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            for alias in node.names:  # a submodule imported by name, or a name of a module
                candidate = f"{base}.{alias.name}"
                yield candidate if candidate.removeprefix("rocketlib.") in MODULES else base


def arrows():
    """(importer, imported) between rocketlib's modules; 'rocketlib' is its public API."""
    found = set()
    for name, path in MODULES.items():
        for target in imports(path):
            if target == "rocketlib":
                found.add((name, "rocketlib"))
            elif target.startswith("rocketlib."):
                inside = target.removeprefix("rocketlib.")
                while inside and inside not in MODULES:  # rocketlib.a.b of a module a
                    inside = inside.rpartition(".")[0]
                if inside != name:
                    found.add((name, inside or "rocketlib"))
    return found


def top(name):
    """The entry of ORDER a module belongs to: 'figures' for 'figures.ascent'."""
    return name.partition(".")[0]


def test_every_module_has_its_layer():
    assert {top(name) for name in MODULES} == set(ORDER)
    assert {n for n in MODULES if n.startswith("figures.")} == {
        "figures.style", "figures.diagrams", "figures.ascent", "figures.staging",
        "figures.multiplier", "figures.concept_map"}


def test_every_import_points_down():
    upward = []
    for importer, imported in sorted(arrows()):
        if importer == "rocketlib" or top(importer) == top(imported):
            continue  # the public API re-exports; a package's modules among themselves
        if imported == "rocketlib" or RANK[top(imported)] > RANK[top(importer)]:
            upward.append((top(importer), top(imported)))
    assert upward == [], f"imports that point up: {sorted(set(upward))}"


def test_no_import_circle():
    graph = {}
    for importer, imported in arrows():
        graph.setdefault(importer, set()).add(imported)
    done, path = set(), []

    def visit(node):
        if node in path:
            raise AssertionError("import circle: " + " -> ".join(path[path.index(node):]
                                                                  + [node]))
        if node in done:
            return
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            visit(nxt)
        path.pop()
        done.add(node)

    for node in sorted(MODULES):
        visit(node)


def test_imports_are_found_inside_functions_too():
    source = (
        "import numpy as np\n"
        "from rocketlib import _flight\n"
        "from rocketlib.staging import Stage\n"
        "def f():\n"
        "    from rocketlib import book\n"
        "    from . import style\n"
    )
    assert list(imports_in(source, "rocketlib.figures")) == [
        "numpy", "rocketlib._flight", "rocketlib.staging", "rocketlib.book",
        "rocketlib.figures.style"]


def test_the_format_layer_is_a_leaf():
    assert {imported for importer, imported in arrows() if importer == "tables"} == set()


@pytest.mark.parametrize("module", [*LAYERS["format"], *LAYERS["physics"], *LAYERS["data"]])
def test_physics_and_data_never_draw(module):
    for name in imports(MODULES[module]):
        assert not name.startswith(GUI), f"rocketlib.{module} imports {name}"


# Public functions of three or more inputs that are not keyword-only after the first:
# rkf45 takes an integrator's arguments, not physical inputs.
NOT_YET_KEYWORD_ONLY = {"rkf45"}


def test_three_or_more_inputs_are_keyword_only_after_the_first():
    for name in rocketlib.__all__:
        obj = getattr(rocketlib, name)
        if not inspect.isfunction(obj) or name in NOT_YET_KEYWORD_ONLY:
            continue
        params = [p for p in inspect.signature(obj).parameters.values()
                  if p.kind not in (p.VAR_KEYWORD, p.VAR_POSITIONAL)]
        # a switch is no physical input, and is keyword-only wherever it is
        switches = [p for p in params if isinstance(p.default, bool)]
        assert all(p.kind is p.KEYWORD_ONLY for p in switches), name
        params = [p for p in params if p not in switches]
        if len(params) >= 3:
            assert all(p.kind is p.KEYWORD_ONLY for p in params[1:]), (
                f"{name}{inspect.signature(obj)}")


def test_scipy_and_ambiance_are_imported_on_use_only():
    # `import rocketlib` stays light (the live book imports it in the reader's browser): no
    # module imports scipy, or ambiance (which imports scipy.optimize), at its top. They are
    # imported inside the functions that use them (the standard atmosphere by ambiance,
    # rocketlib.lagrange's minimiser); the roots are rocketlib._roots' own.
    top_level = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:
            if isinstance(node, ast.Import | ast.ImportFrom):
                module = node.module if isinstance(node, ast.ImportFrom) else node.names[0].name
                if (module or "").split(".")[0] in ("scipy", "ambiance"):
                    top_level.setdefault(name, []).append(module)
    assert not top_level, top_level
