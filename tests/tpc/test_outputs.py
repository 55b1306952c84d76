"""Outputs of issue 3 item 6-7: station-to-station times, trajectory CSV, JSON keys, SI printing, plots, fig. A-4."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.data import path
from ipeep.tpc import simulate
from ipeep.units import MILE_M
from tests.tpc.conftest import corridor_doc, make, trainset_doc

TRAIN, ROUTE = str(path("trainsets/metroliner.yaml")), str(path("corridors/nec-washington-new-york.yaml"))
STATIONS = [{"name": "A", "position": "0 m"}, {"name": "B", "position": "7000 m", "dwell": "45 s"},
            {"name": "C", "position": "12000 m", "stop": False}, {"name": "D", "position": "16000 m", "dwell": "60 s"},
            {"name": "E", "position": "25000 m"}]


def test_station_to_station_times_and_dwells_add_up_to_the_run_time():
    run = simulate(make(trainset_doc()), make(corridor_doc(25000.0, stations=STATIONS)))
    legs = run.segments()
    assert [(x["from"], x["to"]) for x in legs] == [("A", "B"), ("B", "D"), ("D", "E")]  # C is passed
    assert [x["distance_m"] for x in legs] == [7000.0, 9000.0, 9000.0]
    assert [x["dwell_s"] for x in legs] == [45.0, 60.0, 0.0]
    total = sum(x["running_time_s"] + x["dwell_s"] for x in legs)
    assert total == pytest.approx(run.summary["run_time_s"], rel=1e-12)
    # the legs B-D and D-E are equal in length on level track with the same limits: equal times
    assert legs[1]["running_time_s"] == pytest.approx(legs[2]["running_time_s"], rel=1e-9)


JSON_KEYS = {
    "summary": {"distance_m", "run_time_s", "average_speed_m_per_s", "top_speed_m_per_s", "max_acceleration_m_per_s2",
                "max_deceleration_m_per_s2", "vehicles", "powered_vehicles"},
    "energy_kwh": {"gross_input", "regenerated", "net_input", "auxiliaries", "power_conditioner_losses",
                   "motor_losses", "gear_losses", "dynamic_brake_resistors", "friction_brakes", "aerodynamic",
                   "rolling", "curvature", "potential_energy_reduction", "kinetic_energy_reduction"},
    "intensity": {"kwh_per_car_mile", "wh_per_gross_ton_mile", "average_power_kw", "peak_power_kw"},
}


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    res = CliRunner().invoke(app, ["run", TRAIN, ROUTE, "--civil-only", "--units", "si", "--json", str(d / "r.json"),
                                   "--csv", str(d / "t.csv")])
    assert res.exit_code == 0, res.output
    return res.output, json.loads((d / "r.json").read_text()), list(csv.reader((d / "t.csv").open()))


def test_json_has_every_key_of_the_issue(cli_run):
    _, data, _ = cli_run
    assert {"summary", "energy_kwh", "intensity", "ledger_residual_kwh", "stations"} <= set(data)
    for block, keys in JSON_KEYS.items():
        assert keys <= set(data[block]), keys - set(data[block])
        assert all(isinstance(data[block][k], int | float) for k in keys)
    assert all({"name", "position_m", "arrival_s", "departure_s"} <= set(st) for st in data["stations"])
    assert data["summary"]["distance_m"] / MILE_M == pytest.approx(226.0, abs=0.05)
    e = data["energy_kwh"]
    assert e["net_input"] == pytest.approx(e["gross_input"] - e["regenerated"], rel=1e-12)


def test_csv_has_the_trajectory_with_units_in_the_header(cli_run):
    _, data, rows = cli_run
    assert rows[0] == ["position_m", "time_s", "speed_m_per_s", "acceleration_m_per_s2", "effort_n", "power_w",
                       "energy_j"]
    body = np.array(rows[1:], dtype=float)
    assert body[-1, 1] == pytest.approx(data["summary"]["run_time_s"], rel=1e-12)
    assert body[-1, 6] / 3.6e6 == pytest.approx(data["energy_kwh"]["net_input"], rel=1e-9)
    assert np.all(np.diff(body[:, 0]) >= 0) and np.all(np.diff(body[:, 1]) >= 0)


def test_si_printing(cli_run):
    out, data, _ = cli_run
    text = " ".join(out.split())
    assert f"{data['summary']['distance_m'] / 1e3:.1f} km" in text
    assert "km/h" in text and "mph" not in text
    assert "Station to station" in text and "Washington" in text


def test_plots_show_restrictions_stations_power_and_figure_a4(tmp_path):
    from ipeep.tpc import plots

    run = simulate(make(trainset_doc()), make(corridor_doc(25000.0, stations=STATIONS)))
    written = plots.write_plots(run, tmp_path, units="si")
    assert sorted(p.name for p in written) == ["capability.png", "energy.png", "power.png", "speed.png"]
    speed = plots.plot_speed(run, units="si")
    labels = [ln.get_label() for ln in speed.get_lines()]
    limit = speed.get_lines()[labels.index(f"{run.summary['train']}: speed limit")]
    assert limit.get_ydata().max() == pytest.approx(40.0 * 3.6)  # km/h
    assert {t.get_text() for t in speed.texts} == {"A", "B", "D", "E"}  # the stops
    power = plots.plot_power(run).get_lines()[0]
    assert power.get_ydata().max() == pytest.approx(run.trajectory.power_w.max() / 1e3)
    effort_ax, accel_ax = plots.plot_capability(run, units="si").axes
    assert effort_ax.get_lines()[0].get_ydata()[0] == pytest.approx(200.0)  # 200 kN at standstill
    energy = plots.plot_energy(run)
    widths = {round(p.get_width(), 9) for p in energy.patches}
    assert round(run.energy["aerodynamic"], 9) in widths


def test_capability_curves_are_worked_out_on_access_and_pickle_as_a_dict():
    import pickle

    train, corridor = make(trainset_doc()), make(corridor_doc())
    first, again = simulate(train, corridor), simulate(train, corridor)
    assert first.capability._curves is None  # nothing built until a curve is read
    plain = pickle.loads(pickle.dumps(first.capability))
    assert type(plain) is dict and list(plain) == list(first.capability)
    for name, column in first.capability.items():
        assert np.array_equal(plain[name], column) and np.array_equal(again.capability[name], column)
        assert again.capability[name] is not column  # each run its own arrays
    assert first.capability["speed_m_per_s"][-1] == pytest.approx(1.1 * first.summary["top_speed_m_per_s"])


def test_level_tangent_capability_is_figure_a4():
    # test EMU: 200 t, 200 kN to 25 m/s then 5 MW / v; R = 2000 + 30 v + 5 v^2; no rotating mass
    run = simulate(make(trainset_doc()), make(corridor_doc()))
    c = run.capability
    v = c["speed_m_per_s"]
    f = np.minimum(200e3, 5e6 / np.maximum(v, 1e-9))
    assert c["tractive_effort_n"] == pytest.approx(f, rel=1e-3)  # table on a 0.05 m/s grid, linear between
    assert c["acceleration_m_per_s2"] == pytest.approx((f - 2000 - 30 * v - 5 * v * v) / 200e3, rel=2e-3, abs=1e-9)
    assert c["deceleration_m_per_s2"] == pytest.approx(np.full_like(v, 1.0))  # service rate, brake = rate x mass
