"""Sphinx extension: the book's pages as notebooks that read cleanly in any Jupyter.

When an HTML build finishes, it writes the reader notebook of every notebook page into
``<outdir>/../notebooks/`` (``_build/notebooks``; with every solution removed in the student
edition, whose build sets ``hide_solutions``) and points the pages' download buttons at
them, so a reader downloads the same notebook that ``make lab`` and JupyterLite (the live
extension, which runs after this one) serve. ``app.reader_notebooks`` lists what it wrote.

The source notebooks are written in MyST for the book: numbers come from ``glue``,
equations are referred to by ``{eq}`` roles and exercises sit in ``:::{exercise}``
fences. Plain Jupyter (JupyterLab, JupyterLite, VS Code) shows that markup raw. This
module turns an executed notebook into one that a reader can open anywhere:

* ``{glue:text}`name:.1f``` becomes the value, formatted; ``{glue:md}`` its Markdown;
  a ``{glue:math}`` fence its display math;
* ``{eq}`13.38``` becomes "(13.38)", and a labelled display equation gets ``\\tag``;
* ``{numref}``, ``{ref}`` and ``{doc}`` become plain text or links;
* exercise, solution and admonition fences become quoted boxes with a bold title;
* in the student edition every solution is removed, gated ones (``{solution-start}``
  to ``{solution-end}``, code cells included) with everything between them; in the
  instructor's the cells of a gated solution come collapsed, code cells without outputs.

Code cells keep their outputs from the book's own execution; cells tagged
``remove-cell`` are dropped. Those hold only the glue calls that feed the book's
prose, so a reader notebook has no build plumbing and runs top to bottom without
them (tests/build/test_reader_notebooks.py runs every one).
"""

from __future__ import annotations

import ast
import copy
import json
import re
import shutil
from pathlib import Path

import nbformat
from sphinx.util import logging

logger = logging.getLogger(__name__)

_ROLE = re.compile(r"\{(?P<role>[a-z:-]+)\}`(?P<body>[^`]*)`")
_FENCE_OPEN = re.compile(r"^(?P<fence>:{3,}|`{3,})\{(?P<name>[\w:-]+)\}\s*(?P<arg>.*)$")
_LABELLED_MATH = re.compile(r"\$\$(?P<math>.+?)\$\$[ \t]*\((?P<label>[^)\s]+)\)", re.S)
_TARGET = re.compile(r"^\([\w.:-]+\)=\s*$", re.M)
_TITLES = {
    "exercise": "Exercise", "solution": "Solution", "solution-start": "Solution",
    "note": "Note", "tip": "Tip", "important": "Important", "warning": "Warning",
    "admonition": "", "dropdown": "", "seealso": "See also", "hint": "Hint",
}


def _eq_text(label):
    """'13.38' -> '(13.38)'; an example's 'ex13.1-i' -> '(i)'."""
    return f"({label.rsplit('-', 1)[-1]})" if label.startswith("ex") else f"({label})"


def _glue_text(glue, body):
    name, _, spec = body.partition(":")
    output = glue.get(name)
    if output is None:
        return body
    text = output["data"].get("text/plain", "")
    if not spec:
        return text.strip("'\"")
    try:
        return format(ast.literal_eval(text), spec)
    except (ValueError, SyntaxError, TypeError):
        return text


def _display_math(data):
    """A glued IPython Math object as display math ($$...$$), or None."""
    latex = data.get("text/latex", "").strip()
    if not latex:
        return None
    return "$$" + latex.strip("$").replace("\\displaystyle", "").strip() + "$$"


def _title_and_target(body):
    match = re.match(r"(?P<text>.*?)\s*<(?P<target>[^>]+)>$", body, re.S)
    return (match["text"], match["target"]) if match else (None, body)


def _role(match, glue, figures, titles):
    role, body = match["role"], match["body"]
    if role in ("glue:text", "glue"):
        return _glue_text(glue, body)
    if role == "glue:md":
        output = glue.get(body)
        return output["data"].get("text/markdown", "") if output else body
    if role == "eq":
        return _eq_text(body)
    if role == "numref":
        text, target = _title_and_target(body)
        return text.replace("%s", figures.get(target, "")) if text else figures.get(target, target)
    if role == "doc":
        text, target = _title_and_target(body)
        name = target.rsplit("/", 1)[-1]
        return f"[{text or titles.get(name, name)}]({name}.ipynb)"
    if role in ("ref", "term", "abbr"):
        text, target = _title_and_target(body)
        return text or target.replace("-", " ")
    if role in ("math",):
        return f"${body}$"
    return body


