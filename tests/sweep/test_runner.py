"""Sweeps with the closed-form stand-in: executors agree, failures are recorded, kills resume.

Dask is checked with the real simulate in test_end_to_end.py.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from ipeep.errors import InputError
from ipeep.sweep.cases import build_context, case_inputs
from ipeep.sweep.executors import InProcessExecutor, PoolExecutor, chunked, default_chunk_size
from ipeep.sweep.plan import load_plan
from ipeep.sweep.runner import run_sweep
from ipeep.sweep.store import journal_path
from tests.sweep.fakes import CALLS_ENV, DELAY_ENV, fake_run

ROOT = Path(__file__).resolve().parents[2]
AXES = [
    {"path": "trainset.vehicle_types.car.empty_mass", "values": ["80 short_ton", "92.5 short_ton", "-1 short_ton"]},
    {"path": "trainset.operation.max_acceleration", "range": {"start": "0.5 mph/s", "stop": "5 mph/s", "num": 4}},
    {"path": "options.load_factor", "distribution": {"type": "uniform", "low": 0.3, "high": 0.9, "n": 3, "seed": 2}},
]


def journal_cases(output: Path) -> list[str]:
    lines = journal_path(output).read_text().splitlines()
    return [e["id"] for e in map(json.loads, lines[1:]) if e["type"] == "case"]  # not the table's line


def test_chunking():
    assert chunked(list(range(5)), 2) == [[0, 1], [2, 3], [4]]
    assert default_chunk_size(1000, 2) == 63 and default_chunk_size(2000, 2) == 64
    assert default_chunk_size(17, 2) == 2 and default_chunk_size(0, 2) == 1
    # a small plan: chunks of two cases once every worker gets two of them, else of one
    assert default_chunk_size(9, 2) == 2 and default_chunk_size(8, 2) == 2 and default_chunk_size(7, 2) == 1
    assert default_chunk_size(3, 1) == 1 and default_chunk_size(4, 1) == 2
    with pytest.raises(InputError):
        chunked([1], 0)


def test_failures_are_recorded_and_the_rest_go_on(write_plan, base_dir):
    plan = write_plan(AXES)
    result = run_sweep(plan, base_dir / "r.csv", executor=InProcessExecutor(), case_function=fake_run)
    assert result.total == 1 + 3 * 4 * 3 and result.computed == result.total
    errors = [r[-1] for r in result.rows]
    # -1 short_ton fails validation in all 12 of its cases; 5 mph/s exceeds the stand-in's adhesion in 2 x 3
    assert sum("empty_mass: must be greater than 0" in (e or "") for e in errors) == 12
    assert sum("acceleration beyond adhesion" in (e or "") for e in errors) == 6
    assert result.failed == 18
    base = result.rows[0]
    assert base[1] is True and base[-1] is None
    expected = fake_run(case_inputs(build_context(load_plan(plan), plan), {}))
    assert base[result.columns.index("summary.run_time_s")] == expected["summary"]["run_time_s"]


def test_baseline_refused_by_the_model_stops_the_sweep(write_plan, base_dir):
    plan = write_plan([], options={"control": {}}, outputs=["summary.nothing"])
    with pytest.raises(InputError, match=r"baseline case fails: outputs: output 'summary.nothing': summary has no"):
        run_sweep(plan, base_dir / "r.csv", executor=InProcessExecutor(), case_function=fake_run)


def nothing_run(inputs):
    """A case function that returns no results (a mistake of a Python API user's)."""
    return None


def test_a_case_function_without_results_fails_the_baseline_naming_it(write_plan, base_dir):
    plan = write_plan([], outputs=["summary.run_time_s"])
    with pytest.raises(InputError, match="baseline case fails: outputs: output 'summary.run_time_s': the results "
                                         "has no 'summary'"):
        run_sweep(plan, base_dir / "r.csv", executor=InProcessExecutor(), case_function=nothing_run)


def test_in_process_and_pool_agree_bit_for_bit(write_plan, base_dir):
    plan = write_plan(AXES)
    serial = run_sweep(plan, base_dir / "serial.csv", executor=InProcessExecutor(), case_function=fake_run)
    with PoolExecutor(2) as pool:
        pooled = run_sweep(plan, base_dir / "pool.csv", executor=pool, case_function=fake_run, chunk_size=5)
    assert pooled.rows == serial.rows
    assert (base_dir / "pool.csv").read_bytes() == (base_dir / "serial.csv").read_bytes()


def test_killed_sweep_resumes_without_recomputing_or_duplicates(write_plan, base_dir, monkeypatch):
    plan = write_plan(AXES)
    output = base_dir / "r.csv"
    script = textwrap.dedent(f"""
        from ipeep.sweep.executors import InProcessExecutor
        from ipeep.sweep.runner import run_sweep
        from tests.sweep.fakes import fake_run
        run_sweep({str(plan)!r}, {str(output)!r}, executor=InProcessExecutor(), case_function=fake_run,
                  chunk_size=1)
    """)
    env = {**os.environ, DELAY_ENV: "0.05", "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-c", script], env=env, cwd=ROOT)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and proc.poll() is None:
        if journal_path(output).exists() and len(journal_cases(output)) >= 8:
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait(10)
    finished = journal_cases(output)
    assert 8 <= len(finished) < 37 and not output.exists()
    calls = base_dir / "calls.txt"
    monkeypatch.setenv(CALLS_ENV, str(calls))
    result = run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run)
    assert result.skipped == len(finished) and result.computed == 37 - len(finished)
    computed = calls.read_text().splitlines() if calls.exists() else []
    assert len(computed) == 37 - len(finished) - 12  # the 12 cases refused by validation never reach the model
    ids = journal_cases(output)
    assert len(ids) == len(set(ids)) == 37
    fresh = run_sweep(plan, base_dir / "fresh.csv", executor=InProcessExecutor(), case_function=fake_run)
    assert result.rows == fresh.rows


def test_torn_journal_recomputes_only_the_torn_case(write_plan, base_dir, monkeypatch):
    plan = write_plan(AXES[:1])
    output = base_dir / "r.csv"
    run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run)
    journal = journal_path(output)
    data = journal.read_bytes()  # killed while writing its last case: no table, nor the table's journal line
    journal.write_bytes(data[:data.rindex(b'{"replaces": ')][:-40])
    output.unlink()
    calls = base_dir / "calls.txt"
    monkeypatch.setenv(CALLS_ENV, str(calls))
    result = run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run)
    assert (result.computed, result.skipped) == (1, 3)
    assert len(journal_cases(output)) == 4


def test_retry_failed_and_restart(write_plan, base_dir):
    plan = write_plan(AXES[:1])
    output = base_dir / "r.csv"
    run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run)
    again = run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run, retry_failed=True)
    assert (again.computed, again.failed) == (1, 1)
    fresh = run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run, restart=True)
    assert fresh.computed == 4 and len(journal_cases(output)) == 4
