// The live book's Python, in one Web Worker per page: it serves every live part of the page,
// each a client with an id of its own: a figure's explorer, or a worked example's code
// cell. It loads Pyodide and the packages the live figures need from the book's own origin
// (never from anywhere else), keeping every file it fetches in the browser's Cache Storage,
// so that a reload or the next page starts from there (the runtime's WebAssembly from the
// HTTP cache, where Chromium keeps its compiled code, and the packages as unpacked here); a
// cached file is checked against the sha256 the official lock gives it before it is used.
//   page -> worker: {type: "start", kind: "draw"}   (as the page opens, if the reader asked)
//                   | {type: "open", id, figure, narrow} | {type: "set", id, values}
//                   | {type: "close", id} | {type: "run", id, program, index, code}
//                   | {type: "statements", id, ids, key, student}
//                   | {type: "check", id, exercise, answers: {part: [text, unit]}, key, student}
//   worker -> page: {type: "progress", step, steps, text}   (the start, for every client)
//                   | {type: "started"}   (the stages of an early start have all run)
//                   | {type: "ready", id, controls, state, frame, timing}
//                   | {type: "frame", id, state, frame, timing} | {type: "error", id, text}
//                   | {type: "ran", id, outputs, images, ran, ms}   (a code cell's run)
//                   | {type: "statements", id, statements, timing}  (a student's questions)
//                   | {type: "checked", id, result, timing}   (host.py's check)
// A frame is {width, height, png: Blob, render, encode}: the figure drawn by Python and
// encoded here as PNG (the browser's own encoder), with the milliseconds of each; timing
// adds the update's (Python) and the worker's whole time for the move.
"use strict";

const base = new URL("./", self.location.href); // .../_static/live/
const CACHE_PREFIX = "rocketlib-live-";
let pyodide = null;
let host = null;
let closure = null; // loads the rest of the closure: for a code cell that imports beyond it
const networkFetch = self.fetch.bind(self);
let cache = null;

const progress = (step, steps, text) => self.postMessage({ type: "progress", step, steps, text });

const digest = async (bytes) => new Uint8Array(await crypto.subtle.digest("SHA-256", bytes));
const hex = (bytes) => [...bytes].map((b) => b.toString(16).padStart(2, "0")).join("");
const digest64 = async (bytes) => btoa(String.fromCharCode(...(await digest(bytes))));
const sha256 = async (response) => digest64(await response.clone().arrayBuffer());

const base64 = (pin) => btoa(pin.match(/../g).map((h) => String.fromCharCode(parseInt(h, 16)))
  .join(""));
const sums = new Map(); // URL of a package file -> its sha256 (base64), from the lock

// fetch, from Cache Storage first, for the files of this folder; what the network brings is
// kept. Each package file has the sha256 the official lock gives it (Pyodide passes it as
// `integrity` where it loads a package by name; `sums` holds those loaded by URL): the
// browser checks what comes from the network, this checks what comes from the cache.
async function cachedFetch(resource, options = {}) {
  const url = new URL(resource instanceof Request ? resource.url : resource, base);
  if (prefetched.has(url.href)) { // read (and checked) while Python started
    const bytes = await prefetched.get(url.href);
    prefetched.delete(url.href);
    if (bytes) return new Response(bytes);
  }
  if (wasm && url.href === wasm.href) return wasmFetch(options);
  if (gzipped.has(url.href)) return unzipped(url.href, options);
  if (!cache || !url.href.startsWith(base.href)) return networkFetch(resource, options);
  const expected = (options.integrity || "").replace(/^sha256-/, "") || sums.get(url.href);
  const hit = await cache.match(url.href);
  if (hit) {
    if (!expected || (await sha256(hit)) === expected) return hit;
    await cache.delete(url.href);
  }
  const response = await networkFetch(url.href,
    expected ? { ...options, integrity: `sha256-${expected}` } : options);
  if (response.ok) await cache.put(url.href, response.clone());
  return response;
}

