"""Steady-state curving of a two-axle rigid-frame truck: equations (C-1)-(C-9) and their nonlinear solution.

Degrees of freedom (report's signs, fig. C-1): ``q = [x_a1, psi_a1, x_a2, psi_a2, x_t, psi_t, phi_t]`` --
lateral displacements positive out from the centre of the curve, yaw angles measured from the local
radius and positive when yawed into the curve, truck roll positive with the top in toward the centre.
The front wheelset is wheelset 1 in the direction of travel. The angle of attack of a wheelset on the
rails is ``-psi`` (positive when the wheelset points outward, as the leading axle of a truck does).

The equilibrium is written as ``A q = r``. The suspension part of ``A`` is assembled from the spring
elements (deflection ``B q + c``, stiffness ``k``: ``A += k B^T B``), so it is symmetric by construction;
the wheel/rail part adds the creep, gravitational-stiffness and flange terms. The test suite checks the
assembled matrix against (C-1)-(C-7) term by term. Deviations from the OCR'd text of the report,
each derived from the element geometry:

* (C-3): the carbody load ``1/2 (P_c + F_N + 2 F_BL)`` enters with the same sign as ``P_t`` (both push
  the truck outward); the printed ``+`` is inconsistent with (C-2) and (C-9).
* (C-6), (C-7): the lateral gravitational stiffness of a coned wheelset on knife-edge rails is
  ``W lambda / a_1`` per axle (each wheel ``N lambda x / a_1``, Wickens 1965); the printed ``2 W lambda / a_1``
  is twice that while (C-4)'s gravitational yaw term ``-W lambda a_1`` is consistent with ``W`` the axle load.
  The static lateral components ``N lambda`` of the two wheels (the ``1/2 W lambda`` of C-10) cancel only
  for equal wheel loads; their difference ``(N_o - N_i) lambda`` is kept.
* (C-1): with the primary lateral spring ``b_k4`` ahead of the axle, the constant term is
  ``-K_xp b_k1 b_k4 b_1 / R`` (printed ``b_k4^2``), and (C-2), (C-6) gain the constants
  ``K_xp b_k4 b_1 / R`` times their lever; all vanish for the default ``b_k4 = 0``.
* (C-9): the carbody displacement uses the passive roll of (C-8) without the active angle, which
  (C-9) adds separately about the roll centre (the printed form counts ``phi_ac`` twice).
* The truck lateral displacement is measured from the chord through the two axle positions on the
  track centreline (the report's equations have no ``b^2/(2R)`` terms).

Spin creep (``f_23``) is computed but, as in the report's equations, not applied.

References
----------
Report sec. 2.5 and appendix C, eqs. (C-1)-(C-10); A. H. Wickens, "The dynamic stability of railway
vehicle wheelsets and bogies having profiled wheels", Int. J. Solids Struct. 1 (1965) 319-341;
V. K. Garg and R. V. Dukkipati, *Dynamics of Railway Vehicle Systems*, 1984, ch. 5 (gravitational
stiffness, creep forces).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from functools import cached_property, lru_cache
from itertools import count
from typing import Any, Literal

import numpy as np

from ipeep.curves.carbody import active_tilt_angle
from ipeep.curving import equilibrium as eq
from ipeep.curving.contact import hertz_contact
from ipeep.errors import ConvergenceError, InputError
from ipeep.units import FOOT_M, G0_M_PER_S2, INCH_M, LBF_N

N_DOF = 7
X1, PSI1, X2, PSI2, XT, PSIT, PHIT = range(N_DOF)
DOF_NAMES = ("x_a1", "psi_a1", "x_a2", "psi_a2", "x_t", "psi_t", "phi_t")
WHEELS = ("front_outer", "front_inner", "rear_outer", "rear_inner")
WIND_PRESSURE_PA = 15.0 * LBF_N / FOOT_M ** 2
"""The report's side wind load, 15 psf (77 mi/h), sec. 2.5."""
MAX_ADHESION_ITERATIONS = 200


@dataclass(frozen=True)
class TruckParams:
    """Parameters of the steady-state curving model of appendix C, SI units.

    Symbols of the report's nomenclature C.2 are given for each field. Stiffnesses are per axle
    (primary) and per truck (secondary), heights above the wheel/rail interface.

    Attributes are validated on construction (positive stiffnesses, masses and lengths; the truck centres beyond
    the wheelbase; the centre plate between the axles): bad values raise :class:`~ipeep.errors.InputError` naming
    the field.

    References
    ----------
    Report appendix C, nomenclature C.2; the default conicity, flange and rail data are those of sec. 2.5 and
    common 1970s US practice (AAR standard coupler height 34.5 in).
    """

    wheelset_mass_kg: float
    truck_frame_mass_kg: float
    carbody_mass_kg: float
    wheel_radius_m: float  # r_o
    half_gauge_m: float  # a_1, lateral distance from the wheelset centre to each contact point
    wheelbase_m: float  # 2 b_1 (b_2 = -b_1)
    truck_centres_m: float  # 2 |b_4|
    primary_lateral_stiffness_n_per_m: float  # K_xp
    primary_longitudinal_stiffness_n_per_m: float  # K_yp
    primary_vertical_stiffness_n_per_m: float  # K_zp
    primary_longitudinal_half_spacing_m: float  # a_k1 = a_k2
    primary_vertical_half_spacing_m: float  # a_k4 = a_k5
    primary_lateral_height_m: float  # d_k1 = d_k2
    secondary_lateral_stiffness_n_per_m: float  # K_xs
    secondary_vertical_stiffness_n_per_m: float  # K_zs
    secondary_vertical_half_spacing_m: float  # a_2
    secondary_lateral_height_m: float  # d_1
    truck_frame_cg_height_m: float  # d_2
    carbody_cg_height_m: float  # d_3
    secondary_yaw_stiffness_nm_per_rad: float = 0.0  # K_psi_s
    secondary_roll_stiffness_nm_per_rad: float = 0.0  # K_phi_s (auxiliary)
    lateral_stop_clearance_m: float = math.inf  # X_CM
    lateral_stop_stiffness_n_per_m: float | None = None  # default 20 K_xs
    centre_of_pressure_height_m: float | None = None  # d_4, default d_3
    buff_height_m: float = 34.5 * INCH_M  # d_5, AAR standard coupler height
    roll_centre_height_m: float | None = None  # d_6; None: no active tilt
    max_tilt_rad: float = 0.0
    tilt_compensation: float = 1.0  # c of (B-24): fraction of the unbalance the tilt cancels
    primary_lateral_offset_m: float = 0.0  # b_k4 = b_k5, primary lateral spring ahead of the axle
    centre_plate_offset_m: float = 0.0  # b_5 - b_4
    conicity: float = 0.05  # lambda
    flange_clearance_m: float = 0.375 * INCH_M  # sigma
    flange_angle_rad: float = math.radians(70.0)
    friction_coefficient: float = 0.5  # mu
    rail_crown_radius_m: float = 10.0 * INCH_M
    youngs_modulus_pa: float = 2.07e11
    poisson_ratio: float = 0.3
    creep_reduction: float = 0.5
    rail_lateral_stiffness_n_per_m: float = 1.0e7  # K_r
    side_area_m2: float = 0.0
    car_length_m: float = 0.0  # length over couplers, for the coupler angle of the buff force
    effective_gauge_m: float | None = None  # G of (B-1): cant angle and unbalance; default 2 a_1

    def __post_init__(self) -> None:
        positive = ("wheelset_mass_kg", "truck_frame_mass_kg", "carbody_mass_kg", "wheel_radius_m", "half_gauge_m",
                    "wheelbase_m", "truck_centres_m", "primary_lateral_stiffness_n_per_m",
                    "primary_longitudinal_stiffness_n_per_m", "primary_vertical_stiffness_n_per_m",
                    "primary_longitudinal_half_spacing_m", "primary_vertical_half_spacing_m",
                    "secondary_lateral_stiffness_n_per_m", "secondary_vertical_stiffness_n_per_m",
                    "secondary_vertical_half_spacing_m", "secondary_lateral_height_m", "truck_frame_cg_height_m",
                    "carbody_cg_height_m", "conicity", "friction_coefficient", "rail_crown_radius_m",
                    "youngs_modulus_pa", "creep_reduction", "rail_lateral_stiffness_n_per_m")
        for name in positive:
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0.0):
                raise InputError(f"{name} must be a positive finite number, got {value!r}", field=name)
        non_negative = ("secondary_yaw_stiffness_nm_per_rad", "secondary_roll_stiffness_nm_per_rad",
                        "lateral_stop_clearance_m", "flange_clearance_m", "side_area_m2", "car_length_m",
                        "max_tilt_rad", "tilt_compensation", "primary_lateral_height_m", "buff_height_m")
        for name in non_negative:
            value = getattr(self, name)
            if not (isinstance(value, int | float) and not math.isnan(value) and value >= 0.0):
                raise InputError(f"{name} must be zero or positive, got {value!r}", field=name)
        if self.effective_gauge_m is not None and not (math.isfinite(self.effective_gauge_m)
                                                       and self.effective_gauge_m > 0.0):
            raise InputError("effective_gauge_m must be a positive finite number", field="effective_gauge_m")
        if self.lateral_stop_stiffness_n_per_m is not None and not self.lateral_stop_stiffness_n_per_m > 0:
            raise InputError("lateral_stop_stiffness_n_per_m must be positive", field="lateral_stop_stiffness_n_per_m")
        if self.truck_centres_m <= self.wheelbase_m:
            raise InputError(f"truck centres ({self.truck_centres_m:g} m) must exceed the truck wheelbase "
                             f"({self.wheelbase_m:g} m)", field="truck_centres_m")
        if self.truck_frame_cg_height_m >= self.carbody_cg_height_m:
            raise InputError("truck frame cg must lie below the carbody cg", field="truck_frame_cg_height_m")
        if not 0.0 <= self.poisson_ratio < 0.5:
            raise InputError(f"poisson_ratio {self.poisson_ratio:g} outside [0, 0.5)", field="poisson_ratio")
        if self.creep_reduction > 1.0:
            raise InputError("creep_reduction must not exceed 1", field="creep_reduction")
        if not 0.0 < self.flange_angle_rad < 0.5 * math.pi:
            raise InputError("flange angle must lie between 0 and 90 deg", field="flange_angle_rad")
        if abs(self.centre_plate_offset_m) >= 0.5 * self.wheelbase_m:
            raise InputError("the centre plate must lie between the axles", field="centre_plate_offset_m")

    @property
    def d4(self) -> float:
        return self.carbody_cg_height_m if self.centre_of_pressure_height_m is None else \
            self.centre_of_pressure_height_m

    @property
    def gauge(self) -> float:
        """Effective gauge G [m] of the cant angle and the unbalance (eq. B-1): the track's, default 2 a_1."""
        return 2.0 * self.half_gauge_m if self.effective_gauge_m is None else self.effective_gauge_m

    @property
    def stop_stiffness(self) -> float:
        return 20.0 * self.secondary_lateral_stiffness_n_per_m if self.lateral_stop_stiffness_n_per_m is None \
            else self.lateral_stop_stiffness_n_per_m

    @property
    def static_axle_load_n(self) -> float:
        """Axle load on level tangent track [N]: wheelset, half a truck frame, a quarter of the carbody."""
        return G0_M_PER_S2 * (self.wheelset_mass_kg + 0.5 * self.truck_frame_mass_kg + 0.25 * self.carbody_mass_kg)

    def replace(self, **changes: float) -> TruckParams:
        """A copy with some fields changed (validated again)."""
        data = asdict(self)
        data.update(changes)
        return TruckParams(**data)


