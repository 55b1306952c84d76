"""The numeric measures of the table 2-1 summary matrix, each judged by its verdict rule, the findings drawn
from the matrix, and the text formats (durations, energy, money) that the report's sections share.

This module sits beneath the report's builders (:mod:`ipeep.review.build`, :mod:`ipeep.review.chapter2`,
:mod:`ipeep.review.uncertainty`) and the uncertainty draws, which all read the measures from here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ipeep.report.document import MatrixCell, MatrixRow
from ipeep.review import verdicts
from ipeep.review.record import Review, TrainReview
from ipeep.review.verdicts import Rule
from ipeep.units import MILE_M


def get(data: Any, path: str) -> Any:
    """The value at a dotted ``path`` (``"performance.summary.run_time_s"``) of nested dicts, None where a key
    is absent."""
    for key in path.split("."):
        if not isinstance(data, dict) or key not in data:
            return None
        data = data[key]
    return data


def hms(seconds: float) -> str:
    """``"2:44:39"`` for a duration [s]."""
    total = int(round(seconds))
    return f"{total // 3600}:{total % 3600 // 60:02d}:{total % 60:02d}"


def kwh(value: float) -> str:
    """``"1,234.5"`` for an energy [kWh]; a term that rounds to zero shows as 0.0, never -0.0."""
    return f"{round(value, 1) + 0.0:,.1f}"


def sensitivity_value(parameter: str, value: float) -> str:
    """An input of the sensitivity table as a reader expects it: money, a percentage, years or a number."""
    if "usd" in parameter or parameter == "unit_price":
        return money(value)
    if parameter.endswith(("rate", "fraction", "gradient")):
        return f"{value * 100:.3g} %"
    if parameter.endswith("years"):
        return f"{value:.0f} years"
    return f"{value:.3g}"


def money(usd: float) -> str:
    """``"$12.3 M"`` from a million dollars up, ``"$12,345"`` below [USD]."""
    if abs(usd) >= 1e6:
        return f"${usd / 1e6:,.1f} M"
    return f"${usd:,.0f}"


@dataclass(frozen=True)
class Measure:
    """One numeric row of the summary matrix, judged by its :class:`~ipeep.review.verdicts.Rule`."""

    issue: str
    measure: str
    value: Callable[[TrainReview], float | None]
    text: Callable[[float, TrainReview], str]
    rule: Rule


def _energy_per_seat_mile(t: TrainReview) -> float | None:
    perf = t.results.get("performance")
    if perf is None or not perf["summary"].get("seats"):
        return None
    if t.reviewed.propulsion.type.value == "electric":
        return get(perf, "intensity.wh_per_seat_mile")
    fuel = get(perf, "energy_kwh.fuel_gallons")
    return None if fuel is None else fuel / (perf["summary"]["seats"] * perf["summary"]["distance_m"] / MILE_M)


def _energy_text(v: float, t: TrainReview) -> str:
    if t.reviewed.propulsion.type.value == "electric":
        return f"{v:,.1f} Wh/seat-mi"
    return f"{v * 1000:,.2f} gal/1000 seat-mi"


def _curving_utilisation(t: TrainReview) -> float | None:
    curves = get(t.results, "curving.curves")
    if not curves:
        return None
    return max(max(c["utilisation"] for c in curve["criteria"]) for curve in curves)


def _curving_text(v: float, t: TrainReview) -> str:
    curve = max(get(t.results, "curving.curves"), key=lambda c: max(x["utilisation"] for x in c["criteria"]))
    where = f"{curve['vehicle']}, {curve['curve_name']}"
    if v > 1.0:
        return f"{v * 100:.0f} % of the limit, {100 * (v - 1):.0f} % over ({where}): UNSAFE at the speeds run"
    return f"{v * 100:.0f} % of the limit, margin {100 * (1 - v):.0f} % ({where})"


def _ride_value(direction: str, statistic: str) -> Callable[[TrainReview], float | None]:
    return lambda t: get(t.results, f"ride.summary.{direction}.{statistic}")


def _ride_text(direction: str, statistic: str) -> Callable[[float, TrainReview], str]:
    def text(v: float, t: TrainReview) -> str:
        if statistic == "worst":
            return f"{v:.2f} ({get(t.results, f'ride.summary.{direction}.worst_vehicle')})"
        n = get(t.results, "ride.summary.vehicle_types")
        return f"{v:.2f} ({n} passenger vehicle type{'s' if n != 1 else ''})"
    return text


def measures() -> list[Measure]:
    """The numeric rows of the summary matrix, each with its one verdict rule."""
    def plain(fmt: Callable[[float], str]) -> Callable[[float, TrainReview], str]:
        return lambda v, t: fmt(v)

    rows = [
        Measure("Schedule time and patronage", "Run time (stops included)",
                lambda t: get(t.results, "performance.summary.run_time_s"), plain(hms), verdicts.RUN_TIME),
        Measure("Cost", "Life-cycle cost, net present value",
                lambda t: get(t.results, "cost.life_cycle_cost.npv_usd"), plain(money), verdicts.COST),
        Measure("Cost", "Life-cycle cost per seat-mile",
                lambda t: (None if get(t.results, "cost.life_cycle_cost.cost_usd_per_seat_m") is None
                           else get(t.results, "cost.life_cycle_cost.cost_usd_per_seat_m") * MILE_M),
                plain(lambda v: f"{v * 100:.2f} ¢"), verdicts.COST),
    ]
    for direction in ("vertical", "lateral"):
        for statistic, label in (("worst", "worst passenger vehicle"), ("seat_weighted", "seat-weighted mean")):
            rows.append(Measure("Passenger attraction", f"Ride index Wz {direction}, {label} (top speed)",
                                _ride_value(direction, statistic), _ride_text(direction, statistic),
                                verdicts.RIDE))
    rows += [
        Measure("Energy and environment", "Energy per seat-mile (electricity or fuel)",
                _energy_per_seat_mile, _energy_text, verdicts.ENERGY),
        Measure("Safety", "Curving: highest utilisation of a sec. 2.5 limit",
                _curving_utilisation, _curving_text, verdicts.SAFETY_LIMIT),
    ]
    return rows


MEASURE_UNITS = (("Run time", "s"), ("Life-cycle cost, net present value", "USD"),
                 ("Life-cycle cost per seat-mile", "USD/seat-mi"), ("Ride index", "-"), ("Curving", "-"))
"""Unit of the number behind each numeric measure of the matrix (``value`` in report.json), by the start of
the measure's name; energy per seat-mile depends on the propulsion (:func:`measure_unit`)."""


