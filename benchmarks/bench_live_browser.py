"""The live figures in headless Chromium, today's path and the one before it, in one run.

``make bench-live-browser`` (after ``make book``): the built book is served twice from
127.0.0.1, as built (new) and with the old live path put back (``live_baseline.py``: the
scripts, manifest and rocketlib of ``LIVE_BASELINE``, old). For each, in a fresh browser
profile (nothing cached), a reader's visit, timed from the click to the live figure:

1. cold: Fig. 13.3 on its page, the first click of the visit;
2. slider moves of Fig. 13.3: arrow keys on every slider, each timed from the key to the
   new image on the page (in the page: a key listener and the image's load event);
3. reload: the same page again, and a click;
4. next page: the page of Figs 13.4 and 13.8, a click on Fig. 13.8 (moves timed too);
5. second figure: a click on Fig. 13.4 on that page (moves timed too);
6. early start: the reader asks for Python to start as each live page opens (live.js keeps
   that in localStorage; the old page has no such choice), opens Fig. 13.3's page again and
   clicks READING seconds later.

Also the bytes the first click had the browser fetch (the server's log, each file once)
and the size of ``_static/live`` (the old one: what its build shipped, from its lists). The
visits alternate old and new (``--rounds``, 2 by
default); the table gives medians. These are measurements, not tests: nothing fails.

Run: ``.venv/bin/python benchmarks/bench_live_browser.py [--rounds N] [--baseline REV]``
"""

from __future__ import annotations

import argparse
import http.server
import json
import os
import statistics
import sys
import tempfile
import threading
import time
from functools import partial
from pathlib import Path

import chromium  # tools/chromium.py: make puts tools/ and book/_ext on PYTHONPATH
import live_baseline  # beside this script, so on the path as Python starts it
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

from rocketlib.widgets import EXPLORERS

ROOT = Path(__file__).resolve().parents[1]
READING = 3  # seconds between a page's load and the click, in the early-start visit
EARLY = "rocketlib-live-early"  # live.js: the reader's choice, in localStorage

HTML = ROOT / "_build" / "html"
PAGES = {"fig-13-3": "book/13_4b_gravity_turn.html",
         "fig-13-4": "book/13_5_restricted_staging.html",
         "fig-13-8": "book/13_5_restricted_staging.html"}
# Times each move from its key to the image it brought (both pages swap the image's src).
TIME_MOVES = """
window.__moves = [];
let keyed = 0;
document.addEventListener("keydown", () => { keyed = performance.now(); }, true);
document.querySelectorAll("figure img").forEach((img) => img.addEventListener("load", () => {
  if (keyed) { window.__moves.push(performance.now() - keyed); keyed = 0; }
}));
"""


class Handler(http.server.SimpleHTTPRequestHandler):
    """Serves a folder, and records the paths asked for."""

    log: list

    def translate_path(self, path):
        self.log.append(path.split("?")[0])
        return super().translate_path(path)

    def log_message(self, *args):
        pass


def serve(folder):
    log = []
    handler = type("Logged", (Handler,), {"log": log})
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                            partial(handler, directory=str(folder)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_port}/", log


def browser():
    driver = chromium.start(window=(1280, 900))
    driver.set_script_timeout(60)
    return driver


def click(driver, figure_id):
    """Click the figure's live button; seconds until its controls are there."""
    button = driver.find_element(By.CSS_SELECTOR, f'[data-figure-id="{figure_id}"]')
    box = button.find_element(By.XPATH, "./ancestor::div[contains(@class,'live-figure')]")
    started = time.perf_counter()
    driver.execute_script("arguments[0].scrollIntoView(); arguments[0].click();", button)
    WebDriverWait(driver, 240, poll_frequency=0.05).until(
        lambda d: box.find_elements(By.CSS_SELECTOR, ".live-controls input")
        or "stopped" in box.text or "could not" in box.text)
    seconds = time.perf_counter() - started
    if not box.find_elements(By.CSS_SELECTOR, ".live-controls input"):
        raise RuntimeError(f"{figure_id} did not start: {box.text}")
    phases = box.get_attribute("data-live-start")  # today's page says where the time went
    if phases:
        print(f"  {figure_id}: {seconds:.1f} s, " + ", ".join(
            f"{k} {v / 1e3:.1f} s" if not isinstance(v, bool) else k
            for k, v in json.loads(phases).items() if v is not False),
            file=sys.stderr)
    return seconds, box


