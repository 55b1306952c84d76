"""Plan parsing, case expansion, overrides and their error messages."""

from __future__ import annotations

import hashlib
import os

import numpy as np
import pytest
import yaml

from ipeep.errors import InputError
from ipeep.io.loader import parse
from ipeep.sweep.cases import build_context, case_inputs
from ipeep.sweep.plan import Axis, SweepPlan, axis_values, case_id, expand, load_plan, si_value
from ipeep.sweep.runner import check_axes
from ipeep.units import MPH_M_PER_S, SHORT_TON_KG
from tests.conftest import CORRIDOR, TRAINSET


def plan_of(axes: list, **extra) -> SweepPlan:
    return parse({"name": "p", "base": {"trainset": "t.yaml", "corridor": "c.yaml"}, "axes": axes, **extra},
                 SweepPlan)


def test_range_by_num_in_the_unit_of_start():
    axis = Axis(path="trainset.max_speed", range={"start": "100 mph", "stop": "50 m/s", "num": 3})
    values = axis_values(axis)
    stop_mph = 50 / MPH_M_PER_S
    assert values[0] == "100.0 mile_per_hour"
    # the middle value is exactly the mean of the ends in mph (linspace), to float rounding
    assert float(values[1].split()[0]) == pytest.approx((100 + stop_mph) / 2, rel=1e-15)
    assert si_value("trainset.max_speed", values[2]) == pytest.approx(50.0, rel=1e-12)


def test_range_by_step_includes_stop_and_refuses_wrong_direction():
    axis = Axis(path="economics.discount_rate", range={"start": 0.03, "stop": 0.07, "step": 0.01})
    assert axis_values(axis) == pytest.approx([0.03, 0.04, 0.05, 0.06, 0.07], abs=1e-15)
    with pytest.raises(InputError, match="step must be non-zero"):
        axis_values(Axis(path="economics.discount_rate", range={"start": 0.07, "stop": 0.03, "step": 0.01}))


def test_distributions_are_seeded_numpy_draws():
    axis = Axis(path="trainset.vehicle_types.car.empty_mass",
                distribution={"type": "normal", "mean": "90 short_ton", "std": "2000 lb", "n": 5, "seed": 7})
    values = axis_values(axis)
    expected = np.random.default_rng(7).normal(90.0, 1.0, 5)  # 2000 lb is exactly 1 short ton
    assert [float(v.split()[0]) for v in values] == pytest.approx(expected, rel=1e-12)
    assert si_value(axis.path, values[0]) == pytest.approx(expected[0] * SHORT_TON_KG, rel=1e-12)
    tri = axis_values(Axis(path="economics.discount_rate",
                           distribution={"type": "triangular", "low": 0.02, "mode": 0.05, "high": 0.1, "n": 200}))
    assert min(tri) >= 0.02 and max(tri) <= 0.1
    assert axis_values(Axis(path="economics.discount_rate",
                            distribution={"type": "uniform", "low": 0, "high": 1, "n": 4, "seed": 3})) \
        == pytest.approx(np.random.default_rng(3).uniform(0, 1, 4), rel=0)


@pytest.mark.parametrize(("axis", "message"), [
    ({"path": "trainset.max_speed"}, "exactly one of values, range and distribution"),
    ({"path": "train.max_speed", "values": [1]}, "must start with one of trainset"),
    ({"path": "economics", "values": [1]}, "names a whole section"),
    ({"path": "economics.discount_rate", "distribution": {"type": "normal", "mean": 0.1, "n": 3}}, "needs std"),
    ({"path": "economics.discount_rate", "distribution": {"type": "uniform", "low": 0, "high": 1, "std": 1,
                                                          "n": 3}}, "not std"),
    ({"path": "economics.discount_rate", "range": {"start": 0, "stop": 1}}, "exactly one of num and step"),
])
def test_bad_axes_are_input_errors(axis, message):
    with pytest.raises(InputError, match=message):
        plan_of([axis])



@pytest.mark.parametrize("value", [".nan short_ton", "nan kg", "-.inf kg", "Infinity mph", "1e999 kg", " +inf"])
def test_a_non_finite_quantity_among_the_values_is_refused_when_the_plan_expands(value):
    plan = plan_of([{"path": "trainset.vehicle_types.car.empty_mass", "values": ["80 short_ton", value]}])
    with pytest.raises(InputError, match="is not a finite number") as err:
        expand(plan, file="p.yaml")
    assert (err.value.problems[0].field, err.value.problems[0].file) == ("axes.0.values.1", "p.yaml")


