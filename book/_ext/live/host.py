"""The Python side of the live book: one Python per page, serving every live part on it.

The worker (worker.js) runs this under Pyodide once per page. Each live part of the page
is a client with an id of its own: a figure's explorer of :mod:`rocketlib.widgets` (the
very model Jupyter shows), looked up in its registry by the figure's id, or a worked
example's code cell, which ``run`` runs in the page's one namespace (``cells.py``, loaded
by the worker as ``live_cells``), or an exercise's answer boxes, which ``check`` grades
with :func:`rocketlib.exercises.check` against the reader's own variant. The page drives an
explorer with plain values: ``open``
describes its controls (:meth:`rocketlib.widgets.Explorer.describe`) so that the page can
draw them as HTML inputs, ``set`` hands the explorer a value as the reader gave it (the
explorer checks it), and ``frame`` gives the pixels of its figure. No widget front end, no
kernel and no second implementation of any explorer: only this table of clients.
"""

from __future__ import annotations

import functools
import importlib
import json
import sys
import time
import types


def _importing(method):
    """``method``, which on ModuleNotFoundError first forgets the modules it imported half-way
    (a registry filled in part would refuse its exercises the next time): the worker loads
    the missing package and calls again."""

    @functools.wraps(method)
    def call(*args):
        before = set(sys.modules)
        try:
            return method(*args)
        except ModuleNotFoundError:
            for name in set(sys.modules) - before:
                del sys.modules[name]
            raise

    return call


def import_ambiance():
    """Import ambiance (the standard atmosphere) without scipy, which it imports at its top.

    ambiance needs ``scipy.optimize`` only in ``Atmosphere.from_pressure`` and
    ``from_density``, which rocketlib never calls; a flight needs its speed of sound. So that
    Fig. 13.3 draws without the 13 MB scipy package and OpenBLAS (unpacked and compiled
    before the figure, three seconds or more of a start), ambiance is given, while it
    imports, a stand-in ``scipy.optimize`` that imports the real one on first use (and so
    fails with ModuleNotFoundError, which has the worker load scipy, only if it is used).
    The stand-in leaves ``sys.modules`` once ambiance is imported: every other import of
    scipy is the real one. bytecode.mjs does the same, to find what the figures load.
    """
    if "ambiance" in sys.modules or "scipy" in sys.modules:
        import ambiance  # noqa: F401  (with the real scipy, where it is there)

        return

    def real(name):
        return getattr(importlib.import_module("scipy.optimize"), name)

    optimize = types.ModuleType("scipy.optimize")
    optimize.__getattr__ = real
    scipy = types.ModuleType("scipy")
    scipy.optimize = optimize
    sys.modules.update({"scipy": scipy, "scipy.optimize": optimize})
    try:
        import ambiance  # noqa: F401
    finally:
        del sys.modules["scipy"], sys.modules["scipy.optimize"]