def _markdown(source, glue, figures, titles):
    """One markdown cell's source as plain Jupyter Markdown."""
    source = _LABELLED_MATH.sub(
        lambda m: f"$${m['math'].rstrip()} \\tag{{{_eq_text(m['label'])[1:-1]}}}$$", source)
    source = _TARGET.sub("", source)
    out, stack = [], []
    skip_to = None
    for line in source.split("\n"):
        if skip_to is not None:  # inside a fence replaced as a whole
            if line.strip() == skip_to:
                skip_to = None
            continue
        opened = _FENCE_OPEN.match(line.strip())
        if opened and opened["name"] in ("solution-start", "solution-end"):
            # a gated solution spans cells: a titled rule opens it, a rule closes it
            out += ["---", "", "**Solution**"] if opened["name"] == "solution-start" else ["---"]
            skip_to = opened["fence"]
            continue
        if opened and opened["name"].startswith("glue"):
            output = glue.get(opened["arg"].strip())
            data = output["data"] if output else {}
            text = _display_math(data) or data.get("text/markdown") or data.get("text/plain", "")
            out += [("> " * len(stack)) + t if stack else t for t in text.split("\n")]
            skip_to = opened["fence"]
            continue
        if opened and opened["name"] in _TITLES:
            name = opened["name"]
            title = opened["arg"].strip()
            heading = _TITLES.get(name, "")
            if name == "exercise":
                title = f"{heading} {title}".strip() if title else heading
            elif name in ("solution", "solution-start"):
                title = heading
            else:
                title = title or heading
            stack.append(opened["fence"])
            out.append(f"> **{title}**" if title else ">")
            out.append(">")
            continue
        if stack and line.strip() == stack[-1]:
            stack.pop()
            out.append("")
            continue
        if stack and re.match(r"^\s*:[\w-]+:", line):  # a directive option
            continue
        out.append(("> " * len(stack)) + line if stack else line)
    text = "\n".join(out)
    return _ROLE.sub(lambda m: _role(m, glue, figures, titles), text)


def _figure_numbers(nb):
    """Figure names -> their 'Fig. 13.x' from captions (for {numref} in prose)."""
    names = {}
    for cell in nb["cells"]:
        figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
        caption = re.match(r"(Fig\. 13\.\d+)", figure.get("caption", ""))
        if figure.get("name"):
            names[figure["name"]] = caption[1] if caption else "the figure"
    return names


def _is_solution_start(cell):
    return cell["cell_type"] == "markdown" and re.search(
        r"^[:`]{3,}\{solution-start\}", "".join(cell["source"]), re.M)


def _is_solution_end(cell):
    return cell["cell_type"] == "markdown" and re.search(
        r"^[:`]{3,}\{solution-end\}", "".join(cell["source"]), re.M)


def _gated(cells):
    """Each cell with its place in a gated solution: "start", "inside", "end" or None."""
    inside = False
    for cell in cells:
        if _is_solution_start(cell):
            inside = True
            yield cell, "start"
        elif inside and _is_solution_end(cell):
            inside = False
            yield cell, "end"
        else:
            yield cell, "inside" if inside else None


def _drop_solutions(cells):
    """Remove {solution} fences and gated solutions, code cells and all."""
    kept = []
    for cell, place in _gated(cells):
        if place == "start":
            text = "".join(cell["source"])
            before = re.split(r"^[:`]{3,}\{solution-start\}", text, flags=re.M)[0]
            if before.strip():
                kept.append(dict(cell, source=before))
        elif place == "end":
            after = re.split(r"^[:`]{3,}\s*$", "".join(cell["source"]), maxsplit=1, flags=re.M)
            rest = after[-1] if len(after) > 1 else ""
            if rest.strip():
                kept.append(dict(cell, source=rest))
        elif place is None:
            if cell["cell_type"] == "markdown":
                text = re.sub(r"^(?P<f>[:`]{3,})\{solution\}.*?^(?P=f)\s*$", "",
                              "".join(cell["source"]), flags=re.M | re.S)
                cell = dict(cell, source=text)
            kept.append(cell)
    return kept


