"""The rest of chapter 2 in the review: revenue and benefit-cost (sec. 2.1, 2.8), support items (sec. 2.1
Cost d-e, 2.8), operational safety a-i, passenger appeal and environment (sec. 2.1), operations (sec. 2.9,
table 2-2) and the analytical crash indicators (sec. 2.10).

Two review steps (:func:`step_revenue` after the cost, :func:`step_chapter2` last), their report sections
(:data:`SECTIONS`) and their rows of the table 2-1 matrix (:func:`matrix_rows`). Every figure comes from a
model function; a datum the inputs lack is shown as "data missing", naming the field.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

from ipeep.errors import InputError
from ipeep.report.document import MatrixCell, MatrixRow, Section, Table
from ipeep.review import verdicts
from ipeep.review.measures import Measure, get, money, numeric_row, sensitivity_value
from ipeep.review.record import Review, ReviewContext, TrainReview, running_speed_in
from ipeep.review.verdicts import COST, Rule
from ipeep.units import MILE_M, display

UPRATING_TOLERANCE = 0.005
"""Up-ratings within half a percentage point of the baseline's count as similar (an absolute rule: the
baseline's is usually zero, so a relative one is meaningless)."""

CASE_TEXT = {"dominates": "dominates (cheaper, no less revenue)", "dominated": "dominated (dearer, less revenue)",
             "no_revenue_change": "same revenue (patronage not estimated from schedule time)"}


# ----------------------------------------------------------------------------------------------------- steps
def _carried(cost: Any) -> float:
    """Passengers a year the fleet carries (sized for): per departure times departures."""
    return cost.fleet.passengers_per_departure * cost.fleet.departures_per_year


def step_revenue(train: TrainReview, ctx: ReviewContext) -> None:
    """Revenue, NPV of revenue less life-cycle cost, benefit-cost ratio over the baseline, and their
    sensitivity (sec. 2.1 Cost, sec. 2.8).

    Parameters
    ----------
    train : TrainReview
        The train reviewed (its cost step has run).
    ctx : ReviewContext
        The study, and the baseline's review once it is done.
    """
    from ipeep.economics.patronage import patronage_change
    from ipeep.economics.revenue import annual_revenue, cost_benefit, incremental_benefit_cost, revenue_present_value
    from ipeep.economics.sensitivity import with_revenue

    cost = train.objects.get("cost")
    if cost is None or cost.lcc is None:
        train.missing["revenue"] = "no life-cycle cost (see the cost section)"
        return
    service = ctx.corridor.service
    fare = service.average_fare
    if fare is None:
        train.missing["revenue"] = "data missing: corridor service.average_fare"
        return
    econ = ctx.loaded.study.economics
    patronage = _carried(cost)
    cb = cost_benefit(patronage, fare, cost.lcc.npv_usd, econ.discount_rate, econ.horizon_years)
    train.objects["cost_benefit"] = cb
    result: dict[str, Any] = {"cost_benefit": cb.to_dict(), "over_baseline": None, "sensitivity": None}
    base = ctx.baseline
    base_cb = None if base is None else base.objects.get("cost_benefit")
    if base_cb is not None:
        result["over_baseline"] = incremental_benefit_cost(cb, base_cb).to_dict()
    if cost.sensitivity is not None:
        p = cost.patronage

        def revenue_pv(parameter: str, value: float) -> float:
            rate, years, f, pax = econ.discount_rate, econ.horizon_years, fare, patronage
            if parameter == "discount_rate":
                rate = value
            elif parameter == "horizon_years":
                years = int(value)
            elif parameter == "average_fare":
                f = value
            elif parameter == "elasticity" and econ.patronage_from_schedule:
                pax = patronage_change(p.baseline_time_s, p.candidate_time_s, p.baseline_patronage_per_year,
                                       value).candidate_patronage_per_year
            return revenue_present_value(annual_revenue(pax, f), rate, years)

        sens = with_revenue(cost.sensitivity, revenue_pv, fare)
        train.objects["revenue_sensitivity"] = sens
        rows = [r.to_dict() for r in sens.rows]
        base_sens = None if base is None else base.objects.get("revenue_sensitivity")
        if base_sens is not None and base_cb is not None:
            from ipeep.economics.revenue import CostBenefit

            by_param = {r.parameter: r for r in base_sens.rows}
            for row, r in zip(rows, sens.rows, strict=True):
                b = by_param.get(r.parameter)
                for end in ("low", "high"):
                    c_cost = getattr(r, f"npv_{end}_usd")
                    c_rev = getattr(r, f"net_npv_{end}_usd") + c_cost
                    if b is None:
                        b_cost, b_rev = base_cb.cost_npv_usd, base_cb.revenue_pv_usd
                    else:
                        b_cost = getattr(b, f"npv_{end}_usd")
                        b_rev = getattr(b, f"net_npv_{end}_usd") + b_cost
                    inc = incremental_benefit_cost(
                        CostBenefit(0, 0, 0, c_rev, c_cost, c_rev - c_cost, None),
                        CostBenefit(0, 0, 0, b_rev, b_cost, b_rev - b_cost, None))
                    row[f"bcr_{end}"] = inc.ratio
                    row[f"bcr_{end}_case"] = inc.case
        result["sensitivity"] = {"base_net_npv_usd": cb.net_npv_usd, "rows": rows}
    train.results["revenue"] = result


