"""rocketlib.examples: the chapter's data sets, and their printed answers reached to the digit.

Each example's inputs go through rocketlib and every printed answer stored with it is met
to half a unit of its last printed digit, except the two the chapter itself rounds
differently (named below, and explained where they are tested in test_staging.py and
test_tables.py). So a typo in a stored input or printed value cannot pass.
"""

import dataclasses

import pytest

from rocketlib import (
    G0,
    burnout_velocity_limit,
    extrema_on_circle,
    optimal_staging,
    restricted_staging,
    sounding_rocket,
)
from rocketlib import examples as ex

# printed value -> why ours differs by more than half a unit of its last digit
CHAPTER_ROUNDING = {
    ("EXAMPLE_13_5", "burnout speed [km/s]"): "7.92850 km/s, printed 7.928 (truncated)",
    ("EXAMPLE_13_7", "payload fraction"): "5000/191,200 of the rounded m0: 0.02615 exact",
}


def assert_printed(name, ours):
    printed = getattr(ex, name).printed
    assert set(ours) == set(printed), name
    for key, p in printed.items():
        slack = 2 if (name, key) in CHAPTER_ROUNDING else 1
        half = 0.5 * p.resolution * (1 + 1e-9)  # a value exactly half-way rounds either way
        assert ours[key] == pytest.approx(p.value, abs=slack * half), (name, key)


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
    })
    three = restricted_staging(**ex.EXAMPLE_13_5.restricted_staging_inputs())
    ours = {"burnout speed [km/s]": three.burnout_velocity / 1e3,
            "limit burnout speed [km/s]":
                burnout_velocity_limit(**ex.EXAMPLE_13_5.limit_inputs()) / 1e3}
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
    })


def test_every_data_set_is_frozen_and_named_in_all():
    for name in ex.__all__:
        obj = getattr(ex, name)
        if name.isupper():
            assert dataclasses.is_dataclass(obj) and obj.__dataclass_params__.frozen, name
            assert obj.__doc__, name
            with pytest.raises(TypeError):
                obj.printed["x"] = ex.Printed("1")  # read-only
