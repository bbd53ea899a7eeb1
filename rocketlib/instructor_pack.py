"""The instructor pack of a course: answer key, variant sheets and grading notes (issue 18).

For the instructor who sets the assessed exercises of a ``course.toml`` on paper, or grades
them by hand: with the course key, each student's seed of each exercise is
:func:`~rocketlib.exercises.seed_for` of the key, the student's id and the exercise id (the
same seed the book draws the student's numbers from and :mod:`rocketlib.grade` grades
against), and this module writes

* :func:`answer_key`: a row per student and part, with the seed, the student's exact answer
  (the library's solution of their variant, in the part's SI unit) and the range
  :func:`~rocketlib.exercises.check` accepts;
* :func:`variant_sheets_html`: each student's statements from a new page (one page for a
  short course), to print
  (``make instructor-pack`` prints it to PDF with headless Chromium, tools/instructor_pack.py);
* :func:`grading_notes_html`: the grading notes and usual misconceptions of each assessed
  exercise (:attr:`~rocketlib.exercises.Exercise.grading_notes`), which no student page shows.

The pack covers the course's assessed exercises, in the course file's order: a course file
names at least one (:class:`~rocketlib.grade.Course` refuses one that names none), and the
practice exercises need no key, as every reader can check them in the book.

Everything here is a pure function of the course, the roster and the key; the command line
that reads them and writes the files is tools/instructor_pack.py.
"""

from __future__ import annotations

import csv
import html
from collections.abc import Mapping
from dataclasses import dataclass

from rocketlib.exercises import EXERCISES, seed_for
from rocketlib.exercises.registry import solution
from rocketlib.grade import Course, Student

__all__ = ["KEY_COLUMNS", "KeyRow", "accepted_range", "answer_key", "grading_notes_html",
           "variant_sheets_html", "write_answer_key"]


@dataclass(frozen=True)
class KeyRow:
    """One line of the answer key: one part of one exercise for one student.

    Attributes
    ----------
    student_id, name : str
        The student, as the roster has them.
    exercise : str
        The exercise id, e.g. ``"P13.3"``.
    part : str
        The part's name (the key of a dict answer), e.g. ``"empty_mass"``.
    quantity : str
        What the part is, in words.
    seed : int
        The student's seed of the exercise, in [0, 2**64).
    answer : float
        The student's exact answer, in ``unit``.
    unit : str
        The part's SI unit, ``""`` for a pure number.
    accepted_low, accepted_high : float
        The range of answers :func:`~rocketlib.exercises.check` marks right, in ``unit``.
    tolerance : str
        That range in words, e.g. ``"within 1 %"`` or ``"exactly"``.
    """

    student_id: str
    name: str
    exercise: str
    part: str
    quantity: str
    seed: int
    answer: float
    unit: str
    accepted_low: float
    accepted_high: float
    tolerance: str


KEY_COLUMNS = ("student_id", "name", "exercise", "part", "quantity", "seed", "answer", "unit",
               "accepted_low", "accepted_high", "tolerance")
"""The columns of ``answer-key.csv``, the fields of :class:`KeyRow` in order."""


def accepted_range(part, answer):
    """The answers within a part's tolerance of ``answer``, as the checker judges them.

    Parameters
    ----------
    part : Part
        The exercise part, with its tolerance.
    answer : float
        The right answer, in the part's SI unit.

    Returns
    -------
    (float, float)
        The lowest and highest accepted answer (both ``answer`` for a whole number).

    Examples
    --------
    >>> from rocketlib.exercises import Part
    >>> accepted_range(Part("m", "mass", "kg", rel_tol=0.01), 2000.0)
    (1980.0, 2020.0)
    """
    if part.integer:
        return answer, answer
    tolerance = part.abs_tol if part.abs_tol else part.rel_tol * abs(answer)
    return answer - tolerance, answer + tolerance


