"""``ipeep import``: third-party routes and trains (TTOBench, railtoolkit, OpenStreetMap) to ipeep YAML."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from ipeep.cliutil import JsonOption, UnitsOption, command, console, output_path
from ipeep.errors import InputError
from ipeep.io.importing import Imported
from ipeep.io.output import claim_output_file, write_json_atomic, write_text_atomic
from ipeep.units import display


class Format(StrEnum):
    """The third-party formats ``ipeep import`` reads."""

    ttobench = "ttobench"
    railtoolkit = "railtoolkit"
    osm = "osm"


def import_one(fmt: Format, path: Path, *, start: str | None = None, end: str | None = None,
               window: float | None = None, clipped: bool = False) -> Imported:
    """Import one file of format ``fmt`` (for OSM: the route from ``start`` to ``end``, see
    :func:`ipeep.io.osm.import_route` for ``window`` and ``clipped``)."""
    if fmt is Format.ttobench:
        from ipeep.io.ttobench import import_file
        return import_file(path)
    if fmt is Format.railtoolkit:
        from ipeep.io.railtoolkit import import_file as import_railtoolkit
        return import_railtoolkit(path)
    from ipeep.io.osm import DEFAULT_WINDOW_M, import_route
    if not start or not end:
        raise InputError("an OSM import needs --from and --to (station names, 'lat,lon' or 'node:ID')",
                         file=str(path))
    return import_route(path, start, end, window_m=DEFAULT_WINDOW_M if window is None else window, clipped=clipped)


def import_command(
    fmt: Annotated[Format, typer.Argument(metavar="FORMAT", help="ttobench, railtoolkit or osm")],
    files: Annotated[list[Path], typer.Argument(metavar="FILE...", help="source files")],
    output: Annotated[Path, typer.Option("-o", "--output", help="OUT.yaml for one file; a folder for several",
                                         callback=output_path("--output"))],
    start: Annotated[str | None, typer.Option("--from", help="OSM: route start (station name, 'lat,lon', "
                                                             "'node:ID')")] = None,
    end: Annotated[str | None, typer.Option("--to", help="OSM: route end")] = None,
    window: Annotated[float | None, typer.Option("--window", help="OSM: curvature smoothing window [m] (default "
                                                                  "60, at most 1000)")] = None,
    clipped: Annotated[bool, typer.Option("--clipped", help="OSM: the file is an extract whose ways run past its "
                                                            "edge; cut them at the missing nodes")] = False,
    units: UnitsOption = "us",
    json_path: JsonOption = None,
) -> None:
    """Convert third-party files into editable ipeep YAML, with the provenance recorded in each.

    Every file is imported and validated before anything is written: a bad file writes nothing.
    """
    several = len(files) > 1
    if several and output.suffix.lower() in (".yaml", ".yml"):
        raise InputError("several input files need -o to name a folder, not a .yaml file", field="--output")
    targets = [output / f"{path.name.split('.')[0]}.yaml" if several else output for path in files]
    if len(set(targets)) < len(targets):
        raise InputError("two input files would be written to the same output file (same name before the "
                         "first '.')", field="--output")
    for target in targets:
        claim_output_file(target)
    results = [import_one(fmt, path, start=start, end=end, window=window, clipped=clipped) for path in files]
    texts = [result.to_yaml() for result in results]
    lines = [_summary(path, target, result, units)
             for path, target, result in zip(files, targets, results, strict=True)]
    with console.capture():  # the printed lines pass the console's checks (finite numbers) before anything is written
        _print(lines)
    written = []
    for path, target, result, text in zip(files, targets, results, texts, strict=True):
        write_text_atomic(target, text)
        model = result.model
        written.append({"source": str(path), "output": str(target), "kind": model.kind, "name": model.name,
                        "notes": list(result.notes)})
    _print(lines)
    if json_path is not None:
        write_json_atomic(json_path, {"format": fmt.value, "files": written})


def _summary(path: Path, target: Path, result: Imported, units: str) -> list[str]:
    """The lines printed for one imported file: what it became, then its conversion notes."""
    model = result.model
    size = (display(model.route_length_m, "distance", units) if hasattr(model, "route_length_m")
            else display(model.mass_kg(), "mass", units))
    return [f"{path} -> {target}: {model.kind} {model.name!r}, {size}", *(f"  note: {n}" for n in result.notes)]


def _print(lines: list[list[str]]) -> None:
    for group in lines:
        for line in group:
            console.print(line, highlight=False, markup=False)


def register(app: typer.Typer) -> None:
    """Add ``ipeep import`` to the application."""
    app.command("import")(command(import_command))
