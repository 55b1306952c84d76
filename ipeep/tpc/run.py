"""The train performance calculator (sec. 2.3, appendix A): :func:`simulate` a trainset on a corridor.

The run joins the modules of sec. A.2: the capability (TCM, :mod:`ipeep.tpc.capability`) with the Davis
resistance (:mod:`ipeep.tpc.resistance`), the profile averaged over the train (:mod:`ipeep.tpc.profile`),
the braking envelope integrated backwards and the forward pass (IM, :mod:`ipeep.tpc.integrate`), and the
power demand and ledger (PDM, :mod:`ipeep.tpc.ledger`). The equation of motion along the route is

.. math:: m_e \\frac{d(v^2/2)}{ds} = F_c - (A + B v + C v^2) - F_g(s) - F_c^{curve}(s)

with the control effort :math:`F_c` chosen by the control philosophy of sec. A.1.1 g.

**Net energy.** ``net_input = gross_input - regenerated`` exactly (see :mod:`ipeep.tpc.ledger`). Figure
A-3 prints 9503.0 gross and 1265.4 regenerated but 8270.1 net (the difference, 8237.6, is 32.5 kWh less);
its net matches neither that difference nor gross plus the potential-energy change (-35.5 kWh), so the
report's own total cannot be reproduced by any one definition, and the validation test compares the net
to 8270.1 within the issue's 10 %.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. 2.3, appendix A and figures A-3, A-4, A-7.
.. [2] W. J. Davis, "The tractive resistance of electric locomotives and cars", General Electric Review 29
   (1926), pp. 685-708.
.. [3] AREMA Manual for Railway Engineering, ch. 16 (modified Davis, grade and curve resistance).
"""

from __future__ import annotations

import math
import numbers
import threading
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ipeep import arguments
from ipeep.errors import ConvergenceError, InputError
from ipeep.model.corridor import Corridor
from ipeep.model.trainset import PropulsionType, Trainset
from ipeep.restrictions import SpeedRestriction, limits_table
from ipeep.tpc import jit
from ipeep.tpc.capability import LevelCurves, capability
from ipeep.tpc.integrate import envelope, forward, insert_brake_starts
from ipeep.tpc.ledger import CapabilityError, ledger, potential_energy_reduction, to_kwh
from ipeep.tpc.profile import (
    breakpoints,
    check_restrictions,
    curvature_profile,
    elevation_profile,
    place,
    stop_grid,
    uniform_grids,
)
from ipeep.tpc.supply import Sections, assumptions, line_supply, voltage_factor
from ipeep.units import G0_M_PER_S2, MILE_M, SHORT_TON_KG

DEFAULT_STEP_S = 2.0
"""Nominal time step [s] at the local speed limit (node spacing = step x limit)."""

MAX_REFINEMENTS = 4
REFINE_FACTOR = 4
REFINE_MARGIN_M = 50.0
"""A step that needs more effort than the train has is refined, within a train length plus this margin [m]
of it, by ``REFINE_FACTOR`` up to ``MAX_REFINEMENTS`` times (256 x finer) before the run is refused."""

MIN_STOP_SPACING_M = 1e-3
"""Closest two consecutive stops may lie [m] (closer, the run's steps would vanish in rounding)."""

CONTROL_KEYS = ("cruise_speed_m_per_s", "coast_ratio", "max_acceleration_m_per_s2", "service_deceleration_m_per_s2")
MAX_BISECTIONS = 60
TIME_ALLOWANCE_TOLERANCE_S = 0.5
"""How closely the time-allowance mode meets its target run time [s]."""

SETUP_CACHE_SIZE = 16
"""Setups (grid, profile forces, capability tables) of the most recent train/route/options kept for reuse."""
_setups: OrderedDict[tuple[Any, ...], _Setup] = OrderedDict()
_setups_lock = threading.Lock()


@dataclass(frozen=True, eq=False)
class Trajectory:
    """The run's trajectory at its nodes (a stop appears twice: arrival and departure).

    Per-step values (acceleration, effort, power) belong to the step that starts at the node; the
    last node and each arrival node before a dwell carry zero acceleration and effort.

    Attributes
    ----------
    position_m, time_s, speed_m_per_s, acceleration_m_per_s2, effort_n, power_w, energy_j : numpy.ndarray
        Head position [m], time [s], speed [m/s], acceleration [m/s^2], control effort at the wheels [N]
        (positive traction, negative braking), line power [W] (negative when regenerating) and
        cumulative net line energy [J].
    """

    position_m: np.ndarray
    time_s: np.ndarray
    speed_m_per_s: np.ndarray
    acceleration_m_per_s2: np.ndarray
    effort_n: np.ndarray
    power_w: np.ndarray
    energy_j: np.ndarray

    COLUMNS = ("position_m", "time_s", "speed_m_per_s", "acceleration_m_per_s2", "effort_n", "power_w", "energy_j")

    def rows(self) -> np.ndarray:
        """The trajectory as a 2-D array with the columns of :attr:`COLUMNS`."""
        return np.column_stack([getattr(self, c) for c in self.COLUMNS])