def answer_key(*, course: Course, students: Mapping[str, Student], key: str):
    """Every student's answer to every part of the course's assessed exercises.

    Parameters
    ----------
    course : Course
        The course; its :attr:`~rocketlib.grade.Course.assessed` exercises are keyed.
    students : Mapping[str, Student]
        The roster, from :func:`rocketlib.grade.read_roster`.
    key : str
        The course key.

    Returns
    -------
    tuple of KeyRow
        Student by student in the roster's order, then exercise by exercise in the course's
        order, then part by part.

    Raises
    ------
    ValueError
        For an empty roster or key.
    """
    if not students:
        raise ValueError("students must hold at least one student (the roster is empty)")
    rows = []
    for student in students.values():
        for exercise_id in course.assessed:
            seed = seed_for(course_key=key, student_id=student.student_id,
                            exercise_id=exercise_id)
            answers = solution(exercise_id, seed)
            for part in EXERCISES[exercise_id].parts:
                low, high = accepted_range(part, answers[part.name])
                rows.append(KeyRow(student.student_id, student.name, exercise_id, part.name,
                                   part.quantity, seed, answers[part.name], part.unit, low,
                                   high, part.tolerance_text))
    return tuple(rows)


def write_answer_key(rows, path):
    """Write the rows of :func:`answer_key` as a CSV with :data:`KEY_COLUMNS`.

    Numbers are written with every digit (``repr``), so the file holds the exact answers.
    """
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(KEY_COLUMNS)
        for row in rows:
            values = (getattr(row, column) for column in KEY_COLUMNS)
            writer.writerow([repr(v) if isinstance(v, float) else v for v in values])


STYLE = """
@page { size: A4; margin: 18mm 18mm 20mm; }
body { font: 10.5pt/1.4 "DejaVu Serif", Georgia, serif; color: #000; margin: 0; }
h1 { font-size: 14pt; margin: 0 0 2pt; }
h2 { font-size: 11pt; margin: 12pt 0 2pt; }
header { border-bottom: 1pt solid #000; padding-bottom: 6pt; margin-bottom: 4pt; }
header p { margin: 0; }
.sheet { break-after: page; }
.sheet:last-child { break-after: auto; }
.exercise { break-inside: avoid; }
.statement { margin: 3pt 0; }
.parts { margin: 3pt 0 0; padding-left: 0; list-style: none; }
.parts.many { columns: 2; column-gap: 2em; }
.parts.many .blank { min-width: 6em; }
.parts li { margin: 0 0 6pt; break-inside: avoid; }
.blank { display: inline-block; min-width: 10em; border-bottom: 0.6pt solid #000; }
.label { color: #333; font-style: italic; }
.who { float: right; margin-left: 1em; font-weight: normal; font-size: 9pt; color: #333; }
.misconceptions li { margin: 2pt 0; }
"""


def _paragraphs(text):
    """Plain text (an exercise's statement) as escaped HTML paragraphs, one per blank line."""
    return "".join(f'<p class="statement">{html.escape(p.strip())}</p>'
                   for p in text.split("\n\n") if p.strip())


def _unit_text(part):
    return f" [{part.unit}]" if part.unit else (" (a whole number)" if part.integer
                                                 else " (a pure number)")


def _document(title, body):
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
            f"<title>{html.escape(title)}</title><style>{STYLE}</style></head>"
            f"<body>{body}</body></html>\n")


