"""rocketlib.widgets: the live Figs. 13.3, 13.4 and 13.8.

A control move must redraw the one existing figure (new PNG bytes, no new Figure) and
no control value, down to the ends of every slider, may raise. Widgets work without a
kernel, so the explorers are driven here through their ``controls``. The readouts are
compared with the library's own results; the pitchover control's range with the angles
at which the chapter's vehicle burns out horizontally and falls back, found here by
bisection on simulate_gravity_turn. How the controls look (track widths, labels) is
checked in a browser by tests/browser/test_browser.py.
"""

import inspect
import math

import ipywidgets as widgets
import matplotlib.figure
import pytest
from matplotlib.text import Text

from rocketlib import (
    G0,
    burnout_velocity_limit,
    figures,
    mass_ratio,
    pitchover_angle_for,
    restricted_staging,
    simulate_gravity_turn,
)
from rocketlib.widgets import gravity_turn_explorer, payload_ratio_explorer, stage_count_explorer

# explorer, its figure function, parameters held fixed, controls that are not parameters
EXPLORERS = {
    "gravity_turn": (gravity_turn_explorer, figures.gravity_turn_figure, {"m0"},
                     {"pitchover_tilt_deg"}),
    "payload_ratio": (payload_ratio_explorer, figures.payload_ratio_figure, set(),
                      {"payload_ratio"}),
    "stage_count": (stage_count_explorer, figures.stage_count_figure, set(), {"stages"}),
}
# What a front end that draws the controls from their traits (the live book) can show.
ALLOWED_CONTROLS = (widgets.FloatSlider, widgets.IntSlider, widgets.FloatLogSlider,
                    widgets.BoundedFloatText, widgets.BoundedIntText, widgets.SelectMultiple,
                    widgets.Dropdown, widgets.Checkbox)


@pytest.fixture(params=EXPLORERS)
def case(request):
    make, function, fixed, _ = EXPLORERS[request.param]
    return make(), function, fixed


def vehicle(explorer):
    """The keyword arguments of simulate_gravity_turn for the explorer's current setting."""
    c = {name: control.value for name, control in explorer.controls.items()}
    m0 = explorer.fixed["m0"]
    return {"m0": m0, "thrust": c["thrust_to_weight"] * m0 * G0, "isp": c["isp"],
            "mass_ratio": c["mass_ratio"], "diameter": c["diameter"],
            "drag_coefficient": c["drag_coefficient"],
            "pitchover_altitude": c["pitchover_altitude"]}


def fall_back_angle(**vehicle):
    """The pitchover angle [deg] below which the vehicle falls back before burnout."""
    def falls(angle):
        return simulate_gravity_turn(pitchover_angle_deg=angle, **vehicle).impacted

    falls_at, flies_at = 1.0, 90.0
    assert falls(falls_at) and not falls(flies_at)
    while flies_at - falls_at > 1e-4:
        mid = 0.5 * (falls_at + flies_at)
        falls_at, flies_at = (mid, flies_at) if falls(mid) else (falls_at, mid)
    return flies_at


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
    extra = next(e[3] for e in EXPLORERS.values() if e[1] is function)
    assert isinstance(explorer, widgets.VBox)
    assert explorer.image in explorer.children
    assert explorer.readout in explorer.children
    defaults = {name: p.default for name, p in inspect.signature(function).parameters.items()}
    assert set(explorer.controls) == set(defaults) - fixed | extra
    for name, control in explorer.controls.items():
        if name not in extra:
            assert control.value == defaults[name]


def test_controls_are_standard_widgets_with_accessible_names(case):
    explorer, _, _ = case
    for control in explorer.controls.values():
        assert isinstance(control, ALLOWED_CONTROLS)
        assert not control.description_allow_html  # the label is its accessible name, as text
        assert len(control.description.strip()) >= 3
    descriptions = [c.description for c in explorer.controls.values()]
    assert len(set(descriptions)) == len(descriptions)
    containers = [w for w in explorer.children if isinstance(w, widgets.Box)]
    assert all(type(w) in (widgets.VBox, widgets.HBox, widgets.GridBox) for w in containers)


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
    assert "Thrust-to-weight must exceed 1" in explorer.readout.value
    explorer.controls["thrust_to_weight"].value = 1.35  # Section 13.4: this one falls back
    assert any(t.startswith("Falls back to the ground") for t in messages(explorer))
    assert "falls back" in explorer.readout.value
    explorer.controls["thrust_to_weight"].value = 1.4
    assert not any("Falls back" in t or "must exceed" in t for t in messages(explorer))
    assert "burnout" in explorer.readout.value