// The runtime's WebAssembly (pyodide.asm.wasm, 10 MB) comes plain, through the browser's HTTP
// cache, which checks it against the pinned sha256 (integrity). Only for a file from there does
// Chromium keep the machine code it compiled (V8's code cache; not for bytes unpacked here or
// read from Cache Storage), so a reload or the next page need not compile it again. A copy in
// Cache Storage serves when the network is gone.
let wasm = null; // {href, sha256: base64}, from the manifest
let keeping = null; // the copy being put into Cache Storage (boot waits for it)
async function wasmFetch(options) {
  let response;
  try {
    response = await networkFetch(wasm.href, { ...options, integrity: `sha256-${wasm.sha256}` });
  } catch (error) { // offline: the copy kept, if it is the official file
    const kept = cache && (await cache.match(wasm.href));
    if (kept && (await sha256(kept)) === wasm.sha256) return kept;
    throw error;
  }
  if (response.ok && cache && !(await cache.match(wasm.href))) {
    keeping = cache.put(wasm.href, response.clone()).catch(() => {}); // while it compiles
  }
  if (response.ok && !/^application\/wasm\b/.test(response.headers.get("Content-Type") || "")) {
    // a host that does not know .wasm: compiled from the bytes, with no code kept, rather
    // than failing the streaming compile and having Pyodide fetch the file again
    return new Response(await response.arrayBuffer(),
      { headers: { "Content-Type": "application/wasm" } });
  }
  return response;
}

// pyodide.asm.js comes as gzip, a fifth of its size (runtime.py, GZIPPED): unpacked here by
// the browser's own DecompressionStream, and used only if the bytes are the official ones
// (the sha256 pins.toml gives the plain file).
const gzipped = new Map(); // URL of the plain file -> {gz: its URL, sha256: hex}
const prefetched = new Map(); // URL -> the promise of its checked bytes (boot, below)
async function unzipped(href, options) {
  const { gz, sha256: pin } = gzipped.get(href);
  const packed = await cachedFetch(gz, options);
  if (!packed.ok) return packed;
  const bytes = await new Response(packed.body.pipeThrough(new DecompressionStream("gzip")))
    .arrayBuffer();
  if (hex(await digest(bytes)) !== pin) {
    throw new Error(`${href.split("/").pop()} is not the official file (sha256 differs)`);
  }
  return new Response(bytes, { headers: { "Content-Type": "text/javascript" } });
}

async function manifestAndCache() {
  if (!self.caches) { // Cache Storage is for secure origins (HTTPS, localhost) only
    return (await networkFetch(new URL("manifest.json", base), { cache: "no-cache" })).json();
  }
  let manifest;
  try {
    manifest = await (await networkFetch(new URL("manifest.json", base), { cache: "no-cache" })).json();
  } catch (error) { // offline: the manifest kept with the files of the last start
    const names = (await caches.keys()).filter((name) => name.startsWith(CACHE_PREFIX));
    const kept = names.length ? await (await caches.open(names[0])).match(new URL("manifest.json", base).href) : null;
    if (!kept) throw error;
    manifest = await kept.json();
  }
  const name = CACHE_PREFIX + manifest.build;
  for (const old of await caches.keys()) {
    if (old.startsWith(CACHE_PREFIX) && old !== name) await caches.delete(old);
  }
  cache = await caches.open(name);
  await cache.put(new URL("manifest.json", base).href, new Response(JSON.stringify(manifest)));
  return manifest;
}

const text = (path) => cachedFetch(new URL(path, base)).then((r) => r.text());

async function script(path) { // a classic script, through the cache (importScripts cannot)
  const blob = await (await cachedFetch(new URL(path, base))).blob();
  const url = URL.createObjectURL(blob);
  try { importScripts(url); } finally { URL.revokeObjectURL(url); }
}

// The start comes in stages, each once per page: Python itself ("boot"), then what a check
// needs (numpy and the pure-Python wheels, rocketlib's among them: no scipy, no matplotlib),
// then what a figure draws with (matplotlib and the rest of the figures' packages). A page
// that only checks answers never loads the third.
let manifest = null;
let later = null; // files fetched while Python starts
const stages = new Map(); // "check" | "draw" -> the promise of its timing

// The package files of a stage (runtime.py's bytecode.load, with the lock's sha256; all of
// them for "draw", numpy's closure for "check"), each sha256 noted in `sums`: the entries,
// the wheels' URLs, and the files unpacked ({name, href}: the packages loaded by URL, then
// the wheels; a shared library loads by name).
function stageFiles(kind) {
  const checks = new Set(manifest.check || []); // the lock's keys: normalized names
  const key = (name) => name.toLowerCase().replace(/[-_.]+/g, "-");
  const entries = (manifest.bytecode ? manifest.bytecode.load : [])
    .filter((p) => kind !== "check" || checks.has(key(p.name)));
  for (const { file, sha256: pin } of entries) {
    sums.set(new URL(`pyodide/${file}`, base).href, base64(pin));
  }
  const wheels = manifest.wheels.map((w) => new URL(`wheels/${w}`, base).href);
  const files = entries.filter((p) => !p.library)
    .map(({ name, file }) => ({ name, href: new URL(`pyodide/${file}`, base).href }))
    .concat(wheels.map((href) => ({ name: null, href })));
  return { entries, wheels, files };
}

