"""rocketlib.widgets: the live Figs. 13.3, 13.4 and 13.8, as a model and its Jupyter view.

A control move must redraw the one existing figure (new pixels, no new Figure), no control
value down to the ends of every slider may raise, and a value a control cannot take is
refused with a message while the last good one is kept. The model is driven through
:meth:`Explorer.set`, the Jupyter view through its widgets (widgets work without a kernel);
the readouts are compared with the library's own results, the pitchover control's range
with the angles at which the chapter's vehicle burns out horizontally and falls back, found
here by bisection on simulate_gravity_turn. How the controls look in Jupyter is checked in
a browser by tests/browser/test_browser.py, the live book's by tests/browser/test_live.py.
"""

import inspect
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import ipywidgets as widgets
import matplotlib.figure
import numpy as np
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
from rocketlib.widgets import (
    EXPLORERS,
    KINDS,
    gravity_turn_explorer,
    jupyter,
    payload_ratio_explorer,
    stage_count_explorer,
)

BOOK = Path(__file__).resolve().parents[2] / "book"
# registry id -> (its Jupyter function, its figure function, parameters held fixed,
# controls that are not parameters of the figure function)
CASES = {
    "fig-13-3": (gravity_turn_explorer, figures.gravity_turn_figure, {"m0"},
                 {"pitchover_tilt_deg"}),
    "fig-13-4": (payload_ratio_explorer, figures.payload_ratio_figure, set(),
                 {"payload_ratio"}),
    "fig-13-8": (stage_count_explorer, figures.stage_count_figure, set(), {"stages"}),
}
# What Jupyter shows for each kind of control.
JUPYTER_KINDS = {"slider": (widgets.FloatSlider, widgets.IntSlider),
                 "log-slider": (widgets.FloatLogSlider,), "number": (widgets.Text,),
                 "choices": (widgets.SelectMultiple,)}


@pytest.fixture(params=CASES)
def case(request):
    return request.param, *CASES[request.param]


def vehicle(explorer):
    """The keyword arguments of simulate_gravity_turn for the explorer's current setting."""
    c, m0 = explorer.values, explorer.fixed["m0"]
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


def png(view):
    """The bytes the view's image shows (ipywidgets hands back a memoryview)."""
    return bytes(view.image.value)


def messages(figure):
    return [t.get_text() for t in figure.findobj(Text) if t.get_text()]


def ends(explorer, name):
    """The extreme values a control takes now: a slider's ends, or no and every choice."""
    control = explorer.controls[name]
    if control.kind == "choices":
        return [(), tuple(value for _, value in control.options)]
    return list(explorer.bounds(name))


# --- the registry and the model -------------------------------------------------------------

def test_the_registry_names_figures_of_the_book():
    labels = set()  # the names of the figures of the chapters' code cells
    for notebook in BOOK.glob("13_*.ipynb"):
        for cell in json.loads(notebook.read_text(encoding="utf-8"))["cells"]:
            labels.add(cell["metadata"].get("mystnb", {}).get("figure", {}).get("name"))
    for figure_id, live in EXPLORERS.items():
        assert figure_id == live.figure_id and figure_id in labels, figure_id
        assert figure_id == "fig-" + live.number.replace(".", "-")


def test_controls_are_the_figure_parameters_at_the_chapter_values(case):
    figure_id, _, function, fixed, extra = case
    live = EXPLORERS[figure_id]
    defaults = {name: p.default for name, p in inspect.signature(function).parameters.items()}
    assert {c.name for c in live.controls} == set(defaults) - fixed | extra
    assert set(live.fixed) == fixed
    for control in live.controls:
        assert control.kind in KINDS
        if control.name not in extra:
            assert control.value == pytest.approx(defaults[control.name])
    explorer = live.explorer()
    assert explorer.parameters() == {**defaults, **{n: explorer.values[n] for n in extra
                                                    if not explorer.controls[n].linked}}


def test_controls_are_plain_data_in_their_own_units():
    explorer = EXPLORERS["fig-13-3"].explorer()
    described = {c["name"]: c for c in explorer.describe()}
    json.dumps(described)
    json.dumps(explorer.state())
    tilt = described["pitchover_tilt_deg"]
    # the tilt's range is degrees, not exponents: from 0.001 deg to 80 deg
    assert (tilt["kind"], tilt["min"], tilt["max"]) == ("log-slider", 0.001, 80.0)
    assert tilt["linked"] == "pitchover_angle_deg"
    assert described["pitchover_angle_deg"]["max"] == 90.0
    assert all(len(c["label"].strip()) >= 3 for c in described.values())


