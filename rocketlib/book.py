r"""Helpers that only the book's notebooks use: glued numbers and equations, printed tables.

The physics modules never import this module; it sits on top of them, like the
figures and widgets. Gluing uses myst-nb (installed with the book's
dependencies), imported only when a glue helper is called; where it is absent
(plain Jupyter, JupyterLite) the helpers check their input and glue nothing. The
book calls them in cells it removes from the pages and the reader notebooks.

Examples
--------
>>> from rocketlib.book import display_math, latex_number, printed_vs_ours, rounded
>>> rounded(5737.123456789012)
5737.123457
>>> latex_number(68_000, ",.0f")
'68{,}000'
>>> shown = display_math("m_f = 9{,}714.3", "t_{bo} = 238.8")
>>> shown.data.count("&=")  # one aligned line each, in one display
2
>>> print(printed_vs_ours([("burnout speed [km/s]", "5.737", 5.7368, ".3f")]))
quantity              chapter  rocketlib  to the printed digits
--------------------  -------  ---------  ---------------------
burnout speed [km/s]    5.737      5.737                 agrees
"""

from __future__ import annotations

import numbers

import numpy as np

from rocketlib.examples import Printed
from rocketlib.tables import formatted, table

__all__ = ["display_math", "glue_exercises", "glue_numbers", "latex_number", "printed_vs_ours",
           "rounded"]


def rounded(value, digits=10):
    """``value`` rounded to ``digits`` significant digits, as a float.

    Ten significant digits still carry the last bits of the floating-point
    arithmetic, which differ between machines (0.5747570394 here, ...393 there):
    glue numbers with :func:`glue_numbers`, at the decimals their text shows.

    Parameters
    ----------
    value : float
        A real number (a numpy scalar or 0-d array too).
    digits : int, optional
        Significant digits kept (10).

    Returns
    -------
    float

    Examples
    --------
    >>> rounded(2 / 3, 4)
    0.6667
    """
    return float(f"{_real('value', value):.{digits}g}")


def _real(name, value):
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a real number (one value, not a sequence or text), "
                         f"got {value!r}")
    return float(value)


def glue_numbers(*, digits, **values):
    """Glue numbers for the page's prose, each rounded to the decimals its text shows.

    ``glue_numbers(digits=3, v_bo_kms=r.burnout_speed / 1e3)`` glues 5.737 for a text
    that shows ``{glue:text}`v_bo_kms:.3f```: the glued value is what the reader reads,
    and the stored output is the same on every machine, whatever the last bits of the
    floating-point arithmetic there. Values shown at different precisions go in
    separate calls.

    Parameters
    ----------
    digits : int
        Decimals kept, those of the text's format (``.3f`` -> 3, ``,.0f`` -> 0).
    **values : float
        Glue name -> number (numpy scalars and 0-d arrays too).

    Raises
    ------
    ValueError
        If no value is given, ``digits`` is not a whole number of decimals, or a value
        is not a single real number (a string, a sequence, a boolean); nothing is
        glued then.

    Notes
    -----
    A value rounds as :func:`rocketlib.tables.formatted` shows it, so one that shows
    as 0.000 is glued as 0.0, never -0.0.

    Examples
    --------
    Outside the book's build (no myst-nb) nothing is glued, but the input is checked:

    >>> glue_numbers(digits=3, v_bo_kms="5.737")
    Traceback (most recent call last):
    ...
    ValueError: v_bo_kms must be a real number (one value, not a sequence or text), got '5.737'
    """
    if not values:
        raise ValueError("glue_numbers needs at least one name=value, got none")
    if isinstance(digits, bool) or not isinstance(digits, numbers.Integral) or digits < 0:
        raise ValueError(f"digits must be an integer >= 0 (decimals shown), got {digits!r}")
    glued = {name: float(formatted(_real(name, value), f".{int(digits)}f"))
             for name, value in values.items()}
    glue = _glue()
    if glue is not None:
        for name, value in glued.items():
            glue(name, value, display=False)


def latex_number(value, spec):
    """A number for LaTeX: formatted by ``spec``, thousands separators as ``{,}``.

    In TeX math a bare comma is punctuation and is followed by a space; ``{,}`` keeps
    "68{,}000" together. A value that shows as zero has no minus sign
    (:func:`rocketlib.tables.formatted`).

    Parameters
    ----------
    value : float
        A real number (a numpy scalar or 0-d array too).
    spec : str
        Its format spec, e.g. ``",.0f"``, ``".4f"``, ``"g"``.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        If ``value`` is not a single real number.

    Examples
    --------
    >>> latex_number(9714.2857, ",.1f"), latex_number(-1e-9, ".3f"), latex_number(0.05, "g")
    ('9{,}714.3', '0.000', '0.05')
    """
    return formatted(_real("value", value), spec).replace(",", "{,}")