def test_gravity_turn_readout_gives_burnout_and_max_q():
    explorer = gravity_turn_explorer()
    explorer.controls["pitchover_altitude"].value = 200.0
    r = simulate_gravity_turn(**vehicle(explorer), pitchover_angle_deg=89.85)
    text = explorer.readout.value
    for value in (f"v = {r.burnout_speed / 1e3:.3f} km/s", f"γ = {r.burnout_gamma_deg:.2f}°",
                  f"h = {r.burnout_altitude / 1e3:.1f} km",
                  f"x = {r.burnout_downrange / 1e3:.1f} km",
                  f"{r.max_q / 1e3:.1f} kPa at t = {r.max_q_time:.1f} s"):
        assert value in text


def test_pitchover_controls_reach_every_outcome_of_the_chapter_vehicle():
    explorer = gravity_turn_explorer()
    angle, tilt = (explorer.controls[k] for k in ("pitchover_angle_deg", "pitchover_tilt_deg"))
    horizontal = pitchover_angle_for(0.0, **vehicle(explorer))  # burns out horizontally
    falls_below = fall_back_angle(**vehicle(explorer))
    assert angle.min < falls_below < horizontal < angle.value < angle.max == 90.0
    assert 90.0 - tilt.base**tilt.max < falls_below and 90.0 - tilt.base**tilt.min > angle.value
    # the number box steps finely enough to land between the two
    assert angle.step <= (horizontal - falls_below) / 20
    # the slider: at least 20 of its steps (keyboard arrows) between burning out level and
    # falling back, and 3 % of its track (a linear one over the same range: 0.1 %)
    exponents = [math.log10(90.0 - a) for a in (horizontal, falls_below)]
    assert (exponents[1] - exponents[0]) / tilt.step >= 20
    assert (exponents[1] - exponents[0]) / (tilt.max - tilt.min) >= 0.03


@pytest.mark.parametrize("corner", [
    {"thrust_to_weight": 3.0, "pitchover_altitude": 1000.0, "mass_ratio": 1.5,
     "drag_coefficient": 0.0, "diameter": 1.0},
    {"thrust_to_weight": 3.0, "isp": 500.0, "mass_ratio": 15.0},
])
def test_pitchover_range_reaches_the_fall_back_of_other_vehicles(corner):
    explorer = gravity_turn_explorer()
    for name, value in corner.items():
        explorer.controls[name].value = value
    falls_below = fall_back_angle(**vehicle(explorer))
    assert explorer.controls["pitchover_angle_deg"].min < falls_below
    tilt = explorer.controls["pitchover_tilt_deg"]
    assert 90.0 - tilt.base**tilt.max < falls_below


def test_tilt_slider_and_angle_box_move_together_with_one_redraw(monkeypatch):
    explorer = gravity_turn_explorer()
    angle, tilt = (explorer.controls[k] for k in ("pitchover_angle_deg", "pitchover_tilt_deg"))
    calls = []
    update = explorer.plot.update
    monkeypatch.setattr(explorer.plot, "update", lambda **kw: calls.append(kw) or update(**kw))
    tilt.value = 0.3
    assert angle.value == pytest.approx(89.7)
    assert [c["pitchover_angle_deg"] for c in calls] == [pytest.approx(89.7)]
    angle.value = 90.0  # straight up: the slider rests at its end
    assert tilt.value == pytest.approx(tilt.base**tilt.min)
    assert len(calls) == 2 and calls[-1]["pitchover_angle_deg"] == 90.0
    assert "x = 0.0 km" in explorer.readout.value


def test_payload_ratio_readout_reads_every_curve_at_the_chosen_point():
    explorer = payload_ratio_explorer()
    explorer.controls["payload_ratio"].value = 0.25
    for eps in explorer.controls["structural_ratios"].value:
        expected = math.log(mass_ratio(0.25, eps))  # Eq. (13.39)
        assert f"ε = {eps:g}:</b> v_bo/(Isp g₀) = {expected:.3f}" in explorer.readout.value


def test_stage_count_readout_gives_the_chosen_stage_count_and_the_limit():
    explorer = stage_count_explorer()
    explorer.controls["stages"].value = 3
    explorer.controls["max_stages"].value = 2  # the readout does not depend on what is drawn
    speed = restricted_staging(3, isp=350.0, structural_ratio=0.15, payload_fraction=0.05,
                               payload_mass=1.0).burnout_velocity
    limit = burnout_velocity_limit(350.0, structural_ratio=0.15, payload_fraction=0.05)
    assert f"v_bo = {speed / 1e3:.3f} km/s" in explorer.readout.value
    assert f"v_bo = {limit / 1e3:.3f} km/s" in explorer.readout.value


def test_payload_ratio_with_no_structural_ratio_shows_a_message():
    explorer = payload_ratio_explorer()
    explorer.controls["structural_ratios"].value = ()
    assert "Choose at least one structural ratio." in messages(explorer)
    assert "Choose at least one structural ratio." in explorer.readout.value


def test_stage_count_explorer_follows_its_sliders():
    explorer = stage_count_explorer()
    explorer.controls["max_stages"].value = 3
    stages = explorer.figure.axes[0].lines[1].get_xdata()
    assert list(stages) == [1, 2, 3]
