"""The worked examples' code cells, run in place: the Python side of "Edit and run".

A chapter page's worked examples each come with their code cell. The page holds the
program of its reader notebook (every code cell the reader's notebook keeps, by its index
in the book's notebook), and the reader may edit one cell and run it in the page's one
Python (worker.js, host.py). The cell is run after the earlier cells it needs, found by
name: for every name the cell reads (even one it also binds, as in ``x = x + 1``), the
latest earlier cell that binds it, and so on for that cell's own needs. A needed cell runs
once per page, as a notebook's cells run once, so the cells of a page share one
namespace, as in Jupyter.

What a run shows, in order: what the cell printed, the value of its last expression (a
matplotlib figure as a PNG image, a table by its Markdown, anything else by its ``repr``)
and what ``display`` was given, or the error in one line with the line of the cell it
came from.

This module needs only the standard library, matplotlib (for figures, imported when one is
drawn) and whatever the page's own cells import: tests/book/test_live_cells.py runs it in
CPython on the book's own notebooks, and the worker under Pyodide.
"""

from __future__ import annotations

import ast
import builtins
import contextlib
import io
import sys
from dataclasses import dataclass

CELL = "<your code>"  # the file name a cell's code is compiled under
_BUILTINS = frozenset(dir(builtins))


def _bound(statements):
    """The names a list of module-level statements binds (imports, assignments, defs...)."""
    names = set()
    for node in statements:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            for alias in node.names:
                names.add(alias.asname or alias.name.split(".")[0])
            continue
        for child in ast.walk(node):  # assignments, loop and with targets, walruses
            if isinstance(child, ast.Name) and isinstance(child.ctx, ast.Store):
                names.add(child.id)
            elif isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(child.name)  # a def inside an if or a try
    return names


def _read(tree):
    """The names a cell reads (loads) anywhere in it: a superset of what it needs."""
    return {node.id for node in ast.walk(tree)
            if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load)}


@dataclass(frozen=True)
class Cell:
    """One code cell of the page's program: its index in the book's notebook and code."""

    index: int
    source: str
    binds: frozenset  # the names it binds at module level
    reads: frozenset  # every name it reads

    @classmethod
    def parse(cls, index, source):
        tree = ast.parse(source)  # the book's own cells always parse
        return cls(index, source, frozenset(_bound(tree.body)), frozenset(_read(tree)))


def needed(reads, earlier):
    """The cells of ``earlier`` (in page order) a cell that reads ``reads`` needs, in order.

    For each name, the latest earlier cell binding it; then, the same for the names those
    cells read, among the cells before each. Names no cell binds (builtins, a typo) are left
    for Python to report.
    """
    chosen = {}
    todo = [(name, len(earlier)) for name in reads if name not in _BUILTINS]
    while todo:
        name, before = todo.pop()
        for position in range(before - 1, -1, -1):
            cell = earlier[position]
            if name in cell.binds:
                if position not in chosen:
                    chosen[position] = cell
                    # every name it reads, even one it binds too (x = x + 1)
                    todo.extend((n, position) for n in cell.reads if n not in _BUILTINS)
                break
    return [chosen[p] for p in sorted(chosen)]


class Output(list):
    """What a run shows: ("text", str), ("image", png bytes) and ("error", str) items."""

    def show(self, value):
        if value is None:
            return
        from matplotlib.figure import Figure  # only now: not every run draws

        if isinstance(value, Figure):
            buffer = io.BytesIO()
            value.savefig(buffer, format="png", dpi=value.dpi)
            self.append(("image", buffer.getvalue()))
        elif hasattr(value, "_repr_markdown_"):
            self.append(("text", value._repr_markdown_()))
        else:
            self.append(("text", repr(value)))

    def text(self, text):
        if text:
            if self and self[-1][0] == "text":
                self[-1] = ("text", self[-1][1] + text)
            else:
                self.append(("text", text))


def _error(error):
    """One line: the error, and the line of the reader's code it came from."""
    line = getattr(error, "lineno", None) if isinstance(error, SyntaxError) else None
    trace = error.__traceback__
    while trace is not None:
        if trace.tb_frame.f_code.co_filename == CELL:
            line = trace.tb_lineno
        trace = trace.tb_next
    where = f" (line {line})" if line else ""
    message = error.msg if isinstance(error, SyntaxError) else str(error)
    return f"{type(error).__name__}{where}: {message}"


def _pyplot_figures(output):
    """Figures the reader's code drew with pyplot (the book's cells never do), then closed."""
    pyplot = sys.modules.get("matplotlib.pyplot")
    if pyplot is None:
        return
    for number in pyplot.get_fignums():
        output.show(pyplot.figure(number))
    pyplot.close("all")


class Page:
    """The cells of one page, run in one namespace."""

    def __init__(self, program):
        """``program``: ``[{"index": i, "source": code}, ...]``, the page's cells in order."""
        self.program = [Cell.parse(c["index"], c["source"]) for c in program]
        self.ran = set()  # indices of the book's cells already run
        self.namespace = {"__name__": "__main__"}

    def run(self, index, code):
        """Run ``code`` as the cell at ``index``, after the earlier cells it needs.

        Returns ``(output, ran)``: the :class:`Output` of the run and the indices of the
        book's cells run first.
        """
        output = Output()

        def display(*values):
            for value in values:
                output.show(value)

        self.namespace["display"] = display
        try:
            tree = ast.parse(code, CELL)
        except SyntaxError as error:
            output.append(("error", _error(error)))
            return output, []
        earlier = [cell for cell in self.program if cell.index < index]
        first = [cell for cell in needed(_read(tree), earlier)
                 if cell.index not in self.ran]
        for cell in first:
            try:
                with contextlib.redirect_stdout(io.StringIO()):
                    exec(compile(cell.source, f"<cell {cell.index}>", "exec"), self.namespace)
            except Exception as error:  # the book's cell, run with the reader's changes
                output.append(("error", f"The book's earlier cell that this one needs failed: "
                                        f"{type(error).__name__}: {error}"))
                return output, [c.index for c in first]
            self.ran.add(cell.index)
        last = tree.body.pop() if tree.body and isinstance(tree.body[-1], ast.Expr) else None
        printed = io.StringIO()
        try:
            with contextlib.redirect_stdout(printed):
                exec(compile(tree, CELL, "exec"), self.namespace)
                value = (eval(compile(ast.Expression(last.value), CELL, "eval"), self.namespace)
                         if last is not None else None)
            output.text(printed.getvalue())
            output.show(value)
            _pyplot_figures(output)
        except Exception as error:  # the reader's code: say what went wrong, in one line
            output.text(printed.getvalue())
            output.append(("error", _error(error)))
        self.ran.add(index)
        return output, [c.index for c in first]

