"""The curve table of sec. B.5 and the restriction profile it hands to the train performance calculator.

For every curve and vehicle: the corridor data, the unbalance speeds for U = 0, 3 and 6 in (B-1), the
one-third-rule speed (B-22), the passenger lateral acceleration speed (B-25) and the track restriction. The most
restrictive of the one-third rule, the track restriction and the unbalance speed at the permitted unbalance
(3 in for passive, 6 in for active suspensions, as sec. B.5 says; configurable) is flagged. With several
vehicles the lowest restrictive speed of each curve is kept, as the program of sec. B.5 does.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ipeep.curves.carbody import (
    DEFAULT_G_MAX,
    REPORT_SPEED_TOLERANCE_M_PER_S,
    one_third_rule_speed,
    passenger_acceleration_speed,
)
from ipeep.curves.unbalance import UNBALANCES_M, unbalance_speed
from ipeep.curves.vehicle import (
    CurveVehicle,
    SeriesModel,
    curve_vehicle_from_model,
    load_vector_limit,
    stack_vehicles,
)
from ipeep.errors import ConvergenceError, InputError
from ipeep.model.corridor import Corridor, Curve
from ipeep.model.trainset import Trainset
from ipeep.model.vehicle import Vehicle
from ipeep.restrictions import SpeedRestriction
from ipeep.units import INCH_M

PASSIVE_UNBALANCE_M = 3.0 * INCH_M
"""Permitted unbalance of a passive suspension in the comparison of sec. B.5 [m]."""
ACTIVE_UNBALANCE_M = 6.0 * INCH_M
"""Permitted unbalance of an active (tilting) suspension in the comparison of sec. B.5 [m]."""

CRITERIA = ("unbalance", "one-third rule", "passenger acceleration", "track")
"""Names of the speed criteria, in the order of :attr:`CurveTable.limiting_criterion` indices."""

Array = NDArray[np.float64]


@dataclass(frozen=True)
class TableVehicle:
    """One vehicle evaluated in the table.

    Attributes
    ----------
    label : str
        ``"trainset / vehicle"`` or the vehicle name.
    active : bool
        Active (tilting) suspension.
    permitted_unbalance_m : float
        Unbalance it is compared against [m].
    has_suspension : bool
        Whether it has a ``suspension`` block (without one only the unbalance criterion applies).
    """

    label: str
    active: bool
    permitted_unbalance_m: float
    has_suspension: bool

    def to_dict(self) -> dict[str, Any]:
        """The vehicle's entry of :meth:`CurveTable.to_dict`."""
        return {"name": self.label, "active": self.active, "permitted_unbalance_m": self.permitted_unbalance_m,
                "has_suspension": self.has_suspension}


