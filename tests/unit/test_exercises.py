"""The exercise registry and its self-check.

For every exercise the right answer is worked out here independently of the
library's solution (a hand formula, a brute-force search or the independent
Cartesian gravity-turn integrator), or taken from the chapter where its printed
answer agrees with ours. check() must accept it, reject a wrong one, and hint
when the right number is given in the wrong unit.
"""

import math
import sys

import numpy as np
import pytest
from gravity_turn_reference import reference_gravity_turn
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar
from wrong_answers import wrong_answer

from rocketlib import examples
from rocketlib.exercises import EXERCISES, UNITS, CheckResult, Exercise, Part, PartCheck, check
from rocketlib.exercises.design import StagedVehicleRequirement

G0, R_E, ATM = 9.81, 6378e3, 101325.0
EXAMPLE_13_3 = examples.EXAMPLE_13_3.vehicle_inputs()


# ---------------------------------------------------------------------------------------------
# Independent answers
# ---------------------------------------------------------------------------------------------


def _p13_1():
    # Numerical integration of dv/dt = c mdot / m - g0, dh/dt = v for each burn, with the
    # stage dropped at burnout and a free 3 s coast in between; then the coast to apogee.
    def burn(h, v, m, c, mdot, duration):
        sol = solve_ivp(lambda t, y: [y[1], c * mdot / (m - mdot * t) - G0], (0, duration),
                        [h, v], method="DOP853", rtol=1e-12, atol=1e-9)
        return sol.y[:, -1]

    h, v = burn(0.0, 0.0, 850.0, 230 * G0, 30.0, 15.0)  # 600 + 150 + 100 kg; 450 kg at 30 kg/s
    h, v = h + 3 * v - 0.5 * G0 * 9, v - 3 * G0
    h, v = burn(h, v, 250.0, 240 * G0, 5.0, 20.0)  # stage 1 (150 kg) dropped
    return {"burnout_speed": v, "max_altitude": h + v**2 / (2 * G0)}


def _two_stage_payload(dv):
    """Problem 13.2's vehicle: payload for a delta-v, by bisection on the written-out equation."""
    def speed(m):
        return 290 * G0 * math.log((1_680e3 + m) / (780e3 + m)) + 450 * G0 * math.log(
            (630e3 + m) / (30e3 + m)
        )

    low, high = 0.0, 1e7
    for _ in range(200):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if speed(mid) > dv else (low, mid)
    return low


def _launch_dv(latitude_deg):
    return (math.sqrt(398_600e9 / 6678e3)
            - 7.292115e-5 * 6378e3 * math.cos(math.radians(latitude_deg)) + 2e3)


def _optimal_two_stage(isp, eps, v, m_pl):
    """Brute force: minimise m0 over ln n1 with n2 from Eq. (13.81), masses from Eq. (13.75)."""
    c1, c2 = isp[0] * G0, isp[1] * G0
    e1, e2 = eps

    def masses(u1):
        n1, n2 = math.exp(u1), math.exp((v - c1 * u1) / c2)
        m2 = (n2 - 1) / (1 - n2 * e2) * m_pl
        m1 = (n1 - 1) / (1 - n1 * e1) * (m2 + m_pl)
        return m1, m2, n1

    low = max(0.0, (v - c2 * math.log(1 / e2)) / c1) + 1e-9
    high = min(math.log(1 / e1), v / c1) - 1e-9
    best = minimize_scalar(lambda u: sum(masses(u)[:2]), bounds=(low, high), method="bounded",
                           options={"xatol": 1e-12})
    m1, m2, n1 = masses(best.x)
    return {"total_mass": m1 + m2 + m_pl, "n1": n1, "step_mass_1": m1}


def _restricted_speed(n, isp, eps, pi):
    return isp * G0 * n * math.log(1 / (pi ** (1 / n) * (1 - eps) + eps))  # Eq. (13.59)


def _reference_max_q(**kwargs):
    r = reference_gravity_turn(**kwargs)
    t = np.linspace(0, r["burnout_time"], 4001)
    q = r["q"](t)
    k = int(np.argmax(q))
    fine = np.linspace(t[max(k - 1, 0)], t[min(k + 1, t.size - 1)], 401)
    return float(np.max(r["q"](fine)))


def _pitchover_for_horizontal_burnout():
    # secant iteration on the Cartesian reference integrator, pitchover at 300 m
    def gamma(g0):
        return reference_gravity_turn(**EXAMPLE_13_3, pitchover_altitude=300.0,
                                      pitchover_angle_deg=g0)["burnout_gamma_deg"]

    a, b = 89.50, 89.52
    fa, fb = gamma(a), gamma(b)
    for _ in range(30):
        a, b, fa = b, b - fb * (b - a) / (fb - fa), fb
        fb = gamma(b)
        if abs(b - a) < 1e-10:
            break
    return b


def _similar_stages(n_stages, *, isp, eps, payload, delta_v):
    """Similar stages, each giving delta_v / N (Eq. 13.59), sized by hand from the top down.

    Each stage has the mass ratio n = exp(delta_v / (N Isp g0)), hence the payload ratio
    lambda = (1 - eps n) / (n - 1) (Eq. 13.38 solved for it), and weighs what it carries
    over lambda; eps of that is structure.
    """
    n = math.exp(delta_v / (n_stages * isp * G0))
    lam = (1 - eps * n) / (n - 1)
    stages, above = [], payload
    for _ in range(n_stages):
        mass = above / lam
        stages.insert(0, {"isp": isp, "propellant_mass": (1 - eps) * mass,
                          "empty_mass": eps * mass})
        above += mass
    return stages


