// The live figures under Pyodide, without a browser: where the cold start and a slider move
// spend their time, for today's live path and, with --old, the one before it, side by side
// in one run. Each start runs in a fresh Node process; the rounds alternate old and new.
//   node benchmarks/bench_pyodide.mjs RUNTIME_DIR [--old OLD_DIR] [--rounds N] [--profile]
// RUNTIME_DIR: `python book/_ext/live/runtime.py assemble DIR --tests`; OLD_DIR:
// `python benchmarks/live_baseline.py REV OLD_DIR` (make bench-live does all three). Today's
// path is what worker.js does (the bytecode, the packages the live figures import, host.py);
// the old one is what the old worker did (its manifest, wheels and host.py).
import { execFileSync } from "node:child_process";
import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";

const require = createRequire(import.meta.url);
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : args[i + 1];
};
const runtime = path.resolve(args[0]);
const repo = path.resolve(path.dirname(new URL(import.meta.url).pathname), "..");
const old = option("--old", null) && path.resolve(option("--old"));
const child = option("--child", null);
const profile = args.includes("--profile");

// --- one cold start, in this process ----------------------------------------------------
async function measure(which) {
  const manifest = JSON.parse(fs.readFileSync(path.join(runtime, "manifest.json"), "utf8"));
  const oldManifest = which === "old" ? JSON.parse(fs.readFileSync(path.join(old, "manifest.json"), "utf8")) : null;
  const { loadPyodide } = require(path.join(runtime, "pyodide", "pyodide.js"));
  const times = {};
  let t = performance.now();
  const pyodide = await loadPyodide({
    indexURL: path.join(runtime, "pyodide") + "/",
    ...(which === "new" && manifest.bytecode ? { stdLibURL: path.join(runtime, manifest.bytecode.stdlib) } : {}),
  });
  times.runtime = performance.now() - t;
  t = performance.now();
  const entries = which === "new" && manifest.bytecode ? manifest.bytecode.load : [];
  const libraries = entries.filter((p) => p.library).map((p) => p.library); // by name, first
  const packages = which === "old" ? oldManifest.packages : manifest.bytecode
    ? entries.filter((p) => !p.library).map(({ file }) => path.join(runtime, "pyodide", file))
    : manifest.packages;
  const wheels = which === "new" ? manifest.wheels.map((w) => path.join(runtime, "wheels", w))
    : oldManifest.wheels.map((w) => path.join(old, "wheels", w));
  if (libraries.length) await pyodide.loadPackage(libraries, { messageCallback: () => {} });
  if (which === "new" && manifest.bytecode) { // unpacked as worker.js does: a shared library
    // is compiled when Python imports it, not up front
    const site = pyodide.runPython("import site; site.getsitepackages()[0]");
    for (const file of packages.concat(wheels)) {
      pyodide.unpackArchive(new Uint8Array(fs.readFileSync(file)), "zip", { extractDir: site });
    }
    // worker.js's INVALIDATE: the import caches cleared, importlib.metadata not imported
    pyodide.runPython("import sys\nsys.path_importer_cache.clear()");
  } else {
    await pyodide.loadPackage(packages, { messageCallback: () => {} });
    await pyodide.loadPackage(wheels, { messageCallback: () => {} });
  }
  times.packages = performance.now() - t;
  pyodide.FS.writeFile("/tmp/fontlist.json", fs.readFileSync(path.join(runtime, manifest.fontcache)));
  pyodide.runPython(`import importlib.util, os, shutil
shutil.copy("/tmp/fontlist.json", os.path.join(
    importlib.util.find_spec("matplotlib").submodule_search_locations[0], "fontlist.json"))`);
  t = performance.now();
  if (which === "new" && manifest.bytecode) {
    pyodide.unpackArchive(new Uint8Array(fs.readFileSync(path.join(runtime, manifest.bytecode.site))),
      "zip", { extractDir: "/" });
  }
  pyodide.runPython('import os; os.environ["MPLBACKEND"] = "Agg"');
  pyodide.runPython("import rocketlib.widgets");
  times.imports = performance.now() - t;
  const source = fs.readFileSync(which === "new" ? path.join(repo, "book/_ext/live/host.py")
    : path.join(old, "host.py"), "utf8");
  pyodide.globals.set("host_source", source);
  pyodide.globals.set("which", which);
  pyodide.globals.set("do_profile", profile);
  const result = pyodide.runPython(`
import cProfile, io, json, pstats, statistics, sys, time
ns = {}
exec(host_source, ns)
# the figures, and the name of the explorer function the old page asked its host for
OLD = {"fig-13-3": "gravity_turn_explorer", "fig-13-4": "payload_ratio_explorer",
       "fig-13-8": "stage_count_explorer"}
figures, profiles = {}, []
host = ns["Host"]() if which == "new" else None
for figure_id, name in OLD.items():
    t = time.perf_counter()
    if which == "new":
        opened = json.loads(host.open(figure_id, figure_id, False))
        host.frame(figure_id)
        spec = {c["name"]: dict(c, value=opened["state"]["values"][c["name"]])
                for c in opened["controls"]}
        def move(values):
            host.set(figure_id, json.dumps(values))
            host.frame(figure_id)
    else:
        old = ns["Host"](name)
        spec = {c["name"]: c for c in json.loads(old.describe())}
        old.image()
        def move(values, old=old):
            old.set(json.dumps(values))
            old.image()
    build = (time.perf_counter() - t) * 1e3
    moves = []
    prof = cProfile.Profile() if do_profile else None
    for c in spec.values():
        if c["kind"] not in ("slider", "range"):  # the linear sliders, the same in both
            continue
        for k in (1, 2, 3, -3, -2, -1):  # arrow keys, a step from the value before each
            value = c["value"] + k * c["step"]
            if not c["min"] <= value <= c["max"]:
                continue
            if prof: prof.enable()
            t = time.perf_counter()
            move({c["name"]: value})
            moves.append((time.perf_counter() - t) * 1e3)
            if prof: prof.disable()
    if prof:
        out = io.StringIO()
        pstats.Stats(prof, stream=out).sort_stats("cumulative").print_stats(12)
        profiles.append(f"{which} {figure_id}\\n{out.getvalue()}")
    figures[figure_id] = {"build": build, "move": statistics.median(moves)}
loaded = sorted({m.split(".")[0] for m in sys.modules} & {"scipy", "IPython", "ipywidgets",
                                                          "traitlets", "ambiance"})
json.dumps({"figures": figures, "loaded": loaded,
            "pyplot": "matplotlib.pyplot" in sys.modules, "profiles": profiles})
`);
  return { ...times, ...JSON.parse(result) };
}

