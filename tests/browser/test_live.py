"""The live book in headless Chromium: Python (Pyodide) running rocketlib's explorers.

For each live figure (Figs 13.3, 13.4, 13.8) the test opens its page served from
127.0.0.1 under a sub-path (/course/, as a static host would), checks that nothing of
the runtime was requested before the click, clicks the figure's
``[data-live-figure]`` button, waits for its controls, moves one, and asserts that
the image and the readout changed. Every request of the page and of its worker must
go to the book's own server (Chromium's network log covers dedicated workers; the
server's own log is checked too). Timings go to _build/live-timings.json.

``make browser`` runs Fig. 13.3 only (the five-minute ``make test``); ``make
test-live`` (LIVE_ALL=1) runs all three, and in JupyterLite: Run All on every notebook (each
opened from its page's launcher; no error output, the exercises' solutions pass ``check``),
a slider of an explorer there redrawing its figure, and the notice that a copy the reader
saved from an older version of a notebook is not the book's (the copy is kept).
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
from selenium.webdriver.common.action_chains import ActionChains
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


LITE = HTML / "_lite"
LITE_NOTEBOOKS = sorted(p.name for p in (LITE / "files").glob("*.ipynb"))
# JupyterLite's contents in IndexedDB (book/_ext/live/book_version.js reads the same)
STORAGE = f"JupyterLite Storage - {PREFIX}_lite/"
needs_lite = pytest.mark.skipif(
    not (os.environ.get("LIVE_ALL") and (LITE / "notebooks" / "index.html").exists()),
    reason="in make test-live (LIVE_ALL=1), where the book was built with JupyterLite")
RUN_ALL_S = 300  # at most, per notebook: the kernel's start, rocketlib's install, every cell

# get / put / delete / clear the store of saved files; a database that is not there stays so
_FILES = """
const [name, action, key, value, done] = arguments;
const open = indexedDB.open(name);
open.onupgradeneeded = () => open.transaction.abort();
open.onerror = () => done(null);
open.onsuccess = () => {
  const db = open.result;
  if (!db.objectStoreNames.contains("files")) { db.close(); done(null); return; }
  const tx = db.transaction("files", action === "get" ? "readonly" : "readwrite");
  const store = tx.objectStore("files");
  const request = {get: () => store.get(key), put: () => store.put(value, key),
                   delete: () => store.delete(key), clear: () => store.clear()}[action]();
  tx.oncomplete = () => { db.close(); done(request.result === undefined ? null : request.result); };
  tx.onerror = () => { db.close(); done("failed: " + tx.error); };
};
"""


def _files(browser, action, key=None, value=None):
    return browser.execute_async_script(_FILES, STORAGE, action, key, value)


def _menu(browser, menu, item):
    """Choose menu > item from JupyterLite's menu bar, as a reader does."""
    WebDriverWait(browser, 30).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-MenuBar-item")
        if e.text == menu])[0].click()
    WebDriverWait(browser, 10).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-Menu-item")
        if e.text.startswith(item)])[0].click()


def _open_from_its_page(browser, server, name):
    """The page's launcher link, followed: the notebook open in JupyterLite."""
    browser.get(server + f"book/{name.removesuffix('.ipynb')}.html")
    link = browser.find_element(By.CSS_SELECTOR, f'[data-live-notebook="{name}"]')
    assert link.is_displayed(), "the notebook launcher stays hidden: live.js did not run"
    browser.get(link.get_attribute("href"))
    WebDriverWait(browser, 90).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-Cell"))


def _idle(browser):
    return browser.execute_script(
        "const s = document.querySelector('.jp-Notebook-ExecutionIndicator');"
        "return s !== null && s.dataset.status === 'idle' && ![...document.querySelectorAll("
        "'.jp-InputArea-prompt')].some(e => e.textContent.includes('*'))")


def _run_all(browser, name):
    """Run > Run All Cells, then File > Save: the notebook as run, read back from the browser.

    Cells below the first screen join the page only in idle time (JupyterLab's windowing), so
    the verdict comes from the saved notebook: every code cell run, or the error output where
    Run All stopped.
    """
    _menu(browser, "Run", "Run All Cells")
    deadline = time.monotonic() + RUN_ALL_S
    while True:
        left = deadline - time.monotonic()
        try:
            WebDriverWait(browser, max(left, 1), poll_frequency=0.5).until(_idle)
        except TimeoutException:
            pytest.fail(f"{name}: Run All did not finish within {RUN_ALL_S} s")
        _files(browser, "delete", name)
        _menu(browser, "File", "Save Notebook")
        saved = WebDriverWait(browser, 30, poll_frequency=0.2).until(
            lambda d: _files(d, "get", name))["content"]
        code = [c for c in saved["cells"] if c["cell_type"] == "code"]
        errors = [o for c in code for o in c["outputs"] if o["output_type"] == "error"]
        if errors or all(c["execution_count"] for c in code):
            return saved, errors
        if time.monotonic() > deadline:
            pytest.fail(f"{name}: Run All did not finish within {RUN_ALL_S} s")


def _text(value):
    return value if isinstance(value, str) else "".join(value)


def _check_only_the_books_origin(browser, server):
    urls = _requested_urls(browser)
    assert not _outside(urls, server), f"requests outside the book: {_outside(urls, server)}"
    assert all(p.startswith(PREFIX) for p in PrefixHandler.requests), \
        [p for p in PrefixHandler.requests if not p.startswith(PREFIX)]


def _record(key, value):
    timings = json.loads(TIMINGS.read_text()) if TIMINGS.exists() else {}
    timings[key] = value
    TIMINGS.write_text(json.dumps(timings, indent=1, sort_keys=True) + "\n")


