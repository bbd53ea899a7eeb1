"""The chapter's reference vehicles and data sets, each defined once, in SI units.

Every object below is a frozen dataclass holding the inputs of one worked
example or problem of Chapter 13 (kg, N, s, m, m/s; angles in degrees only
where a name ends in ``_deg``), with:

* a method that returns those inputs as keyword arguments of the rocketlib
  function the example uses, e.g. ``simulate_gravity_turn(**EXAMPLE_13_3.gravity_turn_inputs())``;
* ``printed``: the answers as the chapter prints them, a read-only mapping from a
  name with its unit (``"burnout speed [km/s]"``) to a :class:`Printed` value that
  keeps the printed text, and so its precision.

Besides the numbered examples and problems, the cases the text works out in passing
(the turning rate of Section 13.2, the single stage to orbit of Section 13.5, the
percentages it quotes after Examples 13.4 and 13.5) and the typical values it quotes
(:data:`TYPICAL_VALUES`) are here too, with what it prints for them.

Notebooks, exercises, figures, tests and benchmarks take their data from here;
nothing else types a vehicle in, nor a printed value: a page that sets its result
beside the chapter's takes the chapter's from ``printed``.

Examples
--------
>>> from rocketlib.examples import EXAMPLE_13_2
>>> EXAMPLE_13_2.m0, EXAMPLE_13_2.mass_ratio
(68000.0, 7.0)
>>> EXAMPLE_13_2.printed["burnout speed [km/s]"].value
5.102
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from rocketlib.constants import G0
from rocketlib.staging import Stage

__all__ = [
    "EXAMPLE_13_2",
    "EXAMPLE_13_3",
    "EXAMPLE_13_3_PROGRAM",
    "EXAMPLE_13_4",
    "EXAMPLE_13_5",
    "EXAMPLE_13_6",
    "EXAMPLE_13_7",
    "KOUROU",
    "PROBLEM_13_1",
    "PROBLEM_13_2",
    "PROBLEM_13_2_ENGINES",
    "PROBLEM_13_3",
    "PROBLEM_13_4",
    "PROBLEM_13_5",
    "PROBLEM_13_6",
    "SECTION_13_2_TURNING_RATE",
    "SECTION_13_5_SINGLE_STAGE_TO_ORBIT",
    "TO_ORBIT_VEHICLE",
    "TYPICAL_VALUES",
    "ConstrainedExtremumProblem",
    "FlightChoices",
    "FlightState",
    "GravityTurnVehicle",
    "LaunchSite",
    "LaunchVehicle",
    "LineConstrainedExtremum",
    "OptimalStagingData",
    "Printed",
    "QuotedValues",
    "RestrictedStagingData",
    "RoundTripData",
    "SimilarStagesVehicle",
    "SingleStageRatios",
    "SingleStageRocket",
    "StagedSoundingData",
]


@dataclass(frozen=True)
class Printed:
    """A number as the chapter prints it.

    Attributes
    ----------
    text : str
        The printed digits, thousands separators allowed, e.g. ``"131,990"``.
    last_digit : float or None
        The size of one unit of the last printed digit where the decimals do not
        show it (10 for ``"131,990"``, 100 for ``"165,700"`` printed to four
        significant figures); None to read it from the decimals.

    Examples
    --------
    >>> p = Printed("131,990", last_digit=10)
    >>> p.value, p.resolution
    (131990.0, 10)
    >>> Printed("5.737").resolution
    0.001
    """

    text: str
    last_digit: float | None = None

    def __post_init__(self):
        if not isinstance(self.text, str):
            raise ValueError(f"text must be the printed digits as a str, got {self.text!r}")
        float(self.text.replace(",", ""))  # a ValueError for anything but a number

    @property
    def value(self) -> float:
        """The printed number as a float (in the unit named by its key)."""
        return float(self.text.replace(",", ""))

    @property
    def resolution(self) -> float:
        """One unit of the last printed digit; half of it is the printed precision."""
        if self.last_digit is not None:
            return self.last_digit
        return 10.0 ** -len(self.text.partition(".")[2])

    def agrees(self, value: float, *, halves: float = 1) -> bool:
        """Whether ``value`` shows as this number: within half a unit of its last digit.

        The one judgement of ours against the chapter's printed digits, for the book's
        tables and the tests alike. A value exactly half-way rounds either way, so it
        agrees.

        Parameters
        ----------
        value : float
            Our value, in the unit named by the printed number's key.
        halves : float
            How many half-units of the last digit are allowed: 2 where the chapter
            itself rounds in a way of its own (truncates, or rounds an intermediate).

        Examples
        --------
        >>> Printed("5.737").agrees(5.7374), Printed("5.737").agrees(5.7376)
        (True, False)
        >>> Printed("7.928").agrees(7.92850, halves=2)
        True
        """
        return abs(value - self.value) <= halves * 0.5 * self.resolution * (1 + 1e-9)

    def __str__(self) -> str:
        return self.text

    def __float__(self) -> float:
        return self.value


def _printed(**entries):
    """Read-only mapping name -> Printed from ``text`` or ``(text, last_digit)`` values."""
    out = {}
    for key, value in entries.items():
        out[key] = Printed(*value) if isinstance(value, tuple) else Printed(value)
    return MappingProxyType(out)


# ---------------------------------------------------------------------------------------------
# Typical values the text quotes; Section 13.2's turning rate
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class QuotedValues:
    """Numbers the chapter quotes in its running text, not worked out from data.

    Attributes
    ----------
    printed : Mapping[str, Printed]
        Each value as printed, the unit in its key.
    """

    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)


TYPICAL_VALUES = QuotedValues(printed=_printed(**{
    "solid propellant Isp, low [s]": "200",
    "solid propellant Isp, high [s]": "300",
    "liquid propellant Isp, low [s]": "250",
    "liquid propellant Isp, high [s]": "450",
    "ion propulsion Isp, above [s]": ("10,000", 1),
    "liftoff thrust-to-weight, low": "1.3",
    "liftoff thrust-to-weight, high": "2",
}))
"""Typical values quoted in the text of Sections 13.3 and 13.4.

