"""The Lagrange multiplier of optimal staging: the left side of Eq. (13.86) against eta.

Part of :mod:`rocketlib.figures`, which re-exports every public name.
"""

from __future__ import annotations

import numpy as np

from rocketlib._validation import require_greater, require_in_interval, require_int_at_least
from rocketlib.constants import G0
from rocketlib.examples import EXAMPLE_13_7
from rocketlib.figures.style import _SMALL_SIZE, COLORS, _figure, _style
from rocketlib.staging import burnout_speed_range, lagrange_speed, optimal_staging


def lagrange_speed_figure(isp=EXAMPLE_13_7.isp, structural_ratio=EXAMPLE_13_7.structural_ratio,
                          burnout_velocity=EXAMPLE_13_7.burnout_velocity, max_eta=3e-3,
                          n_points=400):
    r"""F(eta), the left side of Eq. (13.86), with the required speed, its root and the limit.

    Every multiplier eta gives each stage the mass ratio of Eq. (13.87) and so a
    burnout speed, F(eta) = sum_i c_i ln n_i (:func:`rocketlib.lagrange_speed`).
    The curve starts at the eta where the last stage to be used reaches n_i = 1,
    max_i 1/(c_i (1 - eps_i)) (below it Eq. (13.87) would give that stage a mass
    ratio under 1), rises steadily, and tends to sum_i c_i ln(1/eps_i) as eta
    grows (:func:`rocketlib.burnout_speed_range`). Optimal staging is the crossing
    with the required burnout speed, which is marked. The axes are in the
    chapter's units, km/s against s/km (Example 13.7 by default).

    Parameters
    ----------
    isp : sequence of float, optional
        Specific impulse of each stage, stage 1 first [s].
    structural_ratio : sequence of float, optional
        Structural ratio of each stage, stage 1 first, each in (0, 1).
    burnout_velocity : float, optional
        The required burnout speed [m/s] (10 km/s), above the speed from which
        every stage carries propellant and below the limit.
    max_eta : float, optional
        The largest multiplier drawn [s/m] (3e-3 s/m, 3 s/km), beyond the root.
    n_points : int, optional
        Number of multipliers evaluated, at least 2.

    Returns
    -------
    matplotlib.figure.Figure
        One axes: the curve, the required speed, the limit and the root.

    Raises
    ------
    ValueError
        If a stage is invalid, ``burnout_velocity`` is not a speed at which every
        stage carries propellant, ``max_eta`` does not lie beyond the root, or
        ``n_points`` is below 2.

    Examples
    --------
    Example 13.7 (400/350/300 s, eps 0.10/0.15/0.20, 10 km/s): the root at
    0.4668 s/km, as printed.

    >>> fig = lagrange_speed_figure()
    >>> root = [line for line in fig.axes[0].lines if line.get_marker() == "o"][0]
    >>> round(float(root.get_xdata()[0]), 4), float(root.get_ydata()[0])
    (0.4668, 10.0)
    """
    speeds = burnout_speed_range(isp, structural_ratio)
    v_bo = require_in_interval("burnout_velocity", burnout_velocity, speeds.all_stages_above,
                               speeds.limit)
    n_points = require_int_at_least("n_points", n_points, 2)
    c = np.asarray(isp, dtype=float) * G0  # Eq. (13.21), validated above
    eps = np.asarray(structural_ratio, dtype=float)
    eta_first = float(np.max(1 / (c * (1 - eps))))  # the last stage reaches n = 1
    root = optimal_staging(v_bo, isp=isp, structural_ratio=structural_ratio,
                           payload_mass=1.0).eta
    max_eta = require_greater("max_eta", max_eta, root, f"the root eta = {root:.6g} s/m")

    etas = np.linspace(eta_first, max_eta, n_points)
    fig = _figure(3.4)
    ax = fig.subplots()
    ax.plot(etas * 1e3, lagrange_speed(etas, isp=isp, structural_ratio=structural_ratio) / 1e3,
            color=COLORS[0], label="left side of Eq. (13.86)")
    ax.axhline(v_bo / 1e3, color=COLORS[1], ls="--", label="required $v_{bo}$")
    ax.axhline(speeds.limit / 1e3, color=COLORS[3], ls=":",
               label=r"limit $\sum c_i \ln(1/\varepsilon_i)$")
    ax.plot([root * 1e3], [v_bo / 1e3], "o", color=COLORS[2], label="root")
    _style(ax, r"Lagrange multiplier $\eta$ [s/km]", r"$\sum c_i \ln n_i$ [km/s]")
    ax.legend(fontsize=_SMALL_SIZE, loc="lower right")
    return fig
