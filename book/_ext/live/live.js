// The live book, page side. The page reads without this script: the static figure is
// the figure. With it, each [data-live-figure] button (hidden until this script runs,
// so no dead button is ever shown) runs the figure's explorer in Python in this browser
// on a click, and nothing is downloaded before that click (unless the reader asked for
// Python to start as each page opens: startsEarly below). One Python (worker.js) serves
// every live figure of the page: the first click starts it, the next ones only open their
// explorer in it. The explorer's controls are drawn here as plain HTML inputs from the
// description Python gives; each move is sent back to Python, which checks the value,
// re-simulates and redraws. While live, the figure sits with its controls in one box and,
// on a wide screen, stays in view (sticky) while the controls scroll under it. The worked
// examples' code cells ([data-live-cell]) are edited in place and run in the same Python
// (editCell below).
"use strict";
(() => {
  const script = document.currentScript;
  const base = new URL("./", script.src); // .../_static/live/
  const servedAsFile = location.protocol === "file:";
  const NEEDS_SERVER = "Live figures and notebooks run Python in your browser, which needs a web " +
    "server (HTTP): this page was opened as a file. Serve its folder, for example with " +
    "`python -m http.server` run in it (or `make serve` in the course's repository).";
  const NARROW_PX = 600; // below this column width the figure is drawn in one column
  const LEGIBLE = 9 / 12.5; // book.js: a figure is never shown below 72 % of its size

  // --- the page's one Python, shared by every live figure on it ------------------------
  let worker = null;
  const clients = new Map(); // client id -> its handlers
  let progress = null; // the last progress of the start, for clients that join it

  function python() {
    if (worker) return worker;
    worker = new Worker(new URL("worker.js", base));
    worker.onmessage = ({ data }) => {
      if (data.type === "progress") {
        progress = data;
        clients.forEach((client) => client.progress(data));
      } else if (clients.has(data.id)) clients.get(data.id)[data.type](data);
      else if (data.type === "error" && data.id == null) clients.forEach((client) => client.error(data));
      else if (data.type === "started") document.documentElement.dataset.livePython = "started";
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const text = `Python could not start: ${event.message || "the worker failed to load"}`;
      clients.forEach((client) => client.error({ text }));
    };
    return worker;
  }

  // A reader may ask for Python to start as each page with a live part opens, from what the
  // browser kept, so that a figure comes live soon after its click: off unless the reader
  // ticks the box under a live figure; the choice is kept in this site's localStorage.
  const EARLY = "rocketlib-live-early";
  const startsEarly = () => {
    try { return localStorage.getItem(EARLY) === "1"; } catch (error) { return false; }
  };
  const setEarly = (on) => {
    try {
      if (on) localStorage.setItem(EARLY, "1");
      else localStorage.removeItem(EARLY);
    } catch (error) { /* storage refused (a private window): the box only holds for this page */ }
  };

  function stopPython() {
    if (worker) worker.terminate();
    worker = null;
    progress = null;
  }

  // --- values as the controls show them ------------------------------------------------
  function fmt(value, format) {
    const m = /^\.(\d+)([fg])$/.exec(format || "");
    if (format === "d") return String(Math.round(value));
    if (m && m[2] === "f") return (+value).toFixed(+m[1]).replace(/^-(0\.?0*)$/, "$1");
    const digits = m ? Math.min(+m[1], 15) : 6;
    return String(+(+value).toPrecision(digits));
  }
  const withUnit = (text, unit) => (unit ? `${text} ${unit}` : text);

  // One control, drawn from its description; `send(name, value)` hands a value to Python.
  function control(spec, id, send) {
    const row = document.createElement("div");
    row.className = `live-control live-${spec.kind}`;
    let input;
    let update = () => {};
    const label = document.createElement("label");
    label.htmlFor = id;
    label.textContent = spec.label;
    if (spec.kind === "slider" || spec.kind === "log-slider") {
      const log = spec.kind === "log-slider";
      const toValue = (x) => (log ? 10 ** x : x);
      const toPosition = (v) => (log ? Math.log10(v) : v);
      input = document.createElement("input");
      input.type = "range";
      Object.assign(input, { min: toPosition(spec.min), max: toPosition(spec.max), step: spec.step });
      const output = document.createElement("output");
      output.htmlFor = id;
      const show = (value) => {
        output.textContent = fmt(value, spec.format);
        input.setAttribute("aria-valuetext", withUnit(output.textContent, spec.unit));
      };
      input.addEventListener("input", () => { // a log slider's ends, not 10 ** log10(80)
        const value = Math.min(spec.max, Math.max(spec.min, toValue(+input.value)));
        show(value);
        send(spec.name, value);
      });
      update = (value, max) => {
        if (!log && max !== undefined) input.max = max;
        input.value = toPosition(value);
        show(value);
      };
      row.append(label, input, output);
    } else if (spec.kind === "number") {
      input = document.createElement("input");
      input.type = "text"; // the reader's text goes to Python as typed: it says what is wrong
      input.inputMode = "decimal";
      input.autocomplete = "off";
      input.spellcheck = false;
      input.addEventListener("change", () => send(spec.name, input.value));
      input.addEventListener("keydown", (event) => { // the arrows step, as in a number box
        const sign = { ArrowUp: 1, ArrowDown: -1 }[event.key];
        const value = Number(input.value);
        if (!sign || input.value.trim() === "" || !Number.isFinite(value)) return;
        event.preventDefault();
        const digits = Math.max(0, -Math.floor(Math.log10(spec.step)));
        input.value = String(+Math.min(spec.max, Math.max(spec.min, value + sign * spec.step)).toFixed(digits));
        send(spec.name, input.value);
      });
      update = (value) => { input.value = fmt(value, spec.format); };
      row.append(label, input);
    } else { // choices: a group of checkboxes
      input = document.createElement("fieldset");
      const legend = document.createElement("legend");
      legend.textContent = spec.label;
      input.append(legend);
      const boxes = spec.options.map((text, i) => {
        const box = document.createElement("input");
        box.type = "checkbox";
        box.id = `${id}-${i}`;
        box.value = String(i);
        const option = document.createElement("label");
        option.htmlFor = box.id;
        option.textContent = text;
        const pair = document.createElement("span");
        pair.className = "live-choice";
        pair.append(box, option);
        input.append(pair);
        return box;
      });
      input.addEventListener("change", () => send(spec.name,
        boxes.filter((box) => box.checked).map((box) => +box.value)));
      update = (chosen) => boxes.forEach((box, i) => { box.checked = chosen.includes(i); });
      row.append(input);
    }
    input.id = id;
    input.name = spec.name;
    row.input = input;
    row.update = update;
    return row;
  }

  // --- one live figure ---------------------------------------------------------------------
  function start(button) {
    const box = button.closest(".live-figure");
    const statusLine = box.querySelector(".live-status");
    const say = (text) => { statusLine.textContent = text; };
    if (servedAsFile) { say(NEEDS_SERVER); return; }
    const id = button.dataset.figureId;
    const figure = document.getElementById(id);
    const img = figure.querySelector("img");
    const home = { parent: figure.parentNode, next: figure.nextSibling };
    const still = { src: img.src, alt: img.alt, minWidth: img.style.minWidth };
    const clicked = performance.now();
    button.disabled = true;

    // the start: a progress bar with its step, and a way out
    const bar = document.createElement("div");
    bar.className = "live-progress";
    const meter = document.createElement("progress");
    meter.max = 4;
    meter.value = 0;
    meter.setAttribute("aria-label", `Starting Fig. ${button.dataset.liveFigure} live`);
    const cancel = document.createElement("button");
    cancel.type = "button";
    cancel.className = "live-stop";
    cancel.textContent = "Cancel";
    bar.append(meter, cancel);
    statusLine.before(bar);

    const stage = document.createElement("div"); // the figure and its controls, while live
    stage.className = "live-stage";
    const panel = document.createElement("div");
    panel.className = "live-panel";
    const readout = document.createElement("div");
    readout.className = "live-readout";
    readout.setAttribute("aria-live", "polite");
    const message = document.createElement("p");
    message.className = "live-message";
    message.id = `${id}-live-message`;
    message.setAttribute("aria-live", "assertive");
    const form = document.createElement("form");
    form.className = "live-controls";
    form.setAttribute("aria-label", `Controls of the live Fig. ${button.dataset.liveFigure}`);
    form.addEventListener("submit", (event) => event.preventDefault());
    const stop = document.createElement("button");
    stop.type = "button";
    stop.className = "live-stop";
    stop.textContent = "Stop and show the book's figure";
    const early = document.createElement("label");
    early.className = "live-early";
    const tick = document.createElement("input");
    tick.type = "checkbox";
    tick.checked = startsEarly();
    tick.addEventListener("change", () => { // the same choice under every figure of the page
      setEarly(tick.checked);
      document.querySelectorAll(".live-early input").forEach((other) => {
        other.checked = tick.checked;
      });
    });
    early.append(tick, " Start Python as soon as a live page opens, so that figures come " +
      "live sooner");
    panel.append(message, readout, form, stop, early);

    const rows = new Map(); // control name -> its row
    let url = null;
    let frames = 0;
    let busy = false;
    let pending = null; // values not yet sent
    let since = 0; // when the first of them was given
    let inFlight = 0; // when the values in flight were given
    let last = null; // the control of the values in flight
    const show = (state, drawn) => {
      if (url) URL.revokeObjectURL(url);
      url = URL.createObjectURL(drawn.png);
      img.src = url;
      img.alt = state.alt;
      img.style.minWidth = `${Math.ceil(drawn.width * LEGIBLE)}px`;
      frames += 1;
      img.dataset.liveFrame = String(frames);
      readout.replaceChildren(...state.readout.map(([label, text]) => {
        const line = document.createElement("p");
        if (label) {
          const b = document.createElement("b");
          b.textContent = label;
          line.append(b, ` ${text}`);
        } else line.textContent = text;
        return line;
      }));
      message.textContent = state.message;
      rows.forEach((row, name) => {
        const invalid = Boolean(state.message) && name === last;
        row.input.toggleAttribute("aria-invalid", invalid);
        if (invalid) row.input.setAttribute("aria-describedby", message.id);
        else row.input.removeAttribute("aria-describedby");
        if (!(pending && name in pending)) row.update(state.values[name], state.max[name]);
      });
      window.dispatchEvent(new Event("resize")); // book.js re-checks whether it scrolls
    };
    const flush = () => {
      if (busy || !pending) return;
      busy = true;
      inFlight = since;
      last = Object.keys(pending).pop();
      python().postMessage({ type: "set", id, values: pending });
      pending = null;
    };
    const send = (name, value) => {
      if (!pending) since = performance.now();
      pending = { ...(pending || {}), [name]: value };
      flush();
    };
    const finish = (text) => { // back to the book's figure
      clients.delete(id);
      bar.remove();
      if (stage.isConnected) {
        home.parent.insertBefore(figure, home.next);
        stage.remove();
      }
      if (url) URL.revokeObjectURL(url);
      img.src = still.src;
      img.alt = still.alt;
      img.style.minWidth = still.minWidth;
      delete img.dataset.liveFrame;
      button.hidden = false;
      button.disabled = false;
      window.dispatchEvent(new Event("resize"));
      say(text);
    };

    cancel.addEventListener("click", () => {
      const others = [...clients.keys()].some((other) => other !== id);
      if (others) python().postMessage({ type: "close", id });
      else stopPython(); // nothing else runs on this page: Python stops loading
      finish("Cancelled: the book's figure is shown.");
    });
    stop.addEventListener("click", () => {
      python().postMessage({ type: "close", id });
      finish("");
      button.focus();
    });

    clients.set(id, {
      progress: ({ step, steps, text }) => {
        meter.max = steps;
        meter.value = step;
        const line = `Step ${Math.min(Math.floor(step) + 1, steps)} of ${steps}: ${text}…`;
        if (statusLine.textContent !== line) say(line);
      },
      ready: ({ controls, state, frame, timing }) => {
        bar.remove();
        controls.forEach((spec, i) => {
          const row = control(spec, `${id}-live-${i}`, send);
          rows.set(spec.name, row);
          form.append(row);
        });
        box.prepend(stage);
        stage.append(figure, panel);
        button.hidden = true;
        show(state, frame);
        const seconds = (performance.now() - clicked) / 1000;
        box.dataset.liveReadyMs = String(Math.round(seconds * 1000));
        box.dataset.liveWarm = timing.warm ? "1" : "0";
        box.dataset.liveStart = JSON.stringify(timing); // where the start spent its time
        say(`Live: Python is running in your browser (ready in ${seconds.toFixed(1)} s). ` +
          "Move a control to re-simulate.");
      },
      frame: ({ state, frame, timing }) => {
        const sent = inFlight;
        img.addEventListener("load", () => { // a move's time: from the input to its image
          box.dataset.liveMoveMs = String(Math.round(performance.now() - sent));
          box.dataset.liveTiming = JSON.stringify(timing);
        }, { once: true });
        show(state, frame);
        busy = false;
        flush();
      },
      error: ({ text }) => {
        busy = false;
        if (!stage.isConnected) finish(`The live figure could not start: ${text}`);
        else say(`The live figure stopped: ${text}`);
      },
    });
    if (progress) clients.get(id).progress(progress);
    else say("Starting Python in your browser…");
    const column = (figure.parentElement || document.body).clientWidth;
    python().postMessage({ type: "open", id, figure: id, narrow: column < NARROW_PX });
  }

  // --- the worked examples' code cells, edited and run in place ---------------------------
  // The page's program (its reader notebook's code cells, by their index in the book's
  // notebook) is in the page: nothing is fetched before the first run. A run goes to the
  // page's one Python, which runs the earlier cells the code needs first (cells.py).
  let program = null;
  const pageProgram = () => program ||
    (program = JSON.parse(document.getElementById("live-program").textContent));
  const RUN_KEYS = "Ctrl+Enter (⌘+Enter on a Mac) runs. Tab indents; press Esc, then Tab, " +
    "to leave the editor.";

  function button(text, className) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = className;
    b.textContent = text;
    return b;
  }

  function editCell(box) {
    const statusLine = box.querySelector(".live-status");
    const say = (text) => { statusLine.textContent = text; };
    if (servedAsFile) { say(NEEDS_SERVER); return; }
    const index = Number(box.dataset.liveCell);
    const id = `cell-${index}`;
    const cell = box.previousElementSibling; // the book's cell: its code and its output
    const code = cell.querySelector(".cell_input");
    const bookOutput = cell.querySelector(".cell_output");
    const original = pageProgram().find((c) => c.index === index).source;

    const editor = document.createElement("textarea");
    editor.className = "live-editor";
    editor.id = `${id}-editor`;
    editor.value = original;
    editor.rows = Math.min(original.split("\n").length + 1, 30);
    editor.spellcheck = false;
    editor.setAttribute("autocapitalize", "off");
    editor.setAttribute("autocomplete", "off");
    const label = document.createElement("label");
    label.htmlFor = editor.id;
    label.className = "live-editor-label";
    label.textContent = "The example's code: edit it, then run it.";
    const keys = document.createElement("p");
    keys.className = "live-editor-keys";
    keys.id = `${id}-keys`;
    keys.textContent = RUN_KEYS;
    editor.setAttribute("aria-describedby", keys.id);
    const run = button("Run", "live-run");
    const reset = button("Reset to the book's code", "live-reset");
    const stop = button("Stop Python", "live-stop");
    stop.hidden = true;
    const bar = document.createElement("div");
    bar.className = "live-cell-bar";
    bar.append(run, reset, stop);
    const output = document.createElement("div");
    output.className = "live-cell-output";
    output.setAttribute("role", "region");
    output.setAttribute("aria-label", "Output of your run");
    output.hidden = true;
    const editing = document.createElement("div");
    editing.className = "live-cell-editing";
    editing.append(label, editor, keys, bar);
    code.hidden = true;
    code.before(editing);
    (bookOutput || code).after(output); // where the book's output is, which it stands in for
    box.querySelector(".live-cell-edit").hidden = true;
    editor.focus();

    let urls = [];
    const clearOutput = () => {
      urls.forEach((url) => URL.revokeObjectURL(url));
      urls = [];
      output.replaceChildren();
    };
    const showOutput = (items, images) => {
      clearOutput();
      output.replaceChildren(...items.map((item) => {
        if (item.kind === "image") {
          const img = document.createElement("img");
          const url = URL.createObjectURL(images[item.image]);
          urls.push(url);
          img.addEventListener("load", () => { // never below the book's legible size
            img.style.minWidth = `${Math.ceil(img.naturalWidth * LEGIBLE)}px`;
          }, { once: true });
          img.src = url;
          img.alt = "The figure drawn by your run of the code above";
          return img;
        }
        const pre = document.createElement("pre");
        pre.textContent = item.text;
        if (item.kind === "error") {
          pre.className = "live-cell-error";
          pre.setAttribute("role", "alert");
        }
        return pre;
      }));
      if (!items.length) output.replaceChildren(Object.assign(document.createElement("p"),
        { textContent: "The code ran and showed nothing." }));
      output.hidden = false;
      if (bookOutput) bookOutput.hidden = true; // below the code is what it gives
    };
    const done = () => { run.disabled = false; stop.hidden = true; };
    let changedPython = false; // whether a run of this cell has set names in Python
    clients.set(id, {
      progress: ({ step, steps, text }) => say(step >= steps - 1 ? "Running…"
        : `Step ${Math.floor(step) + 1} of ${steps}: ${text}…`),
      ran: ({ outputs, images, ran, ms }) => {
        done();
        changedPython = true;
        showOutput(outputs, images);
        box.dataset.liveRanMs = String(Math.round(ms));
        const first = ran.length ? ` after ${ran.length} earlier cell(s) of the page it needs` : "";
        say(`Ran in your browser${first} (${(ms / 1000).toFixed(1)} s).`);
      },
      error: ({ text }) => { done(); say(`Python stopped: ${text}`); },
    });
    const start = () => {
      if (run.disabled) return;
      run.disabled = true;
      stop.hidden = false;
      say(worker ? "Running…" : "Starting Python in your browser…");
      python().postMessage({ type: "run", id, program: JSON.stringify(pageProgram()), index,
        code: editor.value });
    };
    run.addEventListener("click", start);
    reset.addEventListener("click", () => {
      editor.value = original;
      output.hidden = true;
      clearOutput();
      if (bookOutput) bookOutput.hidden = false;
      say(changedPython ? "The book's code and output are back. Python still holds what " +
        "your run left: run the cell again to give the cells after it the book's values."
        : "The book's code is back.");
      editor.focus();
    });
    stop.addEventListener("click", () => {
      stopPython();
      const text = "stopped on request; Run starts it again.";
      clients.forEach((client) => client.error({ text }));
    });
    let escaped = false; // Esc, then Tab: the keyboard leaves the editor
    editor.addEventListener("keydown", (event) => {
      if (event.key === "Enter" && (event.ctrlKey || event.metaKey)) {
        event.preventDefault();
        start();
      } else if (event.key === "Escape") {
        escaped = true;
      } else if (event.key === "Tab" && !escaped && !event.shiftKey) {
        event.preventDefault();
        editor.setRangeText("    ", editor.selectionStart, editor.selectionEnd, "end");
      } else if (event.key !== "Shift") {
        escaped = false;
      }
    });
  }

  // The page's other live parts (answers.js, the exercises' answer boxes) use the same Python:
  // a client is a set of handlers for the worker's messages to its id.
  window.rocketlibLive = {
    servedAsFile,
    NEEDS_SERVER,
    client: (id, handlers) => {
      clients.set(id, handlers);
      if (progress && handlers.progress) handlers.progress(progress);
    },
    send: (message) => python().postMessage(message),
    started: () => worker !== null,
  };

  const ready = () => {
    // an early start (if asked for): what the page's live parts need, a figure's or a code
    // cell's matplotlib, or an answer box's numpy only
    const kind = document.querySelector("[data-live-figure], [data-live-cell]") ? "draw"
      : document.querySelector("form.rl-answers") ? "check" : null;
    const saving = navigator.connection && navigator.connection.saveData;
    if (kind && startsEarly() && !servedAsFile && !saving) {
      python().postMessage({ type: "start", kind });
    }
    document.querySelectorAll("[data-live-cell]").forEach((box) => {
      box.hidden = false;
      box.querySelector(".live-cell-edit")
        .addEventListener("click", () => editCell(box), { once: true });
    });
    document.querySelectorAll("[data-live-figure]").forEach((button) => {
      button.hidden = false;
      button.addEventListener("click", () => start(button));
    });
    document.querySelectorAll("[data-live-notebook]").forEach((link) => {
      link.closest(".live-notebook").hidden = false;
      if (servedAsFile) {
        link.addEventListener("click", (event) => {
          event.preventDefault();
          link.closest(".live-notebook").querySelector(".live-status").textContent = NEEDS_SERVER;
        });
      }
    });
  };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", ready);
  else ready();
})();
