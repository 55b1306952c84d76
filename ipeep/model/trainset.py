"""A trainset: vehicles in order, propulsion, brakes, resistance and operating defaults (table 2-3, A.1.1)."""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated, Literal

from pydantic import Discriminator, Field, Tag, model_validator

from ipeep.errors import InputError
from ipeep.model.base import Count, Name, Spec, SpeedForceTable, check_increasing, check_table, check_temperatures
from ipeep.model.base import Efficiency as EfficiencyValue
from ipeep.model.criteria import MaintenanceSupport
from ipeep.model.vehicle import DevelopmentStatus, Vehicle, VehicleType
from ipeep.units import (
    Acceleration,
    Energy,
    Force,
    Frequency,
    LinearDrag,
    Mass,
    Power,
    QuadraticDrag,
    Ratio,
    SmallLength,
    SpecificEnergyVolume,
    SpecificResistance,
    Speed,
    Temperature,
    Time,
    Voltage,
    VolumeRate,
)


class PropulsionType(StrEnum):
    ELECTRIC = "electric"
    DIESEL = "diesel"
    GAS_TURBINE = "gas_turbine"


class RatingBasis(StrEnum):
    """What a traction or braking figure is: the basis a review compares trains on (issue 14)."""

    CONTINUOUS = "continuous"
    ONE_HOUR = "one_hour"
    SHORT_TIME = "short_time"
    CALIBRATED = "calibrated"
    """Fitted so that a simulated run reproduces a measured or published one (e.g. figure A-3)."""


class EfficiencyMap(Spec):
    """Efficiency as a table over speed, or over speed and effort (fraction of the available effort).

    ``values`` has one row per speed; with ``effort_fractions`` each row has one value per fraction.
    Values are interpolated linearly and held constant beyond the ends.
    """

    speeds: list[Speed]
    effort_fractions: list[Annotated[Ratio, Field(ge=0, le=1)]] | None = Field(None, min_length=1, max_length=1000)
    values: Annotated[Annotated[list[list[EfficiencyValue]], Tag("Rows")]
                      | Annotated[list[EfficiencyValue], Tag("Column")],
                      Discriminator(lambda v: "Rows" if isinstance(v, list) and v and isinstance(v[0], list)
                                    else "Column"),
                      Field(min_length=1, max_length=1000)]

    @model_validator(mode="after")
    def _check(self) -> EfficiencyMap:
        check_increasing(self.speeds, "speeds")
        rows = self.values
        if len(rows) != len(self.speeds):
            raise InputError(f"values has {len(rows)} rows but there are {len(self.speeds)} speeds")
        flat: list[float] = []
        for row in rows:
            cells = row if isinstance(row, list) else [row]
            if self.effort_fractions is not None and len(cells) != len(self.effort_fractions):
                raise InputError("each row of values needs one value per effort fraction")
            flat.extend(cells)
        if self.effort_fractions is not None:
            check_increasing(self.effort_fractions, "effort_fractions")
        return self


Efficiency = Annotated[Annotated[EfficiencyValue, Tag("Ratio")] | Annotated[EfficiencyMap, Tag("EfficiencyMap")],
                       Discriminator(lambda v: "EfficiencyMap" if isinstance(v, dict | EfficiencyMap) else "Ratio")]
"""An efficiency in (0, 1], constant or as a map over speed (and effort)."""


class FuelPoint(Spec):
    """One point of a fuel-versus-power curve (table 2-3 f(1)(d))."""

    power: Power = Field(ge=0, description="power at the wheels (or engine output if stated so)")
    fuel_rate: VolumeRate = Field(ge=0)


class EnergyStorage(Spec):
    """On-board energy storage (flywheel, battery, capacitor) on the drives' dc link: it takes braking energy
    before the line and the resistors and gives it back in traction (figure A-3: "lost transferring into and out
    of storage")."""

    capacity: Energy = Field(gt=0, description="usable stored energy")
    max_power: Power = Field(gt=0, description="charge and discharge power limit at the dc link")
    charge_efficiency: EfficiencyValue = Field(description="stored energy per unit taken from the dc link")
    discharge_efficiency: EfficiencyValue = Field(description="energy delivered to the dc link per unit drawn")
    initial_charge: Ratio = Field(0.0, ge=0, le=1, description="stored fraction of capacity at the first stop")


