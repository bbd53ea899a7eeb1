"""Time a control move of each live figure (rocketlib.widgets): update plus PNG render.

A move sets one control of an explorer, which re-computes the figure's data,
updates its artists in place, renders the figure to PNG and hands the bytes to
the image widget: exactly what happens in Jupyter, minus the trip to the browser.
Each explorer gets ``--moves`` moves (20 by default) across a typical range of
one control, each to a new value; the table gives the median and the slowest move,
in wall-clock and in CPU time (the latter is steadier on a busy machine), and
how much of the median is the update before rendering. Target: well under
100 ms a move.

Run: ``.venv/bin/python benchmarks/bench_widgets.py``
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from rocketlib.widgets import gravity_turn_explorer, payload_ratio_explorer, stage_count_explorer

# (explorer, control moved, its values swept across)
CASES = [
    ("Fig. 13.3 gravity turn", gravity_turn_explorer, "pitchover_angle_deg", (89.75, 89.95)),
    ("Fig. 13.3 gravity turn", gravity_turn_explorer, "pitchover_tilt_deg", (0.05, 0.25)),
    ("Fig. 13.3 gravity turn", gravity_turn_explorer, "thrust_to_weight", (1.2, 2.0)),
    ("Fig. 13.4 payload ratio", payload_ratio_explorer, "max_payload_ratio", (0.2, 1.5)),
    ("Fig. 13.4 payload ratio", payload_ratio_explorer, "payload_ratio", (0.0, 1.0)),
    ("Fig. 13.8 stage count", stage_count_explorer, "payload_fraction", (0.02, 0.2)),
    ("Fig. 13.8 stage count", stage_count_explorer, "max_stages", (2, 20)),
    ("Fig. 13.8 stage count", stage_count_explorer, "stages", (1, 10)),
]


def time_moves(make, name, span, moves):
    """Wall and CPU seconds of each move, and CPU seconds of each bare update."""
    explorer = make()
    control = explorer.controls[name]
    if isinstance(control.value, int):  # step through the integers, round and round
        low, high = span
        values = [low + k % (high - low + 1) for k in range(moves)]
    else:
        values = np.linspace(*span, moves).tolist()
    wall, cpu, update = [], [], []
    for value in values:
        t0, c0 = time.perf_counter(), time.process_time()
        control.value = value
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    for value in values:
        control.value = value
        params = explorer.parameters()
        c0 = time.process_time()
        explorer.plot.update(**params)
        update.append(time.process_time() - c0)
    return wall, cpu, update


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=20, help="moves per control (20)")
    args = parser.parse_args()
    header = (f"{'figure':<25}{'control moved':<22}{'median':>9}{'slowest':>9}"
              f"{'median':>9}{'of which':>10}")
    units = f"{'':<47}{'wall [ms]':>18}{'CPU [ms]':>9}{'update':>10}"
    print(header)
    print(units)
    print("-" * len(header))
    for label, make, name, span in CASES:
        wall, cpu, update = time_moves(make, name, span, args.moves)
        print(f"{label:<25}{name:<22}{1e3 * statistics.median(wall):>9.1f}"
              f"{1e3 * max(wall):>9.1f}{1e3 * statistics.median(cpu):>9.1f}"
              f"{1e3 * statistics.median(update):>10.1f}")


if __name__ == "__main__":
    main()