def _num(x: float) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass(frozen=True)
class CurveTable:
    """Curve speeds of sec. B.5 for the curves of a corridor and a set of vehicles (SI).

    Arrays are indexed ``[vehicle, curve]`` (``unbalance_speeds_m_per_s`` ``[U, curve]`` for U = 0, 3, 6 in);
    NaN marks a speed that does not apply (no suspension data, no track restriction).
    """

    corridor: str
    effective_gauge_m: float
    load_vector_limit_m: float
    g_max: float
    include_passenger: bool
    curves: tuple[Curve, ...]
    vehicles: tuple[TableVehicle, ...]
    unbalance_speeds_m_per_s: Array
    permitted_speed_m_per_s: Array
    one_third_speed_m_per_s: Array
    passenger_speed_m_per_s: Array
    track_speed_m_per_s: Array
    limiting_speed_m_per_s: Array
    limiting_criterion: NDArray[np.int64]

    @property
    def lowest_vehicle(self) -> NDArray[np.int64]:
        """Index of the vehicle with the lowest restrictive speed of each curve."""
        return np.argmin(self.limiting_speed_m_per_s, axis=0) if self.curves else np.zeros(0, dtype=np.int64)

    @property
    def lowest_speed_m_per_s(self) -> Array:
        """The lowest restrictive speed of each curve over all vehicles [m/s]."""
        return np.min(self.limiting_speed_m_per_s, axis=0) if self.curves else np.zeros(0)

    def lowest_criterion(self, curve: int) -> str:
        """Name of the criterion that sets the lowest speed of a curve."""
        return CRITERIA[int(self.limiting_criterion[self.lowest_vehicle[curve], curve])]

    def restrictions(self) -> list[SpeedRestriction]:
        """The lowest restrictive speed of each curve over its full extent, spirals included."""
        out = []
        lowest, who = self.lowest_speed_m_per_s, self.lowest_vehicle
        for j, curve in enumerate(self.curves):
            start, end = curve.extent
            criterion = CRITERIA[int(self.limiting_criterion[who[j], j])]
            reason = f"curve {curve_label(curve, j)}: {criterion} ({self.vehicles[who[j]].label})"
            out.append(SpeedRestriction(start, end, float(lowest[j]), reason))
        return out

    def to_dict(self) -> dict[str, Any]:
        """Corridor data, speeds per vehicle and the lowest per curve, and the TPC restrictions (SI keys)."""
        curves = []
        for j, c in enumerate(self.curves):
            start, end = c.extent
            per_vehicle = [{
                "vehicle": veh.label,
                "permitted_unbalance_speed_m_per_s": _num(self.permitted_speed_m_per_s[i, j]),
                "one_third_rule_speed_m_per_s": _num(self.one_third_speed_m_per_s[i, j]),
                "passenger_acceleration_speed_m_per_s": _num(self.passenger_speed_m_per_s[i, j]),
                "limiting_speed_m_per_s": _num(self.limiting_speed_m_per_s[i, j]),
                "limiting_criterion": CRITERIA[int(self.limiting_criterion[i, j])],
            } for i, veh in enumerate(self.vehicles)]
            curves.append({
                "index": j, "name": c.name, "start_m": c.start, "end_m": c.end,
                "extent_start_m": start, "extent_end_m": end, "radius_m": c.radius_m,
                "degree_of_curve_deg": math.degrees(c.degree_rad), "superelevation_m": c.superelevation,
                "spiral_in_m": c.spiral_in, "spiral_out_m": c.spiral_out, "direction": c.direction,
                "track_speed_m_per_s": _num(self.track_speed_m_per_s[j]),
                **{f"unbalance_{round(u / INCH_M)}in_speed_m_per_s": _num(self.unbalance_speeds_m_per_s[k, j])
                   for k, u in enumerate(UNBALANCES_M)},
                "vehicles": per_vehicle,
                "limiting_speed_m_per_s": _num(self.lowest_speed_m_per_s[j]),
                "limiting_vehicle": self.vehicles[self.lowest_vehicle[j]].label,
                "limiting_criterion": self.lowest_criterion(j),
            })
        return {
            "corridor": self.corridor, "effective_gauge_m": self.effective_gauge_m,
            "load_vector_limit_m": self.load_vector_limit_m, "g_max": self.g_max,
            "criteria": [c for c in CRITERIA if self.include_passenger or c != "passenger acceleration"],
            "vehicles": [v.to_dict() for v in self.vehicles],
            "curves": curves,
            "restrictions": [r.to_dict() for r in self.restrictions()],
        }

    def to_frame(self) -> Any:
        """The table as a pandas DataFrame, one row per curve and vehicle (:func:`ipeep.frames.curve_table_frame`)."""
        from ipeep.frames import curve_table_frame

        return curve_table_frame(self)

    def csv_rows(self) -> tuple[list[str], list[list[Any]]]:
        """Header and rows (one per curve and vehicle, SI) for a CSV file."""
        header = ["curve", "name", "vehicle", "start_m", "end_m", "radius_m", "degree_of_curve_deg",
                  "superelevation_m", "track_speed_m_per_s", "unbalance_0in_speed_m_per_s",
                  "unbalance_3in_speed_m_per_s", "unbalance_6in_speed_m_per_s", "permitted_unbalance_m",
                  "permitted_unbalance_speed_m_per_s", "one_third_rule_speed_m_per_s",
                  "passenger_acceleration_speed_m_per_s", "limiting_speed_m_per_s", "limiting_criterion",
                  "lowest_of_curve"]
        rows = []
        for j, c in enumerate(self.curves):
            for i, veh in enumerate(self.vehicles):
                values = [self.track_speed_m_per_s[j],
                          *self.unbalance_speeds_m_per_s[:, j], veh.permitted_unbalance_m,
                          self.permitted_speed_m_per_s[i, j], self.one_third_speed_m_per_s[i, j],
                          self.passenger_speed_m_per_s[i, j], self.limiting_speed_m_per_s[i, j]]
                rows.append([j, c.name, veh.label, c.start, c.end, c.radius_m, math.degrees(c.degree_rad),
                             c.superelevation, *("" if _num(x) is None else float(x) for x in values),
                             CRITERIA[int(self.limiting_criterion[i, j])], int(self.lowest_vehicle[j] == i)])
        return header, rows


