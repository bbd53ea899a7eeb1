"""One rule for input types across rocketlib.

numpy scalars and 0-d arrays are numbers; text is never a number, alone or inside a list;
the element-wise functions (delta_v, propellant_fraction, the thrust functions, mass_ratio)
take arrays and agree entry by entry with their scalar results; every other scalar input
takes one value at a time and says so.
"""

import math

import numpy as np
import pytest

from rocketlib import (
    burn_time,
    burnout_velocity_limit,
    delta_v,
    density,
    effective_exhaust_velocity,
    exhaust_velocity,
    launch_delta_v,
    mass_flow_rate,
    mass_ratio,
    optimal_staging,
    propellant_fraction,
    restricted_staging,
    simulate_gravity_turn,
    sounding_rocket,
    specific_impulse,
    step_masses,
    thrust,
)
from rocketlib.examples import EXAMPLE_13_2, EXAMPLE_13_3, EXAMPLE_13_7

NUMPY_FORMS = [np.float64, np.float32, lambda v: np.array(v), lambda v: np.array(v, dtype=float)]


@pytest.mark.parametrize("form", NUMPY_FORMS, ids=["float64", "float32", "0-d", "0-d float"])
def test_numpy_scalars_and_0d_arrays_are_numbers(form):
    inputs = EXAMPLE_13_2.sounding_rocket_inputs()
    plain = sounding_rocket(**inputs)
    numpy = sounding_rocket(**{k: form(v) for k, v in inputs.items()})
    # float32 rounds the inputs to 24 bits; everything else is the same number exactly
    rel = 1e-6 if form is np.float32 else 0
    assert numpy.max_altitude == pytest.approx(plain.max_altitude, rel=rel)
    assert burn_time(form(390), mass_ratio=form(7), thrust_to_weight=form(1.4)) == pytest.approx(
        burn_time(390, mass_ratio=7, thrust_to_weight=1.4), rel=1e-6)
    assert isinstance(delta_v(form(390), m0=form(7.0), mf=form(1.0)), float)


def test_numpy_integers_are_numbers():
    r = restricted_staging(np.int64(2), isp=np.int32(350), structural_ratio=0.15,
                           payload_fraction=0.05, payload_mass=np.int64(10_000))
    assert r.n_stages == 2


@pytest.mark.parametrize("value", [True, np.bool_(True)])
def test_booleans_are_not_numbers(value):
    with pytest.raises(ValueError, match="isp must be a real number"):
        burnout_velocity_limit(value, structural_ratio=0.15, payload_fraction=0.05)
    with pytest.raises(ValueError, match="isp must be numbers"):
        delta_v([value, 300.0], m0=2.0, mf=1.0)


STRING_CALLS = [
    ("delta_v", lambda: delta_v("350", m0=2.0, mf=1.0), "isp"),
    ("delta_v in a list", lambda: delta_v(350, m0=[2.0, "3"], mf=1.0), "m0"),
    ("propellant_fraction", lambda: propellant_fraction("5657", 350), "delta_v"),
    ("thrust", lambda: thrust(250.0, c_a="2800"), "c_a"),
    ("thrust p_a in a list", lambda: thrust(250.0, c_a=2800.0, p_a=[0.0, "101325"], A_e=1.0),
     "p_a"),
    ("effective_exhaust_velocity", lambda: effective_exhaust_velocity("250", c_a=2800.0),
     "mdot"),
    ("mass_flow_rate", lambda: mass_flow_rate("1e6", 390), "thrust"),
    ("mass_ratio in a list", lambda: mass_ratio(["0.05"], 0.1), "payload_ratio"),
    ("sounding_rocket", lambda: sounding_rocket("68000", mf=9714.3, mdot=244.1, isp=390),
     "m0"),
    ("optimal_staging isp in a list",
     lambda: optimal_staging(**EXAMPLE_13_7.optimal_staging_inputs(isp=["400", 350, 300])),
     "isp"),
    ("step_masses in a tuple",
     lambda: step_masses(("4.5", 2.5), structural_ratio=[0.1, 0.15], payload_mass=5000),
     "mass_ratios"),
    ("launch_delta_v", lambda: launch_delta_v(300e3, latitude_deg="28.5", losses=2e3),
     "latitude_deg"),
    ("density", lambda: density(["1000"]), "altitude"),
    ("simulate_gravity_turn",
     lambda: simulate_gravity_turn(**EXAMPLE_13_3.gravity_turn_inputs(diameter="5")),
     "diameter"),
]


