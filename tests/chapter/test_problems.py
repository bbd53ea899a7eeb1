"""The chapter's Problems 13.2-13.6 and the library functions added to solve them.

Each problem is asserted against the chapter's printed answer at its printed
precision where ours agrees; where it does not, against an independent
derivation, with the printed value and the gap in a comment (and the assumption
that explains the gap, where we found one).
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from rocketlib import (
    G0,
    R_EARTH,
    InfeasibleDesignError,
    delta_v,
    mass_ratio,
    optimal_staging,
    restricted_staging,
)
from rocketlib.examples import (
    PROBLEM_13_2,
    PROBLEM_13_3,
    PROBLEM_13_4,
    PROBLEM_13_5,
    PROBLEM_13_6,
)
from rocketlib.lagrange import ConstrainedExtremum, extrema_on_circle
from rocketlib.orbits import (
    MU_EARTH,
    OMEGA_EARTH,
    circular_orbit_speed,
    launch_delta_v,
    surface_rotation_speed,
)
from rocketlib.performance import RoundTripResult, round_trip_vehicle
from rocketlib.staging import (
    Stage,
    payload_for_delta_v,
    payload_ratio,
    stage_delta_vs,
    staged_delta_v,
)

# ---------------------------------------------------------------------------------------------
# Orbit speeds and the earth's rotation
# ---------------------------------------------------------------------------------------------


def test_circular_speed_at_the_surface_section_13_5():
    # Section 13.5: "the circular orbital velocity at the earth's surface is 7.905 km/s"
    assert circular_orbit_speed(0.0) / 1e3 == pytest.approx(7.905, abs=5e-4)


def test_circular_speed_at_300_km_by_hand():
    # sqrt(398,600 / 6678) km/s
    assert circular_orbit_speed(300e3) == pytest.approx(math.sqrt(398_600 / 6678) * 1e3, rel=1e-12)
    assert MU_EARTH == 398_600e9


def test_surface_rotation_speed_at_kennedy_about_0_41_km_s():
    # omega R_E cos(28.5 deg) = 7.292115e-5 * 6378 km * 0.87882 = 0.4087 km/s
    v = surface_rotation_speed(28.5)
    assert v / 1e3 == pytest.approx(0.41, abs=0.005)
    assert v == pytest.approx(7.292115e-5 * 6378e3 * math.cos(math.radians(28.5)), rel=1e-12)
    assert surface_rotation_speed(0.0) == pytest.approx(OMEGA_EARTH * R_EARTH, rel=1e-15)
    assert surface_rotation_speed(-90.0) == pytest.approx(0.0, abs=1e-12)
    # one sidereal day, 86,164.1 s
    assert 2 * math.pi / OMEGA_EARTH == pytest.approx(86_164.1, abs=0.1)


def test_launch_delta_v_budget():
    expected = math.sqrt(398_600e9 / 6678e3) - 7.292115e-5 * 6378e3 * math.cos(
        math.radians(28.5)
    ) + 2e3
    dv = launch_delta_v(300e3, latitude_deg=28.5, losses=2e3)
    assert dv == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: circular_orbit_speed(-1.0), "altitude"),
        (lambda: circular_orbit_speed(math.nan), "altitude"),
        (lambda: surface_rotation_speed(91.0), "latitude_deg"),
        (lambda: surface_rotation_speed("28.5"), "latitude_deg"),
        (lambda: launch_delta_v(300e3, latitude_deg=28.5, losses=-1.0), "losses"),
        (lambda: launch_delta_v(-300e3, latitude_deg=28.5, losses=0.0), "altitude"),
    ],
)
def test_orbit_functions_reject_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()


# ---------------------------------------------------------------------------------------------
# Tandem stages of given masses
# ---------------------------------------------------------------------------------------------


def test_one_stage_is_the_rocket_equation():
    stage = Stage(propellant_mass=8000.0, empty_mass=1500.0, isp=320.0)
    assert staged_delta_v([stage], 500.0) == pytest.approx(
        delta_v(320.0, m0=10_000.0, mf=2000.0), rel=1e-14
    )


def test_example_13_4b_restricted_two_stage_vehicle():
    # Example 13.4(b): m_E1 = 23,292 kg, m_E2 = 5208 kg, m_p1 = 131,990 kg, m_p2 = 29,513 kg,
    # payload 10,000 kg, Isp 350 s: v_bo = 7.407 km/s (masses printed to 5 significant figures)
    stages = [Stage(131_990, 23_292, 350), Stage(29_513, 5208, 350)]
    assert staged_delta_v(stages, 10_000) / 1e3 == pytest.approx(7.407, abs=5e-4)


def test_example_13_4b_similar_stages_add_equal_speeds():
    # Example 13.4(b): both similar stages add Isp g0 ln n with n from Eq. (13.49), half of
    # the printed 7.407 km/s each (masses printed to 5 significant figures)
    n = 1 / (0.05**0.5 * (1 - 0.15) + 0.15)
    stages = [Stage(131_990, 23_292, 350), Stage(29_513, 5208, 350)]
    gains = stage_delta_vs(stages, 10_000)
    assert gains == pytest.approx([350 * 9.81 * math.log(n)] * 2, rel=2e-4)
    assert gains.sum() == pytest.approx(staged_delta_v(stages, 10_000), rel=1e-15)


def test_example_13_7_optimal_vehicle_reaches_10_km_s():
    # Example 13.7's printed empty and propellant masses (4 significant figures), 5000 kg payload
    stages = [Stage(149_100, 16_570, 400), Stage(15_360, 2710, 350), Stage(1982, 495.4, 300)]
    assert staged_delta_v(stages, 5000) / 1e3 == pytest.approx(10.0, rel=1e-3)


def test_payload_for_delta_v_inverts_staged_delta_v():
    stages = [Stage(40_000, 5_000, 280), Stage(9_000, 1_200, 320), Stage(1_500, 300, 340)]
    for payload in (0.5, 250.0, 4_000.0, 1e6):
        dv = staged_delta_v(stages, payload)
        assert payload_for_delta_v(dv, stages) == pytest.approx(payload, rel=1e-9)


def test_payload_for_delta_v_infeasible_names_the_zero_payload_speed():
    stages = [Stage(900e3, 150e3, 290), Stage(600e3, 30e3, 450)]
    dv_max = staged_delta_v(stages, 0.0)
    with pytest.raises(InfeasibleDesignError, match=rf"delta_v must be < {dv_max:.3f} m/s"):
        payload_for_delta_v(dv_max, stages)
    with pytest.raises(InfeasibleDesignError, match="no payload"):
        payload_for_delta_v(20e3, stages)


@pytest.mark.parametrize(
    ("call", "pattern"),
    [
        (lambda: Stage(0.0, 1.0, 300.0), "propellant_mass"),
        (lambda: Stage(1.0, -1.0, 300.0), "empty_mass"),
        (lambda: Stage(1.0, 1.0, math.inf), "isp"),
        (lambda: staged_delta_v([], 1.0), "stages"),
        (lambda: staged_delta_v(Stage(1.0, 1.0, 300.0), 1.0), "stages"),
        (lambda: staged_delta_v([Stage(1.0, 1.0, 300.0), (1.0, 1.0, 300.0)], 1.0),
         r"stages\[1\]"),
        (lambda: staged_delta_v([Stage(1.0, 1.0, 300.0)], -1.0), "payload_mass"),
        (lambda: payload_for_delta_v(0.0, [Stage(1.0, 1.0, 300.0)]), "delta_v"),
        (lambda: payload_for_delta_v(100.0, "stages"), "stages"),
    ],
)
def test_tandem_stage_functions_reject_bad_input(call, pattern):
    with pytest.raises(ValueError, match=pattern):
        call()


def test_payload_ratio_inverts_eq_13_38():
    # Section 13.5's case: eps = 0.1, lambda = 0.05 give n = 1.05 / 0.15 = 7 (Eq. 13.38)
    n = mass_ratio(0.05, 0.1)
    assert n == pytest.approx(7.0, rel=1e-14)
    assert payload_ratio(7.0, 0.1) == pytest.approx(0.05, rel=1e-12)
    for lam in (0.0, 0.3, 2.5):
        assert payload_ratio(mass_ratio(lam, 0.2), 0.2) == pytest.approx(lam, abs=1e-13)
    assert payload_ratio(1 / 0.1, 0.1) == pytest.approx(0.0, abs=1e-15)  # no payload at n = 1/eps


@pytest.mark.parametrize(
    ("n", "eps", "pattern"),
    [(1.0, 0.1, "mass_ratio"), (10.5, 0.1, "mass_ratio"), (2.0, 1.0, "structural_ratio"),
     (math.nan, 0.1, "mass_ratio")],
)
def test_payload_ratio_rejects(n, eps, pattern):
    with pytest.raises(ValueError, match=pattern):
        payload_ratio(n, eps)


# ---------------------------------------------------------------------------------------------
# Problem 13.2: payload to a 300 km orbit from Kennedy Space Center
# ---------------------------------------------------------------------------------------------

P13_2_STAGES = PROBLEM_13_2.stages


def _p13_2_payload_by_hand(dv):
    """Bisection on the two-stage rocket equation written out (Eq. 13.28 for each stage)."""
    c1, c2 = 290 * G0, 450 * G0

    def speed(m):
        return c1 * math.log((1_680e3 + m) / (780e3 + m)) + c2 * math.log((630e3 + m) / (30e3 + m))

    low, high = 0.0, 1e7
    for _ in range(200):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if speed(mid) > dv else (low, mid)
    return 0.5 * (low + high)


def test_problem_13_2_payload(problem_13_2):
    # Printed answer: 114,000 kg. Ours: 110,773 kg, 2.8 % less. The delta-v is
    # sqrt(398,600/6678) = 7.7258 km/s, less 0.4087 km/s of rotation at latitude 28.5 deg, plus
    # 2 km/s of losses: 9.3171 km/s; 114,000 kg would need 9.2311 km/s, 86 m/s less, which is more
    # than any rotation boost at latitude 28.5 deg can give (the equatorial 0.4651 km/s gives
    # 112,878 kg). Parallel burning of both stages from liftoff gives less, not more (field-free,
    # the core then carries the booster casings while it burns). See the next test.
    dv = launch_delta_v(**problem_13_2.launch_delta_v_inputs())
    assert dv / 1e3 == pytest.approx(9.3171, abs=5e-5)
    payload = payload_for_delta_v(dv, problem_13_2.stages)
    assert payload == pytest.approx(_p13_2_payload_by_hand(dv), rel=1e-9)
    assert payload == pytest.approx(110_773, abs=1)
    assert payload / 114_000 - 1 == pytest.approx(-0.028, abs=0.001)


def test_problem_13_2_printed_answer_uses_the_equatorial_speed_at_orbit_radius():
    # The one assumption we found that reproduces the printed 114,000 kg (3 significant figures):
    # a rotation boost of omega (R_E + h) = 0.487 km/s, i.e. the latitude ignored and the orbit
    # radius used in place of the earth's: 113,704 kg.
    dv = circular_orbit_speed(300e3) - OMEGA_EARTH * (R_EARTH + 300e3) + 2e3
    assert payload_for_delta_v(dv, P13_2_STAGES) == pytest.approx(114_000, abs=500)


# ---------------------------------------------------------------------------------------------
# Problem 13.3: the LEO-GEO tug
# ---------------------------------------------------------------------------------------------


def test_problem_13_3_empty_mass():
    # By hand: with n = exp(4.22 / (0.450 * 9.81)) on both legs, the return leg gives
    # m_p2 = (n - 1) m_E and the outbound leg, with m_p1 = 4 m_p2,
    # m_E + 5 (n - 1) m_E + m_PL = n (n m_E + m_PL), i.e. m_E = m_PL / (4 - n) = 2502 kg.
    # Printed answer: 2733 kg, 9.2 % more. It is reproduced to all four printed digits with
    # Isp = 430 s instead of 450 s (next assertion): the answer belongs to a 430 s engine.
    n = math.exp(4.22e3 / (450 * G0))
    tug = PROBLEM_13_3.round_trip_inputs()
    r = round_trip_vehicle(**tug)
    assert r.empty_mass == pytest.approx(3500 / (4 - n), rel=1e-12)
    assert r.empty_mass == pytest.approx(2502, abs=0.5)
    printed = PROBLEM_13_3.printed["empty mass [kg]"]
    assert printed.agrees(round_trip_vehicle(**{**tug, "isp": 430}).empty_mass)


def test_round_trip_legs_satisfy_the_rocket_equation():
    r = round_trip_vehicle(3.0e3, delta_v_back=2.0e3, isp=320, payload_mass=1000,
                           propellant_ratio=3.5)
    assert isinstance(r, RoundTripResult)
    m_pl = 1000
    out = delta_v(320, m0=r.initial_mass, mf=r.empty_mass + r.return_propellant + m_pl)
    back = delta_v(320, m0=r.empty_mass + r.return_propellant, mf=r.empty_mass)
    assert out == pytest.approx(3.0e3, rel=1e-12)
    assert back == pytest.approx(2.0e3, rel=1e-12)
    assert r.outbound_propellant == pytest.approx(3.5 * r.return_propellant, rel=1e-12)
    assert r.initial_mass == pytest.approx(
        r.empty_mass + r.outbound_propellant + r.return_propellant + m_pl, rel=1e-12
    )


def test_round_trip_too_little_outbound_propellant_is_infeasible():
    # equal legs: feasible only for k > n (from m_E = m_PL / (k - n) (n - 1)/(n - 1))
    n = math.exp(4.22e3 / (450 * G0))
    tug = PROBLEM_13_3.round_trip_inputs()
    with pytest.raises(InfeasibleDesignError, match=r"propellant_ratio must be > 2\.60"):
        round_trip_vehicle(**{**tug, "propellant_ratio": n})
    barely = round_trip_vehicle(**{**tug, "propellant_ratio": 1.001 * n})
    assert barely.empty_mass > 0


@pytest.mark.parametrize(
    ("name", "value"),
    [("delta_v_out", 0.0), ("delta_v_back", -1.0), ("isp", 0.0), ("payload_mass", 0.0),
     ("propellant_ratio", -4.0), ("propellant_ratio", math.nan)],
)
def test_round_trip_rejects(name, value):
    args = dict(delta_v_out=4.22e3, delta_v_back=4.22e3, isp=450, payload_mass=3500,
                propellant_ratio=4)
    with pytest.raises(ValueError, match=name):
        round_trip_vehicle(**{**args, name: value})


# ---------------------------------------------------------------------------------------------
# Problem 13.4: three similar stages
# ---------------------------------------------------------------------------------------------


def test_problem_13_4_mass_ratio_and_delta_v():
    # Printed: n = 2.04, delta-v = 6.50 km/s. pi_PL = 10/150, eps = 20/140 (Eq. 13.34).
    r = restricted_staging(**PROBLEM_13_4.restricted_staging_inputs())
    assert (r.structural_ratio, r.payload_fraction) == pytest.approx((20 / 140, 10 / 150))
    assert r.mass_ratio == pytest.approx(2.04, abs=5e-3)
    assert r.burnout_velocity / 1e3 == pytest.approx(6.50, abs=5e-3)
    # initial masses m0)_i = m_PL / pi^((3 - i + 1)/3), Eq. (13.54)
    p = (10 / 150) ** (1 / 3)
    assert r.initial_masses == pytest.approx([150_000, 10_000 / p**2, 10_000 / p], rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Problem 13.5 and the constrained-extremum helper
# ---------------------------------------------------------------------------------------------


def test_problem_13_5_extrema():
    # Printed: z = 0.1716 at (0.2929, -0.7071); z = 5.828 at (1.707, 0.7071); z = 0 at (0, 0)
    # and (1, -1). All four are right: on the circle x + y = 1 + sqrt(2) sin(t + 45 deg), so
    # z = (x + y)^2 is 3 + 2 sqrt 2 at its top, 3 - 2 sqrt 2 where x + y = 1 - sqrt 2 (a local
    # maximum: |x + y| is largest there), and 0 where the line x + y = 0 cuts the circle.
    found = extrema_on_circle(**PROBLEM_13_5.extrema_on_circle_inputs())
    assert all(isinstance(e, ConstrainedExtremum) for e in found)
    assert [e.kind for e in found] == ["minimum", "minimum", "maximum", "maximum"]
    zero_a, zero_b, local, top = found
    assert (zero_a.x, zero_a.y, zero_a.value) == pytest.approx((0, 0, 0), abs=5e-5)
    assert (zero_b.x, zero_b.y, zero_b.value) == pytest.approx((1, -1, 0), abs=5e-5)
    assert (local.x, local.y) == pytest.approx((0.2929, -0.7071), abs=5e-5)
    assert local.value == pytest.approx(0.1716, abs=5e-5)
    assert local.value == pytest.approx(3 - 2 * math.sqrt(2), rel=1e-12)
    assert (top.x, top.y) == pytest.approx((1.707, 0.7071), abs=5e-4)
    assert top.value == pytest.approx(5.828, abs=5e-4)
    assert top.value == pytest.approx(3 + 2 * math.sqrt(2), rel=1e-12)
    # eta from Eq. (13.66): 2(x + y) + 2 eta (x - 1) = 0 at the top, eta = -(1 + sqrt 2)/(1/sqrt 2)
    assert top.multiplier == pytest.approx(-(1 + math.sqrt(2)) * math.sqrt(2), rel=1e-6)


def test_extrema_of_a_linear_function_on_an_offset_circle():
    # f = x on (x - 2)^2 + (y - 3)^2 = 4: min at (0, 3), max at (4, 3); Eq. (13.66):
    # 1 + eta * 2 (x - 2) = 0, so eta = +1/4 at the minimum and -1/4 at the maximum.
    low, high = extrema_on_circle(lambda x, y: x + 0 * y, center=(2.0, 3.0), radius=2.0)
    assert (low.kind, high.kind) == ("minimum", "maximum")
    assert (low.x, low.y, low.value) == pytest.approx((0, 3, 0), abs=1e-7)
    assert (high.x, high.y, high.value) == pytest.approx((4, 3, 4), abs=1e-7)
    assert low.multiplier == pytest.approx(0.25, rel=1e-6)
    assert high.multiplier == pytest.approx(-0.25, rel=1e-6)


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        (dict(function="f"), "function must be callable"),
        (dict(center=(1.0,)), "center"),
        (dict(center=(1.0, "y")), "center"),
        (dict(center=(1.0, math.inf)), r"center\[1\]"),
        (dict(radius=0.0), "radius"),
        (dict(samples=4), "samples"),
        (dict(function=lambda x, y: 1.0), "shape"),
        (dict(function=lambda x, y: np.full_like(x, np.nan)), "finite"),
        (dict(function=lambda x, y: x**2 + y**2), "constant on the circle"),
    ],
)
def test_extrema_on_circle_rejects(kwargs, pattern):
    args = dict(function=lambda x, y: x * y, center=(0.0, 0.0), radius=1.0)
    with pytest.raises(ValueError, match=pattern):
        extrema_on_circle(**{**args, **kwargs})


# ---------------------------------------------------------------------------------------------
# Problem 13.6 (optimal_staging itself is tested in test_staging.py)
# ---------------------------------------------------------------------------------------------


def test_problem_13_6_against_a_brute_force_minimum():
    # Printed: 1125 kg; ours 1134.9 kg, 0.9 % more (test_staging.py: eta rounded to 1.72 s/km
    # before use reproduces the printed value). Independent: minimise m0 over ln n1 with n2 from
    # the speed constraint (Eq. 13.81) and the masses from Eq. (13.75).
    c1, c2, e1, e2, v, m_pl = 300 * G0, 235 * G0, 0.2, 0.3, 6.2e3, 10.0

    def total(u1):
        n1, n2 = math.exp(u1), math.exp((v - c1 * u1) / c2)
        m2 = (n2 - 1) / (1 - n2 * e2) * m_pl
        return (n1 - 1) / (1 - n1 * e1) * (m2 + m_pl) + m2 + m_pl

    low = (v - c2 * math.log(1 / e2)) / c1 + 1e-9
    best = minimize_scalar(total, bounds=(low, math.log(1 / e1) - 1e-9), method="bounded",
                           options={"xatol": 1e-12})
    r = optimal_staging(**PROBLEM_13_6.optimal_staging_inputs())
    assert r.total_mass == pytest.approx(best.fun, rel=1e-9)
    assert best.fun / 1125 - 1 == pytest.approx(0.009, abs=0.001)


def test_problem_13_6_printed_answer_from_a_rounded_multiplier():
    # Masses from Eqs. (13.87)-(13.88) with an eta 0.35 % below the root of Eq. (13.86)
    # (1.7205 instead of 1.7264 s/km, i.e. eta rounded to 1.72) give the printed 1125 kg.
    eta = optimal_staging(**PROBLEM_13_6.optimal_staging_inputs()).eta
    c = np.array([300, 235]) * G0
    eps = np.array([0.2, 0.3])

    def total_for(eta_value):
        n = (c * eta_value - 1) / (c * eps * eta_value)
        m2 = (n[1] - 1) / (1 - n[1] * eps[1]) * 10
        return (n[0] - 1) / (1 - n[0] * eps[0]) * (m2 + 10) + m2 + 10

    eta_printed = brentq(lambda e: total_for(e) - 1125, 0.9 * eta, eta)
    assert eta_printed / eta - 1 == pytest.approx(-0.0035, abs=0.001)
