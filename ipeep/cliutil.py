"""Shared pieces of the command-line interface: error handling, exit codes, options, output."""

from __future__ import annotations

import errno
import functools
import os
import re
import sys
from collections.abc import Callable
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console

from ipeep.errors import InputError, OutputError, Problem

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT = 0, 1, 2

ENVIRONMENT_ERRNOS = frozenset({errno.ENOSPC, errno.EFBIG, errno.EDQUOT, errno.EACCES, errno.EPERM, errno.EROFS,
                                errno.EISDIR, errno.ENOTDIR, errno.ENAMETOOLONG, errno.EMFILE, errno.ENFILE,
                                errno.EEXIST, errno.ENOENT, errno.EXDEV, errno.ELOOP})
"""OS errors that describe the user's files or machine (full disk, permissions, a folder in the way), reported as
bad input with exit status 2 rather than as an internal error."""


class _Stdout:
    """Standard output that survives a closed pipe (``ipeep run ... | head -1``): once the reader has gone, the
    rest of the printed output is discarded and the command carries on, so the files it writes are still
    written."""

    def __getattr__(self, name: str) -> Any:
        return getattr(sys.stdout, name)

    def write(self, text: str) -> int:
        try:
            return sys.stdout.write(text)
        except BrokenPipeError:
            _discard_stdout()
            return len(text)

    def flush(self) -> None:
        try:
            sys.stdout.flush()
        except BrokenPipeError:
            _discard_stdout()


