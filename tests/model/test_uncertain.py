"""The uncertain-quantity syntax: nominal values load as plain SI floats, ranges parse to SI, estimates get
their default by kind, bad entries fail validation naming the file and field."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.data import bundled_files
from ipeep.errors import InputError
from ipeep.io.loader import load, parse
from ipeep.model import Trainset
from ipeep.model.uncertain import (
    Distribution,
    estimate_marks,
    nominal_document,
    parse_uncertainty,
    uncertain_inputs,
)
from ipeep.units import SHORT_TON_KG
from tests.conftest import TRAINSET


def _with(spec: dict) -> dict:
    doc = yaml.safe_load(yaml.safe_dump(TRAINSET))
    doc["vehicle_types"]["car"]["empty_mass"] = spec
    return doc


def test_an_uncertain_quantity_loads_as_its_nominal_float(tmp_path):
    plain = parse(_with("92.5 short_ton"), Trainset)
    path = tmp_path / "t.yaml"
    path.write_text(yaml.safe_dump(_with({"value": "92.5 short_ton", "uncertainty": "±5 %", "source": "x"})))
    uncertain = load(path)
    assert uncertain == plain
    assert uncertain.vehicle_types["car"].empty_mass == pytest.approx(92.5 * SHORT_TON_KG, rel=1e-15)


@pytest.mark.parametrize(("spec", "expected"), [
    ("±5 %", ("uniform", (0.95 * 1000.0, 1.05 * 1000.0))),
    ("+/- 100 kg", ("uniform", (900.0, 1100.0))),
    (["0.4 t", "1.2 t"], ("uniform", (400.0, 1200.0))),
    ({"distribution": "triangular", "low": "900 kg", "mode": "1000 kg", "high": "1.3 t"},
     ("triangular", (900.0, 1000.0, 1300.0))),
    ({"distribution": "normal", "sd": "50 kg"}, ("normal", (1000.0, 50.0, -math.inf, math.inf))),
    ({"distribution": "lognormal", "sigma": 0.1}, ("lognormal", (1000.0, 0.1))),
])
def test_uncertainty_forms_parse_to_si(spec, expected):
    dist = parse_uncertainty(spec, 1000.0, "mass", "m")
    assert dist.name == expected[0]
    assert dist.params == pytest.approx(expected[1])


def test_distributions_invert_their_cdf():
    u = np.array([0.05, 0.5, 0.95])
    assert Distribution("uniform", (2.0, 3.0)).ppf(u) == pytest.approx([2.05, 2.5, 2.95])
    # normal: mean +- 1.6449 sd at 5/95 %
    assert Distribution("normal", (10.0, 2.0, -math.inf, math.inf)).ppf(u) == pytest.approx(
        [10 - 2 * 1.644854, 10.0, 10 + 2 * 1.644854], rel=1e-6)
    # symmetric triangular: median at the mode, 5 % at low + sqrt(0.05 * 0.5) * span
    assert Distribution("triangular", (0.0, 0.5, 1.0)).ppf(u) == pytest.approx(
        [math.sqrt(0.025), 0.5, 1 - math.sqrt(0.025)])


@pytest.mark.parametrize(("spec", "message"), [
    ("5 %", "cannot read uncertainty"),
    (["1 t"], "two values"),
    (["1.2 t", "1.1 t"], "must not decrease"),
    (["1.1 t", "1.2 t"], "does not contain the value"),
    ({"distribution": "beta"}, "unknown distribution"),
    ("± 3 mph", "dimension"),
])
def test_bad_uncertainty_is_refused_naming_the_field(spec, message):
    doc = _with({"value": "1 t", "uncertainty": spec})
    obj = parse(nominal_document(doc), Trainset)
    with pytest.raises(InputError, match=message) as info:
        uncertain_inputs("t", doc, obj, file="t.yaml")
    assert info.value.problems[0].field.startswith("vehicle_types.car.empty_mass")
    assert info.value.problems[0].file == "t.yaml"


def test_validate_exits_2_on_a_bad_uncertainty(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(_with({"value": "92.5 short_ton", "uncertainty": "lots"})))
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    assert "vehicle_types.car.empty_mass" in result.output and "bad.yaml" in result.output


def test_estimate_marks_in_comments_and_their_defaults():
    text = ("kind: x\na:\n  mass: 10 kg  # est.\n  rest: 3 m  # est.: a length\n  sure: 5 kg  # measured\n"
            "  latest: 4 kg  # the latest figure\n  spring: 2 N/m  # [E]\n")
    assert estimate_marks(text) == {("a", "mass"), ("a", "rest"), ("a", "spring")}


def test_bundled_trainset_estimates_get_defaults_by_kind():
    path = bundled_files()["trainsets/tgv-pse.yaml"]
    obj = load(path)
    found, held = uncertain_inputs("TGV-PSE", yaml.safe_load(path.read_text()), obj, path.read_text())
    by_field = {i.field: i for i in found}
    mass = by_field["vehicle_types.power_car.empty_mass"]  # "68000 kg  # est."
    assert mass.distribution.params == pytest.approx((61200.0, 74800.0)) and mass.default
    motor = by_field["propulsion.motor_efficiency"]  # 0.93, loss 0.07 +- 50 %
    assert motor.distribution.params == pytest.approx((0.895, 0.965))
    price = by_field["vehicle_types.power_car.cost.unit_price"]
    assert price.distribution.params == pytest.approx((0.8 * 1.8e6, 1.2 * 1.8e6))
    assert "vehicle_types.power_car.length" not in by_field  # lengths are held at their value
    assert any(h["field"] == "vehicle_types.power_car.truck_centres" for h in held)
    assert "vehicle_types.power_car.clearance.width" not in by_field  # [W], not an estimate


def test_an_entry_shared_through_a_yaml_alias_is_one_input():
    from ipeep.uncertainty.sampling import Column, Design, StudyInputs, drawn_documents, merge_aliases

    path = bundled_files()["trainsets/tgv-pse.yaml"]
    raw = yaml.safe_load(path.read_text())
    found, _ = uncertain_inputs("TGV-PSE", raw, load(path), path.read_text())
    document = nominal_document(raw)
    merged = merge_aliases(found, document)
    # the four trailer types and the bar car refer to one suspension block (&tgv_trailer_suspension)
    trailers = ("bar_trailer", "end_trailer_first", "end_trailer_second", "trailer_first", "trailer_second")
    damping = [i for i in merged if i.path[2:] == ("suspension", "secondary", "vertical_damping")]
    assert sorted(i.path[1] for i in damping) == sorted(("power_car", trailers[0]))
    shared = next(i for i in damping if i.aliases)
    assert sorted((shared.path, *shared.aliases)) == [("vehicle_types", t, *shared.path[2:]) for t in trailers]
    assert len(merged) + sum(len(i.aliases) for i in merged) == len(found)
    assert merge_aliases(merged, document) == merged
    # one draw of the entry sets it at every path
    inputs = StudyInputs(tuple(merged), (), {"TGV-PSE": document})
    design = Design((Column(shared, ("TGV-PSE",)),), np.array([[0.9]]), np.array([[1.1 * shared.nominal]]), 0, True)
    before = document["vehicle_types"][trailers[0]]["suspension"]["secondary"]["vertical_damping"]
    drawn = drawn_documents(inputs, design, (1.1 * shared.nominal,), "TGV-PSE")["TGV-PSE"]["vehicle_types"]
    values = {drawn[t]["suspension"]["secondary"]["vertical_damping"] for t in trailers}
    assert len(values) == 1 and drawn["power_car"]["suspension"]["secondary"]["vertical_damping"] == (
        document["vehicle_types"]["power_car"]["suspension"]["secondary"]["vertical_damping"])
    # only the blocks on the way are copied; the nominal document is never written
    nominal = document["vehicle_types"]
    assert drawn["power_car"] is nominal["power_car"]
    assert drawn[trailers[0]]["suspension"] is not nominal[trailers[0]]["suspension"]
    assert drawn[trailers[0]]["suspension"]["primary"] is nominal[trailers[0]]["suspension"]["primary"]
    assert nominal[trailers[0]]["suspension"]["secondary"]["vertical_damping"] == before
