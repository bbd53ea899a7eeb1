// The live book, page side. The page reads without this script: the static figure is
// the figure. With it, each [data-live-figure] button (hidden until this script runs,
// so no dead button is ever shown) starts the figure's explorer in Python in this
// browser (worker.js) on a click, and nothing is downloaded before that click. The
// explorer's controls are drawn here as plain HTML inputs from the description the
// Python side gives; each move is sent back to Python, which re-simulates and redraws.
"use strict";
(() => {
  const script = document.currentScript;
  const base = new URL("./", script.src); // .../_static/live/
  const servedAsFile = location.protocol === "file:";
  const NEEDS_SERVER = "Live figures and notebooks run Python in your browser, which needs a web " +
    "server (HTTP): this page was opened as a file. Serve the book, for example with `make serve`.";

  const fmt = (value, format, integer) => {
    const m = /\.(\d+)([fe])/.exec(format || "");
    if (integer) return String(Math.round(value));
    if (m) return m[2] === "e" ? value.toExponential(+m[1]) : value.toFixed(+m[1]);
    return String(+value.toPrecision(6));
  };

  function control(spec, id, onChange) {
    const row = document.createElement("div");
    let update = () => {};
    row.className = "live-control";
    const label = document.createElement("label");
    label.htmlFor = id;
    label.textContent = spec.label;
    row.append(label);
    let input;
    if (spec.kind === "range" || spec.kind === "logrange") {
      input = document.createElement("input");
      input.type = "range";
      const log = spec.kind === "logrange";
      const toValue = (x) => (log ? spec.base ** x : x);
      const toPosition = (v) => (log ? Math.log(v) / Math.log(spec.base) : v);
      Object.assign(input, { min: spec.min, max: spec.max, step: spec.step });
      input.value = toPosition(spec.value);
      const output = document.createElement("output");
      output.htmlFor = id;
      const show = () => { output.textContent = fmt(toValue(+input.value), spec.format, spec.integer); };
      show();
      input.setAttribute("aria-valuetext", output.textContent);
      const read = () => toValue(+input.value);
      input.addEventListener("input", () => {
        show();
        input.setAttribute("aria-valuetext", output.textContent);
        onChange(spec.name, read());
      });
      update = (v) => {
        input.value = toPosition(v);
        show();
        input.setAttribute("aria-valuetext", output.textContent);
      };
      row.append(input, output);
    } else if (spec.kind === "number") {
      input = document.createElement("input");
      input.type = "number";
      Object.assign(input, { min: spec.min, max: spec.max, step: spec.step, value: spec.value });
      input.addEventListener("change", () => {
        const v = Math.min(spec.max, Math.max(spec.min, +input.value));
        input.value = v;
        onChange(spec.name, v);
      });
      update = (v) => { input.value = v; };
      row.append(input);
    } else if (spec.kind === "select" || spec.kind === "multiselect") {
      input = document.createElement("select");
      input.multiple = spec.kind === "multiselect";
      if (input.multiple) input.size = Math.min(spec.options.length, 9);
      spec.options.forEach((text, i) => {
        const option = new Option(text, String(i), false, spec.value.includes(i));
        input.append(option);
      });
      input.addEventListener("change", () => onChange(spec.name,
        [...input.selectedOptions].map((o) => +o.value)));
      update = (v) => { [...input.options].forEach((o, i) => { o.selected = v.includes(i); }); };
      row.append(input);
    } else {
      input = document.createElement("input");
      input.type = "checkbox";
      input.checked = spec.value;
      input.addEventListener("change", () => onChange(spec.name, input.checked));
      update = (v) => { input.checked = v; };
      row.prepend(input);
    }
    input.id = id;
    input.name = spec.name;
    if (spec.tooltip) input.title = spec.tooltip;
    // Python may change this control too (linked controls): follow it, unless in use.
    row.follow = (v) => { if (document.activeElement !== input) update(v); };
    return row;
  }

  function start(button) {
    const box = button.closest(".live-figure");
    const statusLine = box.querySelector(".live-status");
    const say = (text) => { statusLine.textContent = text; };
    if (servedAsFile) { say(NEEDS_SERVER); return; }
    button.disabled = true;
    const figure = document.getElementById(button.dataset.figureId);
    const img = figure.querySelector("img");
    const staticSrc = img.src;
    const staticAlt = img.alt;
    const worker = new Worker(new URL("worker.js", base));
    const clicked = performance.now();
    let busy = false;
    let pending = null;
    let frames = 0;
    let rows = new Map(); // control name -> its row
    let url = null;
    const readout = document.createElement("div");
    readout.className = "live-readout";
    readout.setAttribute("aria-live", "polite");
    const show = (png, html) => {
      if (url) URL.revokeObjectURL(url);
      url = URL.createObjectURL(new Blob([png], { type: "image/png" }));
      img.src = url;
      frames += 1;
      img.dataset.liveFrame = String(frames);
      readout.innerHTML = html;
      const text = readout.textContent.trim();
      img.alt = text ? `${staticAlt} Live, at the settings below: ${text}` : staticAlt;
    };
    const send = () => {
      if (busy || !pending) return;
      busy = true;
      worker.postMessage({ type: "set", values: pending });
      pending = null;
    };
    const changed = (name, value) => {
      pending = { ...(pending || {}), [name]: value };
      send();
    };
    worker.onmessage = ({ data }) => {
      if (data.type === "status") say(data.text);
      else if (data.type === "error") {
        say(`The live figure stopped: ${data.text}`);
        busy = false;
      } else if (data.type === "ready") {
        const form = document.createElement("form");
        form.className = "live-controls";
        form.setAttribute("aria-label", `Controls of the live ${button.dataset.liveFigure}`);
        form.addEventListener("submit", (e) => e.preventDefault());
        data.controls.forEach((spec, i) => {
          const row = control(spec, `${button.dataset.figureId}-live-${i}`, changed);
          rows.set(spec.name, row);
          form.append(row);
        });
        const reset = document.createElement("button");
        reset.type = "button";
        reset.className = "live-stop";
        reset.textContent = "Stop and show the book's figure";
        reset.addEventListener("click", () => {
          worker.terminate();
          if (url) URL.revokeObjectURL(url);
          img.src = staticSrc;
          img.alt = staticAlt;
          delete img.dataset.liveFrame;
          form.remove();
          readout.remove();
          reset.remove();
          button.disabled = false;
          say("");
        });
        box.append(readout, form, reset);
        show(data.png, data.readout);
        box.dataset.liveReadyMs = String(Math.round(performance.now() - clicked));
        say(`Live: Python is running in your browser (ready in ${
          ((performance.now() - clicked) / 1000).toFixed(1)} s). Move a control to re-simulate.`);
      } else if (data.type === "frame") {
        show(data.png, data.readout);
        Object.entries(data.values).forEach(([name, value]) => rows.get(name)?.follow(value));
        box.dataset.liveLastMs = String(Math.round(data.ms));
        busy = false;
        send();
      }
    };
    worker.onerror = (event) => say(`The live figure could not start: ${event.message}`);
    worker.postMessage({ type: "start", explorer: button.dataset.explorer });
  }

  const ready = () => {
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
