"""The review process of figure 2-1, run for the baseline and every candidate of a study.

For each trainset, in the order of the figure: corridor/train compatibility (sec. 2.2 a-j) ->
modifications for North American operation (sec. 2.9) -> curve speed restrictions (appendix B) ->
train performance (sec. 2.3: schedule time, energy, station to station) -> patronage (sec. 2.4) ->
fleet and life-cycle cost (sec. 2.8) -> curving safety on the corridor's critical curves at the speeds
actually run (sec. 2.5) -> ride quality on the corridor's track at its running speeds (sec. 2.7) ->
crashworthiness (sec. 2.10) -> qualitative criteria (sec. 2.1, 2.6).

Every figure comes from a model run. Where a criterion lacks data (no suspension block, no cost data), the
step records what is missing instead of a number, as the report itself did (sec. 2 introduction).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ipeep.arguments import trainset_fields
from ipeep.errors import InputError, Problem
from ipeep.io.study import LoadedStudy
from ipeep.model import Corridor, RatingBasis, Trainset, Vehicle
from ipeep.model.study import RatingConversion
from ipeep.review.chapter2 import step_chapter2, step_revenue
from ipeep.review.record import Review, ReviewContext, TrainReview, running_speed_in
from ipeep.units import display

CRITICAL_CURVES = 5
"""How many curves (highest unbalance actually run) get the full curving-safety analysis."""


def passenger_vehicle(trainset: Trainset) -> Vehicle | None:
    """The vehicle whose comfort and curving represent the train: the first passenger-carrying one with a
    suspension block (or, failing that, any vehicle with one)."""
    with_suspension = [v for v in trainset.vehicles if v.suspension is not None]
    seated = [v for v in with_suspension if v.seats > 0]
    return (seated or with_suspension or [None])[0]


def passenger_vehicle_types(trainset: Trainset) -> list[tuple[str, Vehicle, int]]:
    """Every passenger-carrying vehicle type of the consist: (type key, vehicle, number in the consist)."""
    counts: dict[str, int] = {}
    for entry in trainset.consist:
        counts[entry.type] = counts.get(entry.type, 0) + entry.count
    return [(k, trainset.vehicle_types[k], n) for k, n in counts.items() if trainset.vehicle_types[k].seats > 0]


@dataclass(frozen=True)
class RatingPlan:
    """The rating basis of one trainset's traction and braking data, and the conversion applied, if any."""

    propulsion: str | None
    braking: str | None
    propulsion_source: str
    braking_source: str
    conversion: RatingConversion | None = None
    study_basis: str | None = None

    def label(self) -> str:
        """Short text for the matrix header: ``continuous``, or ``one-hour -> continuous x0.90``."""
        def word(b: str | None) -> str:
            return "basis not stated" if b is None else b.replace("_", "-")
        basis = word(self.propulsion) if self.propulsion == self.braking else (
            f"traction {word(self.propulsion)}, braking {word(self.braking)}")
        if self.conversion is not None:
            basis += f" -> {word(self.study_basis)} (x{self.conversion.power_factor:g} power)"
        return basis

    def to_dict(self) -> dict[str, Any]:
        return {"propulsion": self.propulsion, "braking": self.braking,
                "propulsion_source": self.propulsion_source, "braking_source": self.braking_source,
                "study_basis": self.study_basis,
                "conversion": None if self.conversion is None else self.conversion.model_dump(mode="json")}


