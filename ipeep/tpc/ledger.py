"""Power Demand Module (PDM) and the energy ledger of figure A-3.

Every step of the trajectory has ``v^2`` linear in distance (constant acceleration ``a``); the
control effort of the step is the one that, with the step's resistances, produces that motion:

.. math:: F_c = m_e a + \\bar R_{roll} + \\bar R_{aero} + \\bar F_{curve} + \\bar F_{grade}

with each resistance averaged over the step by the trapezoidal rule (the integrator's Heun step uses
the same end values). ``F_c > 0`` is traction, ``F_c < 0`` braking, split between the electric
brake (to its limit, or in proportion) and the friction brake. Wheel work passes through the gear,
motor and power-conditioner efficiencies to the line (traction) or back (regeneration); dynamic
braking ends in the resistors after gear and motor losses.

**Receptivity.** On a regenerative train the supply accepts the fraction ``r`` of the regenerated surplus
(what is left after the train's own auxiliaries; :mod:`ipeep.tpc.supply`). The refused part
:math:`E_{ref} = (1 - r) E_{surplus}` goes to the brake resistors where fitted (at the drive's dc link, before
the power conditioner: :math:`E_{res} = E_{ref} / \\eta_p`), else the electric brake gives way to the friction
brake by :math:`E_{ref} / (\\eta_g \\eta_m \\eta_p)` at the wheel, the chain efficiencies taken at the step's
electric-brake demand (exact for efficiencies of speed only). The braking effort, hence the trajectory, is the
same either way, since the service braking effort is the friction brake's as well (a train must be able to stop
without its electric brake); only where the energy goes changes.

**Complex power.** On an ac line the converters draw :math:`|P_{prop}| \\tan(\\arccos \\mathrm{pf})` of
reactive power and the auxiliaries their stated kvar (:func:`ipeep.tpc.supply.complex_power`); the ledger keeps
real energy, the run's intensities show peak kVA, kvarh and the average power factor.

**Definition of net.** ``net_input = gross_input - regenerated``, where ``gross_input`` is the
energy drawn from the supply (traction input plus auxiliaries, step by step) and ``regenerated``
the energy returned to it (regenerated energy first feeds the train's own auxiliaries; only the
surplus is returned). Figure A-3 prints 9503.0 - 1265.4 = 8237.6 but a net of 8270.1; this ledger
keeps the identity exact.

**Balance.**

.. math:: E_{net} + \\Delta PE_{red} + \\Delta KE_{red} + \\Delta E_{stored,red} = E_{aux} + L_{pc} + L_{motor}
          + L_{gear} + E_{resistors} + E_{friction} + L_{storage} + E_{aero} + E_{rolling} + E_{curve}

**Storage.** On-board energy storage (``propulsion.energy_storage``) on the drives' dc link takes braking
energy first (before the line and the resistors) and gives it back in traction, within its power limit and
capacity; its losses are figure A-3's "lost transferring into and out of storage", and the change of stored
energy is an input of the balance like the kinetic and potential energy.

The potential-energy term is computed independently, from the elevation averaged over the train
at the first and last positions; the residual therefore checks the grade work applied by the
integrator as well as the bookkeeping.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.1.2 c-d, A.2 (PDM) and figure A-3.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import numpy as np

from ipeep.errors import InputError
from ipeep.model.trainset import PropulsionType, Trainset
from ipeep.tpc import jit
from ipeep.tpc import kernels as kernel_defs
from ipeep.tpc.capability import SPEED_TABLE_STEP_M_PER_S, Capability, efficiency
from ipeep.tpc.profile import milepost, place
from ipeep.tpc.supply import DEFAULT_POWER_FACTOR, Supply, complex_power
from ipeep.units import G0_M_PER_S2, KWH_J, US_GALLON_M3

CAPABILITY_TOLERANCE = 0.01
"""Relative margin by which an inferred effort may exceed the tables (Heun's predictor evaluates the
effort at a predicted, not the final, speed; the difference is second order in the step)."""


@dataclass(frozen=True, eq=False)
class Steps:
    """Per-step quantities of a trajectory (``n`` steps between ``n + 1`` nodes).

    Works and energies are in joules, forces in newtons, times in seconds.
    """

    dt: np.ndarray
    acceleration: np.ndarray
    effort: np.ndarray
    line_energy: np.ndarray
    wheel_traction: np.ndarray
    electric_brake: np.ndarray
    friction: np.ndarray
    terms: dict[str, float]
    power: dict[str, float | None]


def ledger(trainset: Trainset, cap: Capability, s: np.ndarray, v: np.ndarray, grade_n: np.ndarray,
           curve_n: np.ndarray, pe_reduction_j: float, dwell_s: float,
           stations: Sequence[tuple[str, float]] = (), supply: Supply | None = None, *,
           kernels: SimpleNamespace | None = None) -> Steps:
    """Energy ledger of a trajectory.

    Parameters
    ----------
    trainset : Trainset
        Propulsion and braking data (efficiencies, blending, fuel curve).
    cap : Capability
        The tables the trajectory was integrated with.
    s, v : numpy.ndarray
        Node positions [m] (strictly increasing) and speeds [m/s].
    grade_n, curve_n : numpy.ndarray
        Train-averaged grade and curve resistance at the nodes [N].
    pe_reduction_j : float
        Reduction of the train's potential energy between the first and last node [J].
    dwell_s : float
        Total dwell time at intermediate stops [s] (auxiliaries keep running).
    stations : sequence of (str, float)
        Name and position [m] of every station (error messages).
    supply : Supply, optional
        The line supply along the steps (receptivity, ac or dc; :func:`ipeep.tpc.supply.line_supply`);
        default a fully receptive dc line.
    kernels : types.SimpleNamespace, optional
        The kernels to run (:func:`ipeep.tpc.jit.kernels`); default those of the policy.

    Returns
    -------
    Steps
        Per-step arrays, the ledger terms [J] (``terms``, including ``residual``) and the complex power
        summary (``power``: ``peak_apparent_power_kva``, ``reactive_energy_kvarh``, ``average_power_factor``;
        ``None`` off an ac line).

    Raises
    ------
    InputError
        If holding the trajectory needs more effort than the train has (e.g. brakes cannot hold a
        speed limit on a steep down grade), naming the place.
    """
    prop, brk = trainset.propulsion, trainset.braking
    n = len(s) - 1
    k = kernels or jit.kernels(0)
    dt, vm, acceleration, effort, traction, electric, friction, frac, step_sums, bad = _mechanics(
        k, cap, s, v, grade_n, curve_n, brk.blending == "proportional")
    for j, (table, message) in enumerate(((cap.tractive, "tractive effort cannot hold the speed limit"),
                                          (cap.brake, "the service brakes cannot hold the speed limit on the down "
                                                      "grade"))):
        if bad[j] >= 0:
            i = int(bad[j])
            limit = max(cap.lookup(table, v[i]), cap.lookup(table, v[i + 1])) * (1 + CAPABILITY_TOLERANCE) + 1.0
            raise CapabilityError(f"{message} between {place(s[i], stations)} and {milepost(s[i + 1])} "
                                  f"(needs {(1 - 2 * j) * effort[i] / 1e3:.0f} kN, has {limit / 1e3:.0f} kN)",
                                  float(s[i]))

    etas = [efficiency(eta, vm, frac) for eta in (prop.gear_efficiency, prop.motor_efficiency,
                                                  prop.power_conditioner_efficiency)]
    store = prop.energy_storage
    storage = (0.0, 1.0, 1.0, 1.0, 1.0) if store is None else (
        store.initial_charge * store.capacity, store.capacity, store.max_power, store.charge_efficiency,
        store.discharge_efficiency)
    aux_w = float(cap.auxiliary_power_w)
    line, propulsion, drive, motor_in, electric, friction, flow_sums, stored_end = _flows(
        k, traction, electric, friction, dt, etas, np.ones(n) if supply is None else supply.receptivity, aux_w,
        brk.electric_brake == "regenerative", bool(brk.brake_resistors), store is not None, storage)
    power = _complex(k, trainset, cap, dt, line, propulsion, supply)

    st, fl = step_sums, flow_sums
    terms = {
        "gross_input": fl[kernel_defs.FLOW_LINE_IN] + aux_w * dwell_s,
        "regenerated": fl[kernel_defs.FLOW_LINE_OUT],
        "auxiliaries": aux_w * (st[kernel_defs.STEP_DT] + dwell_s),
        "power_conditioner_losses_traction": fl[kernel_defs.FLOW_PC_TRACTION],
        "motor_losses_traction": fl[kernel_defs.FLOW_MOTOR_TRACTION],
        "gear_losses_traction": fl[kernel_defs.FLOW_GEAR_TRACTION],
        "power_conditioner_losses_braking": fl[kernel_defs.FLOW_PC_BRAKING],
        "motor_losses_braking": fl[kernel_defs.FLOW_MOTOR_BRAKING],
        "gear_losses_braking": fl[kernel_defs.FLOW_GEAR_BRAKING],
        "dynamic_brake_resistors": fl[kernel_defs.FLOW_RESISTORS],
        "regeneration_refused": fl[kernel_defs.FLOW_REFUSED],
        "friction_brakes": fl[kernel_defs.FLOW_FRICTION],
        "storage_losses": fl[kernel_defs.FLOW_CHARGE_LOSS] + fl[kernel_defs.FLOW_DELIVER_LOSS],
        "storage_energy_reduction": storage[0] - stored_end,
        "aerodynamic": st[kernel_defs.STEP_AERO],
        "rolling": st[kernel_defs.STEP_ROLLING],
        "curvature": st[kernel_defs.STEP_CURVE],
        "potential_energy_reduction": pe_reduction_j,
        "kinetic_energy_reduction": 0.5 * cap.effective_mass_kg * (v[0] ** 2 - v[-1] ** 2),
        "wheel_traction": st[kernel_defs.STEP_TRACTION],
        "electric_brake_wheel": fl[kernel_defs.FLOW_ELECTRIC],
    }
    terms = {key: float(val) for key, val in terms.items()}
    for part in ("power_conditioner_losses", "motor_losses", "gear_losses"):
        terms[part] = terms[f"{part}_traction"] + terms[f"{part}_braking"]
    terms["net_input"] = terms["gross_input"] - terms["regenerated"]
    sinks = ("auxiliaries", "power_conditioner_losses", "motor_losses", "gear_losses", "dynamic_brake_resistors",
             "friction_brakes", "storage_losses", "aerodynamic", "rolling", "curvature")
    terms["residual"] = (terms["net_input"] + terms["potential_energy_reduction"]
                         + terms["kinetic_energy_reduction"] + terms["storage_energy_reduction"]
                         - sum(terms[k] for k in sinks))
    if prop.type is not PropulsionType.ELECTRIC:
        engine_share = np.divide(drive, motor_in, out=np.ones(n), where=motor_in > 0)
        gallons = _fuel_m3(trainset, line, dt, traction * engine_share, aux_w, dwell_s) / US_GALLON_M3
        terms["fuel_gallons"] = gallons
        terms["fuel_energy"] = gallons * US_GALLON_M3 * prop.fuel_energy_density
    return Steps(dt=dt, acceleration=acceleration, effort=effort, line_energy=line, wheel_traction=traction,
                 electric_brake=electric, friction=friction, terms=terms, power=power)


def _blocked_sums(rows: np.ndarray) -> np.ndarray:
    """Sums of the rows of ``rows`` as the kernels form them: blocks of :data:`ipeep.tpc.kernels.BLOCK` in order,
    then the blocks in order (:func:`ipeep.tpc.kernels.flush`), so that both give the same bits."""
    count, n = rows.shape
    blocks = -(-n // kernel_defs.BLOCK)
    padded = np.zeros((count, blocks * kernel_defs.BLOCK))
    padded[:, :n] = rows
    return padded.reshape(count, blocks, kernel_defs.BLOCK).cumsum(axis=2)[:, :, -1].cumsum(axis=1)[:, -1]


def _lookup(table: np.ndarray, v: np.ndarray) -> np.ndarray:
    """:func:`ipeep.tpc.kernels.table_at` at speeds ``v`` [m/s] (the same formula, vectorised) [N]."""
    x = v * (1.0 / SPEED_TABLE_STEP_M_PER_S)
    i = np.minimum(x.astype(np.int64), len(table) - 2)
    lo = table[i]
    return lo + (table[i + 1] - lo) * (x - i)


def _mechanics(k: Any, cap: Capability, s: np.ndarray, v: np.ndarray, grade_n: np.ndarray, curve_n: np.ndarray,
               proportional: bool) -> tuple[Any, ...]:
    """Per-step mechanics (:func:`ipeep.tpc.kernels.steps_kernel`): compiled, or its numpy twin (same bits).

    Returns
    -------
    tuple
        ``dt, vm, acceleration, effort, traction, electric, friction, frac`` (arrays per step), the
        ``STEP_*`` sums and the first steps the tables cannot hold (tractive, braking; -1 for none).
    """
    d = cap.davis
    a, b, c, m_eff = d.a_n, d.b_n_s_per_m, d.c_kg_per_m, cap.effective_mass_kg
    tol = CAPABILITY_TOLERANCE
    n = len(s) - 1
    if k.compiled:
        outs = jit.outputs(k, n, 8)
        part, sums = jit.outputs(k, kernel_defs.STEP_SUMS, 2)
        (bad,) = jit.outputs(k, 2, 1, integer=True)
        k.steps_kernel(*jit.inputs(k, s, v, grade_n, curve_n, cap.tractive, cap.brake, cap.electric_brake),
                       1.0 / SPEED_TABLE_STEP_M_PER_S, len(cap.speeds) - 2, a, b, c, m_eff, proportional, tol,
                       *outs, part, sums, bad)
        return (*outs, sums, (int(bad[0]), int(bad[1])))
    ds = s[1:] - s[:-1]
    v0, v1 = v[:-1], v[1:]
    mean = 0.5 * (v0 + v1)
    dt = 2.0 * ds / np.maximum(v0 + v1, 1e-300)
    rolling = (a + b * mean) * ds
    aero = c * 0.5 * (v0 * v0 + v1 * v1) * ds
    curve = 0.5 * (curve_n[:-1] + curve_n[1:]) * ds
    grade = 0.5 * (grade_n[:-1] + grade_n[1:]) * ds
    work = 0.5 * m_eff * (v1 * v1 - v0 * v0) + rolling + aero + curve + grade
    effort = work / ds
    bad = []
    for table, sign in ((cap.tractive, 1.0), (cap.brake, -1.0)):
        over = np.nonzero(sign * effort > np.maximum(_lookup(table, v0), _lookup(table, v1)) * (1.0 + tol) + 1.0)[0]
        bad.append(int(over[0]) if over.size else -1)
    traction = np.maximum(work, 0.0)
    braking = np.maximum(-work, 0.0)
    available = _lookup(cap.electric_brake, mean) * ds
    zeros = np.zeros(n)
    if proportional:
        service = _lookup(cap.brake, mean)
        share = np.divide(available, service * ds, out=zeros.copy(), where=service > 0.0)
        electric = braking * np.minimum(np.maximum(share, 0.0), 1.0)
    else:
        electric = np.minimum(braking, available)
    full = _lookup(cap.tractive, mean)
    frac = np.where(work > 0.0, np.divide(effort, full, out=zeros.copy(), where=full > 0.0),
                    np.divide(electric, available, out=zeros.copy(), where=available > 0.0))
    acceleration = (v1 * v1 - v0 * v0) / (2.0 * ds)
    sums = _blocked_sums(np.stack((dt, rolling, aero, curve, traction)))
    return dt, mean, acceleration, effort, traction, electric, braking - electric, frac, sums, tuple(bad)


def _flows(k: Any, traction: np.ndarray, electric: np.ndarray, friction: np.ndarray, dt: np.ndarray,
           etas: list[np.ndarray], receptivity: np.ndarray, aux_w: float, regenerative: bool, resistors_fitted: bool,
           storage: bool, store: tuple[float, ...]) -> tuple[Any, ...]:
    """Energy flows per step (:func:`ipeep.tpc.kernels.flows_kernel`): compiled, or its numpy twin (same bits).

    ``store`` is the energy stored at the start [J], capacity [J], power limit [W], charge and discharge
    efficiencies [-]. On-board storage is a recurrence over the steps, so without the compiler it runs the
    kernel's own source.

    Returns
    -------
    tuple
        ``line, propulsion, drive, motor_in, electric, friction`` (arrays per step), the ``FLOW_*`` sums and the
        energy stored at the end [J].
    """
    n = len(dt)
    if k.compiled or storage:
        line, propulsion, drive, motor_in = jit.outputs(k, n, 4)
        part, sums = jit.outputs(k, kernel_defs.FLOW_SUMS, 2)
        electric, friction, traction_in, dt_in, *rest = jit.inputs(k, electric, friction, traction, dt, *etas,
                                                                  receptivity)
        end = k.flows_kernel(traction_in, electric, friction, dt_in, *rest, aux_w, regenerative, resistors_fitted,
                             storage, *(float(x) for x in store[1:]), float(store[0]), line, propulsion, drive,
                             motor_in, part, sums)
        arrays = (np.asarray(x, dtype=float) for x in (line, propulsion, drive, motor_in, electric, friction))
        return (*arrays, np.asarray(sums, dtype=float), end)
    g, m, p = etas
    gear_in = traction / g
    into_motor = gear_in / m
    pc_in = into_motor / p
    resistors = refused = np.zeros(n)
    if regenerative:
        surplus = np.maximum(electric * g * m * p - aux_w * dt - pc_in, 0.0)
        refused = (1.0 - receptivity) * surplus
        if resistors_fitted:
            resistors = refused / p
        else:
            cut = refused / (g * m * p)
            electric = electric - cut
            friction = friction + cut
    gear_out = electric * g
    motor_out = gear_out * m
    if not regenerative:
        resistors = motor_out
    pc_out = (motor_out - resistors) * p
    line = pc_in + aux_w * dt - pc_out
    zeros = np.zeros(n)
    sums = _blocked_sums(np.stack((
        np.where(line > 0.0, line, 0.0), np.where(line < 0.0, -line, 0.0), pc_in - into_motor, into_motor - gear_in,
        gear_in - traction, (motor_out - resistors) - pc_out, gear_out - motor_out, electric - gear_out, resistors,
        refused, friction, electric, zeros, zeros)))
    return line, pc_in - pc_out, into_motor, into_motor, electric, friction, sums, float(store[0])


def _complex(k: Any, trainset: Trainset, cap: Capability, dt: np.ndarray, line: np.ndarray, propulsion: np.ndarray,
             supply: Supply | None) -> dict[str, float | None]:
    """Peak apparent power [kVA], reactive energy [kvarh] and the energy-weighted power factor of the ac steps
    (:func:`ipeep.tpc.kernels.power_kernel` compiled, or its numpy twin :func:`ipeep.tpc.supply.complex_power`
    with the kernel's sums: the same bits).

    The average power factor is :math:`\\sum |P| \\Delta t / \\sum S \\Delta t` over the steps and dwells on ac
    sections (equal to the propulsion's power factor for a train without auxiliaries).
    """
    none: dict[str, float | None] = {"peak_apparent_power_kva": None, "reactive_energy_kvarh": None,
                                     "average_power_factor": None}
    if supply is None or trainset.propulsion.type is not PropulsionType.ELECTRIC or not supply.ac.any():
        return none
    q_aux = sum(v.auxiliary_reactive_power or 0.0 for v in trainset.vehicles)
    ac = supply.ac
    pf = trainset.propulsion.power_factor or DEFAULT_POWER_FACTOR
    if k.compiled:
        part, sums = jit.outputs(k, kernel_defs.POWER_SUMS, 2)
        peak_va = k.power_kernel(*jit.inputs(k, dt, line, propulsion, ac), math.tan(math.acos(pf)), q_aux, part,
                                 sums)
        reactive_s, apparent_s, active_s = (float(x) for x in sums)
    else:
        step = dt[ac]
        q, s_va = complex_power(line[ac] / step, propulsion[ac] / step, pf, q_aux)
        reactive_s, apparent_s, active_s = (float(x) for x in _blocked_sums(np.stack((q * step, s_va * step,
                                                                                     np.abs(line[ac])))))
        peak_va = float(s_va.max())
    aux_s = math.hypot(cap.auxiliary_power_w, q_aux)
    dwell = supply.dwell_ac_s
    reactive = reactive_s + q_aux * dwell
    apparent = apparent_s + aux_s * dwell
    active = active_s + cap.auxiliary_power_w * dwell
    peak = max(peak_va, aux_s if dwell > 0 else 0.0)
    return {"peak_apparent_power_kva": peak / 1e3, "reactive_energy_kvarh": reactive / KWH_J,
            "average_power_factor": active / apparent if apparent > 0 else 1.0}


def _fuel_m3(trainset: Trainset, line: np.ndarray, dt: np.ndarray, traction: np.ndarray, aux_w: float,
             dwell_s: float) -> float:
    """Fuel burnt [m^3] from the fuel-versus-power curve (linear, held at its ends).

    The curve's power is read as the trainset states it: ``fuel_curve_basis: wheel`` (the default, as the
    schema describes the curve) takes wheel power plus auxiliaries, ``engine`` the prime movers' output
    (traction input to the drivetrain plus auxiliaries).
    """
    prop = trainset.propulsion
    pts = prop.fuel_curve
    xs = np.array([p.power for p in pts])
    rates = np.array([p.fuel_rate for p in pts])
    power = line / dt if prop.fuel_curve_basis == "engine" else traction / dt + aux_w
    return float((np.interp(power, xs, rates) * dt).sum() + np.interp(aux_w, xs, rates) * dwell_s)


class CapabilityError(InputError):
    """A step of the trajectory needs more effort than the train has; ``position_m`` [m] is where it starts."""

    def __init__(self, message: str, position_m: float | None = None):
        super().__init__(message)
        self.position_m = position_m


def potential_energy_reduction(mass_kg: float, mean_elevation_start_m: float, mean_elevation_end_m: float) -> float:
    """Reduction of potential energy [J]: :math:`m g_0 (\\bar h_0 - \\bar h_1)` with the train-averaged elevations."""
    return mass_kg * G0_M_PER_S2 * (mean_elevation_start_m - mean_elevation_end_m)


def to_kwh(terms: dict[str, float]) -> dict[str, float]:
    """The ledger terms in kWh (fuel gallons left as gallons)."""
    return {k: (val if k == "fuel_gallons" else val / KWH_J) for k, val in terms.items()}