def _discard_stdout() -> None:
    """Point standard output at the null device, so that later writes and the flush at exit do not fail."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):  # not a real file (a test runner's buffer): nothing to redirect
        pass


_NON_FINITE = re.compile(r"(?<![\w.'\"])[-+]?(?:inf|nan|infinity)(?![\w'\"])", re.IGNORECASE)
"""NaN or infinity as a printed number shows it; quoted (``'nan'``), it is text the user wrote, quoted back."""


class _FiniteHook:
    """A rich render hook refusing a printed table cell or line that shows NaN or infinity."""

    def process_renderables(self, renderables: list[Any]) -> list[Any]:
        from rich.table import Table
        from rich.text import Text

        for item in renderables:
            texts: list[str] = []
            if isinstance(item, Table):
                texts = [str(c.plain if isinstance(c, Text) else c) for col in item.columns for c in col._cells]
            elif isinstance(item, str | Text):
                texts = [str(item.plain if isinstance(item, Text) else item)]
            for text in texts:
                if _NON_FINITE.search(text):
                    from ipeep.io.output import NonFiniteError

                    raise NonFiniteError(f"a result to be printed is not a finite number ({text.strip()!r}): the "
                                         "inputs describe a case the models cannot compute")
        return renderables


console = Console(file=_Stdout(), soft_wrap=True, width=None if sys.stdout.isatty() else 160)  # type: ignore[arg-type]
"""Printed output; piped output is laid out 160 columns wide so that tables are not cut, and a closed pipe
discards it rather than failing the command."""
console.push_render_hook(_FiniteHook())
err_console = Console(stderr=True, soft_wrap=True)

F = TypeVar("F", bound=Callable[..., Any])


class Units(StrEnum):
    us = "us"
    si = "si"


UnitsOption = Annotated[Units, typer.Option("--units", help="units of printed output: us (the report's) or si")]


def output_option(flag: str, help: str, *, folder: bool = False) -> Any:
    """The type of an output option, checked when the command line is read, before any model runs: a file must
    be writable and either new or one ipeep wrote (:func:`ipeep.io.output.claim_output_file`); a folder of loose
    outputs (``--plot DIR``) must be a folder, and each file ipeep writes in it follows the same rule
    (:func:`ipeep.io.output.claim_output_folder_files`).

    Parameters
    ----------
    flag : str
        The option, e.g. ``"--csv"``.
    help : str
        Its help text.
    folder : bool
        The option names a folder of loose output files rather than a file.
    """

    @marks_output(flag)
    def check(value: Path | None) -> Path | None:
        if value is not None:
            from ipeep.io.output import claim_output_file, claim_output_folder_files

            try:
                (claim_output_folder_files if folder else claim_output_file)(value)
            except OutputError as exc:
                raise typer.BadParameter(str(exc.problems[0])) from None
        return value

    return Annotated[Path | None, typer.Option(flag, help=help, callback=check)]


def marks_output(flag: str, *suffixes: str, whole_folder: bool = False) -> Callable[[Callable[..., Any]],
                                                                                 Callable[..., Any]]:
    """Mark an option's typer callback as naming an output path, so that :func:`command` refuses two outputs of one
    command line at the same path (``--json r.out --csv r.out`` would keep only the one written last), or one
    inside a folder that another writes as a whole (``review -o rep --json rep/r.json``: the folder holds only
    what its own output writes).

    Parameters
    ----------
    flag : str
        The option, for the message.
    *suffixes : str
        Suffixes of further files the output brings beside it (a sweep's journal, ``.journal.jsonl``).
    whole_folder : bool
        The option names a folder that ipeep writes as a whole (:func:`ipeep.io.output.write_folder_atomic`).
    """

    def mark(callback: Callable[..., Any]) -> Callable[..., Any]:
        callback.ipeep_output = (flag, suffixes, whole_folder)  # type: ignore[attr-defined]
        return callback

    return mark


def output_path(flag: str, *suffixes: str, whole_folder: bool = False) -> Callable[[Any], Any]:
    """A typer callback that keeps an output option's value as it is and marks it (:func:`marks_output`), for
    outputs checked by the command itself (a sweep's results table, a report folder)."""
    return marks_output(flag, *suffixes, whole_folder=whole_folder)(lambda value: value)


@functools.cache
def _output_parameters(func: Callable[..., Any]) -> tuple[tuple[str, str, tuple[str, ...], bool], ...]:
    """The parameters of a command that name outputs: (name, flag, suffixes, whole folder), from the marks of their
    callbacks
    (an annotation that cannot be evaluated here, a type named for the type checker only, holds no mark)."""
    found = []
    for name, hint in func.__annotations__.items():
        if isinstance(hint, str):  # ``from __future__ import annotations``: evaluated as typing.get_type_hints does
            try:
                hint = eval(hint, func.__globals__)  # noqa: S307 - the command's own annotation, not input
            except Exception:
                continue
        for meta in getattr(hint, "__metadata__", ()):
            mark = getattr(getattr(meta, "callback", None), "ipeep_output", None)
            if mark is not None:
                found.append((name, *mark))
    return tuple(found)


def check_distinct_outputs(func: Callable[..., Any], kwargs: dict[str, Any]) -> None:
    """Refuse a command line that names one path for two of its outputs, or one inside a folder that another writes
    as a whole (:func:`marks_output`).

    Raises
    ------
    InputError
        Naming both options and the path.
    """
    seen: dict[Path, tuple[str, str, str]] = {}  # path -> (what it is, its option, the value given)
    folders: list[tuple[Path, str]] = []
    for name, flag, suffixes, whole_folder in _output_parameters(func):
        value = kwargs.get(name)
        if value is None:
            continue
        base = Path(value).resolve()
        beside = [(base.with_name(base.name + s), f"the {s} beside {flag}") for s in suffixes]
        for path, what in ((base, flag), *beside):
            if path in seen:
                raise InputError(f"{seen[path][0]} and {what} name the same file; give each output its own path",
                                 field=flag, file=str(value))
            seen[path] = (what, flag, str(value))
        if whole_folder:
            folders.append((base, flag))
    for folder, flag in folders:
        for path, (what, option, value) in seen.items():
            if path != folder and path.is_relative_to(folder):
                raise InputError(f"{what} lies inside the folder {flag} writes as a whole (it holds only what "
                                 f"{flag} writes); give {what} a path outside it", field=option, file=value)


JsonOption = output_option("--json", "write machine-readable SI results to PATH")


def report_input_error(exc: InputError) -> None:
    header = "cannot write the output" if isinstance(exc, OutputError) else "bad input"
    err_console.print(f"[bold red]error:[/] {header}", highlight=False)
    for problem in exc.problems:
        err_console.print(f"  {problem}", highlight=False, markup=False)


def _input_files(args: tuple[Any, ...], kwargs: dict[str, Any]) -> list[str]:
    """The arguments of a command that name existing input files, for messages about its results."""
    values: list[Any] = [*args, *kwargs.values()]
    flat = [v for value in values for v in (value if isinstance(value, list | tuple) else [value])]
    return [str(v) for v in flat if isinstance(v, str | Path) and Path(v).is_file()]


def command(func: F) -> F:
    """Wrap a CLI command: bad input prints its problems and exits 2; a bug exits 1 with one line. Two outputs at
    one path are refused first (:func:`check_distinct_outputs`)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            check_distinct_outputs(func, kwargs)
            return func(*args, **kwargs)
        except InputError as exc:
            from ipeep.io.output import NonFiniteError

            if isinstance(exc, NonFiniteError):
                files = _input_files(args, kwargs)
                if files:
                    exc = NonFiniteError([*exc.problems, Problem(f"computed from {', '.join(files)}")])
            report_input_error(exc)
            raise typer.Exit(EXIT_INPUT) from None
        except (typer.Exit, typer.Abort, KeyboardInterrupt):
            raise
        except OSError as exc:
            if exc.errno not in ENVIRONMENT_ERRNOS or os.environ.get("IPEEP_DEBUG"):
                raise _internal(exc) from None
            report_input_error(OutputError(exc.strerror or str(exc), file=str(exc.filename or "")))
            raise typer.Exit(EXIT_INPUT) from None
        except Exception as exc:  # the last line of defence: no traceback for users
            raise _internal(exc) from None

    return wrapper  # type: ignore[return-value]


def _internal(exc: Exception) -> BaseException:
    if os.environ.get("IPEEP_DEBUG"):
        return exc
    err_console.print(f"[bold red]internal error:[/] {type(exc).__name__}: {exc}", highlight=False)
    err_console.print("  (set IPEEP_DEBUG=1 for a traceback and please report it)")
    return typer.Exit(EXIT_INTERNAL)


def input_path(arg: str | Path, folder: str = "") -> Path:
    """A file argument: an existing path, or the name of a bundled file (``studies/nec.yaml``, or ``nec`` looked
    up first in the bundled ``folder`` such as ``"studies"``)."""
    from ipeep.io.loader import find_input

    return find_input(arg, folder)


def load_as(path: Path | str, model: type) -> Any:
    """Load a file (or a bundled file by name, see :func:`input_path`) and check it holds the expected kind."""
    from ipeep.io.loader import bundled_folder, load

    path = input_path(path, bundled_folder(model))
    obj = load(path)
    if not isinstance(obj, model):
        raise InputError(f"holds a {type(obj).__name__.lower()}, but a {model.__name__.lower()} is expected",
                         file=str(path))
    return obj


def load_vehicle_or_trainset(path: Path | str) -> Any:
    """Load a vehicle or trainset file (or a bundled trainset by name) for the per-vehicle commands."""
    from ipeep.io.loader import load
    from ipeep.model import Trainset, Vehicle

    obj = load(input_path(path, "trainsets"))
    if not isinstance(obj, Vehicle | Trainset):
        raise InputError(f"holds a {type(obj).__name__.lower()}; a vehicle or trainset is expected", file=str(path))
    return obj


def interactive() -> bool:
    """Whether a progress bar may be drawn (a terminal, not a pipe)."""
    return sys.stderr.isatty()
