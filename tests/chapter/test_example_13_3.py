"""Section 13.2's turning rate and Example 13.3's printed output, digit by digit.

Every value the chapter's program printed is met to half a unit of its last printed digit
(``Printed.agrees``), with the program's own inputs and the chapter's RKF4(5) integrator.
"""

import pytest

from rocketlib import ATM, flight_path_angle_rate, simulate_gravity_turn
from rocketlib.examples import EXAMPLE_13_3, EXAMPLE_13_3_PROGRAM

# Example 13.3 as stated in the text (rounded inputs) and as the chapter's program had them
# (68,000.08 kg, 4.99999 m, T = 1.4 m0 g0): rocketlib.examples.
EXAMPLE = EXAMPLE_13_3.vehicle_inputs()
PROGRAM = EXAMPLE_13_3_PROGRAM.vehicle_inputs()
# The lines of the program's printed output, keyed like GravityTurnResult.in_chapter_units()
# (EXAMPLE_13_3.printed also has the two max-q figures the text quotes with Fig. 13.3).
PROGRAM_OUTPUT = ("burn time [s]", "max q [atm]", "time of max q [min]", "speed at max q [km/s]",
                  "altitude at max q [km]", "Mach number at max q", "burnout speed [km/s]",
                  "burnout flight-path angle [deg]", "burnout altitude [km]",
                  "burnout downrange [km]", "drag loss [km/s]", "gravity loss [km/s]")
PRINTED = {key: EXAMPLE_13_3.printed[key] for key in PROGRAM_OUTPUT}


@pytest.fixture(scope="module")
def program_rkf45():
    """The chapter's program: its inputs, its RKF4(5), in the chapter's units."""
    return simulate_gravity_turn(**PROGRAM, integrator="rkf45")


def test_in_chapter_units_has_the_lines_of_the_program_output(program_rkf45):
    assert tuple(program_rkf45.in_chapter_units()) == PROGRAM_OUTPUT


def test_flight_path_angle_rate_example_in_13_2():
    # Section 13.2: gamma = 85 deg, v = 110 m/s, h = 2 km gives dgamma/dt = -0.44 deg/s
    rate = flight_path_angle_rate(110.0, gamma_deg=85.0, altitude=2e3)
    assert rate == pytest.approx(-0.44, abs=0.005)


@pytest.mark.parametrize("key", PRINTED)
def test_rkf45_reproduces_every_printed_value_of_example_13_3(key, program_rkf45):
    assert PRINTED[key].agrees(program_rkf45.in_chapter_units()[key])


def test_rkf45_with_the_rounded_inputs_of_the_text():
    # With the example text's rounded inputs (68,000 kg, 933.913 kN, 5 m) the same program
    # lands within a few units of the last printed digit: the burn time (m0 0.08 kg lighter)
    # within one, the altitude, the most sensitive, within 5 m of 110.324 km.
    ours = simulate_gravity_turn(**EXAMPLE, integrator="rkf45").in_chapter_units()
    units = {"burn time [s]": 1, "burnout altitude [km]": 5, "burnout downrange [km]": 3}
    for key, printed in PRINTED.items():
        assert printed.agrees(ours[key], halves=2 * units.get(key, 0.5)), key


def test_text_of_example_13_3(program_rkf45):
    # "q_max = 15.8 kPa (0.156 atm) occurs 66.6 s into the flight at an altitude of 9.42 km
    # and a speed of 0.302 km/s (Mach 1)"; at burnout 110.3 km and 5.737 km/s.
    r = program_rkf45
    # 15.8 kPa is the rounded 0.156 atm times 101.3 kPa; q_max itself is 15.85 kPa.
    assert round(r.max_q / ATM, 3) * 101.3 == pytest.approx(15.8, abs=0.05)
    assert r.max_q / 1e3 == pytest.approx(15.85, abs=0.005)
    assert r.max_q_time == pytest.approx(66.6, abs=0.05)
    assert r.max_q_altitude / 1e3 == pytest.approx(9.42, abs=0.005)
    assert r.max_q_mach == pytest.approx(1.0, abs=0.05)
    assert r.burnout_altitude / 1e3 == pytest.approx(110.3, abs=0.05)
    # "the drag loss is much less than the gravity loss"
    assert r.drag_loss < r.gravity_loss / 4


def test_adaptive_agrees_with_the_chapter_where_the_chapter_converged():
    # Example 13.3: the burnout speed and both losses are insensitive to the integration error
    # of the chapter's program; the converged values meet its printed digits to one unit.
    ours = simulate_gravity_turn(**PROGRAM).in_chapter_units()
    for key in ("burn time [s]", "burnout speed [km/s]", "drag loss [km/s]",
                "gravity loss [km/s]", "max q [atm]"):
        assert PRINTED[key].agrees(ours[key], halves=2), key
