"""Run times and energies of every bundled trainset/corridor pair the studies review, for before/after checks.

Each pair of a bundled study (its baseline and candidates on its corridor) runs as the review runs it (curve
speeds, the study's load factor) and civil-only at the trainset's own load factor, with coasting (0.9) and
in time-allowance mode (+5 %). The figures are every number of the run's summary, ledger and intensities
(complex power included) and each station's arrival and departure time. ``--write FILE`` stores the figures;
``--compare FILE`` prints the largest relative difference of every figure against a stored file (target: 1e-12)
and the time of each run.

Run: ``python benchmarks/tpc_pairs.py --write before.json`` then ``python benchmarks/tpc_pairs.py --compare
before.json`` after a change.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

from ipeep.curves import curve_restrictions
from ipeep.data import path
from ipeep.io.loader import load
from ipeep.tpc.run import simulate

TOLERANCE = 1e-12


def study_pairs() -> list[tuple[str, str]]:
    """(trainset stem, corridor stem) of every bundled study's baseline and candidates."""
    pairs = []
    for study in sorted(path("studies/nec.yaml").parent.glob("*.yaml")):
        doc = load(study)
        corridor = Path(doc.corridor).stem
        for train in [doc.baseline, *doc.candidates]:
            pairs.append((Path(train).stem, corridor))
    return pairs


def figures() -> dict[str, dict[str, float]]:
    out: dict[str, dict[str, float]] = {}
    for train_name, corridor_name in study_pairs():
        train = load(path(f"trainsets/{train_name}.yaml"))
        corridor = load(path(f"corridors/{corridor_name}.yaml"))
        curves = curve_restrictions(train, corridor)
        variants = {
            "review": {"restrictions": curves, "load_factor": 0.0},
            "civil": {"restrictions": []},
            "coast": {"restrictions": curves, "coast_ratio": 0.9},
        }
        for label, options in variants.items():
            t0 = time.perf_counter()
            run = simulate(train, corridor, **options)
            elapsed = time.perf_counter() - t0
            key = f"{train_name} / {corridor_name} / {label}"
            out[key] = {**run_figures(run), "nodes": run.summary["nodes"], "_elapsed_s": elapsed}
        fast = out[f"{train_name} / {corridor_name} / review"]["run_time_s"]
        run = simulate(train, corridor, restrictions=curves, load_factor=0.0, mode="time_allowance",
                       target_run_time_s=fast * 1.05)
        out[f"{train_name} / {corridor_name} / allowance"] = run_figures(run)
    return out


def run_figures(run) -> dict[str, float]:
    """Every number of a run's summary, ledger, intensities and station times (what the report prints)."""
    out = {f"summary.{k}": v for k, v in run.summary.items() if isinstance(v, (int, float)) and k != "nodes"}
    out |= {f"energy.{k}": v for k, v in run.energy.items()}
    out |= {f"intensity.{k}": v for k, v in run.intensity.items() if isinstance(v, (int, float))}
    for st in run.stations:
        out[f"station.{st['name']}.arrival_s"] = st["arrival_s"]
        out[f"station.{st['name']}.departure_s"] = st["departure_s"]
    out["run_time_s"] = run.summary["run_time_s"]
    return out


def relative(a: float, b: float) -> float:
    if a == b:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b), 1e-300) if math.isfinite(a) and math.isfinite(b) else math.inf


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", type=Path)
    parser.add_argument("--compare", type=Path)
    args = parser.parse_args()
    now = figures()
    if args.write:
        args.write.write_text(json.dumps(now, indent=1))
        print(f"{len(now)} runs written to {args.write}")
    if args.compare:
        before = json.loads(args.compare.read_text())
        worst = 0.0
        for key, figs in before.items():
            diff = max((relative(v, now[key].get(k, math.nan)) for k, v in figs.items()
                        if not k.startswith("_") and k != "nodes"), default=0.0)
            worst = max(worst, diff)
            mark = "" if diff <= TOLERANCE else "  <-- DIFFERS"
            print(f"{key:60s} max rel diff {diff:.1e}{mark}")
        verdict = "meets" if worst <= TOLERANCE else "MISSES"
        print(f"largest relative difference {worst:.1e} over {len(before)} runs ({verdict} the {TOLERANCE:g} target)")


if __name__ == "__main__":
    main()
