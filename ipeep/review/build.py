"""Turn a :class:`~ipeep.review.process.Review` into the report's content: the table 2-1 summary matrix,
a section per criterion with its tables and plots, the assumptions and the provenance of every input.

Every number shown is read from a model result held by the review; nothing is typed in by hand.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass
from enum import Enum
from importlib import import_module
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel

import ipeep
from ipeep.economics.patronage import elasticity_warning
from ipeep.economics.prices import price_index
from ipeep.errors import InputError
from ipeep.report.document import Figure, MatrixCell, MatrixRow, ReportDocument, Section, Table
from ipeep.review import FIGURES_MODULE, chapter2, verdicts
from ipeep.review.measures import findings, get, hms, kwh, measures, money, numeric_row, sensitivity_value
from ipeep.review.process import CRITICAL_CURVES, RatingPlan
from ipeep.review.record import Review, TrainReview
from ipeep.units import MILE_M, display

if TYPE_CHECKING:
    from ipeep.report.pool import FigurePool

STATUS_RANK = {"pass": 2, "unknown": 1, "fail": 0}
DEVELOPMENT_RANK = {"design": 0, "prototype_little_testing": 1, "prototype_extensive_testing": 2,
                    "production_1_25": 3, "production_over_25": 4}
DEVELOPMENT_LABELS = {"design": "design (paper only)", "prototype_little_testing": "prototype, little testing",
                      "prototype_extensive_testing": "prototype, extensive testing",
                      "production_1_25": "production, 1-25 trains in service",
                      "production_over_25": "production, over 25 trains in service"}
"""Development status categories a-e of sec. 2.1, as the report words them."""
TURNAROUND_RANK = {"double_ended_trainset": 2, "double_ended_locomotive": 1, "single_ended_locomotive": 0}


def _rank_cell(value: str | None, base: str | None, ranks: dict[str, int], label: Callable[[str], str]) -> MatrixCell:
    if value is None:
        return MatrixCell("no data", verdicts.UNKNOWN)
    if base is None or value not in ranks or base not in ranks:
        return MatrixCell(label(value), verdicts.UNKNOWN)
    diff = ranks[value] - ranks[base]
    return MatrixCell(label(value), verdicts.SIMILAR if diff == 0 else (verdicts.BETTER if diff > 0 else
                                                                         verdicts.WORSE))


def _row(issue: str, measure: str, cells: list[MatrixCell], rule: str) -> MatrixRow:
    return MatrixRow(issue, measure, tuple(cells), rule)


def _patronage_row(review: Review, run_time: MatrixRow) -> MatrixRow:
    econ = review.loaded.study.economics
    rule = verdicts.PATRONAGE.describe()
    if not econ.patronage_from_schedule:
        cells = []
        for t in review.trains:
            p = get(t.results, "cost.patronage.baseline_patronage_per_year")
            text = ("not estimated (sec. 2.1)" if p is None else
                    f"not estimated (sec. 2.1); fleet sized for the present {p:,.0f} a year")
            cells.append(MatrixCell(text, "baseline" if t is review.baseline else ""))
        return _row("Schedule time and patronage", "Patronage change", cells,
                    "not estimated for this corridor (study: patronage_from_schedule false)")
    cells = []
    for t, source in zip(review.trains, run_time.cells, strict=True):
        value = get(t.results, "cost.patronage.patronage_increase_percent")
        text = "no data" if value is None else f"{value:+.1f} %"
        if t is review.baseline:
            cells.append(MatrixCell(text, "baseline" if value is not None else verdicts.UNKNOWN, value, "%"))
        else:
            word = source.verdict if value is not None else verdicts.UNKNOWN
            cells.append(MatrixCell(text, verdicts.follows(verdicts.Verdict(word, "")).verdict, value, "%"))
    return _row("Schedule time and patronage", "Patronage change", cells, rule)


def _target_rows(review: Review) -> list[MatrixRow]:
    rows = []
    corridor = review.loaded.corridor
    for target in corridor.schedule_targets:
        cells = []
        for t in review.trains:
            run = _section_time(t, target.from_station, target.to_station)
            if run is None:
                cells.append(MatrixCell("no data", verdicts.UNKNOWN))
                continue
            over = run - target.time
            sign = "+" if over > 0 else "-"
            cells.append(MatrixCell(f"{hms(run)} ({sign}{hms(abs(over))})",
                                    verdicts.PASS if over <= 0 else verdicts.FAIL, run, "s"))
        rows.append(_row("Schedule time and patronage",
                         f"Schedule goal {target.name}: {target.from_station}-{target.to_station} in "
                         f"{hms(target.time)}", cells,
                         "pass when the minimum run time (no recovery allowance) is within the goal (sec. 2.1)"))
    return rows


def _section_time(t: TrainReview, from_station: str, to_station: str) -> float | None:
    stops = {s["name"]: s for s in get(t.results, "performance.stations") or []}
    if from_station not in stops or to_station not in stops:
        return None
    a, b = sorted((stops[from_station], stops[to_station]), key=lambda s: s["position_m"])
    return b["arrival_s"] - a["departure_s"]


def summary_matrix(review: Review, units: str) -> tuple[MatrixRow, ...]:
    """The table 2-1 matrix: each candidate against the baseline (or a safety limit), with its figure and the
    rule that judged it."""
    base = review.baseline
    numeric = [numeric_row(m, review) for m in measures()]
    rows = [numeric[0], *_target_rows(review), _patronage_row(review, numeric[0]), *numeric[1:]]

    def status(issue: str, measure: str, get: Callable[[TrainReview], str | None]) -> None:
        cells = [MatrixCell(get(t) or "no data", verdicts.judge(get(t), None, verdicts.STATUS).verdict)
                 for t in review.trains]
        rows.append(_row(issue, measure, cells, verdicts.STATUS.describe()))

    def ranked(issue: str, measure: str, get: Callable[[TrainReview], str | None], ranks: dict[str, int],
               label: Callable[[str], str]) -> None:
        base_value = get(base)
        cells = [MatrixCell(label(get(t)) if get(t) else "no data", "baseline") if t is base
                 else _rank_cell(get(t), base_value, ranks, label) for t in review.trains]
        rows.append(_row(issue, measure, cells, "ranked against the baseline's category (sec. 2.1, 2.6)"))

    status("Safety", "Crashworthiness (table 2-4, after modification)",
           lambda t: get(t.results, "crashworthiness.status"))
    status("Operational impact", "Corridor compatibility (sec. 2.2 a-j)",
           lambda t: get(t.results, "compatibility.status"))
    ranked("Operational impact", "Turnaround (sec. 2.6)", lambda t: t.original.turnaround.value,
           TURNAROUND_RANK, lambda v: v.replace("_", " "))
    ranked("Degree of risk", "Development status", lambda t: t.original.development_status.value,
           DEVELOPMENT_RANK, DEVELOPMENT_LABELS.__getitem__)
    quality_row = []
    for t in review.trains:
        summary = get(t.results, "qualitative.summary") or {}
        better = sum(g.get("better", 0) for g in summary.values())
        worse = sum(g.get("worse", 0) for g in summary.values())
        unknown = sum(g.get("unknown", 0) for g in summary.values())
        if t is base:
            quality_row.append(MatrixCell("reference", "baseline"))
        else:
            v = verdicts.UNKNOWN if better == worse == 0 else (verdicts.BETTER if better > worse else
                                                               verdicts.WORSE if worse > better else verdicts.SIMILAR)
            quality_row.append(MatrixCell(f"{better} better, {worse} worse, {unknown} unknown", v))
    rows.append(_row("Passenger attraction, operational impact", "Qualitative items rated (sec. 2.1)", quality_row,
                     "more items better than worse, or the reverse; unknown items not counted"))
    rows.extend(chapter2.matrix_rows(review, units))
    return tuple(rows)


# ----------------------------------------------------------------------------------------------- figures


@dataclass(frozen=True)
class FigureJob:
    """One figure of the report: the section it belongs to, its name and caption, and the function of
    :mod:`ipeep.review.figures` that draws it with that function's arguments (plain data only:
    :func:`plotted_run`, :func:`plotted_ride`), made from the results in ``source``."""

    section: str
    name: str
    caption: str
    draw: str
    args: tuple[Any, ...]
    chart: dict[str, Any] | None = None
    source: tuple[Any, ...] = ()


def plotted_run(run: Any) -> SimpleNamespace:
    """What the run figures read of a run (:mod:`ipeep.tpc.plots`), as plain data: its trajectory's positions
    and speeds, speed restrictions, stations, summary and energy ledger. A figure process unpickles it without
    importing the models (issue 17: it imports only matplotlib and the drawing code, so the review starts it
    first).

    Parameters
    ----------
    run : ipeep.tpc.run.Run
        The run.
    """
    t = run.trajectory
    return SimpleNamespace(trajectory=SimpleNamespace(position_m=t.position_m, speed_m_per_s=t.speed_m_per_s),
                           restrictions=list(run.restrictions), stations=run.stations, summary=run.summary,
                           energy=run.energy)


def plotted_ride(result: Any) -> SimpleNamespace:
    """What the ride band figure reads of a ride result (:func:`ipeep.ride.plots.bands_figure`), as plain data:
    the vehicle, speed and track, the band centres and each position's band rms accelerations.

    Parameters
    ----------
    result : ipeep.ride.comfort.RideResult
        The ride result.
    """
    positions = {key: SimpleNamespace(name=pos.name, band_rms_vertical_g=pos.band_rms_vertical_g,
                                      band_rms_lateral_g=pos.band_rms_lateral_g)
                 for key, pos in result.positions.items()}
    return SimpleNamespace(vehicle=result.vehicle, speed_m_per_s=result.speed_m_per_s, track=result.track,
                           bands=SimpleNamespace(centre_hz=result.bands.centre_hz), positions=positions)


def _displayed(value: float, quantity: str, units: str, digits: int | None = None) -> float:
    """A quantity in display units, rounded as the report's tables print it."""
    text = display(value, quantity, units) if digits is None else display(value, quantity, units, digits)
    return float(text.split()[0].replace(",", ""))