def rating_plans(loaded: LoadedStudy, trainsets: list[tuple[str, Trainset]]) -> dict[str, RatingPlan]:
    """Check that the trains of a review are rated on one basis, or convert by the study's stated rule.

    With a study basis, a train stated on another basis is converted by the study's ``rating_conversions``
    entry for that basis, or refused; a train that states no basis is taken on the study's (listed in the
    assumptions). Without a study basis, trains stating different bases are refused.

    Parameters
    ----------
    loaded : LoadedStudy
        The study.
    trainsets : list of (file key, Trainset)
        The trains reviewed, with their key in ``loaded.files`` (``baseline``, ``candidates.0`` ...).

    Returns
    -------
    dict of str to RatingPlan
        By trainset name.

    Raises
    ------
    InputError
        Mixed bases without a conversion rule; the message names the file and field.
    """
    study = loaded.study
    wanted = study.rating_basis.value if study.rating_basis is not None else None
    rules = {c.from_basis.value: c for c in study.rating_conversions}
    problems: list[Problem] = []
    plans: dict[str, RatingPlan] = {}
    for key, t in trainsets:
        prop = t.propulsion.rating_basis.value if t.propulsion.rating_basis is not None else None
        brake = t.braking.rating_basis.value if t.braking.rating_basis is not None else None
        conversion = None
        if wanted is not None:
            for where, basis in (("propulsion.rating_basis", prop), ("braking.rating_basis", brake)):
                if basis is None or basis == wanted:
                    continue
                if basis in rules:
                    conversion = rules[basis]
                else:
                    problems.append(Problem(
                        f"{t.name} is rated on the {basis} basis but the study reviews on the {wanted} basis; give "
                        f"the study a rating_conversions entry from {basis} (with its source) or a trainset file "
                        f"on the {wanted} basis", where, str(loaded.files.get(key, ""))))
        plans[t.name] = RatingPlan(prop, brake, t.propulsion.rating_source, t.braking.rating_source, conversion,
                                   wanted)
    if wanted is None:
        stated = {}
        for _, t in trainsets:
            for basis in (plans[t.name].propulsion, plans[t.name].braking):
                if basis is not None:
                    stated.setdefault(basis, []).append(t.name)
        if len(stated) > 1:
            listing = "; ".join(f"{b}: {', '.join(sorted(set(names)))}" for b, names in sorted(stated.items()))
            problems.append(Problem(f"the trains are rated on different bases ({listing}); name the basis the study "
                                    "reviews on with rating_basis, with rating_conversions for the others",
                                    "rating_basis", str(loaded.path)))
    if problems:
        raise InputError(problems)
    return plans


def check_price_years(loaded: LoadedStudy, trainsets: list[tuple[str, Trainset]]) -> None:
    """Refuse, before any model runs, a study whose cost inputs mix price years without an index.

    Parameters
    ----------
    loaded : LoadedStudy
        The study.
    trainsets : list of (file key, Trainset)
        The trains reviewed, with their key in ``loaded.files``.

    Raises
    ------
    InputError
        From :func:`ipeep.economics.prices.price_years`, attributed to the study or trainset file.
    """
    from ipeep.economics.prices import price_years

    problems: list[Problem] = []
    for key, t in trainsets:
        try:
            price_years(t, loaded.study.economics)
        except InputError as exc:
            for p in exc.problems:
                in_study = p.field.startswith("economics")
                problems.append(Problem(f"{t.name}: {p.message}", p.field,
                                        str(loaded.path if in_study else loaded.files.get(key, ""))))
    if problems:
        raise InputError(problems)


def convert_rating(trainset: Trainset, plan: RatingPlan) -> Trainset:
    """The trainset with its traction (and braking) data brought to the study's basis by the plan's rule.

    .. math:: P' = k_P P, \\qquad F'(v) = k_F F(v), \\qquad P'_{eb} = k_B P_{eb}, \\quad F'_{eb}(v) = k_B F_{eb}(v)

    Parameters
    ----------
    trainset : Trainset
        As loaded.
    plan : RatingPlan
        Its plan from :func:`rating_plans`; without a conversion the trainset is returned unchanged.

    References
    ----------
    Issue 14 of ipeep (one rating basis per review); report sec. 2.3 (train data of table 2-3).
    """
    c = plan.conversion
    if c is None:
        return trainset
    prop, brake = trainset.propulsion, trainset.braking
    from_basis = c.from_basis.value
    target = RatingBasis(plan.study_basis)
    update: dict[str, Any] = {}
    if plan.propulsion == from_basis:
        p = {"rated_power": prop.rated_power * c.power_factor, "rating_basis": target,
             "rating_source": f"{prop.rating_source}; converted from {from_basis}: {c.source}"}
        if prop.tractive_effort is not None:
            p["tractive_effort"] = [(v, f * c.effort_factor) for v, f in prop.tractive_effort]
        if prop.max_tractive_effort is not None:
            p["max_tractive_effort"] = prop.max_tractive_effort * c.effort_factor
        update["propulsion"] = prop.model_copy(update=p)
    if plan.braking == from_basis:
        b: dict[str, Any] = {"rating_basis": target,
                             "rating_source": f"{brake.rating_source}; converted from {from_basis}: {c.source}"}
        if brake.electric_brake_power is not None:
            b["electric_brake_power"] = brake.electric_brake_power * c.braking_factor
        if brake.electric_brake_effort is not None:
            b["electric_brake_effort"] = [(v, f * c.braking_factor) for v, f in brake.electric_brake_effort]
        update["braking"] = brake.model_copy(update=b)
    return trainset.model_copy(update=update)


