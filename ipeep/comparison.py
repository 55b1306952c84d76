"""Several trainsets on one corridor, side by side: ``ipeep compare TRAIN... ROUTE`` and :func:`compare`.

Each train runs as ``ipeep run`` runs it (the corridor's civil limits and the train's own appendix-B curve
speeds, minimum time); the comparison is one table of the figure A-3 figures with each train's difference
from the first, and the overlaid plots of :mod:`ipeep.tpc.plots` (speed with the limits and the route's
profile, stringline, time gap to the first train, energy flow).

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. 2.3 (schedule time and energy of each candidate against the
   baseline) and figure A-3.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ipeep.cliutil import (
    JsonOption,
    Units,
    UnitsOption,
    command,
    console,
    load_as,
    output_option,
)
from ipeep.errors import InputError, Problem
from ipeep.model.corridor import Corridor
from ipeep.model.trainset import Trainset
from ipeep.tpc.run import DEFAULT_STEP_S, Run, check_step_and_load_factor, simulate
from ipeep.units import MILE_M, US_GALLON_M3, display

if TYPE_CHECKING:
    import pandas as pd

MAX_TRAINS = 20
"""Trains one comparison accepts (a table and overlaid plots stay readable)."""

TABLE_COLUMNS = ("run_time_s", "run_time_difference_s", "running_time_s", "top_speed_m_per_s",
                 "average_speed_m_per_s", "net_input_kwh", "net_input_difference_percent", "kwh_per_car_mile",
                 "wh_per_seat_mile", "fuel_gallons", "seats", "mass_kg")


@dataclass(frozen=True)
class Comparison:
    """Runs of several trainsets on one corridor (:func:`compare`)."""

    corridor: Corridor
    runs: tuple[Run, ...]
    labels: tuple[str, ...]

    def table(self) -> list[dict[str, Any]]:
        """One record per train (SI, unit-suffixed keys, :data:`TABLE_COLUMNS` after ``train``): run and running
        time [s], top and average speed [m/s], net energy [kWh], intensities, fuel [US gal], seats, mass [kg],
        and each train's run-time difference [s] and net-energy difference [%] from the first.

        A figure a train does not have is None: the fuel of an electric train, the energy per seat of a train
        without seats, and the energy difference when the first train's net energy is zero.
        """
        records = []
        t0 = self.runs[0].summary["run_time_s"]
        e0 = self.runs[0].energy["net_input"]
        for label, run in zip(self.labels, self.runs, strict=True):
            s, e, i = run.summary, run.energy, run.intensity
            records.append({
                "train": label, "run_time_s": s["run_time_s"], "run_time_difference_s": s["run_time_s"] - t0,
                "running_time_s": s["running_time_s"], "top_speed_m_per_s": s["top_speed_m_per_s"],
                "average_speed_m_per_s": s["average_speed_m_per_s"], "net_input_kwh": e["net_input"],
                "net_input_difference_percent": 100.0 * (e["net_input"] - e0) / e0 if e0 else None,
                "kwh_per_car_mile": i["kwh_per_car_mile"], "wh_per_seat_mile": i["wh_per_seat_mile"],
                "fuel_gallons": e.get("fuel_gallons"), "seats": s["seats"], "mass_kg": s["mass_kg"]})
        return records

    def to_frame(self) -> pd.DataFrame:
        """:meth:`table` as a DataFrame indexed by train, with ``attrs["units"]``; a figure a train does not have
        is NaN (pandas' missing value)."""
        from ipeep.frames import frame

        return frame([{k: math.nan if v is None else v for k, v in r.items()} for r in self.table()], index="train")

    def trajectories(self, **step: float) -> pd.DataFrame:
        """Every train's trajectory in one long DataFrame with a ``train`` column.

        Parameters
        ----------
        **step : float
            ``every_s`` or ``every_m`` for a constant step (:meth:`ipeep.tpc.run.Run.to_frame`).
        """
        import pandas as pd

        parts = []
        for label, run in zip(self.labels, self.runs, strict=True):
            df = run.to_frame(**step)
            df.insert(0, "train", label)
            parts.append(df)
        out = pd.concat(parts, ignore_index=True)
        out.attrs["units"] = {"train": "", **parts[0].attrs["units"]}
        return out

    def to_dict(self) -> dict[str, Any]:
        """The table (SI, unit-suffixed keys) and each run's JSON layout."""
        return {"corridor": self.corridor.name, "trains": list(self.labels),
                "table": self.table(),
                "runs": [r.to_dict() for r in self.runs]}

    def plot(self, directory: str | Path, *, units: str = "us") -> list[Path]:
        """Overlaid plots into ``directory`` (see :func:`ipeep.tpc.plots.write_plots`).

        Parameters
        ----------
        directory : str or Path
            The folder.
        units : {"us", "si"}
            Axis units.
        """
        from ipeep.tpc.plots import write_plots

        return write_plots(list(self.runs), directory, labels=list(self.labels), units=units, corridor=self.corridor)


def compare(trainsets: Sequence[Trainset], corridor: Corridor, *, civil_only: bool = False,
            step_s: float = DEFAULT_STEP_S, load_factor: float | None = None) -> Comparison:
    """Run each trainset on the corridor as ``ipeep run`` does and put the runs side by side.

    Parameters
    ----------
    trainsets : sequence of Trainset
        The trains; the first is the reference of the differences.
    corridor : Corridor
        The route.
    civil_only : bool
        Ignore the trains' appendix-B curve speeds (civil limits only), as ``ipeep run --civil-only``.
    step_s : float
        Nominal time step [s] of :func:`ipeep.simulate`.
    load_factor : float, optional
        Passenger load factor for every train [-] (default each trainset's own).

    Returns
    -------
    Comparison

    Raises
    ------
    InputError
        Not a list of trainsets and a corridor, no trainset, more than :data:`MAX_TRAINS`, a bad ``step_s`` or
        ``load_factor``, or a run the corridor refuses (the error's ``train_index`` says whose).
    """
    from ipeep import arguments

    hint = "load files with ipeep.load(path)"
    if isinstance(trainsets, Trainset):
        raise InputError("expected a list of trainsets, not one trainset: compare([train, ...], corridor)",
                         field="trainsets")
    if isinstance(trainsets, str | bytes) or not isinstance(trainsets, Sequence):
        arguments.instance(trainsets, "trainsets", (), "a list of Trainset", hint)
    if not trainsets:
        raise InputError("compare needs at least one trainset", field="trainsets")
    if len(trainsets) > MAX_TRAINS:
        raise InputError(f"compare takes at most {MAX_TRAINS} trainsets, got {len(trainsets)}", field="trainsets")
    for i, ts in enumerate(trainsets):
        arguments.instance(ts, f"trainsets.{i}", Trainset, "a Trainset", hint)
    arguments.instance(corridor, "corridor", Corridor, "a Corridor", hint)
    arguments.instance(civil_only, "civil_only", bool, "True or False")
    step_s, load_factor = check_step_and_load_factor(step_s, load_factor)
    civil = {"restrictions": []} if civil_only else {}  # by default simulate applies the curve speeds itself
    runs = []
    for i, ts in enumerate(trainsets):
        try:
            runs.append(simulate(ts, corridor, step_s=step_s, load_factor=load_factor, **civil))
        except InputError as exc:
            if len(trainsets) > 1:  # say whose run it is
                exc = type(exc)([Problem(f"running {ts.name!r}: {p.message}", p.field, p.file)
                                 for p in exc.problems])
            exc.train_index = i  # for the CLI to name the train's file
            raise exc from None
    labels, seen = [], {}
    for ts in trainsets:  # the same trainset twice gets a number, so the table's index stays unique
        seen[ts.name] = seen.get(ts.name, 0) + 1
        labels.append(ts.name if seen[ts.name] == 1 else f"{ts.name} ({seen[ts.name]})")
    return Comparison(corridor, tuple(runs), tuple(labels))


def _hms(seconds: float) -> str:
    total = int(round(abs(seconds)))
    sign = "-" if seconds < 0 and total else ""
    return f"{sign}{total // 3600}:{total % 3600 // 60:02d}:{total % 60:02d}"


def cli(
    files: Annotated[list[Path], typer.Argument(help="trainset files or bundled names, then the corridor")],
    json_path: JsonOption = None,
    csv_path: output_option("--csv", "write every train's trajectory (SI columns, a 'train' column) to PATH")
    = None,
    every: Annotated[str | None, typer.Option("--every", help="with --csv/--xlsx: rows every N s or N m, e.g. "
                                                              "'1 s' or '100 m' (default the integrator's nodes)")]
    = None,
    xlsx_path: output_option("--xlsx", "write an Excel workbook: the table and one sheet per train's "
                                            "trajectory") = None,
    plot_dir: output_option("--plot", "write overlaid plots (PNG) into DIR", folder=True) = None,
    step: Annotated[float, typer.Option("--step", help="nominal time step [s] at the speed limit")] = DEFAULT_STEP_S,
    units: UnitsOption = Units.us,
    civil_only: Annotated[bool, typer.Option("--civil-only", help="ignore the appendix-B curve speeds")] = False,
    load_factor: Annotated[float | None, typer.Option("--load-factor", help="passenger load factor (0-1.5)")] = None,
) -> None:
    """Run several trainsets on one corridor and print one table (differences from the first train)."""
    from ipeep.io.export import frame_csv, parse_step, write_workbook
    from ipeep.io.output import write_json_atomic, write_text_atomic

    if len(files) < 2:
        raise InputError("give one or more trainsets and then the corridor: ipeep compare TRAIN... ROUTE")
    from ipeep import arguments

    step, load_factor = check_step_and_load_factor(step, load_factor, ("--step", "--load-factor"))
    corridor = load_as(files[-1], Corridor)
    trainsets = [load_as(f, Trainset) for f in files[:-1]]
    step_kw = parse_step(every) if every else {}
    with arguments.reported_in(files[-1], files[:-1]):
        result = compare(trainsets, corridor, civil_only=civil_only, step_s=step, load_factor=load_factor)
    _print(result, units.value)
    if json_path is not None:
        write_json_atomic(json_path, result.to_dict())
    if csv_path is not None:
        write_text_atomic(csv_path, frame_csv(result.trajectories(**step_kw)))
    if xlsx_path is not None:
        sheets: dict[str, Any] = {"Comparison": result.to_frame()}
        for label, run in zip(result.labels, result.runs, strict=True):
            sheets[label] = run.to_frame(**step_kw)
        write_workbook(sheets, xlsx_path, titles={"Comparison": [f"Trainsets on {corridor.name}"]})
    if plot_dir is not None:
        result.plot(plot_dir, units=units.value)


def _print(result: Comparison, units: str) -> None:
    from rich.table import Table

    table = Table(title=f"{len(result.runs)} trainsets on {result.corridor.name} (differences from "
                        f"{result.labels[0]})", title_justify="left")
    per = "mi" if units == "us" else "km"
    scale = 1.0 if units == "us" else 1e3 / MILE_M  # the intensities are per mile
    for name in ("trainset", "run time", "difference", "top speed", "average speed", "net energy", "energy",
                 f"kWh / car-{per}", f"Wh / seat-{per}", "fuel"):
        table.add_column(name, justify="left" if name == "trainset" else "right")
    for row in result.table():
        fuel, per_seat, energy = row["fuel_gallons"], row["wh_per_seat_mile"], row["net_input_difference_percent"]
        table.add_row(row["train"], _hms(row["run_time_s"]),
                      ("+" if row["run_time_difference_s"] >= 0 else "") + f"{row['run_time_difference_s']:.0f} s",
                      display(row["top_speed_m_per_s"], "speed", units, 1),
                      display(row["average_speed_m_per_s"], "speed", units, 1), f"{row['net_input_kwh']:,.0f} kWh",
                      "-" if energy is None else f"{energy:+.1f} %", f"{row['kwh_per_car_mile'] * scale:.2f}",
                      "-" if per_seat is None else f"{per_seat * scale:.1f}",
                      "-" if fuel is None else display(fuel * US_GALLON_M3, "volume", units, 0))
    console.print(table)
    console.print(f"distance {display(result.runs[0].summary['distance_m'], 'distance', units, 1)}; "
                  f"{sum(1 for s in result.runs[0].stations if s['stop'])} stops", highlight=False)


def register(app: typer.Typer) -> None:
    """Add ``ipeep compare`` to the application."""
    app.command("compare")(command(cli))