def _independent(exercise_id):
    g50 = G0 / (1 + 50e3 / R_E) ** 2
    if exercise_id == "E13.6.5":  # any design that meets the requirement: two similar stages
        return {"stages": _similar_stages(2, isp=450, eps=0.10, payload=5000, delta_v=9.0e3)}
    if exercise_id == "P13.1":
        return _p13_1()
    if exercise_id == "P13.2":
        return {"payload_mass": _two_stage_payload(_launch_dv(28.5))}
    if exercise_id == "P13.3":
        # m_E = m_PL / (4 - n), see test_problems.py
        return {"empty_mass": 3500 / (4 - math.exp(4.22e3 / (450 * G0)))}
    if exercise_id == "P13.4":
        # printed: n = 2.04, delta-v = 6.50 km/s; the masses by Eqs. (13.54), (13.57), (13.58)
        pi, eps = 10 / 150, 20 / 140
        p = pi ** (1 / 3)
        m0 = [150e3, 10e3 / p**2, 10e3 / p]
        answers = {"n": 2.04, "delta_v": 6.50e3}
        for i in range(3):
            step = m0[i] * (1 - p)
            answers[f"m0_{i + 1}"] = m0[i]
            answers[f"m_E{i + 1}"] = eps * step
            answers[f"m_p{i + 1}"] = (1 - eps) * step
        return answers
    if exercise_id == "P13.5":
        return {"z_max": 5.828, "z_local_max": 0.1716, "z_min": 0.0}  # printed, and right
    if exercise_id == "P13.6":
        return {"total_mass": _optimal_two_stage((300, 235), (0.2, 0.3), 6.2e3, 10)["total_mass"]}
    if exercise_id == "E13.2.1":
        g = G0 / (1 + 5e3 / R_E) ** 2
        rate = -(g - 250**2 / (R_E + 5e3)) * math.cos(math.radians(80)) / 250
        return {"gamma_rate": math.degrees(rate)}
    if exercise_id == "E13.2.2":
        return {"speed": math.sqrt(G0 * R_E**2 / (R_E + 250e3))}
    if exercise_id == "E13.2.3":
        # (g - v^2/r) cos(gamma) / v = k  ->  v^2/r + (k / cos gamma) v - g = 0
        r, k = R_E + 50e3, math.radians(0.1) / math.cos(math.radians(30))
        return {"speed": r * (-k + math.sqrt(k * k + 4 * g50 / r)) / 2}
    if exercise_id == "E13.3.1":
        return {"c_sea_level": 2800 + (70e3 - ATM) * 1.2 / 250, "c_vacuum": 2800 + 70e3 * 1.2 / 250}
    if exercise_id == "E13.3.2":
        return {"isp": 1.8e6 / (540 * G0), "burn_time": 97_200 / 540}
    if exercise_id == "E13.3.3":
        return {"thrust_gain": ATM * 1.2}
    if exercise_id == "E13.4.1":
        n = math.exp(3.2e3 / (320 * G0))
        return {"propellant_fraction": 1 - 1 / n, "burn_time": (n - 1) / n * 320 / 0.8}
    if exercise_id == "E13.4.2":
        return {"pitchover_angle": _pitchover_for_horizontal_burnout()}
    if exercise_id == "E13.4.3":
        h = [reference_gravity_turn(**EXAMPLE_13_3, pitchover_angle_deg=g)["burnout_altitude"]
             for g in (89.85, 89.84)]
        return {"altitude_change": h[1] - h[0]}
    if exercise_id == "E13.4.4":
        steep = reference_gravity_turn(**EXAMPLE_13_3, pitchover_angle_deg=89.90)
        return {"burnout_altitude": steep["burnout_altitude"],
                "max_q": _reference_max_q(**EXAMPLE_13_3, pitchover_angle_deg=89.80)}
    if exercise_id == "E13.4.5":
        return {"payload_gain": _two_stage_payload(_launch_dv(5.2))
                - _two_stage_payload(_launch_dv(28.5))}
    if exercise_id == "E13.5.1":
        n = 1
        while _restricted_speed(n + 1, 300, 0.1, 0.02) >= 1.01 * _restricted_speed(n, 300, 0.1,
                                                                                    0.02):
            n += 1
        return {"n_stages": n}
    if exercise_id == "E13.5.2":
        return {"isp": 9.3e3 / (G0 * math.log(1 / (0.02 * 0.92 + 0.08)))}  # Eq. (13.43)
    if exercise_id == "E13.5.3":
        n = math.exp(1.5)
        return {"payload_ratio": (1 - 0.1 * n) / (n - 1)}  # Eq. (13.38) solved for lambda
    if exercise_id == "E13.5.4":
        n = next(n for n in range(1, 50) if _restricted_speed(n, 400, 0.1, 0.02) >= 12e3)
        return {"n_stages": n, "speed_limit": 400 * G0 * 0.9 * math.log(50)}
    if exercise_id == "E13.5.5":
        return {"payload_fraction": math.exp(-9e3 / (330 * G0 * 0.9))}
    if exercise_id == "E13.4.6":
        return {"gravity_loss": 1.410e3}  # the flight's own loss, as the chapter prints it
    if exercise_id == "E13.4.7":
        return _hand_integrated_turn(_rk4)
    if exercise_id == "E13.5.6":
        # g0 converts Isp to c wherever the engine fires (Eq. 13.21); Eq. (13.28): c ln n
        return {"exhaust_velocity": 320 * G0, "delta_v": 320 * G0 * math.log(3.0)}
    if exercise_id == "E13.5.7":
        # pi^(1/N) = e^(a/N), a = ln pi: 1/d = 1 - (1-eps) a/N - (1-eps) eps a^2/(2N^2) + ...,
        # so N c ln(1/d) = -(1-eps) c a - eps (1-eps) c a^2 / (2N) + O(1/N^2); Example 13.5's
        # data, N = 10, the shortfall itself from Eqs. (13.59) and (13.61) by hand
        c, a, eps, n = 350 * G0, math.log(0.05), 0.15, 10
        exact = -(1 - eps) * c * a - n * c * math.log(1 / (0.05 ** (1 / n) * (1 - eps) + eps))
        return {"shortfall_estimate": eps * (1 - eps) * c * a * a / (2 * n), "shortfall": exact}
    if exercise_id == "E13.6.1":
        r = _optimal_two_stage((300, 450), (0.10, 0.15), 9e3, 5000)
        return {"total_mass": r["total_mass"], "n1": r["n1"]}
    if exercise_id == "E13.6.2":
        r = _optimal_two_stage((450, 300), (0.15, 0.10), 9e3, 5000)
        return {"total_mass": r["total_mass"], "step_mass_1": r["step_mass_1"]}
    if exercise_id == "E13.6.3":
        # x = cos t, y = sin t: f = cos t - cos^3 t, stationary at cos t = 1/sqrt 3 (max);
        # y^2 + 2 eta x = 0 there (Eq. 13.66), eta = -(2/3) / (2/sqrt 3) = -1/sqrt 3
        return {"f_max": 2 / (3 * math.sqrt(3)), "f_min": -2 / (3 * math.sqrt(3)),
                "eta": -1 / math.sqrt(3)}
    if exercise_id == "E13.6.4":
        # identical stages: n = exp(v / (N c)) each (the derivation), and by Eqs. (13.38)
        # and (13.46) the restricted vehicle, m0 = m_PL ((1 + lambda) / lambda)^N
        n = math.exp(7e3 / (3 * 350 * G0))
        lam = (1 - 0.10 * n) / (n - 1)
        return {"n": n, "total_mass": 1000 * ((1 + lam) / lam) ** 3}
    if exercise_id.startswith("EO."):
        return _independent_orbit(exercise_id)
    raise KeyError(exercise_id)


