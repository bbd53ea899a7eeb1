"""Tests of rocketlib.staging against the numbers printed in Chapter 13, Sections 13.5-13.6.

Expected values are the chapter's printed numbers, each with where it is printed; the
tolerance is half a unit in the last printed digit (see ``printed``) unless a comment says
why one value needs more. Independent checks (brute-force minimisation, the restricted
vehicle as a special case of the optimal one) and Hypothesis properties complete the picture.
"""

import dataclasses
import math

import numpy as np
import pytest
import scipy
from hypothesis import given, settings
from hypothesis import strategies as st
from packaging.version import Version
from scipy.optimize import minimize, minimize_scalar

from rocketlib import (
    G0,
    InfeasibleDesignError,
    OptimalStagingResult,
    RestrictedStagingResult,
    burnout_speed_range,
    burnout_velocity_limit,
    lagrange_speed,
    lagrange_speed_slope,
    mass_ratio,
    optimal_staging,
    restricted_staging,
    step_masses,
)
from rocketlib.examples import EXAMPLE_13_4, EXAMPLE_13_7, PROBLEM_13_4

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

KM = 1e3  # m per km: the chapter prints speeds in km/s, we work in m/s


def printed(text, sig=None, scale=1.0):
    """``pytest.approx`` of a printed number, within half a unit of its last digit.

    ``text`` is the number as printed ("23,292", "0.4668"); ``sig`` gives the number of
    significant figures where trailing zeros make it ambiguous ("165,700" to 4 figures);
    ``scale`` converts the printed unit to ours (``KM`` for km/s).
    """
    value = float(text.replace(",", ""))
    if sig is not None:
        half = 0.5 * 10.0 ** (math.floor(math.log10(abs(value))) - sig + 1)
    elif "." in text:
        half = 0.5 * 10.0 ** -len(text.split(".")[1])
    else:
        half = 0.5
    return pytest.approx(value * scale, abs=half * scale * (1 + 1e-9), rel=0)


def masses_from_mass_ratios(mass_ratios, structural_ratios, payload_mass):
    """Step masses from mass ratios by Eq. (13.88), top of the stack down (test helper)."""
    steps = []
    above = payload_mass
    for n, eps in zip(mass_ratios[::-1], structural_ratios[::-1], strict=True):
        m = (n - 1) / (1 - n * eps) * above
        steps.append(m)
        above += m
    return np.array(steps[::-1]), above


# ---------------------------------------------------------------------------------------
# Section 13.5: restricted staging
# ---------------------------------------------------------------------------------------

EX_13_4 = {k: v for k, v in EXAMPLE_13_4.restricted_staging_inputs().items() if k != "n_stages"}


def test_mass_ratio_eq_13_38():
    # Eq. (13.38) n = (1 + lambda)/(eps + lambda); Example 13.4(a): lambda = pi/(1 - pi)
    # (Eq. 13.41) with pi = 0.05, eps = 0.15 gives n = 1/(0.05 * 0.85 + 0.15), Eq. (13.42)
    assert mass_ratio(0.05 / 0.95, 0.15) == pytest.approx(1 / (0.05 * 0.85 + 0.15), rel=1e-14)
    assert mass_ratio(0.0, 0.2) == pytest.approx(5.0, rel=1e-15)  # no payload: n = 1/eps


def test_section_13_5_single_stage_remark():
    # Section 13.5 text after Eq. (13.39): eps = 0.1 and lambda = 0.05 give
    # "v_bo = 1.94 Isp g0 = 0.019 Isp (km/s)".
    log_n = math.log(mass_ratio(0.05, 0.1))
    # ln(1.05/0.15) = ln 7 = 1.9459 rounds to 1.95; the chapter truncated it to 1.94, so we
    # allow one unit of the last digit instead of half a unit.
    assert log_n == pytest.approx(1.94, abs=0.01)
    assert log_n * G0 / KM == printed("0.019")
    # "Isp of about 300 s ... would provide Delta v = 5.7 km/s"
    assert 300 * G0 * log_n == printed("5.7", scale=KM)


def test_section_13_5_minimum_isp_single_stage_to_orbit():
    # Section 13.5 text: circular speed 7.905 km/s needs "minimum specific impulse ... 416 s";
    # inverting Eq. (13.39), Isp = v / (g0 ln n).
    isp_min = 7.905 * KM / (G0 * math.log(mass_ratio(0.05, 0.1)))
    # We get 414.1 s. The chapter divided by its rounded coefficient: 7.905 / 0.019 = 416.05.
    # So this one value gets 2.5 s (0.6 %) instead of half a unit (0.5 s).
    assert isp_min == pytest.approx(416, abs=2.5)


def test_example_13_4a_single_stage():
    r = restricted_staging(1, **EX_13_4)
    assert r.burnout_velocity == printed("5.657", scale=KM)  # Example 13.4(a), boxed
    assert r.total_mass == printed("200,000", sig=6)  # Example 13.4(a), from Eq. (13.40)
    assert r.empty_masses == [printed("28,500", sig=5)]  # Example 13.4(a), Eq. (13.34)
    assert r.propellant_masses == [printed("161,500", sig=6)]  # Example 13.4(a)