Step = Callable[[TrainReview, ReviewContext], None]


def step_compatibility(train: TrainReview, ctx: ReviewContext) -> None:
    from ipeep.criteria import check_compatibility, modify_for_north_america

    train.results["compatibility"] = check_compatibility(train.original, ctx.corridor).to_dict()
    modified, modifications = modify_for_north_america(train.reviewed, ctx.corridor)
    train.reviewed = modified
    train.results["modifications"] = [m.to_dict() for m in modifications]
    train.results["mass_kg"] = {"original": train.original.mass_kg(0.0), "reviewed": modified.mass_kg(0.0)}


def step_curve_speeds(train: TrainReview, ctx: ReviewContext) -> None:
    from ipeep.curves import curve_table

    if not ctx.loaded.study.use_curve_speeds or not ctx.corridor.curves:
        train.objects["restrictions"] = []
        train.missing.setdefault("curve_speeds", "the study applies civil limits only" if ctx.corridor.curves
                                 else "the corridor lists no curves")
        return
    if passenger_vehicle(train.reviewed) is None:
        train.missing["curve_speeds"] = "no vehicle has a suspension block: unbalance speeds only (appendix B)"
    # one table gives both the report's columns and the TPC's restrictions (what curve_restrictions returns)
    table = curve_table([train.reviewed], ctx.corridor)
    train.objects["restrictions"] = sorted(table.restrictions(), key=lambda r: r.start_m)
    train.objects["curve_table"] = table
    train.results["curve_speeds"] = table.to_dict()


def step_performance(train: TrainReview, ctx: ReviewContext) -> None:
    from ipeep.tpc import simulate

    run = simulate(train.reviewed, ctx.corridor, restrictions=train.objects.get("restrictions", ()),
                   load_factor=ctx.loaded.study.load_factor)
    train.objects["run"] = run
    train.results["performance"] = run.to_dict()


def step_cost(train: TrainReview, ctx: ReviewContext) -> None:
    from ipeep.economics import trainset_cost, trip_from_run

    if ctx.corridor.service is None:
        train.missing["cost"] = "the corridor has no service block (trains per day, patronage)"
        return

    base = ctx.baseline or train
    cost = trainset_cost(train.reviewed, ctx.corridor, ctx.loaded.study.economics,
                         trip_from_run(train.results["performance"], train.reviewed),
                         trip_from_run(base.results["performance"], base.reviewed))
    train.objects["cost"] = cost
    train.results["cost"] = cost.to_dict()
    if cost.missing:
        names = []
        for item in cost.missing:
            parts = item.split(".")
            vehicle = train.reviewed.vehicle_types.get(parts[1]) if parts[0] == "vehicle_types" else None
            names.append(f"{vehicle.name} ({item})" if vehicle is not None else item)
        train.missing["cost"] = "life-cycle cost not computed; missing " + "; ".join(names)


