"""The figures of Chapter 13, each a plain function that returns a matplotlib Figure.

Every function builds a new :class:`matplotlib.figure.Figure` directly, without
pyplot, so nothing is registered in pyplot's global state and nothing is shown
on its own: a notebook displays the returned figure (as the last expression of
a cell, or with ``display(fig)``), and an instructor can ``fig.savefig(...)`` it
at print quality. The figures render as PNG in Jupyter whether or not the
inline backend is active (they carry their own ``_repr_png_``).

The keyword parameters default to the chapter's values. Axes carry the quantity
and its SI unit (km and kN are used for display), colours come from the
colour-blind-safe ``petroff10`` palette, and the figures are sized for a book's
text width (7 in) with text of at least 9 pt.

The interactive figures (13.3, 13.4, 13.8) are each drawn by a small public class
(:class:`GravityTurnPlot`, :class:`PayloadRatioPlot`, :class:`StageCountPlot`) that
creates the figure once and redraws it in place with ``update(**params)``;
:mod:`rocketlib.widgets` drives the same classes from sliders. Settings of the
gravity turn with no solution (a thrust-to-weight ratio of 1 or less, or a
vehicle that falls back to the ground) show a short message in the axes rather
than raising.

Figures use the physics modules; the physics never imports this module.
"""

from __future__ import annotations

import io
import math
import textwrap

import numpy as np
from matplotlib import patches
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import LogLocator, MaxNLocator, NullFormatter, StrMethodFormatter

from rocketlib._validation import (
    InfeasibleDesignError,
    as_float_array,
    require_int_at_least,
    require_open_unit,
    require_positive,
)
from rocketlib.atmosphere import pressure
from rocketlib.constants import G0
from rocketlib.examples import EXAMPLE_13_2, EXAMPLE_13_3, EXAMPLE_13_3_PROGRAM, EXAMPLE_13_7
from rocketlib.staging import (
    burnout_velocity_limit,
    mass_ratio,
    optimal_staging,
    restricted_staging,
)
from rocketlib.thrust import thrust
from rocketlib.trajectory import simulate_gravity_turn

__all__ = [
    "GravityTurnPlot",
    "PayloadRatioPlot",
    "StageCountPlot",
    "ascent_figure",
    "delta_v_budget_figure",
    "forces_diagram",
    "gravity_turn_figure",
    "lagrange_figure",
    "parallel_stack_diagram",
    "payload_ratio_figure",
    "pitchover_sensitivity_figure",
    "stack_diagram",
    "stage_count_figure",
    "staging_comparison_figure",
    "thrust_altitude_figure",
    "thrust_derivation_diagram",
]

WIDTH = 7.0
"""Width of a full-width figure [in], the book's text width."""

DPI = 100
"""Resolution of the figures on screen [dots per inch]; 7 in are 700 px."""

COLORS = (
    "#3f90da", "#ffa90e", "#bd1f01", "#94a4a2", "#832db6",
    "#a96b59", "#e76300", "#b9ac70", "#717581", "#92dadd",
)
"""matplotlib's ``petroff10`` colour cycle (colour-blind safe), in its order."""

_BLUE, _ORANGE, _RED, _GREY, _PURPLE = COLORS[:5]
_INK = "#222222"
_LABEL_SIZE = 10  # axis labels and annotations [pt]
_SMALL_SIZE = 9  # tick labels, legends, notes [pt]


class _BookFigure(Figure):
    """A Figure that Jupyter shows as PNG even when no pyplot backend is active.

    IPython's inline backend registers a PNG formatter for Figures only once
    pyplot has loaded it; a figure made without pyplot would otherwise show
    only its text repr. When that formatter is registered it takes precedence
    over this method, so nothing is shown twice.
    """

    def _repr_png_(self):
        buffer = io.BytesIO()
        self.savefig(buffer, format="png", bbox_inches="tight")
        return buffer.getvalue()


def _figure(height, *, margins=None):
    """A new book-width figure ``height`` inches tall, laid out by constrained layout.

    ``margins`` = (left, right, bottom, top, wspace) fixes the subplot layout
    instead (sides in inches, wspace as a fraction of the axes width): the
    interactive figures redraw far faster without a layout engine.
    """
    if margins is None:
        return _BookFigure(figsize=(WIDTH, height), dpi=DPI, layout="constrained")
    fig = _BookFigure(figsize=(WIDTH, height), dpi=DPI)
    left, right, bottom, top, wspace = margins
    fig.subplots_adjust(left=left / WIDTH, right=1 - right / WIDTH, bottom=bottom / height,
                        top=1 - top / height, wspace=wspace)
    return fig


def _style(ax, xlabel, ylabel):
    """Label the axes and strip them of what carries no information."""
    ax.set_xlabel(xlabel, fontsize=_LABEL_SIZE)
    ax.set_ylabel(ylabel, fontsize=_LABEL_SIZE)
    ax.tick_params(labelsize=_SMALL_SIZE)
    ax.spines[["top", "right"]].set_visible(False)


def _pin_labels(ax, below=0.3, left=0.42):
    """Fix the axis labels ``below`` and ``left`` inches off the axes, and keep them there.

    matplotlib otherwise re-places them on every draw by measuring the tick labels,
    which costs a redraw of an interactive figure (fixed margins) about a sixth of
    its time. The offsets leave room for tick labels of up to four digits.
    """
    width, height = ax.get_position().size * ax.figure.get_size_inches()
    ax.xaxis.set_label_coords(0.5, -below / height)
    ax.yaxis.set_label_coords(-left / width, 0.5)


def _panel_title(ax, text):
    """A title at the axes' top left, as a plain text: Axes titles are re-placed on every
    draw, which an interactive figure cannot afford."""
    ax.annotate(text, xy=(0.0, 1.0), xycoords="axes fraction", xytext=(0.0, 5.0),
                textcoords="offset points", fontsize=_LABEL_SIZE, ha="left", va="bottom")


def _message(ax):
    """An empty text in the middle of ``ax``, for 'no solution' messages."""
    return ax.text(
        0.5, 0.6, "", transform=ax.transAxes, ha="center", va="center", fontsize=_LABEL_SIZE,
        color=_RED, zorder=5,
        bbox={"boxstyle": "round,pad=0.4", "facecolor": "white", "edgecolor": _RED},
    )


def _arrow(ax, start, end, label, label_at, color=_INK, width=1.6):
    """Draw an arrow from ``start`` to ``end`` and its ``label`` at ``label_at`` (data)."""
    ax.annotate(
        "", xy=end, xytext=start,
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": width, "mutation_scale": 14,
                    "shrinkA": 0, "shrinkB": 0},
    )
    ax.text(*label_at, label, color=color, fontsize=12, ha="center", va="center")


def _diagram(xlim, ylim, scale):
    """A figure without axes lines showing ``xlim`` x ``ylim`` at ``scale`` inches per unit.

    The figure is sized to the drawing, so both directions have the same scale.
    """
    fig = _BookFigure(figsize=(scale * (xlim[1] - xlim[0]), scale * (ylim[1] - ylim[0])),
                      dpi=DPI)
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_axis_off()
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    return fig, ax


# --------------------------------------------------------------------------------------------
# Fig. 13.1: forces on a launch vehicle on its ascent
# --------------------------------------------------------------------------------------------

def _bezier(points, s):
    """Points of the cubic Bezier curve with control ``points`` at parameters ``s``."""
    p0, p1, p2, p3 = (np.asarray(p, dtype=float) for p in points)
    s = np.asarray(s, dtype=float)[:, None]
    return ((1 - s) ** 3 * p0 + 3 * (1 - s) ** 2 * s * p1 + 3 * (1 - s) * s**2 * p2
            + s**3 * p3)