def test_example_13_4b_two_stage():
    r = restricted_staging(2, **EX_13_4)
    assert r.burnout_velocity == printed("7.407", scale=KM)  # Example 13.4(b), boxed
    # Example 13.4(b), boxed, Eq. (13.51)
    assert r.empty_masses[0] == printed("23,292")
    assert r.empty_masses[1] == printed("5208")
    # Example 13.4(b), boxed, Eq. (13.53); 131,990 is 131,987 to 5 significant figures
    assert r.propellant_masses[0] == printed("131,990", sig=5)
    assert r.propellant_masses[1] == printed("29,513")
    # Example 13.4(b), last sentence: "The mass of the second stage, including the payload,
    # is 22.4% of the total vehicle mass."
    assert r.initial_masses[1] / r.total_mass == printed("0.224")
    # Text after Example 13.4: "the burnout velocity increased 31%"
    single = restricted_staging(1, **EX_13_4)
    assert r.burnout_velocity / single.burnout_velocity - 1 == printed("0.31")


def test_example_13_4b_totals_equal_single_stage():
    # Example 13.4(b): total empty and propellant masses "are the same as for the
    # single-stage rocket" (28,500 kg and 161,500 kg)
    r = restricted_staging(2, **EX_13_4)
    assert r.empty_masses.sum() == printed("28,500", sig=5)
    assert r.propellant_masses.sum() == printed("161,500", sig=6)


def test_example_13_5_three_stage():
    r = restricted_staging(3, **EX_13_4)
    # Example 13.5 prints 7.928 km/s; Eq. (13.56) gives 7.92850, which rounds to 7.929: the
    # chapter truncated. One unit of the last digit (1 m/s) instead of half a unit.
    assert r.burnout_velocity == pytest.approx(7.928 * KM, abs=1.0)
    # Example 13.5, Eqs. (13.57) and (13.58)
    assert r.empty_masses[0] == printed("18,948")
    assert r.empty_masses[1] == printed("6980")
    assert r.empty_masses[2] == printed("2572")
    assert r.propellant_masses[0] == printed("107,370", sig=5)
    assert r.propellant_masses[1] == printed("39,556")
    assert r.propellant_masses[2] == printed("14,573")
    # Example 13.5: "the total empty mass and total propellant mass are the same"
    assert r.empty_masses.sum() == printed("28,500", sig=5)
    assert r.propellant_masses.sum() == printed("161,500", sig=6)
    # Example 13.5: "the velocity increase over the two-stage rocket is just 7%"
    two = restricted_staging(2, **EX_13_4)
    assert r.burnout_velocity / two.burnout_velocity - 1 == printed("0.07")


def test_restricted_initial_masses_eq_13_47_13_54():
    # Eq. (13.54): m0)_2 = m_PL / pi^(2/3), m0)_3 = m_PL / pi^(1/3); Eq. (13.47) for N = 2
    r3 = restricted_staging(3, **EX_13_4)
    expected = [10_000 / 0.05, 10_000 / 0.05 ** (2 / 3), 10_000 / 0.05 ** (1 / 3)]
    assert r3.initial_masses == pytest.approx(expected, rel=1e-13)
    r2 = restricted_staging(2, **EX_13_4)
    assert r2.initial_masses == pytest.approx([200_000, 10_000 / 0.05**0.5], rel=1e-13)
    # common payload ratio, Eq. (13.48)
    assert r2.payload_ratio == pytest.approx(0.05**0.5 / (1 - 0.05**0.5), rel=1e-13)


def test_burnout_velocity_limit_section_13_5():
    # Text after Eq. (13.61): Isp = 350 s, pi = 0.05, eps = 0.15 give v_bo)_inf = 8.743 km/s,
    # "which is only 10% greater than v_bo of a three-stage vehicle"
    v_inf = burnout_velocity_limit(350, structural_ratio=0.15, payload_fraction=0.05)
    assert v_inf == printed("8.743", scale=KM)
    three = restricted_staging(3, **EX_13_4)
    assert v_inf / three.burnout_velocity - 1 == printed("0.10")
    # many stages approach the limit from below (Fig. 13.8)
    many = restricted_staging(100_000, **EX_13_4)
    assert many.burnout_velocity < v_inf
    assert many.burnout_velocity == pytest.approx(v_inf, rel=1e-5)


def test_problem_13_4_restricted_three_stage():
    # Problem 13.4: three similar stages, Isp = 310 s, m0 = 150,000 kg, total empty mass
    # 20,000 kg, payload 10,000 kg. Answer (a): n = 2.04, Delta v = 6.50 km/s.
    eps = 20_000 / (150_000 - 10_000)  # Eq. (13.34) over the whole vehicle
    pi_pl = 10_000 / 150_000  # Eq. (13.40)
    assert (PROBLEM_13_4.structural_ratio, PROBLEM_13_4.payload_fraction) == pytest.approx(
        (eps, pi_pl), rel=1e-15)
    r = restricted_staging(**PROBLEM_13_4.restricted_staging_inputs())
    assert r.mass_ratio == printed("2.04")
    assert r.burnout_velocity == printed("6.50", scale=KM)
    # the problem's data come back out
    assert r.total_mass == pytest.approx(150_000, rel=1e-14)
    assert r.empty_masses.sum() == pytest.approx(20_000, rel=1e-13)


def test_restricted_result_is_frozen_and_summarises():
    r = restricted_staging(2, **EX_13_4)
    assert isinstance(r, RestrictedStagingResult)
    assert r.n_stages == 2
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.burnout_velocity = 0.0
    with pytest.raises(ValueError, match="read-only"):
        r.empty_masses[0] = 0.0
    text = r.summary()
    assert isinstance(text, str)
    assert "7.407 km/s" in text  # Example 13.4(b)
    assert "5,208" in text and "23,29" in text
    assert len(text.splitlines()) == 2 + 2 + 2  # two header lines, rule + column line, 2 rows


# ---------------------------------------------------------------------------------------
# Section 13.6: optimal staging
# ---------------------------------------------------------------------------------------

