"""The exercises' answer boxes in headless Chromium: how long a verdict takes (issue 18).

``make bench-answers-browser`` (after ``make book``): the built book is served from
127.0.0.1 and, in a fresh browser profile (nothing cached) per visit:

1. first verdict, cold: an exercise page, a number typed into E13.4.1's box (the rocket
   equation), *Check*: the seconds from the click to the verdict, and the bytes that check
   had the browser fetch;
2. then E13.4.3's (a gravity turn, whose solver needs scipy, loaded then), the same two;
3. later verdicts: E13.4.1 checked again, each timed from the click to the verdict;
4. reload: the same page again, and a check (Python starts from the browser's cache);
5. for scale, on the same machine in the same run: the click on the live Fig. 13.3 in a
   fresh profile (what the live figures' bench calls "cold"), which also loads matplotlib.

The budgets (issue 18): first verdict <= 8 s cold (goal 4 s), later verdicts <= 200 ms,
nothing downloaded before the first check. These are measurements, not tests: nothing
fails. Run: ``.venv/bin/python benchmarks/bench_answers_browser.py [--rounds N]``
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import chromium  # tools/chromium.py: make puts tools/ and book/_ext on PYTHONPATH
from bench_live_browser import HTML, PAGES, click, serve
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

PAGE = "book/exercises_13_4.html"
# E13.4.1, the rocket equation: numpy only. E13.4.3, a gravity turn: its solver flies through
# ambiance's atmosphere, which imports scipy, loaded on that first need.
EXERCISES = {"E13.4.1": ("E13.4.1/propellant_fraction", "0.5"), "E13.4.3": ("E13.4.3", "-1000")}


def check(driver, exercise, text=None):
    """Type into the exercise's (first) box, press Check; seconds until the verdict."""
    name, default = EXERCISES[exercise]
    box = driver.find_element(By.CSS_SELECTOR, f'form.rl-answers[data-exercise="{exercise}"]')
    field = box.find_element(By.CSS_SELECTOR, f'[data-answer="{name}"]')
    field.clear()
    field.send_keys(text or default)
    before = box.get_attribute("data-checks")
    button = box.find_element(By.CSS_SELECTOR, "button[data-check]")
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", button)
    started = time.perf_counter()
    button.click()
    WebDriverWait(driver, 240, poll_frequency=0.01).until(
        lambda d: box.get_attribute("data-checks") != before)
    seconds = time.perf_counter() - started
    if "could not" in box.text:
        raise RuntimeError(f"no verdict: {box.text}")
    return seconds


def _bytes(log):
    return sum((HTML / p.lstrip("/")).stat().st_size for p in sorted(
        {p for p in log if "/_static/live/" in p}))


def visit(url, log):
    driver = chromium.start(window=(1280, 900))
    driver.set_script_timeout(60)
    try:
        log.clear()
        driver.get(url + PAGE)
        before = [p for p in log if "/_static/live/" in p and not p.endswith(
            ("live.js", "live.css", "answers.js"))]
        log.clear()
        result = {"before first check": len(before), "cold": check(driver, "E13.4.1")}
        result["bytes"] = _bytes(log)
        log.clear()
        result["scipy"] = check(driver, "E13.4.3")
        result["bytes scipy"] = _bytes(log)
        result["later"] = statistics.median(check(driver, "E13.4.1", str(0.5 + i / 100)) * 1e3
                                            for i in range(5))
        driver.get(url + PAGE)
        result["reload"] = check(driver, "E13.4.1")
    finally:
        driver.quit()
    driver = chromium.start(window=(1280, 900))
    try:
        driver.get(url + PAGES["fig-13-3"])
        result["figure cold"], _ = click(driver, "fig-13-3")
    finally:
        driver.quit()
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    httpd, url, log = serve(HTML)
    runs = []
    for round_ in range(args.rounds):
        runs.append(visit(url, log))
        print(f"round {round_ + 1}/{args.rounds} done", file=sys.stderr)
    httpd.shutdown()
    median = {key: statistics.median(r[key] for r in runs) for key in runs[0]}
    print(f"headless Chromium, {args.rounds} visit(s) (fresh profile each), medians")
    print("  files of the runtime fetched before the first check: "
          f"{median['before first check']:.0f}")
    print(f"  first verdict, cold: {median['cold']:.1f} s "
          f"({100 * median['cold'] / median['figure cold']:.0f}% of the live Fig. 13.3's cold "
          f"start in the same run, {median['figure cold']:.1f} s)")
    print(f"  bytes fetched by the first check: {median['bytes'] / 1e6:.1f} MB")
    print(f"  then a flight's check, scipy loaded on its first need: {median['scipy']:.1f} s, "
          f"{median['bytes scipy'] / 1e6:.1f} MB more")
    print(f"  later verdicts: {median['later']:.0f} ms")
    print(f"  after a reload: {median['reload']:.1f} s")


if __name__ == "__main__":
    main()
