"""Demand, fleet and life-cycle cost of every trainset of a study (sec. 2.2: figure 2-1, cost branch).

The train performance figures (run time, energy or fuel per trip) come in as plain numbers, so this module
needs no simulator; :mod:`ipeep.review.cost_cli` (``ipeep cost``) runs the simulator and passes them on.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ipeep.economics.fleet import FleetResult, fleet_size
from ipeep.economics.lcc import FleetItem, LifeCycleCost, default_maintenance_per_car_mile, life_cycle_cost, usd_per_m
from ipeep.economics.patronage import ELASTICITY_RANGE, PatronageResult, patronage_change
from ipeep.economics.prices import PriceYears, price_years
from ipeep.economics.sensitivity import SensitivityResult, elasticity_row, sensitivity
from ipeep.economics.support import SupportItems, support_items
from ipeep.errors import InputError
from ipeep.model import Corridor, Economics, PropulsionType, Trainset
from ipeep.units import KWH_J, US_GALLON_M3

DOMESTIC_COUNTRIES = frozenset({"usa", "us", "united states", "united states of america"})
"""Country names taken as US-built (no import tariff)."""


@dataclass(frozen=True)
class TripFigures:
    """What the train performance calculator gives per one-way trip of one consist.

    Attributes
    ----------
    run_time_s : float
        Running time, stops included [s].
    energy_kwh : float
        Net energy drawn from the supply (electric) [kWh].
    fuel_gallons : float
        Fuel burnt (diesel, gas turbine) [US gal].
    """

    run_time_s: float
    energy_kwh: float = 0.0
    fuel_gallons: float = 0.0


@dataclass(frozen=True)
class TrainsetCost:
    """Demand, fleet and cost of one trainset on the study corridor."""

    name: str
    schedule_time_s: float
    patronage: PatronageResult
    fleet: FleetResult
    first_year_usd: dict[str, float]
    maintenance_basis: dict[str, str]
    lcc: LifeCycleCost | None
    sensitivity: SensitivityResult | None
    missing: tuple[str, ...] = field(default_factory=tuple)
    price_years: PriceYears | None = None
    support: SupportItems | None = None
    """Support equipment, metric tooling and transition, spares factor (sec. 2.1 Cost d-e, 2.8)."""

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "schedule_time_s": self.schedule_time_s, "patronage": self.patronage.to_dict(),
                "fleet": self.fleet.to_dict(), "first_year_usd": dict(self.first_year_usd),
                "maintenance_basis": dict(self.maintenance_basis),
                "life_cycle_cost": None if self.lcc is None else self.lcc.to_dict(),
                "sensitivity": None if self.sensitivity is None else self.sensitivity.to_dict(),
                "missing": list(self.missing),
                "price_years": None if self.price_years is None else self.price_years.to_dict(),
                "support": None if self.support is None else self.support.to_dict()}


@dataclass(frozen=True)
class StudyCost:
    study: str
    corridor: str
    trainsets: tuple[TrainsetCost, ...]

    def to_dict(self) -> dict[str, Any]:
        return {"study": self.study, "corridor": self.corridor, "trainsets": [t.to_dict() for t in self.trainsets]}


def is_foreign(trainset: Trainset) -> bool:
    """Whether the trainset is built abroad (sec. 2.8 tariffs and spares)."""
    return trainset.country.strip().lower() not in DOMESTIC_COUNTRIES


def schedule_times(corridor: Corridor, baseline_run_s: float, candidate_run_s: float) -> tuple[float, float]:
    """Schedule times [s] of the present service and of a candidate.

    With a published schedule time :math:`T_p` the candidate keeps the present recovery allowance:
    :math:`T_c = T_p - (t_{baseline} - t_{candidate})`; without one both are the simulated run times.
    """
    published = corridor.service.schedule_time if corridor.service else None
    if published is None:
        return baseline_run_s, candidate_run_s
    candidate = published - (baseline_run_s - candidate_run_s)
    if candidate <= 0:
        raise InputError("the published schedule time is shorter than the candidate's time saving",
                         field="service.schedule_time")
    return published, candidate


def trainset_cost(trainset: Trainset, corridor: Corridor, economics: Economics, trip: TripFigures,
                  baseline_trip: TripFigures, *, with_sensitivity: bool = True) -> TrainsetCost:
    """Patronage, fleet and life-cycle cost of one trainset (the baseline passes its own trip twice).

    The fleet carries the patronage of :func:`~ipeep.economics.patronage.patronage_change`, or the corridor's
    patronage as given when ``economics.patronage_from_schedule`` is false (the report's NEC practice).
    First-year costs: maintenance is the vehicle-distance of each type times its cost per distance (the
    vehicle's ``cost.maintenance_per_mile``, else the report's historical figure for its propulsion type);
    energy is the trips per year times the coupled units times the energy (or fuel) per trip times its price;
    crew is the train-hours times the crew cost per train-hour:

    .. math:: C_m = \\sum_j c_j\\, n_j\\, k\\, D, \\qquad C_e = 2 n d\\, k\\, E\\, p_e, \\qquad
              C_c = 2 n d\\, t_{run}\\, c_h

    with :math:`c_j` the cost per distance of vehicle type j, :math:`n_j` its vehicles per consist,
    :math:`k` the consists per train, :math:`D` the train-distance per year, :math:`2nd` the departures per
    year, :math:`E` the energy (fuel) per consist and trip, :math:`p_e` its price and :math:`c_h` the crew
    cost per train-hour.

    The sensitivity table (:func:`~ipeep.economics.sensitivity.sensitivity`) gains the patronage elasticity
    where it enters: when the fleet is sized on the schedule-time patronage and the schedule time differs
    from the baseline's, the fleet and costs are recomputed at gamma = 2 and 3 (the range of sec. 2.4).

    Parameters
    ----------
    trainset : Trainset
        The trainset costed (as modified for the corridor, if it was).
    corridor : Corridor
        The corridor, with its ``service`` block (timetable and patronage).
    economics : Economics
        The study's economic parameters.
    trip, baseline_trip : TripFigures
        The performance calculator's figures for this trainset and for the baseline.
    with_sensitivity : bool
        Compute the sensitivity table (about twenty further life-cycle costs); false leaves
        ``sensitivity`` None and every other figure unchanged (a sweep that asks for none of its rows).

    Raises
    ------
    InputError
        The corridor has no service block, or a turnaround configuration has no time in the economics.

    References
    ----------
    Report sec. 2.2 (patronage -> fleet -> cost), sec. 2.4, sec. 2.6, sec. 2.8.
    """
    service = corridor.service
    if service is None:
        raise InputError("the corridor needs a service block (trains per day, patronage) for the cost analysis",
                         field="service")
    if trainset.seats <= 0:
        types = list(dict.fromkeys(e.type for e in trainset.consist))
        cars = [k for k in types if trainset.vehicle_types[k].type.value not in ("locomotive", "power_car")]
        raise InputError(f"the trainset has no seats (seats is 0 on every vehicle type of its consist: "
                         f"{', '.join(types)}); the cost analysis sizes the fleet by matching seats to patronage",
                         field=f"vehicle_types.{(cars or types)[0]}.seats")
    config = trainset.turnaround.value
    if config not in economics.turnaround_times:
        raise InputError(f"no turnaround time for configuration {config!r}", field="economics.turnaround_times")
    years = price_years(trainset, economics)
    base_time, time = schedule_times(corridor, baseline_trip.run_time_s, trip.run_time_s)
    patronage = patronage_change(base_time, time, service.annual_patronage, economics.elasticity)
    fleet, first_year, basis, inputs, missing = _costs(trainset, corridor, economics, trip, time,
                                                       _fleet_patronage(patronage, economics), years)
    lcc = sens = None
    if inputs is not None:
        lcc = life_cycle_cost(**inputs)
        if with_sensitivity:
            sens = _sensitivity(trainset, corridor, economics, trip, inputs, base_time, time, years)
    return TrainsetCost(name=trainset.name, schedule_time_s=time, patronage=patronage, fleet=fleet,
                        first_year_usd=first_year, maintenance_basis=basis, lcc=lcc, sensitivity=sens,
                        missing=missing, price_years=years,
                        support=support_items(trainset, economics, first_year["maintenance"],
                                              years.economics_factor))


def _sensitivity(trainset: Trainset, corridor: Corridor, economics: Economics, trip: TripFigures,
                 inputs: dict[str, Any], base_time: float, time: float, years: PriceYears) -> SensitivityResult:
    """The sensitivity table of :func:`trainset_cost`, with the elasticity row where the fleet follows the
    schedule-time patronage and the schedule time differs from the baseline's [s]."""
    sens = sensitivity(inputs)
    if economics.patronage_from_schedule and time != base_time:
        npv = {}
        for gamma in ELASTICITY_RANGE:
            p = patronage_change(base_time, time, corridor.service.annual_patronage, gamma)
            npv[gamma] = life_cycle_cost(**_costs(trainset, corridor, economics, trip, time,
                                                  _fleet_patronage(p, economics), years)[3]).npv_usd
        low, high = ELASTICITY_RANGE
        sens = sens.with_rows([elasticity_row(economics.elasticity, low, high, npv[low], npv[high])])
    return sens


def _fleet_patronage(patronage: PatronageResult, economics: Economics) -> float:
    """Passengers per year the fleet is sized for."""
    return (patronage.candidate_patronage_per_year if economics.patronage_from_schedule
            else patronage.baseline_patronage_per_year)


def _costs(trainset: Trainset, corridor: Corridor, economics: Economics, trip: TripFigures, time_s: float,
           patronage_per_year: float, years: PriceYears) -> tuple[FleetResult, dict[str, float], dict[str, str],
                                                                  dict[str, Any] | None, tuple[str, ...]]:
    """Fleet, first-year costs, maintenance basis, the inputs of ``life_cycle_cost`` (None if a price is
    missing) and the missing data, for a schedule time [s] and a patronage [1/year]; every price in the
    reporting year's dollars (``years``)."""
    service = corridor.service
    per_unit = Counter()
    for entry in trainset.consist:
        per_unit[entry.type] += entry.count
    fleet = fleet_size(
        run_time_s=time_s, trains_per_day=service.trains_per_day, service_hours_s=service.service_hours,
        terminal_time_s=service.terminal_time, turnaround_time_s=economics.turnaround_times[trainset.turnaround.value],
        patronage_per_year=patronage_per_year, seats_per_unit=trainset.seats,
        vehicles_per_unit=dict(per_unit), route_length_m=corridor.route_length_m,
        operating_days=service.operating_days, load_factor=service.peak_load_factor,
        average_trip_length_m=service.average_trip_length, spare_ratio=economics.spare_ratio)

    trains_per_year = fleet.departures_per_year * fleet.units_per_train
    maintenance = 0.0
    basis: dict[str, str] = {}
    for key, count in per_unit.items():
        vehicle = trainset.vehicle_types[key]
        if vehicle.cost is not None:
            rate, basis[key] = vehicle.cost.maintenance_per_mile * years.vehicle(key), "vehicle data"
        else:
            per_mile, name = default_maintenance_per_car_mile(trainset.propulsion.type.value)
            rate, basis[key] = usd_per_m(per_mile) * years.historical_factor, f"historical {name} figure (sec. 2.8)"
        maintenance += rate * count * fleet.train_distance_m_per_year * fleet.units_per_train
    scale = years.economics_factor
    energy = scale * trains_per_year * (trip.energy_kwh * KWH_J * economics.electricity_price
                                        + trip.fuel_gallons * US_GALLON_M3 * economics.fuel_price)
    crew = scale * fleet.train_time_s_per_year * economics.crew_cost_per_train_hour
    first_year = {"maintenance": maintenance, "energy": energy, "crew": crew,
                  "operation_support": scale * economics.operation_support_per_year}

    missing = tuple(f"vehicle_types.{k}.cost.unit_price" for k in per_unit if trainset.vehicle_types[k].cost is None)
    if missing:
        return fleet, first_year, basis, None, missing
    foreign = is_foreign(trainset)
    support = support_items(trainset, economics, maintenance, years.economics_factor)
    inputs = dict(
        fleet=[FleetItem(trainset.vehicle_types[k].type.value, fleet.vehicles[k],
                         trainset.vehicle_types[k].cost.unit_price * years.vehicle(k), foreign) for k in per_unit],
        maintenance_usd_year1=maintenance, energy_usd_year1=energy, crew_usd_year1=crew,
        operation_support_usd=first_year["operation_support"], training_usd=scale * economics.training_cost,
        initial_spares_fraction=economics.initial_spares_fraction, apply_tariffs=economics.apply_tariffs,
        foreign_spares_factor=support.spares_factor, support_usd=support.capital_usd,
        transition_maintenance_usd=support.transition_maintenance_usd_per_year,
        transition_years=support.transition_years,
        maintenance_gradient=economics.maintenance_gradient, energy_gradient=economics.energy_gradient,
        crew_gradient=economics.crew_gradient, horizon_years=economics.horizon_years,
        discount_rate=economics.discount_rate, salvage_fraction=economics.salvage_fraction,
        seat_distance_m_per_year=fleet.seat_distance_m_per_year)
    return fleet, first_year, basis, inputs, missing


def study_costs(name: str, corridor: Corridor, economics: Economics, baseline: Trainset,
                candidates: tuple[Trainset, ...], trips: Mapping[str, TripFigures]) -> StudyCost:
    """Costs of the baseline and every candidate; ``trips`` maps trainset name to its trip figures.

    Each trainset is costed by :func:`trainset_cost` against the baseline's trip (the baseline against its own),
    so every candidate's patronage and schedule time are measured from the present service.

    Parameters
    ----------
    name : str
        Study name, carried into the result.
    corridor : Corridor
        The study corridor, with its ``service`` block (timetable and patronage).
    economics : Economics
        The study's economic parameters (prices, discount rate, horizon, elasticity).
    baseline : Trainset
        The present equipment, costed first.
    candidates : tuple of Trainset
        The candidate trainsets, in the order reported.
    trips : mapping of str to TripFigures
        Trip figures (run time [s], energy [kWh] or fuel [US gal] per one-way trip) keyed by trainset name; must
        hold the baseline and every candidate.

    Returns
    -------
    StudyCost
        One :class:`TrainsetCost` per trainset, baseline first.

    Raises
    ------
    InputError
        A trainset has no trip figures (field ``trips``), or as raised by :func:`trainset_cost`.

    References
    ----------
    Report sec. 2.2 (figure 2-1, the patronage -> fleet -> cost branch), sec. 2.4 and sec. 2.8.
    """
    absent = [t.name for t in (baseline, *candidates) if t.name not in trips]
    if absent:
        raise InputError(f"no train performance figures for {absent}", field="trips")
    base_trip = trips[baseline.name]
    results = tuple(trainset_cost(t, corridor, economics, trips[t.name], base_trip) for t in (baseline, *candidates))
    return StudyCost(study=name, corridor=corridor.name, trainsets=results)


def trip_from_run(run: dict[str, Any], trainset: Trainset) -> TripFigures:
    """Trip figures from a performance calculator run's ``to_dict()``: electric trains pay for the net energy
    drawn from the supply, fuel trains for their fuel.

    Parameters
    ----------
    run : dict
        :meth:`ipeep.tpc.Run.to_dict` of the trainset's run: ``summary.run_time_s`` [s] and
        ``energy_kwh.net_input`` [kWh] (gross input less regenerated energy) or ``energy_kwh.fuel_gallons``
        [US gal] (absent counts as zero).
    trainset : Trainset
        The trainset run; its ``propulsion.type`` selects energy (electric) or fuel (diesel, gas turbine).

    Returns
    -------
    TripFigures

    References
    ----------
    Report sec. 2.3 and appendix A.1.2 (program output: run time, net energy input, fuel) and sec. 2.8 (energy
    cost).
    """
    energy = run["energy_kwh"]
    if trainset.propulsion.type is PropulsionType.ELECTRIC:
        return TripFigures(run["summary"]["run_time_s"], energy_kwh=energy["net_input"])
    return TripFigures(run["summary"]["run_time_s"], fuel_gallons=energy.get("fuel_gallons", 0.0))


def simulate_trip(trainset: Trainset, corridor: Corridor, *, use_curve_speeds: bool = True,
                  load_factor: float | None = None) -> TripFigures:
    """Run the performance calculator for one trainset (with its appendix-B curve speeds when the study asks for
    them: the curve table's restrictive speeds, unbalance speeds for vehicles without suspension data) and return
    its trip figures.

    Parameters
    ----------
    trainset : Trainset
        The trainset run.
    corridor : Corridor
        The route, first to last stop.
    use_curve_speeds : bool
        Apply the trainset's curve speed restrictions (:func:`ipeep.curves.curve_restrictions`); false runs to
        the civil speed limits only.
    load_factor : float, optional
        Passenger load factor [-] (fraction of the full passenger load); default the trainset's
        ``operation.load_factor``.

    Returns
    -------
    TripFigures
        Run time [s] and net energy [kWh] or fuel [US gal] of one one-way trip (:func:`trip_from_run`).

    References
    ----------
    Report sec. 2.3 and appendix A (train performance program), appendix B (curve speed restrictions).
    """
    from ipeep.curves import curve_restrictions
    from ipeep.tpc import simulate

    restrictions = curve_restrictions(trainset, corridor) if use_curve_speeds else []
    run = simulate(trainset, corridor, restrictions=restrictions, load_factor=load_factor)
    return trip_from_run(run.to_dict(), trainset)
