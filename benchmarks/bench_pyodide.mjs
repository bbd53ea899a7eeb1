// The live figures under Pyodide, without a browser: where the cold start and a slider
// move spend their time. Uses the same runtime the book ships and the same bridge
// (book/_ext/live/host.py) as the browser.
//   node benchmarks/bench_pyodide.mjs RUNTIME_DIR [--profile]
// RUNTIME_DIR: `python book/_ext/live/runtime.py assemble DIR` (make bench-live does both).
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const runtime = path.resolve(process.argv[2]);
const profile = process.argv.includes("--profile");
const repo = path.resolve(path.dirname(new URL(import.meta.url).pathname), "..");
const manifest = JSON.parse(fs.readFileSync(path.join(runtime, "manifest.json"), "utf8"));
const { loadPyodide } = require(path.join(runtime, "pyodide", "pyodide.js"));
const ms = (t) => `${(performance.now() - t).toFixed(0)} ms`;

let t = performance.now();
const pyodide = await loadPyodide({ indexURL: path.join(runtime, "pyodide") + "/" });
console.log(`runtime (loadPyodide)         ${ms(t)}`);
t = performance.now();
await pyodide.loadPackage(manifest.packages, { messageCallback: () => {} });
await pyodide.loadPackage(manifest.wheels.map((w) => path.join(runtime, "wheels", w)),
  { messageCallback: () => {} });
console.log(`packages (${manifest.packages.length} + ${manifest.wheels.length} wheels)    ${ms(t)}`);
pyodide.globals.set("host_source", fs.readFileSync(path.join(repo, "book/_ext/live/host.py"), "utf8"));
pyodide.globals.set("do_profile", profile);
if (manifest.fontcache) {  // as worker.js does: Pyodide's matplotlib reads matplotlib/fontlist.json
  pyodide.globals.set("fontlist", fs.readFileSync(path.join(runtime, manifest.fontcache), "utf8"));
  pyodide.runPython(`
import importlib.util, os
folder = importlib.util.find_spec("matplotlib").submodule_search_locations[0]
open(os.path.join(folder, "fontlist.json"), "w").write(fontlist)`);
}
t = performance.now();
pyodide.runPython(`
import os, time
os.environ["MPLBACKEND"] = "Agg"
t = time.perf_counter()
import rocketlib.widgets
print(f"import rocketlib.widgets       {(time.perf_counter() - t) * 1e3:.0f} ms")
ns = {}
exec(host_source, ns)
Host = ns["Host"]
`);
console.log(`imports total                 ${ms(t)}`);
pyodide.runPython(`
import json, statistics, cProfile, pstats, io
MOVES = {
    "gravity_turn_explorer": ("pitchover_angle_deg", "thrust_to_weight"),
    "payload_ratio_explorer": ("max_payload_ratio",),
    "stage_count_explorer": ("payload_fraction", "structural_ratio"),
}
for name, params in MOVES.items():
    host = Host(name)
    spec = {c["name"]: c for c in json.loads(host.describe())}
    times = []
    for p in params:
        c = spec[p]
        lo, hi, v0 = c["min"], c["max"], c["value"]
        for k in range(1, 8):
            value = v0 + (hi - v0) * k / 20 if k % 2 else v0 - (v0 - lo) * k / 20
            times.append(host.set(json.dumps({p: value})))
    print(f"{name:<26} build {host.build_ms:6.0f} ms   move median {statistics.median(times):5.0f} ms"
          f"   max {max(times):5.0f} ms   ({len(times)} moves)")
    if do_profile:
        prof = cProfile.Profile()
        prof.enable()
        for k in range(5):
            host.set(json.dumps({params[0]: spec[params[0]]["value"]}))
        prof.disable()
        out = io.StringIO()
        pstats.Stats(prof, stream=out).sort_stats("cumulative").print_stats(14)
        print(out.getvalue())
`);
