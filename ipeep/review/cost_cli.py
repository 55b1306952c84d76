"""``ipeep cost STUDY``: patronage, fleet and life-cycle cost of every trainset of a study (sec. 2.4, 2.8), the cost
branch of the review process (figure 2-1) run alone."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.table import Table

from ipeep.cliutil import JsonOption, Units, UnitsOption, command, console, input_path
from ipeep.errors import InputError
from ipeep.units import convert

MILLION = 1e6


def cost(
    study: Annotated[str, typer.Argument(help="study file or bundled study name (corridor, baseline, candidates, "
                                              "economics)")],
    json_path: JsonOption = None,
    units: UnitsOption = Units.us,
) -> None:
    """Patronage, fleet size and life-cycle cost of the baseline and each candidate of a study.

    The trainsets go through the cost branch of figure 2-1 exactly as ``ipeep review`` takes them: foreign
    trainsets modified for North American operation (sec. 2.9), curve speeds (appendix B), the performance run,
    then patronage, fleet and cost.
    """
    from ipeep.economics.study import StudyCost
    from ipeep.io.output import write_json_atomic
    from ipeep.io.study import load_study
    from ipeep.review.process import review_study

    loaded = load_study(input_path(study, "studies"))
    if loaded.corridor.service is None:
        raise InputError("the corridor needs a service block (trains per day, patronage) for the cost analysis",
                         field="service", file=str(loaded.files["corridor"]))
    review = review_study(loaded, until="patronage, fleet and cost")
    result = StudyCost(study=loaded.study.name, corridor=loaded.corridor.name,
                       trainsets=tuple(t.objects["cost"] for t in review.trains))
    if json_path is not None:
        write_json_atomic(json_path, result.to_dict())
    _print(result, units.value)


def _print(result, units: str) -> None:
    per, per_unit = convert(1.0, "money_per_distance", units)
    table = Table(title=f"{result.study}: demand, fleet and life-cycle cost (sec. 2.4, 2.8)")
    table.add_column("")
    for t in result.trainsets:
        table.add_column(t.name, justify="right")

    def row(label: str, values: list[str]) -> None:
        table.add_row(label, *values)

    ts = result.trainsets
    row("schedule time (h:min)", [f"{round(t.schedule_time_s / 60) // 60}:{round(t.schedule_time_s / 60) % 60:02d}"
                                  for t in ts])
    row("schedule time decrease (%)", [f"{t.patronage.schedule_time_decrease_percent:.1f}" for t in ts])
    row("patronage increase (%)", [f"{t.patronage.patronage_increase_percent:.1f}" for t in ts])
    row("corridor patronage (per year)", [f"{t.patronage.candidate_patronage_per_year:,.0f}" for t in ts])
    row("trains in service", [str(t.fleet.trains_in_service) for t in ts])
    row("units per train", [str(t.fleet.units_per_train) for t in ts])
    row("seats per train", [str(t.fleet.seats_per_train) for t in ts])
    row("fleet (units incl. spares)", [f"{t.fleet.fleet_units} ({t.fleet.spare_units} spare)" for t in ts])
    row("vehicles bought", [str(t.fleet.vehicle_count) for t in ts])
    for name, key in (("maintenance, year 1 ($M)", "maintenance"), ("energy, year 1 ($M)", "energy"),
                      ("crew, year 1 ($M)", "crew")):
        row(name, [f"{t.first_year_usd[key] / MILLION:.2f}" for t in ts])
    row("capital ($M)", [f"{t.lcc.capital.total_usd / MILLION:.1f}" if t.lcc else "n/a" for t in ts])
    row("of which tariffs ($M)", [f"{t.lcc.capital.tariffs_usd / MILLION:.1f}" if t.lcc else "n/a" for t in ts])
    row("net present value ($M)", [f"{t.lcc.npv_usd / MILLION:.1f}" if t.lcc else "n/a" for t in ts])
    row(f"cost per seat-{per_unit.split('/')[-1].strip()} (cents)",
        [f"{100 * t.lcc.cost_usd_per_seat_m * per:.2f}" if t.lcc else "n/a" for t in ts])
    console.print(table)
    for t in ts:
        if t.missing:
            console.print(f"[yellow]{t.name}[/]: no life-cycle cost, missing {', '.join(t.missing)}", highlight=False)
        elif t.sensitivity is not None:
            top = "; ".join(f"{r.label} {r.npv_low_usd / MILLION:.1f} to {r.npv_high_usd / MILLION:.1f}"
                            for r in t.sensitivity.rows[:3])
            console.print(f"{t.name}: NPV ($M) most sensitive to {top}", highlight=False)


def register(app: typer.Typer) -> None:
    """Add ``ipeep cost`` to the application."""
    app.command("cost")(command(cost))
