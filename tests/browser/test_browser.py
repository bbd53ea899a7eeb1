"""The built book as readers see it: headless Chromium opens every page of _build/html.

`make browser` (part of `make test`, after `make book`) serves _build/html on 127.0.0.1 and
checks on every page: no console error; every request goes to that server and succeeds
(nothing from any other host: MathJax and all scripts are in the build); every image and
stylesheet loads; every math element is typeset by MathJax and no raw TeX is left in the
text; no widget placeholder or widget text repr shows, and each interactive figure's section
shows an image; every link into the book resolves, down to its #fragment. Print media hides
the navigation. Full-page screenshots, light and dark, go to _build/screenshots/.

Interactive figures, by convention: the widget cell calls a `*_explorer(...)` function and is
tagged `remove-output`; the static figure at the default settings is a cell output in the
same section, shown (not inside a collapsed solution).
"""

import base64
import http.server
import json
import re
import threading
import urllib.error
import urllib.request
from functools import cache, partial
from pathlib import Path
from urllib.parse import unquote, urldefrag, urljoin

import pytest
from bs4 import BeautifulSoup
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SCREENSHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
WIDTH = 1280
# index.html only redirects to the root page; _static/ and _sources/ hold no pages
PAGES = sorted(
    path.relative_to(HTML).as_posix()
    for path in HTML.rglob("*.html")
    if not path.relative_to(HTML).parts[0].startswith("_") and path.name != "index.html"
)
RAW_TEX = re.compile(r"\$\$|\\frac|\\\(|\\\[|\\begin\{")
# URLs served by the browser itself, not fetched from a host
INTERNAL = ("data:", "blob:", "about:", "chrome:", "chrome-extension:", "devtools:")
WIDGET_REPR = re.compile(r"\b[A-Z]\w*\((children|value|description|layout)=")

pytestmark = pytest.mark.skipif(
    not (CHROMIUM.exists() and CHROMEDRIVER.exists()),
    reason="browser test skipped: /usr/bin/chromium and /usr/bin/chromedriver not installed",
)

WAIT_UNTIL_RENDERED = """
const done = arguments[arguments.length - 1];
const startup = window.MathJax && window.MathJax.startup;
Promise.resolve(startup && startup.promise)
  .then(() => document.fonts.ready)
  .then(() => Promise.all([...document.images].map((img) => img.complete
      || new Promise((resolve) => { img.onload = img.onerror = resolve; }))))
  .then(() => done(null), (error) => done(String(error)));
"""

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

NAVIGATION_SHOWN_IN_PRINT = """
return ['.bd-header', '.bd-sidebar-primary', '.bd-sidebar-secondary', '.bd-footer']
  .filter((selector) => [...document.querySelectorAll(selector)]
    .some((e) => getComputedStyle(e).display !== 'none'));
"""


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
def browser(tmp_path_factory):
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in (
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    driver = webdriver.Chrome(options=options, service=Service(str(CHROMEDRIVER)))
    yield driver
    driver.quit()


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
    soup = BeautifulSoup(body, "html.parser")
    return status, frozenset(tag["id"] for tag in soup.find_all(id=True))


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


def set_viewport(browser, height):
    browser.execute_cdp_cmd(
        "Emulation.setDeviceMetricsOverride",
        {"width": WIDTH, "height": height, "deviceScaleFactor": 1, "mobile": False},
    )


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
    save_screenshot(browser, screenshots / f"{name}.png")
    browser.execute_script("document.documentElement.dataset.theme = 'dark'")
    save_screenshot(browser, screenshots / f"{name}-dark.png")
    browser.execute_script("document.documentElement.dataset.theme = 'light'")


@pytest.mark.parametrize("page", PAGES)
def test_page(page, server, browser, screenshots):
    browser.get_log("browser")
    browser.get_log("performance")
    url = urljoin(server, page)
    open_full_page(browser, url)
    save_screenshots(browser, page, screenshots)
    found = browser.execute_script(INSPECT_PAGE)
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

    own_links = {link for link in found["links"] if link.startswith(server)}
    assert not sorted(link for link in own_links if not resolves(link)), "links that do not resolve"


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