def _bezier_derivatives(points, s):
    """First and second derivatives of the cubic Bezier curve at the parameter ``s``."""
    p0, p1, p2, p3 = (np.asarray(p, dtype=float) for p in points)
    first = 3 * ((1 - s) ** 2 * (p1 - p0) + 2 * (1 - s) * s * (p2 - p1) + s**2 * (p3 - p2))
    second = 6 * ((1 - s) * (p2 - 2 * p1 + p0) + s * (p3 - 2 * p2 + p1))
    return first, second


def _unit(vector):
    vector = np.asarray(vector, dtype=float)
    return vector / np.hypot(*vector)


def _rocket_outline(centre, axis, length=1.7, width=0.42):
    """Corners of a small rocket silhouette centred at ``centre``, nose along ``axis``."""
    t = _unit(axis)
    n = np.array([-t[1], t[0]])
    half, w, fin = length / 2, width / 2, 0.18
    shape = [(-half, -w), (-half - 0.1, -w - fin), (-half + 0.32, -w), (half - 0.45, -w),
             (half, 0.0), (half - 0.45, w), (-half + 0.32, w), (-half - 0.1, w + fin),
             (-half, w)]
    return np.array([centre + a * t + b * n for a, b in shape])


def forces_diagram(show_center_of_curvature=True):
    """Forces on a launch vehicle in a gravity-turn ascent, Fig. 13.1 (a diagram).

    The vehicle flies along a curved path above a curved earth. Its thrust
    **T** acts along the velocity **v**, the drag **D** against it and the
    weight m**g** toward the earth's centre. The unit tangent u_t points along
    **v** and the unit normal u_n toward the centre of curvature C of the path,
    at the radius of curvature varrho (the book's symbol, so that rho stays the air
    density); the flight-path angle gamma is measured from the local horizontal
    and h is the altitude. These are the forces and
    directions that Eqs. (13.4)-(13.8) resolve.

    Parameters
    ----------
    show_center_of_curvature : bool, optional
        Also draw the centre of curvature C and the radius of curvature varrho
        (default True).

    Returns
    -------
    matplotlib.figure.Figure
        The diagram (no axes: it is a sketch, not to scale).
    """
    fig, ax = _diagram((-0.9, 13.1), (-1.3, 8.7), scale=WIDTH / 14)

    earth_radius = 25.0
    earth_centre = np.array([6.0, -earth_radius])
    ax.add_patch(patches.Circle(earth_centre, earth_radius, facecolor="#ece6d6",
                                edgecolor="#8c7b5a", lw=1.5, zorder=0))
    ax.text(10.0, -0.55, "earth's surface", fontsize=_SMALL_SIZE, color="#6d5f45",
            rotation=-9, ha="center", va="top")

    launch_x = 0.5
    launch = np.array([launch_x, math.sqrt(earth_radius**2 - (launch_x - 6.0) ** 2)])
    launch = launch + np.array([0.0, earth_centre[1]])
    control = [launch, launch + 4.2 * _unit(launch - earth_centre), np.array([2.5, 6.5]),
               np.array([12.3, 8.2])]
    ax.plot(*_bezier(control, np.linspace(0.0, 1.0, 200)).T, color=_BLUE, lw=1.6, zorder=1)

    def frame(s):
        """Point, unit tangent and unit normal (toward the concave side) at parameter s."""
        tangent = _unit(_bezier_derivatives(control, s)[0])
        return _bezier(control, [s])[0], tangent, np.array([tangent[1], -tangent[0]])

    point, tangent, normal = frame(0.86)
    ax.text(*(point - 0.3 * normal), "ascent trajectory", color=_BLUE, fontsize=_SMALL_SIZE,
            ha="center", va="center", rotation=math.degrees(math.atan2(tangent[1], tangent[0])),
            rotation_mode="anchor")

    # The vehicle at P: forces, velocity, flight-path angle and altitude.
    p, t_hat, n_hat = frame(0.62)
    radial = _unit(p - earth_centre)
    horizontal = np.array([radial[1], -radial[0]])
    ax.add_patch(patches.Polygon(_rocket_outline(p, t_hat), closed=True, facecolor="#5b5b5b",
                                 edgecolor=_INK, lw=1.0, zorder=3))
    nose, tail = p + 0.86 * t_hat, p - 0.85 * t_hat
    _arrow(ax, nose, nose + 1.9 * t_hat, color=_RED, width=2.2, label=r"$\mathbf{T}$",
           label_at=nose + 1.75 * t_hat - 0.38 * n_hat)
    _arrow(ax, tail, tail - 1.4 * t_hat, color=_PURPLE, width=2.2, label=r"$\mathbf{D}$",
           label_at=tail - 1.45 * t_hat - 0.38 * n_hat)
    _arrow(ax, p, p - 2.0 * radial, color=_INK, width=2.2, label=r"$m\mathbf{g}$",
           label_at=p - 2.1 * radial - 0.55 * horizontal)
    v_start = p - 0.7 * n_hat
    _arrow(ax, v_start, v_start + 2.2 * t_hat, color=_BLUE, width=1.4, label=r"$\mathbf{v}$",
           label_at=v_start + 2.35 * t_hat - 0.3 * n_hat)

    ax.plot(*np.array([p - 0.9 * horizontal, p + 3.6 * horizontal]).T, color=_GREY, lw=1.0,
            ls="--", zorder=1)
    ax.text(*(p + 3.7 * horizontal), "local horizontal", fontsize=_SMALL_SIZE,
            color="#5d6665", ha="left", va="center", rotation=math.degrees(
                math.atan2(horizontal[1], horizontal[0])), rotation_mode="anchor")
    start_deg = math.degrees(math.atan2(horizontal[1], horizontal[0]))
    end_deg = math.degrees(math.atan2(t_hat[1], t_hat[0]))
    ax.add_patch(patches.Arc(p, 3.0, 3.0, theta1=start_deg, theta2=end_deg, color=_INK, lw=1.0))
    mid = math.radians(0.5 * (start_deg + end_deg))
    ax.text(*(p + 1.78 * np.array([math.cos(mid), math.sin(mid)])), r"$\gamma$", fontsize=14,
            ha="center", va="center")

    # Altitude h: from the surface below P up to the local horizontal through P.
    foot = earth_centre + earth_radius * radial
    offset = 2.6 * horizontal
    ax.plot(*np.array([foot, foot + 1.1 * offset]).T, color=_GREY, lw=0.8)
    ax.plot(*np.array([p, foot]).T, color=_GREY, lw=0.8, ls=":", zorder=0)
    ax.annotate("", xy=p + offset, xytext=foot + offset,
                arrowprops={"arrowstyle": "<|-|>", "color": _INK, "lw": 1.0, "shrinkA": 0,
                            "shrinkB": 0, "mutation_scale": 10})
    ax.text(*(0.5 * (p + foot) + offset + 0.35 * horizontal), r"$h$", fontsize=14,
            ha="center", va="center")

    # The unit vectors and the centre of curvature at a second point Q of the path.
    q, tq, nq = frame(0.25)
    ax.plot(*q, "o", color=_INK, ms=4, zorder=4)
    _arrow(ax, q, q + 1.3 * tq, width=1.8, label=r"$\hat{\mathbf{u}}_t$",
           label_at=q + 1.25 * tq - 0.45 * nq)
    _arrow(ax, q, q + 1.3 * nq, width=1.8, label=r"$\hat{\mathbf{u}}_n$",
           label_at=q + 1.3 * nq + 0.4 * tq)
    if show_center_of_curvature:
        first, second = _bezier_derivatives(control, 0.25)
        rho = np.hypot(*first) ** 3 / abs(first[0] * second[1] - first[1] * second[0])
        centre = q + rho * nq
        ax.plot(*np.array([q + 1.4 * nq, centre]).T, color=_GREY, lw=0.9, ls=":")
        ax.plot(*centre, "o", color=_INK, ms=4)
        ax.text(*(centre + np.array([0.2, -0.05])), r"$C$", fontsize=13, ha="left",
                va="center")
        ax.text(*(q + 0.7 * rho * nq + 0.3 * tq), r"$\varrho$", fontsize=14, ha="center",
                va="center")
    return fig


