"""The live book in headless Chromium: Python (Pyodide) running rocketlib's explorers.

For each live figure (Figs 13.3, 13.4, 13.8) the test opens its page served from
127.0.0.1 under a sub-path (/course/, as a static host would), checks that nothing of
the runtime was requested before the click, clicks the figure's
``[data-live-figure]`` button, waits for its controls, moves one, and asserts that
the image and the readout changed. Every request of the page and of its worker must
go to the book's own server (Chromium's network log covers dedicated workers; the
server's own log is checked too). Timings go to _build/live-timings.json.

``make browser`` runs Fig. 13.3 only (the five-minute ``make test``); ``make
test-live`` runs all three and the JupyterLite notebook (LIVE_ALL=1).
"""

import http.server
import json
import os
import threading
import time
from functools import partial
from pathlib import Path

import pytest
from selenium import webdriver
from selenium.common.exceptions import TimeoutException
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
TIMINGS = ROOT / "_build" / "live-timings.json"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
CHROMEDRIVER = Path(os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver"))
PREFIX = "/course/"
LIVE = HTML / "_static" / "live" / "manifest.json"
FIGURES = {
    "13.3": "book/13_4_rocket_performance.html",
    "13.4": "book/13_5_restricted_staging.html",
    "13.8": "book/13_5_restricted_staging.html",
}
CHOSEN = list(FIGURES) if os.environ.get("LIVE_ALL") else ["13.3"]

pytestmark = [
    pytest.mark.skipif(not (CHROMIUM.exists() and CHROMEDRIVER.exists()),
                       reason="live test skipped: chromium and chromedriver not installed"),
    pytest.mark.skipif(not LIVE.exists(),
                       reason="live test skipped: the book was built without the live runtime"),
]


class PrefixHandler(http.server.SimpleHTTPRequestHandler):
    """Serves the book under PREFIX only, and records every path asked for."""

    requests: list = []

    def translate_path(self, path):
        self.requests.append(path)
        if not path.startswith(PREFIX):
            return str(HTML / "__not_under_the_prefix__")
        return super().translate_path("/" + path[len(PREFIX):])

    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server():
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                            partial(PrefixHandler, directory=str(HTML)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{httpd.server_port}{PREFIX}"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1280,900"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"performance": "ALL", "browser": "ALL"})
    driver = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=options)
    driver.set_script_timeout(120)
    yield driver
    driver.quit()


def _requested_urls(driver):
    urls = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    return urls


def _outside(urls, server):
    return [u for u in urls if not u.startswith(server.split(PREFIX)[0])
            and not u.startswith(("data:", "blob:", "about:"))]


