"""Vehicle-dependent curve speeds: the one-third rule (B-9)-(B-22), active tilt (B-23), (B-24), the secondary
lateral stops, and the passenger lateral acceleration speed (B-25).

Conventions. The track plane is inclined at :math:`\\theta`, :math:`\\sin\\theta = E/G` (as in eq. B-1);
:math:`q = F_c/\\bar W_c = V^2/(R g_0) = \\tan\\alpha` is the centrifugal force per unit weight. The net lateral
force in the track plane on the lumped carbody is :math:`F = \\bar W_c(q\\cos\\theta - \\sin\\theta)`; the report
writes its small-angle form :math:`F_c - \\bar W_c\\theta`. Displacements and roll are positive outward (away
from the centre of the curve), the active tilt angle positive inward (the top of the carbody toward the centre).

Corrections to the OCR'd text, derived from figure B-1: (B-11) is :math:`\\tan\\alpha = F_c/\\bar W_c` and (B-12)
is :math:`\\tan(\\alpha - \\theta) = X_v/\\bar d_4`; with (B-13) they give (B-14) with :math:`\\tan\\theta = E/G`,
which is what the report's (B-18)-(B-20) assume. Keeping the exact :math:`\\tan\\theta` and :math:`\\cos\\theta`,
(B-15) reads

.. math:: X_m - \\sigma + X_A' = (q - \\tan\\theta)\\left[s + \\frac{\\bar d_4}{1 + q\\tan\\theta}\\right],
          \\qquad s = \\mathrm{COEFF}\\,\\bar W_c\\cos\\theta,

and clearing the denominator gives the quadratic (B-17) in :math:`q` (report's form times ``G`` when
:math:`\\tan\\theta = E/G`, :math:`\\cos\\theta = 1`):

.. math:: A = s\\tan\\theta,\\quad B = s(1 - \\tan^2\\theta) + \\bar d_4 - X'\\tan\\theta,\\quad
          C = -\\left[X' + (s + \\bar d_4)\\tan\\theta\\right],\\quad X' = X_m - \\sigma + X_A'.

Root of (B-21). With :math:`A \\ge 0` and :math:`C < 0` the roots have opposite signs. The negative root is
spurious: the quadratic is negative at :math:`q = -1/\\tan\\theta` and at 0, so that root lies below
:math:`-1/\\tan\\theta`, where :math:`1 + q\\tan\\theta < 0` — an inward centrifugal force and a resultant pointing
away from the rails, the sign of the denominator :math:`G\\bar W_c + E F_c` of (B-14) that was multiplied out.
The physical root is the "+" root, computed as :math:`q = -2C/(B + \\sqrt{B^2 - 4AC})`, which has no
cancellation and tends to the linear solution :math:`q = X'/(s + \\bar d_4)` on level track (``A = 0``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ipeep.curves.unbalance import check_curve, track_angle
from ipeep.curves.vehicle import LOAD_VECTOR_LIMIT_LOOSE_M, CurveVehicle, LumpedCarbody, SeriesModel, lumped_carbody
from ipeep.errors import ConvergenceError, InputError
from ipeep.units import G0_M_PER_S2, MPH_M_PER_S

REPORT_SPEED_TOLERANCE_M_PER_S = 0.5 * MPH_M_PER_S
"""The report's convergence test: iterate until two consecutive speeds agree within 0.5 mph [m/s]."""
MAX_ITERATIONS = 200
"""Bound on every fixed-point iteration of this module."""
DEFAULT_G_MAX = 0.1
"""Passenger lateral acceleration limit [g] (sec. B.2: the 0.1 g comfort criterion)."""

Array = NDArray[np.float64]


