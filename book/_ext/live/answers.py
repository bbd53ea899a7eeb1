"""The answer boxes of the live book: every exercise answered on its page (issue 18).

In each exercise's box (sphinx-exercise's node, labelled ``ex-<id>``) this puts a form with
an input per part, ``<input data-answer="E13.4.1/burn_time">`` (the bare id where an
exercise has one part), a choice of unit where the part has a dimension, a ``<button
data-check>`` and a ``[data-verdict]`` beside each input. Before the first exercise of a page
it puts the reader's student id (``<input data-student-id>``) and ``<button
data-download-answers>``, with the course the edition was built for: its name, the key that
draws each student's numbers, the book's version and the assessed exercises.

``answers.js`` does the rest in the browser: a check goes to the page's one Python (the
worker of the live figures, which then loads numpy, scipy only where a solver needs it,
and never matplotlib) and runs
:func:`rocketlib.exercises.check` against the student's own variant; the student's
questions replace the book's in each box; answers and verdicts are kept in the browser's
storage and downloaded as the answer file that ``python -m rocketlib.grade`` grades.
Everything is ``hidden`` until the script runs: a page read without JavaScript shows the
book's numbers and says so.

The key is not a secret, and the page says so: it only makes a course's numbers differ
from another course's. What keeps an assessed exercise's answer from the students is that
the edition built for the course ships no solver of it (``runtime.strip_assessed``).
"""

from __future__ import annotations

import hashlib
import html
import json
from importlib.metadata import version

from docutils import nodes
from sphinx.util import logging

from rocketlib.exercises import EXERCISES, UNITS
from rocketlib.exercises.design import STAGE_KEYS
from rocketlib.exercises.model import VEHICLE_DESIGN

logger = logging.getLogger(__name__)

PRACTICE_KEY = "rocketlib self-study"
"""The key of an edition built for no course: any reader who gives an id practises on
numbers of their own."""

_BY_LABEL = {f"ex-{i.lower().replace('.', '-')}": i for i in EXERCISES}


def course_of(config, version):
    """The course the edition is for, as the page carries it (JSON-ready)."""
    course = config.live_course or {}
    key = course.get("key") or PRACTICE_KEY
    return {
        "name": course.get("name") or "",
        "key": key,
        # the browser's storage is kept per course and version, under a name not the key
        "id": hashlib.sha256(f"{key}\0{version}".encode()).hexdigest()[:16],
        "version": version,
        "assessed": sorted(config.live_assessed),
    }


def _exercise_nodes(doctree):
    from sphinx_exercise.nodes import exercise_enumerable_node, exercise_node

    for node in doctree.findall(lambda n: isinstance(
            n, (exercise_enumerable_node, exercise_node))):
        exercise_id = _BY_LABEL.get(node.get("label", ""))
        if exercise_id is not None:
            yield node, EXERCISES[exercise_id]


def _units(part):
    """The units a part's answer may be given in, its own first ([] for a pure number)."""
    if not part.unit or part.integer:
        return []
    dimension = UNITS[part.unit][0]
    return [part.unit] + [u for u, (d, _) in UNITS.items() if d == dimension and u != part.unit]


# a design's stage, as rocketlib.exercises.design reads it: each key with its heading and unit
_STAGE_FIELDS = tuple(zip(STAGE_KEYS, ("Isp", "propellant", "empty mass"), ("s", "kg", "kg"),
                          strict=True))


def _design_table(exercise, part, name, field):
    """The inputs of a design part: a row per stage (at most the requirement's number)."""
    e = html.escape
    stages = _requirement(exercise, part).max_stages  # the same in every variant
    head = "".join(f"<th scope='col'>{e(label)} [{unit}]</th>" for _, label, unit in _STAGE_FIELDS)
    rows = []
    for stage in range(1, stages + 1):
        cells = "".join(
            f'<td><input type="text" id="{field}-{stage}-{key}" data-answer="{e(name)}" '
            f'data-part="{e(part.name)}" data-stage="{stage}" data-field="{key}" '
            f'inputmode="decimal" autocomplete="off" spellcheck="false" '
            f'aria-label="stage {stage}, {e(label)} in {unit}"></td>'
            for key, label, unit in _STAGE_FIELDS)
        rows.append(f"<tr><th scope='row'>{stage}</th>{cells}</tr>")
    return (f'<div class="rl-answer rl-design"><p class="rl-design-head">Your {e(part.quantity)}: '
            f"up to {stages} stages, stage 1 (the bottom) first; leave the rows you do not "
            f'use empty.</p><table><thead><tr><th scope="col">stage</th>{head}</tr></thead>'
            f'<tbody>{"".join(rows)}</tbody></table>'
            f'<span class="rl-verdict" data-verdict="{e(name)}" role="status"></span></div>')


