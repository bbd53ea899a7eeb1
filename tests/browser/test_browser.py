"""The built book as readers see it: headless Chromium opens the pages of _build/html.

`make browser` (part of `make test`, after `make book`) serves _build/html on 127.0.0.1 and
opens one page of each kind (SAMPLE; `make test-pages` opens every page). On each: no
console error; every request goes to that server and succeeds (nothing from any other host:
MathJax and all scripts are in the build); every image and stylesheet loads; every math
element is typeset by MathJax and no raw TeX is left in the text; no widget placeholder or
widget text repr shows, and each interactive figure's section shows an image; every link
into the book resolves, down to its #fragment. Print media hides the navigation.
Full-page screenshots, light and dark, go to _build/screenshots/.

Accessibility: axe-core (locked in tools/npm, loaded from .cache/npm, never a CDN) finds
no serious or critical violation, light (make test) and both themes (make test-pages). On
a phone (390 x 844; make test-pages) no page is wider than the screen, a display equation
wider than the column scrolls in its own box with a visible cue, and figure text stays
>= 9 px. Every figure has a text alternative that
says what it shows (test_figures_have_descriptive_alt). The explorers' controls, drawn by
the ipywidgets HTML manager from an explorer's state, have slider tracks >= 200 px, labels
shown whole, and move from the keyboard.

Interactive figures, by convention: the widget cell calls a `*_explorer(...)` function and is
tagged `remove-output`; the static figure at the default settings is a cell output in the
same section, shown (not inside a collapsed solution).
"""

import base64
import html
import http.server
import json
import os
import re
import threading
import urllib.error
import urllib.request
from functools import cache, partial
from pathlib import Path
from urllib.parse import unquote, urldefrag, urljoin

import chromium  # tools/chromium.py: every check starts its browser there
import pytest
from bs4 import BeautifulSoup
from print_pdf import WAIT_UNTIL_RENDERED  # MathJax, fonts, images: as printed
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

from rocketlib.figures import _SMALL_SIZE, DPI

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SCREENSHOTS = ROOT / "_build" / "screenshots"
NPM = ROOT / ".cache" / "npm" / "node_modules"
AXE = NPM / "axe-core" / "axe.min.js"
# The colour themes every page is checked (axe-core) and photographed in. `make test` checks
# the light theme; `make test-dark` (in .ci/run, with the other slower checks) the dark one.
THEMES = os.environ.get("BOOK_THEMES", "light").split(",")
# `make test-pages` (in .ci/run) also checks every page at phone size; `make test` does not.
PHONE = os.environ.get("BOOK_PHONE") == "1"
HTML_MANAGER = NPM / "@jupyter-widgets" / "html-manager" / "dist"
PHONE_SIZE = (390, 844)  # CSS px, portrait
LEGIBLE_PX = 9  # smallest figure text on screen
SMALLEST_FIGURE_TEXT_PX = _SMALL_SIZE / 72 * DPI  # in a figure's PNG at its own size
WIDTH = 1280
# index.html only redirects to the root page; _static/ and _sources/ hold no pages
PAGES = sorted(
    path.relative_to(HTML).as_posix()
    for path in HTML.rglob("*.html")
    if not path.relative_to(HTML).parts[0].startswith("_") and path.name != "index.html"
)
# `make test` opens one page of each kind (the five-minute budget); `make test-pages`
# (BOOK_ALL_PAGES=1, run by .ci/run) opens every page, in both themes and at phone size.
SAMPLE = (
    "book/intro.html",  # the front page, and its links to the wheel and the notices
    "book/13_4b_gravity_turn.html",  # a chapter page: worked examples to edit and run, a live
    # figure and its explorer (the first 13.4 page and the others: BOOK_ALL_PAGES=1)
    "book/exercises_13_5.html",  # an exercise page: statements, hints, solutions
    "book/to_orbit.html",  # the capstone
    "book/printed_digits.html",  # numbers glued from other pages
    "book/api/staging.html",  # an API page (autodoc)
    "genindex.html",
)
CHECKED = PAGES if os.environ.get("BOOK_ALL_PAGES") == "1" else [p for p in PAGES if p in SAMPLE]
RAW_TEX = re.compile(r"\$\$|\\frac|\\\(|\\\[|\\begin\{")
# URLs served by the browser itself, not fetched from a host
INTERNAL = ("data:", "blob:", "about:", "chrome:", "chrome-extension:", "devtools:")
WIDGET_REPR = re.compile(r"\b[A-Z]\w*\((children|value|description|layout)=")