def secondary_lateral_stroke(force_n: ArrayLike, stiffness_n_per_m: ArrayLike, stop_clearance_m: ArrayLike,
                             stop_stiffness_n_per_m: ArrayLike) -> Array:
    """Lateral stroke of the secondary suspension of one truck with bump stops.

    .. math:: \\delta = \\min\\left(\\frac{|f|}{K_{xs}}, X_{CM}\\right)
              + \\frac{\\max(|f| - K_{xs}X_{CM},\\, 0)}{K_{stop}}

    The stop stiffness engages exactly when the stroke reaches :math:`X_{CM}`.

    Parameters
    ----------
    force_n : float or array
        Lateral force through the secondary of one truck [N].
    stiffness_n_per_m : float or array
        Secondary lateral stiffness :math:`K_{xs}` per truck [N/m].
    stop_clearance_m : float or array
        Free stroke :math:`X_{CM}` [m]; ``inf`` for no stops.
    stop_stiffness_n_per_m : float or array
        Stiffness of the engaged stops [N/m]; ``inf`` for rigid stops.

    References
    ----------
    Report, appendix B, text after eq. (B-24) (secondary suspension stops).
    """
    f = np.abs(np.asarray(force_n, dtype=float))
    k = np.asarray(stiffness_n_per_m, dtype=float)
    x_cm = np.asarray(stop_clearance_m, dtype=float)
    excess = np.maximum(f - k * x_cm, 0.0)
    return np.minimum(f / k, x_cm) + excess / np.asarray(stop_stiffness_n_per_m, dtype=float)


def secondary_lateral_compliance(force_n: ArrayLike, stiffness_n_per_m: ArrayLike, stop_clearance_m: ArrayLike,
                                 stop_stiffness_n_per_m: ArrayLike) -> Array:
    """Secant compliance :math:`\\delta/|f|` of the secondary lateral suspension with stops [m/N].

    This is the report's "altered lateral spring constant" (as a compliance, so rigid stops are 0): the
    :math:`K_{xs}` for which the linear spring gives the stroke of :func:`secondary_lateral_stroke`. It equals
    :math:`1/K_{xs}` until the stroke reaches :math:`X_{CM}`.

    Parameters
    ----------
    force_n, stiffness_n_per_m, stop_clearance_m, stop_stiffness_n_per_m
        As for :func:`secondary_lateral_stroke` (N, N/m, m, N/m).

    Returns
    -------
    array
        Compliance [m/N].

    References
    ----------
    Report, appendix B, text after eq. (B-24): eq. (B-10) solved for :math:`K_{xs}` with the stroke at its limit.
    """
    f = np.abs(np.asarray(force_n, dtype=float))
    stroke = secondary_lateral_stroke(f, stiffness_n_per_m, stop_clearance_m, stop_stiffness_n_per_m)
    return np.where(f > 0, stroke / np.where(f > 0, f, 1.0), 1.0 / np.asarray(stiffness_n_per_m, dtype=float))


def active_tilt_angle(unbalance_over_gauge: ArrayLike, compensation: ArrayLike, max_angle_rad: ArrayLike) -> Array:
    """Active roll angle :math:`\\phi_A` [rad] of a tilt system at an unbalance, eq. (B-24): the one tilt model of
    appendix B (:func:`tilt_angle`) and appendix C (:func:`ipeep.curving.truck.body_loads`).

    .. math:: \\phi_A = \\mathrm{clip}\\left(c\\,\\frac{U}{G},\\ 0,\\ \\phi_{A,max}\\right)

    The tilt cancels the fraction ``c`` (the compensation, 1 for the report) of the carbody's lateral
    acceleration :math:`U/G` [g]; sec. 2.5's "degrees about equal to the unbalance in inches" is this with
    c = 1 and G near 57.3 in. No tilt below the balancing speed (U < 0).

    Parameters
    ----------
    unbalance_over_gauge : float or array
        :math:`U/G` [-], unbalance over effective gauge (eq. B-1).
    compensation : float or array
        c [-], fraction of the demand the system applies.
    max_angle_rad : float or array
        :math:`\\phi_{A,max}` [rad], the tilt system's range.

    References
    ----------
    Report, appendix B, eq. (B-24) with U from eq. (B-1); sec. 2.5.
    """
    demand = np.asarray(compensation, dtype=float) * np.asarray(unbalance_over_gauge, dtype=float)
    return np.clip(demand, 0.0, np.asarray(max_angle_rad, dtype=float))