# Example 13.7's inputs: the tests of the example take the conftest fixture example_13_7;
# module-level uses (parametrised and property tests) take this copy.
EX_13_7 = EXAMPLE_13_7.optimal_staging_inputs()


def test_example_13_7_eta_and_mass_ratios(example_13_7):
    r = optimal_staging(**example_13_7)
    assert isinstance(r, OptimalStagingResult)
    # Example 13.7: eta = 0.4668, printed with the chapter's c in km/s, so in s/km
    assert r.eta * KM == printed("0.4668")
    # Example 13.7, Eq. (13.87): n1 = 4.541, n2 = 2.507, n3 = 1.361
    assert r.mass_ratios[0] == printed("4.541")
    assert r.mass_ratios[1] == printed("2.507")
    assert r.mass_ratios[2] == printed("1.361")
    assert r.burnout_velocity == 10e3
    assert r.payload_mass == 5000
    assert r.n_stages == 3


def test_example_13_7_masses(example_13_7):
    r = optimal_staging(**example_13_7)
    # Example 13.7, Eq. (13.88): m1 = 165,700, m2 = 18,070, m3 = 2477 kg (4 figures)
    assert r.step_masses[0] == printed("165,700", sig=4)
    assert r.step_masses[1] == printed("18,070", sig=4)
    assert r.step_masses[2] == printed("2477")
    # Example 13.7: m0 = 191,200 kg
    assert r.total_mass == printed("191,200", sig=4)
    # Example 13.7, Eqs. (13.89)-(13.90)
    assert r.empty_masses[0] == printed("16,570", sig=4)
    assert r.empty_masses[1] == printed("2710", sig=4)
    assert r.empty_masses[2] == printed("495.4")
    assert r.propellant_masses[0] == printed("149,100", sig=4)
    assert r.propellant_masses[1] == printed("15,360", sig=4)
    assert r.propellant_masses[2] == printed("1982")
    # consistency of the parts
    assert r.step_masses.sum() + 5000 == pytest.approx(r.total_mass, rel=1e-14)
    assert r.initial_masses[0] == pytest.approx(r.total_mass, rel=1e-14)


def test_example_13_7_payload_ratios_and_fraction(example_13_7):
    r = optimal_staging(**example_13_7)
    # Example 13.7: lambda_1 = 0.1542, lambda_2 = 0.4139, lambda_3 = 2.018
    assert r.payload_ratios[0] == printed("0.1542")
    assert r.payload_ratios[1] == printed("0.4139")
    assert r.payload_ratios[2] == printed("2.018")
    # Example 13.7 prints pi_PL = 5000/191,200 = 0.0262. It divides by the rounded m0:
    # 5000/191,200 = 0.026151 rounds to 0.0262, whereas 5000/191,221 = 0.026148 rounds to
    # 0.0261. One unit of the last digit (1e-4) instead of half a unit.
    assert r.payload_fraction == pytest.approx(0.0262, abs=1e-4)


def test_example_13_7_second_order_check(example_13_7):
    r = optimal_staging(**example_13_7)
    # Example 13.7, Eq. (13.93): 0.4541, 0.3761, 0.2721. The chapter used eta in s/km and c in
    # km/s; eta * c is dimensionless, so the values are the same in SI.
    assert r.second_order[0] == printed("0.4541")
    assert r.second_order[1] == printed("0.3761")
    assert r.second_order[2] == printed("0.2721")
    assert np.all(r.second_order > 0)
    # With Eq. (13.87) the left side of Eq. (13.93) simplifies to 1 - 1/(c_i eta)
    c = np.array(example_13_7["isp"]) * G0
    assert r.second_order == pytest.approx(1 - 1 / (c * r.eta), rel=1e-12)


# The direct minimisations below are references computed with SLSQP. scipy 1.16 rewrote it;
# the older one (scipy 1.14, in Pyodide) stops short on some of these designs, so there the
# reference itself is not trustworthy and these tests do not run.
NEW_SLSQP = Version(scipy.__version__) >= Version("1.16")
needs_new_slsqp = pytest.mark.skipif(
    not NEW_SLSQP,
    reason="the SLSQP reference minimiser before scipy 1.16 fails on some of these designs",
)


@needs_new_slsqp
def test_example_13_7_against_direct_minimisation_over_step_masses(example_13_7):
    # Independent method: minimise m1 + m2 + m3 directly over the step masses, with the
    # burnout speed (Eqs. 13.73-13.74 and 13.80 for three stages) as an equality constraint.
    c = np.array(example_13_7["isp"]) * G0
    eps = np.array(example_13_7["structural_ratio"])
    m_pl = example_13_7["payload_mass"]
    scale = 1e5  # optimise in units of 100 t, for good conditioning

    def speed(x):
        m = x * scale
        above = np.array([m[1] + m[2] + m_pl, m[2] + m_pl, m_pl])
        n = (m + above) / (eps * m + above)
        return np.sum(c * np.log(n))

    solution = minimize(
        lambda x: x.sum(),
        x0=[1.0, 0.1, 0.01],
        method="SLSQP",
        bounds=[(1e-6, 10.0)] * 3,
        constraints=[{"type": "eq", "fun": lambda x: (speed(x) - 10e3) / 1e3}],
        options={"ftol": 1e-14, "maxiter": 500},
    )
    assert solution.success
    r = optimal_staging(**example_13_7)
    assert r.step_masses == pytest.approx(solution.x * scale, rel=1e-5)
    assert r.total_mass == pytest.approx(solution.x.sum() * scale + m_pl, rel=1e-8)


