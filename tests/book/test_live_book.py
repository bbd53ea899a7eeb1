"""The live book's build side (book/_ext/live): supply chain, reader notebooks, fallback.

The supply-chain tests use the verified cache that `make book` fills (.cache/live) and are
skipped without it; they tamper with copies in a temporary folder, never with the cache.
"""

import ast
import asyncio
import hashlib
import inspect
import json
import re
import shutil
import subprocess
import sys
import zipfile
from types import SimpleNamespace

import pytest

pytest.importorskip("sphinx")  # the extension is build-time code (not in Pyodide)
pytest.importorskip("nbformat")
import live  # noqa: E402  (book/_ext: pytest's pythonpath, pyproject.toml)
import reader_notebooks as notebooks  # noqa: E402
from live import lite, runtime  # noqa: E402

CACHE = runtime.CACHE
LOCK = CACHE / "core" / "pyodide-lock.json"
needs_cache = pytest.mark.skipif(not LOCK.exists(), reason="no verified cache: run `make book`")


@needs_cache
def test_closure_follows_the_official_lock():
    packages = json.loads(LOCK.read_text())["packages"]
    names = runtime.closure(["matplotlib"], packages)
    # matplotlib 3.8.4's dependencies as Pyodide 0.27.7 records them
    assert {"matplotlib", "numpy", "pillow", "kiwisolver", "contourpy", "fonttools",
            "pyparsing", "python-dateutil", "six", "cycler", "packaging"} <= set(names)
    assert "scipy" not in names and "pandas" not in names
    with pytest.raises(runtime.VerificationError, match="not a package of Pyodide"):
        runtime.closure(["no-such-package"], packages)


@needs_cache
def test_a_tampered_lock_is_refused(tmp_path, monkeypatch):
    (tmp_path / "core").mkdir()
    data = bytearray(LOCK.read_bytes())
    data[-10] ^= 1
    (tmp_path / "core" / "pyodide-lock.json").write_bytes(bytes(data))
    monkeypatch.setattr(runtime, "CACHE", tmp_path)
    with pytest.raises(runtime.VerificationError, match="pyodide-lock.json"):
        runtime.lock()


@needs_cache
def test_a_carrier_file_that_differs_from_the_lock_is_refused(tmp_path, monkeypatch):
    (tmp_path / "core").mkdir()
    shutil.copy2(LOCK, tmp_path / "core" / "pyodide-lock.json")
    packages = json.loads(LOCK.read_text())["packages"]
    carrier = tmp_path / "carrier" / "fake-1.0-py3-none-any.whl"
    carrier.parent.mkdir()
    prefix = runtime.PINS["carrier"]["prefix"]
    with zipfile.ZipFile(carrier, "w") as z:
        z.writestr(prefix + packages["six"]["file_name"], b"not the wheel the lock names")
    pins = json.loads(json.dumps(runtime.PINS))
    pins["carrier"]["sha256"] = hashlib.sha256(carrier.read_bytes()).hexdigest()
    monkeypatch.setattr(runtime, "CACHE", tmp_path)
    monkeypatch.setattr(runtime, "PINS", pins)
    monkeypatch.delenv("PYODIDE_DIST", raising=False)
    with pytest.raises(runtime.VerificationError, match="sha256 differs"):
        runtime._fetch_packages(["six"])
    assert not (tmp_path / "packages" / packages["six"]["file_name"]).exists()


def _nb(*cells):
    return {"cells": list(cells), "metadata": {"kernelspec": {"name": "python3",
            "display_name": "Python 3", "language": "python"}}, "nbformat": 4,
            "nbformat_minor": 5}


def _md(text, i):
    return {"cell_type": "markdown", "id": f"m{i}", "metadata": {}, "source": text}


def _code(text, i):
    return {"cell_type": "code", "id": f"c{i}", "metadata": {}, "execution_count": 1,
            "outputs": [], "source": text}


GLUE = {"v_bo": {"data": {"text/plain": "5102.3456"}},
        "mf": {"data": {"text/plain": "<IPython.core.display.Math object>",
                        "text/latex": "$\\displaystyle m_f = \\frac{68{,}000}{7}$"}},
        "question": {"data": {"text/markdown": "How fast **at burnout**?"}}}


