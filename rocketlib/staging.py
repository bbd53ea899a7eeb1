"""Staging: restricted (similar) stages, Section 13.5, and optimal stages, Section 13.6.

A tandem-stacked rocket of N stages burns its stages one after the other; the
payload of a stage is everything above it. In field-free space (no drag, no
gravity) stage i adds ``c_i ln n_i`` to the speed, where ``c_i = Isp_i g0`` is
its exhaust velocity and ``n_i`` its mass ratio (initial over burnout mass), so
the burnout speed of the payload is the sum ``v_bo = sum_i c_i ln n_i``
(Eqs. 13.28, 13.39, 13.80).

Three ratios describe a stage (Eqs. 13.33-13.38): the payload ratio
``lambda = m_PL / (m_E + m_p)``, the structural ratio ``eps = m_E / (m_E + m_p)``
and the mass ratio ``n = (1 + lambda) / (eps + lambda)``.

Restricted staging (Section 13.5)
    All stages are similar: they share one Isp, one structural ratio and one
    payload ratio. For an overall payload fraction ``pi = m_PL / m0`` the common
    payload ratio is ``pi**(1/N) / (1 - pi**(1/N))``, the common mass ratio
    ``1 / (pi**(1/N) (1 - eps) + eps)`` and the burnout speed
    ``v_bo = c N ln n`` (Eq. 13.59). Stage i starts with the mass
    ``m_PL / pi**((N - i + 1)/N)`` (Eqs. 13.44, 13.47, 13.54). The total empty
    and propellant masses do not depend on N; the burnout speed grows with N
    but never reaches ``c (1 - eps) ln(1/pi)`` (Eq. 13.61).

Optimal staging (Section 13.6)
    Each stage has its own Isp and structural ratio. The lightest vehicle that
    carries ``m_PL`` to a given ``v_bo`` makes ``ln(m0/m_PL)`` (Eq. 13.79)
    stationary under the constraint of Eq. (13.81); with the Lagrange
    multiplier eta this gives ``n_i = (c_i eta - 1) / (c_i eps_i eta)``
    (Eq. 13.87), where eta solves Eq. (13.86). The step masses then follow from
    the top of the stack down (Eq. 13.88), and the empty and propellant masses
    from Eqs. (13.89)-(13.90). Eq. (13.93) confirms a minimum. At speeds where
    Eq. (13.87) would give a stage n_i <= 1, the lightest vehicle leaves that
    stage idle (no propellant, no mass) and the others take the whole speed;
    :func:`burnout_speed_range` gives the speeds at which each stage comes in.

Stages of given masses
    For a vehicle whose stages are already sized, each :class:`Stage` with its
    own propellant mass, empty mass and Isp (and, to be flown, its thrust or its
    mass flow), :func:`staged_delta_v` gives the
    field-free speed ``sum_i c_i ln(m0)_i / mf)_i)`` with a given payload, and
    :func:`payload_for_delta_v` the payload that reaches a required delta-v
    (cf. Problem 13.2). :func:`payload_ratio` inverts Eq. (13.38) for one stage.

All quantities are SI: masses in kg, speeds in m/s, specific impulse in s, and
the Lagrange multiplier eta in s/m (the chapter quotes eta in s/km).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketlib._roots import brentq
from rocketlib._validation import (
    InfeasibleDesignError,
    as_float_array,
    broadcast,
    frozen_array,
    nonnegative_values,
    open_unit_values,
    require_int_at_least,
    require_nonnegative,
    require_open_unit,
    require_positive,
    require_real,
    scalar_or_array,
)
from rocketlib.constants import G0
from rocketlib.tables import table
from rocketlib.thrust import exhaust_velocity

_LOG_MAX_FLOAT = math.log(np.finfo(float).max)
_RTOL = 4 * np.finfo(float).eps  # the tightest relative tolerance brentq accepts

__all__ = [
    "BurnoutSpeedRange",
    "OptimalStagingResult",
    "RestrictedStagingResult",
    "burnout_speed_range",
    "burnout_velocity_limit",
    "mass_ratio",
    "Stage",
    "optimal_staging",
    "payload_for_delta_v",
    "payload_ratio",
    "restricted_staging",
    "staged_delta_v",
]


def mass_ratio(payload_ratio, structural_ratio):
    """Mass ratio of a stage from its payload and structural ratios, Eq. (13.38).

    ``n = (1 + lambda) / (eps + lambda)``, the ratio of the stage's initial mass
    (stage plus payload) to its burnout mass (empty stage plus payload).

    Parameters
    ----------
    payload_ratio : float or array_like
        Payload ratio lambda = m_PL / (m_E + m_p), Eq. (13.33); >= 0 [-].
    structural_ratio : float or array_like
        Structural ratio eps = m_E / (m_E + m_p), Eq. (13.34); in (0, 1) [-].

    Returns
    -------
    float or numpy.ndarray
        The mass ratio n = m0 / m_f > 1 [-]; an array (the inputs broadcast
        together) if either input is one, e.g. a curve of Fig. 13.4.

    Examples
    --------
    Section 13.5: eps = 0.1 and lambda = 0.05 give n = 1.05 / 0.15 = 7:

    >>> round(mass_ratio(0.05, 0.1), 12)
    7.0
    >>> mass_ratio([0.0, 0.05], 0.1).round(3)
    array([10.,  7.])
    """
    lam = nonnegative_values("payload_ratio", payload_ratio)
    eps = open_unit_values("structural_ratio", structural_ratio)
    broadcast(payload_ratio=lam, structural_ratio=eps)
    return scalar_or_array((1 + lam) / (eps + lam))


def payload_ratio(mass_ratio, structural_ratio):
    """Payload ratio of a stage from its mass and structural ratios, Eq. (13.38) inverted.

    ``lambda = (1 - eps n) / (n - 1)``: the payload ratio at which a stage of
    structural ratio eps has the mass ratio n (and so, by Eq. 13.39, the
    burnout speed ``Isp g0 ln n``).

    Parameters
    ----------
    mass_ratio : float
        Mass ratio n of the stage, in (1, 1/eps) [-]; at n = 1/eps the stage
        carries no payload.
    structural_ratio : float
        Structural ratio eps = m_E / (m_E + m_p), Eq. (13.34); in (0, 1) [-].

    Returns
    -------
    float
        The payload ratio lambda = m_PL / (m_E + m_p) >= 0 [-].

    Examples
    --------
    The inverse of :func:`mass_ratio` (Section 13.5: eps 0.1, n = 7):

    >>> round(payload_ratio(7.0, 0.1), 12)
    0.05
    """
    eps = require_open_unit("structural_ratio", structural_ratio)
    n = require_real("mass_ratio", mass_ratio)
    if not 1 < n <= 1 / eps:
        raise ValueError(
            f"mass_ratio must be in (1, 1/structural_ratio] = (1, {1 / eps:.6g}], got {n}"
        )
    return (1 - eps * n) / (n - 1)


def burnout_velocity_limit(isp, *, structural_ratio, payload_fraction):
    """Burnout speed of infinitely many similar stages, Eq. (13.61).

    ``v_bo)_inf = Isp g0 (1 - eps) ln(1 / pi_PL)``; no number of restricted
    stages (Eq. 13.59) reaches it.

    Parameters
    ----------
    isp : float
        Specific impulse of every stage [s].
    structural_ratio : float
        Empty mass over empty-plus-propellant mass of every stage, in (0, 1).
    payload_fraction : float
        Payload mass over total vehicle mass, in (0, 1).

    Returns
    -------
    float
        The limiting burnout speed [m/s].

    Examples
    --------
    Examples 13.4 and 13.5 (Isp 350 s, epsilon 0.15, pi_PL 0.05):

    >>> round(burnout_velocity_limit(350, structural_ratio=0.15, payload_fraction=0.05))
    8743
    """
    isp = require_positive("isp", isp)
    eps = require_open_unit("structural_ratio", structural_ratio)
    pi_pl = require_open_unit("payload_fraction", payload_fraction)
    return exhaust_velocity(isp) * (1 - eps) * math.log(1 / pi_pl)


@dataclass(frozen=True, eq=False)
class RestrictedStagingResult:
    """A vehicle of N similar stages (restricted staging, Section 13.5).

    Arrays are per stage, stage 1 (the bottom, first to burn) first.

    Attributes
    ----------
    n_stages : int
        Number of stages N.
    isp : float
        Common specific impulse [s].
    structural_ratio : float
        Common structural ratio eps [-].
    payload_fraction : float
        Overall payload fraction pi_PL = m_PL / m0, Eq. (13.40) [-].
    payload_mass : float
        Payload mass m_PL [kg].
    burnout_velocity : float
        Burnout speed of the payload in field-free space, Eq. (13.59) [m/s].
    mass_ratio : float
        Common mass ratio n = 1 / (pi_PL**(1/N) (1 - eps) + eps), Eqs. (13.42),
        (13.49), (13.55) [-].
    payload_ratio : float
        Common payload ratio lambda = pi_PL**(1/N) / (1 - pi_PL**(1/N)),
        Eqs. (13.41), (13.48) [-].
    initial_masses : numpy.ndarray
        Initial mass m0)_i of stage i with everything above it,
        ``m_PL / pi_PL**((N - i + 1)/N)``, Eqs. (13.44), (13.47), (13.54) [kg].
    empty_masses : numpy.ndarray
        Empty mass m_E)_i of each stage, Eqs. (13.51), (13.57) [kg].
    propellant_masses : numpy.ndarray
        Propellant mass m_p)_i of each stage, Eqs. (13.53), (13.58) [kg].
    total_mass : float
        Total vehicle mass m0 = m_PL / pi_PL, payload included [kg].
    """

    n_stages: int
    isp: float
    structural_ratio: float
    payload_fraction: float
    payload_mass: float
    burnout_velocity: float
    mass_ratio: float
    payload_ratio: float
    initial_masses: np.ndarray
    empty_masses: np.ndarray
    propellant_masses: np.ndarray
    total_mass: float

    def summary(self):
        """Return a short text table of the vehicle (speeds in km/s, masses in kg)."""
        head = (
            f"Restricted {self.n_stages}-stage vehicle: Isp = {self.isp:.1f} s, "
            f"eps = {self.structural_ratio:.4f}, pi_PL = {self.payload_fraction:.4f}\n"
            f"v_bo = {self.burnout_velocity / 1e3:.3f} km/s, n = {self.mass_ratio:.4f}, "
            f"lambda = {self.payload_ratio:.4f}, m0 = {self.total_mass:,.0f} kg\n"
        )
        return head + str(self.stage_table())

    def stage_table(self):
        """The stages as a :class:`rocketlib.tables.Table`: m0)_i, m_E)_i, m_p)_i [kg]."""
        rows = [
            (f"{i}", f"{m0:,.1f}", f"{me:,.1f}", f"{mp:,.1f}")
            for i, (m0, me, mp) in enumerate(
                zip(self.initial_masses, self.empty_masses, self.propellant_masses, strict=True),
                start=1,
            )
        ]
        return table(("stage", "m0)i [kg]", "m_E)i [kg]", "m_p)i [kg]"), rows)


def restricted_staging(n_stages, *, isp, structural_ratio, payload_fraction, payload_mass):
    """Burnout speed and stage masses of N similar stages, Eqs. (13.40)-(13.59).

    All N stages share one specific impulse, one structural ratio and one
    payload ratio. Writing ``p = pi_PL**(1/N)``, stage i (stage 1 at the bottom) starts
    with ``m0)_i = m_PL / p**(N - i + 1)``; the stage itself (everything but the
    stages above and the payload) is ``m0)_i - m0)_(i+1) = (1 - p) m0)_i``, of
    which the fraction eps is empty mass and 1 - eps propellant. This is the
    N-stage form of Eqs. (13.47), (13.51), (13.53), (13.54), (13.57), (13.58).

    Parameters
    ----------
    n_stages : int
        Number of stages N >= 1.
    isp : float
        Common specific impulse [s], > 0.
    structural_ratio : float
        Common structural ratio eps = m_E / (m_E + m_p), in (0, 1).
    payload_fraction : float
        Overall payload fraction pi_PL = m_PL / m0, Eq. (13.40), in (0, 1).
    payload_mass : float
        Payload mass m_PL [kg], > 0.

    Returns
    -------
    RestrictedStagingResult
        Burnout speed [m/s], common ratios and per-stage masses [kg].

    Examples
    --------
    Example 13.4(b), two similar stages:

    >>> r = restricted_staging(2, isp=350, structural_ratio=0.15, payload_fraction=0.05,
    ...                        payload_mass=10_000)
    >>> round(r.burnout_velocity), r.empty_masses.round().tolist()
    (7407, [23292.0, 5208.0])
    """
    n = require_int_at_least("n_stages", n_stages, 1)
    isp = require_positive("isp", isp)
    eps = require_open_unit("structural_ratio", structural_ratio)
    pi_pl = require_open_unit("payload_fraction", payload_fraction)
    m_pl = require_positive("payload_mass", payload_mass)

    total = m_pl / pi_pl
    if not math.isfinite(total):
        raise ValueError(f"payload_mass / payload_fraction must be finite, got {m_pl} / {pi_pl}")
    log_p = math.log(pi_pl) / n  # ln of p = pi_PL**(1/N), < 0
    p = math.exp(log_p)
    one_minus_p = -math.expm1(log_p)  # 1 - p without cancellation for large N
    lam = p / one_minus_p
    # n = 1 / (p (1 - eps) + eps) = 1 / (1 - (1 - p)(1 - eps)); log1p keeps ln n accurate.
    log_n = -math.log1p(-one_minus_p * (1 - eps))
    v_bo = exhaust_velocity(isp) * n * log_n

    levels = np.arange(n, 0, -1)  # N - i + 1 for i = 1..N
    initial = m_pl * np.exp(-levels * log_p)
    stage = one_minus_p * initial  # m0)_i - m0)_(i+1)
    return RestrictedStagingResult(
        n_stages=n,
        isp=isp,
        structural_ratio=eps,
        payload_fraction=pi_pl,
        payload_mass=m_pl,
        burnout_velocity=v_bo,
        mass_ratio=math.exp(log_n),
        payload_ratio=lam,
        initial_masses=frozen_array(initial),
        empty_masses=frozen_array(eps * stage),
        propellant_masses=frozen_array((1 - eps) * stage),
        total_mass=total,
    )


@dataclass(frozen=True, eq=False)
class OptimalStagingResult:
    """The minimum-mass tandem vehicle for a burnout speed (optimal staging, Section 13.6).

    Arrays are per stage, stage 1 (the bottom, first to burn) first.

    Attributes
    ----------
    burnout_velocity : float
        Required burnout speed v_bo in field-free space [m/s].
    payload_mass : float
        Payload mass m_PL [kg].
    isp : numpy.ndarray
        Specific impulse of each stage [s].
    structural_ratio : numpy.ndarray
        Structural ratio eps_i of each stage [-].
    eta : float
        Lagrange multiplier, the root of Eq. (13.86) [s/m]. (The chapter
        works in km/s and quotes eta in s/km, i.e. 1000 times this value.)
    mass_ratios : numpy.ndarray
        Optimum mass ratios n_i = (c_i eta - 1) / (c_i eps_i eta), Eq. (13.87) [-].
    step_masses : numpy.ndarray
        Step masses m_i = m_E)_i + m_p)_i, Eqs. (13.68), (13.88) [kg].
    empty_masses : numpy.ndarray
        Empty masses m_E)_i = eps_i m_i, Eq. (13.89) [kg].
    propellant_masses : numpy.ndarray
        Propellant masses m_p)_i = m_i - m_E)_i, Eq. (13.90) [kg].
    initial_masses : numpy.ndarray
        Initial mass m0)_i of stage i with everything above it [kg].
    payload_ratios : numpy.ndarray
        Payload ratio of each stage, the mass above it over its step mass,
        lambda_i = m0)_(i+1) / m_i (Example 13.7) [-].
    total_mass : float
        Total vehicle mass m0 = sum m_i + m_PL, Eq. (13.71) [kg].
    payload_fraction : float
        Overall payload fraction pi_PL = m_PL / m0, Eq. (13.40) [-].
    second_order : numpy.ndarray
        The left side of Eq. (13.93), eta c_i (eps_i n_i - 1)**2 + 2 eps_i n_i - 1,
        for each stage [-]; all positive at a minimum. (With Eq. 13.87 it
        equals 1 - 1/(c_i eta), which is positive whenever n_i > 1.) NaN for an
        idle stage, where the optimum sits on the bound n_i = 1 rather than at a
        stationary point.
    idle : numpy.ndarray of bool
        True for a stage that the optimum leaves idle: n_i = 1, no propellant,
        no mass (its payload ratio is then infinite). This happens below the
        speed at which Eq. (13.87) would give that stage n_i <= 1; the stage is
        best left out (see :func:`burnout_speed_range`).
    """

    burnout_velocity: float
    payload_mass: float
    isp: np.ndarray
    structural_ratio: np.ndarray
    eta: float
    mass_ratios: np.ndarray
    step_masses: np.ndarray
    empty_masses: np.ndarray
    propellant_masses: np.ndarray
    initial_masses: np.ndarray
    payload_ratios: np.ndarray
    total_mass: float
    payload_fraction: float
    second_order: np.ndarray
    idle: np.ndarray

    @property
    def n_stages(self):
        """Number of stages N (idle ones included)."""
        return int(self.mass_ratios.size)

    @property
    def stage_delta_vs(self):
        """The speed each stage adds, c_i ln n_i, Eq. (13.28) per stage [m/s] (0 if idle).

        Their sum is the burnout speed, Eq. (13.80).
        """
        return frozen_array(self.isp * G0 * np.log(self.mass_ratios))

    def summary(self):
        """Return a short text table of the vehicle (speeds in km/s, masses in kg)."""
        head = (
            f"Optimal {self.n_stages}-stage vehicle: "
            f"v_bo = {self.burnout_velocity / 1e3:.3f} km/s, m_PL = {self.payload_mass:,.1f} kg\n"
            f"eta = {self.eta * 1e3:.4f} s/km, m0 = {self.total_mass:,.1f} kg, "
            f"pi_PL = {self.payload_fraction:.4f}\n"
        )
        if np.any(self.idle):
            stages = ", ".join(str(i + 1) for i in np.flatnonzero(self.idle))
            plural = "s" if np.count_nonzero(self.idle) > 1 else ""
            head += (f"stage{plural} {stages} idle: at this speed the lightest vehicle leaves "
                     f"{'them' if plural else 'it'} out (n = 1, no mass)\n")
        return head + str(self.stage_table())

    def stage_table(self):
        """The stages as a :class:`rocketlib.tables.Table` (Isp [s], masses [kg])."""
        rows = [
            (
                f"{i + 1}",
                f"{self.isp[i]:.1f}",
                f"{self.structural_ratio[i]:.3f}",
                f"{self.mass_ratios[i]:.4f}",
                f"{self.step_masses[i]:,.1f}",
                f"{self.empty_masses[i]:,.1f}",
                f"{self.propellant_masses[i]:,.1f}",
                "idle" if self.idle[i] else f"{self.payload_ratios[i]:.4f}",
            )
            for i in range(self.n_stages)
        ]
        header = ("stage", "Isp [s]", "ε", "n", "m [kg]", "m_E [kg]", "m_p [kg]", "λ")
        return table(header, rows)


def _stack(step_factor, payload_mass):
    """Masses down the stack from Eq. (13.88), given (n_i - 1)/(1 - n_i eps_i) per stage.

    Returns (m0)_i, m0)_(i+1), m_i) as arrays, stage 1 first. The initial masses
    are a product down the stack, taken in logarithms to catch overflow.
    """
    log_above = math.log(payload_mass) + np.cumsum(np.log1p(step_factor)[::-1])[::-1]
    if log_above[0] >= _LOG_MAX_FLOAT:
        raise InfeasibleDesignError(
            "the vehicle mass exceeds the floating-point range (mass ratios too close to "
            "1/structural_ratio)"
        )
    above = np.exp(log_above)
    above_next = np.append(above[1:], payload_mass)  # everything above stage i
    return above, above_next, step_factor * above_next


def step_masses(mass_ratios, *, structural_ratio, payload_mass):
    """Step masses of a tandem vehicle with chosen stage mass ratios, Eq. (13.88).

    From the top of the stack down, ``m_i = (n_i - 1)/(1 - n_i eps_i)`` times
    the mass above stage i (the payload plus all higher stages). With the mass
    ratios of Eq. (13.87) this is the optimal vehicle; with any others it is the
    vehicle those ratios imply, e.g. an equal split of the burnout speed.

    Parameters
    ----------
    mass_ratios : sequence of float
        n_i per stage, stage 1 first; each in (1, 1/eps_i) [-].
    structural_ratio : sequence of float
        eps_i per stage, each in (0, 1) [-].
    payload_mass : float
        m_PL [kg], > 0.

    Returns
    -------
    numpy.ndarray
        The step masses m_i (empty plus propellant, Eq. 13.68), stage 1 first [kg];
        the liftoff mass is their sum plus the payload (Eq. 13.71).
    """
    n = as_float_array("mass_ratios", mass_ratios)
    eps = as_float_array("structural_ratio", structural_ratio, length=n.size)
    for i, value in enumerate(eps):
        require_open_unit(f"structural_ratio[{i}]", float(value))
    for i, (n_i, eps_i) in enumerate(zip(n, eps, strict=True)):
        if not 1 < n_i < 1 / eps_i:
            raise ValueError(
                f"mass_ratios[{i}] must be in (1, 1/structural_ratio[{i}]) = (1, {1 / eps_i:.6g}),"
                f" got {n_i}"
            )
    m_pl = require_positive("payload_mass", payload_mass)
    return frozen_array(_stack((n - 1) / (1 - n * eps), m_pl)[2])


def _stage_inputs(isp, structural_ratio):
    """Checked per-stage Isp and eps arrays and the exhaust velocities c_i = Isp_i g0."""
    isp = as_float_array("isp", isp)
    eps = as_float_array("structural_ratio", structural_ratio, length=isp.size)
    for i, value in enumerate(isp):
        require_positive(f"isp[{i}]", float(value))
    for i, value in enumerate(eps):
        require_open_unit(f"structural_ratio[{i}]", float(value))
    with np.errstate(over="ignore"):
        c = isp * G0  # Eq. (13.21), per stage
        limit = float(np.sum(c * np.log(1 / eps)))
    if not math.isfinite(limit):
        raise ValueError(f"isp must give finite exhaust velocities, got {isp.tolist()}")
    return isp, eps, c, limit


def _speed_at(eta, c, eps, in_use):
    """sum_i c_i ln n_i over the stages ``in_use``, n_i from Eq. (13.87) at ``eta``."""
    n = (c[in_use] * eta - 1) / (c[in_use] * eps[in_use] * eta)
    return float(np.sum(c[in_use] * np.log(n)))


def _lagrange_inputs(eta, isp, structural_ratio):
    _, eps, c, _ = _stage_inputs(isp, structural_ratio)
    if isinstance(eta, list | tuple | np.ndarray):
        etas = as_float_array("eta", eta)
    else:
        etas = np.array([require_real("eta", eta)])
    floor = 1 / float(np.min(c))
    if not np.all(etas > floor):
        raise ValueError(f"eta must be > 1/min(c_i) = {floor:.6g} s/m (every c_i eta - 1 > 0), "
                         f"got {eta}")
    return etas[:, None], c, eps, np.ndim(eta) == 0


def lagrange_speed(eta, *, isp, structural_ratio):
    """The left side of Eq. (13.86): the burnout speed a Lagrange multiplier gives.

    With every stage's mass ratio set by Eq. (13.87), n_i = (c_i eta - 1) /
    (c_i eps_i eta), the vehicle reaches sum_i c_i ln n_i. Optimal staging solves
    ``lagrange_speed(eta) = v_bo`` for eta; this function is what that root search
    (and a reader's Newton step) evaluates.

    Parameters
    ----------
    eta : float or array_like
        The Lagrange multiplier [s/m], > 1/min(c_i); an array gives one speed each.
    isp : array_like
        Specific impulse of each stage, stage 1 first [s].
    structural_ratio : array_like
        Structural ratio of each stage, in (0, 1).

    Returns
    -------
    float or numpy.ndarray
        sum_i c_i ln n_i [m/s].

    Examples
    --------
    Example 13.7's multiplier, printed as 0.4668 s/km, gives its 10 km/s:

    >>> speed = lagrange_speed(0.4668e-3, isp=[400, 350, 300], structural_ratio=[0.1, 0.15, 0.2])
    >>> round(speed / 1e3, 2)
    10.0
    """
    etas, c, eps, scalar = _lagrange_inputs(eta, isp, structural_ratio)
    speeds = np.sum(c * np.log((c * etas - 1) / (c * eps * etas)), axis=1)
    return float(speeds[0]) if scalar else speeds


def lagrange_speed_slope(eta, *, isp, structural_ratio):
    """d/d(eta) of :func:`lagrange_speed`: sum_i c_i^2 / (c_i eta - 1) - sum_i c_i / eta.

    Parameters
    ----------
    eta : float or array_like
        The Lagrange multiplier [s/m], > 1/min(c_i).
    isp : array_like
        Specific impulse of each stage [s].
    structural_ratio : array_like
        Structural ratio of each stage, in (0, 1).

    Returns
    -------
    float or numpy.ndarray
        The slope [m/s per s/m], > 0: the speed grows with eta.

    Examples
    --------
    >>> slope = lagrange_speed_slope(0.4668e-3, isp=[400, 350, 300],
    ...                              structural_ratio=[0.1, 0.15, 0.2])
    >>> slope > 0
    True
    """
    etas, c, _, scalar = _lagrange_inputs(eta, isp, structural_ratio)
    slopes = np.sum(c * c / (c * etas - 1), axis=1) - np.sum(c) / etas[:, 0]
    return float(slopes[0]) if scalar else slopes


@dataclass(frozen=True, eq=False)
class BurnoutSpeedRange:
    """The burnout speeds that optimal staging of given stages can reach (Section 13.6).

    Attributes
    ----------
    limit : float
        ``sum_i c_i ln(1/eps_i)`` [m/s]: approached only as the vehicle mass grows
        without bound, so every reachable speed is below it.
    activation_speeds : numpy.ndarray
        For each stage, stage 1 first, the burnout speed above which the optimum
        gives it propellant (below it the stage is idle) [m/s]. The stage with the
        largest c_i (1 - eps_i) starts at 0.
    all_stages_above : float
        The largest activation speed [m/s]: above it every stage carries
        propellant and Eqs. (13.86)-(13.88) hold for all of them.
    """

    limit: float
    activation_speeds: np.ndarray
    all_stages_above: float

    @property
    def first_idle_stage(self):
        """The stage (1-based) that is the last to be given propellant as the speed rises."""
        return int(np.argmax(self.activation_speeds)) + 1


def burnout_speed_range(isp, structural_ratio):
    """The burnout speeds optimal staging can reach with given stages, and where each is used.

    For a multiplier eta, Eq. (13.87) gives stage i a mass ratio above 1 only
    when ``eta > 1 / (c_i (1 - eps_i))``; below that the lightest vehicle leaves
    the stage idle (n_i = 1). The speed reached, ``sum_i c_i ln n_i`` with
    those mass ratios, rises steadily with eta from 0 towards the limit
    ``sum_i c_i ln(1/eps_i)``. Evaluating it at each stage's threshold gives the
    speed from which that stage is worth its propellant.

    Parameters
    ----------
    isp : sequence of float
        Specific impulse of each stage, stage 1 first [s], each > 0.
    structural_ratio : sequence of float
        Structural ratio eps_i of each stage, each in (0, 1) [-].

    Returns
    -------
    BurnoutSpeedRange
        The limit, the speed above which each stage carries propellant and the
        speed above which all of them do [m/s].

    Examples
    --------
    The stages of Example 13.7 (400/350/300 s, eps 0.10/0.15/0.20):

    >>> r = burnout_speed_range([400, 350, 300], [0.10, 0.15, 0.20])
    >>> round(r.limit), round(r.all_stages_above), r.first_idle_stage
    (20286, 7979, 3)
    >>> r.activation_speeds.round().tolist()
    [0.0, 3692.0, 7979.0]
    """
    _, eps, c, limit = _stage_inputs(isp, structural_ratio)
    thresholds = 1 / (c * (1 - eps))
    # at its own threshold a stage has n = 1: only the stages with lower thresholds count
    activation = np.array([_speed_at(eta, c, eps, thresholds < eta) for eta in thresholds])
    return BurnoutSpeedRange(limit=limit, activation_speeds=frozen_array(activation),
                             all_stages_above=float(np.max(activation)))


def optimal_staging(burnout_velocity, *, isp, structural_ratio, payload_mass):
    """Minimum-mass N-stage vehicle for a burnout speed, Eqs. (13.85)-(13.93).

    Solves Eq. (13.86), ``sum_i c_i ln((c_i eta - 1) / (c_i eps_i eta)) = v_bo``,
    for the Lagrange multiplier eta with a bracketed root finder, then takes
    the mass ratios from Eq. (13.87), the step masses from Eq. (13.88) (top of
    the stack down), and the empty and propellant masses from Eqs. (13.89)
    and (13.90).

    In the logarithms of the mass ratios the objective, ln(m0/m_PL) of Eq.
    (13.79), is convex and the speed constraint linear, so the minimum is unique.
    Where Eq. (13.87) would give a stage a mass ratio of 1 or less (a low speed,
    or a poor stage), that stage sits on its bound instead: the true minimum
    leaves it *idle*, with n_i = 1, no propellant and no mass, and optimises the
    others; the stationary condition then holds for the stages in use, with the
    sum in Eq. (13.86) over those only. The result marks the idle stages. Every
    burnout speed below ``sum_i c_i ln(1/eps_i)`` has such an optimum
    (:func:`burnout_speed_range`); the left side of Eq. (13.86) rises with eta,
    so the root is unique.

    Parameters
    ----------
    burnout_velocity : float
        Required burnout speed v_bo [m/s], > 0.
    isp : sequence of float
        Specific impulse of each stage, stage 1 first [s], each > 0.
    structural_ratio : sequence of float
        Structural ratio eps_i of each stage, stage 1 first, each in (0, 1);
        as many entries as ``isp``.
    payload_mass : float
        Payload mass m_PL [kg], > 0.

    Returns
    -------
    OptimalStagingResult
        eta [s/m], mass ratios, per-stage masses [kg], the Eq. (13.93) check
        and which stages are idle.

    Raises
    ------
    InfeasibleDesignError
        If ``burnout_velocity`` is at least ``sum_i c_i ln(1/eps_i)``, which the
        stages approach only as their masses grow without bound, or so close to
        it that the mass overflows a float.

    Examples
    --------
    Example 13.7, 5000 kg to 10 km/s:

    >>> r = optimal_staging(10e3, isp=[400, 350, 300], structural_ratio=[0.10, 0.15, 0.20],
    ...                     payload_mass=5000)
    >>> round(r.eta * 1e3, 4), r.mass_ratios.round(3).tolist()
    (0.4668, [4.541, 2.507, 1.361])
    >>> round(r.total_mass, -2)
    191200.0

    At 6 km/s the lightest vehicle built from these stages leaves the third idle:

    >>> optimal_staging(6e3, isp=[400, 350, 300], structural_ratio=[0.10, 0.15, 0.20],
    ...                 payload_mass=5000).idle.tolist()
    [False, False, True]
    """
    v_bo = require_positive("burnout_velocity", burnout_velocity)
    isp, eps, c, v_max = _stage_inputs(isp, structural_ratio)
    m_pl = require_positive("payload_mass", payload_mass)
    if v_bo >= v_max:
        raise InfeasibleDesignError(
            f"burnout_velocity must be < {v_max:.3f} m/s, the sum of c_i ln(1/eps_i) that these "
            f"stages approach only as their masses grow without bound, got {v_bo}"
        )
    margin = v_max - v_bo  # > 0
    log_eps = np.log(eps)

    def excess_speed(eta):
        # sum_i c_i ln n_i - v_bo with ln n_i = ln(1/eps_i) + max(ln(1 - x_i), ln eps_i),
        # x_i = 1/(c_i eta): the max is the idle bound n_i = 1. log1p keeps it accurate when
        # eta is large (v_bo near v_max).
        x = 1 / (c * eta)
        with np.errstate(divide="ignore", invalid="ignore"):
            log_1mx = np.where(x < 1, np.log1p(-np.minimum(x, 1.0)), -np.inf)
        return margin + float(np.sum(c * np.maximum(log_1mx, log_eps)))

    thresholds = 1 / (c * (1 - eps))  # stage i carries propellant for eta above its threshold
    eta_low = float(np.min(thresholds))  # every stage idle: excess_speed = -v_bo < 0
    # sum c_i ln(1 - x_i) >= -2 sum c_i x_i = -2 N / eta once every x_i <= 1/2 and every stage
    # is in use (eta >= 2 max threshold), so excess_speed(eta_high) >= margin / 2 > 0 here;
    # the loop is only a safeguard.
    eta_high = max(2 * float(np.max(thresholds)), 4 * isp.size / margin)
    while excess_speed(eta_high) <= 0:
        eta_high *= 2

    eta = brentq(excess_speed, eta_low, eta_high, xtol=1e-15 * eta_low, rtol=_RTOL)

    x = 1 / (c * eta)  # = 1 - eps_i n_i for a stage in use, in (0, 1 - eps_i)
    # Eq. (13.88): m_i = (n_i - 1)/(1 - n_i eps_i) * (mass above stage i). The initial mass of
    # stage i over that of stage i+1 is (1 - eps_i) n_i / (1 - eps_i n_i), Eqs. (13.76)-(13.77).
    step_factor = np.maximum((1 - eps - x) / (eps * x), 0.0)  # (n_i - 1)/(1 - n_i eps_i) >= 0
    idle = step_factor == 0.0
    n = np.where(idle, 1.0, (c * eta - 1) / (c * eps * eta))  # Eq. (13.87), or the bound
    above, above_next, step = _stack(step_factor, m_pl)
    empty = eps * step  # Eq. (13.89)
    total = float(above[0])
    second_order = np.where(idle, np.nan, eta * c * (eps * n - 1) ** 2 + 2 * eps * n - 1)
    with np.errstate(divide="ignore"):
        payload_ratios = np.where(idle, np.inf, above_next / np.where(idle, 1.0, step))
    return OptimalStagingResult(
        burnout_velocity=v_bo,
        payload_mass=m_pl,
        isp=frozen_array(isp),
        structural_ratio=frozen_array(eps),
        eta=float(eta),
        mass_ratios=frozen_array(n),
        step_masses=frozen_array(step),
        empty_masses=frozen_array(empty),
        propellant_masses=frozen_array(step - empty),  # Eq. (13.90)
        initial_masses=frozen_array(above),
        payload_ratios=frozen_array(payload_ratios),
        total_mass=total,
        payload_fraction=m_pl / total,
        second_order=frozen_array(second_order),
        idle=_frozen_bools(idle),
    )


def _frozen_bools(values):
    array = np.array(values, dtype=bool)
    array.flags.writeable = False
    return array


@dataclass(frozen=True)
class Stage:
    """One stage of a tandem-stacked vehicle (Fig. 13.5): its masses, its Isp and its engine.

    The masses and the Isp are all that the field-free sizing of Sections 13.5-13.6 asks
    for. A stage that is flown (:func:`rocketlib.simulate_ascent`,
    :func:`rocketlib.staged_sounding_rocket`) needs its engine as well, given either by
    its thrust T or by its propellant mass flow mdot: one of the two, since Eq. (13.20)
    ties them, T = mdot Isp g0 (:meth:`engine` gives both).

    Attributes
    ----------
    propellant_mass : float
        Propellant m_p burned by the stage, > 0 [kg].
    empty_mass : float
        Empty mass m_E, dropped when the stage burns out, > 0 [kg].
    isp : float
        Specific impulse, > 0 [s].
    thrust : float or None, optional
        Constant thrust of the stage, > 0 [N]; None (the default) if not given.
    mdot : float or None, optional
        Constant propellant mass flow rate, > 0 [kg/s]; None (the default) if not given.
        Not together with ``thrust``.

    Examples
    --------
    The first stage of Problem 13.1's sounding rocket, given by its mass flow:

    >>> s = Stage(propellant_mass=450.0, empty_mass=150.0, isp=230.0, mdot=30.0)
    >>> s.loaded_mass, round(s.engine()[0])
    (600.0, 67689)
    """

    propellant_mass: float
    empty_mass: float
    isp: float
    thrust: float | None = None
    mdot: float | None = None

    def __post_init__(self):
        for name in ("propellant_mass", "empty_mass", "isp"):
            object.__setattr__(self, name, require_positive(name, getattr(self, name)))
        for name in ("thrust", "mdot"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, require_positive(name, getattr(self, name)))
        if self.thrust is not None and self.mdot is not None:
            raise ValueError(
                f"thrust and mdot must not both be given (Eq. 13.20 ties them: T = mdot Isp "
                f"g0), got thrust={self.thrust} and mdot={self.mdot}"
            )

    @property
    def loaded_mass(self) -> float:
        """Propellant plus empty mass of the stage [kg]."""
        return self.propellant_mass + self.empty_mass

    def engine(self) -> tuple[float, float] | None:
        """(thrust [N], mass flow [kg/s]): the one given and the other by Eq. (13.20).

        None for a stage given by its masses alone.
        """
        c = exhaust_velocity(self.isp)
        if self.thrust is not None:
            return self.thrust, self.thrust / c
        if self.mdot is not None:
            return self.mdot * c, self.mdot
        return None


def checked_stages(stages, *, flown=False) -> tuple[Stage, ...]:
    """``stages`` as a tuple, checked: a non-empty list or tuple of :class:`Stage`.

    With ``flown`` every stage must have its engine (a thrust or a mass flow).
    """
    if isinstance(stages, Stage) or not isinstance(stages, list | tuple) or not stages:
        raise ValueError(f"stages must be a non-empty sequence of Stage, got {stages!r}")
    for i, stage in enumerate(stages):
        if not isinstance(stage, Stage):
            raise ValueError(f"stages[{i}] must be a Stage, got {stage!r}")
        if flown and stage.engine() is None:
            raise ValueError(f"stages[{i}].thrust must be given (> 0 N), or its mdot "
                             f"(> 0 kg/s), to fly the stage; got neither")
    return tuple(stages)


def checked_coasts(coast_times, count) -> tuple[float, ...]:
    """The coasts between ``count + 1`` stages, each >= 0 [s]; None means none (all zero)."""
    if coast_times is None:
        return (0.0,) * count
    vector = isinstance(coast_times, np.ndarray) and coast_times.ndim == 1
    if not (vector or isinstance(coast_times, list | tuple)):
        raise ValueError(f"coast_times must be a sequence of durations [s], got {coast_times!r}")
    if len(coast_times) != count:
        raise ValueError(
            f"coast_times must have {count} {'entry' if count == 1 else 'entries'} (one between "
            f"each pair of consecutive stages), got {len(coast_times)}: {coast_times!r}"
        )
    return tuple(require_nonnegative(f"coast_times[{i}]", t) for i, t in enumerate(coast_times))


def _stage_delta_vs(stages, m_pl):
    """c_i ln(m0)_i / mf)_i) per stage, stage 1 first, Eq. (13.28) for each."""
    gains, above = [], m_pl
    for stage in reversed(stages):
        burnout = above + stage.empty_mass
        gains.append(exhaust_velocity(stage.isp) * math.log1p(stage.propellant_mass / burnout))
        above = burnout + stage.propellant_mass
    return gains[::-1]


def _staged_delta_v(stages, m_pl):
    """Their sum, Eq. (13.80)."""
    return math.fsum(_stage_delta_vs(stages, m_pl))


def staged_delta_v(stages, payload_mass):
    """Field-free speed gain of a tandem vehicle with given stages, Eqs. (13.28) and (13.80).

    Stage 1 burns with the whole vehicle and drops its empty mass at burnout;
    then stage 2 burns, and so on. Each stage adds the rocket-equation speed
    ``c_i ln(m0)_i / mf)_i)``, where ``m0)_i`` is the stage with everything above
    it and ``mf)_i = m0)_i - m_p)_i``; the sum is the burnout speed of the
    payload, Eq. (13.80) for any number of stages (no drag or gravity loss).

    Parameters
    ----------
    stages : sequence of Stage
        The stages in firing order, stage 1 (bottom) first; at least one.
    payload_mass : float
        Mass carried above the last stage, >= 0 [kg].

    Returns
    -------
    float
        The total velocity increment [m/s].

    Examples
    --------
    Example 13.4(b)'s two stages with their printed masses:

    >>> stages = [Stage(propellant_mass=131_990, empty_mass=23_292, isp=350),
    ...           Stage(propellant_mass=29_513, empty_mass=5208, isp=350)]
    >>> round(staged_delta_v(stages, 10_000))
    7407
    """
    stages = checked_stages(stages)
    m_pl = require_nonnegative("payload_mass", payload_mass)
    return _staged_delta_v(stages, m_pl)


def stage_delta_vs(stages, payload_mass):
    """The speed each stage of a tandem vehicle adds, Eq. (13.28) per stage.

    The terms of :func:`staged_delta_v`, whose sum they are (Eq. 13.80).

    Parameters
    ----------
    stages : sequence of Stage
        The stages in firing order, stage 1 (bottom) first; at least one.
    payload_mass : float
        Mass carried above the last stage, >= 0 [kg].

    Returns
    -------
    numpy.ndarray
        Velocity increment of each stage, stage 1 first [m/s].
    """
    stages = checked_stages(stages)
    m_pl = require_nonnegative("payload_mass", payload_mass)
    return frozen_array(_stage_delta_vs(stages, m_pl))


def payload_for_delta_v(delta_v, stages):
    """The payload mass with which given stages reach a required delta-v, Eq. (13.80) solved.

    :func:`staged_delta_v` falls steadily as the payload grows (every stage's
    mass ratio falls) and tends to zero; the payload that makes it equal to
    ``delta_v`` is found with a bracketed root finder (Brent's method).

    Parameters
    ----------
    delta_v : float
        Required field-free velocity increment, > 0 [m/s] (for a launch, the
        orbit speed plus losses less the earth's rotation: see
        :func:`rocketlib.orbits.launch_delta_v`).
    stages : sequence of Stage
        The stages in firing order, stage 1 (bottom) first; at least one.

    Returns
    -------
    float
        The payload mass m_PL [kg], > 0.

    Raises
    ------
    InfeasibleDesignError
        If even with no payload the stages give no more than ``delta_v``
        (the message gives that zero-payload delta-v).

    Examples
    --------
    Problem 13.2's launcher, for the delta-v of :func:`rocketlib.launch_delta_v`:

    >>> from rocketlib import launch_delta_v
    >>> from rocketlib.examples import PROBLEM_13_2
    >>> dv = launch_delta_v(**PROBLEM_13_2.launch_delta_v_inputs())
    >>> round(payload_for_delta_v(dv, PROBLEM_13_2.stages), -1)
    110770.0
    """
    dv = require_positive("delta_v", delta_v)
    stages = checked_stages(stages)
    dv_max = _staged_delta_v(stages, 0.0)
    if dv_max <= dv:
        raise InfeasibleDesignError(
            f"delta_v must be < {dv_max:.3f} m/s, what these stages give with no payload "
            f"at all, got {dv}"
        )
    # dv(m) < sum_i c_i m_p)_i / m for payload m, so dv(high) < dv once high exceeds that bound.
    high = sum(exhaust_velocity(s.isp) * s.propellant_mass for s in stages) / dv

    return brentq(lambda m: _staged_delta_v(stages, m) - dv, 0.0, high, xtol=1e-9, rtol=_RTOL)