@dataclass(frozen=True, eq=False)
class Run:
    """Result of :func:`simulate`.

    Attributes
    ----------
    summary : dict
        Figure A-3 summary (SI, unit-suffixed keys).
    energy : dict
        Ledger terms [kWh] (``fuel_gallons`` in US gallons).
    intensity : dict
        Energy intensities (kWh per car-mile, Wh per gross ton-mile, kW average and peak...).
    trajectory : Trajectory
        Arrays along the run.
    stations : list of dict
        ``name``, ``position_m``, ``arrival_s``, ``departure_s``, ``stop`` of each station passed.
    ledger_residual_kwh : float
        Left side minus right side of the energy balance [kWh] (see :mod:`ipeep.tpc.ledger`).
    restrictions : list of SpeedRestriction
        All restrictions the run obeyed.
    assumptions : list of str
        Defaults the run applied for data the inputs did not state (line receptivity, power factor, ...).
    capability : mapping of str to numpy.ndarray
        Level tangent track curves (figure A-4, :class:`~ipeep.tpc.capability.LevelCurves`): ``speed_m_per_s``,
        ``tractive_effort_n``, ``braking_effort_n``, ``electric_brake_effort_n``, ``acceleration_m_per_s2``,
        ``deceleration_m_per_s2``.
    """

    summary: dict[str, Any]
    energy: dict[str, float]
    intensity: dict[str, float]
    trajectory: Trajectory
    stations: list[dict[str, Any]]
    ledger_residual_kwh: float
    restrictions: list[SpeedRestriction] = field(default_factory=list)
    capability: Mapping[str, np.ndarray] = field(default_factory=dict)
    assumptions: list[str] = field(default_factory=list)

    def segments(self) -> list[dict[str, Any]]:
        """Station-to-station running times between consecutive stops.

        Returns
        -------
        list of dict
            ``from``, ``to``, ``distance_m`` [m] and ``running_time_s`` [s] (departure from ``from`` to
            arrival at ``to``), and ``dwell_s`` [s] at ``to`` (zero at the last stop). The running times
            plus the dwells add up to the run time.
        """
        stops = [s for s in self.stations if s["stop"]]
        return [{"from": a["name"], "to": b["name"], "distance_m": b["position_m"] - a["position_m"],
                 "running_time_s": b["arrival_s"] - a["departure_s"], "dwell_s": b["departure_s"] - b["arrival_s"]}
                for a, b in zip(stops[:-1], stops[1:], strict=True)]

    def to_frame(self, *, every_s: float | None = None, every_m: float | None = None) -> Any:
        """The trajectory as a pandas DataFrame, SI columns with their units as suffixes.

        Parameters
        ----------
        every_s, every_m : float, optional
            A constant step in time [s] or distance [m] (see :func:`ipeep.frames.resample`); by default the
            integrator's own nodes (:func:`ipeep.frames.run_frame`).
        """
        from ipeep import frames

        if every_s is None and every_m is None:
            return frames.run_frame(self)
        return frames.resample(self, every_s=every_s, every_m=every_m)

    def stations_frame(self) -> Any:
        """Arrival, departure and dwell at each station passed, as a DataFrame (:func:`ipeep.frames.stations_frame`)."""
        from ipeep.frames import stations_frame

        return stations_frame(self)

    def ledger_frame(self) -> Any:
        """The energy ledger [kWh] as a DataFrame with each term's side of the balance
        (:func:`ipeep.frames.ledger_frame`)."""
        from ipeep.frames import ledger_frame

        return ledger_frame(self)

    def energy_flow(self) -> list[tuple[str, float, str]]:
        """The ledger as a flow, ``(term, kWh, side)`` (:func:`ipeep.tpc.flow.energy_flow`)."""
        from ipeep.tpc.flow import energy_flow

        return energy_flow(self)

    def to_dict(self) -> dict[str, Any]:
        """The JSON layout of issue 3 (SI, unit-suffixed keys; energies in kWh)."""
        return {
            "summary": dict(self.summary),
            "energy_kwh": dict(self.energy),
            "intensity": dict(self.intensity),
            "ledger_residual_kwh": self.ledger_residual_kwh,
            "stations": [dict(s) for s in self.stations],
            "assumptions": list(self.assumptions),
        }


def civil_restrictions(trainset: Trainset, corridor: Corridor) -> list[SpeedRestriction]:
    """The civil speed profile: line speed, civil limits, signalling, curves' own speeds, the train's maximum.

    Parameters
    ----------
    trainset : Trainset
        Supplies ``max_speed`` and the control philosophy's cruising speed cap.
    corridor : Corridor
        Supplies ``max_speed``, ``speed_limits``, ``signalling`` and each curve's ``speed``.

    Returns
    -------
    list of SpeedRestriction
        Sorted by start. A curve's speed holds over its spirals too.

    References
    ----------
    Sec. A.1.1 e (speed restriction versus position), table 2-2 (civil versus train dependent,
    signalling without cab signals: 79 mph).
    """
    return _civil(trainset, corridor, _corridor_limits(corridor))


def _corridor_limits(corridor: Corridor) -> list[SpeedRestriction]:
    """The corridor's own part of :func:`civil_restrictions`, in its order: civil limits, signalling, curves' own
    speeds (the same for every train: a route keeps it)."""
    out = [SpeedRestriction(x.start, x.end, x.speed, x.reason or "civil") for x in corridor.speed_limits]
    out += [SpeedRestriction(x.start, x.end, x.max_speed, f"signalling: {x.system}") for x in corridor.signalling]
    for i, c in enumerate(corridor.curves):
        if c.speed is not None:
            a, b = c.extent
            out.append(SpeedRestriction(a, b, c.speed, f"curve {c.name or i + 1}: civil"))
    return out


