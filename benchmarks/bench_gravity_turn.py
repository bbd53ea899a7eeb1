"""Time simulate_gravity_turn for Example 13.3 and measure each integrator's error.

The reference is Newton's law integrated in Cartesian coordinates at rtol 1e-12
(tests/gravity_turn_reference.py), independent of rocketlib's path equations.
Run with ``make bench``; the numbers go into the issue notes, not into tests.
"""

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from gravity_turn_reference import reference_gravity_turn  # noqa: E402

from rocketlib import simulate_gravity_turn  # noqa: E402
from rocketlib.examples import EXAMPLE_13_3  # noqa: E402

EXAMPLE = EXAMPLE_13_3.vehicle_inputs()
KEYS = ("burnout_speed", "burnout_gamma_deg", "burnout_altitude", "burnout_downrange",
        "drag_loss", "gravity_loss")
REPEATS = 50


def median_ms(integrator):
    simulate_gravity_turn(**EXAMPLE, integrator=integrator)  # warm up
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        simulate_gravity_turn(**EXAMPLE, integrator=integrator)
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def max_relative_error(integrator, reference):
    result = simulate_gravity_turn(**EXAMPLE, integrator=integrator)
    return max(abs(getattr(result, key) / reference[key] - 1) for key in KEYS)


def main():
    reference = reference_gravity_turn(**EXAMPLE)
    rows = [(name, median_ms(name), max_relative_error(name, reference))
            for name in ("adaptive", "rkf45")]
    print(f"simulate_gravity_turn, Example 13.3, median of {REPEATS} runs")
    print(f"{'integrator':<10} {'median [ms]':>12} {'max rel. error':>15}")
    for name, ms, err in rows:
        print(f"{name:<10} {ms:>12.2f} {err:>15.1e}")
    (_, fast, fast_err), (_, slow, slow_err) = rows
    print(f"adaptive is {slow / fast:.1f}x faster and {slow_err / fast_err:.0f}x more accurate")


if __name__ == "__main__":
    main()