@dataclass(frozen=True)
class SuspensionElements:
    """Spring elements of the truck as (stiffness, B row, c per unit curvature): deflection = B q + c / R."""

    stiffness: np.ndarray  # (n,)
    rows: np.ndarray  # (n, 7)
    curvature_terms: np.ndarray  # (n,) constant deflection per unit curvature [m or rad per 1/m]

    @property
    def matrix(self) -> np.ndarray:
        """Symmetric suspension stiffness matrix :math:`\\sum k B^T B`."""
        return (self.rows.T * self.stiffness) @ self.rows

    @property
    def curvature_load(self) -> np.ndarray:
        """Suspension constant terms per unit curvature, :math:`\\sum k B^T c`."""
        return self.rows.T @ (self.stiffness * self.curvature_terms)


def suspension_elements(params: TruckParams, *, leading: bool = True) -> SuspensionElements:
    """The spring elements of (C-1)-(C-7): primary lateral, primary yaw and roll of each axle, secondary yaw.

    Deflections (truck frame relative to wheelset ``i`` at ``b_i = +-b_1``, ``b_ki = b_i + b_k4``):

    .. math::

        \\delta_{x,i} &= x_t - b_{ki}\\psi_t + (d_2 - d_{ki})\\phi_t - x_{ai} + b_{k4}\\psi_{ai} + b_{k4} b_i / R \\\\
        \\delta_{\\psi,i} &= \\psi_{ai} - \\psi_t + b_i / R, \\qquad \\delta_{\\phi,i} = \\phi_t, \\qquad
        \\delta_{\\psi s} = \\psi_t + b_4 / R

    with stiffnesses :math:`K_{xp}`, :math:`K_{yp} a_{k1}^2`, :math:`K_{zp} a_{k4}^2` and :math:`K_{\\psi s}`.

    Parameters
    ----------
    params : TruckParams
        Truck parameters.
    leading : bool
        Leading truck (``b_4 > 0``) or trailing.

    Returns
    -------
    SuspensionElements

    References
    ----------
    Report eqs. (C-1)-(C-7), nomenclature C.2.
    """
    p = params
    b1 = 0.5 * p.wheelbase_m
    b4 = 0.5 * p.truck_centres_m * (1.0 if leading else -1.0)
    bk4 = p.primary_lateral_offset_m
    lever = p.truck_frame_cg_height_m - p.primary_lateral_height_m
    stiffness, rows, consts = [], [], []
    for x_dof, psi_dof, bi in ((X1, PSI1, b1), (X2, PSI2, -b1)):
        row = np.zeros(N_DOF)
        row[[XT, PSIT, PHIT, x_dof, psi_dof]] = [1.0, -(bi + bk4), lever, -1.0, bk4]
        stiffness.append(p.primary_lateral_stiffness_n_per_m)
        rows.append(row)
        consts.append(bk4 * bi)
        row = np.zeros(N_DOF)
        row[[psi_dof, PSIT]] = [1.0, -1.0]
        stiffness.append(p.primary_longitudinal_stiffness_n_per_m * p.primary_longitudinal_half_spacing_m ** 2)
        rows.append(row)
        consts.append(bi)
        row = np.zeros(N_DOF)
        row[PHIT] = 1.0
        stiffness.append(p.primary_vertical_stiffness_n_per_m * p.primary_vertical_half_spacing_m ** 2)
        rows.append(row)
        consts.append(0.0)
    row = np.zeros(N_DOF)
    row[PSIT] = 1.0
    stiffness.append(p.secondary_yaw_stiffness_nm_per_rad)
    rows.append(row)
    consts.append(b4)
    return SuspensionElements(np.array(stiffness), np.array(rows), np.array(consts))


def cant_angle(superelevation_m: float, half_gauge_m: float) -> float:
    """Cant angle [rad] of the track plane, :math:`\\sin\\theta = E / (2 a_1)` (report, C-8).

    Parameters
    ----------
    superelevation_m : float
        Superelevation E [m].
    half_gauge_m : float
        Half the effective gauge, G/2 [m].

    Returns
    -------
    float
        :math:`\\theta` [rad].

    Raises
    ------
    InputError
        :math:`E/G` outside ``[0, 1)``.

    References
    ----------
    Report eq. (C-8) and appendix B nomenclature (:math:`\\theta`).
    """
    ratio = superelevation_m / (2.0 * half_gauge_m)
    if not 0.0 <= ratio < 1.0:
        raise InputError(f"superelevation {superelevation_m:g} m is impossible for a contact gauge of "
                         f"{2 * half_gauge_m:g} m", field="superelevation")
    return math.asin(ratio)


@dataclass(frozen=True)
class BodyLoads:
    """Quasi-static loads of one truck and its half of the carbody (track-plane axes)."""

    lateral_acceleration_m_per_s2: float  # along the track plane, outward
    normal_acceleration_m_per_s2: float  # perpendicular to the track plane, toward the rails
    wheelset_lateral_n: float  # P_a
    truck_lateral_n: float  # P_t
    carbody_lateral_n: float  # P_c (whole carbody)
    wind_n: float  # F_N (whole carbody)
    buff_lateral_n: float  # F_BL (each coupler)
    active_roll_rad: float  # phi_ac
    carbody_roll_rad: float  # phi_b, passive (C-8) plus active
    secondary_deflection_m: float  # lateral deflection of the secondary suspension
    on_lateral_stops: bool
    carbody_lateral_m: float  # X_b (C-9)
    axle_normal_n: tuple[float, float]
    axle_roll_moment_nm: tuple[float, float]
    wheel_normal_n: tuple[float, float, float, float]

    @property
    def truck_load(self) -> float:
        """Lateral load of the carbody on the truck, 1/2 (P_c + F_N + 2 F_BL) [N]."""
        return 0.5 * (self.carbody_lateral_n + self.wind_n + 2.0 * self.buff_lateral_n)