def _unit(quantity: str, units: str) -> str:
    return display(0.0, quantity, units).split()[-1]


FIGURE_NAMES = ("speed_distance", "energy_breakdown", "curve_speeds", "cash_flows", "curving_margins")
"""The report's figures besides the ride figures (``ride_<k>``, one per train with ride results), each drawn
when the review has what it shows (:func:`figure_jobs`)."""


def ride_name(k: int) -> str:
    """The name of the ride figure of the ``k``-th train with ride results (from 0)."""
    return f"ride_{k}"


def figure_names(trains: int, uncertainty: bool = False) -> tuple[str, ...]:
    """Every figure a review of ``trains`` trainsets (the baseline and its candidates) may draw, drawn or not,
    with the candidates' ranked sensitivity figures of a review under ``uncertainty``: the names its output
    folder is checked for before the review runs (the report has no other figure)."""
    names = (*FIGURE_NAMES, *(ride_name(k) for k in range(trains)))
    if not uncertainty:
        return names
    from ipeep.review.uncertainty import tornado_name

    return (*names, *(tornado_name(k) for k in range(trains - 1)))


def figure_jobs(review: Review, units: str) -> list[FigureJob]:
    """The report's figures in the order they appear, as jobs to draw (:func:`build_document`).

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units of the axes.
    """
    from ipeep.report.zoom import speed_chart

    jobs = []
    trains = [t for t in review.trains if "run" in t.objects]
    if trains:
        runs = [t.objects["run"] for t in trains]
        plotted = [plotted_run(run) for run in runs]
        labels = [t.name for t in trains]
        jobs += [FigureJob("performance", "speed_distance",
                           "Speed versus distance, with each train's speed limit and the stops", "speed_distance",
                           (plotted, labels, units), speed_chart(runs, labels, units), source=tuple(runs)),
                 FigureJob("performance", "energy_breakdown",
                           "Energy of each run as a flow (ledger of figure A-3): what entered the train, where it "
                           "went, and the regeneration returned to the supply", "energy_breakdown", (plotted, labels),
                           source=tuple(runs))]
    if review.loaded.corridor.curves and any("curve_speeds" in t.results for t in review.trains):
        tables = [(t.name, t.results["curve_speeds"]["curves"]) for t in review.trains if t.results.get("curve_speeds")]
        series = [(name, [_displayed(c["start_m"], "distance", units, 3) for c in curves],
                   [_displayed(c["limiting_speed_m_per_s"], "speed", units) for c in curves])
                  for name, curves in tables]
        jobs.append(FigureJob("curve_speeds", "curve_speeds",
                              "Most restrictive curve speed of each curve, by trainset (appendix B)", "curve_speeds",
                              (series, _unit("distance", units), _unit("speed", units))))
    costed = [t for t in review.trains if get(t.results, "cost.life_cycle_cost.cash_flows")]
    if costed:
        series = []
        for t in costed:
            flows = t.results["cost"]["life_cycle_cost"]["cash_flows"]
            cumulative, total = [], 0.0
            for value in flows["discounted_usd"]:
                total += value
                cumulative.append(total / 1e6)
            series.append((t.name, flows["years"], cumulative))
        jobs.append(FigureJob("cost", "cash_flows", "Life-cycle cost: cumulative discounted cash flows (sec. 2.8)",
                              "cash_flows", (series,)))
    curved = [t for t in review.trains if get(t.results, "curving.curves")]
    if curved:
        names = [c["name"] for c in curved[0].results["curving"]["curves"][0]["criteria"]]
        bars = [(t.name, [100 * max(next(c for c in curve["criteria"] if c["name"] == n)["utilisation"]
                                    for curve in t.results["curving"]["curves"]) for n in names]) for t in curved]
        jobs.append(FigureJob("curving", "curving_margins",
                              "Curving safety: worst utilisation of each sec. 2.5 criterion over the "
                              f"{CRITICAL_CURVES} most demanding curves at the speeds run (100 % = limit)",
                              "curving_margins",
                              (names, bars)))
    jobs += [ride_figure_job(t, k) for k, t in enumerate([t for t in review.trains if t.results.get("ride")])]
    return jobs


