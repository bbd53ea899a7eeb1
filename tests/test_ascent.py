"""Beyond the chapter: staged flight, the ascent to orbit, and the integrator behind it."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rocketlib import G0, SoundingStage, staged_sounding_rocket
from rocketlib.integrators import dop853

# --- The integrator -------------------------------------------------------------------------


def test_dop853_harmonic_oscillator_and_its_dense_output():
    # y'' = -y from (0, 1): sin and cos, exactly known, at the end and in between.
    sol = dop853(lambda t, y: [y[1], -y[0]], (0.0, 10.0), [0.0, 1.0], rtol=1e-12, atol=1e-12)
    assert sol.y_end == pytest.approx([math.sin(10.0), math.cos(10.0)], abs=1e-10)
    t = np.linspace(0.0, 10.0, 101)
    assert sol(t) == pytest.approx(np.array([np.sin(t), np.cos(t)]), abs=1e-10)
    assert sol(2.5) == pytest.approx([math.sin(2.5), math.cos(2.5)], abs=1e-10)


def test_dop853_terminal_event_located_on_the_dense_output():
    # y' = 1: y crosses 0.3 upward at t = 0.3; the downward event never fires.
    sol = dop853(lambda t, y: [1.0], (0.0, 1.0), [0.0], rtol=1e-10, atol=1e-12,
                 events=((lambda t, y: y[0] + 1.0, -1), (lambda t, y: y[0] - 0.3, 1)))
    assert sol.event == 1
    assert sol.t_end == pytest.approx(0.3, abs=1e-14)


def test_dop853_bad_span():
    with pytest.raises(ValueError, match="t_span"):
        dop853(lambda t, y: y, (1.0, 1.0), [1.0], rtol=1e-9, atol=1e-9)
    with pytest.raises(ValueError, match="rtol must be > 0"):
        dop853(lambda t, y: y, (0.0, 1.0), [1.0], rtol=0.0, atol=1e-9)


# --- Content defect 8: a weak upper stage of a sounding rocket ---------------------------------

# A climbing two-stage sounding rocket whose second stage pulls less than its weight:
# T/W at ignition = mdot c / (m g0) = 2 * 2943 / (300 * 9.81) = 2.0 (stage 1), and
# 0.25 * 2943 / (120 * 9.81) = 0.625 (stage 2).
STRONG = SoundingStage(propellant_mass=150.0, empty_mass=30.0, isp=300.0, mdot=2.0)
WEAK = SoundingStage(propellant_mass=60.0, empty_mass=40.0, isp=300.0, mdot=0.25)


def _vertical_flight(stages, payload, coast):
    """Independent check: dh/dt = v, dv/dt = mdot c / m - g0, dm/dt = -mdot, sampled finely.

    Returns the highest point (h, t) of the flight from liftoff to the top of the last coast.
    """
    tol = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-9}
    m = sum(s.propellant_mass + s.empty_mass for s in stages) + payload
    t, y, best = 0.0, [0.0, 0.0], (0.0, 0.0)
    for i, s in enumerate(stages):
        c = s.isp * G0
        tau = s.propellant_mass / s.mdot

        def burn(t_, y_, m_i=m, t_i=t, c=c, mdot=s.mdot):
            return [y_[1], c * mdot / (m_i - mdot * (t_ - t_i)) - G0]

        sol = solve_ivp(burn, (t, t + tau), y, dense_output=True, **tol)
        grid = np.linspace(t, t + tau, 200_001)
        h = sol.sol(grid)[0]
        k = int(np.argmax(h))
        best = max(best, (h[k], grid[k]))
        t, y, m = t + tau, list(sol.y[:, -1]), m - s.propellant_mass - s.empty_mass
        if i < len(stages) - 1:
            y = [y[0] + y[1] * coast - 0.5 * G0 * coast**2, y[1] - G0 * coast]
            t += coast
            best = max(best, (y[0], t))
    if y[1] > 0:
        best = max(best, (y[0] + y[1] ** 2 / (2 * G0), t + y[1] / G0))
    return best


def test_weak_upper_stage_still_climbs():
    # Issue 9, defect 8: the weak stage ignites while climbing and is flown, not rejected; it
    # slows the fall of the speed, so the vehicle tops out higher than with a dead stage 2.
    r = staged_sounding_rocket([STRONG, WEAK], payload_mass=0.0, coast_times=[2.0])
    assert r.ignition_speeds[1] > 0
    h_max, t_max = _vertical_flight([STRONG, WEAK], 0.0, 2.0)
    assert r.max_altitude == pytest.approx(h_max, rel=1e-9)
    assert r.max_altitude_time == pytest.approx(t_max, abs=2e-3)
    # Without it (its propellant as dead mass) the top would be lower:
    dead_top = r.ignition_altitudes[1] + r.ignition_speeds[1] ** 2 / (2 * G0)
    assert r.max_altitude > dead_top


def test_weak_upper_stage_tops_out_during_its_burn():
    # A 145 s coast leaves stage 2 about 100 m/s; its 80 s burn at T/W from 0.625 to 0.78
    # cannot hold the climb, so the highest point of the flight lies inside the burn, not at a
    # burnout or an apogee, and the vehicle is falling at burnout.
    short = SoundingStage(propellant_mass=20.0, empty_mass=80.0, isp=300.0, mdot=0.25)
    r = staged_sounding_rocket([STRONG, short], payload_mass=0.0, coast_times=[145.0])
    assert 0 < r.ignition_speeds[1] < 150
    assert r.ignition_times[1] < r.max_altitude_time < r.burnout_times[1]
    h_max, t_max = _vertical_flight([STRONG, short], 0.0, 145.0)
    assert r.max_altitude == pytest.approx(h_max, rel=1e-9)
    assert r.max_altitude_time == pytest.approx(t_max, abs=2e-3)
    assert r.burnout_speeds[1] < 0


def test_weak_upper_stage_that_falls_to_the_ground_is_an_error():
    # After a 300 s coast the vehicle falls at about 1.4 km/s some 62 km up; the weak stage
    # cannot stop it before the ground.
    with pytest.raises(ValueError, match="coast_times .* during the burn of stage 2"):
        staged_sounding_rocket([STRONG, WEAK], payload_mass=0.0, coast_times=[300.0])


def test_first_stage_must_still_lift_off():
    # On the pad the model has no ground to stand on: stage 1 must out-pull its weight.
    with pytest.raises(ValueError, match=r"stages\[0\]\.mdot must be > .*lift off"):
        staged_sounding_rocket([WEAK, STRONG], payload_mass=0.0, coast_times=[2.0])
