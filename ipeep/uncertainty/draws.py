"""Run the review of figure 2-1 on every draw of the design: each draw is the study with its drawn values
written into copies of the files' documents and validated again, reviewed by the same steps as the
deterministic review (:data:`ipeep.review.process.STEPS`), and reduced to the measures of the table 2-1
matrix (:func:`ipeep.review.measures.measures`).

Draws run in chunks on the sweep executors (in-process, local pool, Dask) and are recorded in the sweep journal
as each chunk completes, so an interrupted run resumes where it stopped; a draw is a pure function of its index
and the design, so the result does not depend on the executor or the order chunks finish in.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import re
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ipeep.errors import InputError
from ipeep.io.study import LoadedStudy
from ipeep.uncertainty.sampling import Design, StudyInputs, drawn_documents, make_design, study_inputs

PHYSICAL_STEPS = frozenset({"compatibility and modifications", "curve speed restrictions", "train performance",
                            "curving safety", "ride quality", "crashworthiness"})
"""The steps of figure 2-1 that read only the physical inputs of a train (:func:`economic` says which are
not): a draw whose physical inputs equal an earlier draw's reuses their results and runs the other steps
again."""
COMPATIBILITY = "compatibility and modifications"
"""The first step: it makes the reviewed trainset (modified for North American operation) that every later
step reads, and runs again on a reused draw whose trainset's own economic inputs changed."""
UNREPORTED_STEPS = frozenset({"revenue and benefit-cost", "crashworthiness", "qualitative criteria",
                              "safety, appeal, environment, operations"})
"""The steps of figure 2-1 whose results no matrix measure of a draw reads (:func:`ipeep.review.measures.measures`
takes run time and energy from train performance, the life-cycle cost from the cost step, and the curving and
ride figures from theirs): a draw skips them. A step added to the review later runs in every draw until it is
listed here."""
JOURNAL_PREFIX = "uncertainty"
MEMO_SIZE = 4


def measure_key(label: str) -> str:
    """The JSON key of a matrix measure: ``"Run time (stops included)"`` -> ``"run_time_stops_included"``.

    Parameters
    ----------
    label : str
        The measure's name in the matrix.
    """
    return re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")


def output_key(label: str, unit: str) -> str:
    """The key of a measure's figure in a draw's outputs (and a column of the draws' frame): the measure key
    with its unit, ``("Run time (stops included)", "s")`` -> ``"run_time_stops_included_s"``,
    ``"US gal/seat-mi"`` -> ``..._us_gal_per_seat_mi``; no suffix for a figure without a unit (``"-"``).

    Parameters
    ----------
    label : str
        The measure's name in the matrix.
    unit : str
        The unit of its figure for one trainset (:func:`ipeep.review.measures.measure_unit`).
    """
    suffix = measure_key(unit.replace("/", " per "))
    return measure_key(label) + (f"_{suffix}" if suffix else "")


def economic(item: Any) -> bool:
    """True for an input that only the economic steps read: the study's economic parameters, the corridor's
    service data (trains per day, patronage, fare) and a vehicle's cost block. No physical model reads them.

    Parameters
    ----------
    item : UncertainInput
    """
    path = item.path
    if item.document == "study":
        return path[0] == "economics"
    if item.document == "corridor":
        return path[0] == "service"
    return len(path) > 2 and path[0] == "vehicle_types" and path[2] == "cost"


@dataclass(frozen=True)
class DrawContext:
    """What every chunk of draws needs: the nominal study, its uncertain inputs and the design's columns."""

    loaded: LoadedStudy
    inputs: StudyInputs
    design: Design
    trains: tuple[str, ...]
    until: str | None = None

    def key(self, values: tuple[float, ...], train: str) -> tuple[tuple, tuple]:
        """A train's drawn physical inputs, and its trainset's own economic inputs (vehicle costs), in a draw.

        Parameters
        ----------
        values : tuple of float
            The draw's input values [SI], one per column.
        train : str
        """
        physical, own = [], []
        for c, v in zip(self.design.columns, values, strict=True):
            if train in c.trains:
                if not economic(c.input):
                    physical.append(v)
                elif c.input.document == train:
                    own.append(v)
        return tuple(physical), tuple(own)


