"""Live versions of Figs. 13.3, 13.4 and 13.8: ipywidgets controls over rocketlib.figures.

Each explorer keeps one matplotlib figure (built by the same class as the
static figure function) and one ``ipywidgets.Image`` showing it. Moving a
control updates the figure's artists in place, renders the figure to PNG and
replaces the image's bytes: no new figure is made, nothing flickers, and it
works in any Jupyter front end without an interactive matplotlib backend.
Settings with no solution show a message in the figure, never a traceback.

The controls start at the chapter's values, the defaults of the matching
figure function. An explorer is an ``ipywidgets.VBox`` (controls above the
image) with these attributes, e.g. for tests or for driving it from code:

``controls``
    dict from each parameter name of the figure function to its widget;
    setting ``controls[name].value`` redraws.
``image``
    the ``ipywidgets.Image`` whose ``value`` is the current PNG.
``figure``
    the one :class:`matplotlib.figure.Figure` that is redrawn.

Example
-------
>>> explorer = stage_count_explorer()          # doctest: +SKIP
>>> explorer.controls["max_stages"].value = 5  # doctest: +SKIP
"""

from __future__ import annotations

import inspect
import io

import ipywidgets as widgets
from matplotlib.backends.backend_agg import FigureCanvasAgg

from rocketlib.figures import (
    DPI,
    _GravityTurnPlot,
    _PayloadRatioPlot,
    _StageCountPlot,
    gravity_turn_figure,
    payload_ratio_figure,
    stage_count_figure,
)

__all__ = ["Explorer", "gravity_turn_explorer", "payload_ratio_explorer", "stage_count_explorer"]

_STYLE = {"description_width": "190px"}
_LAYOUT = {"width": "340px"}


class Explorer(widgets.VBox):
    """Controls above the image of one figure that they redraw in place.

    Parameters
    ----------
    plot : object
        A figure class of :mod:`rocketlib.figures` with a ``figure`` attribute
        and an ``update(**params)`` method.
    controls : dict
        Parameter name -> value widget, for parameters of ``plot.update``.
    fixed : dict, optional
        The other parameters of ``plot.update``, held at these values.
    """

    def __init__(self, plot, controls, fixed=None):
        self.plot = plot
        self.figure = plot.figure
        self.controls = dict(controls)
        self.fixed = dict(fixed or {})
        FigureCanvasAgg(self.figure)  # render straight to Agg, not through a canvas switch
        width = round(self.figure.get_size_inches()[0] * DPI)
        # Shown at its own size, or scaled down (keeping its shape) in a narrower cell.
        self.image = widgets.Image(format="png", layout=widgets.Layout(
            width=f"{width}px", max_width="100%", height="auto"))
        grid = widgets.GridBox(list(self.controls.values()), layout=widgets.Layout(
            grid_template_columns="repeat(auto-fit, minmax(340px, 1fr))", max_width=f"{width}px"))
        super().__init__([grid, self.image])
        for control in self.controls.values():
            control.observe(self._redraw, names="value")
        self._redraw()

    def _redraw(self, change=None):
        values = {name: control.value for name, control in self.controls.items()}
        self.plot.update(**values, **self.fixed)
        buffer = io.BytesIO()
        # zlib's fastest level: about as small, and some 40 % less time to encode.
        self.figure.savefig(buffer, format="png", dpi=DPI, pil_kwargs={"compress_level": 1})
        self.image.value = buffer.getvalue()


def _defaults(function):
    """The keyword defaults of a figure function: the chapter's values."""
    return {name: p.default for name, p in inspect.signature(function).parameters.items()}


def _slider(kind, description, value, low, high, step, fmt=None):
    """A slider that redraws while it is dragged.

    Continuous updates are safe at any redraw speed: the Jupyter widgets front end
    keeps at most one change in flight and merges the rest, so a slow redraw
    lowers the frame rate instead of queueing moves.
    """
    options = {"readout_format": fmt} if fmt else {}
    return kind(value=value, min=low, max=high, step=step, description=description,
                continuous_update=True, style=_STYLE, layout=_LAYOUT, **options)


def gravity_turn_explorer():
    """Fig. 13.3 with sliders: the gravity turn of Example 13.3, re-simulated on every move.

    Sliders for the pitchover altitude and angle, the liftoff thrust-to-weight
    ratio, the specific impulse, the mass ratio, the diameter and the drag
    coefficient, starting at the chapter's values (see
    :func:`rocketlib.figures.gravity_turn_figure`). The liftoff mass stays at
    68,000 kg. A thrust-to-weight ratio of 1 or less, or an ascent that falls
    back to the ground, shows a message in the figure.

    Returns
    -------
    Explorer
        An ``ipywidgets.VBox``; see the module docstring for its attributes.
    """
    d = _defaults(gravity_turn_figure)
    float_slider = widgets.FloatSlider
    controls = {
        "pitchover_altitude": _slider(float_slider, "pitchover altitude h_p [m]",
                                      d["pitchover_altitude"], 10.0, 1000.0, 10.0, ".0f"),
        "pitchover_angle_deg": _slider(float_slider, "pitchover angle γ₀ [deg]",
                                       d["pitchover_angle_deg"], 89.0, 90.0, 0.01, ".2f"),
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
    return Explorer(_GravityTurnPlot(), controls, fixed={"m0": d["m0"]})


def payload_ratio_explorer():
    """Fig. 13.4 with controls: which structural ratios are drawn, and the payload-ratio range.

    The structural ratios are picked from a list (Ctrl- or Cmd-click for
    several); the slider sets the largest payload ratio on the axis. They start
    at the defaults of :func:`rocketlib.figures.payload_ratio_figure`.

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
    }
    return Explorer(_PayloadRatioPlot(), controls)


def stage_count_explorer():
    """Fig. 13.8 with sliders: burnout speed of 1 to N similar stages and its limit.

    Sliders for the specific impulse, the payload fraction, the structural
    ratio and the largest number of stages, starting at the values of
    Examples 13.4 and 13.5 (see :func:`rocketlib.figures.stage_count_figure`).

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
    }
    return Explorer(_StageCountPlot(), controls)