def test_problem_13_6_two_stage_optimum():
    # Problem 13.6: 10 kg payload to 6.2 km/s; stage 1 Isp 300 s, eps 0.2; stage 2 Isp 235 s,
    # eps 0.3. Printed answer: 1125 kg.
    r = optimal_staging(6.2e3, isp=[300, 235], structural_ratio=[0.2, 0.3], payload_mass=10)
    # We get 1134.9 kg, 0.9 % above the printed 1125 kg. The printed answer is consistent
    # with eta rounded to 1.72 s/km before use (the root is 1.7264 s/km; 1.72 s/km gives
    # 1124 kg, and m0 changes about 2.5 times as fast as eta near the root). A different g0
    # does not explain it (g0 = 9.80665 gives 1139 kg). The brute-force check below agrees
    # with our value, so this assertion admits the chapter's 1 % discrepancy.
    assert r.total_mass == pytest.approx(1125, rel=0.015)
    assert np.all(r.mass_ratios > 1)
    assert np.all(r.second_order > 0)


def test_problem_13_6_against_brute_force_minimisation():
    # Independent method: a 1-D minimisation over u1 = ln n1, with n2 from the constraint
    # (Eq. 13.81) and the masses from Eq. (13.75); no Lagrange multiplier involved.
    v, m_pl = 6.2e3, 10.0
    c1, c2 = 300 * G0, 235 * G0
    e1, e2 = 0.2, 0.3

    def total_mass(u1):
        n1 = math.exp(u1)
        n2 = math.exp((v - c1 * u1) / c2)
        m2 = (n2 - 1) / (1 - n2 * e2) * m_pl
        m1 = (n1 - 1) / (1 - n1 * e1) * (m2 + m_pl)
        return m1 + m2 + m_pl

    # both mass ratios in (1, 1/eps): bounds on u1, pulled in slightly from the poles
    low = max(0.0, (v - c2 * math.log(1 / e2)) / c1) + 1e-9
    high = min(math.log(1 / e1), v / c1) - 1e-9
    best = minimize_scalar(
        total_mass, bounds=(low, high), method="bounded", options={"xatol": 1e-12}
    )
    assert best.success
    r = optimal_staging(v, isp=[300, 235], structural_ratio=[e1, e2], payload_mass=m_pl)
    assert r.total_mass == pytest.approx(best.fun, rel=1e-9)
    assert math.log(r.mass_ratios[0]) == pytest.approx(best.x, rel=1e-5)


def test_optimal_identical_stages_equals_restricted_example_13_5():
    # With similar stages the optimum is the symmetric (restricted) vehicle: three stages of
    # Example 13.5 that reach its burnout speed weigh m0 = m_PL/pi = 200,000 kg (Example 13.4).
    restricted = restricted_staging(3, **EX_13_4)
    r = optimal_staging(restricted.burnout_velocity, isp=[350] * 3, structural_ratio=[0.15] * 3,
                        payload_mass=10_000)
    assert r.total_mass == printed("200,000", sig=6)
    assert r.total_mass == pytest.approx(restricted.total_mass, rel=1e-11)
    assert r.mass_ratios == pytest.approx([restricted.mass_ratio] * 3, rel=1e-11)
    assert r.initial_masses == pytest.approx(restricted.initial_masses, rel=1e-11)
    assert r.empty_masses == pytest.approx(restricted.empty_masses, rel=1e-10)
    assert r.propellant_masses == pytest.approx(restricted.propellant_masses, rel=1e-10)
    assert r.payload_ratios == pytest.approx([restricted.payload_ratio] * 3, rel=1e-10)


def test_optimal_single_stage_is_the_rocket_equation():
    # N = 1: no choice; n = exp(v / c) (Eq. 13.39) and m0 from Eq. (13.88)
    r = optimal_staging(5e3, isp=[350], structural_ratio=[0.15], payload_mass=1000)
    n = math.exp(5e3 / (350 * G0))
    assert r.mass_ratios == pytest.approx([n], rel=1e-12)
    assert r.total_mass == pytest.approx(1000 + (n - 1) / (1 - 0.15 * n) * 1000, rel=1e-12)


def test_optimal_result_is_frozen_and_summarises():
    r = optimal_staging(**EX_13_7)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.eta = 0.0
    with pytest.raises(ValueError, match="read-only"):
        r.step_masses[0] = 0.0
    text = r.summary()
    assert isinstance(text, str)
    assert "0.4668 s/km" in text  # Example 13.7
    assert len(text.splitlines()) == 2 + 2 + 3


def test_optimal_near_the_speed_limit_is_finite():
    c = np.array([300.0, 300.0]) * G0
    v_max = float(np.sum(c * np.log(1 / np.array([0.2, 0.2]))))
    r = optimal_staging(v_max * (1 - 1e-9), isp=[300, 300], structural_ratio=[0.2, 0.2],
                        payload_mass=1.0)
    assert np.isfinite(r.total_mass)
    assert r.mass_ratios == pytest.approx([5.0, 5.0], rel=1e-8)  # n_i -> 1/eps_i


def test_optimal_too_close_to_the_limit_for_floats_is_reported():
    c = np.full(30, 300 * G0)
    v_max = float(np.sum(c * np.log(5.0)))
    with pytest.raises(InfeasibleDesignError, match="floating-point"):
        optimal_staging(np.nextafter(v_max, 0), isp=[300] * 30, structural_ratio=[0.2] * 30,
                        payload_mass=1.0)


# ---------------------------------------------------------------------------------------
# Rejected input
# ---------------------------------------------------------------------------------------

