"""Run a sweep plan: expand the cases, skip those the journal holds, run the rest, write the table."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ipeep.errors import InputError, Problem
from ipeep.io.loader import dump
from ipeep.sweep.cases import CaseFunction, SweepContext, build_context, case_context, case_inputs, run_chunk
from ipeep.sweep.executors import Executor, InProcessExecutor, PoolExecutor, chunked, default_chunk_size
from ipeep.sweep.plan import FILE_AXES, Case, SweepPlan, expand, load_plan, si_value
from ipeep.sweep.store import Journal, check_output, journal_path, write_table

TINY_PLAN = 8
"""Plans with at most this many cases left run in-process unless an executor is given (no pool start-up)."""


@dataclass(frozen=True)
class SweepResult:
    """What a sweep did and the table it wrote (rows in case order)."""

    output: Path
    journal: Path
    executor: str
    total: int
    computed: int
    skipped: int
    failed: int
    axes: tuple[str, ...]
    outputs: tuple[str, ...]
    columns: tuple[str, ...]
    rows: tuple[tuple[Any, ...], ...]

    def to_dict(self) -> dict[str, Any]:
        return {"output": str(self.output), "journal": str(self.journal), "executor": self.executor,
                "cases": self.total, "computed": self.computed, "skipped": self.skipped, "failed": self.failed,
                "axes": list(self.axes), "outputs": list(self.outputs)}


def check_axes(context: SweepContext, plan: SweepPlan, baseline: dict[str, Any] | None = None) -> None:
    """Refuse axis paths that name no field (a typo would otherwise fail every case alike).

    An axis whose path leads to a value in the base documents (``baseline``, from :func:`base_values`) names a
    field; the others are tried on the base with their first value.
    """
    problems = []
    for i, axis in enumerate(plan.axes):
        if axis.path in FILE_AXES or (baseline is not None and baseline.get(axis.path) is not None):
            continue
        values = axis.values if axis.values is not None else [None]
        try:
            case_inputs(context, {axis.path: values[0]})
        except InputError as exc:
            problems += [Problem(f"{p.message} (axis path {axis.path!r})", f"axes.{i}.path", context.file)
                         for p in exc.problems if p.field == axis.path and p.message.startswith("unknown field")]
    if problems:
        raise InputError(problems)


def base_values(context: SweepContext, plan: SweepPlan) -> dict[str, Any]:
    """The baseline's value of every axis (SI numbers for quantities, text otherwise, None if unset)."""
    roots = {axis.path.split(".", 1)[0] for axis in plan.axes if axis.path not in FILE_AXES}
    docs = {root: dump(getattr(context, root)) for root in sorted(roots)}
    out: dict[str, Any] = {}
    for axis in plan.axes:
        if axis.path in FILE_AXES:
            base = plan.base.trainset if axis.path == "trainset" else plan.base.corridor
            out[axis.path] = base if base is not None else getattr(context, axis.path).name
            continue
        node: Any = docs
        for part in axis.path.split("."):
            if isinstance(node, dict):
                node = node.get(part)
            elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
                node = node[int(part)]
            else:
                node = None
        out[axis.path] = si_value(axis.path, node)
    return out


def results_table(plan: SweepPlan, cases: list[Case], records: dict[str, dict[str, Any]],
                  baseline: dict[str, Any]) -> tuple[tuple[str, ...], tuple[tuple[Any, ...], ...]]:
    """Columns and rows of the results: id, baseline flag, axis values (SI), outputs, error; in case order."""
    axes = [a.path for a in plan.axes]
    columns = ("case_id", "baseline", *axes, *plan.outputs, "error")
    rows = []
    for case in cases:
        rec = records[case.id]
        values = [si_value(p, case.overrides[p]) if p in case.overrides else baseline[p] for p in axes]
        outs = rec.get("outputs") or {}
        rows.append((case.id, case.baseline, *values, *(outs.get(p) for p in plan.outputs), rec.get("error")))
    return columns, tuple(rows)


@contextlib.contextmanager
def _progress(total: int, label: str, enabled: bool) -> Iterator[Callable[[int], None]]:
    """A rich progress bar with rate and time remaining on a terminal; nothing otherwise."""
    if not enabled or total == 0:
        yield lambda n: None
        return
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        ProgressColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )
    from rich.text import Text

    from ipeep.cliutil import err_console

    class RateColumn(ProgressColumn):
        def render(self, task: Any) -> Text:
            speed = task.finished_speed or task.speed
            return Text("" if speed is None else f"{speed:.1f} runs/s", style="progress.data.speed")

    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), RateColumn(),
                  TimeElapsedColumn(), TextColumn("eta"), TimeRemainingColumn(), console=err_console,
                  transient=False) as bar:
        task = bar.add_task(label, total=total)
        yield lambda n: bar.advance(task, n)


