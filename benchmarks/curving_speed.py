"""Speed of the steady-state curving model (issue 17, target 5): one truck solution <= 0.2 ms, the 50 x 50
safety map <= 0.2 s.

Run as ``python benchmarks/curving_speed.py [--repeat N]``. The first line is the single-point figure against the
target: the CPU time of one ``solve_truck`` call (model built, the public entry point), best of N, beside
``uptime``. The vehicle is the Amfleet-like test coach of
tests/curving/conftest.py (estimates); the map spans 0.5-10 deg of curve and 0-12 in of unbalance at 4 in
superelevation, both trucks solved at every point with the 15-psf wind; the five-curve assessment is the batch the
review (and each uncertainty draw) runs per vehicle. Every figure is the best of
``--repeat`` runs, wall and CPU time, printed with the machine's load average: on a shared machine compare the
CPU time with the target.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "curving"))

from conftest import AMFLEET_LIKE  # noqa: E402

from ipeep.curving import assess_curves, curving_params_from_model, safety_map, solve_truck  # noqa: E402
from ipeep.curving.truck import TruckModel  # noqa: E402
from ipeep.io.loader import parse  # noqa: E402
from ipeep.units import INCH_M, MPH_M_PER_S, degree_of_curve_to_radius  # noqa: E402

TARGET_SOLUTION_S = 0.2e-3
TARGET_MAP_S = 0.2


def best_of(fn, repeat: int, inner: int = 1) -> tuple[float, float]:
    """Best wall-clock and CPU time per call [s] over ``repeat`` rounds of ``inner`` calls."""
    walls, cpus = [], []
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        for _ in range(inner):
            fn()
        walls.append((time.perf_counter() - w0) / inner)
        cpus.append((time.process_time() - c0) / inner)
    return min(walls), min(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    uptime = subprocess.run(["uptime"], capture_output=True, text=True, check=False).stdout.strip()
    print(f"uptime: {uptime} ({os.cpu_count()} cores; wall-clock figures scale with the load, compare CPU time)")
    vehicle = parse(AMFLEET_LIKE)
    params = curving_params_from_model(vehicle)
    cases = [(degree_of_curve_to_radius(math.radians(2.0)), 4 * INCH_M, 80 * MPH_M_PER_S),
             (degree_of_curve_to_radius(math.radians(8.0)), 4 * INCH_M, 60 * MPH_M_PER_S)]
    single = [best_of(lambda r=r, e=e, v=v: solve_truck(params, r, e, v), args.repeat, 50)[1] for r, e, v in cases]
    print(f"SINGLE POINT: one solve_truck call {max(single) * 1e3:.3f} ms CPU (best of {args.repeat} x 50 calls, "
          f"slower of the two cases below) against the 0.2 ms target: {max(single) / TARGET_SOLUTION_S:.1f} x")
    for r, e, v in cases:
        model = TruckModel(params)
        full = best_of(lambda r=r, e=e, v=v: solve_truck(params, r, e, v), args.repeat, 50)
        reuse = best_of(lambda r=r, e=e, v=v, model=model: model.solve(r, e, v), args.repeat, 50)
        print(f"one solution, R = {r:7.1f} m, V = {v / MPH_M_PER_S:5.1f} mph "
              f"({model.solve(r, e, v).iterations} adhesion steps): prebuilt model {reuse[0] * 1e3:.3f} ms wall, "
              f"{reuse[1] * 1e3:.3f} ms CPU ({reuse[1] / TARGET_SOLUTION_S:.1f} x the 0.2 ms target); "
              f"with the model built {full[1] * 1e3:.3f} ms CPU")
    critical = [degree_of_curve_to_radius(math.radians(d)) for d in (1.0, 2.0, 3.0, 4.0, 6.0)]
    speeds = [40.0, 36.0, 32.0, 30.0, 25.0]
    wall, cpu = best_of(lambda: assess_curves(vehicle, critical, [4 * INCH_M] * 5, speeds,
                                              transitions_m=[100.0] * 5), args.repeat, 5)
    print(f"assess_curves on 5 curves (the review's critical curves, both trucks, parameters built; each "
          f"uncertainty draw does this per vehicle): {wall * 1e3:.2f} ms wall, {cpu * 1e3:.2f} ms CPU")
    radii = [degree_of_curve_to_radius(math.radians(d)) for d in np.linspace(0.5, 10.0, 50)]
    unbalances = np.linspace(0.0, 12.0, 50) * INCH_M
    smap = safety_map(vehicle, radii, unbalances)
    wall, cpu = best_of(lambda: safety_map(vehicle, radii, unbalances), max(1, args.repeat // 2))
    print(f"50 x 50 safety map (both trucks, 5000 solutions, batched): {wall:.3f} s wall, {cpu:.3f} s CPU "
          f"({cpu / TARGET_MAP_S:.2f} x the 0.2 s target), {smap.unsolved} unsolved")
    print(f"load average {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
