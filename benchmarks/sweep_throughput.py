"""Sweep throughput on the bundled NEC plan: runs per CPU-second of the sweep's own processes (issue 17, items 4, 7).

The bundled plan ``nec-mass`` (Metroliner empty mass x permitted unbalance against the NEC study, with the cost
outputs: 10 cases) and a denser plan over the same two axes and outputs (``--values`` per axis, 12 x 12 + 1 = 145
cases by default) run on the local process pool with 1 and with 2 workers. The CPU time counted is the sweep's
own: the parent's (``time.process_time``) plus every pool worker's (time on a CPU from ``/proc``). Each figure is
the best of ``--repeat`` sweeps on a warm pool (started, and its workers through their first chunk, by a
two-case sweep first); the bundled plan is also timed once on a fresh pool, start-up included.

Printed for each: cases, wall time, CPU of the parent and of the workers, runs per CPU-second, and how busy the
pool kept its workers while it had cases (from the first chunk sent to the last result): ``on CPU`` is the
workers' CPU time over (that wall time x workers), which other work on a shared machine holds down;
``runnable`` adds the time the workers were ready to run but waited for a core (``/proc/PID/schedstat``), i.e.
how much of the time the pool gave them work, whatever the machine's load; ``balance`` is the workers' mean CPU
over the busiest worker's (1 when the work is shared evenly). The parent's fixed part (loading the study,
validating the plan, the journal) is printed beside its per-case part.

The validated input files, the models pool workers unpickle and what they work out from them (a route's grids,
curve speeds) are kept by content from one sweep to the next (:mod:`ipeep.io.kept`, :class:`ipeep.sweep.cases.Packed`),
so a warm pool sweeping an unchanged plan again reads and validates nothing anew; every case is still run. The
bundled plan is also timed on a copy of its study's files with a comment appended to each before every sweep,
so that nothing kept by content is used again (``its files changed each time``).

Targets: at least 200 runs per CPU-second on the NEC plan's cases, and both cores busy (runnable and balanced,
>= 90 %) on the small bundled plan. One sweep of the small plan lasts about 12 ms, so its own busy figure is as much
the scheduler's jitter as the pool's (single sweeps measure 83-98 % runnable, and now and then one is stalled by
other work on the machine): the busy target is judged on the median of ``--busy-sweeps`` sweeps of it on the warm
pool of 2, with their least and greatest printed beside it. The same plans in-process on one core (compiled kernels
loaded first) are the reference. The load average is printed: other work on the machine inflates wall times (CPU
seconds much less so).

Run: ``python benchmarks/sweep_throughput.py [--values N] [--repeat N] [--busy-sweeps N]``
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

from ipeep.data import path as bundled
from ipeep.sweep.executors import Executor, InProcessExecutor, PoolExecutor
from ipeep.sweep.runner import run_sweep
from ipeep.tpc import jit

sys.path.insert(0, str(Path(__file__).parent))
from machine import state  # noqa: E402

TARGET_RUNS_PER_CPU_S = 200.0
TARGET_BUSY = 0.9


def dense_plan(folder: Path, values: int, name: str = "dense.yaml") -> Path:
    """The bundled NEC plan's axes and outputs with ``values`` values per axis over the same spans."""
    doc = yaml.safe_load(bundled("sweeps/nec-mass.yaml").read_text())
    doc["base"] = {"study": str(bundled("studies/nec.yaml"))}
    doc["name"] = f"{doc['name']} ({values} x {values})"
    doc["axes"] = [
        {"path": "trainset.vehicle_types.metroliner.empty_mass",
         "range": {"start": "83.25 short_ton", "stop": "101.75 short_ton", "num": values}},
        {"path": "trainset.tilt_permitted_unbalance", "range": {"start": "3 in", "stop": "6 in", "num": values}},
    ]
    target = folder / name
    target.write_text(yaml.safe_dump(doc, sort_keys=False))
    return target


def bundled_plan(folder: Path) -> Path:
    """The bundled plan, with its study given by absolute path (the copy lives in a temporary folder)."""
    doc = yaml.safe_load(bundled("sweeps/nec-mass.yaml").read_text())
    doc["base"] = {"study": str(bundled("studies/nec.yaml"))}
    target = folder / "nec-mass.yaml"
    target.write_text(yaml.safe_dump(doc, sort_keys=False))
    return target


def changed_plan(folder: Path) -> tuple[Path, list[Path]]:
    """The bundled plan on a copy of its study's files, and those files (the study, its corridor and trainsets):
    :func:`edit` changes them before each sweep, so nothing kept by content (the validated files, the models the
    workers unpickled, the routes and curve speeds worked out from them) is used again."""
    data = bundled("studies/nec.yaml").parents[1]
    study = yaml.safe_load(bundled("studies/nec.yaml").read_text())
    names = ["studies/nec.yaml", study["corridor"][3:], study["baseline"][3:], *(c[3:] for c in study["candidates"])]
    files = []
    for name in names:
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        files.append(folder / name)
        files[-1].write_bytes((data / name).read_bytes())
    doc = yaml.safe_load(bundled("sweeps/nec-mass.yaml").read_text())
    doc["base"] = {"study": str(files[0])}
    target = folder / "nec-mass-changed.yaml"
    target.write_text(yaml.safe_dump(doc, sort_keys=False))
    return target, files


