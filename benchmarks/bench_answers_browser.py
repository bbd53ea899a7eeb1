"""The exercises' answer boxes in headless Chromium: how long a verdict takes (issue 18).

``make bench-answers-browser`` (after ``make book``): the built book is served from
127.0.0.1 and, in a fresh browser profile (nothing cached) per visit:

1. first verdict, cold: an exercise page, a number typed into a box, *Check*: the seconds
   from the click to the verdict, and the bytes that check had the browser fetch;
2. later verdicts: the same box checked again, each timed from the click to the verdict;
3. reload: the same page again, and a check (Python starts from the browser's cache);
4. for scale, on the same machine in the same run: the click on the live Fig. 13.3 in a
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
EXERCISE = "E13.4.3"  # one part, a number in m


def check(driver, text):
    """Type ``text`` into the box, press Check; seconds until the verdict."""
    box = driver.find_element(By.CSS_SELECTOR, f'form.rl-answers[data-exercise="{EXERCISE}"]')
    field = box.find_element(By.CSS_SELECTOR, f'[data-answer="{EXERCISE}"]')
    field.clear()
    field.send_keys(text)
    before = box.get_attribute("data-check-ms")
    button = box.find_element(By.CSS_SELECTOR, "button[data-check]")
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", button)
    started = time.perf_counter()
    button.click()
    WebDriverWait(driver, 240, poll_frequency=0.01).until(
        lambda d: box.get_attribute("data-check-ms") != before or "could not" in box.text)
    seconds = time.perf_counter() - started
    if box.get_attribute("data-check-ms") == before:
        raise RuntimeError(f"no verdict: {box.text}")
    return seconds


def visit(url, log):
    driver = chromium.start(window=(1280, 900))
    driver.set_script_timeout(60)
    try:
        driver.get(url + PAGE)
        before = sorted({p for p in log if "/_static/live/" in p and not p.endswith(
            ("live.js", "live.css", "answers.js"))})
        log.clear()
        result = {"before first check": len(before), "cold": check(driver, "-1000")}
        fetched = sorted({p for p in log if "/_static/live/" in p})
        result["bytes"] = sum((HTML / p.lstrip("/")).stat().st_size for p in fetched)
        result["later"] = statistics.median(check(driver, str(-900 - i)) * 1e3
                                            for i in range(5))
        driver.get(url + PAGE)
        result["reload"] = check(driver, "-1000")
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
    print(f"  later verdicts: {median['later']:.0f} ms")
    print(f"  after a reload: {median['reload']:.1f} s")
    print(f"  bytes fetched by the first check: {median['bytes'] / 1e6:.1f} MB")


if __name__ == "__main__":
    main()
