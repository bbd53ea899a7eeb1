"""Grade a class's answer files: ``python -m rocketlib.grade`` (issue 18).

The instructor runs it, with the course key, on a folder of the answer files the students
downloaded from the book ("Download my answers"). Each student's numbers are their own
variant: the seed of an exercise is :func:`~rocketlib.exercises.seed_for` of the course
key, the student's id and the exercise id, so the grader recomputes every seed and grades
each answer against that student's variant with the same
:func:`~rocketlib.exercises.check` the book runs. A part is worth one point when it is
right within its tolerance, else none.

An answer file is JSON (:data:`FORMAT`)::

    {"format": "rocketlib-answers/1", "student_id": "s1234567", "book_version": "1.0.0",
     "answers": [{"exercise": "P13.3", "part": "empty_mass", "seed": 4914140339523778264,
                  "value": 2502.0, "unit": "kg", "time": "2027-03-01T10:15:00Z"}]}

A bad file never stops the run: malformed JSON, a wrong format, an unknown student, a
second file of a student, another book version, an answer with another student's seed or
for an exercise not assessed. Each is reported in ``summary.csv``, beside every file that
was read, so nothing handed in is lost.

The answer to an open design (E13.6.5, a ``"vehicle design"`` part) is the design itself:
its ``value`` is a list of stages, stage 1 first, with no ``unit``
(``[{"isp": 450, "propellant_mass": 30000.0, "empty_mass": 3400.0}, ...]``), and it is
worth one point when it meets every requirement of that student's variant.

Outputs, in the output folder: ``gradebook.csv`` (a row per student of the roster, a
column per part, the total), ``canvas.csv`` (Canvas's gradebook import: Student, ID, SIS
User ID, Section, the assignment), ``gradescope/<student_id>.json`` (Gradescope's
``results.json`` format), ``feedback/<student_id>.txt`` and ``summary.csv``.

Notebooks (``*.ipynb``, e.g. a downloaded ``exercises_13_4.ipynb`` with the student's
``check(...)`` calls filled in) are graded too. Whose a notebook is comes from where it lies,
never from its content: ``<student_id>.ipynb``, or any notebook in a folder named
``<student_id>`` (``--student``: every notebook is that student's). Each runs in its own
limited subprocess (:mod:`rocketlib.grade_notebooks`: time, memory, output, files, network),
which records only the arguments of its check() calls; this process grades them against the
student's variant, pooled with the student's answer file, the last answer to a part
counting. A notebook that runs out of time or memory, prints too much, raises, or is no
notebook at all is reported in ``summary.csv`` (and its reason, in the grader's own words,
in the student's feedback); the calls it made before it stopped are graded.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import tomllib
from collections.abc import Iterable, Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path
from types import MappingProxyType

from rocketlib.exercises import EXERCISES, UNITS, check, seed_for
from rocketlib.exercises.model import VEHICLE_DESIGN
from rocketlib.grade_notebooks import Limits, answers_of, code_cells, run_notebook

__all__ = ["FORMAT", "Course", "Gradebook", "grade_class", "main", "read_roster",
           "write_outputs"]

FORMAT = "rocketlib-answers/1"
"""The ``format`` field of an answer file this grader reads."""

KEY_ENV = "ROCKETLIB_COURSE_KEY"
"""The environment variable that holds the course key, unless ``course.toml`` names another."""


@dataclass(frozen=True)
class Course:
    """A course's grading setup, from its ``course.toml``.

    Attributes
    ----------
    name : str
        The course, e.g. ``"AE 4301, spring 2027"`` (the Canvas assignment is named after it).
    assessed : tuple of str
        The ids of the graded exercises, in the gradebook's order.
    key_env : str
        The environment variable holding the course key.
    key_file : Path or None
        A file holding the key instead; it must lie outside the repository.
    """

    name: str
    assessed: tuple[str, ...]
    key_env: str = KEY_ENV
    key_file: Path | None = None

    def __post_init__(self):
        unknown = [e for e in self.assessed if e not in EXERCISES]
        if not self.assessed or unknown:
            raise ValueError(f"assessed must name exercises of the book, got unknown "
                             f"{unknown or 'nothing'}; known: {', '.join(EXERCISES)}")

    @classmethod
    def from_toml(cls, path):
        """Read ``[course]`` of a TOML file: name, assessed, and key_env or key_file."""
        data = tomllib.loads(Path(path).read_text(encoding="utf-8")).get("course", {})
        key_file = data.get("key_file")
        return cls(name=str(data.get("name", "Rocket vehicle dynamics")),
                   assessed=tuple(data.get("assessed", ())),
                   key_env=str(data.get("key_env", KEY_ENV)),
                   key_file=Path(key_file).expanduser() if key_file else None)

    def key(self, environ=os.environ):
        """The course key: from ``key_file`` if set, else from the environment variable."""
        if self.key_file is not None:
            repository = Path(__file__).resolve().parents[1]
            if self.key_file.resolve().is_relative_to(repository):
                raise ValueError(f"key_file must lie outside the repository, got {self.key_file}")
            key = self.key_file.read_text(encoding="utf-8").strip()
        else:
            key = environ.get(self.key_env, "").strip()
        if not key:
            raise ValueError(f"no course key: set {self.key_env} or key_file in course.toml")
        return key

    @property
    def columns(self):
        """``(exercise id, part name)`` of every graded part, in order."""
        return tuple((e, p.name) for e in self.assessed for p in EXERCISES[e].parts)


@dataclass(frozen=True)
class Student:
    """One row of the roster."""

    student_id: str
    name: str
    sis_id: str = ""
    section: str = ""


def read_roster(path):
    """The roster: a CSV with columns ``student_id`` and ``name`` (``sis_id``, ``section``
    optional), one student a row.

    Raises
    ------
    ValueError
        For a missing column, an empty or repeated id.
    """
    with open(path, newline="", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    students = {}
    for number, row in enumerate(rows, start=2):
        if "student_id" not in row or "name" not in row:
            raise ValueError(f"the roster {path} needs columns student_id and name, "
                             f"got {sorted(row)}")
        sid = (row["student_id"] or "").strip()
        if not sid or sid in students:
            raise ValueError(f"roster line {number}: student_id must be set and unique, "
                             f"got {sid!r}")
        students[sid] = Student(sid, (row["name"] or "").strip(),
                                (row.get("sis_id") or "").strip(),
                                (row.get("section") or "").strip())
    return students


@dataclass(frozen=True)
class Gradebook:
    """The grades: points per student per part, the feedback and every file's fate.

    Attributes
    ----------
    course : Course
    students : Mapping[str, Student]
        The roster.
    points : Mapping
        Student id -> {(exercise, part): 0 or 1}, for each student whose file was graded.
    feedback : Mapping
        Student id -> the lines of their feedback.
    files : tuple
        (file, student id or "", "graded" or "refused", detail) of every file read.
    """

    course: Course
    students: Mapping[str, Student]
    points: Mapping
    feedback: Mapping
    files: tuple

    def total(self, student_id):
        return sum(self.points.get(student_id, {}).values())


def _is_design(exercise, part):
    """True for a part answered by a design (a JSON list of stages), not a number."""
    return any(p.name == part and p.kind == VEHICLE_DESIGN for p in EXERCISES[exercise].parts)


def _problem(answer, student_id, course, key):
    """Why one answer is not graded, or None; in words that repeat no text of the answer's
    but a known exercise id or part name (a notebook's answers come from untrusted code)."""
    exercise, part = answer.get("exercise"), answer.get("part")
    if not isinstance(exercise, str) or exercise not in EXERCISES:
        return "an answer to no exercise of the book"
    if exercise not in course.assessed:
        return f"{exercise} is not an assessed exercise"
    if not isinstance(part, str) or part not in EXERCISES[exercise].part_names:
        return f"{exercise}: a part it does not have"
    value = answer.get("value")
    if _is_design(exercise, part):
        if not isinstance(value, list):
            return f"{exercise}/{part}: the value must be a list of stages"
    elif (not isinstance(value, (int, float)) or isinstance(value, bool)
          or not math.isfinite(value)):
        return f"{exercise}/{part}: the value must be a finite number"
    unit = answer.get("unit")
    if unit is not None and (not isinstance(unit, str) or unit not in UNITS):
        return f"{exercise}/{part}: a unit check() does not know"
    if answer.get("seed") != seed_for(course_key=key, student_id=student_id, exercise_id=exercise):
        return f"{exercise}/{part}: the seed is not this student's (another student's numbers?)"
    return None


def _read(path):
    """(student id, answers) of an answer file; ValueError saying what is wrong."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ValueError(f"not JSON: {error}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValueError(f"not an answer file of the book (format must be {FORMAT!r})")
    if not isinstance(data.get("student_id"), str) or not isinstance(data.get("answers"), list):
        raise ValueError("an answer file needs a student_id (text) and a list of answers")
    return data["student_id"].strip(), data.get("book_version"), data["answers"]


def _notebook_student(path, students, student):
    """Whose notebook: ``student`` if given, else its name's or its folder's student id."""
    if student is not None:
        return student if student in students else None
    return next((c for c in (path.stem, path.parent.name) if c in students), None)


def _run_notebooks(paths, *, course, limits, jobs):
    """Path -> its NotebookRun, or why it did not run; ``jobs`` at a time."""

    def run(path):
        try:
            return run_notebook(code_cells(path), assessed=course.assessed, limits=limits)
        except (OSError, ValueError) as error:
            return str(error)

    with ThreadPoolExecutor(max_workers=jobs) as pool:  # each waits on its own subprocess
        return dict(zip(paths, pool.map(run, paths), strict=True))


def _grade(student_id, answers, course, key):
    """(points, feedback lines, problems) of one student's valid answers, the last one of
    each part counting."""
    latest = {(a["exercise"], a["part"]): a for a in answers}
    points, lines, problems = {}, [], []
    for exercise in course.assessed:
        given = {part: a["value"] if _is_design(e, part)
                 else (float(a["value"]), a.get("unit") or None)
                 for (e, part), a in latest.items() if e == exercise}
        seed = seed_for(course_key=key, student_id=student_id, exercise_id=exercise)
        verdicts = {}
        if given:
            try:
                verdicts = {p.part: p for p in check(exercise, given, seed=seed).parts}
            except ValueError as error:
                problems.append(f"{exercise}: {error}")
        for part in EXERCISES[exercise].parts:
            verdict = verdicts.get(part.name)
            points[(exercise, part.name)] = int(bool(verdict and verdict.correct))
            lines.append(f"{exercise}/{part.name}: "
                         + (verdict.message if verdict else "no answer"))
    return points, lines, problems


def grade_class(paths: Iterable, *, course: Course, students: Mapping[str, Student], key: str,
                book_version: str, limits: Limits | None = None,
                student: str | None = None, jobs: int = 1) -> Gradebook:
    """Grade every answer file and notebook of ``paths``; a bad one is reported, never fatal.

    A student's answers are pooled from their answer file (one) and their notebooks (any
    number, e.g. one per exercise page): the answer file's by time, then each notebook's
    check() calls in the order they ran, notebooks in the order of their paths; of several
    answers to a part, the last counts. A notebook's check() call without a seed is graded
    against the student's own variant; one with another seed is refused, as in a file.

    Parameters
    ----------
    paths : iterable of path
        The answer files (``*.json``) and notebooks (``*.ipynb``).
    course : Course
        The assessed exercises.
    students : mapping
        The roster, from :func:`read_roster`.
    key : str
        The course key.
    book_version : str
        The version of the book the class used; an answer file of another version is
        refused (a notebook states none).
    limits : Limits, optional
        The limits of each notebook's run (:mod:`rocketlib.grade_notebooks`); default
        ``Limits()``.
    student : str, optional
        Every notebook is this student's, whatever its name (one student's submission, as
        Gradescope hands it in); default: a notebook ``<student_id>.ipynb``, or any
        notebook in a folder named ``<student_id>``.
    jobs : int
        How many notebooks run at a time (each within ``limits``: mind the memory).

    Returns
    -------
    Gradebook

    Examples
    --------
    >>> course = Course(name="demo", assessed=("P13.3",))
    >>> book = grade_class([], course=course, students={}, key="k", book_version="1.0.0")
    >>> book.files
    ()
    """
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs must be a whole number >= 1, got {jobs!r}")
    paths = sorted(Path(p) for p in paths)
    runs = _run_notebooks([p for p in paths if p.suffix == ".ipynb"
                           and _notebook_student(p, students, student) is not None],
                          course=course, limits=limits or Limits(), jobs=jobs)
    files, seen = [], {}
    answers_of_file = {}  # student id -> {"json": [...], "notebooks": [...]}
    problems_of, notes_of = {}, {}
    for path in paths:
        if path.suffix == ".ipynb":
            student_id = _notebook_student(path, students, student)
            if student_id is None:
                files.append((str(path), "", "refused", "not on the roster (name it "
                              "<student_id>.ipynb, or put it in a folder <student_id>/)"))
                continue
            run = runs[path]
            if isinstance(run, str):
                files.append((str(path), student_id, "refused", run))
                continue
            own, problems = answers_of(run, exercises=EXERCISES)
            for answer in own:  # no seed: the student's own variant
                answer.setdefault("seed", seed_for(course_key=key, student_id=student_id,
                                                   exercise_id=answer["exercise"]))
            detail, notes = run.report(path.name)
            kind = "notebooks"
        else:
            try:
                student_id, version, own = _read(path)
            except (OSError, ValueError) as error:
                files.append((str(path), "", "refused", str(error)))
                continue
            if student_id not in students:
                files.append((str(path), student_id, "refused", "not on the roster"))
                continue
            if student_id in seen:
                files.append((str(path), student_id, "refused",
                              f"a second file of this student (graded: {seen[student_id]})"))
                continue
            if version != book_version:
                files.append((str(path), student_id, "refused",
                              f"book version {version!r}, not {book_version!r}"))
                continue
            seen[student_id] = str(path)
            own = sorted(own, key=lambda a: str(a.get("time", "")) if isinstance(a, dict)
                         else "")
            detail, notes, problems, kind = "", [], [], "json"
        valid = []
        for answer in own:
            reason = (_problem(answer, student_id, course, key) if isinstance(answer, dict)
                      else "not an answer")
            if reason:
                problems.append(reason)
            else:
                valid.append(answer)
        pooled = answers_of_file.setdefault(student_id, {"json": [], "notebooks": []})
        pooled[kind].extend(valid)
        problems_of.setdefault(student_id, []).extend(problems)
        notes_of.setdefault(student_id, []).extend(notes)
        count = f"{len(problems)} answer(s) not graded" if problems else ""
        files.append((str(path), student_id, "graded",
                      "; ".join(d for d in (detail, count) if d)))
    points_of, feedback_of = {}, {}
    for student_id, pooled in answers_of_file.items():
        points, lines, problems = _grade(student_id, pooled["json"] + pooled["notebooks"],
                                         course, key)
        points_of[student_id] = points
        feedback_of[student_id] = (lines + notes_of[student_id]
                                   + [f"not graded: {p}" for p in problems_of[student_id]
                                      + problems])
    return Gradebook(course=course, students=MappingProxyType(dict(students)),
                     points=MappingProxyType(points_of), feedback=MappingProxyType(feedback_of),
                     files=tuple(files))


def _write_csv(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)


def write_outputs(book: Gradebook, folder):
    """Write gradebook.csv, canvas.csv, gradescope/, feedback/ and summary.csv into folder."""
    folder = Path(folder)
    (folder / "gradescope").mkdir(parents=True, exist_ok=True)
    (folder / "feedback").mkdir(exist_ok=True)
    columns = book.course.columns
    maximum = len(columns)
    _write_csv(folder / "gradebook.csv",
               ["student_id", "name", *(f"{e}/{p}" for e, p in columns), "total", "max"],
               [[s.student_id, s.name,
                 *(book.points.get(s.student_id, {}).get(c, 0) for c in columns),
                 book.total(s.student_id), maximum] for s in book.students.values()])
    assignment = f"{book.course.name} ({maximum})"
    _write_csv(folder / "canvas.csv", ["Student", "ID", "SIS User ID", "Section", assignment],
               [["Points Possible", "", "", "", maximum]]
               + [[s.name, "", s.sis_id, s.section, book.total(s.student_id)]
                  for s in book.students.values()])
    for sid in book.students:
        points = book.points.get(sid, {})
        tests = [{"name": f"{e}/{p}", "score": points.get((e, p), 0), "max_score": 1}
                 for e, p in columns]
        result = {"score": book.total(sid), "tests": tests,
                  "output": "\n".join(book.feedback.get(sid, ["no answer file"]))}
        (folder / "gradescope" / f"{sid}.json").write_text(json.dumps(result, indent=1) + "\n")
        (folder / "feedback" / f"{sid}.txt").write_text(
            f"{book.course.name}: {book.total(sid)} of {maximum}\n"
            + "\n".join(book.feedback.get(sid, ["no answer file was handed in"])) + "\n")
    _write_csv(folder / "summary.csv", ["file", "student_id", "status", "detail"], book.files)


EPILOG = """examples:
  export ROCKETLIB_COURSE_KEY=...   # the course key, never in the repository
  python -m rocketlib.grade --course course.toml --roster roster.csv submissions/ -o grades/
  python -m rocketlib.grade --course course.toml --roster roster.csv a.json b.json -o grades/
  python -m rocketlib.grade --course course.toml --roster roster.csv notebooks/ \\
      --time-limit 120 --memory-limit 4096 -o grades/
  make gradescope COURSE=course.toml   # the same grader as a Gradescope autograder zip