def ride_figure_job(train: TrainReview, k: int) -> FigureJob:
    """The ride figure of the ``k``-th train with ride results: its worst vehicle's bands at top speed.

    Parameters
    ----------
    train : TrainReview
        A train whose ride step is done.
    k : int
        Its place among the review's trains with ride results (the figure's name).
    """
    worst = train.results["ride"]["summary"]["vertical"]["worst_vehicle"]
    return FigureJob("ride", ride_name(k),
                     f"{train.name}, {worst} (highest vertical Wz): third-octave rms accelerations at top speed "
                     "against the ISO reduced-comfort boundary, Wz = 2.5 and Janeway's limits (figure 2-3)",
                     "ride_bands", (plotted_ride(train.objects["ride_top"]),), source=(train.objects["ride_top"],))


class FigureStarter:
    """Starts each train's own figure (its ride bands) in a figure pool as soon as that train's models are
    done, while the next train's models run: pass it as ``on_train`` to
    :func:`ipeep.review.process.review_study` and as ``started`` to :func:`build_document`.

    Parameters
    ----------
    pool : FigurePool
        The pool that draws the figures.
    """

    def __init__(self, pool: FigurePool) -> None:
        self.pool = pool
        self.started: dict[str, tuple[FigureJob, Future[bytes]]] = {}

    def __call__(self, train: TrainReview) -> None:
        if train.results.get("ride"):
            job = ride_figure_job(train, sum(j.section == "ride" for j, _ in self.started.values()))
            self.started[job.name] = (job, self.pool.render(job.draw, *job.args))

    def get(self, job: FigureJob) -> Future[bytes] | None:
        """The render already under way for ``job`` (the same figure of the same result), if any."""
        prior, future = self.started.get(job.name, (None, None))
        same = prior is not None and prior.caption == job.caption and prior.draw == job.draw and all(
            a is b for a, b in zip(prior.source, job.source, strict=True))
        return future if same else None


def _draw(job: FigureJob, pool: FigurePool | None, started: FigureStarter | None) -> bytes | Future[bytes]:
    """The job's PNG: already under way, drawn here, or queued in the pool's workers."""
    early = started.get(job) if started is not None else None
    if early is not None:
        return early
    if pool is not None:
        return pool.render(job.draw, *job.args)
    return getattr(import_module(FIGURES_MODULE), job.draw)(*job.args)


# ----------------------------------------------------------------------------------------------- sections
def _missing(review: Review, key: str) -> tuple[str, ...]:
    return tuple(f"{t.name}: {t.missing[key]}" for t in review.trains if key in t.missing)


def section_compatibility(review: Review, units: str) -> Section:
    tables = []
    for t in review.trains:
        comp = t.results.get("compatibility")
        if comp:
            tables.append(Table(f"{t.name}: compatibility with {review.loaded.corridor.name}",
                                ("Item", "Check", "Status", "Note"),
                                tuple((c["item"], c["title"], c["status"], c["note"]) for c in comp["checks"])))
        mods = t.results.get("modifications") or []
        if mods:
            rows = tuple((m["area"], m["title"], m["description"], display(m["train_added_mass_kg"], "mass", units, 2))
                         for m in mods)
            tables.append(Table(f"{t.name}: modifications for North American operation (sec. 2.9)",
                                ("Area", "Modification", "Description", "Added mass"), rows))
    paras = ["Each trainset is checked against the corridor's physical data (sec. 2.2 a-j). Trainsets built "
             "abroad receive the modifications of sec. 2.9; their added weight is carried into every later "
             "step, so schedule time, energy and cost are those of the modified train."]
    return Section("compatibility", "Corridor compatibility and modifications", "Report sec. 2.2 a-j, sec. 2.9",
                   tuple(paras), tuple(tables))