def moves(driver, box):
    """Arrow keys on every slider of the figure; the milliseconds of each, key to image."""
    driver.execute_script("window.__moves = []")
    for slider in box.find_elements(By.CSS_SELECTOR, '.live-controls input[type="range"]'):
        driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", slider)
        for key in [Keys.ARROW_RIGHT] * 3 + [Keys.ARROW_LEFT] * 3:
            before = len(driver.execute_script("return window.__moves"))
            value = slider.get_attribute("value")
            slider.send_keys(key)
            if slider.get_attribute("value") == value:
                driver.execute_script("window.__moves.length = arguments[0]", before)
                continue  # at the end of its range: nothing to redraw
            WebDriverWait(driver, 30, poll_frequency=0.01).until(
                lambda d, n=before: len(d.execute_script("return window.__moves")) > n)
            time.sleep(0.05)
    return driver.execute_script("return window.__moves")


def visit(url, log, root):
    """One reader's visit: the measurements above, in a fresh profile."""
    driver = browser()
    try:
        driver.get(url + PAGES["fig-13-3"])
        driver.execute_script(TIME_MOVES)
        log.clear()
        result = {}
        result["cold"], box = click(driver, "fig-13-3")
        fetched = sorted({p for p in log if "/_static/live/" in p})
        result["bytes"] = sum((root / p.lstrip("/")).stat().st_size for p in fetched)
        result["move 13.3"] = statistics.median(moves(driver, box))
        driver.get(url + PAGES["fig-13-3"])
        result["reload"], _ = click(driver, "fig-13-3")
        driver.get(url + PAGES["fig-13-8"])
        driver.execute_script(TIME_MOVES)
        result["next page"], box = click(driver, "fig-13-8")
        result["move 13.8"] = statistics.median(moves(driver, box))
        result["second figure"], box = click(driver, "fig-13-4")
        result["move 13.4"] = statistics.median(moves(driver, box))
        driver.execute_script(f"localStorage.setItem('{EARLY}', '1')")
        driver.get(url + PAGES["fig-13-3"])
        time.sleep(READING)
        result["early start"], _ = click(driver, "fig-13-3")
        return result
    finally:
        driver.quit()


def size(folder):
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--baseline", default=os.environ.get("LIVE_BASELINE", "9d2e2a1"))
    args = parser.parse_args()
    assert set(PAGES) == set(EXPLORERS), "a live figure without its page here"
    with tempfile.TemporaryDirectory(dir=ROOT / "_build") as tmp:
        old_bytes = live_baseline.build(args.baseline, Path(tmp))["shipped_bytes"]
        old_site = live_baseline.site(HTML, Path(tmp))
        sites = {"old": old_site, "new": HTML}
        servers = {name: serve(folder) for name, folder in sites.items()}
        runs = {name: [] for name in sites}
        for round_ in range(args.rounds):
            for name, (_, url, log) in servers.items():
                runs[name].append(visit(url, log, sites[name]))
                print(f"round {round_ + 1}/{args.rounds}: {name} done", file=sys.stderr)
        for httpd, _, _ in servers.values():
            httpd.shutdown()
        shipped = {"old": old_bytes, "new": size(HTML / "_static" / "live")}
    print(f"headless Chromium, {args.rounds} visit(s) each (fresh profile), medians; "
          f"old = {args.baseline}")
    print(f"{'':34}{'old':>10}{'new':>10}{'new/old':>10}")
    rows = [("click -> live, cold [s]", "cold", 1), ("  reload [s]", "reload", 1),
            ("  next page [s]", "next page", 1), ("  second figure, same page [s]",
                                                  "second figure", 1),
            (f"  early start, click {READING} s in [s]", "early start", 1),
            ("slider -> image, Fig. 13.3 [ms]", "move 13.3", 0),
            ("  Fig. 13.4 [ms]", "move 13.4", 0), ("  Fig. 13.8 [ms]", "move 13.8", 0),
            ("bytes fetched by the click [MB]", "bytes", 1e-6)]
    table = {}
    for label, key, scale in rows:
        old, new = (statistics.median(r[key] for r in runs[name]) for name in ("old", "new"))
        table[key] = {"old": old, "new": new}
        factor = scale or 1
        digits = 0 if scale == 0 else 1
        print(f"{label:34}{old * factor:>10.{digits}f}{new * factor:>10.{digits}f}"
              f"{100 * new / old:>9.0f}%")
    print(f"{'_static/live [MB]':34}{shipped['old'] / 1e6:>10.1f}{shipped['new'] / 1e6:>10.1f}")
    out = ROOT / "_build" / "bench-live-browser.json"
    out.write_text(json.dumps({"runs": runs, "medians": table, "shipped": shipped}, indent=1))


if __name__ == "__main__":
    main()