@pytest.mark.skipif(sys.platform == "emscripten", reason="no subprocesses under Pyodide")
def test_the_live_path_imports_no_widget_toolkit_no_pyplot():
    # What the live book runs in the reader's browser: the registry, an explorer, a frame.
    # Importing them loads neither scipy nor ambiance; a flight does, on use (its roots by
    # scipy's brentq, its Mach numbers by ambiance's standard atmosphere).
    code = ("import sys\n"
            "from rocketlib.widgets import EXPLORERS\n"
            "assert 'scipy' not in sys.modules and 'ambiance' not in sys.modules\n"
            "for live in EXPLORERS.values():\n"
            "    live.explorer(narrow=True).rgba()\n"
            "print(sorted({m.split('.')[0] for m in sys.modules}))\n")
    loaded = json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                       text=True, check=True).stdout.replace("'", '"'))
    for heavy in ("ipywidgets", "IPython", "traitlets"):
        assert heavy not in loaded
    done = subprocess.run([sys.executable, "-c", code.replace(
        "print(sorted({m.split('.')[0] for m in sys.modules}))",
        "print('matplotlib.pyplot' in sys.modules)")], capture_output=True, text=True,
        check=True)
    assert done.stdout.strip() == "False"


def test_a_move_redraws_the_same_figure(case, monkeypatch):
    figure_id = case[0]
    explorer = EXPLORERS[figure_id].explorer()
    made = []
    original = matplotlib.figure.Figure.__init__

    def counting_init(self, *args, **kwargs):
        made.append(self)
        original(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "__init__", counting_init)
    figure, before = explorer.figure, explorer.png()
    assert before.startswith(b"\x89PNG")
    name = next(iter(explorer.controls))
    assert explorer.set(name, ends(explorer, name)[1])
    assert explorer.png() != before
    assert explorer.figure is figure
    assert made == []


def test_a_redraw_over_the_kept_background_is_a_full_redraw(case):
    # render() reuses the axes while they stay as they are: after any moves the pixels must
    # be those of a drawing from scratch
    explorer = EXPLORERS[case[0]].explorer()
    for name in explorer.controls:
        low, high = ends(explorer, name)
        for value in (high, low) if explorer.controls[name].kind == "choices" else (
                high, 0.5 * (low + high)):
            explorer.set(name, value)
            kept = np.array(explorer.rgba()[2])
            explorer._background = None
            assert np.array_equal(kept, np.array(explorer.rgba()[2])), (name, value)


def test_no_control_value_raises(case):
    explorer = EXPLORERS[case[0]].explorer()
    for name in explorer.controls:
        start = explorer.values[name]
        for value in ends(explorer, name):
            explorer.set(name, value)
            assert explorer.png().startswith(b"\x89PNG")
        explorer.set(name, start)


@pytest.mark.parametrize(("typed", "problem"), [
    ("", "enter a number"),
    ("abc", "'abc' is not a number"),
    ("-5", "-5 is outside 10 to 90 deg"),
    ("89,85", "write the decimal point as '.'"),
    ("nan", "enter a finite number"),
])
def test_a_bad_entry_is_refused_with_its_reason_and_the_last_value_kept(typed, problem):
    # Jupyter's number box: bad entries used to be clamped silently (empty, letters and -5
    # to 10 deg, where the rocket falls back; "89,85" arrived as 8985, so 90 deg)
    view = gravity_turn_explorer()
    box = view.controls["pitchover_angle_deg"]
    before = view.explorer.plot.result.burnout_altitude
    box.value = typed
    assert view.explorer.values["pitchover_angle_deg"] == 89.85
    assert view.explorer.plot.result.burnout_altitude == before
    assert problem in view.readout.value and "kept 89.85 deg" in view.readout.value
    assert box.value == "89.85"  # the box shows the value kept
    box.value = "89.8"  # and the next good entry is taken, the message gone
    assert view.explorer.values["pitchover_angle_deg"] == 89.8
    assert "kept" not in view.readout.value


def test_a_slider_set_beyond_its_range_is_refused():
    explorer = EXPLORERS["fig-13-8"].explorer()
    assert not explorer.set("isp", 10_000.0)
    assert "outside 200 to 500 s" in explorer.message and explorer.values["isp"] == 350.0
    assert not explorer.set("max_stages", 2.5)
    assert "2.5 is not a whole number" in explorer.message
    assert not explorer.set("isp", True)


# --- Fig. 13.3 ------------------------------------------------------------------------------

