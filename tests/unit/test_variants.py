"""Per-student variants of the exercises (issue 18, item 1).

The draw is re-derived here by hand with hashlib (the seed, the 53 bits, the value on the
grid of the statement's decimals), so a change of the scheme fails these tests, in CPython
and under Pyodide alike (`make unit-pyodide` runs this file too). Every variant is checked
to be physical: over 1,000 seeds per exercise the solver succeeds and each answer lies in
the range the exercise states; over 200 the reference answer grades correct and a
perturbed one does not.
"""

import hashlib
import math
import re

import pytest
from wrong_answers import wrong_answer

from rocketlib.examples import PROBLEM_13_2, PROBLEM_13_3, PROBLEM_13_4, PROBLEM_13_6
from rocketlib.exercises import (
    EXERCISES,
    Parameter,
    Variant,
    check,
    exercise,
    seed_for,
    variant,
)
from rocketlib.exercises.model import Part
from rocketlib.exercises.registry import solution
from rocketlib.exercises.variants import MAX_TRIES, draw_variant, render
from rocketlib.staging import optimal_staging

PARAMETERISED = [i for i, e in EXERCISES.items() if e.parameters]
# an open design has no answer to lie in a range: its variants are proven feasible below
DESIGNS = [i for i, e in EXERCISES.items() if any(p.kind == "vehicle design" for p in e.parts)]
ANSWERED = [i for i in PARAMETERISED if i not in DESIGNS]
FIXED = [i for i, e in EXERCISES.items() if not e.parameters]
COURSE_KEY = "test course key"


def seeds(exercise_id, count):
    """``count`` students' seeds for one exercise, as an instructor's roster would give them."""
    return [seed_for(course_key=COURSE_KEY, student_id=f"s{k:07d}", exercise_id=exercise_id)
            for k in range(count)]


# ---------------------------------------------------------------------------------------------
# The draw, re-derived by hand
# ---------------------------------------------------------------------------------------------

def _prefixed(text):
    data = text.encode("utf-8")
    return len(data).to_bytes(4, "big") + data


def _seed_by_hand(course_key, student_id, exercise_id):
    message = _prefixed(course_key) + _prefixed(student_id) + _prefixed(exercise_id)
    return int.from_bytes(hashlib.sha256(message).digest()[:8], "big")


def _value_by_hand(seed, exercise_id, name, *, low, high, decimals, counter=0):
    message = (b"rocketlib.exercises.variants/1" + seed.to_bytes(8, "big")
               + _prefixed(exercise_id) + _prefixed(name) + counter.to_bytes(4, "big"))
    bits = int.from_bytes(hashlib.sha256(message).digest()[:8], "big") >> 11  # 53 bits
    fraction = bits / 2**53
    grid = round(low * 10**decimals), round(high * 10**decimals)
    count = grid[0] + math.floor(fraction * (grid[1] - grid[0] + 1))
    return count / 10**decimals


def test_seed_is_the_sha256_of_the_three_strings():
    ids = dict(course_key="AE 4301 2027", student_id="s1234567", exercise_id="P13.3")
    assert seed_for(**ids) == _seed_by_hand(*ids.values())
    # each string after its 4-byte length, then the first 8 bytes of the digest
    message = b"\0\0\0\x0cAE 4301 2027" b"\0\0\0\x08s1234567" b"\0\0\0\x05P13.3"
    digest = hashlib.sha256(message).digest()
    assert seed_for(**ids) == int.from_bytes(digest[:8], "big")
    assert seed_for(**ids) == 4914140339523778264  # the same in every runtime
    assert 0 <= seed_for(**ids) < 2**64


