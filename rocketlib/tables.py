"""Small formatted tables for the notebooks: Markdown in Jupyter and the book, text elsewhere.

Numbers are formatted by the caller (explicit precision), so stored notebook
outputs stay the same on every machine.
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
        lines = ["| " + " | ".join(self.header) + " |",
                 "|" + "|".join(" --- " for _ in self.header) + "|"]
        lines += ["| " + " | ".join(row) + " |" for row in self.rows]
        return "\n".join(lines)

    def __str__(self):
        cells = [self.header, *self.rows]
        widths = [max(len(row[k]) for row in cells) for k in range(len(self.header))]
        lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip()
                 for row in cells]
        lines.insert(1, "  ".join("-" * w for w in widths))
        return "\n".join(lines)


def table(header, rows):
    """Build a :class:`Table` from a header and rows of cells (each converted with str)."""
    header = tuple(str(h) for h in header)
    return Table(header, tuple(tuple(str(c) for c in row) for row in rows))
