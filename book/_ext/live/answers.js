// The exercises' answer boxes (answers.py puts them in the page, hidden until this runs).
// A check goes to the page's one Python (live.js, worker.js), which runs rocketlib's check()
// against the reader's own variant: the numbers drawn from the course key, the student's id
// and the exercise's id. Nothing is downloaded before the reader asks for a check or for
// their numbers. The student id, the questions Python wrote for it, and every answer with
// its verdict are kept in this browser (localStorage, per course and book version), and
// "Download my answers" writes them as the answer file `python -m rocketlib.grade` grades
// (rocketlib/grade.py, format rocketlib-answers/1).
"use strict";
(() => {
  const live = window.rocketlibLive;
  const bar = document.querySelector("form.rl-student");
  if (!live || !bar) return;
  const course = JSON.parse(bar.querySelector(".rl-course").textContent);
  const idInput = bar.querySelector("[data-student-id]");
  const barStatus = bar.querySelector(".live-status");
  const boxes = [...document.querySelectorAll("form.rl-answers")];
  const FORMAT = "rocketlib-answers/1";
  const prefix = `rocketlib-answers/${course.id}`;

  // --- what this browser keeps --------------------------------------------------------------
  const read = (name, fallback) => {
    try {
      return JSON.parse(localStorage.getItem(`${prefix}/${name}`)) ?? fallback;
    } catch { return fallback; }
  };
  const write = (name, value) => {
    try {
      localStorage.setItem(`${prefix}/${name}`, JSON.stringify(value));
      return true;
    } catch { return false; }
  };
  let student = read("student", "");
  const questions = () => read(`questions/${student}`, {}); // exercise id -> {seed, text}
  const answers = () => read(`answers/${student}`, []); // every answer checked, oldest first

  // --- the questions: the book's, or the student's own --------------------------------------
  const book = new Map(); // exercise id -> the book's text of its question
  const statementOf = (box) => box.closest(".exercise, .admonition").querySelector(".rl-statement");
  boxes.forEach((box) => {
    const p = statementOf(box);
    if (p) book.set(box.dataset.exercise, p.textContent);
  });
  function showQuestions() {
    const own = student ? questions() : {};
    let missing = 0;
    boxes.forEach((box) => {
      const p = statementOf(box);
      if (!p) return;
      const mine = own[box.dataset.exercise];
      p.textContent = mine ? mine.text : book.get(box.dataset.exercise);
      p.classList.toggle("rl-own", Boolean(mine));
      if (student && !mine) missing += 1;
    });
    return missing;
  }

  // --- one box's verdicts -----------------------------------------------------------------
  // a part's first input stands for it; an open design's part has a row of inputs per stage
  const inputs = (box) => {
    const seen = new Set();
    return [...box.querySelectorAll("input[data-answer]")]
      .filter((input) => !seen.has(input.dataset.part) && seen.add(input.dataset.part));
  };
  const partOf = (input) => input.dataset.part;
  const fields = (box, input) =>
    [...box.querySelectorAll(`input[data-part="${input.dataset.part}"][data-field]`)];
  function given(box, input) { // what the reader gave for a part, as host.py takes it, or null
    if (!("field" in input.dataset)) {
      return input.value.trim() ? [input.value, unitOf(box, input)] : null;
    }
    const rows = new Map();
    fields(box, input).forEach((f) => {
      if (!rows.has(f.dataset.stage)) rows.set(f.dataset.stage, {});
      rows.get(f.dataset.stage)[f.dataset.field] = f.value;
    });
    const filled = [...rows.values()].filter((row) => Object.values(row).some((v) => v.trim()));
    return filled.length ? [filled, ""] : null;
  }
  function fill(box, input, value) { // a kept answer back into its inputs
    if (!("field" in input.dataset)) {
      input.value = value === undefined ? "" : String(value);
      return;
    }
    fields(box, input).forEach((f) => {
      const stage = (value || [])[Number(f.dataset.stage) - 1];
      f.value = stage && f.dataset.field in stage ? String(stage[f.dataset.field]) : "";
    });
  }
  const unitOf = (box, input) => {
    const select = box.querySelector(`select[data-unit-for="${input.dataset.answer}"]`);
    return select ? select.value : input.dataset.unit;
  };
  const MARK = { correct: "✓ ", wrong: "✗ ", recorded: "", invalid: "" };
  function verdict(box, input, shown) {
    const out = box.querySelector(`[data-verdict="${input.dataset.answer}"]`);
    out.textContent = shown ? MARK[shown.verdict] + shown.message : "";
    out.dataset.verdictKind = shown ? shown.verdict : "";
    if (shown && shown.verdict === "invalid") input.setAttribute("aria-invalid", "true");
    else input.removeAttribute("aria-invalid");
    if (shown) input.setAttribute("aria-describedby", out.id || (out.id = `${input.id}-verdict`));
  }
  function restore() { // the last answer and verdict of each part, for this student
    const last = new Map(answers().map((a) => [`${a.exercise}/${a.part}`, a]));
    boxes.forEach((box) => inputs(box).forEach((input) => {
      const a = last.get(`${box.dataset.exercise}/${partOf(input)}`);
      fill(box, input, a ? a.value : undefined);
      const select = box.querySelector(`select[data-unit-for="${input.dataset.answer}"]`);
      if (select && a && a.unit) select.value = a.unit;
      verdict(box, input, a ? { verdict: a.verdict, message: a.message } : null);
    }));
  }
  // --- the page's Python ------------------------------------------------------------------
  const status = (box, text) => { box.querySelector(".live-status").textContent = text; };
  let waiting = null; // the box whose check is in flight
  let asked = 0; // when it was asked
  live.client("answers", {
    progress: ({ step, steps, text }) => {
      const line = `Step ${Math.min(Math.floor(step) + 1, steps)} of ${steps}: ${text}…`;
      if (waiting) status(waiting, line); else barStatus.textContent = line;
    },
    statements: ({ statements }) => {
      const kept = { ...questions(), ...statements };
      write(`questions/${student}`, kept);
      showQuestions();
      barStatus.textContent = `Your numbers (student ${student}) are in every exercise of ` +
        "this page.";
    },
    checked: ({ result, timing }) => {
      const box = waiting;
      waiting = null;
      if (!box) return;
      box.querySelector("[data-check]").disabled = false;
      const kept = answers();
      const time = new Date().toISOString();
      let shown = 0;
      inputs(box).forEach((input) => {
        const part = partOf(input);
        const verdictOf = result.parts[part];
        if (!verdictOf) return;
        verdict(box, input, verdictOf);
        shown += 1;
        if (verdictOf.verdict !== "invalid") { // an entry that is no number costs nothing
          kept.push({ exercise: box.dataset.exercise, part, seed: result.seed,
            value: verdictOf.value, unit: unitOf(box, input) || null, time,
            verdict: verdictOf.verdict, message: verdictOf.message });
        }
      });
      if (student && !write(`answers/${student}`, kept)) {
        status(box, "This browser would not keep the answer (its storage is full or off): " +
          "download your answers now.");
        return;
      }
      box.dataset.checkMs = String(Math.round(performance.now() - asked));
      box.dataset.checks = String(Number(box.dataset.checks || 0) + 1); // for tests to wait on
      box.dataset.checkTiming = JSON.stringify(timing);
      status(box, shown ? "" : "Type an answer first.");
    },
    error: ({ text }) => {
      const box = waiting;
      waiting = null;
      if (box) {
        box.querySelector("[data-check]").disabled = false;
        box.dataset.checks = String(Number(box.dataset.checks || 0) + 1);
        status(box, `The check could not run: ${text}`);
      } else barStatus.textContent = `Your numbers could not be drawn: ${text}`;
    },
  });
  const ask = (message) => live.send({ id: "answers", key: course.key, student, ...message });

  // --- the reader's actions ---------------------------------------------------------------
  function useId(event) {
    event.preventDefault();
    if (live.servedAsFile) { barStatus.textContent = live.NEEDS_SERVER; return; }
    const given = idInput.value.trim();
    if (!/^[^\s/]{1,64}$/.test(given)) {
      barStatus.textContent = "A student id is 1 to 64 characters, with no spaces or slashes.";
      idInput.setAttribute("aria-invalid", "true");
      return;
    }
    idInput.removeAttribute("aria-invalid");
    if (given !== student) {
      student = given;
      write("student", student);
      restore();
    }
    if (!showQuestions()) {
      barStatus.textContent = `Your numbers (student ${student}) are in every exercise of ` +
        "this page.";
      return;
    }
    barStatus.textContent = live.started() ? "Drawing your numbers…" : "Starting Python in " +
      "your browser to draw your numbers…";
    ask({ type: "statements", ids: course.ids });
  }

  function checkBox(event) {
    event.preventDefault();
    const box = event.currentTarget;
    if (live.servedAsFile) { status(box, live.NEEDS_SERVER); return; }
    if (waiting) { status(box, "One check at a time: wait for the one running."); return; }
    const answered = {};
    inputs(box).forEach((input) => {
      const value = given(box, input);
      if (value) answered[partOf(input)] = value;
      else verdict(box, input, null);
    });
    if (!Object.keys(answered).length) { status(box, "Type an answer first."); return; }
    if (student && showQuestions()) ask({ type: "statements", ids: course.ids }); // theirs first
    waiting = box;
    asked = performance.now();
    box.querySelector("[data-check]").disabled = true;
    status(box, live.started() ? "Checking…" : "Starting Python in your browser…");
    ask({ type: "check", exercise: box.dataset.exercise, answers: answered });
  }

  function download() {
    if (!student) {
      barStatus.textContent = "Give your student id first: the answer file is yours by it.";
      idInput.focus();
      return;
    }
    const assessed = new Set(course.assessed);
    const kept = answers().filter((a) => !assessed.size || assessed.has(a.exercise))
      .map(({ exercise, part, seed, value, unit, time }) =>
        ({ exercise, part, seed, value, unit, time }));
    const file = { format: FORMAT, student_id: student, book_version: course.version,
      course: course.name, answers: kept };
    // a seed is a 64-bit integer: kept as its digits, written as a JSON number
    const text = JSON.stringify(file, null, 1).replace(/"seed": "(\d+)"/g, '"seed": $1');
    const link = document.createElement("a");
    link.href = URL.createObjectURL(new Blob([text + "\n"], { type: "application/json" }));
    link.download = `answers-${student}-${course.version}.json`;
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
    barStatus.textContent = `Downloaded ${kept.length} answer(s) as ${link.download}: hand ` +
      "that file in.";
  }

  bar.addEventListener("submit", useId);
  bar.querySelector("[data-download-answers]").addEventListener("click", download);
  boxes.forEach((box) => box.addEventListener("submit", checkBox));
  idInput.value = student;
  bar.hidden = false;
  boxes.forEach((box) => { box.hidden = false; });
  restore();
  if (showQuestions()) {
    barStatus.textContent = `Student ${student}: these exercises still show the book's ` +
      "numbers. Press “Use my numbers” to see yours.";
  }
})();
