"""Benchmark: the bundled review (figure 2-1 on every bundled study).

Targets: issue 17 (target 6), ``ipeep review`` of the bundled NEC study <= 2.5 s end to end from the CLI;
issue 8, every bundled review well under 60 s. Prints, for the NEC study from the CLI in a fresh process, the
best wall and CPU time of ``--repeat`` runs against the 2.5 s target (CPU: user + system of the command and
of its figure processes, :mod:`ipeep.report.pool`, also shown apart: the main process's own CPU is the
critical path on two cores, the figure processes run beside it), then for every bundled study the in-process split into
load, models and report (median CPU time; figures drawn in the process, no pool), each with the machine's
load average: on a shared machine compare the CPU time with the target, and the wall time only when idle.

The CLI runs with its compiled bytecode cached (``PYTHONPYCACHEPREFIX`` in a temporary folder, after one
unmeasured run), as an installed package has it, even where ``PYTHONDONTWRITEBYTECODE`` is set.

Run: ``python benchmarks/review_speed.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ipeep.data import bundled_files
from ipeep.io.study import load_study
from ipeep.report import write_report
from ipeep.review.build import build_document
from ipeep.review.process import review_study

sys.path.insert(0, str(Path(__file__).parent))
from machine import state  # noqa: E402

TARGET_CLI_S = 2.5
SPLIT = """
import atexit, resource, sys
def split():
    own, figures = (resource.getrusage(who) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    sys.stderr.write(f"ipeep-cpu {own.ru_utime + own.ru_stime} {figures.ru_utime + figures.ru_stime}\\n")
atexit.register(split)
sys.argv[0] = "ipeep"
from ipeep.cli import main
main()
"""
"""``python -m ipeep`` that also writes, on leaving, its own CPU time and its figure processes' to stderr."""


def time_cli(out: Path, env: dict[str, str]) -> tuple[float, float, float, float]:
    """Wall and CPU time [s] of ``ipeep review -o out`` (bundled NEC study) in a fresh interpreter, its figure
    processes' CPU time included; then the CPU time of the main process and of the figure processes apart."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", SPLIT, "review", "-o", str(out)], check=True,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    own, figures = (float(x) for x in done.stderr.rsplit("ipeep-cpu ", 1)[1].split())
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), own, figures


def time_study(path: Path, out: Path) -> dict[str, float]:
    """CPU time [s] of loading a study, reviewing it and writing its report in this process."""
    t0 = time.process_time()
    loaded = load_study(path)
    t1 = time.process_time()
    review = review_study(loaded)
    t2 = time.process_time()
    write_report(build_document(review), out)
    t3 = time.process_time()
    return {"load": t1 - t0, "models": t2 - t1, "report": t3 - t2, "total": t3 - t0}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    studies = {rel: p for rel, p in bundled_files().items() if rel.startswith("studies/")}
    with tempfile.TemporaryDirectory() as tmp:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = str(Path(tmp) / "pycache")
        print(state())
        time_cli(Path(tmp) / "warm-up", env)
        load_before = os.getloadavg()[0]
        cli = [time_cli(Path(tmp) / f"cli{k}", env) for k in range(args.repeat)]
        wall = min(run[0] for run in cli)
        _, cpu, own, figures = min(cli, key=lambda run: run[1])  # the split of the run of least CPU
        print(f"ipeep review (bundled NEC study, CLI, fresh process), best of {args.repeat}: {wall:.2f} s wall, "
              f"{cpu:.2f} s CPU (main process {own:.2f}, figure processes {figures:.2f}); target <= "
              f"{TARGET_CLI_S:g} s: wall {wall / TARGET_CLI_S:.2f} x, CPU {cpu / TARGET_CLI_S:.2f} x target "
              f"(load average {load_before:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)")
        for rel, path in studies.items():
            runs = [time_study(path, Path(tmp) / path.stem) for _ in range(args.repeat)]
            med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
            print(f"{rel:32s} median of {args.repeat}: total {med['total']:.2f} s CPU "
                  f"(load {med['load']:.2f}, models {med['models']:.2f}, report {med['report']:.2f}; "
                  f"load average {os.getloadavg()[0]:.1f})")
        print(state())


if __name__ == "__main__":
    main()
