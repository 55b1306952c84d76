"""Checks of the arguments of the public Python entry points, the one mechanism they share.

Each check returns the value (a number as a plain ``float`` or ``int``, with the same bits) or raises
:class:`~ipeep.errors.InputError` with ``field`` the parameter's name, so a wrong type, a NaN, an infinity or a
value out of bounds from Python is reported like bad input from a file, never as a ``TypeError``, a
``ValueError`` from numpy or a NaN in a result.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Iterator, Mapping
from contextlib import AbstractContextManager, contextmanager
from typing import Any

from ipeep.errors import InputError, OutputError


def _shown(value: Any) -> str:
    name = getattr(value, "name", None)
    if isinstance(name, str) and not isinstance(value, str | bytes):  # a model: its name, not its long repr
        return repr(name)
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _kind(value: Any) -> str:
    return type(value).__name__


def number(value: Any, name: str, *, low: float | None = None, high: float | None = None,
           low_open: bool = False, high_open: bool = False, none: bool = False, unit: str = "") -> Any:
    """``value`` as a finite real ``float`` within the bounds, or ``None`` if ``none`` allows it.

    Parameters
    ----------
    value : any
        The argument.
    name : str
        The parameter's name (the error's ``field``).
    low, high : float, optional
        Bounds, inclusive unless ``low_open`` / ``high_open``.
    none : bool
        Whether ``None`` is accepted (and returned).
    unit : str
        The unit the value is in, for the message (``"s"``, ``"m/s^2"``).

    Raises
    ------
    InputError
        Not a real number (a string, ``None``, a bool, a complex, an array), not finite, or out of bounds.
    """
    if value is None and none:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(f"expected a real number{' [' + unit + ']' if unit else ''}, "
                         f"not {_kind(value)} {_shown(value)}", field=name)
    x = float(value)
    if not math.isfinite(x):
        raise InputError(f"expected a finite number, not {x!r}", field=name)
    below = low is not None and (x <= low if low_open else x < low)
    above = high is not None and (x >= high if high_open else x > high)
    if below or above:
        raise InputError(_outside(f"{x:g}{' ' + unit if unit else ''}", low, high, low_open, high_open), field=name)
    return x


def integer(value: Any, name: str, *, low: int | None = None, high: int | None = None, none: bool = False) -> Any:
    """``value`` as an ``int`` within ``[low, high]`` (a float is refused, even a whole one: ``1.0`` draws are
    a slip worth naming), or ``None`` if ``none`` allows it.

    Raises
    ------
    InputError
        Not an integer (a float, a string, a bool, ``None``) or out of bounds.
    """
    if value is None and none:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputError(f"expected a whole number, not {_kind(value)} {_shown(value)}", field=name)
    n = int(value)
    if (low is not None and n < low) or (high is not None and n > high):
        raise InputError(_outside(str(n), low, high, False, False), field=name)
    return n


def instance(value: Any, name: str, types: type | tuple[type, ...], what: str, hint: str = "") -> Any:
    """``value`` if it is one of ``types``; otherwise an :class:`InputError` saying ``what`` is expected (and
    ``hint``, e.g. how to load a file by name)."""
    if isinstance(value, types):
        return value
    got = "None" if value is None else f"{_kind(value)} {_shown(value)}"
    raise InputError(f"expected {what}, not {got}{'; ' + hint if hint else ''}", field=name)


def _outside(shown: str, low: float | None, high: float | None, low_open: bool, high_open: bool) -> str:
    """The message for a value out of bounds."""
    if low is not None and high is not None:
        return (f"{shown} is outside {'(' if low_open else '['}{_text(low)}, {_text(high)}"
                f"{')' if high_open else ']'}")
    if low is not None:
        return f"{shown} is not {'more than' if low_open else 'at least'} {_text(low)}"
    return f"{shown} is not {'less than' if high_open else 'at most'} {_text(high)}"


def _text(bound: float) -> str:
    return str(bound) if isinstance(bound, int) else f"{bound:g}"


@contextmanager
def attributed(files: Callable[[InputError], tuple[str, Mapping[str, str]]]) -> Iterator[None]:
    """Within the block, an :class:`InputError` without a file (raised by a model while it runs) is attributed to
    the files ``files(error)`` gives: a default and, by the first part of a problem's field, others
    (:meth:`~ipeep.errors.InputError.in_files`); an output's problem stays as it is, in no input file.

    Parameters
    ----------
    files : callable
        The error -> (default file, {first part of a field: file}), worked out only when a problem is raised.
    """
    try:
        yield
    except OutputError:  # an output's problem (a path, a non-finite result): in no input file
        raise
    except InputError as exc:
        default, by_field = files(exc)
        raise exc.in_files(default, by_field) from None


def trainset_fields() -> frozenset[str]:
    """The top-level fields of a trainset file that a corridor file does not have (``braking``, ``propulsion``,
    ``vehicle_types``...): a problem in one of them, found while a model runs, is in the train's file."""
    from ipeep.model.corridor import Corridor
    from ipeep.model.trainset import Trainset

    return frozenset(Trainset.model_fields) - frozenset(Corridor.model_fields)


def reported_in(route: Any, train: Any = None) -> AbstractContextManager[None]:
    """Within the block, an :class:`InputError` without a file (raised by a model while it runs) is attributed to
    the route's file, or to the train's where its field is one of the trainset's own (``braking.*``,
    ``propulsion.*``); the one place a CLI command that runs a train on a route says which files a problem is in
    (:func:`attributed`).

    Parameters
    ----------
    route : str or Path
        The route's file (or bundled name, resolved as the CLI resolves it).
    train : str or Path, or a list of them, optional
        The train's file; of several trains (``ipeep compare``), the one at the error's ``train_index``.
    """

    def files(exc: InputError) -> tuple[str, Mapping[str, str]]:
        from ipeep.io.loader import find_input

        one = train
        if isinstance(one, list | tuple):
            index = getattr(exc, "train_index", 0 if len(one) == 1 else None)
            one = one[index] if index is not None else None
        by_field: dict[str, str] = {}
        if one is not None:
            by_field = dict.fromkeys(trainset_fields(), str(find_input(one, "trainsets")))
        return str(find_input(route, "corridors")), by_field

    return attributed(files)
