"""The three explorers of the book (Figs 13.3, 13.4, 13.8) and their registry, EXPLORERS.

Part of :mod:`rocketlib.widgets`, which re-exports every public name. Each explorer is
declared once, as a :class:`LiveFigure`: its figure's id and number in the book, its
controls at the chapter's values (the defaults of the figure function), the plot class
that draws it and the readout of its results. Jupyter and the live book both build their
explorers from here.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass, field

from rocketlib.figures import (
    GravityTurnPlot,
    PayloadRatioPlot,
    StageCountPlot,
    gravity_turn_figure,
    payload_ratio_figure,
    stage_count_figure,
)
from rocketlib.tables import fixed
from rocketlib.widgets.model import Control, Explorer

# The range of the logarithmic pitchover slider, in 90 deg - gamma_0 [deg]: from nearly
# straight up (the number box reaches 90 deg exactly) to a pitchover 80 deg off vertical,
# beyond where any vehicle the sliders can set up falls back (tests/unit/test_widgets.py).
TILT_RANGE_DEG = (1e-3, 80.0)


@dataclass(frozen=True)
class LiveFigure:
    """A figure of the book that readers can explore: everything its explorer is made of.

    Attributes
    ----------
    figure_id : str
        The figure's name in the book (its HTML id), e.g. "fig-13-3".
    number : str
        Its number in the chapter, e.g. "13.3".
    title : str
        What it shows, e.g. "the gravity turn".
    controls : tuple of Control
        Its controls, at the values the explorer starts at: the chapter's.
    plot : type
        The plot class of :mod:`rocketlib.figures` that draws it.
    readout : callable
        ``readout(plot)`` -> rows of (label, text), the results drawn.
    fixed : dict
        Parameters of the plot held at these values.
    links : dict
        For the controls that move with another: see :class:`Explorer`.
    """

    figure_id: str
    number: str
    title: str
    controls: tuple
    plot: type
    readout: Callable
    fixed: dict = field(default_factory=dict)
    links: dict = field(default_factory=dict)

    def explorer(self, *, narrow=False):
        """A new :class:`Explorer` of this figure, at the chapter's values.

        Parameters
        ----------
        narrow : bool, optional
            Lay the figure out for a phone's screen, 3.5 in wide (the book's is 7 in).
        """
        return Explorer(self.plot(narrow=narrow), self.controls, number=self.number,
                        title=self.title, readout=self.readout, fixed=self.fixed,
                        links=self.links)


def _defaults(function):
    """The keyword defaults of a figure function: the chapter's values."""
    return {name: p.default for name, p in inspect.signature(function).parameters.items()}


def _slider(name, label, value, low, high, step, fmt, unit="", **options):
    return Control(name, label, "slider", value, low, high, step, fmt, unit, **options)


# --- Fig. 13.3 -----------------------------------------------------------------------------

def _gravity_turn_readout(plot):
    r = plot.result
    if r is None:
        return [("", " ".join(plot.message.get_text().split()))]
    max_q = ("max q:", f"{r.max_q / 1e3:.1f} kPa at t = {r.max_q_time:.1f} s "
                       f"(h = {fixed(r.max_q_altitude / 1e3, 2)} km)")
    if r.impacted:
        return [("falls back:", f"impact at t = {r.impact_time:.1f} s, "
                                f"x = {fixed(r.downrange[-1] / 1e3, 1)} km"), max_q]
    return [("burnout:", f"t = {r.burnout_time:.1f} s, v = {r.burnout_speed / 1e3:.3f} km/s, "
                         f"γ = {fixed(r.burnout_gamma_deg, 2)}°, "
                         f"h = {fixed(r.burnout_altitude / 1e3, 1)} km, "
                         f"x = {fixed(r.burnout_downrange / 1e3, 1)} km"), max_q]


_TURN = _defaults(gravity_turn_figure)
_LOW_TILT, _HIGH_TILT = TILT_RANGE_DEG

