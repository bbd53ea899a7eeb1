"""Show the chapter's own equation and figure numbers instead of Sphinx's.

Equations: a display equation labelled with its number in the chapter, ``$$ ... $$ (13.38)``,
is shown as "(13.38)" and every ``{eq}`13.38``` reference reads "(13.38)"; one labelled
``ex13.1-b``, the chapter's Eq. (b) of Example 13.1, is shown and referenced as "(b)".
Sphinx itself would number the equations of each page 1, 2, 3, ... and still does for any
other label. This sets ``math_numfig = False`` (no section-based equation numbers).

Figures: their captions carry the chapter's number ("Fig. 13.3 ..."), so Sphinx's own
figure numbering ("Fig. 1") is dropped. Tables, code blocks and exercises stay numbered.
Refer to a figure with ``{ref}`` or ``[Fig. 13.3](label)``; ``{numref}`` to a figure warns.

Upstream: this works around no bug, but two things Sphinx does not offer (neither in the
math and numfig options of Sphinx 7.4.7, the version Jupyter Book 1.x runs, nor in 8.2): a
display equation's number is always a counter (``math_numfig`` and ``math_number_all``
change only how it counts; a label is never the number shown), and ``numfig`` numbers
figures together with tables and code blocks, with no switch for figures alone. There is
no upstream fix to wait for; the test ``tests/build/test_equation_numbers.py`` checks the
built pages, so an upgrade that breaks this shows there.
"""

import re

from docutils import nodes

# label -> the number shown: "13.38" -> "13.38", "ex13.1-b" -> "b"
CHAPTER_LABELS = (re.compile(r"(\d+\.\d+)"), re.compile(r"ex\d+\.\d+-([a-z])"))


def chapter_number(label):
    for pattern in CHAPTER_LABELS:
        if match := pattern.fullmatch(label):
            return match.group(1)
    return None


def number_equations_by_label(app, doctree):
    equations = app.env.get_domain("math").equations
    for node in doctree.findall(nodes.math_block):
        if node.get("label") and (number := chapter_number(node["label"])):
            node["number"] = number
            equations[node["label"]] = (app.env.docname, number)


def drop_figure_numbers(app, env):
    for numbers in env.toc_fignumbers.values():
        numbers.pop("figure", None)
    return []


def use_node_numbers(app, config):
    config.math_numfig = False


def setup(app):
    app.connect("config-inited", use_node_numbers)
    app.connect("doctree-read", number_equations_by_label)
    # after Sphinx's TocTreeCollector (priority 500) has assigned the figure numbers
    app.connect("env-get-updated", drop_figure_numbers, priority=900)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