def test_text_values_that_only_look_like_non_finite_numbers_are_kept():
    plan = plan_of([{"path": "trainset.name", "values": ["Info train", "nanoliner", "80 short_ton", "1e9 kg"]}])
    assert [c.overrides for c in expand(plan)][1:] == [{"trainset.name": v} for v in
                                                       ("Info train", "nanoliner", "80 short_ton", "1e9 kg")]

def test_plan_file_errors_name_file_and_field(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"kind": "sweep", "name": "x", "base": {"study": "s.yaml", "trainset": "t.yaml"},
                                    "axes": [{"path": "economics.discount_rate", "valeus": [0.1]}]}))
    with pytest.raises(InputError) as err:
        load_plan(path)
    text = str(err.value)
    assert f"{path}: base: give a study, or a trainset and a corridor, not both" in text
    assert "axes.0.valeus: unknown field (did you mean 'values'?)" in text


def test_product_zip_groups_and_baseline_first():
    a = {"path": "economics.discount_rate", "values": [0.03, 0.05, 0.07]}
    b = {"path": "trainset.max_speed", "values": ["100 mph", "110 mph"]}
    c = {"path": "options.load_factor", "values": [0.5, 0.7]}
    product = expand(plan_of([a, b]))
    assert len(product) == 1 + 3 * 2
    assert product[0].baseline and product[0].overrides == {}
    assert product[1].overrides == {"economics.discount_rate": 0.03, "trainset.max_speed": "100 mph"}
    assert [c.index for c in product] == list(range(7))
    zipped = expand(plan_of([b, c], combine="zip"))
    assert [z.overrides for z in zipped[1:]] == [{"trainset.max_speed": "100 mph", "options.load_factor": 0.5},
                                                 {"trainset.max_speed": "110 mph", "options.load_factor": 0.7}]
    grouped = expand(plan_of([a, {**b, "group": "g"}, {**c, "group": "g"}]))
    assert len(grouped) == 1 + 3 * 2
    with pytest.raises(InputError, match="equal numbers of values"):
        expand(plan_of([a, b], combine="zip"))


def test_repeated_cases_are_dropped_and_ids_are_stable():
    cases = expand(plan_of([{"path": "economics.discount_rate", "values": [0.05, 0.05, 0.06]}]))
    assert len(cases) == 3
    assert case_id({}) == hashlib.sha256(b"{}").hexdigest()[:16]
    assert case_id({"b": 1, "a": "x"}) == case_id({"a": "x", "b": 1})


def test_si_values_of_overrides():
    assert si_value("trainset.vehicle_types.car.empty_mass", "95 short_ton") == pytest.approx(95 * SHORT_TON_KG,
                                                                                               rel=1e-12)
    assert si_value("economics.discount_rate", "5 %") == pytest.approx(0.05, rel=1e-12)
    assert si_value("corridor.curves.0.degree", "2 deg") == pytest.approx(np.radians(2), rel=1e-12)
    assert si_value("corridor.rail", "cwr") == "cwr"
    assert si_value("trainset", "9 car.yaml") == "9 car.yaml"


def test_overrides_revalidate_and_name_the_field(base_dir, write_plan):
    plan_path = write_plan([])
    ctx = build_context(load_plan(plan_path), plan_path)
    inputs = case_inputs(ctx, {"trainset.vehicle_types.car.empty_mass": "80 short_ton",
                               "trainset.consist.0.count": 4, "options.load_factor": 0.25})
    assert inputs.trainset.vehicle_types["car"].empty_mass == pytest.approx(80 * SHORT_TON_KG, rel=1e-12)
    assert inputs.trainset.seats == 4 * 76
    assert inputs.options.load_factor == 0.25
    assert inputs.corridor is ctx.corridor  # untouched documents are not validated again
    with pytest.raises(InputError) as err:
        case_inputs(ctx, {"trainset.vehicle_types.car.empty_mass": "-3 short_ton"})
    assert str(err.value).startswith(f"{plan_path}: trainset.vehicle_types.car.empty_mass: must be greater than 0")
    with pytest.raises(InputError, match="'5' is not an entry of the list at consist"):
        case_inputs(ctx, {"trainset.consist.5.count": 2})
    with pytest.raises(InputError, match="has no unit"):
        case_inputs(ctx, {"trainset.max_speed": 50})


def test_axis_path_typo_is_a_plan_error(write_plan):
    plan_path = write_plan([{"path": "trainset.operation.max_acceleraton", "values": ["1 mph/s"]}])
    plan = load_plan(plan_path)
    with pytest.raises(InputError, match=r"axes.0.path: unknown field \(did you mean 'max_acceleration'\?\)"):
        check_axes(build_context(plan, plan_path), plan)


