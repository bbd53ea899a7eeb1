"""With ``hide_solutions`` (the student edition), a gated solution goes with all it holds.

Fixes: a gated solution, ``{solution-start}`` ... ``{solution-end}`` (one whose answer has
code cells), breaks the student edition's build. sphinx-exercise drops only the start
directive and leaves the cells between the markers and the end marker, which the HTML writer
then fails on ("departing unknown node type: solution_end_node"). Here the start directive
leaves a marker, and a transform removes it, the end marker and everything between them.
What was removed had been labelled while it was parsed (docutils keeps every target a
document ever noted), so the labels and equations whose targets are gone are forgotten too;
otherwise ``objects.inv`` would still list a figure from inside a removed solution, with its
caption (e.g. ``fig-ex-e13-4-4-shallow``).

Upstream: executablebooks/sphinx-exercise#89 ("Gated directives crash the build when the
start directive is suppressed (hide_solutions or :hidden:)"), open; unchanged in every
release up to 1.2.1, the one pinned here (requirements.lock).

Remove when: a sphinx-exercise release fixes #89; delete this file and its line in
_config.yml, then check with `make book-student` and ``pytest tests/build`` that no label
from inside a solution is left in ``objects.inv`` (if one is, keep
``forget_removed_targets``).
"""

from docutils import nodes
from sphinx.transforms import SphinxTransform
from sphinx_exercise.directive import SolutionStartDirective
from sphinx_exercise.nodes import solution_end_node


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
