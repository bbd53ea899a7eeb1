// Run rocketlib's unit tests under Pyodide (CPython compiled to WebAssembly) in Node:
// the same library and tests as CPython, in the runtime the live book ships.
//   node tests/pyodide/run_tests.mjs RUNTIME_DIR [pytest args...]
// RUNTIME_DIR is what `runtime.py assemble DIR --tests` wrote. Exit status is pytest's.
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const runtime = path.resolve(process.argv[2]);
const args = process.argv.slice(3);
const repo = path.resolve(path.dirname(new URL(import.meta.url).pathname), "..", "..");
const manifest = JSON.parse(fs.readFileSync(path.join(runtime, "manifest.json"), "utf8"));
const { loadPyodide } = require(path.join(runtime, "pyodide", "pyodide.js"));

const started = Date.now();
const pyodide = await loadPyodide({ indexURL: path.join(runtime, "pyodide") + "/" });
// Everything the book ships (the tests reach scipy and ipywidgets too) and the test wheels;
// rocketlib itself comes from the working tree (mounted below), not from its wheel.
await pyodide.loadPackage(manifest.packages.concat(manifest.lite_packages),
  { messageCallback: () => {} });
const wheels = manifest.wheels.filter((w) => !w.startsWith("rocketlib-"))
  .concat(manifest.lite_wheels, manifest.test_wheels);
await pyodide.loadPackage(wheels.map((w) => path.join(runtime, "wheels", w)), { messageCallback: () => {} });
pyodide.FS.mkdirTree("/repo");
pyodide.FS.mount(pyodide.FS.filesystems.NODEFS, { root: repo }, "/repo");
console.log(`pyodide ${pyodide.version} ready in ${((Date.now() - started) / 1000).toFixed(1)} s`);
pyodide.globals.set("pytest_args", pyodide.toPy(args));
const code = await pyodide.runPythonAsync(`
import os
os.environ["MPLBACKEND"] = "Agg"
os.chdir("/repo")  # pyproject.toml's pythonpath puts the tree's rocketlib first
import pytest
int(pytest.main(["-p", "no:cacheprovider", "-p", "no:faulthandler", "--capture=sys", *pytest_args]))
`);
process.exit(code);
