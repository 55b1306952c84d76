"""A corridor (route): the physical and service data of table 2-2 that the models need.

Positions are distances along the route from its origin, increasing toward the destination.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

from ipeep.errors import InputError
from ipeep.model.base import MAX_COUNT, Name, Spec, check_temperatures
from ipeep.model.criteria import Generation, NoiseLimit
from ipeep.units import (
    CHORD_FT,
    FOOT_M,
    INCH_M,
    Angle,
    Damping,
    Distance,
    Frequency,
    Length,
    Money,
    Ratio,
    SmallLength,
    Speed,
    Stiffness,
    Temperature,
    Time,
    Voltage,
    degree_of_curve_to_radius,
    radius_to_degree_of_curve,
)

HALF_CHORD_M = 0.5 * CHORD_FT * FOOT_M
"""Half the 100-ft chord [m]: the degree-of-curve definition needs a radius above it (and a degree below 180)."""


class Station(Spec):
    name: Name
    position: Distance = Field(ge=0)
    dwell: Time = Field("0 s", ge=0, description="station dwell time (train timetable, A.1.1 f)")
    stop: bool = Field(True, description="whether the reviewed service stops here")
    platform_height: SmallLength | None = Field(None, ge=0, description="platform height above top of rail")
    platform_edge_distance: Length | None = Field(None, gt=0, description="track centre to platform edge")


class Section(Spec):
    """A stretch of the route from ``start`` to ``end``."""

    start: Distance = Field(ge=0)
    end: Distance = Field(ge=0)

    @model_validator(mode="after")
    def _order(self) -> Section:
        if self.end <= self.start:
            raise InputError(f"end ({self.end:g} m) must lie beyond start ({self.start:g} m)")
        return self


class SpeedLimit(Section):
    """A civil (train-independent) speed restriction."""

    speed: Speed = Field(gt=0, description="the limit; a train can neither pass nor leave a zero limit")
    reason: str = ""


class Grade(Section):
    grade: Ratio = Field(ge=-0.1, le=0.1, description="rise over run, positive uphill: '1.2 %' or '12 permille'")


class ElevationPoint(Spec):
    position: Distance = Field(ge=0)
    elevation: Length


class Curve(Section):
    """A curve: the steady-state (circular) body from ``start`` to ``end``, spirals outside it."""

    name: str = ""
    degree: Angle | None = Field(None, gt=0, description="US degree of curve (100-ft chord)")
    radius: Length | None = Field(None, gt=0)
    superelevation: SmallLength = Field("0 in", ge=0, le=0.5, description="E, actual cant of the steady-state curve")
    spiral_in: Length = Field("0 ft", ge=0, description="length of the entry spiral, before start")
    spiral_out: Length = Field("0 ft", ge=0, description="length of the exit spiral, after end")
    direction: Literal["left", "right"] = "right"
    speed: Speed | None = Field(None, gt=0, description="track (civil) speed restriction of the curve, if any")

    @model_validator(mode="after")
    def _curvature(self) -> Curve:
        if (self.degree is None) == (self.radius is None):
            raise InputError("give exactly one of degree (of curve) or radius")
        if self.degree is not None and self.degree >= math.pi:
            raise InputError(f"degree of curve {math.degrees(self.degree):g} deg must be below 180 deg (100-ft chord "
                             "definition)", field="degree")
        if self.radius is not None and self.radius <= HALF_CHORD_M:
            raise InputError(f"radius {self.radius:g} m must exceed {HALF_CHORD_M:g} m (half the 100-ft chord of the "
                             "degree-of-curve definition)", field="radius")
        if self.spiral_in > self.start:
            raise InputError("the entry spiral starts before the route origin", field="spiral_in")
        return self

    @property
    def radius_m(self) -> float:
        return self.radius if self.radius is not None else degree_of_curve_to_radius(self.degree)

    @property
    def degree_rad(self) -> float:
        return self.degree if self.degree is not None else radius_to_degree_of_curve(self.radius)

    @property
    def extent(self) -> tuple[float, float]:
        """Start and end [m] including spirals."""
        return self.start - self.spiral_in, self.end + self.spiral_out


class Electrification(Section):
    voltage: Voltage = Field(gt=0, description="nominal line voltage of the section")
    frequency: Frequency = Field(ge=0, description="0 Hz for DC")
    useful_voltage: Voltage | None = Field(
        None, gt=0, description="mean useful voltage at the pantograph under the service's load (EN 50388); "
                                "default the nominal voltage")
    receptivity: Ratio | None = Field(
        None, ge=0, le=1, description="fraction of the regenerated power the supply accepts; default 1.0, as "
                                      "figure A-3 credits all of it")


class Signalling(Section):
    system: str = Field(description="e.g. 'cab signals', 'wayside ABS'")
    max_speed: Speed = Field(gt=0, description="highest speed the system permits (no cab signals: 79 mph)")
    block_length: Length | None = Field(None, gt=0, description="shortest signal block (track circuit) of the section")
    aspects: int | None = Field(
        None, ge=2, le=6, description="signal aspects: a train is warned aspects - 2 blocks (at least one) ahead of "
                                      "a stop signal")
    track_circuit: str = Field("", description="track circuit characteristics (table 2-2), e.g. '100 Hz ac'")


class CorridorClearance(Spec):
    max_width: Length = Field(gt=0)
    max_height: Length = Field(gt=0)
    min_underfloor_height: SmallLength | None = Field(
        None, ge=0, description="lowest permitted equipment height (e.g. NEC third-rail zones)")
    catenary_height_min: Length | None = Field(None, gt=0)
    catenary_height_max: Length | None = Field(None, gt=0)


class Crossover(Spec):
    """The most severe crossover of the corridor (sec. 2.2 c)."""

    radius: Length = Field(gt=0, description="radius of the turnout closure curves")
    track_spacing: Length = Field(gt=0)
    speed: Speed | None = Field(None, gt=0, description="permitted diverging speed")


class Service(Spec):
    """Service data of table 2-2 used by demand, fleet and cost."""

    trains_per_day: int = Field(gt=0, le=MAX_COUNT, description="trains each way per day")
    annual_patronage: float = Field(gt=0, le=1e10, description="passengers per year on the corridor service")
    average_trip_length: Distance | None = Field(None, gt=0, description="default: the route length")
    average_fare: Money | None = Field(None, ge=0)
    operating_days: int = Field(365, gt=0, le=366)
    terminal_time: Time = Field("30 min", ge=0, description="conservative terminal operation time (sec. 2.8)")
    service_hours: Time = Field("18 h", gt=0, le=86400, description="span of service per day")
    peak_load_factor: Ratio = Field(0.8, gt=0, le=1.2, description="design load factor for seat sizing")
    schedule_time: Time | None = Field(None, gt=0, description="present (baseline) published schedule time")


class ScheduleTarget(Spec):
    """A schedule goal of the corridor between two of its stations (sec. 2.1)."""

    name: str = Field(description="e.g. '1983 objective'")
    from_station: str
    to_station: str
    time: Time = Field(gt=0, description="goal for the run between the two stations")
    source: str = Field("", description="where the goal comes from")


class Corridor(Spec):
    kind: Literal["corridor"] = "corridor"
    name: Name
    description: str = ""
    provenance: dict[str, str] | str = ""
    length: Distance | None = Field(None, gt=0, description="route length; default the last station")
    gauge: SmallLength = Field("56.5 in", gt=0, description="track gauge (sec. 2.2 f)")
    effective_gauge: SmallLength = Field(
        "60 in", gt=0, description="G, distance between rail contact points used by appendix B")
    max_speed: Speed = Field(gt=0, description="line speed where nothing else restricts")
    stations: list[Station] = Field(min_length=2)
    speed_limits: list[SpeedLimit] = []
    grades: list[Grade] = []
    elevation: list[ElevationPoint] = []
    curves: list[Curve] = []
    electrification: list[Electrification] = []
    signalling: list[Signalling] = []
    rail: Literal["bolted", "cwr"] = "cwr"
    ties: Literal["new", "compacted"] = "compacted"
    rail_lateral_stiffness: Stiffness = Field("1.0e7 N/m", gt=0, description="lateral rail stiffness (C)")
    clearance: CorridorClearance | None = None
    crossover: Crossover | None = None
    track_quality: str = Field("nec-1975", description="track spectrum name for the ride model (appendix D)")
    track_vertical_stiffness: Stiffness = Field(
        "1.0e8 N/m", gt=0, description="vertical track stiffness under one wheelset, rail to ground (appendix D)")
    track_vertical_damping: Damping = Field(
        "1.0e5 N*s/m", ge=0, description="vertical track damping under one wheelset (appendix D)")
    min_temperature: Temperature | None = Field(None, description="lowest ambient temperature (sec. 2.2 j)")
    max_temperature: Temperature | None = Field(None, description="highest ambient temperature (sec. 2.2 j)")
    service: Service | None = None
    generation: Generation | None = Field(None, description="electricity generation mix behind the supply")
    noise_limit: NoiseLimit | None = Field(None, description="wayside noise limit for passing trains")
    environment: dict[str, str] = Field(default_factory=dict, description="corridor environmental conditions")
    schedule_targets: list[ScheduleTarget] = Field(
        default_factory=list, description="schedule goals between stations (sec. 2.1: the NEC's 2 h 40 min)")

    @model_validator(mode="after")
    def _check(self) -> Corridor:
        positions = [s.position for s in self.stations]
        for i in range(1, len(positions)):
            if positions[i] <= positions[i - 1]:
                raise InputError(
                    f"stations out of order: {self.stations[i].name!r} at {positions[i]:g} m does not lie "
                    f"beyond {self.stations[i - 1].name!r} at {positions[i - 1]:g} m", field=f"stations.{i}.position")
        names = {st.name for st in self.stations}
        for i, target in enumerate(self.schedule_targets):
            for end_name in ("from_station", "to_station"):
                if getattr(target, end_name) not in names:
                    raise InputError(f"schedule target {target.name!r} names station {getattr(target, end_name)!r}, "
                                     "which is not a station of the corridor", field=f"schedule_targets.{i}.{end_name}")
        end = self.route_length_m
        if positions[-1] > end:
            raise InputError(f"station {self.stations[-1].name!r} at {positions[-1]:g} m lies beyond the route "
                             f"length {end:g} m", field=f"stations.{len(positions) - 1}.position")
        _no_overlap([s.extent for s in self.curves], "curves (including spirals)", "curves")
        _no_overlap([(g.start, g.end) for g in self.grades], "grades", "grades")
        if self.grades and self.elevation:
            raise InputError("give grades or elevation points, not both", field="elevation")
        elev = [p.position for p in self.elevation]
        for i in range(1, len(elev)):
            if elev[i] <= elev[i - 1]:
                raise InputError(f"elevation points out of order: {elev[i]:g} m does not lie beyond "
                                 f"{elev[i - 1]:g} m", field=f"elevation.{i}.position")
        for group in ("speed_limits", "grades", "curves", "electrification", "signalling"):
            for i, item in enumerate(getattr(self, group)):
                if item.end > end + 1e-6:
                    raise InputError(f"{group} entry from {item.start:g} m to {item.end:g} m runs past the "
                                     f"route end at {end:g} m", field=f"{group}.{i}.end")
        for i, curve in enumerate(self.curves):
            if curve.superelevation >= self.effective_gauge:
                raise InputError(f"superelevation {curve.superelevation / INCH_M:.2f} in is not less than the "
                                 f"corridor's effective_gauge {self.effective_gauge / INCH_M:.2f} in",
                                 field=f"curves.{i}.superelevation")
        check_temperatures(self.min_temperature, self.max_temperature, "min_temperature", "max_temperature")
        return self

    @property
    def route_length_m(self) -> float:
        return self.length if self.length is not None else self.stations[-1].position

    @property
    def electrified(self) -> bool:
        return bool(self.electrification)


def _no_overlap(spans: list[tuple[float, float]], what: str, group: str) -> None:
    """Refuse overlapping spans, naming the later-starting entry of the first overlapping pair (``group.N``)."""
    order = sorted(range(len(spans)), key=lambda i: spans[i])
    for i, j in zip(order, order[1:], strict=False):
        (a0, a1), (b0, b1) = spans[i], spans[j]
        if b0 < a1 - 1e-9:
            raise InputError(f"{what} overlap: [{a0:g}, {a1:g}] m (entry {i + 1}) and [{b0:g}, {b1:g}] m",
                             field=f"{group}.{j}")