def check_baseline(record: dict[str, Any], plan_file: Path) -> None:
    """Refuse a sweep whose baseline case fails (every case would), from the case's record
    (:func:`ipeep.sweep.cases.run_case`)."""
    if record.get("error_kind") == "input":
        raise InputError(f"the baseline case fails: {record['error']}", file=str(plan_file))
    if record.get("error"):
        raise RuntimeError(f"the baseline case fails: {record['error']}")


def run_sweep(plan_file: str | Path, output: str | Path, *, executor: Executor | None = None,
              case_function: CaseFunction | None = None, chunk_size: int | None = None, restart: bool = False,
              retry_failed: bool = False, progress: bool = False) -> SweepResult:
    """Run (or resume) the sweep of a plan file and write its results table.

    Parameters
    ----------
    plan_file : str or Path
        The sweep plan (``kind: sweep``).
    output : str or Path
        ``.csv`` or ``.parquet`` results; the journal is kept beside it.
    executor : Executor, optional
        Where cases run; default a process pool, or in-process when at most ``TINY_PLAN`` cases are left.
        The caller keeps ownership (closes it).
    case_function : callable, optional
        Function of a case's inputs returning its results mapping; default :func:`simulate_case`.
    chunk_size : int, optional
        Cases per unit of parallel work (default: about eight chunks per worker, at most 64 cases).
    restart : bool
        Discard the journal and run every case again.
    retry_failed : bool
        Run again the cases whose journal record is an error.
    progress : bool
        Draw a progress bar (on a terminal only).

    Raises
    ------
    InputError
        A bad plan, an unwritable output, a journal from another base, or a baseline case the model refuses.
    RuntimeError
        The baseline case fails for another reason (every case would).
    """
    from ipeep.cliutil import interactive

    plan_file = Path(plan_file)
    output = Path(output)
    check_output(output)
    plan = load_plan(plan_file)
    context = build_context(plan, plan_file, case_function)
    cases = expand(plan, file=str(plan_file))
    baseline = base_values(context, plan)
    check_axes(context, plan, baseline)
    with Journal(journal_path(output), context.fingerprint(), restart=restart) as journal:
        done = {k: r for k, r in journal.records.items() if not (retry_failed and r.get("error"))}
        todo = [c for c in cases if c.id not in done]
        skipped = len(cases) - len(todo)
        own = executor is None
        if executor is None:
            left = len(todo) - (1 if todo and todo[0].baseline else 0)
            executor = InProcessExecutor() if left <= TINY_PLAN else PoolExecutor()
        try:
            # The baseline case goes first, alone, and its record is journaled before any other: if the model
            # refuses it, every case would fail. The other chunks start at once beside it (no worker waits for
            # it); the baseline's trip, which the cases' cost outputs compare with, reaches the other pool workers
            # when they first need it (cases.CaseCache.baseline_trip), else each runs the baseline once.
            base = todo[0] if todo and todo[0].baseline else None
            rest = todo[1:] if base else todo
            size = chunk_size or default_chunk_size(len(rest), executor.workers)
            chunks = ([[base]] if base else []) + chunked(rest, size)
            early: list[list[dict[str, Any]]] = []
            with _progress(len(cases), f"sweep {plan.name}", progress and interactive()) as advance:
                advance(skipped)
                for records in executor.map_unordered(run_chunk, case_context(context, plan), chunks):
                    if base is not None and records[0]["id"] != base.id:
                        early.append(records)
                        continue
                    if base is not None:
                        check_baseline(records[0], plan_file)
                        base = None
                    for held in [records, *early]:
                        journal.append(held)
                        advance(len(held))
                    early.clear()
        finally:
            if own:
                executor.close()
        columns, rows = results_table(plan, cases, journal.records, baseline)
        write_table(output, columns, rows, journal)
    failed = sum(1 for r in rows if r[-1] is not None)
    return SweepResult(output, journal_path(output), executor.description, len(cases), len(cases) - skipped,
                       skipped, failed, tuple(a.path for a in plan.axes), tuple(plan.outputs), columns, rows)