def edit(files: list[Path], mark: str) -> None:
    """Append a comment naming ``mark`` to each file: the same models, other bytes."""
    for file in files:
        with open(file, "a") as fh:
            fh.write(f"\n# {mark}\n")


def _waits(pids: list[int]) -> dict[int, float]:
    """Time [s] each process was runnable but waiting for a CPU so far (``/proc/PID/task/*/schedstat``)."""
    out = {}
    for pid in pids:
        try:
            out[pid] = sum(int(t.read_text().split()[1]) for t in Path(f"/proc/{pid}/task").glob("*/schedstat")) \
                * 1e-9
        except (OSError, ValueError, IndexError):
            out[pid] = 0.0
    return out


class TimedPool(PoolExecutor):
    """A pool that records when it had chunks in flight (from the first chunk sent to the last result received,
    not the parent's work before and after), and its workers' CPU and wait times then."""

    def __init__(self, workers: int):
        super().__init__(workers)
        self.span: list[float] = []

    def _send(self, worker: Any, message: tuple[Any, ...]) -> None:
        if not self.span:
            self.span.append(time.perf_counter())
        super()._send(worker, message)

    def _receive(self, worker: Any) -> tuple[int, bool, Any] | None:
        answer = super()._receive(worker)
        if answer is not None:  # (not a worker's message to the others)
            self.span[1:] = [time.perf_counter()]
        return answer


def measured(plan: Path, output: Path, executor: Executor) -> dict[str, Any]:
    """Wall and CPU time of one sweep: the parent's, the workers' (each) and their waits while the pool had work."""
    pool = executor if isinstance(executor, TimedPool) else None
    if pool is not None:
        pool.span.clear()
        cpu0, wait0 = pool.worker_cpu_times() or {}, _waits(list(pool.worker_cpu_times() or {}))
    wall0, parent0 = time.perf_counter(), time.process_time()
    result = run_sweep(plan, output, executor=executor, restart=True)
    wall, parent = time.perf_counter() - wall0, time.process_time() - parent0
    out: dict[str, Any] = {"cases": result.computed, "failed": result.failed, "wall_s": wall, "parent_s": parent,
                           "workers": 1, "worker_s": 0.0, "busy": None, "runnable": None, "balance": None}
    if pool is not None:
        cpu1 = pool.worker_cpu_times() or {}
        wait1 = _waits(list(cpu1))
        each = {pid: cpu1[pid] - cpu0.get(pid, 0.0) for pid in cpu1}
        waited = sum(wait1[pid] - wait0.get(pid, 0.0) for pid in cpu1)
        span = pool.span[-1] - pool.span[0]
        work = sum(each.values())
        out.update(workers=pool.workers, worker_s=work, busy=work / (span * pool.workers),
                   runnable=min(1.0, (work + waited) / (span * pool.workers)),
                   balance=work / (pool.workers * max(each.values())) if each and max(each.values()) > 0 else 0.0)
    out["cpu_s"] = out["parent_s"] + out["worker_s"]
    return out


def best(plan: Path, folder: Path, executor: Executor, repeat: int, tag: str,
         before: Any = None) -> dict[str, Any]:
    """The sweep with the least CPU time of ``repeat`` (``before(i)`` called before the i-th, if given)."""
    runs = []
    for i in range(repeat):
        if before is not None:
            before(i)
        runs.append(measured(plan, folder / f"{tag}-{i}.csv", executor))
    return min(runs, key=lambda m: m["cpu_s"])