def test_problem_13_3_variant_by_hand():
    seed = seed_for(course_key="AE 4301 2027", student_id="s1234567", exercise_id="P13.3")
    got = variant("P13.3", seed)
    assert isinstance(got, Variant) and got.exercise_id == "P13.3" and got.seed == seed
    # payload 3500 kg +-30 %, each leg 4.22 km/s +-5 %, Isp 420-465 s (the exercise's ranges)
    expected = {
        "payload": _value_by_hand(seed, "P13.3", "payload", low=2450, high=4550, decimals=0),
        "delta_v_kms": _value_by_hand(seed, "P13.3", "delta_v_kms", low=4.00, high=4.44,
                                      decimals=2),
        "isp": _value_by_hand(seed, "P13.3", "isp", low=420, high=465, decimals=0),
    }
    assert dict(got.values) == expected
    assert expected == {"payload": 3873.0, "delta_v_kms": 4.29, "isp": 455.0}
    statement = EXERCISES["P13.3"].statement(seed)
    assert "a 3873 kg payload" in statement and "needs 4.29 km/s; Isp = 455 s;" in statement


@pytest.mark.parametrize("exercise_id", PARAMETERISED)
def test_every_first_draw_is_as_by_hand(exercise_id):
    e = EXERCISES[exercise_id]
    for seed in seeds(exercise_id, 20):
        first = {p.name: _value_by_hand(seed, exercise_id, p.name, low=p.low, high=p.high,
                                        decimals=p.decimals) for p in e.parameters}
        if e.valid is None or e.valid(first):  # else it is drawn again (the next test)
            assert dict(variant(exercise_id, seed).values) == first


def test_a_rejected_draw_is_drawn_again_with_the_next_counter():
    p = (Parameter("x", default=5, low=0, high=9, unit="", decimals=0),)
    seed = 12345
    by_hand = [_value_by_hand(seed, "X.1", "x", low=0, high=9, decimals=0, counter=k)
               for k in range(MAX_TRIES)]
    wanted = next(v for v in by_hand if v != by_hand[0])
    got = draw_variant(p, exercise_id="X.1", seed=seed, valid=lambda v: v["x"] != by_hand[0])
    assert got.values["x"] == wanted
    with pytest.raises(ValueError, match=r"no valid variant of X.1 in 100 draws"):
        draw_variant(p, exercise_id="X.1", seed=seed, valid=lambda v: False)


# ---------------------------------------------------------------------------------------------
# Deterministic, different per student and exercise, in range, at the shown decimals
# ---------------------------------------------------------------------------------------------

def test_same_seed_same_values_and_statement():
    seed = seeds("P13.4", 1)[0]
    assert variant("P13.4", seed) == variant("P13.4", seed)
    assert EXERCISES["P13.4"].statement(seed) == EXERCISES["P13.4"].statement(seed)
    assert solution("P13.4", seed) == solution("P13.4", seed)


def test_seeds_differ_between_students_and_exercises():
    by_student = seeds("P13.4", 200)
    assert len(set(by_student)) == 200
    other = [seed_for(course_key=COURSE_KEY, student_id="s0000000", exercise_id=i)
             for i in EXERCISES]
    assert len(set(other)) == len(EXERCISES)
    other_course = seed_for(course_key="another key", student_id="s0000000",
                            exercise_id="P13.4")
    assert other_course != by_student[0]
    # no two triples share an encoding: ("ab", "c") is not ("a", "bc")
    assert seed_for(course_key="ab", student_id="c", exercise_id="P13.4") != seed_for(
        course_key="a", student_id="bc", exercise_id="P13.4")
    # and the variants differ too
    statements = {EXERCISES["P13.4"].statement(s) for s in by_student}
    assert len(statements) > 190


@pytest.mark.parametrize("exercise_id", PARAMETERISED)
def test_values_in_range_at_the_shown_decimals(exercise_id):
    e = EXERCISES[exercise_id]
    for seed in seeds(exercise_id, 200):
        values = variant(exercise_id, seed).values
        assert list(values) == [p.name for p in e.parameters]
        for p in e.parameters:
            v = values[p.name]
            assert p.low <= v <= p.high, (p, v)
            assert float(f"{v:.{p.decimals}f}") == v  # the student reads the solver's number
        statement = e.statement(seed)
        assert "{" not in statement and "}" not in statement
        for p in e.parameters:
            assert p.text(values[p.name]) in statement.replace(",", "")


