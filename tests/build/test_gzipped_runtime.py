"""The runtime files the live worker fetches gzipped unpack to the official bytes.

runtime.py writes ``pyodide.asm.wasm.gz`` and ``pyodide.asm.js.gz`` beside the plain files
(JupyterLite and Node take those); the worker unpacks the .gz and refuses bytes whose sha256
is not the one pins.toml gives the plain file. Checked here for both editions.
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
    assert set(compressed) == {"pyodide/pyodide.asm.wasm", "pyodide/pyodide.asm.js"}
    for plain, entry in compressed.items():
        pinned = PINS["pyodide"]["files"][plain.split("/")[-1]]
        assert entry["sha256"] == pinned
        packed = (live / entry["gz"]).read_bytes()
        assert hashlib.sha256(gzip.decompress(packed)).hexdigest() == pinned
        assert len(packed) < 0.4 * (live / plain).stat().st_size  # worth the unpacking
