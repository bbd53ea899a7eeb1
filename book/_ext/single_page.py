"""The single-page HTML build (``make pdf``) renders every node the HTML build renders.

Sphinx looks up a builder's node visitors by the builder's name first and falls back to
its format ("html") only when no extension registered any visitor under that name. Some
extensions register visitors for "singlehtml", so the ones registered for "html" alone
(myst-nb's hidden-cell node, among others) are missing there and the writer fails with
"unknown node type". This copies each missing "html" visitor to "singlehtml".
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
