"""Figures of staging: Figs 13.4 and 13.8 (with their plot classes for the live explorers)
and optimal against restricted staging.

Part of :mod:`rocketlib.figures`, which re-exports every public name.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.ticker import LogLocator, MaxNLocator, NullFormatter, StrMethodFormatter

from rocketlib._validation import (
    InfeasibleDesignError,
    as_float_array,
    require_int_at_least,
    require_open_unit,
    require_positive,
)
from rocketlib.examples import EXAMPLE_13_7
from rocketlib.figures.style import (
    _BLUE,
    _INK,
    _ORANGE,
    _SMALL_SIZE,
    COLORS,
    NARROW_WIDTH,
    WIDTH,
    _figure,
    _message,
    _pin_labels,
    _style,
)
from rocketlib.staging import (
    burnout_velocity_limit,
    mass_ratio,
    optimal_staging,
    restricted_staging,
)

_ROUND_TICKS = MaxNLocator(nbins=6, steps=[1, 2, 2.5, 5, 10])


class PayloadRatioPlot:
    """Fig. 13.4: v_bo / (Isp g0) = ln n against lambda, one curve per structural ratio.

    Built once; :meth:`update` moves the curves. With ``payload_ratio`` given it
    also marks each curve at that payload ratio.

    Parameters
    ----------
    narrow : bool, optional
        Draw it 3.5 in wide, for a phone's screen (the book's figure is 7 in wide).

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure that :meth:`update` redraws.
    readings : list of (float, float)
        (structural ratio, v_bo / (Isp g0)) at the marked payload ratio, one per
        curve; empty when no point is marked.
    message : matplotlib.text.Text
        The message shown in the figure; its text is empty when there is none.
    dynamic : list of matplotlib.artist.Artist
        The artists :meth:`update` changes while the axes and the legend stay as they
        are (see :meth:`background`): a live view redraws only these over the rest.
    """

    def __init__(self, *, narrow=False):
        self.figure = _figure(3.6, width=NARROW_WIDTH if narrow else WIDTH,
                              margins=(0.62, 0.2, 0.52, 0.15, 0.0))
        self.ax = self.figure.add_subplot()
        _style(self.ax, r"payload ratio $\lambda = m_{PL} / (m_E + m_p)$",
               r"dimensionless burnout speed $v_{bo} / (I_{sp}\, g_0)$")
        _pin_labels(self.ax)
        self.lines = []
        self.legend = None
        self.legend_for = None  # the structural ratios the legend was made for
        self.message = _message(self.ax)
        self.point_marks = self.ax.plot([], [], "o", color=_INK, ms=6, zorder=4,
                                        markeredgecolor="white", visible=False)[0]
        self.readings = []
        self.dynamic = [self.point_marks, self.message]  # and each curve, as it is made

    def background(self):
        """What the figure shows besides :attr:`dynamic`: the axes' limits and the legend."""
        return (*self.ax.get_xlim(), *self.ax.get_ylim(), id(self.legend))

    def _line(self, k):
        while len(self.lines) <= k:
            color = COLORS[len(self.lines) % len(COLORS)]
            self.lines.append(self.ax.plot([], [], color=color, lw=2.0)[0])
            self.dynamic.append(self.lines[-1])
        return self.lines[k]

    def update(self, *, structural_ratios, max_payload_ratio, payload_ratio=None):
        """Redraw for these structural ratios and payload-ratio range (see payload_ratio_figure).

        ``payload_ratio`` (>= 0), if given, is the lambda at which each curve is
        marked and read off into :attr:`readings`.
        """
        max_payload_ratio = require_positive("max_payload_ratio", max_payload_ratio)
        if payload_ratio is not None and payload_ratio < 0:
            raise ValueError(f"payload_ratio must be >= 0, got {payload_ratio}")
        if isinstance(structural_ratios, str) or np.ndim(structural_ratios) != 1:
            raise ValueError(f"structural_ratios must be a sequence of numbers, "
                             f"got {structural_ratios!r}")
        eps_values = sorted({require_open_unit(f"structural_ratios[{k}]", eps)
                             for k, eps in enumerate(structural_ratios)})
        payload_ratios = np.linspace(0.0, max_payload_ratio, 201)
        top = 0.0
        for k, eps in enumerate(eps_values):
            speed = np.log([mass_ratio(lam, eps) for lam in payload_ratios])  # Eq. (13.39)
            line = self._line(k)
            line.set_data(payload_ratios, speed)
            line.set_label(rf"$\varepsilon$ = {eps:g}")
            line.set_visible(True)
            top = max(top, speed[0])
        for line in self.lines[len(eps_values):]:
            line.set_data([], [])
            line.set_visible(False)
        if payload_ratio is None:
            self.readings = []
        else:
            self.readings = [(eps, math.log(mass_ratio(payload_ratio, eps)))
                             for eps in eps_values]
        self.point_marks.set_data([payload_ratio] * len(self.readings),
                                  [speed for _, speed in self.readings])
        self.point_marks.set_visible(bool(self.readings))
        if self.legend is not None and self.legend_for != eps_values:
            self.legend.remove()
            self.legend = None
        if eps_values:
            self.message.set_text("")
            if self.legend is None:  # a new legend only for new curves: it is slow to make
                self.legend = self.ax.legend(
                    handles=self.lines[: len(eps_values)],
                    title=r"structural ratio $\varepsilon$", fontsize=_SMALL_SIZE,
                    title_fontsize=_SMALL_SIZE, frameon=False, loc="upper right",
                )
                self.legend_for = eps_values
            self.ax.set_ylim(0.0, 1.05 * top)
        else:
            self.message.set_text("Choose at least one structural ratio.")
            self.ax.set_ylim(0.0, 1.0)
        self.ax.set_xlim(0.0, max_payload_ratio)


