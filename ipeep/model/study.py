"""A study: one corridor, its baseline trainset, the candidates, and the economic parameters (sec. 2.2)."""

from __future__ import annotations

from collections.abc import Collection
from functools import cache
from typing import Literal

from pydantic import Field, field_validator, model_validator

from ipeep.data import DATA_DIR
from ipeep.errors import InputError
from ipeep.model.base import Name, Spec
from ipeep.model.trainset import RatingBasis, TurnaroundType
from ipeep.units import Money, MoneyPerEnergy, MoneyPerTime, MoneyPerVolume, Ratio, Speed, Time


class Economics(Spec):
    """Parameters of the demand and life-cycle cost analyses (sec. 2.4, 2.8)."""

    elasticity: float = Field(2.5, gt=0, le=20, description="patronage/schedule-time elasticity gamma; 2-3 recommended "
                                                     "(sec. 2.4), others accepted with a warning")
    patronage_from_schedule: bool = Field(
        True, description="size fleets on the patronage the schedule time brings (sec. 2.4); false keeps the "
                          "corridor patronage as given, as the report did for the NEC (sec. 2.1)")
    horizon_years: int = Field(25, gt=0, le=100, description="analysis period (useful life of equipment)")
    discount_rate: Ratio = Field(0.07, ge=-0.5, le=1, description="real discount rate (set by Amtrak); from -50 % "
                                 "so that discount factors stay finite over the horizon")
    electricity_price: MoneyPerEnergy = Field("0.10 USD/kWh", ge=0)
    fuel_price: MoneyPerVolume = Field("2.50 USD/gallon", ge=0)
    crew_cost_per_train_hour: MoneyPerTime = Field("400 USD/hour", ge=0)
    operation_support_per_year: Money = Field("1000000 USD", ge=0, description="uniform annual cost")
    maintenance_gradient: Ratio = Field(0.02, ge=0, le=1, description="yearly increase as a fraction of year 1")
    energy_gradient: Ratio = Field(0.01, ge=0, le=1)
    crew_gradient: Ratio = Field(0.01, ge=0, le=1)
    initial_spares_fraction: Ratio = Field(0.10, ge=0, le=10, description="initial spare parts, fraction of fleet "
                                           "price")
    training_cost: Money = Field("500000 USD", ge=0)
    spare_ratio: Ratio = Field(0.10, ge=0, le=10, description="protection and maintenance spares, fraction of fleet")
    salvage_fraction: Ratio = Field(0.0, ge=0, le=1, description="salvage value at the horizon, of fleet price")
    apply_tariffs: bool = True
    foreign_spares_factor: float = Field(
        1.0, ge=0, le=100,
        description="multiplier of the spares fraction for foreign-built vehicles (sec. 2.8 Spare Parts)")
    price_year: int | None = Field(None, ge=1900, le=2100,
                                   description="year of the dollars of the prices above (energy, fuel, crew, support)")
    reporting_year: int | None = Field(None, ge=1900, le=2100,
                                       description="year of the dollars the study reports in; every cost is "
                                                   "brought to it with price_index")
    price_index: str | None = Field(None, max_length=64,
                                    description="bundled price index that converts between years (us-cpi-u)")
    metric_tooling_cost: Money = Field(
        "0 USD", ge=0, description="special tooling and equipment for metric-standard vehicles, year 0 (sec. 2.8)")
    metric_transition_premium: Ratio = Field(
        0.0, ge=0, le=1, description="extra maintenance of metric vehicles during the transition, of year-1 "
                                     "maintenance (sec. 2.8)")
    metric_transition_years: int = Field(0, ge=0, le=100, description="length of the metric transition period")
    reference_spares_lead_time: Time | None = Field(
        None, gt=0, description="lead time of domestic parts; spares of a train scale with its lead time over it")
    turnaround_times: dict[str, Time] = Field(
        default_factory=lambda: {"double_ended_trainset": "20 min", "double_ended_locomotive": "35 min",
                                 "single_ended_locomotive": "60 min"},
        description="turnaround time by configuration of sec. 2.6 (double_ended_trainset, double_ended_locomotive, "
                    "single_ended_locomotive)")

    @field_validator("turnaround_times")
    @classmethod
    def _configurations(cls, times: dict[str, float]) -> dict[str, float]:
        known = [t.value for t in TurnaroundType]
        for key, seconds in times.items():
            if key not in known:
                raise InputError(f"unknown turnaround configuration {key!r} (one of {', '.join(known)})", field=key)
            if seconds < 0:
                raise InputError(f"a turnaround time must be zero or positive, got {seconds:g} s", field=key)
        return times

    @model_validator(mode="after")
    def _years(self) -> Economics:
        if self.price_index is None:
            return self
        years = index_years(self.price_index, "price_index")
        for name in ("price_year", "reporting_year"):
            year = getattr(self, name)
            if year is not None:
                check_index_year(self.price_index, years, year, name)
        return self


