// The live figures' Python, in a Web Worker so the page stays responsive.
// Loads Pyodide and the book's packages from the book's own origin (never from anywhere
// else), builds one rocketlib explorer through host.py, and answers the page's messages:
//   page -> worker: {type: "start", explorer}  then  {type: "set", values: {name: value}}
//   worker -> page: {type: "status", text} | {type: "ready", controls, png, readout, timing}
//                   | {type: "frame", png, readout, values, ms} | {type: "error", text}
"use strict";

const base = new URL("./", self.location.href); // .../_static/live/
let pyodide = null;
const INSTALL_FONT_CACHE = `
import importlib.util, os
folder = importlib.util.find_spec("matplotlib").submodule_search_locations[0]
with open(os.path.join(folder, "fontlist.json"), "w") as f:
    f.write(fontlist)
del fontlist`;
let host = null;

const status = (text) => self.postMessage({ type: "status", text });

async function start(explorer) {
  const t0 = performance.now();
  const manifest = await (await fetch(new URL("manifest.json", base))).json();
  status(`Loading Python (Pyodide ${manifest.pyodide})…`);
  importScripts(new URL("pyodide/pyodide.js", base).href);
  pyodide = await loadPyodide({ indexURL: new URL("pyodide/", base).href });
  const t1 = performance.now();
  status("Loading numpy, scipy and matplotlib…");
  await pyodide.loadPackage(manifest.packages, { messageCallback: () => {} });
  status("Loading rocketlib…");
  await pyodide.loadPackage(manifest.wheels.map((w) => new URL(`wheels/${w}`, base).href),
    { messageCallback: () => {} });
  const t2 = performance.now();
  status("Starting the explorer…");
  const hostSource = await (await fetch(new URL("host.py", base))).text();
  // matplotlib's font cache, built at build time: building it here would take seconds.
  // (Pyodide's matplotlib reads it from matplotlib/fontlist.json.)
  if (manifest.fontcache) {
    pyodide.globals.set("fontlist", await (await fetch(new URL(manifest.fontcache, base))).text());
    pyodide.runPython(INSTALL_FONT_CACHE);
  }
  pyodide.runPython('import os; os.environ["MPLBACKEND"] = "Agg"');
  const module = pyodide.runPython(
    `import types\nm = types.ModuleType("live_host")\nexec(${JSON.stringify(hostSource)}, m.__dict__)\nm`);
  host = module.Host(explorer);
  const t3 = performance.now();
  const png = host.image().toJs();
  self.postMessage({
    type: "ready",
    controls: JSON.parse(host.describe()),
    png,
    readout: host.readout(),
    timing: { runtime: t1 - t0, packages: t2 - t1, explorer: t3 - t2, total: t3 - t0 },
  }, [png.buffer]);
}

function set(values) {
  const ms = host.set(JSON.stringify(values));
  const png = host.image().toJs();
  self.postMessage({ type: "frame", png, readout: host.readout(), values: JSON.parse(host.values()), ms },
    [png.buffer]);
}

self.onmessage = async (event) => {
  const message = event.data;
  try {
    if (message.type === "start") await start(message.explorer);
    else if (message.type === "set") set(message.values);
  } catch (error) {
    self.postMessage({ type: "error", text: String(error && error.message || error) });
  }
};
