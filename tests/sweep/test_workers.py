"""The work around each case: workers start warm, get the context once per sweep, and share what cases share."""

from __future__ import annotations

import os
import pickle
import shutil
from pathlib import Path

import pytest
import yaml

from ipeep.data import path as bundled
from ipeep.sweep import cases as case_module
from ipeep.sweep.cases import CaseCache, build_context, case_inputs, curve_speeds
from ipeep.sweep.executors import InProcessExecutor, PoolExecutor, Shipped, call_shipped
from ipeep.sweep.plan import load_plan
from ipeep.sweep.runner import run_sweep
from tests.conftest import CORRIDOR
from tests.sweep.fakes import (
    chunk_echo,
    chunk_share,
    counted_base_run,
    fake_run,
    late_baseline_run,
    pid_run,
    stamped_run,
    worker_state,
)


def echo(context: object, chunk: list) -> list:
    return [context, chunk]


def test_a_shipped_context_is_unpickled_once_per_sweep():
    context = {"base": [1.0, 2.0]}
    first = Shipped.of(context)
    a = call_shipped(echo, first, [1])[0]
    b = call_shipped(echo, first, [2])[0]
    assert a == context and a is not context and b is a  # the chunks of one sweep share one copy
    again = call_shipped(echo, Shipped.of(context), [3])[0]
    assert again == context and again is not a  # another sweep (even of the same context) starts afresh


def test_a_context_pickled_again_brings_back_the_same_models_until_its_files_change(tmp_path, monkeypatch):
    """Sweeps of an unchanged base send the same bytes, and unpickle to new contexts sharing the models."""
    for folder in ("studies", "corridors", "trainsets"):
        shutil.copytree(bundled("studies/nec.yaml").parents[1] / folder, tmp_path / folder)
    plan = plan_file(tmp_path, [{"path": "trainset.tilt_permitted_unbalance", "values": ["3 in"]}],
                     ["summary.run_time_s"])
    plan.write_text(plan.read_text().replace(str(bundled("studies/nec.yaml")), "studies/nec.yaml"))
    first = build_context(load_plan(plan), plan)
    second = build_context(load_plan(plan), plan)
    assert pickle.dumps(first) == pickle.dumps(second)
    a, b = pickle.loads(pickle.dumps(first)), pickle.loads(pickle.dumps(second))
    assert a is not b and a.trainset is b.trainset and a.corridor is b.corridor
    assert a.study_trainsets["APT-P"] is b.study_trainsets["APT-P"] and a.options == first.options
    assert a.trainset == first.trainset and a.trainset is not first.trainset  # a copy of the parent's model
    assert a.fingerprint() == first.fingerprint()
    train = tmp_path / "trainsets" / "metroliner.yaml"
    train.write_text(train.read_text().replace("max_speed: 120 mph", "max_speed: 110 mph"))
    changed = pickle.loads(pickle.dumps(build_context(load_plan(plan), plan)))
    assert changed.trainset is not a.trainset and changed.trainset.max_speed < a.trainset.max_speed
    assert changed.corridor is a.corridor
    monkeypatch.setattr(case_module, "MODELS_KEPT", 2)
    pickle.loads(pickle.dumps(changed))  # the corridor and a trainset are the two most recent
    assert pickle.loads(pickle.dumps(first)).corridor is not a.corridor  # bounded: it had gone


def test_a_sweep_run_again_on_a_warm_pool_computes_every_case_again(write_plan, base_dir, tmp_path):
    """The workers keep the models of an unchanged base from one sweep to the next, never the results."""
    outputs = ["summary.run_time_s", "process.stamp"]
    plan = write_plan(axes=[{"path": "trainset.operation.max_acceleration",
                             "values": ["0.4 m/s^2", "0.6 m/s^2", "0.8 m/s^2"]}], outputs=outputs)
    with PoolExecutor(2) as pool:
        first, second = (run_sweep(plan, tmp_path / f"{name}.csv", executor=pool, case_function=stamped_run)
                         for name in "ab")
    column = first.columns.index("process.stamp")
    assert [r[:column] for r in first.rows] == [r[:column] for r in second.rows] and second.computed == 4
    stamps = [r[column] for r in first.rows + second.rows]
    assert len(set(stamps)) == 8  # every case of the second sweep was run again


