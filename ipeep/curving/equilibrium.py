"""The formulas of the truck equilibrium (appendix C), written once for one problem or for a batch.

Every function here takes its per-problem quantities as *columns*: a Python float for one problem (the single
solution of :meth:`ipeep.curving.truck.TruckModel.solve`, which pays no numpy overhead) or a 1-D numpy array
with one entry per problem (:meth:`~ipeep.curving.truck.TruckModel.solve_batch`). The few operations that differ
between the two (a selection, a guarded quotient, a square root) go through the ``xp`` argument, :data:`SCALAR`
or :data:`ARRAY`; everything else is the same IEEE arithmetic in the same order, so a problem solved alone and
the same problem inside a batch agree bit for bit. The one exception is the adhesion iteration of a single problem,
:func:`iterate_one`: its steps (:func:`creep_sums` to :func:`next_scale`) written out on local floats, the same
operations without a function call or a tuple per step, which halves the time of one truck solution (issue 17);
the tests compare it with the batch's steps bit for bit.

The seven equations ``A q = r`` of (C-1)-(C-7) are solved by condensation. The truck-frame block ``T`` of the
suspension matrix (``x_t, psi_t, phi_t``) carries no wheel/rail term, so it is eliminated once per truck model:

.. math::

    (S_{ww} - S_{wt} T^{-1} S_{tw} + D)\\, w = r_w - S_{wt} T^{-1} r_t, \\qquad
    t = T^{-1} (r_t - S_{tw} w),

with ``w = (x_a1, psi_a1, x_a2, psi_a2)`` and ``D`` the wheel/rail terms (creep, gravitational stiffness,
flange contact), which act on each wheelset's own two equations. The constant matrices are computed in exact
(integer) arithmetic and rounded once (the truck block is stiff and ``S_ww - S_wt T^{-1} S_tw`` nearly singular, so
floating-point products would cancel), and the 4 x 4 system left is solved by its 2 x 2 blocks with one step of
iterative refinement.

References
----------
Report sec. 2.5 and appendix C, eqs. (C-1)-(C-10); G. H. Golub and C. F. Van Loan, *Matrix Computations*,
4th ed., 2013, secs. 3.2.10 (the Schur complement) and 3.5.3 (iterative refinement).
"""

from __future__ import annotations

import math
import sys
from functools import lru_cache
from types import SimpleNamespace
from typing import Any, NamedTuple

import numpy as np

from ipeep.units import G0_M_PER_S2

ADHESION_TOLERANCE = 1e-8
"""Relative change of the creep scale factors at which the adhesion iteration stops."""
FLANGE_ORDER = ((0, 0), (0, 1), (0, -1), (1, 0), (1, 1), (1, -1), (-1, 0), (-1, 1), (-1, -1))
"""Flanging configurations (front axle, rear axle; 1 outer rail, -1 inner, 0 none) in the order they are tried."""

_W = (0, 1, 2, 3)  # x_a1, psi_a1, x_a2, psi_a2 in the report's DOF order
_T = (4, 5, 6)  # x_t, psi_t, phi_t


def _where_scalar(cond: bool, a: float, b: float) -> float:
    return a if cond else b


def _quotient_scalar(cond: bool, num: float, den: float, default: float) -> float:
    return num / den if cond else default


def _quotient_array(cond: np.ndarray, num: Any, den: Any, default: float) -> np.ndarray:
    return np.where(cond, num / np.where(cond, den, 1.0), default)


def _pick_array(values: tuple, index: Any) -> Any:
    if isinstance(index, int):  # one flanging state for every problem
        return values[index]
    if all(isinstance(v, float) for v in values):  # one truck model's constants
        return np.asarray(values)[index]
    return np.choose(index, values)


SCALAR = SimpleNamespace(sqrt=math.sqrt, cbrt=math.cbrt, where=_where_scalar, maximum=max, minimum=min,
                         quotient=_quotient_scalar, pick=lambda values, index: values[index])
"""Operations on one problem's columns (Python floats)."""
ARRAY = SimpleNamespace(sqrt=np.sqrt, cbrt=np.cbrt, where=np.where, maximum=np.maximum, minimum=np.minimum,
                        quotient=_quotient_array, pick=_pick_array)
"""The same operations on a batch's columns (numpy arrays, one entry per problem)."""


class Constants(NamedTuple):
    """What one truck model contributes to every problem: wheel/rail data and the condensed suspension.

    Matrices are tuples of rows of Python floats; ``rows[i]`` lists the columns where row ``i`` of the
    suspension matrix is not zero.
    """

    a1: float  # half gauge of the contact points [m]
    lam: float  # conicity [-]
    r0: float  # wheel radius [m]
    kr: float  # lateral rail stiffness [N/m]
    sigma: float  # flange clearance [m]
    mu: float  # friction coefficient [-]
    f11: float  # reduced Kalker coefficients at the nominal wheel load [N], [N], [N m]
    f22: float
    f23: float
    nominal_wheel_load: float  # [N]
    centre_plate_offset: float  # b_5 - b_4 [m]
    levers: tuple[float, float, float]  # d_3 - d_2, d_4 - d_2, d_5 - d_2 [m]
    suspension: tuple[tuple[float, ...], ...]  # S, 7 x 7
    rows: tuple[tuple[int, ...], ...]
    curvature_load: tuple[float, ...]  # S c per unit curvature (7)
    condensed: tuple[tuple[float, ...], ...]  # K = S_ww - S_wt T^-1 S_tw, 4 x 4
    to_wheelsets: tuple[tuple[float, ...], ...]  # S_wt T^-1, 4 x 3
    truck_inverse: tuple[tuple[float, ...], ...]  # T^-1, 3 x 3
    from_wheelsets: tuple[tuple[float, ...], ...]  # T^-1 S_tw, 3 x 4
    coupling: tuple[float, ...]  # K's front-rear blocks, row-major: K[0:2, 2:4] then K[2:4, 0:2]
    yaw_creep: float  # -a_1 lambda / r_0 [m]
    flange_load: float  # K_r sigma [N]