async function boot(kind) {
  const t0 = performance.now();
  manifest = await manifestAndCache();
  if (manifest.wasm) {
    wasm = { href: new URL(manifest.wasm.file, base).href, sha256: base64(manifest.wasm.sha256) };
  }
  for (const [plain, entry] of Object.entries(manifest.compressed || {})) {
    gzipped.set(new URL(plain, base).href,
      { gz: new URL(entry.gz, base).href, sha256: entry.sha256 });
  }
  self.fetch = cachedFetch; // Pyodide fetches its files with the global fetch
  // what the first stage unpacks is read (from the browser's cache, or the network) and
  // checked while Python starts, not after it: the files it kept last time, or else its
  // package files (a shared library's, loaded by name, in any case)
  const { entries, files } = stageFiles(kind);
  const packages = files.map(({ href }) => href);
  const prefetch = (hrefs) => hrefs.forEach((url) => prefetched.set(url,
    cachedFetch(url).then((r) => (r.ok ? r.arrayBuffer() : null), () => null)));
  prefetch(entries.filter((p) => p.library)
    .map(({ file }) => new URL(`pyodide/${file}`, base).href));
  if (manifest.bytecode) {
    keptKey(packages).then(keptCopy).then((kept) => { if (!kept) prefetch(packages); });
  } else prefetch(packages);
  progress(0, 4, `Loading Python (Pyodide ${manifest.pyodide})`);
  later = {
    bytecode: manifest.bytecode && cachedFetch(new URL(manifest.bytecode.site, base)).then((r) => r.arrayBuffer()),
    host: text("host.py"),
    cells: text("cells.py"),
  };
  await script("pyodide/pyodide.js");
  await script("pyodide/pyodide.asm.js");
  pyodide = await loadPyodide({
    indexURL: new URL("pyodide/", base).href,
    ...(manifest.bytecode ? { stdLibURL: new URL(manifest.bytecode.stdlib, base).href } : {}),
  });
  await keeping; // the offline copy is kept before the page can be left with Python started
  // live_cells first: host.py imports it when a code cell runs
  pyodide.globals.set("sources",
    pyodide.toPy({ live_cells: await later.cells, live_host: await later.host }));
  host = pyodide.runPython(`import sys, types
for name, source in sources.items():
    module = sys.modules[name] = types.ModuleType(name)
    exec(source, module.__dict__)
del sources
sys.modules["live_host"].Host()`);
  closure = () => pyodide.loadPackage(manifest.packages, { messageCallback: () => {} });
  return { runtime: performance.now() - t0 };
}

// The bytecode compiled at build time (checked against each source's hash), a .pyc only
// where its source is installed: the rest waits for the stage that loads its package.
const UNPACK = `import io, os, zipfile
with zipfile.ZipFile(io.BytesIO(bytecode.to_py())) as archive:
    for info in archive.infolist():
        folder, name = os.path.split("/" + info.filename)
        source = os.path.join(os.path.dirname(folder), name.split(".")[0] + ".py")
        if os.path.exists(source) and not os.path.exists("/" + info.filename):
            archive.extract(info, "/")
del bytecode`;

// A package file unpacked into site-packages as it is (pyodide.unpackArchive), and noted in
// pyodide.loadedPackages, so that a later loadPackage (scipy, for a code cell) takes it as
// loaded. Unlike loadPackage, this does not compile every shared library of the package up
// front: Python loads an extension module when it imports it. numpy's, matplotlib's and
// pillow's wheels hold 35 of them (11.4 MB), of which the figures import 10 (6.9 MB).
const unpacked = new Set(); // URLs of the files unpacked
let sitePackages = null;
function unpack(href, bytes, name) {
  sitePackages = sitePackages || pyodide.runPython("import site; site.getsitepackages()[0]");
  pyodide.unpackArchive(bytes, "zip", { extractDir: sitePackages });
  unpacked.add(href);
  if (name) pyodide.loadedPackages[name] = "book";
}

