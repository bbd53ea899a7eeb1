"""The instructor pack (rocketlib.instructor_pack): the answer key of a small class, by hand.

The expectations are made here, not read off the pack: each seed with hashlib (the scheme
of seed_for written out again, as tests/unit/test_variants.py does), each answer the
library's solution of that student's variant (solution(id, seed), the number check()
grades against), each accepted range the part's stated tolerance applied by hand, and
the ends of that range are judged by check() itself.
"""

import csv
import hashlib
import html

import pytest

from rocketlib.exercises import EXERCISES, check
from rocketlib.exercises.registry import solution
from rocketlib.grade import Course, Student
from rocketlib.instructor_pack import (
    answer_key,
    grading_notes_html,
    variant_sheets_html,
    write_answer_key,
)

KEY = "pack test key"
COURSE = Course(name="AE 4301 pack test", assessed=("P13.3", "E13.3.2", "E13.2.2"))
STUDENTS = {"s01": Student("s01", "Ada Lovelace"), "s02": Student("s02", "Kono, Hiro"),
            "s03": Student("s03", "")}
# (part, quantity, unit, relative tolerance) of each exercise, from its statement's parts
PARTS = {
    "P13.3": [("empty_mass", "empty mass of the tug", "kg", 0.01)],
    "E13.3.2": [("isp", "specific impulse", "s", 0.005), ("burn_time", "burn time", "s", 0.005)],
    "E13.2.2": [("speed", "speed with dgamma/dt = 0", "m/s", 0.005)],
}


def seed_by_hand(student_id, exercise_id):
    def prefixed(text):
        data = text.encode("utf-8")
        return len(data).to_bytes(4, "big") + data

    message = prefixed(KEY) + prefixed(student_id) + prefixed(exercise_id)
    return int.from_bytes(hashlib.sha256(message).digest()[:8], "big")


def test_the_answer_key_of_a_small_class(tmp_path):
    path = tmp_path / "answer-key.csv"
    write_answer_key(answer_key(course=COURSE, students=STUDENTS, key=KEY), path)
    with open(path, newline="", encoding="utf-8") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = list(reader)
    assert header == ["student_id", "name", "exercise", "part", "quantity", "seed", "answer",
                      "unit", "accepted_low", "accepted_high", "tolerance"]
    expected = [(student.student_id, student.name, exercise, part, quantity, unit, rel)
                for student in STUDENTS.values() for exercise in COURSE.assessed
                for part, quantity, unit, rel in PARTS[exercise]]
    assert len(rows) == len(expected) == 12
    for row, (sid, name, exercise, part, quantity, unit, rel) in zip(rows, expected,
                                                                     strict=True):
        seed = seed_by_hand(sid, exercise)
        answer = solution(exercise, seed)[part]
        assert row[:6] == [sid, name, exercise, part, quantity, str(seed)]
        assert float(row[6]) == answer  # every digit: the exact answer
        assert row[7] == unit
        low, high = float(row[8]), float(row[9])
        assert (low, high) == pytest.approx((answer * (1 - rel), answer * (1 + rel)), rel=1e-12)
        assert row[10] == f"within {100 * rel:g} %"
        # check() agrees: just inside both ends is right, just outside is not
        for value, right in ((low * (1 + 1e-9), True), (high * (1 - 1e-9), True),
                             (low * (1 - 1e-6), False), (high * (1 + 1e-6), False)):
            assert check(exercise, {part: value}, seed=seed).parts[0].correct is right


def test_a_whole_number_is_accepted_exactly():
    course = Course(name="c", assessed=("E13.5.1",))
    (row,) = answer_key(course=course, students={"s01": STUDENTS["s01"]}, key=KEY)
    assert row.answer == solution("E13.5.1", seed_by_hand("s01", "E13.5.1"))["n_stages"]
    assert row.accepted_low == row.accepted_high == row.answer and row.unit == ""
    assert row.tolerance == "exactly"


def test_each_sheet_gives_a_students_own_statements_and_nothing_of_the_key():
    page = variant_sheets_html(course=COURSE, students=STUDENTS, key=KEY, book_version="9.9.9")
    sheets = page.split('<article class="sheet">')[1:]
    assert len(sheets) == len(STUDENTS)
    assert "break-after: page" in page
    for sheet, student in zip(sheets, STUDENTS.values(), strict=True):
        assert html.escape(student.student_id) in sheet and html.escape(student.name) in sheet
        assert html.escape(COURSE.name) in sheet and "9.9.9" in sheet
        for exercise in COURSE.assessed:
            statement = EXERCISES[exercise].statement(seed_by_hand(student.student_id, exercise))
            assert html.escape(statement) in sheet, (student, exercise)
            for part, value in solution(exercise, seed_by_hand(student.student_id,
                                                               exercise)).items():
                assert f"{value:.5g}" not in sheet, (student, exercise, part)
            assert html.escape(EXERCISES[exercise].grading_notes) not in sheet
    # the statements differ from student to student where the exercise has a variant
    assert sheets[0].count("<section") == len(COURSE.assessed)
    assert EXERCISES["P13.3"].statement(seed_by_hand("s02", "P13.3")) not in sheets[0]


def test_the_grading_notes_of_each_assessed_exercise_and_no_student():
    page = grading_notes_html(course=COURSE, book_version="9.9.9")
    for exercise in COURSE.assessed:
        ex = EXERCISES[exercise]
        assert html.escape(ex.grading_notes) in page
        assert all(html.escape(m) in page for m in ex.misconceptions)
    unassessed = EXERCISES["E13.4.1"]
    assert html.escape(unassessed.grading_notes) not in page
    assert "s01" not in page


def test_bad_inputs_say_what_is_wrong():
    with pytest.raises(ValueError, match="students must hold at least one student"):
        answer_key(course=COURSE, students={}, key=KEY)
    with pytest.raises(ValueError, match="students must hold at least one student"):
        variant_sheets_html(course=COURSE, students={}, key=KEY, book_version="1")
    with pytest.raises(ValueError, match="course_key must be a non-empty str, got ''"):
        answer_key(course=COURSE, students=STUDENTS, key="")