if (child) {
  console.log(JSON.stringify(await measure(child)));
  process.exit(0);
}

// --- the rounds, and the table ------------------------------------------------------------
const rounds = Number(option("--rounds", old ? 3 : 1));
const paths = old ? ["old", "new"] : ["new"];
const runs = Object.fromEntries(paths.map((p) => [p, []]));
const self = new URL(import.meta.url).pathname;
for (let round = 0; round < rounds; round++) {
  for (const which of paths) {
    const out = execFileSync(process.execPath, [self, runtime, "--child", which,
      ...(old ? ["--old", old] : []), ...(profile ? ["--profile"] : [])],
    { encoding: "utf8", maxBuffer: 1 << 26 });
    runs[which].push(JSON.parse(out.trim().split("\n").pop()));
    process.stderr.write(`round ${round + 1}/${rounds}: ${which} done\n`);
  }
}
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};
const cell = (which, get) => `${median(runs[which].map(get)).toFixed(0).padStart(8)}`;
const rows = [
  ["runtime (loadPyodide)", (r) => r.runtime],
  ["packages", (r) => r.packages],
  ["imports (rocketlib.widgets)", (r) => r.imports],
  ["start to first figure", (r) => r.runtime + r.packages + r.imports + r.figures["fig-13-3"].build],
  ...Object.keys(runs[paths[0]][0].figures).flatMap((id) => [
    [`${id}: build and first frame`, (r) => r.figures[id].build],
    [`${id}: slider move, median`, (r) => r.figures[id].move],
  ]),
];
console.log(`Pyodide in Node, ${rounds} cold start(s) each, medians [ms]`);
console.log(`${"".padEnd(34)}${paths.map((p) => p.padStart(8)).join("")}${old ? "   new/old" : ""}`);
for (const [label, get] of rows) {
  const ratio = old ? `${(100 * median(runs.new.map(get)) / median(runs.old.map(get))).toFixed(0).padStart(9)} %` : "";
  console.log(`${label.padEnd(34)}${paths.map((p) => cell(p, get)).join("")}${ratio}`);
}
for (const which of paths) {
  const r = runs[which][0];
  console.log(`${which}: loads ${r.loaded.join(", ") || "none of scipy, IPython, ipywidgets, traitlets, ambiance"}` +
    `${r.pyplot ? ", matplotlib.pyplot" : ", no pyplot"}`);
  if (profile) r.profiles.forEach((p) => console.log(p));
}
