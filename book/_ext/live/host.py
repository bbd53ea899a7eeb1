"""The Python side of a live figure: one rocketlib explorer, driven from the page.

The worker (worker.js) runs this under Pyodide. It builds the very explorer that
Jupyter shows (``rocketlib.widgets.<name>()``) and lets the page drive it with
plain values: ``describe()`` lists its controls from their ipywidgets traits, so
that the page can draw them as ordinary HTML inputs, and ``set(values)`` sets
``controls[name].value``, which makes the explorer re-simulate and redraw
exactly as a slider move in Jupyter does. No widget front end, no kernel and no
second implementation of any explorer: only this thin bridge.
"""

from __future__ import annotations

import json
import time

from rocketlib import widgets

# ipywidgets class name -> the kind of HTML control the page draws for it
_KINDS = {
    "FloatSlider": "range",
    "IntSlider": "range",
    "FloatLogSlider": "logrange",
    "BoundedFloatText": "number",
    "BoundedIntText": "number",
    "FloatText": "number",
    "IntText": "number",
    "SelectMultiple": "multiselect",
    "Dropdown": "select",
    "Checkbox": "checkbox",
}


def _describe(name, control):
    kind = _KINDS.get(type(control).__name__)
    if kind is None:
        raise TypeError(f"the live page cannot draw a {type(control).__name__} ({name})")
    spec = {"name": name, "kind": kind, "label": control.description,
            "tooltip": getattr(control, "tooltip", None) or ""}
    if kind in ("range", "logrange", "number"):
        spec.update(min=control.min, max=control.max, step=control.step, value=control.value,
                    integer=isinstance(control.value, int),
                    format=getattr(control, "readout_format", "") or "")
        if kind == "logrange":
            spec["base"] = control.base
    elif kind in ("select", "multiselect"):
        values = list(control._options_values)
        spec["options"] = list(control._options_labels)
        chosen = control.value if kind == "multiselect" else (control.value,)
        spec["value"] = [values.index(v) for v in chosen if v in values]
    else:
        spec["value"] = bool(control.value)
    return spec


class Host:
    """One explorer of :mod:`rocketlib.widgets`, by its function's name."""

    def __init__(self, explorer_name):
        started = time.perf_counter()
        self.explorer = getattr(widgets, explorer_name)()
        self.build_ms = (time.perf_counter() - started) * 1e3

    def describe(self):
        """The controls as a JSON list, in the explorer's order."""
        return json.dumps([_describe(n, c) for n, c in self.explorer.controls.items()])

    def values(self):
        """Every control's current value (as ``describe`` gives it), by name, as JSON.

        Controls may be linked (one control sets another); the page updates its inputs
        from this after every redraw.
        """
        return json.dumps({n: _describe(n, c)["value"] for n, c in self.explorer.controls.items()})

    def readout(self):
        """The explorer's readout (HTML text), or '' where it has none."""
        readout = getattr(self.explorer, "readout", None)
        return "" if readout is None else str(readout.value)

    def set(self, values_json):
        """Apply ``{name: value}`` (option indices for selections); return the redraw time [ms]."""
        started = time.perf_counter()
        for name, value in json.loads(values_json).items():
            control = self.explorer.controls[name]
            kind = _KINDS[type(control).__name__]
            if kind in ("select", "multiselect"):
                options = list(control._options_values)
                picked = tuple(options[i] for i in value)
                value = picked if kind == "multiselect" else picked[0]
            elif kind == "checkbox":
                value = bool(value)
            elif isinstance(control.value, int):
                value = int(round(value))
            else:
                value = float(value)
            control.value = value  # the explorer's observer re-simulates and redraws
        return (time.perf_counter() - started) * 1e3

    def image(self):
        """The current PNG of the figure."""
        return self.explorer.image.value
