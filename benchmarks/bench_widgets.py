"""Time a control move of each live figure (rocketlib.widgets): update plus render.

A move sets one control of an explorer (``Explorer.set``), which re-computes the figure's
data, updates its artists in place and renders the figure on its Agg canvas (the live
book hands those pixels to the page; Jupyter encodes them as PNG, timed apart). Every
slider of every explorer in the registry (``rocketlib.widgets.EXPLORERS``) gets ``--moves``
moves (20 by default) across its range, each to a new value; the table gives the median
and the slowest move, in wall-clock and in CPU time (the latter is steadier on a busy
machine), how much of the median is the update before rendering, and the PNG encoding
that Jupyter adds. Target: well under 100 ms a move.

Run: ``.venv/bin/python benchmarks/bench_widgets.py``
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from rocketlib.widgets import EXPLORERS


def time_moves(live, name, moves):
    """Wall and CPU seconds of each move, CPU seconds of each bare update, of each PNG."""
    explorer = live.explorer()
    control = explorer.controls[name]
    low, high = explorer.bounds(name)
    if control.integer:  # step through the integers, round and round
        values = [low + k % (high - low + 1) for k in range(moves)]
    elif control.kind == "log-slider":
        values = np.geomspace(low, high, moves).tolist()
    else:
        values = np.linspace(low, high, moves).tolist()
    wall, cpu, update, encode = [], [], [], []
    for value in values:
        t0, c0 = time.perf_counter(), time.process_time()
        explorer.set(name, value)
        explorer.rgba()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        c0 = time.process_time()
        explorer.png()
        encode.append(time.process_time() - c0)
    for value in values:
        explorer.set(name, value)
        params = explorer.parameters()
        c0 = time.process_time()
        explorer.plot.update(**params)
        update.append(time.process_time() - c0)
    return wall, cpu, update, encode


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=20, help="moves per control (20)")
    args = parser.parse_args()
    header = (f"{'figure':<10}{'control moved':<22}{'median':>9}{'slowest':>9}"
              f"{'median':>9}{'of which':>10}{'PNG':>8}")
    units = f"{'':<32}{'wall [ms]':>18}{'CPU [ms]':>9}{'update':>10}{'+ [ms]':>8}"
    print(header)
    print(units)
    print("-" * len(header))
    for live in EXPLORERS.values():
        for control in live.controls:
            if control.kind not in ("slider", "log-slider"):
                continue
            wall, cpu, update, encode = time_moves(live, control.name, args.moves)
            print(f"Fig. {live.number:<5}{control.name:<22}{1e3 * statistics.median(wall):>9.1f}"
                  f"{1e3 * max(wall):>9.1f}{1e3 * statistics.median(cpu):>9.1f}"
                  f"{1e3 * statistics.median(update):>10.1f}"
                  f"{1e3 * statistics.median(encode):>8.1f}")


if __name__ == "__main__":
    main()