class Propulsion(Spec):
    """Traction system of the whole trainset (efforts are train totals)."""

    type: PropulsionType
    tractive_effort: SpeedForceTable | None = Field(
        None, description="maximum tractive effort versus speed (the builder's curve), train total")
    max_tractive_effort: Force | None = Field(None, gt=0, description="starting tractive effort, train total")
    rated_power: Power = Field(gt=0, description="power at the wheels (continuous or one-hour, as stated)")
    adhesion_coefficient: Ratio = Field(
        0.25, gt=0, le=0.5, description="adhesion limit on the driving axles (table 2-3 e(6))")
    gear_efficiency: Efficiency = 0.97
    motor_efficiency: Efficiency = 0.92
    power_conditioner_efficiency: Efficiency = 0.96
    line_voltage: Voltage | None = Field(None, gt=0, description="nominal line voltage (electric)")
    line_voltage_min: Voltage | None = Field(None, gt=0)
    line_voltage_max: Voltage | None = Field(None, gt=0)
    line_frequency: Frequency | None = Field(None, ge=0, description="0 Hz for DC; None for non-electric")
    gear_ratio: Ratio | None = Field(None, gt=0, le=100)
    fuel_curve: list[FuelPoint] | None = Field(
        None, description="fuel rate versus power (diesel, gas turbine), interpolated linearly")
    fuel_curve_basis: Literal["wheel", "engine"] = Field(
        "wheel", description="what the fuel curve's power is: at the wheels (plus auxiliaries) or engine output")
    fuel_energy_density: SpecificEnergyVolume = Field(
        "37.9 kWh/gallon", gt=0, description="lower heating value: diesel No. 2 about 128,500 BTU/gal")
    engines: Count = Field(0, le=64, description="prime movers (diesel engines or gas turbines)")
    energy_storage: EnergyStorage | None = Field(None, description="on-board energy storage, if fitted")
    power_factor: EfficiencyValue | None = Field(
        None, description="displacement power factor of the propulsion converters on an ac line (complex power, "
                          "sec. A.2 PDM); lagging in traction and regeneration alike; default 1.0")
    rating_basis: RatingBasis | None = Field(
        None, description="basis of rated_power and the tractive effort: continuous, one_hour, short_time or "
                          "calibrated (a study compares trains on one basis)")
    rating_source: str = Field("", description="where the traction ratings come from")

    @model_validator(mode="after")
    def _check(self) -> Propulsion:
        check_table(self.tractive_effort, "tractive_effort")
        if self.tractive_effort is None and self.max_tractive_effort is None:
            raise InputError("give tractive_effort (a curve) or max_tractive_effort")
        if self.type is PropulsionType.ELECTRIC:
            if self.line_voltage is None:
                raise InputError("an electric trainset needs line_voltage")
        elif not self.fuel_curve:
            raise InputError(f"a {self.type.value} trainset needs a fuel_curve")
        if self.fuel_curve:
            check_increasing([p.power for p in self.fuel_curve], "fuel_curve powers")
        return self


class Braking(Spec):
    """Service and emergency braking with electric (dynamic/regenerative) and friction blending."""

    service_deceleration: Acceleration = Field(gt=0, description="service brake rate of the control philosophy")
    emergency_deceleration: Acceleration | None = Field(None, gt=0)
    service_effort: SpeedForceTable | None = Field(
        None, description="total service braking effort versus speed (table 2-3 e(8)); default: rate x mass")
    emergency_effort: SpeedForceTable | None = None
    electric_brake: Literal["none", "dynamic", "regenerative"] = "none"
    electric_brake_effort: SpeedForceTable | None = Field(
        None, description="dynamic/regenerative braking effort versus speed at the wheels, train total")
    electric_brake_power: Power | None = Field(None, gt=0, description="power limit of the electric brake")
    blending: Literal["electric_first", "proportional"] = Field(
        "electric_first", description="electric brake used to its limit, friction supplies the rest")
    brake_resistors: bool | None = Field(
        None, description="resistors take the regenerated power the line refuses (rheostatic braking); a dynamic "
                          "brake always has them; default for a regenerative brake: not fitted, so friction "
                          "brakes take over what the line refuses")
    friction_energy_capacity: Energy | None = Field(
        None, gt=0, description="energy the friction brakes of the train absorb in one stop within their thermal "
                                "rating (sec. 2.9)")
    rating_basis: RatingBasis | None = Field(
        None, description="basis of the braking rates and electric brake limits (as for propulsion)")
    rating_source: str = Field("", description="where the braking figures come from")

    @model_validator(mode="after")
    def _check(self) -> Braking:
        for name in ("service_effort", "emergency_effort", "electric_brake_effort"):
            check_table(getattr(self, name), name)
        if self.electric_brake != "none" and self.electric_brake_effort is None and self.electric_brake_power is None:
            raise InputError("an electric brake needs electric_brake_effort or electric_brake_power")
        if self.electric_brake == "dynamic" and self.brake_resistors is False:
            raise InputError("a dynamic brake dissipates its energy in resistors: brake_resistors cannot be false",
                             field="brake_resistors")
        if self.electric_brake == "none" and self.brake_resistors:
            raise InputError("brake_resistors needs an electric brake", field="brake_resistors")
        return self


