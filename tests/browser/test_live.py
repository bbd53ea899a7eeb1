"""The live book in headless Chromium: Python (Pyodide) running rocketlib's explorers.

For each live figure (Figs 13.3, 13.4, 13.8: rocketlib.widgets.EXPLORERS) the test opens
its page served from 127.0.0.1 under a sub-path (/course/, as a static host would), checks
that nothing of the runtime was requested before the click, clicks the figure's
``[data-live-figure]`` button, waits for its controls, moves one, and asserts that the
image and the readout changed. Every request of the page and of its worker must go to the
book's own server (Chromium's network log covers dedicated workers; the server's own log
is checked too). Timings go to _build/live-timings.json; the budgets are measured by
``make bench-live-browser``, not here.

What the page shows must be true: the pitchover box and its tilt slider agree everywhere;
a bad entry is refused with its reason and the last good value kept; the points read off
stay on the figure; the text alternative describes the figure as drawn; one Python serves
every figure of a page; a reload starts from the browser's Cache Storage; the start can be
cancelled; on a wide screen the figure stays in view while its controls move, on a phone
it is drawn in one column.

``make browser`` (the five-minute ``make test``) starts Fig. 13.3 once, moves a slider and
checks the page's requests; ``make test-live`` (LIVE_ALL=1) runs all of them, its controls'
refusals and text alternatives too, and in JupyterLite: Run All on every notebook (each
opened from its page's launcher; no error output, the exercises' solutions pass ``check``),
a slider of an explorer there redrawing its figure, and the notice that a copy the reader
saved from an older version of a notebook is not the book's (the copy is kept). It also runs
the exercises' answer boxes from a student's id to the grader: their numbers, verdicts right
and wrong, what a check loads, a reload, and the downloaded file graded by
``python -m rocketlib.grade``.
"""

import contextlib
import http.server
import json
import os
import re
import threading
import time
from functools import partial
from pathlib import Path

import chromium  # tools/chromium.py
import lite_driver  # tools/lite_driver.py
import pytest
from live import lite  # book/_ext/live/lite.py: the autosave interval
from selenium.common.exceptions import WebDriverException
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.expected_conditions import staleness_of
from selenium.webdriver.support.ui import Select, WebDriverWait

from rocketlib import G0, simulate_gravity_turn, sounding_rocket
from rocketlib.examples import EXAMPLE_13_2
from rocketlib.widgets import EXPLORERS

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
TIMINGS = ROOT / "_build" / "live-timings.json"
SCREENSHOTS = ROOT / "_build" / "screenshots" / "live"
PREFIX = "/course/"
LIVE = HTML / "_static" / "live" / "manifest.json"
AXE = ROOT / ".cache" / "npm" / "node_modules" / "axe-core" / "axe.min.js"  # make browser
# axe-core on the live figures' boxes only (the pages themselves: tests/browser/test_browser.py)
RUN_AXE = """
const done = arguments[arguments.length - 1];
axe.run({include: [...document.querySelectorAll('.live-figure, .live-cell, .live-cell-editing,'
                                                + ' .live-cell-output')]},
        {resultTypes: ['violations'], preload: false})
  .then((r) => done(r.violations.filter((v) => ['serious', 'critical'].includes(v.impact))
    .map((v) => ({id: v.id, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5)}))),
        (error) => done([{id: 'axe failed', nodes: [String(error)]}]));
"""
PAGES = {"13.3": "book/13_4b_gravity_turn.html", "13.4": "book/13_5_restricted_staging.html",
         "13.8": "book/13_5_restricted_staging.html"}
EXAMPLE_13_2_PAGE = "book/13_4_rocket_performance.html"  # Section 13.4's first page
NUMBERS = {live.number: figure_id for figure_id, live in EXPLORERS.items()}
ALL = bool(os.environ.get("LIVE_ALL"))
CHOSEN = list(NUMBERS) if ALL else ["13.3"]
needs_all = pytest.mark.skipif(not ALL, reason="in make test-live (LIVE_ALL=1)")

pytestmark = [
    pytest.mark.skipif(not chromium.installed(),
                       reason="live test skipped: chromium and chromedriver not installed"),
    pytest.mark.skipif(not LIVE.exists(),
                       reason="live test skipped: the book was built without the live runtime"),
]


class PrefixHandler(http.server.SimpleHTTPRequestHandler):
    """Serves the book under PREFIX only, and records every path asked for, and every reply."""

    requests: list = []
    replies: list = []  # (path, status)

    def send_response(self, code, message=None):
        self.replies.append((self.path.split("?")[0], code))
        super().send_response(code, message)

    def translate_path(self, path):
        self.requests.append(path)
        if not path.startswith(PREFIX):
            return str(HTML / "__not_under_the_prefix__")
        return super().translate_path("/" + path[len(PREFIX):])

    def log_message(self, *args):
        pass


class OtherTypeHandler(PrefixHandler):
    """Serves .wasm as application/octet-stream, as a host that does not know the type."""

    extensions_map = {**PrefixHandler.extensions_map, ".wasm": "application/octet-stream"}


class PagesHandler(PrefixHandler):
    """Says how long a reply stays fresh, as GitHub Pages does (ten minutes)."""

    def end_headers(self):
        self.send_header("Cache-Control", "max-age=600")
        super().end_headers()