def _civil(trainset: Trainset, corridor: Corridor, own: list[SpeedRestriction]) -> list[SpeedRestriction]:
    """:func:`civil_restrictions` from the corridor's own limits ``own`` (:func:`_corridor_limits`)."""
    end = corridor.route_length_m
    out = [SpeedRestriction(0.0, end, corridor.max_speed, "line speed"),
           SpeedRestriction(0.0, end, trainset.max_speed, "train maximum speed")]
    if trainset.operation.cruise_speed is not None:
        out.append(SpeedRestriction(0.0, end, trainset.operation.cruise_speed, "cruising speed cap"))
    return sorted(out + own, key=lambda r: (r.start_m, r.end_m))


def simulate(trainset: Trainset, corridor: Corridor, *, restrictions: Sequence[SpeedRestriction] | None = None,
             load_factor: float | None = None, step_s: float = DEFAULT_STEP_S, mode: str = "min_time",
             target_run_time_s: float | None = None, **control: float) -> Run:
    """Run a trainset over a corridor from its first to its last stop.

    Parameters
    ----------
    trainset : Trainset
        The train.
    corridor : Corridor
        The route.
    restrictions : sequence of SpeedRestriction, optional
        Train-dependent limits, merged by minimum with the civil ones (:func:`civil_restrictions`). By default
        (``None``) the appendix-B curve speeds of this train on this corridor
        (:func:`ipeep.curves.curve_restrictions`), the rule ``ipeep run`` and the review apply; ``[]`` runs to
        the civil limits only (``ipeep run --civil-only``); to add a limit to the curve speeds pass
        ``[*curve_restrictions(trainset, corridor), limit]``.
    load_factor : float, optional
        Passenger load factor [-] in [0, 1.5]; default the trainset's.
    step_s : float
        Nominal time step [s] in [0.01, 60]: node spacing is ``step_s`` times the local speed limit.
    mode : {"min_time", "time_allowance"}
        Minimum-time running, or meeting ``target_run_time_s`` with coasting and then a lower cruising speed.
    target_run_time_s : float, optional
        Run time to meet in ``time_allowance`` mode [s] (dwell included).
    **control : float
        Control philosophy overrides (:data:`CONTROL_BOUNDS`): ``cruise_speed_m_per_s`` (positive),
        ``coast_ratio`` in [0, 1] (0 none; coasting ahead of braking once the braking curve reaches this fraction
        of the limit), ``max_acceleration_m_per_s2`` and ``service_deceleration_m_per_s2`` (positive: a train
        that cannot accelerate or brake cannot run).

    Returns
    -------
    Run

    Raises
    ------
    InputError
        An argument of the wrong type, not finite or out of its bounds (``field`` names the parameter: a
        ``Corridor`` passed as the train, a string for ``step_s``, a NaN coast ratio, a zero deceleration), or
        infeasible or inconsistent cases, naming the place: an electric train off the wire, a train that
        cannot start or stalls, a zero-speed zone, brakes that cannot hold a limit, a target run time
        below the minimum.
    ConvergenceError
        The time-allowance search did not meet the target within its bounded iterations.

    Notes
    -----
    Everything that does not depend on the control strategy (the grid, the profile forces at its nodes, the
    capability tables, the curve speeds) is built once per train and route objects, restrictions, load factor,
    step and control limits and kept for the next runs (:data:`SETUP_CACHE_SIZE` of them): a repeated run, a
    coasting or cruising variant and each try of the time-allowance search pay only the two passes and the
    ledger. The inputs are frozen models, so the same objects always describe the same train and route.

    References
    ----------
    Sec. A.1.1 g (control philosophy), A.2 (TCM, IM, PDM) [1]_.
    """
    restrictions, load_factor, step_s, target_run_time_s, control = _arguments(
        trainset, corridor, restrictions, load_factor, step_s, mode, target_run_time_s, control)
    refine: list[tuple[float, float, int]] = []
    while True:
        setup = _setup(trainset, corridor, restrictions, load_factor, step_s, control, tuple(refine))
        try:
            if mode == "min_time":
                return setup.run(control.get("coast_ratio", 0.0), control.get("cruise_speed_m_per_s", math.inf))
            return _time_allowance(setup, target_run_time_s)
        except CapabilityError as exc:
            # A step needing more effort than the train has is either real (it stays at any spacing) or the
            # spacing's own error (it vanishes as the steps there shrink): refine around it and run again.
            if len(refine) >= MAX_REFINEMENTS or exc.position_m is None:
                raise
            half = setup.cap.length_m + REFINE_MARGIN_M
            refine.append((exc.position_m - half, exc.position_m + half, REFINE_FACTOR))


STEP_RANGE_S = (0.01, 60.0)
"""Nominal time steps [s] a run takes."""
LOAD_FACTOR_RANGE = (0.0, 1.5)
"""Passenger load factors [-] a run takes (1.5: a crush load of half again the seats)."""


def check_step_and_load_factor(step_s: Any, load_factor: Any, names: tuple[str, str] = ("step_s", "load_factor")
                               ) -> tuple[float, float | None]:
    """A run's step [s] and load factor [-] (None: the trainset's) checked against :data:`STEP_RANGE_S` and
    :data:`LOAD_FACTOR_RANGE` (:mod:`ipeep.arguments`); ``names`` are the parameters' (or options') names for the
    message, so that :func:`simulate`, :func:`ipeep.comparison.compare` and their commands share one rule."""
    return (arguments.number(step_s, names[0], low=STEP_RANGE_S[0], high=STEP_RANGE_S[1], unit="s"),
            arguments.number(load_factor, names[1], low=LOAD_FACTOR_RANGE[0], high=LOAD_FACTOR_RANGE[1], none=True))