def test_gravity_turn_shows_messages_for_settings_without_an_ascent():
    explorer = EXPLORERS["fig-13-3"].explorer()
    explorer.set("thrust_to_weight", 0.8)
    assert any("Thrust-to-weight must exceed 1" in t for t in messages(explorer.figure))
    assert "Thrust-to-weight must exceed 1" in explorer.readout()[0][1]
    explorer.set("thrust_to_weight", 1.35)  # Section 13.4: this one falls back
    assert any(t.startswith("Falls back to the ground") for t in messages(explorer.figure))
    assert explorer.readout()[0][0] == "falls back:"
    explorer.set("thrust_to_weight", 1.4)
    assert not any("Falls back" in t or "must exceed" in t for t in messages(explorer.figure))
    assert explorer.readout()[0][0] == "burnout:"


def test_gravity_turn_readout_gives_burnout_and_max_q():
    view = gravity_turn_explorer()
    view.controls["pitchover_altitude"].value = 200.0
    r = simulate_gravity_turn(**vehicle(view.explorer), pitchover_angle_deg=89.85)
    text = view.readout.value
    for value in (f"v = {r.burnout_speed / 1e3:.3f} km/s", f"γ = {r.burnout_gamma_deg:.2f}°",
                  f"h = {r.burnout_altitude / 1e3:.1f} km",
                  f"x = {r.burnout_downrange / 1e3:.1f} km",
                  f"{r.max_q / 1e3:.1f} kPa at t = {r.max_q_time:.1f} s"):
        assert value in text


def test_the_jupyter_explorer_starts_at_the_chapters_values():
    # The front end snaps a log slider onto its grid of steps and sends the snapped value
    # back: it used to become gamma_0 = 89.850376 deg (9.28 deg, 111.0 km at burnout).
    view = gravity_turn_explorer()
    tilt = view.controls["pitchover_tilt_deg"]
    snapped = 10 ** (tilt.min + round((math.log10(tilt.value) - tilt.min) / tilt.step)
                     * tilt.step)
    assert snapped != pytest.approx(tilt.value, rel=1e-6)
    tilt.value = snapped
    assert view.explorer.values["pitchover_angle_deg"] == 89.85
    # the burnout of Example 13.3's own gamma_0, 89.85 deg
    r = simulate_gravity_turn(**vehicle(view.explorer), pitchover_angle_deg=89.85)
    for value in (f"γ = {r.burnout_gamma_deg:.2f}°", f"h = {r.burnout_altitude / 1e3:.1f} km"):
        assert value in view.readout.value


def test_the_angle_box_and_the_tilt_slider_agree_across_their_range():
    # The tilt used to be clamped to the slider's exponents (-3, 1.903): gamma_0 = 85 deg
    # showed a tilt of 1.905 deg, and the next arrow key set gamma_0 = 88.07 deg.
    view = gravity_turn_explorer()
    angle, tilt = (view.controls[k] for k in ("pitchover_angle_deg", "pitchover_tilt_deg"))
    angle.value = "85"
    assert tilt.value == pytest.approx(5.0)
    tilt.value = 10 ** (math.log10(tilt.value) + tilt.step)  # one arrow key to the right
    assert view.explorer.values["pitchover_angle_deg"] == pytest.approx(
        90.0 - 5.0 * 10**tilt.step, abs=1e-6)
    assert float(angle.value) == pytest.approx(84.94, abs=0.01)
    angle.value = "12.5"
    assert tilt.value == pytest.approx(77.5)


def test_tilt_slider_and_angle_box_move_together_with_one_redraw(monkeypatch):
    explorer = EXPLORERS["fig-13-3"].explorer()
    calls = []
    update = explorer.plot.update
    monkeypatch.setattr(explorer.plot, "update", lambda **kw: calls.append(kw) or update(**kw))
    explorer.set("pitchover_tilt_deg", 0.3)
    assert explorer.values["pitchover_angle_deg"] == pytest.approx(89.7)
    assert [c["pitchover_angle_deg"] for c in calls] == [pytest.approx(89.7)]
    explorer.set("pitchover_angle_deg", "90")  # straight up: the slider rests at its end
    assert explorer.values["pitchover_tilt_deg"] == explorer.controls["pitchover_tilt_deg"].min
    assert len(calls) == 2 and calls[-1]["pitchover_angle_deg"] == 90.0
    assert "x = 0.0 km" in explorer.readout()[0][1]


