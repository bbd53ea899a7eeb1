"""The live book's path as it was before issue 16, rebuilt from git, to measure beside today's.

``make bench-live`` and ``make bench-live-browser`` measure the old and the new live paths in
one run. The old one is taken from a commit (``LIVE_BASELINE`` in the Makefile: the last one
before the live figures were made light): its live.js, live.css, worker.js and host.py, a
rocketlib wheel built from its sources, and a manifest.json that loads what it loaded
(numpy, scipy, matplotlib, IPython, traitlets and their closure; ipywidgets, comm and
ambiance). Every file of it that is not rocketlib's or the old scripts comes from the verified
cache (``.cache/live``), as the book's own runtime does.

Usage::

    python benchmarks/live_baseline.py REV OUT_DIR             # OUT_DIR/wheels, scripts, manifest
    python benchmarks/live_baseline.py REV OUT_DIR --site HTML  # and OUT_DIR/site: HTML with them
"""

from __future__ import annotations

import argparse
import io
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

from live import runtime  # book/_ext/live: make puts book/_ext on PYTHONPATH

ROOT = Path(__file__).resolve().parents[1]

SCRIPTS = ("live.js", "live.css", "worker.js", "host.py")
# What the old worker loaded (its pins.toml [book]): these and their closure
OLD_PACKAGES = ["numpy", "scipy", "matplotlib", "ipython", "traitlets"]
OLD_WHEELS = ["ipywidgets-8.1.9-py3-none-any.whl", "comm-0.2.3-py3-none-any.whl",
              "ambiance-1.3.1-py3-none-any.whl"]
# and what it shipped besides, for JupyterLite
OLD_LITE_PACKAGES = ["micropip", "ssl", "jedi"]
OLD_LITE_WHEELS = ["jupyterlab_widgets-3.0.17-py3-none-any.whl"]
# The old page named the explorer function on the button (data-explorer)
OLD_EXPLORERS = {"fig-13-3": "gravity_turn_explorer", "fig-13-4": "payload_ratio_explorer",
                 "fig-13-8": "stage_count_explorer"}


def _git(*args, **kwargs):
    return subprocess.run(["git", *args], cwd=ROOT, check=True, capture_output=True, **kwargs)


def build(rev: str, out: Path) -> dict:
    """The old scripts, wheels and manifest in ``out``; the manifest."""
    runtime.fetch(tests=True)  # ambiance: a test wheel of today's pins
    (out / "wheels").mkdir(parents=True, exist_ok=True)
    for name in SCRIPTS:
        (out / name).write_bytes(_git("show", f"{rev}:book/_ext/live/{name}").stdout)
    with tempfile.TemporaryDirectory() as tmp:
        archive = _git("archive", "--format=tar", rev, "rocketlib", "pyproject.toml",
                       "README.md").stdout
        source = Path(tmp) / "src"
        source.mkdir()
        with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
            tar.extractall(source, filter="data")
        subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                        "--no-build-isolation", "-w", str(out / "wheels"), str(source)],
                       check=True, capture_output=True)
    wheel = next((out / "wheels").glob("rocketlib-*.whl")).name
    for name in OLD_WHEELS:
        shutil.copy2(runtime.CACHE / "wheels" / name, out / "wheels" / name)
    official = runtime.lock()
    manifest = {"pyodide": runtime.PINS["pyodide"]["version"],
                "packages": runtime.closure(OLD_PACKAGES, official["packages"]),
                "wheels": OLD_WHEELS + [wheel], "fontcache": "fontlist.json"}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    # what its build shipped in _static/live: the core, the closure, the wheels, the scripts
    shipped = [runtime.CACHE / "core" / name for name in runtime.PINS["pyodide"]["files"]]
    shipped += [runtime.CACHE / "packages" / official["packages"][key]["file_name"]
                for key in runtime.closure(OLD_PACKAGES + OLD_LITE_PACKAGES,
                                           official["packages"])]
    shipped += [out / "wheels" / w for w in manifest["wheels"]]
    shipped += [runtime.CACHE / "wheels" / w for w in OLD_LITE_WHEELS]
    shipped += [out / name for name in SCRIPTS]
    return {**manifest, "shipped_bytes": sum(p.stat().st_size for p in shipped)}


def site(html: Path, out: Path) -> Path:
    """``out``/site: the built book with the old live path in ``_static/live``.

    Files are hard links to the build's, except those replaced (unlinked first, so the
    build is never written through).
    """
    target = out / "site"
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(html, target, copy_function=os.link)
    live = target / "_static" / "live"
    for path in [*(out / n for n in (*SCRIPTS, "manifest.json")), *(out / "wheels").iterdir()]:
        dest = live / path.relative_to(out)
        dest.unlink(missing_ok=True)
        shutil.copy2(path, dest)
    for page in target.glob("book/*.html"):
        text = page.read_text(encoding="utf-8")
        if "data-live-figure" not in text:
            continue
        for figure_id, explorer in OLD_EXPLORERS.items():
            text = text.replace(f'data-figure-id="{figure_id}"',
                                f'data-explorer="{explorer}" data-figure-id="{figure_id}"')
        page.unlink()
        page.write_text(text, encoding="utf-8")
    return target


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev")
    parser.add_argument("out", type=Path)
    parser.add_argument("--site", type=Path, help="the built book (_build/html) to copy")
    args = parser.parse_args()
    manifest = build(args.rev, args.out)
    print(f"old live path of {args.rev}: {len(manifest['packages'])} packages, "
          f"{len(manifest['wheels'])} wheels, in {args.out}")
    if args.site:
        print(f"old site: {site(args.site, args.out)}")


if __name__ == "__main__":
    main()
