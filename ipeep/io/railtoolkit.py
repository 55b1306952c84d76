"""Import railtoolkit running paths and rolling stock (schema 2022.05, used by TrainRuns.jl; ISC License).

A running path lists *characteristic sections* ``[position m, speed limit km/h, path resistance permille]``,
each row starting a section that runs to the next row (the last row marks the end). Rolling stock lists
vehicles (mass and load limit in t, length in m, resistance coefficients in permille, rotation mass factor,
tractive effort as ``[km/h, N]`` pairs, braking deceleration ``a_braking``) and trains as formations of
vehicle ids.

The train is converted the way TrainRuns.jl (railtoolkit/TrainRuns.jl, ``src/constructors.jl`` and
``src/formulary.jl``, after Wende, *Fahrdynamik des Schienenverkehrs*, 2003, pp. 151-153) builds its one-
traction-unit train, so that ipeep and TrainRuns compute the same forces:

.. math::

    F_{R,t} &= g\\,(f_{td0}\\,m_{td} + f_{tc0}\\,m_{tc})/1000
              + g\\,f_{t2}\\,m_t/1000\\,\\left(\\frac{v + \\Delta v_{air}}{v_{00}}\\right)^2 \\\\
    F_{R,w} &= g\\,m_w\\,\\left[f_{w0} + f_{w1}\\,\\frac{v}{v_{00}}
              + f_{w2}\\left(\\frac{v + \\Delta v_{air}}{v_{00}}\\right)^2\\right]/1000 \\quad\\text{(passenger)} \\\\
    F_{R,w} &= g\\,m_w\\,\\left[f_{w0} + f_{w2}\\left(\\frac{v}{v_{00}}\\right)^2\\right]/1000
              \\quad\\text{(freight)}

with :math:`g` = 9.80665 m/s², :math:`v_{00}` = 100 km/h, :math:`\\Delta v_{air}` = 15 km/h, the traction
unit's empty mass :math:`m_t = m_{td} + m_{tc}` (driving and carrying axles), the wagons' mass with their load
limits :math:`m_w`, and the wagons' coefficients averaged over the wagons (unweighted, missing ones as 0).
Both are polynomials in :math:`v`, so they expand *exactly* into ipeep's ``A + B v + C v^2``:

.. math::

    A &= \\frac{g}{1000}\\left[f_{td0} m_{td} + f_{tc0} m_{tc} + f_{w0} m_w
         + (f_{t2} m_t + f_{w2} m_w)\\frac{\\Delta v^2}{v_{00}^2}\\right] \\\\
    B &= \\frac{g}{1000}\\left[\\frac{f_{w1} m_w}{v_{00}}
         + 2 (f_{t2} m_t + f_{w2} m_w)\\frac{\\Delta v}{v_{00}^2}\\right]
    \\qquad C = \\frac{g}{1000}\\,\\frac{f_{t2} m_t + f_{w2} m_w}{v_{00}^2}

(for freight the wagon terms in :math:`\\Delta v` and :math:`f_{w1}` drop out). The only inexactness is in
what the coefficients depend on: TrainRuns evaluates them at the full (loaded) wagon mass, and so do the
imported coefficients, which do not change with ipeep's load factor. The train mass is TrainRuns' full mass
(vehicles at their load limits, ``operation.load_factor: 1``) and the rotating-mass allowance reproduces its
effective mass :math:`m_{full}\\,\\xi_{train}`, with
:math:`\\xi_{train} = (\\xi_t m_t + \\sum \\xi_w m_{w,empty}) / m_{empty}`.

References
----------
Wende, D., *Fahrdynamik des Schienenverkehrs*, Teubner, 2003, pp. 8, 13, 151-153.
Brünger, O. and Dahlhaus, E., "Running Time Estimation", in Hansen and Pachl (eds.), *Railway Timetabling
& Operations*, Eurailpress, 2014, ch. 4.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ipeep.errors import InputError
from ipeep.io.importing import Imported, finish, needed_adhesion, number, q, require, text
from ipeep.io.loader import load_document
from ipeep.units import G0_M_PER_S2

LICENSE = "ISC (railtoolkit / TrainRuns.jl, Copyright 2022 Max Kannenberg, Martin Scheidt)"
PATH_SCHEMA = "https://railtoolkit.org/schema/running-path.json"
STOCK_SCHEMA = "https://railtoolkit.org/schema/rolling-stock.json"
SCHEMA_VERSION = "2022.05"

V00_M_PER_S = 100.0 / 3.6
"""Velocity constant of the TrainRuns.jl resistance formulas [m/s] (100 km/h)."""
DELTA_V_AIR_M_PER_S = 15.0 / 3.6
"""Head-wind allowance of the TrainRuns.jl resistance formulas [m/s] (15 km/h)."""
XI_TRACTION, XI_WAGON = 1.09, 1.06
"""TrainRuns.jl's default rotation mass factors of the traction unit and of wagons."""
MU_DEFAULT = 0.2
"""TrainRuns.jl's adhesion coefficient, used for the effort of a traction unit without a table."""
DECEL_FREIGHT, DECEL_PASSENGER = 0.225, 0.375
"""TrainRuns.jl's default braking decelerations [m/s^2] (Brünger and Dahlhaus 2014, p. 74)."""
ASSUMED_DIESEL_EFFICIENCY = 0.35
"""Brake thermal efficiency of the nominal fuel curve of an imported diesel (railtoolkit gives no fuel data)."""
DIESEL_LHV_KWH_PER_L = 9.96
"""Lower heating value of diesel fuel [kWh/L] (about 35.9 MJ/L) for the nominal fuel curve."""

