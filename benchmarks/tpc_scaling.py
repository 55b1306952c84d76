"""Scaling of the train performance calculator and of sweeps (issue 17, item 7).

1. Run time against route length, 10 to 5,000 miles: a synthetic corridor repeating a 10-mile pattern (two
   speed restrictions, a 1 % grade, a curve with its appendix-B speed, electrified throughout) with a stop every
   50 miles, run by the bundled Metroliner with the compiled kernels (curve restrictions computed beforehand,
   so the figure is the TPC's), each length ``--repeats`` times (the median CPU time is kept). The cost per
   node should stay flat: the run is linear in the route's length.
2. Sweep throughput with 1 and 2 pool workers on the dense NEC plan of ``benchmarks/sweep_throughput.py``
   (warm pool): runs per second of wall time and per CPU-second of the sweep's processes.

Run: ``python benchmarks/tpc_scaling.py [--repeats N] [--values N]``. Wall times on a loaded machine are
inflated; the load average is printed.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from ipeep.curves import curve_restrictions
from ipeep.data import path
from ipeep.io.loader import load, parse
from ipeep.tpc import jit
from ipeep.tpc.run import simulate
from ipeep.units import MILE_M

sys.path.insert(0, str(Path(__file__).parent))
from machine import state  # noqa: E402
from sweep_throughput import TimedPool, best, dense_plan, measured, report  # noqa: E402

LENGTHS_MI = (10, 50, 200, 1000, 5000)
PATTERN_M = 10 * MILE_M
STOP_EVERY_M = 50 * MILE_M
LINEARITY = 1.5
"""Largest ratio between the costs per added node of successive lengths for the run to count as linear."""


def corridor(miles: float):
    length = miles * MILE_M
    limits, grades, curves = [], [], []
    for k in range(int(length // PATTERN_M)):
        x = k * PATTERN_M
        limits.append({"start": f"{x + 2000.0} m", "end": f"{x + 4000.0} m", "speed": "60 mph"})
        limits.append({"start": f"{x + 9000.0} m", "end": f"{x + 10000.0} m", "speed": "80 mph"})
        grades.append({"start": f"{x + 5000.0} m", "end": f"{x + 7000.0} m", "grade": 0.01})
        curves.append({"start": f"{x + 12000.0} m", "end": f"{x + 13000.0} m", "radius": "2000 m",
                       "superelevation": "4 in", "spiral_in": "100 m", "spiral_out": "100 m"})
    stops = [i * STOP_EVERY_M for i in range(int(length // STOP_EVERY_M) + 1) if i * STOP_EVERY_M < length]
    stations = [{"name": f"S{i}", "position": f"{x!r} m"} for i, x in enumerate([*stops, length])]
    return parse({"kind": "corridor", "name": f"synthetic {miles} mi", "max_speed": "110 mph",
                  "stations": stations, "speed_limits": limits, "grades": grades, "curves": curves,
                  "electrification": [{"start": "0 m", "end": f"{length!r} m", "voltage": "11 kV",
                                       "frequency": "25 Hz"}]})


def route_scaling(repeats: int) -> None:
    train = load(path("trainsets/metroliner.yaml"))
    print("1. Run time against route length (Metroliner, compiled kernels, curve restrictions given)")
    rows = []
    for miles in LENGTHS_MI:
        route = corridor(miles)
        limits = curve_restrictions(train, route)
        simulate(train, route, restrictions=limits)
        times = []
        for _ in range(repeats):  # the same count at every length: medians of three long runs made the ratio swing
            t0 = time.process_time()  # CPU time: a shared machine inflates wall time more
            run = simulate(train, route, restrictions=limits)
            times.append(time.process_time() - t0)
        ms = statistics.median(times) * 1e3
        nodes = run.summary["nodes"]
        rows.append((miles, ms, nodes))
        print(f"   {miles:5d} mi: {ms:9.2f} ms median  {nodes:8d} nodes  {ms * 1e6 / nodes:7.1f} ns/node  "
              f"{ms / miles * 1e3:7.1f} us/mile  (run time {run.summary['run_time_s'] / 3600:6.2f} h)")
    # linear: t = fixed + per_node x nodes, so the cost of the nodes added from one length to the next is flat
    marginal = [(b[1] - a[1]) / (b[2] - a[2]) for a, b in zip(rows[1:-1], rows[2:], strict=True)]
    spread = max(marginal) / min(marginal)
    print("   cost per added node, 50 -> 200 -> 1,000 -> 5,000 mi: "
          + ", ".join(f"{1e6 * m:.0f} ns" for m in marginal)
          + f" (varies by x{spread:.2f}: {'linear' if spread <= LINEARITY else 'NOT linear'}, target within "
            f"x{LINEARITY})")


def sweep_scaling(values: int) -> None:
    print(f"2. Sweep throughput with 1 and 2 workers (dense NEC plan, {values} x {values} + 1 cases, warm pool)")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        plan, warm = dense_plan(folder, values), dense_plan(folder, 1, "warm.yaml")
        rates = {}
        for workers in (1, 2):
            with TimedPool(workers) as pool:
                measured(warm, folder / "warm.csv", pool)  # the workers' first chunk, not counted
                steady = best(plan, folder, pool, 3, f"w{workers}")
            report(f"{workers} worker{'s' if workers > 1 else ''}", steady)
            rates[workers] = steady["cases"] / steady["wall_s"]
        print(f"   speed-up from 1 to 2 workers: x{rates[2] / rates[1]:.2f} (wall time; the ideal on 2 idle cores "
              f"is x2)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--values", type=int, default=10)
    args = parser.parse_args()
    print(state())
    os.environ["IPEEP_JIT"] = "eager"
    jit.compile_now()
    route_scaling(args.repeats)
    sweep_scaling(args.values)
    print(state())


if __name__ == "__main__":
    main()