GRAVITY_TURN = LiveFigure(
    "fig-13-3", "13.3", "the gravity turn",
    controls=(
        # gamma_0 is sensitive: a box that takes it to 0.001 deg, and a logarithmic slider of
        # the tilt 90 deg - gamma_0, which spends as much track on 0.01-0.1 deg as on 1-10 deg
        Control("pitchover_angle_deg", "pitchover angle γ₀ [deg]", "number",
                _TURN["pitchover_angle_deg"], 90.0 - _HIGH_TILT, 90.0, 0.001, ".10g", "deg"),
        Control("pitchover_tilt_deg", "tilt 90° − γ₀ [deg]", "log-slider",
                90.0 - _TURN["pitchover_angle_deg"], _LOW_TILT, _HIGH_TILT, 0.005, ".3g",
                "deg", linked="pitchover_angle_deg"),
        _slider("pitchover_altitude", "pitchover altitude h_p [m]", _TURN["pitchover_altitude"],
                10.0, 1000.0, 10.0, ".0f", "m"),
        _slider("thrust_to_weight", "liftoff thrust/weight T/(m₀g₀)", _TURN["thrust_to_weight"],
                0.8, 3.0, 0.05, ".2f"),
        _slider("isp", "specific impulse Isp [s]", _TURN["isp"], 200.0, 500.0, 5.0, ".0f", "s"),
        _slider("mass_ratio", "mass ratio n = m₀/m_f", _TURN["mass_ratio"], 1.5, 15.0, 0.1,
                ".1f"),
        _slider("diameter", "diameter d [m]", _TURN["diameter"], 1.0, 10.0, 0.1, ".1f", "m"),
        _slider("drag_coefficient", "drag coefficient C_D", _TURN["drag_coefficient"], 0.0,
                1.5, 0.05, ".2f"),
    ),
    plot=GravityTurnPlot,
    readout=_gravity_turn_readout,
    fixed={"m0": _TURN["m0"]},
    links={"pitchover_tilt_deg": (lambda tilt: round(90.0 - tilt, 6),
                                  lambda angle: 90.0 - angle)},
)


# --- Fig. 13.4 -----------------------------------------------------------------------------

def _payload_ratio_readout(plot):
    if not plot.readings:
        return [("", plot.message.get_text())]
    return [(f"ε = {eps:g}:", f"v_bo/(Isp g₀) = {speed:.3f}") for eps, speed in plot.readings]


_PAYLOAD = _defaults(payload_ratio_figure)
_CHOICES = sorted({0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, *_PAYLOAD["structural_ratios"]})

PAYLOAD_RATIO = LiveFigure(
    "fig-13-4", "13.4", "burnout speed against payload ratio",
    controls=(
        Control("structural_ratios", "structural ratios ε", "choices",
                tuple(_PAYLOAD["structural_ratios"]),
                options=tuple((f"ε = {eps:g}", eps) for eps in _CHOICES)),
        _slider("max_payload_ratio", "largest payload ratio λ", _PAYLOAD["max_payload_ratio"],
                0.05, 2.0, 0.05, ".2f"),
        _slider("payload_ratio", "read off at payload ratio λ", 0.1, 0.0, 2.0, 0.01, ".2f",
                max_from="max_payload_ratio"),
    ),
    plot=PayloadRatioPlot,
    readout=_payload_ratio_readout,
)


# --- Fig. 13.8 -----------------------------------------------------------------------------

def _stage_count_readout(plot):
    n = plot.stages
    speed = plot.speeds[n - 1]
    return [(f"{n} stage{'s' if n > 1 else ''}:",
             f"v_bo = {speed / 1e3:.3f} km/s, {speed / plot.limit:.1%} of the limit"),
            ("infinitely many stages:", f"v_bo = {plot.limit / 1e3:.3f} km/s, Eq. (13.61)")]


_STAGES = _defaults(stage_count_figure)

STAGE_COUNT = LiveFigure(
    "fig-13-8", "13.8", "burnout speed against number of stages",
    controls=(
        _slider("isp", "specific impulse Isp [s]", _STAGES["isp"], 200.0, 500.0, 5.0, ".0f", "s"),
        _slider("payload_fraction", "payload fraction π_PL = m_PL/m₀",
                _STAGES["payload_fraction"], 0.01, 0.3, 0.01, ".2f"),
        _slider("structural_ratio", "structural ratio ε", _STAGES["structural_ratio"], 0.02,
                0.5, 0.01, ".2f"),
        _slider("max_stages", "largest number of stages N", _STAGES["max_stages"], 1, 20, 1,
                "d"),
        _slider("stages", "read off at N stages", 2, 1, 20, 1, "d", max_from="max_stages"),
    ),
    plot=StageCountPlot,
    readout=_stage_count_readout,
)


EXPLORERS = {live.figure_id: live for live in (GRAVITY_TURN, PAYLOAD_RATIO, STAGE_COUNT)}
"""The registry: each explorable figure's id in the book -> its :class:`LiveFigure`."""