_VEHICLE_TYPES = {"traction unit": "locomotive", "multiple unit": "multiple_unit", "passenger": "coach",
                  "freight": "coach"}


@dataclass(frozen=True)
class TrainRunsTrain:
    """The train as TrainRuns.jl reduces it (SI units, coefficients in permille)."""

    m_td_kg: float
    m_tc_kg: float
    m_wagons_full_kg: float
    m_full_kg: float
    m_empty_kg: float
    xi_train: float
    passenger: bool
    f_td0: float
    f_tc0: float
    f_t2: float
    f_w0: float
    f_w1: float
    f_w2: float

    def resistance_n(self, v_m_per_s: float) -> float:
        """Vehicle resistance [N] at speed ``v_m_per_s`` [m/s] by TrainRuns.jl's formulas (see the module)."""
        g = G0_M_PER_S2
        m_t = self.m_td_kg + self.m_tc_kg
        air = ((v_m_per_s + DELTA_V_AIR_M_PER_S) / V00_M_PER_S) ** 2
        unit = g * (self.f_td0 * self.m_td_kg + self.f_tc0 * self.m_tc_kg) / 1000 + g * self.f_t2 * m_t / 1000 * air
        if self.passenger:
            wagons = self.f_w0 + self.f_w1 * v_m_per_s / V00_M_PER_S + self.f_w2 * air
        else:
            wagons = self.f_w0 + self.f_w2 * (v_m_per_s / V00_M_PER_S) ** 2
        return unit + g * self.m_wagons_full_kg * wagons / 1000

    def davis(self) -> tuple[float, float, float]:
        """The same resistance as ``A`` [N], ``B`` [N s/m], ``C`` [kg/m] of ``A + B v + C v^2`` (exact)."""
        g, v00, dv = G0_M_PER_S2, V00_M_PER_S, DELTA_V_AIR_M_PER_S
        m_t, m_w = self.m_td_kg + self.m_tc_kg, self.m_wagons_full_kg
        shifted = self.f_t2 * m_t + (self.f_w2 * m_w if self.passenger else 0.0)
        quad = self.f_t2 * m_t + self.f_w2 * m_w
        a = g / 1000 * (self.f_td0 * self.m_td_kg + self.f_tc0 * self.m_tc_kg + self.f_w0 * m_w
                        + shifted * dv ** 2 / v00 ** 2)
        b = g / 1000 * ((self.f_w1 * m_w / v00 if self.passenger else 0.0) + 2 * shifted * dv / v00 ** 2)
        c = g / 1000 * quad / v00 ** 2
        return a, b, c


