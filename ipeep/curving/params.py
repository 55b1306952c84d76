"""Build the curving model's parameters from an :class:`ipeep.model.Vehicle` and its ``suspension`` block."""

from __future__ import annotations

from ipeep.curves.vehicle import loaded_carbody_mass, suspension_parameters
from ipeep.curving.truck import TruckParams
from ipeep.errors import InputError
from ipeep.model.corridor import Corridor
from ipeep.model.vehicle import Vehicle
from ipeep.units import INCH_M

DEFAULT_EFFECTIVE_GAUGE_M = 60.0 * INCH_M
"""Distance between the rail contact points, the report's effective gauge (appendix B), when no corridor is given."""
DEFAULT_SIDE_HEIGHT_M = 3.5
"""Exposed carbody side height used for the wind area when ``suspension.side_area`` is absent (estimate)."""
DEFAULT_COUPLER_HEIGHT_M = 34.5 * INCH_M
"""AAR standard coupler height above top of rail, the buff force height when none is given."""
DEFAULT_PASSENGER_MASS_KG = 80.0


MAX_CARBODY_CG_HEIGHT_M = 3.5
"""Highest carbody centre of gravity above the rail the curving model takes [m], well above any rail vehicle's
(bilevel coaches about 2.1 m, a loaded double-stack car about 2.9 m): higher, the car overturns at any unbalance
and its wheels' L/V has no finite value."""


def check_cg_height(vehicle: Vehicle) -> None:
    """Refuse a carbody centre of gravity above the carbody (``clearance.height``, when stated) or above
    :data:`MAX_CARBODY_CG_HEIGHT_M`, naming ``suspension.carbody_cg_height``."""
    s = vehicle.suspension
    if s is None:
        return
    top, what = MAX_CARBODY_CG_HEIGHT_M, f"the curving model's limit of {MAX_CARBODY_CG_HEIGHT_M:g} m"
    if vehicle.clearance is not None and vehicle.clearance.height < top:
        top = vehicle.clearance.height
        what = f"the carbody's height (clearance.height, {top:.2f} m)"
    if s.carbody_cg_height >= top:
        raise InputError(f"the carbody's centre of gravity {s.carbody_cg_height:.2f} m above the rail is not below "
                         f"{what}", field="suspension.carbody_cg_height")


