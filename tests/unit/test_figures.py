"""rocketlib.figures: every figure is labelled, and what it draws is the chapter's physics.

Expected values are the chapter's printed numbers (with where they are printed) or
arithmetic done by hand in the test, never our own output pasted in. The figures
are made with the Figure API, so no pyplot backend is involved.
"""

import math
import re

import numpy as np
import pytest
from matplotlib._pylab_helpers import Gcf
from matplotlib.figure import Figure
from matplotlib.text import Text

from rocketlib import (
    G0,
    Stage,
    examples,
    figures,
    optimal_staging,
    simulate_ascent,
    simulate_gravity_turn,
)

# Example 13.3's vehicle without its thrust, which the figures take as a thrust-to-weight ratio
VEHICLE = {k: v for k, v in examples.EXAMPLE_13_3.vehicle_inputs().items() if k != "thrust"}
M0 = VEHICLE["m0"]
PLOT_INPUTS = {**examples.EXAMPLE_13_3.figure_inputs(), "thrust_to_weight": 1.4}

# A two-stage ascent over the turning earth (stage masses of the doctest of simulate_ascent).
TWO_STAGES = [Stage(propellant_mass=2e5, empty_mass=2e4, isp=300.0, thrust=4.4e6),
              Stage(propellant_mass=4e4, empty_mass=4e3, isp=350.0, thrust=6e5)]


def _ascent():
    return simulate_ascent(TWO_STAGES, payload_mass=5e3, diameter=4.0, launch_latitude_deg=28.5)


BUDGETS = [
    ("assumed", {"speed in orbit": 7726.0, "drag + gravity (assumed)": 2000.0}, 409.0),
    ("flown", {"speed in orbit": 7730.0, "drag loss": 70.0, "gravity loss": 1381.0,
               "climb on the coast": 175.0, "left over": 0.3}, 422.0),
]

# Each figure, and the unit that every axis label naming a quantity must carry. A label
# must name one of its figure's quantities; None marks a dimensionless one (no unit).
FIGURES = {
    "forces_diagram": (figures.forces_diagram, {}),
    "thrust_altitude_figure": (figures.thrust_altitude_figure, {
        "altitude": "[km]", "thrust": "[kN]", "specific impulse": "[s]"}),
    "gravity_turn_figure": (figures.gravity_turn_figure, {
        "downrange": "[km]", "altitude": "[km]", "dynamic pressure": "[kPa]"}),
    "pitchover_sensitivity_figure": (
        lambda: figures.pitchover_sensitivity_figure(n_points=5),
        {"burnout $\\gamma": "[deg]", "burnout altitude": "[km]", "pitchover angle": "[deg]",
         "pitchover altitude": "[m]"}),
    "payload_ratio_figure": (figures.payload_ratio_figure, {
        "payload ratio": None, "dimensionless burnout speed": None}),
    "stage_count_figure": (figures.stage_count_figure, {
        "number of stages": None, "burnout speed": "[km/s]"}),
    "stack_diagram": (figures.stack_diagram, {}),
    "stack_diagram_3": (lambda: figures.stack_diagram(3), {}),
    "parallel_stack_diagram": (figures.parallel_stack_diagram, {}),
    "lagrange_figure": (figures.lagrange_figure, {"$x$": None, "$y$": None, "$z": None}),
    "staging_comparison_figure": (figures.staging_comparison_figure, {
        "burnout speed": "[km/s]", "liftoff mass": "[t]"}),
    "ascent_figure": (lambda: figures.ascent_figure(_ascent(), orbit_altitude=300e3), {
        "downrange": "[km]", "altitude": "[km]", "time": "[s]", "speed": "[km/s]",
        "flight-path angle": "[deg]"}),
}


@pytest.fixture(scope="module")
def made():
    """Each figure of FIGURES, made once for the labelling tests."""
    return {name: make() for name, (make, _) in FIGURES.items()}


def texts(fig):
    """Every non-empty string drawn in ``fig`` (texts, titles, legends, annotations)."""
    return [t.get_text() for t in fig.findobj(Text) if t.get_visible() and t.get_text()]


def shows_tick_labels(axis):
    return any(label.get_visible() and label.get_text() for label in axis.get_ticklabels())


def all_axes(fig):
    """The figure's axes and their child axes (e.g. a secondary y-axis)."""
    return [a for ax in fig.axes for a in (ax, *ax.child_axes)]