def _optimal_stages(delta_v, isp, eps, payload):
    """Eqs. (13.86)-(13.90) by hand: (propellant, empty, initial mass) of each stage, stage 1
    first. n_i = (c_i eta - 1) / (c_i eps_i eta) with eta from sum c_i ln n_i = delta_v."""
    from scipy.optimize import brentq

    c = [i * G0 for i in isp]

    def ratios(eta):
        return [(ci * eta - 1) / (ci * ei * eta) for ci, ei in zip(c, eps, strict=True)]

    eta = brentq(lambda x: sum(ci * math.log(n) for ci, n in zip(c, ratios(x), strict=True))
                 - delta_v, 1 / min(c) * (1 + 1e-12), 1.0, xtol=1e-16, rtol=1e-15)
    stages, above = [], payload
    for n, e in reversed(list(zip(ratios(eta), eps, strict=True))):
        step = above * (n - 1) / (1 - n * e)  # n = (step + above) / (e step + above)
        stages.insert(0, ((1 - e) * step, e * step, step + above))
        above += step
    return stages


def _reference_sizing(latitude=28.5, orbit_altitude=300e3, tw=(1.4, 1.0, 0.8)):
    """The page's sizing loop, by the Cartesian reference and the staging written out."""
    from ascent_reference import reference_mission

    e = examples.EXAMPLE_13_7
    delta_v = (math.sqrt(398_600e9 / (6378e3 + orbit_altitude))
               - 7.292115e-5 * 6378e3 * math.cos(math.radians(latitude)) + 2e3)
    for _ in range(12):
        design = _optimal_stages(delta_v, e.isp, e.structural_ratio, e.payload_mass)
        stages = [(mp, me, isp, t * m0 * G0)
                  for (mp, me, m0), isp, t in zip(design, e.isp, tw, strict=True)]
        flown = reference_mission(stages, e.payload_mass, 3.0, orbit_altitude, latitude)
        if 0 <= flown["margin"] <= 0.1:
            return stages, flown
        delta_v -= flown["margin"] - 0.05
    raise AssertionError("no convergence")


def _independent_orbit(exercise_id):
    """The page "To orbit": missions flown by the Cartesian reference, ascent_reference.py."""
    from ascent_reference import reference_mission
    from scipy.optimize import brentq

    if exercise_id == "EO.1":  # Problem 13.2's stages, thrusts set at 114,000 kg and kept
        stages = [(900e3, 150e3, 290.0, 1.4 * (114e3 + 1_680e3) * G0),
                  (600e3, 30e3, 450.0, 1.2 * (114e3 + 630e3) * G0)]

        def margin(payload):
            return reference_mission(stages, payload, 8.0, 300e3, 28.5)["margin"]

        return {"margin": margin(114e3),
                "payload": brentq(margin, 100e3, 114e3, xtol=5.0)}
    payload = examples.EXAMPLE_13_7.payload_mass
    if exercise_id == "EO.2":  # a liftoff thrust-to-weight of 2.0
        stages, flown = _reference_sizing(tw=(2.0, 1.0, 0.8))
        return {"liftoff_mass": payload + sum(mp + me for mp, me, _, _ in stages),
                "drag_loss": flown["drag_loss"]}
    if exercise_id == "EO.3":  # from Kourou, 5.2 deg
        stages, flown = _reference_sizing(latitude=5.2)
        # the rotation gain closes the budget of the flight to cutoff: v_I + drag loss +
        # gravity loss - its ideal speed gain (all the stages' less what was kept)
        ideal, m = 0.0, payload + sum(mp + me for mp, me, _, _ in stages)
        for mp, me, isp, _ in stages:
            ideal += isp * G0 * math.log(m / (m - mp))
            m -= mp + me
        cut = flown["states"][-1]
        gain = (cut["inertial_speed"] + flown["drag_loss"] + flown["gravity_loss"]
                - (ideal - flown["reserve_delta_v"]))
        return {"liftoff_mass": payload + sum(mp + me for mp, me, _, _ in stages),
                "rotation_gain": gain}
    if exercise_id == "EO.4":  # to 500 km
        stages, flown = _reference_sizing(orbit_altitude=500e3)
        return {"liftoff_mass": payload + sum(mp + me for mp, me, _, _ in stages),
                "apogee_burn": flown["needed"]}
    raise KeyError(exercise_id)


IDS = list(EXERCISES)
# the exercises answered by numbers (an open design is answered by a vehicle, tested below)
NUMERIC_IDS = [i for i, e in EXERCISES.items()
               if all(p.kind != "vehicle design" for p in e.parts)]
NUMERIC_PARTS = {i: {p.name for p in e.parts if p.kind != "vehicle design"}
                 for i, e in EXERCISES.items()}
_CACHE = {}


def independent(exercise_id):
    if exercise_id not in _CACHE:
        _CACHE[exercise_id] = _independent(exercise_id)
    return _CACHE[exercise_id]


# ---------------------------------------------------------------------------------------------
# Every exercise: right, wrong, wrong unit
# ---------------------------------------------------------------------------------------------