def body_loads(params: TruckParams, radius_m: float, superelevation_m: float, speed_m_per_s: float, *,
               wind_pressure_pa: float = 0.0, buff_force_n: float = 0.0,
               active_roll_rad: float | None = None) -> BodyLoads:
    """Centrifugal, gravity, wind and buff loads, carbody roll and displacement, and the vertical wheel loads.

    Lateral and normal components in the track plane (cant angle :math:`\\theta`):
    :math:`P = m (V^2/R \\cos\\theta - g_0 \\sin\\theta)`, :math:`N = m (g_0\\cos\\theta + V^2/R\\sin\\theta)`.
    The wind acts on the carbody side, outward; the lateral buff component at each coupler is
    :math:`F_{BL} = F_{buff} (L/2)/R` (coupler aligned with the track at the car junction, outward for buff,
    inward for draft). Carbody roll and displacement, with the secondary lateral stops:

    .. math::

        \\phi_b &= -\\frac{(d_3 - d_1) P_c + (d_4 - d_1) F_N + 2 (d_5 - d_1) F_{BL}}
                        {2 (K_{zs} a_2^2 + K_{\\phi s})} + \\phi_{ac} \\\\
        X_b &= y_s - (d_3 - d_1)(\\phi_b - \\phi_{ac}) - (d_3 - d_6)\\phi_{ac}, \\qquad
        2 K_{xs} y_s = P_c + F_N + 2F_{BL} \\ (|y_s| \\le X_{CM})

    Each axle's wheel loads follow from its roll moment about the track centre,
    :math:`N_{o,i} = N_i/2 + M_i/(2 a_1)`, with :math:`M = \\sum (P h + N y)` over the wheelset, half the
    truck frame and a quarter of the carbody (lateral offsets ``y`` from the carbody displacement only;
    the few millimetres of wheelset and truck frame displacement are neglected, as in the report, so
    that the loads do not depend on the truck solution). The active roll angle defaults to the report's
    tilt model of appendix B, :func:`ipeep.curves.carbody.active_tilt_angle` (compensation times U/G within the tilt
    system's range; the report's first approximation, degrees equal to unbalance in inches, is c = 1).

    Parameters
    ----------
    params : TruckParams
        Vehicle parameters.
    radius_m, superelevation_m, speed_m_per_s, wind_pressure_pa, buff_force_n, active_roll_rad
        As for :func:`solve_truck` (SI: m, m, m/s, Pa, N, rad).

    Returns
    -------
    BodyLoads

    Raises
    ------
    InputError
        Non-positive radius, negative speed or wind, impossible superelevation.

    References
    ----------
    Report sec. 2.5 ("inside and outside vertical wheel loads ... overturning moment"), eqs. (C-8), (C-9),
    (B-1).
    """
    p = params
    if not (math.isfinite(radius_m) and radius_m > 0.0):
        raise InputError(f"curve radius must be positive, got {radius_m:g} m", field="radius")
    if not (math.isfinite(speed_m_per_s) and speed_m_per_s >= 0.0):
        raise InputError(f"speed must be zero or positive, got {speed_m_per_s:g} m/s", field="speed")
    if not (math.isfinite(wind_pressure_pa) and wind_pressure_pa >= 0.0):
        raise InputError("wind pressure must be zero or positive", field="wind_pressure")
    if not math.isfinite(buff_force_n):
        raise InputError("buff force must be finite", field="buff")
    theta = cant_angle(superelevation_m, 0.5 * p.gauge)
    centripetal = speed_m_per_s ** 2 / radius_m
    a_lat = centripetal * math.cos(theta) - G0_M_PER_S2 * math.sin(theta)
    a_norm = G0_M_PER_S2 * math.cos(theta) + centripetal * math.sin(theta)
    d1, d2, d3 = p.secondary_lateral_height_m, p.truck_frame_cg_height_m, p.carbody_cg_height_m
    d4, d5 = p.d4, p.buff_height_m
    p_a, p_t, p_c = p.wheelset_mass_kg * a_lat, p.truck_frame_mass_kg * a_lat, p.carbody_mass_kg * a_lat
    f_n = wind_pressure_pa * p.side_area_m2
    f_bl = buff_force_n * 0.5 * p.car_length_m / radius_m
    if active_roll_rad is None:
        if p.roll_centre_height_m is None:
            active_roll_rad = 0.0
        else:
            unbalance = eq.unbalance(eq.SCALAR, radius_m, superelevation_m, speed_m_per_s, p.gauge)
            active_roll_rad = float(active_tilt_angle(unbalance / p.gauge, p.tilt_compensation, p.max_tilt_rad))
    if p.roll_centre_height_m is None and active_roll_rad != 0.0:
        raise InputError("an active roll angle needs a tilt roll centre height", field="active_roll")
    active_roll_rad = max(-p.max_tilt_rad, min(p.max_tilt_rad, active_roll_rad)) if p.roll_centre_height_m \
        is not None else 0.0
    d6 = p.roll_centre_height_m if p.roll_centre_height_m is not None else d3
    roll_stiffness = 2.0 * (p.secondary_vertical_stiffness_n_per_m * p.secondary_vertical_half_spacing_m ** 2
                            + p.secondary_roll_stiffness_nm_per_rad)
    passive_roll = -((d3 - d1) * p_c + (d4 - d1) * f_n + 2.0 * (d5 - d1) * f_bl) / roll_stiffness
    carbody_force = p_c + f_n + 2.0 * f_bl
    k_xs, stroke = p.secondary_lateral_stiffness_n_per_m, p.lateral_stop_clearance_m
    free = carbody_force / (2.0 * k_xs)
    on_stops = abs(free) > stroke
    if on_stops:
        excess = 0.5 * abs(carbody_force) - k_xs * stroke
        deflection = math.copysign(stroke + excess / p.stop_stiffness, carbody_force)
    else:
        deflection = free
    x_b = deflection - (d3 - d1) * passive_roll - (d3 - d6) * active_roll_rad
    n_a, n_t, n_c = p.wheelset_mass_kg * a_norm, p.truck_frame_mass_kg * a_norm, p.carbody_mass_kg * a_norm
    half_body_moment = 0.5 * (p_c * d3 + f_n * d4 + 2.0 * f_bl * d5 + n_c * x_b)
    b1 = 0.5 * p.wheelbase_m
    front_share = (p.centre_plate_offset_m + b1) / (2.0 * b1)
    axle_normal, axle_moment, wheels = [], [], []
    for share in (front_share, 1.0 - front_share):
        normal = n_a + 0.5 * n_t + share * 0.5 * n_c
        moment = p_a * p.wheel_radius_m + 0.5 * p_t * d2 + 0.5 * half_body_moment
        axle_normal.append(normal)
        axle_moment.append(moment)
        wheels += [0.5 * normal + moment / (2.0 * p.half_gauge_m), 0.5 * normal - moment / (2.0 * p.half_gauge_m)]
    return _built(
        BodyLoads, lateral_acceleration_m_per_s2=a_lat, normal_acceleration_m_per_s2=a_norm,
        wheelset_lateral_n=p_a, truck_lateral_n=p_t, carbody_lateral_n=p_c, wind_n=f_n, buff_lateral_n=f_bl,
        active_roll_rad=active_roll_rad, carbody_roll_rad=passive_roll + active_roll_rad,
        secondary_deflection_m=deflection, on_lateral_stops=on_stops, carbody_lateral_m=x_b,
        axle_normal_n=(axle_normal[0], axle_normal[1]), axle_roll_moment_nm=(axle_moment[0], axle_moment[1]),
        wheel_normal_n=(wheels[0], wheels[1], wheels[2], wheels[3]),
    )


