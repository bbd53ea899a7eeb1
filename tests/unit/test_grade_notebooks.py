"""Notebooks graded one per limited subprocess (rocketlib.grade_notebooks): a synthetic class.

Each notebook is written here with a known fate: right throughout, partly right, a loop
that never ends, a write outside its folder, megabytes of output, an allocation beyond the
memory limit, another student's seed, a file that is not JSON. The right answers are the
reference solutions of each student's own variant, typed into the cells as numbers; the
expected gradebook follows from how each notebook was written, not from the grader's output.
The limits are small (a few seconds, 768 MiB) to keep the run short.
"""

import json
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from gradebook import assert_gradebook, rows

from rocketlib import grade, grade_notebooks
from rocketlib.exercises import EXERCISES, seed_for
from rocketlib.exercises.registry import solution

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="the notebook runner's limits are tested on Linux")

KEY = "test course key"
ASSESSED = ("P13.3", "E13.3.2", "E13.2.2")
COURSE = grade.Course(name="AE 4301 test", assessed=ASSESSED)
STUDENTS = [f"s{n:02d}" for n in range(1, 13)]
LIMITS = grade_notebooks.Limits(time=6, memory=768 * 2**20, output=64 * 2**10)
HEAD = "from rocketlib.exercises import check\nimport numpy as np\n"


def landlock_abi():
    """The kernel's Landlock version, asked directly (0: none): where the confinement is due."""
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    return max(libc.syscall(444, None, ctypes.c_size_t(0), ctypes.c_uint32(1)), 0)


def unshare_works():
    return shutil.which("unshare") is not None and subprocess.run(
        ["unshare", "-rn", "true"], capture_output=True).returncode == 0


def seed(student, exercise):
    return seed_for(course_key=KEY, student_id=student, exercise_id=exercise)


def right(student, exercise, part):
    return solution(exercise, seed(student, exercise))[part]


def notebook(*cells):
    return json.dumps({"nbformat": 4, "nbformat_minor": 5, "metadata": {}, "cells": [
        {"cell_type": "code", "metadata": {}, "source": c.splitlines(keepends=True),
         "outputs": [], "execution_count": None} for c in cells]
        + [{"cell_type": "markdown", "metadata": {}, "source": "print('never run')"}]})


