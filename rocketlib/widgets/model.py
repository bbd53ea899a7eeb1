"""An explorer as a model: controls as plain data, checked values, a figure redrawn in place.

Part of :mod:`rocketlib.widgets`, which re-exports every public name. No widget toolkit is
imported here: the model draws with matplotlib's Agg canvas only, so the very same object
runs in Jupyter (under :mod:`rocketlib.widgets.jupyter`) and in the reader's browser (the
live book draws its own controls from :meth:`Explorer.describe`).
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.image import imsave

from rocketlib._validation import reader_number
from rocketlib.figures import DPI

KINDS = ("slider", "log-slider", "number", "choices")
"""The kinds of control a view must be able to draw."""


@dataclass(frozen=True)
class Control:
    """One control of an explorer, as plain data: what any view needs to draw it.

    Attributes
    ----------
    name : str
        The parameter of the figure it sets, or, for a control that moves with another
        (``linked``), a name of its own.
    label : str
        Its accessible name, with the unit in brackets, e.g. "pitchover altitude h_p [m]".
    kind : {"slider", "log-slider", "number", "choices"}
        A slider from ``min`` to ``max`` in steps of ``step``; a slider whose position is
        the logarithm of its value, in steps of ``step`` decades; a box to type a number
        in, its arrows stepping by ``step``; or options, any number of which may be chosen.
    value : float, int or tuple
        The value it starts at (for "choices", the tuple of the values chosen).
    min, max : float or None
        The range of its value, in the control's own units (None for "choices").
    step : float or None
        See ``kind``.
    format : str
        A format spec for its value, e.g. ".2f".
    unit : str
        The unit of its value, for messages ("deg"; "" for none).
    options : tuple of (str, object)
        For "choices": each option's label and value.
    linked : str or None
        For a control that is not a parameter itself: the control it moves with (the tilt
        90 deg - gamma_0 moves with gamma_0). Its value is derived from that one's.
    max_from : str or None
        A control whose value is this one's largest (a point read off on an axis goes no
        further than the axis).
    """

    name: str
    label: str
    kind: str
    value: object
    min: float | None = None
    max: float | None = None
    step: float | None = None
    format: str = ".3g"
    unit: str = ""
    options: tuple = ()
    linked: str | None = None
    max_from: str | None = None

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")

    @property
    def integer(self):
        """Whether the control takes whole numbers only."""
        return self.kind in ("slider", "number") and isinstance(self.value, int)


def _shown(control, value):
    """``value`` as the control shows it, never as "-0.00"."""
    text = f"{value:{control.format}}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


class Explorer:
    """A figure of :mod:`rocketlib.figures` and the controls that set its parameters.

    Every value a view hands the explorer goes through :meth:`set`, which checks it against
    its control (a number, in the control's current range, one of its options): a value it
    cannot take is refused, :attr:`message` says why in a short sentence, and the last good
    value is kept. A value taken re-computes the figure (``plot.update``) and redraws it in
    place: no figure is ever made again.

    Parameters
    ----------
    plot : object
        A plot class of :mod:`rocketlib.figures`: a ``figure`` attribute, an
        ``update(**params)`` method, and ``dynamic``, the artists ``update`` changes while
        the axes stay as they are (the rest is drawn once and reused; see :meth:`render`).
    controls : sequence of Control
        In the order a view shows them.
    number : str
        The figure's number in the book, e.g. "13.3".
    title : str
        What the figure shows, e.g. "the gravity turn".
    readout : callable
        ``readout(plot)`` -> rows of (label, text): the results the figure shows, as text.
    fixed : dict, optional
        Parameters of ``plot.update`` held at these values.
    links : dict, optional
        For each control with ``linked`` set: (to_linked, from_linked), two callables that
        give the linked control's value for this one's, and this one's for the linked one's.
    """

    def __init__(self, plot, controls, *, number, title, readout, fixed=None, links=None):
        self.plot = plot
        self.figure = plot.figure
        self.canvas = FigureCanvasAgg(self.figure)
        self.controls = {control.name: control for control in controls}
        self.values = {control.name: control.value for control in controls}
        self.number = number
        self.title = title
        self.fixed = dict(fixed or {})
        self._readout = readout
        self._links = dict(links or {})
        self._background = None  # (what the background shows, its pixels)
        self.message = ""
        self.error = ""
        self._update()

    # --- values -------------------------------------------------------------------------

    def bounds(self, name):
        """The range (low, high) the control ``name`` takes now."""
        control = self.controls[name]
        high = self.values[control.max_from] if control.max_from else control.max
        return control.min, high

    def parameters(self):
        """The keyword arguments of ``plot.update`` that the controls set now."""
        values = {name: value for name, value in self.values.items()
                  if not self.controls[name].linked}
        return {**values, **self.fixed}

    def set(self, name, value):
        """Set control ``name`` to ``value``, and redraw; or refuse it and keep the last value.

        Parameters
        ----------
        name : str
            A control's name.
        value : object
            For "choices", the chosen values; for the others a number, or text as a
            reader typed it ("89.85"; "89,85" is refused, with a hint).

        Returns
        -------
        bool
            Whether the figure changed. When the value was refused, :attr:`message` says why.
        """
        control = self.controls[name]
        self.message = ""
        value, problem = self._checked(control, value)
        if problem:
            self.message = f"{control.label}: {problem}; kept {self.shown(name)}."
            return False
        if control.kind == "log-slider" and self._same_position(control, value):
            return False  # a view snapped the slider onto its grid: nothing moved
        if control.linked:
            self.values[control.linked] = self._links[name][0](value)
        self.values[name] = value
        self._follow(control.linked or name)
        self._update()
        return True

    def shown(self, name):
        """The current value of control ``name`` as text, as its format shows it."""
        control, value = self.controls[name], self.values[name]
        if control.kind == "choices":
            labels = dict((v, label) for label, v in control.options)
            return ", ".join(labels[v] for v in value) or "none"
        text = _shown(control, value)
        return f"{text} {control.unit}" if control.unit else text

    def _checked(self, control, value):
        """(value, '') if ``control`` can take ``value``, else (None, what is wrong)."""
        if control.kind == "choices":
            allowed = [v for _, v in control.options]
            try:
                chosen = tuple(value)
            except TypeError:
                return None, "choose from the list"
            if any(v not in allowed for v in chosen):
                return None, "choose from the list"
            return tuple(v for v in allowed if v in chosen), ""
        number, problem = reader_number(value, integer=control.integer)
        if problem:
            return None, problem
        low, high = self.bounds(control.name)
        if not low <= number <= high:
            unit = f" {control.unit}" if control.unit else ""
            return None, (f"{number:g} is outside {_shown(control, low)} to "
                          f"{_shown(control, high)}{unit}")
        return number, ""

    def _same_position(self, control, value):
        """Whether a log slider would sit at the same step for ``value`` as for its value now."""
        def position(v):
            return round((math.log10(v) - math.log10(control.min)) / control.step)

        return position(value) == position(self.values[control.name])

    def _follow(self, name):
        """Bring the controls derived from control ``name`` into line with it."""
        for other, control in self.controls.items():
            if control.linked == name:
                low, high = self.bounds(other)
                self.values[other] = min(max(self._links[other][1](self.values[name]), low),
                                         high)
            if control.max_from == name:
                self.values[other] = min(self.values[other], self.values[name])

    # --- drawing ------------------------------------------------------------------------

    def _update(self):
        try:
            self.plot.update(**self.parameters())
        except ValueError as error:  # a setting the figure cannot draw: say so, never raise
            self.error = str(error)
        else:
            self.error = ""

    def readout(self):
        """The results the figure shows, as rows of (label, text)."""
        if self.error:
            return (("", self.error),)
        return tuple(self._readout(self.plot))

    @property
    def alt(self):
        """A text alternative for the figure as it is drawn now."""
        rows = "; ".join(f"{label} {text}".strip() for label, text in self.readout())
        return f"Fig. {self.number}, {self.title}, drawn for the settings of its controls: {rows}."

    def render(self):
        """Draw the figure on its canvas; return the canvas.

        The axes, their ticks and labels are drawn once and reused while they stay as they
        are (``plot.background()`` says what they show); the artists that ``update`` moves
        (``plot.dynamic``) are drawn over them. A redraw then costs a fraction of a full one.
        """
        key = self.plot.background()
        dynamic = sorted(self.plot.dynamic, key=lambda artist: artist.get_zorder())
        if self._background is None or self._background[0] != key:
            for artist in dynamic:  # left out of the full draw (only while it runs, so that
                artist.set_animated(True)  # the figure saves whole with savefig)
            self.canvas.draw()
            for artist in dynamic:
                artist.set_animated(False)
            self._background = (key, self.canvas.copy_from_bbox(self.figure.bbox))
        else:
            self.canvas.restore_region(self._background[1])
        for artist in dynamic:
            if artist.get_visible():
                self.figure.draw_artist(artist)
        return self.canvas

    def rgba(self):
        """The figure's pixels as drawn now: (width, height, RGBA bytes, row by row)."""
        canvas = self.render()
        width, height = canvas.get_width_height()
        return width, height, canvas.buffer_rgba()

    def png(self):
        """The figure as drawn now, as PNG bytes."""
        buffer = io.BytesIO()
        # zlib's fastest level: about as small, and some 40 % less time to encode.
        imsave(buffer, np.asarray(self.render().buffer_rgba()), format="png", dpi=DPI,
               pil_kwargs={"compress_level": 1})
        return buffer.getvalue()

    # --- for a view that draws its own controls -----------------------------------------

    def describe(self):
        """Every control as a plain dict (JSON-ready), in order, with its range now.

        Keys: ``name``, ``label``, ``kind``, ``min``, ``max``, ``step``, ``format``,
        ``unit``, ``integer``, ``linked``, and for "choices" ``options`` (the labels);
        the values are in :meth:`state`.
        """
        described = []
        for name, control in self.controls.items():
            low, high = self.bounds(name)
            described.append({
                "name": name, "label": control.label, "kind": control.kind,
                "min": low, "max": high, "step": control.step, "format": control.format,
                "unit": control.unit, "integer": control.integer, "linked": control.linked,
                "options": [label for label, _ in control.options],
            })
        return described

    def state(self):
        """What a view shows now, as a plain dict (JSON-ready).

        Keys: ``values`` (name -> value; for "choices" the indices of the options chosen),
        ``shown`` (name -> the value as text), ``max`` (name -> the largest value it takes
        now), ``readout`` (rows of [label, text]), ``message`` (why the last value was
        refused, or ""), ``alt`` (the figure's text alternative).
        """
        values = {}
        for name, control in self.controls.items():
            value = self.values[name]
            if control.kind == "choices":
                value = [i for i, (_, v) in enumerate(control.options) if v in value]
            values[name] = value
        return {
            "values": values,
            "shown": {name: self.shown(name) for name in self.controls},
            "max": {name: self.bounds(name)[1] for name in self.controls},
            "readout": [list(row) for row in self.readout()],
            "message": self.message,
            "alt": self.alt,
        }
