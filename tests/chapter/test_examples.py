"""rocketlib.examples: the chapter's data sets, and their printed answers reached to the digit.

Each example's inputs go through rocketlib and every printed answer stored with it is met
to half a unit of its last printed digit, except the few the chapter itself rounds
differently (CHAPTER_ROUNDING: met to one unit), the few that do not follow from its data
(CHAPTER_SLIPS: tested to differ) and the one that belongs to data we do not have
(NOT_OURS), each with its reason below. So a typo in a stored input or printed value
cannot pass.
"""

import dataclasses
import math

import numpy as np
import pytest

from rocketlib import (
    G0,
    burn_time,
    burnout_velocity_limit,
    circular_orbit_speed,
    extrema_on_circle,
    flight_path_angle_rate,
    optimal_staging,
    restricted_staging,
    sounding_rocket,
)
from rocketlib import examples as ex

# printed value -> why ours differs by more than half a unit of its last digit
CHAPTER_ROUNDING = {
    ("EXAMPLE_13_5", "burnout speed [km/s]"): "7.92850 km/s, printed 7.928 (truncated)",
    ("EXAMPLE_13_7", "payload fraction"): "5000/191,200 of the rounded m0: 0.02615 exact",
    ("SECTION_13_5_SINGLE_STAGE_TO_ORBIT", "v_bo / (Isp g0)"): "ln n = 1.9459, printed 1.94 "
    "(truncated)",
}
# printed value -> why it does not follow from the data at all (ours is tested to differ)
CHAPTER_SLIPS = {
    ("SECTION_13_5_SINGLE_STAGE_TO_ORBIT", "minimum Isp [s]"): "7.905/0.019 of the rounded "
    "coefficient; the unrounded one gives 414.1 s",
}
# printed value -> why there is nothing of ours to set beside it
NOT_OURS = {
    ("PROBLEM_13_1", "max altitude for the chapter's own data [km]"): "the chapter's data table "
    "is missing from our copy; the course's Problem 13.1 has data of its own",
}


def assert_printed(name, ours):
    printed = getattr(ex, name).printed
    assert set(ours) == {k for k in printed if (name, k) not in NOT_OURS}, name
    for key, p in printed.items():
        if (name, key) in NOT_OURS:
            continue
        if (name, key) in CHAPTER_SLIPS:
            assert not p.agrees(ours[key], halves=2), (name, key)
        else:
            assert p.agrees(ours[key], halves=2 if (name, key) in CHAPTER_ROUNDING else 1), (
                name, key)


def test_example_13_2():
    v = ex.EXAMPLE_13_2
    r = sounding_rocket(**v.sounding_rocket_inputs())
    assert_printed("EXAMPLE_13_2", {
        "burnout mass [kg]": v.mf, "mass flow rate [kg/s]": v.mdot,
        "exhaust velocity [m/s]": r.exhaust_velocity, "burnout time [s]": r.burnout_time,
        "burnout altitude [km]": r.burnout_altitude / 1e3,
        "burnout speed [km/s]": r.burnout_speed / 1e3, "max altitude [km]": r.max_altitude / 1e3,
    })


def test_example_13_3_both_vehicles(example_13_3_vehicle, example_13_3_program_vehicle):
    text, program = ex.EXAMPLE_13_3, ex.EXAMPLE_13_3_PROGRAM
    assert example_13_3_vehicle["thrust"] == 933.913e3  # Example 13.3's text ...
    assert ex.EXAMPLE_13_2.thrust == 933.91e3  # ... and Example 13.2's, both as printed
    assert example_13_3_program_vehicle["m0"] == pytest.approx(68_000.08, abs=0.005)
    assert example_13_3_program_vehicle["diameter"] == pytest.approx(4.99999, abs=5e-6)
    assert program.thrust_to_weight == pytest.approx(1.4, rel=1e-15)
    assert text.gravity_turn_inputs(pitchover_angle_deg=89.8)["pitchover_angle_deg"] == 89.8
    assert "pitchover_angle_deg" not in text.vehicle_inputs()
    figure = text.figure_inputs()
    assert "thrust" not in figure
    assert figure["thrust_to_weight"] * text.m0 * G0 == pytest.approx(text.thrust, rel=1e-15)