@dataclass(frozen=True)
class CurvingResult:
    """Equilibrium of one truck in a steady curve (appendix C outputs).

    Wheel quantities are ordered ``front_outer, front_inner, rear_outer, rear_inner``. Lateral wheel forces
    are forces of the wheel **on the rail**, positive outward (away from the curve centre): the flange force
    of a wheel flanging the outer rail is positive. Longitudinal creep forces are forces on the rail, positive
    forward. Vertical forces are the loads of the wheels on the rails (normal to the track plane).
    """

    radius_m: float
    superelevation_m: float
    speed_m_per_s: float
    unbalance_m: float
    leading: bool
    wind_pressure_pa: float
    buff_force_n: float
    displacements: tuple[float, ...]  # q, DOF_NAMES order
    angle_of_attack_rad: tuple[float, float]
    flange_contact: tuple[int, int]  # per axle: 1 outer rail, -1 inner rail, 0 none
    loads: BodyLoads
    static_wheel_load_n: float
    lateral_creep_n: tuple[float, float, float, float]
    longitudinal_creep_n: tuple[float, float, float, float]
    flange_n: tuple[float, float, float, float]
    gravitational_n: tuple[float, float, float, float]
    vertical_n: tuple[float, float, float, float]
    creep_scale: tuple[float, float, float, float]  # factor on the creep coefficients from the adhesion limit
    f11_n: tuple[float, float, float, float]  # creep coefficients applied (after reduction and scaling)
    f22_n: tuple[float, float, float, float]
    f23_nm: tuple[float, float, float, float]  # spin coefficient (reduced, not applied)
    suspension_forces: tuple[float, ...]  # generalised forces of the springs on each DOF
    residual_relative: float
    iterations: int
    adhesion_limit: str = "both"
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def lateral_n(self) -> np.ndarray:
        """Total lateral force of each wheel on its rail [N], positive outward."""
        return np.array(self.lateral_creep_n) + np.array(self.flange_n) + np.array(self.gravitational_n)

    @property
    def axle_lateral_n(self) -> np.ndarray:
        """Net lateral force of each axle on the track [N], positive outward."""
        return self.lateral_n.reshape(2, 2).sum(axis=1)

    @property
    def axle_vertical_n(self) -> np.ndarray:
        return np.array(self.vertical_n).reshape(2, 2).sum(axis=1)

    @property
    def l_over_v(self) -> np.ndarray:
        """|L|/V of each wheel (infinite for an unloaded wheel)."""
        v = np.array(self.vertical_n)
        with np.errstate(divide="ignore"):
            return np.where(v > 0.0, np.abs(self.lateral_n) / np.where(v > 0.0, v, 1.0), np.inf)

    @property
    def truck_side_l_over_v(self) -> np.ndarray:
        """|sum L| / sum V of the truck's two wheels on each rail (outer, inner)."""
        lat = self.lateral_n
        v = np.array(self.vertical_n)
        sides = []
        for idx in ((0, 2), (1, 3)):
            vert = v[list(idx)].sum()
            sides.append(abs(lat[list(idx)].sum()) / vert if vert > 0 else math.inf)
        return np.array(sides)

    @property
    def load_ratio(self) -> np.ndarray:
        """Vertical wheel load over the nominal tangent-track wheel load (sec. 2.5)."""
        return np.array(self.vertical_n) / self.static_wheel_load_n

    def to_frame(self) -> Any:
        """The four wheels' forces [N], L/V and load ratio as a pandas DataFrame
        (:func:`ipeep.frames.wheels_frame`)."""
        from ipeep.frames import wheels_frame

        return wheels_frame(self, WHEELS)

    def to_dict(self) -> dict:
        """JSON-ready summary in SI, unit-suffixed keys (the wheel quantities of the properties above, computed
        on floats with the same operations)."""
        q = dict(zip(DOF_NAMES, self.displacements, strict=True))
        vertical, n0 = self.vertical_n, self.static_wheel_load_n
        lateral = [c + f + g for c, f, g in zip(self.lateral_creep_n, self.flange_n, self.gravitational_n,
                                                strict=True)]
        wheels = {}
        for i, name in enumerate(WHEELS):
            wheels[name] = {
                "lateral_creep_n": self.lateral_creep_n[i], "longitudinal_creep_n": self.longitudinal_creep_n[i],
                "flange_n": self.flange_n[i], "gravitational_n": self.gravitational_n[i],
                "lateral_n": lateral[i], "vertical_n": vertical[i],
                "l_over_v": abs(lateral[i]) / vertical[i] if vertical[i] > 0.0 else math.inf,
                "load_ratio": vertical[i] / n0,
                "f11_n": self.f11_n[i], "f22_n": self.f22_n[i], "creep_scale": self.creep_scale[i],
            }
        sides = [abs(lateral[o] + lateral[i]) / (vertical[o] + vertical[i]) if vertical[o] + vertical[i] > 0
                 else math.inf for o, i in ((0, 2), (1, 3))]
        return {
            "radius_m": self.radius_m, "superelevation_m": self.superelevation_m,
            "speed_m_per_s": self.speed_m_per_s, "unbalance_m": self.unbalance_m,
            "truck": "leading" if self.leading else "trailing",
            "wind_pressure_pa": self.wind_pressure_pa, "buff_force_n": self.buff_force_n,
            "wheelset_lateral_m": [q["x_a1"], q["x_a2"]], "wheelset_yaw_rad": [q["psi_a1"], q["psi_a2"]],
            "angle_of_attack_rad": list(self.angle_of_attack_rad),
            "truck_lateral_m": q["x_t"], "truck_yaw_rad": q["psi_t"], "truck_roll_rad": q["phi_t"],
            "carbody_roll_rad": self.loads.carbody_roll_rad, "carbody_lateral_m": self.loads.carbody_lateral_m,
            "active_roll_rad": self.loads.active_roll_rad,
            "secondary_lateral_deflection_m": self.loads.secondary_deflection_m,
            "on_lateral_stops": self.loads.on_lateral_stops,
            "flange_contact": ["outer" if c > 0 else "inner" if c < 0 else "none" for c in self.flange_contact],
            "wheels": wheels,
            "axle_lateral_n": [lateral[0] + lateral[1], lateral[2] + lateral[3]],
            "axle_vertical_n": [vertical[0] + vertical[1], vertical[2] + vertical[3]],
            "truck_side_l_over_v": {"outer": sides[0], "inner": sides[1]},
            "static_wheel_load_n": self.static_wheel_load_n,
            "residual_relative": self.residual_relative, "iterations": self.iterations,
            "adhesion_limit": self.adhesion_limit, "notes": list(self.notes),
        }


@dataclass(frozen=True)
class CurvingBatch:
    """Equilibria of many curves and speeds for one truck: the outputs of :class:`CurvingResult` as arrays.

    Axis 0 is the problem, axis 1 the wheel (``front_outer, front_inner, rear_outer, rear_inner``); signs and
    units as in :class:`CurvingResult`. Rows of unsolved problems (``solved`` False, reason in ``failure``) hold
    the last iterate and are not to be used.
    """

    radius_m: np.ndarray  # (n,)
    superelevation_m: np.ndarray  # (n,)
    speed_m_per_s: np.ndarray  # (n,)
    unbalance_m: np.ndarray  # (n,)
    loads: tuple[BodyLoads, ...]
    displacements: np.ndarray  # (n, 7)
    flange_contact: np.ndarray  # (n, 2)
    lateral_creep_n: np.ndarray  # (n, 4)
    longitudinal_creep_n: np.ndarray
    flange_n: np.ndarray
    gravitational_n: np.ndarray
    vertical_n: np.ndarray
    creep_scale: np.ndarray
    f11_n: np.ndarray  # applied (reduced and scaled)
    f22_n: np.ndarray
    f23_nm: np.ndarray  # reduced, not applied
    suspension_forces: np.ndarray  # (n, 7)
    residual_relative: np.ndarray  # (n,)
    iterations: np.ndarray  # (n,)
    failure: tuple[str | None, ...]
    static_wheel_load_n: float

    @property
    def solved(self) -> np.ndarray:
        """Whether each problem has a solution."""
        return np.array([f is None for f in self.failure], dtype=bool)

    @property
    def lateral_n(self) -> np.ndarray:
        """Total lateral force of each wheel on its rail [N], positive outward (creep + flange + gravity)."""
        return self.lateral_creep_n + self.flange_n + self.gravitational_n


_NO_CONFIGURATION = ("no flanging configuration is physically consistent (singular truck equations or inconsistent "
                     "contact); check the stiffnesses and the flange clearance")
SCALAR_BATCH_SIZE = 24
"""Batches up to this many problems are solved one problem at a time on floats (:meth:`TruckModel.solve`'s path),
larger ones on numpy columns: both execute the formulas of :mod:`ipeep.curving.equilibrium` and agree bit for
bit; a numpy call costs about as much as 30 float operations, so numpy pays only for a batch of a few dozen."""


