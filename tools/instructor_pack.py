"""Write a course's instructor pack: ``make instructor-pack ROSTER=roster.csv COURSE=course.toml``.

Run from the repository root::

    python tools/instructor_pack.py --course course.toml --roster roster.csv \
        [-o _build/instructor-pack] [--book-version 1.0.0]

The course key comes from the course file's key source (``key_env`` or ``key_file``, which
must lie outside the repository), and the roster is read, exactly as ``python -m
rocketlib.grade`` does. Into the output folder go (the contents: rocketlib/instructor_pack.py)

* ``answer-key.csv``: a row per student and part of each assessed exercise: seed, exact
  answer with its unit, and the accepted range;
* ``variant-sheets.html`` and ``.pdf``: one page per student with their statements;
* ``grading-notes.html`` and ``.pdf``: the notes and usual misconceptions per exercise.

The PDFs are printed by headless Chromium (tools/print_pdf.py); ``--no-pdf`` writes the rest
without a browser. The folder holds every student's answers: keep it private.
"""

import argparse
import sys
import time
from importlib.metadata import version
from pathlib import Path

from rocketlib.grade import Course, read_roster
from rocketlib.instructor_pack import (
    answer_key,
    grading_notes_html,
    variant_sheets_html,
    write_answer_key,
)


def write_pack(output, *, course, students, key, book_version, pdf=True):
    """Write the pack's files into ``output``; return their paths by name."""
    output = Path(output)
    output.mkdir(parents=True, exist_ok=True)
    files = {name: output / name for name in (
        "answer-key.csv", "variant-sheets.html", "grading-notes.html")}
    write_answer_key(answer_key(course=course, students=students, key=key),
                     files["answer-key.csv"])
    files["variant-sheets.html"].write_text(variant_sheets_html(
        course=course, students=students, key=key, book_version=book_version),
        encoding="utf-8")
    files["grading-notes.html"].write_text(grading_notes_html(
        course=course, book_version=book_version), encoding="utf-8")
    if pdf:
        import print_pdf  # tools/print_pdf.py, beside this script

        sheets, notes = output / "variant-sheets.pdf", output / "grading-notes.pdf"
        print_pdf.print_documents([(files["variant-sheets.html"], sheets, False),
                                   (files["grading-notes.html"], notes, True)])
        files.update({"variant-sheets.pdf": sheets, "grading-notes.pdf": notes})
    return files


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="tools/instructor_pack.py", description=__doc__.splitlines()[0])
    parser.add_argument("--course", type=Path, required=True, help="the course.toml")
    parser.add_argument("--roster", type=Path, required=True,
                        help="CSV with student_id and name (as for rocketlib.grade)")
    parser.add_argument("-o", "--output", type=Path, default=Path("_build/instructor-pack"),
                        help="the folder for the pack (default: _build/instructor-pack)")
    parser.add_argument("--book-version", default=None,
                        help="the book version the class uses (default: this rocketlib's)")
    parser.add_argument("--no-pdf", action="store_true",
                        help="write the CSV and the HTML only (no browser needed)")
    args = parser.parse_args(argv)
    for name in ("course", "roster"):
        path = getattr(args, name)
        if not path.is_file():
            parser.exit(2, f"instructor_pack: --{name} must be an existing file, got {path}\n")
    try:
        course = Course.from_toml(args.course)
        key = course.key()
        students = read_roster(args.roster)
        if not students:
            raise ValueError(f"the roster {args.roster} lists no student")
    except (OSError, ValueError) as error:
        parser.exit(2, f"instructor_pack: {error}\n")
    start = time.perf_counter()
    files = write_pack(args.output, course=course, students=students, key=key,
                       book_version=args.book_version or version("rocketlib"),
                       pdf=not args.no_pdf)
    print(f"{len(students)} student(s), {len(course.assessed)} exercise(s) in "
          f"{time.perf_counter() - start:.1f} s: " + ", ".join(str(p) for p in files.values()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