pytestmark = pytest.mark.skipif(
    not chromium.installed(),
    reason=f"browser test skipped: {chromium.CHROMIUM} and {chromium.CHROMEDRIVER} not installed",
)

INSPECT_PAGE = """
const text = (root, drop) => {
  const clone = root.cloneNode(true);
  clone.querySelectorAll(drop).forEach((e) => e.remove());
  return clone.textContent;
};
const shown = (e) => e.checkVisibility({opacityProperty: true, visibilityProperty: true});
const showsImage = (root) => [...root.querySelectorAll('img')]
  .some((img) => img.naturalWidth > 0 && shown(img));
const explorers = [...document.querySelectorAll('div.cell.tag_remove-output')]
  .filter((cell) => /_explorer\\(/.test(cell.querySelector('.cell_input pre')?.textContent || ''));
return {
  brokenImages: [...document.images].filter((i) => !(i.complete && i.naturalWidth > 0))
    .map((i) => i.currentSrc || i.src),
  unloadedStylesheets: [...document.querySelectorAll('link[rel~="stylesheet"]')]
    .filter((link) => !link.sheet).map((link) => link.href),
  untypesetMath: [...document.querySelectorAll('.math')]
    .filter((m) => !m.querySelector('mjx-container')).map((m) => m.textContent.slice(0, 80)),
  textOutsideCode: text(document.body, 'pre, code, script, style, textarea, mjx-container'),
  outputText: [...document.querySelectorAll('.cell_output')].map((o) => o.textContent).join('\\n'),
  visibleText: document.body.innerText,
  widgetViews: document.querySelectorAll(
    'script[type="application/vnd.jupyter.widget-view+json"]').length,
  explorersWithoutImage: explorers
    .filter((cell) => !showsImage(cell.closest('section') || document))
    .map((cell) => cell.querySelector('.cell_input pre').textContent.trim().slice(0, 80)),
  links: [...document.querySelectorAll('a[href]')].map((a) => a.href),
};
"""

RUN_AXE = """
const done = arguments[arguments.length - 1];
// label-content-name-mismatch is off by default in axe-core 4 ("experimental"): on here.
// No preload: axe would re-fetch every stylesheet, resolving theme.css's @import
// "../basic.css" against the page instead of the sheet (a 404, a console error); only
// css-orientation-lock needs those sheets, and no stylesheet of ours locks orientation.
axe.run(document, {resultTypes: ['violations'], preload: false,
                   rules: {'label-content-name-mismatch': {enabled: true}}})
  .then((r) => done(r.violations.map((v) => ({id: v.id, impact: v.impact,
    nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5), count: v.nodes.length}))),
        (error) => done([{id: 'axe failed', impact: 'critical', nodes: [String(error)]}]));
"""

