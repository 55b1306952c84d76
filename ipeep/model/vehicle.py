"""A rail vehicle: the data of table 2-3 (dimensions, weights, seats, strengths, cost) that the models use."""

from __future__ import annotations

from enum import StrEnum
from typing import Literal

from pydantic import Field, model_validator

from ipeep.errors import InputError
from ipeep.model.base import Count, Name, PositiveCount, Spec
from ipeep.model.criteria import OperationalSafety, PassengerAppeal
from ipeep.model.suspension import Suspension
from ipeep.units import (
    Area,
    Energy,
    Force,
    Length,
    Mass,
    Money,
    MoneyPerDistance,
    Power,
    Ratio,
    ReactivePower,
    SmallLength,
)


class VehicleType(StrEnum):
    """Vehicle types of sec. 2.6 and 2.8 (they set import tariffs and turnaround)."""

    LOCOMOTIVE = "locomotive"
    POWER_CAR = "power_car"
    COACH = "coach"
    CAB_CAR = "cab_car"
    MULTIPLE_UNIT = "multiple_unit"

    @property
    def self_powered(self) -> bool:
        return self is VehicleType.MULTIPLE_UNIT

    @property
    def hauled(self) -> bool:
        return self in (VehicleType.COACH, VehicleType.CAB_CAR)


class DevelopmentStatus(StrEnum):
    """Development status categories a-e of sec. 2.1."""

    DESIGN = "design"
    PROTOTYPE_LITTLE_TESTING = "prototype_little_testing"
    PROTOTYPE_EXTENSIVE_TESTING = "prototype_extensive_testing"
    PRODUCTION_FEW = "production_1_25"
    PRODUCTION_MANY = "production_over_25"


class Strength(Spec):
    """Structural strengths of tables 2-4 and 2-5 (None where the builder gave no figure)."""

    buff_load: Force | None = Field(None, gt=0, description="static end (buff) load without permanent deformation")
    compressive_load_12in_above_draft: Force | None = Field(None, gt=0)
    anticlimber: Force | None = Field(None, gt=0)
    collision_post_attachment: Force | None = Field(None, gt=0)
    truck_attachment: Force | None = Field(None, gt=0)
    coupler_carrier: Force | None = Field(None, gt=0)
    draft_load: Force | None = Field(None, gt=0)
    crush_energy: Energy | None = Field(
        None, ge=0, description="energy the front-end structure absorbs by crushing in a collision (sec. 2.10)")
    standard: str | None = Field(None, description="the standard the structure was built to, e.g. 'UIC 566'")


class VehicleCost(Spec):
    """Unit price and maintenance data of sec. 2.8."""

    unit_price: Money = Field(ge=0, description="price per vehicle, in the dollars of price_year")
    maintenance_per_mile: MoneyPerDistance = Field(ge=0, description="servicing and maintenance per car-mile")
    price_source: str = Field("", description="where the price came from (reliability order of sec. 2.8)")
    price_year: int | None = Field(None, ge=1900, le=2100,
                                   description="year of the dollars of unit_price and maintenance_per_mile")


MAX_LENGTH_M = 60.0
"""Longest vehicle (over couplers or buffers, or between truck centres) a file may give [m]: twice the longest
passenger cars built (about 27 m), so that a length typed in metres instead of feet is refused."""
MAX_WIDTH_M = 5.0
"""Widest vehicle [m], above the broadest loading gauge in service (Russia's T gauge, 3.75 m)."""
MAX_HEIGHT_M = 7.0
"""Highest point of a vehicle above the rail [m] (a height, a floor, a centre of gravity or a coupler), above the
tallest rail vehicles (North American double-stack wagons, about 6.1 m)."""
MAX_WHEELBASE_M = 6.0
"""Longest axle spacing within a truck [m], about twice a three-axle locomotive truck's."""
MAX_WHEEL_DIAMETER_M = 2.5
"""Largest wheel [m], above the tallest driving wheels ever run (about 2.3 m, 19th-century single drivers)."""