@contextlib.contextmanager
def _serving(handler=PrefixHandler):
    """The book served under PREFIX by ``handler``, on a port of its own; its URL."""
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                            partial(handler, directory=str(HTML)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{httpd.server_port}{PREFIX}"
    finally:
        httpd.shutdown()
        httpd.server_close()


@pytest.fixture(scope="module")
def server():
    with _serving() as url:
        yield url


def _requested_urls(driver):
    urls = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    return urls


def _outside(urls, server):
    # chrome://: the browser's own pages (a fresh profile's new tab, loaded as it starts),
    # served from inside Chromium, never from the network
    return [u for u in urls if not u.startswith(server.split(PREFIX)[0])
            and not u.startswith(("data:", "blob:", "about:", "chrome://"))]


class Live:
    """A live figure on the page open in the browser: its box, its image and its controls."""

    def __init__(self, browser, number):
        self.browser = browser
        self.number = number
        self.button = browser.find_element(By.CSS_SELECTOR, f'[data-live-figure="{number}"]')
        self.box = self.button.find_element(
            By.XPATH, "./ancestor::div[contains(@class,'live-figure')]")
        self.figure = browser.find_element(By.ID, NUMBERS[number])
        self.image = self.figure.find_element(By.TAG_NAME, "img")

    def start(self, timeout=90):
        """Click the button and wait for the controls; the seconds it took."""
        clicked = time.perf_counter()
        self.browser.execute_script("arguments[0].scrollIntoView(); arguments[0].click();",
                                    self.button)
        WebDriverWait(self.browser, timeout, poll_frequency=0.1).until(
            lambda d: self.box.find_elements(By.CSS_SELECTOR, ".live-controls input")
            or "stopped" in self.box.text or "could not" in self.box.text)
        assert self.box.find_elements(By.CSS_SELECTOR, ".live-controls"), self.box.text
        return time.perf_counter() - clicked

    def frame(self):
        return int(self.image.get_attribute("data-live-frame") or 0)

    def control(self, name):
        return self.box.find_element(By.CSS_SELECTOR, f'.live-controls [name="{name}"]')

    def readout(self):
        return self.box.find_element(By.CSS_SELECTOR, ".live-readout").text

    def message(self):
        return self.box.find_element(By.CSS_SELECTOR, ".live-message").text

    def after(self, action):
        """Do ``action`` and wait for the next frame from Python; the milliseconds it took."""
        frame, started = self.frame(), time.perf_counter()
        action()
        WebDriverWait(self.browser, 30, poll_frequency=0.01).until(
            lambda d: self.frame() > frame)
        return (time.perf_counter() - started) * 1e3

    def key(self, name, key):
        element = self.control(name)
        return self.after(lambda: element.send_keys(key))

    def type(self, name, text):
        """Type ``text`` into the number box ``name`` and press Enter."""
        box = self.control(name)
        box.send_keys(Keys.CONTROL, "a")
        return self.after(lambda: box.send_keys(Keys.BACKSPACE, text, Keys.ENTER) if text
                          else box.send_keys(Keys.BACKSPACE, Keys.ENTER))


def _open(browser, server, number):
    """Load the page of Fig. ``number`` afresh; its Live, before any click."""
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    PrefixHandler.replies.clear()
    browser.get(server + PAGES[number])
    live = Live(browser, number)
    assert live.button.is_displayed(), "the live button stays hidden: live.js did not run"
    return live


def _runtime_requests(urls):
    return [u for u in urls if "/_static/live/" in u
            and not u.split("?")[0].endswith(("live.js", "live.css", "answers.js"))]


def _only_the_book(browser, server):
    urls = _requested_urls(browser)
    assert not _outside(urls, server), f"requests outside the book: {_outside(urls, server)}"
    assert all(p.startswith(PREFIX) for p in PrefixHandler.requests), \
        [p for p in PrefixHandler.requests if not p.startswith(PREFIX)]
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors, errors
    return urls


def _record(key, value):
    timings = json.loads(TIMINGS.read_text()) if TIMINGS.exists() else {}
    timings[key] = value
    TIMINGS.write_text(json.dumps(timings, indent=1, sort_keys=True) + "\n")


@pytest.mark.parametrize("number", CHOSEN)
def test_live_figure(browser, server, number):
    live = _open(browser, server, number)
    assert not _runtime_requests(_requested_urls(browser)), "runtime requested before the click"
    static_src = live.image.get_attribute("src")
    ready_s = live.start()
    assert live.image.get_attribute("src") != static_src and live.frame() >= 1
    readout = live.readout()
    for row in live.box.find_elements(By.CSS_SELECTOR, ".live-control"):  # every one labelled
        field = row.find_element(By.CSS_SELECTOR, "input, fieldset")
        name = (field.get_attribute("aria-label") or browser.execute_script(
            "const e = arguments[0]; return e.labels && e.labels.length ? e.labels[0].textContent"
            " : (e.querySelector('legend') || {}).textContent;", field))
        assert name and len(name.strip()) >= 3
    # Move the last slider from the keyboard, a few steps: a setting that changes the results
    # the readout states (drag coefficient; the point read off in Figs 13.4 and 13.8).
    slider = live.box.find_elements(By.CSS_SELECTOR, '.live-controls input[type="range"]')[-1]
    name = slider.get_attribute("name")
    frames, readouts = [], []
    for key in [Keys.ARROW_LEFT] * 3 + [Keys.ARROW_RIGHT] * 6:
        value = slider.get_attribute("value")
        if value == slider.get_attribute("min" if key == Keys.ARROW_LEFT else "max"):
            continue  # at the end of its range: nothing to redraw
        frames.append(live.key(name, key))
        readouts.append(live.readout())
    assert len(frames) >= 3, "the slider did not move"
    assert any(r != readout for r in readouts), "the readout did not change after the moves"
    _only_the_book(browser, server)
    frames.sort()
    _record(number, {"click_to_live_s": round(ready_s, 2),
                     "move_to_new_image_ms_median_with_webdriver": round(frames[len(frames) // 2]),
                     "move_to_new_image_ms_last_in_page":
                         int(live.box.get_attribute("data-live-move-ms"))})


@needs_all
def test_fig_13_3_controls_tell_the_truth(browser, server):
    live = _open(browser, server, "13.3")
    live.start()
    # It starts at the chapter's values: the ascent of Example 13.3's gamma_0 = 89.85 deg
    # (it used to drift to 89.850376 deg), the vehicle as the registry sets it up.
    turn = EXPLORERS["fig-13-3"]
    c, m0 = {control.name: control.value for control in turn.controls}, turn.fixed["m0"]
    r = simulate_gravity_turn(
        m0=m0, thrust=c["thrust_to_weight"] * m0 * G0, isp=c["isp"], mass_ratio=c["mass_ratio"],
        diameter=c["diameter"], drag_coefficient=c["drag_coefficient"],
        pitchover_altitude=c["pitchover_altitude"], pitchover_angle_deg=89.85)
    assert f"γ = {r.burnout_gamma_deg:.2f}°" in live.readout()
    assert f"h = {r.burnout_altitude / 1e3:.1f} km" in live.readout()
    angle, tilt = live.control("pitchover_angle_deg"), live.control("pitchover_tilt_deg")
    assert angle.get_attribute("value") == "89.85"
    # The box and the tilt slider agree over the whole range (the tilt used to stop at
    # 1.905 deg, and its next arrow key set gamma_0 = 88.07 deg).
    live.type("pitchover_angle_deg", "85")
    assert tilt.get_attribute("aria-valuetext") == "5 deg"
    live.key("pitchover_tilt_deg", Keys.ARROW_RIGHT)
    assert float(angle.get_attribute("value")) == pytest.approx(84.94, abs=0.01)
    live.type("pitchover_angle_deg", "89.85")
    before = live.readout()
    # A bad entry is refused with its reason; the last good value is kept and shown.
    for typed, reason in (("89,85", "write the decimal point as '.'"), ("", "enter a number"),
                          ("abc", "is not a number"), ("-5", "-5 is outside 10 to 90 deg")):
        live.type("pitchover_angle_deg", typed)
        assert reason in live.message() and "kept 89.85 deg" in live.message(), typed
        assert angle.get_attribute("aria-invalid") is not None
        assert angle.get_attribute("value") == "89.85" and live.readout() == before
    live.type("pitchover_angle_deg", "89.8")
    assert live.message() == "" and angle.get_attribute("aria-invalid") is None
    # The text alternative describes the figure drawn, its parts kept apart.
    alt = live.image.get_attribute("alt")
    assert alt.startswith("Fig. 13.3, the gravity turn") and "km; max q:" in alt
    # At impact: no "-0.00 km", and the text alternative says that it falls back.
    live.key("thrust_to_weight", Keys.ARROW_LEFT)  # 1.35: falls back (Section 13.4)
    live.type("pitchover_angle_deg", "85")
    for _ in range(3):
        live.key("thrust_to_weight", Keys.ARROW_LEFT)  # 1.20
    assert "falls back" in live.readout() and not re.search(r"-0\.0+\b", live.readout())
    alt = live.image.get_attribute("alt")
    assert "falls back: impact at t =" in alt and "burnout" not in alt
    _only_the_book(browser, server)


@needs_all
def test_figs_13_4_and_13_8_share_one_python_and_read_off_on_the_axis(browser, server):
    fig_13_8 = _open(browser, server, "13.8")
    fig_13_8.start()
    fig_13_4 = Live(browser, "13.4")
    fig_13_4.start()
    assert fig_13_4.box.get_attribute("data-live-warm") == "1"  # no second Python
    urls = _only_the_book(browser, server)
    assert sum(u.endswith("/worker.js") for u in urls) == 1
    # Fig. 13.8: the point read off is never beyond the largest N drawn (N = 1 and a
    # read-off at 20 stages used to show one point and a readout of 20 stages).
    stages, largest = fig_13_8.control("stages"), fig_13_8.control("max_stages")
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'})", largest)
    while int(largest.get_attribute("value")) > 1:
        fig_13_8.key("max_stages", Keys.ARROW_LEFT)
    assert stages.get_attribute("max") == "1" and stages.get_attribute("value") == "1"
    assert fig_13_8.readout().startswith("1 stage:")
    # Fig. 13.4: the payload ratio read off stays on the axis.
    point, axis = fig_13_4.control("payload_ratio"), fig_13_4.control("max_payload_ratio")
    for _ in range(5):
        fig_13_4.key("max_payload_ratio", Keys.ARROW_LEFT)  # 0.50 -> 0.25
    assert float(point.get_attribute("max")) == pytest.approx(0.25)
    assert float(point.get_attribute("value")) <= float(axis.get_attribute("value"))
    fig_13_4.key("payload_ratio", Keys.END)
    assert float(point.get_attribute("value")) == pytest.approx(0.25)
    # a structural ratio is a checkbox; none chosen says so
    for box in fig_13_4.box.find_elements(By.CSS_SELECTOR, 'input[type="checkbox"]:checked'):
        browser.execute_script("arguments[0].scrollIntoView({block: 'end'})", box)
        fig_13_4.after(box.click)
    assert "Choose at least one structural ratio." in fig_13_4.readout()
    if AXE.exists():  # both figures live: their controls, readouts and messages
        browser.execute_script(AXE.read_text())
        assert browser.execute_async_script(RUN_AXE) == []


KEPT = """
const [damage, done] = [arguments[0], arguments[arguments.length - 1]];
(async () => {
  const found = [];
  for (const name of (await caches.keys()).filter((n) => n.startsWith("rocketlib-live-"))) {
    const cache = await caches.open(name);
    for (const request of await cache.keys()) {
      if (!/\\/unpacked-[0-9a-f]+\\.bin$/.test(request.url)) continue;
      found.push(request.url);
      if (damage) { // one byte of a file changed, the sha256 noted with it left as it was
        const kept = await cache.match(request);
        const bytes = new Uint8Array(await kept.arrayBuffer());
        bytes[bytes.length - 1] ^= 1;
        await cache.put(request, new Response(bytes, { headers: kept.headers }));
      }
    }
  }
  return found;
})().then(done, (error) => done(String(error)));
"""


def _kept(browser, damage=False):
    """The packages kept as unpacked (worker.js), once there: their URLs in Cache Storage."""
    return WebDriverWait(browser, 30, poll_frequency=0.2).until(
        lambda d: d.execute_async_script(KEPT, damage))


def _started_from_the_kept_packages(live):
    return json.loads(live.box.get_attribute("data-live-start"))["kept"]


@needs_all
def test_a_reload_starts_from_the_cache_and_the_start_can_be_cancelled(browser, server):
    live = _open(browser, server, "13.3")
    live.start()
    keys = browser.execute_async_script(
        "caches.keys().then(arguments[arguments.length - 1])")
    assert [k for k in keys if k.startswith("rocketlib-live-")], keys
    assert _kept(browser)  # the packages as unpacked, kept once the figure is drawn
    # The reload asks the network for the manifest only: the rest comes from Cache Storage,
    # and the runtime's WebAssembly from the HTTP cache (where Chromium keeps its compiled
    # code), the server at most saying it has not changed (304, no body).
    live = _open(browser, server, "13.3")
    live.start()
    fetched = _runtime_requests(_only_the_book(browser, server))
    assert [u for u in fetched if not u.endswith(("worker.js", "manifest.json",
                                                  "pyodide.asm.wasm"))] == [], fetched
    sent = [(p, code) for p, code in PrefixHandler.replies if p.endswith("pyodide.asm.wasm")]
    assert all(code == 304 for _, code in sent), sent
    assert _started_from_the_kept_packages(live)  # written as they were, nothing unzipped
    # Cancel during the start: the book's figure comes back and no Python keeps loading.
    live = _open(browser, server, "13.3")
    static_src = live.image.get_attribute("src")
    browser.execute_script("arguments[0].click()", live.button)
    cancel = WebDriverWait(browser, 10).until(lambda d: live.box.find_element(
        By.CSS_SELECTOR, ".live-progress button"))
    assert live.box.find_element(By.CSS_SELECTOR, ".live-progress progress").is_displayed()
    cancel.click()
    assert "Cancelled" in live.box.find_element(By.CSS_SELECTOR, ".live-status").text
    assert live.image.get_attribute("src") == static_src and live.button.is_enabled()
    assert not live.box.find_elements(By.CSS_SELECTOR, ".live-controls")


@needs_all
def test_with_the_server_gone_a_loaded_page_starts_from_what_the_browser_kept(browser):
    """Offline: the manifest, the packages and the runtime's WebAssembly from Cache Storage.

    The page and its worker's script stay with the browser as long as the host says they are
    fresh: without a Cache-Control the browser guesses from their age, and a book built a
    minute before would have to ask the host again for the worker's script.
    """
    with _serving(PagesHandler) as own:
        _open(browser, own, "13.3").start()  # a first start keeps the files
        live = _open(browser, own, "13.3")
    browser.execute_cdp_cmd("Network.clearBrowserCache", {})  # no HTTP cache to fall back on
    live.start()  # asserts the controls are there
    live.key("thrust_to_weight", Keys.ARROW_RIGHT)  # and Python draws a move


@needs_all
def test_packages_kept_as_unpacked_are_used_only_while_their_bytes_are_the_ones_kept(browser):
    """A damaged copy is dropped: the packages come from their checked files, and are kept anew."""
    with _serving() as own:  # an origin of its own: nothing kept yet
        live = _open(browser, own, "13.3")
        live.start()
        assert not _started_from_the_kept_packages(live)
        kept = _kept(browser, damage=True)
        live = _open(browser, own, "13.3")
        live.start()
        assert not _started_from_the_kept_packages(live)
        live.key("thrust_to_weight", Keys.ARROW_RIGHT)
        assert _kept(browser) == kept  # made again from the package files
        live = _open(browser, own, "13.3")
        live.start()
        assert _started_from_the_kept_packages(live)
        _only_the_book(browser, own)


def _python_started(browser):
    return browser.execute_script("return document.documentElement.dataset.livePython")


@needs_all
def test_a_reader_who_asks_has_python_started_as_each_live_page_opens(browser):
    with _serving() as own:  # an origin of its own: its own localStorage
        live = _open(browser, own, "13.3")
        live.start()
        tick = live.box.find_element(By.CSS_SELECTOR, ".live-early input")
        assert not tick.is_selected()  # off unless asked for
        tick.click()
        live = _open(browser, own, "13.3")  # Python starts with no click
        WebDriverWait(browser, 60, poll_frequency=0.2).until(lambda d: _python_started(d))
        assert _runtime_requests(_requested_urls(browser))
        live.start()
        assert json.loads(live.box.get_attribute("data-live-start"))["warm"]
        live.key("thrust_to_weight", Keys.ARROW_RIGHT)
        browser.get(own + ANSWERS_PAGE)  # a page of answer boxes only: it starts too
        WebDriverWait(browser, 60, poll_frequency=0.2).until(lambda d: _python_started(d))
        live = _open(browser, own, "13.3")
        live.start()
        tick = live.box.find_element(By.CSS_SELECTOR, ".live-early input")
        assert tick.is_selected()
        tick.click()  # and off again: nothing of the runtime before the next click
        live = _open(browser, own, "13.4")  # the next page
        time.sleep(2)
        assert not _runtime_requests(_requested_urls(browser)) and not _python_started(browser)
        _only_the_book(browser, own)


@needs_all
def test_a_host_that_serves_wasm_under_another_type_still_starts_with_no_error(browser):
    with _serving(OtherTypeHandler) as own:
        browser.get_log("browser")
        live = _open(browser, own, "13.3")
        live.start()
        live.key("thrust_to_weight", Keys.ARROW_RIGHT)
        _only_the_book(browser, own)  # and no error in the console (the worker's included)
        wasm = [p for p in PrefixHandler.requests if p.endswith("pyodide.asm.wasm")]
        assert len(wasm) == 1, wasm  # fetched once, not again after a failed streaming compile


def _in_view(browser, element):
    return browser.execute_script(
        "const r = arguments[0].getBoundingClientRect();"
        "return r.top >= -1 && r.bottom <= window.innerHeight + 1;", element)


@needs_all
@pytest.mark.parametrize("size", [(1280, 900), (390, 844)])
def test_live_figures_fit_the_screen(browser, server, size):
    width, height = size
    browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", {
        "width": width, "height": height, "deviceScaleFactor": 1, "mobile": width < 600})
    try:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        for number in ("13.3", "13.8"):
            live = _open(browser, server, number)
            live.start()
            last = live.box.find_elements(By.CSS_SELECTOR, ".live-control")[-1]
            browser.execute_script("arguments[0].scrollIntoView({block: 'end'})", last)
            time.sleep(0.3)
            natural = browser.execute_script("return arguments[0].naturalWidth", live.image)
            if width >= 1000:  # the figure stays in view while its last control is in use
                assert _in_view(browser, live.image) and _in_view(browser, last)
            else:  # one column, as wide as the screen allows, nothing cut
                assert natural <= width - 20
                scroller = browser.execute_script(
                    "const b = arguments[0].closest('.legible-scroll');"
                    "return b ? [b.scrollWidth, b.clientWidth] : null", live.image)
                assert scroller is None or scroller[0] <= scroller[1] + 1
                assert browser.execute_script(
                    "return document.documentElement.scrollWidth") <= width
            browser.execute_script("arguments[0].scrollIntoView()", live.figure)
            browser.save_screenshot(str(SCREENSHOTS / f"fig-{number}-{width}x{height}.png"))
    finally:
        browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})


