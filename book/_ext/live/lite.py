"""The book's notebooks in JupyterLite: Run All in the reader's browser, no install.

``build_lite`` runs ``jupyter lite build`` (jupyterlite-core with the Pyodide kernel)
into ``<outdir>/_lite``. Its contents are the reader notebooks, each with a first cell
(:func:`setup_cell`) that, under Pyodide only, installs rocketlib's own wheel by its
file name from the book's own site, and does nothing in any other Jupyter (a bare
``pip install rocketlib`` there would install whatever someone published on PyPI
under that name). The kernel takes Pyodide from the verified runtime in
``_static/live/pyodide/`` and its wheels from ``_static/live/wheels/``
(``disablePyPIFallback``: nothing from PyPI).

Notebooks a reader edits are kept in the browser's own storage for the site
(JupyterLite's contents in IndexedDB, per origin): nothing is sent anywhere, they
survive a reload, and clearing the site's data brings the book's versions back. A
saved copy hides the book's later versions, so each served notebook carries its
version (a digest of its cells) in its metadata, ``book_version``, and in
``book-versions.json``; ``book_version.js`` on the notebook page compares the two
and, where the reader's copy is of another version, says so and offers the book's,
keeping the reader's copy under another name.

The kernel (jupyterlite-pyodide-kernel 0.6.1) installs ssl, sqlite3, ipykernel, comm,
pyodide_kernel, jedi and ipython before it starts; the shipped Pyodide lock must list
each (``lite_pyodide_packages`` in pins.toml), or the start fails with the error shown
only in JupyterLite's log console. Those of the lock it installs one after another, each
a round of piplite's resolver; given to ``loadPyodide`` instead (:data:`PRELOAD`, with
what every notebook's first cell installs with rocketlib), they load in one batch as
Python starts, each checked against the lock's sha256, and the kernel skips its own
install of them. Python's standard library comes from ``lite-stdlib.zip``
(:func:`lite_stdlib`): each file as Pyodide ships it, with the bytecode of what the kernel
and the notebooks import, of the standard library and of site-packages, so that the reader's
browser does not compile IPython, numpy, matplotlib and rocketlib at each start. Where Node
is missing it is the live figures' ``live-stdlib.zip`` (the bytecode of what they import).
"""

from __future__ import annotations

import ast
import hashlib
import json
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import nbformat

from .runtime import CACHE, PINS

HERE = Path(__file__).parent
# the kernel's own wheels (ipykernel, piplite, pyodide_kernel), as jupyterlite-pyodide-kernel
# installs them beside its extension, and as the Lite build copies them to the site
KERNEL_WHEELS = (Path(sys.prefix) / "share" / "jupyter" / "labextensions" / "@jupyterlite"
                 / "pyodide-kernel-extension" / "static" / "pypi")

VERSION_KEY = "book_version"  # notebook metadata: the book's version of the notebook
VERSIONS = "book-versions.json"  # notebook file name -> its version, beside the app pages
VERSION_SCRIPT = Path(__file__).with_name("book_version.js")


def setup_cell(wheel: str) -> dict:
    """The first cell of each JupyterLite notebook: rocketlib's wheel ``wheel``, in Pyodide only.

    The kernel's script lies in the book's ``_lite/`` folder, beside ``_static/``: the
    wheel's address follows from it, wherever the book is hosted.
    """
    source = (
        "# Run this cell first (Run All does). In the book's JupyterLite it installs the\n"
        "# book's own rocketlib into this page's Python, from the book's site. Anywhere\n"
        "# else it does nothing: there, install rocketlib from the same wheel,\n"
        f"#   pip install <the book's address>/_static/live/wheels/{wheel}\n"
        "import sys\n"
        "\n"
        'if sys.platform == "emscripten":\n'
        "    import piplite\n"
        "    from js import location  # the kernel's script, under the book's _lite/\n"
        "\n"
        '    book = location.href.split("/_lite/")[0]\n'
        f'    await piplite.install(f"{{book}}/_static/live/wheels/{wheel}")\n'
        "    # matplotlib's font cache, made with the book: without it the first figure\n"
        "    # spends seconds building one, and says so in red\n"
        "    import importlib.util\n"
        "\n"
        "    from pyodide.http import pyfetch\n"
        "\n"
        '    fonts = await pyfetch(f"{book}/_static/live/fontlist.json")\n'
        '    mpl = importlib.util.find_spec("matplotlib").submodule_search_locations[0]\n'
        "    if fonts.ok:\n"
        '        with open(f"{mpl}/fontlist.json", "wb") as f:\n'
        "            f.write(await fonts.bytes())\n"
    )
    return {"cell_type": "code", "execution_count": None, "id": "live-setup", "metadata": {},
            "outputs": [], "source": source}


