"""What the draws say: per train and measure the median and the 5-95 % interval beside the deterministic value;
per candidate the probability of each verdict of the measure's rule, drawn pair by pair (the same draw of the
shared inputs for the candidate and the baseline), and a verdict only where one clears :data:`LEVEL`; the
inputs that drive the differences (Spearman rank correlation, and first-order Sobol indices by RBD-FAST where
the number of draws allows).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ipeep.errors import InputError
from ipeep.uncertainty.draws import UncertaintyRun, measure_key, output_key

LEVEL = 0.90
"""Probability a verdict must reach to be called; below it the cell reads "uncertain"."""
INTERVAL = (5.0, 95.0)
SOBOL_MIN_DRAWS = 200
"""RBD-FAST needs enough draws per harmonic to resolve a first-order index."""
SENSITIVITY_TARGETS = (("run_time_stops_included", "run time"),
                       ("energy_per_seat_mile_electricity_or_fuel", "energy per seat-mile"),
                       ("life_cycle_cost_net_present_value", "life-cycle cost (NPV)"))
TOP_INPUTS = 10


@dataclass(frozen=True)
class CellSummary:
    """One train's figure for one measure over the draws (SI, as the measure gives it).

    ``probabilities`` holds the share of draws in which the measure's rule gives each verdict (better, similar,
    worse against the baseline of the same draw; pass or fail for a rule against a limit); ``verdict`` is the
    one that reaches the level, else "uncertain" ("baseline" for the baseline of a comparative rule).
    """

    train: str
    measure: str
    deterministic: float | None
    median: float | None
    low: float | None
    high: float | None
    draws: int
    probabilities: dict[str, float] = field(default_factory=dict)
    verdict: str = "baseline"
    difference_median: float | None = None
    difference_low: float | None = None
    difference_high: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class Driver:
    """One input's influence on a candidate-minus-baseline difference."""

    input: str
    spearman: float
    sobol_first_order: float | None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class UncertaintySummary:
    """The summary of a run: cells by (train, measure key), drivers by (candidate, target key)."""

    run: UncertaintyRun
    cells: dict[tuple[str, str], CellSummary]
    drivers: dict[tuple[str, str], tuple[Driver, ...]]
    failed: tuple[dict[str, Any], ...]

    def frame(self) -> Any:
        """Every draw's outputs as a pandas DataFrame (one row per draw and train)."""
        import pandas as pd

        return pd.DataFrame(draw_rows(self.run))


def draw_rows(run: UncertaintyRun) -> list[dict[str, Any]]:
    """Long-form rows, one per draw and train: ``draw``, ``train`` and each measure's figure under its
    unit-suffixed key (:func:`ipeep.uncertainty.draws.output_key`; None: no data).

    Parameters
    ----------
    run : UncertaintyRun
    """
    rows = []
    for record in run.records:
        for train, outputs in (record.get("outputs") or {}).items():
            rows.append({"draw": record["index"], "train": train, **outputs})
    return rows


def _values(run: UncertaintyRun, train: str, key: str) -> np.ndarray:
    out = np.full(len(run.records), np.nan)
    for i, record in enumerate(run.records):
        value = ((record.get("outputs") or {}).get(train) or {}).get(key)
        if value is not None:
            out[i] = value
    return out


def judge_measure(measure: Any, candidate: float | None, baseline: float | None) -> str:
    """The verdict of a matrix measure's own rule for two figures (:func:`ipeep.review.verdicts.judge`, as the
    deterministic matrix uses it).

    Parameters
    ----------
    measure : Measure
        A row of :func:`ipeep.review.measures.measures`.
    candidate, baseline : float or None
        The two figures of one draw.
    """
    from ipeep.review.verdicts import judge

    return judge(candidate, baseline, measure.rule).verdict


def per_train(measure: Any) -> bool:
    """True for a measure judged on each train alone (a safety criterion against its limit).

    Parameters
    ----------
    measure : Measure
        A row of :func:`ipeep.review.measures.measures`.
    """
    return measure.rule.kind == "limit"


