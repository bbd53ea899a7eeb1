"""JupyterLite in Selenium, driven as a reader drives it: its menus, Run All, the saved notebook.

Used by the browser tests (``make test-live``) and by ``make bench-lite-browser``. JupyterLite
keeps a notebook the reader saved in the browser's IndexedDB, in a database named after the
site's path (``JupyterLite Storage - /course/_lite/``); :func:`storage` finds it.
"""

from __future__ import annotations

import time

from selenium.common.exceptions import TimeoutException
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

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
_STORAGE = """
const done = arguments[arguments.length - 1];
indexedDB.databases().then((all) => done(all.map((db) => db.name)
  .filter((name) => name.startsWith("JupyterLite Storage"))));
"""
_IDLE = """
const s = document.querySelector('.jp-Notebook-ExecutionIndicator');
return s !== null && s.dataset.status === 'idle' && ![...document.querySelectorAll(
  '.jp-InputArea-prompt')].some(e => e.textContent.includes('*'));
"""


def open_from_its_page(browser, url, name):
    """Follow the launcher link of notebook ``name``'s page (the book served at ``url``).

    Returns when the link was followed (``time.perf_counter``), once the notebook's cells
    are on the page; AssertionError if the launcher stays hidden (live.js did not run).
    """
    browser.get(url + f"book/{name.removesuffix('.ipynb')}.html")
    link = browser.find_element(By.CSS_SELECTOR, f'[data-live-notebook="{name}"]')
    assert link.is_displayed(), "the notebook launcher stays hidden: live.js did not run"
    followed = time.perf_counter()
    browser.get(link.get_attribute("href"))
    WebDriverWait(browser, 120).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".jp-Cell"))
    return followed


def storage(browser, seconds=30):
    """The name of the IndexedDB database that holds the open JupyterLite's files."""
    names = WebDriverWait(browser, seconds, poll_frequency=0.2).until(
        lambda d: d.execute_async_script(_STORAGE))
    if len(names) != 1:
        raise RuntimeError(f"expected one JupyterLite store, found {names}")
    return names[0]


def files(browser, store, action, key=None, value=None):
    """get / put / delete / clear in the store of saved files (``store``: its database)."""
    return browser.execute_async_script(_FILES, store, action, key, value)


def menu(browser, name, item):
    """Choose name > item from JupyterLite's menu bar, as a reader does."""
    WebDriverWait(browser, 30).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-MenuBar-item")
        if e.text == name])[0].click()
    WebDriverWait(browser, 10).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-Menu-item")
        if e.text.startswith(item)])[0].click()


def idle(browser):
    """Whether the kernel is idle with no cell waiting to run."""
    return browser.execute_script(_IDLE)


def _newer(browser, store, name, than, seconds):
    """The saved copy of ``name`` once its ``last_modified`` is not ``than`` (None: not yet)."""
    try:
        return WebDriverWait(browser, seconds, poll_frequency=0.5).until(
            lambda d: (kept := files(d, store, "get", name)) and kept["last_modified"] != than
            and kept)
    except TimeoutException:
        return None


def run_all(browser, name, store, seconds, look=10):
    """Run > Run All Cells: the notebook as run, read back from what the browser saved.

    Cells below the first screen join the page only in idle time (JupyterLab's windowing), so
    the verdict comes from the saved notebook: every code cell run, or the error output where
    Run All stopped (read every ``look`` seconds while the kernel stays busy: a kernel can
    stay busy after an error). Returns (notebook, error outputs, end), ``end`` being the
    ``time.perf_counter()`` at which the kernel was first seen idle (or the error read);
    TimeoutError after ``seconds``.

    The saved copy is the page's own autosave where it keeps one newer than the last read
    (the book saves every few seconds); File > Save Notebook is chosen only where it does not
    (an older book). The copy is never deleted to see a save land. Before each save JupyterLab
    checks that no other writer changed the file since its own last save, and asks ("File
    Changed", a dialog over the menus) where it finds one: a deleted copy, or a save asked for
    while the autosave's own is under way, can look like one (seen once, in CI).
    """
    read = (files(browser, store, "get", name) or {}).get("last_modified")  # the copy last read
    menu(browser, "Run", "Run All Cells")
    deadline = time.monotonic() + seconds
    end = None
    while True:
        if not idle(browser):  # idle a moment between two cells is not the end
            end = None
        try:
            WebDriverWait(browser, min(max(deadline - time.monotonic(), 1), look),
                          poll_frequency=0.5).until(idle)
            done = True
            end = end or time.perf_counter()
        except TimeoutException:
            done = False
            if time.monotonic() > deadline:
                raise TimeoutError(f"{name}: Run All did not finish within {seconds} s") from None
        kept = _newer(browser, store, name, read, look if done else 0.5)
        if kept is None:
            menu(browser, "File", "Save Notebook")
            kept = _newer(browser, store, name, read, 30)
            if kept is None:
                raise TimeoutError(f"{name}: File > Save Notebook saved nothing within 30 s")
        read, saved = kept["last_modified"], kept["content"]
        code = [c for c in saved["cells"] if c["cell_type"] == "code"]
        errors = [o for c in code for o in c["outputs"] if o["output_type"] == "error"]
        if errors or (done and all(c["execution_count"] for c in code)):
            return saved, errors, end or time.perf_counter()
        if time.monotonic() > deadline:
            raise TimeoutError(f"{name}: Run All did not finish within {seconds} s")
