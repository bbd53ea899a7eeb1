"""The API reference: one page per part of rocketlib (book/api.md and book/api/), every name
documented once.

The physics pages document each public name of ``rocketlib`` under the package's own name
(``.. currentmodule:: rocketlib``), so that ``rocketlib.delta_v`` is where the pages' links
land; the constants, the data sets, the figures, the widgets, the exercises and the book's
helpers are documented as their modules, and the orbit's constants as ``rocketlib.orbits``
data, where the docstrings' links point. A name added to ``rocketlib.__all__`` and to no
page, or put on two, fails here.
"""

import re
from collections import Counter
from pathlib import Path

import rocketlib
from rocketlib import constants

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "book" / "api.md", *sorted((ROOT / "book" / "api").glob("*.md"))]
DIRECTIVE = re.compile(r"^\.\. auto(function|class|exception|data|module):: (\S+)", re.MULTILINE)
MODULES = {"rocketlib", "rocketlib.constants", "rocketlib.examples", "rocketlib.figures",
           "rocketlib.widgets", "rocketlib.widgets.jupyter", "rocketlib.exercises",
           "rocketlib.exercises.design", "rocketlib.book", "rocketlib.tables"}


def documented():
    """(kind, name) of every autodoc directive on the API pages."""
    return [m.groups() for page in PAGES for m in DIRECTIVE.finditer(page.read_text())]


def test_every_public_name_of_the_physics_is_documented_once():
    names = Counter(name.rsplit(".", 1)[-1] for kind, name in documented() if kind != "module")
    physics = [n for n in rocketlib.__all__ if not hasattr(constants, n)]
    assert sorted(names.elements()) == sorted(physics)


def test_the_constants_and_the_presentation_modules_have_a_page_each():
    modules = Counter(name for kind, name in documented() if kind == "module")
    assert set(modules) == MODULES and max(modules.values()) == 1


def test_each_page_is_in_the_table_of_contents():
    toc = (ROOT / "_toc.yml").read_text()
    for page in PAGES:
        assert f"file: {page.relative_to(ROOT).with_suffix('').as_posix()}\n" in toc, page
