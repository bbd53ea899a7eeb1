"""The thrust equation, Section 13.3.

A one-dimensional momentum balance on a rocket and the propellant it ejects
(Eqs. 13.9-13.15) shows that the unbalanced force on the vehicle, the thrust,
is the jet thrust plus the pressure thrust,

    T = mdot c_a + (p_e - p_a) A_e,                                  (13.16)

where ``mdot`` is the exhaust mass flow rate, ``c_a`` the exhaust speed
relative to the rocket, ``p_e`` the pressure at the nozzle exit of area
``A_e`` and ``p_a`` the ambient (atmospheric) pressure. Folding the pressure
thrust into an effective exhaust velocity

    c = c_a + (p_e - p_a) A_e / mdot                                 (13.18)

gives simply T = mdot c (13.19). The specific impulse is the thrust per sea
level weight rate of propellant consumption, Isp = T / (mdot g0) (13.20), so
that c = Isp g0 (13.21): the effective exhaust velocity follows directly from
the specific impulse.

Because ``p_a`` falls with altitude while the nozzle (``p_e``, ``A_e``) stays
the same, :func:`thrust` and :func:`effective_exhaust_velocity` accept an array
of ambient pressures, e.g. to plot the thrust of one engine against altitude.
All quantities are SI: kg/s, m/s, Pa, m^2, N; specific impulse in s.
"""

from __future__ import annotations

import numpy as np

from rocketlib._validation import require_nonnegative, require_nonnegative_values, require_positive
from rocketlib.constants import G0


def _scalar_or_array(value):
    """A 0-d result as a float, anything else as the ndarray it is."""
    return float(value) if np.ndim(value) == 0 else value


def thrust(mdot, c_a, p_e=0.0, p_a=0.0, A_e=0.0):
    """Rocket thrust, jet thrust plus pressure thrust, Eq. (13.16).

    ``T = mdot c_a + (p_e - p_a) A_e``.

    Parameters
    ----------
    mdot : float
        Exhaust mass flow rate across the nozzle exit plane, > 0 [kg/s].
    c_a : float
        Exhaust speed relative to the rocket (Eq. 13.14), > 0 [m/s].
    p_e : float, optional
        Static pressure at the nozzle exit, >= 0 [Pa]. Default 0.
    p_a : float or array_like, optional
        Ambient (atmospheric) pressure, >= 0 [Pa]; an array gives the thrust of
        the same nozzle at each pressure. Default 0 (vacuum).
    A_e : float, optional
        Nozzle exit area, >= 0 [m^2]. Default 0 (no pressure thrust).

    Returns
    -------
    float or numpy.ndarray
        Thrust [N], an array of the shape of ``p_a`` if ``p_a`` is an array.
        It is negative only where the pressure deficit outweighs the jet thrust.
    """
    mdot = require_positive("mdot", mdot)
    c_a = require_positive("c_a", c_a)
    p_e = require_nonnegative("p_e", p_e)
    p_a = require_nonnegative_values("p_a", p_a)
    A_e = require_nonnegative("A_e", A_e)
    return _scalar_or_array(mdot * c_a + (p_e - p_a) * A_e)


def effective_exhaust_velocity(mdot, c_a, p_e=0.0, p_a=0.0, A_e=0.0):
    """Effective exhaust velocity, Eq. (13.18).

    ``c = c_a + (p_e - p_a) A_e / mdot``, so that the thrust is ``T = mdot c``
    (Eq. 13.19).

    Parameters
    ----------
    mdot : float
        Exhaust mass flow rate, > 0 [kg/s].
    c_a : float
        Exhaust speed relative to the rocket, > 0 [m/s].
    p_e : float, optional
        Static pressure at the nozzle exit, >= 0 [Pa]. Default 0.
    p_a : float or array_like, optional
        Ambient pressure, >= 0 [Pa]; may be an array. Default 0 (vacuum).
    A_e : float, optional
        Nozzle exit area, >= 0 [m^2]. Default 0.

    Returns
    -------
    float or numpy.ndarray
        Effective exhaust velocity [m/s], an array of the shape of ``p_a`` if
        ``p_a`` is an array.
    """
    mdot = require_positive("mdot", mdot)
    c_a = require_positive("c_a", c_a)
    p_e = require_nonnegative("p_e", p_e)
    p_a = require_nonnegative_values("p_a", p_a)
    A_e = require_nonnegative("A_e", A_e)
    return _scalar_or_array(c_a + (p_e - p_a) * A_e / mdot)


def exhaust_velocity(isp):
    """Effective exhaust velocity from the specific impulse, Eq. (13.21).

    ``c = Isp g0``.

    Parameters
    ----------
    isp : float
        Specific impulse, > 0 [s].

    Returns
    -------
    float
        Effective exhaust velocity [m/s].
    """
    isp = require_positive("isp", isp)
    return isp * G0


def specific_impulse(thrust, mdot):
    """Specific impulse, the thrust per sea-level weight rate of propellant, Eq. (13.20).

    ``Isp = T / (mdot g0)``.

    Parameters
    ----------
    thrust : float
        Thrust, > 0 [N].
    mdot : float
        Propellant mass flow rate, > 0 [kg/s].

    Returns
    -------
    float
        Specific impulse [s].
    """
    thrust = require_positive("thrust", thrust)
    mdot = require_positive("mdot", mdot)
    return thrust / (mdot * G0)


def mass_flow_rate(thrust, isp):
    """Propellant mass flow rate for a given thrust and specific impulse, from Eq. (13.20).

    ``mdot = T / (Isp g0)``.

    Parameters
    ----------
    thrust : float
        Thrust, > 0 [N].
    isp : float
        Specific impulse, > 0 [s].

    Returns
    -------
    float
        Propellant mass flow rate [kg/s].
    """
    thrust = require_positive("thrust", thrust)
    isp = require_positive("isp", isp)
    return thrust / (isp * G0)