def section_performance(review: Review, units: str) -> Section:
    trains = [t for t in review.trains if "run" in t.objects]
    rows = []
    for t in trains:
        s = t.results["performance"]["summary"]
        e = t.results["performance"]["energy_kwh"]
        rows.append((t.name, hms(s["run_time_s"]), display(s["distance_m"], "distance", units),
                     display(s["average_speed_m_per_s"], "speed", units),
                     display(s["top_speed_m_per_s"], "speed", units),
                     display(s["max_acceleration_m_per_s2"], "acceleration", units, 2),
                     display(s["max_deceleration_m_per_s2"], "acceleration", units, 2),
                     f"{e['net_input']:,.0f} kWh", f"{t.results['performance']['ledger_residual_kwh']:.2g} kWh"))
    tables = [Table("Schedule and energy (figure A-3 summary)",
                    ("Trainset", "Run time", "Distance", "Average speed", "Top speed", "Peak acceleration",
                     "Peak braking", "Net energy", "Ledger residual"), tuple(rows),
                    "Net energy is the supply's gross input less the energy returned by regeneration; the ledger "
                    "residual is what the energy balance leaves unexplained.")]
    stations = [s["name"] for s in trains[0].results["performance"]["stations"]] if trains else []
    if stations:
        station_rows = []
        for i, name in enumerate(stations):
            station_rows.append((name, *(hms(t.results["performance"]["stations"][i]["arrival_s"]) for t in trains)))
        tables.append(Table("Arrival times, station to station", ("Station", *(t.name for t in trains)),
                            tuple(station_rows)))
    energy_keys = ("gross_input", "regenerated", "regeneration_refused", "net_input", "auxiliaries",
                   "power_conditioner_losses", "motor_losses", "gear_losses", "dynamic_brake_resistors",
                   "friction_brakes", "storage_losses", "aerodynamic", "rolling", "curvature",
                   "potential_energy_reduction", "kinetic_energy_reduction", "storage_energy_reduction")
    tables.append(Table("Energy ledger [kWh] (figure A-3 components)", ("Component", *(t.name for t in trains)),
                        tuple((k.replace("_", " "), *(kwh(t.results["performance"]["energy_kwh"].get(k, 0.0))
                                                       for t in trains)) for k in energy_keys)))
    supplied = [t for t in trains if t.results["performance"]["summary"].get("propulsion") == "electric"]
    if supplied:
        def cell(t: TrainReview, key: str, fmt: str) -> str:
            value = t.results["performance"]["intensity"].get(key)
            return "-" if value is None else format(value, fmt)

        tables.append(Table(
            "Line supply (appendix A, power demand module)",
            ("Trainset", "Voltage factor on rated power", "Peak power [kW]", "Peak apparent power [kVA]",
             "Reactive energy [kvarh]", "Average power factor", "Regeneration refused [kWh]"),
            tuple((t.name, f"{t.results['performance']['summary']['line_voltage_factor']:.3f}",
                   cell(t, "peak_power_kw", ",.0f"), cell(t, "peak_apparent_power_kva", ",.0f"),
                   cell(t, "reactive_energy_kvarh", ",.0f"), cell(t, "average_power_factor", ".3f"),
                   kwh(t.results["performance"]["energy_kwh"].get("regeneration_refused", 0.0))) for t in supplied),
            "Complex power on an ac line from the propulsion's power factor and the auxiliaries' reactive load; the "
            "voltage factor scales the power-limited tractive effort for the line voltage against the train's "
            "nominal; regeneration the line refuses (its receptivity) goes to the brake resistors, else to the "
            "friction brakes."))
    paras = ["Each trainset runs the corridor at minimum time within the civil speed limits and its own curve "
             "speeds, stopping at every station with its dwell (appendix A). Braking curves are integrated "
             "backwards from every restriction and stop with the brakes the train then applies."]
    return Section("performance", "Schedule time and energy", "Report sec. 2.3, appendix A, figure A-3",
                   tuple(paras), tuple(tables), missing=_missing(review, "performance"))


def section_curve_speeds(review: Review, units: str) -> Section:
    tables = []
    corridor = review.loaded.corridor
    trains = [t for t in review.trains if t.results.get("curve_speeds")]
    if trains:
        base_curves = trains[0].results["curve_speeds"]["curves"]
        rows = []
        for i, c in enumerate(base_curves):
            speeds = []
            for t in trains:
                tc = t.results["curve_speeds"]["curves"][i]
                speeds.append(f"{display(tc['limiting_speed_m_per_s'], 'speed', units)} "
                              f"({tc['limiting_criterion']})")
            rows.append((c.get("name") or f"curve {i + 1}", display(c["start_m"], "distance", units, 2),
                         f"{c['degree_of_curve_deg']:.2f}°", display(c["superelevation_m"], "small_length", units),
                         *speeds))
        tables.append(Table("Most restrictive speed of every curve (the criterion that limits it in brackets)",
                            ("Curve", "Position", "Degree", "Superelevation", *(t.name for t in trains)),
                            tuple(rows)))
    paras = [f"Train-dependent curve speeds: unbalance speeds (eq. B-1, effective gauge "
             f"{display(corridor.effective_gauge, 'small_length', units)}), the one-third rule on the 2-DOF "
             "carbody model (eqs. B-2 to B-22) with active tilt and secondary stops, and the track restriction; "
             "passive suspensions are held to 3 in and active ones to 6 in of unbalance unless the trainset "
             "states its permitted unbalance (sec. B.5)."]
    return Section("curve_speeds", "Curve speed restrictions", "Report appendix B", tuple(paras), tuple(tables),
                   missing=_missing(review, "curve_speeds"))