def tilt_angle(v: CurveVehicle, q: ArrayLike, sin_theta: ArrayLike) -> Array:
    """Active roll angle :math:`\\phi_A` [rad] at the unbalance of the speed, eq. (B-24)
    (:func:`active_tilt_angle` with the vehicle's compensation and range).

    .. math:: \\phi_A = \\mathrm{clip}\\left(c\\,\\frac{U}{G},\\ 0,\\ \\phi_{A,max}\\right), \\qquad
              \\frac{U}{G} = \\frac{q}{\\sqrt{1 + q^2}} - \\sin\\theta

    with ``c`` the tilt compensation (1 for the report). No tilt below the balancing speed.

    Parameters
    ----------
    v : CurveVehicle
        Vehicle (its tilt fields).
    q : float or array
        :math:`V^2/(R g_0)` [-].
    sin_theta : float or array
        :math:`E/G` [-].

    References
    ----------
    Report, appendix B, eq. (B-24) with U from eq. (B-1); sec. 2.5 (roll angle in degrees about equal to the
    unbalance in inches).
    """
    q = np.asarray(q, dtype=float)
    u_over_g = q / np.sqrt(1.0 + q * q) - np.asarray(sin_theta, dtype=float)
    return active_tilt_angle(u_over_g, v.tilt_compensation, v.tilt_max_angle_rad)


def tilt_displacement(v: CurveVehicle, tilt_angle_rad: ArrayLike) -> Array:
    """Inward displacement of the carbody centre of gravity by the active tilt, eq. (B-23) [m].

    .. math:: X_A = \\phi_A (d_4 - d_6)

    Zero when the roll centre is at the centre of gravity; positive (inward) when it is below.

    Parameters
    ----------
    v : CurveVehicle
        Vehicle (its cg height :math:`d_4` and tilt roll centre height :math:`d_6`).
    tilt_angle_rad : float or array
        Active roll angle :math:`\\phi_A` [rad] (:func:`tilt_angle`).

    Returns
    -------
    array
        Displacement [m], inward positive.

    References
    ----------
    Report, appendix B, eq. (B-23).
    """
    return np.asarray(tilt_angle_rad, dtype=float) * (np.asarray(v.carbody_cg_height_m)
                                                      - np.asarray(v.tilt_roll_centre_height_m))


class _CurveState:
    """Geometry of a set of curves and the speed-dependent suspension state of a vehicle on them."""

    def __init__(self, v: CurveVehicle, radius_m: ArrayLike, superelevation_m: ArrayLike, gauge_m: ArrayLike,
                 series: SeriesModel):
        check_curve(radius_m, superelevation_m, gauge_m)
        self.v = v
        self.series = series
        self.radius = np.asarray(radius_m, dtype=float)
        theta = track_angle(superelevation_m, gauge_m)
        self.sin_t, self.cos_t, self.tan_t = np.sin(theta), np.cos(theta), np.tan(theta)
        self.theta = theta
        self.carbody_share = np.asarray(v.carbody_mass_kg) / (np.asarray(v.carbody_mass_kg)
                                                              + 2.0 * np.asarray(v.truck_frame_mass_kg))

    def speed(self, q: Array) -> Array:
        return np.sqrt(np.maximum(q, 0.0) * G0_M_PER_S2 * self.radius)

    def lateral_force_per_weight(self, q: Array) -> Array:
        """:math:`F/\\bar W_c = q\\cos\\theta - \\sin\\theta` [-]."""
        return q * self.cos_t - self.sin_t

    def carbody(self, q: Array) -> LumpedCarbody:
        """The lumped carbody with the secondary's secant compliance at the lateral force of ``q``."""
        v = self.v
        force = 0.5 * np.asarray(v.carbody_mass_kg) * G0_M_PER_S2 * self.lateral_force_per_weight(q)
        compliance = secondary_lateral_compliance(force, v.secondary_lateral_stiffness_n_per_m,
                                                  v.stop_clearance_m, v.stop_stiffness_n_per_m)
        return lumped_carbody(v, compliance, self.series)

    def tilt_shift(self, q: Array) -> Array:
        """Inward shift of the lumped centre of gravity by the tilt, :math:`(W_c/\\bar W_c) X_A` [m]."""
        return self.carbody_share * tilt_displacement(self.v, tilt_angle(self.v, q, self.sin_t))