def step_chapter2(train: TrainReview, ctx: ReviewContext) -> None:
    """Operational safety a-i, passenger appeal, environment, operations and crash indicators of one train.

    Parameters
    ----------
    train : TrainReview
        The train reviewed (its performance run is done).
    ctx : ReviewContext
        The study, and the baseline's review once it is done.
    """
    from ipeep.criteria.appeal import appeal_ratings
    from ipeep.criteria.common import Check, Status
    from ipeep.criteria.crashworthiness import crash_indicators
    from ipeep.criteria.environment import check_exterior_noise, stated_noise_dba, train_emissions
    from ipeep.criteria.operations import (
        braking_curve,
        check_block,
        check_brake_energy,
        propulsion_uprating,
        steepest_down_grade,
    )
    from ipeep.criteria.safety import assess_operational_safety
    from ipeep.tpc.capability import capability
    from ipeep.tpc.profile import elevation_profile

    corridor, study = ctx.corridor, ctx.loaded.study
    trainset = train.reviewed
    run = train.objects["run"]
    load_factor = run.summary["load_factor"]
    train.results["operational_safety"] = assess_operational_safety(trainset, corridor).to_dict()
    base = ctx.baseline or train
    train.results["appeal"] = [r.to_dict() for r in appeal_ratings(trainset, base.reviewed)]

    perf = train.results["performance"]["energy_kwh"]
    cost = train.objects.get("cost")
    trips = miles = None
    if cost is not None:
        trips = cost.fleet.departures_per_year * cost.fleet.units_per_train
        trip_length = corridor.service.average_trip_length or corridor.route_length_m
        miles = _carried(cost) * trip_length / MILE_M
    emissions = train_emissions(trainset.propulsion.type.value, fuel_gallons=perf.get("fuel_gallons", 0.0),
                                supply_kwh=perf.get("net_input", 0.0), generation=corridor.generation,
                                trips_per_year=trips, passenger_miles_per_year=miles)
    limit = corridor.noise_limit
    noise = check_exterior_noise(stated_noise_dba(trainset.attributes), None if limit is None else limit.level_dba,
                                 "" if limit is None else limit.source)
    train.results["environment"] = {"emissions": emissions.to_dict(), "noise": noise.to_dict()}

    cap = capability(trainset, load_factor)
    profile = elevation_profile(corridor)
    blocks = []
    for i, sig in enumerate(corridor.signalling):
        speed = running_speed_in(run, sig.start, sig.end)
        grade = steepest_down_grade(profile.xs, profile.ys, sig.start, sig.end)
        try:
            check = check_block(braking_curve(cap, speed, grade), sig.block_length, sig.aspects, f"signalling.{i}")
        except InputError as exc:
            check = Check("block", f"Signal blocks: signalling.{i}", Status.FAIL, exc.problems[0].message,
                          {"braking_distance_m": None, "speed_m_per_s": speed, "grade": grade})
        blocks.append({**check.to_dict(), "system": sig.system, "track_circuit": sig.track_circuit,
                       "start_m": sig.start, "end_m": sig.end})
    top = braking_curve(cap, run.summary["top_speed_m_per_s"])
    energy = check_brake_energy(top, trainset.braking.friction_energy_capacity)
    uprating = propulsion_uprating(train.original, trainset, load_factor)
    train.results["operations"] = {"blocks": blocks, "brake_energy": energy.to_dict(),
                                   "uprating": uprating.to_dict(),
                                   "modified": bool(train.results.get("modifications"))}
    train.results["crash_indicators"] = crash_indicators(trainset, study.collision_speed, load_factor).to_dict()


