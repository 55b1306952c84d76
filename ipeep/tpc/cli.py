"""CLI commands of the train performance calculator: ``ipeep run TRAIN ROUTE`` (figure A-3 summary)."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from ipeep.cliutil import (
    JsonOption,
    Units,
    UnitsOption,
    command,
    console,
    load_as,
    output_option,
)
from ipeep.model.corridor import Corridor
from ipeep.model.trainset import Trainset
from ipeep.units import display, display_intensity, parse_quantity


class Mode(StrEnum):
    min_time = "min-time"
    time_allowance = "time-allowance"


def run(
    train: Annotated[Path, typer.Argument(help="trainset file (YAML/JSON/TOML) or bundled trainset name")],
    route: Annotated[Path, typer.Argument(help="corridor file or bundled corridor name")],
    json_path: JsonOption = None,
    csv_path: output_option("--csv", "write the trajectory (SI columns) to PATH") = None,
    every: Annotated[str | None, typer.Option("--every", help="with --csv: rows every N s or N m, e.g. '1 s' or "
                                                              "'100 m' (default the integrator's nodes)")] = None,
    plot_dir: output_option("--plot", "write speed, power, capability and energy plots (PNG) into DIR", folder=True)
    = None,
    step: Annotated[float, typer.Option("--step", help="nominal time step [s] at the speed limit")] = 2.0,
    units: UnitsOption = Units.us,
    civil_only: Annotated[bool, typer.Option("--civil-only", help="ignore the appendix-B curve speeds")] = False,
    load_factor: Annotated[float | None, typer.Option("--load-factor", help="passenger load factor (0-1.5)")] = None,
    mode: Annotated[Mode, typer.Option("--mode", help="min-time or time-allowance")] = Mode.min_time,
    target_time: Annotated[str | None, typer.Option("--target-time", help="with --mode time-allowance: run time to "
                                                                     "meet, e.g. '2.9 h'")] = None,
    coast_ratio: Annotated[float, typer.Option("--coast-ratio", help="min-time: coast ahead of braking once the "
                                                                     "braking curve reaches this fraction (0-1) "
                                                                     "of the limit (0: never)")] = 0.0,
) -> None:
    """Run a trainset over a corridor (appendix A) and print the figure A-3 summary."""
    from ipeep import arguments
    from ipeep.errors import InputError
    from ipeep.io.output import write_json_atomic
    from ipeep.tpc import simulate
    from ipeep.tpc.run import CONTROL_BOUNDS, check_step_and_load_factor

    step, load_factor = check_step_and_load_factor(step, load_factor, ("--step", "--load-factor"))
    low, high, _ = CONTROL_BOUNDS["coast_ratio"]
    coast_ratio = arguments.number(coast_ratio, "--coast-ratio", low=low, high=high)
    target = None
    if mode is Mode.time_allowance:
        if target_time is None:
            raise InputError("--mode time-allowance needs --target-time", field="--target-time")
        target = parse_quantity(target_time, "time", "--target-time")
    elif target_time is not None:
        raise InputError("a run time to meet needs --mode time-allowance (min-time runs as fast as it can)",
                         field="--target-time")
    if mode is Mode.time_allowance and coast_ratio:
        raise InputError("--coast-ratio applies to --mode min-time (time-allowance chooses its own coasting)",
                         field="--coast-ratio")
    trainset = load_as(train, Trainset)
    corridor = load_as(route, Corridor)
    control: dict[str, float] = {"coast_ratio": coast_ratio} if mode is Mode.min_time and coast_ratio else {}
    with arguments.reported_in(route, train):
        restrictions = []
        if not civil_only and corridor.curves:
            from ipeep.curves import curve_restrictions

            restrictions = curve_restrictions(trainset, corridor)
        result = simulate(trainset, corridor, restrictions=restrictions, load_factor=load_factor, step_s=step,
                          mode=mode.value.replace("-", "_"), target_run_time_s=target, **control)
    _print(result, units.value, mode=mode.value, curve_restrictions=len(restrictions))
    if json_path is not None:
        write_json_atomic(json_path, result.to_dict())
    if csv_path is not None:
        from ipeep.io.export import write_run_csv

        write_run_csv(result, csv_path, every)
    if plot_dir is not None:
        from ipeep.tpc.plots import write_plots

        write_plots(result, plot_dir, units=units.value, corridor=corridor)


def _print(result: Any, units: str, *, mode: str, curve_restrictions: int) -> None:
    s, e, i = result.summary, result.energy, result.intensity
    console.print(f"[bold]{s['train']}[/] on [bold]{s['route']}[/]  ({mode}, coast ratio {s['coast_ratio']:.2f}; "
                  f"{curve_restrictions} curve restrictions)", highlight=False)
    head = Table(show_header=False, box=None, pad_edge=False)
    head.add_column(justify="left")
    head.add_column(justify="right")
    minutes, seconds = divmod(round(s["run_time_s"]), 60)
    rows = [
        ("vehicles / powered / motors", f"{s['vehicles']} / {s['powered_vehicles']} / {s['motors']}"),
        ("distance", display(s["distance_m"], "distance", units, 1)),
        ("run time", f"{minutes} min {seconds:02d} s (dwell {s['dwell_time_s']:.0f} s)"),
        ("average speed", display(s["average_speed_m_per_s"], "speed", units, 1)),
        ("top speed", display(s["top_speed_m_per_s"], "speed", units, 1)),
        ("maximum acceleration", display(s["max_acceleration_m_per_s2"], "acceleration", units, 2)),
        ("maximum braking", display(-s["max_deceleration_m_per_s2"], "acceleration", units, 2)),
        display_intensity(i["kwh_per_car_mile"], "kWh", "car-mile", units),
        display_intensity(i["kwh_per_trailing_car_mile"], "kWh", "trailing car-mile", units),
        display_intensity(i["wh_per_gross_ton_mile"], "Wh", "gross ton-mile", units),
        display_intensity(i["wh_per_trailing_ton_mile"], "Wh", "trailing ton-mile", units),
        (display_intensity(0.0, "Wh", "seat-mile", units)[0], "-") if i["wh_per_seat_mile"] is None
        else display_intensity(i["wh_per_seat_mile"], "Wh", "seat-mile", units, 1),
        ("average power", f"{i['average_power_kw']:,.1f} kW"),
        ("peak power", f"{i['peak_power_kw']:,.1f} kW"),
    ]
    if s["propulsion"] == "electric":
        rows.append(("line voltage factor on rated power", f"{s['line_voltage_factor']:.3f}"))
    if i.get("peak_apparent_power_kva") is not None:
        rows += [("peak apparent power (ac line)", f"{i['peak_apparent_power_kva']:,.1f} kVA"),
                 ("reactive energy", f"{i['reactive_energy_kvarh']:,.1f} kvarh"),
                 ("average power factor", f"{i['average_power_factor']:.3f}")]
    for k, v in rows:
        head.add_row(k, v)
    console.print(head)
    table = Table(title="Energy components [kWh]", title_justify="left")
    table.add_column("component")
    table.add_column("kWh", justify="right")
    for key, label in (("net_input", "net input (gross - regenerated)"), ("gross_input", "gross input"),
                       ("regenerated", "recovered through regeneration"),
                       ("regeneration_refused", "refused by the line (in resistors or friction)"),
                       ("potential_energy_reduction", "reduction of potential energy"),
                       ("kinetic_energy_reduction", "reduction of kinetic energy"),
                       ("storage_energy_reduction", "reduction of stored energy"),
                       ("power_conditioner_losses", "lost in power conditioners"), ("motor_losses", "lost in motors"),
                       ("gear_losses", "lost in gear trains"), ("auxiliaries", "consumed by auxiliaries"),
                       ("dynamic_brake_resistors", "dynamic brake resistors"), ("friction_brakes", "friction brakes"),
                       ("storage_losses", "lost transferring into and out of storage"),
                       ("aerodynamic", "aerodynamic"), ("rolling", "rolling"), ("curvature", "curvature")):
        table.add_row(label, f"{round(e[key], 1) + 0.0:,.1f}")  # + 0.0: no "-0.0" for a rounded-away term
    if "fuel_gallons" in e:
        table.add_row("fuel (US gallons)", f"{e['fuel_gallons']:,.1f}")
        table.add_row("fuel energy", f"{e['fuel_energy']:,.1f}")
    table.add_row("ledger residual", f"{result.ledger_residual_kwh:.2e}")
    console.print(table)
    for text in result.assumptions:
        console.print(f"assumed: {text}", highlight=False)
    legs = Table(title="Station to station", title_justify="left")
    for name in ("from", "to", "distance", "running time", "dwell at arrival"):
        legs.add_column(name, justify="left" if name in ("from", "to") else "right")
    for leg in result.segments():
        minutes, seconds = divmod(round(leg["running_time_s"]), 60)
        legs.add_row(leg["from"], leg["to"], display(leg["distance_m"], "distance", units, 1),
                     f"{minutes} min {seconds:02d} s", f"{leg['dwell_s']:.0f} s")
    console.print(legs)


def register(app: typer.Typer) -> None:
    """Add ``ipeep run`` to the application."""
    app.command("run")(command(run))
