"""simulate and ``ipeep run`` refuse bad arguments with an InputError naming the parameter (or option), never a
TypeError/ValueError/AttributeError, a NaN in the result or a silently ignored value."""

from __future__ import annotations

import math

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.data import path
from ipeep.errors import InputError
from ipeep.io.loader import load
from ipeep.restrictions import SpeedRestriction
from ipeep.tpc import simulate
from tests.tpc.conftest import corridor_doc, make, trainset_doc
from tests.tpc.test_cli import _app

TRAIN, ROUTE = str(path("trainsets/f40ph-amfleet.yaml")), str(path("corridors/la-san-diego.yaml"))


@pytest.fixture(scope="module")
def pair():
    return make(trainset_doc()), make(corridor_doc(5000.0))


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"coast_ratio": math.nan}, "coast_ratio"),
    ({"coast_ratio": math.inf}, "coast_ratio"),
    ({"coast_ratio": -0.1}, "coast_ratio"),
    ({"coast_ratio": 1.5}, "coast_ratio"),
    ({"coast_ratio": "0.5"}, "coast_ratio"),
    ({"max_acceleration_m_per_s2": math.nan}, "max_acceleration_m_per_s2"),
    ({"max_acceleration_m_per_s2": 0}, "max_acceleration_m_per_s2"),
    ({"max_acceleration_m_per_s2": -1.0}, "max_acceleration_m_per_s2"),
    ({"service_deceleration_m_per_s2": 0}, "service_deceleration_m_per_s2"),
    ({"service_deceleration_m_per_s2": -1}, "service_deceleration_m_per_s2"),
    ({"service_deceleration_m_per_s2": math.inf}, "service_deceleration_m_per_s2"),
    ({"cruise_speed_m_per_s": math.nan}, "cruise_speed_m_per_s"),
    ({"cruise_speed_m_per_s": 0.0}, "cruise_speed_m_per_s"),
    ({"step_s": "2"}, "step_s"),
    ({"step_s": None}, "step_s"),
    ({"step_s": math.nan}, "step_s"),
    ({"step_s": True}, "step_s"),
    ({"load_factor": "0.5"}, "load_factor"),
    ({"load_factor": math.nan}, "load_factor"),
    ({"load_factor": 2.0}, "load_factor"),
    ({"mode": "time_allowance", "target_run_time_s": "3 h"}, "target_run_time_s"),
    ({"mode": "time_allowance", "target_run_time_s": math.nan}, "target_run_time_s"),
    ({"mode": "time_allowance", "target_run_time_s": math.inf}, "target_run_time_s"),
    ({"mode": "time_allowance"}, "target_run_time_s"),
    ({"mode": 3}, "mode"),
    ({"restrictions": [1, 2]}, "restrictions.0"),
    ({"restrictions": "civil"}, "restrictions"),
    ({"restrictions": 5}, "restrictions"),
])
def test_bad_arguments_name_the_parameter(pair, kwargs, field):
    with pytest.raises(InputError) as err:
        simulate(*pair, **kwargs)
    assert [p.field for p in err.value.problems] == [field]


def test_wrong_objects_for_the_train_and_route_are_named(pair):
    train, route = pair
    with pytest.raises(InputError, match="swapped") as err:
        simulate(route, train)
    assert err.value.problems[0].field == "trainset"
    with pytest.raises(InputError, match=r"expected a Corridor, not str 'la-san-diego'.*ipeep\.load") as err:
        simulate(train, "la-san-diego")
    assert err.value.problems[0].field == "corridor"
    with pytest.raises(InputError) as err:
        simulate(None, route)
    assert err.value.problems[0].field == "trainset"