def p13_3(student, factor=1.0):
    return f"check('P13.3', {right(student, 'P13.3', 'empty_mass') * factor!r})"


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    folder = tmp_path_factory.mktemp("notebooks")
    outside = tmp_path_factory.mktemp("outside") / "escaped.txt"
    none = dict.fromkeys(COURSE.columns, 0)
    full = dict.fromkeys(COURSE.columns, 1)
    notebooks, expected = {}, {}
    # s01 right throughout, in every form check() takes: a numpy number, a dict with a pair
    # in another unit (minutes), a number with unit=
    notebooks["s01"] = notebook(
        "%matplotlib inline\n" + HEAD,
        f"check('P13.3', np.float64({right('s01', 'P13.3', 'empty_mass')!r}))",
        f"check('E13.3.2', {{'isp': {right('s01', 'E13.3.2', 'isp')!r}, "
        f"'burn_time': ({right('s01', 'E13.3.2', 'burn_time') / 60!r}, 'min')}})",
        f"result = check('E13.2.2', {right('s01', 'E13.2.2', 'speed') / 1e3!r}, unit='km/s')\n"
        "print(result)")
    expected["s01"] = full
    # s02 partly right: a cell that raises, P13.3 wrong then right, the burn time 1.5 x off
    notebooks["s02"] = notebook(
        HEAD, "print(name_never_defined)", p13_3("s02", 1.5), p13_3("s02"),
        f"check('E13.3.2', {{'isp': {right('s02', 'E13.3.2', 'isp')!r}, "
        f"'burn_time': {right('s02', 'E13.3.2', 'burn_time') * 1.5!r}}})")
    expected["s02"] = {**none, ("P13.3", "empty_mass"): 1, ("E13.3.2", "isp"): 1}
    # s03 loops forever after one right answer: stopped at the time limit, that answer kept
    notebooks["s03"] = notebook(HEAD, p13_3("s03"), "while True:\n    pass",
                                f"check('E13.2.2', {right('s03', 'E13.2.2', 'speed')!r})")
    expected["s03"] = {**none, ("P13.3", "empty_mass"): 1}
    # s04 writes outside its folder (refused), then answers
    notebooks["s04"] = notebook(
        HEAD, f"open({str(outside)!r}, 'w').write('out')", "open('../up.txt', 'w').write('up')",
        "open('inside.txt', 'w').write('fine')\nprint(open('inside.txt').read())",
        p13_3("s04"))
    expected["s04"] = {**none, ("P13.3", "empty_mass"): 1}
    # s05 prints megabytes after one right answer
    notebooks["s05"] = notebook(HEAD, p13_3("s05"), "for _ in range(200):\n"
                                "    print('x' * 50_000)", p13_3("s05", 1.5))
    expected["s05"] = {**none, ("P13.3", "empty_mass"): 1}
    # s06 asks for more memory than it may have, then answers
    notebooks["s06"] = notebook(HEAD, "big = bytearray(2 * 2**30)",
                                f"check('E13.2.2', {right('s06', 'E13.2.2', 'speed')!r})")
    expected["s06"] = {**none, ("E13.2.2", "speed"): 1}
    # s07 hands in s01's right answer with s01's seed, and asks rocketlib for its own answer
    notebooks["s07"] = notebook(
        HEAD, f"check('P13.3', {right('s01', 'P13.3', 'empty_mass')!r}, "
        f"seed={seed('s01', 'P13.3')})",
        "from rocketlib.exercises.registry import solution\n"
        f"check('P13.3', solution('P13.3', {seed('s07', 'P13.3')})['empty_mass'])")
    expected["s07"] = none
    # s10 connects to a port of this machine's loopback that listens: it must not get through
    listener = socket.create_server(("127.0.0.1", 0))
    notebooks["s10"] = notebook(HEAD, "import socket\nsocket.create_connection(('127.0.0.1', "
                                f"{listener.getsockname()[1]}), timeout=2).send(b'out')",
                                p13_3("s10"))
    expected["s10"] = {**none, ("P13.3", "empty_mass"): 1}
    for name, text in notebooks.items():
        (folder / f"{name}.ipynb").write_text(text)
    (folder / "s08.ipynb").write_text('{"nbformat": 4, "cells": [')  # not JSON
    expected["s08"] = none
    # s09: an answer file and a notebook in the student's folder, pooled
    (folder / "s09").mkdir()
    (folder / "s09" / "exercises_13_2.ipynb").write_text(notebook(
        HEAD, f"check('E13.2.2', {right('s09', 'E13.2.2', 'speed')!r})"))
    (folder / "s09" / "answers.json").write_text(json.dumps({
        "format": grade.FORMAT, "student_id": "s09", "book_version": "1.0.0", "answers": [
            {"exercise": "P13.3", "part": "empty_mass", "seed": seed("s09", "P13.3"),
             "value": right("s09", "P13.3", "empty_mass"), "unit": "kg"}]}))
    expected["s09"] = {**none, ("P13.3", "empty_mass"): 1, ("E13.2.2", "speed"): 1}
    (folder / "x99.ipynb").write_text(notebooks["s01"])  # not on the roster: never run
    for s in STUDENTS:
        expected.setdefault(s, none)
    students = {s: grade.Student(s, f"Student {s}") for s in STUDENTS}
    paths = sorted(p for p in folder.rglob("*") if p.is_file())
    book = grade.grade_class(paths, course=COURSE, students=students, key=KEY,
                             book_version="1.0.0", limits=LIMITS, jobs=3)
    out = tmp_path_factory.mktemp("grades")
    grade.write_outputs(book, out)
    yield folder, out, expected, outside, listener
    listener.close()


def summary_of(folder, out):
    return {Path(row["file"]).relative_to(folder).as_posix(): row
            for row in rows(out / "summary.csv")}


def test_the_gradebook_cell_by_cell(graded):
    _, out, expected, *_ = graded
    assert_gradebook(out / "gradebook.csv", expected, STUDENTS)


