"""``ipeep curving`` through the real application: the corridor form at the train's speeds, SI JSON, exit 2."""

from __future__ import annotations

import copy
import json
import math

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.curves import curve_table
from ipeep.curving import assess_curving
from ipeep.io.loader import parse
from ipeep.units import INCH_M, MPH_M_PER_S
from tests.conftest import CORRIDOR, TRAINSET
from tests.curving.conftest import AMFLEET_LIKE

CURVES = [
    {"name": "fast", "start": "1 mi", "end": "1.2 mi", "degree": "0.5 deg", "superelevation": "2 in"},
    {"name": "civil", "start": "4.2 mi", "end": "4.4 mi", "degree": "1 deg", "superelevation": "3 in"},
    {"name": "sharp", "start": "7 mi", "end": "7.2 mi", "degree": "6 deg", "superelevation": "5 in"},
    {"name": "posted", "start": "9 mi", "end": "9.1 mi", "radius": "900 m", "superelevation": "4 in",
     "speed": "55 mph"},
]


def _trainset_doc(**vehicle_changes) -> dict:
    doc = copy.deepcopy(TRAINSET)
    car = doc["vehicle_types"]["car"]
    car["suspension"] = copy.deepcopy(AMFLEET_LIKE["suspension"])
    car.update(vehicle_changes)
    doc["max_speed"] = "100 mph"
    return doc


@pytest.fixture
def files(tmp_path):
    route = copy.deepcopy(CORRIDOR)
    route["curves"] = CURVES
    route["max_speed"] = "110 mph"
    docs = {"train.yaml": _trainset_doc(), "route.yaml": route, "coach.yaml": AMFLEET_LIKE}
    bare = copy.deepcopy(AMFLEET_LIKE)
    del bare["suspension"]
    docs["bare.yaml"] = bare
    out = {}
    for name, doc in docs.items():
        out[name] = tmp_path / name
        out[name].write_text(yaml.safe_dump(doc), encoding="utf-8")
    return out


