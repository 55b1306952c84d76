"""Uncertain inputs: the syntax a file uses to give a quantity its uncertainty, the defaults for inputs marked
as estimates, and the registry of every uncertain input of a study.

A quantity may be written as a mapping instead of plain text; the loaded object keeps the plain nominal value
(SI float), so every model stays a deterministic function of its inputs, and the uncertainty is kept beside it
in a registry keyed by the field's path::

    empty_mass: {value: 68000 kg, uncertainty: "±5 %", source: "builder's weight diagram"}
    rated_power: {value: 6300 kW, uncertainty: "± 300 kW"}                 # absolute half-range
    unit_price: {value: 1800000 USD, uncertainty: ["1500000 USD", "2300000 USD"]}   # low, high
    elasticity: {value: 2.5, uncertainty: {distribution: uniform, low: 2, high: 3}, source: "sec. 2.4"}
    discount_rate: {value: 0.10, uncertainty: {distribution: normal, sd: 0.01, low: 0.05, high: 0.15}}
    rated_power: {value: 6300 kW, uncertainty: {distribution: triangular, low: 5800 kW, mode: 6300 kW,
                                                high: 6450 kW}}
    motor_efficiency: {value: 0.93, estimate: true, source: "typical dc motor"}  # default range by kind

Distributions: ``uniform`` (low, high), ``triangular`` (low, mode, high), ``normal`` (sd, optionally truncated
to low/high) and ``lognormal`` (sigma of the logarithm, median = the value). ``± x %`` and ``± q`` are uniform
over value ± half-range; a two-item list is a uniform range. Bounds are written like the value (with units).

An input marked as an estimate and given no range gets the default of :data:`DEFAULT_RANGES` for its kind;
the bundled files mark estimates in a comment on the value's line (``# est.``, or ``# [E]`` for the
suspension estimates), which counts as ``estimate: true``. Estimates of other kinds (lengths, heights,
times, counts) are held at their value and listed as such. The study's economic parameters always vary
(:data:`STUDY_DEFAULTS`) unless the study gives their uncertainty.
"""

from __future__ import annotations

import math
import re
import typing
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
from pydantic import BaseModel

from ipeep.errors import InputError, Problem

UNCERTAINTY_KEYS = frozenset({"value", "uncertainty", "source", "estimate"})
DISTRIBUTIONS = {"uniform": ("low", "high"), "triangular": ("low", "mode", "high"),
                 "normal": ("sd", "low", "high"), "lognormal": ("sigma",)}
"""Each named distribution and its parameters (normal's low/high optional truncation)."""

_ESTIMATE_MARK = re.compile(r"(?<![A-Za-z])est\.|\[E\]")
_PLUS_MINUS = re.compile(r"^\s*(?:±|\+/-|\+-)\s*(.+?)\s*$")


@dataclass(frozen=True)
class DefaultRange:
    """The range an estimate of one kind gets when its file states none."""

    what: str
    kinds: tuple[str, ...]
    relative: float
    of_loss: bool = False

    def describe(self) -> str:
        """A phrase for the report, e.g. ``"masses: ±10 %"``."""
        of = " of the loss (1 − η)" if self.of_loss else ""
        return f"{self.what}: ±{self.relative * 100:g} %{of}"


DEFAULT_RANGES: tuple[DefaultRange, ...] = (
    DefaultRange("masses", ("mass",), 0.10),
    DefaultRange("efficiencies", ("efficiency",), 0.50, of_loss=True),
    DefaultRange("costs and prices", ("money", "money_per_distance", "money_per_energy", "money_per_volume",
                                      "money_per_time"), 0.20),
    DefaultRange("powers and forces (ratings, brake and strength loads)", ("power", "force"), 0.10),
    DefaultRange("braking and acceleration rates", ("acceleration",), 0.10),
    DefaultRange("resistance coefficients", ("linear_drag", "quadratic_drag", "specific_resistance"), 0.20),
    DefaultRange("suspension stiffness, damping and inertia",
                 ("stiffness", "damping", "rotational_stiffness", "rotational_damping", "inertia"), 0.20),
)
"""Uniform ranges for estimates without a stated one, by kind (relative half-range). Efficiencies vary their
loss, so that 0.93 becomes 0.895-0.965 and never passes 1."""

