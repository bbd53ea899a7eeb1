"""The figures of Chapter 13, each a plain function that returns a matplotlib Figure.

Every function builds a new :class:`matplotlib.figure.Figure` directly, without
pyplot, so nothing is registered in pyplot's global state and nothing is shown
on its own: a notebook displays the returned figure (as the last expression of
a cell, or with ``display(fig)``), and an instructor can ``fig.savefig(...)`` it
at print quality. The figures render as PNG in Jupyter whether or not the
inline backend is active (they carry their own ``_repr_png_``).

The keyword parameters default to the chapter's values. Axes carry the quantity
and its SI unit (km and kN are used for display), colours come from the
colour-blind-safe ``petroff10`` palette, and the figures are sized for a book's
text width (7 in) with text of at least 9 pt.

The interactive figures (13.3, 13.4, 13.8) are each drawn by a small public class
(:class:`GravityTurnPlot`, :class:`PayloadRatioPlot`, :class:`StageCountPlot`) that
creates the figure once and redraws it in place with ``update(**params)``;
:mod:`rocketlib.widgets` drives the same classes from sliders. Settings of the
gravity turn with no solution (a thrust-to-weight ratio of 1 or less, or a
vehicle that falls back to the ground) show a short message in the axes rather
than raising.

Figures use the physics modules; the physics never imports this module.

The functions live in submodules by kind: :mod:`~rocketlib.figures.style` (sizes and
palette), :mod:`~rocketlib.figures.diagrams`, :mod:`~rocketlib.figures.ascent`,
:mod:`~rocketlib.figures.staging` and :mod:`~rocketlib.figures.multiplier` (the Lagrange
multiplier of optimal staging); every public name is imported here.
"""

from rocketlib.figures.ascent import (
    GravityTurnPlot,
    ascent_figure,
    delta_v_budget_figure,
    gravity_turn_figure,
    pitchover_sensitivity_figure,
    thrust_altitude_figure,
)
from rocketlib.figures.concept_map import concept_map_figure as concept_map_figure
from rocketlib.figures.diagrams import (
    forces_diagram,
    lagrange_figure,
    parallel_stack_diagram,
    stack_diagram,
    thrust_derivation_diagram,
)
from rocketlib.figures.multiplier import lagrange_speed_figure
from rocketlib.figures.staging import (
    PayloadRatioPlot,
    StageCountPlot,
    payload_ratio_figure,
    stage_count_figure,
    staging_comparison_figure,
)
from rocketlib.figures.style import _SMALL_SIZE as _SMALL_SIZE  # figure text size, for tests
from rocketlib.figures.style import (
    COLORS,
    DPI,
    WIDTH,
)

__all__ = [
    "COLORS",
    "DPI",
    "WIDTH",
    "GravityTurnPlot",
    "PayloadRatioPlot",
    "StageCountPlot",
    "ascent_figure",
    "concept_map_figure",
    "delta_v_budget_figure",
    "forces_diagram",
    "gravity_turn_figure",
    "lagrange_figure",
    "lagrange_speed_figure",
    "parallel_stack_diagram",
    "payload_ratio_figure",
    "pitchover_sensitivity_figure",
    "stack_diagram",
    "stage_count_figure",
    "staging_comparison_figure",
    "thrust_altitude_figure",
    "thrust_derivation_diagram",
]