@pytest.mark.parametrize("number", CHOSEN)
def test_live_figure(browser, server, number):
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    browser.get(server + FIGURES[number])
    button = browser.find_element(By.CSS_SELECTOR, f'[data-live-figure="{number}"]')
    assert button.is_displayed(), "the live button stays hidden: live.js did not run"
    before = _requested_urls(browser)
    assert not [u for u in before if "/_static/live/" in u and not u.split("?")[0].endswith(
        ("live.js", "live.css"))], "runtime files were requested before the click"
    figure = browser.find_element(By.ID, button.get_attribute("data-figure-id"))
    image = figure.find_element(By.TAG_NAME, "img")
    static_src = image.get_attribute("src")

    clicked = time.perf_counter()
    browser.execute_script("arguments[0].scrollIntoView(); arguments[0].click();", button)
    box = button.find_element(By.XPATH, "./ancestor::div[contains(@class,'live-figure')]")
    WebDriverWait(browser, 90, poll_frequency=0.1).until(
        lambda d: box.find_elements(By.CSS_SELECTOR, ".live-controls input, .live-controls select")
        or "stopped" in box.text or "could not" in box.text)
    ready_s = time.perf_counter() - clicked
    assert box.find_elements(By.CSS_SELECTOR, ".live-controls"), box.text
    assert image.get_attribute("src") != static_src and image.get_attribute("data-live-frame")
    readout = box.find_element(By.CSS_SELECTOR, ".live-readout").text

    # Move the last slider from the keyboard, a few steps: a setting that changes the results
    # the readout states (drag coefficient; the chosen point of Figs 13.4 and 13.8).
    control = box.find_elements(By.CSS_SELECTOR, '.live-controls input[type="range"]')[-1]
    frames, readouts = [], []
    for key in [Keys.ARROW_LEFT] * 3 + [Keys.ARROW_RIGHT] * 6:
        frame = int(image.get_attribute("data-live-frame"))
        value = control.get_attribute("value")
        moved = time.perf_counter()
        control.send_keys(key)
        if control.get_attribute("value") == value:
            continue  # at the end of its range: nothing to redraw
        WebDriverWait(browser, 30, poll_frequency=0.01).until(
            lambda d, f=frame: int(image.get_attribute("data-live-frame")) > f)
        frames.append((time.perf_counter() - moved) * 1e3)
        readouts.append(box.find_element(By.CSS_SELECTOR, ".live-readout").text)
    assert len(frames) >= 3, "the slider did not move"
    assert any(r != readout for r in readouts), "the readout did not change after the moves"

    urls = _requested_urls(browser)
    assert not _outside(urls, server), f"requests outside the book: {_outside(urls, server)}"
    assert all(p.startswith(PREFIX) for p in PrefixHandler.requests), \
        [p for p in PrefixHandler.requests if not p.startswith(PREFIX)]
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors, errors

    timings = json.loads(TIMINGS.read_text()) if TIMINGS.exists() else {}
    frames.sort()
    timings[number] = {
        "click_to_live_s": round(ready_s, 2),
        "page_ready_ms": int(box.get_attribute("data-live-ready-ms")),
        "move_to_new_image_ms_median": round(frames[len(frames) // 2]),
        "python_redraw_ms_last": int(box.get_attribute("data-live-last-ms")),
    }
    TIMINGS.write_text(json.dumps(timings, indent=1) + "\n")


@pytest.mark.skipif(not (HTML / "_lite" / "notebooks" / "index.html").exists(),
                    reason="JupyterLite was not built")
@pytest.mark.skipif(not os.environ.get("LIVE_ALL"), reason="in make test-live (LIVE_ALL=1)")
def test_exercises_notebook_runs_in_jupyterlite(browser, server):
    """An exercises page's launcher opens its notebook in JupyterLite; Run All checks answers."""
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    browser.get(server + "book/exercises_13_3.html")
    link = browser.find_element(By.CSS_SELECTOR, "[data-live-notebook]")
    assert link.is_displayed(), "the notebook launcher stays hidden: live.js did not run"
    started = time.perf_counter()
    browser.get(link.get_attribute("href"))
    # Run -> Run All Cells, as a reader would; the cells wait for the kernel to start.
    WebDriverWait(browser, 90).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-Cell"))
    menu = WebDriverWait(browser, 30).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-MenuBar-item") if e.text == "Run"])
    menu[0].click()
    item = WebDriverWait(browser, 10).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-Menu-item")
        if e.text.startswith("Run All Cells")])
    item[0].click()
    # The notebook opens with the book's own outputs (a "Correct" among them), so wait
    # until this kernel has run every code cell: the last of its n code cells shows [n]
    # (a fresh kernel counts from 1), those on screen before it [n-k]..[n-1], none [*].
    notebook = json.loads((HTML / "_lite" / "files" / "exercises_13_3.ipynb").read_text())
    n = sum(c["cell_type"] == "code" for c in notebook["cells"])

    def prompts(d):
        return [e.text.strip() for e in d.find_elements(
            By.CSS_SELECTOR, ".jp-CodeCell .jp-InputArea-prompt")]

    def all_run(d):
        seen = prompts(d)
        return bool(seen) and seen == [f"[{i}]:" for i in range(n - len(seen) + 1, n + 1)]

    try:
        WebDriverWait(browser, 240, poll_frequency=0.5).until(all_run)
    except TimeoutException:
        pytest.fail(f"Run All did not finish: prompts {prompts(browser)}")
    elapsed = time.perf_counter() - started
    outputs = browser.find_elements(By.CSS_SELECTOR, ".jp-OutputArea-output")
    text = "\n".join(e.text for e in outputs)
    assert "Correct" in text, text[-2000:]
    assert "Traceback" not in text and "Error:" not in text, text[-2000:]
    urls = _requested_urls(browser)
    assert not _outside(urls, server), f"requests outside the book: {_outside(urls, server)}"
    assert all(p.startswith(PREFIX) for p in PrefixHandler.requests)
    timings = json.loads(TIMINGS.read_text()) if TIMINGS.exists() else {}
    timings["jupyterlite_run_all_to_verdict_s"] = round(elapsed, 1)
    TIMINGS.write_text(json.dumps(timings, indent=1) + "\n")


def test_opened_as_a_file_the_live_button_says_it_needs_a_server(browser):
    """From file:// the page still reads, and a click explains instead of failing."""
    browser.get((HTML / FIGURES["13.3"]).as_uri())
    button = browser.find_element(By.CSS_SELECTOR, '[data-live-figure="13.3"]')
    assert button.is_displayed()
    browser.execute_script("arguments[0].scrollIntoView(); arguments[0].click();", button)
    box = button.find_element(By.XPATH, "./ancestor::div[contains(@class,'live-figure')]")
    WebDriverWait(browser, 10).until(lambda d: "web server" in box.text or "HTTP" in box.text)
    assert "make serve" in box.text
    assert not box.find_elements(By.CSS_SELECTOR, ".live-controls")
