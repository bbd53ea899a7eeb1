"""What the grader's tests read back (tests/unit/test_grade.py, test_grade_notebooks.py)."""

import csv


def rows(path):
    """The rows of a CSV the grader wrote, as dicts."""
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def assert_gradebook(path, expected, students):
    """gradebook.csv holds ``students``, and for each ``expected`` student every point of
    ``{(exercise, part): point}`` and their total; the table, for more checks."""
    table = {row["student_id"]: row for row in rows(path)}
    assert sorted(table) == students
    for student, points in expected.items():
        for (exercise, part), point in points.items():
            assert table[student][f"{exercise}/{part}"] == str(point), (student, exercise, part)
        assert table[student]["total"] == str(sum(points.values())), student
    return table