def _iterate(step: Callable[[Array], Array], q0: Array, state: _CurveState, tol: float, max_iter: int,
             what: str) -> Array:
    """Fixed-point iteration on q until two consecutive speeds agree within ``tol`` [m/s] everywhere."""
    if not tol > 0:
        raise InputError(f"speed tolerance must be positive (got {tol!r} m/s)", field="tol_m_per_s")
    q = q0
    speed = state.speed(q)
    change = np.full(np.shape(speed), np.inf)
    for _ in range(max_iter):
        q_new = step(q)
        speed_new = state.speed(q_new)
        change = np.abs(speed_new - speed)
        if np.all(change <= tol):
            return q_new
        q, speed = q_new, speed_new
    unsettled = ~(change <= tol)
    finite = np.isfinite(change) & unsettled
    how = (f"speeds still change by {float(np.max(change[unsettled])) / MPH_M_PER_S:.2f} mph"
           if finite.sum() == unsettled.sum() else "speeds are not finite")
    raise ConvergenceError(f"{what}: {how} after {max_iter} iterations (tolerance {tol / MPH_M_PER_S:.2f} mph); "
                           "check the suspension data (a very soft roll suspension or a tilt roll centre below "
                           "the rails)", unsettled=tuple(int(i) for i in np.argwhere(unsettled)[0]))


def _result(values: Array, *inputs: ArrayLike) -> Array | float:
    if all(np.ndim(x) == 0 for x in inputs):
        return float(np.squeeze(values))
    return values


def _one_third_q(state: _CurveState, carbody: LumpedCarbody, x_prime: Array) -> Array:
    """The physical root of (B-17)-(B-21) for q = F_c / W̄_c (clamped at 0 when no speed satisfies the rule)."""
    s = carbody.displacement_per_force_m_per_n * carbody.weight_n * state.cos_t
    d4 = carbody.cg_height_m
    t = state.tan_t
    a = s * t
    b = s * (1.0 - t * t) + d4 - x_prime * t
    c = -(x_prime + (s + d4) * t)
    q = -2.0 * c / (b + np.sqrt(b * b - 4.0 * a * c))
    return np.maximum(q, 0.0)


def one_third_rule_speed(v: CurveVehicle, radius_m: ArrayLike, superelevation_m: ArrayLike, gauge_m: ArrayLike, *,
                         limit_m: float = LOAD_VECTOR_LIMIT_LOOSE_M,
                         tol_m_per_s: float = REPORT_SPEED_TOLERANCE_M_PER_S,
                         max_iter: int = MAX_ITERATIONS, series: SeriesModel = "exact") -> Array | float:
    """Highest speed at which the carbody load vector stays within ``limit_m`` of the track centre, (B-22).

    .. math:: X_m = X_C + X_v + \\sigma - \\frac{W_c}{\\bar W_c} X_A \\le X_{lim}, \\qquad
              V = \\sqrt{\\frac{F_c R g_0}{\\bar W_c}}

    :math:`X_C` from (B-10), :math:`X_v` from (B-14), the physical root of (B-21) (see the module docstring).
    With active tilt, :math:`\\phi_A` follows the unbalance of the speed (B-24) and shifts the carbody cg inward
    by (B-23), weighted by the carbody's share of the lumped weight because the load vector of (B-15) is that of
    the lumped body; with secondary stops, :math:`K_{xs}` becomes the secant stiffness at the stroke of the speed.
    Both enter one fixed-point iteration on speed that stops when two consecutive speeds agree within
    ``tol_m_per_s`` (the report's 0.5 mph by default). Without tilt and stops it returns the closed-form root.

    Parameters
    ----------
    v : CurveVehicle
        Vehicle (floats, or stacked arrays of shape ``(n, 1)`` from :func:`~ipeep.curves.vehicle.stack_vehicles`).
    radius_m : float or array
        Curve radius ``R`` [m].
    superelevation_m : float or array
        Superelevation ``E`` [m], ``0 <= E < G``.
    gauge_m : float or array
        Effective gauge ``G`` [m].
    limit_m : float
        Load-vector limit :math:`X_{lim}` [m] from the track centre (see
        :data:`~ipeep.curves.vehicle.LOAD_VECTOR_LIMITS`).
    tol_m_per_s : float
        Convergence tolerance on consecutive speeds [m/s].
    max_iter : int
        Iteration bound.
    series : {"exact", "report"}
        Forms of (B-6), (B-7) (see :func:`~ipeep.curves.vehicle.lumped_carbody`).

    Returns
    -------
    float or array
        Speed [m/s]; 0 where the load vector is beyond the limit even at standstill.

    Raises
    ------
    InputError
        Bad curve geometry.
    ConvergenceError
        The tilt/stop iteration did not settle within ``max_iter``.

    References
    ----------
    Report, appendix B, eqs. (B-9)-(B-24) and sec. B.2 (the one-third rule).
    """
    state = _CurveState(v, radius_m, superelevation_m, gauge_m, series)
    base = np.asarray(limit_m, dtype=float) - np.asarray(v.flange_clearance_m, dtype=float)
    zero = np.zeros(np.broadcast_shapes(np.shape(base), state.radius.shape, state.theta.shape))

    def step(q: Array) -> Array:
        return _one_third_q(state, state.carbody(q), base + state.tilt_shift(q))

    q0 = _one_third_q(state, lumped_carbody(v, series=series), base + zero)
    q = _iterate(step, q0, state, tol_m_per_s, max_iter, "one-third rule speed (tilt and lateral stops)")
    return _result(state.speed(q), radius_m, superelevation_m, gauge_m, v.carbody_mass_kg)


