"""The built book shows the chapter's own equation numbers, each on the page of its section.

Run by `make test` after `make book` (book/_ext/chapter_numbers.py makes a label such as
``13.38`` the number shown). The sections of the chapter hold these equations: 13.2 holds
(13.1)-(13.8), 13.3 holds (13.9)-(13.21), 13.4 (13.22)-(13.27) on its first page (its second,
the gravity turn's, shows only Example 13.3's own (e)-(j)), 13.5 (13.28)-(13.61) and 13.6
(13.62)-(13.93). Every one of them must be shown as "(13.k)" on its page and on no
other, and every reference to an equation must read like the chapter's, "(13.k)" or a
worked example's "(b)", never a Sphinx counter "(1)".
"""

import re
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html" / "book"

PAGES = {
    "13_2_equations_of_motion.html": range(1, 9),
    "13_3_thrust_equation.html": range(9, 22),
    "13_4_rocket_performance.html": range(22, 28),
    "13_4b_gravity_turn.html": range(0),  # Example 13.3: its own (e)-(j), no (13.k)
    "13_5_restricted_staging.html": range(28, 62),
    "13_6_optimal_staging.html": range(62, 94),
}
CHAPTER_NUMBER = re.compile(r"\(13\.(\d+)\)")
REFERENCE_TEXT = re.compile(r"\(13\.\d+\)|\([a-z]\)")


def soup(page):
    path = HTML / page
    if not path.exists():
        pytest.fail(f"{path} is missing: build the book first (make book)")
    return BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")


def shown_numbers(page):
    """The equation numbers displayed on a page, e.g. ["(13.1)", "(a)", ...]."""
    numbers = []
    for eqno in soup(page).select("div.math span.eqno"):
        text = "".join(s for s in eqno.strings if s.parent is eqno).strip()
        numbers.append(text)
    return numbers


@pytest.mark.parametrize("page", PAGES)
def test_every_equation_of_the_section_is_shown_with_its_chapter_number(page):
    shown = shown_numbers(page)
    chapter = [int(m.group(1)) for text in shown if (m := CHAPTER_NUMBER.fullmatch(text))]
    missing = sorted(set(PAGES[page]) - set(chapter))
    assert not missing, f"{page}: no displayed (13.k) for k in {missing}"
    foreign = sorted(set(chapter) - set(PAGES[page]))
    assert not foreign, f"{page}: shows equations of another section: {foreign}"
    assert len(chapter) == len(set(chapter)), f"{page}: an equation number is shown twice"


@pytest.mark.parametrize("page", PAGES)
def test_every_displayed_number_is_the_chapters(page):
    for text in shown_numbers(page):
        assert REFERENCE_TEXT.fullmatch(text), f"{page}: equation shown as {text!r}"


@pytest.mark.parametrize("page", PAGES)
def test_references_read_like_the_chapter(page):
    links = [a for a in soup(page).select('a[href*="#equation-"]')
             if "headerlink" not in (a.get("class") or [])]
    assert links, f"{page}: no reference to an equation"
    for a in links:
        assert REFERENCE_TEXT.fullmatch(a.get_text().strip()), (
            f"{page}: a reference to {a['href']} reads {a.get_text()!r}")


def test_the_examples_of_the_issue():
    # Eq. (13.38), n = (1 + lambda)/(eps + lambda), is on the restricted-staging page; the
    # optimum's Eqs. (13.86)-(13.88) on the optimal-staging page.
    assert "(13.38)" in shown_numbers("13_5_restricted_staging.html")
    assert {"(13.86)", "(13.87)", "(13.88)"} <= set(shown_numbers("13_6_optimal_staging.html"))
