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

Every function here works element-wise: any input may be an array (the
inputs broadcast together), e.g. an array of ambient pressures ``p_a`` for the
thrust of one nozzle against altitude, since ``p_a`` falls with altitude while
the nozzle (``p_e``, ``A_e``) stays the same. A result is a float when every
input is a single number, else an ndarray. All quantities are SI: kg/s, m/s,
Pa, m^2, N; specific impulse in s.
"""

from __future__ import annotations

from rocketlib._validation import broadcast, nonnegative_values, positive_values, scalar_or_array
from rocketlib.constants import G0


def _nozzle(mdot, c_a, p_e, p_a, A_e):
    """The checked inputs of Eqs. (13.16) and (13.18)."""
    values = dict(mdot=positive_values("mdot", mdot), c_a=positive_values("c_a", c_a),
                  p_e=nonnegative_values("p_e", p_e), p_a=nonnegative_values("p_a", p_a),
                  A_e=nonnegative_values("A_e", A_e))
    return broadcast(**values)


def thrust(mdot, *, c_a, p_e=0.0, p_a=0.0, A_e=0.0):
    """Rocket thrust, jet thrust plus pressure thrust, Eq. (13.16).

    ``T = mdot c_a + (p_e - p_a) A_e``.

    Parameters
    ----------
    mdot : float or array_like
        Exhaust mass flow rate across the nozzle exit plane, > 0 [kg/s].
    c_a : float or array_like
        Exhaust speed relative to the rocket (Eq. 13.14), > 0 [m/s].
    p_e : float or array_like, optional
        Static pressure at the nozzle exit, >= 0 [Pa]. Default 0.
    p_a : float or array_like, optional
        Ambient (atmospheric) pressure, >= 0 [Pa]; an array gives the thrust of
        the same nozzle at each pressure. Default 0 (vacuum).
    A_e : float or array_like, optional
        Nozzle exit area, >= 0 [m^2]. Default 0 (no pressure thrust).

    Returns
    -------
    float or numpy.ndarray
        Thrust [N]; an array of the broadcast shape if any input is an array.
        It is negative only where the pressure deficit outweighs the jet thrust.

    Examples
    --------
    250 kg/s at 2800 m/s from a 1.2 m^2 exit at 70 kPa, in vacuum and at sea level:

    >>> thrust(250.0, c_a=2800.0, p_e=70e3, p_a=[0.0, 101325.0], A_e=1.2)
    array([784000., 662410.])
    """
    mdot, c_a, p_e, p_a, A_e = _nozzle(mdot, c_a, p_e, p_a, A_e)
    return scalar_or_array(mdot * c_a + (p_e - p_a) * A_e)


def effective_exhaust_velocity(mdot, *, c_a, p_e=0.0, p_a=0.0, A_e=0.0):
    """Effective exhaust velocity, Eq. (13.18).

    ``c = c_a + (p_e - p_a) A_e / mdot``, so that the thrust is ``T = mdot c``
    (Eq. 13.19).

    Parameters
    ----------
    mdot : float or array_like
        Exhaust mass flow rate, > 0 [kg/s].
    c_a : float or array_like
        Exhaust speed relative to the rocket, > 0 [m/s].
    p_e : float or array_like, optional
        Static pressure at the nozzle exit, >= 0 [Pa]. Default 0.
    p_a : float or array_like, optional
        Ambient pressure, >= 0 [Pa]. Default 0 (vacuum).
    A_e : float or array_like, optional
        Nozzle exit area, >= 0 [m^2]. Default 0.

    Returns
    -------
    float or numpy.ndarray
        Effective exhaust velocity [m/s]; an array of the broadcast shape if
        any input is an array.

    Examples
    --------
    >>> effective_exhaust_velocity(250.0, c_a=2800.0, p_e=70e3, A_e=1.2)
    3136.0
    """
    mdot, c_a, p_e, p_a, A_e = _nozzle(mdot, c_a, p_e, p_a, A_e)
    return scalar_or_array(c_a + (p_e - p_a) * A_e / mdot)


def exhaust_velocity(isp):
    """Effective exhaust velocity from the specific impulse, Eq. (13.21).

    ``c = Isp g0``.

    Parameters
    ----------
    isp : float or array_like
        Specific impulse, > 0 [s].

    Returns
    -------
    float or numpy.ndarray
        Effective exhaust velocity [m/s].

    Examples
    --------
    Example 13.2, Eq. (e):

    >>> round(exhaust_velocity(390), 1)
    3825.9
    """
    return scalar_or_array(positive_values("isp", isp) * G0)


def specific_impulse(thrust, mdot):
    """Specific impulse, the thrust per sea-level weight rate of propellant, Eq. (13.20).

    ``Isp = T / (mdot g0)``.

    Parameters
    ----------
    thrust : float or array_like
        Thrust, > 0 [N].
    mdot : float or array_like
        Propellant mass flow rate, > 0 [kg/s].

    Returns
    -------
    float or numpy.ndarray
        Specific impulse [s].

    Examples
    --------
    >>> round(specific_impulse(1.8e6, 540.0), 1)
    339.8
    """
    thrust, mdot = broadcast(thrust=positive_values("thrust", thrust),
                             mdot=positive_values("mdot", mdot))
    return scalar_or_array(thrust / (mdot * G0))


def mass_flow_rate(thrust, isp):
    """Propellant mass flow rate for a given thrust and specific impulse, from Eq. (13.20).

    ``mdot = T / (Isp g0)``.

    Parameters
    ----------
    thrust : float or array_like
        Thrust, > 0 [N].
    isp : float or array_like
        Specific impulse, > 0 [s].

    Returns
    -------
    float or numpy.ndarray
        Propellant mass flow rate [kg/s].

    Examples
    --------
    Example 13.2, Eq. (c):

    >>> round(mass_flow_rate(933.91e3, 390), 2)
    244.1
    """
    thrust, isp = broadcast(thrust=positive_values("thrust", thrust),
                            isp=positive_values("isp", isp))
    return scalar_or_array(thrust / (isp * G0))