// The files a stage unpacked (its packages and their bytecode) are kept too, as they lie in
// site-packages: one entry of this build's Cache Storage, with no compression, named by the
// package files they came from. Unzipping those (in WebAssembly zlib) was most of a warm
// start's packages phase; a reload or the next page now writes the kept files straight into
// Python's file system. The entry is made here, after the first figure is drawn, from files
// checked against the lock's sha256 as they came; it holds the sha256 of its own bytes, checked
// before its files are used (a damaged entry is dropped, and the package files used instead).
const KEPT_SUM = "X-Rocketlib-Sha256"; // the response header that holds it
const keptCopies = new Map(); // its URL -> the promise of its checked bytes, or null
const toKeep = []; // {key, paths}: the entries to make when the page is idle

async function keptKey(hrefs) {
  const names = new TextEncoder().encode([...hrefs].sort().join("\n"));
  return new URL(`unpacked-${hex((await digest(names)).slice(0, 8))}.bin`, base).href;
}

function keptCopy(key) {
  if (!keptCopies.has(key)) {
    keptCopies.set(key, (async () => {
      const hit = cache && (await cache.match(key));
      if (!hit) return null;
      const bytes = await hit.arrayBuffer();
      if ((await digest64(bytes)) === hit.headers.get(KEPT_SUM)) return bytes;
      await cache.delete(key);
      return null;
    })().catch(() => null));
  }
  return keptCopies.get(key);
}

// An entry's bytes: the length of its index, the index ([path, size] of each file, as JSON),
// then the files' bytes, in the index's order. MEMFS keeps each file as a view of them.
function writeKept(bytes) {
  const length = new DataView(bytes).getUint32(0);
  const index = JSON.parse(new TextDecoder().decode(new Uint8Array(bytes, 4, length)));
  const folders = new Set();
  let offset = 4 + length;
  for (const [path, size] of index) {
    const folder = path.slice(0, path.lastIndexOf("/"));
    if (!folders.has(folder)) pyodide.FS.mkdirTree(folder);
    folders.add(folder);
    pyodide.FS.writeFile(path, new Uint8Array(bytes, offset, size), { canOwn: true });
    offset += size;
  }
}

function filesUnder(folder, found = []) {
  for (const name of pyodide.FS.readdir(folder)) {
    if (name === "." || name === "..") continue;
    const path = `${folder}/${name}`;
    if (pyodide.FS.isDir(pyodide.FS.stat(path).mode)) filesUnder(path, found);
    else found.push(path);
  }
  return found;
}

async function keepUnpacked() {
  while (toKeep.length) {
    const { key, paths } = toKeep.shift();
    const sizes = paths.map((path) => pyodide.FS.stat(path).size);
    const index = new TextEncoder().encode(
      JSON.stringify(paths.map((path, i) => [path, sizes[i]])));
    const bytes = new Uint8Array(4 + index.byteLength + sizes.reduce((a, b) => a + b, 0));
    new DataView(bytes.buffer).setUint32(0, index.byteLength);
    bytes.set(index, 4);
    let offset = 4 + index.byteLength;
    for (const [i, path] of paths.entries()) { // read into place: no copy of each file
      const stream = pyodide.FS.open(path, "r");
      pyodide.FS.read(stream, bytes, offset, sizes[i], 0);
      pyodide.FS.close(stream);
      offset += sizes[i];
    }
    await cache.put(key, new Response(bytes, { headers: { [KEPT_SUM]: await digest64(bytes) } }));
  }
}

// After a stage's unpacking, the import system's caches are cleared as
// importlib.invalidate_caches() does, but without importing importlib.metadata to clear its
// own (0.2–0.3 s in Node) when nothing has imported it yet.
const INVALIDATE = `import importlib, sys
if "importlib.metadata" in sys.modules:
    importlib.invalidate_caches()
else:
    sys.path_importer_cache.clear()`;