INSPECT_PHONE_LAYOUT = """
const legiblePx = arguments[0], smallestPx = arguments[1];
const equations = [...document.querySelectorAll('div.math mjx-container')];
const wide = equations.filter((c) => c.scrollWidth > c.clientWidth + 1);
const box = (e) => getComputedStyle(e);
const figures = [...document.querySelectorAll('.bd-content img')]
  .filter((img) => img.naturalWidth > 0 && !img.closest('.bd-sidebar-primary'))
  .filter((img) => img.closest('div.cell_output, figure'));
return {
  pageWidth: document.documentElement.scrollWidth,
  viewport: window.innerWidth,
  wideEquations: wide.length,
  equationsWithoutScroll: wide.filter((c) => !['auto', 'scroll'].includes(box(c).overflowX))
    .map((c) => c.textContent.slice(0, 60)),
  equationsWithoutCue: wide.filter((c) => !box(c).backgroundImage.includes('gradient'))
    .map((c) => c.textContent.slice(0, 60)),
  smallFigureText: figures
    .map((img) => [img.currentSrc.split('/').pop(),
                   smallestPx * img.clientWidth / img.naturalWidth])
    .filter(([, px]) => px < legiblePx),
  scrollingFiguresWithoutHint: [...document.querySelectorAll('.legible-scroll')]
    .filter((b) => b.scrollWidth > b.clientWidth + 1)
    .filter((b) => { const h = b.nextElementSibling;
                     return !(h && h.classList.contains('scroll-hint') && !h.hidden
                              && h.checkVisibility()); })
    .map((b) => b.querySelector('img').currentSrc.split('/').pop()),
  scrollingFiguresNotFocusable: [...document.querySelectorAll('.legible-scroll')]
    .filter((b) => b.scrollWidth > b.clientWidth + 1 && b.tabIndex < 0).length,
};
"""

NAVIGATION_SHOWN_IN_PRINT = """
return ['.bd-header', '.bd-sidebar-primary', '.bd-sidebar-secondary', '.bd-footer']
  .filter((selector) => [...document.querySelectorAll(selector)]
    .some((e) => getComputedStyle(e).display !== 'none'));
"""

ID = re.compile(r"<[a-zA-Z][^>]*?\sid=\"([^\"]*)\"")


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server():
    assert PAGES, f"no pages in {HTML}: run `make book` first"
    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), partial(QuietHandler, directory=str(HTML))
    )
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{httpd.server_port}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def screenshots():
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS


@cache
def fetch(url):
    """(HTTP status, ids of the elements) of a URL on the local server."""
    try:
        with urllib.request.urlopen(url) as response:
            body = response.read()
            status = response.status
    except urllib.error.HTTPError as error:
        return error.code, frozenset()
    if not url.endswith(".html"):
        return status, frozenset()
    # the ids by a pattern, not a parse: Sphinx writes every attribute in double quotes, and
    # parsing each linked page (the API pages link to most others) cost seconds a page
    return status, frozenset(html.unescape(i) for i in ID.findall(body.decode()))


def resolves(link):
    """Whether a link into the book reaches a page (HTTP 200) and, if any, its #fragment."""
    target, fragment = urldefrag(link)
    status, ids = fetch(target)
    if status != 200:
        return False
    return not fragment or not target.endswith(".html") or unquote(fragment) in ids


def network(browser, origin):
    """(URLs requested from elsewhere than origin, requests that failed) since the last call."""
    urls, failed = {}, []
    for entry in browser.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        params = message.get("params", {})
        if message["method"] == "Network.requestWillBeSent":
            urls[params["requestId"]] = params["request"]["url"]
        elif message["method"] == "Network.webSocketCreated":
            urls[params["requestId"]] = params["url"]
        elif params.get("requestId") not in urls:
            continue  # a request made before this page (the browser's start page)
        elif message["method"] == "Network.responseReceived":
            if params["response"]["status"] >= 400:
                failed.append(f"{params['response']['status']} {params['response']['url']}")
        elif message["method"] == "Network.loadingFailed" and not params.get("canceled"):
            failed.append(f"{params['errorText']} {urls[params['requestId']]}")
    outside = sorted({url for url in urls.values() if not url.startswith((origin, *INTERNAL))})
    return outside, failed


