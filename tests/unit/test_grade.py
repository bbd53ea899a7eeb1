"""The grader (rocketlib.grade): a synthetic class of 30 graded cell by cell.

The class is built here so that the grade of every cell is known from how its answer was
made: the reference answer of the student's own variant (right), that answer times 1.5
(wrong), no answer, another student's seed, and the files that must be refused. The
expected gradebook is written from those rules, not from the grader's output.
"""

import json
import math

import pytest
from gradebook import assert_gradebook, rows

from rocketlib import grade
from rocketlib.exercises import check, seed_for
from rocketlib.exercises.registry import solution

KEY = "test course key"
VERSION = "1.0.0"
ASSESSED = ("P13.3", "E13.3.2", "E13.2.2")
UNITS = {"empty_mass": "kg", "isp": "s", "burn_time": "s", "speed": "m/s"}
COURSE = grade.Course(name="AE 4301 test", assessed=ASSESSED)
STUDENTS = [f"s{n:02d}" for n in range(1, 31)]


def seed(student, exercise):
    return seed_for(course_key=KEY, student_id=student, exercise_id=exercise)


def answer(student, exercise, part, factor=1.0, *, seed_of=None):
    value = solution(exercise, seed(seed_of or student, exercise))[part] * factor
    return {"exercise": exercise, "part": part, "seed": seed(seed_of or student, exercise),
            "value": value, "unit": UNITS[part], "time": "2027-03-01T10:00:00Z"}


def every_part(student, factor=1.0, **kwargs):
    return [answer(student, e, p, factor, **kwargs)
            for e, parts in (("P13.3", ["empty_mass"]), ("E13.3.2", ["isp", "burn_time"]),
                             ("E13.2.2", ["speed"]))
            for p in parts]


def answer_file(student, answers, version=VERSION):
    return {"format": grade.FORMAT, "student_id": student, "book_version": version,
            "answers": answers}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The class's files written, graded, and the outputs written; with the expected points."""
    folder = tmp_path_factory.mktemp("submissions")
    files, expected = {}, {}
    full = dict.fromkeys(COURSE.columns, 1)
    none = dict.fromkeys(COURSE.columns, 0)
    for s in STUDENTS[:10]:  # right throughout
        files[s] = answer_file(s, every_part(s))
        expected[s] = full
    for s in STUDENTS[10:15]:  # partly right: P13.3 and the Isp right, the burn time wrong
        files[s] = answer_file(s, [answer(s, "P13.3", "empty_mass"),
                                   answer(s, "E13.3.2", "isp"),
                                   answer(s, "E13.3.2", "burn_time", 1.5)])
        expected[s] = {**none, ("P13.3", "empty_mass"): 1, ("E13.3.2", "isp"): 1}
    for s in STUDENTS[15:18]:  # an empty answer file
        files[s] = answer_file(s, [])
        expected[s] = none
    for s in STUDENTS[18:20]:  # every answer wrong
        files[s] = answer_file(s, every_part(s, 1.5))
        expected[s] = none
    # s21 hands in s01's right answers, s01's seeds and all: nothing of it is graded, except
    # E13.2.2, which has no variant (one seed per student still: refused too)
    files["s21"] = answer_file("s21", every_part("s21", seed_of="s01"))
    expected["s21"] = none
    # s22: a second answer to a part, later, replaces the first
    files["s22"] = answer_file("s22", [answer("s22", "P13.3", "empty_mass", 1.5),
                                       {**answer("s22", "P13.3", "empty_mass"),
                                        "time": "2027-03-01T11:00:00Z"}])
    expected["s22"] = {**none, ("P13.3", "empty_mass"): 1}
    # s23 answers in other units (t for kg): checked as the page would
    files["s23"] = answer_file("s23", [{**answer("s23", "P13.3", "empty_mass"),
                                        "value": solution("P13.3", seed("s23", "P13.3"))
                                        ["empty_mass"] / 1e3, "unit": "t"}])
    expected["s23"] = {**none, ("P13.3", "empty_mass"): 1}
    for name, data in files.items():
        (folder / f"{name}.json").write_text(json.dumps(data))
    # files to refuse: s24 twice (the second file by name refused), s25 of another book
    # version, a stranger, malformed JSON, JSON that is not an answer file
    (folder / "s24-a.json").write_text(json.dumps(answer_file("s24", every_part("s24"))))
    (folder / "s24-b.json").write_text(json.dumps(answer_file("s24", [])))
    expected["s24"] = full
    (folder / "s25.json").write_text(json.dumps(answer_file("s25", every_part("s25"), "0.9")))
    (folder / "x99.json").write_text(json.dumps(answer_file("x99", every_part("x99"))))
    (folder / "broken.json").write_text('{"format": "rocketlib-answers/1", "student_id": ')
    (folder / "other.json").write_text(json.dumps({"cells": []}))
    for s in STUDENTS:  # s25 to s30: nothing graded
        expected.setdefault(s, none)
    students = {s: grade.Student(s, f"Student {s}", f"SIS{s}", "A") for s in STUDENTS}
    book = grade.grade_class(sorted(folder.glob("*.json")), course=COURSE, students=students,
                             key=KEY, book_version=VERSION)
    out = tmp_path_factory.mktemp("grades")
    grade.write_outputs(book, out)
    return folder, book, out, expected