LITE = HTML / "_lite"
LITE_NOTEBOOKS = sorted(p.name for p in (LITE / "files").glob("*.ipynb"))
# JupyterLite's contents in IndexedDB (book/_ext/live/book_version.js reads the same)
STORAGE = f"JupyterLite Storage - {PREFIX}_lite/"
needs_lite = pytest.mark.skipif(
    not (os.environ.get("LIVE_ALL") and (LITE / "notebooks" / "index.html").exists()),
    reason="in make test-live (LIVE_ALL=1), where the book was built with JupyterLite")
RUN_ALL_S = 300  # at most, per notebook: the kernel's start, rocketlib's install, every cell

def _text(value):
    return value if isinstance(value, str) else "".join(value)


def _check_only_the_books_origin(browser, server):
    urls = _requested_urls(browser)
    assert not _outside(urls, server), f"requests outside the book: {_outside(urls, server)}"
    assert all(p.startswith(PREFIX) for p in PrefixHandler.requests), \
        [p for p in PrefixHandler.requests if not p.startswith(PREFIX)]


@pytest.mark.parametrize("name", LITE_NOTEBOOKS)
@needs_lite
def test_run_all_in_jupyterlite(browser, server, name):
    """Each page's launcher opens its notebook in JupyterLite; Run All runs it with no error."""
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    lite_driver.open_from_its_page(browser, server, name)
    lite_driver.files(browser, STORAGE, "clear")  # no saved copy of an earlier test
    started = time.perf_counter()
    saved, errors, ended = lite_driver.run_all(browser, name, STORAGE, RUN_ALL_S)
    elapsed = ended - started
    assert not errors, "\n".join(f"{e['ename']}: {e['evalue']}" for e in errors)
    streams = "\n".join(_text(o.get("text", "")) for c in saved["cells"]
                        if c["cell_type"] == "code" for o in c["outputs"])
    assert "Traceback" not in streams, streams[-2000:]
    assert "font cache" not in streams, "matplotlib built its font cache: the book's was not used"
    if name.startswith("exercises_"):  # the worked solutions' answers pass check()
        verdicts = "\n".join(_text(o.get("data", {}).get("text/markdown", ""))
                             for c in saved["cells"] if c["cell_type"] == "code"
                             for o in c["outputs"])
        assert "Correct" in verdicts, verdicts[-2000:]
    _check_only_the_books_origin(browser, server)
    _record(f"jupyterlite_run_all_s {name}", round(elapsed, 1))


