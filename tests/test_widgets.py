"""rocketlib.widgets: the live Figs. 13.3, 13.4 and 13.8.

A control move must redraw the one existing figure (new PNG bytes, no new Figure) and
no control value, down to the ends of every slider, may raise. Widgets work without a
kernel, so the explorers are driven here through their ``controls``.
"""

import inspect

import ipywidgets as widgets
import matplotlib.figure
import pytest
from matplotlib.text import Text

from rocketlib import figures
from rocketlib.widgets import gravity_turn_explorer, payload_ratio_explorer, stage_count_explorer

EXPLORERS = {
    "gravity_turn": (gravity_turn_explorer, figures.gravity_turn_figure, {"m0"}),
    "payload_ratio": (payload_ratio_explorer, figures.payload_ratio_figure, set()),
    "stage_count": (stage_count_explorer, figures.stage_count_figure, set()),
}


@pytest.fixture(params=EXPLORERS)
def case(request):
    make, function, fixed = EXPLORERS[request.param]
    return make(), function, fixed


def png(explorer):
    """The bytes the explorer's image shows (ipywidgets hands back a memoryview)."""
    return bytes(explorer.image.value)


def messages(explorer):
    return [t.get_text() for t in explorer.figure.findobj(Text) if t.get_text()]


def ends(control):
    """The extreme values of a control: a slider's ends, or no and every choice."""
    if isinstance(control, widgets.SelectMultiple):
        return [(), tuple(value for _, value in control.options)]
    return [control.min, control.max]


def test_controls_are_the_figure_parameters_at_the_chapter_values(case):
    explorer, function, fixed = case
    assert isinstance(explorer, widgets.VBox)
    assert explorer.image in explorer.children
    defaults = {name: p.default for name, p in inspect.signature(function).parameters.items()}
    assert set(explorer.controls) == set(defaults) - fixed
    for name, control in explorer.controls.items():
        assert control.value == defaults[name]
        assert control.description


def test_slider_descriptions_carry_units():
    descriptions = {name: c.description for name, c in gravity_turn_explorer().controls.items()}
    assert "[m]" in descriptions["pitchover_altitude"]
    assert "[deg]" in descriptions["pitchover_angle_deg"]
    assert "[s]" in descriptions["isp"]
    assert "[m]" in descriptions["diameter"]
    assert "[s]" in stage_count_explorer().controls["isp"].description


def test_a_move_redraws_the_same_figure(case, monkeypatch):
    explorer, _, _ = case
    made = []
    original = matplotlib.figure.Figure.__init__

    def counting_init(self, *args, **kwargs):
        made.append(self)
        original(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "__init__", counting_init)
    figure, before = explorer.figure, png(explorer)
    assert before.startswith(b"\x89PNG")
    control = next(iter(explorer.controls.values()))
    control.value = ends(control)[1]
    assert png(explorer) != before
    assert explorer.figure is figure
    assert made == []


def test_no_control_value_raises(case):
    explorer, _, _ = case
    for control in explorer.controls.values():
        start = control.value
        for value in ends(control):
            control.value = value
            assert png(explorer).startswith(b"\x89PNG")
        control.value = start


def test_gravity_turn_shows_messages_for_settings_without_an_ascent():
    explorer = gravity_turn_explorer()
    explorer.controls["thrust_to_weight"].value = explorer.controls["thrust_to_weight"].min
    assert any("Thrust-to-weight must exceed 1" in t for t in messages(explorer))
    explorer.controls["thrust_to_weight"].value = 1.35  # Section 13.4: this one falls back
    assert any(t.startswith("Falls back to the ground") for t in messages(explorer))
    explorer.controls["thrust_to_weight"].value = 1.4
    assert not any("Falls back" in t or "must exceed" in t for t in messages(explorer))


def test_payload_ratio_with_no_structural_ratio_shows_a_message():
    explorer = payload_ratio_explorer()
    explorer.controls["structural_ratios"].value = ()
    assert "Choose at least one structural ratio." in messages(explorer)


def test_stage_count_explorer_follows_its_sliders():
    explorer = stage_count_explorer()
    explorer.controls["max_stages"].value = 3
    stages = explorer.figure.axes[0].lines[1].get_xdata()
    assert list(stages) == [1, 2, 3]