class DavisCoefficients(Spec):
    """Train resistance R = A + B v + C v^2 as train totals (the common form)."""

    a: Force = Field(ge=0)
    b: LinearDrag = Field(ge=0, description="e.g. '40 N*s/m' or '0.6 lbf/mph'")
    c: QuadraticDrag = Field(ge=0, description="e.g. '6 kg/m' or '0.1 lbf/mph**2'")


class Resistance(Spec):
    """Train resistance model (appendix A TCM): a named Davis set computed per vehicle, or coefficients."""

    model: Literal["davis_1926", "modified_davis", "coefficients"] = "modified_davis"
    coefficients: DavisCoefficients | None = None
    lead_drag_coefficient: Ratio | None = Field(
        None, gt=0, le=100, description="override of the Davis aerodynamic coefficient for the lead vehicle")
    trailing_drag_coefficient: Ratio | None = Field(
        None, gt=0, le=100, description="override of the aerodynamic coefficient for trailing vehicles")
    curve_resistance: SpecificResistance = Field(
        "0.8 lbf/short_ton", ge=0, description="per degree of curve (AREMA)")

    @model_validator(mode="after")
    def _check(self) -> Resistance:
        if self.model == "coefficients" and self.coefficients is None:
            raise InputError("model 'coefficients' needs a coefficients block")
        return self


class Operation(Spec):
    """Control philosophy defaults of sec. A.1.1 g (a run may override them)."""

    max_acceleration: Acceleration | None = Field(None, gt=0, description="acceleration limit (comfort)")
    cruise_speed: Speed | None = Field(None, gt=0, description="cruising speed cap; default max_speed")
    passenger_mass: Mass = Field("80 kg", gt=0, description="mass per passenger with luggage")
    load_factor: Ratio = Field(0.0, ge=0, le=1.5, description="passenger load factor at start (figure A-3: 0)")


class TurnaroundType(StrEnum):
    """The three turnaround situations of sec. 2.6, in order of increasing turnaround time."""

    DOUBLE_ENDED_TRAINSET = "double_ended_trainset"
    DOUBLE_ENDED_LOCOMOTIVE = "double_ended_locomotive"
    SINGLE_ENDED_LOCOMOTIVE = "single_ended_locomotive"


MAX_VEHICLES = 500
"""Most vehicles in a trainset (the longest passenger trains run about 40 cars)."""
MAX_PERMITTED_UNBALANCE_M = 0.3048
"""Most unbalance a trainset may be permitted [m]: 12 in, twice the report's 6 in for active suspensions (British
Rail allowed the APT about 9 in); a curve's superelevation plus the unbalance must also stay within the corridor's
effective gauge (appendix B)."""


class ConsistEntry(Spec):
    type: str = Field(description="a key of vehicle_types")
    count: int = Field(1, gt=0, le=MAX_VEHICLES)