def test_reader_notebook_has_values_and_plain_markdown():
    nb = notebooks.reader_notebook(_nb(
        _md("(sec-x)=\n# Title\n\nIt burns out at {glue:text}`v_bo:.1f` m/s, Eq. {eq}`13.26`"
            " and Eq. {eq}`ex13.1-i`.\n\n$$ n = m_0/m_f $$ (13.24)\n", 0),
        _md(":::{exercise} E1: speed\n:label: e1\n"
            "```{glue:md} question\n:format: myst\n```\n:::", 1),
        _md("```{glue:math} mf\n:label: ex13.2-b\n```", 2),
    ), GLUE)
    first, second, third = (c["source"] for c in nb["cells"])
    assert third.strip() == "$$m_f = \\frac{68{,}000}{7}$$"
    assert "5102.3 m/s" in first and "(13.26)" in first and "(i)" in first
    assert "\\tag{13.24}" in first and "(sec-x)=" not in first
    assert second.startswith("> **Exercise E1: speed**")
    assert "How fast **at burnout**?" in second and ":label:" not in second
    assert "{" not in first.replace("\\tag{13.24}", "") and "```" not in second


def test_student_notebook_drops_gated_and_plain_solutions():
    source = _nb(
        _md(":::{exercise} E1\nQuestion.\n:::", 0),
        _code("check('E1', 1.0)", 1),
        _md("```{solution-start} E1\n:class: dropdown\n```\nThe answer is 42.", 2),
        _code("answer = 42", 3),
        _md("```{solution-end}\n```\nAfter the solution.", 4),
        _md("::::{solution} E2\nSecret.\n::::\nKept.", 5),
    )
    full = notebooks.reader_notebook(source, {})
    student = notebooks.reader_notebook(source, {}, student=True)
    full_text = json.dumps(full)
    student_text = json.dumps(student)
    assert "The answer is 42" in full_text and "answer = 42" in full_text
    assert "42" not in student_text and "Secret" not in student_text
    assert "check('E1', 1.0)" in student_text and "After the solution." in student_text
    assert "Kept." in student_text


WHEEL = "rocketlib-0.1.0-py3-none-any.whl"


def test_jupyterlite_setup_cell_installs_only_the_books_wheel_and_only_in_pyodide():
    source = lite.setup_cell(WHEEL)["source"]
    # the exact wheel from the book's own site, never a name that PyPI could answer
    assert f'piplite.install(f"{{book}}/_static/live/wheels/{WHEEL}")' in source
    assert not re.search(r"pip install\s+-?\S*\s*rocketlib\b", source)
    assert 'if sys.platform == "emscripten":' in source
    # matplotlib's font cache from the same site, where the build put it
    assert 'pyfetch(f"{book}/_static/live/fontlist.json")' in source
    # in CPython (plain Jupyter, Colab) the cell runs, and does nothing
    namespace = {}
    code = compile(source, "<setup>", "exec", flags=ast.PyCF_ALLOW_TOP_LEVEL_AWAIT)
    result = eval(code, namespace)
    if inspect.iscoroutine(result):
        asyncio.run(result)
    assert not {"piplite", "book", "pyfetch", "fonts"} & set(namespace)


