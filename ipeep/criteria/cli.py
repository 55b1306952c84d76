"""``ipeep check TRAIN ROUTE``: compatibility (sec. 2.2 a-j), crashworthiness (sec. 2.10) and the
modifications a foreign train would need (sec. 2.9)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ipeep.cliutil import JsonOption, Units, UnitsOption, command, console, load_as
from ipeep.model import Corridor, Trainset
from ipeep.units import display

_STYLE = {"pass": "green", "fail": "red", "unknown": "yellow"}


def check(
    train: Annotated[Path, typer.Argument(help="trainset file")],
    route: Annotated[Path, typer.Argument(help="corridor file")],
    json_path: JsonOption = None,
    units: UnitsOption = Units.us,
) -> None:
    """Check a trainset against a corridor: compatibility items a-j, table 2-4 strength, modifications."""
    from ipeep.arguments import reported_in
    from ipeep.criteria import assess_crashworthiness, check_compatibility, modify_for_north_america
    from ipeep.io.output import write_json_atomic

    trainset = load_as(train, Trainset)
    corridor = load_as(route, Corridor)
    with reported_in(route, train):
        compat = check_compatibility(trainset, corridor)
        crash = assess_crashworthiness(trainset)
        modified, mods = modify_for_north_america(trainset, corridor)
    if json_path is not None:
        write_json_atomic(json_path, {
            "compatibility": compat.to_dict(), "crashworthiness": crash.to_dict(),
            "modifications": [m.to_dict() for m in mods],
            "modified_empty_mass_kg": modified.empty_mass_kg, "empty_mass_kg": trainset.empty_mass_kg})

    table = Table(title=f"{trainset.name} on {corridor.name}: compatibility (sec. 2.2)")
    for col in ("item", "criterion", "status", "note"):
        table.add_column(col)
    for c in compat.checks:
        table.add_row(c.item, c.title, f"[{_STYLE[c.status.value]}]{c.status.value}[/]", c.note)
    console.print(table)
    console.print(f"Crashworthiness (table 2-4, train {display(crash.train_empty_mass_kg, 'mass', units.value)}, "
                  f"{crash.weight_class}): [{_STYLE[crash.status.value]}]{crash.status.value}[/]", highlight=False)
    for key, checks in crash.checks.items():
        failed = [c.title for c in checks if c.status.value != "pass"]
        data = 100 * crash.completeness[key]
        console.print(f"  {key}: table 2-5 data {data:.0f} % complete"
                      + (f"; not met or unknown: {', '.join(failed)}" if failed else "; all met"), highlight=False)
    if mods:
        console.print(f"Modifications for North American operation (sec. 2.9): empty mass "
                      f"{display(trainset.empty_mass_kg, 'mass', units.value)} -> "
                      f"{display(modified.empty_mass_kg, 'mass', units.value)}", highlight=False)
        for m in mods:
            mass = f" (+{display(m.train_added_mass_kg, 'mass', units.value, 2)})" if m.train_added_mass_kg else ""
            flag = "" if m.resolved else " [red]redesign needed[/]"
            console.print(f"  {m.area}. {m.title}{mass}: {m.description}{flag}", highlight=False)
    else:
        console.print("No modifications needed for North American operation (sec. 2.9).")


def register(app: typer.Typer) -> None:
    """Add ``ipeep check`` to the application."""
    app.command("check")(command(check))
