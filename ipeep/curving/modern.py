"""Today's limits on curving, beside the 1979 criteria of sec. 2.5: the 49 CFR qualification and
vehicle/track interaction limits, Weinstock's axle-sum L/V, and EN 12299's comfort on curve transitions
(:func:`curve_transition_comfort`).

Each check is evaluated on the steady-state truck solutions of a :class:`~ipeep.curving.safety.SafetyAssessment`
(both trucks, the worse value kept), except the static-lean qualification of 49 CFR 213.57(d)(1) / 213.329,
which the regulation defines on a vehicle standing on a superelevation equal to its cant deficiency and which
is therefore computed from the quasi-static body loads (:func:`~ipeep.curving.truck.body_loads`) at zero speed
on that superelevation.

=================================  ==============================================  =============================
check                              limit                                           source
=================================  ==============================================  =============================
raised-wheel load (static lean)    every wheel >= 60 % of its static load          49 CFR 213.57(d)(1)(i),
                                                                                   213.329(d)(1)(i)
floor roll angle (static lean)     floor to horizontal <= 8.6 deg (passenger cars)  49 CFR 213.57(d)(1)(ii),
                                                                                   213.329(d)(1)(ii)
single-wheel vertical load         every wheel >= 15 % of its static load          49 CFR 213.333 table 1;
                                                                                   Part 238 app. C table 1
single-wheel L/V                   Nadal's limit with mu = 0.5                     same
net axle lateral L/V               net axle lateral force / static axle load        same
                                   <= 0.4 + 5/V_a (V_a static axle load in kips)
truck-side L/V                     <= 0.6                                          same
truck-side vertical load           each truck side >= 20 % of its static load      same
axle-sum L/V                       sum of the wheel L/V of an axle                 Weinstock (1984)
                                   <= Nadal(delta, mu) + mu
=================================  ==============================================  =============================

The 213.333 / Part 238 limits are those of the 2013 vehicle/track interaction rule (78 FR 16052, March 13,
2013), which the regulations apply over 5-ft windows of measured forces; here they are applied to the
steady-state forces in the body of the curve, which is what the model resolves (no track irregularities, no
dynamics). The regulation's table could not be retrieved in full while this module was written: the values
above are those of the 2013 final rule as published and should be checked against the current eCFR text
before they are relied on for a qualification.

References
----------
.. [1] 49 CFR 213.57(d), 213.329(d) (qualification for cant deficiency above 3 in), 213.333 table 1 and
   Part 238 appendix C (vehicle/track interaction safety limits), as amended by 78 FR 16052 (2013).
.. [2] H. Weinstock, "Wheel climb derailment criteria for evaluation of rail vehicle safety", ASME paper
   84-WA/RT-1 (1984): the sum of the L/V magnitudes of the two wheels of an axle against the Nadal limit of
   the flanging wheel plus the friction coefficient of the other.
.. [3] M. J. Nadal (1896), for the single-wheel limit (:func:`ipeep.curving.contact.nadal_limit`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ipeep.curving.contact import nadal_limit
from ipeep.curving.truck import CurvingResult, TruckParams, body_loads, cant_angle
from ipeep.errors import InputError
from ipeep.units import G0_M_PER_S2, LBF_N

RAISED_WHEEL_LOAD_MIN = 0.60
"""49 CFR 213.57(d)(1)(i): no wheel unloads below 60 % of its static value (static lean at the cant deficiency)."""
FLOOR_ROLL_MAX_RAD = math.radians(8.6)
"""49 CFR 213.57(d)(1)(ii): passenger-car floor at most 8.6 deg from the horizontal (static lean)."""
WHEEL_LOAD_MIN = 0.15
"""49 CFR 213.333 table 1: single-wheel vertical load ratio at least 0.15 of the static wheel load."""
TRUCK_SIDE_LOAD_MIN = 0.20
"""49 CFR 213.333 table 1: truck-side vertical load ratio at least 0.20 of the static truck-side load."""
TRUCK_SIDE_L_OVER_V_MAX = 0.6
"""49 CFR 213.333 table 1: truck-side L/V at most 0.6."""
CFR_FRICTION = 0.5
"""Friction coefficient of the 49 CFR 213.333 single-wheel (Nadal) limit."""
KIP_N = 1000.0 * LBF_N
STATIC_LEAN_RADIUS_M = 1.0e6
"""Any radius: at a stand the radius enters no load (no centripetal or coupler force)."""


@dataclass(frozen=True)
class ModernCheck:
    """One of today's limits: the worst value over the trucks, its limit and the source that sets it.

    ``sense`` is ``"max"`` (value must not exceed the limit) or ``"min"`` (value must not fall below it).
    """

    name: str
    title: str
    source: str
    value: float
    limit: float
    sense: Literal["max", "min"]
    unit: str = ""

    @property
    def passed(self) -> bool:
        """Whether the value is within the limit (equality passes)."""
        return self.value <= self.limit if self.sense == "max" else self.value >= self.limit

    @property
    def utilisation(self) -> float:
        """Value over limit (``"max"``) or limit over value (``"min"``): 1 at the limit, above 1 outside it."""
        if self.sense == "max":
            return self.value / self.limit
        return math.inf if self.value <= 0.0 else self.limit / self.value

    def to_dict(self) -> dict:
        return {"name": self.name, "title": self.title, "source": self.source, "value": self.value,
                "limit": self.limit, "sense": self.sense, "unit": self.unit, "passed": self.passed,
                "utilisation": self.utilisation}


def net_axle_l_over_v_limit(static_axle_load_n: float) -> float:
    """Net axle lateral L/V limit of 49 CFR 213.333 table 1 [-].

    .. math:: \\left(\\frac{L}{V}\\right)_{axle} \\le 0.4 + \\frac{5}{V_a}, \\qquad V_a \\text{ in kips}

    Parameters
    ----------
    static_axle_load_n : float
        Static vertical axle load :math:`V_a` [N].

    References
    ----------
    49 CFR 213.333 table 1 and Part 238 appendix C (78 FR 16052, 2013).
    """
    return 0.4 + 5.0 / (static_axle_load_n / KIP_N)


def weinstock_limit(flange_angle_rad: float, friction_coefficient: float) -> float:
    """Weinstock's axle-sum L/V limit: Nadal's limit of the flanging wheel plus the friction of the other [-].

    .. math:: \\left|\\frac{L}{V}\\right|_1 + \\left|\\frac{L}{V}\\right|_2 \\le
              \\frac{\\tan\\delta - \\mu}{1 + \\mu\\tan\\delta} + \\mu

    Parameters
    ----------
    flange_angle_rad : float
        Flange contact angle :math:`\\delta` [rad].
    friction_coefficient : float
        Wheel/rail friction coefficient :math:`\\mu` [-], taken equal on flange and tread.

    References
    ----------
    Weinstock, ASME 84-WA/RT-1 (1984).
    """
    return nadal_limit(flange_angle_rad, friction_coefficient) + friction_coefficient


def static_lean(params: TruckParams, cant_deficiency_m: float) -> tuple[float, float]:
    """The 213.57(d)(1) static-lean test: (smallest wheel load over its static value [-], floor angle to the
    horizontal [rad]) of the vehicle standing on a superelevation equal to the cant deficiency.

    .. math:: \\frac{N_{min}}{N_0}, \\qquad |\\theta + \\phi_b|, \\quad \\sin\\theta = E_u / G

    with the wheel loads and the passive carbody roll :math:`\\phi_b` of :func:`~ipeep.curving.truck.body_loads`
    at zero speed (no wind, no tilt: a tilt system is not active at a stand).

    References
    ----------
    49 CFR 213.57(d)(1), 213.329(d)(1).
    """
    lean = abs(cant_deficiency_m)
    loads = body_loads(params, STATIC_LEAN_RADIUS_M, lean, 0.0, active_roll_rad=0.0)
    static_wheel = 0.5 * params.static_axle_load_n
    # the body rolls toward the low rail (positive carbody roll: top toward the curve centre), adding to the cant
    return min(loads.wheel_normal_n) / static_wheel, cant_angle(lean, 0.5 * params.gauge) + loads.carbody_roll_rad


def modern_checks(results: tuple[CurvingResult, ...], params: TruckParams, unbalance_m: float) \
        -> tuple[ModernCheck, ...]:
    """Today's limits over the solved trucks of one curve and speed (worst value of each, see the module table).

    Parameters
    ----------
    results : tuple of CurvingResult
        The solved trucks (leading and trailing) at the curve and speed.
    params : TruckParams
        Vehicle parameters (flange angle, friction, static loads).
    unbalance_m : float
        Cant deficiency at the speed [m], for the static-lean qualification.

    Returns
    -------
    tuple of ModernCheck

    Notes
    -----
    The formulas are those of :func:`modern_columns`, applied to this one problem.

    References
    ----------
    49 CFR 213.57(d)(1), 213.329(d)(1), 213.333 table 1, Part 238 appendix C; Weinstock (1984).
    """
    n0 = results[0].static_wheel_load_n
    vertical = np.array([[r.vertical_n] for r in results], dtype=float)        # (trucks, 1, 4)
    lateral = np.array([[r.lateral_n] for r in results], dtype=float)
    values = modern_columns(vertical, lateral, np.array([n0], dtype=float))
    return checks_of(params, n0, unbalance_m, [v[0] for v in values.tolist()])


def modern_columns(vertical_n: np.ndarray, lateral_n: np.ndarray, static_wheel_load_n: np.ndarray) -> np.ndarray:
    """The force checks of the module table over many problems (the worst over the trucks of each).

    .. math:: \\min\\frac{N}{N_0}, \\quad \\max\\frac{|L|}{N}, \\quad \\max\\frac{|L_o + L_i|}{2 N_0}, \\quad
              \\max\\frac{|L_1 + L_3|}{N_1 + N_3}, \\quad \\min\\frac{N_1 + N_3}{2 N_0}, \\quad
              \\max\\left(\\frac{|L_o|}{N_o} + \\frac{|L_i|}{N_i}\\right)

    (an unloaded wheel or truck side has an infinite L/V; the truck sides are taken on each rail).

    Parameters
    ----------
    vertical_n, lateral_n : ndarray, shape (trucks, n, 4)
        Vertical wheel loads [N] and lateral forces on the rail [N], wheels ordered front outer, front inner, rear
        outer, rear inner.
    static_wheel_load_n : ndarray, shape (n,)
        Static wheel load :math:`N_0` of each problem's vehicle [N].

    Returns
    -------
    ndarray, shape (6, n)
        Single-wheel vertical load ratio, single-wheel L/V, net axle L/V, truck-side L/V, truck-side vertical load
        ratio and axle-sum L/V [-].

    References
    ----------
    49 CFR 213.333 table 1, Part 238 appendix C; Weinstock (1984).
    """
    vertical, lateral, n0 = vertical_n, lateral_n, static_wheel_load_n
    with np.errstate(divide="ignore", invalid="ignore"):
        wheel_lv = np.where(vertical > 0.0, np.abs(lateral) / np.where(vertical > 0.0, vertical, 1.0), np.inf)
    side_v = np.stack([vertical[..., 0] + vertical[..., 2], vertical[..., 1] + vertical[..., 3]], axis=2)
    side_l = np.abs(np.stack([lateral[..., 0] + lateral[..., 2], lateral[..., 1] + lateral[..., 3]], axis=2))
    with np.errstate(divide="ignore", invalid="ignore"):
        side_lv = np.where(side_v > 0.0, side_l / np.where(side_v > 0.0, side_v, 1.0), np.inf)
    axle_static = 2.0 * n0
    net_axle = np.abs(lateral[..., 0::2] + lateral[..., 1::2]) / axle_static[:, None]
    axle_sum = wheel_lv[..., 0::2] + wheel_lv[..., 1::2]
    every = (0, 2)
    return np.array([vertical.min(axis=every) / n0, wheel_lv.max(axis=every), net_axle.max(axis=every),
                     side_lv.max(axis=every), side_v.min(axis=every) / (2.0 * n0), axle_sum.max(axis=every)])


def checks_of(params: TruckParams, static_wheel_load_n: float, unbalance_m: float, values: list[float]) \
        -> tuple[ModernCheck, ...]:
    """The :class:`ModernCheck` tuple of one problem: the static-lean test at its unbalance and the six force
    checks ``values`` of :func:`modern_columns`.

    Parameters
    ----------
    params : TruckParams
        Vehicle parameters (flange angle, friction).
    static_wheel_load_n : float
        Static wheel load [N].
    unbalance_m : float
        Cant deficiency [m].
    values : list of float
        The problem's column of :func:`modern_columns`.

    Returns
    -------
    tuple of ModernCheck

    References
    ----------
    49 CFR 213.57(d)(1), 213.329(d)(1), 213.333 table 1, Part 238 appendix C; Weinstock (1984).
    """
    wheel_load, wheel_lv, net_axle, side_lv, side_load, axle_sum = values
    raised, floor = static_lean(params, unbalance_m)
    cfr = "49 CFR 213.333 table 1; Part 238 app. C"
    qualification = "49 CFR 213.57(d)(1){item}; 213.329(d)(1){item}"
    return (
        ModernCheck("static_lean_wheel_load", "Wheel load on the raised side, static lean at the cant deficiency",
                    qualification.format(item="(i)"), raised, RAISED_WHEEL_LOAD_MIN, "min"),
        ModernCheck("static_lean_floor_roll", "Floor roll angle to the horizontal, static lean",
                    qualification.format(item="(ii)"), math.degrees(floor), math.degrees(FLOOR_ROLL_MAX_RAD), "max",
                    "deg"),
        ModernCheck("wheel_vertical_load", "Single-wheel vertical load ratio", cfr, wheel_load, WHEEL_LOAD_MIN, "min"),
        ModernCheck("wheel_l_over_v", "Single-wheel L/V (Nadal, mu = 0.5)", cfr, wheel_lv,
                    nadal_limit(params.flange_angle_rad, CFR_FRICTION), "max"),
        ModernCheck("net_axle_l_over_v", "Net axle lateral force / static axle load", cfr, net_axle,
                    net_axle_l_over_v_limit(2.0 * static_wheel_load_n), "max"),
        ModernCheck("truck_side_l_over_v", "Truck-side L/V", cfr, side_lv, TRUCK_SIDE_L_OVER_V_MAX, "max"),
        ModernCheck("truck_side_vertical_load", "Truck-side vertical load ratio", cfr, side_load, TRUCK_SIDE_LOAD_MIN,
                    "min"),
        ModernCheck("axle_sum_l_over_v", "Axle-sum L/V (Weinstock)", "Weinstock (1984), ASME 84-WA/RT-1", axle_sum,
                    weinstock_limit(params.flange_angle_rad, params.friction_coefficient), "max"),
    )


@dataclass(frozen=True)
class CurveTransitionComfort:
    """EN 12299 comfort on the transition (spiral) into a curve, from the car body's quasi-static motion.

    Attributes: the transition length [m]; the car body's lateral acceleration in the curve [m/s^2], its jerk
    [m/s^3] and roll velocity [deg/s] over the transition; P_CT for standing and seated passengers [%].
    """

    transition_m: float
    lateral_m_per_s2: float
    jerk_m_per_s3: float
    roll_velocity_deg_per_s: float
    p_ct_standing_percent: float
    p_ct_seated_percent: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def curve_transition_comfort(params: TruckParams, radius_m: float, superelevation_m: float, speed_m_per_s: float,
                             transition_m: float, *, active_roll_rad: float | None = None) -> CurveTransitionComfort:
    """EN 12299 P_CT of the transition into a curve, with the car body's motion ramping linearly along a spiral.

    In the body of the curve the car body stands at the roll angle :math:`\\Phi = \\theta + \\phi_b` to the
    horizontal (cant angle plus the body's roll toward the curve centre, passive and active, of
    :func:`~ipeep.curving.truck.body_loads`) and its floor senses the lateral acceleration

    .. math:: \\ddot y = \\frac{V^2}{R}\\cos\\Phi - g_0 \\sin\\Phi

    Over a spiral of length :math:`L_s` run in :math:`t = L_s / V` both ramp from zero, so the jerk is
    :math:`\\dddot y = \\ddot y / t` and the roll velocity :math:`\\dot\\varphi = \\Phi / t`; these go into
    :func:`ipeep.ride.modern.comfort_on_curve_transition`. The quasi-static ramp leaves out the car body's
    dynamic overshoot and the tilt system's delay, which the standard's measured signals include.

    Parameters
    ----------
    params : TruckParams
        Vehicle parameters (masses, heights, suspension, tilt).
    radius_m, superelevation_m, speed_m_per_s : float
        The curve and the speed [m, m, m/s]; the speed positive.
    transition_m : float
        Spiral length [m], positive.
    active_roll_rad : float or None
        Tilt angle [rad]; None: the tilt law of :func:`~ipeep.curving.truck.body_loads`.

    Returns
    -------
    CurveTransitionComfort

    References
    ----------
    EN 12299:2009 sec. 7; report eqs. (C-8), (B-1) for the body roll and the cant.
    """
    if not (math.isfinite(transition_m) and transition_m > 0.0):
        raise InputError(f"the transition length must be positive, got {transition_m!r} m", field="transition")
    if not (math.isfinite(speed_m_per_s) and speed_m_per_s > 0.0):
        raise InputError(f"the speed must be positive, got {speed_m_per_s!r} m/s", field="speed")
    from ipeep.ride.modern import comfort_on_curve_transition

    loads = body_loads(params, radius_m, superelevation_m, speed_m_per_s, active_roll_rad=active_roll_rad)
    body = cant_angle(superelevation_m, 0.5 * params.gauge) + loads.carbody_roll_rad
    lateral = speed_m_per_s**2 / radius_m * math.cos(body) - G0_M_PER_S2 * math.sin(body)
    duration = transition_m / speed_m_per_s
    jerk, roll_rate = abs(lateral) / duration, math.degrees(abs(body)) / duration
    return CurveTransitionComfort(transition_m, lateral, jerk, roll_rate,
                                  comfort_on_curve_transition(lateral, jerk, roll_rate, "standing"),
                                  comfort_on_curve_transition(lateral, jerk, roll_rate, "seated"))