def _si_keys(obj, path=""):
    """Every numeric key of a JSON tree that carries a quantity has a unit suffix."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _si_keys(v, f"{path}.{k}")
    elif isinstance(obj, list):
        for v in obj:
            yield from _si_keys(v, path)
    else:
        yield path, obj


def test_corridor_form_runs_every_curve_at_the_trains_speed(files, tmp_path):
    out = tmp_path / "route.json"
    result = CliRunner().invoke(app, ["curving", str(files["train.yaml"]), "--route", str(files["route.yaml"]),
                                      "--json", str(out), "--units", "si"], terminal_width=200)
    assert result.exit_code == 0, result.output
    assert "km/h" in result.output
    rows = json.loads(out.read_text())["vehicles"][0]["curves"]
    assert [r["curve"] for r in rows] == [c["name"] for c in CURVES]
    train, route = parse(yaml.safe_load(files["train.yaml"].read_text())), parse(
        yaml.safe_load(files["route.yaml"].read_text()))
    table = curve_table([train], route)
    # independent expectation per curve: the appendix-B speed (what the TPC runs), the 60-mph civil limit over
    # 4-5 mi, the 110-mph line and the 100-mph train maximum, whichever is lowest
    expected = [min(table.lowest_speed_m_per_s[0], 100 * MPH_M_PER_S),
                min(table.lowest_speed_m_per_s[1], 60 * MPH_M_PER_S),
                table.lowest_speed_m_per_s[2], table.lowest_speed_m_per_s[3]]
    assert [r["speed_m_per_s"] for r in rows] == pytest.approx(expected, rel=1e-12)
    assert rows[0]["speed_set_by"] == "train maximum speed"  # 0.5-deg curve: faster than the train
    assert rows[1]["speed_set_by"].startswith("civil limit")
    assert rows[3]["speed_set_by"] == "curve speed (track)" and rows[3]["speed_m_per_s"] == \
        pytest.approx(55 * MPH_M_PER_S, rel=1e-12)
    # each row is the assessment at that speed, with the trainset's passenger load
    vehicle = train.vehicle_types["car"]
    for row, c in zip(rows, route.curves, strict=True):
        a = assess_curving(vehicle, c.radius_m, c.superelevation, row["speed_m_per_s"], corridor=route,
                           load_factor=train.operation.load_factor)
        assert row["unbalance_m"] == pytest.approx(a.unbalance_m, rel=1e-12, abs=1e-15)
        assert [x["utilisation"] for x in row["criteria"]] == pytest.approx(
            [x.utilisation for x in a.criteria], rel=1e-9)
        assert row["verdict"] == a.verdict
    numeric = [(k, v) for k, v in _si_keys(rows) if isinstance(v, float)]
    units = ("_m", "_n", "_m_per_s", "_rad", "_pa", "_s", "l_over_v", "load_ratio", "utilisation", "margin",
             "value", "limit", "creep_scale", "relative")
    odd = {k for k, _ in numeric if not (k.endswith(units) or ".truck_side_l_over_v." in k)}
    assert numeric and not odd, odd


def test_given_speed_overrides_the_trains(files, tmp_path):
    out = tmp_path / "given.json"
    result = CliRunner().invoke(app, ["curving", str(files["coach.yaml"]), "--route", str(files["route.yaml"]),
                                      "--speed", "40 mph", "--json", str(out)])
    assert result.exit_code == 0, result.output
    rows = json.loads(out.read_text())["vehicles"][0]["curves"]
    assert all(r["speed_m_per_s"] == pytest.approx(40 * MPH_M_PER_S, rel=1e-12) for r in rows)
    assert {r["speed_set_by"] for r in rows} == {"given"}


def test_single_curve_json_is_si(files, tmp_path):
    out = tmp_path / "one.json"
    result = CliRunner().invoke(app, ["curving", str(files["coach.yaml"]), "--curve", "875 m", "--superelevation",
                                      "100 mm", "--speed", "130 km/h", "--json", str(out), "--units", "si"])
    assert result.exit_code == 0, result.output
    a = json.loads(out.read_text())["vehicles"][0]["assessment"]
    assert a["radius_m"] == pytest.approx(875.0) and a["superelevation_m"] == pytest.approx(0.1)
    assert a["speed_m_per_s"] == pytest.approx(130 / 3.6, rel=1e-12)
    # eq. (B-1) inverted by hand: U = G sin(atan(V^2/(R g))) - E with G = 60 in
    x = (130 / 3.6) ** 2 / (875.0 * 9.80665)
    assert a["unbalance_m"] == pytest.approx(60 * INCH_M * x / math.sqrt(1 + x * x) - 0.1, rel=1e-9)


@pytest.mark.parametrize("args", [
    ["--curve", "0 m", "--speed", "50 mph"],  # zero radius
    ["--curve", "-300 m", "--speed", "50 mph"],  # negative radius
    ["--curve", "0 deg", "--speed", "50 mph"],  # zero degree of curve
    ["--curve", "2 deg", "--superelevation", "61 in", "--speed", "50 mph"],  # beyond the 60-in gauge
    ["--curve", "2 deg", "--speed", "-5 mph"],  # negative speed
    ["--curve", "2 deg", "--speed", "50 kg"],  # not a speed
])
def test_bad_curve_input_exits_2(files, args):
    result = CliRunner().invoke(app, ["curving", str(files["coach.yaml"]), *args])
    assert result.exit_code == 2, result.output


def test_vehicle_without_suspension_exits_2(files, tmp_path):
    result = CliRunner().invoke(app, ["curving", str(files["bare.yaml"]), "--curve", "2 deg", "--speed", "50 mph"])
    assert result.exit_code == 2 and "suspension" in result.output
    train = tmp_path / "bare-train.yaml"
    train.write_text(yaml.safe_dump(copy.deepcopy(TRAINSET)), encoding="utf-8")
    result = CliRunner().invoke(app, ["curving", str(train), "--route", str(files["route.yaml"])])
    assert result.exit_code == 2 and "suspension" in result.output


def test_route_with_superelevation_beyond_the_gauge_exits_2(files, tmp_path):
    route = yaml.safe_load(files["route.yaml"].read_text())
    route["curves"][2]["superelevation"] = "61 in"
    path = tmp_path / "bad-route.yaml"
    path.write_text(yaml.safe_dump(route), encoding="utf-8")
    result = CliRunner().invoke(app, ["curving", str(files["train.yaml"]), "--route", str(path)])
    assert result.exit_code == 2, result.output
    assert "superelevation" in result.output


def test_a_wheel_too_small_for_the_contact_model_names_its_diameter(tmp_path):
    # a 0.01 in wheel makes a contact ellipse outside Kalker's table: the message named the internal a_over_b
    from ipeep.data import bundled_files

    text = bundled_files()["trainsets/metroliner.yaml"].read_text()
    assert "wheel_diameter: 36 in" in text
    train = tmp_path / "tiny-wheels.yaml"
    train.write_text(text.replace("wheel_diameter: 36 in", "wheel_diameter: 0.01 in", 1))
    res = CliRunner().invoke(app, ["curving", str(train), "--route", "nec-washington-new-york"])
    said = " ".join(res.output.split())
    assert res.exit_code == 2, said
    assert f"{train}: vehicle_types.metroliner.wheel_diameter: " in said and "Kalker's table" in said, said