def test_the_exercise_set():
    sections = [e.section for e in EXERCISES.values()]
    assert {f"P13.{k}" for k in range(1, 7)} <= set(EXERCISES)
    for section in ("13.2", "13.3", "13.4", "13.5", "13.6"):
        ours = [e for e in EXERCISES.values() if e.section == section and e.id.startswith("E")]
        assert len(ours) >= 2, section
    assert sorted(sections) == sections  # in course order
    figures = {e.figure for e in EXERCISES.values()} - {None}
    assert figures == {"Fig. 13.3", "Fig. 13.4", "Fig. 13.8"}
    for e in EXERCISES.values():
        assert isinstance(e, Exercise) and all(isinstance(p, Part) for p in e.parts)
        assert e.title and "\n" not in e.title and len(e.title) < 90
        assert e.question.endswith((".", "?", ")"))
        assert len(set(e.part_names)) == len(e.parts)
        assert (e.printed is not None) == (e.id.startswith("P") and e.id != "P13.1")
        for p in e.parts:
            assert p.unit in UNITS or p.unit == ""
            assert UNITS.get(p.unit, ("", 1.0))[1] == 1.0  # expected in the SI unit
            assert (p.rel_tol > 0) != (p.abs_tol > 0) or p.integer


@pytest.mark.parametrize("exercise_id", IDS)
def test_right_answer_is_accepted(exercise_id):
    answers = independent(exercise_id)
    assert set(answers) == set(EXERCISES[exercise_id].part_names)
    result = check(exercise_id, answers)
    assert isinstance(result, CheckResult)
    assert result.correct, str(result)
    assert result.unchecked == ()
    for verdict in result.parts:
        assert isinstance(verdict, PartCheck)
        assert verdict.message.startswith("Correct")


@pytest.mark.parametrize("exercise_id", NUMERIC_IDS)
def test_wrong_answer_is_rejected_without_revealing_the_answer(exercise_id):
    exercise = EXERCISES[exercise_id]
    answers = independent(exercise_id)
    for part in exercise.parts:
        result = check(exercise_id, {part.name: wrong_answer(part, answers[part.name])})
        assert not result.correct
        text = str(result) + result._repr_markdown_()
        assert "Not yet" in text or "Close" in text
        if not part.integer and answers[part.name] != 0:
            for shown in (f"{answers[part.name]:.3g}", f"{answers[part.name]:.4g}",
                          f"{answers[part.name]:,.0f}"):
                if len(shown.strip("-0.")) > 1:
                    assert shown not in text, (shown, text)


@pytest.mark.parametrize("exercise_id", NUMERIC_IDS)
def test_wrong_unit_gets_a_hint(exercise_id):
    exercise = EXERCISES[exercise_id]
    answers = independent(exercise_id)
    hinted = 0
    for part in exercise.parts:
        if not part.unit:
            # a pure number given with a unit is not accepted, and says why
            result = check(exercise_id, {part.name: (answers[part.name], "km")})
            assert not result.correct and "pure number" in str(result)
            continue
        dimension = UNITS[part.unit][0]
        for other, (d, size) in UNITS.items():
            if d != dimension or other == part.unit:
                continue
            value = answers[part.name] / size  # the right number, in the other unit
            result = check(exercise_id, {part.name: value})
            assert not result.correct
            assert f"unit=\"{other}\"" in str(result), str(result)
            assert f"expects {part.unit}" in str(result)
            # ... and with that unit declared, it is right
            assert check(exercise_id, {part.name: (value, other)}).parts[0].correct
            hinted += 1
    if exercise.parts[0].unit and len(exercise.parts) == 1:
        part = exercise.parts[0]
        dimension = UNITS[part.unit][0]
        other = next(u for u, (d, _) in UNITS.items() if d == dimension and u != part.unit)
        value = answers[part.name] / UNITS[other][1]
        assert check(exercise_id, value, unit=other).correct
        assert "looks like" in str(check(exercise_id, value)).lower()
    assert hinted or all(not p.unit for p in exercise.parts)


# ---------------------------------------------------------------------------------------------
# The chapter's printed answers where ours differs
# ---------------------------------------------------------------------------------------------


def test_printed_answers_that_we_do_not_reproduce():
    # Problem 13.2: printed 114,000 kg, ours 110,773 kg (2.9 % off): not accepted.
    assert not check("P13.2", 114_000).correct
    # Problem 13.3: printed 2733 kg (the answer for Isp = 430 s), ours 2502 kg: not accepted.
    assert not check("P13.3", 2733).correct
    # Problem 13.6: printed 1125 kg, ours 1134.9 kg (0.9 % off, tolerance 0.5 %): "close".
    result = check("P13.6", 1125)
    assert not result.correct and str(result).startswith("P13.6: Close")
    # Problem 13.4's printed n and delta-v are accepted (n = 2.039, delta-v = 6.500 km/s).
    printed = check("P13.4", {"n": 2.04, "delta_v": (6.50, "km/s")})
    assert all(p.correct for p in printed.parts) and not printed.complete


# ---------------------------------------------------------------------------------------------
# The check() interface
# ---------------------------------------------------------------------------------------------


def test_messages():
    assert str(check("E13.3.2", {"isp": 339.8})) == (
        "E13.3.2:\n- isp: Correct (within 0.5 %).\n- not checked yet: burn_time"
    )
    # parts with the same verdict share one line
    assert str(check("E13.3.1", {"c_sea_level": 1.0, "c_vacuum": 1.0})) == (
        "E13.3.1:\n- c_sea_level, c_vacuum: Not yet: not within 0.5 % of our answer (answers are "
        "in m/s unless you pass unit=...)."
    )
    assert str(check("E13.2.2", 7.76, unit="km/s")) == "E13.2.2: Correct (within 0.5 %)."
    assert check("E13.2.2", 7.76, unit="km/s")._repr_markdown_() == (
        "**E13.2.2**: Correct (within 0.5 %)."
    )
    assert str(check("E13.2.2", 7.76)) == (
        'E13.2.2: Not yet: looks like km/s; this exercise expects m/s (convert, or pass '
        'unit="km/s").'
    )
    assert "looks like tonnes (t)" in str(check("P13.3", 2.502))
    assert "looks like minutes (min)" in str(check("E13.3.2", {"burn_time": 3.0}))
    assert "looks like radians (rad)" in str(check("E13.4.2", math.radians(89.515)))
    assert "looks like atm" in str(check("E13.4.4", {"max_q": 1.081}))
    assert 'value in m/s, but you passed unit="km/s"' in str(check("E13.2.2", 7760, unit="km/s"))
    assert str(check("E13.2.1", 0.3894)) == "E13.2.1: Not yet: check the sign."
    assert str(check("E13.2.2", 3000)) == (
        "E13.2.2: Not yet: not within 0.5 % of our answer (answers are in m/s unless you pass "
        "unit=...)."
    )
    assert str(check("E13.2.2", 3, unit="kg")) == (
        "E13.2.2: Not yet: this asks for a speed (in m/s); kg is a unit of mass."
    )
    assert str(check("E13.5.1", 4)) == "E13.5.1: Not yet."
    assert str(check("E13.5.1", 4.5)) == "E13.5.1: Not yet (a whole number is expected)."
    assert str(check("E13.4.2", 89.5)).startswith("E13.4.2: Not yet")  # 0.015 deg off


