"""rocketlib.figures.lagrange_speed_figure: F(eta) of Eq. (13.86) for optimal staging.

Expected values are Example 13.7's printed eta or Eqs. (13.86)-(13.87) evaluated by hand in
the test, never our own output. Labelling is checked as in test_figures.py: every axis
names its quantity and unit, no text below 9 pt, no wider than the book.
"""

import math

import numpy as np
import pytest
from matplotlib._pylab_helpers import Gcf
from matplotlib.figure import Figure
from matplotlib.text import Text

from rocketlib import figures

# Example 13.7's stages in the chapter's units: c_i = Isp_i g0 [km/s], eps_i
C_KMS = [400 * 9.81 / 1e3, 350 * 9.81 / 1e3, 300 * 9.81 / 1e3]
EPS = [0.10, 0.15, 0.20]


def by_hand(eta_skm):
    """Eq. (13.86)'s left side, sum c_i ln n_i with n_i of Eq. (13.87), in km/s (eta in s/km)."""
    return sum(c * math.log((c * eta_skm - 1) / (c * e * eta_skm))
               for c, e in zip(C_KMS, EPS, strict=True))


@pytest.fixture(scope="module")
def example_13_7():
    return figures.lagrange_speed_figure()


def lines(fig):
    curve, required, limit, root = fig.axes[0].lines
    return curve, required, limit, root


def test_is_a_labelled_book_figure_outside_pyplot(example_13_7):
    fig = example_13_7
    assert isinstance(fig, Figure)
    assert Gcf.get_num_fig_managers() == 0
    assert fig._repr_png_().startswith(b"\x89PNG")
    fig.draw_without_rendering()
    assert fig.get_size_inches()[0] <= figures.WIDTH
    assert min(t.get_fontsize() for t in fig.findobj(Text)
               if t.get_visible() and t.get_text()) >= 9
    (ax,) = fig.axes
    assert "Lagrange multiplier" in ax.get_xlabel() and "[s/km]" in ax.get_xlabel()
    assert "[km/s]" in ax.get_ylabel()
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "left side of Eq. (13.86)", "required $v_{bo}$",
        r"limit $\sum c_i \ln(1/\varepsilon_i)$", "root"]


def test_marks_the_root_at_example_13_7s_printed_eta(example_13_7):
    _, required, _, root = lines(example_13_7)
    # Example 13.7: eta = 0.4668 s/km (4 significant figures printed) at v_bo = 10 km/s
    assert root.get_xdata()[0] == pytest.approx(0.4668, abs=5e-5)
    assert root.get_ydata()[0] == 10.0 and set(required.get_ydata()) == {10.0}
    assert by_hand(root.get_xdata()[0]) == pytest.approx(10.0, abs=1e-9)


def test_curve_is_eq_13_86_from_where_every_stage_is_used(example_13_7):
    curve, _, limit, _ = lines(example_13_7)
    eta, speed = curve.get_xdata(), curve.get_ydata()
    # it starts where stage 3 (lowest c_i (1 - eps_i)) reaches n = 1: 1/(c_3 (1 - eps_3))
    assert eta[0] == pytest.approx(1 / (C_KMS[2] * (1 - EPS[2])), rel=1e-12)
    assert eta[-1] == pytest.approx(3.0)
    for k in (1, len(eta) // 3, -1):
        assert speed[k] == pytest.approx(by_hand(eta[k]), rel=1e-12)
    assert np.all(np.diff(speed) > 0)  # rising: one root
    # the limit as eta -> infinity, sum c_i ln(1/eps_i), above every point of the curve
    limit_kms = sum(c * math.log(1 / e) for c, e in zip(C_KMS, EPS, strict=True))
    assert list(limit.get_ydata()) == pytest.approx([limit_kms] * 2, rel=1e-12)
    assert speed.max() < limit.get_ydata()[0]


def test_other_stages_and_speed():
    # Problem 13.6's two stages (300 s / 0.2, 235 s / 0.3) at 6.2 km/s
    fig = figures.lagrange_speed_figure(isp=[300, 235], structural_ratio=[0.2, 0.3],
                                        burnout_velocity=6.2e3, max_eta=5e-3, n_points=50)
    curve, _, _, root = lines(fig)
    assert len(curve.get_xdata()) == 50
    c1, c2 = 300 * 9.81 / 1e3, 235 * 9.81 / 1e3
    eta = root.get_xdata()[0]
    speed = sum(c * math.log((c * eta - 1) / (c * e * eta)) for c, e in ((c1, 0.2), (c2, 0.3)))
    assert speed == pytest.approx(6.2, abs=1e-9)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"burnout_velocity": 25e3}, "burnout_velocity must be in"),   # above the 20.29 km/s limit
    ({"burnout_velocity": 7e3}, "burnout_velocity must be in"),    # stage 3 idle below 7.98
    ({"max_eta": 4e-4}, "max_eta must be > the root eta"),
    ({"n_points": 1}, "n_points"),
    ({"structural_ratio": [0.1, 1.2, 0.2]}, "structural_ratio"),
])
def test_rejects_bad_input(kwargs, message):
    with pytest.raises(ValueError, match=message):
        figures.lagrange_speed_figure(**kwargs)