def section_cost(review: Review, units: str) -> Section:
    rows = []
    econ = review.loaded.study.economics
    dollars = f" ({econ.reporting_year} $)" if econ.reporting_year is not None else ""
    estimated = econ.patronage_from_schedule
    for t in review.trains:
        c = t.results.get("cost")
        if not c:
            continue
        lcc = c.get("life_cycle_cost") or {}
        fleet = c["fleet"]
        rows.append((t.name, hms(c["schedule_time_s"]),
                     f"{c['patronage']['schedule_time_decrease_percent']:+.1f} %",
                     f"{c['patronage']['patronage_increase_percent']:+.1f} %" if estimated else
                     "not estimated (sec. 2.1)",
                     f"{c['patronage']['candidate_patronage_per_year']:,.0f}" if estimated else
                     f"{c['patronage']['baseline_patronage_per_year']:,.0f} (present, as given)",
                     f"{fleet['fleet_units']} ({fleet['vehicle_count']} vehicles)",
                     money(lcc["capital"]["total_usd"]) if lcc else "no data",
                     money(lcc["npv_usd"]) if lcc else "no data",
                     f"{lcc['cost_usd_per_seat_m'] * MILE_M * 100:.2f} ¢" if lcc.get("cost_usd_per_seat_m") else
                     "no data"))
    tables = [Table("Patronage, fleet and life-cycle cost",
                    ("Trainset", "Schedule time", "Schedule-time decrease", "Patronage change", "Patronage/year",
                     "Fleet (consists)", f"Capital cost{dollars}", f"NPV of life-cycle cost{dollars}",
                     "Cost per seat-mile"),
                    tuple(rows))] if rows else []
    for t in review.trains:
        sens = get(t.results, "cost.sensitivity.rows")
        if sens:
            tables.append(Table(f"{t.name}: sensitivity of the net present value",
                                ("Input", "Low", "High", "NPV low", "NPV high"),
                                tuple((r["label"], sensitivity_value(r["parameter"], r["low_value"]),
                                       sensitivity_value(r["parameter"], r["high_value"]),
                                       money(r["npv_low_usd"]), money(r["npv_high_usd"])) for r in sens),
                                "Each uncertain input at its low and high value, the others at their base values; "
                                "widest swing first."))
    service = review.loaded.corridor.service
    sized = (f"patronage follows dP/P = {econ.elasticity:g} dT/T (sec. 2.4) and the fleet is sized for each "
             "train's own patronage" if estimated else
             "no patronage change is estimated for this corridor (sec. 2.1: the NEC Improvement Project made its "
             "own estimates), so every fleet is sized for the corridor's present patronage"
             + (f" of {service.annual_patronage:,.0f} a year" if service is not None else ""))
    paras = [f"Schedule times keep the present service's recovery allowance; {sized}; the fleet covers the corridor "
             f"timetable with spares; the life-cycle cost is the net present value over {econ.horizon_years} "
             f"years at a {econ.discount_rate * 100:g} % discount rate, with import tariffs on foreign-built "
             "vehicles (sec. 2.8)."]
    year = econ.reporting_year
    index = econ.price_index
    paras.append(f"Costs are in {year} dollars" + (f", brought to {year} with the {index} price index where an "
                                                    "input is in another year's dollars" if index else "")
                 + "." if year is not None else
                 "No reporting year is stated: costs are in the dollars of their inputs, which do not mix years.")
    notes = sorted({n for t in review.trains for n in (get(t.results, "cost.price_years.notes") or [])})
    if notes:
        paras.append("Price years: " + "; ".join(notes) + ".")
    return Section("cost", "Patronage, fleet and life-cycle cost", "Report sec. 2.4, 2.6, 2.8", tuple(paras),
                   tuple(tables), missing=_missing(review, "cost"))


def section_curving(review: Review, units: str) -> Section:
    rows = []
    for t in review.trains:
        for c in get(t.results, "curving.curves") or []:
            gov = next(x for x in c["criteria"] if x["name"] == c["governing"])
            rows.append((t.name, c["curve_name"], c["vehicle"], display(c["radius_m"], "length", units, 0),
                         display(c["speed_m_per_s"], "speed", units), display(c["unbalance_m"], "small_length",
                                                                                 units, 2),
                         c["governing"].replace("_", " "), f"{gov['value']:.3g} / {gov['limit']:.3g}",
                         f"{gov['utilisation'] * 100:.0f} %", c["verdict"]))
    tables = [Table(f"Curving safety on the {CRITICAL_CURVES} most demanding curves, at the speeds run",
                    ("Trainset", "Curve", "Vehicle", "Radius", "Speed", "Unbalance", "Governing criterion",
                     "Value / limit",
                     "Utilisation", "Verdict"), tuple(rows),
                    "Criteria: load ratio >= 0.4 with a 15 psf wind, wheel L/V <= 1.0 and Nadal's limit, truck-side "
                    "L/V <= 0.55 + 2300/P_w, lateral wheel force <= the track-shift limit F_c.")] if rows else []
    tables += _modern_curving_tables(review)
    paras = ["The two-axle trucks of every vehicle type with truck data are solved in steady state (appendix C), "
             "leading and trailing, on the curves each train runs at the highest unbalance, and judged on the four "
             "criteria of sec. 2.5; each curve shows the vehicle closest to a limit."]
    return Section("curving", "Safety in curves", "Report sec. 2.5, appendix C", tuple(paras), tuple(tables),
                   missing=_missing(review, "curving"))


def _modern_curving_tables(review: Review) -> list[Table]:
    """Today's limits beside the 1979 criteria (49 CFR, Weinstock, EN 12299 P_CT), worst over the curves."""
    from ipeep.curving.modern import ModernCheck

    rows, comfort = [], []
    for t in review.trains:
        curves = get(t.results, "curving.curves") or []
        if curves:
            for k, first in enumerate(curves[0]["modern_limits"]):
                checks = [ModernCheck(**{f: c["modern_limits"][k][f] for f in
                                         ("name", "title", "source", "value", "limit", "sense", "unit")})
                          for c in curves]
                worst = max(checks, key=lambda m: m.utilisation)
                failing = sum(not m.passed for m in checks)
                unit = f" {first['unit']}" if first["unit"] else ""
                rows.append((t.name, first["title"], first["source"], f"{worst.value:.3g}{unit}",
                             f"{'≥' if first['sense'] == 'min' else '≤'} {worst.limit:.3g}{unit}",
                             "pass" if not failing else f"fail on {failing} of {len(checks)} curves"))
            known = [c for c in curves if c["comfort_on_curve"]]
            if known:
                worst = max(known, key=lambda c: c["comfort_on_curve"]["p_ct_standing_percent"])
                pct = worst["comfort_on_curve"]
                comfort.append((t.name, worst["curve_name"], f"{pct['lateral_m_per_s2']:.2f}",
                                f"{pct['jerk_m_per_s3']:.2f}", f"{pct['roll_velocity_deg_per_s']:.1f}",
                                f"{pct['p_ct_standing_percent']:.1f} %", f"{pct['p_ct_seated_percent']:.1f} %"))
            else:
                comfort.append((t.name, "data missing: the curves state no spiral_in/spiral_out", "", "", "", "",
                                ""))
    tables = []
    if rows:
        tables.append(Table("Today's limits beside the 1979 criteria (worst of the curves above; not in the verdict)",
                            ("Trainset", "Check", "Source", "Worst value", "Limit", "Result"), tuple(rows),
                            "Evaluated on the same steady-state truck solutions (the regulations apply them to "
                            "measured forces over 5-ft windows); the 213.57 static lean stands the car on a "
                            "superelevation equal to its cant deficiency on the curve."))
    if comfort:
        tables.append(Table("Comfort on curve transitions, EN 12299 P_CT (worst curve, shorter spiral)",
                            ("Trainset", "Curve", "Lateral [m/s²]", "Jerk [m/s³]", "Roll velocity [deg/s]",
                             "P_CT standing", "P_CT seated"), tuple(comfort),
                            "Quasi-static car-body motion ramping along the spiral (no dynamic overshoot or tilt "
                            "delay); EN 12299:2009 sec. 7 constants as quoted by Förstberg (2000)."))
    return tables


