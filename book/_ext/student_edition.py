"""The student edition: the book with every solution removed, not just collapsed.

As a Sphinx extension it completes sphinx-exercise's ``hide_solutions``, which drops each
``{solution}`` but, for a gated ``{solution-start}`` ... ``{solution-end}`` (a solution with
code cells), leaves the cells and an end marker the HTML writer fails on.

As a script, run from the repository root (``make book-student``), it builds the edition::

    python book/_ext/student_edition.py [OUTPUT_DIR]    # default _build/student/html

with the same ``_config.yml`` and ``_toc.yml`` as ``jupyter-book build .`` plus the
overrides below (the ``jupyter-book`` command line cannot pass Sphinx settings). It reuses
the main build's execution cache, so no notebook runs twice.
"""

import sys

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


def setup(app):
    app.setup_extension("sphinx_exercise")
    app.add_directive("solution-start", SolutionStart, override=True)
    app.add_transform(RemoveHiddenSolutions)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}


def main(outdir="_build/student/html"):
    from jupyter_book.sphinx import build_sphinx

    status = build_sphinx(
        ".",
        outdir,
        noconfig=True,
        path_config="_config.yml",
        confoverrides={
            "external_toc_path": "_toc.yml",
            "latex_individualpages": False,
            **STUDENT_EDITION,
        },
        warningiserror=True,
        keep_going=True,
    )
    return status if isinstance(status, int) else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