def _copy_review(train: Any, drop: frozenset = frozenset()) -> Any:
    """A copy of a train's review without the entries in ``drop`` (those the economic steps write)."""
    from ipeep.review.process import TrainReview

    return TrainReview(train.name, train.role, train.original, train.reviewed,
                       {k: v for k, v in train.results.items() if ("results", k) not in drop},
                       {k: v for k, v in train.objects.items() if ("objects", k) not in drop},
                       {k: v for k, v in train.missing.items() if ("missing", k) not in drop})


def _entries(train: Any) -> set[tuple[str, str]]:
    return ({("results", k) for k in train.results} | {("objects", k) for k in train.objects}
            | {("missing", k) for k in train.missing})


def evaluate_draw(context: DrawContext, index: int, values: tuple[float, ...], memo: dict | None = None) \
        -> dict[str, Any]:
    """Review one draw and return its journal record: the matrix measures of every train (or the error), and
    the CPU time the draw took in its worker.

    A train whose physical inputs equal those of a draw in ``memo`` takes that draw's physical results and
    runs only the economic steps (and the compatibility step, which makes the reviewed trainset, where its
    vehicle costs differ); steps no measure reads (:data:`UNREPORTED_STEPS`) are not run.

    Parameters
    ----------
    context : DrawContext
    index : int
        The draw's row in the design.
    values : tuple of float
        The draw's input values [SI], one per column.
    memo : dict, optional
        Reviews of earlier draws by physical inputs, reused where only economic inputs differ.
    """
    from ipeep.io.loader import parse
    from ipeep.model import Corridor, Study, Trainset
    from ipeep.review.measures import measure_unit, measures
    from ipeep.review.process import (
        ReviewContext,
        TrainReview,
        convert_rating,
        rating_plans,
        run_step,
        steps_until,
    )

    memo = {} if memo is None else memo
    started = time.process_time()
    loaded = context.loaded
    steps = [(label, step) for label, step in steps_until(context.until) if label not in UNREPORTED_STEPS]
    by_name = {t.name: t for t in loaded.trainsets}
    file_keys = {loaded.baseline.name: "baseline",
                 **{t.name: f"candidates.{i}" for i, t in enumerate(loaded.candidates)}}
    ctx = ReviewContext(loaded)
    parsed: dict[tuple, Any] = {}
    outputs: dict[str, dict[str, float | None]] = {}
    try:
        for k, name in enumerate(context.trains):
            docs = drawn_documents(context.inputs, context.design, values, name)

            def obj(document: str, nominal: Any, model: type, docs=docs, name=name) -> Any:
                if document not in docs:
                    return nominal
                key = (document, tuple(v for c, v in zip(context.design.columns, values, strict=True)
                                       if c.input.document == document and name in c.trains))
                if key not in parsed:
                    parsed[key] = parse(docs[document], model, file=document)
                return parsed[key]

            ctx.loaded = dataclasses.replace(loaded, study=obj("study", loaded.study, Study),
                                             corridor=obj("corridor", loaded.corridor, Corridor))
            trainset = obj(name, by_name[name], Trainset)
            physical, own = context.key(values, name)
            hit = memo.get((name, physical))
            role = "baseline" if k == 0 else "candidate"
            if hit is not None and hit[1] == own:
                train = _copy_review(hit[0])
                todo = [(label, step) for label, step in steps if label not in PHYSICAL_STEPS]
            else:
                plan = rating_plans(ctx.loaded, [(file_keys[name], trainset)])[name]
                train = TrainReview(name, role, trainset, convert_rating(trainset, plan))
                if hit is None:
                    todo = list(steps)
                else:  # the physical results stand; the reviewed trainset carries the drawn vehicle costs
                    kept = _copy_review(hit[0])
                    train.results, train.objects, train.missing = kept.results, kept.objects, kept.missing
                    todo = [(label, step) for label, step in steps
                            if label == COMPATIBILITY or label not in PHYSICAL_STEPS]
            written: set[tuple[str, str]] = set()
            for label, step in todo:
                before = _entries(train)
                run_step(train, label, step, ctx)
                if label not in PHYSICAL_STEPS:
                    written |= _entries(train) - before
            if hit is None:
                if len(memo) >= MEMO_SIZE:
                    memo.pop(next(iter(memo)))
                memo[(name, physical)] = (_copy_review(train, frozenset(written)), own)
            if k == 0:
                ctx.baseline = train
            outputs[name] = {output_key(m.measure, measure_unit(m, train)): _finite(m.value(train))
                             for m in measures()}
    except InputError as exc:
        return {"id": f"draw-{index}", "index": index, "error": str(exc),
                "cpu_s": time.process_time() - started}
    return {"id": f"draw-{index}", "index": index, "outputs": outputs, "cpu_s": time.process_time() - started}