def _document(path: str | Path, schema: str, data: dict[str, Any] | None = None) -> dict[str, Any]:
    """The file's mapping (``data`` if the caller has read it already), refused unless it declares ``schema``."""
    file = str(path)
    data = load_document(path) if data is None else data
    for key in ("schema", "schema_version"):
        if key not in data:
            raise InputError(f"missing field (a railtoolkit file names its schema {schema!r}, "
                             f"version {SCHEMA_VERSION!r})", field=key, file=file)
    if data["schema"] != schema:
        raise InputError(f"schema {data['schema']!r} is not {schema!r}", field="schema", file=file)
    if str(data["schema_version"]) != SCHEMA_VERSION:
        raise InputError(f"schema version {data['schema_version']!r} is not supported (only {SCHEMA_VERSION})",
                         field="schema_version", file=file)
    return data


def _pick(items: Any, key: str, wanted: str | None, file: str, notes: list[str]) -> tuple[int, dict[str, Any]]:
    if not isinstance(items, list) or not items:
        got = "missing" if items is None else f"a {type(items).__name__}"
        raise InputError(f"expected a non-empty list of {key}, got {got}", field=key, file=file)
    for i, item in enumerate(items):
        if not isinstance(item, dict):
            raise InputError(f"expected a mapping, got {type(item).__name__}", field=f"{key}.{i}", file=file)
    if wanted is None:
        if len(items) > 1:
            notes.append(f"the file holds {len(items)} {key}; the first ({items[0].get('id')!r}) was imported")
        return 0, items[0]
    for i, item in enumerate(items):
        if item.get("id") == wanted:
            return i, item
    raise InputError(f"no entry with id {wanted!r} (ids: {[it.get('id') for it in items]})", field=key, file=file)


