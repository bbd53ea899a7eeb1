"""tools/instructor_pack.py (make instructor-pack): its files, its PDF and its refusals.

The PDF's pages are counted by its page objects (Chromium writes them uncompressed); each
student's sheet must be one page for a short course.
"""

import re
from pathlib import Path

import chromium
import instructor_pack
import pytest

ROOT = Path(__file__).resolve().parents[2]
ROSTER = "student_id,name\ns01,Ada Lovelace\ns02,\"Kono, Hiro\"\ns03,Grace Hopper\n"
COURSE = ('[course]\nname = "AE 4301 pack test"\nassessed = ["P13.3", "E13.3.2"]\n'
          'key_env = "PACK_TEST_KEY"\n')


@pytest.fixture
def setup(tmp_path, monkeypatch):
    monkeypatch.setenv("PACK_TEST_KEY", "pack test key")
    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8")
    (tmp_path / "course.toml").write_text(COURSE, encoding="utf-8")
    return tmp_path


def run(folder, *extra):
    return instructor_pack.main(["--course", str(folder / "course.toml"), "--roster",
                                 str(folder / "roster.csv"), "-o", str(folder / "pack"),
                                 *extra])


def pages(pdf):
    return len(re.findall(rb"/Type\s*/Page(?![A-Za-z])", pdf.read_bytes()))


@pytest.mark.skipif(not chromium.installed(), reason="needs chromium and chromedriver")
def test_the_pack_has_a_page_per_student(setup):
    assert run(setup) == 0
    pack = setup / "pack"
    assert pages(pack / "variant-sheets.pdf") == 3
    assert pages(pack / "grading-notes.pdf") >= 1
    lines = (pack / "answer-key.csv").read_text(encoding="utf-8").splitlines()
    assert len(lines) == 1 + 3 * 3  # the header; three students, three parts each


def test_without_pdf_no_browser_is_needed(setup):
    assert run(setup, "--no-pdf") == 0
    assert sorted(p.name for p in (setup / "pack").iterdir()) == [
        "answer-key.csv", "grading-notes.html", "variant-sheets.html"]


@pytest.mark.parametrize("change, message", [
    (lambda f: (f / "roster.csv").unlink(), r"--roster must be an existing file, got .*roster"),
    (lambda f: (f / "course.toml").write_text(
        COURSE.replace('key_env = "PACK_TEST_KEY"', f'key_file = "{ROOT / "README.md"}"')),
     "key_file must lie outside the repository"),
    (lambda f: (f / "course.toml").write_text(COURSE.replace("PACK_TEST_KEY", "NO_SUCH_KEY")),
     "no course key: set NO_SUCH_KEY"),
    (lambda f: (f / "roster.csv").write_text("student_id,name\n"), "lists no student"),
    (lambda f: (f / "roster.csv").write_text("id,name\ns01,A\n"),
     "needs columns student_id and name"),
])
def test_bad_inputs_are_refused_with_a_clear_message(setup, capsys, change, message):
    change(setup)
    with pytest.raises(SystemExit) as stop:
        run(setup, "--no-pdf")
    assert stop.value.code == 2
    assert re.search(message, capsys.readouterr().err)
    assert not (setup / "pack").exists()
