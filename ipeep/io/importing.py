"""Pieces the third-party importers share (TTOBench, railtoolkit, OpenStreetMap).

An importer builds the document a user would write in YAML (quantities as text with their units) and
validates it with :func:`ipeep.io.loader.parse`, so an imported object is exactly what the written file
loads back to. The readers here check each source value and raise :class:`~ipeep.errors.InputError` naming
the file, the element (a dotted path into the source) and the problem.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import Any

import yaml
from pydantic import BaseModel

from ipeep.errors import InputError
from ipeep.io.loader import parse
from ipeep.units import G0_M_PER_S2, parse_quantity


@dataclass(frozen=True)
class Imported:
    """The result of an import: the editable document, the validated model and the conversion notes.

    Attributes
    ----------
    document : dict
        The ipeep document (quantities as text with units), as written to YAML.
    model : pydantic.BaseModel
        ``parse(document)``: a validated :class:`~ipeep.model.Corridor` or :class:`~ipeep.model.Trainset`.
    notes : tuple of str
        What the conversion assumed or could not carry over (also in ``document["provenance"]["notes"]``).
    """

    document: dict[str, Any]
    model: BaseModel
    notes: tuple[str, ...]

    def to_yaml(self) -> str:
        """The document as YAML text that :func:`ipeep.io.loader.load` reads back to ``model``."""
        head = f"# Imported by ipeep from {self.document['provenance']['format']} data; edit freely.\n"
        return head + yaml.dump(self.document, Dumper=_SAFE_DUMPER, sort_keys=False, allow_unicode=True, width=110)


_SAFE_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
"""libyaml's safe emitter where PyYAML has it (the same text as ``yaml.safe_dump``, about 2.5 times faster on a long
running path), else PyYAML's."""


def finish(document: dict[str, Any], *, file: str, fmt: str, license: str, notes: list[str],
           **extra: str) -> Imported:
    """Attach the provenance (source file, format, license, notes) and validate the document."""
    prov = {"source_file": str(file), "format": fmt, "license": license, **extra, "notes": " | ".join(notes)}
    document = {**document, "provenance": prov}
    model = parse(document, file=f"{file} (as imported)")
    return Imported(document, model, tuple(notes))


def q(value: float, unit: str) -> str:
    """Quantity text that parses back to exactly ``value`` in ``unit`` (``repr`` keeps every digit)."""
    return f"{float(value)!r} {unit}".strip()


def number(value: Any, field: str, file: str, *, positive: bool = False, nonnegative: bool = False,
           allow_inf: bool = False) -> float:
    """A finite number from a source file (``"infinity"`` too when ``allow_inf``), else a clear error."""
    if allow_inf and isinstance(value, str) and value.strip().lower() in ("inf", "infinity"):
        return math.inf
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(f"expected a number, got {value!r}", field=field, file=file)
    if positive and value <= 0:
        raise InputError(f"must be positive, got {value!r}", field=field, file=file)
    if nonnegative and value < 0:
        raise InputError(f"must not be negative, got {value!r}", field=field, file=file)
    return float(value)


def quantity(value: Any, unit: str, kind: str, field: str, file: str) -> float:
    """A source number in ``unit`` converted to SI (``kind`` as in :data:`ipeep.units.KINDS`).

    The unit is parsed once per (unit, kind) and its SI scale applied to every value (source tables repeat
    one unit over hundreds of distinct numbers); units with an offset (temperatures) are parsed per value.
    """
    magnitude = number(value, field, file)
    try:
        scale = _unit_scale(unit, kind)
        return magnitude * scale if scale is not None else parse_quantity(q(magnitude, unit), kind, field=field)
    except InputError as exc:
        raise InputError(f"unit {unit!r} of a {kind.replace('_', ' ')}: {exc.problems[0].message}", field=field,
                         file=file) from None


@cache
def _unit_scale(unit: str, kind: str) -> float | None:
    """SI value of one ``unit`` of ``kind``, or None for a unit with an offset (zero is not zero SI)."""
    one, zero = parse_quantity(q(1.0, unit), kind), parse_quantity(q(0.0, unit), kind)
    return one if zero == 0 else None


def mapping(value: Any, field: str, file: str, what: str = "a mapping") -> dict[str, Any]:
    """``value`` if it is a mapping, else an error saying what was expected and what was found."""
    if value is None:
        raise InputError(f"missing field (expected {what})", field=field, file=file)
    if not isinstance(value, dict):
        raise InputError(f"expected {what}, got {_kind_of(value)}", field=field, file=file)
    return value


def require(entry: dict[str, Any], keys: tuple[str, ...], where: str, file: str) -> None:
    """Refuse ``entry`` (the element at ``where``) if it lacks any of ``keys``."""
    for key in keys:
        if key not in entry:
            raise InputError("missing field", field=f"{where}.{key}" if where else key, file=file)


def text(value: Any, field: str, file: str) -> str:
    """A non-empty string from a source file (ids, names), else a clear error."""
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"expected a non-empty string, got {_kind_of(value)}", field=field, file=file)
    return value


def _kind_of(value: Any) -> str:
    names = {dict: "a mapping", list: "a list", str: "a string", bool: "a boolean", type(None): "nothing"}
    return f"{names.get(type(value), type(value).__name__)} {value!r}"[:80]


def sections(rows: list[tuple[float, Any]], end: float, field: str, file: str) -> list[tuple[float, float, Any]]:
    """(start, end, value) sections from rows that each start a section, the last running to ``end``.

    Row ``i`` is the source element ``{field}.values.{i}``; the first must start at 0 and the positions must
    increase up to ``end``.
    """
    if rows[0][0] != 0:
        raise InputError(f"the first section must start at 0, not {rows[0][0]:g}", field=f"{field}.values.0",
                         file=file)
    out = []
    for i, (start, value) in enumerate(rows):
        stop = rows[i + 1][0] if i + 1 < len(rows) else end
        if stop <= start:
            where = f"{field}.values.{i + 1}" if i + 1 < len(rows) else f"{field}.values.{i}"
            raise InputError(f"positions must increase and lie before the track end ({end:g} m): "
                             f"{stop:g} m does not follow {start:g} m", field=where, file=file)
        out.append((start, stop, value))
    return out


def needed_adhesion(max_effort_n: float, driving_mass_kg: float) -> float:
    """Adhesion coefficient at which the adhesion limit of the TPC never cuts the source's tractive effort.

    The source formats apply no adhesion limit of their own; ipeep's default (0.25) is kept where it does
    not bind and raised to the effort's need otherwise (at most 0.5, the schema's bound).

    .. math:: \\mu = \\min\\left(0.5, \\max\\left(0.25, \\frac{F_{max}}{m_{driving}\\,g}\\right)\\right)
    """
    need = max_effort_n / (driving_mass_kg * G0_M_PER_S2)
    return min(0.5, max(0.25, math.ceil(need * 1000.0) / 1000.0))