CONTROL_BOUNDS = {
    "cruise_speed_m_per_s": (0.0, 200.0, "m/s"),
    "coast_ratio": (0.0, 1.0, ""),
    "max_acceleration_m_per_s2": (0.0, 100.0, "m/s^2"),
    "service_deceleration_m_per_s2": (0.0, 100.0, "m/s^2"),
}
"""Bounds of the control overrides: a cruising speed and the rates are positive (a train that cannot accelerate
or brake cannot run) and within the physical ranges of :mod:`ipeep.units` (200 m/s, 100 m/s^2); the coast ratio is
the fraction of the limit in [0, 1] (0: no coasting)."""


def _arguments(trainset: Any, corridor: Any, restrictions: Any, load_factor: Any, step_s: Any, mode: Any,
               target_run_time_s: Any, control: dict[str, Any]) -> tuple[Any, ...]:
    """The arguments of :func:`simulate` checked (:mod:`ipeep.arguments`): ``InputError`` naming the parameter."""
    hint = "load files with ipeep.load(path)"
    if isinstance(trainset, Corridor) and isinstance(corridor, Trainset):
        raise InputError("the arguments are swapped: simulate(trainset, corridor) takes the train first",
                         field="trainset")
    arguments.instance(trainset, "trainset", Trainset, "a Trainset", hint)
    arguments.instance(corridor, "corridor", Corridor, "a Corridor", hint)
    if restrictions is not None:
        if isinstance(restrictions, str | bytes) or not isinstance(restrictions, Sequence):
            arguments.instance(restrictions, "restrictions", (), "a list of SpeedRestriction or None")
        for i, r in enumerate(restrictions):
            arguments.instance(r, f"restrictions.{i}", SpeedRestriction, "a SpeedRestriction")
        _check_restriction_values(restrictions)
    step_s, load_factor = check_step_and_load_factor(step_s, load_factor)
    if mode not in ("min_time", "time_allowance"):
        raise InputError(f"unknown mode {mode!r}; expected min_time or time_allowance", field="mode")
    target_run_time_s = arguments.number(target_run_time_s, "target_run_time_s", low=0.0, high=3.2e9,
                                         low_open=True, none=True, unit="s")
    if mode == "time_allowance" and target_run_time_s is None:
        raise InputError("time_allowance mode needs a positive target_run_time_s", field="target_run_time_s")
    unknown = sorted(set(control) - set(CONTROL_KEYS))
    if unknown:
        raise InputError(f"unknown control option(s) {unknown}; expected {', '.join(CONTROL_KEYS)}")
    checked = {}
    for key, value in control.items():
        low, high, unit = CONTROL_BOUNDS[key]
        checked[key] = arguments.number(value, key, low=low, high=high, low_open=key != "coast_ratio", unit=unit)
    return restrictions, load_factor, step_s, target_run_time_s, checked


def _check_restriction_values(restrictions: Sequence[SpeedRestriction]) -> None:
    """Refuse a restriction whose extent or speed is not a finite real number, or whose speed is negative, naming
    it (``restrictions.i``)."""
    isfinite = math.isfinite
    for i, r in enumerate(restrictions):
        row = (r.start_m, r.end_m, r.speed_m_per_s)
        for x in row:
            if type(x) is not float and (isinstance(x, bool) or not isinstance(x, numbers.Real)):
                raise InputError(f"restriction {r.reason!r}: start_m, end_m and speed_m_per_s must be real numbers, "
                                 f"not {row!r}", field=f"restrictions.{i}")
        if not (isfinite(row[0]) and isfinite(row[1]) and isfinite(row[2]) and row[2] >= 0.0):
            raise InputError(f"speed restriction {r.reason!r} has a non-finite start, end or speed, or a negative "
                             f"speed: {row!r}", field=f"restrictions.{i}")


def _setup(trainset: Trainset, corridor: Corridor, restrictions: Sequence[SpeedRestriction] | None,
           load_factor: float | None, step_s: float, control: dict[str, float],
           refine: tuple[tuple[float, float, int], ...]) -> _Setup:
    """The :class:`_Setup` of these inputs, from the cache of the last :data:`SETUP_CACHE_SIZE` ones or built.

    The inputs are frozen models, so a train and a route that are the same objects as a cached setup's, with the
    same restrictions (``None``: this train's curve speeds on this route), load factor, step, control limits and
    refinements, have that setup: the grid, the profile forces and the capability tables are built once for all
    the runs of one train on one route (repeated runs, coasting or cruising variants). Each entry holds its
    train and route, so an identity it is keyed by cannot be reused by another object while it is cached.
    """
    key = (id(trainset), id(corridor), None if restrictions is None else tuple(restrictions), load_factor, step_s,
           control.get("max_acceleration_m_per_s2"), control.get("service_deceleration_m_per_s2"), refine)
    with _setups_lock:
        setup = _setups.get(key)
        if setup is not None:
            _setups.move_to_end(key)
            return setup
    if restrictions is None:
        from ipeep.curves import curve_restrictions

        restrictions = curve_restrictions(trainset, corridor) if corridor.curves else []
    setup = _Setup(trainset, corridor, restrictions, load_factor, step_s, control, refine)
    with _setups_lock:
        _setups[key] = setup
        while len(_setups) > SETUP_CACHE_SIZE:
            _setups.popitem(last=False)
    return setup