def axis_labels(ax):
    """Labels of the axes' x and y axes that show tick labels (shared labels count)."""
    labels = []
    for axis, siblings in ((ax.xaxis, ax.get_shared_x_axes()), (ax.yaxis, ax.get_shared_y_axes())):
        if not shows_tick_labels(axis):
            continue
        name = "x" if axis is ax.xaxis else "y"
        own = axis.get_label_text()
        shared = [getattr(other, f"get_{name}label")() for other in siblings.get_siblings(ax)]
        labels.append(own or next((s for s in shared if s), ""))
    return labels


@pytest.mark.parametrize("name", FIGURES)
def test_returns_a_figure_outside_pyplot(made, name):
    assert isinstance(made[name], Figure)
    assert Gcf.get_num_fig_managers() == 0  # nothing registered with pyplot


@pytest.mark.parametrize("name", ["gravity_turn_figure", "stack_diagram"])
def test_figures_show_in_jupyter_without_pyplot(made, name):
    assert made[name]._repr_png_().startswith(b"\x89PNG")


@pytest.mark.parametrize("name", FIGURES)
def test_axes_name_quantity_and_unit_in_readable_type(made, name):
    fig = made[name]
    fig.draw_without_rendering()  # tick labels are made at draw time
    # Readable at the book's width: no wider than the text, no text below 9 pt.
    assert fig.get_size_inches()[0] <= figures.WIDTH
    assert min(t.get_fontsize() for t in fig.findobj(Text) if t.get_visible()
               and t.get_text()) >= 9
    units = FIGURES[name][1]
    labels = [label for ax in all_axes(fig) if ax.axison for label in axis_labels(ax)]
    if not units:  # a diagram: no axes drawn at all
        assert labels == []
        assert not any(ax.axison for ax in all_axes(fig))
        return
    assert labels, "a plot without labelled axes"
    for label in labels:
        assert label, f"{name}: an axis with tick labels but no label"
        quantity = [key for key in units if key in label]
        assert quantity, f"{name}: label {label!r} names none of {list(units)}"
        unit = units[quantity[0]]
        if unit is None:
            assert "[" not in label
        else:
            assert unit in label, f"{name}: {label!r} lacks {unit}"


# --- Fig. 13.1 and the stack diagrams ------------------------------------------------------

def test_forces_diagram_names_every_force_and_direction():
    drawn = " ".join(texts(figures.forces_diagram()))
    for symbol in [r"\mathbf{T}", r"\mathbf{D}", r"m\mathbf{g}", r"\mathbf{v}",
                   r"\hat{\mathbf{u}}_t", r"\hat{\mathbf{u}}_n", r"\gamma", "$h$", "$C$",
                   r"\varrho", "local horizontal"]:
        assert symbol in drawn
    without_centre = " ".join(texts(figures.forces_diagram(show_center_of_curvature=False)))
    assert "$C$" not in without_centre and r"\varrho" not in without_centre


@pytest.mark.parametrize("n", [1, 2, 3])
def test_stack_diagram_labels_each_stage_mass(n):
    drawn = texts(figures.stack_diagram(n))
    for i in range(1, n + 1):
        for symbol in (f"$m_0)_{i}$", f"$m_E)_{i}$", f"$m_p)_{i}$", f"stage {i}"):
            assert symbol in drawn
    assert f"$m_0)_{n + 1}$" not in drawn
    assert "$m_{PL}$" in drawn


@pytest.mark.parametrize("n", [0, 6, 2.0])
def test_stack_diagram_rejects_bad_stage_counts(n):
    with pytest.raises(ValueError, match="n_stages"):
        figures.stack_diagram(n)


def test_parallel_stack_diagram_has_core_boosters_and_payload():
    drawn = " ".join(texts(figures.parallel_stack_diagram()))
    assert drawn.count("strap-on") == 2
    assert "core vehicle" in drawn and "payload" in drawn


# --- Section 13.3: thrust against altitude -------------------------------------------------