RESTRICTED_OK = dict(n_stages=3, **EX_13_4)


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("n_stages", 0),
        ("n_stages", -2),
        ("n_stages", 2.0),
        ("n_stages", True),
        ("n_stages", "3"),
        ("isp", 0),
        ("isp", -350),
        ("isp", math.nan),
        ("isp", math.inf),
        ("isp", True),
        ("structural_ratio", 0.0),
        ("structural_ratio", 1.0),
        ("structural_ratio", 1.2),
        ("structural_ratio", math.nan),
        ("payload_fraction", 0.0),
        ("payload_fraction", 1.0),
        ("payload_fraction", -0.05),
        ("payload_mass", 0),
        ("payload_mass", -10_000),
        ("payload_mass", math.inf),
    ],
)
def test_restricted_staging_rejects(name, value):
    with pytest.raises(ValueError, match=name):
        restricted_staging(**{**RESTRICTED_OK, name: value})


def test_restricted_staging_message_names_value_and_range():
    with pytest.raises(ValueError, match=r"structural_ratio must be in \(0, 1\), got 1\.2"):
        restricted_staging(**{**EX_13_4, "n_stages": 3, "structural_ratio": 1.2})


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("isp", 0),
        ("isp", -1),
        ("structural_ratio", 0.0),
        ("structural_ratio", 1.0),
        ("payload_fraction", 1.5),
        ("payload_fraction", math.nan),
    ],
)
def test_burnout_velocity_limit_rejects(name, value):
    args = dict(isp=350, structural_ratio=0.15, payload_fraction=0.05)
    with pytest.raises(ValueError, match=name):
        burnout_velocity_limit(**{**args, name: value})


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("payload_ratio", -0.1),
        ("payload_ratio", math.nan),
        ("structural_ratio", 0.0),
        ("structural_ratio", 1.0),
    ],
)
def test_mass_ratio_rejects(name, value):
    args = dict(payload_ratio=0.05, structural_ratio=0.1)
    with pytest.raises(ValueError, match=name):
        mass_ratio(**{**args, name: value})


@pytest.mark.parametrize(
    ("name", "value", "pattern"),
    [
        ("burnout_velocity", 0.0, "burnout_velocity"),
        ("burnout_velocity", -1e3, "burnout_velocity"),
        ("burnout_velocity", math.nan, "burnout_velocity"),
        ("isp", [400, -350, 300], r"isp\[1\] must be > 0"),
        ("isp", [400, 0, 300], r"isp\[1\] must be > 0"),
        ("isp", [400, math.inf, 300], "isp"),
        ("isp", [], "isp"),
        ("isp", 400, "isp"),
        ("isp", [[400, 350, 300]], "isp"),
        ("structural_ratio", [0.1, 0.15], "structural_ratio must have 3 entries"),
        ("structural_ratio", [0.1, 1.0, 0.2], r"structural_ratio\[1\] must be in \(0, 1\)"),
        ("structural_ratio", [0.0, 0.15, 0.2], r"structural_ratio\[0\] must be in \(0, 1\)"),
        ("structural_ratio", [0.1, math.nan, 0.2], "structural_ratio"),
        ("payload_mass", 0, "payload_mass"),
        ("payload_mass", -5000, "payload_mass"),
    ],
)
def test_optimal_staging_rejects(name, value, pattern):
    with pytest.raises(ValueError, match=pattern):
        optimal_staging(**{**EX_13_7, name: value})


def test_optimal_staging_rejects_unreachable_speed():
    # v_max = sum c_i ln(1/eps_i) for Example 13.7's stages is 20.47 km/s
    c = np.array(EX_13_7["isp"]) * G0
    v_max = float(np.sum(c * np.log(1 / np.array(EX_13_7["structural_ratio"]))))
    for v in (v_max, 1.5 * v_max):
        with pytest.raises(InfeasibleDesignError, match=r"burnout_velocity must be < 20\d{3}"):
            optimal_staging(**{**EX_13_7, "burnout_velocity": v})
    assert issubclass(InfeasibleDesignError, ValueError)


def test_low_speed_leaves_the_poor_stage_idle():
    # A good first stage alone gives 100 m/s at a small mass; Eq. (13.87) would give the poor
    # second stage n <= 1, so the true optimum leaves it idle: the one-stage vehicle of the
    # rocket equation, n1 = exp(v / c1), m0 = m_PL (1 + (n1 - 1)/(1 - n1 eps1)) (Eq. 13.88).
    r = optimal_staging(100.0, isp=[450, 200], structural_ratio=[0.1, 0.3], payload_mass=1.0)
    n1 = math.exp(100.0 / (450 * G0))
    assert r.idle.tolist() == [False, True]
    assert r.mass_ratios.tolist() == pytest.approx([n1, 1.0], rel=1e-12)
    assert r.total_mass == pytest.approx(1 + (n1 - 1) / (1 - n1 * 0.1), rel=1e-12)
    assert r.step_masses[1] == 0.0 and r.propellant_masses[1] == 0.0
    assert math.isinf(r.payload_ratios[1]) and math.isnan(r.second_order[1])
    assert r.second_order[0] > 0
    assert r.stage_delta_vs.tolist() == pytest.approx([100.0, 0.0], abs=1e-9)
    assert "stage 2 idle" in r.summary()
    assert r.stage_table().rows[1][-1] == "idle"
    with pytest.raises(ValueError, match="read-only"):
        r.idle[0] = True