# --------------------------------------------------------------------------------------------------- matrix
def _status_counts(statuses: list[str]) -> str:
    return ", ".join(f"{statuses.count(s)} {s}" for s in ("pass", "fail", "unknown") if statuses.count(s))


BCR_RULE = ("pass when the extra revenue pays for the extra cost (B/C over the baseline at least 1), or a cheaper "
            "candidate loses less revenue than it saves; unknown where the revenue is the same")


def _bcr_cell(t: TrainReview) -> MatrixCell:

    over = get(t.results, "revenue.over_baseline")
    if over is None:
        return MatrixCell("no data", verdicts.UNKNOWN)
    case, ratio = over["case"], over["ratio"]
    if case == "ratio":
        return MatrixCell(f"{ratio:.2f}", verdicts.PASS if ratio >= 1.0 else verdicts.FAIL)
    if case == "saving":
        return MatrixCell(f"{ratio:.2f} revenue lost per $ saved", verdicts.PASS if ratio < 1.0 else verdicts.FAIL)
    word = {"dominates": verdicts.PASS, "dominated": verdicts.FAIL}.get(case, verdicts.UNKNOWN)
    return MatrixCell(CASE_TEXT[case], word)


def _min_strength(t: TrainReview) -> float | None:
    ratios = get(t.results, "crash_indicators.strength_to_weight") or {}
    values = [v for v in ratios.values() if v is not None]
    return min(values) if values and len(values) == len(ratios) else None


def _blocks_status(t: TrainReview) -> str | None:
    from ipeep.criteria.common import Status, worst

    blocks = get(t.results, "operations.blocks")
    return worst([Status(b["status"]) for b in blocks]).value if blocks else None


def rules(review: Review) -> dict[str, Any]:
    """The verdict rule of each numeric row of this module (:class:`ipeep.review.verdicts.Rule`).

    Parameters
    ----------
    review : Review
        The review (the net-NPV band is 5 % of the baseline's life-cycle cost, the resolution of the cost).
    """
    cost = get(review.baseline.results, "revenue.cost_benefit.cost_npv_usd")
    return {
        "net_npv": Rule("absolute", COST.tolerance * cost if cost else 0.0, False,
                        "5 % of the baseline's life-cycle cost: the resolution of the cost estimates (see the "
                        "cost rule)"),
        "emissions": Rule("relative", 0.05, True,
                          "emission factors are fleet averages (EPA, 40 CFR 98, AP-42) good to a few percent"),
        "collision_energy": Rule("relative", 0.02, True, "train masses are stated to about 1-2 %"),
        "strength": Rule("relative", 0.05, False,
                         "buff strengths are design minimums or test results quoted to a few percent"),
        "uprating": Rule("absolute", UPRATING_TOLERANCE, True,
                         "half a percentage point of rating: the modification masses are estimates"),
    }


def _describe(key: str, rule: Any) -> str:
    """A rule in words, with its band in the row's own unit (money, percentage points)."""
    if key == "net_npv":
        return f"similar within ±{money(rule.tolerance)} of the baseline (5 % of its life-cycle cost)"
    if key == "uprating":
        return f"similar within ±{rule.tolerance * 100:g} percentage points of the baseline"
    return rule.describe()