def _time_allowance(setup: _Setup, target: float) -> Run:
    """Meet ``target`` [s] with the least energy of a one-parameter family of strategies.

    ``theta`` in [0, 1] lengthens coasting ahead of braking (coast ratio 1 -> 0.4); ``theta`` in [1, 2]
    then lowers the cruising speed (to 30 % of the highest limit). Coasting is the energy-optimal use of
    spare time for a train without regeneration and cruising-speed reduction the next lever (Howlett and
    Pudney, *Energy-efficient train control*, Springer 1995, ch. 1); the search is a bisection on run time,
    bounded by :data:`MAX_BISECTIONS`, to within :data:`TIME_ALLOWANCE_TOLERANCE_S`. Run time and energy are
    continuous and monotone in ``theta`` because the coasting rule of :func:`ipeep.tpc.integrate.envelope` is
    memoryless (it depends only on the speed relative to the local cap).
    """
    fastest = setup.run(0.0, math.inf)
    t_min = fastest.summary["run_time_s"]
    if target < t_min * (1 - 1e-9):
        raise InputError(f"target run time {target:.0f} s is shorter than the minimum {t_min:.0f} s",
                         field="target_run_time_s")
    top = float(np.max(setup.caps))

    def attempt(theta: float) -> Run:
        if theta <= 1.0:
            return setup.run(1.0 - 0.6 * theta, math.inf)
        return setup.run(0.4, top * (1.0 - 0.7 * (theta - 1.0)))

    tol = TIME_ALLOWANCE_TOLERANCE_S
    lo, hi = 0.0, 2.0
    slowest = attempt(hi)
    if slowest.summary["run_time_s"] < target - tol:
        raise InputError(f"target run time {target:.0f} s is longer than the slowest strategy tried "
                         f"({slowest.summary['run_time_s']:.0f} s)", field="target_run_time_s")
    for _ in range(MAX_BISECTIONS):
        mid = 0.5 * (lo + hi)
        run = attempt(mid)
        t = run.summary["run_time_s"]
        if abs(t - target) <= tol:
            return run
        lo, hi = (mid, hi) if t < target else (lo, mid)
    raise ConvergenceError(f"time-allowance search did not meet {target:.0f} s within {MAX_BISECTIONS} bisections "
                           f"(last {t:.0f} s)")


