"""Name the sidebar's show/hide toggles, so that a screen reader says what each one opens.

Fixes: pydata-sphinx-theme 0.17.1 puts the sub-pages of a page in the sidebar (the API
reference's pages, under "API reference") in a ``<details>`` whose ``<summary>`` holds only
a decorative chevron (``role="presentation"``). The summary is a control with no name: a
screen reader announces a bare "disclosure triangle", and axe-core's summary-name rule
counts it as a serious violation on every page. This names each one after the page whose
sub-pages it shows, "Show or hide the pages under API reference", in the HTML itself, so it
holds without JavaScript.

Upstream: pydata/pydata-sphinx-theme#1582 built this toggle, for keyboard access to the
sections; we found no report of the missing name.

Remove when: the theme's summary carries a name of its own (an aria-label or visible text);
delete this file and its line in _config.yml, and check that axe-core finds no summary-name
violation (make test's browser test).
"""

from sphinx.application import Sphinx


def named(tree):
    """The sidebar's tree (the theme's BeautifulSoup) with each toggle named after the page
    whose sub-pages it shows; any other form of the tree passes unchanged."""
    for summary in getattr(tree, "select", lambda _: [])("li.has-children > details > summary"):
        link = summary.find_parent("li").find("a", recursive=False)
        if link is not None and not summary.get("aria-label") and not summary.get_text(strip=True):
            summary["aria-label"] = f"Show or hide the pages under {link.get_text(strip=True)}"
    return tree


def name_toggles(app: Sphinx, pagename, templatename, context, doctree) -> None:
    generate = context.get("generate_toctree_html")
    if generate is not None:
        context["generate_toctree_html"] = lambda *args, **kwargs: named(generate(*args, **kwargs))


def setup(app: Sphinx):
    # after the theme's handler, which puts generate_toctree_html in the context
    app.connect("html-page-context", name_toggles, priority=900)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
