"""The draws: zero uncertainty reproduces the deterministic review exactly; a known linear answer; pairing
narrows a difference; the same seed gives the same draws on every executor; an interrupted run resumes."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from ipeep.review.build import build_document, measures
from ipeep.review.measures import measure_unit
from ipeep.review.process import review_study
from ipeep.sweep.executors import InProcessExecutor, PoolExecutor
from ipeep.uncertainty.draws import output_key, run_uncertainty
from ipeep.uncertainty.summary import summarize

COST = "patronage, fleet and cost"
PERFORMANCE = "train performance"


def test_every_uncertainty_zero_gives_the_deterministic_review_exactly(nec_copy):
    loaded = nec_copy()
    review = review_study(loaded)
    run = run_uncertainty(loaded, 1, seed=5)
    assert run.design.columns == ()  # no comments, every default range held at zero
    summary = summarize(run, review)
    for record in run.records:
        for t in review.trains:
            for m in measures():
                assert record["outputs"][t.name][output_key(m.measure, measure_unit(m, t))] == m.value(t)
    for cell in summary.cells.values():
        assert cell.median == cell.deterministic
    plain = build_document(review)
    uncertain = build_document(review, uncertainty=summary)
    for a, b in zip(plain.matrix, uncertain.matrix, strict=True):
        for ca, cb in zip(a.cells, b.cells, strict=True):
            assert cb.text.startswith(ca.text)
            assert cb.verdict == ca.verdict or (ca.verdict == "n/a" and cb.verdict == "n/a")


def _pa(i: float, n: int) -> float:
    """Present worth of 1 USD a year for n years at rate i (uniform series, end of year)."""
    return (1.0 - (1.0 + i) ** -n) / i


def test_npv_linear_in_one_uniform_input_gives_the_analytic_mean_and_interval(nec_copy):
    half = 500_000.0
    loaded = nec_copy(study={("economics", "operation_support_per_year"): f"± {half:.0f} USD"})
    review = review_study(loaded, until=COST)
    run = run_uncertainty(loaded, 1000, seed=11, until=COST)
    key = "life_cycle_cost_net_present_value_usd"
    econ = loaded.study.economics
    slope = _pa(econ.discount_rate, econ.horizon_years)
    width = 2 * half * slope
    for t in review.trains:
        npv = np.array([r["outputs"][t.name][key] for r in run.records])
        nominal = next(m for m in measures() if m.measure == "Life-cycle cost, net present value").value(t)
        # uniform input, linear output: mean = nominal, 5 and 95 % points = nominal -+ 0.45 of the full width
        assert npv.mean() == pytest.approx(nominal, abs=0.001 * width)
        low, high = np.percentile(npv, [5, 95])
        assert low == pytest.approx(nominal - 0.45 * width, abs=0.002 * width)
        assert high == pytest.approx(nominal + 0.45 * width, abs=0.002 * width)
        assert npv.min() >= nominal - 0.5 * width - 1e-6 * width


def test_a_paired_comparison_narrows_the_difference_interval(nec_copy):
    loaded = nec_copy(study={("economics", "electricity_price"): "±40 %"})
    review = review_study(loaded, until=COST)
    key = "life_cycle_cost_net_present_value"  # the measure key of the cells (the draws carry ..._usd)
    widths = {}
    for paired in (True, False):
        run = run_uncertainty(loaded, 200, seed=2, until=COST, paired=paired)
        summary = summarize(run, review)
        cell = summary.cells[("TGV-PSE", key)]
        widths[paired] = cell.difference_high - cell.difference_low
    # both trains pay the same price in a paired draw: only their energy difference times the price varies
    assert widths[True] < 0.5 * widths[False]


def _outputs(run):
    return [(r["index"], json.dumps(r.get("outputs"), sort_keys=True), r.get("error")) for r in run.records]


@pytest.fixture(scope="module")
def masses(tmp_path_factory):
    from tests.uncertainty.conftest import write_study

    return write_study(tmp_path_factory.mktemp("m"), trainsets={
        "tgv-pse": {("vehicle_types", "power_car", "empty_mass"): "±10 %",
                    ("propulsion", "rated_power"): {"distribution": "triangular", "low": "5800 kW",
                                                    "mode": "6300 kW", "high": "6450 kW"}},
        "metroliner": {("vehicle_types", "metroliner", "empty_mass"): "±5 %"}})


def test_same_seed_same_draws_in_process_on_the_pool_and_on_a_local_cluster(masses):
    from ipeep.sweep.executors import DaskExecutor

    runs = []
    for executor in (InProcessExecutor(), PoolExecutor(2), DaskExecutor(local_cluster=1)):
        with executor:
            runs.append(run_uncertainty(masses, 6, seed=7, until=PERFORMANCE, executor=executor))
    assert _outputs(runs[0]) == _outputs(runs[1]) == _outputs(runs[2])
    times = {r["outputs"]["TGV-PSE"]["run_time_stops_included_s"] for r in runs[0].records}
    assert len(times) == 6  # the draws differ from each other
    other = run_uncertainty(masses, 6, seed=8, until=PERFORMANCE)
    assert _outputs(other) != _outputs(runs[0])


class Interrupt(Exception):
    pass


def test_a_killed_run_resumes_without_duplicates(masses, tmp_path):
    journal = tmp_path / "j.jsonl"
    whole = run_uncertainty(masses, 8, seed=3, until=PERFORMANCE)
    calls = []

    def stop(k):
        calls.append(k)
        if len(calls) == 2:
            raise Interrupt

    with pytest.raises(Interrupt):
        run_uncertainty(masses, 8, seed=3, until=PERFORMANCE, journal=journal, progress=stop)
    lines = [json.loads(x) for x in journal.read_text().splitlines()]
    done = [x["id"] for x in lines if x["type"] == "case"]
    assert 0 < len(done) < 8
    resumed = run_uncertainty(masses, 8, seed=3, until=PERFORMANCE, journal=journal)
    assert resumed.resumed == len(done)
    ids = [x["id"] for x in map(json.loads, journal.read_text().splitlines()) if x["type"] == "case"]
    assert sorted(ids) == sorted(set(ids)) and len(ids) == 8
    assert _outputs(resumed) == _outputs(whole)
    again = run_uncertainty(masses, 8, seed=3, until=PERFORMANCE, journal=journal)
    assert again.resumed == 8 and _outputs(again) == _outputs(whole)


def test_a_draw_the_models_refuse_is_recorded_not_fatal(nec_copy):
    # adhesion is limited to 0.5 by the schema: a Latin hypercube of 3 puts one draw in (0.667, 0.9)
    loaded = nec_copy(trainsets={"tgv-pse": {("propulsion", "adhesion_coefficient"): [0.15, 0.9]}})
    run = run_uncertainty(loaded, 3, seed=1, until=PERFORMANCE)
    assert all(("outputs" in r) != ("error" in r) for r in run.records)
    errors = [r["error"] for r in run.records if "error" in r]
    assert errors and all("TGV-PSE" in e and "adhesion_coefficient" in e for e in errors)
    assert all(math.isfinite(v) for r in run.records if "outputs" in r
               for t in r["outputs"].values() for v in t.values() if v is not None)


def _drawn_study(loaded, context, index):
    """The study with draw ``index``'s values written in, loaded as the deterministic review loads a study."""
    import dataclasses

    from ipeep.io.loader import parse
    from ipeep.model import Corridor, Study, Trainset
    from ipeep.uncertainty.sampling import drawn_documents

    values = context.design.draw(index)

    def one(train, document, nominal, model):
        docs = drawn_documents(context.inputs, context.design, values, train)
        return parse(docs[document], model, file=document) if document in docs else nominal

    base = loaded.baseline.name
    return dataclasses.replace(loaded, study=one(base, "study", loaded.study, Study),
                               corridor=one(base, "corridor", loaded.corridor, Corridor),
                               baseline=one(base, base, loaded.baseline, Trainset),
                               candidates=tuple(one(t.name, t.name, t, Trainset) for t in loaded.candidates))