def spread(runs: list[dict[str, Any]]) -> dict[str, tuple[float, float, float]]:
    """Least, median and greatest of each sweep's busy figures (``busy``, ``runnable``, ``balance``)."""
    out = {}
    for name in ("busy", "runnable", "balance"):
        values = sorted(m[name] for m in runs)
        out[name] = (values[0], values[len(values) // 2], values[-1])
    return out


def report(label: str, m: dict[str, Any]) -> None:
    pool = "" if m["busy"] is None else (f"  on CPU {100 * m['busy']:3.0f} %  runnable {100 * m['runnable']:3.0f} %"
                                         f"  balance {100 * m['balance']:3.0f} %")
    print(f"  {label:38s} {m['cases']:4.0f} cases ({m['failed']:.0f} failed)  wall {m['wall_s']:6.2f} s  CPU "
          f"{m['cpu_s']:6.3f} s (parent {m['parent_s']:5.3f}, workers {m['worker_s']:6.3f})  "
          f"{m['cases'] / m['cpu_s']:6.1f} runs/CPU-s{pool}")


def fork_server_cpu() -> float | None:
    """CPU time [s] the pool's fork server has used (its imports and preloads), None where it is not known."""
    from multiprocessing import forkserver

    from ipeep.sweep.executors import _cpu_seconds

    pid = getattr(getattr(forkserver, "_forkserver", None), "_forkserver_pid", None)
    return None if pid is None else _cpu_seconds(pid)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--values", type=int, default=12, help="values per axis of the dense plan")
    parser.add_argument("--repeat", type=int, default=3, help="sweeps timed per figure (the best is kept)")
    parser.add_argument("--busy-sweeps", type=int, default=20,
                        help="sweeps of the small plan whose median is the busy figure (pool of 2, warm)")
    args = parser.parse_args()
    print(state())
    figures: dict[tuple[str, int], dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        small, dense, warm = bundled_plan(folder), dense_plan(folder, args.values), dense_plan(folder, 1, "warm.yaml")
        changed, files = changed_plan(folder)
        plans = (("bundled nec-mass", small), (f"dense {args.values} x {args.values}", dense))
        jit.compile_now()
        print("in-process (1 core, compiled kernels, reference)")
        for label, plan in plans:
            measured(warm, folder / "warm.csv", InProcessExecutor())
            report(label, best(plan, folder, InProcessExecutor(), args.repeat, "in"))
        for workers in (1, 2):
            print(f"process pool of {workers}, warm")
            with TimedPool(workers) as pool:
                measured(warm, folder / "warm.csv", pool)
                for label, plan in plans:
                    figures[label, workers] = m = best(plan, folder, pool, args.repeat, f"w{workers}")
                    report(label, m)
                figures["changed", workers] = m = best(changed, folder, pool, args.repeat, f"c{workers}",
                                                       lambda i, w=workers: edit(files, f"pool of {w}, sweep {i}"))
                report("bundled, its files changed each time", m)
                if workers == 2:
                    busy = spread([measured(small, folder / f"busy-{i}.csv", pool) for i in range(args.busy_sweeps)])
        print("process pool of 2, fresh (start-up included: the fork server's imports, kernels and units are not "
              "counted, the workers' first chunk is)")
        with TimedPool(2) as pool:
            report("bundled nec-mass", measured(small, folder / "fresh.csv", pool))
        server = fork_server_cpu()
        if server is not None:
            print(f"  the fork server's own start-up, paid once per process before its first pool: {server:.2f} "
                  "CPU-s (importing ipeep, pint and numba, the unit registry, loading the compiled kernels)")
        fixed = measured(small, folder / "fixed.csv", InProcessExecutor())
    per_case = figures[plans[1][0], 2]
    parent_fixed = fixed["cpu_s"] - fixed["cases"] * (per_case["cpu_s"] / per_case["cases"])
    print(f"parent's fixed part on the bundled plan (in-process CPU minus its cases at the dense plan's rate): "
          f"{1000 * parent_fixed:.0f} ms; CPU per case on the pool of 2 (dense): "
          f"{1000 * per_case['cpu_s'] / per_case['cases']:.2f} ms")
    for label, _ in plans:
        rates = {w: figures[label, w]["cases"] / figures[label, w]["cpu_s"] for w in (1, 2)}
        print(f"{label}: {rates[1]:.1f} runs/CPU-s with 1 worker, {rates[2]:.1f} with 2 "
              f"(wall {figures[label, 1]['wall_s']:.2f} s -> {figures[label, 2]['wall_s']:.2f} s)")
    changed2 = figures["changed", 2]
    print(f"bundled nec-mass with its study's files changed before each sweep (nothing kept by content is used "
          f"again), pool of 2: {changed2['cases'] / changed2['cpu_s']:.1f} runs/CPU-s (parent "
          f"{1000 * changed2['parent_s']:.0f} ms, workers {1000 * changed2['worker_s']:.0f} ms)")
    for label, _ in plans:
        rate = figures[label, 2]["cases"] / figures[label, 2]["cpu_s"]
        print(f"target {TARGET_RUNS_PER_CPU_S:.0f} runs per CPU-second ({label}, pool of 2, warm): {rate:.1f} "
              f"({'meets' if rate >= TARGET_RUNS_PER_CPU_S else 'MISSES'})")
    ok = busy["runnable"][1] >= TARGET_BUSY and busy["balance"][1] >= TARGET_BUSY
    shown = {k: " / ".join(f"{100 * v:.0f}" for v in busy[k]) for k in busy}
    print(f"target both cores busy on the small plan (median of {args.busy_sweeps} sweeps, runnable and balance >= "
          f"{100 * TARGET_BUSY:.0f} %): runnable {100 * busy['runnable'][1]:.0f} %, balance "
          f"{100 * busy['balance'][1]:.0f} %, on CPU {100 * busy['busy'][1]:.0f} % ({'meets' if ok else 'MISSES'}); "
          f"least / median / greatest: runnable {shown['runnable']} %, balance {shown['balance']} %, on CPU "
          f"{shown['busy']} %")
    print(state())


if __name__ == "__main__":
    main()