The specific impulse of chemical rockets: 200-300 s with solid propellants,
250-450 s with liquid ones; above 10^4 s for ion propulsion (Section 13.3). The
thrust-to-weight ratio of a launch vehicle at liftoff: 1.3 to 2 (Section 13.4).
"""

ION_THRUSTER_MASS_FLOW = 5e-6
"""An electric thruster's propellant flow [kg/s]: ours, not the chapter's.

The chapter quotes only the specific impulse of ion propulsion (above 10,000 s). A flow of
5 mg/s is of the order of today's largest gridded ion thrusters (tens of kilowatts); with
that Isp it gives about half a newton. The book's summary page uses it to set an ion
engine's thrust beside a chemical stage's.
"""


@dataclass(frozen=True)
class FlightState:
    """One instant of a flight: speed, flight-path angle and altitude (Section 13.2).

    Attributes
    ----------
    speed : float
        Speed v [m/s].
    gamma_deg : float
        Flight-path angle gamma above the local horizontal [deg].
    altitude : float
        Altitude h [m].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    speed: float
    gamma_deg: float
    altitude: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def flight_path_angle_rate_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.flight_path_angle_rate`.

        Examples
        --------
        >>> from rocketlib import flight_path_angle_rate
        >>> s = SECTION_13_2_TURNING_RATE
        >>> round(flight_path_angle_rate(**s.flight_path_angle_rate_inputs()), 2)
        -0.44
        >>> s.printed["turning rate [deg/s]"].value
        -0.44
        """
        return {"speed": self.speed, "gamma_deg": self.gamma_deg, "altitude": self.altitude}


SECTION_13_2_TURNING_RATE = FlightState(
    speed=110.0,
    gamma_deg=85.0,
    altitude=2e3,
    printed=_printed(**{"turning rate [deg/s]": "-0.44"}),
)
"""Section 13.2's turning rate after pitchover: gamma = 85 deg, v = 110 m/s (250 mph),
h = 2 km, for which Eq. (13.7) gives dgamma/dt = -0.44 deg/s."""


# ---------------------------------------------------------------------------------------------
# Single-stage vehicles: Examples 13.2 and 13.3
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SingleStageRocket:
    """A single-stage rocket given by its liftoff mass, mass ratio, Isp and thrust.

    Attributes
    ----------
    m0 : float
        Liftoff mass [kg].
    mass_ratio : float
        n = m0 / mf, Eq. (13.24) [-].
    isp : float
        Specific impulse [s].
    thrust : float
        Constant thrust [N].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    m0: float
    mass_ratio: float
    isp: float
    thrust: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    @property
    def mf(self) -> float:
        """Burnout mass m0 / n [kg], Eq. (13.24)."""
        return self.m0 / self.mass_ratio

    @property
    def mdot(self) -> float:
        """Propellant mass flow rate T / (Isp g0) [kg/s], Eq. (13.20)."""
        return self.thrust / (self.isp * G0)

    @property
    def thrust_to_weight(self) -> float:
        """Liftoff thrust-to-weight ratio T / (m0 g0) [-]."""
        return self.thrust / (self.m0 * G0)

    def sounding_rocket_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.sounding_rocket`: m0, mf, mdot, isp."""
        return {"m0": self.m0, "mf": self.mf, "mdot": self.mdot, "isp": self.isp}

    def as_stage(self) -> Stage:
        """The rocket as one :class:`rocketlib.Stage`, for :func:`rocketlib.simulate_ascent`.

        Its propellant is m0 (1 - 1/n), its empty mass the burnout mass m0/n, with the
        rocket's Isp and thrust; flown with no payload it is the rocket itself.

        Examples
        --------
        >>> s = EXAMPLE_13_3.as_stage()
        >>> round(s.propellant_mass), round(s.empty_mass), s.thrust
        (58286, 9714, 933913.0)
        """
        return Stage(propellant_mass=self.m0 * (1 - 1 / self.mass_ratio), empty_mass=self.mf,
                     isp=self.isp, thrust=self.thrust)


@dataclass(frozen=True)
class GravityTurnVehicle(SingleStageRocket):
    """A single-stage rocket flown on a gravity turn (Example 13.3).

    Attributes
    ----------
    m0, mass_ratio, isp, thrust, printed
        As in :class:`SingleStageRocket` [kg, -, s, N].
    diameter : float
        Vehicle diameter [m]; the frontal area is pi d^2 / 4.
    drag_coefficient : float
        Constant C_D [-].
    pitchover_altitude : float
        Altitude h_p at which the turn begins [m].
    pitchover_angle_deg : float
        Flight-path angle gamma_0 set at pitchover [deg].
    """

    diameter: float = 5.0
    drag_coefficient: float = 0.5
    pitchover_altitude: float = 130.0
    pitchover_angle_deg: float = 89.85

    def vehicle_inputs(self, **overrides) -> dict:
        """The vehicle as keyword arguments of :func:`rocketlib.simulate_gravity_turn`.

        m0, thrust, isp, mass_ratio, diameter, drag_coefficient: everything but
        the pitchover (for :func:`rocketlib.pitchover_angle_for`, which solves for
        it), with any ``overrides`` (e.g. ``drag_coefficient=0.0``) applied.
        """
        inputs = {"m0": self.m0, "thrust": self.thrust, "isp": self.isp,
                  "mass_ratio": self.mass_ratio, "diameter": self.diameter,
                  "drag_coefficient": self.drag_coefficient}
        inputs.update(overrides)
        return inputs

    def gravity_turn_inputs(self, **overrides) -> dict:
        """All keyword arguments of :func:`rocketlib.simulate_gravity_turn` for this ascent.

        Parameters
        ----------
        **overrides
            Values to use instead of the example's, e.g. ``pitchover_angle_deg=89.8``
            or ``integrator="rkf45"``.

        Returns
        -------
        dict
            The vehicle (:meth:`vehicle_inputs`), the pitchover and the overrides.
        """
        inputs = self.vehicle_inputs()
        inputs.update(pitchover_altitude=self.pitchover_altitude,
                      pitchover_angle_deg=self.pitchover_angle_deg)
        inputs.update(overrides)
        return inputs

    def figure_inputs(self) -> dict:
        """The vehicle as the figures take it: the thrust as ``thrust_to_weight``."""
        inputs = self.gravity_turn_inputs()
        inputs["thrust_to_weight"] = inputs.pop("thrust") / (self.m0 * G0)
        return inputs


EXAMPLE_13_2 = SingleStageRocket(
    m0=68_000.0,
    mass_ratio=7.0,
    isp=390.0,
    thrust=933.91e3,
    printed=_printed(**{
        "burnout mass [kg]": "9714.3",
        "mass flow rate [kg/s]": "244.10",
        "exhaust velocity [m/s]": "3825.9",
        "burnout time [s]": "238.8",
        "burnout altitude [km]": "337.6",
        "burnout speed [km/s]": "5.102",
        "max altitude [km]": "1664.6",
    }),
)
"""Example 13.2: a single-stage rocket flown straight up, drag-free, with g = g0.