def test_thrust_altitude_defaults_give_example_13_2_thrust():
    # By hand: jet 244.1 * 4000 = 976 400 N; sea level (73 000 - 101 325) * 1.5 = -42 487.5 N
    # -> 933 912.5 N, Example 13.2's 933.91 kN; vacuum + 73 000 * 1.5 -> 1 085 900 N.
    ax = figures.thrust_altitude_figure().axes[0]
    total, jet, vacuum = ax.lines[:3]
    assert total.get_xdata()[0] == 0.0 and total.get_xdata()[-1] == pytest.approx(80.0)
    assert total.get_ydata()[0] == pytest.approx(933.9125, rel=1e-9)
    assert jet.get_ydata()[0] == pytest.approx(976.4, rel=1e-12)
    assert vacuum.get_ydata()[0] == pytest.approx(1085.9, rel=1e-12)
    # Above 80 km p_a < 1.1 Pa: within 2 N of vacuum.
    assert total.get_ydata()[-1] == pytest.approx(1085.9, abs=2e-3)


def test_thrust_altitude_secondary_axis_reads_specific_impulse():
    fig = figures.thrust_altitude_figure()
    fig.draw_without_rendering()
    ax = fig.axes[0]
    (isp_axis,) = ax.child_axes
    # Isp = T / (mdot g0), Eq. (13.20), so the right scale is the left one over mdot g0 ...
    low, high = ax.get_ylim()
    expected = [low * 1e3 / (244.1 * 9.81), high * 1e3 / (244.1 * 9.81)]
    np.testing.assert_allclose(isp_axis.get_ylim(), expected, rtol=1e-12)
    # ... and the sea-level thrust reads as Example 13.2's 390 s.
    assert 933_912.5 / (244.1 * 9.81) == pytest.approx(390.0, abs=0.05)


def test_thrust_altitude_marks_the_matched_altitude():
    drawn = " ".join(texts(figures.thrust_altitude_figure()))
    assert re.search(r"p_a = p_e\$ at 2\.\d km", drawn)  # 73 kPa is near 2.7 km in the ISA
    assert "p_a = p_e" not in " ".join(texts(figures.thrust_altitude_figure(p_e=0.0)))


# --- Fig. 13.3: the gravity turn -----------------------------------------------------------

def test_gravity_turn_lines_end_at_the_burnout_state():
    # by default the figure flies Example 13.3 as its text states it: T = 933.913 kN
    fig = figures.gravity_turn_figure()
    plot_path, plot_q = fig.axes
    result = simulate_gravity_turn(thrust=933.913e3, **VEHICLE)
    path = plot_path.lines[0]
    assert path.get_xdata()[-1] == pytest.approx(result.burnout_downrange / 1e3, rel=1e-12)
    assert path.get_ydata()[-1] == pytest.approx(result.burnout_altitude / 1e3, rel=1e-12)
    # ... which is the chapter's burnout (Example 13.3: 110.324 km altitude, 318.364 km
    # downrange, printed from its rkf45 run; the converged solution differs in the 4th digit).
    assert path.get_ydata()[-1] == pytest.approx(110.324, rel=2e-3)
    assert path.get_xdata()[-1] == pytest.approx(318.364, rel=2e-3)
    q = plot_q.lines[0]
    np.testing.assert_allclose(q.get_xdata(), result.dynamic_pressure / 1e3, rtol=1e-12)


def test_gravity_turn_marks_max_q():
    fig = figures.gravity_turn_figure()
    max_q_mark = fig.axes[1].lines[2]
    q_kpa, h_km = max_q_mark.get_xdata()[0], max_q_mark.get_ydata()[0]
    # Example 13.3: q_max = 15.8 kPa (0.156 atm) at 9.42 km (printed; the converged max-q
    # altitude is 9.79 km: the chapter samples q at its output points).
    assert q_kpa == pytest.approx(15.8, rel=0.01)
    assert h_km == pytest.approx(9.42, rel=0.05)
    # ... and it is the largest q drawn.
    assert q_kpa >= fig.axes[1].lines[0].get_xdata().max()


def test_gravity_turn_that_falls_back_is_drawn_to_the_impact_with_a_message():
    # Section 13.4 notes that with a thrust-to-weight of 1.35 this vehicle falls back.
    fig = figures.gravity_turn_figure(thrust_to_weight=1.35)
    result = simulate_gravity_turn(thrust=1.35 * M0 * G0, **VEHICLE)
    assert result.impacted
    path = fig.axes[0].lines[0]
    assert path.get_ydata()[-1] == 0.0
    assert path.get_ydata().max() > 10.0  # it did climb
    assert any(f"Falls back to the ground\nat t = {result.impact_time:.1f} s" in t
               for t in texts(fig))