ACTIVE_CELL = """
return [...document.querySelectorAll('.jp-Notebook .jp-Cell')]
  .findIndex((cell) => cell.classList.contains('jp-mod-active'));
"""


@needs_lite
def test_a_widget_moved_in_jupyterlite_redraws_its_figure(browser, server):
    """Fig. 13.4's explorer in the 13.5 notebook: a slider step gives a new image."""
    name = "13_5_restricted_staging.ipynb"
    browser.get_log("performance")
    PrefixHandler.requests.clear()
    lite_driver.open_from_its_page(browser, server, name)
    lite_driver.files(browser, STORAGE, "clear")
    _, errors, _ = lite_driver.run_all(browser, name, STORAGE, RUN_ALL_S)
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
    # the keyboard: JupyterLab keeps the arrow keys for moving between cells, so the number
    # beside each slider takes a typed value (Enter), and the cell stays the active one
    active = browser.execute_script(ACTIVE_CELL)
    readout = slider.find_element(By.XPATH, "./ancestor::div[contains(@class,'widget-slider')]"
                                  "//*[contains(@class,'widget-readout')]")
    before = image.get_attribute("src")
    low = float(slider.get_attribute("aria-valuemin"))
    typed = f"{(low + float(slider.get_attribute('aria-valuenow'))) / 2:g}"
    ActionChains(browser).click(readout).key_down(Keys.CONTROL).send_keys("a") \
        .key_up(Keys.CONTROL).send_keys(typed, Keys.ENTER).perform()
    WebDriverWait(browser, 60, poll_frequency=0.1).until(
        lambda d: image.get_attribute("src") != before)
    assert float(slider.get_attribute("aria-valuenow")) == pytest.approx(float(typed), rel=0.02)
    assert browser.execute_script(ACTIVE_CELL) == active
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
    lite_driver.open_from_its_page(browser, server, name)
    lite_driver.files(browser, STORAGE, "clear")
    lite_driver.menu(browser, "File", "Save Notebook")
    saved = WebDriverWait(browser, 30, poll_frequency=0.2).until(
        lambda d: lite_driver.files(d, STORAGE, "get", name))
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
    lite_driver.files(browser, STORAGE, "put", name, saved)
    browser.refresh()
    box = WebDriverWait(browser, 60).until(notice)[0]
    assert "newer version" in box.text
    assert mark in _title_cell(browser), "the page does not show the reader's copy"
    box.find_element(By.CSS_SELECTOR, "[data-book-version=open]").click()
    # the page reloads on the book's version; the reader's copy is kept beside it
    # while the old document goes, Chromium may answer a check of its element with an
    # inspector error instead of 'stale element': ask again until the element is stale
    WebDriverWait(browser, 30, ignored_exceptions=(WebDriverException,)).until(
        staleness_of(box))
    WebDriverWait(browser, 90).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-Cell"))
    copy = name.replace(".ipynb", " (your copy).ipynb")
    kept = lite_driver.files(browser, STORAGE, "get", copy)
    assert kept and mark in json.dumps(kept["content"]), "the reader's copy was not kept"
    assert lite_driver.files(browser, STORAGE, "get", name) is None, \
        "the old copy is still under the book's name"
    time.sleep(3)
    assert not notice(browser)
    assert mark not in _title_cell(browser), "the page still shows the reader's copy"
    browser.get(server + "_lite/tree/index.html")
    WebDriverWait(browser, 60).until(lambda d: copy in d.find_element(By.TAG_NAME, "body").text)
    _check_only_the_books_origin(browser, server)
    lite_driver.files(browser, STORAGE, "clear")