async function load(kind) {
  const t1 = performance.now();
  const steps = kind === "check" ? 3 : 4;
  const what = kind === "check" ? "numpy" : "numpy and matplotlib";
  // What the live figures import, by URL (the build ran them: matplotlib's closure also holds
  // packages it never imports to draw), or else the closure, by name; a check takes only
  // those of numpy (pins.toml). A shared library (OpenBLAS, under scipy, where a figure needs
  // it) loads by name only, and first: the packages loaded by URL do not wait for it.
  const staged = stageFiles(kind);
  const { entries, wheels } = staged;
  const libraries = entries.filter((p) => p.library).map((p) => p.library);
  // a check's stage unpacked some of them already
  const files = staged.files.filter(({ href }) => !unpacked.has(href));
  let loaded = 0;
  const total = libraries.length + (manifest.bytecode ? files.length
    : (kind === "check" ? (manifest.check || []).length : manifest.packages.length) + wheels.length);
  const count = (url) => {
    if (/\.(whl|zip)$/.test(url)) {
      progress(1 + Math.min(++loaded / total, 1), steps, `Loading ${what}`);
    }
  };
  self.fetch = (resource, options) => { count(String(resource.url || resource)); return cachedFetch(resource, options); };
  progress(1, steps, `Loading ${what}`);
  if (libraries.length) await pyodide.loadPackage(libraries, { messageCallback: () => {} });
  const key = manifest.bytecode && files.length && (await keptKey(files.map(({ href }) => href)));
  const kept = key && (await keptCopy(key));
  let before = null; // the files in site-packages before this stage unpacked its own
  if (kept) { // the files as a stage unpacked them before, with their bytecode
    writeKept(kept);
    for (const { name, href } of files) {
      unpacked.add(href);
      if (name) pyodide.loadedPackages[name] = "book";
    }
    pyodide.runPython(INVALIDATE);
  } else if (manifest.bytecode) { // each file checked against its sha256 (cachedFetch), unpacked
    sitePackages = sitePackages || pyodide.runPython("import site; site.getsitepackages()[0]");
    before = new Set(filesUnder(sitePackages));
    const bytes = files.map(({ href }) => self.fetch(href).then((response) => {
      if (!response.ok) throw new Error(`${href.split("/").pop()}: HTTP ${response.status}`);
      return response.arrayBuffer();
    }));
    for (const [i, { name, href }] of files.entries()) unpack(href, await bytes[i], name);
    pyodide.runPython(INVALIDATE);
  } else { // no build-time list of what the figures import: the closure, by name
    await pyodide.loadPackage((kind === "check" ? [...(manifest.check || [])] : manifest.packages)
      .concat(wheels), { messageCallback: () => {} });
  }
  self.fetch = cachedFetch;
  const t2 = performance.now();
  progress(2, steps, "Starting rocketlib");
  if (before) {
    pyodide.globals.set("bytecode", await later.bytecode);
    pyodide.runPython(UNPACK);
    if (cache && key) {
      toKeep.push({ key, paths: filesUnder(sitePackages).filter((path) => !before.has(path)) });
    }
  }
  if (kind === "draw") {
    pyodide.runPython('import matplotlib\nmatplotlib.use("agg")');
    if (manifest.fontcache) { // matplotlib's font cache, built at build time (seconds here)
      pyodide.globals.set("fontlist", await text(manifest.fontcache));
      pyodide.runPython(`import importlib.util, os
with open(os.path.join(importlib.util.find_spec("matplotlib").submodule_search_locations[0],
                       "fontlist.json"), "w") as f:
    f.write(fontlist)
del fontlist`);
    }
  }
  progress(steps - 1, steps, kind === "check" ? "Checking" : "Drawing the figure");
  return { packages: t2 - t1, imports: performance.now() - t2, kept: Boolean(kept) };
}

// The stages up to `kind`, each started once; their timing, and whether all had run before.
async function start(kind) {
  const warm = stages.has(kind);
  if (!stages.has("boot")) stages.set("boot", boot(kind));
  const timing = { ...(await stages.get("boot")) };
  for (const stage of kind === "draw" ? ["check", "draw"] : ["check"]) {
    if (stage === "check" && kind === "draw" && !stages.has("check")) continue; // one load
    if (!stages.has(stage)) stages.set(stage, load(stage));
    Object.assign(timing, await stages.get(stage));
  }
  return { ...timing, warm };
}

const canvases = new Map(); // "w x h" -> OffscreenCanvas

async function frame(id) {
  const drawn = host.frame(id);
  const [width, height, pixels, render] = drawn.toJs();
  drawn.destroy();
  const t = performance.now();
  const key = `${width}x${height}`;
  if (!canvases.has(key)) canvases.set(key, new OffscreenCanvas(width, height));
  const canvas = canvases.get(key);
  const rgba = new Uint8ClampedArray(pixels.buffer, pixels.byteOffset, pixels.byteLength);
  canvas.getContext("2d").putImageData(new ImageData(rgba, width, height), 0, 0);
  const png = await canvas.convertToBlob({ type: "image/png" });
  return { width, height, png, render, encode: performance.now() - t };
}

