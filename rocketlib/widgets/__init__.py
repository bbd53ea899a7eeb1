"""Live versions of Figs 13.3, 13.4 and 13.8: explorers, each one model and two views of it.

An explorer (:class:`Explorer`) is a figure of :mod:`rocketlib.figures`, redrawn in place,
and the controls that set its parameters. It is a model only: its controls are plain data
(:class:`Control`: name, label, kind, range and step in the control's own units, the control
it moves with), and every value a view hands it is checked (:meth:`Explorer.set`): one it
cannot take is refused with a short message, and the last good value kept. It imports no
widget toolkit (it draws with matplotlib's Agg canvas), so the same object runs in Jupyter
and in the reader's browser. Two views draw it:

* in Jupyter, ipywidgets controls: :func:`gravity_turn_explorer`,
  :func:`payload_ratio_explorer` and :func:`stage_count_explorer` return one
  (:class:`rocketlib.widgets.jupyter.ExplorerView`, imported on first use);
* in the live book, the page's own HTML controls, drawn from :meth:`Explorer.describe`
  and :meth:`Explorer.state` (``book/_ext/live``).

The controls start at the chapter's values, the defaults of the matching figure function.
:data:`EXPLORERS` is the registry of the three: each figure's id in the book -> its
:class:`LiveFigure` (number, title, controls; ``EXPLORERS[id].explorer()`` makes one).

Example
-------
>>> explorer = EXPLORERS["fig-13-8"].explorer()
>>> explorer.set("max_stages", 5)
True
>>> explorer.set("isp", "3OO")
False
>>> explorer.message
"specific impulse Isp [s]: '3OO' is not a number; kept 350 s."
"""

from rocketlib.widgets.explorers import (
    EXPLORERS,
    GRAVITY_TURN,
    PAYLOAD_RATIO,
    STAGE_COUNT,
    TILT_RANGE_DEG,
    LiveFigure,
)
from rocketlib.widgets.model import KINDS, Control, Explorer

__all__ = ["EXPLORERS", "KINDS", "TILT_RANGE_DEG", "Control", "Explorer", "LiveFigure",
           "gravity_turn_explorer", "payload_ratio_explorer", "stage_count_explorer"]


def _in_jupyter(live):
    from rocketlib.widgets.jupyter import ExplorerView  # ipywidgets only where Jupyter draws

    return ExplorerView(live.explorer())


def gravity_turn_explorer():
    """Fig. 13.3 with controls: the gravity turn of Example 13.3, re-simulated on every move.

    Sliders for the pitchover altitude, the liftoff thrust-to-weight ratio, the
    specific impulse, the mass ratio, the diameter and the drag coefficient,
    starting at the chapter's values (see
    :func:`rocketlib.figures.gravity_turn_figure`). The sensitive pitchover
    angle gamma_0 has a number box (to 0.001 deg, up to 90 deg: straight up)
    and a logarithmic slider of the tilt 90 deg - gamma_0, so that a drag
    spends as much room on 0.01-0.1 deg as on 1-10 deg; each follows the other.
    The liftoff mass stays at 68,000 kg. The readout gives the burnout state
    and the maximum dynamic pressure. A thrust-to-weight ratio of 1 or less, or
    an ascent that falls back to the ground, shows a message in the figure.

    Returns
    -------
    rocketlib.widgets.jupyter.ExplorerView
        An ``ipywidgets.VBox``: ``controls`` (name -> widget), ``readout``,
        ``image``, ``alt``, and ``explorer``, the model it drives.
    """
    return _in_jupyter(GRAVITY_TURN)


def payload_ratio_explorer():
    """Fig. 13.4 with controls: which structural ratios are drawn, and a point read off.

    The structural ratios are picked from a list (Ctrl- or Cmd-click, or
    Shift and the arrow keys, for several); one slider sets the largest payload
    ratio on the axis, another the payload ratio lambda, up to that one, at which
    every curve is marked and read off in the readout. They start at the defaults
    of :func:`rocketlib.figures.payload_ratio_figure`, the point at lambda = 0.1.

    Returns
    -------
    rocketlib.widgets.jupyter.ExplorerView
        See :func:`gravity_turn_explorer`.
    """
    return _in_jupyter(PAYLOAD_RATIO)


def stage_count_explorer():
    """Fig. 13.8 with sliders: burnout speed of 1 to N similar stages and its limit.

    Sliders for the specific impulse, the payload fraction, the structural
    ratio and the largest number of stages N, starting at the values of
    Examples 13.4 and 13.5 (see :func:`rocketlib.figures.stage_count_figure`),
    and for the number of stages, up to N, whose burnout speed the readout gives
    beside the limit of infinitely many stages (ringed in the figure; 2 to start).

    Returns
    -------
    rocketlib.widgets.jupyter.ExplorerView
        See :func:`gravity_turn_explorer`.
    """
    return _in_jupyter(STAGE_COUNT)