def test_opened_as_a_file_the_live_button_says_it_needs_a_server(browser):
    """From file:// the page still reads, and a click explains instead of failing."""
    browser.get((HTML / PAGES["13.3"]).as_uri())
    button = browser.find_element(By.CSS_SELECTOR, '[data-live-figure="13.3"]')
    assert button.is_displayed()
    browser.execute_script("arguments[0].scrollIntoView(); arguments[0].click();", button)
    box = button.find_element(By.XPATH, "./ancestor::div[contains(@class,'live-figure')]")
    WebDriverWait(browser, 10).until(lambda d: "web server" in box.text or "HTTP" in box.text)
    assert "make serve" in box.text
    assert not box.find_elements(By.CSS_SELECTOR, ".live-controls")


@needs_lite
def test_an_edit_is_kept_over_a_reload_and_the_notebook_downloads(browser, server, tmp_path):
    """Type into a cell, reload without saving: the edit is there. Then download the file."""
    name = "exercises_13_2.ipynb"
    mark = "# my own note, typed in JupyterLite"
    browser.get_log("performance")  # only this test's requests are checked below
    PrefixHandler.requests.clear()
    lite_driver.open_from_its_page(browser, server, name)
    lite_driver.files(browser, STORAGE, "clear")
    browser.refresh()
    WebDriverWait(browser, 90).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-CodeCell"))

    def type_the_mark(d):
        editor = d.find_elements(By.CSS_SELECTOR, ".jp-CodeCell .cm-content")[0]
        editor.click()
        editor.send_keys(Keys.END, Keys.ENTER, mark)
        return True

    # JupyterLab may draw a cell again while it settles: find the editor again if it did
    WebDriverWait(browser, 30, ignored_exceptions=(WebDriverException, IndexError)).until(
        type_the_mark)
    # no save asked for: the autosave (book/_ext/live/lite.py, AUTOSAVE_S) keeps it
    saved = WebDriverWait(browser, 3 * lite.AUTOSAVE_S, poll_frequency=0.5).until(
        lambda d: (lite_driver.files(d, STORAGE, "get", name) or {}).get("content"))
    assert mark in json.dumps(saved), "the autosave did not keep the edit"
    browser.refresh()
    WebDriverWait(browser, 90, poll_frequency=0.5).until(lambda d: mark in d.execute_script(
        "return [...document.querySelectorAll('.jp-CodeCell .cm-content')]"
        ".map(e => e.textContent).join(' ')"))
    # the route the page's strip and the intro describe: File > Open..., right-click, Download
    browser.execute_cdp_cmd("Page.setDownloadBehavior",
                            {"behavior": "allow", "downloadPath": str(tmp_path)})
    browser.get(server + "_lite/tree/index.html")
    item = WebDriverWait(browser, 60).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".jp-DirListing-item") if name in e.text])[0]
    ActionChains(browser).context_click(item).perform()
    WebDriverWait(browser, 10).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-Menu-item")
        if e.text.strip().startswith("Download")])[0].click()
    downloaded = tmp_path / name
    WebDriverWait(browser, 30, poll_frequency=0.5).until(lambda d: downloaded.exists())
    assert mark in downloaded.read_text(encoding="utf-8")
    _check_only_the_books_origin(browser, server)
    lite_driver.files(browser, STORAGE, "clear")


