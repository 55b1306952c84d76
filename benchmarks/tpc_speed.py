"""Speed of the train performance calculator against its targets (issue 17), with ALTRIOS side by side.

1. The bundled Metroliner on the bundled Washington - New York corridor, curve speeds applied as ``ipeep run``
   does, with the compiled kernels and with the pure-Python ones (target: median <= 2 ms compiled). Repeated runs
   of one train on one route reuse its setup (grid, profile forces, capability tables, curve speeds:
   :func:`ipeep.tpc.run.simulate` caches them); the first run of new train and route objects builds it, and that
   figure is printed too (copies of the models each run).
2. The cost of a run split into a fixed part and a per-node part, for repeated runs, for new objects and in pure
   Python: the fixed part is a run of the same train between two stops 3 km apart (a few dozen nodes); the
   per-node part is the rest of the bundled NEC trip's time at steps 4 ... 0.25 s (more nodes, same route) over
   its nodes. (A straight line through the NEC times alone does not give the fixed part: the cost per node grows
   with the arrays' size, as they outgrow the caches.)
3. ALTRIOS 1.1.0 (NREL, Rust core) on a synthetic 100-mile route (five speed limits, a 1 % grade over 10 km,
   one curve) with the same train on both sides: ALTRIOS's default diesel consist (two ``Locomotive.default()``
   and eight ``Intermodal_Empty`` cars), whose masses, Strap resistance, wheel power, traction force limit and
   friction brake ``benchmarks/tpc_altrios_peer.py`` reports and ipeep's trainset takes; the same start and end
   positions (ALTRIOS's train starts with its tail at A and stops where its path ends). Runs are interleaved,
   one ipeep run then one ALTRIOS run, in one process tree (ALTRIOS serves its runs from its own venv, default
   ``/work/bench-venv``, override with ``IPEEP_ALTRIOS_PYTHON``). Target: ipeep <= 0.2 x ALTRIOS's time at
   ipeep's default 2-s step. ALTRIOS ramps its engines' power up over 25 s and brakes by its own braking-point
   model, which ipeep does not copy, so the run times differ by a few seconds; both sides' run time and wheel
   energy are printed.

Run: ``python benchmarks/tpc_speed.py [--repeats N]``. Every time is CPU time of the process that runs it (ALTRIOS
times its runs the same way), so that other work on a shared machine inflates the figures less than it inflates
wall time; the load average is printed.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ipeep.curves import curve_restrictions
from ipeep.data import path
from ipeep.io.loader import load, parse
from ipeep.tpc import jit
from ipeep.tpc.run import DEFAULT_STEP_S, simulate

sys.path.insert(0, str(Path(__file__).parent))
from machine import state  # noqa: E402

LENGTH_M = 160934.4
LIMITS = [(0.0, 5000.0, 20.0), (5000.0, 80000.0, 40.0), (80000.0, 90000.0, 25.0), (90000.0, 155934.4, 40.0),
          (155934.4, LENGTH_M, 20.0)]
GRADE = (60000.0, 70000.0, 0.01)  # 100 m rise
CURVE = (100000.0, 101000.0, 0.2)  # heading change [rad] over the curve: radius 5000 m
ALTRIOS_PYTHON = os.environ.get("IPEEP_ALTRIOS_PYTHON", "/work/bench-venv/bin/python")
NEC_TARGET_MS = 2.0
PEER_TARGET_RATIO = 0.2


def synthetic_corridor(start_m: float, end_m: float):
    """The peer's route: stations where ALTRIOS's train head starts and stops."""
    return parse({
        "kind": "corridor", "name": "synthetic 100 mi", "max_speed": "40 m/s",
        "stations": [{"name": "A", "position": f"{start_m!r} m"}, {"name": "B", "position": f"{end_m!r} m"}],
        "speed_limits": [{"start": f"{a!r} m", "end": f"{min(b, end_m)!r} m", "speed": f"{v} m/s"}
                         for a, b, v in LIMITS if a < end_m],
        "grades": [{"start": f"{GRADE[0]} m", "end": f"{GRADE[1]} m", "grade": GRADE[2]}],
        "curves": [{"start": f"{CURVE[0]} m", "end": f"{CURVE[1]} m",
                    "radius": f"{(CURVE[1] - CURVE[0]) / CURVE[2]} m", "superelevation": "2 in"}],
    })


def matched_trainset(peer: dict):
    """ALTRIOS's consist as an ipeep trainset: same masses, length, resistance, power, effort and brakes."""
    n_loco, n_cars = peer["locomotives"], peer["cars"]
    each = peer["train_length_m"] / (n_loco + n_cars)  # ALTRIOS counts the cars' length only
    common = {"length": f"{each!r} m", "truck_centres": f"{0.6 * each!r} m", "truck_wheelbase": "2.5 m",
              "seats": 0, "auxiliary_power": "0 kW"}
    car_rot = peer["rotating_mass_kg"] / n_cars / peer["car_mass_kg"]
    m_eff = peer["mass_kg"] + peer["rotating_mass_kg"]
    brake = peer["brake_force_n"]
    return parse({
        "kind": "trainset", "name": "ALTRIOS default consist", "max_speed": f"{peer['speed_max_m_per_s']!r} m/s",
        "vehicle_types": {
            "loco": {**common, "name": "Locomotive.default()", "type": "locomotive", "axles": 6, "powered_axles": 6,
                     "motors": 6, "empty_mass": f"{peer['locomotive_mass_kg']!r} kg", "rotating_mass_fraction": 0.0},
            "car": {**common, "name": "Intermodal_Empty", "type": "coach", "axles": peer["car_axles"],
                    "powered_axles": 0, "motors": 0, "empty_mass": f"{peer['car_mass_kg']!r} kg",
                    "rotating_mass_fraction": car_rot},
        },
        "consist": [{"type": "loco", "count": n_loco}, {"type": "car", "count": n_cars}],
        "propulsion": {"type": "diesel", "engines": n_loco, "rated_power": f"{peer['wheel_power_w']!r} W",
                       "max_tractive_effort": f"{peer['max_tractive_effort_n']!r} N", "adhesion_coefficient": 0.5,
                       "gear_efficiency": 1.0, "motor_efficiency": 1.0, "power_conditioner_efficiency": 1.0,
                       "fuel_curve": [{"power": "0 kW", "fuel_rate": "20 gallon/hour"},
                                      {"power": "6500 kW", "fuel_rate": "450 gallon/hour"}]},
        "braking": {"service_deceleration": f"{brake / m_eff!r} m/s**2",
                    "service_effort": [["0 m/s", f"{brake!r} N"], ["50 m/s", f"{brake!r} N"]]},
        "resistance": {"model": "coefficients", "curve_resistance": "0 lbf/short_ton",
                       "coefficients": {"a": f"{peer['davis_a_n']!r} N", "b": f"{peer['davis_b_n_s_per_m']!r} N*s/m",
                                        "c": f"{peer['davis_c_kg_per_m']!r} kg/m"}},
        "operation": {"load_factor": 0.0},
    })


