"""The committed notebooks' stored outputs and glued values do not hang on the last bits.

nbval compares every stored text output with a fresh run, on other CPUs, BLAS kernels and
under Pyodide too, whose floating-point arithmetic differs in the last bits. So a glued
number carries only the digits its text shows (``{glue:text}`v_bo_kms:.3f``` glues a value
rounded to 3 decimals: what the reader sees, nothing below it), and no other stored text
output prints a float at the 8 or more significant digits that would expose those bits.
Both read the committed notebooks only.
"""

import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[2] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))
GLUE_TEXT = re.compile(r"\{glue(?::text)?\}`(?P<name>[^`:]+)(?::(?P<spec>[^`]*))?`")
# the same from another page of the book: {glue:text}`13_5_restricted_staging.ipynb::name:.1f`
GLUE_FROM = re.compile(
    r"\{glue(?::text)?\}`(?P<doc>[\w.]+\.ipynb)::(?P<name>[^`:]+)(?::(?P<spec>[^`]*))?`")
# a decimal number (with thousands separators, an exponent) as it is printed
FLOAT = re.compile(r"(?<![\w.])-?\d[\d,]*\.\d+(?:[eE][-+]?\d+)?(?![\w.])")
MAX_SIGNIFICANT = 7


def _text(value):
    return value if isinstance(value, str) else "".join(value)


def _glued(nb):
    """Glue name -> its stored text/plain (the value myst-nb formats into the prose)."""
    out = {}
    for cell in nb["cells"]:
        for output in cell.get("outputs", []):
            record = output.get("metadata", {}).get("scrapbook")
            if record:
                data = output["data"]
                out[record["name"]] = _text(data.get(record["mime_prefix"] + "text/plain", ""))
    return out


def _shown(nb, path):
    """Glue name -> every format spec it is shown with in the markdown and figure captions,
    its own notebook's and those of the book's other pages that show it (``path::name``)."""
    specs = {}
    for cell in nb["cells"]:
        caption = cell["metadata"].get("mystnb", {}).get("figure", {}).get("caption", "")
        text = _text(cell["source"]) if cell["cell_type"] == "markdown" else caption
        for m in GLUE_TEXT.finditer(text):
            specs.setdefault(m["name"], set()).add(m["spec"] or "")
    for page in sorted(BOOK.glob("*.md")):
        for m in GLUE_FROM.finditer(page.read_text(encoding="utf-8")):
            if m["doc"] == path.name:
                # a cross-page text role needs a spec (myst-nb splits at the last colon)
                specs.setdefault(m["name"], set()).add("" if m["spec"] == "s" else m["spec"])
    return specs


def _significant(token):
    mantissa = re.split(r"[eE]", token)[0].replace(",", "").replace("-", "").replace(".", "")
    return len(mantissa.lstrip("0"))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_each_glued_number_carries_only_the_digits_its_text_shows(path):
    # Every time: a value glued at 5 decimals and shown at 3 too would be rounded twice there
    # (7.928502 glued as 7.9285 shows as 7.928, not 7.929), so each precision has its name.
    nb = json.loads(path.read_text(encoding="utf-8"))
    glued, shown = _glued(nb), _shown(nb, path)
    problems = []
    for name, specs in sorted(shown.items()):
        if name not in glued:
            continue  # a glued Markdown text or an exercise's field, checked by the build
        try:
            value = float(glued[name])
        except ValueError:
            continue  # a string (a printed value as the chapter prints it)
        for spec in sorted(specs - {""}):  # no spec: shown as stored, an int or a string
            printed = format(value, spec).replace(",", "")
            if float(printed) != value:
                problems.append(f"{name} = {glued[name]}, shown as :{spec} ({printed})")
    assert not problems, (
        "glue each at the precision its text shows (glue_numbers(digits=N, ...)), one name "
        "per precision: " + "; ".join(problems))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_every_glued_number_is_shown(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    shown = _shown(nb, path)
    numbers = []
    for name, text in _glued(nb).items():
        try:
            float(text)
        except ValueError:
            continue
        numbers.append(name)
    unused = sorted(n for n in numbers if n not in shown)
    assert not unused, f"glued but shown nowhere in the text: {unused}"


def _stored_texts(nb):
    """Every stored text output, glued values left out (their text says their precision)."""
    for i, cell in enumerate(nb["cells"]):
        for output in cell.get("outputs", []):
            if "scrapbook" in output.get("metadata", {}):
                continue
            if output.get("output_type") == "stream":
                yield i, _text(output["text"])
            for mime, value in output.get("data", {}).items():
                if mime.endswith(("text/plain", "text/markdown", "text/latex", "text/html")):
                    yield i, _text(value)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_stored_output_prints_a_float_to_its_last_bits(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    long = [(i, token) for i, text in _stored_texts(nb) for token in FLOAT.findall(text)
            if _significant(token) > MAX_SIGNIFICANT]
    assert not long, (
        f"stored outputs with floats of more than {MAX_SIGNIFICANT} significant digits "
        f"(cell index, number): {long[:10]}; print them with an explicit format")


def test_the_rules_catch_what_they_should():
    assert _significant("0.5747570394") == 10 and _significant("191,221.4") == 7
    assert _significant("-1.25e-05") == 3
    assert FLOAT.findall("x = 0.9382622145, n = 7, <Figure size 700x500>") == ["0.9382622145"]