def _finite(value: float | None) -> float | None:
    import math

    return float(value) if value is not None and math.isfinite(value) else None


def evaluate_chunk(context: DrawContext, chunk: list[tuple[int, tuple[float, ...]]]) -> list[dict[str, Any]]:
    """Review a chunk of draws (the executors' function; picklable by reference).

    Parameters
    ----------
    context : DrawContext
    chunk : list of (index, values)
        Draws to review.
    """
    memo: dict = {}
    return [evaluate_draw(context, index, values, memo) for index, values in chunk]


@dataclass(frozen=True)
class UncertaintyRun:
    """The draws of a review under uncertainty.

    Attributes
    ----------
    inputs : StudyInputs
    design : Design
    trains : tuple of str
        Baseline first.
    records : tuple of dict
        One journal record per draw, in draw order: ``outputs`` (train -> :func:`output_key` -> value) or
        ``error``.
    executor : str
    journal : Path or None
    resumed : int
        Draws found already done in the journal.
    """

    inputs: StudyInputs
    design: Design
    trains: tuple[str, ...]
    records: tuple[dict[str, Any], ...]
    executor: str
    journal: Path | None
    resumed: int
    until: str | None = None


RECORD_FORMAT = 2
"""Version of a draw's record (2: unit-suffixed output keys); part of the fingerprint, so that a journal of
another format is never resumed."""


def run_fingerprint(inputs: StudyInputs, trains: tuple[str, ...], n: int, seed: int, paired: bool,
                    until: str | None) -> str:
    """Hash of everything a draw's result depends on (the journal of another run is never mixed in).

    Parameters
    ----------
    inputs : StudyInputs
    trains : tuple of str
    n, seed : int
        Design size and seed.
    paired : bool
    until : str or None
        Last step run.
    """
    import ipeep

    payload = [inputs.fingerprint(), list(trains), n, seed, paired, until, ipeep.__version__, RECORD_FORMAT]
    return hashlib.sha256(json.dumps(payload).encode()).hexdigest()


def journal_for(report_dir: str | Path, fingerprint: str) -> Path:
    """The journal of a run, beside the report folder and named by the run's fingerprint.

    Parameters
    ----------
    report_dir : str or Path
        The report folder.
    fingerprint : str
        :func:`run_fingerprint` of the run.
    """
    report_dir = Path(report_dir)
    return report_dir.with_name(f"{report_dir.name}.{JOURNAL_PREFIX}-{fingerprint[:12]}.jsonl")


MAX_DRAWS = 100_000
"""Most draws one run may take: each draw runs the review's models for every train (seconds of work), so this is
days of a workstation's time, and its design and results stay well within a workstation's memory."""
MAX_SEED = 2**63 - 1
"""Largest seed of the design (seeds are non-negative integers, :func:`numpy.random.default_rng`)."""