def _modern_ride_table(review: Review) -> list[Table]:
    """ISO 2631-1 motion sickness beside the 1979 ride criteria; EN 12299 P_DE stated as not evaluated."""
    from ipeep.ride.modern import motion_sickness_dose, vomiting_incidence_percent

    rows = []
    for t in review.trains:
        ride, run_time = t.results.get("ride"), get(t.results, "performance.summary.run_time_s")
        if not ride or run_time is None:
            continue
        awf = max(p["awf_vertical_m_per_s2"] for entry in ride["vehicles"]
                  for p in entry["typical"]["positions"].values())
        msdv = motion_sickness_dose(awf, run_time)
        rows.append((t.name, f"{awf:.4f}", hms(run_time), f"{msdv:.2f}", f"{vomiting_incidence_percent(msdv):.2f} %"))
    if not rows:
        return []
    return [Table("Motion sickness, ISO 2631-1 (Wf) at the typical speed over the whole run (worst vehicle)",
                  ("Trainset", "a_wf [m/s²] (lower bound)", "Exposure", "MSDV_z [m/s^1.5]", "May vomit (K_m = 1/3)"),
                  tuple(rows),
                  "ISO 2631-1:1997 sec. 9 and annex D. The ride model covers 0.4-100 Hz; Wf peaks at 0.1-0.4 Hz, "
                  "driven by the route's vertical alignment and curves, so a_wf is a lower bound. EN 12299's comfort "
                  "on discrete events (P_DE) needs time histories of the events, which the frequency-domain model "
                  "of appendix D does not give: not evaluated.")]


def _track_note(review: Review) -> str:
    from ipeep.ride.track import get_spectrum

    corridor = review.loaded.corridor
    name = corridor.track_quality
    stated = "track_quality" in corridor.model_fields_set
    try:
        description = get_spectrum(name).description
    except InputError:
        description = ""
    estimate = "estimate" in description.lower()
    return (f"Track spectrum '{name}' ({'stated by the corridor' if stated else 'DEFAULT: the corridor states none'}"
            f"{'; an ESTIMATE, not a measured spectrum' if estimate else ''}).")


def section_ride(review: Review, units: str) -> Section:
    rows = []
    for t in review.trains:
        ride = t.results.get("ride")
        if not ride:
            continue
        for entry in ride["vehicles"]:
            for label in ("typical", "top"):
                r = entry[label]
                positions = r["positions"].values()
                rows.append((t.name, f"{entry['vehicle']} (x{entry['count']}, {entry['seats']} seats)", label,
                             display(r["speed_m_per_s"], "speed", units),
                             f"{r['wz_vertical_worst']:.2f}", f"{r['wz_lateral_worst']:.2f}",
                             f"{max(p['awk_vertical_m_per_s2'] for p in positions):.3f}",
                             f"{max(p['awd_lateral_m_per_s2'] for p in positions):.3f}",
                             f"{min(p['t_rc_h'] for p in positions):.1f} h",
                             f"{max(p['n_mv'] for p in positions):.2f}",
                             "yes" if all(p["janeway_vertical_ok"] and p["janeway_lateral_ok"] for p in positions)
                             else "no"))
        for label in ("typical", "top"):
            summ = ride["summary"] if label == "top" else ride["summary"]["typical"]
            rows.append((t.name, "all passenger vehicles: worst / seat-weighted mean", label, "",
                         f"{summ['vertical']['worst']:.2f} / {summ['vertical']['seat_weighted']:.2f}",
                         f"{summ['lateral']['worst']:.2f} / {summ['lateral']['seat_weighted']:.2f}",
                         "", "", "", "", ""))
    track = _track_note(review)
    tables = [Table("Ride quality of every passenger vehicle type (worst of the positions over the trucks, midcar "
                    "and a seat)",
                    ("Trainset", "Vehicle", "Running", "Speed", "Wz vertical", "Wz lateral", "a_wk [m/s²]",
                     "a_wd [m/s²]", "ISO reduced-comfort time", "EN 12299 N_MV", "Within Janeway"), tuple(rows),
                    f"{track} Wz as the report computes it, 7.89 [Σ(B_i A_i)²]^0.15 over third-octave bands; the "
                    "seat-weighted mean weights each vehicle type by its seats times its number in the consist; "
                    "ISO 2631-1:1997 and EN 12299 added as modern measures.")] if rows else []
    tables += _modern_ride_table(review)
    paras = [f"Every passenger-carrying vehicle type is rated on the same track spectrum, so the comparison is fair "
             f"(sec. 2.7). {track} Speeds are the time-weighted median running speed and the top speed of the "
             "train's own run. The matrix shows the worst vehicle (named) and the seat-weighted mean; Wz within "
             f"{verdicts.RIDE.tolerance:g} of the baseline counts as similar, as in the qualitative ride criterion."]
    return Section("ride", "Passenger comfort: ride quality", "Report sec. 2.7, appendix D", tuple(paras),
                   tuple(tables), missing=_missing(review, "ride"))