def _live_cell(browser, starts_with):
    """The [data-live-cell] box under the page's code cell whose code starts so."""
    for box in browser.find_elements(By.CSS_SELECTOR, "[data-live-cell]"):
        cell = box.find_element(By.XPATH, "./preceding-sibling::div[1]")
        if cell.find_element(By.CSS_SELECTOR, ".cell_input").text.startswith(starts_with):
            return box, cell
    raise AssertionError(f"no live cell under a cell starting {starts_with!r}")


def _click(browser, element):
    """Click ``element`` once it is scrolled to the middle of the window (not under the header)."""
    browser.execute_script("arguments[0].scrollIntoView({block: 'center'});", element)
    element.click()


def _run_cell(browser, box, cell, code=None, keys=False):
    """Put ``code`` into the cell's editor (if given), run it, wait for its output."""
    editor = cell.find_element(By.CSS_SELECTOR, "textarea.live-editor")
    if code is not None:
        browser.execute_script("arguments[0].value = arguments[1];", editor, code)
    before = box.get_attribute("data-live-ran-ms")
    if keys:
        editor.send_keys(Keys.CONTROL, Keys.ENTER)
    else:
        _click(browser, cell.find_element(By.CSS_SELECTOR, ".live-run"))
    WebDriverWait(browser, 120, poll_frequency=0.1).until(
        lambda d: box.get_attribute("data-live-ran-ms") != before or "stopped" in box.text)
    output = cell.find_element(By.CSS_SELECTOR, ".live-cell-output")
    return output