def summarize(run: UncertaintyRun, review: Any, *, level: float = LEVEL) -> UncertaintySummary:
    """Summarise the draws of a run against the deterministic review of the same study.

    Parameters
    ----------
    run : UncertaintyRun
        The draws (:func:`ipeep.uncertainty.draws.run_uncertainty`).
    review : Review
        The deterministic review (:func:`ipeep.review.process.review_study`) of the same study, for the nominal
        values and each trainset's units.
    level : float
        Probability a verdict must reach to be called.
    """
    from ipeep.review.measures import comparable, measure_unit, measures

    trains = {t.name: t for t in review.trains}
    missing = [name for name in run.trains if name not in trains]
    if missing:
        raise InputError(f"the review has no trainset {', '.join(map(repr, missing))}: summarise the draws against "
                         "the review of the same study and candidates", field="review")
    cells: dict[tuple[str, str], CellSummary] = {}
    base_name = run.trains[0]
    base_train = trains[base_name]

    def key_of(m: Any, name: str) -> str:  # the measure's key in the train's draws, with its unit
        return output_key(m.measure, measure_unit(m, trains[name]))

    for m in measures():
        key = measure_key(m.measure)
        base = _values(run, base_name, key_of(m, base_name))
        alone = per_train(m)
        for name in run.trains:
            values = _values(run, name, key_of(m, name))
            det = m.value(trains[name])
            ok = ~np.isnan(values)
            stats = _stats(values[ok])
            if name == base_name and not alone:
                cells[(name, key)] = CellSummary(name, key, det, *stats, int(ok.sum()))
                continue
            # figures in different units (watt-hours against gallons) are not paired
            pair = ok if alone else ok & ~np.isnan(base) & comparable(m, trains[name], base_train)
            words = [judge_measure(m, float(c), None if alone else float(b))
                     for c, b in zip(values[pair], base[pair] if not alone else values[pair], strict=True)]
            shares = {w: words.count(w) / len(words) for w in dict.fromkeys(words)}
            called = next((w for w, q in shares.items() if q >= level), "uncertain") if words else "n/a"
            diff = _stats(values[pair] - base[pair]) if not alone else (None, None, None)
            cells[(name, key)] = CellSummary(name, key, det, *stats, int(pair.sum()), shares, called, *diff)
    by_key = {measure_key(m.measure): m for m in measures()}
    drivers = {}
    for name in run.trains[1:]:
        for key, _ in SENSITIVITY_TARGETS:
            m = by_key[key]
            drivers[(name, key)] = sensitivity(run, name, key_of(m, name)) if comparable(m, trains[name], base_train) \
                else ()
    failed = tuple(r for r in run.records if r.get("error"))
    return UncertaintySummary(run, cells, drivers, failed)


def _stats(values: np.ndarray) -> tuple[float | None, float | None, float | None]:
    if values.size == 0:
        return None, None, None
    low, median, high = np.percentile(values, [INTERVAL[0], 50.0, INTERVAL[1]])
    return float(median), float(low), float(high)


def sensitivity(run: UncertaintyRun, candidate: str, key: str) -> tuple[Driver, ...]:
    """The inputs that drive a candidate's difference from the baseline on one measure, strongest first.

    Spearman's rank correlation of each input with the paired difference (candidate minus baseline) over the
    draws; with at least :data:`SOBOL_MIN_DRAWS` draws also the first-order Sobol index estimated by RBD-FAST
    (SALib) from the same Latin-hypercube draws.

    Parameters
    ----------
    run : UncertaintyRun
    candidate : str
        The candidate's name.
    key : str
        The measure's key in the draws' outputs (:func:`ipeep.uncertainty.draws.output_key`), the same for
        the candidate and the baseline.

    References
    ----------
    Saltelli et al. (2008), *Global Sensitivity Analysis: The Primer*, Wiley, ch. 1 (rank correlation), ch. 4
    (variance-based indices); Tarantola, Gatelli & Mara (2006), "Random balance designs for the estimation of
    first order global sensitivity indices", Reliab. Eng. Syst. Saf. 91 (RBD-FAST).
    """
    from scipy.stats import rankdata

    diff = _values(run, candidate, key) - _values(run, run.trains[0], key)
    rows = np.array([r["index"] for r in run.records])
    ok = ~np.isnan(diff)
    design = run.design
    cols = [j for j, c in enumerate(design.columns) if candidate in c.trains or run.trains[0] in c.trains]
    if ok.sum() < 3 or not cols or np.ptp(diff[ok]) == 0:
        return ()
    x = design.unit[rows[ok]][:, cols]
    y = diff[ok]
    rx = rankdata(x, axis=0)
    ry = rankdata(y)
    rx -= rx.mean(axis=0)
    ry -= ry.mean()
    denom = np.sqrt((rx ** 2).sum(axis=0) * (ry ** 2).sum())
    rho = np.divide((rx * ry[:, None]).sum(axis=0), denom, out=np.zeros(len(cols)), where=denom > 0)
    kept = np.argsort(-np.abs(rho), kind="stable")[:TOP_INPUTS * 2]
    # RBD-FAST estimates each input's index from that input's column alone: only the kept ones are needed
    sobol = _rbd_fast(x[:, kept], y) if len(y) >= SOBOL_MIN_DRAWS else None
    return tuple(Driver(design.columns[cols[j]].label, float(rho[j]),
                        None if sobol is None or not math.isfinite(sobol[k]) else float(sobol[k]))
                 for k, j in enumerate(kept))


def _rbd_fast(x: np.ndarray, y: np.ndarray) -> np.ndarray | None:
    try:
        from SALib.analyze import rbd_fast
    except ImportError:
        return None
    problem = {"num_vars": x.shape[1], "names": [f"x{j}" for j in range(x.shape[1])],
               "bounds": [[0.0, 1.0]] * x.shape[1]}
    result = rbd_fast.analyze(problem, x, y, M=10, num_resamples=2, seed=0)
    return np.asarray(result["S1"], dtype=float)