def test_integer_and_numpy_answers():
    assert check("E13.5.1", np.int64(independent("E13.5.1")["n_stages"])).correct
    assert check("E13.5.1", float(independent("E13.5.1")["n_stages"])).correct
    assert check("E13.2.2", np.float64(independent("E13.2.2")["speed"])).correct


def test_unknown_exercise_id_lists_the_valid_ones():
    with pytest.raises(ValueError, match=r"exercise_id must be one of E13\.2\.1, .*P13\.6, E13\.6"):
        check("13.2", 1.0)


def test_unknown_unit_lists_the_allowed_ones():
    with pytest.raises(ValueError, match=r"unit must be one of 'm', 'km', .*'atm'.*got 'mph'"):
        check("E13.2.2", 7.76, unit="mph")
    with pytest.raises(ValueError, match="unit must be one of"):
        check("P13.4", {"delta_v": (6.5, "furlong/fortnight")})


@pytest.mark.parametrize(
    ("args", "pattern"),
    [
        (("P13.4", 2.04), r"P13\.4 has several parts \(n, delta_v, "),
        (("P13.4", {"N": 2.04}), r"unknown part 'N'; the parts of P13\.4 are n, delta_v"),
        (("P13.4", {"n": 2.04}, "km"), "unit must be None when answer is a dict"),
        (("P13.4", {"n": (2.04, "km", 1)}), r"number or a \(number, unit\) pair"),
        (("E13.2.2", "7.76"), "answer must be a real number, got the text '7.76'"),
        (("E13.2.2", math.nan), "answer must be finite"),
        (("E13.2.2", True), "answer must be a real number"),
        (("P13.4", {"n": None}), r"answer\['n'\] must be a real number"),
        (("P13.4", {}), "answer must give at least one part of P13.4"),
        ((["P13.4"], 2.04), "exercise_id must be one of"),
    ],
)
def test_bad_calls(args, pattern):
    with pytest.raises(ValueError, match=pattern):
        check(*args)


def test_registry_and_results_are_read_only():
    with pytest.raises(TypeError):
        EXERCISES["X"] = None
    with pytest.raises(TypeError):
        UNITS["mph"] = ("speed", 0.447)
    result = check("E13.2.2", 7760)
    with pytest.raises(AttributeError):
        result.exercise_id = "P13.1"


def test_tolerance_texts():
    parts = {p.name: p for e in EXERCISES.values() for p in e.parts}
    assert parts["pitchover_angle"].tolerance_text == "within 0.001 deg"
    assert parts["margin"].tolerance_text == "within 3 m/s"
    assert parts["payload_mass"].tolerance_text == "within 1 %"
    assert parts["n_stages"].tolerance_text == "exactly"


def test_exercise_markdown_states_the_question_and_parts_but_no_answer():
    from rocketlib.exercises import EXERCISES

    ex = EXERCISES["P13.4"]
    text = ex._repr_markdown_()
    assert ex.question in text and "`m0_3`: initial mass of stage 3, in kg" in text
    # Problem 13.4's printed answer n = 2.04 must not leak into the self-check line
    assert "2.04" not in ex.self_check_markdown()
    assert EXERCISES["E13.5.1"].self_check_markdown().endswith("a whole number; accepted exactly.")


def test_glue_exercises_rejects_an_unknown_section():
    from rocketlib.book import glue_exercises

    with pytest.raises(ValueError, match=r"section must be one of \['13.2'"):
        glue_exercises("13.9")


# ---------------------------------------------------------------------------------------------
# Complete answers, pairs, the Isp <-> c hint, discoverability
# ---------------------------------------------------------------------------------------------


def test_correct_only_when_every_part_is_answered_and_right():
    answers = independent("E13.3.2")
    partial = check("E13.3.2", {"isp": answers["isp"]})
    assert partial.parts[0].correct
    assert not partial.correct and not partial.complete
    assert partial.unanswered == ("burn_time",)
    full = check("E13.3.2", answers)
    assert full.correct and full.complete and full.unanswered == ()
    one_wrong = check("E13.3.2", {**answers, "burn_time": 2 * answers["burn_time"]})
    assert one_wrong.complete and not one_wrong.correct


def test_a_single_part_takes_a_value_unit_pair_and_numpy_numbers():
    speed = independent("E13.2.2")["speed"]
    assert check("E13.2.2", (speed / 1e3, "km/s")).correct
    assert check("E13.2.2", (np.float64(speed), None)).correct
    assert check("E13.2.2", np.array(speed)).correct  # a 0-d array is a number
    assert check("E13.2.2", {"speed": (np.float32(speed / 1e3), "km/s")}).correct
    with pytest.raises(ValueError, match="unit must be None when answer is a"):
        check("E13.2.2", (speed, "m/s"), unit="m/s")
    with pytest.raises(ValueError, match=r"\(number, unit\) pair"):
        check("E13.2.2", (speed,))


def test_specific_impulse_given_as_exhaust_velocity_gets_a_hint():
    isp = independent("E13.3.2")["isp"]
    for answer in ({"isp": isp * G0}, {"isp": (isp * G0 / 1e3, "km/s")}):
        text = str(check("E13.3.2", answer))
        assert "c = Isp g0" in text and "c / g0" in text, text
    isp_min = independent("E13.5.2")["isp"]
    assert "c = Isp g0" in str(check("E13.5.2", isp_min * G0))
    # ... and the reverse: an exhaust velocity given as a specific impulse
    c = independent("E13.3.1")["c_vacuum"]
    for answer in ({"c_vacuum": c / G0}, {"c_vacuum": (c / G0, "s")}):
        assert "c = Isp g0, in m/s" in str(check("E13.3.1", answer))
    # a burn time (also in s) never gets that hint
    burn = independent("E13.3.2")["burn_time"]
    assert "Isp" not in str(check("E13.3.2", {"burn_time": burn * G0}))