def test_file_axis_and_study_trainsets(base_dir, write_plan):
    other = yaml.safe_load((base_dir / "train.yaml").read_text())
    other["name"] = "Short MU"
    other["consist"] = [{"type": "car", "count": 2}]
    (base_dir / "short.yaml").write_text(yaml.safe_dump(other))
    plan_path = write_plan([{"path": "trainset", "values": ["short.yaml", "missing.yaml"]}])
    ctx = build_context(load_plan(plan_path), plan_path)
    assert case_inputs(ctx, {"trainset": "short.yaml"}).trainset.seats == 2 * 76
    with pytest.raises(InputError, match="'missing.yaml' is not a file"):
        case_inputs(ctx, {"trainset": "missing.yaml"})
    (base_dir / "study.yaml").write_text(yaml.safe_dump({"kind": "study", "name": "s", "corridor": "line.yaml",
                                                         "baseline": "train.yaml", "candidates": ["short.yaml"],
                                                         "use_curve_speeds": False, "load_factor": 0.6}))
    study_plan = base_dir / "study-plan.yaml"
    study_plan.write_text(yaml.safe_dump({"kind": "sweep", "name": "s", "base": {"study": "study.yaml"},
                                          "axes": [{"path": "trainset", "values": ["Test MU", "Short MU"]}]}))
    ctx = build_context(load_plan(study_plan), study_plan)
    assert ctx.options.use_curve_speeds is False and ctx.options.load_factor == 0.6  # the study's settings
    assert case_inputs(ctx, {"trainset": "Short MU"}).trainset.name == "Short MU"
    assert case_inputs(ctx, {}).trainset.name == "Test MU"


def test_revalidating_along_the_path_equals_parsing_the_whole_dump():
    from ipeep.data import path as bundled
    from ipeep.io.loader import dump, load
    from ipeep.model import Corridor, Economics, Trainset
    from ipeep.sweep.cases import SweepContext
    from ipeep.sweep.plan import RunOptions

    train = load(bundled("f40ph-amfleet"), Trainset)
    corridor = load(bundled("corridors/la-san-diego.yaml"), Corridor)
    ctx = SweepContext("p.yaml", bundled("f40ph-amfleet").parent, train, corridor, Economics(), RunOptions(),
                       ("summary.run_time_s",))
    changed = case_inputs(ctx, {"trainset.vehicle_types.f40ph.empty_mass": "120 short_ton",
                                "trainset.operation.max_acceleration": "1 mph/s", "trainset.consist.0.count": 1,
                                "trainset.propulsion.rated_power": "2500 kW"}).trainset
    doc = dump(train)
    doc["vehicle_types"]["f40ph"]["empty_mass"] = "120 short_ton"
    doc.setdefault("operation", {})["max_acceleration"] = "1 mph/s"
    doc["consist"][0]["count"] = 1
    doc["propulsion"]["rated_power"] = "2500 kW"
    assert changed == parse(doc, Trainset)
    assert train.vehicle_types["f40ph"].empty_mass == pytest.approx(260000 * 0.45359237, rel=1e-12)  # base intact


def test_a_plan_file_is_kept_until_its_bytes_change(tmp_path):
    """Sweeps of an unchanged plan share the validated plan; an edit of the same length and time is seen."""
    path = tmp_path / "p.yaml"
    doc = {"kind": "sweep", "name": "p", "base": {"trainset": "t.yaml", "corridor": "c.yaml"},
           "axes": [{"path": "trainset.max_speed", "values": ["100 mph", "110 mph"]}]}
    path.write_text(yaml.safe_dump(doc))
    first = load_plan(path)
    assert load_plan(path) is first
    st = path.stat()
    path.write_text(path.read_text().replace("110 mph", "120 mph"))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    second = load_plan(path)
    assert second is not first and second.axes[0].values == ["100 mph", "120 mph"]
    path.write_text(path.read_text().replace("trainset.max_speed", "trainset.max_sped").replace("kind", "knd"))
    with pytest.raises(InputError) as info:
        load_plan(path)
    assert {p.field for p in info.value.problems} >= {"knd"} and info.value.problems[0].file == str(path)


def test_an_uncertain_override_is_read_as_its_nominal_value(tmp_path):
    (tmp_path / "t.yaml").write_text(yaml.safe_dump(TRAINSET))
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(CORRIDOR))
    plan = plan_of([{"path": "trainset.max_speed", "values": ["100 mph"]}])
    context = build_context(plan, tmp_path / "p.yaml")
    uncertain = {"value": "100 mph", "uncertainty": "5 mph"}
    inputs = case_inputs(context, {"trainset.max_speed": uncertain})
    assert inputs.trainset.max_speed == pytest.approx(100 * MPH_M_PER_S, rel=1e-12)
    assert case_inputs(context, {"trainset.max_speed": "100 mph"}).trainset == inputs.trainset
