"""The one exception type for bad input, carrying where the problem is and what it is."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One problem found in an input.

    Attributes
    ----------
    message : str
        A sentence a user understands.
    field : str
        Dotted path of the offending field (``consist.0.count``), empty when the whole input is at fault.
    file : str
        The file the input came from, empty when it came from Python.
    """

    message: str
    field: str = ""
    file: str = ""

    def __str__(self) -> str:
        where = ": ".join(part for part in (self.file, self.field) if part)
        items = item_labels(self.field)
        message = f"{self.message} ({items})" if items and items not in self.message else self.message
        return f"{where}: {message}" if where else message


_SINGULAR = {"axes": "axis", "consist": "consist entry", "entries": "entry", "values": "value",
             "candidates": "candidate", "stations": "station", "curves": "curve", "grades": "grade",
             "speed_limits": "speed limit", "points": "point", "files": "file",
             "points_of_interest": "point of interest"}


def item_labels(field: str) -> str:
    """The items of a field path named as a reader counts them, from 1: ``"stations.2.position"`` gives
    ``"station 3"``, ``"axes.0.values.4"`` gives ``"axis 1, value 5"``; empty when no part is an index."""
    parts = field.split(".") if field else []
    labels = []
    for name, index in zip(parts, parts[1:], strict=False):
        if index.isdecimal() and not name.isdecimal():
            noun = _SINGULAR.get(name) or (name[:-1] if name.endswith("s") else f"{name} entry")
            labels.append(f"{noun.replace('_', ' ')} {int(index) + 1}")
    return ", ".join(labels)


class InputError(ValueError):
    """Bad input: a missing or unknown field, a wrong unit, an impossible value, an infeasible case.

    Raised by loaders, schemas and models alike; the CLI turns it into a message and exit status 2.
    """

    def __init__(self, problems: str | Problem | list[Problem], *, field: str = "", file: str = ""):
        if isinstance(problems, str):
            problems = [Problem(problems, field=field, file=file)]
        elif isinstance(problems, Problem):
            problems = [problems]
        self.problems: list[Problem] = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    def in_file(self, file: str) -> InputError:
        """Return a copy whose problems without a file name are attributed to ``file``."""
        return InputError([Problem(p.message, p.field, p.file or file) for p in self.problems])

    def in_files(self, default: str, by_field: Mapping[str, str] | None = None) -> InputError:
        """Return a copy (of the same class) whose problems without a file name are attributed to the file
        ``by_field`` gives for the first part of their field (e.g. the train's file for ``braking.*``), else to
        ``default`` (e.g. the route's file, for a run that stalls on one of its grades). A problem with a
        command-line option (a field ``--...``) stays without a file."""
        by_field = by_field or {}
        problems = [p if p.file or p.field.startswith("--") else
                    Problem(p.message, p.field, by_field.get(p.field.split(".")[0], default)) for p in self.problems]
        try:
            return type(self)(problems)
        except TypeError:  # a subclass with another signature
            return InputError(problems)


class ConvergenceError(InputError):
    """A bounded iteration did not converge; the inputs describe a case the model cannot settle.

    ``unsettled`` is the index of the first element of a batched iteration that did not settle (empty when not
    known), so that the caller can name the input it came from.
    """

    def __init__(self, problems: str | Problem | list[Problem], *, field: str = "", file: str = "",
                 unsettled: tuple[int, ...] = ()):
        super().__init__(problems, field=field, file=file)
        self.unsettled = unsettled


class OutputError(InputError):
    """An output ipeep cannot or may not write: a folder of someone else's files, a path that is a folder, an
    unwritable or full file system. The CLI reports it like bad input (exit status 2)."""
