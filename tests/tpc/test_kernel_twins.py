"""The ledger's numpy twins give the bits of its kernels (run here as plain Python) in every branch.

The bundled pairs (``test_jit.py``) cover the branches their trains take; these synthetic steps cover the rest:
proportional blending, regeneration refused to resistors or to the friction brake, dynamic braking, traction
runs near the table limits.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from ipeep.model.trainset import PropulsionType
from ipeep.tpc import jit, kernels
from ipeep.tpc.capability import SPEED_TABLE_STEP_M_PER_S
from ipeep.tpc.ledger import _blocked_sums, _complex, _flows, _mechanics
from ipeep.tpc.supply import Supply


class _Cap:
    """The parts of a Capability the ledger's mechanics read."""

    class davis:  # noqa: N801 - the attribute of a Capability
        a_n, b_n_s_per_m, c_kg_per_m = 3000.0, 40.0, 8.0

    effective_mass_kg = 4.0e5
    speeds = np.arange(1000) * SPEED_TABLE_STEP_M_PER_S
    tractive = np.minimum(3.0e5, 6.0e6 / np.maximum(speeds, 1e-9))
    brake = np.full(1000, 4.0e5)
    electric_brake = np.minimum(2.0e5, 3.0e6 / np.maximum(speeds, 1e-9))


def _trajectory(n: int = 777, seed: int = 3) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    s = np.cumsum(rng.uniform(5.0, 80.0, n + 1))
    v = rng.uniform(0.0, 45.0, n + 1)
    v[0] = v[-1] = 0.0
    return s, v, rng.normal(0.0, 2e4, n + 1), rng.uniform(0.0, 2e3, n + 1)


def _same(a, b) -> bool:
    return all(np.array_equal(np.asarray(x), np.asarray(y)) for x, y in zip(a, b, strict=True))


@pytest.mark.parametrize("proportional", [False, True])
def test_mechanics_twin_matches_the_kernel(proportional):
    cap = _Cap()
    s, v, g, c = _trajectory()
    twin = _mechanics(jit.PURE, cap, s, v, g, c, proportional)
    loop = SimpleNamespace(**vars(jit.PURE))
    loop.compiled = True  # the kernel's own source on arrays, as the compiled path calls it
    fast = _mechanics(loop, cap, s, v, g, c, proportional)
    assert _same(twin[:9], fast[:9]) and twin[9] == fast[9]
    assert twin[9][0] >= 0  # the random steps ask more than the tables somewhere: the check is exercised


@pytest.mark.parametrize(("regenerative", "resistors"), [(True, True), (True, False), (False, True)])
def test_flows_twin_matches_the_kernel(regenerative, resistors):
    cap = _Cap()
    s, v, g, c = _trajectory(seed=5)
    dt, vm, _, _, traction, electric, friction, frac, _, _ = _mechanics(jit.PURE, cap, s, v, g, c, False)
    n = len(dt)
    rng = np.random.default_rng(7)
    etas = [rng.uniform(0.85, 0.99, n) for _ in range(3)]
    receptivity = rng.uniform(0.0, 1.0, n)
    store = (0.0, 1.0, 1.0, 1.0, 1.0)
    args = (traction, electric, friction, dt, etas, receptivity, 35e3, regenerative, resistors, False, store)
    twin = _flows(jit.PURE, *args)
    loop = SimpleNamespace(**vars(jit.PURE))
    loop.compiled = True
    fast = _flows(loop, *args)
    assert _same(twin[:7], fast[:7]) and twin[7] == fast[7]
    if regenerative:
        assert twin[6][kernels.FLOW_REFUSED] > 0.0


def test_blocked_sums_are_the_kernels_and_close_to_exact():
    x = np.random.default_rng(1).uniform(0.0, 1.0, (2, 1000))
    part, sums = [0.0, 0.0], [0.0, 0.0]
    for i in range(1000):
        part[0] += x[0, i]
        part[1] += x[1, i]
        if i % kernels.BLOCK == kernels.BLOCK - 1:
            kernels.flush(part, sums)
    kernels.flush(part, sums)
    assert np.array_equal(_blocked_sums(x), sums)
    assert sums[0] == pytest.approx(float(np.sum(x[0])), rel=1e-15)


@pytest.mark.parametrize("share_ac", [1.0, 0.6, 0.0])
def test_complex_power_twin_matches_the_kernel(share_ac):
    """The numpy twin (:func:`ipeep.tpc.supply.complex_power` with blocked sums) gives the kernel's bits, on a line
    that is ac throughout, partly, or not at all (the dc steps are left out)."""
    rng = np.random.default_rng(11)
    n = 901
    dt = rng.uniform(0.1, 4.0, n)
    line = rng.normal(2e6, 4e6, n)
    propulsion = line - 35e3 * dt
    supply = Supply(receptivity=np.ones(n), ac=rng.uniform(0.0, 1.0, n) < share_ac, dwell_ac_s=120.0)
    vehicles = [SimpleNamespace(auxiliary_reactive_power=20e3), SimpleNamespace(auxiliary_reactive_power=None)]
    train = SimpleNamespace(propulsion=SimpleNamespace(type=PropulsionType.ELECTRIC, power_factor=0.84),
                            vehicles=vehicles)
    cap = SimpleNamespace(auxiliary_power_w=35e3)
    loop = SimpleNamespace(**vars(jit.PURE))
    loop.compiled = True
    twin = _complex(jit.PURE, train, cap, dt, line, propulsion, supply)
    fast = _complex(loop, train, cap, dt, line, propulsion, supply)
    assert twin == fast
    if share_ac == 0.0:
        assert twin["peak_apparent_power_kva"] is None
        return
    ac = supply.ac
    q = np.abs(propulsion[ac] / dt[ac]) * np.tan(np.arccos(0.84)) + 20e3
    s = np.hypot(line[ac] / dt[ac], q)
    assert fast["reactive_energy_kvarh"] == pytest.approx(((q * dt[ac]).sum() + 20e3 * 120.0) / 3.6e6, rel=1e-13)
    apparent = (s * dt[ac]).sum() + np.hypot(35e3, 20e3) * 120.0
    assert fast["average_power_factor"] == pytest.approx((np.abs(line[ac]).sum() + 35e3 * 120.0) / apparent,
                                                          rel=1e-13)
    assert fast["peak_apparent_power_kva"] == pytest.approx(s.max() / 1e3, rel=1e-15)
