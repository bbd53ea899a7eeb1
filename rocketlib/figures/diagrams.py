"""Diagrams of the chapter: Figs 13.1 and 13.2 (forces, the thrust derivation), 13.5-13.7
(stacks of stages) and 13.9 (a Lagrange multiplier on a surface).

Part of :mod:`rocketlib.figures`, which re-exports every public name.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib import patches

from rocketlib._validation import (
    require_int_at_least,
)
from rocketlib.examples import EXAMPLE_13_6
from rocketlib.figures.style import (
    _BLUE,
    _GREY,
    _INK,
    _LABEL_SIZE,
    _ORANGE,
    _PURPLE,
    _RED,
    _SMALL_SIZE,
    DPI,
    WIDTH,
    _BookFigure,
    _figure,
    _style,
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

    The surface z = -x^2 - y^2 and the constraint y = 2x + 3, the data of
    :data:`rocketlib.examples.EXAMPLE_13_6`. Panel (a) maps z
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
    # Eqs. (13.66) for h = -(x^2 + y^2) + eta (y - a x - b): -2x - a eta = 0, -2y + eta = 0,
    # y - a x - b = 0, linear in (x, y, eta); a = 2, b = 3 (rocketlib.examples.EXAMPLE_13_6).
    a, b, surface = EXAMPLE_13_6.slope, EXAMPLE_13_6.intercept, EXAMPLE_13_6.function
    x0, y0, _eta = np.linalg.solve([[-2.0, 0.0, -a], [0.0, -2.0, 1.0], [-a, 1.0, 0.0]],
                                   [0.0, 0.0, b])
    z0 = surface(x0, y0)
    line_text = f"$y = {a:g}x + {b:g}$"

    fig = _figure(3.4)
    ax_map, ax_line = fig.subplots(1, 2, width_ratios=[1.0, 1.1])
    grid = np.linspace(-3.0, 3.0, 121)
    x, y = np.meshgrid(grid, grid)
    z = surface(x, y)
    filled = ax_map.contourf(x, y, z, levels=np.arange(-18.0, 0.5, 1.0), cmap="viridis")
    ax_map.contour(x, y, z, levels=[-8.0, -4.0, -1.0], colors="white", linewidths=0.6)
    ax_map.contour(x, y, z, levels=[z0], colors=_INK, linewidths=1.2, linestyles="--")
    line_x = np.array([-3.0, 0.0])
    ax_map.plot(line_x, a * line_x + b, color=_ORANGE, lw=2.2)
    ax_map.text(-2.25, 0.05, line_text, color=_INK, fontsize=_SMALL_SIZE,
                rotation=math.degrees(math.atan(a)), ha="center", va="center",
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
    ax_line.plot(along, surface(along, a * along + b), color=_ORANGE, lw=2.2)
    ax_line.plot(x0, z0, "o", color=_RED, ms=7, markeredgecolor="white")
    ax_line.annotate(f"maximum on the line:\n$x = {x0:.1f}$, $z = {z0:.1f}$", xy=(x0, z0),
                     xytext=(x0, -10.0), ha="center", va="top", fontsize=_SMALL_SIZE,
                     arrowprops={"arrowstyle": "-", "color": _INK, "lw": 0.8})
    _style(ax_line, f"$x$ (with {line_text})", f"$z = -x^2 - ({a:g}x + {b:g})^2$")
    ax_line.set_title("(b) $z$ along the constraint", fontsize=_LABEL_SIZE, loc="left")
    ax_line.set_xlim(along[0], along[-1])
    return fig


# --------------------------------------------------------------------------------------------
# Section 13.6: optimal against restricted staging
# --------------------------------------------------------------------------------------------
