"""Speed of the steady-state curving model (issue 17, target 5): one truck solution <= 0.2 ms, the 50 x 50
safety map <= 0.2 s; and (issue 18) the review's curving step on the bundled NEC study's four trainsets <= 40 ms
CPU in all, warm (about 0.33 s CPU per uncertainty draw in total is the budget of 1,000 draws in 3 minutes).

Run as ``python benchmarks/curving_speed.py [--repeat N]``. The first line is the single-point figure against the
target: the CPU time of one ``solve_truck`` call (model built, the public entry point), best of N, beside
``uptime``. The vehicle is the Amfleet-like test coach of
tests/curving/conftest.py (estimates); the map spans 0.5-10 deg of curve and 0-12 in of unbalance at 4 in
superelevation, both trucks solved at every point with the 15-psf wind; the five-curve assessment is the batch the
review (and each uncertainty draw) runs per vehicle. The review's step (``ipeep.review.process.step_curving``) is
timed per trainset of the bundled NEC study, warm (truck models cached, as in the review) and as in an uncertainty
draw (every vehicle's models built again: their caches cleared). Every figure is the best of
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
TARGET_REVIEW_STEP_S = 40e-3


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


def review_step(repeat: int) -> None:
    """Print the CPU time of the review's curving step on each trainset of the bundled NEC study, warm and with
    the truck models built again (an uncertainty draw), and the total against :data:`TARGET_REVIEW_STEP_S`."""
    from ipeep.cliutil import input_path
    from ipeep.curving import equilibrium, truck
    from ipeep.io.study import load_study
    from ipeep.review.process import ReviewContext, review_study, step_curving

    loaded = load_study(input_path("nec", "studies"))
    review, ctx = review_study(loaded), ReviewContext(loaded)

    def cold() -> None:
        for cache in (truck.truck_model, truck._nominal_contact, equilibrium._condensation):
            cache.cache_clear()

    rows = []
    for train in review.trains:
        step_curving(train, ctx)
        warm = best_of(lambda train=train: step_curving(train, ctx), repeat, 5)[1]
        built = min(best_of(lambda train=train: (cold(), step_curving(train, ctx)), 1, 1)[1] for _ in range(repeat))
        vehicles = len(train.results["curving"]["vehicles"])
        rows.append((train.name, vehicles, warm, built))
    for name, vehicles, warm, built in rows:
        print(f"review curving step, {name} ({vehicles} vehicle types x 5 critical curves x 2 trucks): "
              f"{warm * 1e3:.1f} ms CPU warm, {built * 1e3:.1f} ms with the truck models built (a draw)")
    total, total_built = sum(r[2] for r in rows), sum(r[3] for r in rows)
    print(f"REVIEW STEP: curving on the {len(rows)} NEC trainsets {total * 1e3:.1f} ms CPU warm against the "
          f"{TARGET_REVIEW_STEP_S * 1e3:.0f} ms target: {total / TARGET_REVIEW_STEP_S:.2f} x; "
          f"{total_built * 1e3:.1f} ms with the models built")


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
    review_step(args.repeat)
    print(f"load average {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