def test_e13_4_6_takes_the_trapezoid_and_refuses_the_bound():
    """g0 t_bo (1 + sin gamma_bo) / 2 from the chapter's printed Example 13.3 is an estimate
    within 10 %; g0 t_bo, the loss of a vertical climb, is not."""
    t_bo, gamma_bo = 238.776, math.radians(9.154)  # printed with Example 13.3
    assert check("E13.4.6", G0 * t_bo * (1 + math.sin(gamma_bo)) / 2).correct
    assert not check("E13.4.6", G0 * t_bo).correct


def _rk4(f, t, y, dt):
    k1 = f(t, y)
    k2 = f(t + dt / 2, y + dt / 2 * k1)
    k3 = f(t + dt / 2, y + dt / 2 * k2)
    k4 = f(t + dt, y + dt * k3)
    return y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def _euler(f, t, y, dt):
    return y + dt * f(t, y)


def _hand_integrated_turn(method, dt=1.0):
    """Example 13.3 flown by ``method`` at a fixed step: Eqs. (13.6)-(13.8) written out here
    (g of Eq. 1.36, rho0 exp(-h/h0)), straight up to the library's pitchover time."""
    from rocketlib import G0 as g0
    from rocketlib import R_EARTH, RHO0, SCALE_HEIGHT, simulate_gravity_turn

    v = EXAMPLE_13_3
    mdot = v["thrust"] / (v["isp"] * g0)
    t_bo = v["m0"] * (1 - 1 / v["mass_ratio"]) / mdot
    k = RHO0 * math.pi * v["diameter"] ** 2 / 8 * v["drag_coefficient"]

    def rates(turning):
        def f(t, y):
            speed, gamma, _, h = y
            m = v["m0"] - mdot * t
            a = v["thrust"] / m - k * math.exp(-h / SCALE_HEIGHT) * speed**2 / m
            g, r = g0 / (1 + h / R_EARTH) ** 2, R_EARTH + h
            if not turning:
                return np.array([a - g, 0.0, 0.0, speed])
            return np.array([a - g * math.sin(gamma),
                             -(g - speed**2 / r) * math.cos(gamma) / speed,
                             R_EARTH / r * speed * math.cos(gamma), speed * math.sin(gamma)])
        return f

    pitchover = simulate_gravity_turn(
        **v, pitchover_altitude=examples.EXAMPLE_13_3.pitchover_altitude,
        pitchover_angle_deg=examples.EXAMPLE_13_3.pitchover_angle_deg).pitchover_time
    y, t = np.array([0.0, math.pi / 2, 0.0, 0.0]), 0.0
    for turning, t_end in ((False, pitchover), (True, t_bo)):
        n = math.ceil((t_end - t) / dt)
        step = (t_end - t) / n
        for i in range(n):
            y = method(rates(turning), t + i * step, y, step)
        t = t_end
        y[1] = math.radians(examples.EXAMPLE_13_3.pitchover_angle_deg)
    return {"burnout_altitude": y[3], "burnout_speed": y[0]}


def test_e13_4_7_accepts_runge_kutta_and_refuses_euler():
    assert check("E13.4.7", _hand_integrated_turn(_rk4)).correct
    assert not check("E13.4.7", _hand_integrated_turn(_euler, dt=0.1)).correct


def test_the_error_found_in_e13_5_6_is_not_accepted():
    """The classmate's c = Isp g with the local g near zero gives next to no exhaust speed."""
    result = check("E13.5.6", {"exhaust_velocity": 320 * 1e-4, "delta_v": 320 * 1e-4})
    assert not result.correct


def test_parts_declare_known_si_units_checked_at_registration():
    with pytest.raises(ValueError, match="unit of part 'v' must be one of"):
        Part("v", "speed", "mph")
    with pytest.raises(ValueError, match="must be the SI unit of its dimension \\('m/s'"):
        Part("v", "speed", "km/s")
    with pytest.raises(ValueError, match="exactly one of rel_tol > 0 and abs_tol > 0"):
        Part("v", "speed", "m/s", rel_tol=0.01, abs_tol=1.0)
    with pytest.raises(ValueError, match="a specific impulse part is in s"):
        Part("isp", "specific impulse", "m/s", kind="specific impulse")


def test_registering_a_bad_or_duplicate_exercise_fails():
    from rocketlib.exercises import exercise

    with pytest.raises(ValueError, match="already registered"):
        exercise("P13.2", section="13.4", title="t", question="q?", difficulty="standard",
                 kind="calculation", parts=(Part("x", "x", "m"),))
    with pytest.raises(ValueError, match="distinct names"):
        exercise("X.1", section="13.4", title="t", question="q?", difficulty="standard",
                 kind="calculation", parts=(Part("x", "x", "m"), Part("x", "y", "m")))
    with pytest.raises(ValueError, match="title must be one line"):
        exercise("X.2", section="13.4", title="two\nlines", question="q?",
                 difficulty="standard", kind="calculation", parts=(Part("x", "x", "m"),))
    with pytest.raises(ValueError, match=r"difficulty of X.3 must be one of \('warm-up', "
                                         r"'standard', 'challenge'\), got 'easy'"):
        exercise("X.3", section="13.4", title="t", question="q?", difficulty="easy",
                 kind="calculation", parts=(Part("x", "x", "m"),))
    with pytest.raises(ValueError, match=r"kind of X.4 must be one of \('calculation', "):
        exercise("X.4", section="13.4", title="t", question="q?", difficulty="standard",
                 kind="essay", parts=(Part("x", "x", "m"),))
    assert not {"X.1", "X.2", "X.3", "X.4"} & set(EXERCISES)