def _unsettled(radius_m: float, speed_m_per_s: float, scale) -> str:
    return (f"the adhesion limit iteration did not settle in {MAX_ADHESION_ITERATIONS} steps (R = {radius_m:g} m, "
            f"V = {speed_m_per_s:g} m/s): creep scale factors {[round(float(s), 6) for s in scale]}")


_LOAD_COLUMNS = ("truck_load", "truck_lateral_n", "carbody_lateral_n", "wind_n", "buff_lateral_n",
                 "wheelset_lateral_n")
"""The :class:`BodyLoads` entering the equations, in the order of :func:`ipeep.curving.equilibrium.problem`."""


def _take(p: eq.Problem, index: np.ndarray) -> eq.Problem:
    """The problems ``index`` of a batch."""
    return eq.Problem(*(tuple(x[index] for x in v) if isinstance(v, tuple) else v[index] for v in p))


def _shape(v: Any) -> Any:
    return tuple(_shape(x) for x in v) if isinstance(v, tuple) else None


def _flat(v: Any) -> list:
    return [y for x in v for y in _flat(x)] if isinstance(v, tuple) else [v]


class _BatchConstants:
    """The constants of a batch: one model's own :class:`~ipeep.curving.equilibrium.Constants` (floats, the same
    for every problem), or those of several models with one column per problem, every float a row of one 2-D
    array so that the problems still iterating are taken in one indexing operation."""

    def __init__(self, constants: eq.Constants, table: np.ndarray | None = None, shapes: tuple = ()) -> None:
        self.constants, self.table, self.shapes = constants, table, shapes

    @classmethod
    def of(cls, models: list[TruckModel], n: int) -> _BatchConstants:
        """``n`` problems of each model, model after model. The suspension rows list the columns where any
        model's row is not zero: a zero term adds nothing to a finite sum, so every problem's sums are its own
        model's."""
        if len(models) == 1:
            return cls(models[0].constants)
        cs = [m.constants for m in models]
        table = np.array([m.constant_row for m in models], dtype=float)
        rows = tuple(tuple(sorted({j for c in cs for j in c.rows[i]})) for i in range(len(cs[0].rows)))
        shapes = tuple((name, _shape(getattr(cs[0], name))) for name in eq.Constants._fields if name != "rows")
        return cls._from_table(np.repeat(table, n, axis=0).T.copy(), rows, shapes)

    @classmethod
    def _from_table(cls, table: np.ndarray, rows: tuple, shapes: tuple) -> _BatchConstants:
        values = iter(table)

        def build(shape):
            return next(values) if shape is None else tuple(build(s) for s in shape)

        return cls(eq.Constants(rows=rows, **{name: build(shape) for name, shape in shapes}), table, shapes)

    def take(self, index: np.ndarray) -> _BatchConstants:
        """The constants of the problems ``index``."""
        if self.table is None:
            return self
        return self._from_table(self.table[:, index], self.constants.rows, self.shapes)


def _solve_columns(models: list[TruckModel], radii: np.ndarray, cants: np.ndarray, speeds: np.ndarray, *,
                   wind_pressure_pa: float, buff_force_n: float, active_roll_rad: float | None, yaw_torque_nm: float,
                   adhesion_limit: str, gravitational_stiffness: bool) -> list[CurvingBatch]:
    """The problems of every model solved together on numpy columns (model after model, ``len(radii)`` problems
    each): one :class:`CurvingBatch` per model. The trucks of one parameter set share their body loads."""
    n = radii.size
    batch_constants = _BatchConstants.of(models, n)
    c = batch_constants.constants
    shared: dict[int, tuple[BodyLoads, ...]] = {}
    for m in models:
        if id(m.params) not in shared:
            shared[id(m.params)] = tuple(
                body_loads(m.params, r, e, v, wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n,
                           active_roll_rad=active_roll_rad)
                for r, e, v in zip(radii.tolist(), cants.tolist(), speeds.tolist(), strict=True))
    loads = [ld for m in models for ld in shared[id(m.params)]]
    normal = np.array([ld.wheel_normal_n for ld in loads], dtype=float).reshape(len(loads), 4)
    columns = (np.array([getattr(ld, name) for ld in loads], dtype=float) for name in _LOAD_COLUMNS)
    all_radii, all_cants, all_speeds = (np.tile(x, len(models)) for x in (radii, cants, speeds))
    gauge = models[0].params.gauge if len(models) == 1 else np.repeat([m.params.gauge for m in models], n)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        problem = eq.problem(eq.ARRAY, c, tuple(np.ascontiguousarray(normal.T)), *columns, all_radii, yaw_torque_nm,
                             gravitational_stiffness)
        iterations, w, scale, config, failure = _iterate_batch(batch_constants, problem, adhesion_limit, all_radii,
                                                               all_speeds)
        out = eq.outputs(eq.ARRAY, c, problem, w, scale, config[0], config[1])
    unbalance = eq.unbalance(eq.ARRAY, all_radii, all_cants, all_speeds, gauge)
    arrays = dict(
        radius_m=all_radii, superelevation_m=all_cants, speed_m_per_s=all_speeds, unbalance_m=unbalance,
        displacements=np.column_stack(out.displacements), flange_contact=np.column_stack(config),
        lateral_creep_n=np.column_stack(out.lateral_creep),
        longitudinal_creep_n=np.column_stack(out.longitudinal_creep),
        flange_n=np.column_stack(out.flange), gravitational_n=np.column_stack(out.gravitational), vertical_n=normal,
        creep_scale=np.column_stack(scale), f11_n=np.column_stack(out.f11), f22_n=np.column_stack(out.f22),
        f23_nm=np.column_stack(problem.f23), suspension_forces=np.column_stack(out.suspension_forces),
        residual_relative=out.residual, iterations=iterations)
    return [CurvingBatch(**{k: v[i * n:(i + 1) * n] for k, v in arrays.items()}, loads=tuple(loads[i * n:(i + 1) * n]),
                         failure=failure[i * n:(i + 1) * n], static_wheel_load_n=0.5 * m.params.static_axle_load_n)
            for i, m in enumerate(models)]


def _iterate_batch(constants: _BatchConstants, p: eq.Problem, adhesion_limit: str, radii: np.ndarray,
                   speeds: np.ndarray):
    """The adhesion iteration of a batch: problems leave it as they settle or fail."""
    c = constants.constants
    n = len(radii)
    w_out = [np.full(n, np.nan) for _ in range(4)]
    scale_out = [np.ones(n) for _ in range(4)]
    config_out = [np.zeros(n, dtype=int), np.zeros(n, dtype=int)]
    iterations = np.zeros(n, dtype=int)
    failure: list[str | None] = [None] * n
    idx = np.arange(n)  # the problems still iterating
    ones = np.ones(n)
    scale = previous = (ones, ones, ones, ones)
    config = (np.zeros(n, dtype=int), np.zeros(n, dtype=int))
    for iteration in count(1):
        w, config, ok = _flanging_batch(constants, p, eq.creep_sums(p, scale), config)
        creep_x, creep_y = eq.creepages(c, p, *w)
        new = eq.adhesion_scale(eq.ARRAY, c, p, creep_x, creep_y, w[0], w[2], adhesion_limit)
        going = ok & ~eq.settled(new, scale)
        last = iteration >= MAX_ADHESION_ITERATIONS
        leaving = ~going | last
        if leaving.any():
            k = idx[leaving]
            for out, value in zip((*w_out, *scale_out, *config_out), (*w, *scale, *config), strict=True):
                out[k] = value[leaving]
            iterations[k] = iteration
            for j in idx[~ok]:
                failure[j] = _NO_CONFIGURATION
            if last:
                for j, row in zip(idx[going], np.column_stack(new)[going], strict=True):
                    failure[j] = _unsettled(radii[j], speeds[j], row)
                break
            if not going.any():
                break
            idx, p, constants = idx[going], _take(p, going), constants.take(going)
            c = constants.constants
            config, new, scale, previous = (tuple(x[going] for x in v) for v in (config, new, scale, previous))
        previous, scale = scale, eq.next_scale(eq.ARRAY, iteration, previous, scale, new)
    return iterations, tuple(w_out), tuple(scale_out), tuple(config_out), tuple(failure)


