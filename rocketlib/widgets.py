"""Live versions of Figs. 13.3, 13.4 and 13.8: ipywidgets controls over rocketlib.figures.

Each explorer keeps one matplotlib figure (built by the same class as the
static figure function) and one ``ipywidgets.Image`` showing it. Moving a
control updates the figure's artists in place, renders the figure to PNG and
replaces the image's bytes: no new figure is made, nothing flickers, and it
works in any Jupyter front end without an interactive matplotlib backend.
Settings with no solution show a message in the figure and in the readout,
never a traceback.

The controls start at the chapter's values, the defaults of the matching
figure function. They are standard ipywidgets only (sliders, number boxes, a
list), each with a ``description`` that is its accessible name, so that they
work from the keyboard (Tab to a control, arrow keys move it) and can be drawn
by any front end from their traits. An explorer is an ``ipywidgets.VBox``
(controls, readout, image) with these attributes, e.g. for tests or for driving
it from code:

``controls``
    dict from each parameter name to its widget; setting
    ``controls[name].value`` redraws. The names are those of the figure
    function, plus the point read off (``payload_ratio`` for Fig. 13.4,
    ``stages`` for Fig. 13.8) and, for Fig. 13.3, ``pitchover_tilt_deg``
    (90 deg - gamma_0 on a logarithmic slider), which moves together with
    ``pitchover_angle_deg``.
``readout``
    an ``ipywidgets.HTML`` whose ``value`` gives the key results as short
    text, updated on every redraw.
``image``
    the ``ipywidgets.Image`` whose ``value`` is the current PNG.
``alt``
    a text alternative for that image (ipywidgets' Image has no ``alt``).
``figure``
    the one :class:`matplotlib.figure.Figure` that is redrawn.

Example
-------
>>> explorer = stage_count_explorer()          # doctest: +SKIP
>>> explorer.controls["max_stages"].value = 5  # doctest: +SKIP
"""

from __future__ import annotations

import html
import inspect
import io
import math

import ipywidgets as widgets
from matplotlib.backends.backend_agg import FigureCanvasAgg

from rocketlib.figures import (
    DPI,
    GravityTurnPlot,
    PayloadRatioPlot,
    StageCountPlot,
    gravity_turn_figure,
    payload_ratio_figure,
    stage_count_figure,
)

__all__ = ["Explorer", "gravity_turn_explorer", "payload_ratio_explorer", "stage_count_explorer"]

# A control is one row as wide as the figure (the rows stretch): a label column wide enough
# for the longest description, then the slider's track (some 400 px) and its readout.
_STYLE = {"description_width": "210px"}
_LAYOUT = {"width": "auto"}

# The range of the logarithmic pitchover slider, in 90 deg - gamma_0 [deg]: from nearly
# straight up (the number box reaches 90 deg exactly) to a pitchover 80 deg off vertical,
# beyond where any vehicle the sliders can set up falls back (tests/test_widgets.py).
TILT_RANGE_DEG = (1e-3, 80.0)