def import_path(path: str | Path, path_id: str | None = None, *, data: dict[str, Any] | None = None) -> Imported:
    """Read a railtoolkit running path into an ipeep corridor.

    Sections keep the source's positions, speed limits and path resistances; the path resistance [permille]
    becomes the grade (it is the grade plus any curve resistance expressed as an equivalent grade, which
    ipeep then applies as a grade). Positions are measured from the first section's start; the path's two
    ends become the stations; points of interest are recorded in the provenance.

    Parameters
    ----------
    path : str or Path
        The running-path YAML (or JSON) file.
    path_id : str, optional
        The ``id`` of the path to import; default the first.
    data : dict, optional
        The file's contents when already read (:func:`ipeep.io.loader.load_document`), so it is parsed once.

    Raises
    ------
    InputError
        Wrong or missing schema fields, malformed sections (naming file and element).
    """
    file = str(path)
    data = _document(path, PATH_SCHEMA, data)
    notes: list[str] = []
    index, entry = _pick(data.get("paths"), "paths", path_id, file, notes)
    where = f"paths.{index}"
    require(entry, ("name", "id", "characteristic_sections"), where, file)
    rows = entry["characteristic_sections"]
    if not isinstance(rows, list) or len(rows) < 2:
        raise InputError("expected a list of at least two [position, speed, resistance] rows",
                         field=f"{where}.characteristic_sections", file=file)
    parsed = []
    for i, row in enumerate(rows):
        field = f"{where}.characteristic_sections.{i}"
        if not isinstance(row, list) or len(row) != 3:
            raise InputError(f"expected [position m, speed km/h, resistance permille], got {row!r}",
                             field=field, file=file)
        parsed.append((number(row[0], f"{field}.0", file), number(row[1], f"{field}.1", file, positive=True),
                       number(row[2], f"{field}.2", file)))
    for i in range(1, len(parsed)):
        if parsed[i][0] == parsed[i - 1][0]:
            raise InputError(f"two sections start at {parsed[i][0]:g} m",
                             field=f"{where}.characteristic_sections.{i}.0", file=file)
        if parsed[i][0] < parsed[i - 1][0]:
            raise InputError(f"positions must increase along the path: {parsed[i][0]:g} m does not follow "
                             f"{parsed[i - 1][0]:g} m", field=f"{where}.characteristic_sections.{i}.0", file=file)
    origin = parsed[0][0]
    if origin:
        notes.append(f"positions measured from the path's start at {origin:g} m")
    secs = [(a[0] - origin, b[0] - origin, a[1], a[2]) for a, b in zip(parsed, parsed[1:], strict=False)]
    length = parsed[-1][0] - origin
    poi = entry.get("points_of_interest") or []
    if not isinstance(poi, list) or any(not isinstance(p, list) or len(p) != 3 for p in poi):
        raise InputError("expected a list of [position, label, front|rear] rows",
                         field=f"{where}.points_of_interest", file=file)
    positions = [number(p[0], f"{where}.points_of_interest.{i}.0", file) for i, p in enumerate(poi)]
    for i, p in enumerate(poi):
        if not origin <= positions[i] <= parsed[-1][0]:
            raise InputError(f"position {positions[i]:g} m lies outside the path ({origin:g} m to {parsed[-1][0]:g} m)",
                             field=f"{where}.points_of_interest.{i}.0", file=file)
        text(p[1], f"{where}.points_of_interest.{i}.1", file)
        if p[2] not in ("front", "rear"):
            raise InputError(f"expected front or rear (the end of the train the point refers to), got {p[2]!r}",
                             field=f"{where}.points_of_interest.{i}.2", file=file)
    if poi:
        notes.append("points of interest: " + "; ".join(f"{p[1]} at {x - origin:g} m ({p[2]})"
                                                        for x, p in zip(positions, poi, strict=True)))
    notes.append("path resistance (grade and any curve equivalent) imported as grade")
    notes.append("electrified throughout at 15 kV 16.7 Hz (assumed: the schema has no supply); delete the "
                 "electrification block for a non-electrified line")
    doc: dict[str, Any] = {
        "kind": "corridor",
        "name": str(entry["name"]),
        "description": f"railtoolkit running path {entry['id']}",
        "length": q(length, "m"),
        "max_speed": q(max(s[2] for s in secs), "km/h"),
        "stations": [{"name": f"{entry['id']} start", "position": "0.0 m"},
                     {"name": f"{entry['id']} end", "position": q(length, "m")}],
        "speed_limits": [{"start": q(a, "m"), "end": q(b, "m"), "speed": q(v, "km/h")} for a, b, v, _ in secs],
        "grades": [{"start": q(a, "m"), "end": q(b, "m"), "grade": q(r, "permille")} for a, b, _, r in secs],
        "electrification": [{"start": "0.0 m", "end": q(length, "m"), "voltage": "15 kV", "frequency": "16.7 Hz"}],
    }
    return finish(doc, file=file, fmt="railtoolkit-running-path", license=LICENSE, notes=notes,
                  source_id=str(entry["id"]), uuid=str(entry.get("UUID", "")))


def _vehicles(data: dict[str, Any], file: str) -> dict[str, tuple[int, dict[str, Any]]]:
    vehicles = data.get("vehicles")
    if not isinstance(vehicles, list) or not vehicles:
        raise InputError("expected a non-empty list of vehicles", field="vehicles", file=file)
    out = {}
    for i, veh in enumerate(vehicles):
        if not isinstance(veh, dict):
            raise InputError("expected a mapping", field=f"vehicles.{i}", file=file)
        require(veh, ("name", "id", "vehicle_type", "length", "mass"), f"vehicles.{i}", file)
        text(veh["id"], f"vehicles.{i}.id", file)
        if not isinstance(veh["vehicle_type"], str) or veh["vehicle_type"] not in _VEHICLE_TYPES:
            raise InputError(f"unknown vehicle_type {veh['vehicle_type']!r} (one of {sorted(_VEHICLE_TYPES)})",
                             field=f"vehicles.{i}.vehicle_type", file=file)
        for key in ("length", "mass", "mass_traction", "speed_limit"):
            if key in veh:
                number(veh[key], f"vehicles.{i}.{key}", file, positive=True)
        for key in ("load_limit", "base_resistance", "rolling_resistance", "air_resistance"):
            if key in veh:
                number(veh[key], f"vehicles.{i}.{key}", file, nonnegative=True)
        if "rotation_mass" in veh and number(veh["rotation_mass"], f"vehicles.{i}.rotation_mass", file) < 1:
            raise InputError("rotation_mass must be at least 1", field=f"vehicles.{i}.rotation_mass", file=file)
        out[veh["id"]] = (i, veh)
    return out


