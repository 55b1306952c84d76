"""``ipeep curving``: steady-state curving forces and the safety criteria of sec. 2.5 from the command line."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.table import Table

from ipeep.cliutil import JsonOption, UnitsOption, command, console, load_vehicle_or_trainset, output_option
from ipeep.errors import InputError, Problem
from ipeep.units import INCH_M, display, parse_quantity


def _curve_radius(text: str) -> float:
    """Radius [m] from ``"2 deg"`` (US degree of curve) or ``"875 m"``."""
    from ipeep.units import degree_of_curve_to_radius, registry

    try:
        quantity = registry().Quantity(text.strip())
    except Exception:
        raise InputError(f"cannot read curve {text!r}; write e.g. \"2 deg\" or \"875 m\"", field="--curve") from None
    if hasattr(quantity, "dimensionless") and quantity.dimensionless:
        return degree_of_curve_to_radius(parse_quantity(text, "angle", "--curve"))
    radius = parse_quantity(text, "length", "--curve")
    if radius <= 0:
        raise InputError("curve radius must be positive", field="--curve")
    return radius


def _vehicles(path: Path):
    """The vehicles to assess and the trainset (if the file holds one)."""
    from ipeep.model.vehicle import Vehicle

    obj = load_vehicle_or_trainset(path)
    if isinstance(obj, Vehicle):
        return [obj], None
    seen, out = set(), []
    for v in obj.vehicles:
        if v.seats > 0 and v.suspension is not None and v.name not in seen:
            seen.add(v.name)
            out.append(v)
    if not out:
        raise InputError("no passenger-carrying vehicle of the trainset has a suspension block", file=str(path))
    return out, obj


def _criteria_table(assessment, units: str, title: str) -> Table:
    table = Table(title=title)
    for col in ("criterion", "value", "limit", "margin", "where", ""):
        table.add_column(col)
    for c in assessment.criteria:
        if c.name == "track_shift":
            value, limit = display(c.value, "force", units, 0), display(c.limit, "force", units, 0)
        else:
            value, limit = f"{c.value:.3f}", f"{c.limit:.3f}"
        mark = "[green]ok[/]" if c.passed else "[red]FAIL[/]"
        if c.name == assessment.governing.name:
            mark += " (governing)"
        table.add_row(c.name, value, limit, f"{c.margin:+.2f}", f"{c.truck} {c.wheel}", mark)
    return table


def _wheel_table(result, units: str) -> Table:
    from ipeep.curving.truck import WHEELS

    table = Table(title=f"{'leading' if result.leading else 'trailing'} truck wheel/rail forces (on the rail, "
                        "+ outward)")
    for col in ("wheel", "creep lat", "creep long", "flange", "gravity", "lateral", "vertical", "L/V", "load ratio"):
        table.add_column(col)
    lat, lv, ratio = result.lateral_n, result.l_over_v, result.load_ratio
    for i, name in enumerate(WHEELS):
        table.add_row(name, *(display(v, "force", units, 0) for v in (
            result.lateral_creep_n[i], result.longitudinal_creep_n[i], result.flange_n[i], result.gravitational_n[i],
            lat[i], result.vertical_n[i])), f"{lv[i]:.3f}", f"{ratio[i]:.3f}")
    return table


def curving(
    vehicle_file: Annotated[Path, typer.Argument(help="vehicle or trainset file (vehicles need a suspension block)")],
    curve: Annotated[str | None, typer.Option("--curve", help='degree of curve or radius: "2 deg" or "875 m"')] = None,
    superelevation: Annotated[str, typer.Option("--superelevation", help='superelevation, e.g. "4 in"')] = "0 in",
    speed: Annotated[str | None, typer.Option("--speed", help='speed, e.g. "80 mph"')] = None,
    wind: Annotated[bool, typer.Option("--wind/--no-wind", help="15 psf side wind on the carbody")] = True,
    buff: Annotated[str, typer.Option("--buff", help='coupler force, buff positive: "50000 lbf"')] = "0 lbf",
    trailing: Annotated[bool, typer.Option("--trailing", help="print the trailing truck's wheel forces")] = False,
    rail: Annotated[str | None, typer.Option("--rail", help="cwr or bolted (default: the route's, else cwr)")] = None,
    ties: Annotated[str | None, typer.Option("--ties", help="new or compacted (default: route's, else compacted)")]
    = None,
    route: Annotated[Path | None, typer.Option("--route", help="assess every curve of this corridor")] = None,
    sweep: Annotated[bool, typer.Option("--sweep", help="safety map over curvature and unbalance")] = False,
    plot: output_option("--plot", "folder for the sweep's plots", folder=True) = None,
    json_path: JsonOption = None,
    units: UnitsOption = "us",
) -> None:
    """Steady-state curving forces of a two-axle truck and the safety criteria of sec. 2.5 (appendix C)."""
    from ipeep import arguments
    from ipeep.cliutil import input_path, load_as
    from ipeep.curving.safety import check_coupler_force
    from ipeep.io.output import write_json_atomic
    from ipeep.model.corridor import Corridor

    units = getattr(units, "value", units)
    e = parse_quantity(superelevation, "small_length", "--superelevation")
    buff_n = check_coupler_force(parse_quantity(buff, "force", "--buff"), "--buff")
    v_given = parse_quantity(speed, "speed", "--speed") if speed is not None else None
    vehicles, trainset = _vehicles(vehicle_file)
    corridor = load_as(route, Corridor) if route is not None else None
    rail = rail or (corridor.rail if corridor is not None else "cwr")
    ties = ties or (corridor.ties if corridor is not None else "compacted")
    load_factor = trainset.operation.load_factor if trainset is not None else 0.0
    # a problem the models find names its file: the route's for its curves, else the vehicle's (or train's)
    def files(exc: InputError) -> tuple[str, dict[str, str]]:
        route_file = str(input_path(route, "corridors")) if route is not None else None
        by_field = dict.fromkeys(("curves", "effective_gauge", "rail_lateral_stiffness"), route_file) \
            if route_file else {}
        return str(input_path(vehicle_file, "trainsets")), by_field

    with arguments.attributed(files):
        out = _assess_all(vehicles, trainset, corridor, curve, e, v_given, rail, ties, wind, buff_n, load_factor,
                          units, trailing, sweep, plot)
    if json_path is not None:
        write_json_atomic(json_path, out)


def _assess_all(vehicles, trainset, corridor, curve, e, v_given, rail, ties, wind, buff_n, load_factor, units,
                trailing, sweep, plot) -> dict:
    """Assess each vehicle (one curve, or every curve of the route) and print the tables; the JSON data."""
    out: dict = {"vehicles": []}
    for vehicle in vehicles:
        try:
            out["vehicles"].append(_assess_one(vehicle, trainset, corridor, curve, e, v_given, rail, ties, wind,
                                               buff_n, load_factor, units, trailing, sweep, plot))
        except InputError as exc:
            raise _in_vehicle_type(exc, vehicle, trainset) from None
    return out


def _in_vehicle_type(exc: InputError, vehicle, trainset) -> InputError:
    """``exc`` with the fields of the vehicle's own data (``suspension.*``) under its entry of the trainset's
    ``vehicle_types``, where the file holds them."""
    from ipeep.model.vehicle import Vehicle

    key = trainset.type_key(vehicle) if trainset is not None else None
    if key is None:
        return exc
    own = set(Vehicle.model_fields)
    return InputError([Problem(p.message, f"vehicle_types.{key}.{p.field}", p.file)
                       if p.field.split(".")[0] in own else p for p in exc.problems])


def _assess_one(vehicle, trainset, corridor, curve, e, v_given, rail, ties, wind, buff_n, load_factor, units,
                trailing, sweep, plot) -> dict:
    """One vehicle's assessment, printed; its JSON data."""
    from ipeep.curving.safety import assess_curving

    entry: dict = {"vehicle": vehicle.name}
    if corridor is not None:
        entry["curves"] = _route_rows(vehicle, trainset, corridor, v_given, rail, ties, wind, buff_n,
                                      load_factor, units)
    else:
        if curve is None or v_given is None:
            raise InputError("give --curve and --speed (or --route)", field="--curve")
        radius = _curve_radius(curve)
        a = assess_curving(vehicle, radius, e, v_given, rail=rail, ties=ties, wind=wind, buff_force_n=buff_n,
                           load_factor=load_factor)
        if a.wheel_unloaded:
            raise InputError(f"{vehicle.name} overturns at {display(v_given, 'speed', units)} on this curve: a "
                             f"wheel is unloaded (vertical load <= 0), so its L/V has no finite value; check "
                             f"--speed, --superelevation, --buff and suspension.carbody_cg_height", field="--speed")
        console.print(f"[bold]{vehicle.name}[/]: radius {display(radius, 'length', units, 0)}, superelevation "
                      f"{display(e, 'small_length', units, 2)}, speed {display(v_given, 'speed', units)}, "
                      f"unbalance {display(a.unbalance_m, 'small_length', units, 2)} -> [bold]{a.verdict}[/]",
                      highlight=False)
        console.print(_criteria_table(a, units, "curving safety criteria (sec. 2.5)"))
        console.print(_wheel_table(a.results[1 if trailing else 0], units))
        for note in a.results[0].notes:
            console.print(f"note: {note}", highlight=False)
        entry["assessment"] = a.to_dict()
    if sweep:
        entry["safety_map"] = _sweep(vehicle, e, rail, ties, wind, buff_n, corridor, load_factor, plot)
    return entry


