"""Check a sweep plan (``ipeep validate PLAN``) as fully as the files it changes, and its baseline case."""

from __future__ import annotations

from pathlib import Path

from ipeep.errors import InputError, Problem
from ipeep.sweep.cases import build_context, case_context, case_inputs, run_case
from ipeep.sweep.plan import FILE_AXES, Case, SweepPlan, expand, load_plan, si_value
from ipeep.sweep.runner import check_axes, check_baseline

MAX_CHECKED_CASES = 100
"""Cases of a plan validated by a check: all of a small plan, else those holding each axis's extreme values and an
even sample of the rest."""
MAX_REPORTED = 5


def check_plan(path: str | Path) -> SweepPlan:
    """Load a plan and check everything a sweep would refuse: its base files, its axis paths, the count of its
    cases, its cases' inputs, each built and validated like an input file (every case of a small plan; of a
    large one those holding each axis's extreme values and an even sample), and its baseline case, run once as
    a sweep runs it before any other (its outputs, e.g. a name the results do not have, are read from that run).

    Parameters
    ----------
    path : str or Path
        The plan file.

    Returns
    -------
    SweepPlan
        The validated plan.

    Raises
    ------
    InputError
        Every problem found, each naming the plan file and the case (its overrides) or the base file and field.
    """
    file = str(path)
    plan = load_plan(path)
    cases = expand(plan, file=file)
    context = build_context(plan, path)
    check_axes(context, plan)
    problems: list[Problem] = []
    seen: set[str] = set()
    for case in _sample(plan, cases):
        try:
            case_inputs(context, case.overrides)
        except InputError as exc:
            for p in exc.problems:
                if p.message not in seen and len(problems) < MAX_REPORTED:
                    seen.add(p.message)
                    where = f"case {case.index} {case.overrides}" if case.overrides else "the base case"
                    problems.append(Problem(f"{where}: {p.field + ': ' if p.field else ''}{p.message}", "axes",
                                            file))
    if problems:
        raise InputError(problems)
    check_baseline(run_case(case_context(context, plan), cases[0]), Path(path))
    return plan


def _sample(plan: SweepPlan, cases: list[Case]) -> list[Case]:
    if len(cases) <= MAX_CHECKED_CASES:
        return cases
    chosen = {0: cases[0]}
    for axis in plan.axes:
        if axis.path in FILE_AXES:
            continue
        numeric = [(si_value(axis.path, c.overrides[axis.path]), c) for c in cases[1:] if axis.path in c.overrides]
        numeric = [(v, c) for v, c in numeric if isinstance(v, int | float)]
        if numeric:
            for _, c in (min(numeric, key=lambda vc: vc[0]), max(numeric, key=lambda vc: vc[0])):
                chosen.setdefault(c.index, c)
    step = len(cases) / max(1, MAX_CHECKED_CASES - len(chosen))
    for k in range(MAX_CHECKED_CASES - len(chosen)):
        c = cases[int(k * step)]
        chosen.setdefault(c.index, c)
    return [chosen[i] for i in sorted(chosen)]
