"""Units at the boundary: one pint registry, quantity parsing for input files, US/SI display.

Everything inside ipeep is a plain float in SI base units (m, s, kg, N, W, J, rad). Input files
write quantities with units (``"92.5 short_ton"``, ``"120 mph"``, ``"3 in"``, ``"1.2 mph/s"``);
they are parsed once here. Output is shown in US customary units (the report's) or SI.

Curvature follows US railroad practice: the degree of curve ``D`` is the central angle subtended
by a 100-ft *chord* (AREMA Manual for Railway Engineering, ch. 5), so

.. math:: R = \\frac{50\\,\\text{ft}}{\\sin(D/2)}
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache, lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

from ipeep.errors import InputError

if TYPE_CHECKING:
    import pint

FOOT_M = 0.3048
INCH_M = 0.0254
MILE_M = 1609.344
MPH_M_PER_S = MILE_M / 3600.0
SHORT_TON_KG = 907.18474
LBF_N = 4.4482216152605
G0_M_PER_S2 = 9.80665
HP_W = 745.69987158227022
KWH_J = 3.6e6
US_GALLON_M3 = 3.785411784e-3
CHORD_FT = 100.0


@cache
def registry() -> pint.UnitRegistry:
    """The one pint registry of ipeep, built on first use (importing pint and building it takes ~0.5 s, which
    ``ipeep --help`` should not pay)."""
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.define("permille = 0.001 = ‰ = per_mille")
    ureg.define("USD = [currency] = USD = dollar = usd")
    ureg.define("kUSD = 1000 USD")
    ureg.define("MUSD = 1000000 USD")
    ureg.define("psf = pound_force / foot ** 2")
    ureg.define("volt_ampere_reactive = volt * ampere = var = VAr")
    return ureg


UNIT_TABLE = Path(__file__).resolve().parent / "data" / "units" / "pint-answers.json"
"""pint's own answers for the units of the bundled files (:func:`build_unit_table`), so that a run on bundled or
similar data reads its quantities and prints its tables without importing pint (half a second of a cold start)."""


@cache
def _unit_table() -> dict[str, Any]:
    """The table of :data:`UNIT_TABLE`; empty if it cannot be read (every lookup then goes to pint)."""
    try:
        table = json.loads(UNIT_TABLE.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return table if isinstance(table, dict) else {}


@dataclass(frozen=True)
class Kind:
    """A physical kind of quantity: its pint dimensionality, SI unit, display units and physical range.

    ``limit`` bounds the magnitude of every quantity of the kind in SI, far beyond any railway value but small
    enough that no model overflows or allocates without bound (a speed of 1e9 mph, a stiffness of 1e308 N/m);
    ``tiny`` is the smallest non-zero magnitude that means anything (a mass of 1e-300 kg is refused, 0 is left to
    the field's own constraint). Temperatures are absolute (0 K and above). A field narrows the range further
    with pydantic constraints (``Field(gt=0, le=1)``).
    """

    name: str
    dimensionality: str
    si_unit: str
    us_unit: str
    si_display: str
    limit: float = math.inf
    tiny: float = 0.0


_TWO_PI = 2.0 * math.pi

KINDS: dict[str, Kind] = {
    k.name: k
    for k in (
        Kind("length", "[length]", "m", "ft", "m", 1e6, 1e-6),
        Kind("distance", "[length]", "m", "mi", "km", 2e7, 1e-3),
        Kind("small_length", "[length]", "m", "in", "mm", 100.0, 1e-6),
        Kind("area", "[length] ** 2", "m ** 2", "ft ** 2", "m ** 2", 1e4, 1e-6),
        Kind("mass", "[mass]", "kg", "short_ton", "t", 1e8, 1e-3),
        Kind("speed", "[length] / [time]", "m / s", "mph", "km / h", 200.0, 1e-3),
        Kind("acceleration", "[length] / [time] ** 2", "m / s ** 2", "mph / s", "m / s ** 2", 100.0, 1e-4),
        Kind("time", "[time]", "s", "s", "s", 3.2e9, 1e-3),
        Kind("force", "[force]", "N", "lbf", "kN", 1e9, 1e-3),
        Kind("power", "[power]", "W", "kW", "kW", 1e10, 1e-3),
        Kind("reactive_power", "[power]", "var", "kvar", "kvar", 1e10, 1e-3),
        Kind("energy", "[energy]", "J", "kWh", "kWh", 1e16, 1e-3),
        Kind("voltage", "[electric_potential]", "V", "V", "V", 1e7, 1e-3),
        Kind("frequency", "1 / [time]", "Hz", "Hz", "Hz", 1e6, 1e-6),
        Kind("stiffness", "[force] / [length]", "N / m", "lbf / in", "kN / m", 1e13, 1e-3),
        Kind("damping", "[force] * [time] / [length]", "N * s / m", "lbf * s / in", "kN * s / m", 1e11, 1e-3),
        Kind("rotational_stiffness", "[force] * [length]", "N * m", "lbf * ft", "kN * m", 1e13, 1e-3),
        Kind("rotational_damping", "[force] * [length] * [time]", "N * m * s", "lbf * ft * s", "kN * m * s", 1e12,
             1e-3),
        Kind("inertia", "[mass] * [length] ** 2", "kg * m ** 2", "lb * ft ** 2", "kg * m ** 2", 1e10, 1e-3),
        Kind("pressure", "[pressure]", "Pa", "psf", "Pa", 1e13, 1e-3),
        Kind("volume", "[length] ** 3", "m ** 3", "gallon", "L", 1e9, 1e-9),
        Kind("volume_rate", "[length] ** 3 / [time]", "m ** 3 / s", "gallon / hour", "L / h", 1e3, 1e-12),
        Kind("specific_energy_volume", "[energy] / [length] ** 3", "J / m ** 3", "kWh / gallon", "kWh / L", 1e12,
             1.0),
        Kind("money", "[currency]", "USD", "USD", "USD", 1e15, 1e-6),
        Kind("money_per_distance", "[currency] / [length]", "USD / m", "USD / mi", "USD / km", 1e9, 1e-12),
        Kind("money_per_energy", "[currency] / [energy]", "USD / J", "USD / kWh", "USD / kWh", 1.0, 1e-18),
        Kind("money_per_volume", "[currency] / [length] ** 3", "USD / m ** 3", "USD / gallon", "USD / L", 1e9, 1e-9),
        Kind("money_per_time", "[currency] / [time]", "USD / s", "USD / hour", "USD / hour", 1e9, 1e-12),
        Kind("linear_drag", "[force] * [time] / [length]", "N * s / m", "lbf / mph", "N / (km / h)", 1e8, 1e-9),
        Kind("quadratic_drag", "[mass] / [length]", "kg / m", "lbf / mph ** 2", "N / (km / h) ** 2", 1e6, 1e-9),
        Kind("specific_resistance", "[force] / [mass]", "N / kg", "lbf / short_ton", "N / t", 1e4, 1e-9),
        Kind("temperature", "[temperature]", "K", "degF", "degC", 1e4),
        Kind("angle", "", "rad", "deg", "deg", _TWO_PI, 1e-9),
        Kind("ratio", "", "", "", "", 1e9, 1e-12),
    )
}

MAX_QUANTITY_CHARS = 200
"""Longest quantity text read (the longest in the bundled files has 25 characters); longer text is refused before
it is parsed, so that no input can make the unit parser take long."""
MAX_EXPONENT = 12
"""Largest power a unit may be raised to in a quantity's text (``m ** 2``, ``mph ** 2``, ``s ** -3``)."""
_EXPONENT = re.compile(r"(?:\*\*|\^)\s*\(?\s*([-+]?\s*[0-9.eE+-]+)")


def check_range(value: float, kind: str, text: Any = None, field: str = "") -> float:
    """Refuse an SI value outside the physical range of its kind (:class:`Kind`); return it unchanged.

    Parameters
    ----------
    value : float
        The value in SI base units.
    kind : str
        A key of :data:`KINDS`.
    text : any
        The value as the user wrote it, for the message.
    field : str
        Field path for the message.

    References
    ----------
    The limits lie beyond the railway records they bound: 574.8 km/h for a wheeled train (SNCF V150, 2007) and
    603 km/h for a maglev (JR Central L0, 2015), below the 200 m/s speed limit; the heaviest trains, about 1e8 kg,
    at the mass limit.
    """
    spec = KINDS[kind]
    low = 0.0 if kind == "temperature" else -spec.limit
    if low <= value <= spec.limit and not 0.0 < abs(value) < spec.tiny:  # NaN fails the first test
        return value
    shown = repr(text) if text is not None else f"{value:g} {spec.si_unit}".strip()
    if not math.isfinite(value):
        raise InputError(f"{shown} is not a finite quantity", field=field)
    if not low <= value <= spec.limit:
        bound = "0 K" if value < low and kind == "temperature" else display(spec.limit, kind, "si", 0)
        raise InputError(f"{shown} is outside the physical range of a {kind.replace('_', ' ')} "
                         f"({'at least' if value < low else 'at most'} {bound})", field=field)
    raise InputError(f"{shown} is too small to mean anything for a {kind.replace('_', ' ')} (below "
                     f"{spec.tiny:g} {spec.si_unit or '(as a fraction)'}); write 0 or a meaningful value",
                     field=field)


_ANGLE_UNITS = {"radian", "degree", "arcminute", "arcsecond", "milliradian"}


def parse_quantity(value: Any, kind: str, field: str = "") -> float:
    """Parse an input value to a float in SI base units.

    Plain numbers are refused for dimensional kinds, because a number without a unit is ambiguous in a toolkit
    that mixes the report's US customary units with SI.

    Parameters
    ----------
    value : str or float
        ``"120 mph"``, ``"3 in"``, or for ``ratio`` kinds a plain number or ``"5 %"``.
    kind : str
        A key of :data:`KINDS`.
    field : str
        Field path for the error message.

    Returns
    -------
    float
        The magnitude in SI base units (radians for angles, a fraction for ratios).

    Raises
    ------
    InputError
        Wrong dimension, missing unit, unparseable text, or a non-finite value.

    References
    ----------
    NIST SP 811 (2008), *Guide for the Use of the International System of Units*, appendix B (conversion
    factors); pint's default unit definitions.
    """
    spec = KINDS[kind]
    if isinstance(value, bool):
        raise InputError(f"expected a {kind.replace('_', ' ')}, got {value!r}", field=field)
    if isinstance(value, int | float):
        if kind == "ratio":
            try:
                return check_range(float(value), kind, value, field)
            except OverflowError:
                raise InputError(f"{value!r} is outside the physical range of a ratio", field=field) from None
        example = f'"{value} {spec.us_unit}"' if spec.us_unit else f'"{value} {spec.si_unit}"'
        raise InputError(
            f"{value!r} has no unit; write the {kind.replace('_', ' ')} with its unit, e.g. {example}",
            field=field,
        )
    if not isinstance(value, str):
        raise InputError(f"expected a {kind.replace('_', ' ')} such as \"1 {spec.si_unit}\", "
                         f"got {type(value).__name__}", field=field)
    try:
        return check_range(_parse_text(value, kind), kind, value, field)
    except InputError as exc:
        raise InputError(exc.problems[0].message, field=field) from None


def check_quantity_text(value: str) -> None:
    """Refuse quantity text too long or with powers too large to parse quickly and without overflow.

    Parameters
    ----------
    value : str
        The text, e.g. ``"1.2 mph/s"``; at most :data:`MAX_QUANTITY_CHARS` characters, powers at most
        :data:`MAX_EXPONENT`.

    References
    ----------
    pint's quantity parser, whose time grows faster than linearly with the text (issue 13).
    """
    if len(value) > MAX_QUANTITY_CHARS:
        raise InputError(f"quantity text of {len(value):,} characters is too long (at most {MAX_QUANTITY_CHARS})")
    for power in _EXPONENT.findall(value):
        try:
            big = abs(float(power.replace(" ", ""))) > MAX_EXPONENT
        except ValueError:
            continue
        if big:
            raise InputError(f"{value!r} raises a unit to the power {power.strip()}; powers are at most "
                             f"{MAX_EXPONENT}")


_NUMBER_UNIT = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([^+\-]*?|.*?(?:\*\*|\^)-.*?)\s*")


@lru_cache(maxsize=65536)
def _parse_text(value: str, kind: str) -> float:
    """Parse quantity text to SI.

    Text of the form "number unit" (with no sum or difference in the unit) is the number times the unit's SI
    scale, which pint works out once per unit and kind; anything else, temperatures in offset units and every
    error go through pint in full. Both are cached, and pint's answers for the bundled files' units and texts are
    read from :data:`UNIT_TABLE` without importing pint.
    """
    check_quantity_text(value)
    match = _NUMBER_UNIT.fullmatch(value)
    if match is not None and (kind != "temperature" or match.group(2) in _unit_table().get("scale", {}).get(kind, {})):
        try:
            magnitude = float(match.group(1)) * _unit_scale(match.group(2), kind)
        except InputError:
            pass
        else:
            if math.isfinite(magnitude):
                return magnitude
    known = _unit_table().get("whole", {}).get(kind, {}).get(value)
    return known if isinstance(known, float) else _parse_with_pint(value, kind)


@lru_cache(maxsize=4096)
def _unit_scale(unit: str, kind: str) -> float:
    """SI value of one ``unit`` of ``kind`` (checked like any quantity): pint's answer, from the table of
    :data:`UNIT_TABLE` where it holds the unit."""
    scale = _unit_table().get("scale", {}).get(kind, {}).get(unit)
    if isinstance(scale, float):
        return scale
    return _parse_with_pint(f"1 {unit}", kind)


def _parse_with_pint(value: str, kind: str) -> float:
    field = ""
    ureg = registry()
    check_quantity_text(value)
    try:
        quantity = ureg.Quantity(value.strip())
        if not isinstance(quantity, ureg.Quantity):
            quantity = ureg.Quantity(float(quantity), "")
    except Exception as exc:  # pint raises many types for malformed text
        raise InputError(f"cannot read {value!r} as a quantity ({type(exc).__name__})", field=field) from None
    try:
        return _to_si(quantity, value, kind)
    except (OverflowError, ZeroDivisionError):
        raise InputError(f"{value!r} is not a finite quantity", field=field) from None


def _to_si(quantity: Any, value: str, kind: str) -> float:
    spec = KINDS[kind]
    field = ""
    if kind in ("angle", "ratio"):
        names = {name for name, _ in quantity.unit_items()}
        if not quantity.dimensionless:
            raise InputError(f"{value!r} should be {'an angle' if kind == 'angle' else 'a ratio'}, "
                             f"not {quantity.dimensionality}", field=field)
        if kind == "angle":
            if not names & _ANGLE_UNITS:
                raise InputError(f"{value!r} has no angle unit; write e.g. \"2 deg\"", field=field)
            magnitude = float(quantity.to("radian").magnitude)
        else:
            if names & _ANGLE_UNITS:
                raise InputError(f"{value!r} is an angle, but a ratio is expected", field=field)
            magnitude = float(quantity.to("").magnitude)
    else:
        if quantity.dimensionless:
            raise InputError(f"{value!r} has no unit; write the {kind.replace('_', ' ')} with its unit, e.g. "
                             f"\"{value.strip()} {spec.us_unit or spec.si_unit}\"", field=field)
        if not quantity.check(spec.dimensionality):
            raise InputError(
                f"{value!r} has dimension {quantity.dimensionality} but a {kind.replace('_', ' ')} "
                f"({spec.dimensionality}) is expected",
                field=field,
            )
        magnitude = float(quantity.to(spec.si_unit).magnitude)
    if not math.isfinite(magnitude):
        raise InputError(f"{value!r} is not a finite quantity", field=field)
    return magnitude


def format_si(value: float, kind: str) -> str:
    """The canonical text of an SI value, as written back by schema dumps (round-trips through parsing).

    Parameters
    ----------
    value : float
        The value in SI base units (radians for angles).
    kind : str
        A key of :data:`KINDS`.

    References
    ----------
    NIST SP 811 (2008), sec. 7 (writing a value with its unit symbol).
    """
    unit = KINDS[kind].si_unit
    if kind == "angle":
        return f"{value!r} rad"
    return f"{value!r} {unit}" if unit else repr(value)


def convert(value_si: float, kind: str, units: str = "us") -> tuple[float, str]:
    """Convert an SI value to the display unit of ``units``; returns (value, symbol).

    Parameters
    ----------
    value_si : float
        The value in SI base units.
    kind : str
        A key of :data:`KINDS`.
    units : {"us", "si"}
        US customary (the report's units) or SI display units.

    References
    ----------
    NIST SP 811 (2008), appendix B (conversion factors).
    """
    spec = KINDS[kind]
    target = spec.us_unit if units == "us" else spec.si_display
    if not target or target == spec.si_unit:
        return value_si, unit_symbol(target)
    known = _unit_table().get("convert", {}).get(kind, {}).get(units)
    if known is not None and len(known) == 2:
        factor, symbol = known
        return value_si * factor, symbol
    if known is not None:  # an offset unit, converted as pint's OffsetConverter does
        scale, offset, symbol = known
        return (value_si - offset) / scale, symbol
    return _convert_with_pint(value_si, kind, target)


def _convert_with_pint(value_si: float, kind: str, target: str) -> tuple[float, str]:
    base = "radian" if kind == "angle" else KINDS[kind].si_unit
    q = registry().Quantity(value_si, base).to(target)
    return float(q.magnitude), f"{q.units:~P}"


@lru_cache(maxsize=256)
def unit_symbol(unit: str) -> str:
    """The printed symbol of a unit, as :func:`convert` writes every unit: ``"m / s ** 2"`` gives ``"m/s²"``.

    Parameters
    ----------
    unit : str
        A pint unit expression; empty for a ratio.

    References
    ----------
    NIST SP 811 (2008), sec. 6 (unit symbols); pint's abbreviated pretty format.
    """
    if not unit:
        return unit
    known = _unit_table().get("symbol", {}).get(unit)
    return known if isinstance(known, str) else f"{registry().Unit(unit):~P}"


def build_unit_table(texts: Iterable[str]) -> dict[str, Any]:
    """pint's answers for the units in ``texts`` and for every display conversion: the table of
    :data:`UNIT_TABLE`.

    Parameters
    ----------
    texts : iterable of str
        Quantity texts (``"120 mph"``); each unit written in one of the forms :func:`parse_quantity` reads as
        "number unit" is looked up for every kind whose dimension it has, as are the SI, US and display units of
        every kind (those of a dumped document, :func:`format_si`).

    Returns
    -------
    dict
        ``scale[kind][unit]``: the SI value of one unit [SI]; ``convert[kind][units]``: the factor from SI to
        the display unit and its symbol, so that ``value * factor`` is what pint's ``to`` gives (for a temperature,
        pint's scale and offset: ``(value - offset) / scale``); ``symbol[unit]``: the printed symbol of a unit;
        ``whole[kind][text]``: the SI value of a text that is not "number unit" (a sum, ``"2 h + 40 min"``) or is
        a temperature (offset units are not a scale) [SI];
        ``pint``: the version that answered.

    References
    ----------
    pint's default unit definitions (``default_en.txt``), which follow NIST SP 811 (2008), appendix B.
    """
    import pint

    units = {unit for spec in KINDS.values() for unit in (spec.si_unit, spec.us_unit, spec.si_display) if unit}
    units.add("rad")  # what format_si writes for an angle: dumped documents are read back without pint too
    for text in texts:
        match = _NUMBER_UNIT.fullmatch(text)
        if match is not None and match.group(2).strip() and len(text) <= MAX_QUANTITY_CHARS:
            units.add(match.group(2))
    whole: dict[str, dict[str, float]] = {}
    for text in texts:
        match = _NUMBER_UNIT.fullmatch(text)
        for kind in ("temperature",) if match is not None else KINDS:
            try:
                whole.setdefault(kind, {})[text] = _parse_with_pint(text, kind)
            except InputError:
                continue
    scale: dict[str, dict[str, float]] = {}
    for kind in KINDS:
        for unit in sorted(units):
            try:
                value = _parse_with_pint(f"1 {unit}", kind)
                if kind == "temperature" and _parse_with_pint(f"0 {unit}", kind) != 0.0:
                    continue  # an offset unit (degF, degC) is not a scale
            except InputError:
                continue
            scale.setdefault(kind, {})[unit] = value
    convert_table: dict[str, dict[str, list[Any]]] = {}
    symbols = {}
    for kind, spec in KINDS.items():
        for units_name, target in (("us", spec.us_unit), ("si", spec.si_display)):
            if target:
                symbols[target] = f"{registry().Unit(target):~P}"
            if target and target != spec.si_unit and kind != "temperature":
                convert_table.setdefault(kind, {})[units_name] = list(_convert_with_pint(1.0, kind, target))
            elif target and kind == "temperature":  # from kelvin: (T - offset) / scale
                converter = registry()._units[registry().get_name(target)].converter
                convert_table.setdefault(kind, {})[units_name] = [
                    float(converter.scale), float(converter.offset), _convert_with_pint(0.0, kind, target)[1]]
    return {"provenance": "pint's own answers, written by `python -m ipeep.io.unit_table`: ipeep reads them instead of "
                          "importing pint; tests/test_units.py checks every entry against pint",
            "pint": pint.__version__, "scale": scale, "whole": {k: v for k, v in whole.items() if v},
            "convert": convert_table, "symbol": symbols}


_PER_SI = {"car-mile": ("car-km", MILE_M / 1000.0), "seat-mile": ("seat-km", MILE_M / 1000.0),
           "train-mile": ("train-km", MILE_M / 1000.0),
           "ton-mile": ("t-km", MILE_M / 1000.0 * SHORT_TON_KG / 1000.0)}


def display_intensity(value_per_us: float, numerator: str, per: str, units: str = "us",
                      digits: int = 2) -> tuple[str, str]:
    """Label and text of an intensity given per US unit of work (``"car-mile"``, ``"seat-mile"``, ``"ton-mile"``,
    short tons), in US or SI units of work (car-km, seat-km, tonne-km).

    Parameters
    ----------
    value_per_us : float
        The intensity per US unit, e.g. kWh per car-mile.
    numerator : str
        What is counted, e.g. ``"kWh"``, printed before the slash.
    per : str
        A key of the US units of work (``"car-mile"``, ``"seat-mile"``, ``"train-mile"``, ``"ton-mile"``), with an
        optional qualifier before it (``"trailing car-mile"``, ``"gross ton-mile"``).
    units : {"us", "si"}
        Display units.
    digits : int
        Digits after the decimal point.

    References
    ----------
    NIST SP 811 (2008), appendix B (mile, short ton).
    """
    qualifier, _, unit = per.rpartition(" ")
    if units == "si":
        si_unit, factor = _PER_SI[unit]
        value_per_us, unit = value_per_us / factor, si_unit
    label = f"{numerator} / {qualifier + ' ' if qualifier else ''}{unit}"
    return label, f"{value_per_us:,.{digits}f}"


def display(value_si: float, kind: str, units: str = "us", digits: int = 1) -> str:
    """Text of an SI value in display units, e.g. ``display(53.6, "speed") == "119.9 mph"``.

    Parameters
    ----------
    value_si : float
        The value in SI base units.
    kind : str
        A key of :data:`KINDS`.
    units : {"us", "si"}
        US customary or SI display units.
    digits : int
        Digits after the decimal point.

    References
    ----------
    NIST SP 811 (2008), appendix B (conversion factors).
    """
    value, symbol = convert(value_si, kind, units)
    return f"{value:,.{digits}f} {symbol}".rstrip()


def degree_of_curve_to_radius(degree_rad: float) -> float:
    """Radius [m] of a curve of US degree of curvature ``D`` [rad] (100-ft chord definition).

    Parameters
    ----------
    degree_rad : float
        Degree of curve D [rad], in (0, pi).

    .. math:: R = \\frac{50\\,\\text{ft}}{\\sin(D/2)}

    References
    ----------
    AREMA Manual for Railway Engineering, ch. 5 (chord definition of degree of curve).
    """
    if not 0.0 < degree_rad < math.pi:
        raise InputError(f"degree of curve {math.degrees(degree_rad):g} deg is outside (0, 180) deg")
    return 0.5 * CHORD_FT * FOOT_M / math.sin(0.5 * degree_rad)


def radius_to_degree_of_curve(radius_m: float) -> float:
    """US degree of curvature [rad] of a curve of radius ``radius_m``; the inverse of
    :func:`degree_of_curve_to_radius`.

    .. math:: D = 2 \\arcsin\\frac{50\\,\\text{ft}}{R}

    Parameters
    ----------
    radius_m : float
        Curve radius R [m], larger than half the 100-ft chord.

    References
    ----------
    AREMA Manual for Railway Engineering, ch. 5 (chord definition of degree of curve).
    """
    half_chord = 0.5 * CHORD_FT * FOOT_M
    if radius_m <= half_chord:
        raise InputError(f"radius {radius_m:g} m is too small for the 100-ft chord definition")
    return 2.0 * math.asin(half_chord / radius_m)


@dataclass(frozen=True)
class QuantityKind:
    """Marks a schema type as a quantity of a :class:`Kind` (parsed from text with units, range-checked)."""

    kind: str


def _quantity_type(kind: str, parse: Any = None) -> Any:
    """The pydantic type of a quantity field of ``kind``: text with units in, an SI float inside.

    Parameters
    ----------
    kind : str
        A key of :data:`KINDS`.
    parse : callable, optional
        ``parse(value, kind) -> float`` reading a document value; default :func:`parse_quantity`. Every value
        it returns is range-checked for the kind (:func:`check_range`).
    """
    from pydantic import BeforeValidator, PlainSerializer, WithJsonSchema

    spec = KINDS[kind]
    example = {"ratio": "0.5 or '50 %'", "angle": "'2 deg'"}.get(kind, f"'1 {spec.si_unit}'")
    reader = parse_quantity if parse is None else parse

    def validate(value: Any, info: Any = None) -> float:
        return check_range(reader(value, kind), kind, value)

    return Annotated[
        float,
        QuantityKind(kind),
        BeforeValidator(validate),
        PlainSerializer((lambda v: v) if kind == "ratio" else (lambda v: format_si(v, kind)),
                        return_type=float if kind == "ratio" else str),
        WithJsonSchema({"type": "string" if kind != "ratio" else ["number", "string"],
                        "description": f"{kind.replace('_', ' ')} with units, e.g. {example}"}),
    ]


QUANTITY_TYPES: dict[str, str] = {
    "Length": "length", "Distance": "distance", "SmallLength": "small_length", "Area": "area", "Mass": "mass",
    "Speed": "speed", "Acceleration": "acceleration", "Time": "time", "Force": "force", "Power": "power",
    "ReactivePower": "reactive_power", "Energy": "energy", "Voltage": "voltage", "Frequency": "frequency",
    "Stiffness": "stiffness", "Damping": "damping", "RotationalStiffness": "rotational_stiffness",
    "RotationalDamping": "rotational_damping", "Inertia": "inertia", "Pressure": "pressure", "Volume": "volume",
    "VolumeRate": "volume_rate", "SpecificEnergyVolume": "specific_energy_volume", "Money": "money",
    "MoneyPerDistance": "money_per_distance", "MoneyPerEnergy": "money_per_energy",
    "MoneyPerVolume": "money_per_volume", "MoneyPerTime": "money_per_time",
    "SpecificResistance": "specific_resistance", "LinearDrag": "linear_drag", "QuadraticDrag": "quadratic_drag",
    "Temperature": "temperature", "Angle": "angle", "Ratio": "ratio",
}
"""The schema types of quantity fields, by name, and their kinds: ``from ipeep.units import Length`` gives
:func:`_quantity_type` of ``"length"``. Each is made at its first import (:func:`__getattr__`), so that a process
that only converts or displays quantities (the report's figure workers) never imports pydantic."""


def __getattr__(name: str) -> Any:
    """The quantity field type ``name`` of :data:`QUANTITY_TYPES`, made once and then a plain module attribute."""
    kind = QUANTITY_TYPES.get(name)
    if kind is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    made = globals()[name] = _quantity_type(kind)
    return made


def __dir__() -> list[str]:
    return sorted({*globals(), *QUANTITY_TYPES})