Liftoff mass 68,000 kg, mass ratio 7, Isp 390 s, thrust 933.91 kN. Use with
:func:`rocketlib.sounding_rocket` (``**EXAMPLE_13_2.sounding_rocket_inputs()``).
``printed`` holds Eqs. (b), (c), (e) of the example and its four boxed answers.
"""

EXAMPLE_13_3 = GravityTurnVehicle(
    m0=68_000.0,
    mass_ratio=7.0,
    isp=390.0,
    thrust=933.913e3,
    diameter=5.0,
    drag_coefficient=0.5,
    pitchover_altitude=130.0,
    pitchover_angle_deg=89.85,
    printed=_printed(**{
        "burn time [s]": "238.776",
        "max q [atm]": "0.156",
        "time of max q [min]": "1.110",
        "speed at max q [km/s]": "0.302",
        "altitude at max q [km]": "9.424",
        "Mach number at max q": "0.999",
        "burnout speed [km/s]": "5.737",
        "burnout flight-path angle [deg]": "9.154",
        "burnout altitude [km]": "110.324",
        "burnout downrange [km]": "318.364",
        "drag loss [km/s]": "0.298",
        "gravity loss [km/s]": "1.410",
        "max q [kPa]": "15.8",
        "time of max q [s]": "66.6",
        "burn time in the statement [s]": "260",
    }),
)
"""Example 13.3: the rocket of Example 13.2 on a gravity turn, as the text states it.