# --------------------------------------------------------------------------------------------
# Fig. 13.2: the momentum balance behind the thrust equation
# --------------------------------------------------------------------------------------------

def _side_rocket(ax, x_tail, y, length, height, label=None, color="#5b5b5b"):
    """A rocket lying along +x: nozzle at ``x_tail``, nose at ``x_tail + length``.

    Returns the x of the nozzle exit plane and its half height.
    """
    nozzle, nose = 0.16 * length, 0.2 * length
    exit_half, throat_half, half = 0.36 * height, 0.18 * height, 0.5 * height
    body = [(x_tail + nozzle, y - half), (x_tail + length - nose, y - half),
            (x_tail + length, y), (x_tail + length - nose, y + half),
            (x_tail + nozzle, y + half)]
    bell = [(x_tail, y - exit_half), (x_tail + nozzle, y - throat_half),
            (x_tail + nozzle, y + throat_half), (x_tail, y + exit_half)]
    ax.add_patch(patches.Polygon(body, closed=True, facecolor=color, edgecolor=_INK, lw=1.0,
                                 zorder=3))
    ax.add_patch(patches.Polygon(bell, closed=True, facecolor="#8a8a8a", edgecolor=_INK,
                                 lw=1.0, zorder=3))
    if label:
        ax.text(x_tail + nozzle + 0.45 * (length - nozzle - nose), y, label, color="white",
                fontsize=_LABEL_SIZE + 1, ha="center", va="center", zorder=4)
    return x_tail, exit_half


def thrust_derivation_diagram():
    """The momentum balance that gives the thrust equation, Fig. 13.2 (a diagram).

    Panel (a): the system of rocket and propellant at time t, of mass m moving
    at v, and the same system at t + dt, when the rocket of mass m - dm moves at
    v + dv and the expelled element dm of exhaust moves backwards at v_e (all
    along the rocket's axis, the unit vector i). Panel (b): the pressures on the
    control volume around the rocket, the ambient p_a everywhere except over the
    nozzle exit area A_e, where the exhaust pressure p_e acts. The difference
    gives the pressure thrust (p_e - p_a) A_e of Eq. (13.16); the momentum
    balance of panel (a) is Eq. (13.9).

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel diagram (no axes: it is a sketch, not to scale).
    """
    fig, ax = _diagram((0.0, 14.0), (0.0, 6.6), scale=WIDTH / 14)
    big, title = 14, 12  # [pt]: legible at a phone's width too

    # (a) the system at t and at t + dt
    ax.text(0.1, 6.35, "(a) the system at $t$ and at $t + \\Delta t$", fontsize=title,
            ha="left", va="center")
    ax.text(0.1, 5.3, "$t$", fontsize=big, ha="left", va="center")
    _side_rocket(ax, 2.0, 4.9, 3.4, 0.95, label="$m$")
    _arrow(ax, (5.6, 4.9), (6.7, 4.9), r"$v$", label_at=(6.2, 5.35), color=_BLUE, width=1.8)
    ax.text(0.1, 3.35, "$t + \\Delta t$", fontsize=big, ha="left", va="center")
    _side_rocket(ax, 2.5, 2.2, 3.3, 0.9, label="$m - \\Delta m$")
    _arrow(ax, (6.0, 2.2), (6.9, 2.2), r"$v + \Delta v$", label_at=(6.45, 2.75), color=_BLUE,
           width=1.8)
    ax.add_patch(patches.Circle((1.55, 2.2), 0.28, facecolor=_ORANGE, edgecolor=_INK, lw=0.8,
                                zorder=3))
    ax.text(1.55, 1.6, r"$\Delta m$", fontsize=big, ha="center", va="center")
    _arrow(ax, (1.2, 2.2), (0.2, 2.2), r"$v_e$", label_at=(0.6, 2.65), color=_RED, width=1.8)
    _arrow(ax, (0.3, 0.55), (1.2, 0.55), r"$\hat{\mathbf{i}}$", label_at=(1.45, 0.62),
           width=1.2)
    ax.plot([7.25, 7.25], [0.3, 6.3], color=_GREY, lw=0.8)

    # (b) pressures on the control volume
    ax.text(7.45, 6.35, "(b) pressures on the control volume", fontsize=title,
            ha="left", va="center")
    y, x_tail, length, height = 3.4, 8.7, 3.9, 1.3
    x_exit, exit_half = _side_rocket(ax, x_tail, y, length, height)
    left, right, low, high = x_exit, x_tail + length + 0.25, y - 0.95, y + 0.95
    ax.add_patch(patches.Rectangle((left, low), right - left, high - low, fill=False,
                                   edgecolor=_INK, lw=1.0, ls="--", zorder=2))
    arrow = {"arrowstyle": "-|>", "lw": 1.1, "mutation_scale": 9, "shrinkA": 0, "shrinkB": 0}

    def push(start, end, color):
        ax.annotate("", xy=end, xytext=start, arrowprops={**arrow, "color": color})

    for x in np.linspace(left + 0.5, right - 0.4, 6):  # p_a on the top and the bottom
        push((x, high + 0.55), (x, high + 0.05), _PURPLE)
        push((x, low - 0.55), (x, low - 0.05), _PURPLE)
    for yy in np.linspace(low + 0.3, high - 0.3, 4):   # p_a on the nose end
        push((right + 0.55, yy), (right + 0.05, yy), _PURPLE)
    for yy in (low + 0.12, high - 0.12):               # p_a on the tail face beside the exit
        push((left - 0.55, yy), (left - 0.05, yy), _PURPLE)
    for yy in np.linspace(y - 0.8 * exit_half, y + 0.8 * exit_half, 3):  # p_e over A_e
        push((left - 0.75, yy), (left - 0.05, yy), _RED)
    ax.text(left + 0.5 * (right - left), high + 0.8, "$p_a$", color=_PURPLE, fontsize=big,
            ha="center", va="center")
    ax.text(left - 1.05, y, "$p_e$", color=_RED, fontsize=big, ha="right", va="center")
    ax.annotate("", xy=(left + 0.12, y + exit_half), xytext=(left + 0.12, y - exit_half),
                arrowprops={"arrowstyle": "<|-|>", "color": _INK, "lw": 0.9, "shrinkA": 0,
                            "shrinkB": 0, "mutation_scale": 7}, zorder=5)
    ax.text(left + 0.3, y - exit_half - 0.35, "$A_e$", fontsize=big, ha="left", va="center")
    ax.text(7.6, 1.0, "net pressure force:\n$(p_e - p_a)\\,A_e\\,\\hat{\\mathbf{i}}$",
            fontsize=title, ha="left", va="center")
    return fig


# --------------------------------------------------------------------------------------------
# Section 13.3: thrust of a fixed nozzle against altitude
# --------------------------------------------------------------------------------------------

