"""Headless Chromium, started one way for every check, the PDF printer and the benchmarks.

``CHROMIUM`` and ``CHROMEDRIVER`` (environment variables, exported by the Makefile) name the
browser and its driver: Debian's ``chromium`` and ``chromium-driver`` by default; the GitHub
workflow points them at the runner image's Chrome. Every browser is started with the same
quiet flags: no first-run page and no requests of its own (the tests count every request a
page makes), in a profile of its own where one is given.
"""

from __future__ import annotations

import os
from pathlib import Path

CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
CHROMEDRIVER = Path(os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver"))
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync")


def installed() -> bool:
    """Whether both the browser and its driver are there."""
    return CHROMIUM.exists() and CHROMEDRIVER.exists()


def start(*, profile: Path | None = None, window: tuple[int, int] | None = None,
          logs: bool = False, flags: tuple[str, ...] = ()):
    """A new headless Chromium under Selenium.

    Parameters
    ----------
    profile : Path, optional
        Its user-data folder (a fresh one for a cold start); by default Chromium's own.
    window : (int, int), optional
        Window width and height [CSS px].
    logs : bool
        Keep the console and the network log for ``driver.get_log("browser" | "performance")``.
    flags : tuple of str
        More command-line flags.
    """
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in (*FLAGS, *flags):
        options.add_argument(flag)
    if profile is not None:
        options.add_argument(f"--user-data-dir={profile}")
    if window is not None:
        options.add_argument(f"--window-size={window[0]},{window[1]}")
    if logs:
        options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return webdriver.Chrome(options=options, service=Service(str(CHROMEDRIVER)))