class _Setup:
    """Everything of a run that does not depend on the control strategy (grid, profile, tables)."""

    def __init__(self, trainset: Trainset, corridor: Corridor, restrictions: Sequence[SpeedRestriction],
                 load_factor: float | None, step_s: float, control: dict[str, float],
                 refine: Sequence[tuple[float, float, int]] = ()):
        self.trainset, self.corridor = trainset, corridor
        route = self.route = _route(corridor)
        stops = route.stops
        self.start_m, self.end_m = route.start_m, route.end_m
        self.passed = route.passed
        _check_supply(trainset, corridor, self.start_m, self.end_m)
        merged = _civil(trainset, corridor, route.civil) + list(restrictions)
        table = limits_table(merged)  # for the check, the highest limit and the grids' key
        self.station_places = route.station_places
        check_restrictions(merged, route.stop_places, self.station_places, table=table)
        self.restrictions = merged
        top = float(table[:, 2].max())
        self.voltage_factor = voltage_factor(trainset, corridor, self.start_m, self.end_m)
        self.cap = capability(
            trainset, load_factor, top_speed_m_per_s=top * 1.05,
            max_acceleration_m_per_s2=control.get("max_acceleration_m_per_s2"),
            service_deceleration_m_per_s2=control.get("service_deceleration_m_per_s2"),
            voltage_factor=self.voltage_factor)
        length = self.cap.length_m
        start_accel = min(self.cap.max_acceleration_m_per_s2, float(self.cap.tractive[0]) / self.cap.effective_mass_kg)
        plain, refined = route.uniform_grids(merged, length, step_s, refine, table)
        self.nodes, self.caps = stop_grid(plain, refined, route.stop_positions, step_s, start_accel,
                                          self.cap.service_deceleration_m_per_s2)
        self.grade_n, self.curve_n = self.profile_forces(self.nodes)
        self.forces = self.grade_n + self.curve_n
        mean_h = route.mean_elevation(length)
        self.pe_reduction_j = potential_energy_reduction(self.cap.mass_kg, float(mean_h[0]), float(mean_h[1]))
        index = np.searchsorted(self.nodes, route.stop_positions)
        self.stop_index = {int(i): st for i, st in zip(index, stops, strict=True)}
        self.intermediate = [st for i, st in self.stop_index.items() if 0 < i < len(self.nodes) - 1]
        self.dwell_s = float(sum(st.dwell for st in self.intermediate))
        self._assumptions: dict[bool, list[str]] = {}
        node_caps = np.minimum(np.concatenate((self.caps[:1], self.caps)), np.concatenate((self.caps, self.caps[-1:])))
        node_caps[index] = 0.0
        self.node_caps = node_caps
        self.load_factor = trainset.operation.load_factor if load_factor is None else load_factor
        vehicles = trainset.vehicles
        self.consist = (len(vehicles), trainset.trailing_vehicles, trainset.seats, self.cap.mass_kg / SHORT_TON_KG,
                        sum(x.empty_mass for x in vehicles if not x.powered) / SHORT_TON_KG)
        self.train_summary = {
            "train": trainset.name,
            "route": corridor.name,
            "propulsion": trainset.propulsion.type.value,
            "vehicles": len(vehicles),
            "powered_vehicles": trainset.powered_vehicles,
            "trailing_vehicles": trainset.trailing_vehicles,
            "motors": sum(x.motors for x in vehicles),
            "motors_per_powered_vehicle": max((x.motors for x in vehicles if x.powered), default=0),
            "seats": trainset.seats,
        }
        self.stop_places = {round(st.position, 6): st for st in self.stop_index.values()}
        self.passed_at = np.array([st.position for st in self.passed], dtype=float)

    def assumptions(self, refused: bool) -> list[str]:
        """The supply defaults of a run of this setup (:func:`ipeep.tpc.supply.assumptions`), which depend on the
        run only through whether the line refused regenerated energy; worked out once for each (a new list each
        call)."""
        said = self._assumptions.get(refused)
        if said is None:
            said = self._assumptions[refused] = assumptions(self.trainset, self.corridor, self.start_m, self.end_m,
                                                            1.0 if refused else 0.0)
        return list(said)

    def profile_forces(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Train-averaged grade and curve resistance [N] at head positions ``x`` [m] (:mod:`ipeep.tpc.profile`)."""
        cap = self.cap
        length = cap.length_m
        rise, curvature = self.route.profile_at(x, length)
        grade_n = cap.mass_kg * G0_M_PER_S2 * rise / length
        curve_n = cap.curve_resistance_n_per_kg_rad * cap.mass_kg * curvature
        return grade_n, curve_n

    def run(self, coast_ratio: float, cruise_m_per_s: float) -> Run:
        node_caps = np.minimum(self.node_caps, cruise_m_per_s) if math.isfinite(cruise_m_per_s) else self.node_caps
        forces = self.forces
        k = jit.kernels(2 * len(self.nodes))  # one set for the whole run (both passes count towards ``auto``)
        env, starts = envelope(self.nodes, node_caps, forces, self.cap, coast_ratio, self.station_places, kernels=k)
        nodes, env, forces, origin = insert_brake_starts(self.nodes, env, forces, starts, kernels=k)
        s, v, source = forward(nodes, env, forces, self.cap, self.station_places, kernels=k)
        still = np.nonzero(v[:-1] + v[1:] <= 0.0)[0]
        if still.size:  # a step the train would cover at zero speed (no finite time): refuse, naming it
            i = int(still[0])
            raise InputError(f"the train cannot move between {place(float(s[i]), self.station_places)} and "
                             f"{place(float(s[i + 1]), self.station_places)}: its speed is zero at both ends")
        # the profile forces are known at the grid's nodes; only the nodes the passes added need evaluating
        at = np.where(source >= 0, origin[source], -1)
        grade_n, curve_n = self.grade_n[at], self.curve_n[at]
        added = at < 0
        if added.any():
            grade_n[added], curve_n[added] = self.profile_forces(s[added])
        return self._result(k, s, v, grade_n, curve_n, coast_ratio, cruise_m_per_s)

    def _result(self, k: Any, s: np.ndarray, v: np.ndarray, grade_n: np.ndarray, curve_n: np.ndarray,
                coast_ratio: float, cruise: float) -> Run:
        ts, cap, corridor = self.trainset, self.cap, self.corridor
        length = cap.length_m
        intermediate, dwell = self.intermediate, self.dwell_s
        supply = (line_supply(corridor, s, intermediate, self.route.sections)
                  if ts.propulsion.type is PropulsionType.ELECTRIC else None)
        steps = ledger(ts, cap, s, v, grade_n, curve_n, self.pe_reduction_j, dwell, self.station_places, supply,
                       kernels=k)
        traj, stations = self._trajectory(k, s, v, steps)
        run_time = float(traj.time_s[-1])
        energy = to_kwh(steps.terms)
        residual = energy.pop("residual")
        distance = float(s[-1] - s[0])
        miles = distance / MILE_M
        n_cars, n_trailing, seats, tons, trailing_tons = self.consist
        net = energy["net_input"]
        powers = traj.power_w
        summary = {
            **self.train_summary,
            "load_factor": self.load_factor,
            "mass_kg": cap.mass_kg,
            "effective_mass_kg": cap.effective_mass_kg,
            "length_m": length,
            "distance_m": distance,
            "run_time_s": run_time,
            "running_time_s": run_time - dwell,
            "dwell_time_s": dwell,
            "average_speed_m_per_s": distance / run_time,
            "top_speed_m_per_s": float(v.max()),
            "max_acceleration_m_per_s2": float(max(steps.acceleration.max(), 0.0)),
            "max_deceleration_m_per_s2": float(max(-steps.acceleration.min(), 0.0)),
            "auxiliary_power_per_vehicle_w": cap.auxiliary_power_w / n_cars,
            "line_voltage_factor": self.voltage_factor,
            "coast_ratio": coast_ratio,
            "cruise_speed_m_per_s": cruise if math.isfinite(cruise) else None,
            "nodes": int(len(s)),
        }
        intensity = {
            "kwh_per_car_mile": net / (n_cars * miles),
            "kwh_per_trailing_car_mile": net / (n_trailing * miles) if n_trailing else 0.0,
            "wh_per_gross_ton_mile": 1e3 * net / (tons * miles),
            "wh_per_trailing_ton_mile": 1e3 * net / (trailing_tons * miles) if trailing_tons else 0.0,
            "wh_per_seat_mile": 1e3 * net / (seats * miles) if seats else None,
            "average_power_kw": net / (run_time / 3600.0),
            "peak_power_kw": float(powers.max()) / 1e3,
            "peak_regenerated_power_kw": float(max(-powers.min(), 0.0)) / 1e3,
            **steps.power,
        }
        if "fuel_gallons" in energy:
            intensity["gallons_per_mile"] = energy["fuel_gallons"] / miles
            intensity["seat_miles_per_gallon"] = (seats * miles / energy["fuel_gallons"]
                                                  if seats and energy["fuel_gallons"] > 0 else None)
        curves = LevelCurves(cap, float(v.max()))
        return Run(summary=summary, energy=energy, intensity=intensity, trajectory=traj, stations=stations,
                   ledger_residual_kwh=residual, restrictions=list(self.restrictions), capability=curves,
                   assumptions=self.assumptions(steps.terms["regeneration_refused"] > 0))

    def _trajectory(self, k: Any, s: np.ndarray, v: np.ndarray, steps: Any
                    ) -> tuple[Trajectory, list[dict[str, Any]]]:
        """Insert dwells at intermediate stops and accumulate time and energy."""
        n = len(s)
        dwell_at = np.zeros(n)
        still = np.nonzero(v[1:-1] == 0.0)[0] + 1
        for i, x in zip(still.tolist(), s[still].tolist(), strict=True):
            st = self.stop_places.get(round(x, 6))
            if st is not None:
                dwell_at[i] = st.dwell
        aux = float(self.cap.auxiliary_power_w)
        if k.compiled:
            columns = jit.outputs(k, n + int(np.count_nonzero(dwell_at)), 7)
            k.trajectory_kernel(s, v, steps.dt, steps.line_energy, steps.acceleration, steps.effort, dwell_at, aux,
                                *columns)
            pos, time, spd, acceleration, effort, power, energy = columns
        else:  # the kernel's numpy twin (the same bits)
            reps = np.where(dwell_at > 0, 2, 1)
            pos = np.repeat(s, reps)
            spd = np.repeat(v, reps)
            # output segment order: at each node its dwell (if any), then the step to the next node (if any)
            at_stop = np.nonzero(dwell_at > 0)[0]
            order = np.insert(np.stack((steps.dt, steps.line_energy, steps.acceleration, steps.effort)), at_stop,
                              np.stack((dwell_at[at_stop], aux * dwell_at[at_stop], 0.0 * at_stop, 0.0 * at_stop)),
                              axis=1)
            seg_t, seg_e, seg_a, seg_f = order
            time = np.concatenate(([0.0], np.cumsum(seg_t)))
            energy = np.concatenate(([0.0], np.cumsum(seg_e)))
            power = np.concatenate((seg_e / np.where(seg_t > 0, seg_t, 1.0), [0.0]))
            acceleration, effort = np.concatenate((seg_a, [0.0])), np.concatenate((seg_f, [0.0]))
        traj = Trajectory(position_m=pos, time_s=time, speed_m_per_s=spd, acceleration_m_per_s2=acceleration,
                          effort_n=effort, power_w=power, energy_j=energy)
        # a station on a node arrives at its first row and departs at its last; one between nodes is passed at
        # the time interpolated there
        at = self.passed_at
        first = np.minimum(np.searchsorted(pos, at - 1e-6), len(pos) - 1)
        last = np.searchsorted(pos, at + 1e-6, side="right") - 1
        on_node = np.abs(pos[first] - at) <= 1e-6
        passing = np.interp(at, pos, time)
        arrival = np.where(on_node, time[first], passing).tolist()
        departure = np.where(on_node, time[last], passing).tolist()
        stations = [{"name": st.name, "position_m": st.position, "arrival_s": a, "departure_s": d, "stop": st.stop}
                    for st, a, d in zip(self.passed, arrival, departure, strict=True)]
        return traj, stations


ROUTES_KEPT = 8
"""Routes (:class:`_Route`, one per corridor object) kept for reuse, the most recently used."""
_routes: OrderedDict[int, _Route] = OrderedDict()


def _route(corridor: Corridor) -> _Route:
    """The :class:`_Route` of this corridor object, from the last :data:`ROUTES_KEPT` or built (each holds its
    corridor, so the identity it is keyed by cannot be reused by another object while it is kept)."""
    with _setups_lock:
        route = _routes.get(id(corridor))
        if route is not None and route.corridor is corridor:
            _routes.move_to_end(id(corridor))
            return route
    route = _Route(corridor)
    with _setups_lock:
        _routes[id(corridor)] = route
        while len(_routes) > ROUTES_KEPT:
            _routes.popitem(last=False)
    return route


class _Route:
    """What a run needs of the corridor alone, worked out once for the runs of every train on it.

    The stops, the track profiles (elevation and curvature, :mod:`ipeep.tpc.profile`) with their running
    integrals, the profile breakpoints, the electrification sections (:class:`~ipeep.tpc.supply.Sections`), the
    corridor's own speed limits, and per train length: the mean elevation at the ends, the uniform grids
    (:func:`~ipeep.tpc.profile.uniform_grids`, per set of restrictions, step and refinements) and the profile
    geometry at their nodes (the rise of the elevation over the train and its mean curvature, which the train's
    mass turns into forces, :meth:`_Setup.profile_forces`). A sweep's cases differ in the train but share the
    route, and those that share the speed restrictions and the train length (e.g. a sweep over the mass) share
    the grid and the geometry at its nodes. Everything is computed as a single run computes it, so reused values
    are the very same numbers. The grids and geometries are bounded (:data:`GRIDS_KEPT`).
    """

    GRIDS_KEPT = 16

    def __init__(self, corridor: Corridor):
        self.corridor = corridor
        stops = [st for st in corridor.stations if st.stop]
        if len(stops) < 2:
            raise InputError("a run needs at least two stations with stop: true", field="stations")
        for a, b in zip(stops[:-1], stops[1:], strict=True):
            if b.position - a.position < MIN_STOP_SPACING_M:
                raise InputError(f"stops {a.name!r} and {b.name!r} are {b.position - a.position:.3g} m apart; "
                                 f"consecutive stops must be at least {MIN_STOP_SPACING_M * 1e3:g} mm apart",
                                 field="stations")
        self.stops = stops
        self.stop_positions = [st.position for st in stops]
        self.stop_places = [(st.name, st.position) for st in stops]
        self.start_m, self.end_m = stops[0].position, stops[-1].position
        self.passed = [st for st in corridor.stations if self.start_m <= st.position <= self.end_m]
        self.station_places = [(st.name, st.position) for st in corridor.stations]
        self.breakpoints = breakpoints(corridor)
        self.elevation = elevation_profile(corridor)
        self.curvature = curvature_profile(corridor)
        self.sections = Sections.of(corridor)
        self.civil = _corridor_limits(corridor)
        self._lock = threading.Lock()
        self._grids: OrderedDict[tuple[Any, ...], tuple[Any, Any]] = OrderedDict()
        self._grid_nodes: dict[int, np.ndarray] = {}
        """The node arrays of the grids kept, by identity (rebuilt when a grid is added: iterating ``_grids``
        would hash its long keys again)."""
        self._geometry: OrderedDict[tuple[int, float], tuple[np.ndarray, np.ndarray, np.ndarray]] = OrderedDict()
        self._mean_elevation: OrderedDict[float, np.ndarray] = OrderedDict()

    def _kept(self, held: OrderedDict[Any, Any], key: Any, build: Any, changed: Any = None) -> Any:
        """``held[key]``, or ``build()`` kept there (the oldest of more than :data:`GRIDS_KEPT` dropped, then
        ``changed()`` called under the lock)."""
        with self._lock:
            found = held.get(key)
            if found is not None:
                held.move_to_end(key)
                return found
        found = build()
        with self._lock:
            held[key] = found
            while len(held) > self.GRIDS_KEPT:
                held.popitem(last=False)
            if changed is not None:
                changed()
        return found

    def uniform_grids(self, restrictions: Sequence[SpeedRestriction], length_m: float, step_s: float,
                      refine: tuple[tuple[float, float, int], ...], table: np.ndarray | None = None
                      ) -> tuple[Any, Any]:
        """:func:`~ipeep.tpc.profile.uniform_grids` of this route for these restrictions (all of them, civil and
        train-dependent; ``table`` their :func:`~ipeep.restrictions.limits_table` if the caller has it), train
        length [m], step [s] and refinements."""
        # the limits' bytes: a key cheap to hash (a tuple of tuples of floats hashes every float at each lookup)
        limits = (limits_table(restrictions) if table is None else table).tobytes()
        key = (limits, length_m, step_s, refine)

        def build() -> tuple[Any, Any]:
            bp = self.breakpoints
            fixed = np.concatenate((self.stop_positions, bp, bp + length_m))
            return uniform_grids(self.start_m, self.end_m, fixed, restrictions, length_m, step_s, refine)

        return self._kept(self._grids, key, build, self._index_grids)

    def _index_grids(self) -> None:
        """Rebuild :attr:`_grid_nodes` (under the lock, after a grid was added and the oldest dropped)."""
        self._grid_nodes = {id(nodes): nodes for pair in self._grids.values() for nodes, _ in pair}

    def profile_at(self, x: np.ndarray, length_m: float) -> tuple[np.ndarray, np.ndarray]:
        """The rise of the elevation over a train of ``length_m`` [m] with its head at ``x`` [m],
        :math:`h(x) - h(x - L)` [m], and the mean curvature over it [rad]; kept for the grids' node arrays."""

        def build() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            return x, self.elevation.rise_over(x, length_m), self.curvature.mean_over(x, length_m)

        if self._grid_nodes.get(id(x)) is not x:
            return build()[1:]
        # each entry holds its node array, so the id it is keyed by is not reused while it is kept
        _, rise, curvature = self._kept(self._geometry, (id(x), length_m), build)
        return rise, curvature

    def mean_elevation(self, length_m: float) -> np.ndarray:
        """Mean elevation [m] over a train of ``length_m`` [m] at the first and at the last stop."""
        return self._kept(self._mean_elevation, length_m,
                          lambda: self.elevation.mean_over(np.array([self.start_m, self.end_m]), length_m))


def _check_supply(trainset: Trainset, corridor: Corridor, start: float, end: float) -> None:
    """An electric train needs catenary (or third rail) over the whole run."""
    if trainset.propulsion.type is not PropulsionType.ELECTRIC:
        return
    if not corridor.electrified:
        raise InputError(f"{trainset.name!r} is electric but corridor {corridor.name!r} has no electrification",
                         field="electrification")
    covered = start
    for e in sorted(corridor.electrification, key=lambda e: e.start):
        if e.start > covered + 1e-6:
            break
        covered = max(covered, e.end)
    if covered < end - 1e-6:
        raise InputError(f"{trainset.name!r} is electric but the electrification ends at "
                         f"{place(covered, [(st.name, st.position) for st in corridor.stations])}",
                         field="electrification")