@needs_all
def test_example_13_2_edited_and_run_in_place(browser, server):
    """Edit Example 13.2's thrust in its cell, run, and see the new flight; then a figure."""
    browser.get_log("performance")  # only this test's requests and console are checked below
    browser.get_log("browser")
    PrefixHandler.requests.clear()
    browser.get(server + EXAMPLE_13_2_PAGE)  # Section 13.4, first page: Examples 13.1 and 13.2
    box, cell = _live_cell(browser, "THRUST_13_2 =")
    shown = cell.find_element(By.CSS_SELECTOR, ".cell_input").text
    _click(browser, box.find_element(By.CSS_SELECTOR, ".live-cell-edit"))
    editor = cell.find_element(By.CSS_SELECTOR, "textarea.live-editor")
    original = editor.get_attribute("value")
    assert original.strip() == shown.strip()  # the book's code, as the page showed it
    assert browser.switch_to.active_element == editor
    assert not _runtime_requests(_requested_urls(browser)), "fetched before the first run"
    editor.send_keys(Keys.TAB)  # Tab indents inside the editor...
    assert editor.get_attribute("value").endswith("    ")
    edited = editor.get_attribute("value").rstrip().replace(
        "EXAMPLE_13_2.thrust", "2 * EXAMPLE_13_2.thrust") + "\nprint(ex2.summary())"
    output = _run_cell(browser, box, cell, edited, keys=True)  # Ctrl+Enter runs
    ex = EXAMPLE_13_2
    flight = sounding_rocket(ex.m0, mf=ex.m0 / ex.mass_ratio,
                             mdot=2 * ex.thrust / (ex.isp * G0), isp=ex.isp)
    assert output.text.strip() == flight.summary().strip(), box.text
    assert "earlier cell" in box.text  # the page's imports and Example 13.1's masses ran first
    # the cell after it reads the edited flight, as in a notebook
    box2, cell2 = _live_cell(browser, "print(ex2.summary())")
    _click(browser, box2.find_element(By.CSS_SELECTOR, ".live-cell-edit"))
    assert flight.summary().strip() in _run_cell(browser, box2, cell2).text
    # an error is one line, and Reset brings the book's code and output back
    assert "NameError (line 1)" in _run_cell(browser, box2, cell2, "not_defined").text
    if AXE.exists():  # the editors, their buttons and outputs
        browser.execute_script(AXE.read_text())
        assert browser.execute_async_script(RUN_AXE) == []
    _click(browser, cell.find_element(By.CSS_SELECTOR, ".live-reset"))
    assert editor.get_attribute("value") == original
    assert not cell.find_element(By.CSS_SELECTOR, ".live-cell-output").is_displayed()
    _only_the_book(browser, server)
    # a figure: Fig. 13.3's cell, on the gravity-turn page, run as the book has it
    browser.get(server + PAGES["13.3"])
    box3, cell3 = _live_cell(browser, "fig_13_3 = gravity_turn_figure(")
    _click(browser, box3.find_element(By.CSS_SELECTOR, ".live-cell-edit"))
    output3 = _run_cell(browser, box3, cell3)
    image = output3.find_element(By.TAG_NAME, "img")
    WebDriverWait(browser, 10).until(lambda d: d.execute_script(
        "return arguments[0].complete && arguments[0].naturalWidth > 100;", image))
    assert not cell3.find_element(By.CSS_SELECTOR, ".cell_output").is_displayed()
    _only_the_book(browser, server)



@needs_all
def test_a_cell_whose_page_imports_scipy_loads_it_on_the_first_run(browser, server):
    """Section 13.3's page imports scipy's brentq in its first cell; the figures load no scipy.

    The first run of a worked example there fails for lack of it, the worker loads the rest
    of the lock's closure (scipy among it) and runs again: the reader sees only the result.
    """
    browser.get_log("performance")
    browser.get_log("browser")
    browser.get(server + "book/13_3_thrust_equation.html")
    # no runtime kept from the tests before, so that the server's log shows what this loads
    browser.execute_async_script("const done = arguments[0]; caches.keys().then((names) => "
                                 "Promise.all(names.map((n) => caches.delete(n)))).then(done);")
    browser.execute_cdp_cmd("Network.clearBrowserCache", {})
    browser.refresh()
    PrefixHandler.requests.clear()
    box, cell = _live_cell(browser, "engine = EXAMPLE_13_2\nmdot_hand")
    _click(browser, box.find_element(By.CSS_SELECTOR, ".live-cell-edit"))
    editor = cell.find_element(By.CSS_SELECTOR, "textarea.live-editor")
    code = editor.get_attribute("value").rstrip() + "\nprint(f'{mdot_hand:.3f} {c_hand:.2f}')"
    output = _run_cell(browser, box, cell, code)
    ex = EXAMPLE_13_2
    assert output.text.strip().splitlines()[-1] == (
        f"{ex.thrust / (ex.isp * G0):.3f} {ex.isp * G0:.2f}"), box.text
    assert "Error" not in box.text
    assert any(u.startswith("scipy-") for u in _packages())  # loaded for this cell
    _only_the_book(browser, server)


ANSWERS_PAGE = "book/exercises_13_4.html"
STUDENT = "s1234567"


def _answer_box(browser, exercise_id):
    return browser.find_element(By.CSS_SELECTOR, f'form.rl-answers[data-exercise="{exercise_id}"]')


def _statement_of(browser, exercise_id):
    return browser.find_element(
        By.CSS_SELECTOR, f"#ex-{exercise_id.lower().replace('.', '-')} .rl-statement")


def _check(browser, box, answers):
    """Type ``{data-answer: text}`` (and units, ``{data-answer: (text, unit)}``), press Check."""
    for name, given in answers.items():
        text, unit = given if isinstance(given, tuple) else (given, None)
        field = box.find_element(By.CSS_SELECTOR, f'[data-answer="{name}"]')
        field.clear()
        field.send_keys(text)
        if unit:
            Select(box.find_element(By.CSS_SELECTOR, f'select[data-unit-for="{name}"]')) \
                .select_by_visible_text(unit)
    before = box.get_attribute("data-checks")
    _click(browser, box.find_element(By.CSS_SELECTOR, "button[data-check]"))
    WebDriverWait(browser, 120, poll_frequency=0.05).until(
        lambda d: box.get_attribute("data-checks") != before)
    return {name: box.find_element(By.CSS_SELECTOR, f'[data-verdict="{name}"]').text
            for name in answers}


def _packages():
    """The package files the server gave so far (the worker's requests are not in the
    page's network log), by file name."""
    return [p.split("?")[0].rsplit("/", 1)[-1] for p in PrefixHandler.requests
            if "/_static/live/pyodide/" in p and p.split("?")[0].endswith((".whl", ".zip"))]