def peer_route() -> dict:
    g0, g1, rise = GRADE[0], GRADE[1], GRADE[2] * (GRADE[1] - GRADE[0])
    return {"length_m": LENGTH_M, "limits": LIMITS,
            "elevation": [[0.0, 0.0], [g0, 0.0], [g1, rise], [LENGTH_M, rise]],
            "headings": [[0.0, 0.0], [CURVE[0], 0.0], [CURVE[1], CURVE[2]], [LENGTH_M, CURVE[2]]]}


def cpu_ms(fn, repeats: int, pick=statistics.median) -> tuple[float, object]:
    """``pick`` (default the median) of the CPU times [ms] of ``repeats`` calls of ``fn`` after a warm-up (this
    process's time: on a machine shared with other work the wall time also counts the time the process waits for a
    core), and its last result. ``pick=min`` gives the least time, on a machine whose speed drifts with other work
    the one closest to the work itself."""
    fn()  # warm-up (imports, caches)
    times, out = [], None
    for _ in range(repeats):
        t0 = time.process_time()
        out = fn()
        times.append(time.process_time() - t0)
    return pick(times) * 1e3, out


def nec(repeats: int) -> None:
    train, corridor = load(path("trainsets/metroliner.yaml")), load(path("corridors/nec-washington-new-york.yaml"))
    print("1. Bundled Metroliner, Washington - New York (226 mi, 8 intermediate stops, curve speeds as `ipeep run`)")
    results = {}
    for policy in ("off", "eager"):
        os.environ["IPEEP_JIT"] = policy
        ms, run = cpu_ms(lambda: simulate(train, corridor), repeats)
        results[policy] = run
        label = "compiled" if policy == "eager" else "pure Python"
        verdict = ""
        if policy == "eager":
            verdict = f"  ({'meets' if ms <= NEC_TARGET_MS else 'MISSES'} the {NEC_TARGET_MS:g} ms target)"
        print(f"   {label:12s} {ms:7.2f} ms median, {run.summary['nodes']} nodes, run time "
              f"{run.summary['run_time_s']:.1f} s{verdict}")
        if policy == "eager":
            ms, fresh = cpu_ms(lambda: simulate(train.model_copy(), corridor.model_copy()), repeats)
            print(f"   {'':12s} {ms:7.2f} ms median for new train and route objects each run (setup and curve "
                  f"speeds built)")
    same = results["off"].summary == results["eager"].summary and results["off"].energy == results["eager"].energy
    same = same and fresh.summary == results["eager"].summary and fresh.energy == results["eager"].energy
    print(f"   compiled, pure and new-object runs identical: {same}")

    print("2. Fixed and per-node cost: the fixed part is a run of the same train between two stops 3 km apart (a "
          "few dozen nodes, best time); per node, the rest of the NEC trip's time at steps 4 ... 0.25 s over its "
          "nodes (steps taken in turn, best time of each kept)")
    limits = curve_restrictions(train, corridor)
    short = parse({"kind": "corridor", "name": "two stops 3 km apart", "max_speed": "40 m/s",
                   "stations": [{"name": "A", "position": "0 m"}, {"name": "B", "position": "3000 m"}],
                   "electrification": [{"start": "0 m", "end": "3000 m", "voltage": "11 kV",
                                        "frequency": "25 Hz"}]})
    steps = (4.0, 2.0, 1.0, 0.5, 0.25)
    for policy, new_objects in (("eager", False), ("eager", True), ("off", False)):
        os.environ["IPEEP_JIT"] = policy

        def once(route, step: float, new: bool = new_objects):
            if new:
                return simulate(train.model_copy(), route.model_copy(), restrictions=limits if route is corridor
                                else None, step_s=step)
            return simulate(train, route, restrictions=limits if route is corridor else None, step_s=step)

        fixed, short_run = cpu_ms(lambda: once(short, DEFAULT_STEP_S), 10 * repeats, min)  # its own loop: warm caches
        fixed /= 1e3
        nodes = [once(corridor, step).summary["nodes"] for step in steps]  # warm-up
        best = [math.inf] * len(steps)
        for _ in range(max(5, repeats // 2)):  # round robin: a drift of the machine's speed meets every step alike
            for i, step in enumerate(steps):
                t0 = time.process_time()
                once(corridor, step)
                best[i] = min(best[i], time.process_time() - t0)
        per_node = [(t - fixed) / n for t, n in zip(best, nodes, strict=True)]
        label = ("compiled" if policy == "eager" else "pure Python") + (", new objects" if new_objects else "")
        share = fixed / best[steps.index(DEFAULT_STEP_S)]
        print(f"   {label:25s} fixed {1e3 * fixed:5.2f} ms ({short_run.summary['nodes']} nodes) + per node "
              + " / ".join(f"{1e9 * x:.0f}" for x in per_node)
              + f" ns at {' / '.join(f'{x:g}' for x in steps)} s ({', '.join(str(n) for n in nodes)} nodes): "
              f"at the default step the fixed part is {100 * share:.0f} % of a run")
    os.environ["IPEEP_JIT"] = "eager"


def peer(repeats: int) -> None:
    print("3. Synthetic 100-mile route, ALTRIOS's default diesel consist on both sides, runs interleaved")
    if not Path(ALTRIOS_PYTHON).exists():
        print(f"   ALTRIOS not run: no ALTRIOS environment at {ALTRIOS_PYTHON} (python -m venv /work/bench-venv && "
              f"/work/bench-venv/bin/pip install altrios==1.1.0 pyyaml)")
        return
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
        json.dump(peer_route(), fh)
    script = Path(__file__).with_name("tpc_altrios_peer.py")
    proc = subprocess.Popen([ALTRIOS_PYTHON, str(script), fh.name], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        desc = json.loads(proc.stdout.readline() or '{"ok": false, "error": "no answer"}')
        if not desc.get("ok"):
            print(f"   ALTRIOS not run: {desc.get('error')} {proc.stderr.read()[-300:] if proc.poll() else ''}")
            return
        train = matched_trainset(desc)
        corridor = synthetic_corridor(desc["start_m"], desc["end_m"])
        simulate(train, corridor)  # warm-up
        ours, theirs, alt = [], [], desc
        for _ in range(repeats):
            t0 = time.process_time()
            run = simulate(train, corridor)
            ours.append(time.process_time() - t0)
            proc.stdin.write("run\n")
            proc.stdin.flush()
            alt = json.loads(proc.stdout.readline())
            theirs.append(alt["compute_s"])
    finally:
        Path(fh.name).unlink(missing_ok=True)
        proc.stdin.close()  # the peer stops at the end of its input
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
    ipeep_ms, altrios_ms = statistics.median(ours) * 1e3, statistics.median(theirs) * 1e3
    s, e = run.summary, run.energy
    print(f"   train: {desc['mass_kg'] / 1e3:.0f} t + {desc['rotating_mass_kg'] / 1e3:.0f} t rotating, "
          f"{desc['train_length_m']:.0f} m, {desc['wheel_power_w'] / 1e6:.2f} MW at the wheels, "
          f"{desc['max_tractive_effort_n'] / 1e3:.0f} kN, brakes {desc['brake_force_n'] / 1e3:.0f} kN; "
          f"head {desc['start_m']:.0f} m -> {desc['end_m']:.0f} m")
    print(f"   ipeep   step 2 s: {ipeep_ms:7.2f} ms median, run time {s['run_time_s']:7.1f} s, wheel energy "
          f"{e['wheel_traction']:7.1f} kWh ({s['nodes']} nodes, {'compiled' if jit.status()['compiled'] else 'pure'})")
    print(f"   ALTRIOS {alt.get('version', desc['version'])} 1 s: {altrios_ms:7.2f} ms median, run time "
          f"{alt['run_time_s']:7.1f} s, wheel energy {alt['wheel_energy_kwh']:7.1f} kWh")
    ratio = ipeep_ms / altrios_ms
    print(f"   differences: run time {100 * (s['run_time_s'] / alt['run_time_s'] - 1):+.2f} %, wheel energy "
          f"{100 * (e['wheel_traction'] / alt['wheel_energy_kwh'] - 1):+.2f} %")
    print(f"   ratio ipeep / ALTRIOS: {ratio:.3f} ({'meets' if ratio <= PEER_TARGET_RATIO else 'MISSES'} the "
          f"{PEER_TARGET_RATIO:g} target)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=21)
    args = parser.parse_args()
    print(state())
    os.environ["IPEEP_JIT"] = "eager"
    jit.compile_now()
    nec(args.repeats)
    peer(args.repeats)
    print(state())


if __name__ == "__main__":
    main()