def constants(params: Any, suspension_matrix: np.ndarray, curvature_load: np.ndarray, f11_n: float, f22_n: float,
              f23_nm: float, nominal_wheel_load_n: float) -> Constants:
    """The per-truck constants of the equilibrium: the suspension condensed onto the wheelset DOFs.

    Parameters
    ----------
    params : TruckParams
        Truck parameters (:class:`ipeep.curving.truck.TruckParams`).
    suspension_matrix : ndarray, shape (7, 7)
        Suspension stiffness matrix :math:`S = \\sum k B^T B` of (C-1)-(C-7) [N/m, N, N m].
    curvature_load : ndarray, shape (7,)
        Suspension constant terms per unit curvature, :math:`\\sum k B^T c` [N m, N m^2].
    f11_n, f22_n, f23_nm : float
        Kalker's coefficients at the nominal wheel load [N, N, N m], before the ``creep_reduction`` factor.
    nominal_wheel_load_n : float
        Wheel load at which they were computed [N].

    Returns
    -------
    Constants

    References
    ----------
    Report eqs. (C-1)-(C-7); Golub & Van Loan (2013), sec. 3.2.10 (the Schur complement).
    """
    p = params
    s = np.asarray(suspension_matrix, dtype=float)
    suspension = tuple(map(tuple, s.tolist()))
    condensed, to_wheelsets, inverse, from_wheelsets = _condensation(suspension)
    d2 = p.truck_frame_cg_height_m
    return Constants(  # Python floats throughout: a numpy scalar would slow every operation on one problem
        a1=float(p.half_gauge_m), lam=float(p.conicity), r0=float(p.wheel_radius_m),
        kr=float(p.rail_lateral_stiffness_n_per_m), sigma=float(p.flange_clearance_m),
        mu=float(p.friction_coefficient), f11=float(p.creep_reduction * f11_n), f22=float(p.creep_reduction * f22_n),
        f23=float(p.creep_reduction * f23_nm), nominal_wheel_load=float(nominal_wheel_load_n),
        centre_plate_offset=float(p.centre_plate_offset_m),
        levers=(float(p.carbody_cg_height_m - d2), float(p.d4 - d2), float(p.buff_height_m - d2)),
        suspension=suspension,
        rows=tuple(tuple(j for j, x in enumerate(row) if x != 0.0) for row in suspension),
        curvature_load=tuple(np.asarray(curvature_load, dtype=float).tolist()),
        condensed=condensed, to_wheelsets=to_wheelsets, truck_inverse=inverse, from_wheelsets=from_wheelsets,
        coupling=(condensed[0][2], condensed[0][3], condensed[1][2], condensed[1][3], condensed[2][0],
                  condensed[2][1], condensed[3][0], condensed[3][1]),
        yaw_creep=-float(p.half_gauge_m) * float(p.conicity) / float(p.wheel_radius_m),
        flange_load=float(p.rail_lateral_stiffness_n_per_m) * float(p.flange_clearance_m))


