"""The single-page HTML build (``make pdf``) renders every node the HTML build renders.

Fixes: Sphinx looks up a builder's node visitors by the builder's name first and falls back
to its format ("html") only when no extension registered any visitor under that name.
sphinx-exercise registers its visitors for "singlehtml" too, so the ones registered for
"html" alone (myst-nb's hidden-cell node, among others) are missing there and the
single-page writer stops `make pdf` with "unknown node type". This copies each missing
"html" visitor to "singlehtml".

Upstream: sphinx-doc/sphinx#14587 ("Using `add_node` and `dirhtml` causes nodes from
`sphinx.ext` to become unknown"), open: the same lookup, met through dirhtml; its fix,
sphinx-doc/sphinx#14601 ("Fix dirhtml builder ignoring html-format node handlers"), is open,
and Sphinx's main branch still looks up the two in turn (``create_translator`` in
sphinx/registry.py). sphinx-doc/sphinx#9160 asks for the html visitors to serve singlehtml.

Remove when: the Sphinx the book runs merges a format's visitors under the builder's own
(#14601 or the like, released, and a Jupyter Book that allows it); delete this file and its
line in _config.yml, and check that `make pdf` still builds.
"""


def copy_html_visitors(app):
    handlers = app.registry.translation_handlers
    if app.builder.name != "singlehtml" or "singlehtml" not in handlers:
        return
    for node, visitors in handlers.get("html", {}).items():
        handlers["singlehtml"].setdefault(node, visitors)


def setup(app):
    app.connect("builder-inited", copy_html_visitors)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