def _collapse_solutions(cells):
    """Collapse the cells of each gated solution, code cells without their stored outputs.

    The instructor's notebooks keep their solutions, but a reader opening one should meet
    the exercise first, not its answer and a stored "Correct": JupyterLab and JupyterLite
    show a collapsed cell as a bar to click open (``metadata.jupyter``, nbformat 4.4).
    """
    for cell, place in _gated(cells):
        if place == "inside":
            hidden = {"source_hidden": True}
            if cell["cell_type"] == "code":
                hidden["outputs_hidden"] = True
                cell["outputs"] = []
                cell["execution_count"] = None
            cell.setdefault("metadata", {})["jupyter"] = hidden


def _kept(cells, *, student):
    """The cells a reader notebook keeps: no ``remove-cell``, no solution in the student's."""
    cells = [c for c in cells if "remove-cell" not in c.get("metadata", {}).get("tags", [])]
    return _drop_solutions(cells) if student else cells


def reader_code(nb: dict, *, student: bool = False) -> list[tuple[int, str]]:
    """The code cells the reader notebook of ``nb`` keeps, as (index in ``nb``, source).

    That is the program a reader's notebook runs top to bottom; the live book's "Edit and
    run" cells run from it.
    """
    where = {id(cell): i for i, cell in enumerate(nb["cells"])}
    return [(where[id(cell)], "".join(cell["source"]))
            for cell in _kept(nb["cells"], student=student) if cell["cell_type"] == "code"]


def reader_notebook(executed: dict, glue: dict, *, student: bool = False,
                    titles: dict | None = None) -> dict:
    """The reader's version of one executed book notebook (a new dict).

    ``titles`` maps page file names (no suffix) to their titles, for ``{doc}`` links.
    """
    titles = titles or {}
    nb = copy.deepcopy(executed)
    figures = _figure_numbers(nb)
    cells = _kept(nb["cells"], student=student)
    if not student:
        _collapse_solutions(cells)
    for cell in cells:
        if cell["cell_type"] == "markdown":
            cell["source"] = _markdown("".join(cell["source"]), glue, figures, titles)
        elif cell["cell_type"] == "code":
            tags = cell.get("metadata", {}).get("tags", [])
            if "remove-output" in tags:
                cell["outputs"] = []
            # glue outputs are data for the book, not for the reader
            cell["outputs"] = [o for o in cell.get("outputs", [])
                               if "scrapbook" not in o.get("metadata", {})]
            cell["metadata"].pop("execution", None)
        cell.get("metadata", {}).pop("mystnb", None)
    nb["cells"] = [c for c in cells if c["cell_type"] != "markdown" or c["source"].strip()]
    nb["metadata"].pop("widgets", None)
    return nb


def write_reader_notebooks(executed_dir: Path, docnames, out_dir: Path, *, student=False,
                           titles=None):
    """Write the reader notebooks of ``docnames`` (from ``executed_dir``) flat into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for docname in docnames:
        path = executed_dir / f"{docname}.ipynb"
        if not path.exists():
            continue
        glue_path = executed_dir / f"{docname}.glue.json"
        glue = json.loads(glue_path.read_text(encoding="utf-8")) if glue_path.exists() else {}
        nb = reader_notebook(json.loads(path.read_text(encoding="utf-8")), glue, student=student,
                             titles=titles)
        target = out_dir / path.name
        node = nbformat.from_dict(nb)
        nbformat.validate(node)  # canonical, valid nbformat 4: every front end reads it
        target.write_text(nbformat.writes(node), encoding="utf-8")
        written.append(target)
    return written


def _write(app, exception):
    """Reader notebooks of every notebook page, and the download buttons pointed at them."""
    app.reader_notebooks = []
    if exception is not None or app.builder.name != "html":
        return
    env = app.env
    docs = [d for d in env.found_docs if str(env.doc2path(d)).endswith(".ipynb")]
    titles = {d.rsplit("/", 1)[-1]: env.titles[d].astext() for d in docs if d in env.titles}
    outdir = Path(app.outdir)
    where = outdir.parent / "notebooks"
    app.reader_notebooks = write_reader_notebooks(
        outdir.parent / "jupyter_execute", docs, where,
        student=bool(getattr(app.config, "hide_solutions", False)), titles=titles)
    for doc in docs:
        source = outdir / "_sources" / f"{doc}.ipynb"
        reader = where / f"{doc.rsplit('/', 1)[-1]}.ipynb"
        if source.exists() and reader.exists():
            shutil.copy2(reader, source)
    logger.info(f"reader notebooks: {len(app.reader_notebooks)} in {where}")


def setup(app):
    app.reader_notebooks = []
    # before the live extension's build-finished handler (priority 500), which puts them
    # into JupyterLite
    app.connect("build-finished", _write, priority=400)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
