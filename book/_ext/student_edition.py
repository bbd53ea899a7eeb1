"""The student edition: the book with every solution removed, not just collapsed.

As a Sphinx extension it completes sphinx-exercise's ``hide_solutions`` in two ways:

* A gated ``{solution-start}`` ... ``{solution-end}`` (a solution with code cells) is
  removed with everything between its markers. sphinx-exercise drops only the start
  directive and leaves the cells and an end marker the HTML writer fails on: upstream
  issue executablebooks/sphinx-exercise#89 ("Gated directives crash the build when the
  start directive is suppressed"), open and unfixed in every release up to the 1.2.1
  pinned here (requirements.lock); drop this part once a release fixes it.
* The labels of what was removed are forgotten. docutils keeps every target a document
  ever noted, so Sphinx would still list a figure or equation from inside a removed
  solution, with its caption, in ``objects.inv`` (e.g. ``fig-ex-e13-4-4-shallow``).

As a script, run from the repository root (``make book-student``), it builds the edition::

    python book/_ext/student_edition.py [OUTPUT_DIR] [--builder singlehtml]
                                            # default _build/student/html

with the same ``_config.yml`` and ``_toc.yml`` as ``jupyter-book build .`` plus the
overrides below (the ``jupyter-book`` command line cannot pass Sphinx settings). It reuses
the main build's execution cache, so no notebook runs twice. Sphinx and myst-nb write their
working files (doctrees, the executed notebooks with every solution in
``jupyter_execute/``) beside the HTML, so the build runs in ``_build/.student-work/`` and
only the finished HTML is copied to OUTPUT_DIR, and the student reader notebooks (written
by book/_ext/live) beside it, to ``notebooks/``: everything under ``_build/student/`` can
be published.
"""

import shutil
import sys
from pathlib import Path

from docutils import nodes
from sphinx.transforms import SphinxTransform
from sphinx_exercise.directive import SolutionStartDirective
from sphinx_exercise.nodes import solution_end_node

STUDENT_EDITION = {
    "hide_solutions": True,
    "html_copy_source": False,  # the page sources in _sources/ hold the solutions
    "html_theme_options": {"use_download_button": False},  # it would link into _sources/
    "nb_execution_cache_path": "_build/.jupyter_cache",
}


class hidden_solution_start(nodes.Element):
    """Where a gated solution began; removed with everything up to its end."""


class SolutionStart(SolutionStartDirective):
    def run(self):
        solution = super().run()
        if self.config.hide_solutions:
            return [hidden_solution_start()]
        return solution


class RemoveHiddenSolutions(SphinxTransform):
    default_priority = 9  # before sphinx-exercise merges the gated solutions (10)

    def apply(self):
        for start in list(self.document.findall(hidden_solution_start)):
            parent = start.parent
            first = parent.index(start)
            for last in range(first, len(parent)):
                if isinstance(parent[last], solution_end_node):
                    del parent[first : last + 1]
                    break


def forget_removed_targets(app, doctree):
    """Drop the labels and equations whose targets are no longer in the document."""
    if not app.config.hide_solutions:
        return
    docname = app.env.docname
    present = {id_ for node in doctree.findall(nodes.Element) for id_ in node["ids"]}
    std = app.env.get_domain("std")
    for table in (std.labels, std.anonlabels):
        for name, (doc, labelid, *_) in list(table.items()):
            if doc == docname and labelid and labelid not in present:
                del table[name]
    shown = {node["label"] for node in doctree.findall(nodes.math_block) if node.get("label")}
    equations = app.env.get_domain("math").equations
    for label, (doc, _) in list(equations.items()):
        if doc == docname and label not in shown:
            del equations[label]


def setup(app):
    app.setup_extension("sphinx_exercise")
    app.add_directive("solution-start", SolutionStart, override=True)
    app.add_transform(RemoveHiddenSolutions)
    app.connect("doctree-read", forget_removed_targets)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}


WORK_DIR = Path("_build/.student-work")  # doctrees, jupyter_execute/: never published


def main(outdir="_build/student/html", builder="html"):
    from jupyter_book.sphinx import build_sphinx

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
    import argparse

    parser = argparse.ArgumentParser(description="Build the student edition.")
    parser.add_argument("outdir", nargs="?", default="_build/student/html")
    parser.add_argument("--builder", default="html", choices=["html", "singlehtml"],
                        help="singlehtml: one page, for `make pdf-student`")
    args = parser.parse_args()
    sys.exit(main(args.outdir, args.builder))
