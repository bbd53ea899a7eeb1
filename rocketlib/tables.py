"""Small formatted tables for results: Markdown in Jupyter and the book, text elsewhere.

Numbers are formatted by the caller (explicit precision), so stored notebook
outputs stay the same on every machine. The result classes of the physics
modules build their ``stage_table()`` with :func:`table`.

``rounded`` and ``printed_vs_ours`` moved to :mod:`rocketlib.book` (the book's
helpers); importing them from here still works, for notebooks not yet updated.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Table:
    """A table of already formatted cells.

    Attributes
    ----------
    header : tuple of str
        Column titles.
    rows : tuple of tuple of str
        One tuple of cells per row, as long as ``header``.
    """

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]

    def __post_init__(self):
        for k, row in enumerate(self.rows):
            if len(row) != len(self.header):
                raise ValueError(
                    f"rows[{k}] must have {len(self.header)} cells like the header, got {len(row)}"
                )

    def _repr_markdown_(self):
        # the first column (names) left-aligned, the others (numbers) right-aligned
        rule = [" --- "] + [" ---: "] * (len(self.header) - 1)
        lines = ["| " + " | ".join(self.header) + " |", "|" + "|".join(rule) + "|"]
        lines += ["| " + " | ".join(row) + " |" for row in self.rows]
        return "\n".join(lines)

    def __str__(self):
        cells = [self.header, *self.rows]
        widths = [max(len(row[k]) for row in cells) for k in range(len(self.header))]
        lines = [
            "  ".join([row[0].ljust(widths[0])]
                      + [c.rjust(w) for c, w in zip(row[1:], widths[1:], strict=True)]).rstrip()
            for row in cells
        ]
        lines.insert(1, "  ".join("-" * w for w in widths))
        return "\n".join(lines)


def table(header, rows):
    """Build a :class:`Table` from a header and rows of cells (each converted with str)."""
    header = tuple(str(h) for h in header)
    return Table(header, tuple(tuple(str(c) for c in row) for row in rows))


def fixed(value, decimals):
    """``value`` with ``decimals`` decimals, never as "-0.000" for a tiny negative value."""
    return f"{round(value, decimals) + 0.0:.{decimals}f}"


_MOVED_TO_BOOK = ("printed_vs_ours", "rounded")


def __getattr__(name):
    # Thin re-exports of the helpers that moved to rocketlib.book (imported lazily: book
    # imports this module).
    if name in _MOVED_TO_BOOK:
        from rocketlib import book

        return getattr(book, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