def test_the_version_of_a_notebook_follows_its_cells_only():
    nb = _nb(_md("# Title", 0), _code("x = 1", 1))
    same = json.loads(json.dumps(nb))
    same["cells"][1]["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "1\n"}]
    same["metadata"]["book_version"] = "whatever"
    changed = json.loads(json.dumps(nb))
    changed["cells"][1]["source"] = "x = 2"
    assert lite.version(nb) == lite.version(same) != lite.version(changed)
    assert re.fullmatch(r"[0-9a-f]{16}", lite.version(nb))


def _app(live_ok_fetch, live_book=True):
    def fetch():
        if not live_ok_fetch:
            raise ConnectionError("registry unreachable")

    return SimpleNamespace(builder=SimpleNamespace(name="html", format="html"), fetch=fetch,
                           config=SimpleNamespace(live_book=live_book), tags=set())


def _figure_doctree(figure_id):
    from docutils import nodes
    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from docutils.utils import new_document

    doc = new_document("x", get_default_settings(Parser))
    doc += nodes.figure("", ids=[figure_id])
    return doc


def test_without_the_runtime_the_book_builds_without_live_buttons(monkeypatch):
    from docutils import nodes

    app = _app(live_ok_fetch=False)
    monkeypatch.setattr(runtime, "fetch", app.fetch)
    live._init(app)
    assert app.live_ok is False and "live_book" not in app.tags  # the intro's wheel link goes
    doc = _figure_doctree("fig-13-3")
    live._insert(app, doc, "book/x")
    assert not list(doc.findall(nodes.raw)) and not app.live_pages


def test_live_book_false_leaves_the_live_parts_out_without_fetching(monkeypatch):
    from docutils import nodes

    def fetch():
        raise AssertionError("the runtime was fetched")

    monkeypatch.setattr(runtime, "fetch", fetch)
    app = _app(live_ok_fetch=True, live_book=False)
    live._init(app)
    doc = _figure_doctree("fig-13-4")
    live._insert(app, doc, "book/x")
    assert app.live_ok is False and not list(doc.findall(nodes.raw)) and not app.tags


def test_a_button_goes_beside_each_figure_of_the_registry(monkeypatch):
    from docutils import nodes

    from rocketlib.widgets import EXPLORERS

    monkeypatch.setattr(runtime, "fetch", lambda: None)
    app = _app(live_ok_fetch=True)
    live._init(app)
    assert "live_book" in app.tags  # the intro links the wheel the build ships
    app.lite_ok = False  # figures only: no notebook launcher (it needs the build's env)
    for figure_id, entry in EXPLORERS.items():
        doc = _figure_doctree(figure_id)
        live._insert(app, doc, "book/x")
        (raw,) = doc.findall(nodes.raw)
        assert f'data-live-figure="{entry.number}"' in raw.astext()
        assert f'data-figure-id="{figure_id}"' in raw.astext()
    doc = _figure_doctree("fig-13-5")  # not an explorer's figure
    live._insert(app, doc, "book/x")
    assert not list(doc.findall(nodes.raw))


def test_a_hash_mismatch_stops_the_build(monkeypatch):
    def fetch():
        raise runtime.VerificationError("numpy: sha256 differs")

    monkeypatch.setattr(runtime, "fetch", fetch)
    with pytest.raises(RuntimeError, match="VERIFICATION FAILED"):
        live._init(_app(live_ok_fetch=True))


def test_instructor_notebook_collapses_gated_solutions_without_their_outputs():
    answer = _code("check('E1', 42)", 3)
    answer["outputs"] = [{"output_type": "display_data", "metadata": {},
                          "data": {"text/markdown": "**Correct**"}}]
    asked = _code("check('E1', 1.0)", 1)
    asked["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "try again\n"}]
    source = _nb(
        _md(":::{exercise} E1\nQuestion.\n:::", 0), asked,
        _md("```{solution-start} E1\n:class: dropdown\n```", 2),
        _md("Work it out: 42.", 5), answer,
        _md("```{solution-end}\n```\nAfter the solution.", 4),
    )
    full = notebooks.reader_notebook(source, {})
    by_id = {c["id"]: c for c in full["cells"]}
    assert by_id["m5"]["metadata"]["jupyter"] == {"source_hidden": True}
    assert by_id["c3"]["metadata"]["jupyter"] == {"source_hidden": True, "outputs_hidden": True}
    assert by_id["c3"]["outputs"] == [] and "Correct" not in json.dumps(full)
    # the exercise, its check cell and what follows the solution stay open
    assert "jupyter" not in by_id["c1"]["metadata"] and by_id["c1"]["outputs"]
    assert not any("jupyter" in c["metadata"] for c in full["cells"]
                   if "After the solution." in "".join(c["source"]))
    import nbformat
    nbformat.validate(nbformat.from_dict(full))


# --- a course's student edition: the assessed exercises ship without their solvers ----------

ASSESSED = ("E13.4.5", "P13.3")


def test_strip_assessed_leaves_a_stub_for_each_assessed_solver_and_the_rest_as_it_was():
    source = (runtime.ROOT / runtime.CATALOGUE).read_text(encoding="utf-8")
    stripped = runtime.strip_assessed(source, ASSESSED)

    def solvers(text):
        out = {}
        for node in ast.parse(text).body:
            if isinstance(node, ast.FunctionDef):
                for deco in node.decorator_list:
                    if isinstance(deco, ast.Call) and getattr(deco.func, "id", "") == "exercise":
                        out[deco.args[0].value] = node
        return out

    before, after = solvers(source), solvers(stripped)
    assert set(before) == set(after)  # every exercise still registered
    for exercise_id in before:
        if exercise_id in ASSESSED:  # the body is the stub alone (after a docstring, if any)
            body = [ast.unparse(n) for n in after[exercise_id].body
                    if not isinstance(n, ast.Expr)]
            assert body == [f"raise GradedByInstructor({exercise_id!r})"], body
            assert (after[exercise_id].args.kwonlyargs == []) == (
                before[exercise_id].args.kwonlyargs == [])  # the signature kept
            # the instructor's notes are left out; every other field of the exercise stays
            (deco_before,), (deco_after,) = (before[exercise_id].decorator_list,
                                             after[exercise_id].decorator_list)
            assert {k.arg for k in deco_before.keywords} - {k.arg for k in deco_after.keywords} \
                == {"grading_notes", "misconceptions"}
            assert ([ast.dump(k) for k in deco_after.keywords]
                    == [ast.dump(k) for k in deco_before.keywords
                        if k.arg not in ("grading_notes", "misconceptions")])
        else:
            assert ast.dump(after[exercise_id]) == ast.dump(before[exercise_id]), exercise_id
    assert "payload_for_delta_v(dv, PROBLEM_13_2.stages)" in source
    assert "payload_for_delta_v(dv, PROBLEM_13_2.stages)" not in stripped
    from rocketlib.exercises import EXERCISES

    assert EXERCISES["P13.3"].grading_notes[:60] in source  # the first line of its literal
    assert EXERCISES["P13.3"].grading_notes[:60] not in stripped
    assert EXERCISES["P13.4"].grading_notes[:60] in stripped  # practice: as it was
    with pytest.raises(ValueError, match=r"does not define: \['E99.1'\]"):
        runtime.strip_assessed(source, ("E99.1",))


def test_a_course_wheel_checks_assessed_answers_for_form_only(tmp_path):
    wheel = runtime._rocketlib_wheel(tmp_path, ASSESSED)
    with zipfile.ZipFile(wheel) as z:
        shipped = z.read(runtime.CATALOGUE.as_posix()).decode()
    assert "GradedByInstructor('E13.4.5')" in shipped and "GradedByInstructor('P13.3')" in shipped
    script = f"""
import sys
sys.path.insert(0, {str(wheel)!r})
import rocketlib
from rocketlib.exercises import GradedByInstructor, check
from rocketlib.exercises.registry import solution
assert rocketlib.__file__.startswith({str(wheel)!r}), rocketlib.__file__
try:
    solution("E13.4.5")
except GradedByInstructor:
    pass
else:
    raise SystemExit("the assessed answer was reached")
print(check("E13.4.5", 2000.0))
print(check("E13.4.5", (2.0, "s")))
print(check("P13.3", (2.5, "t")))
print(check("E13.2.2", (7.76, "km/s")))
from rocketlib.exercises import EXERCISES
assert not EXERCISES["P13.3"].grading_notes and not EXERCISES["P13.3"].misconceptions
assert EXERCISES["E13.2.2"].grading_notes  # a practice exercise keeps its notes
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.splitlines()
    assert lines[0] == "E13.4.5: Recorded; graded by your instructor."
    assert lines[1].startswith("E13.4.5: Not yet: this asks for a mass")  # the unit still is
    assert lines[2] == "P13.3: Recorded; graded by your instructor."
    assert lines[3] == "E13.2.2: Correct (within 0.5 %)."  # practice: self-checked as before