def matrix_rows(review: Review, units: str) -> list[MatrixRow]:
    """The table 2-1 matrix rows of the criteria of this module, each with its verdict rule.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """

    base = review.baseline
    rule = rules(review)
    rows = []

    def status(issue: str, measure: str, get: Callable[[TrainReview], str | None],
               text: Callable[[TrainReview], str]) -> None:
        cells = [MatrixCell(text(t) if get(t) else "no data", verdicts.judge(get(t), None, verdicts.STATUS).verdict)
                 for t in review.trains]
        rows.append(MatrixRow(issue, measure, tuple(cells), verdicts.STATUS.describe()))

    def plain(fmt: Callable[[float], str]) -> Callable[[float, TrainReview], str]:
        return lambda v, t: fmt(v)

    net = numeric_row(Measure("Cost", "Revenue less life-cycle cost, net present value",
                               lambda t: get(t.results, "revenue.cost_benefit.net_npv_usd"), plain(money),
                               rule["net_npv"]), review)
    rows.append(dataclasses.replace(net, rule=_describe("net_npv", rule["net_npv"])))
    rows.append(MatrixRow("Cost", "Benefit-cost ratio over the baseline (extra revenue / extra cost)", tuple(
        MatrixCell("reference", "baseline") if t is base else _bcr_cell(t) for t in review.trains), BCR_RULE))

    def appeal_cell(t: TrainReview) -> MatrixCell:
        items = t.results.get("appeal") or []
        better = sum(r["grade"] == "better" for r in items)
        worse = sum(r["grade"] == "worse" for r in items)
        unknown = sum(r["grade"] == "unknown" for r in items)
        if t is base:
            return MatrixCell("reference", "baseline")
        v = verdicts.UNKNOWN if better == worse == 0 else (verdicts.BETTER if better > worse else
                                                           verdicts.WORSE if worse > better else verdicts.SIMILAR)
        return MatrixCell(f"{better} better, {worse} worse, {unknown} unknown", v)

    rows.append(MatrixRow("Passenger attraction", "Enclosed space and ease of movement (sec. 2.1)",
                          tuple(appeal_cell(t) for t in review.trains),
                          "more items better than worse, or the reverse; unknown items not counted"))
    rows.append(numeric_row(Measure(
        "Energy and environment", "CO2 per passenger-mile (direct: engine or power station)",
        lambda t: get(t.results, "environment.emissions.co2_kg_per_passenger_mile"),
        plain(lambda v: f"{v * 1000:,.0f} g/passenger-mi"), rule["emissions"]), review))
    status("Energy and environment", "Exterior noise against the corridor's limit",
           lambda t: get(t.results, "environment.noise.status"),
           lambda t: get(t.results, "environment.noise.note"))
    status("Safety", "Operational safety a-i (sec. 2.1)", lambda t: get(t.results, "operational_safety.status"),
           lambda t: _status_counts([i["status"] for i in get(t.results, "operational_safety.items").values()]))
    speed = review.loaded.study.collision_speed
    rows.append(numeric_row(Measure(
        "Safety", "Collision kinetic energy" + (f" at {display(speed, 'speed', units, 0)}" if speed else ""),
        lambda t: get(t.results, "crash_indicators.kinetic_energy_j"), plain(lambda v: f"{v / 1e6:,.1f} MJ"),
        rule["collision_energy"]), review))
    rows.append(numeric_row(Measure("Safety", "Longitudinal strength-to-weight ratio (weakest vehicle)",
                                     _min_strength, plain(lambda v: f"{v:.2f} g"), rule["strength"]), review))
    status("Operational impact", "Signal blocks against the braking distance (table 2-2)", _blocks_status,
           lambda t: _status_counts([b["status"] for b in get(t.results, "operations.blocks")]))
    status("Operational impact", "Friction brake energy for a signal stop (sec. 2.9)",
           lambda t: get(t.results, "operations.brake_energy.status"),
           lambda t: get(t.results, "operations.brake_energy.status"))
    uprating = numeric_row(Measure(
        "Operational impact", "Propulsion up-rating that would offset the modification (sec. 2.9)",
        lambda t: get(t.results, "operations.uprating.uprating_fraction"),
        plain(lambda v: f"{round(v * 100, 1) + 0.0:+.1f} %"), rule["uprating"]), review)
    rows.append(dataclasses.replace(uprating, rule=_describe("uprating", rule["uprating"])))
    return rows


def assumptions(review: Review) -> tuple[str, ...]:
    """The assumptions of this module's criteria, listed with the report's.

    Parameters
    ----------
    review : Review
        The review.
    """
    study, corridor = review.loaded.study, review.loaded.corridor
    out = ["Chapter 2 verdict rules: " + "; ".join(f"{k.replace('_', ' ')}: {_describe(k, r)}: {r.reason}"
                                                  for k, r in rules(review).items())
           + f"; benefit-cost over the baseline: {BCR_RULE}."]
    out.append("Operational safety a and b: the report states no figure; the rollover condition of 49 CFR 238.215 "
               "(the car on its side or roof carries its own weight) is applied.")
    if any(s.aspects is None for s in corridor.signalling):
        out.append("Signalling sections without a stated number of aspects: a train must stop within one block.")
    out.append("Signal-stop braking distances: the performance calculator's service braking curve, from the highest "
               "speed run in each section on its steepest down grade; brake energy on level track from the top "
               "speed run.")
    out.append("Revenue: the corridor's average fare is taken in the reporting year's dollars, like the trainsets' "
               "support equipment costs; the study's metric tooling cost is converted with its other prices.")
    out.append("Emissions are direct (engine or power station), per passenger-mile over the patronage the fleet "
               "carries; electric NOx is not estimated.")
    if study.collision_speed is None:
        out.append("No collision speed stated (study collision_speed): no collision kinetic energy.")
    return tuple(out)


