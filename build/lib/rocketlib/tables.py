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


def rounded(value, digits=10):
    """``value`` rounded to ``digits`` significant digits, as a float.

    For numbers glued into the book's prose: more digits than any text shows,
    and the same stored output on every machine, whatever the last bits of the
    floating-point arithmetic there.
    """
    return float(f"{value:.{digits}g}")


def printed_vs_ours(rows):
    """A table of the chapter's printed values beside ours, judged to the printed digit.

    Parameters
    ----------
    rows : iterable of tuple
        ``(quantity, printed, ours, fmt)`` or ``(quantity, printed, ours, fmt, unit)``:
        the quantity's name, the chapter's value as printed (text, thousands
        separators allowed), our value (a number in the same unit), the format
        spec for ours (e.g. ``".3f"``) and, where the printed decimals do not
        show it, the unit of the last printed digit (e.g. 10 for "131,990").

    Returns
    -------
    Table
        Columns quantity, chapter, rocketlib and whether ours agrees to within
        half a unit of the last printed digit (else by how much it is off).
    """
    out = []
    for quantity, printed, ours, fmt, *unit in rows:
        decimals = len(printed.partition(".")[2])
        last_digit = unit[0] if unit else 10.0**-decimals
        diff = ours - float(printed.replace(",", ""))
        agrees = abs(diff) <= 0.5 * last_digit * (1 + 1e-9)
        out.append((quantity, printed, format(ours, fmt),
                    "agrees" if agrees else f"off by {diff:+{fmt}}"))
    return table(("quantity", "chapter", "rocketlib", "to the printed digits"), out)


def fixed(value, decimals):
    """``value`` with ``decimals`` decimals, never as "-0.000" for a tiny negative value."""
    return f"{round(value, decimals) + 0.0:.{decimals}f}"