def _flanging_batch(constants: _BatchConstants, p: eq.Problem, sums: tuple, first: tuple):
    """The flanging search of :func:`ipeep.curving.equilibrium.iterate_one` for a batch: each problem tries its
    configuration ``first``, then the others in order, and keeps the first consistent one. Returns the displacements,
    configurations and whether one was found."""
    c = constants.constants
    equations = eq.wheelset_equations(c, p, sums)
    w = eq.solve_wheelsets(c, equations, *first)
    ok = eq.consistent(eq.ARRAY, c, w[0], w[2], *first)
    if ok.all():
        return w, first, ok
    w, config = [x.copy() for x in w], [x.copy() for x in first]
    rest = np.flatnonzero(~ok)
    sub = tuple(x[rest] for x in equations)
    c_rest = constants.take(rest).constants
    open_ = np.ones(rest.size, dtype=bool)
    for k1, k2 in eq.FLANGE_ORDER:
        trial = open_ & ((first[0][rest] != k1) | (first[1][rest] != k2))
        if not trial.any():
            continue
        wk = eq.solve_wheelsets(c_rest, sub, k1, k2)
        good = trial & eq.consistent(eq.ARRAY, c_rest, wk[0], wk[2], k1, k2)
        rows = rest[good]
        for out, value in zip(w, wk, strict=True):
            out[rows] = value[good]
        config[0][rows], config[1][rows] = k1, k2
        ok[rows] = True
        open_ &= ~good
        if not open_.any():
            break
    return tuple(w), tuple(config), ok


_nominal_contact = lru_cache(maxsize=64)(hertz_contact)
""":func:`~ipeep.curving.contact.hertz_contact` kept per wheel, rail and load (the two trucks of a vehicle share it)."""


