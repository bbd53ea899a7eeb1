"""Open design exercises: a requirement that any design meeting it passes.

Most exercises have one answer, which :func:`~rocketlib.exercises.check` compares with
rocketlib's. An open design problem has many: the student chooses a vehicle, and the check
accepts it when it meets every requirement of the question, judged with rocketlib's own
physics, and otherwise says which requirement it misses. No reference design takes part,
so none can be given away.

A design is a list of stages, stage 1 (the bottom, first to fire) first, each a dict::

    [{"isp": 300, "propellant_mass": 40_000, "empty_mass": 4_500}, ...]

with the specific impulse in s and the masses in kg: plain JSON, so an answer file
(:mod:`rocketlib.grade`) holds it as it is. :func:`read_design` checks that form;
a :class:`StagedVehicleRequirement` (what a design exercise's solver returns, for its
variant's numbers) judges the vehicle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from rocketlib._validation import require_int_at_least, require_positive, require_real
from rocketlib.exercises.model import PartCheck
from rocketlib.staging import Stage, staged_delta_v

__all__ = ["STAGE_KEYS", "StagedVehicleRequirement", "read_design"]

STAGE_KEYS = ("isp", "propellant_mass", "empty_mass")
"""The keys of one stage of a design: its Isp [s], propellant and empty masses [kg]."""

# A design computed in floating point (an empty mass of eps times the stage, a speed of
# exactly the requirement) may miss a bound in the 16th digit; that is not a miss.
_ROUNDING = 1e-9


def read_design(design) -> tuple[Stage, ...]:
    """The stages of a design, each checked for its form (never for the requirement).

    Parameters
    ----------
    design : sequence of mapping, or mapping
        A list of stages, stage 1 first, each a dict with exactly the keys of
        :data:`STAGE_KEYS`: ``isp`` [s], ``propellant_mass`` and ``empty_mass`` [kg],
        each a positive finite number; or ``{"stages": [...]}`` holding that list.

    Returns
    -------
    tuple of Stage
        The stages, stage 1 first.

    Raises
    ------
    ValueError
        For anything but such a list (at least one stage), saying which stage and
        what is wrong with it.

    Examples
    --------
    >>> read_design([{"isp": 300, "propellant_mass": 9000, "empty_mass": 1000}])
    (Stage(propellant_mass=9000.0, empty_mass=1000.0, isp=300.0, thrust=None, mdot=None),)
    """
    if isinstance(design, Mapping) and set(design) == {"stages"}:
        design = design["stages"]
    if isinstance(design, (str, bytes, Mapping)) or not isinstance(design, Sequence) \
            or not design:
        raise ValueError(f"a design must be a list of stages, stage 1 first, each a dict "
                         f"of {', '.join(STAGE_KEYS)}, got {design!r}")
    stages = []
    for number, stage in enumerate(design, start=1):
        if not isinstance(stage, Mapping) or set(stage) != set(STAGE_KEYS):
            keys = sorted(stage) if isinstance(stage, Mapping) else stage
            raise ValueError(f"stage {number} of the design must be a dict with the keys "
                             f"{', '.join(STAGE_KEYS)}, got {keys!r}")
        try:
            stages.append(Stage(**{key: require_real(key, stage[key]) for key in STAGE_KEYS}))
        except ValueError as error:
            raise ValueError(f"stage {number} of the design: {error}") from None
    return tuple(stages)


@dataclass(frozen=True)
class StagedVehicleRequirement:
    """What a tandem-staged launcher must do, and the judge of a design for it.

    Attributes
    ----------
    payload_mass : float
        The payload carried above the last stage [kg].
    delta_v : float
        The field-free speed the stages must give it at least, Eq. (13.80) [m/s].
    max_liftoff_mass : float
        The heaviest the whole vehicle, payload included, may be at lift-off [kg].
    isp_range : tuple of float
        (lowest, highest) specific impulse any stage's engine may have [s].
    min_structural_ratio : float
        The lowest structural ratio eps = m_E / (m_E + m_p), Eq. (13.34), any stage
        may be built with [-].
    max_stages : int
        The most stages the vehicle may have.

    Examples
    --------
    One stage of Isp 450 s carrying 1 t; by hand, 1 + 9 + 1 = 11 t at lift-off, and
    c ln(m0 / mf) = 450 s x 9.81 m/s^2 x ln(11 / 2) = 7526 m/s:

    >>> need = StagedVehicleRequirement(payload_mass=1000, delta_v=8000,
    ...                                 max_liftoff_mass=10_000)
    >>> stage = {"isp": 450, "propellant_mass": 9000, "empty_mass": 1000}
    >>> print(need.judge([stage]).message)  # doctest: +NORMALIZE_WHITESPACE
    Not yet: the lift-off mass of 11.0 t is over the limit of 10.0 t; it reaches
    7.526 km/s, 474.4 m/s short of 8.000 km/s.
    """

    payload_mass: float
    delta_v: float
    max_liftoff_mass: float
    isp_range: tuple[float, float] = (250.0, 450.0)
    min_structural_ratio: float = 0.10
    max_stages: int = 3

    def __post_init__(self):
        for name in ("payload_mass", "delta_v", "max_liftoff_mass", "min_structural_ratio"):
            object.__setattr__(self, name, require_positive(name, getattr(self, name)))
        low, high = (require_positive("isp_range", value) for value in self.isp_range)
        if not low <= high:
            raise ValueError(f"isp_range must be (low, high) with low <= high, "
                             f"got {self.isp_range!r}")
        object.__setattr__(self, "isp_range", (low, high))
        require_int_at_least("max_stages", self.max_stages, 1)

    def misses(self, design) -> tuple[str, ...]:
        """The requirements a design misses, in words (empty: it meets them all).

        Parameters
        ----------
        design : list of dict
            As :func:`read_design` reads it.

        Returns
        -------
        tuple of str
            One clause per miss: too many stages, an Isp out of range, a structural
            ratio below the minimum, a lift-off mass over the limit, a speed short of
            the requirement. Each states the design's own value, never a design that
            would pass.
        """
        stages = read_design(design)
        found = []
        if len(stages) > self.max_stages:
            found.append(f"it has {len(stages)} stages, more than the {self.max_stages} "
                         f"allowed")
        low, high = self.isp_range
        for number, stage in enumerate(stages, start=1):
            if not low * (1 - _ROUNDING) <= stage.isp <= high * (1 + _ROUNDING):
                found.append(f"stage {number}'s Isp of {stage.isp:g} s is outside "
                             f"{low:g} to {high:g} s")
            eps = stage.empty_mass / stage.loaded_mass  # Eq. (13.34)
            if eps < self.min_structural_ratio * (1 - _ROUNDING):
                found.append(f"stage {number}'s structural ratio of {eps:.4f} is below the "
                             f"minimum of {self.min_structural_ratio:.2f}")
        liftoff = self.payload_mass + math.fsum(s.loaded_mass for s in stages)
        if liftoff > self.max_liftoff_mass * (1 + _ROUNDING):
            found.append(f"the lift-off mass of {liftoff / 1e3:.1f} t is over the limit of "
                         f"{self.max_liftoff_mass / 1e3:.1f} t")
        speed = staged_delta_v(stages, self.payload_mass)  # Eqs. (13.28), (13.80)
        if speed < self.delta_v * (1 - _ROUNDING):
            found.append(f"it reaches {speed / 1e3:.3f} km/s, {self.delta_v - speed:.1f} m/s "
                         f"short of {self.delta_v / 1e3:.3f} km/s")
        return tuple(found)

    def judge(self, design, part="stages") -> PartCheck:
        """The verdict on a design: correct when it meets every requirement.

        Parameters
        ----------
        design : list of dict
            As :func:`read_design` reads it.
        part : str, optional
            The name of the exercise's part the verdict is for.

        Returns
        -------
        PartCheck
            ``"Correct: ..."`` with the design's lift-off mass and speed, or
            ``"Not yet: ..."`` with every requirement it misses.
        """
        found = self.misses(design)
        if found:
            return PartCheck(part, False, "Not yet: " + "; ".join(found) + ".")
        stages = read_design(design)
        liftoff = self.payload_mass + math.fsum(s.loaded_mass for s in stages)
        speed = staged_delta_v(stages, self.payload_mass)
        return PartCheck(part, True, f"Correct: it meets every requirement ({len(stages)} "
                         f"stage{'s' if len(stages) > 1 else ''}, {liftoff / 1e3:.1f} t at "
                         f"lift-off, {speed / 1e3:.3f} km/s).")
