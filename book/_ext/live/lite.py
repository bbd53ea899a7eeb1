"""The book's notebooks in JupyterLite: Run All in the reader's browser, no install.

``build_lite`` runs ``jupyter lite build`` (jupyterlite-core with the Pyodide kernel)
into ``<outdir>/_lite``. Its contents are the reader notebooks, each with a first cell
that installs rocketlib into the browser's Python from the book's own site; its
kernel takes Pyodide from the verified runtime in ``_static/live/pyodide/`` and its
wheels from ``_static/live/wheels/`` (``disablePyPIFallback``: nothing from PyPI).
Notebooks a reader edits are kept in the browser's own storage for the site
(JupyterLite's contents in IndexedDB, per origin): nothing is sent anywhere, they
survive a reload, and clearing the site's data brings the book's versions back.

The kernel (jupyterlite-pyodide-kernel 0.6.1) installs ssl, sqlite3, ipykernel, comm,
pyodide_kernel, jedi and ipython before it starts; the shipped Pyodide lock must list
each (``lite_pyodide_packages`` in pins.toml), or the start fails with the error shown
only in JupyterLite's log console.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat

SETUP_CELL = {
    "cell_type": "code",
    "execution_count": None,
    "id": "live-setup",
    "metadata": {},
    "outputs": [],
    "source": (
        "# Runs in your browser: installs rocketlib (and ipywidgets) into this page's Python,\n"
        "# from the book's own site. Run it first (Run All does).\n"
        "%pip install -q rocketlib"
    ),
}


def _config(runtime: str) -> dict:
    return {
        "jupyter-lite-schema-version": 0,
        "jupyter-config-data": {
            "appName": "Rocket Vehicle Dynamics",
            "litePluginSettings": {
                "@jupyterlite/pyodide-kernel-extension:kernel": {
                    # app pages sit one level below _lite/, next to _static/
                    "pyodideUrl": f"../../{runtime}/pyodide/pyodide.js",
                    "disablePyPIFallback": True,
                }
            },
        },
    }


def build_lite(outdir: Path, notebooks: list[Path], runtime_dir: Path, wheels: list[str]) -> Path:
    """Build JupyterLite into ``outdir/_lite``; return that folder."""
    target = outdir / "_lite"
    with tempfile.TemporaryDirectory() as tmp:
        contents, lite_dir = Path(tmp) / "contents", Path(tmp) / "lite"
        contents.mkdir()
        lite_dir.mkdir()
        for path in notebooks:
            nb = nbformat.read(path, as_version=4)
            nb.cells.insert(0, nbformat.from_dict(SETUP_CELL))
            nbformat.validate(nb)
            # Sources and output texts as single strings, as a Jupyter server sends them:
            # JupyterLite serves the file as it is, and JupyterLab's front end (its table of
            # contents, the running-cell marks) breaks on nbformat's on-disk lists of lines.
            (contents / path.name).write_text(
                json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        relative = runtime_dir.relative_to(outdir).as_posix()
        (lite_dir / "jupyter-lite.json").write_text(json.dumps(_config(relative), indent=1))
        command = [sys.executable, "-m", "jupyterlite_core", "build", "--lite-dir", str(lite_dir),
                   "--contents", str(contents), "--output-dir", str(target),
                   "--apps", "notebooks", "--apps", "tree", "--no-sourcemaps",
                   "--no-unused-shared-packages"]
        for wheel in wheels:
            command += ["--piplite-wheels", str(runtime_dir / "wheels" / wheel)]
        shutil.rmtree(target, ignore_errors=True)
        done = subprocess.run(command, capture_output=True, text=True, cwd=tmp)
        if done.returncode:
            raise RuntimeError(
                f"jupyter lite build failed:\n{done.stdout[-1500:]}{done.stderr[-1500:]}")
    _link_icons(target)
    return target


def _link_icons(target: Path) -> None:
    """Give each app page an explicit icon link.

    JupyterLite's pages set their icon from script only, so the browser first asks for
    ``/favicon.ico`` at the root of the host, outside the book's sub-path.
    """
    for page in [target / "index.html", *target.glob("*/index.html")]:
        html = page.read_text(encoding="utf-8")
        if 'rel="icon"' in html or "<head>" not in html:
            continue
        icon = page.parent / "favicon.ico"
        if not icon.exists():
            icon = target / "static" / "favicons" / "favicon.ico"
        if icon.exists():
            href = icon.relative_to(page.parent).as_posix() if icon.is_relative_to(
                page.parent) else "../" + icon.relative_to(target).as_posix()
            page.write_text(html.replace(
                "<head>", f'<head>\n    <link rel="icon" href="{href}" />', 1), encoding="utf-8")