# ------------------------------------------------------------------------------------------------- sections
def _missing(review: Review, key: str) -> tuple[str, ...]:
    return tuple(f"{t.name}: {t.missing[key]}" for t in review.trains if key in t.missing)


def _ratio_text(over: dict[str, Any] | None) -> str:
    if over is None:
        return "reference"
    if over["ratio"] is not None:
        return f"{over['ratio']:.2f}" + (" (revenue lost per $ saved)" if over["case"] == "saving" else "")
    return CASE_TEXT[over["case"]]


def section_revenue(review: Review, units: str) -> Section:
    """Revenue, net present value and benefit-cost ratios, with their sensitivity.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    rows, tables = [], []
    for t in review.trains:
        r = t.results.get("revenue")
        if not r:
            continue
        cb = r["cost_benefit"]
        over = r["over_baseline"]
        rows.append((t.name, f"{cb['patronage_per_year']:,.0f}", f"${cb['average_fare_usd']:,.2f}",
                     money(cb["annual_revenue_usd"]), money(cb["revenue_pv_usd"]), money(cb["cost_npv_usd"]),
                     money(cb["net_npv_usd"]),
                     "no data" if cb["benefit_cost_ratio"] is None else f"{cb['benefit_cost_ratio']:.2f}",
                     "reference" if t is review.baseline else _ratio_text(over)))
    if rows:
        tables.append(Table("Revenue against life-cycle cost",
                            ("Trainset", "Patronage/year", "Average fare", "Revenue/year", "PV of revenue",
                             "NPV of cost", "Revenue less cost (NPV)", "B/C (own)", "B/C over baseline"),
                            tuple(rows),
                            "B/C over baseline: the candidate's extra revenue over its extra life-cycle cost, "
                            "both present values; above 1 the extra revenue pays for the extra cost."))
    for t in review.candidates:
        sens = get(t.results, "revenue.sensitivity.rows")
        if not sens:
            continue

        def bcr(r: dict[str, Any], end: str) -> str:
            ratio = r.get(f"bcr_{end}")
            case = r.get(f"bcr_{end}_case")
            if case is None:
                return "no data"
            return f"{ratio:.2f}" if ratio is not None else case.replace("_", " ")

        tables.append(Table(f"{t.name}: sensitivity of revenue less cost and of the benefit-cost ratio",
                            ("Input", "Low", "High", "Net NPV low", "Net NPV high", "B/C low", "B/C high"),
                            tuple((r["label"], _sens_value(r["parameter"], r["low_value"]),
                                   _sens_value(r["parameter"], r["high_value"]),
                                   money(r["net_npv_low_usd"]), money(r["net_npv_high_usd"]),
                                   bcr(r, "low"), bcr(r, "high")) for r in sens),
                            "Each input at its low and high value for this train and the baseline alike (the "
                            "others at base); B/C is over the baseline at the same input."))
    econ = review.loaded.study.economics
    paras = [f"Revenue is the patronage carried times the corridor's average fare, a uniform annual series "
             f"discounted over {econ.horizon_years} years at {econ.discount_rate * 100:g} % like the cost (sec. "
             "2.8). The net present value is revenue less life-cycle cost; the benefit-cost ratio over the "
             "baseline is incremental (sec. 2.1, Cost: 'a favorable cost-benefit ratio')."]
    if not econ.patronage_from_schedule:
        paras.append("Patronage is the corridor's as given for every train (sec. 2.1: no patronage estimate), so "
                     "the revenue is the same and no benefit-cost ratio over the baseline can be formed.")
    return Section("revenue", "Revenue and benefit-cost", "Report sec. 2.1 (Cost), sec. 2.8", tuple(paras),
                   tuple(tables), (), _missing(review, "revenue"))


def _sens_value(parameter: str, value: float) -> str:
    if parameter == "average_fare":
        return f"${value:,.2f}"
    return sensitivity_value(parameter, value)


def section_support(review: Review, units: str) -> Section:
    """Support equipment, metric tooling and transition, spares lead time.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    rows, missing = [], []
    for t in review.trains:
        s = get(t.results, "cost.support")
        if not s:
            continue
        rows.append((t.name, money(s["support_equipment_usd"]), money(s["metric_tooling_usd"]),
                     f"{money(s['transition_maintenance_usd_per_year'])}/year for {s['transition_years']} years",
                     f"{s['spares_factor']:.2f} ({s['spares_basis']})"))
        if s["missing"]:
            missing.append(f"{t.name}: data missing: " + ", ".join(s["missing"]))
    econ = review.loaded.study.economics
    lead = econ.reference_spares_lead_time
    paras = ["Capital items d-e of sec. 2.1 (support equipment) and the metric tooling of sec. 2.8 are spent in "
             "year 0; a metric train's maintenance carries the transition premium for the transition years; the "
             "initial spares of imported equipment scale with the parts' lead time over that of domestic parts "
             "(stock = demand x lead time, Little's law). All enter the life-cycle cost above.",
             f"Study settings: metric tooling {money(econ.metric_tooling_cost)}, transition premium "
             f"{econ.metric_transition_premium * 100:g} % of year-1 maintenance for {econ.metric_transition_years} "
             "years, domestic lead time " + ("not stated" if lead is None else f"{lead / 86400:.0f} days") + "."]
    tables = (Table("Capital and maintenance support items",
                    ("Trainset", "Support equipment", "Metric tooling", "Transition maintenance",
                     "Spares factor"), tuple(rows)),) if rows else ()
    return Section("support", "Capital and maintenance support items", "Report sec. 2.1 (Cost d-e), sec. 2.8",
                   tuple(paras), tables, (), tuple(missing))


