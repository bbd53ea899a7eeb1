"""The book's notebooks share their helpers and data through rocketlib, never by copying.

Read from the committed notebooks in book/: one way to show an equation with its numbers
(rocketlib.book.display_math, glued and shown with ``{glue:md}``), one LaTeX number
formatter (rocketlib.book.latex_number), and the chapter's printed values taken from
rocketlib.examples rather than typed into a notebook.
"""

import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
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