class Host:
    """The live parts of one page, by client id."""

    def __init__(self):
        self.clients = {}
        self.page = None  # the page's code cells (live_cells.Page), from the first run

    def run(self, program_json, index, code):
        """Run ``code`` as the page's cell ``index``, after the earlier cells it needs.

        ``program_json`` is the page's program (``[{"index", "source"}]``); it is read on the
        first run of the page. Returns the outputs as JSON (``{"kind": "text" | "error",
        "text"}`` or ``{"kind": "image", "image": k}``), the PNG images (the k-th is
        ``images[k]``), and the indices of the book's cells run first.
        """
        from live_cells import Page

        if self.page is None:
            import matplotlib

            matplotlib.use("agg")  # pyplot, if a reader's code imports it: no screen in a worker
            import_ambiance()
            self.page = Page(json.loads(program_json))
        output, ran = self.page.run(int(index), code)
        items, images = [], []
        for kind, value in output:
            if kind == "image":
                items.append({"kind": kind, "image": len(images)})
                images.append(value)
            else:
                items.append({"kind": kind, "text": value})
        return json.dumps({"outputs": items, "ran": ran}), images

    @_importing
    def statements(self, ids_json, course_key, student_id):
        """The questions of exercises ``ids`` as the student ``student_id`` reads them.

        Returns JSON ``{id: {"seed", "text"}}``: the seed (as a str: JavaScript's numbers
        do not hold 64 bits) and the question; an exercise without parameters has the book's.
        """
        from rocketlib.exercises import EXERCISES, seed_for

        import_ambiance()
        shown = {}
        for exercise_id in json.loads(ids_json):
            exercise = EXERCISES[exercise_id]
            seed = seed_for(course_key=course_key, student_id=student_id, exercise_id=exercise_id)
            shown[exercise_id] = {"seed": str(seed), "text": exercise.statement(seed)}
        return json.dumps(shown)

    @_importing
    def check(self, exercise_id, answers_json, course_key, student_id):
        """Check the answers typed into an exercise's boxes: ``{part: [text, unit]}``.

        A design part (an open design exercise) gives ``[{field: text}]``, a stage per row
        the reader filled in. Each part is checked on its own, against the student's variant
        when ``student_id``
        is given (else the book's). Returns JSON ``{"seed", "parts": {part: {"verdict":
        "correct" | "wrong" | "recorded" | "invalid", "message", "value"}}}``: "invalid" is
        text that is no number, which the page does not count as an answer.
        """
        from rocketlib._validation import reader_number
        from rocketlib.exercises import EXERCISES, check, seed_for
        from rocketlib.exercises.model import VEHICLE_DESIGN

        import_ambiance()
        seed = (seed_for(course_key=course_key, student_id=student_id, exercise_id=exercise_id)
                if student_id else None)
        designs = {p.name for p in EXERCISES[exercise_id].parts if p.kind == VEHICLE_DESIGN}
        parts = {}
        for part, (text, unit) in json.loads(answers_json).items():
            value, problem = _design(text) if part in designs else reader_number(text)
            if problem:
                parts[part] = {"verdict": "invalid", "message": problem, "value": None}
                continue
            given = value if part in designs else (value, unit or None)
            try:
                verdict = check(exercise_id, {part: given}, seed=seed).parts[0]
            except ValueError as error:  # a design's form (a stage's mass not positive...)
                parts[part] = {"verdict": "invalid", "message": str(error), "value": None}
                continue
            recorded = verdict.message.startswith("Recorded")  # an assessed exercise
            parts[part] = {"verdict": "recorded" if recorded else
                           "correct" if verdict.correct else "wrong",
                           "message": verdict.message, "value": value}
        # a seed is a 64-bit int, more than a JavaScript number holds: sent as its digits
        return json.dumps({"seed": None if seed is None else str(seed), "parts": parts})

    def prepare(self):
        """Import what the figures draw with, before any is asked for; their registry.

        The worker calls this at once when the reader asked for Python to start as each page
        opens, so that a click only builds the figure.
        """
        from rocketlib.widgets import EXPLORERS  # here: a page that only checks draws nothing

        import_ambiance()
        return EXPLORERS

    def open(self, client, figure_id, narrow):
        """Start the explorer of figure ``figure_id`` as ``client``; its controls and state."""
        explorers = self.prepare()
        started = time.perf_counter()
        explorer = explorers[figure_id].explorer(narrow=bool(narrow))
        self.clients[client] = explorer
        return json.dumps({"controls": explorer.describe(), "state": explorer.state(),
                           "ms": (time.perf_counter() - started) * 1e3})

    def set(self, client, values_json):
        """Hand ``{name: value}`` to the client's explorer (option indices for choices).

        Returns its state as JSON, with ``ms``, the Python time of the update.
        """
        started = time.perf_counter()
        explorer = self.clients[client]
        for name, value in json.loads(values_json).items():
            control = explorer.controls[name]
            if control.kind == "choices":
                value = tuple(control.options[i][1] for i in value
                              if isinstance(i, int) and 0 <= i < len(control.options))
            explorer.set(name, value)
        return json.dumps({"state": explorer.state(), "ms": (time.perf_counter() - started) * 1e3})

    def frame(self, client):
        """The client's figure as drawn now: (width, height, RGBA bytes) and the render time."""
        started = time.perf_counter()
        width, height, pixels = self.clients[client].rgba()
        return width, height, bytes(pixels), (time.perf_counter() - started) * 1e3

    def close(self, client):
        """Forget ``client`` (its figure is closed)."""
        explorer = self.clients.pop(client, None)
        if explorer is not None:
            explorer.figure.clear()


def _design(rows):
    """(stages, '') from the rows a reader typed (``[{"isp": text, ...}]``), else (None, why)."""
    from rocketlib._validation import reader_number  # with rocketlib, not at the worker's boot

    stages = []
    for number, row in enumerate(rows, start=1):
        stage = {}
        for key, text in row.items():
            value, problem = reader_number(text)
            if problem:
                return None, f"stage {number}, {key.replace('_', ' ')}: {problem}"
            stage[key] = value
        stages.append(stage)
    return (stages, "") if stages else (None, "Fill in at least one stage.")