def payload_ratio_figure(structural_ratios=(0.05, 0.1, 0.15, 0.2, 0.3), max_payload_ratio=0.5):
    """Dimensionless burnout speed against payload ratio, Fig. 13.4.

    ``v_bo / (Isp g0) = ln n = ln((1 + lambda) / (eps + lambda))``, Eq. (13.39)
    with the mass ratio of Eq. (13.38), one curve per structural ratio eps. At
    lambda = 0 (no payload) a curve starts at ln(1/eps).

    Parameters
    ----------
    structural_ratios : sequence of float, optional
        The structural ratios eps to draw, each in (0, 1); an empty sequence
        draws a message instead.
    max_payload_ratio : float, optional
        Right end of the payload-ratio axis, > 0 (0.5).

    Returns
    -------
    matplotlib.figure.Figure
        One axes with a labelled curve per structural ratio.
    """
    plot = PayloadRatioPlot()
    plot.update(structural_ratios=structural_ratios, max_payload_ratio=max_payload_ratio)
    return plot.figure




# --------------------------------------------------------------------------------------------
# Fig. 13.8: burnout speed against number of stages (interactive)
# --------------------------------------------------------------------------------------------

class StageCountPlot:
    """Fig. 13.8: v_bo of N similar stages, Eq. (13.59), and its limit, Eq. (13.61).

    Built once; :meth:`update` moves the markers. With ``stages`` given it also
    rings the marker of that number of stages.

    Parameters
    ----------
    narrow : bool, optional
        Draw it 3.5 in wide, for a phone's screen (the book's figure is 7 in wide).

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure that :meth:`update` redraws.
    speeds : numpy.ndarray
        Burnout speed of 1, 2, ... ``max(max_stages, stages)`` stages [m/s].
    limit : float
        The burnout speed of infinitely many stages [m/s].
    stages : int or None
        The number of stages ringed, as last given to :meth:`update`.
    dynamic : list of matplotlib.artist.Artist
        The artists :meth:`update` changes while the axes keep their limits (see
        :meth:`background`): a live view redraws only these over the rest.
    """

    def __init__(self, *, narrow=False):
        self.figure = _figure(3.4, width=NARROW_WIDTH if narrow else WIDTH,
                              margins=(0.62, 0.2, 0.52, 0.15, 0.0))
        self.ax = self.figure.add_subplot()
        _style(self.ax, "number of stages $N$", r"burnout speed $v_{bo}$ [km/s]")
        _pin_labels(self.ax)
        self.ax.xaxis.set_major_locator(MaxNLocator(integer=True, min_n_ticks=1))
        self.limit_line = self.ax.axhline(np.nan, color=_ORANGE, lw=1.5, ls="--")
        note = {"fontsize": _SMALL_SIZE, "color": "#b06f00", "ha": "right", "va": "bottom",
                "textcoords": "offset points"}
        self.limit_text = self.ax.annotate("", xy=(0.98, 0.0),
                                           xycoords=self.ax.get_yaxis_transform(),
                                           xytext=(0.0, 3.0), **note)
        # The symbol sits left of the value as a separate, unchanging text: mathtext is
        # parsed once, not on every redraw.
        self.limit_symbol = self.ax.annotate(r"$v_{bo})_\infty$ =", xy=(0.0, 0.0),
                                             xycoords=self.limit_text, xytext=(-3.0, 0.0),
                                             **note)
        self.speed_line, = self.ax.plot([], [], "o", color=_BLUE, ms=7,
                                        markeredgecolor="white")
        self.point_mark, = self.ax.plot([], [], "o", ms=13, mfc="none", mec=_INK, mew=1.5,
                                        zorder=4)
        self.speeds, self.limit, self.stages = np.array([]), math.nan, None
        self.dynamic = [self.limit_line, self.limit_text, self.limit_symbol, self.speed_line,
                        self.point_mark]

    def background(self):
        """What the figure shows besides :attr:`dynamic`: the axes' limits."""
        return (*self.ax.get_xlim(), *self.ax.get_ylim())

    def update(self, *, isp, payload_fraction, structural_ratio, max_stages, stages=None):
        """Redraw for these stage data (see stage_count_figure).

        ``stages`` (an int >= 1), if given, is the number of stages whose marker
        is ringed; :attr:`speeds` then reaches at least that far.
        """
        max_stages = require_int_at_least("max_stages", max_stages, 1)
        if stages is not None:
            stages = require_int_at_least("stages", stages, 1)
        self.stages = stages
        counts = np.arange(1, max(max_stages, stages or 1) + 1)
        self.speeds = np.array([
            restricted_staging(n, isp=isp, structural_ratio=structural_ratio,
                               payload_fraction=payload_fraction, payload_mass=1.0).burnout_velocity
            for n in counts
        ])
        self.limit = burnout_velocity_limit(isp, structural_ratio=structural_ratio,
                                            payload_fraction=payload_fraction)
        speed, limit = self.speeds[:max_stages] / 1e3, self.limit / 1e3
        self.speed_line.set_data(counts[:max_stages], speed)
        if stages is not None and stages <= max_stages:
            self.point_mark.set_data([stages], [speed[stages - 1]])
        else:
            self.point_mark.set_data([], [])
        self.limit_line.set_ydata([limit, limit])
        self.limit_text.xy = (0.98, limit)
        self.limit_text.set_text(f"{limit:.3f} km/s, Eq. (13.61)")
        low = speed[0]
        self.ax.set_xlim(0.5, max_stages + 0.5)
        # out to round ticks (so that the limits stay put over small changes: a live figure
        # redraws its points over axes drawn before), with room for the limit's label
        ticks = _ROUND_TICKS.tick_values(low - 0.1 * (limit - low), limit + 0.12 * (limit - low))
        self.ax.set_ylim(ticks[0], ticks[-1])