def test_the_gradebook_cell_by_cell(graded):
    _, _, out, expected = graded
    table = assert_gradebook(out / "gradebook.csv", expected, STUDENTS)
    assert {row["max"] for row in table.values()} == {"4"}


def test_every_file_is_in_the_summary_with_its_fate(graded):
    folder, _, out, _ = graded
    summary = {row["file"].rsplit("/", 1)[-1]: row for row in rows(out / "summary.csv")}
    assert sorted(summary) == sorted(p.name for p in folder.glob("*.json"))
    refused = {name: row["detail"] for name, row in summary.items() if row["status"] == "refused"}
    assert sorted(refused) == ["broken.json", "other.json", "s24-b.json", "s25.json", "x99.json"]
    assert "not JSON" in refused["broken.json"]
    assert "not an answer file" in refused["other.json"]
    assert "second file" in refused["s24-b.json"]
    assert "book version" in refused["s25.json"]
    assert "not on the roster" in refused["x99.json"]
    assert "4 answer(s) not graded" in summary["s21.json"]["detail"]


def test_feedback_says_why_and_never_the_number(graded):
    _, _, out, _ = graded
    s21 = (out / "feedback" / "s21.txt").read_text()
    assert "the seed is not this student's" in s21 and s21.startswith("AE 4301 test: 0 of 4")
    s11 = (out / "feedback" / "s11.txt").read_text()
    wrong = solution("E13.3.2", seed("s11", "E13.3.2"))["burn_time"]
    assert "E13.3.2/burn_time: Not yet" in s11 and f"{wrong:.0f}" not in s11
    assert "no answer file" in (out / "feedback" / "s30.txt").read_text()


def test_canvas_and_gradescope_files(graded):
    _, _, out, expected = graded
    canvas = rows(out / "canvas.csv")
    assert list(canvas[0]) == ["Student", "ID", "SIS User ID", "Section", "AE 4301 test (4)"]
    assert canvas[0]["Student"] == "Points Possible" and canvas[0]["AE 4301 test (4)"] == "4"
    by_sis = {row["SIS User ID"]: row["AE 4301 test (4)"] for row in canvas[1:]}
    assert by_sis == {f"SIS{s}": str(sum(expected[s].values())) for s in STUDENTS}
    result = json.loads((out / "gradescope" / "s11.json").read_text())
    assert result["score"] == 2 and len(result["tests"]) == 4
    assert {t["name"]: t["score"] for t in result["tests"]}["E13.3.2/isp"] == 1


def test_answers_of_any_shape_are_refused_never_fatal():
    odd = [{"exercise": ["P13.3"], "part": "empty_mass"},
           {"exercise": "P13.3", "part": {"empty_mass": 1}},
           {**answer("s01", "P13.3", "empty_mass"), "unit": ["kg"]},
           {**answer("s01", "P13.3", "empty_mass"), "value": "2500"},
           {**answer("s01", "P13.3", "empty_mass"), "unit": "furlong"},
           {**answer("s01", "E13.3.2", "isp"), "exercise": "P13.1"}]
    assert [grade._problem(a, "s01", COURSE, KEY) for a in odd] == [
        "an answer to no exercise of the book", "P13.3: a part it does not have",
        "P13.3/empty_mass: a unit check() does not know",
        "P13.3/empty_mass: the value must be a finite number",
        "P13.3/empty_mass: a unit check() does not know",
        "P13.1 is not an assessed exercise"]
    assert grade._problem(answer("s01", "P13.3", "empty_mass"), "s01", COURSE, KEY) is None


def test_the_command_line(tmp_path, monkeypatch, capsys):
    (tmp_path / "course.toml").write_text(
        '[course]\nname = "AE 4301 test"\nassessed = ["P13.3"]\nkey_env = "TEST_COURSE_KEY"\n')
    (tmp_path / "roster.csv").write_text("student_id,name\ns01,Ada\ns02,Bo\n")
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "s01.json").write_text(json.dumps(
        answer_file("s01", [answer("s01", "P13.3", "empty_mass")])))
    monkeypatch.setenv("TEST_COURSE_KEY", KEY)
    assert grade.main(["--course", str(tmp_path / "course.toml"), "--roster",
                       str(tmp_path / "roster.csv"), "--book-version", VERSION,
                       str(tmp_path / "in"), "-o", str(tmp_path / "out")]) == 0
    assert "1 file(s): 1 graded, 0 refused" in capsys.readouterr().out
    table = {r["student_id"]: r["total"] for r in rows(tmp_path / "out" / "gradebook.csv")}
    assert table == {"s01": "1", "s02": "0"}