def curving_params_from_model(vehicle: Vehicle, *, corridor: Corridor | None = None, load_factor: float = 0.0,
                              passenger_mass_kg: float = DEFAULT_PASSENGER_MASS_KG) -> TruckParams:
    """The appendix C parameters of a vehicle.

    Mapping (schema field -> report symbol): ``suspension.primary.lateral_stiffness`` K_xp,
    ``longitudinal_stiffness`` K_yp, ``vertical_stiffness`` K_zp, ``longitudinal_spring_half_spacing`` a_k1
    (default the vertical spacing), ``vertical_spring_half_spacing`` a_k4, ``lateral_stiffness_height`` d_k,
    ``lateral_stiffness_offset`` b_k4 = b_k5; ``secondary.lateral_stiffness`` K_xs, ``vertical_stiffness`` K_zs,
    ``yaw_stiffness`` K_psi_s, ``auxiliary_roll_stiffness`` K_phi_s, ``vertical_spring_half_spacing`` a_2,
    ``lateral_stiffness_height`` d_1, ``lateral_stop_clearance`` X_CM, ``centre_plate_offset`` b_5 - b_4;
    ``truck_frame_cg_height`` d_2, ``carbody_cg_height`` d_3, ``centre_of_pressure_height`` d_4 (default d_3),
    ``buff_height`` d_5 (default the vehicle's coupler height, else 34.5 in), ``tilt.roll_centre_height`` d_6;
    ``truck_wheelbase`` 2 b_1, ``truck_centres`` 2 b_4; ``wheel_diameter`` 2 r_o;
    ``wheel_rail.contact_half_gauge`` a_1 (default half the effective gauge); the corridor's
    ``effective_gauge`` G (default 60 in) for the cant angle and the unbalance, and its
    ``rail_lateral_stiffness`` K_r. The carbody mass adds ``load_factor`` times the passenger load
    (:func:`ipeep.curves.vehicle.loaded_carbody_mass`).

    Parameters
    ----------
    vehicle : Vehicle
        A vehicle with a ``suspension`` block.
    corridor : Corridor, optional
        Supplies the effective gauge and the lateral rail stiffness.
    load_factor : float
        Passenger load factor [-], in ``[0, 1.5]``.
    passenger_mass_kg : float
        Mass of one passenger [kg].

    Returns
    -------
    TruckParams

    Raises
    ------
    InputError
        The vehicle has no ``suspension`` block, a load factor outside ``[0, 1.5]``, or a carbody centre of
        gravity above the carbody (:func:`check_cg_height`).

    References
    ----------
    Report appendix C, nomenclature C.2 and eqs. (C-1)-(C-9); appendix B, eq. (B-1) (effective gauge).
    """
    carbody_mass = loaded_carbody_mass(vehicle, load_factor, passenger_mass_kg, model="the curving model")
    s = vehicle.suspension
    check_cg_height(vehicle)
    gauge = corridor.effective_gauge if corridor is not None else DEFAULT_EFFECTIVE_GAUGE_M
    side_area = s.side_area if s.side_area is not None else vehicle.length * DEFAULT_SIDE_HEIGHT_M
    buff_height = s.buff_height if s.buff_height is not None else (
        vehicle.coupler_height if vehicle.coupler_height is not None else DEFAULT_COUPLER_HEIGHT_M)
    pri, sec, wr = s.primary, s.secondary, s.wheel_rail
    extra = {}
    if corridor is not None:
        extra["rail_lateral_stiffness_n_per_m"] = corridor.rail_lateral_stiffness
    if sec.lateral_stop_clearance is not None:
        extra["lateral_stop_clearance_m"] = sec.lateral_stop_clearance
    if s.tilt is not None:
        extra["roll_centre_height_m"] = s.tilt.roll_centre_height
        extra["max_tilt_rad"] = s.tilt.max_angle
        extra["tilt_compensation"] = s.tilt.compensation
    return TruckParams(
        **suspension_parameters(vehicle, carbody_mass),
        wheelset_mass_kg=s.wheelset_mass,
        wheel_radius_m=0.5 * vehicle.wheel_diameter,
        half_gauge_m=wr.contact_half_gauge if wr.contact_half_gauge is not None else 0.5 * gauge,
        effective_gauge_m=gauge,
        wheelbase_m=vehicle.truck_wheelbase, truck_centres_m=vehicle.truck_centres,
        primary_longitudinal_stiffness_n_per_m=pri.longitudinal_stiffness,
        primary_longitudinal_half_spacing_m=(pri.longitudinal_spring_half_spacing
                                             if pri.longitudinal_spring_half_spacing is not None
                                             else pri.vertical_spring_half_spacing),
        primary_vertical_half_spacing_m=pri.vertical_spring_half_spacing,
        primary_lateral_offset_m=pri.lateral_stiffness_offset,
        secondary_vertical_stiffness_n_per_m=sec.vertical_stiffness,
        secondary_vertical_half_spacing_m=sec.vertical_spring_half_spacing,
        secondary_yaw_stiffness_nm_per_rad=sec.yaw_stiffness,
        secondary_roll_stiffness_nm_per_rad=sec.auxiliary_roll_stiffness,
        lateral_stop_stiffness_n_per_m=sec.lateral_stop_stiffness,
        centre_plate_offset_m=sec.centre_plate_offset,
        centre_of_pressure_height_m=s.centre_of_pressure_height, buff_height_m=buff_height,
        conicity=wr.conicity, flange_angle_rad=wr.flange_angle,
        friction_coefficient=wr.friction_coefficient, rail_crown_radius_m=wr.rail_head_radius,
        youngs_modulus_pa=wr.youngs_modulus, poisson_ratio=wr.poisson_ratio, creep_reduction=wr.creep_reduction,
        side_area_m2=side_area, car_length_m=vehicle.length, **extra,
    )