def test_every_notebook_is_in_the_summary_with_its_reason(graded):
    folder, out, *_ = graded
    summary = summary_of(folder, out)
    assert len(summary) == len([p for p in folder.rglob("*") if p.is_file()])
    assert {n: r["status"] for n, r in summary.items() if r["status"] == "refused"} == {
        "s08.ipynb": "refused", "x99.ipynb": "refused"}
    assert "not JSON" in summary["s08.ipynb"]["detail"]
    assert "not on the roster" in summary["x99.ipynb"]["detail"]
    assert summary["s01.ipynb"]["detail"].startswith("4 cell(s) run, 3 check() call(s) recorded")
    assert "cell 2 raised NameError" in summary["s02.ipynb"]["detail"]
    assert "stopped: it ran out of time (the limit is 6 s)" in summary["s03.ipynb"]["detail"]
    assert "stopped: it printed more than 65,536 bytes" in summary["s05.ipynb"]["detail"]
    assert "cell 2 raised MemoryError" in summary["s06.ipynb"]["detail"]
    assert summary["s07.ipynb"]["detail"].endswith("; 1 answer(s) not graded")
    assert summary["s09/exercises_13_2.ipynb"]["student_id"] == "s09"
    assert "cell 3 raised GradedByInstructor" in summary["s07.ipynb"]["detail"]


def test_a_notebook_writes_only_inside_its_own_folder(graded):
    folder, out, _, outside, _ = graded
    detail = summary_of(folder, out)["s04.ipynb"]["detail"]
    if not landlock_abi():
        pytest.skip("this kernel has no Landlock: writes outside the folder are not refused")
    assert not outside.exists() and not (folder.parent / "up.txt").exists()
    assert "cell 2 raised PermissionError" in detail and "cell 3 raised PermissionError" in detail
    assert "cell 4 raised" not in detail  # inside its own folder it may write and read


def test_a_notebook_has_no_network(graded):
    folder, out, _, _, listener = graded
    if not unshare_works() and landlock_abi() < 4:
        pytest.skip("neither unshare -rn nor Landlock's TCP rules (kernel 6.7) work here")
    listener.setblocking(False)
    with pytest.raises(BlockingIOError):  # nothing ever connected
        listener.accept()
    assert "cell 2 raised" in summary_of(folder, out)["s10.ipynb"]["detail"]


def test_feedback_names_the_reason_and_repeats_nothing_the_notebook_wrote(graded):
    _, out, *_ = graded
    s02 = (out / "feedback" / "s02.txt").read_text()
    assert "s02.ipynb: cell 2 raised NameError" in s02
    assert "name_never_defined" not in s02
    s03 = (out / "feedback" / "s03.txt").read_text()
    assert "s03.ipynb: stopped, it ran out of time" in s03
    s07 = (out / "feedback" / "s07.txt").read_text()
    assert "the seed is not this student's" in s07


def test_recorded_calls_are_checked_before_they_count():
    # what a notebook's child might write: nothing of it is trusted
    run = grade_notebooks.NotebookRun(calls=(
        {"exercise": "P13.3", "answer": {"number": 2500.0}, "unit": "t"},
        {"exercise": "the key is abc", "answer": {"number": 1.0}},
        {"exercise": "E13.3.2", "answer": {"number": 1.0}},  # two parts: a dict is needed
        {"exercise": "E13.3.2", "answer": {"parts": {"isp": [300.0, None], "bogus": [1, None]}}},
        {"exercise": "E13.2.2", "answer": {"pair": [7.7, "km/s"]}, "seed": 12},
        {"exercise": "E13.2.2", "answer": {"parts": {"speed": ["fast", None]}}},
    ), cells=1, stopped="", errors=(), unconfined=())
    answers, problems = grade_notebooks.answers_of(run, exercises=EXERCISES)
    assert answers == [
        {"exercise": "P13.3", "part": "empty_mass", "value": 2500.0, "unit": "t"},
        {"exercise": "E13.3.2", "part": "isp", "value": 300.0, "unit": None},
        {"exercise": "E13.2.2", "part": "speed", "value": 7.7, "unit": "km/s", "seed": 12}]
    assert problems == [
        "check() call 2: not an exercise of the book",
        "check() call 3 (E13.3.2): not an answer check() takes",
        "check() call 4 (E13.3.2): a part that is not a number of isp, burn_time",
        "check() call 6 (E13.2.2): a part that is not a number of speed"]
    assert not any("abc" in p for p in problems)


@pytest.mark.parametrize("field", ["time", "memory", "output", "file_size", "processes"])
def test_limits_must_be_positive(field):
    with pytest.raises(ValueError, match=f"{field} must be a positive finite number, got 0"):
        grade_notebooks.Limits(**{field: 0})


def test_a_file_that_is_not_a_notebook(tmp_path):
    (tmp_path / "a.ipynb").write_text(json.dumps({"cells": []}))
    with pytest.raises(ValueError, match="not a Jupyter notebook"):
        grade_notebooks.code_cells(tmp_path / "a.ipynb")