def measure_unit(m: Measure, t: TrainReview) -> str:
    """The unit of a numeric measure's value for one trainset, ``""`` if the measure has none listed."""
    if m.value is _energy_per_seat_mile:
        return "Wh/seat-mi" if t.reviewed.propulsion.type.value == "electric" else "US gal/seat-mi"
    return next((unit for start, unit in MEASURE_UNITS if m.measure.startswith(start)), "")


NOT_COMPARABLE = "not comparable with the baseline's"
"""What a cell says when its figure and the baseline's are in different units (:func:`comparable`)."""


def comparable(m: Measure, candidate: TrainReview, baseline: TrainReview) -> bool:
    """Whether a comparative measure can judge ``candidate`` against ``baseline``: both figures in one unit.

    Energy per seat-mile is in watt-hours for an electric train and in gallons for a fuel-burning one, as the
    report states it (sec. 2.3); the two are not compared (the report gives no common basis).

    Parameters
    ----------
    m : Measure
        A row of :func:`measures`.
    candidate, baseline : TrainReview
        The two trainsets.
    """
    return measure_unit(m, candidate) == measure_unit(m, baseline)


def numeric_row(m: Measure, review: Review) -> MatrixRow:
    base = review.baseline
    base_value = m.value(base)
    cells = []
    for t in review.trains:
        value = m.value(t)
        text = "no data" if value is None else m.text(value, t)
        number = (value, measure_unit(m, t))
        if m.rule.kind == "limit":
            cells.append(MatrixCell(text, verdicts.judge(value, None, m.rule).verdict, *number))
        elif t is base:
            cells.append(MatrixCell(text, "baseline" if value is not None else verdicts.UNKNOWN, *number))
        elif value is not None and base_value is not None and not comparable(m, t, base):
            cells.append(MatrixCell(f"{text} ({NOT_COMPARABLE} {measure_unit(m, base)})", verdicts.UNKNOWN,
                                    *number))
        else:
            cells.append(MatrixCell(text, verdicts.judge(value, base_value, m.rule).verdict, *number))
    return MatrixRow(m.issue, m.measure, tuple(cells), m.rule.describe())


def findings(review: Review, matrix: tuple[MatrixRow, ...]) -> tuple[str, ...]:
    """One sentence per candidate: the measures of the matrix on which it beats and trails the baseline, and the
    limits or checks it fails."""
    out = []
    for k, t in enumerate(review.trains):
        if t is review.baseline:
            continue
        better = [f"{r.measure} ({r.cells[k].text})" for r in matrix if r.cells[k].verdict == "better"]
        worse = [f"{r.measure} ({r.cells[k].text})" for r in matrix if r.cells[k].verdict == "worse"]
        failed = [f"{r.measure} ({r.cells[k].text})" for r in matrix if r.cells[k].verdict == "fail"]
        unknown = [r.cells[k] for r in matrix if r.cells[k].verdict == "unknown"]
        apart = sum(NOT_COMPARABLE in c.text for c in unknown)
        missing = len(unknown) - apart
        parts = [f"better than {review.baseline.name} on {'; '.join(better)}" if better else
                 f"better than {review.baseline.name} on no measure",
                 f"worse on {'; '.join(worse)}" if worse else "worse on none"]
        if failed:
            parts[1] += f"; fails {'; '.join(failed)}"
        reasons = ((missing, "unknown for want of data"), (apart, "not comparable with the baseline (other units)"))
        tail = "".join(f" ({n} measures {why})" for n, why in reasons if n)
        unsafe = [c["curve_name"] for c in get(t.results, "curving.curves") or [] if c["verdict"] != "safe"]
        caveat = (f" It exceeds a sec. 2.5 curving limit in {len(unsafe)} curve(s) ({', '.join(unsafe)}) at the "
                  "speeds its curve-speed rule lets it run, so its schedule time there is not a safe one."
                  if unsafe else "")
        out.append(f"{t.name}: {parts[0]}; {parts[1]}{tail}.{caveat}")
    return tuple(out)