@lru_cache(maxsize=64)
def _condensation(s: tuple[tuple[float, ...], ...]) -> tuple:
    """:math:`S_{ww} - S_{wt} T^{-1} S_{tw}`, :math:`S_{wt} T^{-1}`, :math:`T^{-1}` and :math:`T^{-1} S_{tw}`, exact.

    Every float is an integer over a power of two, so with all entries over a common power ``D`` the four
    matrices are integer polynomials over ``D det T`` (the inverse is the adjugate over the determinant); each is
    computed in Python's integers and rounded once to the nearest float (``int / int`` rounds correctly). Kept
    per matrix: the leading and trailing trucks of a vehicle have the same suspension matrix.
    """
    ratios = [[x.as_integer_ratio() for x in row] for row in s]
    scale = max(den for row in ratios for _, den in row)
    m = [[num * (scale // den) for num, den in row] for row in ratios]
    (a, b, c), (d, e, g), (h, k, l_) = ([m[i][j] for j in _T] for i in _T)
    adj = [[e * l_ - g * k, c * k - b * l_, b * g - c * e],
           [g * h - d * l_, a * l_ - c * h, c * d - a * g],
           [d * k - e * h, b * h - a * k, a * e - b * d]]
    det = a * adj[0][0] + b * adj[1][0] + c * adj[2][0]
    to_w = [[sum(m[i][_T[n]] * adj[n][j] for n in range(3)) for j in range(3)] for i in _W]
    from_w = [[sum(adj[i][n] * m[_T[n]][j] for n in range(3)) for j in _W] for i in range(3)]
    condensed = [[m[i][j] * det - sum(to_w[r][n] * m[_T[n]][j] for n in range(3)) for j in _W]
                 for r, i in enumerate(_W)]
    return (tuple(tuple(x / (scale * det) for x in row) for row in condensed),
            tuple(tuple(x / det for x in row) for row in to_w),
            tuple(tuple(scale * x / det for x in row) for row in adj),
            tuple(tuple(x / det for x in row) for row in from_w))


class Problem(NamedTuple):
    """One problem's (or a batch's) columns that stay fixed through the adhesion iteration.

    Wheel tuples are ordered front outer, front inner, rear outer, rear inner; axle tuples front, rear.
    """

    radius: Any  # R [m]
    curvature: Any  # 1/R [1/m]
    normal: tuple  # wheel loads N [N] (4)
    f11: tuple  # reduced creep coefficients at the wheel loads [N] (4)
    f22: tuple
    f23: tuple  # [N m]
    wheel_capacity: tuple  # mu max(N, 0) [N] (4)
    axle_capacity: tuple  # mu W [N] (2)
    transfer: tuple  # N_o - N_i [N] (2)
    stiffness_load: tuple  # axle load of the gravitational stiffness, W or 0 [N] (2)
    gravity_terms: tuple  # W lambda / a_1 on x_a, -W lambda a_1 on psi_a, per wheelset (4, ``w`` order)
    diagonal: tuple  # condensed diagonal plus the gravity terms (4)
    creep_curvature: Any  # -a_1^2 / R [m]
    rhs: tuple  # right-hand side of (C-1)-(C-7) without the creep and flange terms (7)
    reduced_rhs: tuple  # r_w - S_wt T^-1 r_t (4)
    truck_part: tuple  # T^-1 r_t (3)


def problem(xp: Any, c: Constants, normal: tuple, truck_load: Any, truck_lateral: Any, carbody_lateral: Any,
            wind: Any, buff_lateral: Any, wheelset_lateral: Any, radius: Any, yaw_torque: float,
            gravitational_stiffness: bool) -> Problem:
    """The fixed part of the equations of one problem (floats) or of a batch (arrays).

    Creep coefficients at each wheel load (the contact ellipse keeps its shape, its axes scale with
    :math:`N^{1/3}`): :math:`f_{11}, f_{22} \\propto N^{2/3}`, :math:`f_{23} \\propto N`; zero for an unloaded
    wheel. The right-hand side of (C-1)-(C-7): suspension constants :math:`-S c / R`, the carbody load on the truck
    :math:`\\tfrac12 (P_c + F_N + 2F_{BL})` and :math:`P_t` on ``x_t``, its moment about the centre plate and
    TORQS on ``psi_t``, the carbody moments on ``phi_t``, and :math:`P_a - (N_o - N_i)\\lambda` on each ``x_a``;
    the gravitational stiffness :math:`W\\lambda/a_1` and :math:`-W\\lambda a_1` on each wheelset's diagonal.

    Parameters
    ----------
    xp : SimpleNamespace
        :data:`SCALAR` or :data:`ARRAY`.
    c : Constants
        The truck's constants.
    normal : tuple of 4 columns
        Wheel loads [N].
    truck_load, truck_lateral, carbody_lateral, wind, buff_lateral, wheelset_lateral : column
        :math:`\\tfrac12 (P_c + F_N + 2F_{BL})`, :math:`P_t`, :math:`P_c`, :math:`F_N`, :math:`F_{BL}`, :math:`P_a`
        of :class:`~ipeep.curving.truck.BodyLoads` [N].
    radius : column
        Curve radius [m].
    yaw_torque : float
        TORQS [N m].
    gravitational_stiffness : bool
        Include the gravitational stiffness terms.

    Returns
    -------
    Problem

    References
    ----------
    Report eqs. (C-1)-(C-9); Kalker (1967) (creep coefficients); Wickens (1965) (gravitational stiffness).
    """
    curvature = 1.0 / radius
    f11, f22, f23, capacity = [], [], [], []
    maximum, cbrt, nominal, c11, c22, c23, mu = xp.maximum, xp.cbrt, c.nominal_wheel_load, c.f11, c.f22, c.f23, c.mu
    for n in normal:
        positive = maximum(n, 0.0)
        ratio = positive / nominal
        root = cbrt(ratio)
        square = root * root
        f11.append(c11 * square)
        f22.append(c22 * square)
        f23.append(c23 * ratio)
        capacity.append(mu * positive)
    n0, n1, n2, n3 = normal
    axle_w = (n0 + n1, n2 + n3)
    transfer = (n0 - n1, n2 - n3)
    stiff = axle_w if gravitational_stiffness else (0.0 * axle_w[0], 0.0 * axle_w[1])
    lam, a1 = c.lam, c.a1
    gravity = (stiff[0] * lam / a1, -stiff[0] * lam * a1, stiff[1] * lam / a1, -stiff[1] * lam * a1)
    load = c.curvature_load
    d_c, d_w, d_b = c.levers
    rhs = (-load[0] * curvature + (wheelset_lateral - transfer[0] * lam), -load[1] * curvature,
           -load[2] * curvature + (wheelset_lateral - transfer[1] * lam), -load[3] * curvature,
           -load[4] * curvature + (truck_load + truck_lateral),
           -load[5] * curvature + (-truck_load * c.centre_plate_offset + yaw_torque),
           -load[6] * curvature - 0.5 * (carbody_lateral * d_c + wind * d_w + 2.0 * buff_lateral * d_b))
    r4, r5, r6 = rhs[4], rhs[5], rhs[6]
    g0, g1, g2, g3 = c.to_wheelsets
    reduced = (rhs[0] - (g0[0] * r4 + g0[1] * r5 + g0[2] * r6), rhs[1] - (g1[0] * r4 + g1[1] * r5 + g1[2] * r6),
               rhs[2] - (g2[0] * r4 + g2[1] * r5 + g2[2] * r6), rhs[3] - (g3[0] * r4 + g3[1] * r5 + g3[2] * r6))
    t0, t1, t2 = c.truck_inverse
    truck_part = (t0[0] * r4 + t0[1] * r5 + t0[2] * r6, t1[0] * r4 + t1[1] * r5 + t1[2] * r6,
                  t2[0] * r4 + t2[1] * r5 + t2[2] * r6)
    k = c.condensed
    return Problem(
        radius=radius, curvature=curvature, normal=tuple(normal), f11=tuple(f11), f22=tuple(f22), f23=tuple(f23),
        wheel_capacity=tuple(capacity), axle_capacity=(c.mu * axle_w[0], c.mu * axle_w[1]), transfer=transfer,
        stiffness_load=stiff, gravity_terms=gravity,
        diagonal=(k[0][0] + gravity[0], k[1][1] + gravity[1], k[2][2] + gravity[2], k[3][3] + gravity[3]),
        creep_curvature=-c.a1 * c.a1 * curvature, rhs=rhs, reduced_rhs=reduced, truck_part=truck_part)


def creep_sums(p: Problem, scale: tuple) -> tuple:
    """Each axle's scaled creep coefficients summed over its two wheels: ``(f11_1, f22_1, f11_2, f22_2)`` [N].

    Parameters
    ----------
    p : Problem
        The problem(s).
    scale : tuple of 4 columns
        Factors on the creep coefficients from the adhesion limit [-].

    Returns
    -------
    tuple of 4 columns
        :math:`f_{11,o} + f_{11,i}` and :math:`f_{22,o} + f_{22,i}` of the front, then the rear axle.

    References
    ----------
    Report eqs. (C-4)-(C-7) (creep terms).
    """
    f11, f22 = p.f11, p.f22
    return (f11[0] * scale[0] + f11[1] * scale[1], f22[0] * scale[0] + f22[1] * scale[1],
            f11[2] * scale[2] + f11[3] * scale[3], f22[2] * scale[2] + f22[3] * scale[3])


def wheelset_equations(c: Constants, p: Problem, sums: tuple) -> tuple:
    """The condensed wheelset equations of one adhesion step, before the flange contacts.

    Each wheelset's 2 x 2 block is the condensed suspension plus

    .. math::

        \\begin{pmatrix} W\\lambda/a_1 & f_{22,o} + f_{22,i} \\\\
        -(f_{11,o} + f_{11,i}) a_1\\lambda / r_0 & -W\\lambda a_1 \\end{pmatrix}, \\qquad
        \\Delta r = \\begin{pmatrix} 0 \\\\ -(f_{11,o} + f_{11,i}) a_1^2 / R \\end{pmatrix}

    Parameters
    ----------
    c : Constants
        The truck's constants.
    p : Problem
        The problem(s).
    sums : tuple of 4 columns
        :func:`creep_sums`.

    Returns
    -------
    tuple of 12 columns
        The front block ``a00, a01, a10, a11``, the rear block ``d00, d01, d10, d11`` and the right-hand side
        ``b0 .. b3`` (``w`` order).

    References
    ----------
    Report eqs. (C-4)-(C-7) (wheelset equations with creep and gravitational stiffness).
    """
    s11_1, s22_1, s11_2, s22_2 = sums
    diagonal, k, rhs, yaw, curv = p.diagonal, c.condensed, p.reduced_rhs, c.yaw_creep, p.creep_curvature
    return (diagonal[0], k[0][1] + s22_1, k[1][0] + yaw * s11_1, diagonal[1],
            diagonal[2], k[2][3] + s22_2, k[3][2] + yaw * s11_2, diagonal[3],
            rhs[0], rhs[1] + s11_1 * curv, rhs[2], rhs[3] + s11_2 * curv)


def solve_wheelsets(c: Constants, equations: tuple, config1: Any, config2: Any) -> tuple:
    """Wheelset displacements ``(x_a1, psi_a1, x_a2, psi_a2)`` of the condensed equations for one flanging state.

    Flanging (``c`` = 1 outer rail, -1 inner, 0 none) adds :math:`K_r` to the wheelset's lateral stiffness and
    :math:`c K_r \\sigma` to its right-hand side (eqs. C-6, C-7). The 4 x 4 system is solved by its 2 x 2 blocks
    (the front wheelset eliminated through its inverse, the rear one from the Schur complement), then refined once on
    its residual: the suspension couples the wheelsets almost rigidly in lateral translation, so the Schur complement
    cancels, and the refinement makes the solution as accurate as a pivoted elimination's. A singular system gives
    non-finite displacements (arrays) or :class:`ZeroDivisionError` (floats).

    Parameters
    ----------
    c : Constants
        The truck's constants.
    equations : tuple of 12 columns
        :func:`wheelset_equations`.
    config1, config2 : int or int array
        Flanging state of the front and rear axle.

    Returns
    -------
    tuple of 4 columns
        :math:`x_{a1}, \\psi_{a1}, x_{a2}, \\psi_{a2}` [m, rad].

    References
    ----------
    Report eqs. (C-6), (C-7) (flange contact); Golub & Van Loan (2013), secs. 3.2.10 (block elimination) and
    3.5.3 (iterative refinement).
    """
    a00, a01, a10, a11, d00, d01, d10, d11, b0, b1, b2, b3 = equations
    a00, d00 = a00 + c.kr * (config1 != 0), d00 + c.kr * (config2 != 0)
    b0, b2 = b0 + config1 * c.flange_load, b2 + config2 * c.flange_load
    u00, u01, u10, u11, v00, v01, v10, v11 = c.coupling
    det_a = a00 * a11 - a01 * a10
    x00, x01 = (a11 * u00 - a01 * u10) / det_a, (a11 * u01 - a01 * u11) / det_a
    x10, x11 = (a00 * u10 - a10 * u00) / det_a, (a00 * u11 - a10 * u01) / det_a
    e00, e01 = d00 - (v00 * x00 + v01 * x10), d01 - (v00 * x01 + v01 * x11)
    e10, e11 = d10 - (v10 * x00 + v11 * x10), d11 - (v10 * x01 + v11 * x11)
    factors = (a00, a01, a10, a11, det_a, x00, x01, x10, x11, v00, v01, v10, v11, e00, e01, e10, e11,
               e00 * e11 - e01 * e10)
    x1, psi1, x2, psi2 = _substitute(factors, b0, b1, b2, b3)
    dx1, dpsi1, dx2, dpsi2 = _substitute(factors, b0 - (a00 * x1 + a01 * psi1 + u00 * x2 + u01 * psi2),
                                         b1 - (a10 * x1 + a11 * psi1 + u10 * x2 + u11 * psi2),
                                         b2 - (v00 * x1 + v01 * psi1 + d00 * x2 + d01 * psi2),
                                         b3 - (v10 * x1 + v11 * psi1 + d10 * x2 + d11 * psi2))
    return x1 + dx1, psi1 + dpsi1, x2 + dx2, psi2 + dpsi2


def _substitute(factors: tuple, r0: Any, r1: Any, r2: Any, r3: Any) -> tuple:
    """The solution of the block-factored 4 x 4 system of :func:`solve_wheelsets` for a right-hand side."""
    a00, a01, a10, a11, det_a, x00, x01, x10, x11, v00, v01, v10, v11, e00, e01, e10, e11, det_e = factors
    y0, y1 = (a11 * r0 - a01 * r1) / det_a, (a00 * r1 - a10 * r0) / det_a
    h0, h1 = r2 - (v00 * y0 + v01 * y1), r3 - (v10 * y0 + v11 * y1)
    x2, psi2 = (e11 * h0 - e01 * h1) / det_e, (e00 * h1 - e10 * h0) / det_e
    return y0 - (x00 * x2 + x01 * psi2), y1 - (x10 * x2 + x11 * psi2), x2, psi2


def consistent(xp: Any, c: Constants, x1: Any, x2: Any, config1: Any, config2: Any) -> Any:
    """Whether each flanging wheelset is beyond its clearance and each free one within it.

    Free (0): :math:`|x| \\le \\sigma`; outer rail (1): :math:`x \\ge \\sigma`; inner rail (-1):
    :math:`x \\le -\\sigma`, each to a tolerance of :math:`10^{-12} + 10^{-9}\\sigma`; a non-finite displacement
    (singular equations) is not consistent.

    Parameters
    ----------
    xp : SimpleNamespace
        :data:`SCALAR` or :data:`ARRAY`.
    c : Constants
        The truck's constants.
    x1, x2 : column
        Lateral displacements of the front and rear wheelset [m].
    config1, config2 : int or int array
        Their flanging states.

    Returns
    -------
    bool or bool array

    References
    ----------
    Report sec. 2.5 and eqs. (C-6), (C-7) (flange contact beyond the clearance).
    """
    tol = 1e-12 + 1e-9 * c.sigma
    lo = (-math.inf, -c.sigma - tol, c.sigma - tol)
    hi = (-c.sigma + tol, c.sigma + tol, math.inf)
    return ((x1 >= xp.pick(lo, config1 + 1)) & (x1 <= xp.pick(hi, config1 + 1)) & (abs(x1) < math.inf)
            & (x2 >= xp.pick(lo, config2 + 1)) & (x2 <= xp.pick(hi, config2 + 1)) & (abs(x2) < math.inf))


def creepages(c: Constants, p: Problem, x1: Any, psi1: Any, x2: Any, psi2: Any) -> tuple[tuple, tuple]:
    """Creepages of each wheel in the sense of the force on the rail: longitudinal and lateral.

    The rail-on-wheel forces are :math:`F_x = \\pm f_{11} (\\lambda x/r_0 - a_1/R)` (outer +) and
    :math:`F_y = -f_{22}\\psi`; the forces on the rail are their negatives.

    Parameters
    ----------
    c : Constants
        The truck's constants.
    p : Problem
        The problem(s).
    x1, psi1, x2, psi2 : column
        Wheelset displacements [m, rad].

    Returns
    -------
    tuple of 4 columns, tuple of 4 columns
        Longitudinal and lateral creepage of each wheel [-].

    References
    ----------
    Report eqs. (C-4)-(C-7); Garg & Dukkipati (1984), ch. 5 (creepages of a coned wheelset).
    """
    front = c.lam * x1 / c.r0 - c.a1 * p.curvature
    rear = c.lam * x2 / c.r0 - c.a1 * p.curvature
    return (-front, front, -rear, rear), (psi1, psi1, psi2, psi2)


def adhesion_scale(xp: Any, c: Constants, p: Problem, creep_x: tuple, creep_y: tuple, x1: Any, x2: Any,
                   mode: str) -> tuple:
    """Factors on the creep coefficients of each wheel that keep the creep forces within the adhesion limit.

    ``"axle"`` (the report): the total lateral creep plus gravitational force of each axle is limited to
    :math:`\\mu W`. ``"wheel"`` (Coulomb's limit of Kalker's theory): the resultant creep force of each wheel is
    limited to :math:`\\mu N`. ``"both"``: the smaller factor of the two at each wheel.

    Parameters
    ----------
    xp : SimpleNamespace
        :data:`SCALAR` or :data:`ARRAY`.
    c : Constants
        The truck's constants.
    p : Problem
        The problem(s).
    creep_x, creep_y : tuple of 4 columns
        :func:`creepages` [-].
    x1, x2 : column
        Wheelset lateral displacements [m].
    mode : {"both", "axle", "wheel"}
        The adhesion limit.

    Returns
    -------
    tuple of 4 columns
        Factors in [0, 1].

    References
    ----------
    Report sec. 2.5 (adhesion limit per axle); Kalker (1967) (Coulomb's limit per wheel).
    """
    f11, f22, quotient, minimum = p.f11, p.f22, xp.quotient, xp.minimum
    out = [1.0, 1.0, 1.0, 1.0]
    if mode != "axle":
        sqrt, wheel_capacity = xp.sqrt, p.wheel_capacity
        for w in range(4):
            fx, fy = f11[w] * creep_x[w], f22[w] * creep_y[w]
            demand = sqrt(fx * fx + fy * fy)
            capacity = wheel_capacity[w]
            out[w] = quotient(demand > capacity, capacity, demand, 1.0)
    if mode != "wheel":
        lam = c.lam
        for o, i, x, transfer, stiff, capacity in ((0, 1, x1, p.transfer[0], p.stiffness_load[0], p.axle_capacity[0]),
                                                   (2, 3, x2, p.transfer[1], p.stiffness_load[1], p.axle_capacity[1])):
            creep = f22[o] * creep_y[o] + f22[i] * creep_y[i]
            grav = transfer * lam + stiff * lam * x / c.a1
            limited = (abs(creep + grav) > capacity) & (creep != 0.0)
            sign = xp.where(creep > 0.0, 1.0, -1.0)
            room = minimum(xp.maximum(quotient(limited, capacity - sign * grav, abs(creep), 1.0), 0.0), 1.0)
            out[o], out[i] = minimum(out[o], room), minimum(out[i], room)
    return tuple(out)


def settled(new: tuple, scale: tuple) -> Any:
    """Whether the adhesion iteration has settled: every factor moved by at most
    :math:`10^{-12} +` :data:`ADHESION_TOLERANCE` times its value.

    Parameters
    ----------
    new, scale : tuple of 4 columns
        The factors the last solution asks for and the ones it was solved with.

    Returns
    -------
    bool or bool array

    References
    ----------
    Report sec. 2.5 (the creep coefficients reduced until the adhesion limit holds).
    """
    out = abs(new[0] - scale[0]) <= 1e-12 + ADHESION_TOLERANCE * scale[0]
    for w in (1, 2, 3):
        out = out & (abs(new[w] - scale[w]) <= 1e-12 + ADHESION_TOLERANCE * scale[w])
    return out


def next_scale(xp: Any, iteration: int, previous: tuple, scale: tuple, new: tuple) -> tuple:
    """The creep scale factors of the next adhesion step: the new ones, Aitken's extrapolation every third step,
    the mean of the last two after 20 steps.

    Aitken's extrapolation of three successive iterates, kept only where it stays in [0, 1]:

    .. math:: x^* = x_2 - \\frac{(x_2 - x_1)^2}{x_2 - 2x_1 + x_0}

    The factors oscillate toward their limit (ratio about -0.2 per step); extrapolating settles the iteration in
    about half the steps without moving the limit.

    Parameters
    ----------
    xp : SimpleNamespace
        :data:`SCALAR` or :data:`ARRAY`.
    iteration : int
        The step just done (from 1).
    previous, scale, new : tuple of 4 columns
        The factors of the step before, of this step, and those this step's solution asks for.

    Returns
    -------
    tuple of 4 columns

    References
    ----------
    A. C. Aitken, "On Bernoulli's numerical solution of algebraic equations", Proc. R. Soc. Edinburgh 46 (1926)
    289-305.
    """
    if iteration >= 20:
        return tuple(0.5 * (s + n) for s, n in zip(scale, new, strict=True))
    if iteration % 3:
        return new
    out = []
    for x0, x1, x2 in zip(previous, scale, new, strict=True):
        d1, d2 = x1 - x0, x2 - x1
        den = d2 - d1
        extrapolated = xp.quotient(abs(den) > 1e-14, d2 * d2, den, math.nan)
        extrapolated = x2 - extrapolated
        out.append(xp.where((extrapolated >= 0.0) & (extrapolated <= 1.0), extrapolated, x2))
    return tuple(out)


def flange_trials(c: Constants) -> dict:
    """The flanging configurations in the order a single problem tries them, with each one's terms.

    A problem tries its previous step's configuration first, then the others in :data:`FLANGE_ORDER`. Each trial
    carries the flange terms of (C-6), (C-7) that :func:`solve_wheelsets` adds (:math:`K_r` on each flanging
    wheelset's lateral stiffness, :math:`c K_r \\sigma` on its right-hand side) and the bounds of
    :func:`consistent`, computed once per truck with the same operations.

    Parameters
    ----------
    c : Constants
        The truck's constants (floats).

    Returns
    -------
    dict
        ``{first: (trial, ...)}``, each trial ``((config1, config2), K_r1, K_r2, load1, load2, lo1, hi1, lo2, hi2)``
        [-, N/m, N/m, N, N, m, m, m, m]; the bounds of a wheelset on a rail are the largest finite float, so that
        ``lo <= x <= hi`` also checks that ``x`` is finite, as :func:`consistent` does.

    References
    ----------
    Report sec. 2.5 and eqs. (C-6), (C-7) (flange contact beyond the clearance).
    """
    tol = 1e-12 + 1e-9 * c.sigma
    big = sys.float_info.max  # x <= big is x < inf: one comparison checks the bound and finiteness
    lo = (-big, -c.sigma - tol, c.sigma - tol)
    hi = (-c.sigma + tol, c.sigma + tol, big)
    terms = {(k1, k2): ((k1, k2), c.kr * (k1 != 0), c.kr * (k2 != 0), k1 * c.flange_load, k2 * c.flange_load,
                        lo[k1 + 1], hi[k1 + 1], lo[k2 + 1], hi[k2 + 1]) for k1, k2 in FLANGE_ORDER}
    return {first: (terms[first], *(terms[k] for k in FLANGE_ORDER if k != first)) for first in FLANGE_ORDER}


def _wheel_room(fx: float, fy: float, capacity: float) -> float:
    """The factor [-] on a wheel's creep forces ``fx``, ``fy`` [N] that keeps their resultant within the wheel's
    adhesion (``capacity`` [N]); one wheel of :func:`adhesion_scale`, on floats, with the same operations."""
    demand = math.sqrt(fx * fx + fy * fy)
    return capacity / demand if demand > capacity else 1.0


def _axle_room(creep: float, grav: float, capacity: float) -> float:
    """The factor [-] on an axle's lateral creep forces that keeps them with the gravitational stiffness force within
    the axle's adhesion :math:`\\mu W` (``capacity`` [N]); one axle of :func:`adhesion_scale`, on floats, with the
    same operations (``creep`` and ``grav`` [N])."""
    total = creep + grav
    if (total > capacity or total < -capacity) and creep != 0.0:  # |total| > mu W
        room = (capacity - (1.0 if creep > 0.0 else -1.0) * grav) / abs(creep)
        if 0.0 > room:
            return 0.0
        return 1.0 if 1.0 < room else room
    return 1.0


def iterate_one(c: Constants, p: Problem, mode: str, trials: dict, max_iterations: int) -> tuple:
    """The adhesion iteration of one problem on Python floats: the steps of a batch, unrolled.

    Each step is :func:`creep_sums`, :func:`wheelset_equations`, :func:`solve_wheelsets` and :func:`consistent`
    over the flanging configurations (:func:`flange_trials`; the first consistent one is kept), :func:`creepages`,
    :func:`adhesion_scale`, :func:`settled` and :func:`next_scale`, written out on local floats with the same
    IEEE operations in the same order (and Python's ``min``/``max`` semantics), so that one problem solved here and
    the same problem in a batch on numpy columns agree bit for bit (the test suite checks it); one step costs a
    few hundred float operations and, for the adhesion limits, one call per wheel and axle (:func:`_wheel_room`,
    :func:`_axle_room`). Creep coefficients are scaled until

    .. math:: \\sqrt{F_x^2 + F_y^2} \\le \\mu N \\ \\text{(each wheel)}, \\qquad
              \\left|\\sum F_y + (N_o - N_i)\\lambda + W\\lambda x_a / a_1\\right| \\le \\mu W \\ \\text{(each axle)}.

    Parameters
    ----------
    c : Constants
        The truck's constants (floats).
    p : Problem
        The problem (floats).
    mode : {"both", "axle", "wheel"}
        The adhesion limit (:func:`adhesion_scale`).
    trials : dict
        :func:`flange_trials` of ``c``.
    max_iterations : int
        Bound on the adhesion steps.

    Returns
    -------
    tuple
        ``(iterations, w, scale, config, unsettled)``: the steps taken, the wheelset displacements
        ``(x_a1, psi_a1, x_a2, psi_a2)`` [m, rad], the creep scale factors of the solution [-] and its flanging
        configuration; ``config`` is None when no configuration is consistent, and ``unsettled`` the factors the
        last step asks for when the iteration did not settle in ``max_iterations`` steps (else None).

    References
    ----------
    Report sec. 2.5 and eqs. (C-4)-(C-7); Kalker (1967) (Coulomb's limit per wheel); Golub & Van Loan (2013),
    secs. 3.2.10 and 3.5.3; Aitken (1926).
    """
    f11_0, f11_1, f11_2, f11_3 = p.f11
    f22_0, f22_1, f22_2, f22_3 = p.f22
    cap0, cap1, cap2, cap3 = p.wheel_capacity
    axle_cap1, axle_cap2 = p.axle_capacity
    transfer1, transfer2 = p.transfer
    stiff1, stiff2 = p.stiffness_load
    diag0, diag1, diag2, diag3 = p.diagonal
    rhs0, rhs1, rhs2, rhs3 = p.reduced_rhs
    curv, rolling = p.creep_curvature, c.a1 * p.curvature
    k = c.condensed
    k01, k10, k23, k32 = k[0][1], k[1][0], k[2][3], k[3][2]
    yaw, lam, wheel_radius, a1 = c.yaw_creep, c.lam, c.r0, c.a1
    u00, u01, u10, u11, v00, v01, v10, v11 = c.coupling
    wheel, axle = mode != "axle", mode != "wheel"
    tolerance, nan = ADHESION_TOLERANCE, math.nan
    s0 = s1 = s2 = s3 = p0 = p1 = p2 = p3 = 1.0
    first = (0, 0)
    iteration = 0
    while True:
        iteration += 1
        # creep_sums, wheelset_equations
        s11_1, s22_1 = f11_0 * s0 + f11_1 * s1, f22_0 * s0 + f22_1 * s1
        s11_2, s22_2 = f11_2 * s2 + f11_3 * s3, f22_2 * s2 + f22_3 * s3
        a01, a10, d01, d10 = k01 + s22_1, k10 + yaw * s11_1, k23 + s22_2, k32 + yaw * s11_2
        b1, b3 = rhs1 + s11_1 * curv, rhs3 + s11_2 * curv
        # solve_wheelsets and consistent, configuration by configuration (its a11, d11 are diag1, diag3); the front
        # block's inverse (x00 .. x11) and its products are kept for the next trials with the same flange term on the
        # front wheelset, its substitution (y0, y1) for those with the same front configuration
        front_kr = front_config = None
        for config, kr1, kr2, load1, load2, lo1, hi1, lo2, hi2 in trials[first]:
            a00, d00, b0, b2 = diag0 + kr1, diag2 + kr2, rhs0 + load1, rhs2 + load2
            try:
                if kr1 != front_kr:
                    det_a = a00 * diag1 - a01 * a10
                    x00, x01 = (diag1 * u00 - a01 * u10) / det_a, (diag1 * u01 - a01 * u11) / det_a
                    x10, x11 = (a00 * u10 - a10 * u00) / det_a, (a00 * u11 - a10 * u01) / det_a
                    vx0, e01 = v00 * x00 + v01 * x10, d01 - (v00 * x01 + v01 * x11)
                    e10, e11 = d10 - (v10 * x00 + v11 * x10), diag3 - (v10 * x01 + v11 * x11)
                    front_kr, front_config = kr1, None
                if config[0] != front_config:
                    y0, y1 = (diag1 * b0 - a01 * b1) / det_a, (a00 * b1 - a10 * b0) / det_a
                    vy0, h1 = v00 * y0 + v01 * y1, b3 - (v10 * y0 + v11 * y1)
                    front_config = config[0]
                e00 = d00 - vx0
                det_e = e00 * e11 - e01 * e10
                h0 = b2 - vy0
                x2, psi2 = (e11 * h0 - e01 * h1) / det_e, (e00 * h1 - e10 * h0) / det_e
                x1, psi1 = y0 - (x00 * x2 + x01 * psi2), y1 - (x10 * x2 + x11 * psi2)
                q0 = b0 - (a00 * x1 + a01 * psi1 + u00 * x2 + u01 * psi2)
                q1 = b1 - (a10 * x1 + diag1 * psi1 + u10 * x2 + u11 * psi2)
                q2 = b2 - (v00 * x1 + v01 * psi1 + d00 * x2 + d01 * psi2)
                q3 = b3 - (v10 * x1 + v11 * psi1 + d10 * x2 + diag3 * psi2)
                z0, z1 = (diag1 * q0 - a01 * q1) / det_a, (a00 * q1 - a10 * q0) / det_a
                g0, g1 = q2 - (v00 * z0 + v01 * z1), q3 - (v10 * z0 + v11 * z1)
                dx2, dpsi2 = (e11 * g0 - e01 * g1) / det_e, (e00 * g1 - e10 * g0) / det_e
                dx1, dpsi1 = z0 - (x00 * dx2 + x01 * dpsi2), z1 - (x10 * dx2 + x11 * dpsi2)
            except ZeroDivisionError:  # singular equations: not a solution
                continue
            x1, psi1, x2, psi2 = x1 + dx1, psi1 + dpsi1, x2 + dx2, psi2 + dpsi2
            if lo1 <= x1 <= hi1 and lo2 <= x2 <= hi2:
                first = config
                break
        else:
            return iteration, None, (s0, s1, s2, s3), None, None
        # creepages, adhesion_scale
        front = lam * x1 / wheel_radius - rolling
        rear = lam * x2 / wheel_radius - rolling
        n0 = n1 = n2 = n3 = 1.0
        fy0, fy1, fy2, fy3 = f22_0 * psi1, f22_1 * psi1, f22_2 * psi2, f22_3 * psi2
        if wheel:  # the outer wheels' creepage is -front (-rear): the same square
            n0, n1 = _wheel_room(f11_0 * front, fy0, cap0), _wheel_room(f11_1 * front, fy1, cap1)
            n2, n3 = _wheel_room(f11_2 * rear, fy2, cap2), _wheel_room(f11_3 * rear, fy3, cap3)
        if axle:
            room = _axle_room(fy0 + fy1, transfer1 * lam + stiff1 * lam * x1 / a1, axle_cap1)
            if room < n0:
                n0 = room
            if room < n1:
                n1 = room
            room = _axle_room(fy2 + fy3, transfer2 * lam + stiff2 * lam * x2 / a1, axle_cap2)
            if room < n2:
                n2 = room
            if room < n3:
                n3 = room
        # settled, next_scale
        t0, t1, t2, t3 = 1e-12 + tolerance * s0, 1e-12 + tolerance * s1, 1e-12 + tolerance * s2, \
            1e-12 + tolerance * s3  # |n - s| <= t
        if -t0 <= n0 - s0 <= t0 and -t1 <= n1 - s1 <= t1 and -t2 <= n2 - s2 <= t2 and -t3 <= n3 - s3 <= t3:
            return iteration, (x1, psi1, x2, psi2), (s0, s1, s2, s3), first, None
        if iteration >= max_iterations:
            return iteration, (x1, psi1, x2, psi2), (s0, s1, s2, s3), first, (n0, n1, n2, n3)
        if iteration >= 20:
            p0, p1, p2, p3, s0, s1, s2, s3 = s0, s1, s2, s3, 0.5 * (s0 + n0), 0.5 * (s1 + n1), 0.5 * (s2 + n2), \
                0.5 * (s3 + n3)
        elif iteration % 3:
            p0, p1, p2, p3, s0, s1, s2, s3 = s0, s1, s2, s3, n0, n1, n2, n3
        else:
            out = []
            for x0_, x1_, x2_ in ((p0, s0, n0), (p1, s1, n1), (p2, s2, n2), (p3, s3, n3)):
                d1, d2 = x1_ - x0_, x2_ - x1_
                den = d2 - d1
                extrapolated = x2_ - (d2 * d2 / den if abs(den) > 1e-14 else nan)
                out.append(extrapolated if extrapolated >= 0.0 and extrapolated <= 1.0 else x2_)
            p0, p1, p2, p3 = s0, s1, s2, s3
            s0, s1, s2, s3 = out


def truck_dofs(c: Constants, p: Problem, w: tuple) -> tuple:
    """Truck-frame displacements from the wheelsets', :math:`t = T^{-1} r_t - T^{-1} S_{tw} w`.

    Parameters
    ----------
    c : Constants
        The truck's constants.
    p : Problem
        The problem(s).
    w : tuple of 4 columns
        :func:`solve_wheelsets`.

    Returns
    -------
    tuple of 3 columns
        :math:`x_t, \\psi_t, \\phi_t` [m, rad, rad].

    References
    ----------
    Report eqs. (C-1)-(C-3).
    """
    f0, f1, f2 = c.from_wheelsets
    t0, t1, t2 = p.truck_part
    w0, w1, w2, w3 = w
    return (t0 - (f0[0] * w0 + f0[1] * w1 + f0[2] * w2 + f0[3] * w3),
            t1 - (f1[0] * w0 + f1[1] * w1 + f1[2] * w2 + f1[3] * w3),
            t2 - (f2[0] * w0 + f2[1] * w1 + f2[2] * w2 + f2[3] * w3))


class Outputs(NamedTuple):
    """The equilibrium's outputs (columns), as :class:`~ipeep.curving.truck.CurvingResult` names them."""

    displacements: tuple  # 7
    lateral_creep: tuple  # 4
    longitudinal_creep: tuple
    flange: tuple
    gravitational: tuple
    f11: tuple  # applied (scaled)
    f22: tuple
    suspension_forces: tuple  # 7
    residual: Any


def outputs(xp: Any, c: Constants, p: Problem, w: tuple, scale: tuple, config1: Any, config2: Any) -> Outputs:
    """Wheel/rail forces, suspension forces and the residual of the seven equations at a solution.

    Forces of the wheel on the rail (creep, flange and gravitational parts, outer wheel upper sign):

    .. math:: L = f_{22}\\psi + K_r (x \\mp \\sigma) \\pm N\\left(\\lambda \\pm \\frac{W}{N_o + N_i}
              \\frac{\\lambda x}{a_1}\\right), \\qquad
              F_x = \\mp f_{11}\\left(\\frac{\\lambda x}{r_0} - \\frac{a_1}{R}\\right)

    The suspension forces are :math:`-(S q + S c / R)`; the residual is the largest of the seven
    :math:`|A q - r|` relative to the sum of the magnitudes of each equation's terms.

    Parameters
    ----------
    xp : SimpleNamespace
        :data:`SCALAR` or :data:`ARRAY`.
    c : Constants
        The truck's constants.
    p : Problem
        The problem(s).
    w : tuple of 4 columns
        Wheelset displacements.
    scale : tuple of 4 columns
        Creep scale factors of the solution.
    config1, config2 : int or int array
        Flanging states.

    Returns
    -------
    Outputs

    References
    ----------
    Report eqs. (C-1)-(C-7), (C-10).
    """
    q = (*w, *truck_dofs(c, p, w))
    creep_x, creep_y = creepages(c, p, *w)
    s0, s1, s2, s3 = scale
    f11 = (p.f11[0] * s0, p.f11[1] * s1, p.f11[2] * s2, p.f11[3] * s3)
    f22 = (p.f22[0] * s0, p.f22[1] * s1, p.f22[2] * s2, p.f22[3] * s3)
    lam, a1, kr, sigma, normal, stiff = c.lam, c.a1, c.kr, c.sigma, p.normal, p.stiffness_load
    x1, x2, where = w[0], w[2], xp.where
    roll1, roll2 = lam * x1 / a1, lam * x2 / a1
    share1, share2 = stiff[0] / (normal[0] + normal[1]), stiff[1] / (normal[2] + normal[3])
    gravitational = (normal[0] * (lam + share1 * roll1), -normal[1] * (lam - share1 * roll1),
                     normal[2] * (lam + share2 * roll2), -normal[3] * (lam - share2 * roll2))
    flange = (where(config1 > 0, kr * (x1 - sigma), 0.0), where(config1 < 0, kr * (x1 + sigma), 0.0),
              where(config2 > 0, kr * (x2 - sigma), 0.0), where(config2 < 0, kr * (x2 + sigma), 0.0))
    # S q row by row, and the sum of its terms' magnitudes
    zero, radius = 0.0 * p.radius, p.radius
    spring, size = [], []
    for row, cols in zip(c.suspension, c.rows, strict=True):
        total = magnitude = zero
        for j in cols:
            term = row[j] * q[j]
            total, magnitude = total + term, magnitude + abs(term)
        spring.append(total)
        size.append(magnitude)
    load = c.curvature_load
    suspension_forces = (-(spring[0] + load[0] / radius), -(spring[1] + load[1] / radius),
                         -(spring[2] + load[2] / radius), -(spring[3] + load[3] / radius),
                         -(spring[4] + load[4] / radius), -(spring[5] + load[5] / radius),
                         -(spring[6] + load[6] / radius))
    # the full equations: the wheel/rail terms of each wheelset's two rows, the creep and flange parts of the right
    sums = creep_sums(p, scale)
    yaw, curv, grav = c.yaw_creep, p.creep_curvature, p.gravity_terms
    extra = ((grav[0] + kr * (config1 != 0)) * q[0], sums[1] * q[1], yaw * sums[0] * q[0], grav[1] * q[1],
             (grav[2] + kr * (config2 != 0)) * q[2], sums[3] * q[3], yaw * sums[2] * q[2], grav[3] * q[3])
    rhs = (p.rhs[0] + config1 * c.flange_load, p.rhs[1] + sums[0] * curv, p.rhs[2] + config2 * c.flange_load,
           p.rhs[3] + sums[2] * curv, *p.rhs[4:])
    residual, maximum = zero, xp.maximum
    for i in range(7):
        total, magnitude = spring[i], size[i] + abs(rhs[i]) + 1e-300
        if i < 4:
            total = total + extra[2 * i] + extra[2 * i + 1]
            magnitude = magnitude + abs(extra[2 * i]) + abs(extra[2 * i + 1])
        residual = maximum(residual, abs(total - rhs[i]) / magnitude)
    return Outputs(
        displacements=q, lateral_creep=(f22[0] * creep_y[0], f22[1] * creep_y[1], f22[2] * creep_y[2],
                                        f22[3] * creep_y[3]),
        longitudinal_creep=(f11[0] * creep_x[0], f11[1] * creep_x[1], f11[2] * creep_x[2], f11[3] * creep_x[3]),
        flange=flange, gravitational=gravitational, f11=f11, f22=f22, suspension_forces=suspension_forces,
        residual=residual)


def unbalance(xp: Any, radius: Any, superelevation: Any, speed: Any, gauge: float) -> Any:
    """Unbalance of a curve run at a speed, the inverse of eq. (B-1) (the formula of
    :func:`ipeep.curves.unbalance.unbalance_at_speed`, here on validated columns without its checks).

    .. math:: U = \\frac{G\\, V^2/(R g_0)}{\\sqrt{1 + (V^2/(R g_0))^2}} - E

    Parameters
    ----------
    xp : SimpleNamespace
        :data:`SCALAR` or :data:`ARRAY`.
    radius, superelevation, speed : column
        R [m], E [m], V [m/s].
    gauge : float
        Effective gauge G [m].

    Returns
    -------
    column
        U [m].

    References
    ----------
    Report appendix B, eq. (B-1).
    """
    q = speed * speed / (radius * G0_M_PER_S2)
    return gauge * q / xp.sqrt(1.0 + q * q) - superelevation