class TruckModel:
    """The assembled model of one truck (leading or trailing) for repeated steady-state solutions."""

    def __init__(self, params: TruckParams, *, leading: bool = True) -> None:
        self.params = params
        self.leading = leading
        self.elements = suspension_elements(params, leading=leading)
        self.suspension_matrix = self.elements.matrix
        self.suspension_curvature_load = self.elements.curvature_load
        p = params
        nominal = 0.5 * p.static_axle_load_n
        try:
            self.nominal_patch = _nominal_contact(p.wheel_radius_m, p.rail_crown_radius_m, nominal,
                                                  p.youngs_modulus_pa, p.poisson_ratio)
        except InputError as exc:
            if exc.problems[0].field != "a_over_b":
                raise
            raise InputError(f"a wheel of {2 * p.wheel_radius_m:.4g} m diameter on a rail crown of "
                             f"{p.rail_crown_radius_m:.4g} m radius: {exc.problems[0].message}; check the wheel "
                             "diameter", field="wheel_diameter") from None
        self.nominal_wheel_load_n = nominal
        patch = self.nominal_patch
        self.constants = eq.constants(p, self.suspension_matrix, self.suspension_curvature_load, patch.f11_n,
                                      patch.f22_n, patch.f23_nm, nominal)
        self._trials = eq.flange_trials(self.constants)

    @cached_property
    def constant_row(self) -> list[float]:
        """The floats of :attr:`constants` (all but the suspension rows) in field order, for a batch of several
        models (:class:`_BatchConstants`)."""
        return [x for name in eq.Constants._fields if name != "rows" for x in _flat(getattr(self.constants, name))]

    def creep_coefficients(self, wheel_loads_n: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reduced Kalker coefficients (f11, f22, f23) at each wheel load; zero for an unloaded wheel.

        The ellipse shape does not depend on the load and its axes scale with :math:`N^{1/3}`, so
        :math:`f_{11}, f_{22} \\propto N^{2/3}` and :math:`f_{23} \\propto N` (the coefficients of
        :func:`ipeep.curving.equilibrium.problem`).
        """
        ratio = np.clip(np.asarray(wheel_loads_n, dtype=float), 0.0, None) / self.nominal_wheel_load_n
        c = self.constants
        s2 = np.cbrt(ratio) ** 2
        return c.f11 * s2, c.f22 * s2, c.f23 * ratio

    def solve(self, radius_m: float, superelevation_m: float, speed_m_per_s: float, *,
              wind_pressure_pa: float = 0.0, buff_force_n: float = 0.0, active_roll_rad: float | None = None,
              yaw_torque_nm: float = 0.0, adhesion_limit: Literal["axle", "wheel", "both"] = "both",
              gravitational_stiffness: bool = True) -> CurvingResult:
        """Equilibrium of the truck; see :func:`solve_truck`.

        The problem is solved on Python floats (no numpy call in the iteration), with the formulas
        :meth:`solve_batch` applies to its columns.
        """
        _check_adhesion_limit(adhesion_limit)
        radius, cant, speed = float(radius_m), float(superelevation_m), float(speed_m_per_s)
        loads = body_loads(self.params, radius, cant, speed, wind_pressure_pa=wind_pressure_pa,
                           buff_force_n=buff_force_n, active_roll_rad=active_roll_rad)
        c = self.constants
        p = eq.problem(eq.SCALAR, c, loads.wheel_normal_n, *(getattr(loads, name) for name in _LOAD_COLUMNS), radius,
                       yaw_torque_nm, gravitational_stiffness)
        iterations, w, scale, config = self._iterate_one(p, adhesion_limit, radius, speed)
        out = eq.outputs(eq.SCALAR, c, p, w, scale, config[0], config[1])
        return _built(
            CurvingResult, radius_m=radius, superelevation_m=cant, speed_m_per_s=speed,
            unbalance_m=eq.unbalance(eq.SCALAR, radius, cant, speed, self.params.gauge), leading=self.leading,
            wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n, displacements=out.displacements,
            angle_of_attack_rad=(-w[1], -w[3]), flange_contact=config, loads=loads,
            static_wheel_load_n=0.5 * self.params.static_axle_load_n, lateral_creep_n=out.lateral_creep,
            longitudinal_creep_n=out.longitudinal_creep, flange_n=out.flange, gravitational_n=out.gravitational,
            vertical_n=loads.wheel_normal_n, creep_scale=scale, f11_n=out.f11, f22_n=out.f22, f23_nm=p.f23,
            suspension_forces=out.suspension_forces, residual_relative=out.residual, iterations=iterations,
            adhesion_limit=adhesion_limit, notes=_notes(loads.wheel_normal_n, loads.on_lateral_stops, scale))

    def _iterate_one(self, p: eq.Problem, adhesion_limit: str, radius: float, speed: float):
        """The adhesion iteration of one problem (:func:`ipeep.curving.equilibrium.iterate_one`): (iterations,
        wheelset displacements, scale factors, flanging)."""
        iterations, w, scale, config, unsettled = eq.iterate_one(self.constants, p, adhesion_limit, self._trials,
                                                                 MAX_ADHESION_ITERATIONS)
        if config is None:
            raise ConvergenceError(_NO_CONFIGURATION)
        if unsettled is not None:
            raise ConvergenceError(_unsettled(radius, speed, unsettled))
        return iterations, w, scale, config

    def solve_many(self, radii_m, superelevations_m, speeds_m_per_s, *, wind_pressure_pa: float = 0.0,
                   buff_force_n: float = 0.0, active_roll_rad: float | None = None, yaw_torque_nm: float = 0.0,
                   adhesion_limit: Literal["axle", "wheel", "both"] = "both",
                   gravitational_stiffness: bool = True) -> list[CurvingResult | ConvergenceError]:
        """Equilibria of many curves and speeds at once, as one :class:`CurvingResult` per problem.

        Parameters and solution as :meth:`solve_batch`.

        Returns
        -------
        list of CurvingResult or ConvergenceError
            One entry per problem: its result, or the error saying why it has none.

        References
        ----------
        Report sec. 2.5 and appendix C, eqs. (C-1)-(C-10).
        """
        radii, cants, speeds = _columns(radii_m, superelevations_m, speeds_m_per_s)
        options = dict(wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n, active_roll_rad=active_roll_rad,
                       yaw_torque_nm=yaw_torque_nm, adhesion_limit=adhesion_limit,
                       gravitational_stiffness=gravitational_stiffness)
        if radii.size <= SCALAR_BATCH_SIZE:
            return [self._solve_or_error(r, e, v, options) for r, e, v in zip(radii.tolist(), cants.tolist(),
                                                                               speeds.tolist(), strict=True)]
        return self._results(self.solve_batch(radii, cants, speeds, **options), wind_pressure_pa, buff_force_n,
                             adhesion_limit)

    def _solve_or_error(self, radius: float, cant: float, speed: float, options: dict) \
            -> CurvingResult | ConvergenceError:
        try:
            return self.solve(radius, cant, speed, **options)
        except ConvergenceError as exc:
            return exc

    def solve_batch(self, radii_m, superelevations_m, speeds_m_per_s, *, wind_pressure_pa: float = 0.0,
                    buff_force_n: float = 0.0, active_roll_rad: float | None = None, yaw_torque_nm: float = 0.0,
                    adhesion_limit: Literal["axle", "wheel", "both"] = "both",
                    gravitational_stiffness: bool = True) -> CurvingBatch:
        """Equilibria of many curves and speeds at once, the equations of all problems solved on numpy columns.

        Each problem iterates exactly as :meth:`solve` does (its own adhesion iteration and flanging search), with
        the same formulas (:mod:`ipeep.curving.equilibrium`) applied to arrays, so a problem's result does not
        depend on the others and equals its single solution bit for bit. A batch of up to
        :data:`SCALAR_BATCH_SIZE` problems is solved one problem at a time. The wheel forces follow from the
        solution as in :func:`solve_truck`:

        .. math:: L = f_{22}\\psi + K_r (x \\mp \\sigma) \\pm N\\left(\\lambda \\pm \\frac{W}{N_o + N_i}
                  \\frac{\\lambda x}{a_1}\\right), \\qquad
                  F_x = \\mp f_{11}\\left(\\frac{\\lambda x}{r_0} - \\frac{a_1}{R}\\right)

        (creep, flange and gravitational parts, outer wheel upper sign).

        Parameters
        ----------
        radii_m, superelevations_m, speeds_m_per_s : array_like
            Curve radius [m], superelevation [m] and speed [m/s] of each problem (equal lengths).
        wind_pressure_pa, buff_force_n, active_roll_rad, yaw_torque_nm, adhesion_limit, gravitational_stiffness
            As for :func:`solve_truck`, the same for every problem.

        Returns
        -------
        CurvingBatch

        Raises
        ------
        InputError
            Bad input for any problem (non-positive radius, impossible superelevation, ...).

        References
        ----------
        Report sec. 2.5 and appendix C, eqs. (C-1)-(C-10).
        """
        options = dict(wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n, active_roll_rad=active_roll_rad,
                       yaw_torque_nm=yaw_torque_nm, adhesion_limit=adhesion_limit,
                       gravitational_stiffness=gravitational_stiffness)
        return _solved([self], radii_m, superelevations_m, speeds_m_per_s, options)[0][0]

    def _solve_columns(self, radii: np.ndarray, cants: np.ndarray, speeds: np.ndarray, **options) -> CurvingBatch:
        """:meth:`solve_batch` on numpy columns, one entry per problem."""
        return _solve_columns([self], radii, cants, speeds, **options)[0]

    def _results(self, batch: CurvingBatch, wind: float, buff: float, adhesion_limit: str,
                 rows: list[int] | None = None) -> list[CurvingResult | ConvergenceError]:
        """The problems of a batch (or its problems ``rows``) as :class:`CurvingResult` (or the error of an
        unsolved one)."""
        rows = list(range(len(batch.failure))) if rows is None else rows
        columns = {name: getattr(batch, name)[rows].tolist() for name in (
            "radius_m", "superelevation_m", "speed_m_per_s", "unbalance_m", "displacements", "flange_contact",
            "lateral_creep_n", "longitudinal_creep_n", "flange_n", "gravitational_n", "vertical_n", "creep_scale",
            "f11_n", "f22_n", "f23_nm", "suspension_forces", "residual_relative", "iterations")}
        out: list[CurvingResult | ConvergenceError] = []
        for k, row_index in enumerate(rows):
            failure, loads = batch.failure[row_index], batch.loads[row_index]
            if failure is not None:
                out.append(ConvergenceError(failure))
                continue
            row = {name: values[k] for name, values in columns.items()}
            q, config, scale = row["displacements"], row["flange_contact"], row["creep_scale"]
            out.append(_built(
                CurvingResult, radius_m=row["radius_m"], superelevation_m=row["superelevation_m"],
                speed_m_per_s=row["speed_m_per_s"], unbalance_m=row["unbalance_m"], leading=self.leading,
                wind_pressure_pa=wind, buff_force_n=buff, displacements=tuple(q),
                angle_of_attack_rad=(-q[PSI1], -q[PSI2]), flange_contact=(config[0], config[1]), loads=loads,
                static_wheel_load_n=batch.static_wheel_load_n, lateral_creep_n=tuple(row["lateral_creep_n"]),
                longitudinal_creep_n=tuple(row["longitudinal_creep_n"]), flange_n=tuple(row["flange_n"]),
                gravitational_n=tuple(row["gravitational_n"]), vertical_n=tuple(row["vertical_n"]),
                creep_scale=tuple(scale), f11_n=tuple(row["f11_n"]), f22_n=tuple(row["f22_n"]),
                f23_nm=tuple(row["f23_nm"]), suspension_forces=tuple(row["suspension_forces"]),
                residual_relative=row["residual_relative"], iterations=row["iterations"],
                adhesion_limit=adhesion_limit, notes=_notes(loads.wheel_normal_n, loads.on_lateral_stops, scale)))
        return out


def _stacked(results: list[CurvingResult]) -> CurvingBatch:
    """Solutions of single problems as the rows of a :class:`CurvingBatch`."""
    def column(name: str, dtype=float) -> np.ndarray:
        return np.array([getattr(r, name) for r in results], dtype=dtype)

    return CurvingBatch(
        radius_m=column("radius_m"), superelevation_m=column("superelevation_m"),
        speed_m_per_s=column("speed_m_per_s"), unbalance_m=column("unbalance_m"),
        loads=tuple(r.loads for r in results), displacements=column("displacements"),
        flange_contact=column("flange_contact", int), lateral_creep_n=column("lateral_creep_n"),
        longitudinal_creep_n=column("longitudinal_creep_n"), flange_n=column("flange_n"),
        gravitational_n=column("gravitational_n"), vertical_n=column("vertical_n"),
        creep_scale=column("creep_scale"), f11_n=column("f11_n"), f22_n=column("f22_n"), f23_nm=column("f23_nm"),
        suspension_forces=column("suspension_forces"), residual_relative=column("residual_relative"),
        iterations=column("iterations", int), failure=(None,) * len(results),
        static_wheel_load_n=results[0].static_wheel_load_n)


def _built(cls: type, **fields: Any) -> Any:
    """An instance of the frozen dataclass ``cls`` from all its fields, equal to ``cls(**fields)``.

    The ``__init__`` of a frozen dataclass sets each field with a call of ``object.__setattr__``; for the 27
    fields of a :class:`CurvingResult` and the 15 of its :class:`BodyLoads` that was a sixth of a single truck
    solution (issue 17). Here the fields go into the instance's ``__dict__`` at once. Fields missing or unknown
    raise TypeError, as the constructor would.
    """
    if fields.keys() != cls.__dataclass_fields__.keys():
        raise TypeError(f"{cls.__name__} takes exactly its fields {list(cls.__dataclass_fields__)}, got {list(fields)}")
    obj = object.__new__(cls)
    obj.__dict__.update(fields)
    return obj


def _notes(vertical_n, on_stops: bool, scale) -> tuple[str, ...]:
    """The notes of a solution: overturning, carbody on the lateral stops, creep limited by adhesion."""
    notes = []
    if min(vertical_n) <= 0.0:
        notes.append("a wheel is unloaded (vertical load <= 0): the vehicle overturns")
    if on_stops:
        notes.append("the carbody rests on the secondary lateral stops")
    if min(scale) < 1.0:
        notes.append("creep forces limited by adhesion")
    return tuple(notes)


def _check_adhesion_limit(adhesion_limit: str) -> None:
    if adhesion_limit not in ("axle", "wheel", "both"):
        raise InputError(f"adhesion_limit must be 'axle', 'wheel' or 'both', got {adhesion_limit!r}",
                         field="adhesion_limit")


MIN_CURVE_RADIUS_M = 15.24
"""Smallest curve radius the curving model takes [m]: 50 ft, where a 100-ft chord spans the half circle (the
degree of curve of the track-shift limit has no meaning below it, and no passenger track is that sharp)."""
MAX_CURVING_SPEED_M_PER_S = 200.0
"""Highest speed the curving model takes [m/s] (the physical range of a speed, :mod:`ipeep.units`)."""


def _columns(radii_m, superelevations_m, speeds_m_per_s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The problems' radii, superelevations and speeds as equal 1-D float arrays, each checked: finite numbers,
    radii from :data:`MIN_CURVE_RADIUS_M`, speeds in [0, :data:`MAX_CURVING_SPEED_M_PER_S`]."""
    columns = []
    for values, name in ((radii_m, "radius_m"), (superelevations_m, "superelevation_m"),
                         (speeds_m_per_s, "speed_m_per_s")):
        try:
            column = np.atleast_1d(np.asarray(values, dtype=float))
        except (TypeError, ValueError):
            raise InputError(f"expected real numbers, not {values!r:.60}", field=name) from None
        if not np.all(np.isfinite(column)):
            raise InputError(f"expected finite numbers, not {column[~np.isfinite(column)][0]!r}", field=name)
        columns.append(column)
    radii, cants, speeds = columns
    if not radii.shape == cants.shape == speeds.shape or radii.ndim != 1:
        raise InputError("radii, superelevations and speeds must be 1-D arrays of equal length", field="radius")
    if radii.size and radii.min() < MIN_CURVE_RADIUS_M:
        raise InputError(f"a curve radius of {radii.min():g} m is below the curving model's smallest, "
                         f"{MIN_CURVE_RADIUS_M:g} m (50 ft)", field="radius_m")
    if speeds.size and not (speeds.min() >= 0.0 and speeds.max() <= MAX_CURVING_SPEED_M_PER_S):
        raise InputError(f"speeds must lie in [0, {MAX_CURVING_SPEED_M_PER_S:g}] m/s", field="speed_m_per_s")
    return radii, cants, speeds


@lru_cache(maxsize=64)
def truck_model(params: TruckParams, leading: bool = True) -> TruckModel:
    """The :class:`TruckModel` of a truck, built once per parameter set and kept (a model is never changed).

    Parameters
    ----------
    params : TruckParams
        Truck parameters.
    leading : bool
        Leading (``b_4 > 0``) or trailing truck.

    Returns
    -------
    TruckModel

    References
    ----------
    Report appendix C, eqs. (C-1)-(C-7) (the model assembled).
    """
    return TruckModel(params, leading=leading)


def solve_truck(params: TruckParams, radius_m: float, superelevation_m: float, speed_m_per_s: float, *,
                leading: bool = True, wind_pressure_pa: float = 0.0, buff_force_n: float = 0.0,
                active_roll_rad: float | None = None, yaw_torque_nm: float = 0.0,
                adhesion_limit: Literal["axle", "wheel", "both"] = "both",
                gravitational_stiffness: bool = True) -> CurvingResult:
    """Steady-state curving equilibrium of a two-axle rigid-frame truck (appendix C).

    Solves the seven equations (C-1)-(C-7) with the carbody loads of (C-8), (C-9), iterating as the
    report describes: vertical wheel loads from the overturning moment; Kalker creep coefficients at
    each wheel load (times ``creep_reduction``); creep coefficients scaled down until the adhesion limit
    holds; every flanging configuration tried and the consistent one kept.

    Wheelset lateral (outer wheel ``o``, inner ``i``, axle load ``W = N_o + N_i``):

    .. math::

        (f_{22,o} + f_{22,i})\\psi_a + \\frac{W\\lambda}{a_1} x_a + (N_o - N_i)\\lambda
        + K_{xp}(\\ldots) + K_r (x_a \\mp \\sigma) - P_a = 0

    Wheelset yaw:

    .. math::

        -\\frac{(f_{11,o} + f_{11,i}) a_1 \\lambda}{r_0} x_a + (f_{11,o} + f_{11,i})\\frac{a_1^2}{R}
        - W\\lambda a_1 \\psi_a + K(\\ldots) = 0

    Parameters
    ----------
    params : TruckParams
        Vehicle parameters.
    radius_m : float
        Curve radius [m].
    superelevation_m : float
        Superelevation E [m].
    speed_m_per_s : float
        Speed [m/s].
    leading : bool
        Leading (``b_4 > 0``) or trailing truck.
    wind_pressure_pa : float
        Side wind pressure on the carbody [Pa] (the report: 15 psf, :data:`WIND_PRESSURE_PA`), outward.
    buff_force_n : float
        Longitudinal coupler force [N], positive buff (compression), negative draft.
    active_roll_rad : float or None
        Active carbody roll angle [rad]; None: the appendix B tilt model,
        :func:`ipeep.curves.carbody.active_tilt_angle` (tilting cars only).
    yaw_torque_nm : float
        Constant yaw torque on the truck frame, TORQS of (C-1) [N m].
    adhesion_limit : {"both", "axle", "wheel"}
        ``"axle"``: the report's limit of creep plus gravitational force per axle to :math:`\\mu W`;
        ``"wheel"``: Coulomb's limit of each wheel's creep force resultant to :math:`\\mu N` (modern practice,
        Kalker 1967); ``"both"`` (default): both, since the report's rule alone lets a lightly loaded wheel
        carry more creep force than its friction allows.
    gravitational_stiffness : bool
        Include the gravitational stiffness terms (the report does).

    Returns
    -------
    CurvingResult

    Raises
    ------
    InputError
        Bad parameters (non-positive radius, impossible superelevation, ...).
    ConvergenceError
        The adhesion iteration did not settle or no flanging configuration is consistent.

    References
    ----------
    Report sec. 2.5 and appendix C, eqs. (C-1)-(C-10).
    """
    return truck_model(params, leading).solve(
        radius_m, superelevation_m, speed_m_per_s, wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n,
        active_roll_rad=active_roll_rad, yaw_torque_nm=yaw_torque_nm, adhesion_limit=adhesion_limit,
        gravitational_stiffness=gravitational_stiffness)


def solve_models(models, radii_m, superelevations_m, speeds_m_per_s, *, wind_pressure_pa: float = 0.0,
                 buff_force_n: float = 0.0, active_roll_rad: float | None = None, yaw_torque_nm: float = 0.0,
                 adhesion_limit: Literal["axle", "wheel", "both"] = "both", gravitational_stiffness: bool = True) \
        -> list[list[CurvingResult | ConvergenceError]]:
    """:meth:`TruckModel.solve_many` of several truck models on the same curves and speeds, in one batch.

    Parameters
    ----------
    models : sequence of TruckModel
        The trucks (any vehicles, leading or trailing).
    radii_m, superelevations_m, speeds_m_per_s : array_like
        Curve radius [m], superelevation [m] and speed [m/s] of each problem (equal lengths).
    wind_pressure_pa, buff_force_n, active_roll_rad, yaw_torque_nm, adhesion_limit, gravitational_stiffness
        As for :func:`solve_truck`, the same for every problem.

    Returns
    -------
    list of list of CurvingResult or ConvergenceError
        ``out[m][k]``: model ``m`` on problem ``k``, its result or the error saying why it has none.

    References
    ----------
    Report sec. 2.5 and appendix C, eqs. (C-1)-(C-10).
    """
    options = dict(wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n, active_roll_rad=active_roll_rad,
                   yaw_torque_nm=yaw_torque_nm, adhesion_limit=adhesion_limit,
                   gravitational_stiffness=gravitational_stiffness)
    models = list(models)
    solved = _solved(models, radii_m, superelevations_m, speeds_m_per_s, options)
    return [m._results(batch, wind_pressure_pa, buff_force_n, adhesion_limit) if results is None else results
            for m, (batch, results) in zip(models, solved, strict=True)]


def _solved(models: list[TruckModel], radii_m, superelevations_m, speeds_m_per_s, options: dict) \
        -> list[tuple[CurvingBatch, list[CurvingResult] | None]]:
    """Each model's :class:`CurvingBatch` of the problems, with its results where they were solved one at a time.

    The inputs are checked (the adhesion limit, equal columns). Up to :data:`SCALAR_BATCH_SIZE` problems in all
    are solved one at a time on floats; otherwise, or for a model with an unsolved problem (whose last iterate
    only the columns keep), all the models' problems are solved together on numpy columns
    (:func:`_solve_columns`).
    """
    _check_adhesion_limit(options["adhesion_limit"])
    radii, cants, speeds = _columns(radii_m, superelevations_m, speeds_m_per_s)
    if len(models) * radii.size <= SCALAR_BATCH_SIZE:
        problems = list(zip(radii.tolist(), cants.tolist(), speeds.tolist(), strict=True))
        out = []
        for m in models:
            solved = [m._solve_or_error(r, e, v, options) for r, e, v in problems]
            if any(isinstance(x, ConvergenceError) for x in solved):
                out.append((_solve_columns([m], radii, cants, speeds, **options)[0], None))
            else:
                out.append((_stacked(solved), solved))
        return out
    return [(batch, None) for batch in _solve_columns(models, radii, cants, speeds, **options)]
