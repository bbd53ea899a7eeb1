"""Rocket performance, Section 13.4: burn time, the rocket equation, sounding rockets.

With constant thrust and specific impulse the propellant flows at the constant
rate ``mdot = T / (Isp g0)`` (Eq. 13.22), so a burn from mass ``m0`` to ``mf``
lasts ``(n - 1)/n * Isp / (T/(m0 g0))`` with the mass ratio ``n = m0/mf``
(Eqs. 13.23-13.25). Integrating the equation of motion along the path gives
the speed gained, ``Isp g0 ln(m0/mf)`` less the drag and gravity losses
(Eqs. 13.26-13.27); in field-free space both losses vanish and it is the rocket
equation (13.28), whose inverse gives the propellant needed for a given
delta-v (Eqs. 13.29-13.30).

A sounding rocket flies straight up. Neglecting drag and the variation of
gravity, Example 13.1 integrates its flight in closed form: burnout time,
altitude and speed (Eqs. b, e, f) and the time and height of apogee (Eqs. h, i).
:func:`sounding_rocket` evaluates those formulas; :func:`staged_sounding_rocket`
chains them, with the initial speed and altitude of each burn added, for a
rocket that drops its stages and may coast between them (cf. Problem 13.1).

:func:`round_trip_vehicle` applies the rocket equation to both legs of a trip
on which a payload is delivered and left behind, to size a reusable vehicle
fuelled once for the round trip (cf. Problem 13.3).

SI units throughout (kg, m, s, m/s, kg/s); specific impulse in s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketlib._roots import brentq
from rocketlib._validation import (
    InfeasibleDesignError,
    broadcast,
    frozen_array,
    nonnegative_values,
    positive_values,
    require_greater,
    require_less,
    require_nonnegative,
    require_positive,
    scalar_or_array,
)
from rocketlib.constants import G0
from rocketlib.staging import checked_coasts, checked_stages
from rocketlib.thrust import exhaust_velocity


def delta_v(isp, *, m0, mf):
    """Speed gained in field-free space, the rocket equation, Eq. (13.28).

    ``dv = Isp g0 ln(m0 / mf)`` (no drag or gravity loss).

    Parameters
    ----------
    isp : float or array_like
        Specific impulse, > 0 [s].
    m0 : float or array_like
        Mass at the start of the burn, > 0 [kg].
    mf : float or array_like
        Mass at the end of the burn, 0 < mf < m0 [kg].

    Returns
    -------
    float or numpy.ndarray
        The velocity increment [m/s]; an array (the inputs broadcast together)
        if any input is one.

    Examples
    --------
    Example 13.4(a): a single stage of Isp 350 s burning from 200 t down to 38.5 t:

    >>> round(delta_v(350, m0=200_000, mf=38_500))
    5657
    >>> delta_v(390, m0=68_000, mf=[34_000, 9_714.3]).round(1)
    array([2651.9, 7444.9])
    """
    isp = positive_values("isp", isp)
    m0 = positive_values("m0", m0)
    mf = positive_values("mf", mf)
    broadcast(isp=isp, m0=m0, mf=mf)
    if np.ndim(m0) == 0 and np.ndim(mf) == 0:
        require_less("mf", mf, m0, f"m0 = {m0}")
    elif not np.all(np.less(mf, m0)):
        raise ValueError(f"mf must be < m0 everywhere, got mf = {mf!r} and m0 = {m0!r}")
    return scalar_or_array(isp * G0 * np.log(np.divide(m0, mf)))


def propellant_fraction(delta_v, isp):
    """Fraction of the initial mass burned to gain ``delta_v`` in field-free space, Eq. (13.30).

    ``(m0 - mf) / m0 = 1 - exp(-dv / (Isp g0))``, the rocket equation (13.28)
    solved for the propellant.

    Parameters
    ----------
    delta_v : float or array_like
        Velocity increment, >= 0 [m/s].
    isp : float or array_like
        Specific impulse, > 0 [s].

    Returns
    -------
    float or numpy.ndarray
        Propellant mass over the initial mass, in [0, 1) [-]; an array if
        either input is one.

    Examples
    --------
    Example 13.4(a) burns 161.5 t of its 200 t for 5.657 km/s at Isp 350 s:

    >>> round(propellant_fraction(5657, 350), 4)
    0.8075
    """
    delta_v = nonnegative_values("delta_v", delta_v)
    isp = positive_values("isp", isp)
    broadcast(delta_v=delta_v, isp=isp)
    return scalar_or_array(-np.expm1(-np.divide(delta_v, isp * G0)))


def burn_time(isp, *, mass_ratio, thrust_to_weight):
    """Duration of a constant-thrust burn, Eq. (13.25).

    ``dt = (n - 1)/n * Isp / (T/(m0 g0))``.

    Parameters
    ----------
    isp : float
        Specific impulse, > 0 [s].
    mass_ratio : float
        Mass ratio ``n = m0/mf`` of the burn (Eq. 13.24), > 1 [-].
    thrust_to_weight : float
        Thrust over the initial weight, ``T/(m0 g0)``, > 0 [-].

    Returns
    -------
    float
        Burn time [s].

    Examples
    --------
    Example 13.3's burn time (n = 7, Isp 390 s, T/W = 1.4):

    >>> round(burn_time(390, mass_ratio=7, thrust_to_weight=1.4), 3)
    238.776
    """
    isp = require_positive("isp", isp)
    n = require_greater("mass_ratio", mass_ratio, 1)
    thrust_to_weight = require_positive("thrust_to_weight", thrust_to_weight)
    return (n - 1) / n * isp / thrust_to_weight


def _require_thrust_above_weight(name, mdot, mass, c, *, liftoff):
    """Reject a burn whose thrust ``mdot c`` does not exceed the weight ``mass g0``."""
    minimum = mass * G0 / c
    consequence = "the rocket does not lift off" if liftoff else "the stage cannot climb"
    require_greater(
        name,
        mdot,
        minimum,
        f"{minimum:.6g} kg/s = mass g0 / c (mass {mass:.6g} kg, c {c:.6g} m/s); at or below "
        f"it the thrust mdot c does not exceed the weight and {consequence}",
    )


def _burn(m_i, m_f, mdot, c, t_i, v_i, h_i):
    """A vertical, drag-free, constant-g0 burn: Example 13.1, Eqs. (b), (e), (f), (h), (i).

    The burn starts at time ``t_i`` with speed ``v_i`` and altitude ``h_i``; the
    formulas are the chapter's with those initial values added. Returns the
    burnout time, speed and altitude, and the time and altitude of the apogee
    of the free coast that follows (meaningful only if the burnout speed is > 0).
    """
    n = m_i / m_f
    ln_n = math.log(n)
    tau = (m_i - m_f) / mdot  # (b)
    v_bo = v_i + c * ln_n - G0 * tau  # (f)
    h_bo = h_i + v_i * tau + c / mdot * (m_f * -ln_n + m_i - m_f) - 0.5 * tau**2 * G0  # (e)
    v_no_loss = v_i + c * ln_n  # the speed the burn would reach without gravity loss
    t_apogee = t_i + v_no_loss / G0  # (h)
    h_apogee = h_i + v_no_loss**2 / (2 * G0) - c * m_i / mdot * (n * ln_n - (n - 1)) / n  # (i)
    return t_i + tau, v_bo, h_bo, t_apogee, h_apogee


def _burn_speed(s, m_i, mdot, c, v_i):
    """Speed s seconds into a vertical constant-g0 burn, Example 13.1 Eq. (c) plus v_i."""
    return v_i + c * math.log(m_i / (m_i - mdot * s)) - G0 * s


def _burn_altitude(s, m_i, mdot, c, v_i, h_i):
    """Altitude s seconds into that burn, Example 13.1 Eq. (d) plus v_i s and h_i."""
    m = m_i - mdot * s
    return h_i + v_i * s + c / mdot * (m * math.log(m / m_i) + mdot * s) - 0.5 * G0 * s**2


def _burn_turning_points(m_i, m_f, mdot, c, v_i):
    """Where the speed of a burn passes through zero: [(s, rising)], s from ignition [s].

    The acceleration c mdot/m - g0 grows as the mass falls, so the speed is convex in time
    and has at most two zeros: one where it turns from climbing to falling (``rising`` False,
    a highest point: only when thrust is below weight there) and one where it turns from
    falling to climbing (``rising`` True, a lowest point).
    """
    tau = (m_i - m_f) / mdot
    m_even = c * mdot / G0  # thrust equals weight at this mass
    s_min = min(max((m_i - m_even) / mdot, 0.0), tau)  # where the speed is least

    def speed(s):
        return _burn_speed(s, m_i, mdot, c, v_i)

    v_min, v_end = speed(s_min), speed(tau)
    points = []
    if v_min < 0 < v_i:
        points.append((brentq(speed, 0.0, s_min, xtol=1e-12), False))
    if v_min < 0 < v_end:
        points.append((brentq(speed, s_min, tau, xtol=1e-12), True))
    return points


@dataclass(frozen=True)
class SoundingRocketResult:
    """Flight of a drag-free single-stage sounding rocket under constant gravity (Example 13.1).

    Attributes
    ----------
    burnout_time : float
        Time from liftoff to burnout, Eq. (b) [s].
    burnout_altitude : float
        Altitude at burnout, Eq. (e) [m].
    burnout_speed : float
        Speed at burnout, Eq. (f) [m/s].
    max_altitude_time : float
        Time from liftoff to apogee, Eq. (h) [s].
    max_altitude : float
        Apogee altitude, Eq. (i) [m].
    mass_ratio : float
        ``n = m0/mf``, Eq. (13.24) [-].
    exhaust_velocity : float
        ``c = Isp g0``, Eq. (13.21) [m/s].
    thrust_to_weight : float
        Thrust-to-weight ratio at liftoff, ``mdot c / (m0 g0)`` [-].
    """

    burnout_time: float
    burnout_altitude: float
    burnout_speed: float
    max_altitude_time: float
    max_altitude: float
    mass_ratio: float
    exhaust_velocity: float
    thrust_to_weight: float

    def summary(self) -> str:
        """A short text summary with explicit formats (km, km/s, s)."""
        return "\n".join(
            [
                f"mass ratio n = {self.mass_ratio:.3f}, c = {self.exhaust_velocity:.1f} m/s, "
                f"T/W at liftoff = {self.thrust_to_weight:.3f}",
                f"burnout: t = {self.burnout_time:.1f} s, "
                f"h = {self.burnout_altitude / 1e3:.1f} km, "
                f"v = {self.burnout_speed / 1e3:.3f} km/s",
                f"apogee:  t = {self.max_altitude_time:.1f} s, "
                f"h = {self.max_altitude / 1e3:.1f} km",
            ]
        )


def sounding_rocket(m0, *, mf, mdot, isp):
    """Burnout and apogee of a vertical sounding rocket, Example 13.1.

    There is no drag, gravity keeps its sea-level value g0 at every height, and
    the propellant flows at a constant rate. Evaluates Example 13.1's closed forms:
    burnout time (b), altitude (e) and speed (f); apogee time (h) and altitude
    (i), the latter in its correct form

    ``h_max = c^2 ln^2(n) / (2 g0) - (c m0 / mdot) (n ln n - (n - 1)) / n``.

    Parameters
    ----------
    m0 : float
        Liftoff mass, > 0 [kg].
    mf : float
        Mass after all propellant is consumed, 0 < mf < m0 [kg].
    mdot : float
        Propellant mass flow rate [kg/s]; the liftoff thrust ``mdot c`` must
        exceed the liftoff weight ``m0 g0``, i.e. ``mdot > m0 g0 / c``.
    isp : float
        Specific impulse, > 0 [s].

    Returns
    -------
    SoundingRocketResult
        Burnout and apogee times [s], altitudes [m] and burnout speed [m/s].

    Raises
    ------
    ValueError
        For invalid input, including a thrust too small to lift off.

    Examples
    --------
    Example 13.2 (68 t, n = 7, Isp 390 s, 933.91 kN):

    >>> from rocketlib.examples import EXAMPLE_13_2
    >>> r = sounding_rocket(**EXAMPLE_13_2.sounding_rocket_inputs())
    >>> round(r.burnout_time, 1), round(r.burnout_speed), round(r.max_altitude / 1e3, 1)
    (238.8, 5102, 1664.6)
    """
    m0 = require_positive("m0", m0)
    mf = require_positive("mf", mf)
    require_less("mf", mf, m0, f"m0 = {m0}")
    mdot = require_positive("mdot", mdot)
    c = exhaust_velocity(isp)
    _require_thrust_above_weight("mdot", mdot, m0, c, liftoff=True)
    t_bo, v_bo, h_bo, t_max, h_max = _burn(m0, mf, mdot, c, 0.0, 0.0, 0.0)
    return SoundingRocketResult(
        burnout_time=t_bo,
        burnout_altitude=h_bo,
        burnout_speed=v_bo,
        max_altitude_time=t_max,
        max_altitude=h_max,
        mass_ratio=m0 / mf,
        exhaust_velocity=c,
        thrust_to_weight=mdot * c / (m0 * G0),
    )


@dataclass(frozen=True, eq=False)
class StagedSoundingResult:
    """Flight of a drag-free staged sounding rocket under constant gravity.

    The per-stage arrays hold one entry per stage, stage 1 first.

    Attributes
    ----------
    ignition_times, burnout_times : numpy.ndarray
        Times from liftoff of each stage's ignition and burnout [s].
    ignition_altitudes, burnout_altitudes : numpy.ndarray
        Altitudes at ignition and at burnout [m].
    ignition_speeds, burnout_speeds : numpy.ndarray
        Vertical speeds at ignition and at burnout [m/s]; negative means falling.
    max_altitude : float
        Highest altitude of the flight [m].
    max_altitude_time : float
        Time from liftoff at which it is reached [s].
    """

    ignition_times: np.ndarray
    ignition_altitudes: np.ndarray
    ignition_speeds: np.ndarray
    burnout_times: np.ndarray
    burnout_altitudes: np.ndarray
    burnout_speeds: np.ndarray
    max_altitude: float
    max_altitude_time: float

    def summary(self) -> str:
        """A short text table with explicit formats (s, km, km/s)."""
        lines = ["stage   ignition: t [s]  h [km]  v [km/s]   burnout: t [s]  h [km]  v [km/s]"]
        rows = zip(
            self.ignition_times,
            self.ignition_altitudes,
            self.ignition_speeds,
            self.burnout_times,
            self.burnout_altitudes,
            self.burnout_speeds,
            strict=True,
        )
        for i, (t_i, h_i, v_i, t_bo, h_bo, v_bo) in enumerate(rows, start=1):
            lines.append(
                f"{i:5d}   {t_i:15.1f} {h_i / 1e3:7.1f} {v_i / 1e3:9.3f}"
                f"   {t_bo:14.1f} {h_bo / 1e3:7.1f} {v_bo / 1e3:9.3f}"
            )
        lines.append(
            f"apogee: t = {self.max_altitude_time:.1f} s, h = {self.max_altitude / 1e3:.1f} km"
        )
        return "\n".join(lines)


def _ground_error(coasts, where):
    return ValueError(
        f"coast_times = {list(coasts)} let the vehicle fall back to the ground (h < 0) "
        f"{where}, before the last burnout; shorten the coasts"
    )


def staged_sounding_rocket(stages, *, payload_mass, coast_times=None):
    """Vertical flight of a staged sounding rocket, drag-free under constant gravity.

    Stage 1 burns with the whole vehicle (all stages plus payload) and is dropped
    at its burnout; the rest coasts ``coast_times[0]`` seconds, stage 2 ignites,
    and so on; after the last burnout the payload and the last empty stage coast
    to apogee. Each burn is Example 13.1's closed form (Eqs. b, e, f) with the
    initial speed ``v_i`` and altitude ``h_i`` added,
    ``v = v_i + c ln(m_i/m) - g0 tau``, ``h = h_i + v_i tau + (burn altitude)``;
    each coast is a free fall with constant ``g0``. With one stage and no coast
    this is :func:`sounding_rocket`.

    If a coast is long enough for the vehicle to pass its apogee, the next stage
    ignites while falling (negative speed); that is allowed, and the highest
    point of the flight may then be reached during that coast.

    An upper stage may have a thrust at or below the weight it ignites with: the
    formulas hold for any thrust, and a vehicle that is already climbing still
    gains height while it slows. The highest point of the flight may then fall
    within that burn, and is found there. Only stage 1 must out-pull its weight,
    because it starts on the ground, which the model does not contain (with
    thrust <= weight the formulas would sink the vehicle into the earth).

    Parameters
    ----------
    stages : sequence of Stage
        The stages in firing order, stage 1 (bottom) first; at least one, each with its
        engine (a mass flow ``mdot`` or a ``thrust``).
    payload_mass : float
        Mass carried above the last stage, >= 0 [kg] (0 if the payload is
        counted in the last stage's empty mass).
    coast_times : sequence of float, optional
        Delays between each burnout and the next ignition, ``len(stages) - 1``
        entries, each >= 0 [s]. None (the default): no coasts, each stage ignites
        at the burnout of the one below.

    Returns
    -------
    StagedSoundingResult
        Per-stage ignition and burnout times [s], altitudes [m] and speeds [m/s],
        and the time and altitude of the highest point of the flight.

    Raises
    ------
    ValueError
        For invalid input; if the thrust of stage 1 does not exceed the liftoff
        weight (naming ``stages[0].mdot`` and the minimum); or if the vehicle
        falls back to the ground before the last burnout, in a coast or in a
        burn too weak to stop the fall (naming ``coast_times``).
    """
    stages = checked_stages(stages, flown=True)
    payload_mass = require_nonnegative("payload_mass", payload_mass)
    coasts = checked_coasts(coast_times, len(stages) - 1)

    # Mass carried above each stage: the later stages and the payload.
    above = [payload_mass] * len(stages)
    for i in range(len(stages) - 2, -1, -1):
        above[i] = above[i + 1] + stages[i + 1].loaded_mass

    t = v = h = 0.0
    peaks = [(0.0, 0.0)]  # candidate (altitude, time) of the highest point
    ignition, burnout = [], []
    for i, stage in enumerate(stages):
        m_i = stage.loaded_mass + above[i]
        m_f = m_i - stage.propellant_mass
        c = exhaust_velocity(stage.isp)
        mdot = stage.engine()[1]
        if i == 0:
            # On the pad the vehicle rests on the ground, which the model does not have: with
            # thrust <= weight the formulas would sink it below the surface.
            _require_thrust_above_weight("stages[0].mdot", mdot, m_i, c, liftoff=True)
        ignition.append((t, h, v))
        t_bo, v_bo, h_bo, t_apogee, h_apogee = _burn(m_i, m_f, mdot, c, t, v, h)
        for s, rising in _burn_turning_points(m_i, m_f, mdot, c, v):
            h_s = _burn_altitude(s, m_i, mdot, c, v, h)
            if rising and h_s < 0:  # the lowest point of the burn, below ground
                raise _ground_error(coasts, f"during the burn of stage {i + 1}")
            if not rising:  # a stage too weak to hold the climb: the path tops out mid-burn
                peaks.append((h_s, t + s))
        if h_bo < 0:
            raise _ground_error(coasts, f"during the burn of stage {i + 1}")
        burnout.append((t_bo, h_bo, v_bo))
        peaks.append((h_bo, t_bo))
        if i == len(stages) - 1:
            if v_bo > 0:
                peaks.append((h_apogee, t_apogee))
            break
        dt = coasts[i]
        if v_bo > 0 and v_bo - G0 * dt < 0:  # passes apogee during the coast
            peaks.append((h_bo + v_bo**2 / (2 * G0), t_bo + v_bo / G0))
        t, v, h = t_bo + dt, v_bo - G0 * dt, h_bo + v_bo * dt - 0.5 * G0 * dt**2
        if h < 0:
            raise _ground_error(coasts, f"during coast {i + 1}")
        peaks.append((h, t))

    h_max, t_max = max(peaks)
    ignition_t, ignition_h, ignition_v = zip(*ignition, strict=True)
    burnout_t, burnout_h, burnout_v = zip(*burnout, strict=True)
    return StagedSoundingResult(
        ignition_times=frozen_array(ignition_t),
        ignition_altitudes=frozen_array(ignition_h),
        ignition_speeds=frozen_array(ignition_v),
        burnout_times=frozen_array(burnout_t),
        burnout_altitudes=frozen_array(burnout_h),
        burnout_speeds=frozen_array(burnout_v),
        max_altitude=h_max,
        max_altitude_time=t_max,
    )


@dataclass(frozen=True)
class RoundTripResult:
    """A reusable vehicle that carries a payload out, leaves it there and flies back empty.

    Attributes
    ----------
    empty_mass : float
        Empty mass m_E of the vehicle [kg].
    outbound_propellant : float
        Propellant burned on the outbound leg, with the payload aboard [kg].
    return_propellant : float
        Propellant burned on the return leg, without the payload [kg].
    initial_mass : float
        Fuelled vehicle with the payload at departure [kg].
    outbound_mass_ratio, return_mass_ratio : float
        Mass ratios n = exp(dv / (Isp g0)) of the two legs, Eq. (13.29) [-].
    """

    empty_mass: float
    outbound_propellant: float
    return_propellant: float
    initial_mass: float
    outbound_mass_ratio: float
    return_mass_ratio: float


def round_trip_vehicle(delta_v_out, *, delta_v_back, isp, payload_mass, propellant_ratio):
    """Size a vehicle that delivers a payload and returns, Eq. (13.29) on each leg.

    The vehicle is fuelled for the whole trip at the start (cf. Problem 13.3, a
    tug refuelled in low orbit). Outbound it carries the payload and the
    return propellant ``m_p2``; it leaves the payload at the destination and
    flies back with its empty mass ``m_E``. With the mass ratios
    ``n1 = exp(dv_out / c)``, ``n2 = exp(dv_back / c)`` (Eq. 13.29) and the
    outbound propellant ``m_p1 = k m_p2``:

    * return leg: ``m_E + m_p2 = n2 m_E``, so ``m_p2 = (n2 - 1) m_E``;
    * outbound leg: ``m_E + m_p1 + m_p2 + m_PL = n1 (m_E + m_p2 + m_PL)``,

    which give ``m_E = (n1 - 1) m_PL / (1 + (k + 1)(n2 - 1) - n1 n2)``.

    Parameters
    ----------
    delta_v_out : float
        Delta-v of the outbound leg, > 0 [m/s].
    delta_v_back : float
        Delta-v of the return leg, > 0 [m/s].
    isp : float
        Specific impulse, > 0 [s].
    payload_mass : float
        Payload delivered and left at the destination, > 0 [kg].
    propellant_ratio : float
        k = outbound propellant over return propellant, > 0 [-].

    Returns
    -------
    RoundTripResult
        Empty mass, propellant of each leg and departure mass [kg].

    Raises
    ------
    InfeasibleDesignError
        If ``propellant_ratio`` is at most ``n2 (n1 - 1) / (n2 - 1)``: with so
        little outbound propellant no vehicle, however heavy, takes the payload
        out and still has the propellant to come back.

    Examples
    --------
    Problem 13.3's tug (4.22 km/s each way, 450 s, 3500 kg, four times the propellant out):

    >>> r = round_trip_vehicle(4.22e3, delta_v_back=4.22e3, isp=450, payload_mass=3500,
    ...                        propellant_ratio=4)
    >>> round(r.empty_mass)
    2502
    """
    dv_out = require_positive("delta_v_out", delta_v_out)
    dv_back = require_positive("delta_v_back", delta_v_back)
    c = exhaust_velocity(isp)
    m_pl = require_positive("payload_mass", payload_mass)
    k = require_positive("propellant_ratio", propellant_ratio)
    n1, n2 = math.exp(dv_out / c), math.exp(dv_back / c)
    k_min = n2 * (n1 - 1) / (n2 - 1)
    if not k > k_min:
        raise InfeasibleDesignError(
            f"propellant_ratio must be > {k_min:.6g} = n2 (n1 - 1)/(n2 - 1) for these legs "
            f"(mass ratios n1 = {n1:.6g}, n2 = {n2:.6g}); with less outbound propellant the "
            f"payload cannot be taken out, got {k}"
        )
    m_e = (n1 - 1) * m_pl / ((n2 - 1) * (k - k_min))
    m_p2 = (n2 - 1) * m_e
    return RoundTripResult(
        empty_mass=m_e,
        outbound_propellant=k * m_p2,
        return_propellant=m_p2,
        initial_mass=m_e + (k + 1) * m_p2 + m_pl,
        outbound_mass_ratio=n1,
        return_mass_ratio=n2,
    )
