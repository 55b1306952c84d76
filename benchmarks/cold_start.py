"""Benchmark: a cold ``ipeep run metroliner nec-washington-new-york`` (issue 17, target 3: under 1 s wall).

Each run is a fresh interpreter, as a user's first command of the day. Prints the best and median wall and CPU
time (user + system of the child) of ``--repeat`` runs against the 1 s target, then the import time of the
heaviest modules (``python -X importtime``) and whether pint, pandas, scipy, matplotlib or numba were imported.
Byte-compiled files are written first (a pip install compiles them; an editable install writes them on the first
run), so the figure is that of a cold process, not of a first import from source.

On a shared machine the wall time grows with the load average (printed): compare the CPU time with the target.

Run: ``python benchmarks/cold_start.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import compileall
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

import ipeep

TARGET_S = 1.0
COMMAND = ["-m", "ipeep", "run", "metroliner", "nec-washington-new-york"]
HEAVY = ("pint", "pandas", "scipy", "matplotlib", "numba", "dask")


def timed_run(env: dict[str, str]) -> tuple[float, float]:
    """Wall and CPU time [s] of one cold run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, *COMMAND], check=True, stdout=subprocess.DEVNULL, env=env, timeout=600)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def import_times(env: dict[str, str]) -> tuple[list[tuple[int, str]], list[str]]:
    """The slowest top-level imports (cumulative microseconds, module) and the heavy packages imported."""
    out = subprocess.run([sys.executable, "-X", "importtime", *COMMAND], check=True, capture_output=True, text=True,
                         env=env, timeout=600).stderr
    top, modules = [], set()
    for line in out.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        _, cumulative, name = line.split("|", 2)
        if not cumulative.strip().isdigit():
            continue
        modules.add(name.strip())
        if len(name) - len(name.lstrip()) <= 3:  # the package's own imports and the first level below them
            top.append((int(cumulative), name.strip()))
    return sorted(top, reverse=True)[:8], [m for m in HEAVY if m in modules]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    compileall.compile_dir(str(Path(ipeep.__file__).parent), quiet=1)
    timed_run(env)  # writes any byte code still missing
    runs = [timed_run(env) for _ in range(args.repeat)]
    walls, cpus = [w for w, _ in runs], [c for _, c in runs]
    load = os.getloadavg()[0]
    print(f"cold `ipeep {' '.join(COMMAND[2:])}`, {args.repeat} fresh processes, load {load:.1f} on "
          f"{os.cpu_count()} cores")
    print(f"  wall  best {min(walls):.3f} s  median {statistics.median(walls):.3f} s")
    print(f"  CPU   best {min(cpus):.3f} s  median {statistics.median(cpus):.3f} s   target < {TARGET_S:.1f} s wall: "
          f"{'met' if min(walls) < TARGET_S else 'MISSED'} on wall, "
          f"{'met' if statistics.median(cpus) < TARGET_S else 'MISSED'} on CPU")
    top, heavy = import_times(env)
    print("  slowest imports (cumulative): " + ", ".join(f"{name} {us / 1e3:.0f} ms" for us, name in top))
    print(f"  heavy packages imported: {', '.join(heavy) or 'none'}")


if __name__ == "__main__":
    main()
