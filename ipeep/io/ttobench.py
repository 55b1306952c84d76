"""Import TTOBench tracks and trains (JSON, BSD-2-Clause) into ipeep corridors and trainsets.

TTOBench (Kouzoupis, Pendharkar, Corman, *Operations Research Forum* 4(67), 2023,
doi:10.1007/s43069-023-00248-x) is a library of train trajectory optimisation instances. A track holds
``stops``, ``speed limits`` and ``gradients`` as (position, value) pairs that start sections, and optionally
``curvatures`` as (position, radius at start, radius at end) triples with signed radii (positive: right-hand
turn) and clothoids where the two radii differ. A train holds its mass, rotating-mass factor ``rho``, traction
and regenerative power and force limits, the pneumatic brake force, Davis coefficients r0, r1, r2 (kN and
km/h) and efficiencies (a constant or a table of losses over load and speed).

The conversion builds the document a user would write in YAML and validates it (see
:mod:`ipeep.io.importing`). Everything the source does not say is an assumption written into the document's
``provenance.notes``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ipeep.errors import InputError
from ipeep.io.importing import Imported, finish, mapping, needed_adhesion, number, q, quantity, sections, text
from ipeep.io.loader import load_document
from ipeep.model.trainset import MAX_VEHICLES

LICENSE = "BSD-2-Clause (TTOBench, Copyright (c) 2022 Dimitris Kouzoupis)"

NOMINAL_CAR_LENGTH_M = 25.0
"""Length given to each coach of an imported train whose source states none (TTOBench is a point-mass model)."""

_UNIT_ALIASES = {"permil": "permille", "-": ""}

_LINE_SUPPLY = {"CH": ("15 kV", "16.7 Hz"), "DE": ("15 kV", "16.7 Hz"), "SE": ("15 kV", "16.7 Hz"),
                "NL": ("1.5 kV", "0 Hz"), "CN": ("750 V", "0 Hz")}
"""Nominal line supply by the country prefix of a train id (TTOBench gives none; an assumption, noted)."""


def _unit(entry: dict[str, Any]) -> str:
    unit = entry.get("unit", entry.get("units", ""))
    return _UNIT_ALIASES.get(unit, unit) if isinstance(unit, str) else ""


def table(data: dict[str, Any], key: str, file: str, names: tuple[str, ...], *,
          required: bool = True) -> tuple[tuple[str, ...], list[list[Any]]]:
    """The units and ``values`` rows of a TTOBench table entry with one column per name in ``names``.

    An absent table that is not ``required`` has no rows (and empty units).
    """
    if key not in data and not required:
        return tuple("" for _ in names), []
    entry = mapping(data.get(key), key, file, "a mapping with 'units' and 'values'")
    units = mapping(entry.get("units"), f"{key}.units", file, f"a mapping naming the unit of {', '.join(names)}")
    for name in names:
        if not isinstance(units.get(name), str):
            raise InputError(f"expected the unit of {name!r} as text, got {units.get(name)!r}",
                             field=f"{key}.units.{name}", file=file)
    rows = entry.get("values")
    if not isinstance(rows, list) or not rows:
        raise InputError(f"expected a non-empty list of rows, got {rows!r}"[:120], field=f"{key}.values", file=file)
    for i, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != len(names):
            raise InputError(f"expected a list of {len(names)} items ({', '.join(names)}), got {row!r}",
                             field=f"{key}.values.{i}", file=file)
    return tuple(_UNIT_ALIASES.get(units[n], units[n]) for n in names), rows


def scalar(data: dict[str, Any], key: str, kind: str, file: str, *, required: bool = True) -> float | None:
    """A ``{"unit": ..., "value": ...}`` entry in SI (``kind`` as in :data:`ipeep.units.KINDS`)."""
    if data.get(key) is None and not required:
        return None
    entry = mapping(data.get(key), key, file, "a mapping with 'unit' and 'value'")
    if "value" not in entry:
        raise InputError("missing field", field=f"{key}.value", file=file)
    value = number(entry["value"], f"{key}.value", file)
    unit = _unit(entry)
    if kind == "ratio" and (unit == "" or (unit == "%" and 0 < value <= 1 and key.startswith("efficiency"))):
        return value  # a plain ratio, or a fraction written with a '%' unit (0.9 for 90 %: no 0.9 % efficiency)
    return quantity(value, unit, kind, f"{key}.value", file)


def _steps(rows: list[list[Any]], pos_unit: str, key: str, file: str, *, positive: bool = False,
           allow_inf: bool = False) -> list[tuple[float, Any]]:
    """(position [m], value) of each row; the values (one number, or a tuple of the rest) as in the source."""
    out = []
    for i, (pos, *rest) in enumerate(rows):
        values = tuple(number(v, f"{key}.values.{i}.{j}", file, positive=positive, allow_inf=allow_inf)
                       for j, v in enumerate(rest, start=1))
        out.append((quantity(pos, pos_unit, "distance", f"{key}.values.{i}.0", file),
                    values[0] if len(values) == 1 else values))
    return out


def line_supply(source_id: str) -> tuple[str, str]:
    """Nominal line voltage and frequency for a TTOBench id by its country prefix (default 15 kV 16.7 Hz)."""
    return _LINE_SUPPLY.get(source_id.split("_", 1)[0], ("15 kV", "16.7 Hz"))


def _metadata(data: dict[str, Any], file: str, what: str) -> dict[str, Any]:
    meta = mapping(data.get("metadata"), "metadata", file, f"a mapping with the {what} 'id'")
    text(meta.get("id"), "metadata.id", file)
    return meta


def import_track(path: str | Path) -> Imported:
    """Read a TTOBench track JSON file into an ipeep corridor.

    Stops become stations, speed limits and gradients become sections with exactly the source's positions
    and values, and the signed curvature list becomes curves with spirals (see :func:`curves_from_curvatures`).

    Parameters
    ----------
    path : str or Path
        The TTOBench track file (``tracks/*.json``).

    Returns
    -------
    Imported
        The corridor document, the validated :class:`~ipeep.model.Corridor` and the conversion notes.

    Raises
    ------
    InputError
        Unreadable file, missing field, wrong unit or inconsistent positions (naming file and element).
    """
    file = str(path)
    data = load_document(path)
    meta = _metadata(data, file, "track")
    stops_entry = mapping(data.get("stops"), "stops", file, "a mapping with 'unit' and 'values'")
    if not isinstance(stops_entry.get("values"), list):
        raise InputError(f"expected a list of positions, got {stops_entry.get('values')!r}"[:120],
                         field="stops.values", file=file)
    unit = _unit(stops_entry)
    stops = [quantity(v, unit, "distance", f"stops.values.{i}", file) for i, v in enumerate(stops_entry["values"])]
    if len(stops) < 2 or stops[0] != 0:
        raise InputError("needs at least two stops, the first at position 0", field="stops.values", file=file)
    for i in range(1, len(stops)):
        if stops[i] <= stops[i - 1]:
            raise InputError(f"stops must be in increasing order: {stops[i]:g} m does not follow {stops[i - 1]:g} m",
                             field=f"stops.values.{i}", file=file)
    length = stops[-1]
    notes = [f"TTOBench track {meta['id']} ({meta.get('library version', 'version not stated')})",
             "stops named by order (TTOBench gives positions only); dwell 0 s",
             "superelevation not in the source: curves imported with 0 in cant"]

    (pos_u, v_u), rows = table(data, "speed limits", file, ("position", "velocity"))
    limits = _steps(rows, pos_u, "speed limits", file, positive=True)
    speed_sections = sections(limits, length, "speed limits", file)

    (pos_u, slope_u), rows = table(data, "gradients", file, ("position", "slope"), required=False)
    grade_sections: list[tuple[float, float, Any]] = []
    if rows:
        grade_sections = sections(_steps(rows, pos_u, "gradients", file), length, "gradients", file)
    else:
        slope_u = "permille"
        notes.append("no gradients in the source: level track")

    curves: list[dict[str, Any]] = []
    units, rows = table(data, "curvatures", file, ("position", "radius at start", "radius at end"), required=False)
    if rows:
        elements, radii = [], {}
        steps = _steps(rows, units[0], "curvatures", file, allow_inf=True)
        for i, (start, stop, (r_a, r_b)) in enumerate(sections(steps, length, "curvatures", file)):
            k_a, k_b = (0.0 if math.isinf(r) else 1.0 / quantity(r, u, "length", f"curvatures.values.{i}.{j}", file)
                        for j, r, u in ((1, r_a, units[1]), (2, r_b, units[2])))
            radii.update({abs(k): abs(r) for k, r in ((k_a, r_a), (k_b, r_b)) if k})
            elements.append((start, stop, k_a, k_b))
        curves, curve_notes = curves_from_curvatures(elements, radii, file)
        notes.extend(curve_notes)

    voltage, frequency = line_supply(meta["id"])
    notes.append(f"electrified throughout at {voltage} {frequency} (assumed from the id prefix: TTOBench gives "
                 "no supply and its trains are electric)")
    altitude = scalar(data, "altitude", "length", file, required=False)
    if altitude is not None:
        notes.append(f"altitude at the origin {altitude:g} m (not carried: ipeep takes grades or elevations)")
    doc: dict[str, Any] = {
        "kind": "corridor",
        "name": meta["id"],
        "description": str(meta.get("description", f"TTOBench track {meta['id']}")),
        "length": q(length, "m"),
        "max_speed": q(max(v for _, v in limits), v_u),
        "stations": [{"name": f"stop {i}", "position": q(s, "m")} for i, s in enumerate(stops)],
        "speed_limits": [{"start": q(a, "m"), "end": q(b, "m"), "speed": q(v, v_u)} for a, b, v in speed_sections],
        "grades": [{"start": q(a, "m"), "end": q(b, "m"), "grade": q(g, slope_u)} for a, b, g in grade_sections],
        "curves": curves,
        "electrification": [{"start": "0.0 m", "end": q(length, "m"), "voltage": voltage, "frequency": frequency}],
    }
    return finish(doc, file=file, fmt="ttobench-track", license=str(meta.get("license", LICENSE)), notes=notes,
                  source_id=meta["id"], created_by=str(meta.get("created by", "")))


def curves_from_curvatures(elements: list[tuple[float, float, float, float]], radii: dict[float, float] | None = None,
                           file: str = "") -> tuple[list[dict[str, Any]], list[str]]:
    """ipeep curves from sections of linearly varying signed curvature.

    Each element ``(start_m, end_m, k_start, k_end)`` has curvature [1/m] varying linearly from ``k_start`` to
    ``k_end`` (a clothoid where they differ; positive: right-hand). Constant non-zero curvature becomes a
    curve body. A transition through zero (reverse curve) is first split exactly where its curvature
    vanishes; consecutive transitions then form one spiral (a clothoid of several slopes is kept at its
    total length). A spiral from or to zero curvature becomes the entry or exit spiral of the adjacent body.
    ipeep's spirals run from zero curvature, so a transition between two non-zero curvatures (compound
    curve) cannot be represented exactly: it is given to the sharper of its two bodies as a spiral (that
    body's restriction then covers the whole transition, the conservative choice) and a note says so.

    ``radii`` maps curvature magnitudes [1/m] to the source's radii [m], so that a body's radius is written
    exactly as the source gave it rather than as 1/(1/R); ``file`` names the source in errors.

    Returns
    -------
    (list of dict, list of str)
        Curve documents (radius and positions in m) in order, and the notes on approximations.

    Raises
    ------
    InputError
        A transition that joins no constant-curvature section (ipeep needs a body for every spiral).
    """
    merged: list[list[float]] = []
    for start, end, k_a, k_b in elements:
        pieces = [(start, end, k_a, k_b)]
        if k_a * k_b < 0:
            split = start + (end - start) * k_a / (k_a - k_b)
            pieces = [(start, split, k_a, 0.0), (split, end, 0.0, k_b)]
        for piece in pieces:
            if merged and piece[2] == piece[3] == merged[-1][2] == merged[-1][3]:
                merged[-1][1] = piece[1]
            else:
                merged.append(list(piece))
    spirals: dict[int, list[float]] = {i: [0.0, 0.0] for i, (_, _, k_a, k_b) in enumerate(merged)
                                       if k_a == k_b != 0}
    compound = 0
    i = 0
    while i < len(merged):
        if merged[i][2] == merged[i][3]:
            i += 1
            continue
        j = i  # the run of transitions i..j ends at a body, a tangent or where the curvature passes zero
        while j + 1 < len(merged) and merged[j + 1][2] != merged[j + 1][3] and merged[j][3] != 0:
            j += 1
        k_a, k_b, length = merged[i][2], merged[j][3], merged[j][1] - merged[i][0]
        before = i - 1 if i - 1 in spirals and merged[i - 1][3] == k_a else None
        after = j + 1 if j + 1 in spirals and merged[j + 1][2] == k_b else None
        if k_a != 0 and k_b != 0:
            compound += 1
            target, side = (before, 1) if abs(k_a) > abs(k_b) and before is not None else (after, 0)
            if target is None:
                target, side = before, 1
        else:
            target, side = (before, 1) if k_b == 0 else (after, 0)
        if target is None:
            raise InputError(f"the curvature transition from {merged[i][0]:g} m to {merged[j][1]:g} m joins no "
                             "constant-curvature section; ipeep needs a circular body for every spiral",
                             field="curvatures", file=file)
        spirals[target][side] += length
        i = j + 1
    notes = []
    if compound:
        notes.append(f"{compound} compound transition(s) between two non-zero curvatures given as a spiral of "
                     "the sharper curve (ipeep spirals start from tangent)")
    radii = radii or {}
    docs = []
    for i, (s_in, s_out) in spirals.items():
        start, end, k, _ = merged[i]
        docs.append({"start": q(start, "m"), "end": q(end, "m"), "radius": q(radii.get(abs(k), 1.0 / abs(k)), "m"),
                     "direction": "right" if k > 0 else "left", "spiral_in": q(s_in, "m"), "spiral_out": q(s_out, "m")})
    return docs, notes


def import_train(path: str | Path) -> Imported:
    """Read a TTOBench train JSON file into an ipeep trainset.

    The conversions are exact where ipeep has the quantity: Davis r0 [kN], r1 [kN/(km/h)], r2 [kN/(km/h)^2]
    become ``resistance.coefficients`` a [N], b [N s/m], c [kg/m]; the rotating-mass factor ``rho``
    becomes each car's ``rotating_mass_fraction`` (effective mass m (1 + rho)); traction force and power
    limits become ``max_tractive_effort`` and ``rated_power`` (effort min(F, P/v)); the regenerative limits
    become an electric brake of constant effort with a power limit; the pneumatic force is added to give
    the service braking effort. A constant traction efficiency becomes ``motor_efficiency`` (gear and power
    conditioner 1); a loss table (losses [kW] over load [%] of the available effort and speed) becomes an
    efficiency map, eta = P / (P + losses) with P = load F_avail(v) v, over the points with P > 0.

    Parameters
    ----------
    path : str or Path
        The TTOBench train file (``trains/*.json``).

    Returns
    -------
    Imported
        The trainset document, the validated :class:`~ipeep.model.Trainset` and the conversion notes.

    Raises
    ------
    InputError
        Unreadable file, missing field or wrong unit (naming file and element).
    """
    file = str(path)
    data = load_document(path)
    tid = _metadata(data, file, "train")["id"]
    meta = data["metadata"]

    def get(key: str, kind: str, required: bool = True) -> float | None:
        return scalar(data, key, kind, file, required=required)

    mass = get("mass", "mass")
    rho = get("rho", "ratio")
    traction_power = get("max traction power", "power")
    traction_force = get("max traction force", "force")
    regen_power = get("max reg braking power", "power")
    regen_force = get("max reg braking force", "force")
    pneumatic = get("max pn braking force", "force")
    v_max = get("max speed", "speed")
    r0, r1, r2 = (get(f"rolling resistance r{i}", kind) for i, kind in
                  enumerate(("force", "linear_drag", "quadratic_drag")))
    for key, value in (("mass", mass), ("max speed", v_max), ("max traction force", traction_force),
                       ("max traction power", traction_power)):
        if value <= 0:
            raise InputError(f"must be positive, got {value:g} (SI)", field=f"{key}.value", file=file)
    for key, value in (("max reg braking power", regen_power), ("max reg braking force", regen_force),
                       ("max pn braking force", pneumatic), ("rolling resistance r0", r0),
                       ("rolling resistance r1", r1), ("rolling resistance r2", r2)):
        if value < 0:
            raise InputError(f"must not be negative, got {value:g} (SI)", field=f"{key}.value", file=file)
    if not 0 <= rho < 1:
        raise InputError(f"rho {rho:g} outside [0, 1)", field="rho", file=file)
    coaches, seats = (_count(data, key, default, file) for key, default in (("num coaches", 1), ("num seats", 0)))
    if not 1 <= coaches <= MAX_VEHICLES:
        raise InputError(f"must be at least 1 and at most {MAX_VEHICLES} (ipeep's longest consist), got {coaches}",
                         field="num coaches.value", file=file)
    notes = [f"TTOBench train {tid} ({meta.get('library version', 'version not stated')})",
             f"{coaches} car(s) of equal mass, all axles powered, {NOMINAL_CAR_LENGTH_M:g} m long (length, "
             "axles and truck geometry assumed: TTOBench is a point-mass model)"]

    effective = mass * (1.0 + rho)
    speeds = [v_max * i / 40.0 for i in range(41)]
    electric = [min(regen_force, regen_power / v) if v > 0 else regen_force for v in speeds]
    decel = min((e + pneumatic) / effective for e in electric)
    if decel <= 0:
        raise InputError("the train has no braking effort: max reg braking force and max pn braking force give no "
                         "deceleration at some speed up to max speed", field="max pn braking force.value", file=file)
    max_decel = get("max deceleration", "acceleration", required=False)
    if max_decel is not None:
        if max_decel <= 0:
            raise InputError(f"must be positive (a deceleration of {max_decel:g} m/s^2 cannot stop the train)",
                             field="max deceleration.value", file=file)
        decel = min(decel, max_decel)
    else:
        notes.append("no max deceleration in the source: service rate = the least (regenerative + pneumatic) "
                     "effort over the speed range / effective mass")

    motor_eff: Any = _efficiency(data, "efficiency traction", file, traction_force, traction_power, notes)
    regen_eff = _efficiency(data, "efficiency reg brake", file, regen_force, regen_power, notes)
    country = tid.split("_", 1)[0]
    voltage, frequency = line_supply(tid)
    notes.append(f"line supply {voltage} {frequency} assumed from the id prefix (TTOBench gives none)")
    notes.append("regenerative-brake efficiency kept in attributes (ipeep's TPC applies the traction chain)")
    if coaches > 1 and seats % coaches:
        types = {"car_a": seats // coaches + seats % coaches, "car": seats // coaches}
        consist = [{"type": "car_a", "count": 1}, {"type": "car", "count": coaches - 1}]
    else:
        types = {"car": seats // coaches}
        consist = [{"type": "car", "count": coaches}]
    vehicle_types = {
        name: {"name": f"{tid} car", "type": "multiple_unit", "length": q(NOMINAL_CAR_LENGTH_M, "m"),
               "truck_centres": q(0.7 * NOMINAL_CAR_LENGTH_M, "m"), "truck_wheelbase": "2.5 m", "axles": 4,
               "powered_axles": 4, "empty_mass": q(mass / coaches, "kg"), "seats": n_seats,
               "rotating_mass_fraction": rho}
        for name, n_seats in types.items()}
    attributes: dict[str, Any] = {"regenerative_efficiency": regen_eff if isinstance(regen_eff, float)
                                  else "table (see provenance notes)"}
    accel = get("max acceleration", "acceleration", required=False)
    doc: dict[str, Any] = {
        "kind": "trainset",
        "name": tid,
        "description": str(meta.get("description", f"TTOBench train {tid}")),
        "country": country,
        "max_speed": q(v_max, "m/s"),
        "vehicle_types": vehicle_types,
        "consist": consist,
        "propulsion": {
            "type": "electric",
            "max_tractive_effort": q(traction_force, "N"),
            "rated_power": q(traction_power, "W"),
            "adhesion_coefficient": needed_adhesion(traction_force, mass),
            "gear_efficiency": 1.0, "motor_efficiency": motor_eff, "power_conditioner_efficiency": 1.0,
            "line_voltage": voltage, "line_frequency": frequency,
        },
        "braking": {
            "service_deceleration": q(decel, "m/s**2"),
            "service_effort": [[q(v, "m/s"), q(e + pneumatic, "N")] for v, e in zip(speeds, electric, strict=True)],
            "electric_brake": "regenerative" if regen_force > 0 else "none",
            "electric_brake_effort": [["0 m/s", q(regen_force, "N")], [q(v_max, "m/s"), q(regen_force, "N")]],
            "electric_brake_power": q(regen_power, "W"),
        },
        "resistance": {"model": "coefficients",
                       "coefficients": {"a": q(r0, "N"), "b": q(r1, "N*s/m"), "c": q(r2, "kg/m")}},
        "attributes": attributes,
    }
    if accel is not None:
        doc["operation"] = {"max_acceleration": q(accel, "m/s**2")}
    notes.append("service_effort: regenerative min(F, P/v) + pneumatic force sampled at 41 speeds")
    return finish(doc, file=file, fmt="ttobench-train", license=str(meta.get("license", LICENSE)), notes=notes,
                  source_id=tid, created_by=str(meta.get("created by", "")))


def _efficiency(data: dict[str, Any], key: str, file: str, force_n: float, power_w: float,
                notes: list[str]) -> float | dict[str, Any]:
    """A constant efficiency, or an efficiency map from a TTOBench loss table (see :func:`import_train`)."""
    entry = data.get(key)
    if isinstance(entry, dict) and "values" in entry:
        units, rows = table(data, key, file, ("load", "velocity", "losses"))
        cells: dict[float, dict[float, float]] = {}
        for i, row in enumerate(rows):
            load, v, loss = (quantity(value, unit, kind, f"{key}.values.{i}.{j}", file) for j, (value, unit, kind)
                             in enumerate(zip(row, units, ("ratio", "speed", "power"), strict=True)))
            out = load * min(force_n, power_w / v) * v if v > 0 else 0.0
            if out > 0:
                cells.setdefault(v, {})[load] = out / (out + loss)
        speeds = sorted(cells)
        loads = sorted(cells[speeds[0]]) if speeds else []
        if not speeds or any(sorted(cells[v]) != loads for v in speeds):
            raise InputError("the loss table must be a full grid of loads and speeds", field=key, file=file)
        notes.append(f"{key}: loss table turned into an efficiency map over the points with output power "
                     "(the zero-load and standstill losses are not carried)")
        return {"speeds": [q(v, "m/s") for v in speeds], "effort_fractions": loads,
                "values": [[cells[v][ld] for ld in loads] for v in speeds]}
    eff = scalar(data, key, "ratio", file)
    if not 0 < eff <= 1:
        raise InputError(f"efficiency {eff:g} outside (0, 1]", field=key, file=file)
    return eff


def _count(data: dict[str, Any], key: str, default: int, file: str) -> int:
    """A whole number of a ``{"value": n}`` entry (``default`` when absent)."""
    if key not in data:
        return default
    value = number(mapping(data[key], key, file, "a mapping with 'value'").get("value"), f"{key}.value", file,
                   nonnegative=True)
    if value != int(value):
        raise InputError(f"expected a whole number, got {value:g}", field=f"{key}.value", file=file)
    return int(value)


def import_file(path: str | Path) -> Imported:
    """Import a TTOBench JSON file, a track or a train according to its fields."""
    return (import_track if "stops" in load_document(path) else import_train)(path)
