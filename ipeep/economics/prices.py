"""Price years: every cost input in one year's dollars, brought to the study's reporting year by a cited index.

.. math:: C_{reporting} = C_{year}\\, \\frac{I(\\text{reporting year})}{I(\\text{year})}

The bundled index is the US CPI-U annual average (``ipeep/data/price_indices/us-cpi-u.yaml``, BLS series
CUUR0000SA0). A study that reports in one year and has costs in another without an index is refused, naming the
field; one that names no reporting year must not mix years.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any

from ipeep.errors import InputError
from ipeep.model import Economics, Trainset
from ipeep.model.study import check_index_year, price_index_document

HISTORICAL_MAINTENANCE_YEAR = 1978
"""Year of the report's historical maintenance figures (sec. 2.8: Metroliner $0.85 per car-mile, 'currently')."""


@dataclass(frozen=True)
class PriceIndex:
    """An annual price index: value by year, with its source."""

    name: str
    title: str
    source: str
    values: dict[int, float]

    def factor(self, from_year: int, to_year: int, field: str = "") -> float:
        """Multiplier that brings dollars of ``from_year`` to ``to_year``: I(to) / I(from).

        Parameters
        ----------
        from_year, to_year : int
            Years of the dollars.
        field : str
            Field path named in the error.

        Raises
        ------
        InputError
            A year the index does not cover.
        """
        for year in (from_year, to_year):
            check_index_year(self.name, self.values, year, field)
        return self.values[to_year] / self.values[from_year]


@cache
def price_index(name: str) -> PriceIndex:
    """A bundled price index by name (``"us-cpi-u"``).

    Parameters
    ----------
    name : str
        File stem under ``ipeep/data/price_indices``.

    Raises
    ------
    InputError
        No bundled index of that name (field ``economics.price_index``).
    """
    doc = price_index_document(name, "economics.price_index")
    return PriceIndex(doc["name"], doc["title"], doc["source"], {int(y): float(v) for y, v in doc["values"].items()})


@dataclass(frozen=True)
class PriceYears:
    """How each cost input of one trainset's costing is brought to the reporting year.

    Attributes
    ----------
    reporting_year : int or None
        The year the study reports in (None: not stated and no years mixed).
    economics_factor : float
        Multiplier of the study's own prices (energy, fuel, crew, operation support, training) [-].
    vehicle_factors : dict
        Multiplier of each vehicle type's unit price and maintenance rate, by type key [-].
    historical_factor : float
        Multiplier of the report's 1978 historical maintenance figures [-].
    notes : tuple of str
        What was converted or assumed, for the report.
    """

    reporting_year: int | None
    economics_factor: float = 1.0
    vehicle_factors: dict[str, float] | None = None
    historical_factor: float = 1.0
    notes: tuple[str, ...] = ()

    def vehicle(self, key: str) -> float:
        return (self.vehicle_factors or {}).get(key, 1.0)

    def to_dict(self) -> dict[str, Any]:
        return {"reporting_year": self.reporting_year, "economics_factor": self.economics_factor,
                "vehicle_factors": dict(self.vehicle_factors or {}), "historical_factor": self.historical_factor,
                "notes": list(self.notes)}


def price_years(trainset: Trainset, economics: Economics) -> PriceYears:
    """The price-year conversion of one trainset's cost inputs to the study's reporting year.

    A cost input without a price year is taken in the reporting year (and listed in the notes). Without a
    reporting year, the stated years must agree (that year is then the reporting year).

    Parameters
    ----------
    trainset : Trainset
        The trainset costed (its vehicles' ``cost.price_year``).
    economics : Economics
        ``price_year``, ``reporting_year`` and ``price_index`` of the study.

    Returns
    -------
    PriceYears

    Raises
    ------
    InputError
        Years that differ from the reporting year (or from each other) without a price index; the message names
        the field, e.g. ``vehicle_types.power_car.cost.price_year``.

    References
    ----------
    Report sec. 2.8 (unit costs from the most reliable source; net present value of cash flows).
    """
    per_type = {k: v.cost.price_year for k, v in trainset.vehicle_types.items()
                if v.cost is not None and k in {e.type for e in trainset.consist}}
    stated: list[tuple[str, int]] = [(f"vehicle_types.{k}.cost.price_year", y) for k, y in per_type.items()
                                     if y is not None]
    if economics.price_year is not None:
        stated.insert(0, ("economics.price_year", economics.price_year))
    reporting = economics.reporting_year
    if reporting is None:
        years = sorted({y for _, y in stated})
        if len(years) > 1:
            listing = "; ".join(f"{f} = {y}" for f, y in stated)
            raise InputError(f"cost inputs are in different years' dollars ({listing}) but the study names no "
                             "reporting_year and price_index to bring them to one year", field=stated[-1][0])
        reporting = years[0] if years else None
    index = None
    if economics.price_index is not None:
        index = price_index(economics.price_index)
    notes = []

    def factor(year: int | None, field: str, what: str) -> float:
        if year is None or reporting is None or year == reporting:
            if year is None and reporting is not None:
                notes.append(f"{what}: no price year stated, taken in {reporting} dollars")
            return 1.0
        if index is None:
            raise InputError(f"{what} is in {year} dollars but the study reports in {reporting} dollars and names no "
                             "price_index to convert them (e.g. us-cpi-u)", field=field)
        f = index.factor(year, reporting, field)
        notes.append(f"{what}: {year} dollars x {f:.4f} ({index.name} {reporting}/{year})")
        return f

    econ = factor(economics.price_year, "economics.price_year", "study prices (energy, fuel, crew, support)")
    vehicles = {k: factor(y, f"vehicle_types.{k}.cost.price_year", f"{trainset.vehicle_types[k].name} cost")
                for k, y in per_type.items()}
    needs_history = any(trainset.vehicle_types[e.type].cost is None for e in trainset.consist)
    historical = 1.0
    if needs_history and reporting is not None and reporting != HISTORICAL_MAINTENANCE_YEAR:
        historical = factor(HISTORICAL_MAINTENANCE_YEAR, "economics.price_index",
                            "historical maintenance figure of sec. 2.8")
    return PriceYears(reporting, econ, vehicles, historical, tuple(notes))