def stage_count_figure(isp=350.0, payload_fraction=0.05, structural_ratio=0.15, max_stages=10):
    """Burnout speed of N similar stages against N, Fig. 13.8.

    Markers are Eq. (13.59) (:func:`rocketlib.restricted_staging`); the dashed
    line is the limit for infinitely many stages, Eq. (13.61)
    (:func:`rocketlib.burnout_velocity_limit`), labelled with its value. The
    defaults are those of Examples 13.4 and 13.5.

    Parameters
    ----------
    isp : float, optional
        Specific impulse of every stage [s] (350 s).
    payload_fraction : float, optional
        Overall payload fraction pi_PL = m_PL / m0, in (0, 1) (0.05).
    structural_ratio : float, optional
        Structural ratio eps of every stage, in (0, 1) (0.15).
    max_stages : int, optional
        Largest number of stages drawn, >= 1 (10).

    Returns
    -------
    matplotlib.figure.Figure
        Burnout speed [km/s] against N.
    """
    plot = StageCountPlot()
    plot.update(isp=isp, payload_fraction=payload_fraction, structural_ratio=structural_ratio,
                max_stages=max_stages)
    return plot.figure




# --------------------------------------------------------------------------------------------
# Figs. 13.5-13.7: tandem and parallel staging (diagrams)
# --------------------------------------------------------------------------------------------