def test_every_value_of_a_small_grid_is_drawn_ends_included():
    # E13.4.1's thrust-to-weight ratio, 0.5 to 1.5 in steps of 0.1: eleven values
    drawn = {variant("E13.4.1", s).values["thrust_to_weight"] for s in seeds("E13.4.1", 1000)}
    assert drawn == {k / 10 for k in range(5, 16)}


# ---------------------------------------------------------------------------------------------
# Every variant is physical, and graded against its own numbers
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("exercise_id", ANSWERED)
def test_1000_variants_solve_and_answer_in_the_stated_range(exercise_id):
    e = EXERCISES[exercise_id]
    assert set(e.answer_range) == set(e.part_names)
    for seed in seeds(exercise_id, 1000):
        answers = solution(exercise_id, seed)
        for name, value in answers.items():
            low, high = e.answer_range[name]
            assert math.isfinite(value) and low <= value <= high, (
                exercise_id, dict(variant(exercise_id, seed).values), name, value)


@pytest.mark.parametrize("exercise_id", ANSWERED)
def test_200_variants_grade_the_reference_right_and_a_perturbed_answer_wrong(exercise_id):
    e = EXERCISES[exercise_id]
    default = solution(exercise_id)
    graded_apart = 0
    for seed in seeds(exercise_id, 200):
        answers = dict(solution(exercise_id, seed))
        result = check(exercise_id, answers, seed=seed)
        assert result.correct, (seed, str(result))
        for part in e.parts:
            wrong = check(exercise_id, {part.name: wrong_answer(part, answers[part.name])},
                          seed=seed)
            assert not wrong.parts[0].correct, (seed, part.name)
        # the book's answer is not the student's: the seed reaches the checker
        if not check(exercise_id, dict(default), seed=seed).correct:
            graded_apart += 1
    assert graded_apart > 100


@pytest.mark.parametrize("exercise_id", FIXED)
def test_an_exercise_without_parameters_has_one_variant(exercise_id):
    e = EXERCISES[exercise_id]
    seed = seeds(exercise_id, 1)[0]
    assert e.template is None and not e.answer_range
    assert dict(variant(exercise_id, seed).values) == {}
    assert e.statement(seed) == e.statement() == e.question


def _lightest_design(values):
    """E13.6.5's variant met: the optimal three stages (Eqs. 13.86-13.88) at 450 s and
    eps = 0.10, the best the statement allows, as a design (idle stages left out)."""
    best = optimal_staging(values["delta_v_kms"] * 1e3, isp=[450.0] * 3,
                           structural_ratio=[0.10] * 3, payload_mass=values["payload_mass"])
    return [{"isp": 450.0, "propellant_mass": float(mp), "empty_mass": float(me)}
            for mp, me in zip(best.propellant_masses, best.empty_masses, strict=True) if mp > 0]


def test_every_variant_of_the_open_design_is_feasible_and_no_giveaway():
    e = EXERCISES["E13.6.5"]
    assert DESIGNS == ["E13.6.5"]
    graded_apart = 0
    for seed in [None, *seeds("E13.6.5", 1000)]:
        values = dict(variant("E13.6.5", seed).values)
        design = _lightest_design(values)
        limit = values["max_mass_t"] * 1e3
        liftoff = values["payload_mass"] + sum(s["propellant_mass"] + s["empty_mass"]
                                               for s in design)
        # the statement's promise: room to spare, yet not every vehicle passes
        assert 0.6 * limit <= liftoff <= 0.9 * limit, (seed, values)
        result = check("E13.6.5", design, seed=seed)
        assert result.correct, (seed, values, str(result))
        # 1 % less propellant in every stage falls short of the speed, and says so
        short = [{**s, "propellant_mass": 0.99 * s["propellant_mass"]} for s in design]
        assert "short of" in str(check("E13.6.5", short, seed=seed)), seed
        # the same vehicle at the limit's 1.12 times its mass is refused for its mass
        heavy = [{**s, "propellant_mass": s["propellant_mass"] * 1.12 * limit / liftoff,
                  "empty_mass": s["empty_mass"] * 1.12 * limit / liftoff} for s in design]
        assert "over the limit" in str(check("E13.6.5", heavy, seed=seed)), seed
        if seed is not None and not check("E13.6.5", _lightest_design(
                dict(variant("E13.6.5").values)), seed=seed).correct:
            graded_apart += 1  # the book's vehicle is not every student's
        assert f"no more than {values['max_mass_t']:.0f} t at lift-off" in e.statement(seed)
    assert graded_apart > 500


