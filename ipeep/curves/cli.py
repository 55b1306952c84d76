"""``ipeep curve-speeds``: the curve table of sec. B.5 with the limiting speed of each curve flagged."""

from __future__ import annotations

import math
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer
from rich import box
from rich.console import Console
from rich.table import Table

from ipeep.cliutil import JsonOption, Units, UnitsOption, command, console, load_as, output_option
from ipeep.curves.table import CRITERIA, CurveTable, curve_label, curve_table
from ipeep.curves.unbalance import UNBALANCES_M
from ipeep.model.corridor import Corridor
from ipeep.model.trainset import Trainset
from ipeep.units import convert


class Limit(StrEnum):
    loose = "loose"
    strict = "strict"
    in825 = "8.25in"


def _scale(kind: str, units: str) -> tuple[float, str]:
    return convert(1.0, kind, units)


def _speed_cell(value: float, flagged: bool, factor: float) -> str:
    if not math.isfinite(value):
        return "-"
    text = f"{value * factor:.1f}"
    return f"[bold yellow]{text}*[/]" if flagged else text


def _vehicle_table(table: CurveTable, i: int, units: str) -> Table:
    """One vehicle's rows of sec. B.5; the limiting speed of each curve is starred (U3/U6 when the unbalance
    limits at 3 or 6 in, otherwise a column of the permitted unbalance's speed is added)."""
    vehicle = table.vehicles[i]
    v_f, v_u = _scale("speed", units)
    x_f, x_u = _scale("distance", units)
    e_f, e_u = _scale("small_length", units)
    title = (f"{vehicle.label} on {table.corridor}: {'active' if vehicle.active else 'passive'}, "
             f"U permitted {vehicle.permitted_unbalance_m * e_f:.1f} {e_u}, speeds in {v_u}, * limiting")
    out = Table(title=title, title_justify="left", box=box.SIMPLE_HEAD, pad_edge=False)
    standard = [k for k, u in enumerate(UNBALANCES_M) if math.isclose(u, vehicle.permitted_unbalance_m)]
    columns = ["curve", f"at {x_u}", "D deg" if units == "us" else "R m", f"E {e_u}", "U0", "U3", "U6"]
    columns += [] if standard else ["Uperm"]
    columns += ["1/3", "0.1g" if math.isclose(table.g_max, 0.1) else f"{table.g_max:g}g", "track", "limit"]
    for name in columns:
        out.add_column(name, justify="left" if name == "curve" else "right", no_wrap=True)
    for j, c in enumerate(table.curves):
        crit = CRITERIA[int(table.limiting_criterion[i, j])]
        curv = f"{math.degrees(c.degree_rad):.2f}" if units == "us" else f"{c.radius_m:,.0f}"
        u = [_speed_cell(table.unbalance_speeds_m_per_s[k, j], crit == "unbalance" and [k] == standard, v_f)
             for k in range(len(UNBALANCES_M))]
        perm = [] if standard else [_speed_cell(table.permitted_speed_m_per_s[i, j], crit == "unbalance", v_f)]
        rest = [_speed_cell(table.one_third_speed_m_per_s[i, j], crit == "one-third rule", v_f),
                _speed_cell(table.passenger_speed_m_per_s[i, j], crit == "passenger acceleration", v_f),
                _speed_cell(table.track_speed_m_per_s[j], crit == "track", v_f)]
        out.add_row(curve_label(c, j), f"{c.start * x_f:.2f}", curv, f"{c.superelevation * e_f:.1f}", *u, *perm,
                    *rest, f"{table.limiting_speed_m_per_s[i, j] * v_f:.1f}")
    return out


def _lowest_table(table: CurveTable, units: str) -> Table:
    v_f, v_u = _scale("speed", units)
    x_f, x_u = _scale("distance", units)
    out = Table(title=f"Lowest restrictive speed per curve ({v_u}), for the TPC", title_justify="left",
                box=box.SIMPLE_HEAD, pad_edge=False)
    for name in ("#", "curve", f"from ({x_u})", f"to ({x_u})", "speed", "criterion", "vehicle"):
        out.add_column(name, justify="right" if name in ("#", "speed") or name.startswith(("from", "to")) else "left")
    for j, r in enumerate(table.restrictions()):
        who = table.vehicles[table.lowest_vehicle[j]].label
        out.add_row(str(j + 1), curve_label(table.curves[j], j), f"{r.start_m * x_f:.2f}", f"{r.end_m * x_f:.2f}",
                    f"{r.speed_m_per_s * v_f:.1f}", table.lowest_criterion(j), who)
    return out


def _print(table: Table) -> None:
    """Print a table at its natural width: truncated numbers are worse than lines the terminal wraps."""
    natural = console.measure(table, options=console.options.update_width(1000)).maximum
    if natural <= console.width:
        console.print(table)
        return
    wide = Console(width=natural, force_terminal=console.is_terminal, no_color=console.no_color)
    wide.print(table, crop=False)


def curve_speeds(
    files: Annotated[list[Path], typer.Argument(help="TRAIN... ROUTE: one or more trainset files, then a corridor",
                                                metavar="TRAIN... ROUTE")],
    json_path: JsonOption = None,
    csv_path: output_option("--csv", "write one SI row per curve and vehicle to PATH") = None,
    units: UnitsOption = Units.us,
    limit: Annotated[Limit, typer.Option("--limit", help="one-third rule reading: loose (10 in), strict "
                                                         "(28.25 in / 3), 8.25in")] = Limit.loose,
    g_max: Annotated[float, typer.Option("--g-max", help="passenger lateral acceleration limit [g]")] = 0.1,
    passenger: Annotated[bool, typer.Option("--passenger/--no-passenger",
                                            help="also restrict to the passenger acceleration speed")] = False,
) -> None:
    """Curve speed restrictions (appendix B): unbalance, one-third rule, passenger comfort, track; the most
    restrictive flagged, and the lowest over all trains per curve."""
    from ipeep import arguments
    from ipeep.errors import InputError
    from ipeep.io.output import write_csv_atomic, write_json_atomic

    if len(files) < 2:
        raise InputError("give at least one TRAIN file and a ROUTE file")
    g_max = arguments.number(g_max, "--g-max", low=0.0, high=1.0, low_open=True)
    trains = [load_as(path, Trainset) for path in files[:-1]]
    corridor = load_as(files[-1], Corridor)
    with arguments.reported_in(files[-1], files[:-1]):
        table = curve_table(trains, corridor, limit=limit.value, g_max=g_max, include_passenger=passenger)
        if not table.curves:
            console.print(f"{corridor.name}: no curves", highlight=False)
        else:
            for i in range(len(table.vehicles)):
                _print(_vehicle_table(table, i, units.value))
            _print(_lowest_table(table, units.value))
    if json_path is not None:
        write_json_atomic(json_path, table.to_dict())
    if csv_path is not None:
        header, rows = table.csv_rows()
        write_csv_atomic(csv_path, header, rows)


def register(app: typer.Typer) -> None:
    """Add ``ipeep curve-speeds`` to the application."""
    app.command("curve-speeds")(command(curve_speeds))
