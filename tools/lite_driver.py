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


def run_all(browser, name, store, seconds, look=10):
    """Run > Run All Cells, then File > Save: the notebook as run, read back from the browser.

    Cells below the first screen join the page only in idle time (JupyterLab's windowing), so
    the verdict comes from the saved notebook: every code cell run, or the error output where
    Run All stopped (read every ``look`` seconds while the kernel stays busy: a kernel can
    stay busy after an error). Returns (notebook, error outputs); TimeoutError after
    ``seconds``.
    """
    menu(browser, "Run", "Run All Cells")
    deadline = time.monotonic() + seconds
    while True:
        try:
            WebDriverWait(browser, min(max(deadline - time.monotonic(), 1), look),
                          poll_frequency=0.5).until(idle)
            done = True
        except TimeoutException:
            done = False
            if time.monotonic() > deadline:
                raise TimeoutError(f"{name}: Run All did not finish within {seconds} s") from None
        files(browser, store, "delete", name)
        menu(browser, "File", "Save Notebook")
        saved = WebDriverWait(browser, 30, poll_frequency=0.2).until(
            lambda d: files(d, store, "get", name))["content"]
        code = [c for c in saved["cells"] if c["cell_type"] == "code"]
        errors = [o for c in code for o in c["outputs"] if o["output_type"] == "error"]
        if errors or (done and all(c["execution_count"] for c in code)):
            return saved, errors
        if time.monotonic() > deadline:
            raise TimeoutError(f"{name}: Run All did not finish within {seconds} s")