def test_pitchover_controls_reach_every_outcome_of_the_chapter_vehicle():
    explorer = EXPLORERS["fig-13-3"].explorer()
    angle, tilt = (explorer.controls[k] for k in ("pitchover_angle_deg", "pitchover_tilt_deg"))
    horizontal = pitchover_angle_for(0.0, **vehicle(explorer))  # burns out horizontally
    falls_below = fall_back_angle(**vehicle(explorer))
    assert angle.min < falls_below < horizontal < angle.value < angle.max == 90.0
    assert 90.0 - tilt.max < falls_below and 90.0 - tilt.min > angle.value
    # the number box steps finely enough to land between the two
    assert angle.step <= (horizontal - falls_below) / 20
    # the slider: at least 20 of its steps (keyboard arrows) between burning out level and
    # falling back, and 3 % of its track (a linear one over the same range: 0.1 %)
    exponents = [math.log10(90.0 - a) for a in (horizontal, falls_below)]
    assert (exponents[1] - exponents[0]) / tilt.step >= 20
    decades = math.log10(tilt.max) - math.log10(tilt.min)
    assert (exponents[1] - exponents[0]) / decades >= 0.03


@pytest.mark.parametrize("corner", [
    {"thrust_to_weight": 3.0, "pitchover_altitude": 1000.0, "mass_ratio": 1.5,
     "drag_coefficient": 0.0, "diameter": 1.0},
    {"thrust_to_weight": 3.0, "isp": 500.0, "mass_ratio": 15.0},
])
def test_pitchover_range_reaches_the_fall_back_of_other_vehicles(corner):
    explorer = EXPLORERS["fig-13-3"].explorer()
    for name, value in corner.items():
        assert explorer.set(name, value)
    falls_below = fall_back_angle(**vehicle(explorer))
    assert explorer.controls["pitchover_angle_deg"].min < falls_below
    assert 90.0 - explorer.controls["pitchover_tilt_deg"].max < falls_below


def test_gravity_turn_at_impact_never_shows_minus_zero():
    # max q where the vehicle falls back comes at the ground, a hair from it: below it on
    # some machines ("-0.00 km" was shown), above it on others (the last bits of a float)
    explorer = EXPLORERS["fig-13-3"].explorer()
    explorer.set("thrust_to_weight", 1.2)
    explorer.set("pitchover_angle_deg", "85")
    assert explorer.plot.result.impacted and abs(explorer.plot.result.max_q_altitude) < 1e-6
    shown = [text for _, text in explorer.readout()] + messages(explorer.figure)
    assert any("h = 0.00 km" in text for text in shown)
    assert not any(re.search(r"-0\.0+\b", text) for text in shown)


def test_alt_text_describes_the_figure_as_drawn():
    # It used to say only "drawn for the settings above": the same words for every drawing.
    view = gravity_turn_explorer()
    r = simulate_gravity_turn(**vehicle(view.explorer), pitchover_angle_deg=89.85)
    assert view.alt.startswith("Fig. 13.3, the gravity turn")
    assert f"x = {r.burnout_downrange / 1e3:.1f} km; max q:" in view.alt  # rows kept apart
    view.controls["thrust_to_weight"].value = 1.35  # falls back
    assert "falls back: impact at t =" in view.alt and "burnout" not in view.alt


# --- Figs 13.4 and 13.8 ---------------------------------------------------------------------

def test_payload_ratio_readout_reads_every_curve_at_the_chosen_point():
    view = payload_ratio_explorer()
    view.controls["payload_ratio"].value = 0.25
    for eps in view.controls["structural_ratios"].value:
        expected = math.log(mass_ratio(0.25, eps))  # Eq. (13.39)
        assert f"ε = {eps:g}:</b> v_bo/(Isp g₀) = {expected:.3f}" in view.readout.value


def test_payload_ratio_read_off_stays_on_the_axis():
    # The point read off used to go on to lambda = 2 beyond an axis that ends at 0.5.
    view = payload_ratio_explorer()
    point, axis = view.controls["payload_ratio"], view.controls["max_payload_ratio"]
    assert point.max == axis.value == 0.5
    point.value = 0.4
    axis.value = 0.25  # the axis shrinks under the point: the point comes along
    assert point.value == 0.25 and point.max == 0.25
    marks = view.explorer.plot.point_marks.get_xdata()
    assert max(marks) <= view.explorer.plot.ax.get_xlim()[1]
    expected = math.log(mass_ratio(0.25, 0.1))
    assert f"ε = 0.1:</b> v_bo/(Isp g₀) = {expected:.3f}" in view.readout.value


