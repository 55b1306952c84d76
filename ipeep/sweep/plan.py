"""The sweep plan: a base case (a study, or a trainset and a corridor) plus axes of variation.

A plan file looks like::

    kind: sweep
    name: Metroliner mass and acceleration
    base: {trainset: ../trainsets/metroliner.yaml, corridor: ../corridors/nec.yaml}
    options: {use_curve_speeds: true}
    axes:
      - path: trainset.vehicle_types.car.empty_mass
        values: ["45 short_ton", "50 short_ton", "55 short_ton"]
      - path: trainset.operation.max_acceleration
        range: {start: "0.6 mph/s", stop: "1.2 mph/s", num: 4}
      - path: economics.discount_rate
        distribution: {type: normal, mean: 0.07, std: 0.01, n: 50, seed: 1}
    combine: product
    outputs: [summary.run_time_s, energy_kwh.net_input, intensity.wh_per_seat_mile]

Every case is the base with some fields replaced: an override is applied to the dumped document of the
trainset, corridor, economics or run options (:func:`ipeep.io.loader.dump`) and the document is validated
again, so a bad value is reported for its case exactly as a bad input file would be.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import re
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from ipeep.errors import InputError
from ipeep.io.kept import read_kept
from ipeep.io.loader import document_from_bytes, parse
from ipeep.model.sweep import (
    DEFAULT_OUTPUTS,
    FILE_AXES,
    MAX_CASES,
    ROOTS,
    Axis,
    Base,
    Control,
    Distribution,
    Range,
    RunOptions,
    SweepPlan,
)
from ipeep.units import check_quantity_text, registry

_NUMBER_START = re.compile(r"^\s*[-+]?(\d|\.\d)")
_LEADING_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)")
_NON_FINITE_START = re.compile(r"^\s*[-+]?\.?(?:nan|inf(?:inity)?)(?![a-z])", re.IGNORECASE)
"""A text value that begins with NaN or infinity as YAML, Python or numpy write them (``.nan``, ``-inf``)."""

__all__ = ["DEFAULT_OUTPUTS", "FILE_AXES", "MAX_CASES", "ROOTS", "Axis", "Base", "Case", "Control", "Distribution",
           "Range", "RunOptions", "SweepPlan", "axis_values", "case_id", "expand", "load_plan", "si_value"]

@dataclass(frozen=True)
class Case:
    """One case of a sweep: its position, its overrides (path -> value as written) and its stable id."""

    index: int
    overrides: dict[str, Any]

    @cached_property
    def id(self) -> str:
        """:func:`case_id` of the overrides, worked out once (the journal, the results table and the worker
        each read it)."""
        return case_id(self.overrides)

    @property
    def baseline(self) -> bool:
        return not self.overrides


def case_id(overrides: dict[str, Any]) -> str:
    """A stable id of a case: the first 16 hex digits of the SHA-256 of its overrides as canonical JSON."""
    text = json.dumps(overrides, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def load_plan(path: str | Path) -> SweepPlan:
    """Read and validate a sweep plan file; problems are reported like those of every input file.

    The file is read every time and validated again only when its bytes changed (:func:`ipeep.io.kept.read_kept`).

    Parameters
    ----------
    path : str or pathlib.Path
        Path of the plan file (YAML, JSON or TOML, ``kind: sweep``).

    Returns
    -------
    SweepPlan

    Raises
    ------
    InputError
        The file is missing or unreadable, or a field is invalid (the error names the file and the field).
    """
    plan = read_kept(Path(path), SweepPlan, _plan_from_bytes)
    assert isinstance(plan, SweepPlan)
    return plan


def _plan_from_bytes(content: bytes, path: Path, model: type[SweepPlan] | None) -> SweepPlan:
    """The plan validated from a file's bytes (kept by :func:`ipeep.io.kept.read_kept` while they are unchanged)."""
    plan = parse(document_from_bytes(content, path), model, file=str(path))
    assert isinstance(plan, SweepPlan)
    return plan