def test_pool_workers_start_with_units_kernels_and_modules_loaded():
    with PoolExecutor(1) as pool:
        [state] = next(pool.map_unordered(worker_state, "ctx", [["case"]]))
    assert state["pid"] != os.getpid() and state["context"] == "ctx" and state["chunk"] == ["case"]
    assert state["registry_built"] and state["unit_scales"] >= 50 and state["curve_table_loaded"]
    assert state["frozen_objects"] > 10_000  # what the fork server loaded is out of the collector's sight
    kernels = state["kernels"]
    assert kernels["compiled"] or kernels["mode"] == "off" or kernels["error"]


def test_case_cache_is_bounded_and_keeps_the_baseline_run():
    cache = CaseCache(limit=2)
    calls = []

    def fn(inputs):
        calls.append(inputs)
        return {"x": inputs}

    cache.run(fn, 0, {})  # the baseline: no overrides
    for overrides in ({"a": 1}, {"a": 2}, {"a": 3}, {"a": 2}):
        cache.run(fn, overrides["a"], overrides)
    assert calls == [0, 1, 2, 3]  # {"a": 2} was still held
    cache.run(fn, 1, {"a": 1})
    assert calls == [0, 1, 2, 3, 1]  # {"a": 1}, least recently used, had gone
    assert cache.run(fn, 0, {}) == {"x": 0} and calls[-1] == 1  # the baseline's run is never dropped
    assert len(cache.computed) == 2
    for i in range(3):
        cache.keep_model(f"m{i}", object())
    assert list(cache.models) == ["m1", "m2"] and cache.model("m0") is None


def test_only_a_sweep_s_chunk_cache_shares_trips_and_under_its_own_base(write_plan, base_dir, monkeypatch):
    """A cache made outside a sweep's chunks (``case_cost`` called with a fresh one, in a pool worker too) neither
    shares nor takes trips; a chunk cache shares under a name of its sweep's base and the run key, so a sweep of
    another base (one run from a case function, say) never takes the trip of this one."""
    from ipeep.economics import TripFigures
    from ipeep.sweep.cases import chunk_cache

    said = []
    monkeypatch.setattr(case_module, "share", lambda key, value: said.append(("share", key)))
    monkeypatch.setattr(case_module, "shared", lambda key: said.append(("shared", key)))
    trip = TripFigures(3600.0, energy_kwh=1000.0)
    free = CaseCache()
    assert free.baseline_trip("{}", lambda: trip) is trip and said == []
    plan = write_plan([])
    context = build_context(load_plan(plan), plan)
    swept = chunk_cache(context)
    assert swept.baseline_trip("{}", lambda: trip) is trip and swept.baseline_trip("{}", lambda: None) is trip
    (asked, key), (shared_, same) = said
    assert (asked, shared_) == ("shared", "share") and key == same and len(key) == 32
    other = yaml.safe_load((base_dir / "train.yaml").read_text())
    (base_dir / "train.yaml").write_text(yaml.safe_dump({**other, "name": "Another train"}))
    elsewhere = CaseCache(scope=build_context(load_plan(plan), plan).fingerprint())
    elsewhere.keep_trip("{}", trip)
    assert said[-1][0] == "share" and said[-1][1] != key


def plan_file(tmp_path: Path, axes: list, outputs: list[str]) -> Path:
    plan = tmp_path / "plan.yaml"
    plan.write_text(yaml.safe_dump({"kind": "sweep", "name": "shared work", "axes": axes, "outputs": outputs,
                                    "base": {"study": str(bundled("studies/nec.yaml"))}}))
    return plan


