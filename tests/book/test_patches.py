"""Every workaround of an upstream bug is a patch that says why it is there and when it goes.

book/_ext/patches/ holds them: Sphinx extensions, a script for the pages, overrides of the
theme's templates. Each is headed by three fields, none empty: ``Fixes:`` (what goes wrong
without it), ``Upstream:`` (the upstream issue or pull request as owner/repository#number,
or ``none:`` and why) and ``Remove when:``. So is every template in templates_path, wherever
it lives, and every setting of _config.yml whose comment holds one of the fields. A patch
works only where the build uses it: each extension is registered in _config.yml, each
script in html_js_files, each template overrides a template of the theme.
"""

import ast
import re
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml")  # the build's configuration (PyYAML is not in Pyodide)

ROOT = Path(__file__).resolve().parents[2]
PATCHES = ROOT / "book" / "_ext" / "patches"
CONFIG_TEXT = (ROOT / "_config.yml").read_text(encoding="utf-8")
CONFIG = yaml.safe_load(CONFIG_TEXT)
SPHINX = CONFIG["sphinx"]["config"]
FIELDS = ("Fixes", "Upstream", "Remove when")
# A field starts a line and runs to the next field or to a blank line.
FIELD = re.compile(r"^(Fixes|Upstream|Remove when):(.*?)(?=^(?:Fixes|Upstream|Remove when):|^$|\Z)",
                   re.MULTILINE | re.DOTALL)
UPSTREAM = re.compile(r"[\w.-]+/[\w.-]+#\d+|none: \S")
COMMENTS = {".js": ("/*", "*/"), ".css": ("/*", "*/"), ".html": ("{#", "#}")}


def _files(folder):
    return sorted(p for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts)


PATCH_FILES = _files(PATCHES)
TEMPLATES = [p for folder in SPHINX["templates_path"] for p in _files(ROOT / folder)]


def header(path):
    """The opening comment of a patch (a module's docstring), its lines' comment marks removed."""
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".py":
        return ast.get_docstring(ast.parse(text)) or ""
    opening, closing = COMMENTS[path.suffix]
    if not text.startswith(opening):
        return ""
    comment = text[len(opening):text.index(closing)]
    return "\n".join(line.strip().removeprefix("*").strip() for line in comment.splitlines())


def fields(text):
    """{field: its text, on one line} of a header."""
    return {match[1]: " ".join(match[2].split()) for match in FIELD.finditer(text)}


def config_headers():
    """(setting, comment) for each setting of _config.yml whose comment above it has a field."""
    comment = []
    for line in CONFIG_TEXT.splitlines():
        stripped = line.strip()
        if stripped.startswith("#"):
            comment.append(stripped.removeprefix("#").strip())
            continue
        if stripped and FIELD.search("\n".join(comment)):
            yield stripped.split(":")[0], "\n".join(comment)
        comment = []


def _check(found, where):
    for field in FIELDS:
        assert found.get(field), f"{where}: no {field!r} field, or an empty one"
    assert UPSTREAM.match(found["Upstream"]), (
        f"{where}: Upstream must start with owner/repository#number or 'none: why', "
        f"got {found['Upstream'][:60]!r}")


@pytest.mark.parametrize("path", sorted({*PATCH_FILES, *TEMPLATES}),
                         ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_patch_says_what_it_fixes_upstream_and_when_it_goes(path):
    _check(fields(header(path)), path.relative_to(ROOT))


def test_every_setting_that_works_around_a_bug_says_so_too():
    headed = list(config_headers())
    assert headed, "no setting of _config.yml carries the three fields"
    for setting, comment in headed:
        _check(fields(comment), f"_config.yml, {setting}")


def test_every_patch_extension_is_registered_in_the_config():
    registered = {name for name, path in CONFIG["sphinx"]["local_extensions"].items()
                  if path == PATCHES.relative_to(ROOT).as_posix()}
    modules = {p.stem for p in PATCHES.glob("*.py")}
    assert modules, "no patch extension found"
    assert registered == modules, "each book/_ext/patches/*.py, and only those, in local_extensions"


def test_every_patch_script_is_served_and_loaded():
    static = PATCHES / "static"
    assert static.relative_to(ROOT).as_posix() in SPHINX["html_static_path"]
    loaded = {entry[0] if isinstance(entry, list) else entry
              for entry in SPHINX["html_js_files"] + SPHINX["html_css_files"]}
    for path in _files(static):
        assert path.name in loaded, f"{path.name} is in no html_js_files or html_css_files"


def test_every_template_overrides_one_of_the_theme():
    theme = pytest.importorskip("pydata_sphinx_theme")  # the build's theme (not in Pyodide)
    book_theme = pytest.importorskip("sphinx_book_theme")
    assert (PATCHES / "templates").relative_to(ROOT).as_posix() in SPHINX["templates_path"]
    names = {p.name for module in (theme, book_theme)
             for p in (Path(module.__file__).parent / "theme").rglob("*.html")}
    for path in TEMPLATES:
        assert path.name in names, f"{path.name} overrides no template of the theme"