async function open({ id, figure, narrow }) {
  const timing = await start("draw");
  const t = performance.now();
  const opened = JSON.parse(host.open(id, figure, narrow));
  timing.figure = performance.now() - t;
  self.postMessage({ type: "ready", id, controls: opened.controls, state: opened.state,
    frame: await frame(id), timing });
}

async function set({ id, values }) {
  const t = performance.now();
  const { state, ms } = JSON.parse(host.set(id, JSON.stringify(values)));
  const drawn = await frame(id);
  self.postMessage({ type: "frame", id, state, frame: drawn,
    timing: { update: ms, render: drawn.render, encode: drawn.encode, worker: performance.now() - t } });
}

function runOnce(program, index, code) {
  const result = host.run(program, index, code);
  const [text, images] = result.toJs();
  result.destroy();
  return { ...JSON.parse(text), images };
}

async function run({ id, program, index, code }) {
  await start("draw");
  const t = performance.now();
  let result = runOnce(program, index, code);
  const missing = result.outputs.some((o) => o.kind === "error"
    && /ModuleNotFoundError/.test(o.text));
  if (missing && closure) { // a package the figures do not load (pyplot needs contourpy...)
    await closure();
    closure = null;
    result = runOnce(program, index, code);
  }
  self.postMessage({ type: "ran", id, outputs: result.outputs, ran: result.ran,
    ms: performance.now() - t,
    images: result.images.map((bytes) => new Blob([bytes], { type: "image/png" })) });
}

// An exercise's questions for one student, and the check of the answers in its boxes. A
// check loads numpy only; a solver that imports more (scipy's brentq, ambiance) fails with
// ModuleNotFoundError (host.py forgets what it imported half-way), and the package of that
// module is loaded (by its name in the lock, with the lock's sha256) and the call made again.
async function python(call) {
  for (;;) {
    const result = call();
    const missing = /ModuleNotFoundError: No module named '([\w]+)/.exec(result.error || "");
    if (!missing) {
      if (result.error) throw new Error(result.error.trim().split("\n").pop());
      return result.value;
    }
    const before = Object.keys(pyodide.loadedPackages).length;
    await pyodide.loadPackagesFromImports(`import ${missing[1]}`, { messageCallback: () => {} });
    if (Object.keys(pyodide.loadedPackages).length === before) {
      throw new Error(result.error.trim().split("\n").pop());
    }
    if (manifest.bytecode) { // the bytecode of what just came, beside its sources
      pyodide.globals.set("bytecode", await later.bytecode);
      pyodide.runPython(UNPACK);
    }
  }
}
const calling = (fn) => () => {
  try {
    return { value: JSON.parse(fn()) };
  } catch (error) {
    return { error: String(error.message || error) };
  }
};

async function statements({ id, ids, key, student }) {
  const timing = await start("check");
  const shown = await python(calling(() => host.statements(JSON.stringify(ids), key, student)));
  self.postMessage({ type: "statements", id, statements: shown, timing });
}

async function check({ id, exercise, answers, key, student }) {
  const timing = await start("check");
  const t = performance.now();
  const result = await python(calling(() =>
    host.check(exercise, JSON.stringify(answers), key, student)));
  self.postMessage({ type: "checked", id, result,
    timing: { ...timing, check: performance.now() - t } });
}

let queue = Promise.resolve(); // one message at a time, in order
self.onmessage = ({ data }) => {
  queue = queue.then(async () => {
    try {
      if (data.type === "start") { // an early start: all but the figure itself
        await start(data.kind);
        if (data.kind === "draw") host.prepare();
        self.postMessage({ type: "started" });
      } else if (data.type === "open") await open(data);
      else if (data.type === "set") await set(data);
      else if (data.type === "run") await run(data);
      else if (data.type === "check") await check(data);
      else if (data.type === "statements") await statements(data);
      else if (data.type === "close" && host) host.close(data.id);
    } catch (error) {
      self.postMessage({ type: "error", id: data.id, text: String((error && error.message) || error) });
    }
    if (toKeep.length) setTimeout(() => { queue = queue.then(keepUnpacked).catch(() => {}); });
  });
};