STUDY_DEFAULTS: dict[tuple[str, ...], tuple[str, tuple[float, ...] | float, str]] = {
    ("economics", "elasticity"): ("uniform", (2.0, 3.0), "sec. 2.4: elasticity 2 to 3 in the report's range"),
    ("economics", "discount_rate"): ("relative", 0.30, "default: ±30 % of the rate (10 % -> 7-13 %)"),
    ("economics", "electricity_price"): ("relative", 0.20, "default: ±20 % (costs and prices)"),
    ("economics", "fuel_price"): ("relative", 0.20, "default: ±20 % (costs and prices)"),
    ("load_factor",): ("relative", 0.20, "default: ±20 % of the load factor"),
}
"""The study-level parameters that vary unless the study states their uncertainty (sec. 2.4, 2.8)."""
CORRIDOR_DEFAULTS: dict[tuple[str, ...], tuple[str, float, str]] = {
    ("service", "average_fare"): ("relative", 0.20, "default: ±20 % (costs and prices)"),
}
"""Corridor parameters that vary unless the corridor states their uncertainty."""


@dataclass(frozen=True)
class Distribution:
    """A distribution of an input in SI units, sampled through its inverse CDF.

    Attributes
    ----------
    name : str
        ``uniform``, ``triangular``, ``normal`` or ``lognormal``.
    params : tuple of float
        uniform (low, high); triangular (low, mode, high); normal (mean, sd, low, high) with infinite bounds
        for none; lognormal (median, sigma).
    """

    name: str
    params: tuple[float, ...]

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Values [SI] at the probabilities ``u`` in (0, 1) (the inverse CDF).

        Parameters
        ----------
        u : ndarray
            Probabilities, e.g. one column of a Latin hypercube.
        """
        from scipy import stats

        u = np.asarray(u, dtype=float)
        p = self.params
        if self.name == "uniform":
            return p[0] + (p[1] - p[0]) * u
        if self.name == "triangular":
            low, mode, high = p
            if high == low:
                return np.full_like(u, low)
            return stats.triang.ppf(u, (mode - low) / (high - low), loc=low, scale=high - low)
        if self.name == "normal":
            mean, sd, low, high = p
            if sd == 0:
                return np.full_like(u, mean)
            return stats.truncnorm.ppf(u, (low - mean) / sd, (high - mean) / sd, loc=mean, scale=sd)
        median, sigma = p
        return median * np.exp(sigma * stats.norm.ppf(u))

    @property
    def degenerate(self) -> bool:
        """True when every draw is the same value (a zero range)."""
        p = self.params
        if self.name in ("uniform", "triangular"):
            return p[0] == p[-1]
        return p[1] == 0

    def bounds(self) -> tuple[float, float]:
        """The 0.5 % and 99.5 % points [SI], the range a reader sees in the report."""
        low, high = self.ppf(np.array([0.005, 0.995]))
        if self.name == "uniform":
            low, high = self.params
        return float(low), float(high)


@dataclass(frozen=True)
class UncertainInput:
    """One uncertain input of a study: where it is, its nominal value and its distribution.

    Attributes
    ----------
    document : str
        ``"study"``, ``"corridor"`` or the trainset's name.
    path : tuple
        Field path inside the document (str keys, int list indices).
    kind : str
        The quantity kind (a key of :data:`ipeep.units.KINDS`, ``"efficiency"`` or ``"number"``).
    nominal : float
        The value the deterministic review uses [SI].
    distribution : Distribution
    source : str
        Where the range comes from (the file's own words, or the default applied).
    default : bool
        The range is a default (an estimate without a stated range), listed in the report as such.
    aliases : tuple of tuple
        Other paths of the same entry in the document (a YAML block written once and referred to by an alias,
        such as one suspension for several vehicle types): one draw sets them all.
    """

    document: str
    path: tuple[str | int, ...]
    kind: str
    nominal: float
    distribution: Distribution
    source: str
    default: bool
    aliases: tuple[tuple[str | int, ...], ...] = ()

    @property
    def shared(self) -> bool:
        """Study and corridor inputs are common to every train: one draw serves all (paired comparison)."""
        return self.document in ("study", "corridor")

    @property
    def field(self) -> str:
        return ".".join(str(p) for p in self.path)

    @property
    def label(self) -> str:
        shared = f" (one entry with {len(self.aliases)} more)" if self.aliases else ""
        return f"{self.document}: {self.field}{shared}"


def is_uncertain_quantity(value: Any) -> bool:
    """True for a mapping that writes a quantity with its uncertainty (``{value: ..., uncertainty: ...}``).

    Parameters
    ----------
    value : Any
        A value read from an input document.
    """
    return (isinstance(value, dict) and "value" in value and len(value) > 1
            and all(isinstance(k, str) for k in value) and set(value) <= UNCERTAINTY_KEYS)


def nominal_document(data: Any) -> Any:
    """The document with every uncertain quantity replaced by its nominal value (what the schemas validate).

    Parameters
    ----------
    data : Any
        A document as read from a file (mappings, lists, scalars); returned unchanged if it has no
        uncertain quantity.
    """
    if not _has_uncertainty(data):
        return data
    return _strip(data)


def _has_uncertainty(data: Any, depth: int = 0) -> bool:
    if depth > 64:
        return False
    if isinstance(data, dict):
        return is_uncertain_quantity(data) or any(_has_uncertainty(v, depth + 1) for v in data.values())
    if isinstance(data, list):
        return any(_has_uncertainty(v, depth + 1) for v in data)
    return False


def _strip(data: Any) -> Any:
    if is_uncertain_quantity(data):
        return data["value"]
    if isinstance(data, dict):
        return {k: _strip(v) for k, v in data.items()}
    if isinstance(data, list):
        return [_strip(v) for v in data]
    return data


def stated_uncertainties(data: Any, path: tuple = ()) -> Iterator[tuple[tuple, dict]]:
    """Every ``(path, mapping)`` of an uncertain quantity in a document.

    Parameters
    ----------
    data : Any
        The document as read.
    path : tuple
        Path of ``data`` inside the document (for recursion).
    """
    if is_uncertain_quantity(data):
        yield path, data
    elif isinstance(data, dict):
        for k, v in data.items():
            yield from stated_uncertainties(v, (*path, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from stated_uncertainties(v, (*path, i))


def estimate_marks(text: str) -> set[tuple]:
    """Paths of the scalars of a YAML document whose line carries an estimate mark (``# est.``, ``# [E]``).

    Parameters
    ----------
    text : str
        The YAML text (JSON and TOML files mark estimates with ``estimate: true`` instead).
    """
    import yaml

    lines = text.splitlines()
    try:  # the node tree only (the loader has already read and checked the document); libyaml where present
        root = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506 - safe
    except yaml.YAMLError:
        return set()
    marked: set[tuple] = set()

    def comment_after(node: Any) -> str:
        line = lines[node.end_mark.line] if node.end_mark.line < len(lines) else ""
        rest = line[node.end_mark.column:]
        at = rest.find("#")
        return rest[at:] if at >= 0 else ""

    def walk(node: Any, path: tuple, depth: int) -> None:
        if depth > 64:
            return
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                walk(value, (*path, key.value), depth + 1)
        elif isinstance(node, yaml.SequenceNode):
            for i, value in enumerate(node.value):
                walk(value, (*path, i), depth + 1)
        elif isinstance(node, yaml.ScalarNode) and _ESTIMATE_MARK.search(comment_after(node)):
            marked.add(path)

    if root is not None:
        walk(root, (), 0)
    return marked


# ------------------------------------------------------------------------------------------------ kinds
@cache
def _validator_kinds() -> dict[int, str]:
    """id of each quantity type's validator (``ipeep.units.Mass`` ...) -> its kind (``"mass"``), for every type
    of :data:`ipeep.units.QUANTITY_TYPES`."""
    from ipeep import units

    out = {}
    for name, kind in units.QUANTITY_TYPES.items():
        out.update({id(meta): kind for meta in getattr(units, name).__metadata__})
    return out


def _kind_in(annotation: Any, metadata: Any, table: dict[int, str]) -> str | None:
    for meta in metadata or ():
        if id(meta) in table:
            return table[id(meta)]
    if typing.get_origin(annotation) is typing.Annotated:
        return _kind_in(None, annotation.__metadata__, table)
    for arg in typing.get_args(annotation):
        found = _kind_in(arg, (), table)
        if found is not None:
            return found
    return None


def field_kind(obj: BaseModel, path: tuple) -> tuple[str | None, float | None]:
    """The quantity kind and nominal value [SI] of the field at ``path`` of a validated object.

    Returns ``(None, None)`` where the path does not end on a single numeric field of a schema (a table
    entry, a name, a flag).

    Parameters
    ----------
    obj : pydantic model
        The validated object (a study, corridor or trainset).
    path : tuple
        Field path (str keys, int indices).
    """
    current: Any = obj
    field_info = None
    for part in path:
        field_info = None
        if isinstance(current, BaseModel) and isinstance(part, str) and part in type(current).model_fields:
            field_info = type(current).model_fields[part]
            current = getattr(current, part)
        elif isinstance(current, dict) and part in current:
            current = current[part]
        elif isinstance(current, list | tuple) and isinstance(part, int) and 0 <= part < len(current):
            current = current[part]
        else:
            return None, None
    if field_info is None or isinstance(current, bool) or not isinstance(current, int | float):
        return None, None
    kind = _kind_in(field_info.annotation, field_info.metadata, _validator_kinds())
    if kind == "ratio" and str(path[-1]).endswith("efficiency"):
        kind = "efficiency"
    if kind is None:
        kind = "number" if isinstance(current, float) else None
    return kind, float(current)


def default_range(kind: str) -> DefaultRange | None:
    """The default range of an estimate of ``kind`` (None: held at its value).

    Parameters
    ----------
    kind : str
        The quantity kind of the field.
    """
    return next((d for d in DEFAULT_RANGES if kind in d.kinds), None)


def _relative(nominal: float, half: float, of_loss: bool = False) -> Distribution:
    if of_loss:
        loss = 1.0 - nominal
        return Distribution("uniform", (nominal - half * loss, nominal + half * loss))
    span = abs(nominal) * half
    return Distribution("uniform", (nominal - span, nominal + span))


def _bound(text: Any, kind: str, field: str) -> float:
    from ipeep.units import parse_quantity

    if kind in ("efficiency", "number"):
        kind = "ratio"
    return parse_quantity(text, kind, field)


def parse_uncertainty(spec: Any, nominal: float, kind: str, field: str) -> Distribution:
    """The distribution [SI] an ``uncertainty:`` entry describes around ``nominal``.

    Parameters
    ----------
    spec : str, list or dict
        ``"±5 %"``, ``"± 300 kW"``, ``[low, high]`` or ``{distribution: ..., ...}``.
    nominal : float
        The field's value [SI].
    kind : str
        The field's quantity kind (bounds are parsed like the value).
    field : str
        Field path for messages.

    Raises
    ------
    InputError
        A malformed entry, an unknown distribution, bounds in the wrong order or not around the value.
    """
    if isinstance(spec, str):
        match = _PLUS_MINUS.match(spec)
        if match is None:
            raise InputError(f"cannot read uncertainty {spec!r}; write e.g. '±5 %', '± 300 kW', [low, high] or "
                             "{distribution: uniform, low: ..., high: ...}", field=field)
        half = match.group(1)
        if half.endswith("%"):
            try:
                rel = float(half[:-1]) / 100.0
            except ValueError:
                raise InputError(f"cannot read {half!r} as a percentage", field=field) from None
            if not (math.isfinite(rel) and rel >= 0):
                raise InputError(f"a relative uncertainty must be zero or positive, got {half!r}", field=field)
            return _relative(nominal, rel)
        width = _bound(half, kind, field)
        if width < 0:
            raise InputError(f"a half-range must be zero or positive, got {half!r}", field=field)
        dist = Distribution("uniform", (nominal - width, nominal + width))
    elif isinstance(spec, list):
        if len(spec) != 2:
            raise InputError("a range is a list of two values, [low, high]", field=field)
        dist = Distribution("uniform", (_bound(spec[0], kind, field), _bound(spec[1], kind, field)))
    elif isinstance(spec, dict):
        name = spec.get("distribution")
        if name not in DISTRIBUTIONS:
            raise InputError(f"unknown distribution {name!r}; expected one of {', '.join(DISTRIBUTIONS)}",
                             field=f"{field}.distribution")
        allowed = {"distribution", *DISTRIBUTIONS[name]}
        extra = sorted(set(spec) - allowed)
        if extra:
            raise InputError(f"{name} takes {', '.join(DISTRIBUTIONS[name])}; unknown {extra}", field=field)
        if name == "uniform":
            dist = Distribution(name, (_need(spec, "low", kind, field), _need(spec, "high", kind, field)))
        elif name == "triangular":
            dist = Distribution(name, tuple(_need(spec, k, kind, field) for k in ("low", "mode", "high")))
        elif name == "normal":
            sd = _need(spec, "sd", kind, field)
            low = _bound(spec["low"], kind, field) if "low" in spec else -math.inf
            high = _bound(spec["high"], kind, field) if "high" in spec else math.inf
            if sd < 0 or not low <= nominal <= high:
                raise InputError("normal: sd must be zero or positive and low <= value <= high", field=field)
            return Distribution(name, (nominal, sd, low, high))
        else:
            sigma = _need(spec, "sigma", "ratio", field)
            if sigma < 0 or nominal <= 0:
                raise InputError("lognormal: sigma must be zero or positive and the value positive", field=field)
            return Distribution(name, (nominal, sigma))
    else:
        raise InputError(f"expected an uncertainty such as '±5 %', got {type(spec).__name__}", field=field)
    params = dist.params
    if any(b < a for a, b in zip(params, params[1:], strict=False)):
        raise InputError(f"bounds must not decrease ({', '.join(f'{p:.6g}' for p in params)} in SI units)",
                         field=field)
    if not params[0] <= nominal <= params[-1]:
        raise InputError(f"the range {params[0]:.6g}..{params[-1]:.6g} (SI) does not contain the value "
                         f"{nominal:.6g}", field=field)
    return dist


def _need(spec: dict, key: str, kind: str, field: str) -> float:
    if key not in spec:
        raise InputError(f"{spec.get('distribution')} needs {key}", field=f"{field}.{key}")
    return _bound(spec[key], kind, f"{field}.{key}")


def uncertain_inputs(document: str, raw: dict, obj: BaseModel, text: str | None = None, *,
                     defaults: dict | None = None, file: str = "") -> tuple[list[UncertainInput], list[dict]]:
    """The uncertain inputs of one validated document, and the estimates held at their value.

    Parameters
    ----------
    document : str
        Its name in the registry (``"study"``, ``"corridor"`` or the trainset's name).
    raw : dict
        The document as read, before :func:`nominal_document`.
    obj : pydantic model
        The validated object.
    text : str, optional
        The YAML text, searched for estimate marks in comments.
    defaults : dict, optional
        Field path -> (form, parameters, source) of parameters that vary unless stated
        (:data:`STUDY_DEFAULTS`).
    file : str
        File name for messages.

    Raises
    ------
    InputError
        An uncertainty entry that is malformed or on a field that is not a single number; every problem of
        the document together.
    """
    found: dict[tuple, UncertainInput] = {}
    problems: list[Problem] = []
    held: list[dict] = []
    for path, spec in stated_uncertainties(raw):
        field = ".".join(str(p) for p in path)
        kind, nominal = field_kind(obj, path)
        if kind is None:
            problems.append(Problem("only a single number or quantity can carry an uncertainty", field, file))
            continue
        source = str(spec.get("source", ""))
        try:
            if "uncertainty" in spec:
                dist = parse_uncertainty(spec["uncertainty"], nominal, kind, field)
                found[path] = UncertainInput(document, path, kind, nominal, dist, source or "stated in the file",
                                             False)
                continue
            if spec.get("estimate") is not True:
                raise InputError("give 'uncertainty', or 'estimate: true' for the default range of its kind",
                                 field=field)
        except InputError as exc:
            problems.extend(exc.in_file(file).problems)
            continue
        _estimate(document, path, kind, nominal, source, found, held)
    if problems:
        raise InputError(problems)
    for path in sorted(estimate_marks(text) if text else (), key=str):
        if path in found:
            continue
        kind, nominal = field_kind(obj, path)
        if kind is not None:
            _estimate(document, path, kind, nominal, "", found, held)
    for path, (form, params, source) in (defaults or {}).items():
        kind, nominal = field_kind(obj, path)
        if path in found or kind is None:
            continue
        dist = Distribution("uniform", params) if form == "uniform" else _relative(nominal, params)
        found[path] = UncertainInput(document, path, kind, nominal, dist, source, True)
    return list(found.values()), held


def _estimate(document: str, path: tuple, kind: str, nominal: float, source: str,
              found: dict, held: list) -> None:
    rule = default_range(kind)
    if rule is None:
        held.append({"document": document, "field": ".".join(map(str, path)), "kind": kind, "value": nominal})
        return
    found[path] = UncertainInput(document, path, kind, nominal, _relative(nominal, rule.relative, rule.of_loss),
                                 (f"{source}; " if source else "") + f"estimate, default {rule.describe()}", True)


def check_stated_uncertainties(data: Any, obj: BaseModel, *, file: str = "") -> None:
    """Check every uncertainty a document states (the loader's hook; nothing to do for most files).

    Parameters
    ----------
    data : Any
        The document as read.
    obj : pydantic model
        The object validated from it.
    file : str
        File name for messages.

    Raises
    ------
    InputError
        A malformed uncertainty entry, naming the file and field.
    """
    if _has_uncertainty(data):
        uncertain_inputs("", data, obj, file=file)


UNCERTAIN_QUANTITY_SCHEMA: dict[str, Any] = {
    "description": "Any single quantity of a trainset, corridor or study may be written as this mapping instead "
                   "of its plain value: the value is what every model uses, the uncertainty what the review "
                   "under uncertainty (ipeep review --uncertainty N) draws from.",
    "type": "object",
    "required": ["value"],
    "additionalProperties": False,
    "properties": {
        "value": {"description": "the quantity as it would be written alone, e.g. '68000 kg'"},
        "uncertainty": {
            "description": "'±5 %' or '± 300 kW' (uniform around the value), [low, high] (uniform), or a "
                           "distribution with its parameters written like the value",
            "anyOf": [
                {"type": "string", "pattern": "^\\s*(±|\\+/-|\\+-)"},
                {"type": "array", "minItems": 2, "maxItems": 2},
                {"type": "object", "required": ["distribution"],
                 "properties": {"distribution": {"enum": list(DISTRIBUTIONS)},
                                **{p: {} for ps in DISTRIBUTIONS.values() for p in ps}}},
            ]},
        "estimate": {"type": "boolean", "description": "an estimate without a stated range: the default range "
                                                       "of its kind applies (ipeep.uncertainty.DEFAULT_RANGES)"},
        "source": {"type": "string", "description": "where the range comes from"},
    },
}
"""JSON Schema of the uncertain-quantity mapping, printed by ``ipeep schema`` under ``$defs``."""