def _train_speeds(vehicle, trainset, corridor) -> tuple[list[float], list[str]]:
    """The train's speed in each curve of the corridor and what sets it.

    The curve speeds of appendix B (:func:`ipeep.curves.curve_table`: the lowest restrictive speed of the
    trainset's vehicle types, the speed the performance calculator runs the curve at), capped by the line speed,
    the civil speed limits over the curve body and the train's maximum speed.
    """
    from ipeep.curves import curve_table

    table = curve_table([trainset if trainset is not None else vehicle], corridor)
    speeds, sources = [], []
    for j, c in enumerate(corridor.curves):
        caps = [(float(table.lowest_speed_m_per_s[j]), f"curve speed ({table.lowest_criterion(j)})"),
                (corridor.max_speed, "line speed")]
        caps += [(lim.speed, f"civil limit {lim.reason}".strip()) for lim in corridor.speed_limits
                 if lim.start < c.end and lim.end > c.start]
        if trainset is not None:
            caps.append((trainset.max_speed, "train maximum speed"))
        speed, source = min(caps, key=lambda cap: cap[0])
        speeds.append(speed)
        sources.append(source)
    return speeds, sources


def _route_rows(vehicle, trainset, corridor, v_given, rail, ties, wind, buff_n, load_factor, units) -> list[dict]:
    """Every curve of the corridor at the train's speed there (or at ``v_given``), both trucks assessed."""
    from ipeep.curving.params import curving_params_from_model
    from ipeep.curving.safety import assess_curving
    from ipeep.curving.truck import TruckModel

    if not corridor.curves:
        raise InputError("the corridor has no curves", file="--route")
    params = curving_params_from_model(vehicle, corridor=corridor, load_factor=load_factor)
    models = (TruckModel(params, leading=True), TruckModel(params, leading=False))
    if v_given is not None:
        speeds, sources = [v_given] * len(corridor.curves), ["given"] * len(corridor.curves)
    else:
        speeds, sources = _train_speeds(vehicle, trainset, corridor)
    table = Table(title=f"{vehicle.name} on {corridor.name}")
    for col in ("curve", "radius", "E", "speed", "set by", "unbalance", "verdict", "governing", "margin"):
        table.add_column(col)
    rows = []
    for k, (c, v, source) in enumerate(zip(corridor.curves, speeds, sources, strict=True)):
        name = c.name or f"curve {k + 1}"
        try:
            a = assess_curving(params, c.radius_m, c.superelevation, v, rail=rail, ties=ties, wind=wind,
                               buff_force_n=buff_n, models=models)
        except InputError as exc:  # a problem of this curve's: name it
            raise InputError([Problem(f"{name}: {p.message}", f"curves.{k}", p.file) if not p.field.startswith("--")
                              else p for p in exc.problems]) from None
        if a.wheel_unloaded:
            raise InputError(f"{vehicle.name} overturns in {name} at {display(v, 'speed', units)} ({source}): a "
                             f"wheel is unloaded (vertical load <= 0), so its L/V has no finite value; check the "
                             f"curve's data, --buff and suspension.carbody_cg_height", field=f"curves.{k}")
        table.add_row(name, display(c.radius_m, "length", units, 0),
                      display(c.superelevation, "small_length", units, 2), display(v, "speed", units), source,
                      display(a.unbalance_m, "small_length", units, 2),
                      "[green]safe[/]" if a.safe else "[red]unsafe[/]", a.governing.name, f"{a.governing.margin:+.2f}")
        rows.append({"curve": name, "start_m": c.start, "end_m": c.end, "speed_set_by": source, **a.to_dict()})
    console.print(table)
    return rows


