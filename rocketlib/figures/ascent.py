"""Figures of powered ascent: thrust against altitude, Fig. 13.3 (the gravity turn, and its
plot class for the live explorer), the pitchover sensitivity, and a staged ascent to orbit.

Part of :mod:`rocketlib.figures`, which re-exports every public name.
"""

from __future__ import annotations

import math
import textwrap

import numpy as np
from matplotlib.lines import Line2D

from rocketlib._validation import (
    InfeasibleDesignError,
    as_float_array,
    require_int_at_least,
    require_positive,
)
from rocketlib.atmosphere import pressure
from rocketlib.constants import G0
from rocketlib.examples import EXAMPLE_13_2, EXAMPLE_13_3
from rocketlib.figures.style import (
    _BLUE,
    _GREY,
    _LABEL_SIZE,
    _ORANGE,
    _PURPLE,
    _RED,
    _SMALL_SIZE,
    COLORS,
    NARROW_WIDTH,
    _figure,
    _message,
    _panel_title,
    _pin_labels,
    _style,
)
from rocketlib.orbits import MU_MODEL, circular_orbit_speed
from rocketlib.tables import fixed
from rocketlib.thrust import thrust
from rocketlib.trajectory import simulate_gravity_turn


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

_ROUND_LIMITS = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)


def _upper_limit(values):
    """A round axis limit at least 5 % above the largest of ``values`` (>= 0).

    The limit is one of 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power of ten, so
    that it stays put while the curve changes a little: a live figure then redraws its
    curves over axes it has drawn before (rocketlib.widgets), in a fraction of the time.
    Values all below 1e-6 (a millimetre in km, rounding such as cos 90 deg) get the
    limit 1, so that a vertical ascent is not drawn on a 1e-17 km scale.
    """
    top = float(np.max(values))
    if top <= 1e-6:
        return 1.0
    target = 1.05 * top
    power = 10.0 ** math.floor(math.log10(target))
    return next(m * power for m in _ROUND_LIMITS if m * power >= target)


class GravityTurnPlot:
    """Fig. 13.3: (a) altitude against downrange distance, (b) altitude against q.

    Both panels share the altitude axis, so the maximum-q point sits at the same
    height in both. Built once; :meth:`update` re-simulates and moves the artists.

    Parameters
    ----------
    narrow : bool, optional
        Lay the figure out in one column, 3.5 in wide, panel (b) under panel (a), for a
        phone's screen (the book's figure is 7 in wide, the panels side by side).

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure that :meth:`update` redraws.
    result : GravityTurnResult or None
        The ascent last drawn; None when the last setting had no ascent.
    message : matplotlib.text.Text
        The message shown in the figure; its text is empty when there is none.
    dynamic : list of matplotlib.artist.Artist
        The artists :meth:`update` changes while the axes keep their limits (see
        :meth:`background`): a live view redraws only these over the rest.
    """

    def __init__(self, *, narrow=False):
        if narrow:  # (b) under (a), the key in two rows above them
            height = 6.8
            self.figure = _figure(height, width=NARROW_WIDTH,
                                  margins=(0.62, 0.15, 0.52, 1.45, 0.42))
            self.ax_path, self.ax_q = self.figure.subplots(2, 1, sharey=True)
            keys = ((0.09, 1 - 0.3 / height), (0.09, 1 - 0.86 / height))
            _style(self.ax_q, "dynamic pressure $q$ [kPa]", "altitude $h$ [km]")
        else:
            self.figure = _figure(4.0, margins=(0.62, 0.12, 0.52, 0.78, 0.14))
            self.ax_path, self.ax_q = self.figure.subplots(1, 2, sharey=True)
            keys = ((0.17, 0.925), (0.57, 0.925))
            _style(self.ax_q, "dynamic pressure $q$ [kPa]", "")
        self._labelled_left = (self.ax_path, self.ax_q) if narrow else (self.ax_path,)
        _style(self.ax_path, "downrange distance $x$ [km]", "altitude $h$ [km]")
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
        (end_x, end_y), (q_x, q_y) = keys
        self.end_key = self.figure.add_artist(Line2D([end_x], [end_y], marker="o", color=_RED,
                                                     **{**key, "ms": 11, "markeredgewidth": 2.0,
                                                        "markerfacecolor": "none",
                                                        "markeredgecolor": _RED}))
        self.max_q_key = self.figure.add_artist(Line2D([q_x], [q_y], marker="D",
                                                       color=_ORANGE, **key))
        note = {"fontsize": _SMALL_SIZE, "ha": "left", "va": "center"}
        self.end_note = self.figure.text(end_x + 0.02 * 7.0 / self.figure.get_figwidth(),
                                         end_y, "", **note)
        self.max_q_note = self.figure.text(q_x + 0.02 * 7.0 / self.figure.get_figwidth(),
                                           q_y, "", **note)
        self.message = _message(self.ax_path)
        self.result = None
        self._ticks_shown = True
        self.dynamic = [self.path_line, self.q_line, *self.end_marks, *self.max_q_marks,
                        self.end_key, self.end_note, self.max_q_note, self.message]

    def background(self):
        """What the figure shows besides :attr:`dynamic`: the panels' limits, the ticks."""
        return (*self.ax_path.get_xlim(), *self.ax_path.get_ylim(), *self.ax_q.get_xlim(),
                self._ticks_shown)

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
                                   f"x = {fixed(x[-1], 1)} km")
            self.message.set_text(f"Falls back to the ground\nat t = {result.impact_time:.1f} s")
            self.message.set_y(0.2)  # below the arc of the falling vehicle
        else:
            self.end_note.set_text(f"burnout at t = {result.burnout_time:.1f} s:\n"
                                   f"h = {fixed(h[-1], 1)} km, x = {fixed(x[-1], 1)} km,\n"
                                   f"v = {result.burnout_speed / 1e3:.3f} km/s, "
                                   f"γ = {fixed(result.burnout_gamma_deg, 2)}°")
            self.message.set_text("")
        self.max_q_note.set_text(f"max q = {max_q[2]:.1f} kPa at\n"
                                 f"h = {fixed(max_q[1], 2)} km, t = {result.max_q_time:.1f} s")
        self.ax_path.set_xlim(0.0, _upper_limit(x))
        self.ax_path.set_ylim(0.0, _upper_limit(h))
        self.ax_q.set_xlim(0.0, _upper_limit(q))

    def _show_ticks(self, show):
        """Show or hide the ticks and the key (hidden while there is no ascent)."""
        self._ticks_shown = show
        for ax in (self.ax_path, self.ax_q):
            ax.tick_params(bottom=show, left=show, labelbottom=show)
        for ax in self._labelled_left:  # beside each other, panel (b) shares (a)'s labels
            ax.tick_params(labelleft=show)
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