class Clearance(Spec):
    """Outline dimensions checked against the corridor's clearance diagram."""

    width: Length = Field(gt=0, le=MAX_WIDTH_M)
    height: Length = Field(gt=0, le=MAX_HEIGHT_M, description="carbody height above top of rail")
    floor_height: Length | None = Field(None, gt=0, le=MAX_HEIGHT_M,
                                        description="vestibule floor height above top of rail")
    pantograph_lockdown_height: Length | None = Field(None, gt=0)
    pantograph_max_height: Length | None = Field(None, gt=0)
    min_underfloor_height: SmallLength | None = Field(
        None, ge=0, description="lowest point of trucks/underfloor equipment above rail (third-rail clearance)")


class Vehicle(Spec):
    """One vehicle type of a trainset."""

    kind: Literal["vehicle"] = "vehicle"
    name: Name
    description: str = ""
    provenance: dict[str, str] | str = ""
    type: VehicleType
    length: Length = Field(gt=0, le=MAX_LENGTH_M, description="length over couplers")
    length_over_buffers: Length | None = Field(None, gt=0, le=MAX_LENGTH_M)
    truck_centres: Length = Field(gt=0, le=MAX_LENGTH_M, description="distance between truck centres")
    truck_wheelbase: Length = Field(gt=0, le=MAX_WHEELBASE_M, description="axle spacing within a truck")
    axles: PositiveCount = Field(le=64)
    powered_axles: Count = Field(0, le=64)
    motors: Count = Field(0, le=64, description="traction motors on this vehicle")
    empty_mass: Mass = Field(gt=0, description="weight in working order, no passengers")
    loaded_mass: Mass | None = Field(
        None, gt=0, description="weight with full passenger load; default empty mass + seats x passenger mass")
    seats: Count = Field(0, le=2000)
    frontal_area: Area = Field("110 ft**2", gt=0, description="cross-sectional area (aerodynamic term of the lead car)")
    auxiliary_power: Power = Field("0 kW", ge=0, description="hotel and auxiliary load")
    auxiliary_reactive_power: ReactivePower | None = Field(
        None, ge=0, description="reactive part of the auxiliary load on an ac line (A.1.1 a: kW, kVAR); "
                                "default 0 kvar")
    rotating_mass_fraction: Ratio | None = Field(
        None, ge=0, lt=1, description="equivalent rotating mass as a fraction of empty mass; default 0.08 for "
                                      "powered, 0.04 for unpowered vehicles (AREMA practice)")
    wheel_diameter: Length = Field("36 in", gt=0, le=MAX_WHEEL_DIAMETER_M)
    cg_height: Length | None = Field(None, gt=0, le=MAX_HEIGHT_M,
                                     description="vehicle centre of gravity height above rail")
    max_cg_lateral_offset: SmallLength | None = Field(None, ge=0)
    min_curve_radius: Length | None = Field(None, gt=0, description="the tightest curve the vehicle can pass")
    coupler_height: Length | None = Field(None, gt=0, le=MAX_HEIGHT_M)
    articulated: bool = Field(False, description="shares trucks with its neighbours (married/articulated)")
    clearance: Clearance | None = None
    suspension: Suspension | None = None
    strength: Strength | None = None
    cost: VehicleCost | None = None
    safety: OperationalSafety | None = Field(None, description="operational safety items a-i of sec. 2.1")
    appeal: PassengerAppeal | None = Field(None, description="enclosed space and ease of movement (sec. 2.1)")

    @model_validator(mode="after")
    def _check(self) -> Vehicle:
        if self.powered_axles > self.axles:
            raise InputError(f"powered_axles ({self.powered_axles}) exceeds axles ({self.axles})")
        if self.truck_centres > self.length or (self.truck_centres == self.length and not self.articulated):
            raise InputError("truck_centres must be shorter than the vehicle length (equal only for an "
                             "articulated vehicle, whose trucks sit at its ends)", field="truck_centres")
        if self.loaded_mass is not None and self.loaded_mass < self.empty_mass:
            raise InputError("loaded_mass is less than empty_mass")
        return self

    @property
    def powered(self) -> bool:
        return self.powered_axles > 0

    @property
    def rotating_fraction(self) -> float:
        """Rotating-mass allowance as a fraction of empty mass (the documented default if not given)."""
        if self.rotating_mass_fraction is not None:
            return self.rotating_mass_fraction
        return 0.08 if self.powered else 0.04

    def full_mass(self, passenger_mass_kg: float) -> float:
        """Mass [kg] with every seat taken."""
        if self.loaded_mass is not None:
            return self.loaded_mass
        return self.empty_mass + self.seats * passenger_mass_kg