def test_payload_ratio_with_no_structural_ratio_shows_a_message():
    view = payload_ratio_explorer()
    view.controls["structural_ratios"].value = ()
    assert "Choose at least one structural ratio." in messages(view.figure)
    assert "Choose at least one structural ratio." in view.readout.value


def test_stage_count_readout_gives_the_chosen_stage_count_and_the_limit():
    explorer = EXPLORERS["fig-13-8"].explorer()
    explorer.set("stages", 3)
    speed = restricted_staging(3, isp=350.0, structural_ratio=0.15, payload_fraction=0.05,
                               payload_mass=1.0).burnout_velocity
    limit = burnout_velocity_limit(350.0, structural_ratio=0.15, payload_fraction=0.05)
    text = " ".join(t for _, t in explorer.readout())
    assert f"v_bo = {speed / 1e3:.3f} km/s" in text
    assert f"v_bo = {limit / 1e3:.3f} km/s" in text


def test_stage_count_read_off_is_a_point_of_the_figure():
    # With N = 1 drawn and the point read off at 20 stages, the figure showed one point and
    # the readout 20 stages.
    view = stage_count_explorer()
    view.controls["stages"].value = 20 if view.controls["stages"].max >= 20 else 10
    view.controls["max_stages"].value = 1
    drawn = list(view.explorer.plot.speed_line.get_xdata())
    assert drawn == [1] and view.controls["stages"].value == 1
    assert list(view.explorer.plot.point_mark.get_xdata()) == [1]
    speed = restricted_staging(1, isp=350.0, structural_ratio=0.15, payload_fraction=0.05,
                               payload_mass=1.0).burnout_velocity
    assert f"<b>1 stage:</b> v_bo = {speed / 1e3:.3f} km/s" in view.readout.value


def test_stage_count_explorer_follows_its_sliders():
    view = stage_count_explorer()
    view.controls["max_stages"].value = 3
    assert list(view.explorer.plot.speed_line.get_xdata()) == [1, 2, 3]


def test_narrow_layout_fits_a_phone_and_keeps_every_stage():
    # 3.5 in at 100 dpi: 350 px, inside a phone's 390 px; Fig. 13.8's ten points all drawn
    for live in EXPLORERS.values():
        explorer = live.explorer(narrow=True)
        width, _, _ = explorer.rgba()
        assert width == 350
    explorer = EXPLORERS["fig-13-8"].explorer(narrow=True)
    ax = explorer.plot.ax
    low, high = ax.get_xlim()
    assert low < 1 and high > 10 and list(explorer.plot.speed_line.get_xdata()) == list(
        range(1, 11))
    turn = EXPLORERS["fig-13-3"].explorer(narrow=True).plot
    assert turn.ax_q.get_position().y1 < turn.ax_path.get_position().y0  # (b) under (a)


# --- the Jupyter view -----------------------------------------------------------------------

def test_jupyter_controls_are_standard_widgets_with_accessible_names(case):
    figure_id, make, _, _, _ = case
    view = make()
    assert isinstance(view, widgets.VBox)
    assert view.image in view.children and view.readout in view.children
    for name, widget in view.controls.items():
        assert isinstance(widget, JUPYTER_KINDS[view.explorer.controls[name].kind])
        assert not widget.description_allow_html  # the label is its accessible name, as text
        assert widget.description == view.explorer.controls[name].label
    descriptions = [w.description for w in view.controls.values()]
    assert len(set(descriptions)) == len(descriptions)
    assert png(view).startswith(b"\x89PNG")
    # JupyterLab keeps the arrow keys for its cells: the view says how to type a value
    sliders = [w for w in view.controls.values()
               if isinstance(w, widgets.FloatSlider | widgets.IntSlider | widgets.FloatLogSlider)]
    hints = [w for w in view.children if isinstance(w, widgets.HTML) and w is not view.readout]
    assert all(w.readout for w in sliders)  # the number beside the slider, which takes text
    assert [h.value for h in hints] == [f"<small>{jupyter.HINT}</small>"] and "type" in jupyter.HINT


def test_slider_descriptions_carry_units():
    labels = {c.name: c.label for c in EXPLORERS["fig-13-3"].controls}
    assert "[m]" in labels["pitchover_altitude"]
    assert "[deg]" in labels["pitchover_angle_deg"]
    assert "[s]" in labels["isp"]
    assert "[m]" in labels["diameter"]
    assert "[s]" in {c.name: c.label for c in EXPLORERS["fig-13-8"].controls}["isp"]
