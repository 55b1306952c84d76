"""Every scalar of every input schema has a physical range, checked at load by one mechanism."""

from __future__ import annotations

import copy
import typing

import annotated_types as at
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import BaseModel

from ipeep.data import path as bundled
from ipeep.errors import InputError
from ipeep.io.loader import input_kinds, load_document, parse
from ipeep.ride.track import BilinearSpectrum
from ipeep.units import QuantityKind
from tests.conftest import TRAINSET


def _models(root: type[BaseModel], seen: set[type]) -> None:
    if root in seen:
        return
    seen.add(root)
    for field in root.model_fields.values():
        for arg in _walk(field.annotation):
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                _models(arg, seen)


def _walk(annotation):
    yield annotation
    for arg in typing.get_args(annotation):
        yield from _walk(arg)


def _numeric_leaves(annotation, metadata):
    """(type, metadata) of every int/float leaf of an annotation, with the metadata that applies to it."""
    if typing.get_origin(annotation) is typing.Annotated:
        base, *extra = typing.get_args(annotation)
        yield from _numeric_leaves(base, [*metadata, *extra])
        return
    if annotation in (int, float):
        yield annotation, metadata
        return
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is dict:
        args = args[1:]
    if origin is typing.Literal:
        return
    for arg in args:
        # constraints on an optional or list field apply to its items
        union = origin in (typing.Union, None) or str(origin) == "<class 'types.UnionType'>"
        yield from _numeric_leaves(arg, metadata if union else [])


def _bounded(metadata) -> bool:
    if any(isinstance(m, QuantityKind) for m in metadata):
        return True
    flat = [c for m in metadata for c in (getattr(m, "metadata", None) or [m])]
    return any(isinstance(m, at.Gt | at.Ge) for m in flat) and any(isinstance(m, at.Lt | at.Le) for m in flat)


def test_every_numeric_field_of_every_schema_is_bounded():
    models: set[type] = set()
    for root in (*input_kinds().values(), BilinearSpectrum):
        _models(root, models)
    assert len(models) > 30
    unbounded = []
    for model in models:
        for name, field in model.model_fields.items():
            for leaf, metadata in _numeric_leaves(field.annotation, list(field.metadata)):
                if not _bounded(metadata):
                    unbounded.append(f"{model.__name__}.{name} ({leaf.__name__})")
    assert not unbounded, unbounded


EFFICIENCIES = ["gear_efficiency", "motor_efficiency", "power_conditioner_efficiency", "power_factor"]


@settings(max_examples=60, deadline=None)
@given(field=st.sampled_from(EFFICIENCIES),
       value=st.one_of(st.floats(max_value=0.0), st.floats(min_value=1.0, exclude_min=True),
                       st.floats(max_value=0.0).map(lambda v: f"{v!r} %"),
                       st.floats(min_value=100.0, exclude_min=True).map(lambda v: f"{v!r} %")),
       as_map=st.booleans())
def test_any_efficiency_outside_zero_to_one_is_refused(field, value, as_map):
    doc = copy.deepcopy(TRAINSET)
    if as_map and field != "power_factor":
        value = {"speeds": ["0 mph", "50 mph"], "values": [0.9, value]}
    doc["propulsion"][field] = value
    with pytest.raises(InputError) as err:
        parse(doc, file="t.yaml")
    [problem] = err.value.problems
    assert problem.file == "t.yaml" and problem.field.startswith(f"propulsion.{field}")


def _refused_field(doc: dict, path: tuple, value, message: str) -> str:
    """The field of the first problem ``parse`` finds in ``doc`` with ``value`` at ``path`` (matching ``message``)."""
    target = doc
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    with pytest.raises(InputError, match=message) as err:
        parse(doc, file="t.yaml")
    return err.value.problems[0].field


@pytest.mark.parametrize(("path", "value", "message"), [
    (("max_speed",), "1e9 mph", "physical range"),
    (("consist", 0, "count"), 100_000_000, "less than or equal to 500"),
    (("vehicle_types", "car", "seats"), 10**30, "less than or equal"),
    (("vehicle_types", "car", "empty_mass"), "1e-300 kg", "too small"),
    (("vehicle_types", "car", "auxiliary_power"), "nan kW", "finite"),
    (("propulsion", "rated_power"), "1 kW**1000000", "power"),
])
def test_absurd_values_are_refused_naming_the_field(trainset_doc, path, value, message):
    assert _refused_field(copy.deepcopy(trainset_doc), path, value, message) == ".".join(map(str, path))


@pytest.mark.parametrize(("path", "value", "message"), [
    (("tilt_permitted_unbalance",), "-3 in", "greater than or equal to 0"),
    (("tilt_permitted_unbalance",), "100 in", "less than or equal to 0.3048"),
    (("max_operating_temperature",), "-100 degF", "min_operating_temperature .* lies above max_operating"),
    (("min_operating_temperature",), "150 degF", "lies above max_operating_temperature"),
    (("max_operating_temperature",), "5000 degF", "not an ambient temperature"),
    (("vehicle_types", "metroliner", "suspension", "primary", "lateral_stiffness_height"), "0 in", "greater than 0"),
    (("vehicle_types", "metroliner", "suspension", "secondary", "lateral_stiffness_height"), "-36 in",
     "greater than 0"),
    (("vehicle_types", "metroliner", "strength", "buff_load"), "-2000 kN", "greater than 0"),
    (("vehicle_types", "metroliner", "suspension", "centre_of_pressure_height"), "-1 m", "greater than 0"),
    (("vehicle_types", "metroliner", "suspension", "buff_height"), "0 in", "greater than 0"),
    (("vehicle_types", "metroliner", "length"), "85 m", "less than or equal to 60"),  # 85 ft meant
    (("vehicle_types", "metroliner", "truck_wheelbase"), "2600 m", "less than or equal to 6"),
    (("vehicle_types", "metroliner", "wheel_diameter"), "36 ft", "less than or equal to 2.5"),
    (("vehicle_types", "metroliner", "coupler_height"), "34.5 furlong", "less than or equal to 7"),
    (("name",), "", "a name cannot be empty"),
    (("vehicle_types", "metroliner", "name"), " \t", "a name cannot be empty or blank"),
])
def test_values_the_models_refuse_later_are_refused_by_the_schema(path, value, message):
    # each passed validate and failed a command later, naming an internal parameter or another file (audit8)
    doc = load_document(bundled("trainsets/metroliner.yaml"))
    doc["min_operating_temperature"], doc["max_operating_temperature"] = "-13 degF", "104 degF"
    doc["vehicle_types"]["metroliner"].setdefault("strength", {})
    field = _refused_field(doc, path, value, message)
    assert field == ".".join(path) or field == "min_operating_temperature", field


def test_a_stiffness_of_1e308_is_refused():
    doc = load_document(bundled("trainsets/metroliner.yaml"))
    car = next(v for v in doc["vehicle_types"].values() if "suspension" in v)
    car["suspension"]["primary"]["vertical_stiffness"] = "1e308 N/m"
    with pytest.raises(InputError, match="physical range") as err:
        parse(doc)
    assert err.value.problems[0].field.endswith("suspension.primary.vertical_stiffness")


def test_growth_rates_keep_npv_finite():
    from ipeep.model import Economics

    for field, value in (("discount_rate", -0.9), ("maintenance_gradient", 1e300), ("energy_gradient", 5.0)):
        with pytest.raises(Exception) as err:
            Economics.model_validate({field: value})
        assert field in str(err.value)