def test_reused_physical_steps_give_the_draw_a_full_review_gives(nec_copy):
    from ipeep.uncertainty.draws import DrawContext, evaluate_draw
    from ipeep.uncertainty.sampling import make_design, study_inputs

    loaded = nec_copy(study={("economics", "electricity_price"): "±30 %", ("economics", "discount_rate"): "±20 %"},
                      corridor={("service", "average_fare"): "±20 %"},
                      trainsets={"tgv-pse": {("vehicle_types", "power_car", "cost", "unit_price"): "±20 %"}})
    inputs = study_inputs(loaded)
    trains = tuple(t.name for t in loaded.trainsets)
    design = make_design(inputs, list(trains), 3, seed=1)
    context = DrawContext(loaded, inputs, design, trains)
    memo: dict = {}
    reused = [evaluate_draw(context, i, design.draw(i), memo) for i in range(3)]
    assert len(memo) == 2  # one review per train, its physical results reused by the later draws
    for i, record in enumerate(reused):  # each equals the whole deterministic review of its drawn files
        review = review_study(_drawn_study(loaded, context, i))
        assert record["outputs"] == {t.name: {output_key(m.measure, measure_unit(m, t)): m.value(t) for m in measures()}
                                     for t in review.trains}
    npv = [r["outputs"]["TGV-PSE"]["life_cycle_cost_net_present_value_usd"] for r in reused]
    assert len(set(npv)) == 3