Diameter 5 m, C_D = 0.5, pitchover at 130 m to gamma_0 = 89.85 deg; the text of
this example gives the thrust as 933.913 kN (Example 13.2 prints 933.91 kN for
the same engine: :data:`EXAMPLE_13_2` keeps that). ``printed`` holds the twelve
lines of the example's program output, keyed like
:meth:`rocketlib.GravityTurnResult.in_chapter_units`, and the max-q figures
quoted with Fig. 13.3 (15.8 kPa at 66.6 s), and the burnout time the example's
statement gives, 260 s, which Eq. (13.25) does not give for these data (the
program's own output prints 238.776 s).
"""

_M0_PROGRAM = 149_912 * 0.4536  # 149,912 lb in kg: 68,000.08 kg

EXAMPLE_13_3_PROGRAM = GravityTurnVehicle(
    m0=_M0_PROGRAM,
    mass_ratio=7.0,
    isp=390.0,
    thrust=1.4 * _M0_PROGRAM * G0,
    diameter=196.85 * 0.0254,  # 196.85 in: 4.99999 m
    drag_coefficient=0.5,
    pitchover_altitude=130.0,
    pitchover_angle_deg=89.85,
    printed=EXAMPLE_13_3.printed,
)
"""Example 13.3's vehicle as the chapter's program (Appendix D.53) had it.

The program worked in imperial units: m0 = 149,912 lb = 68,000.08 kg, d = 196.85 in
= 4.99999 m, and the thrust T = 1.4 m0 g0 (933.913 kN). With these inputs and the
chapter's rkf45 our ascent reproduces every printed line of the example to its
last digit; with the text's rounded inputs (:data:`EXAMPLE_13_3`) it lands within
a few units of it. ``printed`` is the same as :data:`EXAMPLE_13_3`'s.
"""


# ---------------------------------------------------------------------------------------------
# Restricted staging: Examples 13.4 and 13.5, Problem 13.4
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RestrictedStagingData:
    """Similar stages given by their common ratios (Section 13.5).

    Attributes
    ----------
    stage_counts : tuple of int
        The numbers of stages the example works out.
    isp : float
        Common specific impulse [s].
    structural_ratio : float
        Common structural ratio eps [-].
    payload_fraction : float
        Overall payload fraction pi_PL = m_PL / m0 [-].
    payload_mass : float
        Payload mass m_PL [kg].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    stage_counts: tuple[int, ...]
    isp: float
    structural_ratio: float
    payload_fraction: float
    payload_mass: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def restricted_staging_inputs(self, n_stages=None) -> dict:
        """Keyword arguments of :func:`rocketlib.restricted_staging`.

        Parameters
        ----------
        n_stages : int, optional
            One of :attr:`stage_counts`; default the last (the example's own case).
        """
        if n_stages is None:
            n_stages = self.stage_counts[-1]
        if n_stages not in self.stage_counts:
            raise ValueError(f"n_stages must be one of {self.stage_counts}, got {n_stages!r}")
        return {"n_stages": n_stages, "isp": self.isp, "structural_ratio": self.structural_ratio,
                "payload_fraction": self.payload_fraction, "payload_mass": self.payload_mass}

    def limit_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.burnout_velocity_limit`, Eq. (13.61)."""
        return {"isp": self.isp, "structural_ratio": self.structural_ratio,
                "payload_fraction": self.payload_fraction}


EXAMPLE_13_4 = RestrictedStagingData(
    stage_counts=(1, 2),
    isp=350.0,
    structural_ratio=0.15,
    payload_fraction=0.05,
    payload_mass=10_000.0,
    printed=_printed(**{
        "1-stage burnout speed [km/s]": "5.657",
        "1-stage total mass [kg]": ("200,000", 1),
        "1-stage empty mass [kg]": ("28,500", 1),
        "1-stage propellant mass [kg]": ("161,500", 1),
        "2-stage burnout speed [km/s]": "7.407",
        "2-stage empty mass 1 [kg]": ("23,292", 1),
        "2-stage empty mass 2 [kg]": ("5208", 1),
        "2-stage propellant mass 1 [kg]": ("131,990", 10),
        "2-stage propellant mass 2 [kg]": ("29,513", 1),
        "2-stage second stage share of total mass [%]": "22.4",
        "2-stage gain in burnout speed over 1 stage [%]": "31",
    }),
)
"""Example 13.4: one and two similar stages (Isp 350 s, eps 0.15, pi_PL 0.05, m_PL 10 t).

``restricted_staging_inputs(1)`` is the single stage (a), ``restricted_staging_inputs(2)``
the two-stage vehicle (b). ``printed`` holds the boxed answers, the 22.4 %
share of the second stage with its payload in the total mass, and the 31 % by which
the text after the example says two stages beat one.
"""

EXAMPLE_13_5 = RestrictedStagingData(
    stage_counts=(3,),
    isp=EXAMPLE_13_4.isp,
    structural_ratio=EXAMPLE_13_4.structural_ratio,
    payload_fraction=EXAMPLE_13_4.payload_fraction,
    payload_mass=EXAMPLE_13_4.payload_mass,
    printed=_printed(**{
        "burnout speed [km/s]": "7.928",
        "empty mass 1 [kg]": ("18,948", 1),
        "empty mass 2 [kg]": ("6980", 1),
        "empty mass 3 [kg]": ("2572", 1),
        "propellant mass 1 [kg]": ("107,370", 10),
        "propellant mass 2 [kg]": ("39,556", 1),
        "propellant mass 3 [kg]": ("14,573", 1),
        "limit burnout speed [km/s]": "8.743",
        "gain in burnout speed over 2 stages [%]": "7",
        "limit over 3 stages [%]": "10",
    }),
)
"""Example 13.5: Example 13.4's data with three similar stages.

``printed`` also holds the 7 % by which the text after the example says three stages
beat two, and the limit of Eq. (13.61) for the same data, 8.743 km/s, which the
chapter works out after Eq. (13.61) (``limit_inputs()``), 10 % above three stages.
"""


@dataclass(frozen=True)
class SingleStageRatios:
    """One stage given by its ratios, to be weighed against orbital speed (Section 13.5).

    Attributes
    ----------
    structural_ratio : float
        eps = m_E / (m_E + m_p), Eq. (13.34) [-].
    payload_ratio : float
        lambda = m_PL / (m_E + m_p), Eq. (13.33) [-].
    isp : float
        A specific impulse to try it with [s].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    structural_ratio: float
    payload_ratio: float
    isp: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)


SECTION_13_5_SINGLE_STAGE_TO_ORBIT = SingleStageRatios(
    structural_ratio=0.1,
    payload_ratio=0.05,
    isp=300.0,
    printed=_printed(**{
        "v_bo / (Isp g0)": "1.94",
        "v_bo / Isp [km/s per s]": "0.019",
        "burnout speed [km/s]": "5.7",
        "circular speed at the surface [km/s]": "7.905",
        "minimum Isp [s]": "416",
    }),
)
"""Section 13.5, after Eq. (13.39): can one stage reach orbit?

eps = 0.1 (the floor the text puts on the structural ratio), lambda = 0.05 and a
typical chemical Isp of 300 s. The text prints v_bo = 1.94 Isp g0 = 0.019 Isp
(km/s), 5.7 km/s at 300 s, the circular speed 7.905 km/s at the earth's surface,
and 416 s as the least Isp that reaches it.
"""


@dataclass(frozen=True)
class SimilarStagesVehicle:
    """Similar stages given by the vehicle's total masses (Problem 13.4).

    Attributes
    ----------
    n_stages : int
        Number of stages N.
    isp : float
        Common specific impulse [s].
    total_mass : float
        Liftoff mass m0 [kg].
    empty_mass : float
        Empty mass of all stages together [kg].
    payload_mass : float
        Payload mass m_PL [kg].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    n_stages: int
    isp: float
    total_mass: float
    empty_mass: float
    payload_mass: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    @property
    def structural_ratio(self) -> float:
        """Common eps = empty / (total - payload), Eq. (13.34) for the whole vehicle [-]."""
        return self.empty_mass / (self.total_mass - self.payload_mass)

    @property
    def payload_fraction(self) -> float:
        """pi_PL = m_PL / m0, Eq. (13.40) [-]."""
        return self.payload_mass / self.total_mass

    def restricted_staging_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.restricted_staging`."""
        return {"n_stages": self.n_stages, "isp": self.isp,
                "structural_ratio": self.structural_ratio,
                "payload_fraction": self.payload_fraction, "payload_mass": self.payload_mass}


PROBLEM_13_4 = SimilarStagesVehicle(
    n_stages=3,
    isp=310.0,
    total_mass=150_000.0,
    empty_mass=20_000.0,
    payload_mass=10_000.0,
    printed=_printed(**{"mass ratio": "2.04", "delta-v [km/s]": "6.50"}),
)
"""Problem 13.4: three similar stages, Isp 310 s, 150 t in all of which 20 t is empty
mass, and a 10 t payload. The stage masses it asks for have no printed answer."""


# ---------------------------------------------------------------------------------------------
# Lagrange multipliers: Example 13.6
# ---------------------------------------------------------------------------------------------


def _example_13_6_z(x, y):
    """z = -x^2 - y^2, the function of Example 13.6."""
    return -(x**2) - y**2


@dataclass(frozen=True)
class LineConstrainedExtremum:
    """A function to make stationary along a straight line (Section 13.6.1).

    Attributes
    ----------
    function : callable
        f(x, y), taking and returning numpy arrays.
    slope, intercept : float
        The line y = slope x + intercept.
    printed : Mapping[str, Printed]
        The chapter's printed answers.
    """

    function: Callable
    slope: float
    intercept: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)


EXAMPLE_13_6 = LineConstrainedExtremum(
    function=_example_13_6_z,
    slope=2.0,
    intercept=3.0,
    printed=_printed(**{"eta": "1.2", "x": "-1.2", "y": "0.6", "z": "-1.8"}),
)
"""Example 13.6: the extremum of z = -x^2 - y^2 on the line y = 2x + 3.

The chapter finds eta = 1.2 and the point x = -1.2, y = 0.6, where z = -1.8, a
maximum."""


# ---------------------------------------------------------------------------------------------
# Optimal staging: Example 13.7, Problem 13.6
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class OptimalStagingData:
    """Stages to be sized for the lightest vehicle (Section 13.6).

    Attributes
    ----------
    burnout_velocity : float
        Required burnout speed [m/s].
    isp : tuple of float
        Specific impulse of each stage, stage 1 first [s].
    structural_ratio : tuple of float
        Structural ratio of each stage, stage 1 first [-].
    payload_mass : float
        Payload mass m_PL [kg].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    burnout_velocity: float
    isp: tuple[float, ...]
    structural_ratio: tuple[float, ...]
    payload_mass: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def optimal_staging_inputs(self, **overrides) -> dict:
        """Keyword arguments of :func:`rocketlib.optimal_staging` (``burnout_velocity`` first).

        Parameters
        ----------
        **overrides
            Values to use instead of the example's, e.g. ``burnout_velocity=12e3``.
        """
        inputs = {"burnout_velocity": self.burnout_velocity, "isp": self.isp,
                  "structural_ratio": self.structural_ratio, "payload_mass": self.payload_mass}
        inputs.update(overrides)
        return inputs


EXAMPLE_13_7 = OptimalStagingData(
    burnout_velocity=10e3,
    isp=(400.0, 350.0, 300.0),
    structural_ratio=(0.10, 0.15, 0.20),
    payload_mass=5000.0,
    printed=_printed(**{
        "exhaust velocity 1 [km/s]": "3.924",
        "exhaust velocity 2 [km/s]": "3.434",
        "exhaust velocity 3 [km/s]": "2.943",
        "eta [s/km]": "0.4668",
        "mass ratio 1": "4.541",
        "mass ratio 2": "2.507",
        "mass ratio 3": "1.361",
        "step mass 1 [kg]": ("165,700", 100),
        "step mass 2 [kg]": ("18,070", 10),
        "step mass 3 [kg]": ("2477", 1),
        "total mass [kg]": ("191,200", 100),
        "empty mass 1 [kg]": ("16,570", 10),
        "empty mass 2 [kg]": ("2710", 1),
        "empty mass 3 [kg]": "495.4",
        "propellant mass 1 [kg]": ("149,100", 100),
        "propellant mass 2 [kg]": ("15,360", 10),
        "propellant mass 3 [kg]": ("1982", 1),
        "payload ratio 1": "0.1542",
        "payload ratio 2": "0.4139",
        "payload ratio 3": "2.018",
        "payload fraction": "0.0262",
        "second-order check 1": "0.4541",
        "second-order check 2": "0.3761",
        "second-order check 3": "0.2721",
    }),
)
"""Example 13.7: the lightest three-stage vehicle for 5000 kg at 10 km/s.

Stages 400/350/300 s with structural ratios 0.10/0.15/0.20. ``printed`` holds
every number of the worked solution: the exhaust velocities, eta (in s/km, as
printed), the mass ratios, step, empty and propellant masses (four significant
figures), payload ratios, payload fraction and the Eq. (13.93) checks.
"""

PROBLEM_13_6 = OptimalStagingData(
    burnout_velocity=6.2e3,
    isp=(300.0, 235.0),
    structural_ratio=(0.2, 0.3),
    payload_mass=10.0,
    printed=_printed(**{"total mass [kg]": ("1125", 1)}),
)
"""Problem 13.6: the lightest two-stage vehicle for a 10 kg payload at 6.2 km/s
(stages 300 s / 0.2 and 235 s / 0.3)."""


# ---------------------------------------------------------------------------------------------
# Problems 13.1-13.3 and 13.5
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StagedSoundingData:
    """A staged sounding rocket with coasts between its burns.

    Attributes
    ----------
    stages : tuple of Stage
        The stages in firing order, stage 1 first, each given by its mass flow.
    payload_mass : float
        Payload above the last stage [kg].
    coast_times : tuple of float
        Delay between each burnout and the next ignition [s].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    stages: tuple[Stage, ...]
    payload_mass: float
    coast_times: tuple[float, ...]
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def staged_sounding_rocket_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.staged_sounding_rocket`."""
        return {"stages": self.stages, "payload_mass": self.payload_mass,
                "coast_times": self.coast_times}


PROBLEM_13_1 = StagedSoundingData(
    stages=(
        Stage(propellant_mass=450.0, empty_mass=150.0, isp=230.0, mdot=30.0),
        Stage(propellant_mass=100.0, empty_mass=50.0, isp=240.0, mdot=5.0),
    ),
    payload_mass=100.0,
    coast_times=(3.0,),
    printed=_printed(**{"max altitude for the chapter's own data [km]": "322"}),
)
"""The course's own Problem 13.1: a two-stage solid sounding rocket, our data.

Our copy of the chapter lacks the data table of its Problem 13.1 (only the 3 s
coast and the answer, 322 km, survive), so the course poses a problem of the same
kind with its own stages: 450 + 150 kg at 230 s and 30 kg/s, then 100 + 50 kg at
240 s and 5 kg/s, a 100 kg payload and the 3 s coast. ``printed`` keeps the
chapter's answer for the record; it belongs to the missing data, so no answer here
is checked against it.
"""


@dataclass(frozen=True)
class LaunchVehicle:
    """Stages of given masses launched due east into a circular orbit (Problem 13.2).

    Attributes
    ----------
    stages : tuple of Stage
        The stages in firing order, stage 1 first.
    orbit_altitude : float
        Altitude of the circular target orbit [m].
    latitude_deg : float
        Latitude of the launch site [deg].
    losses : float
        Total drag and gravity loss [m/s].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    stages: tuple[Stage, ...]
    orbit_altitude: float
    latitude_deg: float
    losses: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def launch_delta_v_inputs(self, **overrides) -> dict:
        """Keyword arguments of :func:`rocketlib.launch_delta_v` (e.g. ``latitude_deg=5.2``)."""
        inputs = {"orbit_altitude": self.orbit_altitude, "latitude_deg": self.latitude_deg,
                  "losses": self.losses}
        inputs.update(overrides)
        return inputs


PROBLEM_13_2 = LaunchVehicle(
    stages=(
        Stage(propellant_mass=2 * 450e3, empty_mass=2 * (525e3 - 450e3), isp=290.0),
        Stage(propellant_mass=600e3, empty_mass=30e3, isp=450.0),
    ),
    orbit_altitude=300e3,
    latitude_deg=28.5,
    losses=2e3,
    printed=_printed(**{"payload mass [kg]": ("114,000", 1000)}),
)
"""Problem 13.2: two 525 t solid boosters (450 t propellant each, 290 s) then a 450 s
stage (600 t propellant, 30 t dry), due east from Kennedy Space Center (28.5 deg)
to a 300 km orbit with 2 km/s of losses."""


@dataclass(frozen=True)
class RoundTripData:
    """A vehicle fuelled for a round trip that leaves its payload at the far end.

    Attributes
    ----------
    delta_v_out, delta_v_back : float
        Delta-v of the outbound and the return leg [m/s].
    isp : float
        Specific impulse [s].
    payload_mass : float
        Payload delivered [kg].
    propellant_ratio : float
        Outbound propellant over return propellant [-].
    printed : Mapping[str, Printed]
        The chapter's printed answers, the unit in each key.
    """

    delta_v_out: float
    delta_v_back: float
    isp: float
    payload_mass: float
    propellant_ratio: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def round_trip_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.round_trip_vehicle`."""
        return {"delta_v_out": self.delta_v_out, "delta_v_back": self.delta_v_back,
                "isp": self.isp, "payload_mass": self.payload_mass,
                "propellant_ratio": self.propellant_ratio}


PROBLEM_13_3 = RoundTripData(
    delta_v_out=4.22e3,
    delta_v_back=4.22e3,
    isp=450.0,
    payload_mass=3500.0,
    propellant_ratio=4.0,
    printed=_printed(**{"empty mass [kg]": ("2733", 1)}),
)
"""Problem 13.3: a LEO-GEO tug, 4.22 km/s each way, Isp 450 s, 3500 kg payload, four
times as much propellant out as back."""


def _problem_13_5_z(x, y):
    """z = (x + y)^2, the function of Problem 13.5."""
    return (x + y) ** 2


@dataclass(frozen=True)
class ConstrainedExtremumProblem:
    """A function to make stationary on a circle (Section 13.6.1).

    Attributes
    ----------
    function : callable
        f(x, y), taking and returning numpy arrays.
    center : tuple of float
        Centre (a, b) of the circle.
    radius : float
        Its radius.
    printed : Mapping[str, Printed]
        The chapter's printed answers.
    """

    function: Callable
    center: tuple[float, float]
    radius: float
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)

    def extrema_on_circle_inputs(self) -> dict:
        """Keyword arguments of :func:`rocketlib.extrema_on_circle`."""
        return {"function": self.function, "center": self.center, "radius": self.radius}