# ---------------------------------------------------------------------------------------------
# The default variant is the book's
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("exercise_id", ANSWERED)
def test_default_variant_is_the_printed_statement(exercise_id):
    e = EXERCISES[exercise_id]
    defaults = {p.name: p.default for p in e.parameters}
    assert dict(variant(exercise_id).values) == defaults
    assert variant(exercise_id).seed is None
    assert e.statement() == e.statement(None) == e.question
    assert e.question == render(e.template, e.parameters, defaults)
    assert solution(exercise_id) is solution(exercise_id, None)
    assert str(e).startswith(f"{e.id}: {e.heading}\n\n{e.question}\n\n")
    for name, value in solution(exercise_id).items():
        low, high = e.answer_range[name]
        assert low <= value <= high


def test_chapter_problems_take_their_defaults_from_the_examples():
    assert dict(variant("P13.3").values) == {
        "payload": PROBLEM_13_3.payload_mass, "delta_v_kms": PROBLEM_13_3.delta_v_out / 1e3,
        "isp": PROBLEM_13_3.isp}
    p13_4 = variant("P13.4").values
    assert (p13_4["isp"], p13_4["total_mass"], p13_4["empty_mass"], p13_4["payload_mass"]) == (
        PROBLEM_13_4.isp, PROBLEM_13_4.total_mass, PROBLEM_13_4.empty_mass,
        PROBLEM_13_4.payload_mass)
    p13_2 = variant("P13.2").values
    assert 2 * p13_2["booster_propellant"] == PROBLEM_13_2.stages[0].propellant_mass
    assert p13_2["isp_2"] == PROBLEM_13_2.stages[1].isp
    p13_6 = variant("P13.6").values
    assert (p13_6["isp_1"], p13_6["structural_ratio_2"]) == (PROBLEM_13_6.isp[0],
                                                             PROBLEM_13_6.structural_ratio[1])
    # the printed statement has the chapter's numbers as the chapter prints them
    assert "each of 525,000 kg of which 450,000 kg is propellant" in EXERCISES["P13.2"].question
    assert "structural ratio 0.2, stage 2 Isp = 235 s and 0.3" in EXERCISES["P13.6"].question


def test_default_answers_are_the_chapter_answers():
    # Problem 13.4: n = 2.04, delta-v = 6.50 km/s, printed to 3 significant figures (the
    # chapter's other answers, and where ours differ, are in test_exercises.py and
    # test_problems.py, which check the default variant)
    assert solution("P13.4")["n"] == pytest.approx(2.04, abs=0.005)
    assert solution("P13.4")["delta_v"] == pytest.approx(6.50e3, abs=5)
    printed = check("P13.4", {"n": 2.04, "delta_v": (6.50, "km/s")}, seed=None)
    assert all(p.correct for p in printed.parts)


# ---------------------------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("fields, pattern", [
    (dict(name="2x"), r"name must be a Python identifier.*got '2x'"),
    (dict(decimals=-1), r"decimals of parameter 'x' must be an int >= 0, got -1"),
    (dict(decimals=1.0), r"decimals of parameter 'x' must be an int >= 0, got 1.0"),
    (dict(low=6), r"needs low <= default <= high, got low=6.0, default=5.0, high=9.0"),
    (dict(high=4), r"needs low <= default <= high, got low=0.0, default=5.0, high=4.0"),
    (dict(default=5.25), r"default of parameter 'x' must have at most 1 decimals .*5.25"),
    (dict(high=float("inf")), r"high of parameter 'x' must be a finite number, got inf"),
    (dict(low="0"), r"low of parameter 'x' must be a finite number, got '0'"),
    (dict(default=True), r"default of parameter 'x' must be a finite number, got True"),
    (dict(unit=None), r"unit of parameter 'x' must be a str"),
])
def test_bad_parameter(fields, pattern):
    good = dict(name="x", default=5, low=0, high=9, unit="m", decimals=1)
    with pytest.raises(ValueError, match=pattern):
        Parameter(**{**good, **fields})


