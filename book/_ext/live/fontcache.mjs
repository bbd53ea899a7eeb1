// Build matplotlib's font cache under Pyodide once, at build time, so that the reader's
// browser does not spend seconds building it on every cold start.
//   node book/_ext/live/fontcache.mjs RUNTIME_DIR OUT_JSON
// The same bytes on every run: matplotlib lists the fonts in the order of a set of paths (it
// changes with Python's hash seed), so the lists are sorted before the dump. runtime.py
// checks the result against the sha256 pinned in pins.toml.
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const runtime = path.resolve(process.argv[2]);
const manifest = JSON.parse(fs.readFileSync(path.join(runtime, "manifest.json"), "utf8"));
const { loadPyodide } = require(path.join(runtime, "pyodide", "pyodide.js"));
const pyodide = await loadPyodide({ indexURL: path.join(runtime, "pyodide") + "/" });
await pyodide.loadPackage(manifest.packages, { messageCallback: () => {} });
const text = pyodide.runPython(`
import os
os.environ["MPLBACKEND"] = "Agg"
import matplotlib.font_manager as fm
for fonts in (fm.fontManager.afmlist, fm.fontManager.ttflist):
    fonts.sort(key=lambda f: (f.fname, f.name, f.style, f.variant, str(f.weight), f.stretch))
fm.json_dump(fm.fontManager, "/tmp/fontlist.json")
open("/tmp/fontlist.json").read()
`);
fs.writeFileSync(process.argv[3], text);