def section_safety(review: Review, units: str) -> Section:
    """Operational safety a-i, per train, with the vehicle-level findings that are not a pass.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    from ipeep.criteria.safety import ITEMS

    trains = [t for t in review.trains if t.results.get("operational_safety")]
    rows = tuple((item, title, requirement,
                  *(get(t.results, f"operational_safety.items.{item}.status") or "n/a" for t in trains))
                 for item, (title, requirement) in ITEMS.items())
    tables = [Table("Operational safety a-i: worst vehicle of each train",
                    ("Item", "Area", "Requirement", *(t.name for t in trains)), rows)] if trains else []
    for t in trains:
        detail = tuple((vehicle, c["item"], c["title"], c["status"], c["note"])
                       for vehicle, checks in t.results["operational_safety"]["checks"].items()
                       for c in checks if c["status"] != "pass")
        if detail:
            tables.append(Table(f"{t.name}: items not passed, by vehicle", ("Vehicle", "Item", "Area", "Status",
                                                                           "Note"), detail))
    paras = ["The areas Amtrak specifies (sec. 2.1, Operational Safety a-i), each rated pass, fail or unknown per "
             "vehicle type against the report's requirement. Items a and b state no figure in the report; ipeep "
             "takes today's rollover condition of 49 CFR 238.215 (the car on its side or roof carries its weight). "
             "Item e3 applies to vehicles with seats, item h to vehicles coupled to others."]
    return Section("operational_safety", "Operational safety", "Report sec. 2.1 (Operational Safety a-i)",
                   tuple(paras), tuple(tables))


def section_appeal(review: Review, units: str) -> Section:
    """The appeal items beyond a-e, each candidate against the baseline.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    cands = [t for t in review.candidates if t.results.get("appeal")]
    rows = []
    if cands:
        for i, item in enumerate(cands[0].results["appeal"]):
            cells = []
            for t in cands:
                r = t.results["appeal"][i]
                value = "" if r["candidate"] is None else f" ({r['candidate']:.3g} {r['unit']})".replace(" )", ")")
                cells.append(f"{r['grade']}{value}" + (f"; {r['note']}" if r["note"] else ""))
            base = cands[0].results["appeal"][i]
            rows.append((item["title"], "data missing" if base["baseline"] is None else
                         f"{base['baseline']:.3g} {base['unit']}".strip(), *cells))
    tables = (Table(f"Enclosed space and ease of movement (against {review.baseline.name})",
                    ("Item", review.baseline.name, *(t.name for t in cands)), tuple(rows),
                    "Each train's least generous passenger car; level floors: 1 yes, 0 no."),) if rows else ()
    paras = ["Sec. 2.1: the appeal of the enclosed space (tunnel versus theatre: the saloon's cross-section) and "
             "the ease of movement between coaches (gangway width, level floors) and at doors (door width); "
             "movement in the aisles is the aisle width of the qualitative criteria (appeal a)."]
    return Section("appeal", "Passenger appeal: enclosed space and movement", "Report sec. 2.1 (Passenger Appeal)",
                   tuple(paras), tables)