def test_burnout_speed_range_of_example_13_7():
    r = burnout_speed_range(EX_13_7["isp"], EX_13_7["structural_ratio"])
    c = np.array(EX_13_7["isp"]) * G0
    eps = np.array(EX_13_7["structural_ratio"])
    assert r.limit == pytest.approx(float(np.sum(c * np.log(1 / eps))), rel=1e-15)
    # Stage 3 (300 s, 0.20) has the lowest c (1 - eps), so it is the last to get propellant: at
    # eta = 1/(c3 (1 - eps3)) the other two have the mass ratios of Eq. (13.87).
    eta = 1 / (c[2] * (1 - eps[2]))
    by_hand = sum(c[i] * math.log((c[i] * eta - 1) / (c[i] * eps[i] * eta)) for i in (0, 1))
    assert r.first_idle_stage == 3
    assert r.all_stages_above == pytest.approx(by_hand, rel=1e-12)
    assert r.activation_speeds[0] == 0.0  # the best stage is used at any speed
    # Example 13.7's 10 km/s is above it: all three stages in use
    assert r.all_stages_above < EX_13_7["burnout_velocity"] < r.limit
    below = optimal_staging(**{**EX_13_7, "burnout_velocity": 0.999 * r.all_stages_above})
    above = optimal_staging(**{**EX_13_7, "burnout_velocity": 1.001 * r.all_stages_above})
    assert below.idle.tolist() == [False, False, True]
    assert not above.idle.any() and above.mass_ratios[2] == pytest.approx(1.0, abs=2e-3)


def _stack_from_top(n, eps, m_pl):
    """Total mass of the stack, built by hand from the top: Eq. (13.75) for each stage."""
    mass = m_pl
    for n_i, e_i in zip(n[::-1], eps[::-1], strict=True):
        mass += (n_i - 1) / (1 - n_i * e_i) * mass
    return mass


def _kkt_total_mass(isp, eps, v, m_pl):
    """Lightest vehicle from the optimality conditions of Eq. (13.79), by bisection.

    In u_i = ln n_i the objective of Eq. (13.79) is convex (its second derivative is
    eps n / (1 - eps n)^2 > 0) and the constraint of Eq. (13.81) is linear, so its
    Karush-Kuhn-Tucker point is the global minimum. Stationarity gives
    1 / (1 - eps_i n_i) = eta c_i, that is Eq. (13.87), and a stage whose n_i would fall
    below 1 sits on its bound n_i = 1 (idle). The burnout speed sum c_i ln n_i(eta) rises
    with eta from 0, where eta = min 1/(c_i (1 - eps_i)), towards sum c_i ln(1/eps_i), so
    bisection on eta always brackets the answer: no minimiser that can stop short.
    """
    c, eps = np.asarray(isp) * G0, np.asarray(eps)

    def ratios(eta):
        return np.maximum(1.0, (c * eta - 1) / (c * eps * eta))

    low = float(np.min(1 / (c * (1 - eps))))
    high = 2 * low
    while c @ np.log(ratios(high)) < v:
        high *= 2
    for _ in range(200):  # halves the bracket to the last bit of a double
        mid = 0.5 * (low + high)
        if mid in (low, high):
            break
        low, high = (mid, high) if c @ np.log(ratios(mid)) < v else (low, mid)
    n = ratios(high)
    return _stack_from_top(n, eps, m_pl), np.log(n)


def _slsqp_total_mass(isp, eps, v, m_pl):
    """The lightest vehicle SLSQP finds over u_i = ln n_i, from several starts.

    SLSQP alone can stop short ("Positive directional derivative for linesearch") on
    some designs, and which ones depends on the CPU's floating-point kernels; of three
    starts at least one must succeed. None for a design where all of them fail.
    """
    c, eps = np.asarray(isp) * G0, np.asarray(eps)
    u_max = np.log(1 / eps)

    def log_mass(u):  # ln(m0/m_PL) = sum ln[(1 - eps) n / (1 - eps n)], Eq. (13.79)
        n = np.exp(u)
        return float(np.sum(np.log((1 - eps) * n / (1 - eps * n))))

    share = u_max * v / float(np.sum(c * u_max))  # the same fraction of each stage's limit
    best_stage = np.zeros_like(u_max)
    best_stage[np.argmax(c * (1 - eps))] = 1.0
    cheapest = best_stage * v / float(c @ best_stage)  # all on the stage with most c (1 - eps)
    middle = np.minimum(0.5 * (share + cheapest), u_max * (1 - 1e-9))
    found = []
    for start in (share, cheapest, middle):
        result = minimize(log_mass, start, method="SLSQP",
                          bounds=[(0.0, b * (1 - 1e-9)) for b in u_max],
                          constraints=[{"type": "eq", "fun": lambda u: (c @ u - v) / v}],
                          options={"ftol": 1e-15, "maxiter": 1000})
        if result.success:
            found.append(_stack_from_top(np.exp(result.x), eps, m_pl))
    return min(found) if found else None


def test_kkt_reference_reproduces_example_13_7():
    # The reference below must itself give the printed optimum: 191,200 kg in all.
    mass, u = _kkt_total_mass(EX_13_7["isp"], EX_13_7["structural_ratio"],
                              EX_13_7["burnout_velocity"], EX_13_7["payload_mass"])
    assert mass == pytest.approx(191_200, rel=5e-4)
    assert np.exp(u) == pytest.approx([4.541, 2.507, 1.361], abs=5e-4)