def thrust_altitude_figure(mdot=EXAMPLE_13_2.printed["mass flow rate [kg/s]"].value, c_a=4000.0,
                           p_e=73e3, A_e=1.5, max_altitude=80e3):
    """Thrust of a fixed nozzle against altitude, Eq. (13.16) with the standard atmosphere.

    The jet thrust ``mdot c_a`` is the same at every altitude; the pressure
    thrust ``(p_e - p_a) A_e`` grows as the ambient pressure p_a of the standard
    atmosphere (:func:`rocketlib.pressure`) falls, from negative at sea level
    (where p_a > p_e) through zero where p_a = p_e to ``p_e A_e`` in vacuum.
    The right-hand scale reads the same curve as specific impulse,
    Isp = T / (mdot g0), Eq. (13.20).

    The default engine is sized like the one of Examples 13.2 and 13.3: the
    mass flow 244.1 kg/s of Example 13.2, an exhaust speed of 4000 m/s, an exit
    pressure of 73 kPa and an exit area of 1.5 m^2, which give its sea-level
    thrust of 933.91 kN (Isp 390 s) and 1085.9 kN in vacuum (Isp 453.5 s).

    Parameters
    ----------
    mdot : float, optional
        Exhaust mass flow rate [kg/s].
    c_a : float, optional
        Exhaust speed relative to the nozzle [m/s].
    p_e : float, optional
        Nozzle exit pressure [Pa].
    A_e : float, optional
        Nozzle exit area [m^2].
    max_altitude : float, optional
        Top of the altitude range [m] (80 km by default).

    Returns
    -------
    matplotlib.figure.Figure
        Thrust [kN] (and Isp [s]) against altitude [km].
    """
    max_altitude = require_positive("max_altitude", max_altitude)
    h = np.linspace(0.0, max_altitude, 401)
    total = thrust(mdot, c_a=c_a, p_e=p_e, p_a=pressure(h), A_e=A_e) / 1e3
    jet = thrust(mdot, c_a=c_a) / 1e3
    vacuum = thrust(mdot, c_a=c_a, p_e=p_e, p_a=0.0, A_e=A_e) / 1e3

    fig = _figure(3.4)
    ax = fig.add_subplot()
    _style(ax, "altitude $h$ [km]", "thrust $T$ [kN]")
    km = h / 1e3
    ax.plot(km, total, color=_BLUE, lw=2.0)
    ax.axhline(jet, color=_ORANGE, lw=1.4, ls="--")
    ax.axhline(vacuum, color=_GREY, lw=1.2, ls=":")
    x_text = km[-1]
    ax.text(x_text, total[-1] - 0.012 * (vacuum - total[0]),
            r"total thrust $\dot m c_a + (p_e - p_a)A_e$, Eq. (13.16)", color=_BLUE,
            fontsize=_SMALL_SIZE, ha="right", va="top")
    ax.text(x_text, jet, r"jet thrust $\dot m c_a$", color="#b06f00", fontsize=_SMALL_SIZE,
            ha="right", va="bottom")
    ax.text(x_text, vacuum, f"vacuum ($p_a = 0$): {vacuum:,.1f} kN", color="#5d6665",
            fontsize=_SMALL_SIZE, ha="right", va="bottom")
    ax.plot(0.0, total[0], "o", color=_BLUE, ms=5, clip_on=False)
    ax.annotate(f"sea level: {total[0]:,.1f} kN", xy=(0.0, total[0]), xytext=(12, -2),
                textcoords="offset points", fontsize=_SMALL_SIZE, color=_BLUE, va="top")
    p_sea, p_top = pressure(0.0), pressure(max_altitude)
    if p_top < p_e < p_sea:  # the altitude where the nozzle is matched, p_a = p_e
        h_match = np.interp(-p_e, -pressure(h), km)
        ax.axvline(h_match, color=_GREY, lw=0.8, ls="-", zorder=0)
        ax.annotate(f"$p_a = p_e$ at {h_match:.1f} km", xy=(h_match, jet), xytext=(6, -22),
                    textcoords="offset points", fontsize=_SMALL_SIZE, color="#5d6665")
    ax.set_xlim(0.0, km[-1])
    span = max(vacuum, jet) - min(total[0], jet)
    ax.set_ylim(min(total[0], jet) - 0.12 * span, max(vacuum, jet) + 0.12 * span)
    isp = ax.secondary_yaxis(
        "right", functions=(lambda t: t * 1e3 / (mdot * G0), lambda i: i * mdot * G0 / 1e3)
    )
    isp.set_ylabel(r"specific impulse $I_{sp}$ [s]", fontsize=_LABEL_SIZE)
    isp.tick_params(labelsize=_SMALL_SIZE)
    return fig


# --------------------------------------------------------------------------------------------
# Fig. 13.3: the gravity turn (interactive)
# --------------------------------------------------------------------------------------------

def _upper_limit(values):
    """An axis limit a little above the largest of ``values`` (>= 0).

    Values all below 1e-6 (a millimetre in km, rounding such as cos 90 deg) get the
    limit 1, so that a vertical ascent is not drawn on a 1e-17 km scale.
    """
    top = float(np.max(values))
    return 1.05 * top if top > 1e-6 else 1.0


