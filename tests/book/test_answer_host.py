"""The answer boxes' two halves in CPython: the HTML of a box (book/_ext/live/answers.py) and
the checks the page's Python runs (book/_ext/live/host.py, ``check`` and ``statements``).

The browser's half (answers.js, the worker) is tested in headless Chromium:
tests/browser/test_live.py, test_answers_in_the_page_round_trip_to_the_grader.
"""

import hashlib
import json
import struct
from types import SimpleNamespace

import pytest
from live import answers, host  # book/_ext/live/

from rocketlib.exercises import EXERCISES
from rocketlib.exercises.registry import solution


def _seed(key, student, exercise):
    """The seed by hand: SHA-256 of the three length-prefixed UTF-8 strings, first 8 bytes."""
    message = b"".join(struct.pack(">I", len(s.encode())) + s.encode()
                       for s in (key, student, exercise))
    return int.from_bytes(hashlib.sha256(message).digest()[:8], "big")


def _check(exercise_id, answers_, student="s1", key="course key"):
    return json.loads(host.Host().check(exercise_id, json.dumps(answers_), key, student))


def test_the_seed_is_the_students_own():
    shown = json.loads(host.Host().statements(json.dumps(["E13.4.1"]), "course key", "s1"))
    seed = _seed("course key", "s1", "E13.4.1")
    assert shown["E13.4.1"] == {"seed": str(seed),  # its digits: a JS number holds 53 bits
                                "text": EXERCISES["E13.4.1"].statement(seed)}
    assert _check("E13.4.1", {"burn_time": ["1", "s"]})["seed"] == str(seed)


def test_right_wrong_and_not_a_number():
    seed = _seed("course key", "s1", "E13.4.1")
    right = solution("E13.4.1", seed)
    result = _check("E13.4.1", {
        "propellant_fraction": [repr(right["propellant_fraction"]), ""],
        "burn_time": [repr(right["burn_time"] / 60 * 1.05), "min"]})["parts"]
    assert result["propellant_fraction"]["verdict"] == "correct"
    assert result["burn_time"]["verdict"] == "wrong"
    assert result["burn_time"]["value"] == pytest.approx(right["burn_time"] / 60 * 1.05)
    for text, why in [("", "enter a number"), ("1,5", "write the decimal point as '.'"),
                      ("abc", "is not a number"), ("inf", "enter a finite number")]:
        (part,) = _check("E13.4.1", {"burn_time": [text, "s"]})["parts"].values()
        assert part["verdict"] == "invalid" and why in part["message"], part
    # the minus sign a reader copies from the page is a minus
    change = solution("E13.4.3", _seed("course key", "s1", "E13.4.3"))["altitude_change"]
    assert change < 0
    (part,) = _check("E13.4.3", {"altitude_change": [f"\u2212{-change!r}", "m"]})["parts"].values()
    assert part["verdict"] == "correct", part


def test_without_an_id_the_books_numbers_are_checked():
    (book,) = solution("E13.4.3").values()
    (part,) = _check("E13.4.3", {"altitude_change": [repr(book), "m"]}, student="")["parts"] \
        .values()
    assert part["verdict"] == "correct"


def test_a_box_has_an_input_and_a_verdict_per_part_and_the_units_of_its_dimension():
    html = answers._box(EXERCISES["E13.4.1"], assessed=False)
    assert 'data-answer="E13.4.1/propellant_fraction"' in html
    assert 'data-verdict="E13.4.1/burn_time"' in html
    assert "<option>s</option><option>min</option>" in html  # the part's own unit first
    assert "graded by your instructor" not in html.lower()
    one = answers._box(EXERCISES["P13.3"], assessed=True)
    assert 'data-answer="P13.3"' in one and 'data-part="empty_mass"' in one  # bare id: one part
    assert "Graded by your instructor" in one


def test_the_page_carries_the_course_key_or_the_practice_key():
    config = SimpleNamespace(live_course=None, live_assessed=[])
    practice = answers.course_of(config, "1.0.0")
    assert practice["key"] == answers.PRACTICE_KEY and practice["assessed"] == []
    config = SimpleNamespace(live_course={"name": "AE 4301", "key": "k2027"},
                             live_assessed=["P13.3"])
    course = answers.course_of(config, "1.0.0")
    assert (course["key"], course["name"], course["assessed"]) == ("k2027", "AE 4301", ["P13.3"])
    assert course["id"] != practice["id"] and "k2027" not in course["id"]


def test_an_open_design_is_read_row_by_row():
    # two stages of 450 s by hand: stage 2 carries 5 t, stage 1 the rest; the rocket equation
    # gives each stage's speed, c ln(m0/mf), Eq. (13.28)
    import math

    from rocketlib import G0

    stages = [{"isp": "450", "propellant_mass": "40000", "empty_mass": "4445"},
              {"isp": "450", "propellant_mass": "12000", "empty_mass": "1334"}]
    (part,) = _check("E13.6.5", {"stages": [stages, ""]}, student="")["parts"].values()
    m2 = 5000 + 12000 + 1334
    m1 = m2 + 40000 + 4445
    speed = 450 * G0 * (math.log(m1 / (m1 - 40000)) + math.log(m2 / (m2 - 12000)))
    assert speed > 9000 and m1 <= 70e3  # the book's variant: 9.0 km/s, at most 70 t
    assert part["verdict"] == "correct", part
    assert part["value"] == [{k: float(v) for k, v in s.items()} for s in stages]
    stages[1]["empty_mass"] = "lots"
    (part,) = _check("E13.6.5", {"stages": [stages, ""]}, student="")["parts"].values()
    assert part["verdict"] == "invalid" and part["message"].startswith("stage 2, empty mass")
    (part,) = _check("E13.6.5", {"stages": [[], ""]}, student="")["parts"].values()
    assert part["verdict"] == "invalid"
    html = answers._box(EXERCISES["E13.6.5"], assessed=False)
    assert html.count('data-answer="E13.6.5"') == 3 * 3  # three stages of three fields


def test_the_exercises_import_without_scipy_or_matplotlib():
    # what keeps a first check light in the browser: the page's Python loads numpy only, and
    # scipy when a solver first needs it (worker.js); matplotlib never
    import subprocess
    import sys

    code = """
import sys
class Absent:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("scipy", "matplotlib", "ambiance"):
            raise ModuleNotFoundError(f"No module named {name!r}")
sys.meta_path.insert(0, Absent())
from rocketlib.exercises import EXERCISES, check
print(check("E13.4.1", {"propellant_fraction": 0.6}).parts[0].message.split()[0])
"""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-800:]
    assert done.stdout.split() == ["Not"]