PRICE_INDEX_DIR = DATA_DIR / "price_indices"
"""The bundled price indices, one YAML file each (read here for the schema's check of the years, and by
:func:`ipeep.economics.prices.price_index`)."""


def available_indices() -> list[str]:
    """Names of the bundled price indices."""
    return sorted(p.stem for p in PRICE_INDEX_DIR.glob("*.yaml"))


def price_index_document(name: str, field: str = "") -> dict:
    """The mapping of the bundled price index ``name`` (``name``, ``title``, ``source``, ``values`` by year),
    read once.

    Raises
    ------
    InputError
        No bundled index has that name; naming ``field`` and the bundled ones.
    """
    doc = _index_document(name)
    if doc is None:
        raise InputError(f"no bundled price index {name!r}; bundled: {', '.join(available_indices())}", field=field)
    return doc


@cache
def _index_document(name: str) -> dict | None:
    import yaml

    if name not in available_indices():
        return None
    return yaml.safe_load((PRICE_INDEX_DIR / f"{name}.yaml").read_text(encoding="utf-8"))


def check_index_year(name: str, years: Collection[int], year: int, field: str = "") -> None:
    """Refuse a ``year`` that the price index ``name``, covering ``years``, does not cover.

    Raises
    ------
    InputError
        Naming the index, the years it covers and ``field``.
    """
    if year not in years:
        raise InputError(f"the price index {name} covers {min(years)}-{max(years)}, not {year}", field=field)


def index_years(name: str, field: str = "") -> frozenset[int]:
    """The years the bundled price index ``name`` covers (:func:`price_index_document`, which refuses an unknown
    name)."""
    return frozenset(int(y) for y in price_index_document(name, field)["values"])


class RatingConversion(Spec):
    """A stated rule that brings traction data from another basis to the study's (issue 14).

    The trainset's rated power and tractive efforts (and, for ``braking_factor``, its electric brake limits) are
    multiplied by the factors; the rule and its source are printed with the train.
    """

    from_basis: RatingBasis
    power_factor: float = Field(gt=0, le=2, description="study-basis power over from-basis power")
    effort_factor: float = Field(1.0, gt=0, le=2, description="study-basis effort over from-basis effort")
    braking_factor: float = Field(1.0, gt=0, le=2, description="applied to the electric brake power and effort")
    source: str = Field(min_length=1, description="where the factors come from")


class Study(Spec):
    kind: Literal["study"] = "study"
    name: Name
    description: str = ""
    corridor: str = Field(description="path of the corridor file, relative to the study file")
    baseline: str = Field(description="path of the baseline trainset file")
    candidates: list[str] = Field(min_length=1, max_length=100, description="paths of the candidate trainset files")
    economics: Economics = Field(default_factory=Economics)
    load_factor: Ratio | None = Field(None, ge=0, le=1.5, description="passenger load factor for all runs")
    use_curve_speeds: bool = Field(True, description="apply train-dependent curve speeds (appendix B)")
    rating_basis: RatingBasis | None = Field(
        None, description="the basis every train's traction and braking data are compared on; trains on another "
                          "basis are refused unless rating_conversions gives a rule for it")
    rating_conversions: list[RatingConversion] = Field(default_factory=list)
    collision_speed: Speed | None = Field(
        None, gt=0, description="speed of the stated collision against a rigid wayside obstacle (sec. 2.10)")
