"""Suspension, mass and geometry data of a vehicle: one description shared by appendices B, C and D.

The report's three vehicle models (curve speed, appendix B; steady-state curving, appendix C; ride,
appendix D) use overlapping sets of the same physical parameters under different symbols. ipeep keeps
one set, named for what it is; each field's description gives the report's symbols. All heights are
above the wheel/rail interface (top of rail). Stiffnesses are *per axle* (primary) and *per truck*
(secondary), as in the report.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from ipeep.errors import InputError
from ipeep.model.base import Fraction, Spec
from ipeep.units import (
    Angle,
    Area,
    Damping,
    Frequency,
    Inertia,
    Length,
    Mass,
    Pressure,
    Ratio,
    RotationalDamping,
    RotationalStiffness,
    SmallLength,
    Stiffness,
)


class PrimarySuspension(Spec):
    """Axle-box suspension between each wheelset and its truck frame (values per axle)."""

    lateral_stiffness: Stiffness = Field(gt=0, description="K_xp, primary lateral stiffness per axle (B, C)")
    longitudinal_stiffness: Stiffness = Field(gt=0, description="K_yp, primary longitudinal stiffness per axle (C)")
    vertical_stiffness: Stiffness = Field(gt=0, description="K_zp, primary vertical stiffness per axle (B, C, D)")
    vertical_damping: Damping = Field("0 N*s/m", ge=0, description="primary vertical damping per axle (D)")
    lateral_damping: Damping = Field("0 N*s/m", ge=0, description="primary lateral damping per axle (D)")
    vertical_spring_half_spacing: Length = Field(
        description="a_1 (B) / a_k4, a_k5 (C): half the lateral distance between the primary vertical springs")
    longitudinal_spring_half_spacing: Length | None = Field(
        None, description="a_k1, a_k2 (C): half the lateral distance between primary longitudinal springs; "
                          "defaults to the vertical spring half spacing")
    lateral_stiffness_height: Length = Field(
        gt=0, description="d_1 (B) / d_k1, d_k2 (C): height of the primary lateral stiffness (about the axle centre)")
    lateral_stiffness_offset: Length = Field(
        "0 m", description="b_k4, b_k5 (C): longitudinal offset of the primary lateral stiffness from the axle, "
                           "positive forward")
    vertical_spring_height: Length | None = Field(
        None, gt=0, description="height of the primary vertical springs (D roll coupling); default the axle centre")


class SecondarySuspension(Spec):
    """Bolster/air-spring suspension between each truck frame and the carbody (values per truck)."""

    lateral_stiffness: Stiffness = Field(gt=0, description="K_xs, secondary lateral stiffness per truck")
    vertical_stiffness: Stiffness = Field(gt=0, description="K_zs, secondary vertical stiffness per truck")
    yaw_stiffness: RotationalStiffness = Field(
        "0 N*m", ge=0, description="K_psi_s, secondary yaw stiffness per truck (C)")
    auxiliary_roll_stiffness: RotationalStiffness = Field(
        "0 N*m", ge=0, description="K_phi_s, anti-roll bar stiffness per truck [N m/rad] (B, C)")
    vertical_damping: Damping = Field("0 N*s/m", ge=0, description="secondary vertical damping per truck (D)")
    lateral_damping: Damping = Field("0 N*s/m", ge=0, description="secondary lateral damping per truck (D)")
    yaw_damping: RotationalDamping | None = Field(
        None, ge=0, description="secondary yaw damping per truck, torque per angular rate (D)")
    vertical_spring_half_spacing: Length = Field(
        description="a_2: half the lateral distance between the secondary vertical springs")
    lateral_stiffness_height: Length = Field(
        gt=0, description="d_3 (B) / d_1 (C): height of the secondary lateral stiffness above top of rail")
    vertical_spring_height: Length | None = Field(
        None, gt=0, description="height of the secondary vertical springs (D roll coupling); default the "
                                "secondary lateral stiffness height")
    centre_plate_offset: Length = Field(
        "0 m", description="b_5 - b_4 (C): longitudinal offset of the centre plate from the truck frame cg")
    lateral_stop_clearance: SmallLength | None = Field(
        None, ge=0, description="X_CM: free lateral stroke of the secondary suspension before the stops (B, C)")
    lateral_stop_stiffness: Stiffness | None = Field(
        None, gt=0, description="stiffness of the lateral bump stops once engaged; default 20 x lateral stiffness")


class ActiveTilt(Spec):
    """Active carbody tilt (appendix B eqs. B-23, B-24; sec. 2.5)."""

    roll_centre_height: Length = Field(description="d_6: height of the active tilt roll centre above top of rail")
    max_angle: Angle = Field(ge=0, le=0.5, description="largest active roll angle the system can reach")
    compensation: Fraction = Field(
        1.0, description="fraction of the carbody lateral acceleration the tilt system cancels (1 = full)")


class CarbodyFlex(Spec):
    """First vertical bending mode of the carbody as a free-free beam (appendix D)."""

    frequency: Frequency = Field(gt=0, description="first vertical bending natural frequency")
    damping_ratio: Ratio = Field(0.02, ge=0, lt=1, description="modal damping ratio of the bending mode")


class SuspendedMass(Spec):
    """A mass suspended under the carbody at midcar (the Metroliner transformer, appendix D)."""

    mass: Mass = Field(gt=0)
    vertical_stiffness: Stiffness = Field(gt=0)
    vertical_damping: Damping = Field("0 N*s/m", ge=0)
    position_from_centre: Length = Field("0 m", description="longitudinal offset from the carbody centre")


class WheelRail(Spec):
    """Wheel/rail contact data of appendix C and sec. 2.5."""

    conicity: Ratio = Field(0.05, gt=0, le=1, description="lambda, effective conicity of the wheel profile")
    flange_clearance: SmallLength = Field(ge=0, description="sigma, lateral clearance between flange and rail")
    flange_angle: Angle = Field("70 deg", gt=0, lt=1.5707963267948966,
                                description="flange contact angle (Nadal's limit)")
    friction_coefficient: Ratio = Field(0.5, gt=0, le=2, description="mu, wheel/rail friction (adhesion) coefficient")
    rail_head_radius: Length = Field("10 in", gt=0, description="transverse crown radius of the rail head")
    youngs_modulus: Pressure = Field("207 GPa", gt=0, description="E of wheel and rail steel")
    poisson_ratio: Ratio = Field(0.3, gt=0, lt=0.5, description="nu of wheel and rail steel")
    contact_half_gauge: SmallLength | None = Field(
        None, gt=0, description="a_1 (C): lateral distance from the wheelset centre to each contact point; default "
                                "half the corridor's effective gauge")
    creep_reduction: Ratio = Field(
        0.5, gt=0, le=1, description="factor on Kalker's creep coefficients for contaminated rail (sec. 2.5)")


class Suspension(Spec):
    """Masses, inertias, geometry and suspension of one vehicle, shared by appendices B, C and D."""

    carbody_mass: Mass = Field(gt=0, description="W_c/g: carbody mass including its share of passengers is added "
                                           "by the models from the load factor")
    truck_frame_mass: Mass = Field(gt=0, description="W_TF/g: sprung mass of one truck (frame, bolster, motor share)")
    wheelset_mass: Mass = Field(gt=0, description="unsprung mass of one wheelset (including motor share)")
    carbody_cg_height: Length = Field(gt=0, description="d_4 (B) / d_3 (C): carbody centre of gravity height")
    truck_frame_cg_height: Length = Field(gt=0, description="d_2: truck frame centre of gravity height")
    carbody_roll_inertia: Inertia | None = Field(None, gt=0)
    carbody_pitch_inertia: Inertia | None = Field(None, gt=0)
    carbody_yaw_inertia: Inertia | None = Field(None, gt=0)
    truck_frame_roll_inertia: Inertia | None = Field(None, gt=0)
    truck_frame_pitch_inertia: Inertia | None = Field(None, gt=0)
    truck_frame_yaw_inertia: Inertia | None = Field(None, gt=0)
    wheelset_roll_inertia: Inertia | None = Field(None, gt=0)
    side_area: Area | None = Field(None, gt=0, description="carbody side area exposed to cross wind (C)")
    carbody_section_height: Length | None = Field(
        None, gt=0, description="height of the carbody section, floor to roof (D inertia estimates, seat offset)")
    centre_of_pressure_height: Length | None = Field(
        None, gt=0, description="d_4 (C): height of the carbody centre of pressure above the rail")
    buff_height: Length | None = Field(
        None, gt=0, description="d_5 (C): height of the coupler/buff force above the rail")
    primary: PrimarySuspension
    secondary: SecondarySuspension
    wheel_rail: WheelRail
    tilt: ActiveTilt | None = Field(None, description="active tilt system, if any")
    passive_tilt: bool = Field(False, description="pendular (passive) tilt, as on the Talgo or Turbotrain")
    flex: CarbodyFlex | None = None
    suspended_mass: SuspendedMass | None = None
    suspension_type: Literal["passive", "active"] | None = Field(
        None, description="for the curve table's unbalance comparison; default: active when tilt is present")

    @model_validator(mode="after")
    def _check(self) -> Suspension:
        if self.truck_frame_cg_height >= self.carbody_cg_height:
            raise InputError("truck_frame_cg_height must be below carbody_cg_height")
        if self.secondary.vertical_spring_half_spacing <= 0 or self.primary.vertical_spring_half_spacing <= 0:
            raise InputError("spring half spacings must be positive")
        return self

    @property
    def is_active(self) -> bool:
        """Whether the curve table compares against the 6-in (active) rather than 3-in (passive) unbalance."""
        if self.suspension_type is not None:
            return self.suspension_type == "active"
        return self.tilt is not None or self.passive_tilt