def reduce_train(train: dict[str, Any], vehicles: dict[str, tuple[int, dict[str, Any]]],
                 file: str, where: str = "trains.0") -> tuple[TrainRunsTrain, dict[str, Any], list[dict[str, Any]]]:
    """Reduce a formation to TrainRuns.jl's train (its one traction unit, and its wagons).

    ``where`` is the train's element in the source (for errors).
    """
    field = f"{where}.formation"
    formation = train.get("formation")
    if not isinstance(formation, list) or not formation:
        raise InputError("expected a non-empty list of vehicle ids", field=field, file=file)
    for i, vid in enumerate(formation):
        text(vid, f"{field}.{i}", file)
    missing = [v for v in formation if v not in vehicles]
    if missing:
        raise InputError(f"vehicle(s) {missing} of the formation are not in the file's vehicles",
                         field=field, file=file)
    used = [vehicles[v][1] for v in formation]
    powered = [v for v in used if v["vehicle_type"] in ("traction unit", "multiple unit")]
    if len(powered) != 1:
        raise InputError(f"the formation has {len(powered)} traction or multiple units; TrainRuns.jl's train "
                         "model (schema 2022.05) takes exactly one", field=field, file=file)
    unit, wagons = powered[0], [v for v in used if v is not powered[0]]
    passenger = any(v["vehicle_type"] in ("passenger", "multiple unit") for v in used)
    m_t = unit["mass"] * 1000.0
    m_td = unit.get("mass_traction", unit["mass"]) * 1000.0
    if m_td > m_t:
        raise InputError("mass_traction exceeds mass", field=f"vehicles.{vehicles[unit['id']][0]}.mass_traction",
                         file=file)
    full = sum((v["mass"] + v.get("load_limit", 0.0)) * 1000.0 for v in used)
    empty = sum(v["mass"] * 1000.0 for v in used)
    wagons_full = sum((v["mass"] + v.get("load_limit", 0.0)) * 1000.0 for v in wagons)

    def mean(key: str) -> float:
        return sum(v.get(key, 0.0) for v in wagons) / len(wagons) if wagons else 0.0

    rot = unit.get("rotation_mass", XI_TRACTION) * m_t + sum(v.get("rotation_mass", XI_WAGON) * v["mass"] * 1000.0
                                                            for v in wagons)
    reduced = TrainRunsTrain(
        m_td_kg=m_td, m_tc_kg=m_t - m_td, m_wagons_full_kg=wagons_full, m_full_kg=full, m_empty_kg=empty,
        xi_train=rot / empty, passenger=passenger, f_td0=unit.get("base_resistance", 0.0),
        f_tc0=unit.get("rolling_resistance", 0.0), f_t2=unit.get("air_resistance", 0.0),
        f_w0=mean("base_resistance"), f_w1=mean("rolling_resistance"), f_w2=mean("air_resistance"))
    return reduced, unit, used


def _axles(m_td: float, m_t: float) -> tuple[int, int]:
    """Axles and powered axles whose ratio reproduces the driving mass (4 axles unless another count fits)."""
    for axles in (4, 6, 8, 3, 2, 5, 10, 12):
        powered = axles * m_td / m_t
        if abs(powered - round(powered)) < 0.01 and round(powered) > 0:
            return axles, round(powered)
    return 4, max(1, round(4 * m_td / m_t))


