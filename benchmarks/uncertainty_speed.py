"""The review under uncertainty: N draws of the bundled NEC study (every model of figure 2-1 on each draw) on
the local process pool, with the deterministic review and the report as ``ipeep review --uncertainty N`` does.

Target (issue 18): N = 1,000 in under 3 minutes wall on this 2-core machine. Printed beside it: the CPU time of
the draws (each draw measures its own in its worker) and of this process (wall time on a machine shared with
other work says little alone), the wall time the draws' CPU time would take on idle cores, the share of
a draw's CPU time in each step of figure 2-1 (one draw in-process), the uncertainty machinery's own share
(drawing the documents and validating them again), and the load average before and after.

Run: ``python benchmarks/uncertainty_speed.py [--draws N] [--workers N] [--seed S]``
"""

from __future__ import annotations

import argparse
import os
import resource
import tempfile
import time
from collections import Counter
from pathlib import Path


def cpu_seconds() -> float:
    """CPU time (user + system) of this process and its finished children [s]."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def step_profile(loaded, draws: int = 3) -> tuple[Counter, float]:
    """CPU seconds per draw in each step of figure 2-1, and in drawing and re-validating the documents, over
    ``draws`` draws after a first one that is not counted (it pays the process's first-use costs, as each pool
    worker does once)."""
    from ipeep.io.loader import parse
    from ipeep.model import Trainset
    from ipeep.review.process import STEPS, ReviewContext, TrainReview
    from ipeep.uncertainty.sampling import drawn_documents, make_design, study_inputs

    inputs = study_inputs(loaded)
    trains = [t.name for t in loaded.trainsets]
    design = make_design(inputs, trains, draws + 1, seed=0)
    steps: Counter = Counter()
    machinery = 0.0
    for i in range(draws + 1):
        if i == 1:
            steps.clear()
            machinery = 0.0
        ctx = ReviewContext(loaded)
        for k, name in enumerate(trains):
            start = time.process_time()
            docs = drawn_documents(inputs, design, design.draw(i), name)
            trainset = parse(docs[name], Trainset) if name in docs else loaded.trainsets[k]
            machinery += time.process_time() - start
            train = TrainReview(name, "baseline" if k == 0 else "candidate", trainset, trainset)
            for label, step in STEPS:
                start = time.process_time()
                step(train, ctx)
                steps[label] += time.process_time() - start
            if k == 0:
                ctx.baseline = train
    return Counter({k: v / draws for k, v in steps.items()}), machinery / draws


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    from ipeep.cliutil import input_path
    from ipeep.io.study import load_study
    from ipeep.report import write_report
    from ipeep.review.build import build_document
    from ipeep.review.process import review_study
    from ipeep.sweep.executors import PoolExecutor
    from ipeep.uncertainty.draws import UNREPORTED_STEPS, run_uncertainty
    from ipeep.uncertainty.summary import summarize

    load_before = os.getloadavg()
    loaded = load_study(input_path("nec", "studies"))
    from ipeep.tpc import jit

    jit.preload()  # the step profile runs the compiled kernels, as a pool worker has them (its fork server's)
    steps, machinery = step_profile(loaded)
    per_draw = sum(v for k, v in steps.items() if k not in UNREPORTED_STEPS) + machinery
    print(f"one draw in-process: {per_draw * 1000:.0f} ms CPU ({len(loaded.trainsets)} trainsets; the steps no "
          "measure reads are timed but not run in a draw)")
    for label, seconds in steps.most_common():
        if label in UNREPORTED_STEPS:
            print(f"  {label:<34} {seconds * 1000:7.1f} ms  (not run in a draw)")
        else:
            print(f"  {label:<34} {seconds * 1000:7.1f} ms  {seconds / per_draw * 100:5.1f} %")
    print(f"  {'draw documents, validate again':<34} {machinery * 1000:7.1f} ms  {machinery / per_draw * 100:5.1f} %")

    with tempfile.TemporaryDirectory() as tmp:
        wall0, cpu0 = time.perf_counter(), cpu_seconds()
        review = review_study(loaded)
        with PoolExecutor(args.workers) as pool:
            run = run_uncertainty(loaded, args.draws, seed=args.seed, executor=pool,
                                  journal=Path(tmp) / "journal.jsonl")
        summary = summarize(run, review)
        write_report(build_document(review, "us", summary), Path(tmp) / "report")
        wall, cpu = time.perf_counter() - wall0, cpu_seconds() - cpu0
    failed = len(summary.failed)
    per_draw_cpu = sorted(r.get("cpu_s", 0.0) for r in run.records)
    draws_cpu = sum(per_draw_cpu)
    best, median = per_draw_cpu[0], per_draw_cpu[len(per_draw_cpu) // 2]
    print(f"{args.draws} draws of {len(run.design.columns)} inputs on {run.executor}: {wall:.1f} s wall; "
          f"{draws_cpu:.1f} s CPU in the draws ({draws_cpu / args.draws * 1000:.0f} ms per draw on average, "
          f"median {median * 1000:.0f} ms, best {best * 1000:.0f} ms), {cpu:.1f} s in this process "
          f"(deterministic review, design, summary, report); {failed} draws refused by the models")
    # this process's CPU time is counted once, as measured: it grows with N only through the summary and JSON
    idle = 1000 * draws_cpu / args.draws / args.workers + cpu
    idle_best = 1000 * best / args.workers + cpu
    print(f"1,000 draws: {wall * 1000 / args.draws:.0f} s wall at this load (scaled from {args.draws}); on "
          f"{args.workers} idle cores {idle:.0f} s at the mean CPU time per draw, {idle_best:.0f} s at the best; "
          f"target 180 s")
    load_after = os.getloadavg()
    print(f"load average before {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}, after "
          f"{load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f} on {os.cpu_count()} CPUs")


if __name__ == "__main__":
    main()