def test_valid_arguments_of_other_types_give_the_same_run(pair):
    """Whole numbers, numpy scalars and tuples of restrictions are accepted and change nothing."""
    import numpy as np

    base = simulate(*pair, step_s=2.0, coast_ratio=0.5, restrictions=[])
    same = simulate(*pair, step_s=np.float64(2), coast_ratio=np.float32(0.5), restrictions=())
    assert same.summary["run_time_s"] == base.summary["run_time_s"]
    assert same.energy == base.energy
    limited = simulate(*pair, restrictions=(SpeedRestriction(1000.0, 2000.0, 10.0, "works"),))
    assert limited.summary["run_time_s"] > base.summary["run_time_s"]


@pytest.mark.parametrize("value", ["nan", "inf", "-1", "2"])
def test_run_refuses_a_coast_ratio_outside_0_1(value):
    res = CliRunner().invoke(_app(), ["run", TRAIN, ROUTE, f"--coast-ratio={value}"])
    assert res.exit_code == 2, res.output
    assert "--coast-ratio" in res.output


@pytest.mark.parametrize(("args", "option"), [(["--step", "nan"], "--step"),
                                              (["--load-factor", "nan"], "--load-factor"),
                                              (["--target-time", "3 h"], "--target-time"),
                                              (["--mode", "time-allowance", "--target-time", "3 h",
                                                "--coast-ratio", "0.5"], "--coast-ratio")])
def test_run_refuses_bad_or_ignored_options(args, option):
    res = CliRunner().invoke(_app(), ["run", TRAIN, ROUTE, *args])
    assert res.exit_code == 2, res.output
    assert option in res.output


def _corridor_file(tmp_path, **change):
    doc = yaml.safe_load(open(ROUTE))
    doc.update(change)
    out = tmp_path / "route.yaml"
    out.write_text(yaml.safe_dump(doc))
    return out


def test_run_names_the_route_file_of_a_problem_found_while_running(tmp_path):
    doc = yaml.safe_load(open(ROUTE))
    limits = [dict(doc["speed_limits"][0], speed="0 mph"), *doc["speed_limits"][1:]]
    route = _corridor_file(tmp_path, speed_limits=limits)
    res = CliRunner().invoke(_app(), ["run", TRAIN, str(route)])
    assert res.exit_code == 2, res.output  # a zero limit is refused with the file, before any run
    assert f"{route}" in res.output and "speed_limits.0.speed" in " ".join(res.output.split())
    assert CliRunner().invoke(_app(), ["validate", str(route)]).exit_code == 2
    steep = _corridor_file(tmp_path, elevation=[{"position": "0 mi", "elevation": "0 ft"},
                                                {"position": "0.1 mi", "elevation": "528 ft"},
                                                {"position": "127.9 mi", "elevation": "528 ft"}])
    res = CliRunner().invoke(_app(), ["run", TRAIN, str(steep)])
    assert res.exit_code == 2, res.output
    assert f"{steep}: the train stalls" in " ".join(res.output.split())


def test_run_names_the_train_file_of_a_problem_with_the_train(tmp_path):
    doc = yaml.safe_load(open(TRAIN))
    doc["braking"] = dict(doc["braking"], electric_brake="regenerative")  # on a diesel: refused by the model
    train = tmp_path / "train.yaml"
    train.write_text(yaml.safe_dump(doc))
    try:
        load(train)
    except InputError:
        pytest.skip("the schema refuses it already")
    res = CliRunner().invoke(_app(), ["run", str(train), ROUTE])
    assert res.exit_code == 2, res.output
    assert f"{train}: braking.electric_brake" in " ".join(res.output.split())


@pytest.mark.parametrize("limit", [SpeedRestriction(1000.0, 2000.0, math.nan, "x"),
                                   SpeedRestriction(math.inf, 2000.0, 10.0, "x"),
                                   SpeedRestriction(1000.0, 2000.0, -1.0, "x"),
                                   SpeedRestriction(1000.0, 2000.0, "10", "x")])
def test_a_restriction_with_bad_numbers_is_named(pair, limit):
    ok = SpeedRestriction(100.0, 200.0, 20.0, "fine")
    with pytest.raises(InputError) as err:
        simulate(*pair, restrictions=[ok, limit])
    assert [p.field for p in err.value.problems] == ["restrictions.1"]