def step_curving(train: TrainReview, ctx: ReviewContext) -> None:
    """Curving safety of every vehicle type with truck data on the curves run at the highest unbalance; each
    curve keeps the vehicle closest to a limit."""
    from ipeep.curves import unbalance_at_speed
    from ipeep.curving import governing_assessments

    vehicles = list({v.name: v for v in train.reviewed.vehicles if v.suspension is not None}.values())
    without = list({v.name: v for v in train.reviewed.vehicles if v.suspension is None})
    if without:
        train.missing["curving"] = ("not assessed for want of a suspension block (appendix C needs the truck "
                                    f"data): {', '.join(without)}")
    if not vehicles:
        return
    if not ctx.corridor.curves:
        train.missing["curving"] = "the corridor lists no curves"
        return
    run = train.objects["run"]
    gauge = ctx.corridor.effective_gauge
    load_factor = run.summary["load_factor"]
    curves = ctx.corridor.curves
    speeds = [running_speed_in(run, curve.start, curve.end) for curve in curves]
    unbalances = unbalance_at_speed(np.array([c.radius_m for c in curves]),
                                    np.array([c.superelevation for c in curves]), np.array(speeds), gauge).tolist()
    rows = [(u, i, c, v) for i, (u, c, v) in enumerate(zip(unbalances, curves, speeds, strict=True))]
    rows.sort(key=lambda r: -r[0])
    critical = rows[:CRITICAL_CURVES]
    # every vehicle's trucks solved on all the critical curves in one batch; each curve keeps the vehicle of
    # largest governing utilisation (the first on a tie)
    governing = governing_assessments(vehicles, [c.radius_m for _, _, c, _ in critical],
                                      [c.superelevation for _, _, c, _ in critical], [s for *_, s in critical],
                                      rail=ctx.corridor.rail, ties=ctx.corridor.ties, corridor=ctx.corridor,
                                      load_factor=load_factor,
                                      transitions_m=[min(c.spiral_in, c.spiral_out) or None for _, _, c, _ in critical])
    assessed = []
    for (unbalance, i, curve, speed), (j, result) in zip(critical, governing, strict=True):
        vehicle = vehicles[j]
        if result.wheel_unloaded:  # the curve speed of appendix B and the truck model of appendix C disagree
            key = train.reviewed.type_key(vehicle) or vehicle.name
            raise InputError(f"{vehicle.name} overturns in {curve.name or f'curve {i + 1}'} at "
                             f"{display(speed, 'speed', 'us')} ({display(speed, 'speed', 'si')}), the speed it "
                             "runs the curve at: a wheel is unloaded (vertical load <= 0), so its L/V "
                             "has no finite value; check the vehicle's suspension and centre of gravity",
                             field=f"vehicle_types.{key}.suspension")
        assessed.append({"curve_index": i, "curve_name": curve.name or f"curve {i + 1}", "vehicle": vehicle.name,
                         "start_m": curve.start, "radius_m": curve.radius_m,
                         "superelevation_m": curve.superelevation, "speed_m_per_s": speed,
                         "unbalance_m": unbalance, **result.to_dict()})
    train.results["curving"] = {"vehicles": [v.name for v in vehicles], "curves": assessed}


def running_speeds(run: Any) -> tuple[float, float]:
    """(typical, top) running speed [m/s]: the time-weighted median speed while moving, and the top speed."""
    traj = run.trajectory
    t, v = np.asarray(traj.time_s), np.asarray(traj.speed_m_per_s)
    dt = np.diff(t)
    vm = 0.5 * (v[1:] + v[:-1])
    moving = vm > 1.0
    order = np.argsort(vm[moving])
    weights = np.cumsum(dt[moving][order])
    median = float(vm[moving][order][np.searchsorted(weights, 0.5 * weights[-1])])
    return median, float(v.max())


def _ride_summary(rated: list[dict[str, Any]], label: str) -> dict[str, Any]:
    """Worst and seat-weighted mean Wz over the rated vehicle types, with the worst vehicle named."""
    out: dict[str, Any] = {"vehicle_types": len(rated)}
    seats = sum(r["seats"] * r["count"] for r in rated)
    for direction in ("vertical", "lateral"):
        key = f"wz_{direction}_worst"
        worst = max(rated, key=lambda r: r[label][key])
        mean = sum(r[label][key] * r["seats"] * r["count"] for r in rated) / seats
        out[direction] = {"worst": worst[label][key], "worst_vehicle": worst["vehicle"], "seat_weighted": mean}
    return out


