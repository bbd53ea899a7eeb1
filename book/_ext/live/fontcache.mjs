// Build matplotlib's font cache under Pyodide once, at build time, so that the reader's
// browser does not spend seconds building it on every cold start.
//   node book/_ext/live/fontcache.mjs RUNTIME_DIR OUT_JSON
// Prints the cache's file name (fontlist.json) on stdout.
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const runtime = path.resolve(process.argv[2]);
const manifest = JSON.parse(fs.readFileSync(path.join(runtime, "manifest.json"), "utf8"));
const { loadPyodide } = require(path.join(runtime, "pyodide", "pyodide.js"));
const pyodide = await loadPyodide({ indexURL: path.join(runtime, "pyodide") + "/" });
await pyodide.loadPackage(manifest.packages.filter((p) => p !== "ipython"),
  { messageCallback: () => {} });
const [name, text] = pyodide.runPython(`
import os
os.environ["MPLBACKEND"] = "Agg"
import matplotlib.font_manager as fm
name = "fontlist.json"  # where Pyodide's matplotlib looks for it (beside the package)
fm.json_dump(fm.fontManager, "/tmp/" + name)
(name, open("/tmp/" + name).read())
`).toJs();
fs.writeFileSync(process.argv[3], text);
console.log(name);