class Trainset(Spec):
    """A complete trainset as reviewed: consist, propulsion, brakes and the review's qualitative data."""

    kind: Literal["trainset"] = "trainset"
    name: Name
    description: str = ""
    provenance: dict[str, str] | str = Field("", description="where the numbers came from, estimates marked")
    country: str = Field("USA", description="country of manufacture (tariffs, spares, modifications)")
    development_status: DevelopmentStatus = DevelopmentStatus.PRODUCTION_MANY
    max_speed: Speed = Field(gt=0, description="maximum service speed")
    vehicle_types: dict[str, Vehicle]
    consist: list[ConsistEntry] = Field(min_length=1, max_length=MAX_VEHICLES)
    propulsion: Propulsion
    braking: Braking
    resistance: Resistance = Field(default_factory=Resistance)
    operation: Operation = Field(default_factory=Operation)
    turnaround: TurnaroundType = TurnaroundType.DOUBLE_ENDED_TRAINSET
    gauge: SmallLength | None = Field(None, gt=0, description="track gauge the wheelsets are built for (sec. 2.2 f)")
    cab_signals: bool | None = Field(None, description="cab signal equipment fitted (sec. 2.2 i, 2.9 c)")
    min_operating_temperature: Temperature | None = Field(
        None, description="lowest ambient temperature the train is rated for (sec. 2.2 j)")
    max_operating_temperature: Temperature | None = Field(
        None, description="highest ambient temperature the train is rated for (sec. 2.2 j)")
    delivery_time: Time | None = Field(None, gt=0, description="order to first trainset in service (sec. 2.1)")
    tilt_permitted_unbalance: SmallLength | None = Field(
        None, ge=0, le=MAX_PERMITTED_UNBALANCE_M,
        description="unbalance the operator permits this train (default: 3 in passive, 6 in active; at most 12 in)")
    support: MaintenanceSupport | None = Field(
        None, description="support equipment, metric standards, spares lead time (sec. 2.1 Cost d-e, 2.8)")
    attributes: dict[str, str | Annotated[int, Field(ge=-10**12, le=10**12)]
                     | Annotated[float, Field(ge=-1e12, le=1e12)]
                     | bool] = Field(
        default_factory=dict, description="qualitative review data (appeal, maintainability, noise ...)")

    @model_validator(mode="after")
    def _check(self) -> Trainset:
        unknown = [e.type for e in self.consist if e.type not in self.vehicle_types]
        if unknown:
            raise InputError(f"consist names vehicle type(s) {unknown} not in vehicle_types "
                             f"({sorted(self.vehicle_types)})")
        total = sum(e.count for e in self.consist)
        if total > MAX_VEHICLES:
            raise InputError(f"the consist has {total:,} vehicles, more than {MAX_VEHICLES}", field="consist")
        if not any(v.powered for v in self.vehicles):
            raise InputError("no vehicle of the consist has powered axles")
        check_temperatures(self.min_operating_temperature, self.max_operating_temperature,
                           "min_operating_temperature", "max_operating_temperature")
        return self

    @property
    def vehicles(self) -> list[Vehicle]:
        """The vehicles in order from the lead."""
        return [self.vehicle_types[e.type] for e in self.consist for _ in range(e.count)]

    def type_key(self, vehicle: Vehicle) -> str | None:
        """The key under ``vehicle_types`` of a vehicle type of this trainset (the object itself, else one of its
        name), as the file names it (``vehicle_types.<key>.suspension``); None when it is not one of them."""
        found = next((k for k, v in self.vehicle_types.items() if v is vehicle), None)
        return found or next((k for k, v in self.vehicle_types.items() if v.name == vehicle.name), None)

    @property
    def length_m(self) -> float:
        return sum(v.length for v in self.vehicles)

    @property
    def empty_mass_kg(self) -> float:
        return sum(v.empty_mass for v in self.vehicles)

    @property
    def seats(self) -> int:
        return sum(v.seats for v in self.vehicles)

    @property
    def powered_vehicles(self) -> int:
        return sum(1 for v in self.vehicles if v.powered)

    @property
    def trailing_vehicles(self) -> int:
        return sum(1 for v in self.vehicles if not v.powered)

    def mass_kg(self, load_factor: float | None = None) -> float:
        """Static train mass [kg] at a passenger load factor (default: the operation's)."""
        lf = self.operation.load_factor if load_factor is None else load_factor
        pm = self.operation.passenger_mass
        return sum(v.empty_mass + lf * (v.full_mass(pm) - v.empty_mass) for v in self.vehicles)

    def driving_mass_kg(self, load_factor: float | None = None) -> float:
        """Mass on the powered axles [kg] (axle load uniform within each vehicle)."""
        lf = self.operation.load_factor if load_factor is None else load_factor
        pm = self.operation.passenger_mass
        return sum((v.empty_mass + lf * (v.full_mass(pm) - v.empty_mass)) * v.powered_axles / v.axles
                   for v in self.vehicles)

    @property
    def locomotive_hauled(self) -> bool:
        return any(v.type in (VehicleType.LOCOMOTIVE,) for v in self.vehicles)