# Example 13.3's vehicle (rocketlib.examples), its thrust the example's 933.913 kN as a
# thrust-to-weight ratio (1.4000 to four decimals): the explorer's slider starts there, and the
# figure, the explorer and the exercises fly one vehicle.
_EX = EXAMPLE_13_3
_TW = EXAMPLE_13_3.thrust_to_weight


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
        Liftoff thrust-to-weight ratio T / (m0 g0) [-] (Example 13.3's: its 933.913 kN
        with m0 = 68,000 kg, 1.4000 to four decimals).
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
    for column, (name, bounds, xlabel, chapter_value, state_at, held) in enumerate(sweeps):
        low, high = (float(b) for b in as_float_array(name, bounds, length=2))
        if not low < high:
            raise ValueError(f"{name} must be an increasing (low, high) pair, got {bounds}")
        values = np.linspace(low, high, n_points)
        gamma, altitude, falls = _sweep(values, state_at)
        top, bottom = axes[0, column], axes[1, column]
        _style(top, "", r"burnout $\gamma_{bo}$ [deg]" if column == 0 else "")
        _style(bottom, xlabel, r"burnout altitude $h_{bo}$ [km]" if column == 0 else "")
        top.set_title(held, fontsize=_SMALL_SIZE, loc="right")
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