def _requirement(exercise, part):
    from rocketlib.exercises.registry import solution

    return solution(exercise.id)[part.name]


def _box(exercise, assessed):
    e = html.escape
    rows = []
    for part in exercise.parts:
        name = exercise.id if len(exercise.parts) == 1 else f"{exercise.id}/{part.name}"
        field = f"rl-{exercise.id}-{part.name}".replace(".", "-")
        if part.kind == VEHICLE_DESIGN:
            rows.append(_design_table(exercise, part, name, field))
            continue
        units = _units(part)
        what = part.quantity + (" (a whole number)" if part.integer else
                                "" if units else " (a pure number)")
        unit = ""
        if len(units) == 1:
            unit = f'<span class="rl-unit">{e(units[0])}</span>'
        elif units:
            options = "".join(f"<option>{e(u)}</option>" for u in units)
            unit = (f'<select class="rl-unit" data-unit-for="{e(name)}" '
                    f'aria-label="unit of the {e(part.quantity)}">{options}</select>')
        rows.append(
            f'<div class="rl-answer"><label for="{field}">{e(what)}</label>'
            f'<span class="rl-field"><input type="text" id="{field}" data-answer="{e(name)}" '
            f'data-part="{e(part.name)}" '
            f'data-unit="{e(units[0] if units else "")}" inputmode="decimal" autocomplete="off" '
            f'spellcheck="false">{unit}</span>'
            f'<span class="rl-verdict" data-verdict="{e(name)}" role="status"></span></div>')
    note = ('<p class="rl-assessed">Graded by your instructor: the check here looks at the '
            "form and the unit of an answer only.</p>" if assessed else "")
    return (f'<form class="rl-answers" hidden data-exercise="{e(exercise.id)}" '
            f'aria-label="Your answer to {e(exercise.id)}">'
            f'<p class="rl-answers-title">Your answer</p>{note}{"".join(rows)}'
            f'<div class="rl-answers-bar"><button type="submit" data-check="{e(exercise.id)}">'
            "Check</button>"
            '<p class="live-status" role="status" aria-live="polite"></p></div></form>')


def _student_bar(course, ids):
    data = json.dumps({**course, "ids": ids}).replace("</", "<\\/")
    named = f" ({html.escape(course['name'])})" if course["name"] else ""
    return (
        '<form class="rl-student" hidden aria-label="Your student id">'
        f'<p class="rl-student-intro">Answer the exercises of this page in the boxes below{named}. '
        "Give your student id and each exercise shows your own numbers; without one, the "
        "book's. Your id and answers stay in this browser until you download them: nothing "
        "is sent anywhere.</p>"
        '<div class="rl-student-bar"><label for="rl-student-id">Student id</label>'
        '<input type="text" id="rl-student-id" data-student-id autocomplete="off" '
        'spellcheck="false" autocapitalize="off">'
        '<button type="submit">Use my numbers</button>'
        '<button type="button" data-download-answers>Download my answers</button></div>'
        '<p class="live-status" role="status" aria-live="polite"></p>'
        f'<script type="application/json" class="rl-course">{data}</script></form>'
        '<noscript><p class="rl-noscript">The exercises show the book\'s own numbers. With '
        "JavaScript on, each has boxes for your answers, and your student id gives you your "
        "own numbers.</p></noscript>"
    )


_PLAIN = str.maketrans({"\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"'})


def _plain(text):
    """Text as the question was written: Sphinx's smart quotes undone, spaces collapsed."""
    return " ".join(text.translate(_PLAIN).split())


def _statement(node, exercise):
    """The paragraph of ``node`` that is the exercise's question (the book's variant)."""
    want = _plain(exercise.question)
    for paragraph in node.findall(nodes.paragraph):
        if _plain(paragraph.astext()) == want:
            return paragraph
    return None


def insert(app, doctree, docname):
    """The answer boxes of a page's exercises, and the student bar before the first."""
    found = list(_exercise_nodes(doctree))
    if not found:
        return False
    assessed = set(app.config.live_assessed)
    for node, exercise in found:
        paragraph = _statement(node, exercise)
        if paragraph is None:
            logger.warning(f"answer boxes: the question of {exercise.id} is not in its box on "
                           f"{docname}: a student's numbers could not replace the book's",
                           location=node)
        else:
            paragraph["classes"].append("rl-statement")
        content = node[-1] if isinstance(node[-1], nodes.section) else node  # inside the box
        content.append(nodes.raw("", _box(exercise, exercise.id in assessed), format="html"))
    first = found[0][0]
    course = course_of(app.config, version("rocketlib"))
    first.parent.insert(first.parent.index(first),
                        nodes.raw("", _student_bar(course, [e.id for _, e in found]),
                                  format="html"))
    return True