def display_math(*lines, gap="4pt"):
    r"""A displayed equation, for ``{glue:md}``: typeset in the book and in Jupyter alike.

    One line is displayed as it is; several are set one under the other, aligned
    at their first ``&`` (or at the first ``=`` where a line has no ``&``), ``gap``
    apart. This is the book's one way to show an equation with its numbers:
    ``glue("name", display_math(...), display=False)`` and, in the Markdown, a
    ``{glue:md}`` block with ``:format: myst``.

    Parameters
    ----------
    *lines : str
        The equation's LaTeX, without dollar signs: one or more lines.
    gap : str, optional
        Extra space between lines, a TeX length ("4pt").

    Returns
    -------
    IPython.display.Markdown
        The equation between display-math delimiters, as Markdown.

    Raises
    ------
    ValueError
        If no line is given, or a line is not a non-empty string.

    Examples
    --------
    >>> display_math(r"c = I_\mathrm{sp}\,g_0 = 3825.9\ \mathrm{m/s}").data.strip("$\n")
    'c = I_\\mathrm{sp}\\,g_0 = 3825.9\\ \\mathrm{m/s}'
    """
    from IPython.display import Markdown

    if not lines:
        raise ValueError("display_math needs at least one line of LaTeX, got none")
    for k, line in enumerate(lines):
        if not isinstance(line, str) or not line.strip():
            raise ValueError(f"lines[{k}] must be a non-empty LaTeX string, got {line!r}")
    if len(lines) == 1:
        return Markdown(f"$$\n{lines[0]}\n$$")
    rows = [line if "&" in line else line.replace("=", "&=", 1) for line in lines]
    body = rf"\\[{gap}]".join(rows)
    return Markdown(f"$$\n\\begin{{aligned}}{body}\\end{{aligned}}\n$$")


def _glue():
    """myst-nb's glue, or None outside the book's build (plain Jupyter, JupyterLite)."""
    try:
        from myst_nb import glue
    except ImportError:
        return None
    return glue


def printed_vs_ours(rows):
    """A table of the chapter's printed values beside ours, judged to the printed digit.

    Parameters
    ----------
    rows : iterable of tuple
        ``(quantity, printed, ours, fmt)`` or ``(quantity, printed, ours, fmt, unit)``:
        the quantity's name; the chapter's value as printed, either its text
        (thousands separators allowed) or a :class:`rocketlib.examples.Printed`
        (which knows its last digit); our value (a number in the same unit);
        the format spec for ours (e.g. ``".3f"``); and, where neither the printed
        decimals nor a ``Printed`` show it, the unit of the last printed digit
        (e.g. 10 for "131,990").

    Returns
    -------
    Table
        Columns quantity, chapter, rocketlib and whether ours agrees to within
        half a unit of the last printed digit (else by how much it is off).

    Examples
    --------
    >>> from rocketlib.examples import Printed
    >>> t = printed_vs_ours([("m_p1 [kg]", Printed("131,990", last_digit=10), 131_993.0, ",.0f")])
    >>> t.rows[0]
    ('m_p1 [kg]', '131,990', '131,993', 'agrees')
    """
    out = []
    for quantity, printed, ours, fmt, *unit in rows:
        if unit or not isinstance(printed, Printed):
            printed = Printed(str(printed), last_digit=unit[0] if unit else None)
        diff = ours - printed.value
        out.append((quantity, printed.text, formatted(ours, fmt), "agrees"
                    if printed.agrees(ours) else f"off by {formatted(diff, '+' + fmt)}"))
    return table(("quantity", "chapter", "rocketlib", "to the printed digits"), out)


def glue_exercises(section):
    """Glue the title, question and self-check text of a section's exercises for its page.

    For the book's exercise pages: the names are ``"<id>-title"``,
    ``"<id>-question"`` and ``"<id>-parts"``, so the page shows exactly the text
    that :func:`rocketlib.exercises.check` grades against. Outside the book's build
    (plain Jupyter, JupyterLite, where myst-nb is absent) nothing is glued: the
    reader notebooks already carry the text.

    Parameters
    ----------
    section : str
        A chapter section, e.g. ``"13.5"``.

    Returns
    -------
    tuple of str
        The ids glued, in registry order.
    """
    from rocketlib.exercises import EXERCISES

    ids = tuple(ex.id for ex in EXERCISES.values() if ex.section == section)
    if not ids:
        sections = sorted({ex.section for ex in EXERCISES.values()})
        raise ValueError(f"section must be one of {sections}, got {section!r}")
    glue = _glue()
    if glue is None:
        return ids
    from IPython.display import Markdown

    for exercise_id in ids:
        ex = EXERCISES[exercise_id]
        for kind, text in (("title", ex.heading), ("question", ex.question),
                           ("parts", ex.self_check_markdown())):
            glue(f"{exercise_id}-{kind}", Markdown(text), display=False)
    return ids