def test_optimal_staging_against_independent_references_on_random_designs():
    # 1-5 stages with random Isp and eps at random speeds, a good share of them low enough
    # for some stages to be idle (seeded: the same designs on every run), and the design
    # on which a single SLSQP start fails on some CPUs.
    rng = np.random.default_rng(20261215)
    designs = []
    for _ in range(60):
        n = int(rng.integers(1, 6))
        isp = rng.uniform(200.0, 460.0, n)
        eps = rng.uniform(0.05, 0.3, n)
        limit = float(np.sum(isp * G0 * np.log(1 / eps)))
        designs.append((isp, eps, limit * rng.uniform(0.02, 0.85)))
    designs.append(([220.93, 429.11, 348.22, 446.40, 289.54],
                    [0.2620, 0.0899, 0.2610, 0.1773, 0.0769], 3893.4))
    idle_designs = slsqp_checked = 0
    for isp, eps, v in designs:
        r = optimal_staging(v, isp=isp, structural_ratio=eps, payload_mass=1000.0)
        mass, u = _kkt_total_mass(isp, eps, v, 1000.0)
        assert r.total_mass == pytest.approx(mass, rel=1e-9)
        assert r.idle.tolist() == (u < 1e-9).tolist()
        assert r.stage_delta_vs.sum() == pytest.approx(v, rel=1e-12)
        slsqp = _slsqp_total_mass(isp, eps, v, 1000.0)
        if slsqp is not None:  # a local search never beats the global optimum
            assert slsqp >= r.total_mass * (1 - 1e-9)
            if NEW_SLSQP:  # the older SLSQP may stop short of it and call that a success
                assert slsqp == pytest.approx(r.total_mass, rel=1e-6)
                slsqp_checked += 1
        idle_designs += bool(r.idle.any())
    assert idle_designs >= 10
    assert slsqp_checked >= 0.9 * len(designs) or not NEW_SLSQP


# ---------------------------------------------------------------------------------------
# Properties
# ---------------------------------------------------------------------------------------

isps = st.floats(150, 500)
structural_ratios = st.floats(0.02, 0.5)
payload_fractions = st.floats(1e-3, 0.9)
payload_masses = st.floats(1.0, 1e5)
PROPERTY = settings(max_examples=60, deadline=None)


@PROPERTY
@given(st.integers(1, 40), isps, structural_ratios, payload_fractions, payload_masses)
def test_restricted_totals_do_not_depend_on_n(n, isp, eps, pi_pl, m_pl):
    # Examples 13.4-13.5: total empty and propellant masses equal the single-stage ones,
    # eps (m0 - m_PL) and (1 - eps)(m0 - m_PL)
    r = restricted_staging(n, isp=isp, structural_ratio=eps, payload_fraction=pi_pl,
                           payload_mass=m_pl)
    m0 = m_pl / pi_pl
    assert r.total_mass == pytest.approx(m0, rel=1e-14)
    assert r.empty_masses.sum() == pytest.approx(eps * (m0 - m_pl), rel=1e-11)
    assert r.propellant_masses.sum() == pytest.approx((1 - eps) * (m0 - m_pl), rel=1e-11)
    assert r.initial_masses[0] == pytest.approx(m0, rel=1e-12)
    assert np.all(np.diff(r.initial_masses) < 0)


@PROPERTY
@given(st.integers(1, 30), isps, structural_ratios, payload_fractions)
def test_restricted_speed_grows_with_n_below_the_limit(n, isp, eps, pi_pl):
    # Eq. (13.59) increases with N and stays below Eq. (13.61) (Fig. 13.8)
    stages = dict(isp=isp, structural_ratio=eps, payload_fraction=pi_pl, payload_mass=1.0)
    v_n = restricted_staging(n, **stages).burnout_velocity
    v_next = restricted_staging(n + 1, **stages).burnout_velocity
    v_inf = burnout_velocity_limit(isp, structural_ratio=eps, payload_fraction=pi_pl)
    assert v_n < v_next < v_inf


def _speed_range(isp, eps):
    """(v_min, v_max) of Eq. (13.86) over the eta with every n_i in (1, 1/eps_i)."""
    c = np.asarray(isp) * G0
    eps = np.asarray(eps)
    eta_low = np.max(1 / (c * (1 - eps)))
    v_min = float(np.sum(c * np.log((c * eta_low - 1) / (c * eps * eta_low))))
    v_max = float(np.sum(c * np.log(1 / eps)))
    return v_min, v_max


@PROPERTY
@given(st.integers(1, 6), isps, structural_ratios, st.floats(0.02, 0.98), payload_masses)
def test_optimal_identical_stages_are_the_restricted_vehicle(n, isp, eps, f, m_pl):
    v_min, v_max = _speed_range([isp] * n, [eps] * n)
    assert v_min == pytest.approx(0.0, abs=1e-9 * v_max)
    r = optimal_staging(f * v_max, isp=[isp] * n, structural_ratio=[eps] * n, payload_mass=m_pl)
    assert r.mass_ratios == pytest.approx(np.full(n, r.mass_ratios.mean()), rel=1e-12)
    restricted = restricted_staging(n, isp=isp, structural_ratio=eps,
                                    payload_fraction=r.payload_fraction, payload_mass=m_pl)
    assert restricted.burnout_velocity == pytest.approx(f * v_max, rel=1e-9)
    assert restricted.mass_ratio == pytest.approx(r.mass_ratios[0], rel=1e-9)