def check_draws(n: Any, seed: Any, *, names: tuple[str, str] = ("n", "seed")) -> tuple[int, int]:
    """The number of draws and the seed checked (:mod:`ipeep.arguments`): whole numbers in [1,
    :data:`MAX_DRAWS`] and [0, :data:`MAX_SEED`]; ``names`` are the parameters' (or options') names for the
    message."""
    from ipeep import arguments

    return (arguments.integer(n, names[0], low=1, high=MAX_DRAWS),
            arguments.integer(seed, names[1], low=0, high=MAX_SEED))


def run_uncertainty(loaded: LoadedStudy, n: int, *, seed: int = 0, candidates: list[str] | None = None,
                    executor: Any = None, journal: str | Path | None = None, report_dir: str | Path | None = None,
                    paired: bool = True, until: str | None = None,
                    progress: Callable[[int], None] | None = None) -> UncertaintyRun:
    """Review ``n`` Latin-hypercube draws of a study's uncertain inputs.

    Parameters
    ----------
    loaded : LoadedStudy
        The study (:func:`ipeep.io.study.load_study`).
    n : int
        Number of draws, 1 to :data:`MAX_DRAWS`.
    seed : int
        Seed of the design, a non-negative integer.
    candidates : list of str, optional
        Review only these candidates (the baseline always).
    executor : Executor, optional
        Where draws run (:func:`ipeep.sweep.executors.make_executor`); default in this process.
    journal : str or Path, optional
        Journal file (JSON lines): draws found there are not run again, new ones are added as they finish.
    report_dir : str or Path, optional
        Keep the journal beside this report folder, named by the run's fingerprint (:func:`journal_for`), when
        ``journal`` is not given.
    paired : bool
        One draw of each shared (study, corridor) input for every train.
    until : str, optional
        Last step of figure 2-1 to run (:func:`ipeep.review.process.steps_until`); default all.
    progress : callable, optional
        Called with the number of draws finished by each completed chunk.

    Raises
    ------
    InputError
        Bad uncertainty entries, an unknown candidate, or a journal held by another run.
    """
    from ipeep import arguments
    from ipeep.review.process import steps_until
    from ipeep.sweep.executors import InProcessExecutor, chunked, default_chunk_size
    from ipeep.sweep.store import Journal

    arguments.instance(loaded, "loaded", LoadedStudy, "a loaded study (ipeep.load_study(path))")
    n, seed = check_draws(n, seed)
    names = [t.name for t in loaded.candidates]
    if candidates:
        unknown = [c for c in candidates if c not in names]
        if unknown:
            raise InputError(f"no candidate named {unknown} in the study; candidates are {sorted(names)}",
                             field="candidates", file=str(loaded.path))
        names = [c for c in names if c in candidates]
    steps_until(until)
    trains = (loaded.baseline.name, *names)
    inputs = study_inputs(loaded)
    design = make_design(inputs, list(trains), n, seed=seed, paired=paired)
    context = DrawContext(loaded, inputs, design, trains, until)
    executor = executor if executor is not None else InProcessExecutor()
    fingerprint = run_fingerprint(inputs, trains, n, seed, paired, until)
    if journal is None and report_dir is not None:
        journal = journal_for(report_dir, fingerprint)
    records: dict[str, dict[str, Any]] = {}
    store = Journal(journal, fingerprint) if journal is not None else None
    try:
        if store is not None:
            records.update({k: r for k, r in store.records.items() if 0 <= r.get("index", -1) < n})
        resumed = len(records)
        todo = [(i, design.draw(i)) for i in range(n) if f"draw-{i}" not in records]
        if todo:
            size = default_chunk_size(len(todo), executor.workers)
            for done in executor.map_unordered(evaluate_chunk, context, chunked(todo, size)):
                if store is not None:
                    store.append(done)
                records.update({r["id"]: r for r in done})
                if progress is not None:
                    progress(len(done))
    finally:
        if store is not None:
            store.close()
    ordered = tuple(sorted(({k: v for k, v in r.items() if k != "type"} for r in records.values()),
                           key=lambda r: r["index"]))
    return UncertaintyRun(inputs, design, trains, ordered, executor.description,
                          Path(journal) if journal is not None else None, resumed, until)