def section_environment(review: Review, units: str) -> Section:
    """Emissions per passenger-mile and exterior noise against the corridor's limit.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    from ipeep.criteria.environment import CO2_KG_PER_GALLON_DIESEL, NOX_KG_PER_GALLON

    rows, missing = [], []

    def kg(v: float | None, scale: float = 1.0, fmt: str = ",.0f") -> str:
        return "data missing" if v is None else f"{v * scale:{fmt}}"

    for t in review.trains:
        env = t.results.get("environment")
        if not env:
            continue
        e, n = env["emissions"], env["noise"]
        rows.append((t.name, e["basis"], kg(e["co2_kg_per_trip"]), kg(e["nox_kg_per_trip"], 1.0, ",.1f"),
                     kg(e["co2_kg_per_passenger_mile"], 1000.0), kg(e["nox_kg_per_passenger_mile"], 1000.0, ",.2f"),
                     n["status"], n["note"]))
        missing += [f"{t.name}: {m}" for m in e["missing"]]
    corridor = review.loaded.corridor
    gen = corridor.generation
    paras = ["Direct emissions (sec. 2.1, Environmental Pollution): a fuel-burning train's from the fuel of its "
             f"run (CO2 {CO2_KG_PER_GALLON_DIESEL:.2f} kg/gal, 40 CFR 98 table C-1; NOx "
             f"{NOX_KG_PER_GALLON['diesel'] * 1000:.0f} g/gal diesel, EPA-420-F-09-025, "
             f"{NOX_KG_PER_GALLON['gas_turbine'] * 1000:.0f} g/gal gas turbine, AP-42 table 3.1-1); an electric "
             "train's at the power stations from its supply energy and the corridor's generation mix. Per "
             "passenger-mile: a year's trips over a year's passenger-miles (patronage x average trip length).",
             "Generation mix: " + ("not stated (data missing: corridor generation)" if gen is None else
                                   ", ".join(f"{k} {v * 100:.1f} %" for k, v in gen.mix.items())
                                   + f" ({gen.source})") + ". Noise limit: "
             + ("not stated (data missing: corridor noise_limit)" if corridor.noise_limit is None else
                f"{corridor.noise_limit.level_dba:g} dBA at 100 ft ({corridor.noise_limit.source})") + "."]
    tables = (Table("Emissions and exterior noise",
                    ("Trainset", "Basis", "CO2/trip [kg]", "NOx/trip [kg]", "CO2 [g/passenger-mi]",
                     "NOx [g/passenger-mi]", "Noise", "Noise note"), tuple(rows)),) if rows else ()
    return Section("environment", "Environment: emissions and exterior noise",
                   "Report sec. 2.1 (Environmental Pollution)", tuple(paras), tables, (), tuple(dict.fromkeys(missing)))


def section_operations(review: Review, units: str) -> Section:
    """Signal blocks against braking distances, brake energy, propulsion up-rating.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    block_rows, energy_rows, uprate_rows = [], [], []
    for t in review.trains:
        ops = t.results.get("operations")
        if not ops:
            continue
        for b in ops["blocks"]:
            f = b["figures"]
            block_rows.append((t.name, b["system"], display(b["start_m"], "distance", units) + " - "
                               + display(b["end_m"], "distance", units),
                               display(f["speed_m_per_s"], "speed", units), f"{f['grade'] * 100:.2f} %",
                               "cannot stop" if f["braking_distance_m"] is None else
                               display(f["braking_distance_m"], "length", units, 0),
                               "data missing" if "block_length_m" not in f else
                               display(f["available_m"], "length", units, 0), b["track_circuit"] or "not stated",
                               b["status"]))
        e = ops["brake_energy"]
        fe = e["figures"]
        energy_rows.append((t.name, display(fe["speed_m_per_s"], "speed", units),
                            f"{fe['kinetic_energy_j'] / 1e6:,.0f} MJ", f"{fe['electric_energy_j'] / 1e6:,.0f} MJ",
                            f"{fe['friction_energy_j'] / 1e6:,.0f} MJ",
                            "data missing" if "capacity_j" not in fe else f"{fe['capacity_j'] / 1e6:,.0f} MJ",
                            e["status"]))
        u = ops["uprating"]
        uprate_rows.append((t.name, display(u["original_mass_kg"], "mass", units),
                            display(u["modified_mass_kg"], "mass", units),
                            f"{u['power_to_mass_original_w_per_kg']:.1f} → {u['power_to_mass_modified_w_per_kg']:.1f}",
                            display(u["required_power_w"], "power", units, 0),
                            f"{round(u['uprating_fraction'] * 100, 1) + 0.0:+.1f} %"))
    tables = []
    if block_rows:
        tables.append(Table("Signal blocks against each train's braking distance",
                            ("Trainset", "Signalling", "Section", "Top speed run", "Steepest down grade",
                             "Braking distance", "Warning distance", "Track circuits", "Status"),
                            tuple(block_rows),
                            "Braking distance: the performance calculator's service braking curve from the highest "
                            "speed run in the section; warning distance: (aspects - 2) blocks, one block where the "
                            "aspects are not stated. A fail is a train that overruns a block."))
    if energy_rows:
        tables.append(Table("Brake energy of a stop from the top speed run (level track)",
                            ("Trainset", "Speed", "Kinetic energy", "Electric brake", "Friction brakes",
                             "Friction capacity", "Status"), tuple(energy_rows)))
    if uprate_rows:
        tables.append(Table("Propulsion up-rating alternative to the modification's weight (sec. 2.9)",
                            ("Trainset", "Mass as built", "Mass as modified", "Power per mass [W/kg]",
                             "Power for the original power per mass", "Up-rating"), tuple(uprate_rows),
                            "Sec. 2.9: either accept the performance lost to the added weight (the schedule of "
                            "this review) or up-rate the propulsion by this much."))
    no_blocks = () if review.loaded.corridor.signalling else (
        "data missing: the corridor lists no signalling sections (signalling, block_length)",)
    paras = ["Table 2-2 asks for block lengths and track circuit characteristics; sec. 2.9 for the brake capacity "
             "needed for the signal stop distance and the propulsion up-rating that weight increases call for."]
    return Section("operations", "Operations: signals, brakes and propulsion", "Report sec. 2.9, table 2-2",
                   tuple(paras), tuple(tables), (), no_blocks)


