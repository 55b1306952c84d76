"""``ipeep review``: the review process of figure 2-1 and its report."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ipeep.cliutil import JsonOption, Units, UnitsOption, command, console, input_path, interactive, output_path


def register(app: typer.Typer) -> None:
    """Add ``ipeep review`` to the application."""
    app.command("review")(review)


@command
def review(
    study: Annotated[str | None, typer.Argument(help="study file or bundled study name; default: the bundled NEC "
                                                    "study")] = None,
    out: Annotated[Path | None, typer.Option("-o", "--out", help="report folder (default ./ipeep-review-<study>)",
                                             callback=output_path("--out", whole_folder=True))] = None,
    candidate: Annotated[list[str] | None, typer.Option("--candidate", help="review only this candidate "
                                                        "(repeatable)")] = None,
    force: Annotated[bool, typer.Option("--force", help="write the report into a folder that holds other files, "
                                        "beside them (they are never touched)")] = False,
    units: UnitsOption = Units.us,
    json_path: JsonOption = None,
    uncertainty: Annotated[int | None, typer.Option(
        "--uncertainty", metavar="N", min=1, help="also review N Latin-hypercube draws of the uncertain inputs: "
        "each cell gets its median, 5-95 % interval and the probability of its verdict (resumable; at most "
        "100,000)")] = None,
    seed: Annotated[int, typer.Option("--seed", help="seed of the uncertainty draws (a non-negative integer)")] = 0,
    scheduler: Annotated[str | None, typer.Option("--scheduler", help="run the draws on this Dask scheduler "
                                                  "(tcp://host:8786) instead of the local process pool")] = None,
) -> None:
    """Review candidate trainsets against the corridor's baseline on every criterion of table 2-1."""
    from ipeep.report.pool import FigurePool
    from ipeep.review import FIGURES_MODULE

    if uncertainty is not None:  # before the long review: a bad option is refused at once
        from ipeep.sweep.executors import check_scheduler
        from ipeep.uncertainty.draws import check_draws

        check_draws(uncertainty, seed, names=("--uncertainty", "--seed"))
        if scheduler is not None:
            check_scheduler(scheduler, "--scheduler")

    # the figures' workers start first, before this process imports the models (they draw from plain copies of
    # the results and never import them) and before the progress bar's thread: they import matplotlib while this
    # process loads the study and runs the models
    with FigurePool(FIGURES_MODULE) as pool:
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

        from ipeep.io.output import check_output_folder, write_bytes_atomic
        from ipeep.io.study import load_study
        from ipeep.report.render import REPORT_FILES, figure_file, write_report
        from ipeep.review.build import FigureStarter, build_document, figure_names
        from ipeep.review.process import review_study, step_count, train_count

        study_path = input_path(study if study is not None else "nec", "studies")
        loaded = load_study(study_path)
        out_dir = out if out is not None else Path(f"ipeep-review-{study_path.stem}")
        drawn = figure_names(train_count(loaded, candidate), uncertainty is not None)
        check_output_folder(out_dir, force=force, names=REPORT_FILES, may_write=map(figure_file, drawn))
        with Progress(TextColumn("{task.description:<55}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                      TimeElapsedColumn(), disable=not interactive(), transient=True) as bar:
            task = bar.add_task("reviewing", total=step_count(loaded, candidate))
            started = FigureStarter(pool)  # each train's ride figure is drawn while the next train's models run
            result = review_study(loaded, candidates=candidate, on_train=started,
                                  progress=lambda label: bar.update(task, advance=1, description=label))
            summary = None
            if uncertainty is not None:
                from ipeep.uncertainty import review_uncertainty

                draws = bar.add_task(f"{uncertainty} draws under uncertainty", total=uncertainty)
                summary = review_uncertainty(result, uncertainty, seed=seed, scheduler=scheduler,
                                             report_dir=out_dir, candidates=candidate,
                                             progress=lambda k: bar.update(draws, advance=k))
            bar.update(task, description="writing the report")
            document = build_document(result, units.value, summary, figures=pool, started=started)
            folder = write_report(document, out_dir, force=force)
    if json_path is not None:  # the report's own JSON, serialised once
        write_bytes_atomic(json_path, (folder / "report.json").read_bytes())
    console.print(f"review of {loaded.study.name!r}: {len(result.trains)} trainsets -> {folder / 'report.html'}",
                  highlight=False)
    from rich.table import Table

    summary = Table("measure", *document.columns, title="summary (table 2-1; the full matrix is in the report)",
                    title_justify="left")
    for row in document.matrix:
        if row.measure.startswith(("Run time", "Schedule goal", "Life-cycle cost")):
            summary.add_row(row.measure, *(c.text if c.verdict in ("baseline", "", c.text)
                                           else f"{c.text} ({c.verdict})" for c in row.cells))
    console.print(summary)
