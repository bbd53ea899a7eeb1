"""Leave sphinx-thebe out of every page.

Fixes: Jupyter Book 1 always loads sphinx-thebe (it is in its default extension list, and
``_config.yml`` can add extensions but not take one away), and sphinx-book-theme hands it a
configuration, so every page carried thebe's stylesheet and script, a
``const THEBE_JS_URL = "https://unpkg.com/..."`` and a Binder configuration, for a "run on
Binder" button this book never shows (``launch_buttons: notebook_interface: none``). Its code
runs in the reader's own browser instead (book/_ext/live), so all of that was dead weight
pointing at a CDN and a hub. This disconnects sphinx-thebe's event handlers before the
build starts and drops its stylesheet; the ``thebe-button`` directive stays registered, unused.

Upstream: jupyter-book/jupyter-book#1603 ("Allow disabling Thebe"), closed with the advice
``launch_buttons: thebe: false``, which hides the button but still loads thebe's files and
configuration on every page.

Remove when: the book moves to a Jupyter Book that can leave an extension out; delete this
file and its line in _config.yml, and check that no page's HTML mentions thebe
(tests/build/test_page_assets.py).
"""

from sphinx.application import Sphinx


def _is_thebe(listener) -> bool:
    return getattr(listener.handler, "__module__", "").startswith("sphinx_thebe")


def drop_thebe(app: Sphinx) -> None:
    for event, listeners in app.events.listeners.items():
        app.events.listeners[event] = [item for item in listeners if not _is_thebe(item)]
    app.registry.css_files = [(name, attributes) for name, attributes in app.registry.css_files
                              if name != "sphinx-thebe.css"]


def setup(app: Sphinx):
    # config-inited runs before builder-inited, where sphinx-thebe adds its static folder
    app.connect("config-inited", lambda app, config: drop_thebe(app))
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
