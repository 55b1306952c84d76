"""The machine's state beside a benchmark's figures: its load and how fast it runs plain Python right now.

A shared virtual machine can run the same code at very different speeds from one minute to the next without
any load showing in its load average (the host's other guests), so the benchmarks print, with the load average,
the CPU time of a fixed pure-Python loop (:func:`reference_ms`) when they start and when they end. A figure
taken while that loop ran 1.5x slower than usual is a figure of a 1.5x slower machine.

Used by the benchmark scripts beside it (``from machine import state``); not part of the package.
"""

from __future__ import annotations

import os
import time

REFERENCE_ADDITIONS = 200_000
"""Integer additions of the reference loop (a few tens of milliseconds of CPU on a slow machine)."""
REFERENCE_REPEATS = 5


def reference_ms(additions: int = REFERENCE_ADDITIONS, repeats: int = REFERENCE_REPEATS) -> float:
    """Least CPU time [ms] over ``repeats`` runs of a Python loop of ``additions`` integer additions."""
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        total = 0
        for i in range(additions):
            total += i
        best = min(best, time.process_time() - start)
    return 1e3 * best


def state() -> str:
    """The load average and the reference loop's time, as one line."""
    return (f"load average {', '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} cores; "
            f"reference loop {reference_ms():.1f} ms CPU ({REFERENCE_ADDITIONS:,} Python additions, best of "
            f"{REFERENCE_REPEATS})")
