// The book's JupyterLite kernel started under Pyodide in Node, as its worker starts it, to see
// which modules Python compiles from source (tests/build/test_lite_bytecode.py).
//   node tests/pyodide/lite_start.mjs SITE_HTML
// SITE_HTML: a built edition's html folder. Python starts with the standard library and the
// packages that _lite/jupyter-lite.json gives loadPyodide, the kernel's wheels and the book's
// are put in site-packages (as piplite installs them), then the kernel is imported, and what
// the notebooks import of rocketlib. Prints JSON: {"compiled": the modules imported from
// site-packages that Python compiled from source, "imported": how many were imported}.
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const html = path.resolve(process.argv[2]);
const lite = path.join(html, "_lite");
const config = JSON.parse(fs.readFileSync(path.join(lite, "jupyter-lite.json"), "utf8"));
const kernel = config["jupyter-config-data"].litePluginSettings[
  "@jupyterlite/pyodide-kernel-extension:kernel"];
const indexURL = path.join(lite, "notebooks", path.dirname(kernel.pyodideUrl)) + "/";
const options = kernel.loadPyodideOptions;
const { loadPyodide } = require(path.join(indexURL, "pyodide.js"));
const pyodide = await loadPyodide({ indexURL, packages: options.packages,
  stdLibURL: path.join(lite, options.stdLibURL) });
const pypi = path.join(lite, "extensions", "@jupyterlite", "pyodide-kernel-extension", "static",
  "pypi");
const wheels = [
  ...fs.readdirSync(pypi).filter((f) => /^(ipykernel|piplite|pyodide_kernel)-.*\.whl$/.test(f))
    .map((f) => path.join(pypi, f)),
  ...fs.readdirSync(path.join(lite, "pypi")).filter((f) => f.endsWith(".whl"))
    .map((f) => path.join(lite, "pypi", f))];
const site = pyodide.runPython("import site; site.getsitepackages()[0]");
for (const wheel of wheels) {
  pyodide.unpackArchive(new Uint8Array(fs.readFileSync(wheel)), "zip", { extractDir: site });
}
console.log(pyodide.runPython(`
import importlib, json, sys
from importlib._bootstrap_external import SourceLoader

importlib.invalidate_caches()
compiled = []
to_code = SourceLoader.source_to_code


def recorded(self, data, path, *, _optimize=-1):
    compiled.append(str(path))
    return to_code(self, data, path, _optimize=_optimize)


SourceLoader.source_to_code = recorded
import pyodide_kernel  # noqa: E402, F401
import rocketlib.exercises, rocketlib.figures  # noqa: E401, E402, F401

SITE = "/lib/python3.12/site-packages/"
imported = {m.__file__ for m in list(sys.modules.values())
            if (getattr(m, "__file__", None) or "").startswith(SITE)}
json.dumps({"compiled": sorted(imported.intersection(compiled)), "imported": len(imported)})
`));