@pytest.mark.parametrize("ratio", [1.0, 0.5])
def test_gravity_turn_without_liftoff_shows_a_message(ratio):
    fig = figures.gravity_turn_figure(thrust_to_weight=ratio)
    assert any("Thrust-to-weight must exceed 1" in t for t in texts(fig))
    assert all(len(line.get_xdata()) == 0 for ax in fig.axes for line in ax.lines)


def test_gravity_turn_shows_other_rejected_settings_as_a_message():
    fig = figures.gravity_turn_figure(mass_ratio=1.0)  # simulate_gravity_turn: n must be > 1
    assert any("No ascent" in t and "mass_ratio" in t for t in texts(fig))


def test_gravity_turn_programming_errors_still_raise():
    with pytest.raises(TypeError):
        figures.gravity_turn_figure(thrust_to_weight="1.4")


def test_gravity_turn_redraws_in_place():
    plot = figures.GravityTurnPlot()
    plot.update(**PLOT_INPUTS)
    artists = list(plot.ax_path.lines)
    plot.update(**{**PLOT_INPUTS, "thrust_to_weight": 0.9})
    plot.update(**{**PLOT_INPUTS, "pitchover_angle_deg": 90.0})
    assert list(plot.ax_path.lines) == artists
    assert plot.message.get_text() == ""
    # Straight up, the vehicle climbs above the turned ascent's 110.3 km (Example 13.3) but
    # below the 337.6 km it would reach without drag (Example 13.2) ...
    top = plot.path_line.get_ydata().max()
    assert 110.3 < top < 337.6
    # ... and the axes follow the new ascent, to a round limit at most a third above it.
    assert 1.05 * top <= plot.ax_path.get_ylim()[1] < 1.4 * top
    # gamma_0 = 90 deg flies straight up: no downrange distance (cos 90 deg is 6e-17).
    assert np.abs(plot.path_line.get_xdata()).max() < 1e-9


# --- Section 13.4: sensitivity to the pitchover --------------------------------------------

def test_pitchover_sweep_matches_example_13_3_and_marks_the_fall_back():
    fig = figures.pitchover_sensitivity_figure(pitchover_angles_deg=(89.7, 90.0), n_points=7,
                                               pitchover_altitudes=None)
    top, bottom = fig.axes
    angles = top.lines[0].get_xdata()
    gamma, altitude = top.lines[0].get_ydata(), bottom.lines[0].get_ydata()
    np.testing.assert_allclose(angles, [89.7, 89.75, 89.8, 89.85, 89.9, 89.95, 90.0])
    # Example 13.3 (89.85 deg): burnout at 9.154 deg and 110.324 km (printed, rkf45 run).
    assert gamma[3] == pytest.approx(9.154, rel=2e-3)
    assert altitude[3] == pytest.approx(110.324, rel=2e-3)
    # Straight up (90 deg) it burns out flying vertically.
    assert gamma[-1] == 90.0
    # At 89.7 deg it falls back: no point, and a shaded band from the left edge.
    assert np.isnan(gamma[0]) and np.isnan(altitude[0])
    band = top.patches[0].get_extents().transformed(top.transData.inverted())
    assert band.x0 == pytest.approx(89.7)
    assert 89.7 < band.x1 < 89.75


def test_pitchover_sweep_over_altitude_adds_a_column():
    fig = figures.pitchover_sensitivity_figure(n_points=3, pitchover_altitudes=(100.0, 300.0))
    assert len(fig.axes) == 4
    altitudes = fig.axes[1].lines[0].get_xdata()
    np.testing.assert_allclose(altitudes, [100.0, 200.0, 300.0])


@pytest.mark.parametrize("kwargs", [
    {"thrust_to_weight": 0.9}, {"pitchover_angles_deg": (90.0, 89.0)}, {"n_points": 1},
])
def test_pitchover_sweep_rejects_bad_input(kwargs):
    with pytest.raises(ValueError):
        figures.pitchover_sensitivity_figure(pitchover_altitudes=None, **kwargs)


# --- Fig. 13.4: burnout speed against payload ratio ----------------------------------------

