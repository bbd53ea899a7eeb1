"""The arrows point one way: presentation and data use the physics, never the reverse."""

import ast
from pathlib import Path

import pytest

import rocketlib

PACKAGE = Path(rocketlib.__file__).parent
PHYSICS = ("_flight", "_validation", "ascent", "atmosphere", "constants", "integrators",
           "lagrange", "orbits", "performance", "sizing", "staging", "tables", "thrust",
           "trajectory")
NOT_FROM_PHYSICS = ("rocketlib.book", "rocketlib.examples", "rocketlib.exercises",
                    "rocketlib.figures", "rocketlib.widgets")


def imported_modules(path):
    """What a module imports when it is imported (its top-level statements).

    rocketlib.tables still re-exports the helpers that moved to rocketlib.book, lazily,
    inside a module __getattr__, until the notebooks import them from rocketlib.book.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.module:
            yield node.module
            yield from (f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            yield from (a.name for a in node.names)


@pytest.mark.parametrize("module", PHYSICS)
def test_physics_never_imports_presentation_or_data(module):
    for name in imported_modules(PACKAGE / f"{module}.py"):
        assert not name.startswith(NOT_FROM_PHYSICS), f"rocketlib.{module} imports {name}"
        assert not name.startswith(("matplotlib", "ipywidgets", "IPython", "myst_nb")), (
            f"rocketlib.{module} imports {name}")


def test_every_module_is_accounted_for():
    modules = {p.stem for p in PACKAGE.glob("*.py")} - {"__init__"}
    assert modules == set(PHYSICS) | {"book", "examples", "widgets"}
    assert (PACKAGE / "exercises" / "__init__.py").exists()
    figures = {p.stem for p in (PACKAGE / "figures").glob("*.py")}
    assert figures == {"__init__", "style", "diagrams", "ascent", "staging"}


# Public functions of three or more inputs that are not keyword-only after the first:
# rkf45 takes an integrator's arguments, not physical inputs.
NOT_YET_KEYWORD_ONLY = {"rkf45"}


def test_three_or_more_inputs_are_keyword_only_after_the_first():
    import inspect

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