inputs: answer files (*.json: the student id is inside), notebooks (*.ipynb: the student
id is the file's name, s1234567.ipynb, or its folder's, s1234567/exercises_13_4.ipynb),
or folders of them. Each notebook runs in its own limited subprocess (time, memory,
output; no network where unshare works; files only in a temporary folder where the kernel
has Landlock) and only its check() calls are graded, by this process.

course.toml:
  [course]
  name = "AE 4301, spring 2027"
  assessed = ["P13.3", "E13.4.1", "E13.5.2"]
  key_env = "ROCKETLIB_COURSE_KEY"   # or: key_file = "~/teaching/ae4301.key"
"""


def _inputs(paths):
    """The answer files and notebooks of ``paths``, folders searched (checkpoints skipped)."""
    for path in paths:
        if not path.is_dir():
            yield path
            continue
        for found in sorted(path.rglob("*")):
            if found.suffix in (".json", ".ipynb") and found.is_file() \
                    and ".ipynb_checkpoints" not in found.parts:
                yield found


def main(argv=None):
    """The command line: ``python -m rocketlib.grade --help``."""
    parser = argparse.ArgumentParser(
        prog="python -m rocketlib.grade", epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Grade the answer files and notebooks a class handed in, each student "
                    "against their own numbers (their variant, from the course key).")
    parser.add_argument("submissions", nargs="+", type=Path,
                        help="answer files (*.json), notebooks (*.ipynb), or folders of them")
    parser.add_argument("--course", type=Path, required=True, help="the course.toml")
    parser.add_argument("--roster", type=Path, required=True,
                        help="CSV with student_id and name (sis_id, section optional)")
    parser.add_argument("--book-version", default=None,
                        help="the book version the class used (default: this rocketlib's)")
    parser.add_argument("-o", "--output", type=Path, default=Path("grades"),
                        help="the folder for the outputs (default: grades/)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="notebooks run at a time (default 1; each within the limits)")
    parser.add_argument("--student", default=None,
                        help="every notebook is this student's, whatever its name (one "
                             "student's submission, as Gradescope hands it in)")
    parser.add_argument("--time-limit", type=float, default=Limits.time, metavar="SECONDS",
                        help=f"wall-clock time of each notebook (default {Limits.time:g})")
    parser.add_argument("--memory-limit", type=float, default=Limits.memory / 2**20,
                        metavar="MiB", help="address space of each notebook "
                                            f"(default {Limits.memory // 2**20})")
    parser.add_argument("--output-limit", type=float, default=Limits.output / 2**10,
                        metavar="KiB", help="what each notebook may print "
                                            f"(default {Limits.output // 2**10})")
    args = parser.parse_args(argv)
    try:
        course = Course.from_toml(args.course)
        key = course.key()
        students = read_roster(args.roster)
        if args.jobs < 1:
            raise ValueError(f"--jobs must be at least 1, got {args.jobs}")
        limits = Limits(time=args.time_limit, memory=int(args.memory_limit * 2**20),
                        output=int(args.output_limit * 2**10))
    except (OSError, ValueError) as error:
        parser.exit(2, f"rocketlib.grade: {error}\n")
    book = grade_class(list(_inputs(args.submissions)), course=course, students=students,
                       key=key, book_version=args.book_version or version("rocketlib"),
                       limits=limits, student=args.student, jobs=args.jobs)
    write_outputs(book, args.output)
    refused = sum(1 for f in book.files if f[2] == "refused")
    print(f"{len(book.files)} file(s): {len(book.files) - refused} graded, {refused} refused "
          f"(see {args.output / 'summary.csv'}); {len(students)} student(s) in "
          f"{args.output / 'gradebook.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