@pytest.mark.parametrize(("call", "name"), [c[1:] for c in STRING_CALLS],
                         ids=[c[0] for c in STRING_CALLS])
def test_text_is_rejected_everywhere_with_a_clear_message(call, name):
    with pytest.raises(ValueError, match=rf"^{name}\b.*(text|string)"):
        call()


@pytest.mark.parametrize(
    "call",
    [
        lambda: sounding_rocket([68_000.0, 70_000.0], mf=9714.3, mdot=244.1, isp=390),
        lambda: burn_time(390, mass_ratio=np.array([7.0, 8.0]), thrust_to_weight=1.4),
        lambda: restricted_staging(2, isp=350, structural_ratio=(0.1, 0.15),
                                   payload_fraction=0.05, payload_mass=1.0),
        lambda: simulate_gravity_turn(**EXAMPLE_13_3.gravity_turn_inputs(m0=[68e3, 70e3])),
    ],
)
def test_scalar_inputs_take_one_value_at_a_time(call):
    with pytest.raises(ValueError, match="one value at a time"):
        call()


# --- the element-wise functions agree with their scalar results --------------------------


def test_delta_v_is_element_wise():
    isp = np.array([300.0, 350.0, 450.0])
    m0 = np.array([[2.0], [10.0]])  # broadcasts against isp: shape (2, 3)
    ours = delta_v(isp, m0=m0, mf=1.0)
    assert ours.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            assert ours[i, j] == delta_v(float(isp[j]), m0=float(m0[i, 0]), mf=1.0)
    # the rocket equation by hand: c ln n
    assert ours[1, 2] == pytest.approx(450 * 9.81 * math.log(10), rel=1e-15)


def test_delta_v_arrays_are_checked_entry_by_entry():
    with pytest.raises(ValueError, match="mf must be < m0 everywhere"):
        delta_v(350, m0=[2.0, 3.0], mf=[1.0, 3.0])
    with pytest.raises(ValueError, match="isp must be > 0 everywhere"):
        delta_v([350, -1], m0=2.0, mf=1.0)
    with pytest.raises(ValueError, match="must have shapes that broadcast"):
        delta_v([300.0, 350.0, 400.0], m0=[2.0, 3.0], mf=1.0)


def test_propellant_fraction_is_element_wise_and_inverts_delta_v():
    dv = np.linspace(0.0, 9e3, 7)
    fractions = propellant_fraction(dv, 350)
    assert fractions.shape == (7,)
    assert fractions == pytest.approx([propellant_fraction(float(v), 350) for v in dv], rel=1e-15)
    # n = 1/(1 - fraction), Eq. (13.29): back through the rocket equation
    back = delta_v(350, m0=1.0, mf=1 - fractions[1:])
    assert back == pytest.approx(dv[1:], rel=1e-12)


def test_thrust_functions_are_element_wise():
    mdot = np.array([100.0, 250.0])
    t = thrust(mdot, c_a=2800.0, p_e=70e3, p_a=[0.0, 101_325.0], A_e=1.2)
    assert t.tolist() == [thrust(100.0, c_a=2800.0, p_e=70e3, p_a=0.0, A_e=1.2),
                          thrust(250.0, c_a=2800.0, p_e=70e3, p_a=101_325.0, A_e=1.2)]
    c = effective_exhaust_velocity(mdot, c_a=2800.0, p_e=70e3, p_a=[0.0, 101_325.0], A_e=1.2)
    assert c == pytest.approx(t / mdot, rel=1e-15)  # T = mdot c, Eq. (13.19)
    assert exhaust_velocity([300, 450]) == pytest.approx([300 * 9.81, 450 * 9.81], rel=1e-15)
    isp = specific_impulse(t, mdot)
    assert isp == pytest.approx(c / 9.81, rel=1e-15)  # Eq. (13.21)
    assert mass_flow_rate(t, isp) == pytest.approx(mdot, rel=1e-15)


def test_mass_ratio_is_element_wise():
    lam = np.array([0.0, 0.05, 0.5])
    eps = np.array([[0.1], [0.2]])
    n = mass_ratio(lam, eps)
    assert n.shape == (2, 3)
    assert n == pytest.approx((1 + lam) / (eps + lam), rel=1e-15)  # Eq. (13.38)
    with pytest.raises(ValueError, match=r"structural_ratio must be in \(0, 1\) everywhere"):
        mass_ratio(0.05, [0.1, 1.0])