def load_vector_offset(v: CurveVehicle, radius_m: ArrayLike, superelevation_m: ArrayLike, gauge_m: ArrayLike,
                       speed_m_per_s: ArrayLike, *, series: SeriesModel = "exact") -> Array | float:
    """Lateral distance :math:`X_m` [m] of the load vector from the track centre at a speed, (B-15) with (B-23).

    .. math:: X_m = \\mathrm{COEFF}\\,F + \\bar d_4\\,\\frac{q - \\tan\\theta}{1 + q\\tan\\theta} + \\sigma
              - \\frac{W_c}{\\bar W_c}\\phi_A (d_4 - d_6)

    Parameters
    ----------
    v : CurveVehicle
        Vehicle (floats or stacked arrays).
    radius_m, superelevation_m, gauge_m : float or array
        ``R``, ``E``, ``G`` [m].
    speed_m_per_s : float or array
        Speed ``V`` [m/s].
    series : {"exact", "report"}
        Forms of (B-6), (B-7).

    Returns
    -------
    float or array
        Offset [m] from the track centre, outward positive.

    References
    ----------
    Report, appendix B, eqs. (B-10), (B-14), (B-15), (B-23).
    """
    state = _CurveState(v, radius_m, superelevation_m, gauge_m, series)
    q = np.asarray(speed_m_per_s, dtype=float) ** 2 / (G0_M_PER_S2 * state.radius)
    body = state.carbody(q)
    x_c = body.displacement_per_force_m_per_n * body.weight_n * state.lateral_force_per_weight(q)
    x_v = body.cg_height_m * (q - state.tan_t) / (1.0 + q * state.tan_t)
    x_m = x_c + x_v + np.asarray(v.flange_clearance_m) - state.tilt_shift(q)
    return _result(x_m, radius_m, superelevation_m, gauge_m, speed_m_per_s, v.carbody_mass_kg)


def carbody_angle(v: CurveVehicle, radius_m: ArrayLike, superelevation_m: ArrayLike, gauge_m: ArrayLike,
                  speed_m_per_s: ArrayLike, *, series: SeriesModel = "exact") -> Array | float:
    """Inclination of the carbody floor from the horizontal, :math:`\\theta - \\phi + \\phi_A` [rad].

    :math:`\\phi` is the suspension roll of (B-9) (outward), :math:`\\phi_A` the active tilt of (B-24) (inward).

    Parameters
    ----------
    v, radius_m, superelevation_m, gauge_m, speed_m_per_s, series
        As for :func:`load_vector_offset` (SI: m, m/s).

    Returns
    -------
    float or array
        Angle [rad], positive with the floor banked toward the centre of the curve.

    References
    ----------
    Report, appendix B, eqs. (B-9), (B-24), (B-25).
    """
    state = _CurveState(v, radius_m, superelevation_m, gauge_m, series)
    q = np.asarray(speed_m_per_s, dtype=float) ** 2 / (G0_M_PER_S2 * state.radius)
    angle = _body_angle(state, q)
    return _result(angle, radius_m, superelevation_m, gauge_m, speed_m_per_s, v.carbody_mass_kg)


def _body_angle(state: _CurveState, q: Array) -> Array:
    body = state.carbody(q)
    roll = body.roll_per_force_rad_per_n * body.weight_n * state.lateral_force_per_weight(q)
    return state.theta - roll + tilt_angle(state.v, q, state.sin_t)


