"""Ride model speed (issue 17, target 5; issue 18, the ride step of a draw).

Targets: both 7-DOF models at 2,000 frequencies for 20 speeds in <= 50 ms (issue 17); the review's ride step
for the 14 passenger vehicle types of the bundled NEC study, each at its train's typical and top speed, in
<= 60 ms, about 4.3 ms per vehicle type (issue 18: a draw of ``ipeep review --uncertainty`` runs it once, with
perturbed vehicles, so nothing of it carries over between draws).

Run: ``python benchmarks/ride_speed.py [--repeat N]``. The vehicle of the first figures is the bundled
Metroliner (its estimated suspension, transformer and bending mode make both models full 7-DOF systems).
Prints the best (minimum over ``--repeat`` runs) wall-clock and CPU time of the transfer-function solve, of
:func:`ride_sweep` over 20 speeds (solve + PSDs, bands and indices at four positions, all speeds batched), of
one vehicle as the review rates it (:func:`ride_sweep` at two speeds on the default grid, then ``to_dict``), of
20 separate :func:`ride_quality` calls, and of the review's ride step (:func:`ipeep.review.process.step_ride`
for every train of the NEC study, after one review of it), in total and per vehicle type, with the machine's
load average: on a shared machine the CPU time is the figure to compare with the targets, the wall time rises
with the load.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from ipeep.data import path
from ipeep.io.loader import load
from ipeep.ride.comfort import ride_quality, ride_sweep, vehicle_transfer
from ipeep.ride.params import ride_params_from_model
from ipeep.units import MPH_M_PER_S

TARGET_SWEEP_S = 0.050
TARGET_REVIEW_RIDE_S = 0.060
"""The ride step of one draw of the NEC study (14 vehicle types, two speeds each)."""


def best_of(fn, repeat: int) -> tuple[float, float]:
    """Best wall-clock and best CPU time of ``repeat`` calls [s] (CPU time is less disturbed by other load)."""
    walls, cpus = [], []
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        walls.append(time.perf_counter() - w0)
        cpus.append(time.process_time() - c0)
    return min(walls), min(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=15)
    args = parser.parse_args()
    vehicle = load(path("trainsets/metroliner.yaml")).vehicle_types["metroliner"]
    params = ride_params_from_model(vehicle)
    f = np.geomspace(0.4, 100.0, 2000)
    speeds = list(np.linspace(40, 135, 20) * MPH_M_PER_S)
    ride_sweep(vehicle, speeds[:2])  # warm-up (imports, caches)
    load_before = os.getloadavg()[0]
    solve = best_of(lambda: vehicle_transfer(params, f), args.repeat)
    sweep = best_of(lambda: ride_sweep(vehicle, speeds, "nec-1975", frequencies_hz=f), args.repeat)
    review = best_of(lambda: [r.to_dict(spectra=False) for r in ride_sweep(vehicle, speeds[4:6])], args.repeat)
    separate = best_of(lambda: [ride_quality(vehicle, v, "nec-1975", frequencies_hz=f) for v in speeds],
                       max(1, args.repeat // 5))
    step, types = review_ride_step(args.repeat)
    print(f"ride model, {vehicle.name}: 2,000 frequencies, 20 speeds, both 7-DOF models, 4 positions")
    print(f"load average {load_before:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
          f"best of {args.repeat}")
    print("                                               wall [ms]   CPU [ms]")
    print(f"  solve of both models, all DOFs (once):     {solve[0] * 1e3:8.1f}   {solve[1] * 1e3:8.1f}")
    print(f"  ride_sweep, 20 speeds (solve + indices):    {sweep[0] * 1e3:8.1f}   {sweep[1] * 1e3:8.1f}"
          f"   target <= {TARGET_SWEEP_S * 1e3:.0f} ms: CPU {sweep[1] / TARGET_SWEEP_S:.2f} x target")
    print(f"  one vehicle of a review, 2 speeds:          {review[0] * 1e3:8.1f}   {review[1] * 1e3:8.1f}")
    print(f"  20 separate ride_quality calls:             {separate[0] * 1e3:8.1f}   {separate[1] * 1e3:8.1f}")
    print(f"  review ride step, NEC study ({types} types):    {step[0] * 1e3:8.1f}   {step[1] * 1e3:8.1f}"
          f"   target <= {TARGET_REVIEW_RIDE_S * 1e3:.0f} ms: CPU {step[1] / TARGET_REVIEW_RIDE_S:.2f} x target")
    print(f"    per vehicle type (2 speeds):              {step[0] / types * 1e3:8.2f}   {step[1] / types * 1e3:8.2f}"
          f"   target <= {TARGET_REVIEW_RIDE_S / 14 * 1e3:.1f} ms")


def review_ride_step(repeat: int) -> tuple[tuple[float, float], int]:
    """Best wall-clock and CPU time [s] of the review's ride step for every train of the bundled NEC study
    (after one whole review, which supplies the runs' speeds), and the number of vehicle types it rates."""
    from ipeep.cliutil import input_path
    from ipeep.io.study import load_study
    from ipeep.review.process import ReviewContext, review_study, step_ride

    loaded = load_study(input_path("nec", "studies"))
    review, ctx = review_study(loaded), ReviewContext(loaded)
    types = sum(len(t.results["ride"]["vehicles"]) for t in review.trains if "ride" in t.results)

    def step():
        for train in review.trains:
            step_ride(train, ctx)

    step()
    return best_of(step, repeat), types


if __name__ == "__main__":
    main()