@pytest.mark.parametrize("name", LITE_NOTEBOOKS)
@needs_lite
def test_run_all_in_jupyterlite(browser, server, name):
    """Each page's launcher opens its notebook in JupyterLite; Run All runs it with no error."""
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    _open_from_its_page(browser, server, name)
    _files(browser, "clear")  # no saved copy of an earlier test
    started = time.perf_counter()
    saved, errors = _run_all(browser, name)
    elapsed = time.perf_counter() - started
    assert not errors, "\n".join(f"{e['ename']}: {e['evalue']}" for e in errors)
    streams = "\n".join(_text(o.get("text", "")) for c in saved["cells"]
                        if c["cell_type"] == "code" for o in c["outputs"])
    assert "Traceback" not in streams, streams[-2000:]
    if name.startswith("exercises_"):  # the worked solutions' answers pass check()
        verdicts = "\n".join(_text(o.get("data", {}).get("text/markdown", ""))
                             for c in saved["cells"] if c["cell_type"] == "code"
                             for o in c["outputs"])
        assert "Correct" in verdicts, verdicts[-2000:]
    _check_only_the_books_origin(browser, server)
    _record(f"jupyterlite_run_all_s {name}", round(elapsed, 1))


@needs_lite
def test_a_widget_moved_in_jupyterlite_redraws_its_figure(browser, server):
    """Fig. 13.4's explorer in the 13.5 notebook: a slider step gives a new image."""
    name = "13_5_restricted_staging.ipynb"
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    _open_from_its_page(browser, server, name)
    _files(browser, "clear")
    _, errors = _run_all(browser, name)
    assert not errors
    # scroll down through the windowed notebook until the explorer's controls are on the page
    handles = []
    for _ in range(200):
        handles = browser.find_elements(By.CSS_SELECTOR, ".jupyter-widgets .noUi-handle")
        if handles:
            break
        browser.execute_script(
            "document.querySelector('.jp-WindowedPanel-outer').scrollBy(0, 400)")
        time.sleep(0.1)
    assert handles, "the explorer's sliders did not appear"
    explorer = handles[0].find_element(
        By.XPATH, "ancestor::div[contains(@class, 'widget-vbox')][last()]")
    slider = explorer.find_elements(By.CSS_SELECTOR, ".noUi-handle")[-1]  # the point read off
    track = slider.find_element(By.XPATH, "ancestor::div[contains(@class, 'noUi-base')]")
    image = explorer.find_element(By.CSS_SELECTOR, "img")
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'})", track)
    value, before = slider.get_attribute("aria-valuenow"), image.get_attribute("src")
    moved = time.perf_counter()
    # a click on the slider's track, a quarter of its length right of its middle
    ActionChains(browser).move_to_element_with_offset(
        track, track.size["width"] // 4, 0).click().perform()
    WebDriverWait(browser, 60, poll_frequency=0.1).until(
        lambda d: image.get_attribute("src") != before)
    assert slider.get_attribute("aria-valuenow") != value
    _record("jupyterlite_slider_to_new_image_s", round(time.perf_counter() - moved, 2))
    _check_only_the_books_origin(browser, server)


def _title_cell(browser):
    """The text of the notebook's first markdown cell, once it is rendered on the page."""
    return WebDriverWait(browser, 60, poll_frequency=0.2).until(lambda d: next(
        (e.text for e in d.find_elements(By.CSS_SELECTOR, ".jp-MarkdownCell .jp-RenderedMarkdown")
         if "Exercises for 13.3" in e.text), None))


@needs_lite
def test_a_saved_copy_of_an_older_version_is_announced_and_kept(browser, server):
    """A copy saved from an older version of the book: JupyterLite says so, offers the book's."""
    name = "exercises_13_3.ipynb"
    mark = "My own note on this page."
    versions = json.loads((LITE / "book-versions.json").read_text())
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    _open_from_its_page(browser, server, name)
    _files(browser, "clear")
    _menu(browser, "File", "Save Notebook")
    saved = WebDriverWait(browser, 30, poll_frequency=0.2).until(lambda d: _files(d, "get", name))
    # JupyterLab's save keeps the served notebook's version
    assert saved["content"]["metadata"]["book_version"] == versions[name]

    def notice(d):
        return d.find_elements(By.CSS_SELECTOR, ".book-version-notice")

    browser.refresh()
    WebDriverWait(browser, 90).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-Cell"))
    time.sleep(3)  # the check runs once, at load
    assert not notice(browser), "a copy of the book's own version was announced as older"

    # the same copy, edited by its reader and saved when the book had another version
    saved["content"]["metadata"]["book_version"] = "0" * 16
    first = next(c for c in saved["content"]["cells"] if c["cell_type"] == "markdown")
    first["source"] = mark + "\n\n" + _text(first["source"])
    _files(browser, "put", name, saved)
    browser.refresh()
    box = WebDriverWait(browser, 60).until(notice)[0]
    assert "newer version" in box.text
    assert mark in _title_cell(browser), "the page does not show the reader's copy"
    box.find_element(By.CSS_SELECTOR, "[data-book-version=open]").click()
    # the page reloads on the book's version; the reader's copy is kept beside it
    copy = name.replace(".ipynb", " (your copy).ipynb")
    kept = WebDriverWait(browser, 30, poll_frequency=0.2).until(lambda d: _files(d, "get", copy))
    assert mark in json.dumps(kept["content"])
    WebDriverWait(browser, 90).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-Cell"))
    time.sleep(3)
    assert not notice(browser)
    assert mark not in _title_cell(browser), "the page still shows the reader's copy"
    browser.get(server + "_lite/tree/index.html")
    WebDriverWait(browser, 60).until(lambda d: copy in d.find_element(By.TAG_NAME, "body").text)
    _check_only_the_books_origin(browser, server)
    _files(browser, "clear")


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