def step_ride(train: TrainReview, ctx: ReviewContext) -> None:
    """Ride quality of every passenger-carrying vehicle type at the typical and the top running speed; the
    summary holds the worst vehicle and the seat-weighted mean (seats times vehicles of each type)."""
    from ipeep.ride import ride_sweep

    passenger = passenger_vehicle_types(train.reviewed)
    rateable = [(k, v, n) for k, v, n in passenger if v.suspension is not None]
    without = [v.name for _, v, _ in passenger if v.suspension is None]
    if without:
        train.missing["ride"] = (f"not rated for want of a suspension block (appendix D needs masses and "
                                 f"suspension): {', '.join(without)}")
    if not rateable:
        if not passenger:
            train.missing["ride"] = "no vehicle of the consist carries passengers"
        return
    run = train.objects["run"]
    typical, top = running_speeds(run)
    rated = []
    for key, vehicle, count in rateable:
        entry: dict[str, Any] = {"vehicle": vehicle.name, "type_key": key, "seats": vehicle.seats, "count": count}
        # both speeds in one sweep: the vehicle's transfer functions are solved once
        results = ride_sweep(vehicle, [typical, top], corridor=ctx.corridor, load_factor=run.summary["load_factor"])
        for label, result in zip(("typical", "top"), results, strict=True):
            train.objects[f"ride_{label}_{key}"] = result
            entry[label] = result.to_dict(spectra=False)
        rated.append(entry)
    worst_key = max(rated, key=lambda r: r["top"]["wz_vertical_worst"])["type_key"]
    train.objects["ride_top"] = train.objects[f"ride_top_{worst_key}"]
    train.results["ride"] = {"vehicles": rated, "track": ctx.corridor.track_quality,
                             "track_stated": "track_quality" in ctx.corridor.model_fields_set,
                             "summary": {"typical": _ride_summary(rated, "typical"),
                                         **_ride_summary(rated, "top")}}


def step_crashworthiness(train: TrainReview, ctx: ReviewContext) -> None:
    from ipeep.criteria import assess_crashworthiness

    crash = assess_crashworthiness(train.reviewed)
    train.objects["crash"] = crash
    train.results["crashworthiness"] = crash.to_dict()


def step_qualitative(train: TrainReview, ctx: ReviewContext) -> None:
    from ipeep.criteria import qualitative_criteria

    base = ctx.baseline or train
    def wz(t: TrainReview) -> float | None:
        ride = t.results.get("ride")
        return None if ride is None else ride["summary"]["vertical"]["seat_weighted"]

    computed = (wz(train), wz(base)) if "ride" in train.results or "ride" in base.results else None
    result = qualitative_criteria(train.reviewed, base.reviewed, corridor=ctx.corridor,
                                  turnaround_times_s=ctx.loaded.study.economics.turnaround_times,
                                  ride_index=computed)
    train.results["qualitative"] = result.to_dict()


STEPS: tuple[tuple[str, Step], ...] = (
    ("compatibility and modifications", step_compatibility),
    ("curve speed restrictions", step_curve_speeds),
    ("train performance", step_performance),
    ("patronage, fleet and cost", step_cost),
    ("revenue and benefit-cost", step_revenue),
    ("curving safety", step_curving),
    ("ride quality", step_ride),
    ("crashworthiness", step_crashworthiness),
    ("qualitative criteria", step_qualitative),
    ("safety, appeal, environment, operations", step_chapter2),
)


