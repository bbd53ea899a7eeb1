"""The Python side of the live book: one Python per page, serving every live part on it.

The worker (worker.js) runs this under Pyodide once per page. Each live part of the page
is a client with an id of its own: a figure's explorer of :mod:`rocketlib.widgets` (the
very model Jupyter shows), looked up in its registry by the figure's id, or a worked
example's code cell, which ``run`` runs in the page's one namespace (``cells.py``, loaded
by the worker as ``live_cells``). The page drives an explorer with plain values: ``open``
describes its controls (:meth:`rocketlib.widgets.Explorer.describe`) so that the page can
draw them as HTML inputs, ``set`` hands the explorer a value as the reader gave it (the
explorer checks it), and ``frame`` gives the pixels of its figure. No widget front end, no
kernel and no second implementation of any explorer: only this table of clients.
"""

from __future__ import annotations

import json
import time

from rocketlib.widgets import EXPLORERS


class Host:
    """The live parts of one page, by client id."""

    def __init__(self):
        self.clients = {}
        self.page = None  # the page's code cells (live_cells.Page), from the first run

    def run(self, program_json, index, code):
        """Run ``code`` as the page's cell ``index``, after the earlier cells it needs.

        ``program_json`` is the page's program (``[{"index", "source"}]``); it is read on the
        first run of the page. Returns the outputs as JSON (``{"kind": "text" | "error",
        "text"}`` or ``{"kind": "image", "image": k}``), the PNG images (the k-th is
        ``images[k]``), and the indices of the book's cells run first.
        """
        from live_cells import Page

        if self.page is None:
            import matplotlib

            matplotlib.use("agg")  # pyplot, if a reader's code imports it: no screen in a worker
            self.page = Page(json.loads(program_json))
        output, ran = self.page.run(int(index), code)
        items, images = [], []
        for kind, value in output:
            if kind == "image":
                items.append({"kind": kind, "image": len(images)})
                images.append(value)
            else:
                items.append({"kind": kind, "text": value})
        return json.dumps({"outputs": items, "ran": ran}), images

    def open(self, client, figure_id, narrow):
        """Start the explorer of figure ``figure_id`` as ``client``; its controls and state."""
        started = time.perf_counter()
        explorer = EXPLORERS[figure_id].explorer(narrow=bool(narrow))
        self.clients[client] = explorer
        return json.dumps({"controls": explorer.describe(), "state": explorer.state(),
                           "ms": (time.perf_counter() - started) * 1e3})

    def set(self, client, values_json):
        """Hand ``{name: value}`` to the client's explorer (option indices for choices).

        Returns its state as JSON, with ``ms``, the Python time of the update.
        """
        started = time.perf_counter()
        explorer = self.clients[client]
        for name, value in json.loads(values_json).items():
            control = explorer.controls[name]
            if control.kind == "choices":
                value = tuple(control.options[i][1] for i in value
                              if isinstance(i, int) and 0 <= i < len(control.options))
            explorer.set(name, value)
        return json.dumps({"state": explorer.state(), "ms": (time.perf_counter() - started) * 1e3})

    def frame(self, client):
        """The client's figure as drawn now: (width, height, RGBA bytes) and the render time."""
        started = time.perf_counter()
        width, height, pixels = self.clients[client].rgba()
        return width, height, bytes(pixels), (time.perf_counter() - started) * 1e3

    def close(self, client):
        """Forget ``client`` (its figure is closed)."""
        explorer = self.clients.pop(client, None)
        if explorer is not None:
            explorer.figure.clear()