def curve_label(curve: Curve, index: int) -> str:
    """The name of a curve, or its 1-based number."""
    return curve.name or str(index + 1)


def _expand(items: Trainset | Vehicle | Sequence[Trainset | Vehicle], *, passive_unbalance_m: float,
            active_unbalance_m: float,
            permitted_unbalance_m: float | None) -> list[tuple[TableVehicle, Vehicle, Trainset | None]]:
    entries = [items] if isinstance(items, Trainset | Vehicle) else list(items)
    if not entries:
        raise InputError("no trainsets or vehicles to evaluate")
    out = []
    for entry in entries:
        if isinstance(entry, Trainset):
            seen: dict[str, Vehicle] = {}
            for consist in entry.consist:
                seen.setdefault(consist.type, entry.vehicle_types[consist.type])
            members = [(f"{entry.name} / {v.name}", v, entry) for v in seen.values()]
            train_unbalance = entry.tilt_permitted_unbalance
        elif isinstance(entry, Vehicle):
            members, train_unbalance = [(entry.name, entry, None)], None
        else:
            raise InputError(f"expected trainsets or vehicles, got {type(entry).__name__}")
        for label, vehicle, trainset in members:
            active = vehicle.suspension is not None and vehicle.suspension.is_active
            if permitted_unbalance_m is not None:
                unbalance = permitted_unbalance_m
            elif train_unbalance is not None:
                unbalance = train_unbalance
            else:
                unbalance = active_unbalance_m if active else passive_unbalance_m
            out.append((TableVehicle(label, active, unbalance, vehicle.suspension is not None), vehicle, trainset))
    return out


