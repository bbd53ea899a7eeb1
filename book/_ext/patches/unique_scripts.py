"""Write each inline <script> of a page once.

Fixes: an inline script added after the HTML builder has started, like
sphinx-togglebutton's ``var togglebuttonSelector = ...``, is registered once with the file
name ``None`` and once with ``""``, so Sphinx 7.4 writes it twice on every page; a second
``const`` (sphinx-thebe's ``THEBE_JS_URL``, before no_thebe.py left thebe out) is a
SyntaxError in the browser (a console error in tests/browser). This keeps the first of each
script that has the same file name, priority and attributes.

Upstream: sphinx-doc/sphinx#13402 ("Replace ``None`` filename with ``''`` in
``Sphinx.add_js_file()``"; its changelog entry: "Ensure inline <script/> tags are written
exactly once"), merged and released in Sphinx 8.2.2 (2025-03-02). Jupyter Book 1.x cannot
use it: it requires ``sphinx~=7.0`` (and myst-parser 3 ``sphinx<8``), so the book runs Sphinx
7.4.7 (requirements.lock).

Remove when: the book builds with Sphinx >= 8.2.2; delete this file and its line in
_config.yml.
"""


def drop_duplicate_scripts(app, pagename, templatename, context, doctree):
    scripts = {}
    for script in context.get("script_files", []):
        key = (script.filename or "", script.priority, tuple(sorted(script.attributes.items())))
        scripts.setdefault(key, script)
    context["script_files"] = list(scripts.values())


def setup(app):
    # after every other handler, some of which add the page's own scripts
    app.connect("html-page-context", drop_duplicate_scripts, priority=900)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
