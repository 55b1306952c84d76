"""Corridor values the models cannot use are refused by the schema, so validate and every command name the file,
the field and the item (exit status 2) instead of failing later without either."""

from __future__ import annotations

import pytest
import yaml
from typer.testing import CliRunner

from ipeep import InputError
from ipeep.cli import app
from ipeep.io.loader import parse

TRAIN = "ipeep/data/trainsets/lrc.yaml"


def _curve(doc, **fields):
    doc["curves"][0].pop("degree")
    doc["curves"][0].update(fields)
    return doc


CASES = {
    "degree 180": (lambda d: _curve(d, degree="180 deg"), "curves.0.degree", "below 180 deg"),
    "degree 200": (lambda d: _curve(d, degree="200 deg"), "curves.0.degree", "below 180 deg"),
    "radius 1 m": (lambda d: _curve(d, radius="1 m"), "curves.0.radius", "must exceed 15.24 m"),
    "superelevation not below the effective gauge": (lambda d: d | {"effective_gauge": "3 in"},
                                                     "curves.0.superelevation", "not less than the corridor's"),
    "min above max temperature": (lambda d: d | {"min_temperature": "90 degF", "max_temperature": "80 degF"},
                                  "min_temperature", "lies above max_temperature"),
    "max 5000 degF": (lambda d: d | {"max_temperature": "5000 degF"}, "max_temperature",
                      "2760 degC is not an ambient temperature"),
    "min -200 degF": (lambda d: d | {"min_temperature": "-200 degF"}, "min_temperature",
                      "-128.889 degC is not an ambient temperature"),
    "blank station name": (lambda d: d | {"stations": [d["stations"][0] | {"name": " "}, *d["stations"][1:]]},
                           "stations.0.name", "a name cannot be empty or blank"),
}


@pytest.mark.parametrize("case", CASES, ids=str)
def test_schema_refuses_naming_the_field(corridor_doc, case):
    mutate, field, words = CASES[case]
    with pytest.raises(InputError) as err:
        parse(mutate(corridor_doc), file="c.yaml")
    (problem,) = err.value.problems
    assert (problem.file, problem.field) == ("c.yaml", field)
    assert words in problem.message


@pytest.mark.parametrize("case", CASES, ids=str)
@pytest.mark.parametrize("command", [["validate"], ["run", TRAIN], ["curve-speeds", TRAIN], ["check", TRAIN]],
                         ids=lambda c: c[0])
def test_every_command_names_file_and_field(tmp_path, corridor_doc, case, command):
    mutate, field, words = CASES[case]
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(mutate(corridor_doc)))
    result = CliRunner().invoke(app, [*command, str(path)])
    assert result.exit_code == 2, result.output
    text = " ".join(result.output.split())
    assert f"{path}: {field}: " in text and words in text, text


def test_curve_item_is_named(corridor_doc):
    corridor_doc["curves"][0]["name"] = "Hell Gate"
    with pytest.raises(InputError) as err:
        parse(_curve(corridor_doc, radius="10 m"))
    assert "curve 1 'Hell Gate'" in str(err.value)


@pytest.mark.parametrize(("mutate", "field"), [
    (lambda d: d["stations"][2].update(position="30 mi") or d.update(length="26 mi"), "stations.2.position"),
    (lambda d: d["speed_limits"].append({"start": "20 mi", "end": "26 mi", "speed": "60 mph"}), "speed_limits.1.end"),
    (lambda d: d["curves"].append({"start": "2.1 mi", "end": "3 mi", "radius": "2000 m"}), "curves.1"),
    (lambda d: d.update(grades=[], elevation=[{"position": "2 mi", "elevation": "10 m"},
                                              {"position": "1 mi", "elevation": "12 m"}]), "elevation.1.position"),
])
def test_route_checks_name_the_item(corridor_doc, mutate, field):
    mutate(corridor_doc)
    with pytest.raises(InputError) as err:
        parse(corridor_doc)
    assert err.value.problems[0].field == field, str(err.value)