def curve_table(trainsets_or_vehicles: Trainset | Vehicle | Sequence[Trainset | Vehicle], corridor: Corridor, *,
                limit: str | float = "loose", g_max: float = DEFAULT_G_MAX,
                passive_unbalance_m: float = PASSIVE_UNBALANCE_M, active_unbalance_m: float = ACTIVE_UNBALANCE_M,
                permitted_unbalance_m: float | None = None, load_factor: float | None = None,
                include_passenger: bool = False, tol_m_per_s: float = REPORT_SPEED_TOLERANCE_M_PER_S,
                series: SeriesModel = "exact") -> CurveTable:
    """The curve speeds of sec. B.5 for every curve of ``corridor`` and every vehicle.

    Parameters
    ----------
    trainsets_or_vehicles : Trainset, Vehicle or a sequence of them
        A trainset contributes each of its vehicle types once, carrying its passenger load
        (``load_factor`` x passenger mass per seat) and its ``tilt_permitted_unbalance``.
    corridor : Corridor
        Curves and effective gauge ``G``.
    limit : {"loose", "strict", "8.25in"} or float
        Load-vector limit of the one-third rule (:data:`~ipeep.curves.vehicle.LOAD_VECTOR_LIMITS`) or [m].
    g_max : float
        Passenger lateral acceleration limit [g] of eq. (B-25).
    passive_unbalance_m, active_unbalance_m : float
        Permitted unbalance of passive and active suspensions [m] (sec. B.5: 3 in and 6 in).
    permitted_unbalance_m : float, optional
        One permitted unbalance for every vehicle [m], overriding the above and the trainsets' own.
    load_factor : float, optional
        Passenger load factor [-]; default each trainset's ``operation.load_factor``.
    include_passenger : bool
        Also flag the passenger acceleration speed as a restriction (sec. B.5 compares only the one-third rule,
        the track restriction and the unbalance speed; the comfort limit is carried by the permitted unbalance).
    tol_m_per_s : float
        Convergence tolerance of the tilt, stop and roll iterations [m/s] (report: 0.5 mph).
    series : {"exact", "report"}
        Series-spring forms of (B-6), (B-7).

    Returns
    -------
    CurveTable

    Raises
    ------
    InputError
        Bad option values or vehicle data (e.g. a permitted unbalance beyond the gauge).

    Notes
    -----
    The restrictive speed of vehicle ``i`` in curve ``j`` and the speed handed to the performance calculator:

    .. math:: V_{ij} = \\min\\left(V_{B-1}(R_j, E_j, U_i),\\ V_{1/3,ij},\\ [V_{a,ij}],\\ V_{track,j}\\right),
              \\qquad V_j = \\min_i V_{ij}

    with :math:`U_i` the permitted unbalance (3 in passive, 6 in active) and the passenger-acceleration speed
    :math:`V_a` of (B-25) only with ``include_passenger``; a criterion that does not apply (no suspension data, no
    posted track speed) is left out of the minimum.

    References
    ----------
    Report, appendix B, sec. B.5 and figure B-2.
    """
    return _table(trainsets_or_vehicles, corridor, limit=limit, g_max=g_max, passive_unbalance_m=passive_unbalance_m,
                  active_unbalance_m=active_unbalance_m, permitted_unbalance_m=permitted_unbalance_m,
                  load_factor=load_factor, include_passenger=include_passenger, tol_m_per_s=tol_m_per_s,
                  series=series, complete=True)