def test_cases_differing_in_costs_share_one_run_across_chunks(tmp_path, monkeypatch):
    """A worker keeps its case cache from chunk to chunk: a Monte Carlo over costs runs the train once."""
    import ipeep.tpc

    real, runs = ipeep.tpc.simulate, []

    def counted(*args, **kwargs):
        runs.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(ipeep.tpc, "simulate", counted)
    plan = plan_file(tmp_path, [{"path": "trainset.vehicle_types.metroliner.empty_mass", "values": ["90 short_ton"]},
                                {"path": "economics.discount_rate", "values": [0.05, 0.07, 0.09]}],
                     ["summary.run_time_s", "cost.life_cycle_cost.npv_usd"])
    result = run_sweep(plan, tmp_path / "r.csv", executor=InProcessExecutor(), chunk_size=1)
    assert result.failed == 0 and result.computed == 4
    assert len(runs) == 2  # the baseline, and the lighter train once for its three one-case chunks
    npv = [r[result.columns.index("cost.life_cycle_cost.npv_usd")] for r in result.rows]
    assert len(set(npv)) == 4 and len({r[result.columns.index("summary.run_time_s")] for r in result.rows}) == 2


def test_curve_speeds_are_worked_out_once_per_train_and_route(tmp_path):
    from ipeep.curves import curve_restrictions

    plan = plan_file(tmp_path, [], ["summary.run_time_s"])
    context = build_context(load_plan(plan), plan)
    inputs = case_inputs(context, {})
    first = curve_speeds(inputs.trainset, inputs.corridor)
    assert first == tuple(curve_restrictions(inputs.trainset, inputs.corridor)) and first
    assert curve_speeds(inputs.trainset, inputs.corridor) is first
    other = case_inputs(context, {"trainset.tilt_permitted_unbalance": "6 in"})
    faster = curve_speeds(other.trainset, inputs.corridor)
    assert faster is not first and faster == tuple(curve_restrictions(other.trainset, inputs.corridor))
    assert len(case_module._curve_speeds) <= case_module.CURVE_SPEEDS_KEPT


def test_on_a_pool_the_parent_runs_no_case(write_plan, base_dir):
    """The baseline runs on the pool too (its workers have the compiled kernels loaded; the parent has not)."""
    plan = write_plan([{"path": "trainset.operation.max_acceleration", "values": ["0.5 mph/s", "1 mph/s"]}],
                      outputs=["summary.run_time_s", "process.pid"])
    with PoolExecutor(2) as pool:
        result = run_sweep(plan, base_dir / "r.csv", executor=pool, case_function=pid_run)
    pids = [r[result.columns.index("process.pid")] for r in result.rows]
    assert result.computed == 3 and result.failed == 0 and result.rows[0][1] is True
    assert os.getpid() not in pids and None not in pids


def test_the_other_chunks_run_beside_the_baseline_and_are_journaled_after_it(write_plan, base_dir):
    """No worker waits for the baseline case: the other chunks start beside it, and its record, checked first
    (a failing baseline stops the sweep), is still the journal's first."""
    import json

    (base_dir / "marked.yaml").write_text(yaml.safe_dump({**CORRIDOR, "name": str(base_dir / "started")}))
    plan = write_plan([{"path": "trainset.operation.max_acceleration", "values": ["0.5 mph/s", "1 mph/s"]}],
                      outputs=["summary.run_time_s", "process.started", "process.ended"])
    doc = yaml.safe_load(plan.read_text())
    doc["base"]["corridor"] = "marked.yaml"
    plan.write_text(yaml.safe_dump(doc))
    with PoolExecutor(2) as pool:
        result = run_sweep(plan, base_dir / "r.csv", executor=pool, case_function=late_baseline_run, chunk_size=1)
    assert result.computed == 3 and result.failed == 0 and result.rows[0][1] is True
    started, ended = (result.columns.index(f"process.{k}") for k in ("started", "ended"))
    baseline_end = result.rows[0][ended]
    assert min(r[started] for r in result.rows[1:]) < baseline_end  # a case started while the baseline ran
    assert baseline_end < result.rows[0][started] + 10.0
    records = [e for e in map(json.loads, result.journal.read_text().splitlines()[1:]) if e["type"] == "case"]
    assert [r["id"] for r in records][0] == result.rows[0][0]