def expand(plan: SweepPlan, *, file: str = "") -> list[Case]:
    """The cases of a plan: the baseline first (no overrides), then the combined axes in order.

    Cases whose overrides repeat an earlier case are dropped (they would give the same result).

    Parameters
    ----------
    plan : SweepPlan
        The validated plan. Axes sharing a ``group`` are zipped; the groups are then combined by
        ``plan.combine``: ``"product"`` (every combination, the last axis varying fastest) or ``"zip"`` (all
        axes zipped, equal lengths).
    file : str
        Name of the plan file, used only in error messages.

    Returns
    -------
    list of Case
        The cases, indexed from 0 (the baseline), each with its overrides (path -> value as written).

    Raises
    ------
    InputError
        Zipped axes of different lengths, unreadable quantities, or more than ``MAX_CASES`` cases.
    """
    groups: dict[str, list[tuple[str, list[Any]]]] = {}
    for i, axis in enumerate(plan.axes):
        key = axis.group if axis.group is not None else f"\0{i}"
        groups.setdefault(key, []).append((axis.path, axis_values(axis, field=f"axes.{i}", file=file)))
    blocks = [_zip_block(members, file) for members in groups.values()]
    if plan.combine == "zip":
        block = _zip_block([(p, v) for members in groups.values() for p, v in members], file)
        combos = ([dict(zip(block[0], row, strict=True)) for row in block[1]] if block[0] else [])
    else:
        total = math.prod(len(rows) for _, rows in blocks) if blocks else 0
        if total > MAX_CASES:
            raise InputError(f"the axes combine to {total:,} cases, more than {MAX_CASES:,}", field="axes", file=file)
        combos = []
        if blocks:
            for parts in itertools.product(*(rows for _, rows in blocks)):
                combo: dict[str, Any] = {}
                for (paths, _), row in zip(blocks, parts, strict=True):
                    combo.update(zip(paths, row, strict=True))
                combos.append(combo)
    cases, seen = [Case(0, {})], {case_id({})}
    for combo in combos:
        cid = case_id(combo)
        if cid not in seen:
            seen.add(cid)
            cases.append(Case(len(cases), combo))
    return cases


def _zip_block(members: list[tuple[str, list[Any]]], file: str) -> tuple[list[str], list[tuple[Any, ...]]]:
    lengths = {p: len(v) for p, v in members}
    if len(set(lengths.values())) > 1:
        detail = ", ".join(f"{p}: {n}" for p, n in lengths.items())
        raise InputError(f"zipped axes need equal numbers of values ({detail})", field="axes", file=file)
    return [p for p, _ in members], list(zip(*(v for _, v in members), strict=True))


def axis_values(axis: Axis, *, field: str = "", file: str = "") -> list[Any]:
    """The values of one axis as overrides: numbers, or quantity strings in the unit of the first parameter."""
    if axis.values is not None:
        for j, value in enumerate(axis.values):
            if isinstance(value, str) and not _finite_text(value):
                raise InputError(f"{value!r} is not a finite number", field=f"{field}.values.{j}", file=file)
        return list(axis.values)
    if axis.range is not None:
        r = axis.range
        (start, stop, step), unit = _common_unit([r.start, r.stop, r.step], f"{field}.range", file)
        if r.num is not None:
            mags = np.linspace(start, stop, r.num) if r.num > 1 else np.array([start])
        else:
            if step == 0 or (stop - start) * step < 0:
                raise InputError("step must be non-zero and point from start to stop", field=f"{field}.range.step",
                                 file=file)
            steps = (stop - start) / step
            if not steps < MAX_CASES:  # also catches an infinite count (a step too small for its span)
                raise InputError(f"the range has more than {MAX_CASES:,} values", field=f"{field}.range", file=file)
            count = math.floor(steps * (1 + 1e-12) + 1e-9) + 1
            mags = start + step * np.arange(count)
        return _finite([_with_unit(float(m), unit) for m in mags], f"{field}.range", file)
    d = axis.distribution
    assert d is not None
    names = ("mean", "std", "low", "mode", "high")
    mags, unit = _common_unit([getattr(d, n) for n in names], f"{field}.distribution", file)
    p = dict(zip(names, mags, strict=True))
    rng = np.random.default_rng(d.seed)
    if d.type == "normal":
        if p["std"] < 0:
            raise InputError("std must not be negative", field=f"{field}.distribution.std", file=file)
        samples = rng.normal(p["mean"], p["std"], d.n)
    elif d.type == "uniform":
        if not p["low"] < p["high"]:
            raise InputError("low must be less than high", field=f"{field}.distribution", file=file)
        samples = rng.uniform(p["low"], p["high"], d.n)
    else:
        if not p["low"] <= p["mode"] <= p["high"] or p["low"] == p["high"]:
            raise InputError("triangular needs low <= mode <= high and low < high", field=f"{field}.distribution",
                             file=file)
        samples = rng.triangular(p["low"], p["mode"], p["high"], d.n)
    return _finite([_with_unit(float(s), unit) for s in samples], f"{field}.distribution", file)