def _table(trainsets_or_vehicles: Trainset | Vehicle | Sequence[Trainset | Vehicle], corridor: Corridor, *,
           limit: str | float = "loose", g_max: float = DEFAULT_G_MAX,
           passive_unbalance_m: float = PASSIVE_UNBALANCE_M, active_unbalance_m: float = ACTIVE_UNBALANCE_M,
           permitted_unbalance_m: float | None = None, load_factor: float | None = None,
           include_passenger: bool = False, tol_m_per_s: float = REPORT_SPEED_TOLERANCE_M_PER_S,
           series: SeriesModel = "exact", complete: bool) -> CurveTable:
    """:func:`curve_table`; with ``complete`` false only the speeds the limiting speeds depend on are computed
    (no unbalance-speed columns, no passenger-acceleration speeds unless ``include_passenger``: those are
    left NaN), for :func:`curve_restrictions`, whose restrictions come from the limiting speeds alone."""
    for name, value in (("passive_unbalance_m", passive_unbalance_m), ("active_unbalance_m", active_unbalance_m),
                        ("permitted_unbalance_m", permitted_unbalance_m)):
        if value is not None and not (math.isfinite(value) and value >= 0):
            raise InputError(f"{name} must be zero or positive (got {value!r})", field=name)
    limit_m = load_vector_limit(limit)
    members = _expand(trainsets_or_vehicles, passive_unbalance_m=passive_unbalance_m,
                      active_unbalance_m=active_unbalance_m, permitted_unbalance_m=permitted_unbalance_m)
    curves = tuple(corridor.curves)
    gauge = corridor.effective_gauge
    for j, c in enumerate(curves):
        if c.superelevation >= gauge:
            raise InputError(f"curve {curve_label(c, j)}: superelevation {c.superelevation / INCH_M:.2f} in is not "
                             f"less than the effective gauge {gauge / INCH_M:.2f} in",
                             field=f"curves.{j}.superelevation")
    nv, nc = len(members), len(curves)
    radius = np.array([c.radius_m for c in curves], dtype=float)
    cant = np.array([c.superelevation for c in curves], dtype=float)
    track = np.array([math.nan if c.speed is None else c.speed for c in curves], dtype=float)
    one_third = np.full((nv, nc), math.nan)
    passenger = np.full((nv, nc), math.nan)
    permitted_u = np.array([m[0].permitted_unbalance_m for m in members])[:, None]
    if nc:
        u_speeds = np.array([unbalance_speed(radius, cant, u, gauge) for u in UNBALANCES_M]) if complete \
            else np.full((len(UNBALANCES_M), nc), math.nan)
        permitted = unbalance_speed(radius[None, :], cant[None, :], permitted_u, gauge)
        with_susp = [i for i, m in enumerate(members) if m[0].has_suspension]
        if with_susp:
            vehicles = tuple(curve_vehicle_from_model(members[i][1], members[i][2], load_factor=load_factor)
                             for i in with_susp)
            geometry = (tuple(radius.tolist()), tuple(cant.tolist()), gauge, tol_m_per_s, series)
            try:
                one_third[with_susp] = _vehicle_speeds("one-third rule", vehicles, *geometry, limit_m)
                if complete or include_passenger:
                    passenger[with_susp] = _vehicle_speeds("passenger acceleration", vehicles, *geometry, g_max)
            except ConvergenceError as exc:
                raise _unsettled(exc, [members[i] for i in with_susp], curves) from None
    else:
        u_speeds, permitted = np.zeros((len(UNBALANCES_M), 0)), np.zeros((nv, 0))
    candidates = np.stack([
        permitted,
        one_third,
        passenger if include_passenger else np.full((nv, nc), math.nan),
        np.broadcast_to(track, (nv, nc)),
    ])
    candidates = np.where(np.isnan(candidates), np.inf, candidates)
    criterion = np.argmin(candidates, axis=0)
    limiting = np.min(candidates, axis=0)
    return CurveTable(
        corridor=corridor.name, effective_gauge_m=gauge, load_vector_limit_m=limit_m, g_max=g_max,
        include_passenger=include_passenger, curves=curves, vehicles=tuple(m[0] for m in members),
        unbalance_speeds_m_per_s=u_speeds, permitted_speed_m_per_s=permitted, one_third_speed_m_per_s=one_third,
        passenger_speed_m_per_s=passenger, track_speed_m_per_s=track, limiting_speed_m_per_s=limiting,
        limiting_criterion=criterion,
    )


VEHICLE_SPEEDS_KEPT = 64
"""Sets of one-third-rule or passenger-acceleration speeds :func:`_vehicle_speeds` keeps (the most recent)."""


def _unsettled(exc: ConvergenceError, members: list[tuple[TableVehicle, Vehicle, Trainset | None]],
               curves: tuple[Curve, ...]) -> ConvergenceError:
    """``exc`` of the batched iteration over ``[vehicle, curve]``, naming the vehicle and curve that did not settle
    and, for a trainset's vehicle, the field of its suspension (the data at fault, not the corridor's)."""
    if len(exc.unsettled) != 2:
        return exc
    row, column = exc.unsettled
    table_vehicle, vehicle, trainset = members[row]
    key = trainset.type_key(vehicle) if trainset else None
    where = f"{table_vehicle.label} in curve {curve_label(curves[column], column)}"
    field = "" if key is None else f"vehicle_types.{key}.suspension"
    return ConvergenceError(f"{where}: {exc.problems[0].message}", field=field, unsettled=exc.unsettled)