def test_the_baseline_runs_once_on_a_pool_and_its_trip_reaches_the_other_worker(write_plan, base_dir):
    """Every case's cost compares with the baseline's trip: the worker that runs the baseline case shares it, and
    the other worker, busy with its own cases' runs meanwhile, takes it rather than running the baseline again.
    The costs are those of the sweep in-process."""
    counted = base_dir / "baseline-runs"
    service = {"trains_per_day": 10, "annual_patronage": 1e6, "average_trip_length": "20 mi"}
    (base_dir / "counted.yaml").write_text(yaml.safe_dump({**CORRIDOR, "name": str(counted), "service": service}))
    plan = write_plan([{"path": "trainset.operation.max_acceleration",
                        "values": ["0.5 mph/s", "0.7 mph/s", "1 mph/s"]}],
                      outputs=["cost.fleet.units_per_train", "cost.patronage.baseline_time_s", "process.pid"])
    doc = yaml.safe_load(plan.read_text())
    doc["base"]["corridor"] = "counted.yaml"
    plan.write_text(yaml.safe_dump(doc))
    with PoolExecutor(2) as pool:  # chunks of one: the baseline and one case on each worker, two cases on the other
        result = run_sweep(plan, base_dir / "pool.csv", executor=pool, case_function=counted_base_run, chunk_size=1)
    pids = [r[result.columns.index("process.pid")] for r in result.rows]
    assert result.computed == 4 and result.failed == 0 and len(set(pids)) == 2
    assert len(counted.read_text().splitlines()) == 1
    counted.unlink()
    alone = run_sweep(plan, base_dir / "alone.csv", executor=InProcessExecutor(), case_function=counted_base_run)
    assert [r[2:4] for r in alone.rows] == [r[2:4] for r in result.rows]
    assert len(counted.read_text().splitlines()) == 1


def test_long_overrides_and_a_busy_worker_do_not_stall_the_pool(write_plan, base_dir):
    """A worker busy with a slow chunk does not read its pipe while the other shares a baseline trip per corridor
    (each override 2,000 characters long): forwarding them had filled that pipe, the parent waited on it and the
    worker on the parent, for ever. Forwards are small and only sent where they cannot block."""
    import signal

    from tests.sweep.fakes import slow_s_run

    chunk = 64
    names = [("S" if chunk <= i < 2 * chunk else "F") + f"{i:05d}" + "x" * 2000 for i in range(4 * chunk)]
    service = {"trains_per_day": 10, "annual_patronage": 1e6, "average_trip_length": "20 mi"}
    (base_dir / "line.yaml").write_text(yaml.safe_dump({**CORRIDOR, "service": service}))
    plan = write_plan([{"path": "corridor.name", "values": names}],
                      outputs=["summary.run_time_s", "cost.patronage.baseline_time_s"])

    def stalled(*_):
        raise TimeoutError("the sweep stalled")

    previous = signal.signal(signal.SIGALRM, stalled)
    signal.alarm(60)
    try:
        with PoolExecutor(2) as pool:
            result = run_sweep(plan, base_dir / "r.csv", executor=pool, case_function=slow_s_run, chunk_size=chunk)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert result.computed == 4 * chunk + 1 and result.failed == 0


def test_workers_share_through_the_parent_for_one_sweep_only():
    """What a worker shares reaches the other worker, which finds it without asking; another key, a later sweep
    on the pool, or a process outside a pool finds nothing, and a sweep abandoned midway leaves the pool
    working."""
    from ipeep.sweep.sharing import shared

    with PoolExecutor(2) as pool:  # the first worker gets the first two chunks, the second the third
        chunks = [[{"share": "k", "value": 3}], [{"n": 1}], [{"sleep": 0.3, "ask": "k"}, {"ask": "other"}]]
        got = {(r.get("n"), r.get("ask")): (r["got"], r["pid"]) for c in pool.map_unordered(chunk_share, None, chunks)
               for r in c}
        assert got[None, "k"][0] == 3 and got[None, "other"][0] is None
        assert got[None, "k"][1] != got[1, None][1]  # asked on the other worker
        later = [[{"n": 1}], [{"n": 2}], [{"sleep": 0.3, "ask": "k"}]]
        assert [r["got"] for c in pool.map_unordered(chunk_share, None, later) for r in c] == [None] * 3
        first = pool.map_unordered(chunk_share, None, [[{"sleep": 0.05, "share": "j", "value": 1}]
                                                       for _ in range(6)])
        next(first)
        first.close()  # shares and chunks still in flight, whose values the next sweep does not see
        again = [[{"sleep": 0.3, "ask": "j"}] for _ in range(4)]
        assert [r["got"] for c in pool.map_unordered(chunk_share, None, again) for r in c] == [None] * 4
    assert shared("k") is None


