"""The browser every test of tests/browser drives: one headless Chromium per test module.

Started by tools/chromium.py, as the PDF printer and the benchmarks start theirs: a fresh
profile (nothing kept from an earlier run, so every start is cold), a laptop-sized window,
the console and network logs kept (the tests read every request and console message).
"""

import chromium
import pytest

WINDOW = (1280, 900)  # CSS px


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    driver = chromium.start(profile=tmp_path_factory.mktemp("chromium-profile"), window=WINDOW,
                            logs=True)
    driver.set_script_timeout(120)
    yield driver
    driver.quit()
