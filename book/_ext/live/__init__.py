"""Sphinx extension: the HTML book made live, with Python running in the reader's browser.

* Beside each figure of rocketlib's explorer registry (``rocketlib.widgets.EXPLORERS``:
  Figs 13.3, 13.4 and 13.8, by their names in the book) it puts a ``<button
  data-live-figure="13.3">``. A click runs the figure's explorer under Pyodide in the
  page's one Web Worker, which serves every live figure of the page (``live.js``,
  ``worker.js``, ``host.py``), and swaps the static image for the live one. The button
  is ``hidden`` until the script runs, so a page read without JavaScript shows the
  static figure and no dead control.
* It copies the verified runtime (``runtime.py``: Pyodide, the closure of the
  packages the explorers and JupyterLite import, rocketlib's wheel, the bytecode of
  what the live figures import) into ``_static/live/``, with the licence texts of all
  of it in ``_static/live/THIRD-PARTY-NOTICES`` (``notices.py``).
* Nothing of the runtime is requested before a click: pages only carry the small
  ``live.js`` and ``live.css``.
* Below each code cell of a worked example on a chapter page (a section titled "Example
  13.x" or "Worked example") it puts ``<div data-live-cell="i">``, i the cell's index in the
  book's notebook: "Edit and run" makes the code editable in place and runs it in the
  page's Python, after the earlier cells it needs (``cells.py``). The page carries the
  program of its reader notebook (``<script id="live-program">``, no solution in the
  student edition), so nothing is fetched before the first run.
* On every notebook page it puts a ``data-live-notebook`` link that opens the page's
  reader notebook in JupyterLite (``lite.py``, built into ``_lite/``), where Run All
  works in the browser and ``rocketlib.exercises.check()`` answers.
* In each exercise's box it puts answer boxes, and before a page's first exercise the
  reader's student id (``answers.py``, ``answers.js``): a check runs in the same Python.
* JupyterLite serves the reader notebooks (no raw MyST, glued numbers as values; no
  solutions in the student edition) that the ``reader_notebooks`` extension writes.

Where the runtime cannot be fetched (no registry), the book builds without the live
parts and says so; no button is inserted. A file that does not match its pinned hash
stops the build. The Sphinx setting ``live_book`` (``_config.yml``; ``make book LIVE=0``
sets it false) builds without them on purpose.
"""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
from pathlib import Path

from docutils import nodes
from reader_notebooks import reader_code
from sphinx.util import logging

from rocketlib.widgets import EXPLORERS

from . import answers, lite, notices, runtime

logger = logging.getLogger(__name__)
HERE = Path(__file__).resolve().parent

ASSETS = ("live.js", "live.css", "worker.js", "host.py", "cells.py", "answers.js")
# The chapter pages, whose worked examples' code cells get "Edit and run"
CHAPTER_PAGE = re.compile(r"^book/13_\d")
WORKED_EXAMPLE = re.compile(r"\bExample 13\.\d|\bWorked example\b")
# A cell the page hides or that only shows a widget is not a worked example's code
NOT_SHOWN = {"remove-cell", "remove-input", "hide-input", "hide-cell", "remove-output"}


def _init(app):
    app.live_pages = set()
    app.answer_pages = set()
    app.live_ok = app.lite_ok = False
    if not app.config.live_book or app.builder.name != "html":
        return
    try:
        runtime.fetch()
    except runtime.VerificationError as error:
        # a file that is not the pinned one is an alarm, not a missing file: stop the build
        raise RuntimeError(f"live book: VERIFICATION FAILED: {error}") from error
    except (ConnectionError, OSError) as error:
        logger.info(f"live book: LEFT OUT: the in-browser runtime is not available ({error}); "
                    "the static book is built without live figures", color="red")
        return
    app.live_ok = True
    app.tags.add("live_book")  # for ```{only} live_book``` (the intro's link to the wheel)
    app.lite_ok = all(importlib.util.find_spec(m) for m in
                      ("jupyterlite_core", "jupyterlite_pyodide_kernel"))
    if not app.lite_ok:
        logger.info("live book: LEFT OUT: JupyterLite (jupyterlite-core and "
                    "jupyterlite-pyodide-kernel are not installed)", color="red")


def _wheel_link(app, config):
    """``{{ rocketlib_wheel }}``: a link to the rocketlib wheel the build ships, for the intro.

    The pages under book/ reach ``_static`` one folder up. The intro shows it only in a
    ``live_book`` build, which has the wheel (a LIVE=0 build does not).
    """
    name = runtime.rocketlib_wheel_name()
    config.myst_substitutions = {
        **config.myst_substitutions,
        "rocketlib_wheel": f'<a href="../_static/live/wheels/{name}" download>{name}</a>',
        "rocketlib_pip": f"<code>pip install {name}</code>",
    }


def _outdated(app, env, added, changed, removed):
    """Rewrite every page when the live parts come or go, so that no page keeps a dead button."""
    state = (app.live_ok, app.lite_ok)
    if getattr(env, "live_state", state) == state:
        env.live_state = state
        return []
    env.live_state = state
    return list(env.found_docs)


def _button(number, figure_id):
    return (
        f'<div class="live-figure">'
        f'<button type="button" class="live-button" hidden data-live-figure="{number}" '
        f'data-figure-id="{figure_id}">'
        f"Run Fig. {number} live in your browser</button>"
        f'<p class="live-status" role="status" aria-live="polite"></p></div>'
    )


