"""Short and awkward routes (issue 13, item 5): stops closer than a step, steep grades into short stops.

Every run gives a finite, step-independent answer or a refusal that holds at every step.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ipeep.errors import InputError
from ipeep.tpc.run import simulate
from tests.tpc.conftest import corridor_doc, make, trainset_doc


def stations_at(*positions: float) -> list[dict[str, str]]:
    return [{"name": f"S{i}", "position": f"{p!r} m"} for i, p in enumerate(positions)]


def closed_form_hop(gap_m: float, accel: float, decel: float) -> float:
    """Time [s] to move ``gap_m`` from rest to rest at constant acceleration then constant deceleration."""
    return math.sqrt(2.0 * gap_m * (accel + decel) / (accel * decel))


@pytest.mark.parametrize("gap_m", [0.01, 0.5, 3.0, 50.0])
@pytest.mark.parametrize("step_s", [0.1, 2.0, 10.0])
def test_stops_closer_than_a_step_take_the_closed_form_time(gap_m, step_s):
    """A frictionless train with constant effort hops between two close stops in the closed-form time."""
    doc = trainset_doc(resistance={"model": "coefficients", "coefficients": {"a": "0 N", "b": "0 N*s/m",
                                                                             "c": "0 kg/m"}},
                       braking={"service_deceleration": "0.5 m/s**2"})
    doc["propulsion"] = dict(doc["propulsion"], rated_power="1 GW")
    run = simulate(make(doc), make(corridor_doc(20000.0, stations=stations_at(0.0, gap_m, 20000.0))),
                   step_s=step_s)
    hop = run.stations[1]["arrival_s"] - run.stations[0]["departure_s"]
    assert hop == pytest.approx(closed_form_hop(gap_m, 1.0, 0.5), rel=1e-9)  # 200 kN on 200 t
    assert math.isfinite(run.summary["run_time_s"]) and run.summary["run_time_s"] < 1e4


@pytest.mark.parametrize("grade", [-0.02, -0.025, -0.03])
def test_a_descent_into_a_100_m_stop_does_not_depend_on_the_step(grade):
    """The issue's case: a train that holds a 2.5 % descent into a 100 m stop at a fine step holds it at any."""
    train = make(trainset_doc())
    route = make(corridor_doc(100.0, grades=[{"start": "0 m", "end": "100 m", "grade": grade}]))
    times = [simulate(train, route, step_s=step).summary["run_time_s"] for step in (0.05, 0.5, 2.0, 10.0, 60.0)]
    assert max(times) - min(times) < 2e-3 * times[0]


def test_stops_a_hair_apart_are_refused_clearly():
    with pytest.raises(InputError, match="at least 1 mm apart"):
        route = make(corridor_doc(20000.0, stations=stations_at(0.0, 1000.0, 1000.0005, 20000.0)))
        simulate(make(trainset_doc()), route)


@st.composite
def short_worlds(draw):
    # rounded as an input file writes them (the loader refuses subnormal and sub-millimetre quantities)
    gaps = draw(st.lists(st.floats(1e-2, 3e3).map(lambda x: round(x, 3)), min_size=1, max_size=3))
    positions = np.concatenate(([0.0], np.cumsum(gaps))).tolist()
    length = positions[-1]
    a, b = sorted(round(draw(st.floats(0.0, 1.0)) * length, 3) for _ in range(2))
    grade = draw(st.floats(-0.04, 0.04).map(lambda g: round(g, 5)))
    grades = [{"start": f"{a!r} m", "end": f"{b!r} m", "grade": grade}] if b - a > 1e-2 else []
    route = make(corridor_doc(length, stations=stations_at(*positions), grades=grades,
                              max_speed=f"{round(draw(st.floats(5.0, 60.0)), 2)!r} m/s"))
    train = make(trainset_doc(braking={"service_deceleration": f"{round(draw(st.floats(0.3, 1.2)), 3)!r} m/s**2"}))
    return train, route, draw(st.sampled_from([0.5, 2.0, 10.0, 30.0]))


def outcome(train, route, step_s):
    try:
        run = simulate(train, route, step_s=step_s)
    except InputError as exc:
        assert str(exc).strip(), "a refusal names its reason"
        return None
    t = run.trajectory
    for column in t.COLUMNS:
        assert np.all(np.isfinite(getattr(t, column))), column
    assert all(math.isfinite(v) for v in run.energy.values())
    assert 0.0 < run.summary["run_time_s"] < 1e5
    return run.summary["run_time_s"]


@pytest.mark.parametrize("step_s", [0.5, 2.0, 10.0, 30.0])
def test_a_half_metre_hop_on_a_descent_runs_alike_at_every_step(step_s):
    """A world the search below found: stops 0.5 m apart on a 3.125 % descent. It used to be refused from a 2 s
    step ("needs 302 kN, has 202 kN"): the nodes added near the stops met the refined grid's to within 1e-17 m,
    and the ledger's effort over such a step (work over its length) is rounding noise. It runs at every step."""
    route = make(corridor_doc(92.5, stations=stations_at(0.0, 0.5, 92.5),
                              grades=[{"start": "0.0 m", "end": "92.5 m", "grade": -0.03125}], max_speed="5.0 m/s"))
    train = make(trainset_doc(braking={"service_deceleration": "0.5 m/s**2"}))
    fine = outcome(train, route, 0.1)
    assert fine == pytest.approx(32.667, rel=1e-3)
    run = simulate(train, route, step_s=step_s)
    assert run.summary["run_time_s"] == pytest.approx(fine, rel=2e-3)
    steps = np.diff(run.trajectory.position_m)
    assert steps.min() > 1e-9  # no vanishing step left in the trajectory


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True,
          database=None)
@given(short_worlds())
def test_short_corridors_run_finite_or_are_refused_at_every_step(world):
    """Any corridor of close stops either runs with a finite time at every step, agreeing with a fine step,
    or is refused at every step with a message."""
    train, route, step_s = world
    coarse, fine = outcome(train, route, step_s), outcome(train, route, 0.1)
    assert (coarse is None) == (fine is None), (coarse, fine)
    if coarse is not None:
        assert coarse == pytest.approx(fine, rel=0.05)
