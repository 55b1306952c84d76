"""Train Capability Module (TCM) of sec. A.2: the range of effort available at a speed and place.

Every effort curve is tabulated once on a fine uniform speed grid; the integrator and the ledger read
the same table (linear interpolation), so the braking curve integrated backwards, the motion applied
forwards and the capability check afterwards all use one model.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, appendix A, sec. A.1.1 (input) and A.2 (TCM, IM, PDM).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from ipeep.errors import InputError
from ipeep.model.trainset import EfficiencyMap, PropulsionType, Trainset
from ipeep.tpc.resistance import Davis, train_davis
from ipeep.units import G0_M_PER_S2

SPEED_TABLE_STEP_M_PER_S = 0.05
"""Spacing [m/s] of the effort tables (0.18 km/h; the interpolation error of P/v at 5 m/s is 5e-5)."""


def efficiency(eta: float | EfficiencyMap, speed_m_per_s: np.ndarray, effort_fraction: np.ndarray) -> np.ndarray:
    """Efficiency [-] at speeds [m/s] and effort fractions [-] (of the available effort).

    A constant, a table over speed, or a table over speed and effort fraction (bilinear, held constant
    beyond the table's ends), as defined by :class:`ipeep.model.trainset.EfficiencyMap`.
    """
    v = np.asarray(speed_m_per_s, dtype=float)
    if not isinstance(eta, EfficiencyMap):
        return np.full_like(v, float(eta))
    speeds = np.asarray(eta.speeds)
    if eta.effort_fractions is None:
        return np.interp(v, speeds, np.asarray(eta.values, dtype=float))
    f = np.clip(np.asarray(effort_fraction, dtype=float), 0.0, 1.0)
    rows = np.array([np.interp(f, eta.effort_fractions, row) for row in eta.values])  # (n_speeds, n)
    if len(speeds) == 1:
        return rows[0]
    j = np.clip(np.searchsorted(speeds, v) - 1, 0, len(speeds) - 2)
    w = np.clip((v - speeds[j]) / (speeds[j + 1] - speeds[j]), 0.0, 1.0)
    cols = np.arange(v.size)
    return rows[j, cols] * (1.0 - w) + rows[j + 1, cols] * w


def _table(points: list[tuple[float, float]] | None, v: np.ndarray) -> np.ndarray | None:
    """A speed-force table on the grid ``v``: linear inside, held constant beyond its ends.

    Power limits are separate inputs (``rated_power``, ``electric_brake_power``), so a short table such as
    "flat up to 40 mph" combines with them as the builder's curve does.
    """
    if points is None:
        return None
    return np.interp(v, [p[0] for p in points], [p[1] for p in points])


def _power_limit(power_w: float, v: np.ndarray) -> np.ndarray:
    """Effort [N] of a power limit ``P / v`` (unbounded at standstill)."""
    return np.divide(power_w, v, out=np.full_like(v, np.inf), where=v > 0)


@dataclass(frozen=True, eq=False)
class Capability:
    """What the train can do: masses, resistance and effort tables on a uniform speed grid.

    Attributes
    ----------
    mass_kg : float
        Static train mass including passengers [kg] (grade force).
    effective_mass_kg : float
        Mass plus rotating-mass allowance [kg] (inertia, kinetic energy).
    length_m : float
        Train length over couplers [m].
    davis : Davis
        Train-total resistance coefficients.
    curve_resistance_n_per_kg_rad : float
        Curve resistance per radian of US degree of curve per kg [N/(kg rad)].
    speeds : numpy.ndarray
        Grid of the tables [m/s], step :data:`SPEED_TABLE_STEP_M_PER_S`.
    tractive : numpy.ndarray
        Maximum tractive effort at the wheels [N]: builder's curve, power and adhesion limits.
    brake : numpy.ndarray
        Maximum service braking effort [N] (electric plus friction).
    electric_brake : numpy.ndarray
        Maximum electric (dynamic/regenerative) braking effort [N]; zeros without an electric brake.
    max_acceleration_m_per_s2, service_deceleration_m_per_s2 : float
        Control philosophy limits [m/s^2].
    auxiliary_power_w : float
        Hotel and auxiliary load of the whole train [W].
    """

    mass_kg: float
    effective_mass_kg: float
    length_m: float
    davis: Davis
    curve_resistance_n_per_kg_rad: float
    speeds: np.ndarray
    tractive: np.ndarray
    brake: np.ndarray
    electric_brake: np.ndarray
    max_acceleration_m_per_s2: float
    service_deceleration_m_per_s2: float
    auxiliary_power_w: float

    @cached_property
    def least_brake_n(self) -> float:
        """The least service braking effort of the table [N] (the envelope's test of a grade no brake holds)."""
        return float(np.min(self.brake))

    def lookup(self, table: np.ndarray, v: np.ndarray | float) -> np.ndarray:
        """Interpolate one of the effort tables at speeds ``v`` [m/s]."""
        return np.interp(v, self.speeds, table)

    def resistance(self, v: np.ndarray) -> np.ndarray:
        """Davis resistance [N] at speeds ``v`` [m/s]."""
        d = self.davis
        return d.a_n + d.b_n_s_per_m * v + d.c_kg_per_m * v * v

    def acceleration_level(self, v: np.ndarray) -> np.ndarray:
        """Maximum acceleration [m/s^2] on level tangent track (figure A-4), with the control limit."""
        a = (self.lookup(self.tractive, v) - self.resistance(v)) / self.effective_mass_kg
        return np.minimum(a, self.max_acceleration_m_per_s2)

    def deceleration_level(self, v: np.ndarray) -> np.ndarray:
        """Service deceleration [m/s^2] on level tangent track (positive), brake limited."""
        d = (self.lookup(self.brake, v) + self.resistance(v)) / self.effective_mass_kg
        return np.minimum(d, self.service_deceleration_m_per_s2)


class LevelCurves(Mapping[str, np.ndarray]):
    """The level tangent track curves of figure A-4 of a run: ``speed_m_per_s`` (200 points from 0 to 1.1 x the
    run's top speed), ``tractive_effort_n``, ``braking_effort_n``, ``electric_brake_effort_n`` [N],
    ``acceleration_m_per_s2`` and ``deceleration_m_per_s2`` [m/s^2] (:class:`Capability`).

    Worked out on first access (most runs are never drawn); each run has its own arrays. Pickled, it is the plain
    dict of the curves.
    """

    KEYS = ("speed_m_per_s", "tractive_effort_n", "braking_effort_n", "electric_brake_effort_n",
            "acceleration_m_per_s2", "deceleration_m_per_s2")

    def __init__(self, cap: Capability, top_m_per_s: float):
        self._cap, self._top = cap, top_m_per_s
        self._curves: dict[str, np.ndarray] | None = None

    def _built(self) -> dict[str, np.ndarray]:
        if self._curves is None:
            cap = self._cap
            level = np.linspace(0.0, self._top * 1.1 if self._top > 0 else 1.0, 200)
            self._curves = dict(zip(self.KEYS, (
                level, cap.lookup(cap.tractive, level), cap.lookup(cap.brake, level),
                cap.lookup(cap.electric_brake, level), cap.acceleration_level(level), cap.deceleration_level(level),
            ), strict=True))
        return self._curves

    def __getitem__(self, key: str) -> np.ndarray:
        return self._built()[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self.KEYS)

    def __len__(self) -> int:
        return len(self.KEYS)

    def __reduce__(self) -> tuple[Any, ...]:
        return dict, (self._built(),)


def capability(trainset: Trainset, load_factor: float | None = None, *, top_speed_m_per_s: float | None = None,
               max_acceleration_m_per_s2: float | None = None,
               service_deceleration_m_per_s2: float | None = None, voltage_factor: float = 1.0) -> Capability:
    """Build the train's capability (TCM) from its data.

    Parameters
    ----------
    trainset : Trainset
        The train.
    load_factor : float, optional
        Passenger load factor [-]; default the trainset's ``operation.load_factor``.
    top_speed_m_per_s : float, optional
        Highest speed the tables must cover [m/s]; default 1.25 x the trainset's maximum speed.
    max_acceleration_m_per_s2, service_deceleration_m_per_s2 : float, optional
        Overrides of the control philosophy's acceleration limit and service braking rate [m/s^2].
    voltage_factor : float
        Factor [-] on the rated power for the line voltage (:func:`ipeep.tpc.supply.voltage_factor`).

    Returns
    -------
    Capability

    Notes
    -----
    Tractive effort at the wheels is the least of the builder's curve (or the starting effort), the
    power limit and adhesion:

    .. math:: F_t(v) = \\min\\left(F_{curve}(v),\\; k P/v,\\; \\mu\\, m_{drive}\\, g_0\\right)

    with :math:`k` the line-voltage factor.

    The service brake supplies the control philosophy's rate ``b``; without an effort table its
    limit is ``b`` times the effective mass (the schema's "rate x mass"), so on level track the rate
    is reached and on steep down grades the brake saturates and the deceleration falls below ``b``.
    The rotating-mass allowance adds each vehicle's fraction of its empty mass to the inertia
    (A.1.1 a, "rotational weight"; default 8 % powered, 4 % unpowered when a vehicle states none):

    .. math:: m_e = m + \\sum_k f_{rot,k}\\, m_{empty,k}

    :math:`m` (with passengers at the load factor) carries grade and curve forces, :math:`m_e` the
    inertia and the kinetic energy of the ledger. The Davis resistance is built per vehicle
    (:func:`ipeep.tpc.resistance.train_davis`).

    References
    ----------
    Sec. A.1.1 a-c, g and A.2 (TCM) [1]_.
    """
    lf = trainset.operation.load_factor if load_factor is None else load_factor
    if not 0.0 <= lf <= 1.5:
        raise InputError(f"load factor {lf:g} is outside [0, 1.5]", field="load_factor")
    mass = trainset.mass_kg(lf)
    m_eff = mass + sum(v.rotating_fraction * v.empty_mass for v in trainset.vehicles)
    top = (top_speed_m_per_s or trainset.max_speed * 1.25)
    n = int(math.ceil(top / SPEED_TABLE_STEP_M_PER_S)) + 2
    speeds = np.arange(n) * SPEED_TABLE_STEP_M_PER_S
    prop, brk = trainset.propulsion, trainset.braking

    curve = _table(prop.tractive_effort, speeds)
    if curve is None:
        curve = np.full(n, prop.max_tractive_effort)
    elif prop.max_tractive_effort is not None:
        curve = np.minimum(curve, prop.max_tractive_effort)
    power_limit = _power_limit(prop.rated_power * voltage_factor, speeds)
    adhesion = prop.adhesion_coefficient * trainset.driving_mass_kg(lf) * G0_M_PER_S2
    tractive = np.minimum(np.minimum(curve, power_limit), adhesion)

    a_max = max_acceleration_m_per_s2 or trainset.operation.max_acceleration or math.inf
    b = service_deceleration_m_per_s2 or brk.service_deceleration
    brake = _table(brk.service_effort, speeds)
    if brake is None:
        brake = np.full(n, b * m_eff)
    elif np.any(brake <= 0.0):
        where = float(speeds[np.argmax(brake <= 0.0)])
        raise InputError(f"the service braking effort is not positive at {where:.2f} m/s; a train that cannot "
                         f"brake cannot stop", field="braking.service_effort")
    electric = np.zeros(n)
    if brk.electric_brake != "none":
        if brk.electric_brake == "regenerative" and prop.type is not PropulsionType.ELECTRIC:
            raise InputError(f"regenerative braking needs an electric trainset, not {prop.type.value}; "
                             f"use electric_brake: dynamic", field="braking.electric_brake")
        electric = np.full(n, np.inf)
        table = _table(brk.electric_brake_effort, speeds)
        if table is not None:
            electric = table
        if brk.electric_brake_power is not None:
            electric = np.minimum(electric, _power_limit(brk.electric_brake_power, speeds))
        electric = np.minimum(electric, brake)
    return Capability(
        mass_kg=mass,
        effective_mass_kg=m_eff,
        length_m=trainset.length_m,
        davis=train_davis(trainset, lf),
        curve_resistance_n_per_kg_rad=trainset.resistance.curve_resistance * 180.0 / math.pi,
        speeds=speeds,
        tractive=tractive,
        brake=brake,
        electric_brake=electric,
        max_acceleration_m_per_s2=a_max,
        service_deceleration_m_per_s2=b,
        auxiliary_power_w=sum(v.auxiliary_power for v in trainset.vehicles),
    )
