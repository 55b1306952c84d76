"""``ipeep compare TRAIN... ROUTE`` and :func:`ipeep.compare` (issue 16 item 4): the same runs as ``ipeep run``,
one table, overlaid plots, constant-step CSV and a workbook."""

from __future__ import annotations

import csv
import json

import numpy as np
import openpyxl
import pytest
from typer.testing import CliRunner

import ipeep
from ipeep.cli import app
from ipeep.comparison import compare
from ipeep.curves import curve_restrictions
from ipeep.data import bundled_files

FILES = bundled_files()
runner = CliRunner()


def test_compare_runs_each_train_as_ipeep_run_does():
    route = ipeep.load(FILES["corridors/la-san-diego.yaml"])
    trains = [ipeep.load(FILES[f"trainsets/{n}.yaml"]) for n in ("f40ph-amfleet", "lrc")]
    result = compare(trains, route)
    for ts, run in zip(trains, result.runs, strict=True):
        alone = ipeep.simulate(ts, route, restrictions=curve_restrictions(ts, route))
        assert run.summary["run_time_s"] == alone.summary["run_time_s"]
    df = result.to_frame()
    assert list(df.index) == ["F40PH + Amfleet", "LRC"]
    assert df["run_time_difference_s"].iloc[0] == 0.0
    assert df["run_time_difference_s"].iloc[1] == pytest.approx(df["run_time_s"].iloc[1] - df["run_time_s"].iloc[0])
    assert df.attrs["units"]["run_time_s"] == "s"
    twice = compare([trains[0], trains[0]], route)
    assert twice.labels == ("F40PH + Amfleet", "F40PH + Amfleet (2)")


def test_compare_cli_writes_table_csv_workbook_and_plots(tmp_path):
    res = runner.invoke(app, ["compare", "f40ph-amfleet", "lrc", "la-san-diego", "--json", str(tmp_path / "c.json"),
                              "--csv", str(tmp_path / "c.csv"), "--every", "100 m", "--xlsx", str(tmp_path / "c.xlsx"),
                              "--plot", str(tmp_path / "plots")])
    assert res.exit_code == 0, res.output
    assert "LRC" in res.output and "difference" in res.output
    data = json.loads((tmp_path / "c.json").read_text())
    assert [r["train"] for r in data["table"]] == ["F40PH + Amfleet", "LRC"]
    rows = list(csv.DictReader((tmp_path / "c.csv").open()))
    first = [r for r in rows if r["train"] == "F40PH + Amfleet"]
    x = np.array([float(r["position_m"]) for r in first])
    assert np.allclose(np.diff(x[:-1]), 100.0)
    assert float(first[-1]["time_s"]) == pytest.approx(data["runs"][0]["summary"]["run_time_s"])
    wb = openpyxl.load_workbook(tmp_path / "c.xlsx")
    assert wb.sheetnames == ["Comparison", "F40PH + Amfleet", "LRC"]
    assert {p.name for p in (tmp_path / "plots").iterdir()} >= {"profile.png", "stringline.png", "time_gap.png"}


def test_an_electric_train_has_no_fuel_figure_in_the_json_table_and_frame(tmp_path):
    # the electric trains of the NEC burn no fuel (and ``--json`` refused the NaN standing for it)
    res = runner.invoke(app, ["compare", "metroliner", "tgv-pse", "nec-washington-new-york", "--json",
                              str(tmp_path / "c.json")])
    assert res.exit_code == 0, res.output
    table = json.loads((tmp_path / "c.json").read_text())["table"]
    assert [r["fuel_gallons"] for r in table] == [None, None]
    assert table[1]["net_input_difference_percent"] == pytest.approx(
        100 * (table[1]["net_input_kwh"] / table[0]["net_input_kwh"] - 1))
    df = compare([ipeep.load(FILES["trainsets/metroliner.yaml"]), ipeep.load(FILES["trainsets/f40ph-amfleet.yaml"])],
                 ipeep.load(FILES["corridors/nec-washington-new-york.yaml"]), civil_only=True).to_frame()
    assert df["fuel_gallons"].dtype == float and np.isnan(df["fuel_gallons"].iloc[0])
    assert df["fuel_gallons"].iloc[1] > 0 and df.attrs["units"]["fuel_gallons"] == "US gal"


@pytest.mark.parametrize("args", [["la-san-diego"], ["lrc", "la-san-diego", "--every", "5 kg"],
                                  ["la-san-diego", "lrc"]])
def test_compare_bad_input_exits_2(args):
    assert runner.invoke(app, ["compare", *args]).exit_code == 2
