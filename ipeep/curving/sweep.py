"""Safety maps: the criteria of sec. 2.5 over a grid of curvature and unbalance (or speed)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ipeep.curves.unbalance import unbalance_speed
from ipeep.curving.safety import CRITERIA, _params, check_coupler_force, criteria_arrays
from ipeep.curving.truck import MIN_CURVE_RADIUS_M, WIND_PRESSURE_PA, truck_model
from ipeep.errors import InputError
from ipeep.model.corridor import Corridor
from ipeep.model.vehicle import Vehicle


@dataclass(frozen=True)
class SafetyMap:
    """Criteria over a grid: axis 0 the radii, axis 1 the unbalances (or speeds).

    ``utilisation[k]`` is the utilisation of criterion ``CRITERIA[k]`` (NaN where the model did not settle);
    ``governing`` holds the index of the governing criterion (-1 where unsolved).
    """

    radii_m: np.ndarray
    superelevation_m: float
    unbalance_m: np.ndarray  # (n_r, n_u)
    speed_m_per_s: np.ndarray  # (n_r, n_u)
    utilisation: np.ndarray  # (5, n_r, n_u)
    value: np.ndarray  # (5, n_r, n_u), the criterion values (load ratio, L/V, ..., force in N)
    limit: np.ndarray  # (5, n_r, n_u)
    axis: str  # "unbalance" or "speed"
    axis_values: np.ndarray  # (n_u,) the unbalances [m] or speeds [m/s] of axis 1
    unsolved: int

    @property
    def criteria(self) -> tuple[str, ...]:
        return CRITERIA

    @property
    def governing(self) -> np.ndarray:
        filled = np.where(np.isnan(self.utilisation), -np.inf, self.utilisation)
        out = filled.argmax(axis=0)
        return np.where(np.isnan(self.utilisation).all(axis=0), -1, out)

    @property
    def margin(self) -> np.ndarray:
        """Margin ``1 - utilisation`` of the governing criterion (``-inf`` where the vehicle overturns)."""
        return 1.0 - np.nanmax(self.utilisation, axis=0)

    @property
    def overturned(self) -> np.ndarray:
        """Where a wheel is unloaded (vertical load <= 0): the vehicle overturns and its L/V has no finite value."""
        return np.isinf(self.utilisation).any(axis=0)

    def to_dict(self) -> dict:
        """The map as JSON data: SI arrays, ``null`` where a value is not finite (unsolved, or overturned: L/V
        without bound), with the count of each."""
        return {
            "radii_m": self.radii_m, "superelevation_m": self.superelevation_m, "axis": self.axis,
            f"{self.axis}_axis_{'m' if self.axis == 'unbalance' else 'm_per_s'}": self.axis_values,
            "unbalance_m": _data(self.unbalance_m), "speed_m_per_s": _data(self.speed_m_per_s),
            "criteria": list(CRITERIA), "utilisation": _data(self.utilisation), "value": _data(self.value),
            "limit": _data(self.limit),
            "governing": [[CRITERIA[g] if g >= 0 else None for g in row] for row in self.governing],
            "margin": _data(self.margin), "unsolved": self.unsolved, "overturned": int(self.overturned.sum()),
        }


def _data(values: np.ndarray) -> list:
    """An array as nested lists, ``None`` for each value that is not finite."""
    array = np.asarray(values, dtype=float)
    return np.where(np.isfinite(array), array, None).tolist()


def safety_map(vehicle: Vehicle, radii_m: np.ndarray, unbalances_m: np.ndarray | None = None, *,
               speeds_m_per_s: np.ndarray | None = None, superelevation_m: float = 0.1016,
               rail: Literal["cwr", "bolted"] = "cwr", ties: Literal["new", "compacted"] = "compacted",
               wind: bool = True, wind_pressure_pa: float = WIND_PRESSURE_PA, buff_force_n: float = 0.0,
               corridor: Corridor | None = None, load_factor: float = 0.0) -> SafetyMap:
    """Utilisation of each criterion of sec. 2.5 over radius and unbalance (or speed).

    Give ``unbalances_m`` (the speed then follows from eq. B-1 at each radius) or ``speeds_m_per_s``.
    A grid point where the truck solution does not settle is recorded as NaN and counted in ``unsolved``.
    Both trucks are solved for all grid points at once (:meth:`~ipeep.curving.truck.TruckModel.solve_batch`, the
    linear solves batched with numpy) and the criteria evaluated as arrays
    (:func:`~ipeep.curving.safety.criteria_arrays`); each point's result equals
    :func:`~ipeep.curving.safety.assess_curving`
    at that point.

    Parameters
    ----------
    vehicle : Vehicle or TruckParams
        The vehicle (with a ``suspension`` block) or its curving parameters.
    radii_m : array
        Curve radii [m].
    unbalances_m : array, optional
        Unbalances (cant deficiencies) [m].
    speeds_m_per_s : array, optional
        Speeds [m/s], instead of unbalances.
    superelevation_m : float
        Superelevation of every curve [m] (default 4 in).
    rail, ties, wind, wind_pressure_pa, buff_force_n, corridor, load_factor
        As for :func:`~ipeep.curving.safety.assess_curving` (SI: Pa, N).

    Returns
    -------
    SafetyMap

    Raises
    ------
    InputError
        Neither or both of unbalances and speeds, non-positive radii, impossible superelevation.

    Notes
    -----
    Radii, unbalances and speeds are tied by eq. (B-1),

    .. math:: V = \\left[\\frac{R g_0 (E + U)}{\\sqrt{G^2 - (E + U)^2}}\\right]^{1/2},

    and at each grid point the governing criterion is :math:`\\arg\\max_k u_k` with margin :math:`1 - \\max_k u_k`.

    References
    ----------
    Report sec. 2.5, eq. (B-1).
    """
    if (unbalances_m is None) == (speeds_m_per_s is None):
        raise InputError("give exactly one of unbalances or speeds", field="unbalances")
    radii = np.atleast_1d(np.asarray(radii_m, dtype=float))
    if radii.size == 0 or np.any(~np.isfinite(radii)) or np.any(radii < MIN_CURVE_RADIUS_M):
        raise InputError(f"radii must be finite and at least {MIN_CURVE_RADIUS_M:g} m (50 ft)", field="radii")
    buff_force_n = check_coupler_force(buff_force_n)
    params = _params(vehicle, corridor, load_factor)
    gauge = params.gauge
    axis = "unbalance" if unbalances_m is not None else "speed"
    column = np.atleast_1d(np.asarray(unbalances_m if unbalances_m is not None else speeds_m_per_s, dtype=float))
    models = (truck_model(params, leading=True), truck_model(params, leading=False))
    shape = (radii.size, column.size)
    if axis == "unbalance":
        speed = np.asarray(unbalance_speed(radii[:, None], superelevation_m, column[None, :], gauge), dtype=float)
    else:
        speed = np.broadcast_to(column, shape).astype(float)
    grid_r = np.broadcast_to(radii[:, None], shape).ravel()
    flat_v = speed.ravel()
    pressure = wind_pressure_pa if wind else 0.0
    batches = [m.solve_batch(grid_r, np.full(grid_r.size, superelevation_m), flat_v, wind_pressure_pa=pressure,
                             buff_force_n=buff_force_n) for m in models]
    solved = batches[0].solved & batches[1].solved
    crit = criteria_arrays(np.stack([b.lateral_n for b in batches]), np.stack([b.vertical_n for b in batches]),
                           batches[0].static_wheel_load_n, grid_r, params, rail=rail, ties=ties)
    utilisation, value, limit = (np.where(solved, x, np.nan) for x in (crit.utilisation, crit.value, crit.limit))
    fallback = np.tile(column, radii.size) if axis == "unbalance" else np.full(grid_r.size, np.nan)
    unbalance = np.where(solved, batches[0].unbalance_m, fallback)
    unsolved = int((~solved).sum())
    grid = (len(CRITERIA), *shape)
    return SafetyMap(radii, superelevation_m, unbalance.reshape(shape), speed, utilisation.reshape(grid),
                     value.reshape(grid), limit.reshape(grid), axis, column, unsolved)