def section_crash_indicators(review: Review, units: str) -> Section:
    """Collision kinetic energy, energy absorbed and strength-to-weight ratio.

    Parameters
    ----------
    review : Review
        The review.
    units : {"us", "si"}
        Display units.
    """
    rows, missing = [], []
    for t in review.trains:
        c = t.results.get("crash_indicators")
        if not c:
            continue
        ratios = ", ".join(f"{k} {'data missing' if v is None else f'{v:.2f} g'}"
                           + (" (UIC est.)" if c["strength_estimated"].get(k) else "")
                           for k, v in c["strength_to_weight"].items())
        rows.append((t.name, display(c["mass_kg"], "mass", units),
                     "data missing" if c["kinetic_energy_j"] is None else f"{c['kinetic_energy_j'] / 1e6:,.1f} MJ",
                     "data missing" if c["energy_absorbed_j"] is None else f"{c['energy_absorbed_j'] / 1e6:,.2f} MJ",
                     "n/a" if c["absorbed_fraction"] is None else f"{c['absorbed_fraction'] * 100:.1f} %", ratios))
        missing += [f"{t.name}: {m}" for m in c["missing"]]
    speed = review.loaded.study.collision_speed
    paras = ["Sec. 2.10's analytical indicators beside the table 2-4 checks: the kinetic energy of the stated "
             "collision against a rigid wayside obstacle, E = m v²/2 ("
             + ("collision speed not stated: data missing, study collision_speed" if speed is None else
                f"at {display(speed, 'speed', units)}") + "), the energy the lead vehicle's front structure absorbs "
             "by crushing, and each vehicle type's buff strength in units of its weight."]
    tables = (Table("Analytical crash indicators", ("Trainset", "Train mass", "Collision energy", "Energy absorbed",
                                                    "Absorbed share", "Strength-to-weight (buff / weight)"),
                    tuple(rows)),) if rows else ()
    return Section("crash_indicators", "Crashworthiness: analytical indicators", "Report sec. 2.10", tuple(paras),
                   tables, (), tuple(missing))


SECTIONS = (section_revenue, section_support, section_safety, section_appeal, section_environment,
            section_operations, section_crash_indicators)
"""The report sections of this module, in the order of sec. 2.1 and 2.8-2.10."""