def passenger_lateral_acceleration(v: CurveVehicle, radius_m: ArrayLike, superelevation_m: ArrayLike,
                                   gauge_m: ArrayLike, speed_m_per_s: ArrayLike, *,
                                   series: SeriesModel = "exact") -> Array | float:
    """Lateral acceleration on a passenger, parallel to the carbody floor, in units of g [-].

    .. math:: \\frac{a_y}{g_0} = \\frac{V^2}{R g_0}\\cos\\beta - \\sin\\beta, \\qquad \\beta = \\theta - \\phi + \\phi_A

    Parameters
    ----------
    v, radius_m, superelevation_m, gauge_m, speed_m_per_s, series
        As for :func:`load_vector_offset` (SI: m, m/s).

    Returns
    -------
    float or array
        Acceleration [g], outward positive.

    References
    ----------
    Report, appendix B, eq. (B-25) (which is this expression solved for V at :math:`a_y = g_{max} g_0`).
    """
    state = _CurveState(v, radius_m, superelevation_m, gauge_m, series)
    q = np.asarray(speed_m_per_s, dtype=float) ** 2 / (G0_M_PER_S2 * state.radius)
    beta = _body_angle(state, q)
    return _result(q * np.cos(beta) - np.sin(beta), radius_m, superelevation_m, gauge_m, speed_m_per_s,
                   v.carbody_mass_kg)


def passenger_acceleration_speed(v: CurveVehicle, radius_m: ArrayLike, superelevation_m: ArrayLike,
                                 gauge_m: ArrayLike, *, g_max: float = DEFAULT_G_MAX,
                                 tol_m_per_s: float = REPORT_SPEED_TOLERANCE_M_PER_S, max_iter: int = MAX_ITERATIONS,
                                 series: SeriesModel = "exact") -> Array | float:
    """Speed at which the passenger feels ``g_max`` of lateral acceleration, eq. (B-25).

    .. math:: V = \\left[\\frac{R g_0\\,(g_{max} + \\sin(\\theta - \\phi + \\phi_A))}
              {\\cos(\\theta - \\phi + \\phi_A)}\\right]^{1/2}

    Iterated on the carbody roll angle: start from the rigid carbody (:math:`\\phi = \\phi_A = 0`), evaluate the
    roll :math:`\\phi` of (B-9) (with the secant secondary stiffness if the stops are reached) and the tilt
    :math:`\\phi_A` of (B-24) at the speed, and repeat until two consecutive speeds agree within ``tol_m_per_s``.

    Parameters
    ----------
    v : CurveVehicle
        Vehicle (floats or stacked arrays).
    radius_m, superelevation_m, gauge_m : float or array
        ``R``, ``E``, ``G`` [m].
    g_max : float
        Lateral acceleration limit on the passenger [g], ``0 <= g_max < 1`` (default 0.1).
    tol_m_per_s : float
        Convergence tolerance on consecutive speeds [m/s].
    max_iter : int
        Iteration bound.
    series : {"exact", "report"}
        Forms of (B-6), (B-7).

    Returns
    -------
    float or array
        Speed [m/s].

    Notes
    -----
    In this 2-DOF model the secondary stops change the roll of (B-9) only through the effective height
    :math:`\bar d_3`: a stiffer (stopped) secondary moves it toward the primary lateral spring, which for the
    usual :math:`d_1 < d_3` slightly *increases* the roll and lowers this speed. Sec. B.2 says the stops raise
    both speeds; the report does not show how, and the one-third speed is the one they do raise here.

    Raises
    ------
    InputError
        Bad curve geometry or ``g_max``.
    ConvergenceError
        The roll iteration does not settle (a roll suspension so soft that roll grows faster than speed).

    References
    ----------
    Report, appendix B, eq. (B-25) and sec. B.2 (the 0.1 g comfort criterion).
    """
    if not 0.0 <= g_max < 1.0:
        raise InputError(f"g_max must lie in [0, 1) g (got {g_max!r})", field="g_max")
    state = _CurveState(v, radius_m, superelevation_m, gauge_m, series)

    def from_angle(beta: Array) -> Array:
        return (g_max + np.sin(beta)) / np.cos(beta)

    def step(q: Array) -> Array:
        return from_angle(_body_angle(state, q))

    shape = np.broadcast_shapes(state.theta.shape, np.shape(v.carbody_mass_kg))
    q0 = from_angle(np.broadcast_to(state.theta, shape))
    q = _iterate(step, q0, state, tol_m_per_s, max_iter, "passenger lateral acceleration speed (carbody roll)")
    return _result(state.speed(q), radius_m, superelevation_m, gauge_m, v.carbody_mass_kg)