def test_the_command_line_without_a_key(tmp_path, monkeypatch, capsys):
    (tmp_path / "course.toml").write_text('[course]\nassessed = ["P13.3"]\n')
    (tmp_path / "roster.csv").write_text("student_id,name\ns01,Ada\n")
    monkeypatch.delenv(grade.KEY_ENV, raising=False)
    with pytest.raises(SystemExit) as stop:
        grade.main(["--course", str(tmp_path / "course.toml"), "--roster",
                    str(tmp_path / "roster.csv"), str(tmp_path)])
    assert stop.value.code == 2
    assert f"no course key: set {grade.KEY_ENV}" in capsys.readouterr().err


def test_help_shows_examples(capsys):
    with pytest.raises(SystemExit):
        grade.main(["--help"])
    out = capsys.readouterr().out
    assert "python -m rocketlib.grade --course course.toml" in out
    assert "s1234567/exercises_13_4.ipynb" in out and "make gradescope" in out


def test_folders_give_their_answer_files_and_notebooks_not_checkpoints(tmp_path):
    for name in ("s01.json", "s02.ipynb", "s03/exercises_13_4.ipynb", "notes.txt",
                 "s02/.ipynb_checkpoints/s02-checkpoint.ipynb"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("{}")
    found = [p.relative_to(tmp_path).as_posix() for p in grade._inputs([tmp_path])]
    assert found == ["s01.json", "s02.ipynb", "s03/exercises_13_4.ipynb"]


@pytest.mark.parametrize("bad, message", [
    ({"assessed": ()}, "assessed must name exercises"),
    ({"assessed": ("E99.1",)}, "unknown ['E99.1']"),
])
def test_a_bad_course_is_refused(bad, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        grade.Course(name="x", **bad)


def test_a_bad_roster_is_refused(tmp_path):
    (tmp_path / "roster.csv").write_text("student_id,name\ns01,Ada\ns01,Bo\n")
    with pytest.raises(ValueError, match="roster line 3: student_id must be set and unique"):
        grade.read_roster(tmp_path / "roster.csv")


def test_a_key_file_inside_the_repository_is_refused(tmp_path):
    inside = grade.Course(name="x", assessed=("P13.3",),
                          key_file=grade.Path(grade.__file__).resolve().parents[1] / "key.txt")
    with pytest.raises(ValueError, match="key_file must lie outside the repository"):
        inside.key()
    (tmp_path / "key.txt").write_text(KEY + "\n")
    assert grade.Course(name="x", assessed=("P13.3",), key_file=tmp_path / "key.txt").key() == KEY


def test_an_open_design_is_graded_by_its_requirement(tmp_path):
    # E13.6.5: the answer is the vehicle (a JSON list of stages), worth one point when it
    # meets the student's own variant. s01's design is sized by hand for s01's numbers (two
    # similar stages at 450 s, eps 0.10, Eq. 13.59 inverted); s02 hands in the same vehicle
    # with 40 % less propellant in each stage, s03 a number instead of a design.
    from rocketlib.exercises import variant

    course = grade.Course(name="design test", assessed=("E13.6.5",))
    g0 = 9.81

    def design_for(student):
        v = variant("E13.6.5", seed(student, "E13.6.5")).values
        n = math.exp(v["delta_v_kms"] * 1e3 * 1.001 / (2 * 450 * g0))
        lam = (1 - 0.10 * n) / (n - 1)
        top = v["payload_mass"] / lam
        bottom = (v["payload_mass"] + top) / lam
        return [{"isp": 450, "propellant_mass": 0.9 * m, "empty_mass": 0.1 * m}
                for m in (bottom, top)]

    def one(student, value):
        return {"exercise": "E13.6.5", "part": "stages", "seed": seed(student, "E13.6.5"),
                "value": value, "time": "2027-03-01T10:00:00Z"}

    weak = [{**s, "propellant_mass": 0.6 * s["propellant_mass"]} for s in design_for("s02")]
    for student, value in (("s01", design_for("s01")), ("s02", weak), ("s03", 1.0)):
        (tmp_path / f"{student}.json").write_text(
            json.dumps(answer_file(student, [one(student, value)])))
    students = {s: grade.Student(s, f"Student {s}") for s in ("s01", "s02", "s03")}
    book = grade.grade_class(sorted(tmp_path.glob("*.json")), course=course,
                             students=students, key=KEY, book_version=VERSION)
    assert {s: book.total(s) for s in students} == {"s01": 1, "s02": 0, "s03": 0}
    assert book.feedback["s01"] == [
        "E13.6.5/stages: " + check("E13.6.5", design_for("s01"),
                                   seed=seed("s01", "E13.6.5")).parts[0].message]
    assert book.feedback["s01"][0].startswith("E13.6.5/stages: Correct: it meets every")
    assert "short of" in book.feedback["s02"][0]
    assert "must be a list of stages" in book.feedback["s03"][-1]
    assert grade.Course(name="x", assessed=("E13.6.5",)).columns == (("E13.6.5", "stages"),)