def version(nb: dict) -> str:
    """The book's version of a notebook: a digest of the kind and source of its cells."""
    cells = [(c["cell_type"], "".join(c["source"])) for c in nb["cells"]]
    return hashlib.sha256(json.dumps(cells, ensure_ascii=False).encode()).hexdigest()[:16]


AUTOSAVE_S = 5  # JupyterLite saves a notebook's edits this many seconds after they are made
# Loaded by loadPyodide as the kernel's Python starts: what the kernel's worker would install
# itself, by these very names (micropip, then by piplite ssl, sqlite3, jedi, ipython; its
# ipykernel, comm and pyodide_kernel are not in Pyodide's lock and come from its own index),
# then what rocketlib's wheel needs of Pyodide's packages (pins.toml [book]).
PRELOAD = ["micropip", "ssl", "sqlite3", "jedi", "ipython", *PINS["book"]["pyodide_packages"]]


def _config(runtime: str, stdlib: str | None) -> dict:
    options = {"packages": PRELOAD}
    if stdlib:  # an option whose name ends in URL is taken relative to _lite/
        options["stdLibURL"] = f"../{runtime}/{stdlib}"
    return {
        "jupyter-lite-schema-version": 0,
        "jupyter-config-data": {
            "appName": "Rocket Vehicle Dynamics",
            "litePluginSettings": {
                "@jupyterlite/pyodide-kernel-extension:kernel": {
                    # app pages sit one level below _lite/, next to _static/
                    "pyodideUrl": f"../../{runtime}/pyodide/pyodide.js",
                    "disablePyPIFallback": True,
                    "loadPyodideOptions": options,
                }
            },
            # Every cell on the page (those below the first screen attached in idle time),
            # not only those in view (JupyterLab's "full"): the browser's find searches the
            # whole notebook, and an explorer's controls stay on the page when scrolled past.
            #
            # Edits saved to the browser's storage 5 s after they are made (JupyterLab saves
            # every 120 s), so a reload or a closed tab loses at most those seconds.
            "settingsOverrides": {
                "@jupyterlab/notebook-extension:tracker": {"windowingMode": "defer"},
                "@jupyterlab/docmanager-extension:plugin": {"autosave": True,
                                                            "autosaveInterval": AUTOSAVE_S},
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
        rocketlib = next(w for w in wheels if w.startswith("rocketlib-"))
        versions = {}
        for path in notebooks:
            nb = nbformat.read(path, as_version=4)
            nb.cells.insert(0, nbformat.from_dict(setup_cell(rocketlib)))
            nb.metadata[VERSION_KEY] = versions[path.name] = version(nb)
            nbformat.validate(nb)
            # Sources and output texts as single strings, as a Jupyter server sends them:
            # JupyterLite serves the file as it is, and JupyterLab's front end (its table of
            # contents, the running-cell marks) breaks on nbformat's on-disk lists of lines.
            (contents / path.name).write_text(
                json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        relative = runtime_dir.relative_to(outdir).as_posix()
        stdlib = lite_stdlib(runtime_dir, sorted(contents.glob("*.ipynb")), wheels)
        (lite_dir / "jupyter-lite.json").write_text(
            json.dumps(_config(relative, stdlib), indent=1))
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
    _add_version_check(target, versions)
    return target


def imports(notebooks: list[Path]) -> list[str]:
    """The import statements of the notebooks' code cells (the setup cell's left out), sorted."""
    found = set()
    for path in notebooks:
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type != "code" or cell.get("id") == "live-setup":
                continue
            try:
                tree = ast.parse(cell.source)
            except SyntaxError:  # a magic or a top-level await: its imports compile in the browser
                continue
            found |= {ast.unparse(node) for node in ast.walk(tree)  # absolute imports only
                      if isinstance(node, ast.Import)
                      or isinstance(node, ast.ImportFrom) and not node.level}
    return sorted(found)


def _contents(wheel: Path) -> str:
    """A digest of a wheel's files and their bytes, not of its dates (a rebuilt wheel's differ)."""
    digest = hashlib.sha256()
    with zipfile.ZipFile(wheel) as z:
        for info in sorted(z.infolist(), key=lambda i: i.filename):
            digest.update(info.filename.encode() + b"\0" + z.read(info) + b"\0")
    return digest.hexdigest()


def lite_stdlib(runtime_dir: Path, notebooks: list[Path], wheels: list[str]) -> str | None:
    """The kernel's standard library with the bytecode of what it imports, built and cached.

    ``lite_bytecode.mjs`` builds it under Pyodide in Node (about 40 s) from the shipped
    Pyodide, the kernel's wheels and the book's (rocketlib's as this edition ships it), and
    the notebooks' import statements; it is cached under a key of all of those. Returns its
    path relative to ``runtime_dir``: the live figures' ``live-stdlib.zip`` where Node is
    missing, None where that is missing too.
    """
    runtime_dir = runtime_dir.resolve()
    kernel = sorted(KERNEL_WHEELS.glob("*.whl"))
    spec = {"packages": PRELOAD,
            "wheels": [str(w) for w in kernel if not w.name.startswith("widgetsnbextension-")]
            + [str(runtime_dir / "wheels" / w) for w in wheels],
            "imports": imports(notebooks)}
    digest = hashlib.sha256(json.dumps(
        [PINS["pyodide"]["files"]["pyodide-lock.json"], spec["packages"], spec["imports"],
         [_contents(Path(w)) for w in spec["wheels"]]]).encode())
    for script in ("lite_bytecode.mjs", "pyc_zip.py", "lite_sitecustomize.py"):
        digest.update((HERE / script).read_bytes())
    cached = CACHE / "lite-bytecode" / digest.hexdigest()[:16] / "lite-stdlib.zip"
    if not cached.is_file() or cached.is_symlink():
        if shutil.which("node") is None or not kernel:
            bytecode = json.loads((runtime_dir / "manifest.json").read_text()).get("bytecode")
            return bytecode and bytecode["stdlib"]
        with tempfile.TemporaryDirectory() as tmp:
            spec_file, built = Path(tmp) / "spec.json", Path(tmp) / cached.name
            spec_file.write_text(json.dumps({
                **spec, "pyodide": str(runtime_dir / "pyodide"),
                "sitecustomize": str(HERE / "lite_sitecustomize.py")}))
            done = subprocess.run(["node", str(HERE / "lite_bytecode.mjs"), str(spec_file),
                                   str(built)], capture_output=True, text=True)
            if done.returncode:
                raise RuntimeError(f"compiling the JupyterLite kernel's bytecode failed:\n"
                                   f"{done.stderr[-1500:]}")
            shutil.rmtree(cached.parent, ignore_errors=True)
            cached.parent.mkdir(parents=True)
            shutil.copy2(built, cached)
    shutil.copy2(cached, runtime_dir / "pyodide" / cached.name)
    return f"pyodide/{cached.name}"


def _add_version_check(target: Path, versions: dict) -> None:
    """The versions of the served notebooks, and the script that compares a saved copy's."""
    (target / VERSIONS).write_text(json.dumps(versions, indent=1, sort_keys=True) + "\n",
                                   encoding="utf-8")
    shutil.copy2(VERSION_SCRIPT, target / VERSION_SCRIPT.name)
    page = target / "notebooks" / "index.html"
    html = page.read_text(encoding="utf-8")
    page.write_text(html.replace(
        "</head>", f'  <script src="../{VERSION_SCRIPT.name}" defer></script>\n  </head>', 1),
        encoding="utf-8")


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