def variant_sheets_html(*, course: Course, students: Mapping[str, Student], key: str,
                        book_version: str) -> str:
    """The variant sheets: each student's statements on pages of their own, as an HTML document.

    Each sheet is headed by the course's name, the student's name and id and the book's
    version, and gives every assessed exercise's statement with the student's own numbers
    (:meth:`~rocketlib.exercises.Exercise.statement` of their seed), then a line for each
    part's answer, with its unit. Statements are plain text (the registry's rule), shown
    as they are, math in plain text; no answer, tolerance or grading note is on a sheet.

    Parameters
    ----------
    course : Course
        The course; its assessed exercises are set.
    students : Mapping[str, Student]
        The roster, in the order the sheets are printed.
    key : str
        The course key.
    book_version : str
        The version of the book the class uses, printed in each header.

    Returns
    -------
    str
        A complete HTML document; CSS ``break-after: page`` starts each student's sheet
        on a new page.
    """
    if not students:
        raise ValueError("students must hold at least one student (the roster is empty)")
    sheets = []
    for student in students.values():
        who = f"{student.name} ({student.student_id})" if student.name else student.student_id
        items = []
        for exercise_id in course.assessed:
            ex = EXERCISES[exercise_id]
            seed = seed_for(course_key=key, student_id=student.student_id,
                            exercise_id=exercise_id)
            parts = "".join(f'<li>{html.escape(p.quantity)}{html.escape(_unit_text(p))}: '
                            f'<span class="blank"></span></li>' for p in ex.parts)
            many = " many" if len(ex.parts) > 3 else ""
            # the student's id beside each exercise: a sheet of several pages stays theirs
            items.append(f'<section class="exercise"><h2><span class="who">'
                         f"{html.escape(student.student_id)}</span>{html.escape(ex.id)}: "
                         f"{html.escape(ex.title)}</h2>"
                         f"{_paragraphs(ex.statement(seed))}"
                         f'<ul class="parts{many}">{parts}</ul></section>')
        sheets.append(f'<article class="sheet"><header><h1>{html.escape(course.name)}</h1>'
                      f"<p><strong>{html.escape(who)}</strong></p>"
                      f'<p class="label">Rocket Vehicle Dynamics, book version '
                      f"{html.escape(book_version)}: your own numbers; answer in the units "
                      f"shown.</p></header>{''.join(items)}</article>")
    return _document(f"{course.name}: variant sheets", "".join(sheets))


def grading_notes_html(*, course: Course, book_version: str) -> str:
    """The grading notes of the course's assessed exercises, as an HTML document.

    For each exercise, in the course's order: its id, title and labels, the book's own
    statement (each student's numbers are on their sheet and in the answer key), the
    parts with their tolerances, its grading notes and its usual misconceptions. For
    the instructor only: it names no student and no student's answer.

    Parameters
    ----------
    course : Course
        The course.
    book_version : str
        The book's version, printed in the header.

    Returns
    -------
    str
        A complete HTML document.
    """
    items = []
    for exercise_id in course.assessed:
        ex = EXERCISES[exercise_id]
        parts = "".join(f"<li><code>{html.escape(p.name)}</code>: {html.escape(p.quantity)}"
                        f"{html.escape(_unit_text(p))}, accepted {html.escape(p.tolerance_text)}"
                        f"</li>" for p in ex.parts)
        varies = ("Each student's numbers differ (see the answer key)." if ex.parameters
                  else "The same for every student.")
        wrong = "".join(f"<li>{html.escape(m)}</li>" for m in ex.misconceptions)
        items.append(
            f'<section class="exercise"><h2>{html.escape(ex.id)}: {html.escape(ex.heading)}</h2>'
            f"{_paragraphs(ex.question)}"
            f'<p class="label">The book\'s numbers. {varies}</p>'
            f'<ul class="parts">{parts}</ul>'
            f"<p><strong>Grading.</strong> {html.escape(ex.grading_notes)}</p>"
            f'<p><strong>Usual misconceptions.</strong></p><ul class="misconceptions">{wrong}'
            f"</ul></section>")
    header = (f"<header><h1>{html.escape(course.name)}: grading notes</h1>"
              f'<p class="label">Rocket Vehicle Dynamics, book version '
              f"{html.escape(book_version)}. For the instructor; not for the students.</p>"
              f"</header>")
    return _document(f"{course.name}: grading notes", header + "".join(items))