def test_payload_ratio_curves_follow_eq_13_39():
    fig = figures.payload_ratio_figure(structural_ratios=(0.3, 0.1), max_payload_ratio=0.5)
    lines = [line for line in fig.axes[0].lines if line.get_visible()]
    assert [line.get_label() for line in lines] == [r"$\varepsilon$ = 0.1",
                                                    r"$\varepsilon$ = 0.3"]
    lam, speed = lines[0].get_xdata(), lines[0].get_ydata()
    assert lam[0] == 0.0 and lam[-1] == pytest.approx(0.5)
    # No payload: v_bo / (Isp g0) = ln(1/eps) = ln 10.
    assert speed[0] == pytest.approx(math.log(10.0), rel=1e-12)
    # Section 13.5: eps = 0.1 and lambda = 0.05 give ln(1.05/0.15) = ln 7 = 1.946
    # (the chapter prints 1.94).
    assert np.interp(0.05, lam, speed) == pytest.approx(math.log(7.0), rel=1e-12)
    assert lines[1].get_ydata()[-1] == pytest.approx(math.log(1.5 / 0.8), rel=1e-12)


def test_payload_ratio_without_curves_shows_a_message():
    fig = figures.payload_ratio_figure(structural_ratios=())
    assert "Choose at least one structural ratio." in texts(fig)
    assert fig.axes[0].get_legend() is None


@pytest.mark.parametrize("kwargs", [{"structural_ratios": (0.1, 1.0)},
                                    {"structural_ratios": 0.1},
                                    {"max_payload_ratio": 0.0}])
def test_payload_ratio_rejects_bad_input(kwargs):
    with pytest.raises(ValueError):
        figures.payload_ratio_figure(**kwargs)


# --- Fig. 13.8: burnout speed against number of stages --------------------------------------

def test_stage_count_asymptote_is_eq_13_61():
    ax = figures.stage_count_figure().axes[0]
    # Eq. (13.61) by hand: 350 * 9.81 * (1 - 0.15) * ln(1/0.05) = 8742.97 m/s; Section 13.5
    # prints 8.743 km/s.
    limit = 350 * 9.81 * 0.85 * math.log(20) / 1e3
    assert limit == pytest.approx(8.743, abs=5e-4)
    asymptote = ax.lines[0]
    assert asymptote.get_linestyle() == "--"
    np.testing.assert_allclose(asymptote.get_ydata(), [limit, limit], rtol=1e-12)
    assert "8.743 km/s" in " ".join(texts(ax.figure))


def test_stage_count_markers_are_examples_13_4_and_13_5():
    ax = figures.stage_count_figure(max_stages=10).axes[0]
    stages, speed = ax.lines[1].get_xdata(), ax.lines[1].get_ydata()
    np.testing.assert_array_equal(stages, np.arange(1, 11))
    # Examples 13.4 and 13.5: 5.657, 7.407 and 7.928 km/s for one, two and three stages
    # (the last is 7.9285 to five figures: the chapter truncates it).
    np.testing.assert_allclose(speed[:3], [5.657, 7.407, 7.928], rtol=1e-4)
    assert np.all(np.diff(speed) > 0) and speed[-1] < 8.743


# --- Fig. 13.9: the Lagrange multiplier ----------------------------------------------------

def test_lagrange_figure_marks_example_13_6_extremum():
    ax_map, ax_line, _colorbar = figures.lagrange_figure().axes
    # Example 13.6: x = -1.2, y = 0.6, z = -1.8 on the line y = 2x + 3.
    marker = [line for line in ax_map.lines if line.get_marker() == "o"][0]
    assert (marker.get_xdata()[0], marker.get_ydata()[0]) == pytest.approx((-1.2, 0.6))
    profile, top = ax_line.lines
    assert (top.get_xdata()[0], top.get_ydata()[0]) == pytest.approx((-1.2, -1.8))
    # The marked point is the highest of the profile along the line.
    assert profile.get_ydata().max() <= -1.8 + 1e-12


# --- Section 13.6: optimal against restricted staging -------------------------------------

def test_staging_comparison_marks_example_13_7_and_the_restricted_vehicle():
    ax = figures.staging_comparison_figure().axes[0]
    marks = [line for line in ax.lines if line.get_marker() == "o"]
    optimal, restricted = (line.get_ydata()[0] for line in marks)
    # Example 13.7: m0 = 191,200 kg (4 significant figures printed).
    assert optimal == pytest.approx(191.2, rel=5e-4)
    # Restricted, three stages of 350 s and 0.15 (the means), Eq. (13.59) solved by hand for
    # pi_PL at 10 km/s: pi^(1/3) = (exp(-v/(3c)) - eps)/(1 - eps), m0 = m_PL / pi.
    root = (math.exp(-10e3 / (3 * 350 * 9.81)) - 0.15) / 0.85
    assert restricted == pytest.approx(5000 / root**3 / 1e3, rel=1e-4)