class GravityTurnPlot:
    """Fig. 13.3: (a) altitude against downrange distance, (b) altitude against q.

    Both panels share the altitude axis, so the maximum-q point sits at the same
    height in both. Built once; :meth:`update` re-simulates and moves the artists.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure that :meth:`update` redraws.
    result : GravityTurnResult or None
        The ascent last drawn; None when the last setting had no ascent.
    message : matplotlib.text.Text
        The message shown in the figure; its text is empty when there is none.
    """

    def __init__(self):
        self.figure = _figure(4.0, margins=(0.62, 0.12, 0.52, 0.78, 0.14))
        self.ax_path, self.ax_q = self.figure.subplots(1, 2, sharey=True)
        _style(self.ax_path, "downrange distance $x$ [km]", "altitude $h$ [km]")
        _style(self.ax_q, "dynamic pressure $q$ [kPa]", "")
        for ax, title in ((self.ax_path, "(a) trajectory"), (self.ax_q, "(b) dynamic pressure")):
            _pin_labels(ax)
            _panel_title(ax, title)
        self.path_line, = self.ax_path.plot([], [], color=_BLUE, lw=2.0)
        self.q_line, = self.ax_q.plot([], [], color=_BLUE, lw=2.0)
        marker = {"ls": "none", "ms": 8, "zorder": 4, "markeredgecolor": "white",
                  "clip_on": False}
        # Burnout is a ring drawn above the max-q diamond: where max q comes at burnout
        # (a shallow pitchover, E13.4.4) both stay visible, the diamond inside the ring.
        ring = {"ls": "none", "ms": 13, "zorder": 5, "markerfacecolor": "none",
                "markeredgecolor": _RED, "markeredgewidth": 2.2, "clip_on": False}
        self.end_marks = [ax.plot([], [], "o", color=_RED, **ring)[0]
                          for ax in (self.ax_path, self.ax_q)]
        self.max_q_marks = [ax.plot([], [], "D", color=_ORANGE, **marker)[0]
                            for ax in (self.ax_path, self.ax_q)]
        # A key above the panels, each marker with its values: it redraws in a fraction of
        # the time a legend takes.
        key = {"transform": self.figure.transFigure, "ls": "none", "ms": 8,
               "markeredgecolor": "white"}
        self.end_key = self.figure.add_artist(Line2D([0.17], [0.925], marker="o", color=_RED,
                                                     **{**key, "ms": 11, "markeredgewidth": 2.0,
                                                        "markerfacecolor": "none",
                                                        "markeredgecolor": _RED}))
        self.max_q_key = self.figure.add_artist(Line2D([0.57], [0.925], marker="D",
                                                       color=_ORANGE, **key))
        note = {"fontsize": _SMALL_SIZE, "ha": "left", "va": "center"}
        self.end_note = self.figure.text(0.19, 0.925, "", **note)
        self.max_q_note = self.figure.text(0.59, 0.925, "", **note)
        self.message = _message(self.ax_path)
        self.result = None

    def update(self, *, pitchover_altitude, pitchover_angle_deg, thrust_to_weight, isp,
               mass_ratio, diameter, drag_coefficient, m0):
        """Re-simulate the ascent with these parameters and redraw (see gravity_turn_figure)."""
        try:
            result = simulate_gravity_turn(
                m0=m0, thrust=thrust_to_weight * m0 * G0, isp=isp, mass_ratio=mass_ratio,
                diameter=diameter, drag_coefficient=drag_coefficient,
                pitchover_altitude=pitchover_altitude, pitchover_angle_deg=pitchover_angle_deg,
            )
        except ValueError as error:
            if thrust_to_weight <= 1:
                text = (f"Thrust-to-weight must exceed 1\n"
                        f"(it is {thrust_to_weight:.2f}): no liftoff.")
            else:
                text = textwrap.fill(f"No ascent: {error}", width=36)
            self._clear(text)
            return
        self.result = result
        self._show_ticks(True)

        x, h = result.downrange / 1e3, result.altitude / 1e3
        q = result.dynamic_pressure / 1e3
        self.path_line.set_data(x, h)
        self.q_line.set_data(q, h)
        end = (x[-1], h[-1], q[-1])
        x_max_q = float(np.interp(result.max_q_time, result.t, x))
        max_q = (x_max_q, result.max_q_altitude / 1e3, result.max_q / 1e3)
        for marks, (x_pt, h_pt, q_pt) in ((self.end_marks, end), (self.max_q_marks, max_q)):
            marks[0].set_data([x_pt], [h_pt])
            marks[1].set_data([q_pt], [h_pt])
        end_marker = "X" if result.impacted else "o"
        for mark in (*self.end_marks, self.end_key):
            mark.set_marker(end_marker)
        if result.impacted:
            self.end_note.set_text(f"impact at t = {result.impact_time:.1f} s,\n"
                                   f"x = {x[-1]:.1f} km")
            self.message.set_text(f"Falls back to the ground\nat t = {result.impact_time:.1f} s")
            self.message.set_y(0.2)  # below the arc of the falling vehicle
        else:
            self.end_note.set_text(f"burnout at t = {result.burnout_time:.1f} s:\n"
                                   f"h = {h[-1]:.1f} km, x = {x[-1]:.1f} km,\n"
                                   f"v = {result.burnout_speed / 1e3:.3f} km/s, "
                                   f"γ = {result.burnout_gamma_deg:.2f}°")
            self.message.set_text("")
        self.max_q_note.set_text(f"max q = {max_q[2]:.1f} kPa at\n"
                                 f"h = {max_q[1]:.2f} km, t = {result.max_q_time:.1f} s")
        self.ax_path.set_xlim(0.0, _upper_limit(x))
        self.ax_path.set_ylim(0.0, _upper_limit(h))
        self.ax_q.set_xlim(0.0, _upper_limit(q))

    def _show_ticks(self, show):
        """Show or hide the ticks and the key (hidden while there is no ascent)."""
        for ax in (self.ax_path, self.ax_q):
            ax.tick_params(bottom=show, left=show, labelbottom=show)
        self.ax_path.tick_params(labelleft=show)  # panel (b) shares these altitudes
        for artist in (self.end_key, self.max_q_key, self.end_note, self.max_q_note):
            artist.set_visible(show)

    def _clear(self, text):
        """Show ``text`` instead of an ascent, on empty axes."""
        self.result = None
        for line in (self.path_line, self.q_line, *self.end_marks, *self.max_q_marks):
            line.set_data([], [])
        self.message.set_text(text)
        self.message.set_y(0.5)
        self._show_ticks(False)




# Example 13.3's vehicle (rocketlib.examples), with the thrust as the chapter's program set it,
# T = 1.4 m0 g0: the explorer's thrust-to-weight slider starts there.
_EX = EXAMPLE_13_3
_TW = EXAMPLE_13_3_PROGRAM.thrust_to_weight


def gravity_turn_figure(pitchover_altitude=_EX.pitchover_altitude,
                        pitchover_angle_deg=_EX.pitchover_angle_deg,
                        thrust_to_weight=_TW, isp=_EX.isp, mass_ratio=_EX.mass_ratio,
                        diameter=_EX.diameter, drag_coefficient=_EX.drag_coefficient, m0=_EX.m0):
    """The gravity-turn ascent of Example 13.3, Fig. 13.3.

    Panel (a) is the trajectory, altitude against downrange distance; panel
    (b) the dynamic pressure q = rho v^2 / 2 against altitude (the chapter's
    Fig. 13.3b, with altitude up the page as in panel a). The point of maximum
    dynamic pressure and the burnout point are marked and their values given.
    The ascent is :func:`rocketlib.simulate_gravity_turn` (the converged
    integrator) with a thrust of ``thrust_to_weight * m0 * g0``.

    Settings with no ascent draw a short message in panel (a) instead of
    raising: a thrust-to-weight ratio of 1 or less, any other value that
    :func:`~rocketlib.simulate_gravity_turn` rejects (its message is shown),
    and a vehicle that falls back to the ground, which is drawn up to the
    impact.

    Parameters
    ----------
    pitchover_altitude : float, optional
        Altitude h_p at which the turn begins [m] (130 m).
    pitchover_angle_deg : float, optional
        Flight-path angle gamma_0 set at pitchover [deg] (89.85 deg).
    thrust_to_weight : float, optional
        Liftoff thrust-to-weight ratio T / (m0 g0) [-] (1.4, as the chapter's program
        set it: 933.91 kN with m0 = 68,000 kg).
    isp : float, optional
        Specific impulse [s] (390 s).
    mass_ratio : float, optional
        Mass ratio n = m0 / m_f [-] (7).
    diameter : float, optional
        Vehicle diameter [m] (5 m).
    drag_coefficient : float, optional
        Drag coefficient C_D [-] (0.5).
    m0 : float, optional
        Liftoff mass [kg] (68,000 kg).

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel figure.
    """
    plot = GravityTurnPlot()
    plot.update(pitchover_altitude=pitchover_altitude, pitchover_angle_deg=pitchover_angle_deg,
                thrust_to_weight=thrust_to_weight, isp=isp, mass_ratio=mass_ratio,
                diameter=diameter, drag_coefficient=drag_coefficient, m0=m0)
    return plot.figure


# --------------------------------------------------------------------------------------------
# Section 13.4: sensitivity of burnout to the pitchover
# --------------------------------------------------------------------------------------------

def _burnout_state(vehicle, **pitchover):
    """Burnout (gamma [deg], h [km]) of the ascent, or None if it never burns out aloft."""
    try:
        result = simulate_gravity_turn(**vehicle, **pitchover)
    except InfeasibleDesignError:  # it lost all its speed: it falls back as well
        return None
    if result.impacted:
        return None
    return result.burnout_gamma_deg, result.burnout_altitude / 1e3


def _sweep(values, state_at):
    """Burnout states over ``values`` and the intervals of ``values`` that fall back.

    Each change between flying and falling back is located by bisection, so
    the shaded intervals do not depend on how coarse the sweep is.
    """
    states = [state_at(value) for value in values]
    gamma = np.array([np.nan if s is None else s[0] for s in states])
    altitude = np.array([np.nan if s is None else s[1] for s in states])
    falls = np.isnan(gamma)
    edges = [float(values[0])] if falls[0] else []
    for k in np.flatnonzero(falls[1:] != falls[:-1]):
        low, high = float(values[k]), float(values[k + 1])
        for _ in range(12):
            mid = 0.5 * (low + high)
            if (state_at(mid) is None) == falls[k]:
                low = mid
            else:
                high = mid
        edges.append(0.5 * (low + high))
    if falls[-1]:
        edges.append(float(values[-1]))
    return gamma, altitude, list(zip(edges[::2], edges[1::2], strict=True))