@needs_all  # in make test-live: make test's five minutes hold the boxes' build and host tests
def test_answers_in_the_page_round_trip_to_the_grader(browser, server, tmp_path):
    """An id gives a student's numbers; verdicts right and wrong; the file they download grades."""
    import csv
    import subprocess
    import sys

    from live.answers import PRACTICE_KEY  # book/_ext/live/answers.py

    from rocketlib.exercises import EXERCISES, seed_for
    from rocketlib.exercises.registry import solution

    browser.get_log("performance")
    browser.get_log("browser")
    PrefixHandler.requests.clear()
    browser.execute_cdp_cmd("Page.setDownloadBehavior",
                            {"behavior": "allow", "downloadPath": str(tmp_path)})
    browser.get(server + ANSWERS_PAGE)
    # nothing kept from the tests before: no answers, and no runtime in Cache Storage (what a
    # check loads is read off the server's log below)
    browser.execute_script("localStorage.clear();")
    browser.execute_async_script("const done = arguments[0]; caches.keys().then((names) => "
                                 "Promise.all(names.map((n) => caches.delete(n)))).then(done);")
    browser.execute_cdp_cmd("Network.clearBrowserCache", {})  # and none in the HTTP cache
    browser.refresh()
    PrefixHandler.requests.clear()
    ident = browser.find_element(By.CSS_SELECTOR, "input[data-student-id]")
    assert ident.is_displayed(), "the student bar stays hidden: answers.js did not run"
    exercise = EXERCISES["E13.4.1"]
    statement = _statement_of(browser, "E13.4.1")
    assert statement.text == exercise.statement()  # the book's numbers
    assert not _runtime_requests(_requested_urls(browser)), "fetched before the first check"
    # without an id, a check is against the book's numbers: the book's answer is right
    box = _answer_box(browser, "E13.4.1")
    book_answer = solution("E13.4.1")["propellant_fraction"]
    shown = _check(browser, box, {"E13.4.1/propellant_fraction": f"{book_answer:.5f}"})
    assert shown["E13.4.1/propellant_fraction"].startswith("✓ Correct"), shown
    _record("answers: first verdict [ms]", int(box.get_attribute("data-check-ms")))
    loaded = _packages()
    assert any(u.startswith("numpy-") for u in loaded), loaded
    assert not any(u.startswith(("scipy-", "matplotlib-")) for u in loaded), \
        f"the rocket equation's check loaded {loaded}"

    # the student's id: their numbers replace the book's in every box of the page
    ident.send_keys(STUDENT, Keys.ENTER)
    seed = seed_for(course_key=PRACTICE_KEY, student_id=STUDENT, exercise_id="E13.4.1")
    mine = exercise.statement(seed)
    assert mine != exercise.statement()
    WebDriverWait(browser, 120, poll_frequency=0.1).until(lambda d: statement.text == mine)

    # right and wrong, each part with its verdict; a unit of the reader's choice
    right = solution("E13.4.1", seed)
    box = _answer_box(browser, "E13.4.1")
    shown = _check(browser, box, {
        "E13.4.1/propellant_fraction": f"{right['propellant_fraction']:.5f}",
        "E13.4.1/burn_time": f"{1.2 * right['burn_time']:.1f}"})
    assert shown["E13.4.1/propellant_fraction"].startswith("✓ Correct"), shown
    assert shown["E13.4.1/burn_time"].startswith("✗ Not yet"), shown
    shown = _check(browser, box, {"E13.4.1/burn_time": (f"{right['burn_time'] / 60:.4f}", "min")})
    assert shown["E13.4.1/burn_time"].startswith("✓ Correct"), shown
    _record("answers: later verdict [ms]", int(box.get_attribute("data-check-ms")))
    # a flight's check needs no scipy: rocketlib finds its roots itself, and ambiance's
    # scipy.optimize (for inverse functions rocketlib never calls) waits for a use
    one = _answer_box(browser, "E13.4.3")
    seed3 = seed_for(course_key=PRACTICE_KEY, student_id=STUDENT, exercise_id="E13.4.3")
    (change,) = solution("E13.4.3", seed3).values()
    shown = _check(browser, one, {"E13.4.3": f"{change:.2f}"})
    assert shown["E13.4.3"].startswith("✓ Correct"), shown
    assert not any(u.startswith(("scipy-", "openblas-")) for u in _packages())
    # text that is no number is refused with its reason, and counts as no answer
    shown = _check(browser, one, {"E13.4.3": "12,5"})
    assert "write the decimal point as '.'" in shown["E13.4.3"], shown
    assert one.find_element(By.CSS_SELECTOR, '[data-answer="E13.4.3"]').get_attribute(
        "aria-invalid") == "true"
    if AXE.exists():
        browser.execute_script(AXE.read_text())
        assert browser.execute_async_script(RUN_AXE.replace(
            ".live-figure, .live-cell, .live-cell-editing,'\n"
            "                                                + ' .live-cell-output",
            "form.rl-student, form.rl-answers")) == []

    # kept in the browser: after a reload, the numbers and verdicts are there, with no Python
    browser.get_log("performance")
    browser.refresh()
    statement = _statement_of(browser, "E13.4.1")
    assert statement.text == mine
    box = _answer_box(browser, "E13.4.1")
    assert box.find_element(By.CSS_SELECTOR, '[data-verdict="E13.4.1/burn_time"]').text \
        .startswith("✓ Correct")
    assert not _runtime_requests(_requested_urls(browser))

    # the answer file, graded by the instructor's command
    _click(browser, browser.find_element(By.CSS_SELECTOR, "button[data-download-answers]"))
    WebDriverWait(browser, 30, poll_frequency=0.2).until(
        lambda d: list(tmp_path.glob("answers-*.json")))
    (answers,) = tmp_path.glob("answers-*.json")
    data = json.loads(answers.read_text(encoding="utf-8"))
    assert data["student_id"] == STUDENT
    assert {a["seed"] for a in data["answers"] if a["exercise"] == "E13.4.1"} == {seed}
    course = tmp_path / "course.toml"
    course.write_text('[course]\nname = "Test course"\nassessed = ["E13.4.1"]\n'
                      'key_env = "TEST_COURSE_KEY"\n')
    roster = tmp_path / "roster.csv"
    roster.write_text(f"student_id,name\n{STUDENT},A. Student\n")
    done = subprocess.run(
        [sys.executable, "-m", "rocketlib.grade", "--course", str(course), "--roster",
         str(roster), str(answers), "-o", str(tmp_path / "grades")],
        env={**os.environ, "TEST_COURSE_KEY": PRACTICE_KEY}, cwd=tmp_path, capture_output=True,
        text=True)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "grades" / "gradebook.csv", encoding="utf-8") as f:
        (row,) = csv.DictReader(f)
    # the later answer of each part counts: both right
    assert row["E13.4.1/propellant_fraction"] == "1" and row["E13.4.1/burn_time"] == "1", row
    assert row["total"] == "2"
    _only_the_book(browser, server)
