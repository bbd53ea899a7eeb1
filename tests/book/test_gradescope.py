"""The Gradescope autograder (tools/gradescope.py, `make gradescope`): built, unpacked, run.

The zip is built from a course file, unpacked into a temporary ``autograder/source`` and run
as Gradescope runs it (``run_autograder`` with ``AUTOGRADER_ROOT`` pointing at the tree) on
a submission of one notebook; results.json is then compared test by test with what the
notebook was written to earn. ``setup.sh`` installs from PyPI and is not run here (only its
pins are checked). Here rather than in tests/build: it needs the sources, not the built book.
"""

import json
import os
import re
import subprocess
import sys
import zipfile

import gradescope  # tools/gradescope.py
import pytest

from rocketlib.exercises import seed_for
from rocketlib.exercises.registry import solution

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="the autograder runs on Gradescope's Linux")

KEY = "gradescope test key"
STUDENT = "s7654321"


def right(exercise, part):
    return solution(exercise, seed_for(course_key=KEY, student_id=STUDENT,
                                       exercise_id=exercise))[part]


@pytest.fixture(scope="module")
def autograder(tmp_path_factory):
    home = tmp_path_factory.mktemp("instructor")
    (home / "course.toml").write_text('[course]\nname = "AE 4301 test"\n'
                                      'assessed = ["P13.3", "E13.3.2"]\n'
                                      f'key_file = "{home / "course.key"}"\n')
    (home / "course.key").write_text(KEY + "\n")
    zip_path = home / "autograder.zip"
    assert gradescope.main(["--course", str(home / "course.toml"), "-o", str(zip_path),
                            "--time-limit", "20"]) == 0
    root = tmp_path_factory.mktemp("gs") / "autograder"
    with zipfile.ZipFile(zip_path) as archive:
        archive.extractall(root / "source")
        names = archive.namelist()
        modes = {i.filename: i.external_attr >> 16 & 0o777 for i in archive.infolist()}
    (root / "submission").mkdir()
    cells = ["from rocketlib.exercises import check",
             f"check('P13.3', {right('P13.3', 'empty_mass')!r})",
             f"check('E13.3.2', {{'isp': {right('E13.3.2', 'isp')!r}, "
             f"'burn_time': {right('E13.3.2', 'burn_time') * 1.5!r}}})"]
    (root / "submission" / "exercises_13_4.ipynb").write_text(json.dumps(
        {"nbformat": 4, "nbformat_minor": 5, "metadata": {}, "cells": [
            {"cell_type": "code", "source": c, "metadata": {}, "outputs": []} for c in cells]}))
    (root / "submission_metadata.json").write_text(json.dumps(
        {"id": 1, "users": [{"email": "ada@example.edu", "name": "Ada", "sid": STUDENT}]}))
    env = {k: v for k, v in os.environ.items() if not k.startswith("ROCKETLIB_")}
    run = subprocess.run(["bash", str(root / "source" / "run_autograder")], capture_output=True,
                         text=True, timeout=120,
                         env={**env, "AUTOGRADER_ROOT": str(root),
                              "AUTOGRADER_PYTHON": sys.executable})
    return root, names, modes, zip_path, run


def test_the_zip_holds_what_gradescope_runs_and_the_key_from_outside(autograder):
    root, names, modes, zip_path, _ = autograder
    assert {"setup.sh", "run_autograder", "requirements.txt", "course.toml", "course.key",
            "lib/rocketlib/grade.py", "lib/rocketlib/grade_notebooks.py"} <= set(names)
    assert modes["run_autograder"] == modes["setup.sh"] == 0o755
    assert (root / "source" / "course.key").read_text().strip() == KEY
    assert "key_file" not in (root / "source" / "course.toml").read_text()
    assert zip_path.stat().st_mode & 0o077 == 0  # private to the instructor


def test_setup_installs_only_what_grading_needs_each_pinned_by_hash(autograder):
    root, *_ = autograder
    text = (root / "source" / "requirements.txt").read_text()
    blocks = re.split(r"\n(?=\S)", text.strip())
    names = {re.split(r"[=;\s]", b, maxsplit=1)[0] for b in blocks}
    assert {"numpy", "scipy", "matplotlib", "ambiance", "ipywidgets"} <= names
    assert not names & {"pytest", "jupyter-book", "sphinx", "selenium", "nbval", "ruff"}
    for block in blocks:
        assert re.match(r"[\w.-]+==[\w.+!-]+", block) and "--hash=sha256:" in block, block
    setup = (root / "source" / "setup.sh").read_text()
    assert "--require-hashes --no-deps" in setup and "requirements.txt" in setup


def test_run_autograder_writes_results_json_test_by_test(autograder):
    root, *_, run = autograder
    assert run.returncode == 0, run.stderr
    result = json.loads((root / "results" / "results.json").read_text())
    # P13.3 and the Isp right, the burn time 1.5 times too long
    assert {t["name"]: (t["score"], t["max_score"]) for t in result["tests"]} == {
        "P13.3/empty_mass": (1, 1), "E13.3.2/isp": (1, 1), "E13.3.2/burn_time": (0, 1)}
    assert result["score"] == 2
    assert "E13.3.2/burn_time: Not yet" in result["output"]
    assert KEY not in json.dumps(result)