def pitchover_sensitivity_figure(pitchover_angles_deg=(89.7, 90.0),
                                 pitchover_altitudes=(50.0, 400.0),
                                 n_points=41, pitchover_altitude=_EX.pitchover_altitude,
                                 pitchover_angle_deg=_EX.pitchover_angle_deg,
                                 thrust_to_weight=_TW, isp=_EX.isp, mass_ratio=_EX.mass_ratio,
                                 diameter=_EX.diameter, drag_coefficient=_EX.drag_coefficient,
                                 m0=_EX.m0):
    """How burnout depends on the pitchover, for the vehicle of Example 13.3.

    The burnout flight-path angle and altitude against the pitchover angle
    gamma_0 (with h_p fixed) and, if ``pitchover_altitudes`` is given, against
    the pitchover altitude h_p (with gamma_0 fixed). Each point is a
    :func:`rocketlib.simulate_gravity_turn` run. Where the vehicle falls back to
    the ground before burnout the panel is shaded; the boundary is found by
    bisection. The chapter's values (89.85 deg, 130 m) are marked.

    Parameters
    ----------
    pitchover_angles_deg : (float, float), optional
        Range of gamma_0 swept [deg], within (0, 90].
    pitchover_altitudes : (float, float) or None, optional
        Range of h_p swept [m] (50-400 m); None leaves out that column.
    n_points : int, optional
        Number of runs per sweep, >= 2.
    pitchover_altitude : float, optional
        h_p while gamma_0 is swept [m] (130 m).
    pitchover_angle_deg : float, optional
        gamma_0 while h_p is swept [deg] (89.85 deg).
    thrust_to_weight, isp, mass_ratio, diameter, drag_coefficient, m0 : float, optional
        The vehicle, as in :func:`gravity_turn_figure` (Example 13.3's values).

    Returns
    -------
    matplotlib.figure.Figure
        Burnout flight-path angle [deg] and altitude [km] against the sweeps.

    Raises
    ------
    ValueError
        For a vehicle :func:`rocketlib.simulate_gravity_turn` rejects (e.g. a
        thrust-to-weight ratio of 1 or less) or a bad range.
    """
    n_points = require_int_at_least("n_points", n_points, 2)
    vehicle = {"m0": m0, "thrust": thrust_to_weight * m0 * G0, "isp": isp,
               "mass_ratio": mass_ratio, "diameter": diameter,
               "drag_coefficient": drag_coefficient}
    sweeps = [(
        "pitchover_angles_deg", pitchover_angles_deg,
        r"pitchover angle $\gamma_0$ [deg]", pitchover_angle_deg,
        lambda value: _burnout_state(vehicle, pitchover_altitude=pitchover_altitude,
                                     pitchover_angle_deg=value),
        f"with $h_p$ = {pitchover_altitude:g} m",
    )]
    if pitchover_altitudes is not None:
        sweeps.append((
            "pitchover_altitudes", pitchover_altitudes,
            r"pitchover altitude $h_p$ [m]", pitchover_altitude,
            lambda value: _burnout_state(vehicle, pitchover_altitude=value,
                                         pitchover_angle_deg=pitchover_angle_deg),
            rf"with $\gamma_0$ = {pitchover_angle_deg:g}°",
        ))
    # Reject a bad vehicle before sweeping (the sweeps treat no burnout as an outcome).
    simulate_gravity_turn(**vehicle, pitchover_altitude=pitchover_altitude,
                          pitchover_angle_deg=pitchover_angle_deg)

    fig = _figure(4.6)
    axes = fig.subplots(2, len(sweeps), sharex="col", sharey="row", squeeze=False)
    for column, (name, bounds, xlabel, chapter_value, state_at, fixed) in enumerate(sweeps):
        low, high = (float(b) for b in as_float_array(name, bounds, length=2))
        if not low < high:
            raise ValueError(f"{name} must be an increasing (low, high) pair, got {bounds}")
        values = np.linspace(low, high, n_points)
        gamma, altitude, falls = _sweep(values, state_at)
        top, bottom = axes[0, column], axes[1, column]
        _style(top, "", r"burnout $\gamma_{bo}$ [deg]" if column == 0 else "")
        _style(bottom, xlabel, r"burnout altitude $h_{bo}$ [km]" if column == 0 else "")
        top.set_title(fixed, fontsize=_SMALL_SIZE, loc="right")
        for ax, data in ((top, gamma), (bottom, altitude)):
            ax.plot(values, data, "o-", color=_BLUE, ms=3, lw=1.4)
            for k, (start, stop) in enumerate(falls):
                ax.axvspan(start, stop, color=_GREY, alpha=0.3, lw=0,
                           label="falls back before burnout" if k == 0 else None)
            if low <= chapter_value <= high:
                ax.axvline(chapter_value, color=_ORANGE, lw=1.2, ls="--",
                           label="Example 13.3")
            ax.set_xlim(low, high)
        top.axhline(0.0, color=_GREY, lw=0.8, zorder=0)
        if column == 0:
            top.legend(fontsize=_SMALL_SIZE, frameon=False, loc="upper left")
    return fig


# --------------------------------------------------------------------------------------------
# Fig. 13.4: burnout speed against payload ratio (interactive)
# --------------------------------------------------------------------------------------------

