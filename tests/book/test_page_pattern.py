"""Every chapter page follows one pattern (issue 17, "One page pattern").

Read from the markdown of the committed notebooks in book/: the title with its motivation,
then one objectives admonition, titled alike on every page, then the page's sections, then a
problem-solving strategy box, a units-and-dimensions box, the key equations, and last
"Check yourself". Anything after that (exercises, say) may follow.
"""

import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[2] / "book"

OBJECTIVES = "Learning objectives"
OBJECTIVES_LEAD = "After this page you can"
# the boxes after the sections, in their order: (what is looked for, how it is named)
CLOSING = ("Problem-solving strategy", "Units and dimensions", "Key equations")
CHECK_YOURSELF = "Check yourself"

PAGES = [
    "13_2_equations_of_motion",
    "13_3_thrust_equation",
    "13_4_rocket_performance",
    "13_4b_gravity_turn",
    "13_5_restricted_staging",
    "13_6_optimal_staging",
    "to_orbit",
]

# an admonition opens with a colon or backtick fence: :::{admonition} Title
ADMONITION = re.compile(r"^(?::{3,}|`{3,})\{admonition\}[ \t]*(.*?)[ \t]*$")
HEADING = re.compile(r"^(#{1,6})[ \t]+(.*?)[ \t]*$")


def markdown_lines(name):
    nb = json.loads((BOOK / f"{name}.ipynb").read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown":
            text = cell["source"]
            yield from (text if isinstance(text, str) else "".join(text)).splitlines()


def landmarks(lines):
    """Headings and admonitions, in order: ("h1", title), ("box", title), ..."""
    found = []
    for line in lines:
        if m := ADMONITION.match(line):
            found.append(("box", m.group(1)))
        elif m := HEADING.match(line):
            found.append((f"h{len(m.group(1))}", m.group(2)))
    return found


def test_the_landmark_reader():
    lines = ["# 13.9 A page", ":::{admonition} Key equations", "```{admonition}  Units  ",
             "## A section", "#not a heading", ":::{dropdown} Answer"]
    assert landmarks(lines) == [("h1", "13.9 A page"), ("box", "Key equations"), ("box", "Units"),
                     ("h2", "A section")]


@pytest.mark.parametrize("name", PAGES)
def test_the_page_follows_the_pattern(name):
    marks = landmarks(markdown_lines(name))
    kinds = [kind for kind, _ in marks]
    assert kinds and kinds[0] == "h1" and kinds.count("h1") == 1, f"{name}: one title, first"

    # one objectives box, with the same title everywhere, before the first section
    objectives = [i for i, m in enumerate(marks) if m == ("box", OBJECTIVES)]
    assert len(objectives) == 1, f"{name}: one '{OBJECTIVES}' admonition"
    sections = [i for i, (kind, _) in enumerate(marks) if kind == "h2"]
    assert sections and objectives[0] < sections[0], f"{name}: objectives before the sections"
    assert all(kind != "box" for kind, _ in marks[1:objectives[0]]), (
        f"{name}: only the motivation between the title and the objectives")

    # the closing boxes, once each and in order, then "Check yourself"
    at = []
    for title in CLOSING:
        hits = [i for i, m in enumerate(marks) if m == ("box", title)]
        assert len(hits) == 1, f"{name}: one '{title}' admonition, found {len(hits)}"
        at.append(hits[0])
    check = [i for i, m in enumerate(marks) if m == ("h2", CHECK_YOURSELF)]
    assert len(check) == 1, f"{name}: one '## {CHECK_YOURSELF}'"
    at.append(check[0])
    assert at == sorted(at), f"{name}: the boxes are not in the order {CLOSING}, then checks"
    # nothing but the boxes between the last section and "Check yourself": no section of
    # the page is left behind them
    between = marks[at[0]:at[-1]]
    assert not [m for m in between if m[0] == "h2"], (
        f"{name}: a section between the strategy box and '{CHECK_YOURSELF}': {between}")
    assert max(i for i in sections if i < at[0]) > objectives[0], (
        f"{name}: the sections come between the objectives and the closing boxes")


@pytest.mark.parametrize("name", PAGES)
def test_the_objectives_open_alike(name):
    lines = list(markdown_lines(name))
    start = next(i for i, line in enumerate(lines)
                 if (m := ADMONITION.match(line)) and m.group(1) == OBJECTIVES)
    body = [line for line in lines[start + 1:] if line.strip() and not line.startswith(":")]
    assert body[0].strip() == OBJECTIVES_LEAD, f"{name}: the objectives open with a lead line"