def test_where_a_pipe_s_room_cannot_be_told_nothing_is_forwarded_and_closing_stops_at_once(monkeypatch):
    """Windows pipes are not ``select``-able: a shared value then reaches no other worker (each computes its own),
    and closing sends the stop as it always did rather than waiting for room it cannot see."""
    import time

    from ipeep.sweep import executors

    def no_select(*args):
        raise OSError("not a socket")

    pool = PoolExecutor(2)
    monkeypatch.setattr(executors.select, "select", no_select)
    chunks = [[{"share": "k", "value": 3}], [{"n": 1}], [{"sleep": 0.3, "ask": "k"}]]
    assert [r["got"] for c in pool.map_unordered(chunk_share, None, chunks) for r in c] == [None] * 3
    processes = [w.process for w in pool._pool]
    t0 = time.monotonic()
    pool.close(timeout_s=30.0)
    assert time.monotonic() - t0 < 10.0 and not any(p.is_alive() for p in processes)


def test_a_shared_value_for_a_worker_that_has_gone_does_not_break_the_pool():
    """A forward to a worker that owes nothing and has died (killed while idle) is skipped: the sweep, which
    does not need that worker, goes on."""
    import signal

    with PoolExecutor(3) as pool:
        assert len(list(pool.map_unordered(chunk_share, None, [[{"n": 1}]]))) == 1  # starts the three workers
        idle = pool._pool[2].process
        os.kill(idle.pid, signal.SIGKILL)
        idle.join(10)
        got = [r for c in pool.map_unordered(chunk_share, None, [[{"share": "k", "value": 1}]]) for r in c]
        assert len(got) == 1 and got[0]["pid"] != idle.pid


def test_workers_get_the_study_trainsets_only_when_an_axis_chooses_the_trainset(tmp_path):
    from ipeep.sweep.cases import case_context

    mass = plan_file(tmp_path, [{"path": "trainset.tilt_permitted_unbalance", "values": ["3 in"]}],
                     ["summary.run_time_s"])
    context = build_context(load_plan(mass), mass)
    shipped = case_context(context, load_plan(mass))
    assert set(context.study_trainsets) == {"Metroliner (upgraded, 6 cars)", "TGV-PSE", "APT-P", "ET 403"}
    assert shipped.study_trainsets == {} and shipped.trainset is context.trainset
    assert len(pickle.dumps(shipped)) < len(pickle.dumps(context)) / 2
    choice = plan_file(tmp_path, [{"path": "trainset", "values": ["APT-P"]}], ["summary.run_time_s"])
    context = build_context(load_plan(choice), choice)
    assert case_context(context, load_plan(choice)) is context
    with PoolExecutor(1) as pool:
        result = run_sweep(choice, tmp_path / "apt.csv", executor=pool, case_function=fake_run)
    assert result.failed == 0 and result.rows[1][2] == "APT-P"
    assert result.rows[1][3] == fake_run(case_inputs(context, {"trainset": "APT-P"}))["summary"]["run_time_s"]