class PayloadRatioPlot:
    """Fig. 13.4: v_bo / (Isp g0) = ln n against lambda, one curve per structural ratio.

    Built once; :meth:`update` moves the curves. With ``payload_ratio`` given it
    also marks each curve at that payload ratio.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure that :meth:`update` redraws.
    readings : list of (float, float)
        (structural ratio, v_bo / (Isp g0)) at the marked payload ratio, one per
        curve; empty when no point is marked.
    message : matplotlib.text.Text
        The message shown in the figure; its text is empty when there is none.
    """

    def __init__(self):
        self.figure = _figure(3.6, margins=(0.62, 0.2, 0.52, 0.15, 0.0))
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

    def _line(self, k):
        while len(self.lines) <= k:
            color = COLORS[len(self.lines) % len(COLORS)]
            self.lines.append(self.ax.plot([], [], color=color, lw=2.0)[0])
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
    """

    def __init__(self):
        self.figure = _figure(3.4, margins=(0.62, 0.2, 0.52, 0.15, 0.0))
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
        self.ax.annotate(r"$v_{bo})_\infty$ =", xy=(0.0, 0.0), xycoords=self.limit_text,
                         xytext=(-3.0, 0.0), **note)
        self.speed_line, = self.ax.plot([], [], "o", color=_BLUE, ms=7,
                                        markeredgecolor="white")
        self.point_mark, = self.ax.plot([], [], "o", ms=13, mfc="none", mec=_INK, mew=1.5,
                                        zorder=4)
        self.speeds, self.limit, self.stages = np.array([]), math.nan, None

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
        self.ax.set_ylim(low - 0.15 * (limit - low), limit + 0.12 * (limit - low))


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

_TANK = "#d3e5f7"
_HULL = "#f4f4f4"


def _nozzle(ax, x_centre, y_top, width, height):
    ax.add_patch(patches.Polygon(
        [(x_centre - 0.25 * width, y_top), (x_centre + 0.25 * width, y_top),
         (x_centre + 0.5 * width, y_top - height), (x_centre - 0.5 * width, y_top - height)],
        closed=True, facecolor="#9a9a9a", edgecolor=_INK, lw=1.0,
    ))


def _fairing(ax, x_left, y_bottom, width, body, nose, label=None):
    ax.add_patch(patches.Polygon(
        [(x_left, y_bottom), (x_left + width, y_bottom), (x_left + width, y_bottom + body),
         (x_left + 0.5 * width, y_bottom + body + nose), (x_left, y_bottom + body)],
        closed=True, facecolor="#fde7c0", edgecolor=_INK, lw=1.2,
    ))
    if label:
        ax.text(x_left + 0.5 * width, y_bottom + 0.55 * body, label, ha="center", va="center",
                fontsize=12)


def _bracket(ax, x, y_low, y_high, label):
    """A square bracket at x spanning [y_low, y_high], with ``label`` to its right."""
    tick = 0.12
    ax.plot([x - tick, x, x, x - tick], [y_low, y_low, y_high, y_high], color=_INK, lw=1.0)
    ax.text(x + 0.08, 0.5 * (y_low + y_high), label, ha="left", va="center", fontsize=12)


def stack_diagram(n_stages=2):
    """A tandem-stacked booster, Fig. 13.5 (two stages) and Fig. 13.7 (three stages).

    Stage 1 is at the bottom and burns first; the payload m_PL sits on top.
    Each stage holds its propellant m_p)_i and its empty mass m_E)_i
    (structure, tanks, engines). The brackets mark the initial mass m0)_i of
    stage i, which is the stage with everything above it: the payload of a
    stage is all that it carries.

    Parameters
    ----------
    n_stages : int, optional
        Number of stages, 1 to 5 (2 for Fig. 13.5, 3 for Fig. 13.7).

    Returns
    -------
    matplotlib.figure.Figure
        The diagram (no axes).
    """
    n_stages = require_int_at_least("n_stages", n_stages, 1)
    if n_stages > 5:
        raise ValueError(f"n_stages must be at most 5 for a readable diagram, got {n_stages}")
    heights = [3.0 * 0.72**k for k in range(n_stages)]
    width, gap, nozzle, fairing, nose = 1.2, 0.35, 0.35, 0.7, 0.9
    bottoms = np.concatenate([[0.0], np.cumsum([h + gap for h in heights])])
    tip = bottoms[n_stages] + fairing + nose
    fig, ax = _diagram((-1.7, width + 0.95 * n_stages + 0.65), (-nozzle - 0.15, tip + 0.15),
                       scale=0.55)

    for i, (bottom, height) in enumerate(zip(bottoms, heights, strict=False), start=1):
        if i > 1:  # the interstage around the engine of stage i
            ax.add_patch(patches.Rectangle((0, bottom - gap), width, gap, facecolor="white",
                                           edgecolor=_INK, lw=0.8, ls="--"))
        _nozzle(ax, 0.5 * width, bottom, 0.5 * width, nozzle if i == 1 else 0.8 * gap)
        ax.add_patch(patches.Rectangle((0, bottom), width, height, facecolor=_HULL,
                                       edgecolor=_INK, lw=1.2))
        ax.add_patch(patches.FancyBboxPatch(
            (0.14, bottom + 0.32 * height), width - 0.28, 0.56 * height,
            boxstyle="round,pad=0,rounding_size=0.12", facecolor=_TANK, edgecolor="#4a7aa8",
            lw=0.8,
        ))
        ax.text(0.5 * width, bottom + 0.6 * height, rf"$m_p)_{i}$", ha="center", va="center",
                fontsize=12)
        ax.text(0.5 * width, bottom + 0.16 * height, rf"$m_E)_{i}$", ha="center",
                va="center", fontsize=12)
        ax.text(-0.25, bottom + 0.5 * height, f"stage {i}", ha="right", va="center",
                fontsize=_LABEL_SIZE)
    top = bottoms[n_stages]
    _fairing(ax, 0.0, top - gap, width, fairing + gap, nose, label=r"$m_{PL}$")
    ax.text(-0.25, top + 0.2, "payload", ha="right", va="center", fontsize=_LABEL_SIZE)
    for i in range(n_stages, 0, -1):
        _bracket(ax, width + 0.3 + 0.95 * (n_stages - i), bottoms[i - 1], tip, rf"$m_0)_{i}$")
    return fig


def parallel_stack_diagram():
    """Parallel staging, Fig. 13.6: a core vehicle with two strap-on boosters.

    All engines ignite at liftoff; the boosters, shorter and strapped to the
    core's sides, burn out early and fall away, and the core carries the
    payload on.

    Returns
    -------
    matplotlib.figure.Figure
        The diagram (no axes).
    """
    core_width, core_height = 1.2, 6.0
    fig, ax = _diagram((-3.0, core_width + 3.0), (-0.55, core_height + 1.65), scale=0.55)
    booster_width, booster_height = 0.7, 3.4
    ax.add_patch(patches.Rectangle((0, 0), core_width, core_height, facecolor=_HULL,
                                   edgecolor=_INK, lw=1.2))
    ax.add_patch(patches.FancyBboxPatch(
        (0.14, 0.5), core_width - 0.28, core_height - 1.0,
        boxstyle="round,pad=0,rounding_size=0.12", facecolor=_TANK, edgecolor="#4a7aa8", lw=0.8,
    ))
    _nozzle(ax, 0.5 * core_width, 0.0, 0.6 * core_width, 0.4)
    _fairing(ax, 0.0, core_height, core_width, 0.6, 0.9, label=r"$m_{PL}$")
    for x_left in (-booster_width - 0.05, core_width + 0.05):
        ax.add_patch(patches.Polygon(
            [(x_left, 0), (x_left + booster_width, 0), (x_left + booster_width, booster_height),
             (x_left + 0.5 * booster_width, booster_height + 0.7), (x_left, booster_height)],
            closed=True, facecolor="#e4e4e4", edgecolor=_INK, lw=1.2,
        ))
        _nozzle(ax, x_left + 0.5 * booster_width, 0.0, 0.6 * booster_width, 0.35)
    label = {"fontsize": _LABEL_SIZE, "va": "center"}
    arrow = {"arrowstyle": "-", "color": _INK, "lw": 0.8}
    ax.annotate("payload", xy=(core_width, core_height + 0.4), xytext=(core_width + 1.3,
                core_height + 0.6), arrowprops=arrow, **label)
    ax.annotate("core vehicle", xy=(core_width, 4.6), xytext=(core_width + 1.3, 4.6),
                arrowprops=arrow, **label)
    ax.annotate("strap-on\nbooster", xy=(core_width + 0.05 + booster_width, 2.0),
                xytext=(core_width + 1.3, 2.0), arrowprops=arrow, **label)
    ax.annotate("strap-on\nbooster", xy=(-booster_width - 0.05, 2.0),
                xytext=(-booster_width - 0.6, 2.0), ha="right", arrowprops=arrow, **label)
    return fig


# --------------------------------------------------------------------------------------------
# Fig. 13.9: a Lagrange multiplier at work (Example 13.6)
# --------------------------------------------------------------------------------------------

def lagrange_figure():
    """The constrained maximum of Example 13.6, Fig. 13.9.

    The surface z = -x^2 - y^2 and the constraint y = 2x + 3. Panel (a) maps z
    over the xy plane with the constraint line; the line touches the contour
    z = -1.8 at the constrained extremum (-1.2, 0.6), where Eqs. (13.66) hold
    (solved here as the linear system they are, with eta = 1.2). Panel (b) is
    z along the line: its highest point is that extremum, a maximum. The
    quantities are pure numbers, without units.

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel figure.
    """
    # Eqs. (13.66) for h = -(x^2 + y^2) + eta (y - 2x - 3): -2x - 2 eta = 0, -2y + eta = 0,
    # y - 2x - 3 = 0, linear in (x, y, eta).
    x0, y0, _eta = np.linalg.solve([[-2.0, 0.0, -2.0], [0.0, -2.0, 1.0], [-2.0, 1.0, 0.0]],
                                   [0.0, 0.0, 3.0])
    z0 = -(x0**2) - y0**2

    fig = _figure(3.4)
    ax_map, ax_line = fig.subplots(1, 2, width_ratios=[1.0, 1.1])
    grid = np.linspace(-3.0, 3.0, 121)
    x, y = np.meshgrid(grid, grid)
    z = -(x**2) - y**2
    filled = ax_map.contourf(x, y, z, levels=np.arange(-18.0, 0.5, 1.0), cmap="viridis")
    ax_map.contour(x, y, z, levels=[-8.0, -4.0, -1.0], colors="white", linewidths=0.6)
    ax_map.contour(x, y, z, levels=[z0], colors=_INK, linewidths=1.2, linestyles="--")
    line_x = np.array([-3.0, 0.0])
    ax_map.plot(line_x, 2 * line_x + 3, color=_ORANGE, lw=2.2)
    ax_map.text(-2.25, 0.05, "$y = 2x + 3$", color=_INK, fontsize=_SMALL_SIZE,
                rotation=math.degrees(math.atan(2.0)), ha="center", va="center",
                bbox={"facecolor": "white", "edgecolor": _ORANGE, "pad": 1.5})
    ax_map.plot(x0, y0, "o", color=_RED, ms=7, markeredgecolor="white")
    ax_map.annotate(f"$({x0:.1f},\\ {y0:.1f})$\n$z = {z0:.1f}$", xy=(x0, y0), xytext=(0.5, 1.9),
                    fontsize=_SMALL_SIZE, color=_INK, ha="left", va="center",
                    bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1.5},
                    arrowprops={"arrowstyle": "-", "color": "white", "lw": 1.0})
    ax_map.plot(0.0, 0.0, "+", color=_INK, ms=9, mew=1.5)
    ax_map.annotate("$z = 0$", xy=(0.0, 0.0), xytext=(4, -4), textcoords="offset points",
                    fontsize=_SMALL_SIZE, color=_INK, va="top")
    ax_map.set_aspect("equal")
    ax_map.set_xlim(-3.0, 3.0)
    ax_map.set_ylim(-3.0, 3.0)
    _style(ax_map, "$x$", "$y$")
    ax_map.set_title("(a) contours of $z = -x^2 - y^2$", fontsize=_LABEL_SIZE, loc="left")
    bar = fig.colorbar(filled, ax=ax_map, shrink=0.9, ticks=[-18, -12, -6, 0])
    bar.set_label("$z$", fontsize=_LABEL_SIZE)
    bar.ax.tick_params(labelsize=_SMALL_SIZE)

    along = np.linspace(-3.0, 1.0, 201)
    ax_line.plot(along, -(along**2) - (2 * along + 3) ** 2, color=_ORANGE, lw=2.2)
    ax_line.plot(x0, z0, "o", color=_RED, ms=7, markeredgecolor="white")
    ax_line.annotate(f"maximum on the line:\n$x = {x0:.1f}$, $z = {z0:.1f}$", xy=(x0, z0),
                     xytext=(x0, -10.0), ha="center", va="top", fontsize=_SMALL_SIZE,
                     arrowprops={"arrowstyle": "-", "color": _INK, "lw": 0.8})
    _style(ax_line, "$x$ (with $y = 2x + 3$)", "$z = -x^2 - (2x + 3)^2$")
    ax_line.set_title("(b) $z$ along the constraint", fontsize=_LABEL_SIZE, loc="left")
    ax_line.set_xlim(along[0], along[-1])
    return fig


# --------------------------------------------------------------------------------------------
# Section 13.6: optimal against restricted staging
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


def ascent_figure(ascent):
    """A staged ascent: its path, speed and flight-path angle, every burnout marked.

    Parameters
    ----------
    ascent : rocketlib.AscentResult
        A flight of :func:`rocketlib.simulate_ascent`.

    Returns
    -------
    matplotlib.figure.Figure
        (a) altitude [km] against downrange distance [km] with a dot at each
        stage's burnout; (b) speed [km/s] and (c) flight-path angle [deg]
        against time [s], with a dotted line at each burnout.
    """
    fig = _figure(5.4)
    axes = fig.subplot_mosaic([["h", "h"], ["v", "g"]])
    ax_h, ax_v, ax_g = axes["h"], axes["v"], axes["g"]
    ax_h.plot(ascent.downrange / 1e3, ascent.altitude / 1e3, color=_BLUE)
    ax_v.plot(ascent.t, ascent.speed / 1e3, color=_BLUE)
    ax_g.plot(ascent.t, ascent.gamma_deg, color=_BLUE)
    for i, stage in enumerate(ascent.stages, start=1):
        x, h = stage.burnout_downrange / 1e3, stage.burnout_altitude / 1e3
        ax_h.plot(x, h, "o", color=_RED)
        last = i == len(ascent.stages)
        ax_h.annotate(f"stage {i} out", (x, h), textcoords="offset points",
                      xytext=(-6, 8) if last else (6, -12), ha="right" if last else "left",
                      fontsize=_SMALL_SIZE)
        for ax in (ax_v, ax_g):
            ax.axvline(stage.burnout_time, color=_GREY, lw=0.8, ls=":")
    ax_h.margins(x=0.12, y=0.15)
    for ax, xlabel, ylabel, title in (
        (ax_h, "downrange distance x [km]", "altitude h [km]", "(a) path"),
        (ax_v, "time t [s]", "speed v [km/s]", "(b) speed"),
        (ax_g, "time t [s]", "flight-path angle γ [deg]", "(c) flight-path angle"),
    ):
        _style(ax, xlabel, ylabel)
        _panel_title(ax, title)
    return fig


def delta_v_budget_figure(budgets):
    """Where the ideal speed gain of a launch goes: bars of Δv, one per flight or estimate.

    Each bar is the speed reached in orbit, then the drag loss, then the gravity
    loss (Eq. 13.26), less the help of the earth's rotation (hatched, drawn
    back from the end); a black tick marks where the bar ends, the ideal gain
    sum c ln n the vehicle needs.

    Parameters
    ----------
    budgets : sequence of (str, (float, float, float), float)
        ``(label, (speed in orbit, drag loss, gravity loss), rotation gain)``, speeds [m/s].

    Returns
    -------
    matplotlib.figure.Figure
        Horizontal bars, speed budget Δv [km/s].
    """
    fig = _figure(2.9)
    ax = fig.add_subplot()
    names = ("speed in orbit", "drag loss", "gravity loss")
    for row, (_, parts, gain) in enumerate(budgets):
        left = 0.0
        for k, width in enumerate(parts):
            ax.barh(row, width / 1e3, left=left / 1e3, color=COLORS[k],
                    label=names[k] if row == 0 else None)
            left += width
        ax.barh(row, -gain / 1e3, left=left / 1e3, color="none", edgecolor="0.3",
                hatch="///", label="earth's rotation" if row == 0 else None)
        ax.plot([(left - gain) / 1e3] * 2, [row - 0.45, row + 0.45], color="black", lw=2)
    ax.set_yticks(range(len(budgets)), [b[0] for b in budgets], fontsize=_SMALL_SIZE)
    ax.invert_yaxis()
    _style(ax, "speed budget Δv [km/s]", "")
    ax.legend(loc="lower left", ncols=4, fontsize=_SMALL_SIZE, bbox_to_anchor=(0, 1.02),
              frameon=False)
    return fig
