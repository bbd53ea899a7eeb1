"""The intro's route to rocketlib for a plain Jupyter: its link reaches the wheel the book ships.

A reader of the hosted book downloads a page's notebook and installs rocketlib from this
wheel (book/intro.md, "On your own machine"); pip then takes numpy, scipy and matplotlib
from PyPI. Run by `make test` after `make book` and `make book-student`.
"""

import re
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EDITIONS = [ROOT / "_build" / "html", ROOT / "_build" / "student" / "html"]


@pytest.mark.parametrize("html", EDITIONS, ids=["book", "student"])
def test_the_intro_links_the_wheel_it_ships_with_what_it_needs(html):
    intro = html / "book" / "intro.html"
    if not (html / "_static" / "live" / "manifest.json").exists():
        pytest.skip(f"{html} was built without its live parts (LIVE=0): no wheel, no link")
    links = re.findall(r'<a href="([^"]+\.whl)" download>', intro.read_text(encoding="utf-8"))
    assert len(links) == 1, f"{intro}: one link to rocketlib's wheel, found {links}"
    wheel = (intro.parent / links[0]).resolve()
    assert wheel.is_file() and wheel.name.startswith("rocketlib-"), links[0]
    assert f"pip install {wheel.name}" in intro.read_text(encoding="utf-8")
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        metadata = z.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    assert "rocketlib/__init__.py" in names and "rocketlib/exercises/__init__.py" in names
    needs = {line.split()[1].split(">")[0].split("<")[0].split("=")[0].lower()
             for line in metadata.splitlines() if line.startswith("Requires-Dist:")
             and "extra ==" not in line}
    assert {"numpy", "scipy", "matplotlib"} <= needs, needs
