"""``ipeep ride``: ride quality of a vehicle (or a trainset's passenger vehicles) at one or more speeds."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ipeep.cliutil import (
    JsonOption,
    Units,
    UnitsOption,
    command,
    console,
    load_vehicle_or_trainset,
    output_option,
)
from ipeep.errors import InputError
from ipeep.units import MPH_M_PER_S, display, parse_quantity

PASSENGER_TYPES = ("coach", "cab_car", "multiple_unit")


def _speeds(speed: str | None, speeds: str | None) -> list[float]:
    texts = [s for s in re.split(r"[,;]", speeds) if s.strip()] if speeds else []
    if speed:
        texts.insert(0, speed)
    if not texts:
        raise InputError("give --speed or --speeds", field="speed")
    values = sorted({parse_quantity(t.strip(), "speed", field="speed") for t in texts})
    if values[0] <= 0:
        raise InputError("speeds must be positive", field="speed")
    return values


def _vehicles(path: Path) -> list:
    from ipeep.model import Vehicle

    obj = load_vehicle_or_trainset(path)
    if isinstance(obj, Vehicle):
        return [obj]
    types = [v for v in obj.vehicle_types.values() if v.suspension is not None]
    passenger = [v for v in types if v.type.value in PASSENGER_TYPES]
    chosen = passenger or types
    if not chosen:
        raise InputError("no vehicle type of the trainset has a suspension block", file=str(path),
                         field="vehicle_types")
    return chosen


def ride(
    vehicle_file: Annotated[Path, typer.Argument(help="vehicle or trainset file (vehicles need a suspension block)")],
    speed: Annotated[str | None, typer.Option("--speed", help='speed, e.g. "110 mph"')] = None,
    speeds: Annotated[str | None, typer.Option("--speeds", help='speed sweep, e.g. "60 mph,80 mph,110 mph"')] = None,
    track: Annotated[str | None, typer.Option(
        "--track", help="track spectrum name or spectrum file (default: the corridor's, else nec-1975)")] = None,
    corridor: Annotated[Path | None, typer.Option(
        "--corridor", help="corridor file: its track stiffness, damping and spectrum (track_quality)")] = None,
    plot: output_option("--plot", "write PNG plots into DIR", folder=True) = None,
    json_path: JsonOption = None,
    units: UnitsOption = Units.us,
) -> None:
    """Ride quality (sec. 2.7, appendix D): Wz, ISO 2631 reduced-comfort time, ISO 2631-1 and EN 12299."""
    from ipeep.cliutil import load_as
    from ipeep.io.output import write_json_atomic
    from ipeep.model import Corridor
    from ipeep.ride.comfort import DEFAULT_TRACK, ride_sweep
    from ipeep.ride.track import get_spectrum

    values = _speeds(speed, speeds)
    route = load_as(corridor, Corridor) if corridor is not None else None
    spectrum = get_spectrum(track or (route.track_quality if route is not None else DEFAULT_TRACK))
    out = []
    for vehicle in _vehicles(vehicle_file):
        results = ride_sweep(vehicle, values, spectrum, corridor=route)
        table = Table(title=f"{vehicle.name} on {spectrum.name}")
        for col in ("speed", "position", "Wz vert", "Wz lat", "T_RC [h]", "a_wk [m/s²]", "a_wd [m/s²]", "N_MV",
                    "Janeway"):
            table.add_column(col, justify="right")
        for r in results:
            for p in r.positions.values():
                table.add_row(display(r.speed_m_per_s, "speed", units.value, 0), p.name,
                              f"{p.wz_vertical_report:.2f}", f"{p.wz_lateral_report:.2f}", f"{p.t_rc_h:.1f}",
                              f"{p.awk_vertical_m_per_s2:.3f}", f"{p.awd_lateral_m_per_s2:.3f}", f"{p.n_mv:.2f}",
                              "ok" if p.janeway_vertical_ok and p.janeway_lateral_ok else "exceeded")
        console.print(table)
        if plot is not None:
            from ipeep.ride.plots import plot_bands, plot_psds, plot_wz_speed

            stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", vehicle.name)
            for r in results:
                mph = round(r.speed_m_per_s / MPH_M_PER_S)
                plot_bands(r, plot / f"{stem}_bands_{mph}mph.png", units=units.value)
                plot_psds(r, plot / f"{stem}_psd_{mph}mph.png", units=units.value)
            if len(results) > 1:
                plot_wz_speed(results, plot / f"{stem}_wz_speed.png", units=units.value)
        out.append({"vehicle": vehicle.name, "results": [r.to_dict(spectra=False) for r in results]})
    if json_path is not None:
        doc = {"track": spectrum.name, "corridor": route.name if route is not None else None, "vehicles": out}
        write_json_atomic(json_path, doc)


def register(app: typer.Typer) -> None:
    """Add ``ipeep ride`` to the application."""
    app.command("ride")(command(ride))
