"""Small formatted tables for results: Markdown in Jupyter and the book, text elsewhere.

Numbers are formatted by the caller (explicit precision), so stored notebook
outputs stay the same on every machine. The result classes of the physics
modules build their ``stage_table()`` with :func:`table`.

A leaf of the library: it imports nothing of rocketlib, so every layer may use it.
It holds the one rule for a number that rounds to zero: it is shown as ``0.000``,
never ``-0.000`` (:func:`formatted`); :func:`fixed`, the book's glued numbers, its
printed-against-ours tables and its LaTeX numbers all go through it.

Examples
--------
>>> formatted(-0.0004, ".3f"), formatted(-0.0006, ".3f"), formatted(-0.4, "+,.0f")
('0.000', '-0.001', '+0')
>>> print(table(["quantity", "value"], [["v_bo [km/s]", fixed(5.7367, 3)]]))
quantity     value
-----------  -----
v_bo [km/s]  5.737
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Table", "fixed", "formatted", "table"]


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


def formatted(value, spec):
    """``value`` formatted by ``spec``; a number that shows as zero has no minus sign.

    Formatting -0.0004 with ``".3f"`` gives "-0.000", a sign that only says which way
    the last bits of the arithmetic fell. The sign is dropped wherever every digit
    shown (before any exponent) is zero. This is the library's one rule for it.

    Parameters
    ----------
    value : float
        A real number.
    spec : str
        A format spec, e.g. ``".3f"``, ``",.0f"``, ``"+.2f"``, ``".4g"``.

    Returns
    -------
    str

    Examples
    --------
    >>> formatted(-1e-9, ".3f"), formatted(-1e-9, ".3g"), formatted(-2.5e-4, "+.1%")
    ('0.000', '-1e-09', '+0.0%')
    """
    text = format(value, spec)
    mantissa = text.lower().partition("e")[0]
    if "-" in mantissa and "0" in mantissa and not any(d in mantissa for d in "123456789"):
        text = format(0.0, spec)
    return text


def fixed(value, decimals):
    """``value`` with ``decimals`` decimals, by the rule of :func:`formatted` (no "-0.000")."""
    return formatted(value, f".{decimals}f")