class Explorer(widgets.VBox):
    """Controls above the readout and the image of one figure that they redraw in place.

    Parameters
    ----------
    plot : object
        A figure class of :mod:`rocketlib.figures` with a ``figure`` attribute
        and an ``update(**params)`` method.
    controls : dict
        Parameter name -> value widget, for parameters of ``plot.update``.
    fixed : dict, optional
        The other parameters of ``plot.update``, held at these values.
    readout : callable, optional
        ``readout(plot)`` -> short HTML of the results, called after each
        update; by default the readout stays empty.
    name : str, optional
        What the image shows, e.g. "Fig. 13.3": the start of :attr:`alt`, a
        text alternative for the image.
    linked : dict, optional
        Name -> (to_param, from_param) for controls among ``controls`` that are
        not parameters themselves: moving one sets the parameter named by
        ``to_param(value)`` -> (name, value), and it follows the parameters
        through ``from_param(controls)`` -> value.
    """

    def __init__(self, plot, controls, fixed=None, readout=None, name="The figure",
                 linked=None):
        self.plot = plot
        self.figure = plot.figure
        self.controls = dict(controls)
        self.fixed = dict(fixed or {})
        self._linked = dict(linked or {})
        self._readout = readout
        self._syncing = False
        FigureCanvasAgg(self.figure)  # render straight to Agg, not through a canvas switch
        width = round(self.figure.get_size_inches()[0] * DPI)
        # Shown at its own size, or scaled down (keeping its shape) in a narrower cell.
        self.image = widgets.Image(format="png", layout=widgets.Layout(
            width=f"{width}px", max_width="100%", height="auto"))
        # ipywidgets' Image has no alt text (and a tooltip breaks its view in the
        # html-manager 1.0): a front end that draws the image itself can use this one.
        self.alt = f"{name}, drawn for the settings above; the text above it gives its values."
        self.readout = widgets.HTML(layout=widgets.Layout(max_width=f"{width}px"))
        rows = widgets.VBox(list(self.controls.values()),
                            layout=widgets.Layout(max_width=f"{width}px"))
        super().__init__([rows, self.readout, self.image])
        for name, control in self.controls.items():
            if name in self._linked:
                control.observe(lambda change, name=name: self._follow(name, change["new"]),
                                names="value")
            else:
                control.observe(self._redraw, names="value")
        self._redraw()

    def _follow(self, name, value):
        """A linked control moved: set its parameter (which redraws) unless it was synced."""
        if not self._syncing:
            target, target_value = self._linked[name][0](value)
            self.controls[target].value = target_value

    def _sync_linked(self):
        """Move each linked control to follow the parameters, without a redraw."""
        self._syncing = True
        try:
            for name, (_, from_param) in self._linked.items():
                control = self.controls[name]
                control.value = min(max(from_param(self.controls), control.min), control.max)
        finally:
            self._syncing = False

    def parameters(self):
        """The keyword arguments of ``plot.update`` that the controls set now."""
        values = {name: control.value for name, control in self.controls.items()
                  if name not in self._linked}
        return {**values, **self.fixed}

    def _redraw(self, change=None):
        self._sync_linked()
        try:
            self.plot.update(**self.parameters())
        except ValueError as error:  # a setting the figure cannot draw: say so, never raise
            self.readout.value = f"<em>{html.escape(str(error))}</em>"
        else:
            if self._readout is not None:
                self.readout.value = self._readout(self.plot)
        buffer = io.BytesIO()
        # zlib's fastest level: about as small, and some 40 % less time to encode.
        self.figure.savefig(buffer, format="png", dpi=DPI, pil_kwargs={"compress_level": 1})
        self.image.value = buffer.getvalue()


def _defaults(function):
    """The keyword defaults of a figure function: the chapter's values."""
    return {name: p.default for name, p in inspect.signature(function).parameters.items()}


def _slider(kind, description, value, low, high, step, fmt=None, **options):
    """A slider that redraws while it is dragged.

    Continuous updates are safe at any redraw speed: the Jupyter widgets front end
    keeps at most one change in flight and merges the rest, so a slow redraw
    lowers the frame rate instead of queueing moves.
    """
    if fmt:
        options["readout_format"] = fmt
    return kind(value=value, min=low, max=high, step=step, description=description,
                continuous_update=True, style=_STYLE, layout=_LAYOUT, **options)


def _lines(*rows):
    """Readout HTML: one line per (label, text) row, the label in bold."""
    return "<br>".join(f"<b>{html.escape(label)}</b> {html.escape(text)}" for label, text in rows)