def set_viewport(browser, height, width=WIDTH, mobile=False):
    browser.execute_cdp_cmd(
        "Emulation.setDeviceMetricsOverride",
        {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": mobile},
    )


def axe_violations(browser):
    """Serious and critical axe-core violations on the page as it is now."""
    browser.set_script_timeout(180)  # the API page has some 20 000 elements
    if not browser.execute_script("return typeof window.axe !== 'undefined'"):
        browser.execute_script(AXE.read_text())
    return [v for v in browser.execute_async_script(RUN_AXE)
            if v["impact"] in ("serious", "critical")]


def open_full_page(browser, url):
    """Load url in a viewport as tall as the page, so that a screenshot shows all of it."""
    set_viewport(browser, 1000)
    browser.get(url)
    height = 1000
    for _ in range(3):  # the layout may reflow at the new size
        page_height = browser.execute_script("return document.documentElement.scrollHeight")
        if page_height == height:
            break
        height = page_height
        set_viewport(browser, height)
    error = browser.execute_async_script(WAIT_UNTIL_RENDERED)
    assert error is None, f"{url}: {error}"


def save_screenshot(browser, path):
    # much faster than browser.save_screenshot for a page some 20 000 pixels tall
    shot = browser.execute_cdp_cmd(
        "Page.captureScreenshot", {"format": "png", "optimizeForSpeed": True}
    )
    path.write_bytes(base64.b64decode(shot["data"]))


def save_screenshots(browser, page, screenshots):
    name = page.removesuffix(".html").replace("/", "__")
    for theme in THEMES:
        browser.execute_script(f"document.documentElement.dataset.theme = '{theme}'")
        suffix = "" if theme == "light" else f"-{theme}"
        save_screenshot(browser, screenshots / f"{name}{suffix}.png")
    browser.execute_script("document.documentElement.dataset.theme = 'light'")


@pytest.mark.parametrize("page", CHECKED)
def test_page(page, server, browser, screenshots):
    browser.get_log("browser")
    browser.get_log("performance")
    url = urljoin(server, page)
    open_full_page(browser, url)
    save_screenshots(browser, page, screenshots)
    found = browser.execute_script(INSPECT_PAGE)
    violations = {}
    if AXE.exists():
        # the colours a reader sees, not those half-way through the theme's 0.15 s fades
        browser.execute_script(
            "const s = document.createElement('style');"
            "s.textContent = '*, *::before, *::after { transition: none !important; }';"
            "document.head.appendChild(s);")
        for theme in THEMES:
            browser.execute_script(f"document.documentElement.dataset.theme = '{theme}'")
            violations[theme] = axe_violations(browser)
        browser.execute_script("document.documentElement.dataset.theme = 'light'")
    browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": "print"})
    shown_in_print = browser.execute_script(NAVIGATION_SHOWN_IN_PRINT)
    browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": ""})

    console_errors = [e["message"] for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not console_errors, "console errors"
    outside, failed = network(browser, server)
    assert not outside, "requests to other hosts than the local server"
    assert not failed, "failed requests"
    assert not found["brokenImages"], "images that did not load"
    assert not found["unloadedStylesheets"], "stylesheets that did not load"
    assert not found["untypesetMath"], "math that MathJax did not typeset"
    assert not RAW_TEX.findall(found["textOutsideCode"]), "raw TeX in the text"
    assert not WIDGET_REPR.findall(found["outputText"]), "a widget's text repr"
    assert "Loading widget" not in found["visibleText"], "a widget placeholder"
    assert found["widgetViews"] == 0, "a widget output with no static figure in its place"
    assert not found["explorersWithoutImage"], "interactive figures with no image in their section"
    assert not shown_in_print, "navigation shown in print"
    assert not violations.get("light"), "axe-core: serious or critical violations (light)"
    assert not violations.get("dark"), "axe-core: serious or critical violations (dark)"

    own_links = {link for link in found["links"] if link.startswith(server)}
    assert not sorted(link for link in own_links if not resolves(link)), "links that do not resolve"


def test_the_sample_of_make_test_is_of_pages_the_book_has():
    assert PAGES, f"no pages in {HTML}: run `make book` first"
    assert set(SAMPLE) <= set(PAGES), sorted(set(SAMPLE) - set(PAGES))


def test_root_redirects_to_first_page(server, browser):
    browser.get(server)
    WebDriverWait(browser, 10).until(lambda b: b.current_url.endswith("/book/intro.html"))


def test_search_works_offline(server, browser):
    browser.get_log("performance")
    browser.get(urljoin(server, "search.html?q=rocket"))
    WebDriverWait(browser, 20).until(
        lambda b: "Search finished" in b.find_element(By.CSS_SELECTOR, ".search-summary").text
    )
    results = browser.find_elements(By.CSS_SELECTOR, "#search-results ul.search li a")
    pages = {urldefrag(a.get_attribute("href"))[0] for a in results}
    assert urljoin(server, "book/intro.html") in pages
    assert all(fetch(page)[0] == 200 for page in pages)
    outside, failed = network(browser, server)
    assert not outside and not failed


@pytest.mark.parametrize(("query", "page"), [("13.26", "book/13_4_rocket_performance.html"),
                                             ("(13.79)", "book/13_6_optimal_staging.html"),
                                             ("Tsiolkovsky", "book/13_4_rocket_performance.html")])
def test_search_finds_equation_numbers_and_key_names(server, browser, query, page):
    # Sphinx drops query words made of digits only; book/_ext/search_numbers.py keeps "13.26"
    browser.get(urljoin(server, f"search.html?q={query}"))
    WebDriverWait(browser, 20).until(
        lambda b: "Search finished" in b.find_element(By.CSS_SELECTOR, ".search-summary").text
    )
    results = browser.find_elements(By.CSS_SELECTOR, "#search-results ul.search li a")
    assert urljoin(server, page) in {urldefrag(a.get_attribute("href"))[0] for a in results}


def test_axe_core_is_installed():
    if not AXE.exists():
        pytest.skip(f"{AXE} missing (npm not installed?): pages were not checked with axe-core")


@pytest.mark.skipif(not PHONE, reason="phone layout: in make test-pages (BOOK_PHONE=1)")
@pytest.mark.parametrize("page", CHECKED)
def test_phone_layout(page, server, browser, screenshots):
    width, height = PHONE_SIZE
    set_viewport(browser, height, width=width, mobile=True)
    try:
        browser.get(urljoin(server, page))
        error = browser.execute_async_script(WAIT_UNTIL_RENDERED)
        assert error is None, error
        found = browser.execute_script(INSPECT_PHONE_LAYOUT, LEGIBLE_PX, SMALLEST_FIGURE_TEXT_PX)
        phone = screenshots / "phone"
        phone.mkdir(exist_ok=True)
        save_screenshot(browser, phone / f"{page.removesuffix('.html').replace('/', '__')}.png")
    finally:
        set_viewport(browser, 1000)
    assert found["viewport"] == width
    assert found["pageWidth"] <= width, "the page scrolls sideways"
    assert not found["equationsWithoutScroll"], "wide equations clipped, not scrollable"
    assert not found["equationsWithoutCue"], "wide equations with no scroll cue"
    assert not found["smallFigureText"], f"figure text below {LEGIBLE_PX} px"
    assert not found["scrollingFiguresWithoutHint"], "figures that scroll with no hint"
    assert not found["scrollingFiguresNotFocusable"], "scrolling figures out of keyboard reach"


PATH_LIKE = re.compile(r"(^|/)[\w.-]+\.(png|jpe?g|gif|svg|webp)$|_images/|^\.\./", re.IGNORECASE)


# Every figure's alt text is written with its caption in the notebook; without one, Sphinx
# falls back to the image's file path, which this catches.
@pytest.mark.parametrize("page", PAGES)
def test_figures_have_descriptive_alt(page):
    soup = BeautifulSoup((HTML / page).read_text(), "html.parser")
    bad = []
    for img in soup.select("article figure img, article div.cell_output img"):
        alt = (img.get("alt") or "").strip()
        if img.get("role") == "presentation" or img.get("aria-hidden") == "true":
            continue
        if len(alt) < 10 or PATH_LIKE.search(alt):
            bad.append(f"{img.get('src')}: alt={alt!r}")
    assert not bad, "figures without a descriptive alt text"



INSPECT_CONTROLS = """
const rows = [...document.querySelectorAll(
  '.widget-slider, .widget-text, .widget-select-multiple')];
return rows.map((row) => {
  const label = row.querySelector('.widget-label');
  const track = row.querySelector('.slider-container');
  return {label: label ? label.textContent : null,
          labelCut: label ? label.scrollWidth > label.clientWidth + 1 : null,
          track: track ? Math.round(track.getBoundingClientRect().width) : null};
});
"""


@pytest.fixture(scope="module")
def explorer_page(tmp_path_factory):
    """The three explorers drawn offline by the ipywidgets HTML manager, as in Jupyter."""
    if not HTML_MANAGER.exists():
        pytest.skip(f"{HTML_MANAGER} missing (npm not installed?)")
    import shutil

    from ipywidgets.embed import embed_minimal_html

    from rocketlib.widgets import EXPLORERS
    from rocketlib.widgets.jupyter import ExplorerView

    folder = tmp_path_factory.mktemp("explorers")
    shutil.copytree(HTML_MANAGER, folder, dirs_exist_ok=True)
    explorers = [ExplorerView(live.explorer()) for live in EXPLORERS.values()]
    embed_minimal_html(folder / "explorers.html", views=explorers, title="Explorers",
                       requirejs=False, embed_url="embed.js")
    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), partial(QuietHandler, directory=str(folder)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{httpd.server_port}/explorers.html", explorers
    httpd.shutdown()
    httpd.server_close()


def test_explorer_controls_fit_and_move_from_the_keyboard(explorer_page, browser):
    url, explorers = explorer_page
    set_viewport(browser, 900)
    browser.get(url)
    expected = sum(len(e.controls) for e in explorers)
    WebDriverWait(browser, 20).until(lambda b: len(b.execute_script(INSPECT_CONTROLS)) == expected)
    rows = browser.execute_script(INSPECT_CONTROLS)
    names = {c.description for e in explorers for c in e.controls.values()}
    assert {row["label"] for row in rows} == names
    assert not [row["label"] for row in rows if row["labelCut"]], "labels cut short"
    narrow = [row for row in rows if row["track"] is not None and row["track"] < 200]
    assert not narrow, "slider tracks under 200 px"
    # Tab reaches a slider; an arrow key moves it.
    handle = browser.find_element(By.CSS_SELECTOR, ".noUi-handle")
    browser.execute_script("document.activeElement && document.activeElement.blur()")
    for _ in range(10):
        browser.switch_to.active_element.send_keys(Keys.TAB)
        if browser.switch_to.active_element == handle:
            break
    assert browser.switch_to.active_element == handle, "Tab does not reach the first slider"
    # The first slider is the pitchover tilt's, logarithmic: a key moves it 0.005 of a decade,
    # and aria-valuenow shows the exponent to one decimal; the readout shows the tilt itself.
    readout = handle.find_element(By.XPATH, "./ancestor::div[contains(@class,'widget-slider')]"
                                  "//*[contains(@class,'widget-readout')]")
    before = readout.text
    browser.switch_to.active_element.send_keys(Keys.ARROW_RIGHT)
    assert readout.text != before


# Upstream, in ipywidgets 8.1 / html-manager 1.0, not in our widgets: the sliders
# (noUiSlider) give their handles no accessible name, the label beside them is not tied to
# them; and ipywidgets.Image has no alt (Explorer.alt holds one for a front end that draws
# the image itself, as the live book's host of issue 8 can).
UPSTREAM_WIDGET_RULES = {"aria-input-field-name", "image-alt"}


def test_explorer_controls_pass_axe_core(explorer_page, browser):
    if not AXE.exists():
        pytest.skip(f"{AXE} missing")
    url, explorers = explorer_page
    set_viewport(browser, 900)
    browser.get(url)
    WebDriverWait(browser, 20).until(
        lambda b: b.execute_script("return document.querySelectorAll('.widget-slider').length"))
    violations = [v for v in axe_violations(browser) if v["id"] not in UPSTREAM_WIDGET_RULES]
    assert not violations
