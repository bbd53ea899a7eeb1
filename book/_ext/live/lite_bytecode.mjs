// Compile, once at build time, the bytecode of what the book's JupyterLite kernel imports as
// it starts and what the book's notebooks import, so that the reader's browser does not
// compile IPython, numpy, matplotlib and rocketlib from source before the first verdict.
//   node book/_ext/live/lite_bytecode.mjs SPEC_JSON OUT_ZIP
// SPEC_JSON (written by lite.py): {"pyodide": the shipped Pyodide folder, "packages": what
// loadPyodide loads for the kernel (lite.py's PRELOAD), "wheels": the wheel files the kernel
// and the notebooks install (the kernel's own, and the book's, rocketlib's among them: the
// very files shipped), "imports": the notebooks' import statements, "sitecustomize": its
// file}. Under Pyodide in Node it starts the kernel's Python as JupyterLite does (import
// pyodide_kernel), runs the imports and formats a figure as the notebook shows one, then
// writes OUT_ZIP: Pyodide's python_stdlib.zip, each of its files as it is, with
//   - a .pyc beside each standard module that was imported (zipimport takes it);
//   - under site-bytecode/, a .pyc for each module imported from site-packages, at the path
//     where Python looks for it (site-bytecode/lib/python3.12/site-packages/.../__pycache__/),
//     but rocketlib.exercises' (the student edition's published-text check reads a .pyc's
//     strings as the compiler joins them; the exercises compile from source, as before);
//   - sitecustomize.py, whose loader reads those as Python imports (lite_sitecustomize.py).
// Each .pyc is hash-based and checked: Python takes it only for the very source it was
// compiled from. An import that fails here is named on stderr and left out.
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const [specFile, out] = process.argv.slice(2).map((p) => path.resolve(p));
const spec = JSON.parse(fs.readFileSync(specFile, "utf8"));
const { loadPyodide } = require(path.join(spec.pyodide, "pyodide.js"));
const pyodide = await loadPyodide({ indexURL: spec.pyodide + "/", packages: spec.packages });
const site = pyodide.runPython("import site; site.getsitepackages()[0]");
for (const wheel of spec.wheels) {
  pyodide.unpackArchive(new Uint8Array(fs.readFileSync(wheel)), "zip", { extractDir: site });
}
pyodide.globals.set("imports", spec.imports);
pyodide.globals.set("sitecustomize", fs.readFileSync(spec.sitecustomize, "utf8"));
pyodide.runPython(fs.readFileSync(new URL("pyc_zip.py", import.meta.url), "utf8"));
const zip = pyodide.runPython(`
import importlib.util, io, sys, zipfile

importlib.invalidate_caches()
import pyodide_kernel  # the kernel's start, as JupyterLite's worker does it

failed = []
for statement in imports:
    try:
        exec(statement, {})
    except Exception as error:  # not importable outside the browser: compiled there
        failed.append(f"{statement}: {error!r}")
import matplotlib.figure  # a figure shown as a cell's result: matplotlib_inline's PNG

figure = matplotlib.figure.Figure()
figure.add_subplot().plot([0, 1])
pyodide_kernel.ipython_shell.display_formatter.format(figure)

FOLDER = "site-bytecode"  # lite_sitecustomize.py's
files = imported_files()
target = io.BytesIO()
with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
    write_stdlib(z, files)
    z.writestr(entry("sitecustomize.py"), sitecustomize)
    for f in files:  # rocketlib.exercises left out, as from the live figures' bytecode
        if f.startswith(SITE) and not f.startswith(SITE + "rocketlib/exercises/"):
            with open(f, "rb") as source:
                z.writestr(entry(FOLDER + importlib.util.cache_from_source(f)),
                           pyc(source.read(), f))
for line in failed:
    print("not compiled:", line, file=sys.stderr)
target.getvalue()
`).toJs();
fs.writeFileSync(out, zip);