def _gravity_turn_readout(plot):
    r = plot.result
    if r is None:
        return f"<em>{html.escape(' '.join(plot.message.get_text().split()))}</em>"
    max_q = ("max q:", f"{r.max_q / 1e3:.1f} kPa at t = {r.max_q_time:.1f} s "
                       f"(h = {r.max_q_altitude / 1e3:.2f} km)")
    if r.impacted:
        return _lines(("falls back:", f"impact at t = {r.impact_time:.1f} s, "
                                      f"x = {r.downrange[-1] / 1e3:.1f} km"), max_q)
    return _lines(("burnout:", f"t = {r.burnout_time:.1f} s, v = {r.burnout_speed / 1e3:.3f} "
                               f"km/s, γ = {r.burnout_gamma_deg:.2f}°, "
                               f"h = {r.burnout_altitude / 1e3:.1f} km, "
                               f"x = {r.burnout_downrange / 1e3:.1f} km"), max_q)


def gravity_turn_explorer():
    """Fig. 13.3 with controls: the gravity turn of Example 13.3, re-simulated on every move.

    Sliders for the pitchover altitude, the liftoff thrust-to-weight ratio, the
    specific impulse, the mass ratio, the diameter and the drag coefficient,
    starting at the chapter's values (see
    :func:`rocketlib.figures.gravity_turn_figure`). The sensitive pitchover
    angle gamma_0 has a number box (steps of 0.001 deg, up to 90 deg: straight
    up) and a logarithmic slider of the tilt 90 deg - gamma_0, so that a drag
    spends as much room on 0.01-0.1 deg as on 1-10 deg. The liftoff mass stays
    at 68,000 kg. The readout gives the burnout state and the maximum dynamic
    pressure. A thrust-to-weight ratio of 1 or less, or an ascent that falls
    back to the ground, shows a message in the figure.

    Returns
    -------
    Explorer
        An ``ipywidgets.VBox``; see the module docstring for its attributes.
    """
    d = _defaults(gravity_turn_figure)
    float_slider = widgets.FloatSlider
    low_tilt, high_tilt = TILT_RANGE_DEG
    angle = widgets.BoundedFloatText(
        value=d["pitchover_angle_deg"], min=round(90.0 - high_tilt, 3), max=90.0, step=0.001,
        description="pitchover angle γ₀ [deg]", style=_STYLE, layout=_LAYOUT)
    tilt = widgets.FloatLogSlider(
        value=90.0 - d["pitchover_angle_deg"], base=10, min=math.log10(low_tilt),
        max=math.log10(high_tilt), step=0.005, readout_format=".3g",
        description="tilt 90° − γ₀ [deg]", continuous_update=True, style=_STYLE, layout=_LAYOUT)
    controls = {
        "pitchover_altitude": _slider(float_slider, "pitchover altitude h_p [m]",
                                      d["pitchover_altitude"], 10.0, 1000.0, 10.0, ".0f"),
        "pitchover_angle_deg": angle,
        "thrust_to_weight": _slider(float_slider, "liftoff thrust/weight T/(m₀g₀)",
                                    d["thrust_to_weight"], 0.8, 3.0, 0.05, ".2f"),
        "isp": _slider(float_slider, "specific impulse Isp [s]", d["isp"], 200.0, 500.0, 5.0,
                       ".0f"),
        "mass_ratio": _slider(float_slider, "mass ratio n = m₀/m_f", d["mass_ratio"], 1.5,
                              15.0, 0.1, ".1f"),
        "diameter": _slider(float_slider, "diameter d [m]", d["diameter"], 1.0, 10.0, 0.1,
                            ".1f"),
        "drag_coefficient": _slider(float_slider, "drag coefficient C_D", d["drag_coefficient"],
                                    0.0, 1.5, 0.05, ".2f"),
    }
    controls = {**dict(list(controls.items())[:2]), "pitchover_tilt_deg": tilt,
                **dict(list(controls.items())[2:])}  # the tilt right below its number box
    linked = {"pitchover_tilt_deg": (
        lambda value: ("pitchover_angle_deg", round(90.0 - value, 6)),
        lambda controls: 90.0 - controls["pitchover_angle_deg"].value,
    )}
    return Explorer(GravityTurnPlot(), controls, fixed={"m0": d["m0"]},
                    readout=_gravity_turn_readout, name="Fig. 13.3, the gravity turn",
                    linked=linked)