PROBLEM_13_5 = ConstrainedExtremumProblem(
    function=_problem_13_5_z,
    center=(1.0, 0.0),
    radius=1.0,
    printed=_printed(**{
        "z local max": "0.1716", "x at z local max": "0.2929", "y at z local max": "-0.7071",
        "z max": "5.828", "x at z max": "1.707", "y at z max": "0.7071",
        "z min": "0", "x at z min 1": "0", "y at z min 1": "0", "x at z min 2": "1",
        "y at z min 2": "-1",
    }),
)
"""Problem 13.5: the stationary values of z = (x + y)^2 on the circle (x - 1)^2 + y^2 = 1.

The chapter lists three values: 0.1716 at (0.2929, -0.7071), 5.828 at (1.707, 0.7071)
and 0 at (0, 0) and (1, -1). Along the circle the first is a local maximum (the key
"z local max"), the second the largest value and 0 the smallest.
"""


# ---------------------------------------------------------------------------------------------
# Beyond the chapter: the choices of the page "To orbit" (book/to_orbit.ipynb)
# ---------------------------------------------------------------------------------------------
# The chapter sizes Example 13.7's stages and budgets Problem 13.2's orbit, but flies neither:
# it gives them no engines and no size. Flying them needs these, each a choice of the course.


@dataclass(frozen=True)
class FlightChoices:
    """What flying a chapter vehicle needs that the chapter leaves open.

    Attributes
    ----------
    thrust_to_weight : tuple of float
        Each stage's thrust over the weight it ignites with, first stage first.
    diameter : float
        One diameter for the whole vehicle [m], which sets its drag area.
    source : str
        Where the values come from.
    printed : Mapping[str, Printed]
        Empty: the chapter prints nothing of these.
    """

    thrust_to_weight: tuple[float, ...]
    diameter: float
    source: str
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)