def staging_comparison_figure(isp=EXAMPLE_13_7.isp, structural_ratio=EXAMPLE_13_7.structural_ratio,
                              payload_mass=EXAMPLE_13_7.payload_mass,
                              burnout_velocity=EXAMPLE_13_7.burnout_velocity,
                              velocity_range=(6e3, 14e3)):
    """Liftoff mass against burnout speed: optimal staging and restricted staging.

    The solid curve is the lightest vehicle built from the given stages that
    carries ``payload_mass`` to each burnout speed (optimal staging,
    :func:`rocketlib.optimal_staging`, Eqs. 13.86-13.88; Example 13.7 by
    default). The dashed curve is the restricted vehicle of Section 13.5 with
    as many similar stages, each with the mean specific impulse and structural
    ratio of the given ones (:func:`rocketlib.restricted_staging`, Eq. 13.59,
    with m0 = m_PL / pi_PL; 350 s and 0.15 by default, the stages of Examples
    13.4 and 13.5). At low speeds the optimum may leave a stage idle (no
    propellant, n = 1): the solid curve goes on through those speeds, and stops
    only where no split of the given stages reaches the speed. Both are marked
    at ``burnout_velocity``.

    Parameters
    ----------
    isp : sequence of float, optional
        Specific impulse of each stage, stage 1 first [s].
    structural_ratio : sequence of float, optional
        Structural ratio of each stage, stage 1 first, each in (0, 1).
    payload_mass : float, optional
        Payload mass m_PL [kg] (5000 kg).
    burnout_velocity : float, optional
        Burnout speed at which both vehicles are marked [m/s] (10 km/s).
    velocity_range : (float, float), optional
        Burnout speeds drawn [m/s].

    Returns
    -------
    matplotlib.figure.Figure
        Liftoff mass [t] (log scale) against burnout speed [km/s].
    """
    isp = as_float_array("isp", isp)
    eps = as_float_array("structural_ratio", structural_ratio, length=isp.size)
    payload_mass = require_positive("payload_mass", payload_mass)
    low, high = (float(v) for v in as_float_array("velocity_range", velocity_range, length=2))
    if not 0 < low < high:
        raise ValueError(f"velocity_range must be an increasing pair of speeds > 0, "
                         f"got {velocity_range}")
    n_stages = isp.size

    def optimal_mass(speed):
        try:
            return optimal_staging(speed, isp=isp, structural_ratio=eps,
                                   payload_mass=payload_mass).total_mass
        except InfeasibleDesignError:
            return np.nan

    speeds = np.linspace(low, high, 201)
    optimal = np.array([optimal_mass(v) for v in speeds])
    mean_isp, mean_eps = float(np.mean(isp)), float(np.mean(eps))
    # Restricted staging, traced by its payload fraction: the burnout speed falls as it grows.
    restricted = [restricted_staging(n_stages, isp=mean_isp, structural_ratio=mean_eps,
                                     payload_fraction=pi, payload_mass=payload_mass)
                  for pi in np.geomspace(0.999, 1e-6, 600)]
    restricted_speed = np.array([r.burnout_velocity for r in restricted])
    restricted_mass = np.array([r.total_mass for r in restricted])

    fig = _figure(3.6)
    ax = fig.add_subplot()
    _style(ax, r"burnout speed $v_{bo}$ [km/s]", r"liftoff mass $m_0$ [t]")
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(StrMethodFormatter("{x:,.0f}"))
    ax.yaxis.set_minor_formatter(NullFormatter())

    def per_stage(values):
        return "/".join(f"{v:g}" for v in values)

    ax.plot(speeds / 1e3, optimal / 1e3, color=_BLUE, lw=2.2,
            label=rf"optimal staging: $I_{{sp}}$ = {per_stage(isp)} s, "
                  rf"$\varepsilon$ = {per_stage(eps)}")
    ax.plot(restricted_speed / 1e3, restricted_mass / 1e3, color=_ORANGE, lw=2.0, ls="--",
            label=rf"restricted staging: {n_stages} similar stages, $I_{{sp}}$ = {mean_isp:g} s, "
                  rf"$\varepsilon$ = {mean_eps:g}")
    marks = (
        (optimal_mass(burnout_velocity), _BLUE, _BLUE, (8, -12), "left"),
        (np.interp(burnout_velocity, restricted_speed, restricted_mass, left=np.nan,
                   right=np.nan), _ORANGE, "#b06f00", (-8, 6), "right"),
    )
    for mass, color, text_color, offset, align in marks:
        if np.isfinite(mass):
            point = (burnout_velocity / 1e3, mass / 1e3)
            ax.plot(*point, "o", color=color, ms=7, markeredgecolor="white", zorder=4)
            ax.annotate(f"{mass / 1e3:,.1f} t", xy=point, xytext=offset,
                        textcoords="offset points", color=text_color, fontsize=_SMALL_SIZE,
                        ha=align)
    shown = (restricted_speed >= low) & (restricted_speed <= high)
    drawn = np.concatenate([optimal[np.isfinite(optimal)], restricted_mass[shown]])
    ax.set_xlim(low / 1e3, high / 1e3)
    ax.set_ylim(0.8 * drawn.min() / 1e3, 1.6 * drawn.max() / 1e3)
    ax.legend(fontsize=_SMALL_SIZE, frameon=False, loc="upper left",
              title=f"payload $m_{{PL}}$ = {payload_mass:,.0f} kg", title_fontsize=_SMALL_SIZE,
              alignment="left")
    return fig