def test_every_exercise_is_tagged_and_the_tags_follow_from_what_it_asks():
    from rocketlib.exercises.model import DIFFICULTIES, KINDS

    for ex in EXERCISES.values():
        assert ex.difficulty in DIFFICULTIES and ex.kind in KINDS, ex.id
        # an exercise worked with a live figure is a figure reading, and only those are
        assert (ex.kind == "figure reading") == (ex.figure is not None), ex.id
        assert ex.label in str(ex) and ex.label in ex._repr_markdown_()
    # each section offers a way in and the course something to stretch on
    for section in {ex.section for ex in EXERCISES.values()} - {"orbit"}:
        levels = {ex.difficulty for ex in EXERCISES.values() if ex.section == section}
        assert levels & {"warm-up", "standard"}, section
    assert {ex.difficulty for ex in EXERCISES.values()} == set(DIFFICULTIES)
    assert EXERCISES["E13.2.1"].label == "Warm-up · calculation"


def test_every_exercise_has_grading_notes_that_no_reader_sees():
    # the instructor pack prints them; the book shows an exercise by its repr, str and
    # Markdown (and glues its heading, question and self-check), so none of these may hold them
    for ex in EXERCISES.values():
        assert len(ex.grading_notes.split()) >= 12, ex.id
        assert ex.misconceptions and all(len(m.split()) >= 4 for m in ex.misconceptions), ex.id
        shown = (repr(ex), str(ex), ex._repr_markdown_(), ex.heading, ex.question,
                 ex.self_check_markdown())
        for text in (ex.grading_notes, *ex.misconceptions):
            assert not any(text in page for page in shown), ex.id
        # no number of any variant: a note that quoted one would be wrong for every other
        numbers = {p.text(p.default) for p in ex.parameters if p.decimals or p.default >= 10}
        assert not any(n in ex.grading_notes for n in numbers), ex.id


def test_grading_notes_are_checked_at_registration():
    from rocketlib.exercises import exercise

    base = dict(section="13.4", title="t", question="q?", difficulty="standard",
                kind="calculation", parts=(Part("x", "x", "m"),))
    with pytest.raises(ValueError, match="grading_notes of X.5 must be a str, got 3"):
        exercise("X.5", grading_notes=3, **base)
    with pytest.raises(ValueError, match="each of the misconceptions of X.6 must be one line"):
        exercise("X.6", misconceptions=("one\ntwo",), **base)
    with pytest.raises(ValueError, match="each of the misconceptions of X.7 must be a non-empty"):
        exercise("X.7", misconceptions=("",), **base)
    assert not {"X.5", "X.6", "X.7"} & set(EXERCISES)


def test_every_solver_returns_its_parts():
    from rocketlib.exercises.registry import solution

    for exercise_id, ex in EXERCISES.items():
        values = solution(exercise_id)
        assert tuple(values) == ex.part_names
        assert all(math.isfinite(v) for i, v in values.items() if i in NUMERIC_PARTS[exercise_id])
    # an open design's solver returns the requirement that judges a design, not a design
    assert isinstance(solution("E13.6.5")["stages"], StagedVehicleRequirement)


def test_list_exercises_and_print_exercise():
    from rocketlib.exercises import list_exercises

    listed = list_exercises(section="13.4")
    assert [e.id for e in listed] == [e.id for e in EXERCISES.values() if e.section == "13.4"]
    assert str(listed).splitlines()[0].split()[0] == "P13.1"
    assert all(e.title in str(listed) for e in listed)
    assert len(list_exercises()) == len(EXERCISES)
    with pytest.raises(ValueError, match=r"section must be one of \['13.2'"):
        list_exercises(section="13.9")
    text = str(EXERCISES["P13.4"])
    assert text.startswith("P13.4: ") and EXERCISES["P13.4"].question in text
    assert "check(" in text and "`" not in text and "*" not in text


