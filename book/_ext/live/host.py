"""The Python side of the live book: one Python per page, serving every live part on it.

The worker (worker.js) runs this under Pyodide once per page. Each live part of the page
is a client with an id of its own; today a client is a figure's explorer of
:mod:`rocketlib.widgets` (the very model Jupyter shows), looked up in its registry by the
figure's id. The page drives a client with plain values: ``open`` describes its controls
(:meth:`rocketlib.widgets.Explorer.describe`) so that the page can draw them as HTML
inputs, ``set`` hands the explorer a value as the reader gave it (the explorer checks it),
and ``frame`` gives the pixels of its figure. No widget front end, no kernel and no second
implementation of any explorer: only this table of clients.
"""

from __future__ import annotations

import json
import time

from rocketlib.widgets import EXPLORERS


class Host:
    """The live parts of one page, by client id."""

    def __init__(self):
        self.clients = {}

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
