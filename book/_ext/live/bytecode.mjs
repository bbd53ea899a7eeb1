// Compile, once at build time, the bytecode of every module the live figures import, so
// that the reader's browser does not compile several thousand functions from source on
// every start (it halves Python's start and its imports), and find which packages they
// import at all.
//   node book/_ext/live/bytecode.mjs RUNTIME_DIR OUT_DIR
// Runs the live figures under Pyodide in Node as the worker does (runtime.py's
// manifest.json lists what they load), draws each explorer in both layouts, then writes:
//   OUT_DIR/live-stdlib.zip    Pyodide's python_stdlib.zip, each of its files as it is,
//                              plus a .pyc beside each standard module that was imported
//   OUT_DIR/live-bytecode.zip  a .pyc in __pycache__/ for each module of the packages and
//                              of rocketlib that was imported
//   OUT_DIR/live-packages.json the packages (keys of pyodide-lock.json) of which a module
//                              was imported, and the shared libraries they link to (OpenBLAS,
//                              under scipy): what a live figure needs to load (matplotlib's
//                              closure also holds fonttools and pytz, which it never imports
//                              to draw a PNG)
// Each .pyc is hash-based and checked: Python takes it only for the very source it was
// compiled from, and compiles the source as before where anything differs.
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";
import { fileURLToPath } from "node:url";

const require = createRequire(import.meta.url);
const [runtime, out] = process.argv.slice(2).map((p) => path.resolve(p));
const manifest = JSON.parse(fs.readFileSync(path.join(runtime, "manifest.json"), "utf8"));
const { loadPyodide } = require(path.join(runtime, "pyodide", "pyodide.js"));
const pyodide = await loadPyodide({ indexURL: path.join(runtime, "pyodide") + "/" });
await pyodide.loadPackage(manifest.packages, { messageCallback: () => {} });
await pyodide.loadPackage(manifest.wheels.map((w) => path.join(runtime, "wheels", w)),
  { messageCallback: () => {} });
if (manifest.fontcache) {
  pyodide.FS.writeFile("/tmp/fontlist.json", fs.readFileSync(path.join(runtime, manifest.fontcache)));
}
pyodide.globals.set("closure", manifest.packages);
// host.py's import_ambiance, as the worker's host calls it before a figure
pyodide.globals.set("host_source",
  fs.readFileSync(path.join(path.dirname(fileURLToPath(import.meta.url)), "host.py"), "utf8"));
pyodide.globals.set("lock", fs.readFileSync(path.join(runtime, "pyodide", "pyodide-lock.json"), "utf8"));
pyodide.runPython(fs.readFileSync(new URL("pyc_zip.py", import.meta.url), "utf8"));
const [stdlib, site, used] = pyodide.runPython(`
import importlib.util, io, json, os, shutil, sys, types, zipfile  # json, types: as host.py

folder = importlib.util.find_spec("matplotlib").submodule_search_locations[0]
if os.path.exists("/tmp/fontlist.json"):
    shutil.copy("/tmp/fontlist.json", os.path.join(folder, "fontlist.json"))

from rocketlib.widgets import EXPLORERS

host = types.ModuleType("live_host")
exec(host_source, host.__dict__)
host.import_ambiance()

for live in EXPLORERS.values():  # every figure, both layouts, a move and a refused value
    for narrow in (False, True):
        explorer = live.explorer(narrow=narrow)
        explorer.rgba()
        name = next(iter(explorer.controls))
        explorer.set(name, explorer.bounds(name)[1])
        explorer.set(name, "not a number")
        explorer.rgba()

files = imported_files()
stdlib, site = io.BytesIO(), io.BytesIO()
with zipfile.ZipFile(stdlib, "w", zipfile.ZIP_DEFLATED) as target:
    write_stdlib(target, files)
with zipfile.ZipFile(site, "w", zipfile.ZIP_DEFLATED) as target:
    for f in files:
        if f.startswith(SITE):
            with open(f, "rb") as source:
                target.writestr(entry(importlib.util.cache_from_source(f)[1:], EPOCH),
                                pyc(source.read(), f))
packages = json.loads(lock)["packages"]
used = {key for key in closure if any(name in sys.modules for name in packages[key]["imports"])}
libraries = used
while libraries:  # a shared library has no module to import: it comes with what links to it
    libraries = {dep for key in libraries for dep in packages[key]["depends"]
                 if packages[dep]["package_type"] == "shared_library"} - used
    used |= libraries
used = sorted(used)
[stdlib.getvalue(), site.getvalue(), json.dumps(used)]
`).toJs();
fs.mkdirSync(out, { recursive: true });
fs.writeFileSync(path.join(out, "live-stdlib.zip"), stdlib);
fs.writeFileSync(path.join(out, "live-bytecode.zip"), site);
fs.writeFileSync(path.join(out, "live-packages.json"), used + "\n");
