"""The ``ipeep`` command. Each model package contributes its commands through ``register(app)``."""

from __future__ import annotations

import atexit
import gc
import importlib
import json
import sys
from pathlib import Path
from typing import Annotated

import typer

import ipeep
from ipeep.cliutil import EXIT_INPUT, JsonOption, command, console, err_console
from ipeep.errors import InputError

_app = typer.Typer(
    name="ipeep",
    help="Review passenger trains on a rail corridor (FRA IPEEP methodology, 1979).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

COMMAND_MODULES = {
    "review": "ipeep.review.cli",
    "run": "ipeep.tpc.cli",
    "curve-speeds": "ipeep.curves.cli",
    "curving": "ipeep.curving.cli",
    "ride": "ipeep.ride.cli",
    "cost": "ipeep.review.cost_cli",
    "check": "ipeep.criteria.cli",
    "sweep": "ipeep.sweep.cli",
    "import": "ipeep.imports",
    "compare": "ipeep.comparison",
}
"""Each model command and the module whose ``register(app)`` adds it, in the order of the report. A command line
imports only the module of its command (``ipeep run`` does not load the review, the ride model or the sweeps)."""
_registered: set[str] = set()
GC_THRESHOLDS = (50_000, 20, 20)
"""The garbage collector's thresholds in an ``ipeep`` process (:func:`gc.set_threshold`; Python's default is
700, 10, 10)."""


def _version(value: bool) -> None:
    if value:
        console.print(f"ipeep {ipeep.__version__}")
        raise typer.Exit()


@_app.callback()
def _root(
    version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                          help="print the version and exit")] = False,
) -> None:
    """Review passenger trains on a rail corridor (FRA IPEEP methodology, 1979)."""


@_app.command()
@command
def validate(
    files: Annotated[list[Path], typer.Argument(help="input files to check")],
    json_path: JsonOption = None,
) -> None:
    """Check input files against their schemas and what they reference (a study's files, a corridor's track
    spectrum, a sweep plan's base and axis values); one message per problem, exit 2 if any is bad."""
    from ipeep.io.output import write_json_atomic

    results, failed = [], False
    for path in files:
        try:
            obj = check_file(path)
        except InputError as exc:
            failed = True
            err_console.print(f"[red]✗[/] {path}", highlight=False)
            for problem in exc.problems:
                err_console.print(f"    {problem}", highlight=False, markup=False)
            results.append({"file": str(path), "valid": False, "problems": [str(p) for p in exc.problems]})
        else:
            console.print(f"[green]✓[/] {path}: {obj.kind} {getattr(obj, 'name', '')!r}",
                          highlight=False)
            results.append({"file": str(path), "valid": True, "kind": obj.kind})
    if json_path is not None:
        write_json_atomic(json_path, {"files": results})
    if failed:
        raise typer.Exit(EXIT_INPUT)


def check_file(path: Path | str):
    """Load an input file and check what the commands using it would refuse before any model runs: a study's
    corridor and trainsets (missing, invalid, duplicate names) and its track spectrum, a corridor's track
    spectrum, a sweep plan's base files and axis values. Returns the validated object."""
    from ipeep.io.loader import load
    from ipeep.io.study import load_study, spectrum_problems
    from ipeep.model import Corridor, Study
    from ipeep.model.sweep import SweepPlan

    obj = load(path)
    if isinstance(obj, Study):
        load_study(path)
    elif isinstance(obj, Corridor):
        problems = spectrum_problems(obj, path)
        if problems:
            raise InputError(problems)
    elif isinstance(obj, SweepPlan):
        from ipeep.sweep.check import check_plan

        check_plan(path)
    return obj


@_app.command()
@command
def schema(kind: Annotated[str, typer.Argument(help="trainset, corridor, study, vehicle or sweep")]) -> None:
    """Print the JSON Schema of an input kind."""
    from ipeep.io.loader import input_kinds

    kinds = input_kinds()
    if kind not in kinds:
        raise InputError(f"unknown kind {kind!r}; expected one of {', '.join(kinds)}")
    from ipeep.model.uncertain import UNCERTAIN_QUANTITY_SCHEMA

    document = kinds[kind].model_json_schema()
    document.setdefault("$defs", {})["UncertainQuantity"] = UNCERTAIN_QUANTITY_SCHEMA
    typer.echo(json.dumps(document, indent=2))


@_app.command()
@command
def examples(
    copy: Annotated[Path | None, typer.Option("--copy", help="copy the bundled files into DIR")] = None,
    json_path: JsonOption = None,
) -> None:
    """List the bundled trainsets, corridors and studies, or copy them out for editing."""
    from ipeep.data import bundled_files

    files = bundled_files()
    if copy is not None:
        from ipeep.errors import OutputError
        from ipeep.io.output import check_output_file, write_bytes_atomic

        if copy.exists() and not copy.is_dir():
            raise OutputError("is a file; name a folder to copy the bundled files into", file=str(copy))
        for rel in files:
            dest = copy / rel
            if dest.exists() or dest.is_symlink():
                raise OutputError("exists; ipeep does not overwrite it (copy into a new folder)", file=str(dest))
            check_output_file(dest)
        for rel, src in files.items():
            write_bytes_atomic(copy / rel, src.read_bytes())
        console.print(f"copied {len(files)} files to {copy}")
        return
    from ipeep.io.loader import load
    from ipeep.io.output import write_json_atomic

    listing = []
    for rel, src in files.items():
        obj = load(src)
        listing.append({"file": rel, "path": str(src), "kind": obj.kind,
                        "name": getattr(obj, "name", "")})
        console.print(f"{rel:55s} {listing[-1]['kind']:9s} {listing[-1]['name']}", highlight=False)
    if json_path is not None:
        write_json_atomic(json_path, {"examples": listing})


def register_commands(names: list[str] | None = None) -> typer.Typer:
    """Add the model commands ``names`` (all by default) to the application, once each; returns it.

    Parameters
    ----------
    names : list of str, optional
        Keys of :data:`COMMAND_MODULES`.
    """
    for name, module in COMMAND_MODULES.items():
        if (names is None or name in names) and name not in _registered:
            importlib.import_module(module).register(_app)
            _registered.add(name)
    return _app


def __getattr__(name: str) -> typer.Typer:
    # ``ipeep.cli.app``: the application with every command, as tests and documentation tools need it
    if name == "app":
        return register_commands()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def main() -> None:
    """Entry point of the ``ipeep`` script: registers the command the line names (every command for ``--help``
    or an unknown name), then runs it.

    The garbage collector runs less often than Python's default (after 50,000 net allocations of container
    objects instead of 700, as other command-line tools tune it): a review spent 0.1 s of its main process in 196
    collections, 0.02 s in one at this threshold, and its figure processes (which inherit it) gain alike. The
    process ends without the interpreter's last collection (:func:`gc.freeze` at exit): the review leaves a few
    hundred thousand objects, whose collection took 0.15-0.25 s after the report was written. Every file ipeep
    writes is closed before, so nothing waits on that collection."""
    gc.set_threshold(*GC_THRESHOLDS)
    atexit.register(gc.freeze)
    words = [arg for arg in sys.argv[1:] if not arg.startswith("-")]
    register_commands([words[0]] if words and words[0] in COMMAND_MODULES else None)()