TO_ORBIT_VEHICLE = FlightChoices(
    thrust_to_weight=(1.4, 1.0, 0.8),
    diameter=3.0,
    source="the course's choice: the first stage lifts off as Example 13.3's vehicle does "
           "(the chapter's program); the upper stages ignite nearly level and fast, where "
           "a thrust below their weight still speeds them up, as upper stages commonly do",
)
"""Example 13.7's three stages as "To orbit" flies them to Problem 13.2's orbit."""

PROBLEM_13_2_ENGINES = FlightChoices(
    thrust_to_weight=(1.4, 1.2),
    diameter=8.0,
    source="the course's choice for exercise EO.1: the thrusts at the printed payload, "
           "kept for every payload tried",
)
"""Problem 13.2's two stages with engines and a size, for exercise EO.1."""


@dataclass(frozen=True)
class LaunchSite:
    """A launch site's latitude, with its source.

    Attributes
    ----------
    latitude_deg : float
        Geodetic latitude [deg], north positive.
    source : str
        Where the value comes from.
    printed : Mapping[str, Printed]
        Empty: the chapter prints nothing of it.
    """

    latitude_deg: float
    source: str
    printed: Mapping[str, Printed] = field(default_factory=lambda: MappingProxyType({}),
                                           compare=False)


KOUROU = LaunchSite(latitude_deg=5.2, source="the Guiana Space Centre's geography, 5.2 deg N")
"""Kourou, the launch site near the equator that E13.4.5 and EO.3 set against Kennedy's."""