def _finite_text(value: str) -> bool:
    """Whether a text value's leading number, if it has one (``".nan kg"``, ``"1e999 kg"``), is finite."""
    if _NON_FINITE_START.match(value):
        return False
    number = _LEADING_NUMBER.match(value)
    return number is None or math.isfinite(float(number.group(1)))


def _finite(values: list[Any], field: str, file: str) -> list[Any]:
    """Refuse an axis whose values overflow (a span or a spread too wide for floating point)."""
    for value in values:
        number = value if isinstance(value, float) else float(str(value).split()[0])
        if not math.isfinite(number):
            raise InputError("the values overflow to infinity; narrow the range or the distribution", field=field,
                             file=file)
    return values


def _common_unit(params: list[str | float | None], field: str, file: str) -> tuple[list[float | None], str | None]:
    """Magnitudes of the given parameters in the unit of the first one with a unit (None if all are numbers)."""
    ureg = registry()
    unit = None
    quantities: list[Any] = []
    for value in params:
        if isinstance(value, str):
            try:
                check_quantity_text(value)
                q = ureg.Quantity(value.strip())
            except InputError as exc:
                raise InputError(exc.problems[0].message, field=field, file=file) from None
            except Exception as exc:  # pint raises many types for malformed text
                raise InputError(f"cannot read {value!r} as a quantity ({type(exc).__name__})", field=field,
                                 file=file) from None
            if not hasattr(q, "units") or not list(q.unit_items()):
                q = float(getattr(q, "magnitude", q))
            elif unit is None:
                unit = q.units
            quantities.append(q)
        else:
            quantities.append(value)
    out: list[float | None] = []
    for q in quantities:
        if q is None:
            out.append(None)
        elif unit is None:
            out.append(float(q))
        elif not hasattr(q, "units"):
            raise InputError(f"{q!r} has no unit, but the other parameters are in {unit}", field=field, file=file)
        else:
            try:
                out.append(float(q.to(unit).magnitude))
            except Exception:
                raise InputError(f"{q} cannot be converted to {unit}", field=field, file=file) from None
        if out[-1] is not None and not math.isfinite(out[-1]):
            raise InputError(f"{out[-1]!r} is not a finite number", field=field, file=file)
    return out, (None if unit is None else str(unit))


def _with_unit(magnitude: float, unit: str | None) -> float | str:
    return magnitude if unit is None else f"{magnitude!r} {unit}"


def si_value(path: str, value: Any) -> Any:
    """The value of an override as a plain number in SI base units where it is a quantity, else as given.

    File axes and strings that do not start with a number are kept as text.
    """
    if path in FILE_AXES or not isinstance(value, str) or not _NUMBER_START.match(value):
        return value
    return _si_text(value)


@lru_cache(maxsize=1024)
def _si_text(value: str) -> Any:
    """:func:`si_value` of a text that starts with a number (parsed once per text: pint is slow)."""
    try:
        check_quantity_text(value)
        q = registry().Quantity(value.strip())
    except Exception:  # not a quantity after all: keep the text
        return value
    if not hasattr(q, "to_base_units"):
        return float(q)
    names = {name for name, _ in q.unit_items()}
    if names & {"degree", "arcminute", "arcsecond", "milliradian"}:
        return float(q.to("radian").magnitude)
    return float(q.to_base_units().magnitude)
