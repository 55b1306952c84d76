"""``ipeep curve-speeds`` through the real application: several trains, SI JSON and CSV, exit 2 on bad input."""

from __future__ import annotations

import csv
import json

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.curves.table import curve_table
from ipeep.io.loader import load
from ipeep.units import INCH_M
from tests.curves.conftest import CURVES, TILT, VEHICLE, corridor_doc_with, trainset_doc_with, vehicle_doc


@pytest.fixture
def files(tmp_path):
    paths = {}
    for name, doc in (("passive.yaml", trainset_doc_with(VEHICLE, name="Passive")),
                      ("tilt.yaml", trainset_doc_with(vehicle_doc(tilt=TILT), name="Tilt")),
                      ("bare.yaml", trainset_doc_with(None, name="Bare")),
                      ("route.yaml", corridor_doc_with(CURVES))):
        path = tmp_path / name
        path.write_text(yaml.safe_dump(doc), encoding="utf-8")
        paths[name] = path
    return paths


def test_table_printed_with_flag_and_json_csv(files, tmp_path):
    out_json, out_csv = tmp_path / "out.json", tmp_path / "out.csv"
    result = CliRunner().invoke(app, ["curve-speeds", str(files["passive.yaml"]), str(files["tilt.yaml"]),
                                      str(files["route.yaml"]), "--json", str(out_json), "--csv", str(out_csv)],
                                terminal_width=200)
    assert result.exit_code == 0, result.output
    assert "Passive / MU car" in result.output and "Tilt / MU car" in result.output
    assert "*" in result.output and "Lowest restrictive speed" in result.output
    assert "Hell Gate" in result.output
    data = json.loads(out_json.read_text())
    assert len(data["vehicles"]) == 2 and len(data["restrictions"]) == 3
    assert data["curves"][0]["limiting_vehicle"] == "Passive / MU car"
    rows = list(csv.DictReader(out_csv.open()))
    assert len(rows) == 6 and float(rows[0]["radius_m"]) > 0


def test_units_and_limit_options(files, tmp_path):
    out = tmp_path / "strict.json"
    result = CliRunner().invoke(app, ["curve-speeds", str(files["tilt.yaml"]), str(files["route.yaml"]),
                                      "--units", "si", "--limit", "8.25in", "--json", str(out)],
                                terminal_width=200)
    assert result.exit_code == 0, result.output
    assert "km/h" in result.output and "R m" in result.output and "E mm" in result.output
    assert json.loads(out.read_text())["load_vector_limit_m"] == pytest.approx(8.25 * 0.0254)


def test_bad_input_exits_2(files):
    runner = CliRunner()
    swapped = runner.invoke(app, ["curve-speeds", str(files["route.yaml"]), str(files["passive.yaml"])])
    assert swapped.exit_code == 2
    assert "corridor" in swapped.output or "trainset" in swapped.output
    alone = runner.invoke(app, ["curve-speeds", str(files["route.yaml"])])
    assert alone.exit_code == 2