def import_rolling_stock(path: str | Path, train_id: str | None = None,
                         line_voltage: str = "15 kV", line_frequency: str = "16.7 Hz", *,
                         data: dict[str, Any] | None = None) -> Imported:
    """Read a railtoolkit rolling-stock file (one train's formation) into an ipeep trainset.

    See the module for the resistance, mass and rotating-mass conversion. The tractive effort table is
    carried as is (TrainRuns interpolates it linearly and holds the last value, as ipeep does); a traction
    unit without a table gets TrainRuns' adhesion-limited constant effort (mu = 0.2). The braking rate is the
    unit's ``a_braking`` or TrainRuns' default (0.225 m/s^2 freight, 0.375 m/s^2 passenger).

    Parameters
    ----------
    path : str or Path
        The rolling-stock YAML (or JSON) file.
    train_id : str, optional
        The ``id`` of the train to import; default the first.
    line_voltage, line_frequency : str
        Line supply of an electric unit (railtoolkit gives none; default German 15 kV 16.7 Hz).
    data : dict, optional
        The file's contents when already read, so it is parsed once.

    Raises
    ------
    InputError
        Wrong or missing schema fields, unknown vehicles, a formation TrainRuns.jl cannot model.
    """
    file = str(path)
    data = _document(path, STOCK_SCHEMA, data)
    notes: list[str] = []
    index, train = _pick(data.get("trains"), "trains", train_id, file, notes)
    require(train, ("name", "id", "formation"), f"trains.{index}", file)
    vehicles = _vehicles(data, file)
    reduced, unit, used = reduce_train(train, vehicles, file, f"trains.{index}")
    unit_at = f"vehicles.{vehicles[unit['id']][0]}"
    power_type = unit.get("power_type", "electric")
    if power_type not in ("electric", "diesel"):
        raise InputError(f"power_type {power_type!r} is not supported by ipeep (electric or diesel)",
                         field=f"{unit_at}.power_type", file=file)
    speed_limits = [v["speed_limit"] for v in used if "speed_limit" in v]
    v_max = min(speed_limits) / 3.6 if speed_limits else 140.0
    effort = unit.get("tractive_effort")
    if effort is None:
        effort = [[0.0, reduced.m_td_kg * G0_M_PER_S2 * MU_DEFAULT], [v_max * 3.6, reduced.m_td_kg * G0_M_PER_S2
                                                                       * MU_DEFAULT]]
        notes.append("no tractive effort table: TrainRuns' constant m_td g mu (mu = 0.2)")
    where = f"{unit_at}.tractive_effort"
    if not isinstance(effort, list) or any(not isinstance(r, list) or len(r) != 2 for r in effort):
        raise InputError("expected a list of [speed km/h, force N] pairs", field=where, file=file)
    if len(effort) < 2:
        raise InputError(f"expected at least two [speed km/h, force N] pairs, got {len(effort)}", field=where,
                         file=file)
    pairs = [(number(s, f"{where}.{i}.0", file, nonnegative=True), number(f, f"{where}.{i}.1", file, nonnegative=True))
             for i, (s, f) in enumerate(effort)]
    for i in range(1, len(pairs)):
        if pairs[i][0] <= pairs[i - 1][0]:
            raise InputError(f"speeds must increase: {pairs[i][0]:g} km/h does not follow {pairs[i - 1][0]:g} km/h",
                             field=f"{where}.{i}.0", file=file)
    rated_power = max(s / 3.6 * f for s, f in pairs)
    if not rated_power > 0:
        raise InputError("the table gives no tractive power (speed x force is 0 at every entry): it needs at least "
                         "one entry with a positive speed and force", field=where, file=file)
    if "a_braking" in unit:
        decel = abs(number(unit["a_braking"], f"{unit_at}.a_braking", file))
        if decel == 0:
            raise InputError("a braking deceleration of 0 cannot stop the train", field=f"{unit_at}.a_braking",
                             file=file)
    else:
        decel = DECEL_PASSENGER if reduced.passenger else DECEL_FREIGHT
        notes.append(f"no a_braking: TrainRuns' default {decel:g} m/s^2 for a "
                     f"{'passenger' if reduced.passenger else 'freight'} train")
    rot_fraction = reduced.m_full_kg * (reduced.xi_train - 1.0) / reduced.m_empty_kg
    a, b, c = reduced.davis()

    vehicle_types: dict[str, Any] = {}
    for veh in {v["id"]: v for v in used}.values():
        m = veh["mass"] * 1000.0
        m_driving = reduced.m_td_kg if veh is unit else 0.0
        axles, powered = _axles(m_driving, m) if veh is unit else (4, 0)
        length = float(veh["length"])
        vehicle_types[veh["id"]] = {
            "name": str(veh["name"]), "type": _VEHICLE_TYPES[veh["vehicle_type"]], "length": q(length, "m"),
            "truck_centres": q(0.7 * length, "m"), "truck_wheelbase": "2.5 m", "axles": axles,
            "powered_axles": powered, "empty_mass": q(m, "kg"),
            "loaded_mass": q(m + veh.get("load_limit", 0.0) * 1000.0, "kg"),
            "rotating_mass_fraction": rot_fraction}
    consist: list[dict[str, Any]] = []
    for vid in train["formation"]:
        if consist and consist[-1]["type"] == vid:
            consist[-1]["count"] += 1
        else:
            consist.append({"type": vid, "count": 1})
    notes += ["vehicles at their load limits (operation.load_factor 1), as TrainRuns' full train mass",
              f"rotating-mass fraction {rot_fraction:.6g} of empty mass on every vehicle reproduces TrainRuns' "
              f"effective mass m_full xi_train (xi_train {reduced.xi_train:.6g})",
              "axles, truck geometry and the 0.7 x length truck centres assumed (not in the schema)",
              "resistance converted exactly from TrainRuns.jl's formulas (Wende 2003) at the full wagon mass"]
    propulsion: dict[str, Any] = {
        "type": power_type,
        "tractive_effort": [[q(s, "km/h"), q(f, "N")] for s, f in pairs],
        "rated_power": q(rated_power, "W"),
        "adhesion_coefficient": needed_adhesion(max(f for _, f in pairs), reduced.m_td_kg),
    }
    if power_type == "electric":
        propulsion |= {"line_voltage": line_voltage, "line_frequency": line_frequency}
        notes.append(f"line supply {line_voltage} {line_frequency} assumed (not in the schema)")
    else:
        fuel_rate = rated_power / ASSUMED_DIESEL_EFFICIENCY / (DIESEL_LHV_KWH_PER_L * 3.6e6)
        propulsion |= {"engines": 1, "fuel_curve": [
            {"power": "0 W", "fuel_rate": q(0.05 * fuel_rate * 1000.0, "L/s")},
            {"power": q(rated_power, "W"), "fuel_rate": q(fuel_rate * 1000.0, "L/s")}]}
        notes.append(f"nominal fuel curve assumed (brake efficiency {ASSUMED_DIESEL_EFFICIENCY:g}, idle 5 %): "
                     "railtoolkit has no fuel data")
    doc: dict[str, Any] = {
        "kind": "trainset",
        "name": str(train["name"]),
        "description": f"railtoolkit train {train['id']}: {', '.join(train['formation'])}",
        "country": "DEU",
        "max_speed": q(v_max, "m/s"),
        "vehicle_types": vehicle_types,
        "consist": consist,
        "propulsion": propulsion,
        "braking": {"service_deceleration": q(decel, "m/s**2")},
        "resistance": {"model": "coefficients", "coefficients": {"a": q(a, "N"), "b": q(b, "N*s/m"),
                                                                 "c": q(c, "kg/m")}},
        "operation": {"load_factor": 1.0},
    }
    if not math.isfinite(a + b + c):
        raise InputError("resistance coefficients are not finite", file=file)
    return finish(doc, file=file, fmt="railtoolkit-rolling-stock", license=LICENSE, notes=notes,
                  source_id=str(train["id"]))


def import_file(path: str | Path) -> Imported:
    """Import a railtoolkit file: a running path or rolling stock according to its ``schema``."""
    data = load_document(path)  # read and parsed once (a long running path is megabytes of YAML)
    if data.get("schema") == STOCK_SCHEMA or "vehicles" in data or "trains" in data:
        return import_rolling_stock(path, data=data)
    return import_path(path, data=data)