def review_study(loaded: LoadedStudy, *, candidates: list[str] | None = None,
                 progress: Callable[[str], None] | None = None, until: str | None = None,
                 on_train: Callable[[TrainReview], None] | None = None) -> Review:
    """Run the review process of figure 2-1 on a loaded study.

    Parameters
    ----------
    loaded : LoadedStudy
        The study with its corridor and trainsets (:func:`ipeep.io.study.load_study`).
    candidates : list of str, optional
        Restrict the review to these candidate names (the baseline is always reviewed).
    progress : callable, optional
        Called with a short label after each step of each trainset.
    until : str, optional
        Stop after the step of this label (a key of :data:`STEPS`), e.g. ``"patronage, fleet and cost"`` for
        the cost branch of figure 2-1 alone.
    on_train : callable, optional
        Called with each train's review as soon as its steps are done (the baseline first), e.g. to start
        drawing its figures while the next train's models run (:class:`ipeep.review.build.FigureStarter`).

    Raises
    ------
    InputError
        ``loaded`` is not a loaded study, a named candidate is not in the study, or a model refuses the data (the
        message names the train).
    """
    from ipeep import arguments

    arguments.instance(loaded, "loaded", LoadedStudy, "a loaded study", "load it with ipeep.load_study(path)")
    if candidates is not None and (isinstance(candidates, str) or not all(isinstance(c, str) for c in candidates)):
        arguments.instance(candidates, "candidates", (), "a list of candidate names")
    if candidates:
        names = {t.name for t in loaded.candidates}
        unknown = [c for c in candidates if c not in names]
        if unknown:
            raise InputError(f"no candidate named {unknown} in the study; candidates are {sorted(names)}",
                             field="candidates", file=str(loaded.path))
    chosen = chosen_candidates(loaded, candidates)
    steps = steps_until(until)
    ctx = ReviewContext(loaded)
    keys = {id(t): k for k, t in [("baseline", loaded.baseline)]
            + [(f"candidates.{i}", t) for i, t in enumerate(loaded.candidates)]}
    roles = [("baseline", loaded.baseline)] + [("candidate", t) for t in chosen]
    plans = rating_plans(loaded, [(keys[id(t)], t) for _, t in roles])
    check_price_years(loaded, [(keys[id(t)], t) for _, t in roles])
    trains = []
    for role, trainset in roles:
        plan = plans[trainset.name]
        train = TrainReview(trainset.name, role, trainset, convert_rating(trainset, plan))
        train.objects["rating_plan"] = plan
        train.results["rating_basis"] = plan.to_dict()
        for label, step in steps:
            run_step(train, label, step, ctx)
            if progress is not None:
                progress(f"{trainset.name}: {label}")
        if role == "baseline":
            ctx.baseline = train
        trains.append(train)
        if on_train is not None:
            on_train(train)
    return Review(loaded, trains)


def run_step(train: TrainReview, label: str, step: Step, ctx: ReviewContext) -> None:
    """Run one step of figure 2-1 for a train; its input problems are reported with the train's name and the
    step's label.

    Parameters
    ----------
    train : TrainReview
        The train under review (its results and objects are filled in).
    label : str
        The step's label (:data:`STEPS`).
    step : callable
        The step.
    ctx : ReviewContext
        The review's shared context.
    """
    try:
        step(train, ctx)
    except InputError as exc:
        raise InputError([type(p)(f"{train.name}, {label}: {p.message}", p.field,
                                  p.file or _file_of(ctx, train, p.field)) for p in exc.problems]) from None


def _file_of(ctx: ReviewContext, train: TrainReview, field: str) -> str:
    """The file a step's problem is in, by its field: the study's (``economics...``), the train's (one of its own
    fields, :func:`ipeep.arguments.trainset_fields`: ``vehicle_types...``, ``propulsion...``), the corridor's (one
    of a corridor's own: ``service...``, ``curves...``), else none."""
    loaded = ctx.loaded
    root = field.split(".")[0]
    if root == "economics":
        return str(loaded.path)
    if root in trainset_fields():
        roles = [("baseline", loaded.baseline), *((f"candidates.{i}", t) for i, t in enumerate(loaded.candidates))]
        return next((str(loaded.files.get(k, "")) for k, t in roles if t is train.original), "")
    if root in Corridor.model_fields and root not in Trainset.model_fields:
        return str(loaded.files.get("corridor", ""))
    return ""


def steps_until(until: str | None) -> tuple[tuple[str, Step], ...]:
    """The steps of figure 2-1 up to and including the one labelled ``until`` (all of them for None)."""
    labels = [label for label, _ in STEPS]
    if until is None:
        return STEPS
    if until not in labels:
        raise InputError(f"no review step {until!r}; steps are {labels}")
    return STEPS[: labels.index(until) + 1]


def chosen_candidates(loaded: LoadedStudy, candidates: list[str] | None = None) -> list[Trainset]:
    """The study's candidates :func:`review_study` reviews, in the study's order: those named in ``candidates``
    (each once, however often named), or all."""
    return [t for t in loaded.candidates if t.name in candidates] if candidates else list(loaded.candidates)


def train_count(loaded: LoadedStudy, candidates: list[str] | None = None) -> int:
    """Number of trainsets :func:`review_study` reviews: the baseline and the chosen candidates."""
    return 1 + len(chosen_candidates(loaded, candidates))


def step_count(loaded: LoadedStudy, candidates: list[str] | None = None, until: str | None = None) -> int:
    """Number of progress ticks :func:`review_study` will make."""
    return train_count(loaded, candidates) * len(steps_until(until))
