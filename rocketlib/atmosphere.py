"""The atmosphere the vehicle flies through.

Two models, as in Example 13.3:

* density for drag comes from the exponential model of Eq. (h),
  rho = rho0 exp(-h / h0) with rho0 = 1.225 kg/m^3 and h0 = 7.5 km;
* the speed of sound for the Mach number comes from the standard atmosphere
  (the chapter's program used MATLAB's ``atmosisa``). We use the ``ambiance``
  package (ICAO standard atmosphere 1993), valid from -5.004 km to 81.02 km,
  imported on first use (it imports scipy, which ``import rocketlib`` need not).
  Above 81.02 km the air is so thin that Mach number no longer matters for the
  trajectory; we hold the speed of sound at its 81.02 km value there (and at
  its -5.004 km value below that), so a Mach number is always defined.

MATLAB's ``atmosisa`` takes *geopotential* altitude, and the chapter's program
passed it the geometric altitude. ``geopotential=True`` reads the altitude the
same way, to reproduce the chapter's Mach numbers; at 9.4 km it changes the
speed of sound by 0.02 %, enough to move the printed Mach 0.998 to 0.999.
"""

from __future__ import annotations

import numpy as np

from rocketlib._validation import real_values, require_positive
from rocketlib.constants import RHO0, SCALE_HEIGHT

ISA_MIN_ALTITUDE = -5004.0
"""Lowest geometric altitude of the ambiance standard atmosphere [m]."""

ISA_MAX_ALTITUDE = 81020.0
"""Highest geometric altitude of the ambiance standard atmosphere [m]."""


def _finite_array(name, values):
    """A number or array of numbers as a float ndarray (0-d for a number); no text, all finite."""
    value = real_values(name, values)  # rejects text, also inside a list, and non-finite values
    return np.asarray(value, dtype=float)


def density(altitude, *, sea_level_density=RHO0, scale_height=SCALE_HEIGHT):
    """Air density of the exponential atmosphere, Example 13.3 Eq. (h).

    Parameters
    ----------
    altitude : float or array_like
        Geometric altitude h [m].
    sea_level_density : float, optional
        rho0 [kg/m^3]; the chapter's 1.225 by default.
    scale_height : float, optional
        h0 [m]; the chapter's 7.5 km by default.

    Returns
    -------
    float or numpy.ndarray
        Density rho [kg/m^3], shaped like ``altitude``.

    Examples
    --------
    At one scale height the density is 1/e of its sea-level value:

    >>> round(density(7.5e3), 4)
    0.4507
    """
    h = _finite_array("altitude", altitude)
    require_positive("sea_level_density", sea_level_density)
    require_positive("scale_height", scale_height)
    rho = sea_level_density * np.exp(-h / scale_height)
    return float(rho) if rho.ndim == 0 else rho


def speed_of_sound(altitude, *, geopotential=False):
    """Speed of sound of the standard atmosphere, held constant outside its range.

    Parameters
    ----------
    altitude : float or array_like
        Geometric altitude h [m]; values outside [-5004, 81020] m are clipped
        to that range.
    geopotential : bool, optional
        Read ``altitude`` as geopotential altitude, as MATLAB's ``atmosisa``
        does (and so the chapter's program did with its geometric altitudes).

    Returns
    -------
    float or numpy.ndarray
        Speed of sound a [m/s], shaped like ``altitude``.
    """
    import ambiance  # here, not at the top: it imports scipy.optimize

    h = _finite_array("altitude", altitude)
    if geopotential:
        h = np.reshape(ambiance.Atmosphere.geop2geom_height(np.clip(h, -5000.0, 80000.0)), h.shape)
    h = np.clip(h, ISA_MIN_ALTITUDE, ISA_MAX_ALTITUDE)
    a = ambiance.Atmosphere(np.atleast_1d(h).ravel()).speed_of_sound.reshape(h.shape)
    return float(a) if a.ndim == 0 else a


def pressure(altitude):
    """Static pressure of the standard atmosphere, held constant outside its range.

    Parameters
    ----------
    altitude : float or array_like
        Geometric altitude h [m]; values outside [-5004, 81020] m are clipped
        to that range (above it the pressure is below 1 Pa, so for the thrust
        of Eq. (13.16) this is as good as vacuum).

    Returns
    -------
    float or numpy.ndarray
        Pressure p_a [Pa], shaped like ``altitude``.
    """
    import ambiance  # here, not at the top: it imports scipy.optimize

    h = np.clip(_finite_array("altitude", altitude), ISA_MIN_ALTITUDE, ISA_MAX_ALTITUDE)
    p = ambiance.Atmosphere(np.atleast_1d(h).ravel()).pressure.reshape(h.shape)
    return float(p) if p.ndim == 0 else p


def mach_number(speed, altitude, *, geopotential=False):
    """Mach number v / a with a from :func:`speed_of_sound`.

    Parameters
    ----------
    speed : float or array_like
        Flight speed v [m/s].
    altitude : float or array_like
        Geometric altitude h [m].
    geopotential : bool, optional
        Passed on to :func:`speed_of_sound`.

    Returns
    -------
    float or numpy.ndarray
        Mach number [-].
    """
    v = _finite_array("speed", speed)
    mach = v / speed_of_sound(altitude, geopotential=geopotential)
    return float(mach) if np.ndim(mach) == 0 else mach