def test_several_trains_json_and_csv_carry_every_speed_and_the_lowest(files, tmp_path):
    out_json, out_csv = tmp_path / "all.json", tmp_path / "all.csv"
    paths = [files["passive.yaml"], files["tilt.yaml"], files["bare.yaml"]]
    result = CliRunner().invoke(app, ["curve-speeds", *map(str, paths), str(files["route.yaml"]), "--json",
                                      str(out_json), "--csv", str(out_csv)], terminal_width=220)
    assert result.exit_code == 0, result.output
    table = curve_table([load(p) for p in paths], load(files["route.yaml"]))
    data = json.loads(out_json.read_text())
    assert [v["name"] for v in data["vehicles"]] == ["Passive / MU car", "Tilt / MU car", "Bare / MU car"]

    def leaves(obj, key=""):
        if isinstance(obj, dict):
            for k, v in obj.items():
                yield from leaves(v, k)
        elif isinstance(obj, list):
            for v in obj:
                yield from leaves(v, key)
        elif isinstance(obj, float):
            yield key

    # every number is SI with its unit in the key (g_max is in g, as the option)
    assert set(leaves(data)) and all(k.endswith(("_m", "_m_per_s", "_deg")) or k == "g_max" for k in leaves(data))
    assert data["effective_gauge_m"] == pytest.approx(60 * INCH_M)
    rows = list(csv.DictReader(out_csv.open()))
    assert len(rows) == 9
    for j, curve in enumerate(data["curves"]):
        # sec. B.5 columns: U = 0, 3, 6 in speeds (eq. B-1), the track speed, and per vehicle the one-third
        # rule, the passenger acceleration and the limiting speed with its criterion
        for k, u in enumerate((0, 3, 6)):
            assert curve[f"unbalance_{u}in_speed_m_per_s"] == pytest.approx(table.unbalance_speeds_m_per_s[k, j])
        per = curve["vehicles"]
        for i, entry in enumerate(per):
            assert entry["one_third_rule_speed_m_per_s"] == (
                None if i == 2 else pytest.approx(table.one_third_speed_m_per_s[i, j]))
            assert entry["passenger_acceleration_speed_m_per_s"] == (
                None if i == 2 else pytest.approx(table.passenger_speed_m_per_s[i, j]))
        # the lowest per curve over the three trains, and the restriction handed to the TPC
        lowest = min(e["limiting_speed_m_per_s"] for e in per)
        assert curve["limiting_speed_m_per_s"] == pytest.approx(lowest, rel=1e-15)
        assert data["restrictions"][j]["speed_m_per_s"] == pytest.approx(lowest, rel=1e-15)
        who = [e["vehicle"] for e in per if e["limiting_speed_m_per_s"] == lowest]
        assert curve["limiting_vehicle"] in who
        # the CSV rows of the curve say the same, with the lowest flagged once
        mine = [r for r in rows if int(r["curve"]) == j]
        assert [int(r["lowest_of_curve"]) for r in mine].count(1) == 1
        flagged = next(r for r in mine if r["lowest_of_curve"] == "1")
        assert float(flagged["limiting_speed_m_per_s"]) == pytest.approx(lowest, rel=1e-12)
        assert flagged["limiting_criterion"] == curve["limiting_criterion"]
        for r, e in zip(mine, per, strict=True):
            assert float(r["unbalance_3in_speed_m_per_s"]) == pytest.approx(curve["unbalance_3in_speed_m_per_s"])
            for key in ("one_third_rule_speed_m_per_s", "passenger_acceleration_speed_m_per_s",
                        "limiting_speed_m_per_s"):
                assert (None if r[key] == "" else pytest.approx(float(r[key]), rel=1e-12)) == e[key]
    # the train without a suspension block is held to its unbalance speed (and the track's)
    assert {c["vehicles"][2]["limiting_criterion"] for c in data["curves"]} <= {"unbalance", "track"}


@pytest.mark.parametrize("change", [{"radius": "0 m"}, {"radius": "-50 m"}, {"superelevation": "61 in"}])
def test_bad_curves_exit_2(files, tmp_path, change):
    curves = [dict(c) for c in CURVES]
    if "radius" in change:
        curves[1].pop("degree")
    curves[1].update(change)
    path = tmp_path / "bad-route.yaml"
    path.write_text(yaml.safe_dump(corridor_doc_with(curves)), encoding="utf-8")
    result = CliRunner().invoke(app, ["curve-speeds", str(files["passive.yaml"]), str(path)])
    assert result.exit_code == 2, result.output
    assert ("radius" in result.output) or ("superelevation" in result.output)


def test_an_unsettled_roll_iteration_names_the_vehicle_its_suspension_field_and_the_real_change(tmp_path):
    # springs 2 mm apart: the carbody roll iteration of appendix B does not settle; the fault is in the train's
    # suspension (its file and field), not in the corridor, and the message gives the change left (not 0.00 mph)
    from ipeep.data import bundled_files

    doc = yaml.safe_load(bundled_files()["trainsets/metroliner.yaml"].read_text())
    doc["vehicle_types"]["metroliner"]["suspension"]["primary"]["vertical_spring_half_spacing"] = "0.001 m"
    train = tmp_path / "soft.yaml"
    train.write_text(yaml.safe_dump(doc, sort_keys=False))
    res = CliRunner().invoke(app, ["curve-speeds", str(train), "nec-washington-new-york"])
    said = " ".join(res.output.split())
    assert res.exit_code == 2, said
    assert f"{train}: vehicle_types.metroliner.suspension: " in said and "Metroliner powered coach in curve" in said
    change = float(said.split("speeds still change by ")[1].split(" mph")[0])
    assert change > 0.5, said  # more than the tolerance, or the iteration would have stopped
