"""The notebooks in JupyterLite, headless Chromium, today's book and the one before it, in one run.

``make bench-lite-browser`` (after ``make book``): the built book (new) and the book as it was
built at ``LIVE_BASELINE`` (old: that commit's own ``make book``, in a git worktree under
``.cache/lite-baseline``, made once), each served from 127.0.0.1. For each, in a fresh browser
profile (nothing cached), a reader's visit:

1. first verdicts, cold: the launcher of the exercises_13_2 page followed, then Run All, timed
   from following the link to the end of Run All (every ``check()`` of the notebook
   answered, so its first verdict came no later);
2. Run All of each chapter notebook (13_*), each opened from its own page's launcher in the
   same profile, timed from Run All to its end.

The end of Run All is read from the notebook as saved: every code cell run, or the error
where it stopped (such a notebook gets no time, and the table counts it). The visits
alternate old and new (``--rounds``, 1 by default). These are measurements, not tests:
nothing fails.

Run: ``.venv/bin/python benchmarks/bench_lite_browser.py --old OLD_HTML [--rounds N]``
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import chromium  # tools/: make puts tools/ and book/_ext on PYTHONPATH
import lite_driver
from bench_live_browser import serve  # beside this script, so on the path as Python starts it

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
FIRST = "exercises_13_2.ipynb"  # the first verdict
RUN_ALL_S = 300
BUDGETS = {"first verdicts": 30.0, "chapter notebook": 45.0}  # issue 16, item 4


def chapters(site):
    return sorted(p.name for p in (site / "_lite" / "files").glob("13_*.ipynb"))


def run_all(driver, name):
    """Run All: (the errors where it stopped (none: every cell ran), when it ended)."""
    _, errors, ended = lite_driver.run_all(driver, name, lite_driver.storage(driver), RUN_ALL_S)
    return [f"{e['ename']}: {e['evalue']}" for e in errors], ended


def visit(site):
    """One reader's visit to ``site`` in a fresh profile.

    Returns ({what: seconds, or None where Run All stopped}, [the errors it stopped on]).
    """
    httpd, url, _ = serve(site)
    with tempfile.TemporaryDirectory() as profile:
        driver = chromium.start(profile=Path(profile), window=(1280, 900))
        driver.set_script_timeout(60)
        try:
            times = {}
            started = lite_driver.open_from_its_page(driver, url, FIRST)
            errors, ended = run_all(driver, FIRST)
            stopped = [f"{FIRST}: {e}" for e in errors]
            times["first verdicts"] = ended - started
            for name in chapters(site):
                lite_driver.open_from_its_page(driver, url, name)
                started = time.perf_counter()
                errors, ended = run_all(driver, name)
                times[name] = ended - started
                if errors:  # Run All stopped there: no time for the whole notebook
                    stopped += [f"{name}: {e}" for e in errors]
                    times[name] = None
            return times, stopped
        finally:
            driver.quit()
            httpd.shutdown()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", type=Path, required=True, help="the old book's built HTML")
    parser.add_argument("--rounds", type=int, default=1)
    args = parser.parse_args(argv)
    runs = {"old": [], "new": []}
    for _ in range(args.rounds):
        for path, site in (("old", args.old), ("new", HTML)):
            times, stopped = visit(site)
            runs[path].append({"seconds": times, "stopped": stopped})
            print(f"{path}: " + ", ".join(
                f"{k} {'stopped' if v is None else f'{v:.1f} s'}" for k, v in times.items()),
                file=sys.stderr)
            for line in stopped:
                print(f"  {path}, Run All stopped: {line[:200]}", file=sys.stderr)
    rows = {}
    for path, visits in runs.items():
        done = [t for v in visits for k, t in v["seconds"].items()
                if k != "first verdicts" and t is not None]
        rows[path] = {
            "first verdicts": statistics.median(v["seconds"]["first verdicts"] for v in visits),
            "chapter notebook": statistics.median(done) if done else None,
            "slowest chapter notebook": max(done) if done else None,
            "notebooks stopped by an error": sum(
                len({line.split(": ")[0] for line in v["stopped"]}) for v in visits),
        }
    print("| JupyterLite | old | new | new / old | budget |")
    print("| --- | --- | --- | --- | --- |")
    for what in ("first verdicts", "chapter notebook", "slowest chapter notebook"):
        old, new = rows["old"][what], rows["new"][what]
        budget = BUDGETS[what.removeprefix("slowest ")]
        ratio = f"{new / old:.0%}" if old and new else "—"
        print(f"| {what} [s] | {_shown(old)} | {_shown(new)} | {ratio} | ≤ {budget:.0f} s: "
              f"{'met' if new is not None and new <= budget else 'not met'} |")
    what = "notebooks stopped by an error"
    print(f"| {what} | {rows['old'][what]} | {rows['new'][what]} | | none |")
    (ROOT / "_build" / "bench-lite-browser.json").write_text(
        json.dumps({"runs": runs, "medians": rows}, indent=1))


def _shown(seconds):
    return "—" if seconds is None else f"{seconds:.1f}"

if __name__ == "__main__":
    main()