def test_examples_13_4_and_13_5():
    one, two = (restricted_staging(**ex.EXAMPLE_13_4.restricted_staging_inputs(n)) for n in (1, 2))
    assert_printed("EXAMPLE_13_4", {
        "1-stage burnout speed [km/s]": one.burnout_velocity / 1e3,
        "1-stage total mass [kg]": one.total_mass,
        "1-stage empty mass [kg]": one.empty_masses[0],
        "1-stage propellant mass [kg]": one.propellant_masses[0],
        "2-stage burnout speed [km/s]": two.burnout_velocity / 1e3,
        "2-stage empty mass 1 [kg]": two.empty_masses[0],
        "2-stage empty mass 2 [kg]": two.empty_masses[1],
        "2-stage propellant mass 1 [kg]": two.propellant_masses[0],
        "2-stage propellant mass 2 [kg]": two.propellant_masses[1],
        "2-stage second stage share of total mass [%]":
            100 * two.initial_masses[1] / two.total_mass,
        "2-stage gain in burnout speed over 1 stage [%]":
            100 * (two.burnout_velocity / one.burnout_velocity - 1),
    })
    three = restricted_staging(**ex.EXAMPLE_13_5.restricted_staging_inputs())
    limit = burnout_velocity_limit(**ex.EXAMPLE_13_5.limit_inputs())
    ours = {"burnout speed [km/s]": three.burnout_velocity / 1e3,
            "limit burnout speed [km/s]": limit / 1e3,
            "gain in burnout speed over 2 stages [%]":
                100 * (three.burnout_velocity / two.burnout_velocity - 1),
            "limit over 3 stages [%]": 100 * (limit / three.burnout_velocity - 1)}
    for i in range(3):
        ours[f"empty mass {i + 1} [kg]"] = three.empty_masses[i]
        ours[f"propellant mass {i + 1} [kg]"] = three.propellant_masses[i]
    assert_printed("EXAMPLE_13_5", ours)
    with pytest.raises(ValueError, match=r"n_stages must be one of \(1, 2\)"):
        ex.EXAMPLE_13_4.restricted_staging_inputs(3)


def test_example_13_7():
    r = optimal_staging(**ex.EXAMPLE_13_7.optimal_staging_inputs())
    ours = {"eta [s/km]": r.eta * 1e3, "total mass [kg]": r.total_mass,
            "payload fraction": r.payload_fraction}
    for i in range(3):
        k = i + 1
        ours |= {f"exhaust velocity {k} [km/s]": r.isp[i] * G0 / 1e3,
                 f"mass ratio {k}": r.mass_ratios[i], f"step mass {k} [kg]": r.step_masses[i],
                 f"empty mass {k} [kg]": r.empty_masses[i],
                 f"propellant mass {k} [kg]": r.propellant_masses[i],
                 f"payload ratio {k}": r.payload_ratios[i],
                 f"second-order check {k}": r.second_order[i]}
    assert_printed("EXAMPLE_13_7", ours)


def test_problems_13_4_and_13_5():
    r = restricted_staging(**ex.PROBLEM_13_4.restricted_staging_inputs())
    assert_printed("PROBLEM_13_4", {"mass ratio": r.mass_ratio,
                                    "delta-v [km/s]": r.burnout_velocity / 1e3})
    zero_a, zero_b, local, top = extrema_on_circle(**ex.PROBLEM_13_5.extrema_on_circle_inputs())
    assert_printed("PROBLEM_13_5", {
        "z local max": local.value, "x at z local max": local.x, "y at z local max": local.y,
        "z max": top.value, "x at z max": top.x, "y at z max": top.y, "z min": zero_a.value,
        "x at z min 1": zero_a.x, "y at z min 1": zero_a.y, "x at z min 2": zero_b.x,
        "y at z min 2": zero_b.y,
    })


