"""The runtime file the live worker fetches gzipped unpacks to the official bytes.

runtime.py writes ``pyodide.asm.js.gz`` beside the plain file (JupyterLite and Node take
that); the worker unpacks the .gz and refuses bytes whose sha256 is not the one pins.toml
gives the plain file. ``pyodide.asm.wasm`` it takes plain, through the browser's HTTP cache
(where Chromium keeps the code it compiled), with the pinned sha256 as the fetch's integrity:
no .gz of it is shipped. Checked here for both editions.
"""

import gzip
import hashlib
import json
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PINS = tomllib.loads((ROOT / "book" / "_ext" / "live" / "pins.toml").read_text())
LIVE = [ROOT / "_build" / "html" / "_static" / "live",
        ROOT / "_build" / "student" / "html" / "_static" / "live"]


@pytest.mark.parametrize("live", LIVE, ids=["book", "student"])
def test_each_gzipped_file_unpacks_to_the_pinned_bytes(live):
    if not (live / "manifest.json").exists():
        pytest.skip("built without the live runtime")
    compressed = json.loads((live / "manifest.json").read_text())["compressed"]
    assert set(compressed) == {"pyodide/pyodide.asm.js"}
    for plain, entry in compressed.items():
        pinned = PINS["pyodide"]["files"][plain.split("/")[-1]]
        assert entry["sha256"] == pinned
        packed = (live / entry["gz"]).read_bytes()
        assert hashlib.sha256(gzip.decompress(packed)).hexdigest() == pinned
        assert len(packed) < 0.4 * (live / plain).stat().st_size  # worth the unpacking


@pytest.mark.parametrize("live", LIVE, ids=["book", "student"])
def test_the_webassembly_is_shipped_plain_with_its_pinned_sha256(live):
    if not (live / "manifest.json").exists():
        pytest.skip("built without the live runtime")
    entry = json.loads((live / "manifest.json").read_text())["wasm"]
    assert entry == {"file": "pyodide/pyodide.asm.wasm",
                     "sha256": PINS["pyodide"]["files"]["pyodide.asm.wasm"]}
    assert hashlib.sha256((live / entry["file"]).read_bytes()).hexdigest() == entry["sha256"]
    assert not (live / "pyodide" / "pyodide.asm.wasm.gz").exists()
