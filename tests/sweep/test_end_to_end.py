"""Sweeps of the real train performance calculator, through the API and the ``ipeep sweep`` command."""

from __future__ import annotations

import importlib.util
import json

import pytest
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.sweep.executors import DaskExecutor, InProcessExecutor, PoolExecutor
from ipeep.sweep.runner import run_sweep
from ipeep.sweep.store import read_table

MASS = "trainset.vehicle_types.car.empty_mass"
ACCEL = "trainset.operation.max_acceleration"
AXES = [{"path": MASS, "values": ["80 short_ton", "92.5 short_ton", "105 short_ton"]},
        {"path": ACCEL, "values": ["0.6 mph/s", "1.0 mph/s"]},
        {"path": "options.load_factor", "values": [0.0, 0.8]}]
OUTPUTS = ["summary.run_time_s", "energy_kwh.net_input", "intensity.wh_per_seat_mile", "ledger_residual_kwh"]
CURVES = importlib.util.find_spec("ipeep.curves") is not None and hasattr(
    importlib.import_module("ipeep.curves"), "curve_restrictions")


def column(result, name):
    j = result.columns.index(name)
    return [r[j] for r in result.rows]


def test_real_runs_agree_on_every_executor_and_respond_to_the_overrides(write_plan, base_dir):
    plan = write_plan(AXES, options={"use_curve_speeds": False}, outputs=OUTPUTS)
    serial = run_sweep(plan, base_dir / "serial.csv", executor=InProcessExecutor())
    assert serial.total == 13 and serial.failed == 0
    # the ledger closes in every case (issue 3 tolerance of the TPC: well under 1 kWh)
    assert max(abs(x) for x in column(serial, "ledger_residual_kwh")) < 1e-6
    rows = {(r[2], r[3], r[4]): r for r in serial.rows[1:]}
    energy = serial.columns.index("energy_kwh.net_input")
    run_time = serial.columns.index("summary.run_time_s")
    masses = sorted({k[0] for k in rows})
    for accel in {k[1] for k in rows}:
        for lf in (0.0, 0.8):
            net = [rows[(m, accel, lf)][energy] for m in masses]
            assert net[0] < net[1] < net[2]  # a heavier train needs more energy over the same trip
    slow, fast = sorted({k[1] for k in rows})
    assert rows[(masses[0], fast, 0.0)][run_time] <= rows[(masses[0], slow, 0.0)][run_time]
    with PoolExecutor(2) as pool:
        pooled = run_sweep(plan, base_dir / "pool.csv", executor=pool, chunk_size=3)
    assert pooled.rows == serial.rows
    assert (base_dir / "pool.csv").read_bytes() == (base_dir / "serial.csv").read_bytes()
    if importlib.util.find_spec("distributed") is None:
        pytest.skip("dask.distributed is not installed (pip install 'ipeep[dask]')")
    with DaskExecutor(local_cluster=2) as cluster:
        dasked = run_sweep(plan, base_dir / "dask.csv", executor=cluster, chunk_size=2)
    assert dasked.rows == serial.rows
    assert (base_dir / "dask.csv").read_bytes() == (base_dir / "serial.csv").read_bytes()


@pytest.mark.skipif(not CURVES, reason="ipeep.curves.curve_restrictions is not available yet")
def test_curve_speeds_can_only_slow_the_train(write_plan, base_dir):
    plan = write_plan([{"path": "options.use_curve_speeds", "values": [False, True]}], outputs=OUTPUTS[:1])
    result = run_sweep(plan, base_dir / "r.csv", executor=InProcessExecutor())
    times = dict(zip(column(result, "options.use_curve_speeds"), column(result, "summary.run_time_s"), strict=False))
    assert times[True] >= times[False]


