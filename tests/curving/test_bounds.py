"""Inputs that drive the curving model to an unbounded L/V are refused up front, naming the option or field:
a coupler force beyond any coupler's strength, a centre of gravity above the carbody, a radius below 50 ft, an
overturning vehicle (``ipeep curving`` exits 2 instead of printing infinity)."""

from __future__ import annotations

import copy
import math

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.curving import assess_curving
from ipeep.curving.params import MAX_CARBODY_CG_HEIGHT_M, curving_params_from_model
from ipeep.curving.safety import MAX_COUPLER_FORCE_N
from ipeep.curving.sweep import safety_map
from ipeep.data import path
from ipeep.errors import InputError
from ipeep.io.loader import parse
from ipeep.units import LBF_N, degree_of_curve_to_radius
from tests.curving.conftest import AMFLEET_LIKE

METROLINER = str(path("trainsets/metroliner.yaml"))
RADIUS = degree_of_curve_to_radius(math.radians(2.0))


def _flat(text: str) -> str:
    return " ".join(text.split())


def _field(call) -> str:
    with pytest.raises(InputError) as err:
        call()
    return err.value.problems[0].field


@pytest.mark.parametrize("buff", ["-1e7 lbf", "1e7 lbf", "-1.01e6 lbf", "nan lbf"])
def test_curving_refuses_a_coupler_force_beyond_any_coupler(buff):
    res = CliRunner().invoke(app, ["curving", METROLINER, "--curve", "2 deg", "--speed", "80 mph", "--buff", buff])
    assert res.exit_code == 2, res.output
    assert "--buff" in res.output and "inf" not in res.output.replace("info", "")


def test_the_largest_coupler_force_is_taken():
    res = CliRunner().invoke(app, ["curving", METROLINER, "--curve", "2 deg", "--speed", "80 mph", "--buff",
                                   "-1e6 lbf"])
    assert res.exit_code == 0, res.output


def test_the_api_refuses_the_coupler_force_too(coach):
    assert _field(lambda: assess_curving(coach, RADIUS, 0.0, 30.0, buff_force_n=1.1 * MAX_COUPLER_FORCE_N)) \
        == "buff_force_n"
    assert _field(lambda: assess_curving(coach, RADIUS, 0.0, 30.0, buff_force_n=float("nan"))) == "buff_force_n"
    assert _field(lambda: safety_map(coach, [RADIUS], [0.0], buff_force_n=-2e6 * LBF_N)) == "buff_force_n"


@pytest.mark.parametrize(("radius", "field"), [(1.0, "radius_m"), (float("nan"), "radius_m"), (-5.0, "radius_m")])
def test_the_api_refuses_a_radius_below_50_ft(coach, radius, field):
    assert _field(lambda: assess_curving(coach, radius, 0.0, 10.0)) == field


def test_the_api_refuses_bad_speeds(coach):
    assert _field(lambda: assess_curving(coach, RADIUS, 0.0, float("inf"))) == "speed_m_per_s"
    assert _field(lambda: assess_curving(coach, RADIUS, 0.0, -1.0)) == "speed_m_per_s"
    assert _field(lambda: assess_curving(coach, RADIUS, "4 in", 10.0)) == "superelevation_m"


def test_a_centre_of_gravity_above_the_carbody_is_refused(tmp_path):
    doc = yaml.safe_load(open(METROLINER))
    doc["vehicle_types"]["metroliner"]["suspension"]["carbody_cg_height"] = "20 ft"
    train = tmp_path / "tall.yaml"
    train.write_text(yaml.safe_dump(doc))
    res = CliRunner().invoke(app, ["curving", str(train), "--curve", "2 deg", "--speed", "80 mph"])
    assert res.exit_code == 2, res.output
    assert f"{train}: vehicle_types.metroliner.suspension.carbody_cg_height" in _flat(res.output)


def test_the_cg_bound_is_the_carbody_height_when_stated():
    doc = copy.deepcopy(AMFLEET_LIKE)
    doc["clearance"] = {"width": "10 ft", "height": "1.5 m"}
    doc["suspension"]["carbody_cg_height"] = "1.6 m"
    doc["suspension"]["truck_frame_cg_height"] = "0.5 m"
    assert _field(lambda: curving_params_from_model(parse(doc))) == "suspension.carbody_cg_height"
    doc["suspension"]["carbody_cg_height"] = f"{MAX_CARBODY_CG_HEIGHT_M + 0.1} m"
    doc.pop("clearance")
    assert _field(lambda: curving_params_from_model(parse(doc))) == "suspension.carbody_cg_height"


def test_an_overturning_vehicle_is_refused_naming_the_speed():
    res = CliRunner().invoke(app, ["curving", METROLINER, "--curve", "2 deg", "--speed", "150 mph"])
    assert res.exit_code == 2, res.output
    assert "--speed" in res.output and "overturns" in res.output
    assert "(governing)" not in res.output  # refused before any table is printed


def test_a_route_curve_the_model_refuses_names_the_route_file_and_curve(tmp_path):
    doc = yaml.safe_load(open(path("corridors/nec-washington-new-york.yaml")))
    doc["curves"][0]["radius"] = "1 m"
    doc["curves"][0].pop("degree", None)
    route = tmp_path / "sharp.yaml"
    route.write_text(yaml.safe_dump(doc))
    res = CliRunner().invoke(app, ["curving", METROLINER, "--route", str(route), "--speed", "30 mph"])
    assert res.exit_code == 2, res.output
    assert f"{route}: curves.0" in _flat(res.output)


def test_a_safety_map_with_overturning_points_is_written_without_infinity(tmp_path):
    out = tmp_path / "map.json"
    res = CliRunner().invoke(app, ["curving", METROLINER, "--curve", "2 deg", "--speed", "30 mph", "--buff",
                                   "1e6 lbf", "--sweep", "--json", str(out)])
    assert res.exit_code == 0, res.output
    assert "overturned" in res.output
    import json

    smap = json.loads(out.read_text())["vehicles"][0]["safety_map"]
    assert smap["overturned"] > 0
    assert None in [m for row in smap["margin"] for m in row]