def test_the_fingerprint_is_the_hash_of_the_whole_base_as_before(tmp_path):
    """Put together from each model's kept JSON, the fingerprint is still the hash of the canonical JSON of every
    part (so journals written before keep their fingerprint), and it follows a changed file."""
    import hashlib
    import json

    from ipeep.io.loader import dump

    for folder in ("studies", "corridors", "trainsets"):
        shutil.copytree(bundled("studies/nec.yaml").parents[1] / folder, tmp_path / folder)
    plan = plan_file(tmp_path, [{"path": "trainset.tilt_permitted_unbalance", "values": ["3 in"]}],
                     ["summary.run_time_s", "cost.life_cycle_cost.npv_usd"])
    plan.write_text(plan.read_text().replace(str(bundled("studies/nec.yaml")), "studies/nec.yaml"))

    def whole(context) -> str:
        fn = context.case_function
        parts = {"trainset": dump(context.trainset), "corridor": dump(context.corridor),
                 "economics": dump(context.economics), "options": dump(context.options),
                 "outputs": list(context.outputs), "case_function": f"{fn.__module__}.{fn.__qualname__}",
                 "study_trainsets": {k: dump(v) for k, v in sorted(context.study_trainsets.items())}}
        text = json.dumps(parts, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]

    context = build_context(load_plan(plan), plan)
    assert context.fingerprint() == whole(context) == build_context(load_plan(plan), plan).fingerprint()
    et403 = tmp_path / "trainsets" / "et403.yaml"
    et403.write_text(et403.read_text().replace("name: ET 403", "name: ET 404"))
    changed = build_context(load_plan(plan), plan)
    assert changed.fingerprint() == whole(changed) != context.fingerprint()


def test_the_pool_answers_every_chunk_once_and_drops_the_answers_of_an_abandoned_sweep():
    """Chunks come back, each once, from both workers; a sweep whose caller stops reading leaves answers in
    flight, which the next sweep on the pool drops rather than takes for its own."""
    with PoolExecutor(2) as pool:
        first = pool.map_unordered(chunk_echo, "a", [[{"n": i, "sleep": 0.05}] for i in range(6)])
        next(first)
        first.close()  # four chunks are still in flight
        chunks = [[{"n": i}, {"n": i + 100}] for i in range(9)]
        got = [r for records in pool.map_unordered(chunk_echo, "b", chunks) for r in records]
        assert sorted(r["n"] for r in got) == sorted(x["n"] for c in chunks for x in c)
        assert {r["context"] for r in got} == {"b"} and len({r["pid"] for r in got}) == 2


def test_an_error_in_a_chunk_reaches_the_caller_and_the_pool_goes_on():
    from ipeep.errors import InputError

    with PoolExecutor(1) as pool:
        with pytest.raises(InputError, match="refused 7"):
            list(pool.map_unordered(chunk_echo, None, [[{"n": 1}], [{"raise": 7}]]))
        assert [r["n"] for c in pool.map_unordered(chunk_echo, None, [[{"n": 2}]]) for r in c] == [2]


def test_a_worker_that_dies_breaks_the_pool_with_a_clear_error():
    from ipeep.sweep.executors import PoolError

    with PoolExecutor(2) as pool:
        with pytest.raises(PoolError, match="stopped unexpectedly .*exit code 3.*journaled so far are kept"):
            list(pool.map_unordered(chunk_echo, None, [[{"n": 1}], [{"exit": True}], [{"n": 2}]]))
        with pytest.raises(PoolError, match="stopped unexpectedly"):
            list(pool.map_unordered(chunk_echo, None, [[{"n": 3}]]))


def test_closing_the_pool_stops_workers_that_still_hold_chunks():
    pool = PoolExecutor(2)
    results = pool.map_unordered(chunk_echo, None, [[{"n": i, "sleep": 0.2}] for i in range(4)])
    next(results)
    processes = [w.process for w in pool._pool]
    pool.close(timeout_s=5.0)
    assert processes and not any(p.is_alive() for p in processes)


def test_an_unpicklable_result_is_reported_and_nothing_starts_for_no_chunks():
    from ipeep.sweep.executors import PoolError

    with PoolExecutor(1) as pool:
        assert list(pool.map_unordered(chunk_echo, None, [])) == [] and pool._pool == []
        with pytest.raises(PoolError, match="could not be sent back"):
            list(pool.map_unordered(chunk_echo, None, [[{"n": 1, "unpicklable": True}]]))
        assert [r["n"] for c in pool.map_unordered(chunk_echo, None, [[{"n": 2}]]) for r in c] == [2]