def section_crash(review: Review, units: str) -> Section:
    tables = []
    for t in review.trains:
        crash = t.results.get("crashworthiness")
        if not crash:
            continue
        rows = []
        for key, checks in crash["checks"].items():
            vehicle = t.reviewed.vehicle_types[key].name if key in t.reviewed.vehicle_types else key
            rows += [(vehicle, c["title"], c["status"], c["note"]) for c in checks]
        tables.append(Table(f"{t.name}: frontal strength, {crash['weight_class']} "
                            f"(empty train {display(crash['train_empty_mass_kg'], 'mass', units)})",
                            ("Vehicle", "Requirement", "Status", "Note"), tuple(rows)))
    paras = ["Table 2-4 minimum frontal strengths by train weight class, with the data completeness of table 2-5 "
             "and the UIC/AAR buff comparison; foreign trainsets are checked as modified."]
    return Section("crashworthiness", "Crashworthiness", "Report sec. 2.10, tables 2-4 and 2-5", tuple(paras),
                   tuple(tables))


def section_qualitative(review: Review, units: str) -> Section:
    tables = []
    candidates = [t for t in review.candidates if t.results.get("qualitative")]
    if candidates:
        groups = candidates[0].results["qualitative"]["groups"]
        for group, items in groups.items():
            rows = []
            for i, item in enumerate(items):
                grades = [t.results["qualitative"]["groups"][group][i]["grade"] for t in candidates]
                rows.append((item["item"], item["title"], *grades))
            tables.append(Table(f"{group.replace('_', ' ').capitalize()} (against {review.baseline.name})",
                                ("Item", "Criterion", *(t.name for t in candidates)), tuple(rows)))
    paras = ["Qualitative criteria of sec. 2.1 rated against the baseline from the trainsets' stated data; "
             "'unknown' marks data the builders did not give, as in the report's own reviews."]
    return Section("qualitative", "Qualitative criteria", "Report sec. 2.1, 2.6", tuple(paras), tuple(tables))


def section_special_features(review: Review, units: str) -> Section:
    rows = []
    for t in review.candidates:
        for feature in get(t.results, "qualitative.special_features") or []:
            rows.append((t.name, feature["title"], feature["description"]))
    tables = (Table("Special features of the candidates", ("Trainset", "Feature", "Description"), tuple(rows)),) \
        if rows else ()
    paras = ["Technical, operational or passenger-related features of each candidate that no other criterion "
             "covers, as the trainset files state them."]
    return Section("special_features", "Special features", "Report sec. 2.1 (Special Features)", tuple(paras),
                   tables, (), () if rows else ("no candidate states special features",))


SECTIONS = (section_compatibility, section_performance, section_curve_speeds, section_cost, section_curving,
            section_ride, section_crash, section_qualitative, section_special_features, *chapter2.SECTIONS)


SKIP_DEFAULTS = frozenset({"kind", "description", "provenance", "attributes", "rating_source", "name"})
"""Fields whose default carries no assumption (text and bookkeeping)."""


def _shown(value: Any) -> str:
    if isinstance(value, Enum):
        return str(value.value)
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_shown(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_shown(v) for v in value) + "]"
    return str(value)


def _absent(value: Any) -> bool:
    """A default that means "none" (no data, nothing fitted, no offset) rather than an assumed figure."""
    return value is None or value is False or (type(value) in (int, float) and value == 0) or value in ("", [], {})


def defaults_applied(model: BaseModel, prefix: str = "") -> list[str]:
    """Every field a file left unstated whose default the models use: ``path = value`` (SI).

    Defaults that mean "none" (None: absent data, reported as data missing where a model needs it; False, zero,
    empty containers: nothing fitted) and text are not listed; sub-blocks are walked, whether stated or defaulted.

    Parameters
    ----------
    model : pydantic.BaseModel
        A validated input (trainset, corridor, study).
    prefix : str
        Dotted path of ``model`` in its file.
    """
    out = []
    for name in type(model).model_fields:
        if name in SKIP_DEFAULTS:
            continue
        value = getattr(model, name)
        path = f"{prefix}{name}"
        if isinstance(value, BaseModel):
            if name not in model.model_fields_set:
                out.append(f"{path} (whole block defaulted)")
            out += defaults_applied(value, f"{path}.")
        elif name not in model.model_fields_set and not _absent(value):
            out.append(f"{path} = {_shown(value)}")
    return out


def train_defaults(t: TrainReview) -> list[str]:
    """Defaults applied to one trainset as its file gave it, vehicles named by their names."""
    ts = t.original
    fuel = ts.propulsion.type.value != "electric"
    out = [d for d in defaults_applied(ts) if not d.startswith("vehicle_types")
           and (fuel or not d.startswith("propulsion.fuel_"))]
    for vehicle in ts.vehicle_types.values():
        out += [f"{vehicle.name}: {d}" for d in defaults_applied(vehicle)]
    return out


