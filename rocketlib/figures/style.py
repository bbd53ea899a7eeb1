"""Sizes, palette and the small helpers every figure of the book is built with.

Part of :mod:`rocketlib.figures`, which re-exports every public name.
"""

from __future__ import annotations

import io

from matplotlib.figure import Figure

WIDTH = 7.0
"""Width of a full-width figure [in], the book's text width."""

DPI = 100
"""Resolution of the figures on screen [dots per inch]; 7 in are 700 px."""

NARROW_WIDTH = 3.5
"""Width of the one-column layout of the interactive figures [in], for a phone's screen."""

COLORS = (
    "#3f90da", "#ffa90e", "#bd1f01", "#94a4a2", "#832db6",
    "#a96b59", "#e76300", "#b9ac70", "#717581", "#92dadd",
)
"""matplotlib's ``petroff10`` colour cycle (colour-blind safe), in its order."""

_BLUE, _ORANGE, _RED, _GREY, _PURPLE = COLORS[:5]
_INK = "#222222"
_LABEL_SIZE = 10  # axis labels and annotations [pt]
_SMALL_SIZE = 9  # tick labels, legends, notes [pt]


class _BookFigure(Figure):
    """A Figure that Jupyter shows as PNG even when no pyplot backend is active.

    IPython's inline backend registers a PNG formatter for Figures only once
    pyplot has loaded it; a figure made without pyplot would otherwise show
    only its text repr. When that formatter is registered it takes precedence
    over this method, so nothing is shown twice.
    """

    def _repr_png_(self):
        buffer = io.BytesIO()
        self.savefig(buffer, format="png", bbox_inches="tight")
        return buffer.getvalue()


def _figure(height, *, width=WIDTH, margins=None):
    """A new figure ``width`` (the book's) by ``height`` inches, laid out by constrained layout.

    ``margins`` = (left, right, bottom, top, space) fixes the subplot layout
    instead (sides in inches, the space between panels as a fraction of their
    width or height): the interactive figures redraw far faster without a
    layout engine.
    """
    if margins is None:
        return _BookFigure(figsize=(width, height), dpi=DPI, layout="constrained")
    fig = _BookFigure(figsize=(width, height), dpi=DPI)
    left, right, bottom, top, space = margins
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height,
                        top=1 - top / height, wspace=space, hspace=space)
    return fig


def _style(ax, xlabel, ylabel):
    """Label the axes and strip them of what carries no information."""
    ax.set_xlabel(xlabel, fontsize=_LABEL_SIZE)
    ax.set_ylabel(ylabel, fontsize=_LABEL_SIZE)
    ax.tick_params(labelsize=_SMALL_SIZE)
    ax.spines[["top", "right"]].set_visible(False)


def _pin_labels(ax, below=0.3, left=0.42):
    """Fix the axis labels ``below`` and ``left`` inches off the axes, and keep them there.

    matplotlib otherwise re-places them on every draw by measuring the tick labels,
    which costs a redraw of an interactive figure (fixed margins) about a sixth of
    its time. The offsets leave room for tick labels of up to four digits.
    """
    width, height = ax.get_position().size * ax.figure.get_size_inches()
    ax.xaxis.set_label_coords(0.5, -below / height)
    ax.yaxis.set_label_coords(-left / width, 0.5)


def _panel_title(ax, text):
    """A title at the axes' top left, as a plain text: Axes titles are re-placed on every
    draw, which an interactive figure cannot afford."""
    ax.annotate(text, xy=(0.0, 1.0), xycoords="axes fraction", xytext=(0.0, 5.0),
                textcoords="offset points", fontsize=_LABEL_SIZE, ha="left", va="bottom")


def _message(ax):
    """An empty text in the middle of ``ax``, for 'no solution' messages."""
    return ax.text(
        0.5, 0.6, "", transform=ax.transAxes, ha="center", va="center", fontsize=_LABEL_SIZE,
        color=_RED, zorder=5,
        bbox={"boxstyle": "round,pad=0.4", "facecolor": "white", "edgecolor": _RED},
    )