@pytest.mark.skipif(sys.platform == "emscripten", reason="no subprocesses under Pyodide")
def test_import_rocketlib_gives_the_exercises_lazily():
    import subprocess

    code = ("import sys, rocketlib; assert 'rocketlib.exercises' not in sys.modules; "
            "print(len(rocketlib.exercises.EXERCISES))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert int(out) == len(EXERCISES)


# ---------------------------------------------------------------------------------------------
# E13.6.5, an open design: any vehicle that meets the requirement passes
# ---------------------------------------------------------------------------------------------
# The book's variant: 5000 kg to 9.0 km/s, at most 70 t, Isp 250 to 450 s, eps >= 0.10, at
# most 3 stages. Each design below is sized, and its fate worked out, by hand.


def _rocket_equation(stages, payload):
    """Field-free speed of the stages, stage by stage from the top: c ln(m0 / mf), Eq. 13.28."""
    speed, above = 0.0, payload
    for stage in reversed(stages):
        m0 = above + stage["propellant_mass"] + stage["empty_mass"]
        speed += stage["isp"] * G0 * math.log(m0 / (m0 - stage["propellant_mass"]))
        above = m0
    return speed


def test_e13_6_5_accepts_designs_that_meet_the_requirement():
    two = _similar_stages(2, isp=450, eps=0.10, payload=5000, delta_v=9.0e3)
    # by hand: n = exp(9000 / (2 x 4414.5)) = 2.7715, lambda = 0.4081, so 12.25 t and 42.28 t
    assert 5000 + sum(s["propellant_mass"] + s["empty_mass"] for s in two) == pytest.approx(
        59.53e3, rel=1e-3)
    # n = exp(9050 / (3 x 4316.4)) = 2.0115, lambda = 0.7699: 6.49, 14.93 and 34.32 t
    three = _similar_stages(3, isp=440, eps=0.11, payload=5000, delta_v=9.05e3)
    assert _rocket_equation(three, 5000) > 9.0e3
    assert 5000 + sum(s["propellant_mass"] + s["empty_mass"] for s in three) == pytest.approx(
        60.74e3, rel=1e-3)
    # the same vehicle with round numbers and a margin: 14 t, 3 t, then 5000 kg of payload
    rounded = [{"isp": 450, "propellant_mass": 40_000, "empty_mass": 4_500},
               {"isp": 450, "propellant_mass": 10_500, "empty_mass": 1_200}]
    assert _rocket_equation(rounded, 5000) > 9.0e3  # 9.05 km/s, by hand
    for design in (two, three, rounded):
        result = check("E13.6.5", design)
        assert result.correct, str(result)
        assert str(result).startswith("E13.6.5: Correct: it meets every requirement")
    # the same, as the part of a dict and through JSON (an answer file holds it so)
    import json

    assert check("E13.6.5", {"stages": json.loads(json.dumps(rounded))}).correct
    assert "2 stages, 61.2 t at lift-off" in str(check("E13.6.5", rounded))


def test_e13_6_5_says_which_requirement_a_design_misses():
    def verdict(design):
        result = check("E13.6.5", design)
        assert not result.correct and "Not yet: " in str(result)
        return str(result)

    # Isp 300 s: n = exp(9000 / (2 x 2943)) = 4.614, lambda = 0.149: some 297 t, over 70 t
    heavy = _similar_stages(2, isp=300, eps=0.10, payload=5000, delta_v=9.0e3)
    text = verdict(heavy)
    assert "lift-off mass of 297" in text and "over the limit of 70.0 t" in text
    assert "short" not in text and "structural" not in text
    # three similar stages of 420 s at eps 0.12: n = exp(9000 / (3 x 4120.2)) = 2.0712,
    # lambda = 0.7015, so 7.13 + 17.29 + 41.93 t and the payload: 71.34 t, just over
    text = verdict(_similar_stages(3, isp=420, eps=0.12, payload=5000, delta_v=9.0e3))
    assert text == "E13.6.5: Not yet: the lift-off mass of 71.3 t is over the limit of 70.0 t."
    # one stage of 60 t: 4414.5 m/s x ln(60 / 10.5) = 7694 m/s, 1306 m/s short
    single = [{"isp": 450, "propellant_mass": 49_500, "empty_mass": 5_500}]
    assert _rocket_equation(single, 5000) == pytest.approx(7694, abs=1)
    text = verdict(single)
    assert "it reaches 7.694 km/s, 1305.7 m/s short of 9.000 km/s" in text
    assert "lift-off" not in text
    # the round design of the test above with 1 t less propellant in stage 1: stage 2 gives
    # 4414.5 m/s x ln(16.7 / 6.2) = 4373.7 m/s, stage 1 4414.5 m/s x ln(60.2 / 21.2)
    # = 4607.7 m/s: 8981.4 m/s, 18.6 m/s short
    near = [{"isp": 450, "propellant_mass": 39_000, "empty_mass": 4_500},
            {"isp": 450, "propellant_mass": 10_500, "empty_mass": 1_200}]
    assert _rocket_equation(near, 5000) == pytest.approx(8981.4, abs=0.1)
    assert verdict(near) == "E13.6.5: Not yet: it reaches 8.981 km/s, 18.6 m/s short of 9.000 km/s."
    # stage 1 built at eps = 4000 / 44000 = 0.0909, below 0.10; nothing else wrong
    light = [{"isp": 450, "propellant_mass": 40_000, "empty_mass": 4_000},
             {"isp": 450, "propellant_mass": 10_500, "empty_mass": 1_200}]
    assert _rocket_equation(light, 5000) > 9.0e3
    text = verdict(light)
    assert text.endswith("stage 1's structural ratio of 0.0909 is below the minimum of 0.10.")
    # an engine of 460 s, and four stages: each named, with the mass too
    four = [{"isp": isp, "propellant_mass": 30_000, "empty_mass": 4_000}
            for isp in (300, 460, 450, 450)]
    text = verdict(four)
    assert "it has 4 stages, more than the 3 allowed" in text
    assert "stage 2's Isp of 460 s is outside 250 to 450 s" in text
    assert "lift-off mass of 141.0 t is over the limit of 70.0 t" in text
    # a failing verdict tells the design's own numbers, never one that would pass
    for design in (heavy, single, light):
        text = verdict(design)
        for stage in _similar_stages(2, isp=450, eps=0.10, payload=5000, delta_v=9.0e3):
            assert f"{stage['propellant_mass']:,.0f}" not in text
            assert f"{stage['propellant_mass'] / 1e3:.1f}" not in text


@pytest.mark.parametrize("design, pattern", [
    (1.0, "a design must be a list of stages"),
    ([], "a design must be a list of stages"),
    ("stages", "a design must be a list of stages"),
    ([{"isp": 450, "propellant_mass": 9000}], "stage 1 of the design must be a dict with"),
    ([{"isp": 450, "propellant_mass": 9000, "empty_mass": 1000, "thrust": 1e5}],
     "stage 1 of the design must be a dict with"),
    ([{"isp": 450, "propellant_mass": 9000, "empty_mass": 1000},
      {"isp": 450, "propellant_mass": -1, "empty_mass": 100}],
     "stage 2 of the design: propellant_mass must be"),
    ([{"isp": "450", "propellant_mass": 9000, "empty_mass": 1000}], "stage 1 of the design"),
])
def test_e13_6_5_refuses_what_is_not_a_design(design, pattern):
    with pytest.raises(ValueError, match=pattern):
        check("E13.6.5", design)


def test_e13_6_5_has_no_unit_and_no_reference_to_give_away():
    design = _similar_stages(2, isp=450, eps=0.10, payload=5000, delta_v=9.0e3)
    with pytest.raises(ValueError, match="unit must be None for a design"):
        check("E13.6.5", design, unit="kg")
    e = EXERCISES["E13.6.5"]
    assert e.kind == "design" and not e.answer_range
    assert "any design that meets every requirement is accepted" in e.question
    assert "accepted when it meets every requirement" in e.self_check_markdown()


def test_e13_6_5_assessed_is_recorded_after_its_form_is_read(monkeypatch):
    # in a course's student edition the solver is a stub (GradedByInstructor): no requirement
    # to judge by, so a design's form is read and the design recorded
    from rocketlib.exercises import GradedByInstructor, registry

    def stub(**values):
        raise GradedByInstructor("E13.6.5")

    monkeypatch.setitem(registry._SOLVERS, "E13.6.5", stub)
    registry._solve.cache_clear()
    try:
        design = _similar_stages(2, isp=300, eps=0.10, payload=5000, delta_v=9.0e3)
        assert str(check("E13.6.5", design)) == (
            "E13.6.5: Recorded; graded by your instructor.")
        with pytest.raises(ValueError, match="stage 1 of the design must be a dict"):
            check("E13.6.5", [{"isp": 300}])
    finally:
        registry._solve.cache_clear()