def assumptions(review: Review) -> tuple[str, ...]:
    """The review's assumptions: the methods' fixed choices, each verdict rule, each train's rating basis, and
    every default applied to a train, the corridor or the study because its file did not state the value."""
    study = review.loaded.study
    econ = study.economics
    lf = study.load_factor
    corridor = review.loaded.corridor
    out = [
        f"Passenger load factor {'of each trainset file' if lf is None else f'{lf:g}'} for every run.",
        "Minimum-time running within all restrictions; the whole train must clear a restriction before it "
        "accelerates.",
        "Curve speeds " + ("applied (appendix B)." if study.use_curve_speeds else "not applied: civil limits only."),
        f"Patronage elasticity {econ.elasticity:g} (sec. 2.4)"
        + ("" if econ.patronage_from_schedule else ", not used: patronage is not estimated for this corridor")
        + f"; discount rate {econ.discount_rate * 100:g} %, horizon {econ.horizon_years} years, salvage "
          f"{econ.salvage_fraction * 100:g} % (sec. 2.8).",
        "Import tariffs 5.5 % (locomotives, power cars), 11 % (self-powered cars), 18 % (hauled coaches) on "
        "foreign-built equipment" + ("." if econ.apply_tariffs else " — not applied in this study."),
        "Curving safety with a 15 psf side wind and Kalker's creep coefficients halved for contaminated rail "
        "(sec. 2.5).",
        f"Ride quality: {_track_note(review)} No cross-spectra between inputs (appendix D).",
    ]
    if econ.reporting_year is not None:
        out.append(f"Costs reported in {econ.reporting_year} dollars"
                   + (f"; other years converted with the {econ.price_index} index "
                      f"({price_index(econ.price_index).source})" if econ.price_index else "") + ".")
    warning = elasticity_warning(econ.elasticity)
    if warning:
        out.append(f"WARNING: {warning}.")
    basis = study.rating_basis.value if study.rating_basis is not None else None
    out.append(f"Rating basis of the review: {basis or 'none named by the study (all trains state the same one)'}; "
               + "; ".join(f"{t.name}: {_plan(t).label()} (traction: "
                           f"{_plan(t).propulsion_source or 'source not stated'}; braking: "
                           f"{_plan(t).braking_source or 'source not stated'})" for t in review.trains)
               + ".")
    for t in review.trains:
        plan = _plan(t)
        if basis is not None and None in (plan.propulsion, plan.braking):
            unstated = [k for k, b in (("traction", plan.propulsion), ("braking", plan.braking)) if b is None]
            out.append(f"{t.name}: its file states no rating basis for {' and '.join(unstated)}; taken as {basis}.")
        if plan.conversion is not None:
            c = plan.conversion
            out.append(f"{t.name}: converted from {c.from_basis.value} to {basis}: power x{c.power_factor:g}, "
                       f"effort x{c.effort_factor:g}, electric brake x{c.braking_factor:g} ({c.source}).")
    out.append("Verdict rules (one per measure; unknown wherever a figure is missing): "
               + "; ".join(f"{label}: {rule.explain()}" for label, rule in (
                   ("run time", verdicts.RUN_TIME), ("patronage", verdicts.PATRONAGE), ("cost", verdicts.COST),
                   ("ride", verdicts.RIDE), ("energy", verdicts.ENERGY), ("curving safety", verdicts.SAFETY_LIMIT)))
               + ".")
    for t in review.trains:
        applied = train_defaults(t)
        if applied:
            out.append(f"{t.name}, defaults applied (not stated in its file; SI): " + "; ".join(applied) + ".")
    for t in review.trains:
        out += [f"{t.name}: {text}" for text in (t.results.get("performance") or {}).get("assumptions", ())]
    for label, model in (("Corridor", corridor), ("Study", study)):
        applied = [d for d in defaults_applied(model) if not d.startswith(("stations", "curves"))]
        if applied:
            out.append(f"{label} {model.name}, defaults applied (not stated in its file; SI): "
                       + "; ".join(applied) + ".")
    out.extend(chapter2.assumptions(review))
    return tuple(out)


def _plan(t: TrainReview) -> RatingPlan:
    return t.objects["rating_plan"]


def provenance(review: Review) -> tuple[Table, ...]:
    loaded = review.loaded
    objs = {"study": (loaded.path, loaded.study), "corridor": (loaded.files["corridor"], loaded.corridor),
            "baseline": (loaded.files["baseline"], loaded.baseline)}
    for i, c in enumerate(loaded.candidates):
        objs[f"candidate {i + 1}"] = (loaded.files[f"candidates.{i}"], c)
    rows = []
    for role, (path, obj) in objs.items():
        prov = getattr(obj, "provenance", "") or getattr(obj, "description", "")
        text = "; ".join(f"{k}: {v}" for k, v in prov.items()) if isinstance(prov, dict) else str(prov)
        rows.append((role, getattr(obj, "name", ""), path.name, text or "not stated"))
    return (Table("Input files", ("Role", "Name", "File", "Provenance (estimates marked in the files)"),
                  tuple(rows)),)


def build_document(review: Review, units: str = "us", uncertainty: Any = None,
                   figures: FigurePool | None = None, started: FigureStarter | None = None) -> ReportDocument:
    """The report of a review: summary matrix, findings, a section per criterion, assumptions, provenance.

    Parameters
    ----------
    review : Review
        The result of :func:`ipeep.review.process.review_study`.
    units : {"us", "si"}
        Units of the displayed figures (the JSON data stay SI).
    uncertainty : UncertaintySummary, optional
        The review under uncertainty (:func:`ipeep.uncertainty.summary.summarize`): its figures join the matrix
        cells and its section the report (:mod:`ipeep.review.uncertainty`).
    figures : FigurePool, optional
        Worker processes to draw the figures in (bound to :data:`FIGURES_MODULE`), while the tables are built
        and the report is written; without one they are drawn here, before the tables.
    started : FigureStarter, optional
        Figures whose drawing began during the review (each train's own, as its models finished).

    Raises
    ------
    InputError
        ``review`` is not a review or ``units`` is neither ``"us"`` nor ``"si"``.
    """
    from ipeep import arguments

    arguments.instance(review, "review", Review, "a Review", "make one with ipeep.review_study(loaded)")
    if units not in ("us", "si"):
        raise InputError(f"unknown units {units!r}; expected 'us' or 'si'", field="units")
    loaded = review.loaded
    jobs = figure_jobs(review, units)
    drawn = [(job.section, Figure(job.name, job.caption, _draw(job, figures, started), job.chart)) for job in jobs]
    sections = []
    for section in SECTIONS:
        content = section(review, units)
        own = tuple(figure for where, figure in drawn if where == content.id)
        sections.append(dataclasses.replace(content, figures=own) if own else content)
    matrix = summary_matrix(review, units)
    data = review.to_dict()
    data["matrix"] = [{"issue": r.issue, "measure": r.measure, "rule": r.rule,
                       "cells": {t.name: {"text": c.text, "verdict": c.verdict, "value": c.value, "unit": c.unit}
                                 for t, c in zip(review.trains, r.cells, strict=True)}} for r in matrix]
    data["generated_by"] = f"ipeep {ipeep.__version__}"
    doc = ReportDocument(
        title=f"Train review: {loaded.study.name}",
        subtitle=f"{loaded.corridor.name} — baseline {review.baseline.name} against "
                 f"{', '.join(t.name for t in review.candidates)} (FRA IPEEP methodology, 1979; ipeep "
                 f"{ipeep.__version__})",
        columns=tuple(f"{t.name} (baseline; {_plan(t).label()})" if t is review.baseline
                      else f"{t.name} ({_plan(t).label()})" for t in review.trains),
        matrix=matrix,
        sections=tuple(sections),
        assumptions=assumptions(review),
        provenance=provenance(review),
        data=data,
        findings=findings(review, matrix),
    )
    if uncertainty is None:
        return doc
    from ipeep.review.uncertainty import with_uncertainty

    return with_uncertainty(doc, review, uncertainty, units)