def _sweep(vehicle, e, rail, ties, wind, buff_n, corridor, load_factor, plot) -> dict:
    from ipeep.curving.plots import plot_l_over_v, plot_margin_map
    from ipeep.curving.sweep import safety_map
    from ipeep.units import degree_of_curve_to_radius

    radii = [degree_of_curve_to_radius(math.radians(d)) for d in np.linspace(0.5, 12.0, 40)]
    smap = safety_map(vehicle, radii, np.linspace(0.0, 12.0, 40) * INCH_M, superelevation_m=e, rail=rail, ties=ties,
                      wind=wind, buff_force_n=buff_n, corridor=corridor, load_factor=load_factor)
    if plot is not None:
        slug = "".join(ch if ch.isalnum() else "_" for ch in vehicle.name).strip("_").lower()
        plot_margin_map(smap, Path(plot) / f"{slug}_margin_map.png", title=f"{vehicle.name}: curving safety map")
        curves = safety_map(vehicle, radii[::8], np.linspace(0.0, 12.0, 25) * INCH_M, superelevation_m=e, rail=rail,
                            ties=ties, wind=wind, buff_force_n=buff_n, corridor=corridor, load_factor=load_factor)
        plot_l_over_v(curves, Path(plot) / f"{slug}_l_over_v.png", title=f"{vehicle.name}: L/V against unbalance")
        console.print(f"plots written to {plot}")
    margins = smap.margin[np.isfinite(smap.margin)]
    worst = f"{float(margins.min()):+.2f}" if margins.size else "-"
    console.print(f"safety map: {smap.radii_m.size} x {smap.axis_values.size} points, smallest margin {worst} "
                  f"where the vehicle stays on the rails, {int(smap.overturned.sum())} overturned, "
                  f"{smap.unsolved} unsolved", highlight=False)
    return smap.to_dict()


def register(app: typer.Typer) -> None:
    """Add ``ipeep curving`` to the application."""
    app.command("curving")(command(curving))
