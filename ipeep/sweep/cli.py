"""``ipeep sweep PLAN.yaml -o results.parquet``: parameter studies, local by default, on Dask when asked."""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ipeep.cliutil import JsonOption, Units, UnitsOption, command, console, input_path, output_path
from ipeep.errors import InputError
from ipeep.sweep.store import JOURNAL_SUFFIX

MAX_ERRORS_SHOWN = 5


@command
def sweep(
    plan: Annotated[Path, typer.Argument(help="sweep plan file (kind: sweep) or bundled plan name")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="results table, .csv or .parquet",
                                                callback=output_path("--output", JOURNAL_SUFFIX))] = None,
    workers: Annotated[int | None, typer.Option("--workers", help="processes of the local pool (default: cores; at "
                                                "most 4 per core)")] = None,
    in_process: Annotated[bool, typer.Option("--in-process", help="run every case in this process")] = False,
    scheduler: Annotated[str | None, typer.Option("--scheduler", help="Dask scheduler address, tcp://host:8786")]
    = None,
    local_cluster: Annotated[int | None, typer.Option("--local-cluster", help="start a Dask LocalCluster of N "
                                                      "workers")] = None,
    chunk_size: Annotated[int | None, typer.Option("--chunk-size", help="cases per unit of parallel work")] = None,
    restart: Annotated[bool, typer.Option("--restart", help="discard the journal and run every case again")]
    = False,
    retry_failed: Annotated[bool, typer.Option("--retry-failed", help="run again the cases that failed")] = False,
    summary_dir: Annotated[Path | None, typer.Option("--summary", help="write summary tables and plots to DIR",
                                                     callback=output_path("--summary", whole_folder=True))] = None,
    dry_run: Annotated[bool, typer.Option("--dry-run", help="check the plan as ipeep validate does (its baseline "
                                          "case run once), list the cases and run no other")] = False,
    force: Annotated[bool, typer.Option("--force", help="write the --summary files into a folder that holds other "
                                        "files, beside them (they are never touched)")] = False,
    json_path: JsonOption = None,
    units: UnitsOption = Units.us,
) -> None:
    """Run a parameter study: every case of the plan's axes, resumable, results written as cases finish.

    The results table and --json hold the outputs as the models give them (SI, unit-suffixed names); the
    printed summary, the Markdown summary and the plots show outputs whose names carry a unit in the US or
    SI display units of --units.
    """
    from ipeep.io.output import check_output_folder, write_json_atomic
    from ipeep.sweep.display import axis_display, output_display
    from ipeep.sweep.executors import PoolExecutor, make_executor
    from ipeep.sweep.plan import expand, load_plan
    from ipeep.sweep.runner import run_sweep
    from ipeep.sweep.store import check_output
    from ipeep.sweep.summary import SUMMARY_FILES, summarize, write_summary

    plan = input_path(plan, "sweeps")
    if dry_run:  # what ipeep validate checks (base files, axis paths, the cases' inputs), then the cases listed
        from ipeep.sweep.check import check_plan

        cases = expand(check_plan(plan), file=str(plan))
        for case in cases:
            console.print(f"{case.id}  {'baseline' if case.baseline else case.overrides}", highlight=False,
                          markup=False)
        console.print(f"{len(cases)} cases")
        if json_path is not None:
            write_json_atomic(json_path, {"cases": [{"id": c.id, "overrides": c.overrides} for c in cases]})
        return
    if output is None:
        raise InputError("name the results file with -o results.csv (or .parquet)", field="output")
    check_output(output)
    if summary_dir is not None:
        check_output_folder(summary_dir, force=force, names=SUMMARY_FILES)
    with contextlib.ExitStack() as stack:
        executor = None
        if scheduler is not None or local_cluster is not None or in_process:
            executor = stack.enter_context(make_executor(in_process=in_process, scheduler=scheduler,
                                                         local_cluster=local_cluster))
        elif workers is not None:
            executor = stack.enter_context(PoolExecutor(workers))
        result = run_sweep(plan, output, executor=executor, chunk_size=chunk_size, restart=restart,
                           retry_failed=retry_failed, progress=True)
    summary = summarize(result.columns, result.rows, result.axes, result.outputs)
    console.print(f"{result.total} cases on {result.executor}: {result.computed} computed, {result.skipped} "
                  f"already in the journal, {result.failed} failed -> {result.output}", highlight=False)
    table = Table("output", "unit", "n", "mean", "min", "p50", "max", "baseline", title="outputs over the cases")
    for s in summary.stats:
        shown = output_display(s["output"], units.value)
        table.add_row(s["output"], shown.unit, str(s["n"]),
                      *(_fmt(s.get(k), shown.scale) for k in ("mean", "min", "p50", "max", "baseline")))
    console.print(table)
    errors = list(dict.fromkeys(r[-1] for r in result.rows if r[-1] is not None))
    for message in errors[:MAX_ERRORS_SHOWN]:
        console.print(f"  failed: {message}", highlight=False, markup=False)
    if len(errors) > MAX_ERRORS_SHOWN:
        console.print(f"  ... {len(errors) - MAX_ERRORS_SHOWN} more distinct errors (see the error column)")
    if summary_dir is not None:
        shown = {a.path: axis_display(a, plan) for a in load_plan(plan).axes}
        written = write_summary(summary_dir, result.columns, result.rows, result.axes, result.outputs,
                                units=units.value, axis_shown=shown, force=force)
        console.print(f"summary: {len(written)} files in {summary_dir}", highlight=False)
    if json_path is not None:
        write_json_atomic(json_path, {**result.to_dict(), "summary": summary.to_dict()})


def _fmt(value: float | None, scale: float = 1.0) -> str:
    return "" if value is None else f"{value * scale:,.4g}"


def register(app: typer.Typer) -> None:
    """Add ``ipeep sweep`` to the application."""
    app.command("sweep")(sweep)