def test_cli_sweep_writes_results_journal_summary_and_json(write_plan, base_dir):
    plan = write_plan(AXES[:1] + [{"path": MASS.replace("empty_mass", "seats"), "values": [60, -1]}],
                      options={"use_curve_speeds": False}, outputs=OUTPUTS[:3])
    out, js, summary = base_dir / "r.parquet", base_dir / "r.json", base_dir / "summary"
    runner = CliRunner()
    res = runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--in-process", "--json", str(js),
                              "--summary", str(summary)])
    assert res.exit_code == 0, res.output
    assert "7 cases on in-process: 7 computed, 0 already in the journal, 3 failed" in res.output
    assert "seats: must be greater than or equal to 0" in res.output
    report = json.loads(js.read_text())
    assert report["cases"] == 7 and report["failed"] == 3
    assert {s["output"] for s in report["summary"]["stats"]} == set(OUTPUTS[:3])
    columns, rows = read_table(out)
    assert columns[:3] == ["case_id", "baseline", MASS] and len(rows) == 7
    assert (summary / f"axis-{MASS}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (summary / "stats.csv").exists() and (summary / "effects.csv").exists()
    assert f"value of {MASS} [ton]" in (summary / "summary.md").read_text()  # the plan's unit, US symbol
    again = runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--in-process"])
    assert again.exit_code == 0 and "0 computed, 7 already in the journal" in again.output
    listed = runner.invoke(app, ["sweep", str(plan), "--dry-run"])  # checks the cases as validate does
    assert listed.exit_code == 2 and "seats: must be greater than or equal to 0" in listed.output
    good = write_plan(AXES[:1], name="good.yaml", options={"use_curve_speeds": False}, outputs=OUTPUTS[:1])
    listed = runner.invoke(app, ["sweep", str(good), "--dry-run"])
    assert listed.exit_code == 0 and f"{len(AXES[0]['values']) + 1} cases" in listed.output
    assert runner.invoke(app, ["sweep", str(plan)]).exit_code == 2  # no output named
    # an output the results do not have: validate and --dry-run refuse it as the sweep does (its baseline case)
    unknown = write_plan(AXES[:1], name="unknown.yaml", options={"use_curve_speeds": False},
                         outputs=[*OUTPUTS[:1], "summary.bogus_s"])
    for args in (["validate", str(unknown)], ["sweep", str(unknown), "--dry-run"],
                 ["sweep", str(unknown), "-o", str(base_dir / "u.csv"), "--in-process"]):
        res = runner.invoke(app, args)
        assert res.exit_code == 2 and "output 'summary.bogus_s'" in res.output and "unknown.yaml" in res.output, \
            (args, res.output)
    assert not (base_dir / "u.csv").exists()
    bad = write_plan([{"path": "trainset.nope", "values": [1]}], name="bad.yaml")
    res = runner.invoke(app, ["sweep", str(bad), "-o", str(base_dir / "b.csv")])
    assert res.exit_code == 2 and "axes.0.path: unknown field" in res.output


def stats_row(output: str, name: str) -> list[str]:
    line = next(line for line in output.splitlines() if name in line)
    return [c.strip() for c in line.replace("│", "|").strip(" |").split("|")]


def test_cli_units_change_the_printed_summary_only(write_plan, base_dir):
    plan = write_plan(AXES[:1], options={"use_curve_speeds": False},
                      outputs=["summary.top_speed_m_per_s", "intensity.wh_per_seat_mile"])
    out, js = base_dir / "r.csv", base_dir / "r.json"
    runner = CliRunner()
    us = runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--in-process", "--units", "us"],
                       env={"COLUMNS": "200"})
    si = runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--in-process", "--units", "si", "--json", str(js)],
                       env={"COLUMNS": "200"})
    assert us.exit_code == 0 and si.exit_code == 0, us.output + si.output
    speeds = column(run_sweep(plan, out, executor=InProcessExecutor()), "summary.top_speed_m_per_s")
    us_row, si_row = stats_row(us.output, "top_speed_m_per_s"), stats_row(si.output, "top_speed_m_per_s")
    assert us_row[1] == "mph" and si_row[1] == "km/h"
    # the baseline column, printed to 4 significant digits: m/s -> mph (/0.44704) and km/h (x 3.6)
    assert float(us_row[-1].replace(",", "")) == pytest.approx(speeds[0] / 0.44704, rel=5e-4)
    assert float(si_row[-1].replace(",", "")) == pytest.approx(speeds[0] * 3.6, rel=5e-4)
    assert stats_row(us.output, "wh_per_seat_mile")[1] == "Wh/seat-mi"
    assert stats_row(si.output, "wh_per_seat_mile")[1] == "Wh/seat-km"
    report = json.loads(js.read_text())  # --json stays SI whatever --units says
    top = next(s for s in report["summary"]["stats"] if s["output"] == "summary.top_speed_m_per_s")
    assert top["baseline"] == speeds[0]
