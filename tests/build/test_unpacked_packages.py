"""The package files the live worker unpacks itself are plain wheels it can unpack as they are.

worker.js puts the figures' packages (``manifest.bytecode.load``) and the pure-Python wheels
into site-packages with ``pyodide.unpackArchive``, not ``loadPackage``, so that a shared
library is compiled only when Python imports it. unpackArchive extracts the archive as it is:
it would leave a wheel's ``.data`` directory in site-packages instead of installing it, and
it has no installer's checks on a member's path. So each of these files must be a wheel with
no ``.data`` directory and only relative paths that stay inside site-packages. Checked here
for both editions, with the name each is noted under in ``pyodide.loadedPackages``: the
lock's own (Pillow, not the key pillow), which a later ``loadPackage`` looks for.
"""

import json
import zipfile
from pathlib import Path, PurePosixPath

import pytest

ROOT = Path(__file__).resolve().parents[2]
LIVE = [ROOT / "_build" / "html" / "_static" / "live",
        ROOT / "_build" / "student" / "html" / "_static" / "live"]


def unpacked_files(live):
    """The files the worker unpacks with unpackArchive (shared libraries load by name)."""
    manifest = json.loads((live / "manifest.json").read_text())
    entries = [p for p in manifest["bytecode"]["load"] if "library" not in p]
    return ([live / "pyodide" / p["file"] for p in entries]
            + [live / "wheels" / w for w in manifest["wheels"]])


@pytest.mark.parametrize("live", LIVE, ids=["book", "student"])
def test_each_unpacked_file_is_a_wheel_that_needs_no_installer(live):
    if not (live / "manifest.json").exists():
        pytest.skip("built without the live runtime")
    files = unpacked_files(live)
    assert any(f.name.startswith("numpy-") for f in files)  # the list is the figures' packages
    for wheel in files:
        assert wheel.suffix == ".whl", wheel.name
        with zipfile.ZipFile(wheel) as archive:
            names = archive.namelist()
        dist_info = {n.split("/")[0] for n in names if n.split("/")[0].endswith(".dist-info")}
        assert len(dist_info) == 1, (wheel.name, dist_info)
        for name in names:
            path = PurePosixPath(name)
            assert not path.is_absolute() and ".." not in path.parts, (wheel.name, name)
            assert not path.parts[0].endswith(".data"), (wheel.name, name)


@pytest.mark.parametrize("live", LIVE, ids=["book", "student"])
def test_each_unpacked_package_is_noted_under_the_name_loadPackage_looks_for(live):
    if not (live / "manifest.json").exists():
        pytest.skip("built without the live runtime")
    lock = json.loads((live / "pyodide" / "pyodide-lock.json").read_text())["packages"]
    by_file = {p["file_name"]: p["name"] for p in lock.values()}
    entries = json.loads((live / "manifest.json").read_text())["bytecode"]["load"]
    assert {p["file"]: p["name"] for p in entries} == {p["file"]: by_file[p["file"]]
                                                      for p in entries}
    assert "Pillow" in {p["name"] for p in entries}  # where the name is not the key