@lru_cache(maxsize=VEHICLE_SPEEDS_KEPT)
def _vehicle_speeds(criterion: str, vehicles: tuple[CurveVehicle, ...], radius_m: tuple[float, ...],
                    superelevation_m: tuple[float, ...], gauge_m: float, tol_m_per_s: float, series: SeriesModel,
                    limit: float) -> Array:
    """The one-third-rule speeds (B-22) of the vehicles against the curves (``limit`` the load-vector limit [m]),
    or their passenger-acceleration speeds (B-25) (``limit`` = ``g_max`` [g]), ``[vehicle, curve]`` [m/s].

    Worked out once for each set of vehicle parameters and curve geometry (all values, so equal inputs give the
    very same speeds): the permitted unbalance does not enter them, so the cases of a sweep over it, or over
    anything but the vehicles' suspension and loaded mass, share them. The array is read-only.
    """
    stacked = stack_vehicles(list(vehicles))
    radius, cant = np.array(radius_m), np.array(superelevation_m)
    if criterion == "one-third rule":
        speeds = one_third_rule_speed(stacked, radius, cant, gauge_m, limit_m=limit, tol_m_per_s=tol_m_per_s,
                                      series=series)
    else:
        speeds = passenger_acceleration_speed(stacked, radius, cant, gauge_m, g_max=limit, tol_m_per_s=tol_m_per_s,
                                              series=series)
    speeds = np.asarray(speeds, dtype=float)
    speeds.flags.writeable = False
    return speeds


def curve_restrictions(trainset: Trainset, corridor: Corridor, **options: Any) -> list[SpeedRestriction]:
    """Train-dependent speed restrictions of the curves of a corridor, for the train performance calculator.

    One :class:`~ipeep.restrictions.SpeedRestriction` per curve over its full extent including the spirals
    (:attr:`~ipeep.model.corridor.Curve.extent`), at the lowest restrictive speed of sec. B.5 over the
    trainset's vehicle types. Vehicles with a ``suspension`` block are checked against the one-third rule too;
    every vehicle against the unbalance speed at the permitted unbalance and the curve's track restriction.

    Parameters
    ----------
    trainset : Trainset
        The train.
    corridor : Corridor
        The route.
    **options
        Keyword options of :func:`curve_table`.

    Returns
    -------
    list of SpeedRestriction
        Position-ordered as the corridor's curves (which do not overlap).

    References
    ----------
    Report, appendix B, sec. B.5 (the restrictive speeds "punched onto cards ... for use in the TPC").
    """
    try:
        key = _restrictions_key(trainset, corridor, options)
    except (InputError, TypeError):  # bad options or data: the table names them
        key = None
    with _restrictions_lock:
        held = _restrictions.get(key)
        if held is not None and held[0] is corridor:
            _restrictions.move_to_end(key)
            return list(held[1])
    restrictions = tuple(sorted(_table([trainset], corridor, **options, complete=False).restrictions(),
                                key=lambda r: r.start_m))
    if key is not None:
        with _restrictions_lock:
            _restrictions[key] = (corridor, restrictions)
            while len(_restrictions) > RESTRICTIONS_KEPT:
                _restrictions.popitem(last=False)
    return list(restrictions)


RESTRICTIONS_KEPT = 32
"""Restriction profiles :func:`curve_restrictions` keeps (the most recent)."""
_restrictions: OrderedDict[Any, tuple[Corridor, tuple[SpeedRestriction, ...]]] = OrderedDict()
_restrictions_lock = threading.Lock()


def _restrictions_key(trainset: Trainset, corridor: Corridor, options: dict[str, Any]) -> Any:
    """What :func:`curve_restrictions` depends on: the corridor object (frozen; each entry holds it, so its id is
    not reused while kept), the options and, of the trainset, each vehicle type's table entry (label, suspension
    kind, permitted unbalance) and appendix-B parameters. Trains that differ elsewhere (e.g. in their empty mass
    or propulsion, as the cases of a sweep do) share the restrictions."""
    members = _expand([trainset], passive_unbalance_m=options.get("passive_unbalance_m", PASSIVE_UNBALANCE_M),
                      active_unbalance_m=options.get("active_unbalance_m", ACTIVE_UNBALANCE_M),
                      permitted_unbalance_m=options.get("permitted_unbalance_m"))
    load_factor = options.get("load_factor")
    vehicles = tuple((entry, curve_vehicle_from_model(vehicle, train, load_factor=load_factor)
                      if entry.has_suspension else None) for entry, vehicle, train in members)
    key = (id(corridor), vehicles, tuple(sorted(options.items())))
    hash(key)  # an unhashable option value raises here, where the caller falls back to the table
    return key