def _launcher(docname):
    name = docname.rsplit("/", 1)[-1] + ".ipynb"
    root = "../" * docname.count("/")
    return (
        f'<div class="live-notebook" hidden><a data-live-notebook="{name}" '
        f'href="{root}_lite/notebooks/index.html?path={name}" target="_blank" rel="noopener">'
        "Run this page as a notebook in your browser (opens a new tab)</a> "
        '<span class="live-notebook-note">(JupyterLite, nothing to install). Your edits are '
        "saved within seconds in this browser's storage for this site; to keep a file, choose "
        "<em>File ▸ Open…</em>, right-click the notebook and choose <em>Download</em>.</span>"
        '<p class="live-status" role="status" aria-live="polite"></p></div>'
    )


def _cell_button(index):
    return (
        f'<div class="live-cell" hidden data-live-cell="{index}">'
        '<button type="button" class="live-cell-edit">Edit and run this code</button>'
        '<p class="live-status" role="status" aria-live="polite"></p></div>'
    )


def _worked_example(node):
    """Whether ``node`` sits in a section (at any depth) of a worked example."""
    while node is not None:
        if isinstance(node, nodes.section) and WORKED_EXAMPLE.search(node[0].astext()):
            return True
        node = node.parent
    return False


def _live_cells(app, doctree, docname):
    """"Edit and run" under each worked example's code cell, and the page's program."""
    cells = [c for c in doctree.findall(nodes.container)
             if c.get("nb_element") == "cell_code"
             and not NOT_SHOWN & set(c.get("cell_metadata", {}).get("tags", []))
             and _worked_example(c)]
    if not cells:
        return
    for cell in cells:
        cell.parent.insert(cell.parent.index(cell) + 1,
                           nodes.raw("", _cell_button(cell["cell_index"]), format="html"))
    notebook = json.loads(Path(app.env.doc2path(docname)).read_text(encoding="utf-8"))
    student = bool(getattr(app.config, "hide_solutions", False))
    program = [{"index": i, "source": code} for i, code in reader_code(notebook, student=student)]
    data = json.dumps(program).replace("</", "<\\/")  # no "</script>" inside the script
    section = next(iter(doctree.findall(nodes.section)))
    section.append(nodes.raw("", f'<script type="application/json" id="live-program">{data}'
                                 "</script>", format="html"))
    app.live_pages.add(docname)


def _insert(app, doctree, docname):
    if not app.live_ok:
        return
    if CHAPTER_PAGE.match(docname):
        _live_cells(app, doctree, docname)
    if answers.insert(app, doctree, docname):
        app.live_pages.add(docname)
        app.answer_pages.add(docname)
    if app.lite_ok and str(app.env.doc2path(docname)).endswith(".ipynb"):
        section = next(iter(doctree.findall(nodes.section)), None)
        if section is not None and isinstance(section[0], nodes.title):
            section.insert(1, nodes.raw("", _launcher(docname), format="html"))
            app.live_pages.add(docname)
    for figure in list(doctree.findall(nodes.figure)):
        found = [i for i in figure["ids"] if i in EXPLORERS]
        if not found:
            continue
        raw = nodes.raw("", _button(EXPLORERS[found[0]].number, found[0]), format="html")
        # after the cell output that holds the figure, not inside the figure
        anchor = figure.parent if isinstance(figure.parent, nodes.container) else figure
        anchor.parent.insert(anchor.parent.index(anchor) + 1, raw)
        app.live_pages.add(docname)


def _page(app, pagename, templatename, context, doctree):
    if pagename in app.live_pages:
        app.add_js_file("live/live.js", defer="defer")
        app.add_css_file("live/live.css")
    if pagename in app.answer_pages:
        app.add_js_file("live/answers.js", defer="defer")  # after live.js, whose Python it uses


def _finish(app, exception):
    if exception is not None or app.builder.name != "html":
        return
    written = app.reader_notebooks  # reader_notebooks' handler has run (priority 400)
    if not app.live_ok:
        return
    dest = Path(app.outdir) / "_static" / "live"
    manifest = runtime.assemble(dest, assessed=tuple(app.config.live_assessed))
    for name in ASSETS:
        shutil.copy2(HERE / name, dest / name)
    manifest = runtime.stamp(dest)  # the files' own id, for the readers' Cache Storage
    notices.write_notices(dest)
    logger.info(f"live book: Pyodide {manifest['pyodide']}, {len(manifest['packages'])} packages, "
                f"{manifest['bytes'] / 1e6:.1f} MB in {dest}, live parts on "
                f"{len(app.live_pages)} page(s)")
    if app.lite_ok:
        wheels = manifest["wheels"] + manifest["lite_wheels"]
        target = lite.build_lite(Path(app.outdir), written, dest, wheels)
        size = sum(p.stat().st_size for p in target.rglob("*") if p.is_file())
        logger.info(f"live book: JupyterLite with {len(written)} notebooks, {size / 1e6:.1f} MB, "
                    f"in {target}")


def setup(app):
    # False: the book without its live parts (no button, no runtime, no JupyterLite)
    app.add_config_value("live_book", True, "env", [bool])
    # A course's assessed exercise ids (tools/student_edition.py --course): the shipped
    # rocketlib wheel holds no solver of those
    app.add_config_value("live_assessed", [], "env", [list, tuple])
    # The course of a student edition built for one (tools/student_edition.py --course):
    # {"name", "key"}, the key drawing each student's numbers; None: answers.PRACTICE_KEY
    app.add_config_value("live_course", None, "env", [dict, type(None)])
    app.setup_extension("reader_notebooks")  # what JupyterLite serves
    app.connect("config-inited", _wheel_link)
    app.connect("builder-inited", _init)
    app.connect("env-get-outdated", _outdated)
    app.connect("doctree-resolved", _insert)
    app.connect("html-page-context", _page)
    app.connect("build-finished", _finish)
    return {"parallel_read_safe": True, "parallel_write_safe": False}
