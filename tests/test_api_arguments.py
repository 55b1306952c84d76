"""The public entry points refuse wrong arguments with an InputError naming the argument (never a TypeError or
AttributeError from pathlib or a missing attribute), and the commands that run a train on a route name the file
of a problem the models find while running."""

from __future__ import annotations

import pytest
import yaml
from typer.testing import CliRunner

import ipeep
from ipeep.cli import app
from ipeep.comparison import compare
from ipeep.data import path
from ipeep.errors import InputError
from ipeep.io.loader import load
from ipeep.io.study import load_study
from ipeep.review.build import build_document
from ipeep.review.process import review_study

TRAIN, ROUTE = path("trainsets/f40ph-amfleet.yaml"), path("corridors/la-san-diego.yaml")


@pytest.fixture(scope="module")
def pair():
    return load(TRAIN), load(ROUTE)


def _field(call) -> str:
    with pytest.raises(InputError) as err:
        call()
    return err.value.problems[0].field


@pytest.mark.parametrize("arg", [None, 123, b"path", {}, "", 1.5])
def test_load_names_a_bad_path_argument(arg):
    assert _field(lambda: load(arg)) == "path"
    assert _field(lambda: load_study(arg)) == "path"


def test_load_names_a_bad_model_argument():
    assert _field(lambda: load(TRAIN, model=3)) == "model"


def test_compare_names_its_bad_arguments(pair):
    train, route = pair
    assert _field(lambda: compare(train, route)) == "trainsets"
    assert _field(lambda: compare("f40ph", route)) == "trainsets"
    assert _field(lambda: compare([], route)) == "trainsets"
    assert _field(lambda: compare([train, route], route)) == "trainsets.1"
    assert _field(lambda: compare([train], "la-san-diego")) == "corridor"
    assert _field(lambda: compare([train], route, step_s="2")) == "step_s"
    assert _field(lambda: compare([train], route, load_factor=float("nan"))) == "load_factor"


@pytest.mark.parametrize("arg", [None, "la-san-diego", 3])
def test_review_study_needs_a_loaded_study(arg, pair):
    assert _field(lambda: review_study(arg)) == "loaded"
    assert _field(lambda: review_study(pair[0])) == "loaded"


def test_review_study_names_bad_candidates():
    loaded = load_study(path("studies/la-san-diego.yaml"))
    assert _field(lambda: review_study(loaded, candidates="tgv")) == "candidates"


def test_build_document_needs_a_review():
    assert _field(lambda: build_document(None)) == "review"
    assert _field(lambda: ipeep.review.build.build_document("x")) == "review"


def _route(tmp_path, **change):
    doc = yaml.safe_load(ROUTE.read_text())
    doc.update(change)
    out = tmp_path / "route.yaml"
    out.write_text(yaml.safe_dump(doc))
    return out


def _steep(tmp_path):
    return _route(tmp_path, elevation=[{"position": "0 mi", "elevation": "0 ft"},
                                       {"position": "0.1 mi", "elevation": "528 ft"},
                                       {"position": "127.9 mi", "elevation": "528 ft"}])


def _flat(output: str) -> str:
    return " ".join(output.split())


def test_compare_names_the_route_file_and_the_train_of_a_stall(tmp_path):
    steep = _steep(tmp_path)
    res = CliRunner().invoke(app, ["compare", str(TRAIN), "turboliner", str(steep)])
    assert res.exit_code == 2, res.output
    assert f"{steep}: running 'F40PH + Amfleet': the train stalls" in _flat(res.output)


def test_compare_names_the_train_file_of_a_problem_with_the_train(tmp_path):
    doc = yaml.safe_load(TRAIN.read_text())
    doc["braking"] = dict(doc["braking"], electric_brake="regenerative")  # on a diesel: refused by the model
    train = tmp_path / "train.yaml"
    train.write_text(yaml.safe_dump(doc))
    res = CliRunner().invoke(app, ["compare", "turboliner", str(train), str(ROUTE)])
    assert res.exit_code == 2, res.output
    assert f"{train}: braking.electric_brake" in _flat(res.output)


def test_curve_speeds_names_the_route_file_of_a_curve_the_model_refuses(tmp_path):
    doc = yaml.safe_load(ROUTE.read_text())
    curves = [dict(doc["curves"][0], radius="1 m"), *doc["curves"][1:]]
    curves[0].pop("degree")
    route = _route(tmp_path, curves=curves)
    try:
        load(route)
    except InputError:
        pytest.skip("the corridor schema refuses the radius already")
    res = CliRunner().invoke(app, ["curve-speeds", "metroliner", str(route)])
    assert res.exit_code == 2, res.output
    assert f"{route}:" in _flat(res.output)


def test_curve_speeds_names_a_bad_g_max():
    res = CliRunner().invoke(app, ["curve-speeds", "metroliner", "nec-washington-new-york", "--g-max", "nan"])
    assert res.exit_code == 2, res.output
    assert "--g-max" in res.output


def test_check_names_the_files_of_a_problem_the_criteria_find(monkeypatch):
    import ipeep.criteria

    def refuse(trainset, corridor):
        raise InputError("the platform gap cannot be worked out", field="stations.0.platform_height")

    monkeypatch.setattr(ipeep.criteria, "check_compatibility", refuse)
    res = CliRunner().invoke(app, ["check", str(TRAIN), str(ROUTE)])
    assert res.exit_code == 2, res.output
    assert f"{ROUTE}: stations.0.platform_height" in _flat(res.output)

    def refuse_train(trainset, corridor):
        raise InputError("no braking data", field="braking.service_deceleration")

    monkeypatch.setattr(ipeep.criteria, "check_compatibility", refuse_train)
    res = CliRunner().invoke(app, ["check", str(TRAIN), str(ROUTE)])
    assert f"{TRAIN}: braking.service_deceleration" in _flat(res.output)


@pytest.mark.parametrize(("args", "option"), [(["--step", "nan"], "--step"), (["--load-factor", "2"], "--load-factor")])
def test_compare_names_a_bad_option(args, option):
    res = CliRunner().invoke(app, ["compare", str(TRAIN), str(ROUTE), *args])
    assert res.exit_code == 2, res.output
    assert option in res.output
