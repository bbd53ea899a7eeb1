"""The chapter summary's concept map: how Sections 13.2-13.6 lead into one another.

Part of :mod:`rocketlib.figures`, which re-exports every public name.
"""

from __future__ import annotations

from matplotlib import patches

from rocketlib.figures.style import _BLUE, _INK, _LABEL_SIZE, _ORANGE, _SMALL_SIZE, _BookFigure
from rocketlib.figures.style import DPI as _DPI

CONCEPT_MAP_WIDTH = 4.6
"""Width of the concept map [in]: 460 px, which a phone shows whole at legible size."""

# (section, short title, the equations it contributes), in reading order, top to bottom
CONCEPTS = (
    ("13.2", "Equations of motion", "Eqs. (13.6)–(13.8)"),
    ("13.3", "Thrust and $I_{sp}$", "Eqs. (13.16), (13.21)"),
    ("13.4", "Rocket equation, losses", "Eqs. (13.26), (13.27)"),
    ("13.4", "Sounding rocket, gravity turn", "Examples 13.1–13.3"),
    ("13.5", "Restricted staging", "Eqs. (13.38), (13.61)"),
    ("13.6", "Optimal staging", "Eqs. (13.86), (13.87)"),
)
"""The boxes of :func:`concept_map_figure`: section, title and equation numbers."""

# what carries each box into the next, written beside the arrow between them
LINKS = (
    "the thrust $T$ is still open",
    "Eq. (13.22) into Eq. (13.6)",
    "fly it to find the losses",
    "one stage is short of orbit",
    "let the stages differ",
)
"""The labels of the arrows of :func:`concept_map_figure`, box k to box k + 1."""

_BOX_W, _BOX_H, _STEP = 3.3, 0.78, 1.18  # box width and height, centre spacing [in]


def concept_map_figure():
    """The concept map of the chapter summary: Sections 13.2-13.6 as a chain of boxes.

    Six boxes, top to bottom, each naming its section, a short title and the
    equation numbers it contributes (:data:`CONCEPTS`): the equations of motion,
    the thrust equation and specific impulse, the rocket equation with its drag
    and gravity losses, the sounding rocket and the gravity turn that evaluate
    them, restricted staging and optimal staging. An arrow joins each box to the
    next, labelled with what carries one into the other (:data:`LINKS`), and a
    curved arrow on the left marks that the gravity turn integrates the
    equations of motion themselves. The figure is 4.6 in wide, narrow enough for
    a phone to show it whole with its text (10 pt, notes 9 pt) legible.

    Returns
    -------
    matplotlib.figure.Figure
        The diagram (no axes).

    Examples
    --------
    >>> fig = concept_map_figure()
    >>> [t.get_text() for t in fig.axes[0].texts][:2]
    ['13.2  Equations of motion', 'Eqs. (13.6)–(13.8)']
    """
    n = len(CONCEPTS)
    height = _STEP * (n - 1) + _BOX_H + 0.3
    fig = _BookFigure(figsize=(CONCEPT_MAP_WIDTH, height), dpi=_DPI)
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_axis_off()
    ax.set_xlim(0.0, CONCEPT_MAP_WIDTH)
    ax.set_ylim(0.0, height)
    left = CONCEPT_MAP_WIDTH - _BOX_W - 0.1
    centre_x = left + 0.5 * _BOX_W
    centres = [height - 0.15 - 0.5 * _BOX_H - k * _STEP for k in range(n)]
    for (section, title, equations), y in zip(CONCEPTS, centres, strict=True):
        staging = section in ("13.5", "13.6")
        ax.add_patch(patches.FancyBboxPatch(
            (left, y - 0.5 * _BOX_H), _BOX_W, _BOX_H,
            boxstyle="round,pad=0,rounding_size=0.1", lw=1.4,
            facecolor="#fdebd0" if staging else "#dceaf7",
            edgecolor=_ORANGE if staging else _BLUE,
        ))
        ax.text(centre_x, y + 0.14, f"{section}  {title}", ha="center", va="center",
                fontsize=_LABEL_SIZE, fontweight="bold", color=_INK)
        ax.text(centre_x, y - 0.18, equations, ha="center", va="center",
                fontsize=_LABEL_SIZE, color=_INK)
    arrow = {"arrowstyle": "-|>", "color": _INK, "lw": 1.3, "mutation_scale": 12,
             "shrinkA": 0, "shrinkB": 0}
    for label, upper, lower in zip(LINKS, centres[:-1], centres[1:], strict=True):
        x = left + 0.22
        ax.annotate("", xy=(x, lower + 0.5 * _BOX_H), xytext=(x, upper - 0.5 * _BOX_H),
                    arrowprops=arrow)
        ax.text(x + 0.12, 0.5 * (upper + lower), label, ha="left", va="center",
                fontsize=_SMALL_SIZE, color=_INK)
    # the gravity turn integrates Eqs. (13.6)-(13.8) themselves
    ax.annotate("", xy=(left, centres[3]), xytext=(left, centres[0]),
                arrowprops={**arrow, "connectionstyle": "arc,angleA=180,angleB=180,armA=40,"
                            "armB=40,rad=12"})
    ax.text(left - 0.62, 0.5 * (centres[0] + centres[3]), "integrated\nnumerically",
            ha="center", va="center", rotation=90, fontsize=_SMALL_SIZE, color=_INK)
    return fig