def ascent_figure(ascent, *, orbit_altitude=None):
    """A staged ascent: its path, speed and flight-path angle, every burnout marked.

    The speed and the flight-path angle are drawn in space (a non-rotating frame), the
    frame in which the orbit is judged; over a turning earth those relative to the ground
    are drawn dashed beside them.

    Parameters
    ----------
    ascent : rocketlib.AscentResult
        A flight of :func:`rocketlib.simulate_ascent` (or the ``ascent`` of
        :func:`rocketlib.fly_to_orbit`).
    orbit_altitude : float, optional
        A target circular orbit [m]: its circular speed (in the model's field g0 R_E^2) is
        drawn across panel (b).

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
    turning = ascent.launch_latitude_deg is not None
    ax_v.plot(ascent.t, ascent.inertial_speed / 1e3, color=_BLUE,
              label="in space" if turning else None)
    ax_g.plot(ascent.t, ascent.inertial_gamma_deg, color=_BLUE)
    if turning:
        ax_v.plot(ascent.t, ascent.speed / 1e3, color=_GREY, ls="--", lw=1.2,
                  label="over the ground")
        ax_g.plot(ascent.t, ascent.gamma_deg, color=_GREY, ls="--", lw=1.2)
    if orbit_altitude is not None:
        v_c = circular_orbit_speed(orbit_altitude, mu=MU_MODEL) / 1e3
        ax_v.axhline(v_c, color=_ORANGE, lw=1.2, ls=":",
                     label=f"circular at {orbit_altitude / 1e3:.0f} km")
    for i, stage in enumerate(ascent.stages, start=1):
        x, h = stage.burnout_downrange / 1e3, stage.burnout_altitude / 1e3
        ax_h.plot(x, h, "o", color=_RED)
        last = i == len(ascent.stages)
        # the last label above, ending at its dot; the others below theirs
        ax_h.annotate(f"stage {i} out", (x, h), textcoords="offset points",
                      xytext=(0, 9) if last else (0, -15), ha="right" if last else "center",
                      fontsize=_SMALL_SIZE)
        for ax in (ax_v, ax_g):
            ax.axvline(stage.burnout_time, color=_GREY, lw=0.8, ls=":")
    ax_h.margins(x=0.12, y=0.15)
    if turning or orbit_altitude is not None:
        ax_v.legend(fontsize=_SMALL_SIZE, frameon=False, loc="lower right")
    for ax, xlabel, ylabel, title in (
        (ax_h, "downrange distance x [km]", "altitude h [km]", "(a) path"),
        (ax_v, "time t [s]", "speed v [km/s]", "(b) speed"),
        (ax_g, "time t [s]", "flight-path angle γ [deg]", "(c) flight-path angle"),
    ):
        _style(ax, xlabel, ylabel)
        _panel_title(ax, title)
    return fig


# The parts of a speed budget that have a colour of their own; any other part takes the next
# colour of the palette.
_BUDGET_COLORS = {
    "speed in orbit": _BLUE,
    "drag loss": _ORANGE,
    "gravity loss": _RED,
    "climb on the coast": _PURPLE,
    "drag + gravity (assumed)": _GREY,
    "left over": COLORS[9],
}


def delta_v_budget_figure(budgets):
    """Where the ideal speed gain of a launch goes: bars of Δv, one per flight or estimate.

    Each bar adds up its parts from the left (the speed in orbit, then the losses, and
    any Δv left over), less the help of the earth's rotation (hatched, drawn back from
    the end); a black tick marks where the bar ends, the ideal gain sum c ln n the
    vehicle needs (or has).

    Parameters
    ----------
    budgets : sequence of (str, parts, float)
        ``(label, parts, rotation gain)``: ``parts`` a mapping (or a sequence of pairs)
        from a part's name to its Δv, in order; speeds [m/s]. A part named as one of
        ``"speed in orbit"``, ``"drag loss"``, ``"gravity loss"``, ``"climb on the
        coast"``, ``"drag + gravity (assumed)"`` and ``"left over"`` keeps its colour in
        every figure; one name has one colour and one legend entry.

    Returns
    -------
    matplotlib.figure.Figure
        Horizontal bars, speed budget Δv [km/s].
    """
    fig = _figure(1.6 + 0.55 * len(budgets))
    ax = fig.add_subplot()
    colors, spare = dict(_BUDGET_COLORS), iter(COLORS[5:9])
    legend = {}  # name -> its first bar, in the order the names first appear
    for row, (_, parts, gain) in enumerate(budgets):
        left = 0.0
        for name, width in (parts.items() if hasattr(parts, "items") else parts):
            if name not in colors:
                colors[name] = next(spare)
            bar = ax.barh(row, width / 1e3, left=left / 1e3, color=colors[name])
            legend.setdefault(name, bar)
            left += width
        rotation = ax.barh(row, -gain / 1e3, left=left / 1e3, color="none", edgecolor="0.3",
                           hatch="///")
        ax.plot([(left - gain) / 1e3] * 2, [row - 0.45, row + 0.45], color="black", lw=2)
    legend["earth's rotation"] = rotation
    ax.set_yticks(range(len(budgets)), [b[0] for b in budgets], fontsize=_SMALL_SIZE)
    ax.invert_yaxis()
    _style(ax, "speed budget Δv [km/s]", "")
    ax.legend(legend.values(), legend.keys(), loc="lower left", ncols=3,
              fontsize=_SMALL_SIZE, bbox_to_anchor=(0, 1.02), frameon=False)
    return fig
