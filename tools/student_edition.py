"""Build the student edition: the book with every solution removed, not just collapsed.

Run from the repository root (``make book-student``, ``make pdf-student``)::

    python tools/student_edition.py [OUTPUT_DIR] [--builder singlehtml]
                                        # default _build/student/html

It builds with the same ``_config.yml`` and ``_toc.yml`` as ``jupyter-book build .`` plus
the overrides below (the ``jupyter-book`` command line cannot pass Sphinx settings):
sphinx-exercise's ``hide_solutions``, which book/_ext/patches/gated_solutions.py completes
for the gated solutions. It reuses the main build's execution cache, so no notebook runs
twice. Sphinx and myst-nb write their working files (doctrees, the executed notebooks with
every solution in ``jupyter_execute/``) beside the HTML, so the build runs in
``_build/.student-work/`` and only the finished HTML is copied to OUTPUT_DIR, and the student
reader notebooks (written by book/_ext/live) beside it, to ``notebooks/``: everything under
``_build/student/`` can be published.
"""

import argparse
import shutil
import sys
from pathlib import Path

from rocketlib.grade import Course

STUDENT_EDITION = {
    "hide_solutions": True,
    "html_copy_source": False,  # the page sources in _sources/ hold the solutions
    "html_theme_options": {"use_download_button": False},  # it would link into _sources/
    "nb_execution_cache_path": "_build/.jupyter_cache",
}

WORK_DIR = Path("_build/.student-work")  # doctrees, jupyter_execute/: never published


def main(outdir="_build/student/html", builder="html", course=None):
    from jupyter_book.sphinx import build_sphinx

    # a course's assessed exercises (course.toml): their solvers stay out of the edition; its
    # key draws each student's numbers in the pages' answer boxes
    course = Course.from_toml(course) if course else None
    assessed = list(course.assessed) if course else []
    live_course = {"name": course.name, "key": course.key()} if course else None

    outdir = Path(outdir)
    if outdir.resolve().is_relative_to(WORK_DIR.resolve()):
        raise ValueError(f"outdir must be outside {WORK_DIR}, got {outdir}")
    status = build_sphinx(
        ".",
        WORK_DIR / builder,
        noconfig=True,
        path_config="_config.yml",
        confoverrides={
            "external_toc_path": "_toc.yml",
            "latex_individualpages": False,
            **STUDENT_EDITION,
            "live_assessed": assessed,
            "live_course": live_course,
        },
        builder=builder,
        warningiserror=True,
        keep_going=True,
    )
    status = status if isinstance(status, int) else 1
    if status == 0:
        shutil.rmtree(outdir, ignore_errors=True)
        # .buildinfo: Sphinx's record of the configuration, for its next incremental build
        shutil.copytree(WORK_DIR / builder, outdir, ignore=shutil.ignore_patterns(".buildinfo"))
        notebooks = WORK_DIR / "notebooks"  # the student reader notebooks (book/_ext/live)
        if builder == "html" and notebooks.is_dir():
            shutil.rmtree(outdir.parent / "notebooks", ignore_errors=True)
            shutil.copytree(notebooks, outdir.parent / "notebooks")
        for stale in ("jupyter_execute", ".doctrees"):  # left there by the former layout
            shutil.rmtree(outdir.parent / stale, ignore_errors=True)
        print(f"The student edition is in {outdir}: publish that folder.")
    return status


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Build the student edition.")
    parser.add_argument("outdir", nargs="?", default="_build/student/html")
    parser.add_argument("--builder", default="html", choices=["html", "singlehtml"],
                        help="singlehtml: one page, for `make pdf-student`")
    parser.add_argument("--course", type=Path,
                        help="the course file (course.toml) whose assessed exercises the "
                             "edition ships without solvers (make book-student COURSE=...)")
    args = parser.parse_args()
    sys.exit(main(args.outdir, args.builder, args.course))