def _payload_ratio_readout(plot):
    if not plot.readings:
        return f"<em>{html.escape(plot.message.get_text())}</em>"
    return _lines(*((f"ε = {eps:g}:", f"v_bo/(Isp g₀) = {speed:.3f}")
                    for eps, speed in plot.readings))


def payload_ratio_explorer():
    """Fig. 13.4 with controls: which structural ratios are drawn, and a point read off.

    The structural ratios are picked from a list (Ctrl- or Cmd-click, or
    Shift and the arrow keys, for several); one slider sets the largest payload
    ratio on the axis, another the payload ratio lambda at which every curve is
    marked and read off in the readout. They start at the defaults of
    :func:`rocketlib.figures.payload_ratio_figure`, the point at lambda = 0.1.

    Returns
    -------
    Explorer
        An ``ipywidgets.VBox``; see the module docstring for its attributes.
    """
    d = _defaults(payload_ratio_figure)
    choices = sorted({0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, *d["structural_ratios"]})
    controls = {
        "structural_ratios": widgets.SelectMultiple(
            options=[(f"ε = {eps:g}", eps) for eps in choices], value=d["structural_ratios"],
            rows=len(choices), description="structural ratios ε", style=_STYLE,
            layout=_LAYOUT,
        ),
        "max_payload_ratio": _slider(widgets.FloatSlider, "largest payload ratio λ",
                                     d["max_payload_ratio"], 0.05, 2.0, 0.05, ".2f"),
        "payload_ratio": _slider(widgets.FloatSlider, "read off at payload ratio λ", 0.1,
                                 0.0, 2.0, 0.01, ".2f"),
    }
    return Explorer(PayloadRatioPlot(), controls, readout=_payload_ratio_readout,
                    name="Fig. 13.4, burnout speed against payload ratio")


def _stage_count_readout(plot):
    n = plot.stages
    speed = plot.speeds[n - 1]
    return _lines(
        (f"{n} stage{'s' if n > 1 else ''}:",
         f"v_bo = {speed / 1e3:.3f} km/s, {speed / plot.limit:.1%} of the limit"),
        ("infinitely many stages:", f"v_bo = {plot.limit / 1e3:.3f} km/s, Eq. (13.61)"),
    )


def stage_count_explorer():
    """Fig. 13.8 with sliders: burnout speed of 1 to N similar stages and its limit.

    Sliders for the specific impulse, the payload fraction, the structural
    ratio and the largest number of stages, starting at the values of
    Examples 13.4 and 13.5 (see :func:`rocketlib.figures.stage_count_figure`),
    and for the number of stages whose burnout speed the readout gives beside
    the limit of infinitely many stages (ringed in the figure; 2 to start).

    Returns
    -------
    Explorer
        An ``ipywidgets.VBox``; see the module docstring for its attributes.
    """
    d = _defaults(stage_count_figure)
    controls = {
        "isp": _slider(widgets.FloatSlider, "specific impulse Isp [s]", d["isp"], 200.0, 500.0,
                       5.0, ".0f"),
        "payload_fraction": _slider(widgets.FloatSlider, "payload fraction π_PL = m_PL/m₀",
                                    d["payload_fraction"], 0.01, 0.3, 0.01, ".2f"),
        "structural_ratio": _slider(widgets.FloatSlider, "structural ratio ε",
                                    d["structural_ratio"], 0.02, 0.5, 0.01, ".2f"),
        "max_stages": _slider(widgets.IntSlider, "largest number of stages N",
                              d["max_stages"], 1, 20, 1),
        "stages": _slider(widgets.IntSlider, "read off at N stages", 2, 1, 20, 1),
    }
    return Explorer(StageCountPlot(), controls, readout=_stage_count_readout,
                    name="Fig. 13.8, burnout speed against number of stages")