def test_staging_comparison_follows_the_true_optimum_at_low_speeds():
    ax = figures.staging_comparison_figure(velocity_range=(4e3, 14e3)).axes[0]
    speeds, masses = ax.lines[0].get_xdata(), ax.lines[0].get_ydata()
    # at 4 km/s the lightest vehicle leaves stage 3 idle (n = 1, no mass)
    low = optimal_staging(**examples.EXAMPLE_13_7.optimal_staging_inputs(burnout_velocity=4e3))
    assert low.idle.tolist() == [False, False, True]
    assert masses[0] == pytest.approx(low.total_mass / 1e3, rel=1e-12)
    assert np.all(np.isfinite(masses))
    assert speeds[-1] == pytest.approx(14.0)


def test_staging_comparison_of_similar_stages_is_restricted_staging():
    # Example 13.5's stages: optimal staging of similar stages is restricted staging, and
    # at 7.928 km/s with pi_PL = 0.05 the vehicle weighs m_PL / 0.05 = 200,000 kg.
    ax = figures.staging_comparison_figure(isp=[350] * 3, structural_ratio=[0.15] * 3,
                                           payload_mass=10_000,
                                           burnout_velocity=7928.0).axes[0]
    optimal, restricted = (line.get_ydata()[0] for line in ax.lines
                           if line.get_marker() == "o")
    assert optimal == pytest.approx(restricted, rel=1e-4)
    assert optimal == pytest.approx(200.0, rel=5e-4)


def test_thrust_derivation_diagram_draws_both_states_and_the_pressures():
    # Fig. 13.2 of the chapter: (a) the system at t (m, v) and at t + dt (m - dm at v + dv,
    # the exhaust dm at v_e), the terms of Eq. (13.9); (b) p_a around, p_e over A_e, Eq. (13.16)
    fig = figures.thrust_derivation_diagram()
    assert isinstance(fig, Figure) and not Gcf.get_all_fig_managers()
    drawn = " ".join(texts(fig))
    for symbol in ["(a)", "(b)", "$m$", "$v$", r"$m - \Delta m$", r"$v + \Delta v$",
                   r"$\Delta m$", "$v_e$", r"\hat{\mathbf{i}}", "$p_a$", "$p_e$", "$A_e$",
                   r"(p_e - p_a)"]:
        assert symbol in drawn, symbol
    assert fig._repr_png_().startswith(b"\x89PNG")


# --- The page "To orbit" ---------------------------------------------------------------------


def test_ascent_figure_draws_the_speed_in_space_beside_the_speed_over_the_ground():
    r = _ascent()
    fig = figures.ascent_figure(r, orbit_altitude=300e3)
    speed_axes = next(ax for ax in fig.axes if ax.get_ylabel().startswith("speed"))
    lines = {line.get_label(): line for line in speed_axes.get_lines()}
    assert lines["in space"].get_ydata()[-1] == pytest.approx(r.burnout_inertial_speed / 1e3)
    assert lines["over the ground"].get_ydata()[-1] == pytest.approx(r.burnout_speed / 1e3)
    # v_c at 300 km in the field g0 R_E^2
    circular = lines["circular at 300 km"].get_ydata()[0]
    assert circular == pytest.approx(math.sqrt(G0 * 6378e3**2 / 6678e3) / 1e3)
    angle_axes = next(ax for ax in fig.axes if ax.get_ylabel().startswith("flight-path"))
    assert angle_axes.get_lines()[0].get_ydata()[-1] == pytest.approx(
        r.burnout_inertial_gamma_deg)


def test_budget_figure_names_each_part_once_and_ticks_the_ideal_gain():
    fig = figures.delta_v_budget_figure(BUDGETS)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "speed budget Δv [km/s]"  # the bars' names are their labels
    names = [t.get_text() for t in ax.get_legend().get_texts()]
    assert names == ["speed in orbit", "drag + gravity (assumed)", "drag loss", "gravity loss",
                     "climb on the coast", "left over", "earth's rotation"]
    ticks = [line.get_xdata()[0] for line in ax.get_lines()]
    for (_, parts, gain), tick in zip(BUDGETS, ticks, strict=True):
        assert tick == pytest.approx((sum(parts.values()) - gain) / 1e3)