def test_example_13_3_states_a_burn_time_its_data_do_not_give():
    # the printed program output is tested against our ascent in test_example_13_3.py; the
    # statement's t_bo = 260 s is not what Eq. (13.25) gives, 238.776 s as the program prints
    # (for its T = 1.4 m0 g0; the same printed mapping)
    v = ex.EXAMPLE_13_3_PROGRAM
    t_bo = burn_time(v.isp, mass_ratio=v.mass_ratio, thrust_to_weight=v.thrust_to_weight)
    assert v.printed["burn time [s]"].agrees(t_bo)
    assert v.printed["burn time in the statement [s]"].value - t_bo > 20


def test_section_13_2_turning_rate():
    s = ex.SECTION_13_2_TURNING_RATE
    assert_printed("SECTION_13_2_TURNING_RATE", {
        "turning rate [deg/s]": flight_path_angle_rate(**s.flight_path_angle_rate_inputs())})


def test_section_13_5_single_stage_to_orbit():
    s = ex.SECTION_13_5_SINGLE_STAGE_TO_ORBIT
    # Eqs. (13.38)-(13.39) by hand: n = (1 + lambda) / (eps + lambda)
    ln_n = math.log((1 + s.payload_ratio) / (s.structural_ratio + s.payload_ratio))
    v_circ = circular_orbit_speed(0.0)
    assert_printed("SECTION_13_5_SINGLE_STAGE_TO_ORBIT", {
        "v_bo / (Isp g0)": ln_n, "v_bo / Isp [km/s per s]": ln_n * G0 / 1e3,
        "burnout speed [km/s]": s.isp * G0 * ln_n / 1e3,
        "circular speed at the surface [km/s]": v_circ / 1e3,
        "minimum Isp [s]": v_circ / (G0 * ln_n),
    })
    # the chapter's own division of its rounded numbers does give its 416 s
    printed = s.printed
    assert (printed["circular speed at the surface [km/s]"].value
            / printed["v_bo / Isp [km/s per s]"].value) == pytest.approx(416, abs=0.5)


def test_example_13_6():
    e = ex.EXAMPLE_13_6
    # Eqs. (13.66) for h = f + eta (y - a x - b), f = -x^2 - y^2: linear in (x, y, eta)
    a, b = e.slope, e.intercept
    x, y, eta = np.linalg.solve([[-2.0, 0.0, -a], [0.0, -2.0, 1.0], [-a, 1.0, 0.0]],
                                [0.0, 0.0, b])
    assert_printed("EXAMPLE_13_6", {"eta": eta, "x": x, "y": y, "z": e.function(x, y)})


def test_problem_13_1_keeps_the_chapters_answer_for_the_record():
    assert_printed("PROBLEM_13_1", {})
    assert ex.PROBLEM_13_1.printed["max altitude for the chapter's own data [km]"].value == 322


def test_typical_values_quoted_in_the_text():
    t = ex.TYPICAL_VALUES.printed
    for kind in ("solid propellant Isp", "liquid propellant Isp", "liftoff thrust-to-weight"):
        unit = " [s]" if "Isp" in kind else ""
        assert t[f"{kind}, low{unit}"].value < t[f"{kind}, high{unit}"].value
    assert t["ion propulsion Isp, above [s]"].value == 1e4


def test_every_data_set_is_frozen_and_named_in_all():
    for name in ex.__all__:
        obj = getattr(ex, name)
        if name.isupper():
            assert dataclasses.is_dataclass(obj) and obj.__dataclass_params__.frozen, name
            assert obj.__doc__, name
            with pytest.raises(TypeError):
                obj.printed["x"] = ex.Printed("1")  # read-only