@PROPERTY
@given(
    st.integers(2, 4).flatmap(
        lambda n: st.tuples(
            st.lists(isps, min_size=n, max_size=n),
            st.lists(structural_ratios, min_size=n, max_size=n),
            st.lists(st.floats(-1, 1), min_size=n, max_size=n),
        )
    ),
    st.floats(0.02, 0.98),
    st.floats(1e-4, 0.5),
)
def test_optimal_is_never_heavier_than_a_perturbed_staging(stages, f, size):
    isp, eps, direction = (np.array(x) for x in stages)
    v_min, v_max = _speed_range(isp, eps)
    v = v_min + f * (v_max - v_min)
    r = optimal_staging(v, isp=isp, structural_ratio=eps, payload_mass=100.0)
    assert np.all(r.mass_ratios > 1) and np.all(r.mass_ratios < 1 / eps)
    assert np.all(r.second_order > 0)
    # the burnout speed is met (Eq. 13.80) and the masses are those of Eq. (13.88)
    c = isp * G0
    assert np.sum(c * np.log(r.mass_ratios)) == pytest.approx(v, rel=1e-10)
    steps, m0 = masses_from_mass_ratios(r.mass_ratios, eps, 100.0)
    assert r.step_masses == pytest.approx(steps, rel=1e-9)
    # move the log mass ratios along the constraint sum c_i ln n_i = v
    tangent = direction - (c @ direction) / (c @ c) * c
    log_n = np.log(r.mass_ratios)
    for _ in range(60):
        trial = log_n + size * tangent
        if np.all(trial > 0) and np.all(trial < np.log(1 / eps)):
            break
        size /= 2
    else:
        return  # no feasible move in that direction (a stage at n = 1)
    _, m0_perturbed = masses_from_mass_ratios(np.exp(trial), eps, 100.0)
    assert m0_perturbed >= r.total_mass * (1 - 1e-10)


def test_step_masses_from_the_printed_mass_ratios_of_example_13_7():
    # Chapter 13, Example 13.7: Eq. (13.88) with the printed n = 4.541, 2.507, 1.361 gives the
    # printed step masses 165,700 / 18,070 / 2477 kg, as far as 4-figure ratios allow: rounding
    # n3 = 1.36062 to 1.361 moves m3 by (dn/n-1) ~ 0.1 %
    m = step_masses([4.541, 2.507, 1.361], structural_ratio=EX_13_7["structural_ratio"],
                    payload_mass=EX_13_7["payload_mass"])
    assert m == pytest.approx([165_700, 18_070, 2477], rel=2e-3)


def test_step_masses_two_stages_by_hand_and_as_the_optimum():
    # Eq. (13.75) by hand: m2 = (n2 - 1)/(1 - n2 eps2) m_PL, m1 = (n1 - 1)/(1 - n1 eps1)(m2 + m_PL)
    m2 = (2.0 - 1) / (1 - 2.0 * 0.2) * 100
    m1 = (3.0 - 1) / (1 - 3.0 * 0.1) * (m2 + 100)
    ours = step_masses([3.0, 2.0], structural_ratio=[0.1, 0.2], payload_mass=100)
    assert ours.tolist() == pytest.approx([m1, m2], rel=1e-14)
    r = optimal_staging(**EX_13_7)
    again = step_masses(r.mass_ratios, structural_ratio=EX_13_7["structural_ratio"],
                        payload_mass=EX_13_7["payload_mass"])
    assert again == pytest.approx(r.step_masses, rel=1e-12)


@pytest.mark.parametrize(
    ("ratios", "eps", "message"),
    [
        ([1.0, 2.0], [0.1, 0.2], r"mass_ratios\[0\] must be in \(1, 1/structural_ratio\[0\]\)"),
        ([3.0, 5.0], [0.1, 0.2],
         r"mass_ratios\[1\] must be in \(1, 1/structural_ratio\[1\]\) = \(1, 5\)"),
        ([3.0], [0.1, 0.2], "structural_ratio must have 1 entries"),
        ([3.0], [1.2], r"structural_ratio\[0\] must be in \(0, 1\)"),
    ],
)
def test_step_masses_bad_input(ratios, eps, message):
    with pytest.raises(ValueError, match=message):
        step_masses(ratios, structural_ratio=eps, payload_mass=100)


def test_lagrange_speed_at_example_13_7s_multiplier():
    # Example 13.7: eta = 0.4668 s/km solves Eq. (13.86) for v_bo = 10 km/s. eta is printed to
    # four figures, so the speed it gives can miss 10 km/s by the slope times half a unit of
    # its last digit (0.00005 s/km).
    isp, eps = [400, 350, 300], [0.10, 0.15, 0.20]
    eta = 0.4668e-3
    slope = lagrange_speed_slope(eta, isp=isp, structural_ratio=eps)
    assert lagrange_speed(eta, isp=isp, structural_ratio=eps) == pytest.approx(
        10e3, abs=slope * 0.5e-7)


def test_lagrange_speed_slope_is_the_derivative_and_arrays_work():
    isp, eps = [400, 350, 300], [0.10, 0.15, 0.20]
    etas = np.array([0.40e-3, 0.47e-3, 0.60e-3])
    h = 1e-10
    numeric = (lagrange_speed(etas + h, isp=isp, structural_ratio=eps)
               - lagrange_speed(etas - h, isp=isp, structural_ratio=eps)) / (2 * h)
    assert lagrange_speed_slope(etas, isp=isp, structural_ratio=eps) == pytest.approx(
        numeric, rel=1e-6)
    # the same function optimal_staging solves: its multiplier gives its speed back
    r = optimal_staging(10e3, isp=isp, structural_ratio=eps, payload_mass=5000)
    assert lagrange_speed(r.eta, isp=isp, structural_ratio=eps) == pytest.approx(10e3, rel=1e-9)


def test_lagrange_speed_rejects_a_multiplier_below_every_stages_floor():
    with pytest.raises(ValueError, match=r"eta must be > 1/min\(c_i\)"):
        lagrange_speed(1e-4, isp=[400, 350], structural_ratio=[0.1, 0.15])
    with pytest.raises(ValueError, match="eta"):
        lagrange_speed("0.5", isp=[400], structural_ratio=[0.1])
