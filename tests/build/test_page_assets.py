"""No page of either edition carries what the book does not use: sphinx-thebe's files, its
Binder configuration, or the address of a CDN (book/_ext/patches/no_thebe.py).

Run by `make test` (`make check-student`) after `make book` and `make book-student`.
"""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = sorted((ROOT / "_build" / "html").rglob("*.html")) + sorted(
    (ROOT / "_build" / "student" / "html").rglob("*.html"))
UNUSED = re.compile(r"thebe|binderOptions|unpkg\.com", re.IGNORECASE)


@pytest.mark.parametrize("page", PAGES, ids=[p.relative_to(ROOT).as_posix() for p in PAGES])
def test_the_page_carries_no_thebe_or_binder(page):
    found = sorted(set(UNUSED.findall(page.read_text(encoding="utf-8"))))
    assert not found, f"{page.relative_to(ROOT)} still mentions {found}"
