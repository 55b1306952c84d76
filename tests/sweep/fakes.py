"""A deterministic stand-in for the performance calculator, for store and executor tests.

It is a closed-form function of the case inputs (so every executor must reproduce it bit for bit) and
raises like the real model does on an impossible case. End-to-end tests use the real ``simulate``.
"""

from __future__ import annotations

import os
import time

from ipeep.errors import InputError
from ipeep.sweep.cases import CaseInputs
from ipeep.units import MILE_M

CALLS_ENV = "IPEEP_SWEEP_TEST_CALLS"
DELAY_ENV = "IPEEP_SWEEP_TEST_DELAY"


def fake_run(inputs: CaseInputs) -> dict:
    """Run time of accelerate-cruise-brake over the corridor and the work against grade-free resistance."""
    t, c = inputs.trainset, inputs.corridor
    calls = os.environ.get(CALLS_ENV)
    if calls:  # one line per computed case, so a test can count what a rerun recomputed
        with open(calls, "a") as fh:
            fh.write(f"{os.getpid()}\n")
    time.sleep(float(os.environ.get(DELAY_ENV, "0")))  # lets a test kill a sweep midway
    length = c.stations[-1].position
    accel = t.operation.max_acceleration or 0.5
    if accel > 2.0:
        raise InputError("acceleration beyond adhesion", field="operation.max_acceleration")
    v = min(t.max_speed, c.max_speed)
    run_time = length / v + v / (2 * accel) + v / (2 * t.braking.service_deceleration)
    mass = t.mass_kg(inputs.options.load_factor)
    energy_kwh = (0.002 * mass * 9.80665 * length + 0.5 * mass * v**2) / 3.6e6
    return {"summary": {"run_time_s": run_time},
            "energy_kwh": {"net_input": energy_kwh},
            "intensity": {"wh_per_seat_mile": 1000 * energy_kwh / (t.seats * length / MILE_M)},
            "economics": {"discount_rate": inputs.economics.discount_rate}}


def worker_state(context: object, chunk: list) -> list[dict]:
    """A chunk function reporting, from the process that runs it, which first-use costs were paid before it."""
    import gc
    import sys

    from ipeep.tpc import jit
    from ipeep.units import _unit_scale, registry

    return [{"pid": os.getpid(), "registry_built": registry.cache_info().currsize == 1,
             "unit_scales": _unit_scale.cache_info().currsize, "kernels": jit.status(),
             "curve_table_loaded": "ipeep.curves.table" in sys.modules, "frozen_objects": gc.get_freeze_count(),
             "context": context, "chunk": chunk}]


def pid_run(inputs: CaseInputs) -> dict:
    """:func:`fake_run` with the id of the process that ran it among the results (output ``process.pid``)."""
    return {**fake_run(inputs), "process": {"pid": os.getpid()}}


def late_baseline_run(inputs: CaseInputs) -> dict:
    """:func:`pid_run` with its start and end (``process.started``, ``process.ended``, epoch seconds). Every case
    but the base train's (no ``max_acceleration`` of its own) creates the file the corridor is named after as it
    starts; the base train's waits for that file (at most 10 s) before it ends."""
    started = time.time()
    marker = inputs.corridor.name
    if inputs.trainset.operation.max_acceleration is None:
        while not os.path.exists(marker) and time.time() < started + 10.0:
            time.sleep(0.01)
    else:
        open(marker, "a").close()
    out = pid_run(inputs)
    out["process"].update(started=started, ended=time.time())
    return out


def stamped_run(inputs: CaseInputs) -> dict:
    """:func:`fake_run` with a stamp new to each call (output ``process.stamp``: the process id and a clock
    reading in nanoseconds), so a test sees which results were computed afresh."""
    return {**fake_run(inputs), "process": {"stamp": f"{os.getpid()}:{time.perf_counter_ns()}"}}


def chunk_echo(context: object, chunk: list) -> list:
    """A chunk function: each item with the worker's process id, after ``item["sleep"]`` seconds; an item with
    ``"raise"`` raises an InputError naming it, one with ``"exit"`` ends the worker process at once, one with
    ``"unpicklable"`` answers with a function (which cannot be sent back)."""
    out = []
    for item in chunk:
        time.sleep(item.get("sleep", 0.0))
        if "raise" in item:
            raise InputError(f"refused {item['raise']}", field="case")
        if "exit" in item:
            os._exit(3)
        if "unpicklable" in item:
            out.append({"call": lambda: None})
            continue
        out.append({**item, "pid": os.getpid(), "context": context})
    return out


def counted_base_run(inputs: CaseInputs) -> dict:
    """:func:`pid_run` that adds a line to the file the corridor is named after each time it runs the base train
    (no ``max_acceleration`` of its own), and takes 0.2 s over any other train."""
    if inputs.trainset.operation.max_acceleration is None:
        with open(inputs.corridor.name, "a") as fh:
            fh.write(f"{os.getpid()}\n")
    else:
        time.sleep(0.2)
    return pid_run(inputs)


def chunk_share(context: object, chunk: list) -> list:
    """A chunk function: for each item, after ``item["sleep"]`` seconds, share ``item["value"]`` under
    ``item["share"]`` and answer what is shared under ``item["ask"]`` (``got``), with the worker's process id."""
    from ipeep.sweep.sharing import share, shared

    out = []
    for item in chunk:
        time.sleep(item.get("sleep", 0.0))
        if "share" in item:
            share(item["share"], item["value"])
        out.append({**item, "got": shared(item["ask"]) if "ask" in item else None, "pid": os.getpid()})
    return out


def slow_s_run(inputs: CaseInputs) -> dict:
    """:func:`fake_run`, 20 ms slower on a corridor whose name starts with "S"."""
    if inputs.corridor.name.startswith("S"):
        time.sleep(0.02)
    return fake_run(inputs)
