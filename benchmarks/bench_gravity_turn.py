"""Time simulate_gravity_turn for Example 13.3 and measure each integrator's error.

The two integrators are timed in alternation, so that a change in the machine's load
during the run falls on both alike, and the ratio of their medians is the figure of
merit (issue 10: the converged ``"adaptive"`` run at most 1/4 of the chapter's
``"rkf45"``). The number of right-hand-side evaluations per run is counted too: in the
live book, under Pyodide, each Python-level call costs several times more than here.

The reference is Newton's law integrated in Cartesian coordinates at rtol 1e-12
(tests/gravity_turn_reference.py), independent of rocketlib's path equations.
Run with ``make bench`` (which puts tests/ on ``PYTHONPATH`` for the reference); the numbers
go into the issue notes, not into tests.
"""

import statistics
import time

from gravity_turn_reference import reference_gravity_turn

from rocketlib import _flight, simulate_ascent, simulate_gravity_turn
from rocketlib.examples import EXAMPLE_13_3

EXAMPLE = EXAMPLE_13_3.vehicle_inputs()
KEYS = ("burnout_speed", "burnout_gamma_deg", "burnout_altitude", "burnout_downrange",
        "drag_loss", "gravity_loss")
INTEGRATORS = ("adaptive", "rkf45")
REPEATS = 50


def run(integrator):
    return simulate_gravity_turn(**EXAMPLE, integrator=integrator)


def medians_ms():
    """Median wall time of each integrator [ms], timed in alternation."""
    for name in INTEGRATORS:
        run(name)  # warm up
    times = {name: [] for name in INTEGRATORS}
    for _ in range(REPEATS):
        for name in INTEGRATORS:
            start = time.perf_counter()
            run(name)
            times[name].append(time.perf_counter() - start)
    return {name: 1e3 * statistics.median(t) for name, t in times.items()}


def rate_calls(integrator):
    """Right-hand-side evaluations in one run, counted by wrapping the rate methods."""
    count = [0]
    # Both integrators evaluate the rates of a phase: the chapter's one right-hand side
    # (_flight.chapter_rates) calls one of these two on every evaluation.
    methods = [(_flight.Phase, "vertical_rates"), (_flight.Phase, "turn_rates")]
    originals = [getattr(cls, name) for cls, name in methods]

    def counted(function):
        def wrapper(*args):
            count[0] += 1
            return function(*args)
        return wrapper

    for (cls, name), function in zip(methods, originals, strict=True):
        setattr(cls, name, counted(function))
    try:
        run(integrator)
    finally:
        for (cls, name), function in zip(methods, originals, strict=True):
            setattr(cls, name, function)
    return count[0]


def max_relative_error(integrator, reference):
    result = run(integrator)
    return max(abs(getattr(result, key) / reference[key] - 1) for key in KEYS)


def ascent_ms():
    """Median time of Example 13.3 flown as a one-stage simulate_ascent [ms]."""
    v = EXAMPLE_13_3
    stage = v.as_stage()
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        simulate_ascent([stage], payload_mass=0.0, diameter=v.diameter)
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def main():
    reference = reference_gravity_turn(**EXAMPLE)
    ms = medians_ms()
    print(f"simulate_gravity_turn, Example 13.3, median of {REPEATS} alternating runs")
    print(f"{'integrator':<10} {'median [ms]':>12} {'rate calls':>11} {'max rel. error':>15}")
    for name in INTEGRATORS:
        print(f"{name:<10} {ms[name]:>12.2f} {rate_calls(name):>11d} "
              f"{max_relative_error(name, reference):>15.1e}")
    print(f"adaptive / rkf45 time: {ms['adaptive'] / ms['rkf45']:.2f} (target <= 0.25)")
    print(f"the same flight through simulate_ascent: {ascent_ms():.2f} ms")


if __name__ == "__main__":
    main()
