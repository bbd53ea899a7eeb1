"""The explorers in Jupyter: ipywidgets controls over an :class:`~rocketlib.widgets.Explorer`.

Part of :mod:`rocketlib.widgets`; imported when a notebook makes an explorer (the live book
never imports it). Every control is a standard ipywidget whose ``description`` is its
accessible name, and Tab reaches it. JupyterLab (and JupyterLite) keeps the arrow keys for
moving between cells, so the view says how else to set a slider: click the number beside it
and type a value (ipywidgets' readout takes typed text), then Enter. A move
hands the new value to the explorer, which checks it and redraws; the view then shows the
explorer's values (a control that moves with another follows it), its readout (with a short
message where a value was refused: the last good one is kept) and the PNG of its figure.
"""

from __future__ import annotations

import html
import math

import ipywidgets as widgets

from rocketlib.figures import DPI

# A control is one row as wide as the figure (the rows stretch): a label column wide enough
# for the longest description, then the slider's track (some 400 px) and its readout.
_STYLE = {"description_width": "210px"}
HINT = ("Drag a slider, or click the number beside it, type a value and press Enter "
        "(in JupyterLab the arrow keys move between cells).")
_LAYOUT = {"width": "auto"}


def _widget(control):
    """The ipywidget that draws ``control``, at its start value."""
    common = {"description": control.label, "style": _STYLE, "layout": _LAYOUT}
    if control.kind == "slider":
        if control.integer:
            return widgets.IntSlider(value=control.value, min=control.min, max=control.max,
                                     step=control.step, continuous_update=True, **common)
        return widgets.FloatSlider(value=control.value, min=control.min, max=control.max,
                                   step=control.step, readout_format=control.format,
                                   continuous_update=True, **common)
    if control.kind == "log-slider":
        return widgets.FloatLogSlider(value=control.value, base=10, min=math.log10(control.min),
                                      max=math.log10(control.max), step=control.step,
                                      readout_format=control.format, continuous_update=True,
                                      **common)
    if control.kind == "number":  # text, so that the explorer reads what was typed
        return widgets.Text(value=f"{control.value:{control.format}}", continuous_update=False,
                            **common)
    return widgets.SelectMultiple(options=list(control.options), value=control.value,
                                  rows=len(control.options), **common)


def _text(text):
    return html.escape(text, quote=False)


def _rows(explorer):
    """The readout as HTML: the message first, if any, then one line per result."""
    lines = [f"<em>{_text(explorer.message)}</em>"] if explorer.message else []
    lines += [f"<b>{_text(label)}</b> {_text(text)}" if label else f"<em>{_text(text)}</em>"
              for label, text in explorer.readout()]
    return "<br>".join(lines)


class ExplorerView(widgets.VBox):
    """An explorer in Jupyter: its controls above its readout and the image of its figure.

    Parameters
    ----------
    explorer : Explorer
        The model this view draws and drives.

    Attributes
    ----------
    explorer : Explorer
        The model.
    controls : dict
        Control name -> its widget; setting ``controls[name].value`` is a move (a number
        box takes text, as typed).
    readout : ipywidgets.HTML
        The results as short text, with a message when a value was refused.
    image : ipywidgets.Image
        The current PNG of the figure.
    figure : matplotlib.figure.Figure
        The explorer's one figure, redrawn in place.
    """

    def __init__(self, explorer):
        self.explorer = explorer
        self.figure = explorer.figure
        self.controls = {name: _widget(control) for name, control in explorer.controls.items()}
        width = round(self.figure.get_size_inches()[0] * DPI)
        # Shown at its own size, or scaled down (keeping its shape) in a narrower cell.
        self.image = widgets.Image(format="png", layout=widgets.Layout(
            width=f"{width}px", max_width="100%", height="auto"))
        self.readout = widgets.HTML(layout=widgets.Layout(max_width=f"{width}px"))
        rows = widgets.VBox(list(self.controls.values()),
                            layout=widgets.Layout(max_width=f"{width}px"))
        hint = widgets.HTML(f"<small>{_text(HINT)}</small>")
        super().__init__([rows, hint, self.readout, self.image])
        self._syncing = False
        for name, widget in self.controls.items():
            widget.observe(lambda change, name=name: self._moved(name, change["new"]),
                           names="value")
        self._show()

    @property
    def alt(self):
        """A text alternative for the image (ipywidgets' Image has no ``alt``)."""
        return self.explorer.alt

    def _moved(self, name, value):
        if self._syncing:
            return
        if self.explorer.set(name, value) or self.explorer.message:
            self._show()
        # else nothing changed: a log slider snapped onto its own grid keeps its position

    def _show(self):
        """Show the explorer's values, readout and figure."""
        self._syncing = True
        try:
            for name, widget in self.controls.items():
                control, value = self.explorer.controls[name], self.explorer.values[name]
                if control.kind == "number":
                    widget.value = f"{value:{control.format}}"
                    continue
                if control.kind == "slider":
                    widget.max = self.explorer.bounds(name)[1]
                widget.value = value
        finally:
            self._syncing = False
        self.readout.value = _rows(self.explorer)
        self.image.value = self.explorer.png()
