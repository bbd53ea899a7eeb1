"""rocketlib.figures.concept_map_figure: the chapter summary's map of Sections 13.2-13.6.

The expected boxes are written out here from the chapter's section order and equation
numbers, not read from the module. Labelling is checked as in test_figures.py: a diagram
without axes, no text below 9 pt, and narrow enough for a phone to show it whole (book.js
never shows a figure below 72 % of its width; a phone's column is some 358 px).
"""

import re

import pytest
from matplotlib._pylab_helpers import Gcf
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch
from matplotlib.text import Annotation, Text

from rocketlib import figures

# Sections 13.2-13.6 in the chapter's order, each with the equations it contributes
EXPECTED = [
    ("13.2", ["13.6", "13.8"]),
    ("13.3", ["13.16", "13.21"]),
    ("13.4", ["13.26", "13.27"]),
    ("13.4", []),  # Examples 13.1-13.3: the sounding rocket and the gravity turn
    ("13.5", ["13.38", "13.61"]),
    ("13.6", ["13.86", "13.87"]),
]
PHONE_COLUMN_PX = 358
SHOWN_AT_LEAST = 9 / 12.5  # book.js: 9 px of figure text on screen out of 12.5


@pytest.fixture(scope="module")
def fig():
    return figures.concept_map_figure()


def texts(fig):
    return [t.get_text() for t in fig.findobj(Text) if t.get_visible() and t.get_text()]


def test_is_a_diagram_outside_pyplot(fig):
    assert isinstance(fig, Figure)
    assert Gcf.get_num_fig_managers() == 0
    assert fig._repr_png_().startswith(b"\x89PNG")
    assert not any(ax.axison for ax in fig.axes)


def test_text_is_legible_on_a_phone(fig):
    fig.draw_without_rendering()
    assert min(t.get_fontsize() for t in fig.findobj(Text)
               if t.get_visible() and t.get_text()) >= 9
    width_px = fig.get_size_inches()[0] * fig.dpi
    assert width_px <= figures.WIDTH * fig.dpi
    assert width_px * SHOWN_AT_LEAST <= PHONE_COLUMN_PX
    # every text inside the figure: nothing cut off at its edges
    renderer = fig._get_renderer()
    for text in fig.findobj(Text):
        if text.get_visible() and text.get_text():
            box = text.get_window_extent(renderer)
            assert box.x0 >= 0 and box.x1 <= width_px, text.get_text()


def test_boxes_follow_the_sections_with_their_equation_numbers(fig):
    boxes = [p for p in fig.axes[0].patches if isinstance(p, FancyBboxPatch)]
    assert len(boxes) == len(EXPECTED)
    tops = [b.get_y() for b in boxes]
    assert tops == sorted(tops, reverse=True)  # read from the top down
    shown = texts(fig)
    titles = [t for t in shown if re.match(r"13\.\d  ", t)]
    assert [t.split()[0] for t in titles] == [section for section, _ in EXPECTED]
    for (section, numbers), title in zip(EXPECTED, titles, strict=True):
        equations = shown[shown.index(title) + 1]
        assert re.findall(r"\((13\.\d+)\)", equations) == numbers, (section, equations)
    assert "Examples 13.1–13.3" in shown


def test_an_arrow_joins_each_section_to_the_next_and_a_label_says_why(fig):
    arrows = [t.arrow_patch for t in fig.axes[0].texts
              if isinstance(t, Annotation) and isinstance(t.arrow_patch, FancyArrowPatch)]
    # five down the chain, one for the gravity turn flying the equations of motion
    assert len(arrows) == len(EXPECTED)
    shown = texts(fig)
    for label in figures.concept_map.LINKS:
        assert label in shown and len(label) <= 30  # short, to stay legible
    assert "Eq. (13.22) into Eq. (13.6)" in shown