@pytest.mark.parametrize("seed", [-1, 2**64, 1.0, True, "7"])
def test_bad_seed(seed):
    pattern = r"seed must be None \(the book's values\) or an int in \[0, 2\*\*64\)"
    with pytest.raises(ValueError, match=pattern):
        variant("P13.3", seed)
    with pytest.raises(ValueError, match=pattern):
        check("P13.3", 2733, seed=seed)
    with pytest.raises(ValueError, match=pattern):
        EXERCISES["E13.6.3"].statement(seed)  # an exercise without parameters too


@pytest.mark.parametrize("field", ["course_key", "student_id", "exercise_id"])
def test_seed_for_needs_three_non_empty_strings(field):
    ids = dict(course_key="k", student_id="s1", exercise_id="P13.3")
    for bad in ("", None, 7):
        with pytest.raises(ValueError, match=rf"{field} must be a non-empty str, got {bad!r}"):
            seed_for(**{**ids, field: bad})


def test_unknown_exercise_id():
    with pytest.raises(ValueError, match=r"exercise_id must be one of E13.2.1, .*got 'P13.9'"):
        variant("P13.9")
    with pytest.raises(ValueError, match=r"exercise_id must be one of .*got 'P13.9'"):
        solution("P13.9", 1)


def _register(**changes):
    fields = dict(section="13.4", title="t", question="A {x} m rod?",
                  difficulty="standard", kind="calculation", parts=(Part("y", "y", "m"),),
                  parameters=(Parameter("x", default=5, low=1, high=9, unit="m", decimals=0),),
                  answer_range={"y": (0.0, 10.0)})
    fields.update(changes)
    return exercise("X.9", **fields)(lambda **kw: {"y": kw["x"]})


@pytest.mark.parametrize("changes, pattern", [
    (dict(question="A rod?"), r"question of X.9 must use each parameter as a placeholder: "
                              r"missing \['x'\], unknown \[\]"),
    (dict(question="A {x} m rod of {z} kg?"), r"missing \[\], unknown \['z'\]"),
    (dict(question="A {x:.2f} m rod?"), r"a placeholder must be \{name\} or \{name:,\}, "
                                        r"got \{x:.2f\}"),
    (dict(answer_range=None), r"answer_range of X.9 must give a \(low, high\) for each part"),
    (dict(answer_range={"y": (1.0, 0.0)}), r"answer_range\['y'\] of X.9 must be a \(low, high\)"),
    (dict(parameters=(), question="A rod?"), r"answer_range of X.9 is for an exercise with "
                                             r"parameters"),
    (dict(parameters=("x",)), r"parameters of X.9 must be a sequence of Parameter"),
    (dict(valid=lambda v: v["x"] > 5), r"valid of X.9 rejects the default variant"),
    (dict(parameters=(Parameter("x", default=5, low=1, high=9, unit="m", decimals=0),) * 2),
     r"parameters of X.9 must have distinct names"),
])
def test_registering_a_bad_parameterised_exercise_fails(changes, pattern):
    with pytest.raises(ValueError, match=pattern):
        _register(**changes)
    assert "X.9" not in EXERCISES


def test_statement_keeps_doubled_braces_and_thousands():
    p = (Parameter("m", default=150000, low=100000, high=200000, unit="kg", decimals=0),
         Parameter("eps", default=0.1, low=0.05, high=0.2, unit="", decimals=2))
    text = render("{{set}} {m:,} kg, {m} kg, eps {eps}", p, {"m": 123456.0, "eps": 0.1})
    assert text == "{set} 123,456 kg, 123456 kg, eps 0.10"
    assert re.fullmatch(r"[\d,]+", p[0].text(1e6, ",")) and p[0].text(1e6, ",") == "1,000,000"
    with pytest.raises(ValueError, match=r"the format of \{m\} must be one of"):
        p[0].text(1.0, ".3f")
