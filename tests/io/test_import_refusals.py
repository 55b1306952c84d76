"""``ipeep import`` refuses bad source files and options with exit status 2, a message naming the file, the field
(or option) and the item, and writes nothing (the robustness audit's cases)."""

from __future__ import annotations

import copy
import json
import re
from functools import cache

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from tests.io.conftest import RAILTOOLKIT, TTOBENCH, needs_railtoolkit, needs_ttobench
from tests.io.test_osm import _straight, _write_osm


def _import(fmt, src, out, *extra):
    result = CliRunner().invoke(app, ["import", fmt, str(src), "-o", str(out), *extra])
    return result, " ".join(result.output.split())  # the message may be wrapped on the terminal


def _refused(fmt, src, out, field, words, *extra):
    result, text = _import(fmt, src, out, *extra)
    assert result.exit_code == 2, text
    assert field in text and words in text, text
    assert not out.exists()
    return text


@cache
def _local_train():
    return yaml.safe_load((RAILTOOLKIT / "trains" / "local.yaml").read_text())


@needs_railtoolkit
@pytest.mark.parametrize(("effort", "field", "words"), [
    ([], "vehicles.0.tractive_effort: ", "expected at least two [speed km/h, force N] pairs, got 0"),
    ([[10, 1000]], "vehicles.0.tractive_effort: ", "expected at least two [speed km/h, force N] pairs, got 1"),
    ([[0, 0], [10, 0]], "vehicles.0.tractive_effort: ", "no tractive power"),
    ([[0, -1000], [10, 500]], "vehicles.0.tractive_effort.0.1: ", "must not be negative"),
    ([[10, 1000], [0, 500]], "vehicles.0.tractive_effort.1.0: ", "speeds must increase"),
    ([[0, 1000], [0, 500]], "vehicles.0.tractive_effort.1.0: ", "speeds must increase"),
])
def test_railtoolkit_bad_tractive_effort(tmp_path, effort, field, words):
    data = copy.deepcopy(_local_train())
    data["vehicles"][0]["tractive_effort"] = effort
    src = tmp_path / "t.yaml"
    src.write_text(yaml.safe_dump(data))
    _refused("railtoolkit", src, tmp_path / "x.yaml", f"{src}: {field}", words)


@pytest.fixture
def straight_osm(tmp_path):
    lon, lat = _straight()
    path = tmp_path / "line.osm"
    _write_osm(path, lon, lat)
    return path


@pytest.mark.parametrize("window", ["nan", "inf", "-inf", "1e308", "0", "-5", "1001"])
def test_osm_window_must_be_a_finite_positive_length(tmp_path, straight_osm, window):
    text = _refused("osm", straight_osm, tmp_path / "w.yaml", "--window: ", "smoothing window",
                    "--from", "node:1", "--to", "node:41", "--window", window)
    assert "at most 1000 m" in text


def test_osm_window_within_bounds_is_used(tmp_path, straight_osm):
    out = tmp_path / "w.yaml"
    result, text = _import("osm", straight_osm, out, "--from", "node:1", "--to", "node:41", "--window", "1000")
    assert result.exit_code == 0, text
    assert yaml.safe_load(out.read_text())["provenance"]["window_m"] == "1000"


_NON_FINITE = re.compile(r"(?<![\w.])[-+]?(?:inf|nan|infinity)(?!\w)", re.IGNORECASE)


@pytest.mark.parametrize(("tags", "ele", "what"), [
    ({"maxspeed": "nan"}, {}, "maxspeed values not understood"),
    ({"maxspeed": "inf km/h"}, {}, "maxspeed values not understood"),
    ({"maxspeed": "120", "gauge": "nan"}, {}, "gauge values not understood"),
    ({"maxspeed": "120"}, {3: "nan", 10: "inf", 12: "5", 20: "7"}, "ele values not understood"),
    ({"maxspeed": "120", "electrified": "contact_line", "voltage": "nan"}, {}, "without a usable voltage"),
])
def test_osm_non_finite_tags_are_noted_as_unparsed_not_as_numbers(tmp_path, tags, ele, what):
    lon, lat = _straight()
    src = tmp_path / "line.osm"
    _write_osm(src, lon, lat, tags, ele=ele)
    out = tmp_path / "v.yaml"
    result, text = _import("osm", src, out, "--from", "node:1", "--to", "node:41")
    assert result.exit_code == 0, text
    written = out.read_text()
    note = next(n for n in yaml.safe_load(written)["provenance"]["notes"].split(" | ") if what in n)
    assert "not a finite number" in note
    assert not _NON_FINITE.search(written) and not _NON_FINITE.search(text), written


def test_osm_import_writes_nothing_when_printing_its_summary_fails(tmp_path, straight_osm, monkeypatch):
    from ipeep import imports
    from ipeep.io.output import NonFiniteError

    def refuse(line, *args, **kwargs):
        if "note:" in str(line):
            raise NonFiniteError("a result to be printed is not a finite number")

    monkeypatch.setattr(imports.console, "print", refuse)
    out = tmp_path / "v.yaml"
    result, text = _import("osm", straight_osm, out, "--from", "node:1", "--to", "node:41")
    assert result.exit_code == 2, text
    assert not out.exists()


@pytest.mark.parametrize("point", ["95,200", "60,200", "-91,24.9", "nan,24.9", "60,inf"])
def test_osm_endpoint_outside_the_globe_is_refused(tmp_path, straight_osm, point):
    _refused("osm", straight_osm, tmp_path / "v.yaml", f"{straight_osm}: --from: ", "is not a position",
             "--from", point, "--to", "node:41")


def _path_file(tmp_path, rows, poi=None):
    path = {"name": "p", "id": "p", "characteristic_sections": rows}
    if poi is not None:
        path["points_of_interest"] = poi
    src = tmp_path / "p.yaml"
    src.write_text(yaml.safe_dump({"schema": "https://railtoolkit.org/schema/running-path.json",
                                   "schema_version": "2022.05", "paths": [path]}))
    return src


@pytest.mark.parametrize(("rows", "poi", "field", "words"), [
    ([[10000, 160, 0], [5000, 120, 1], [0, 160, 0]], None, "paths.0.characteristic_sections.1.0: ",
     "positions must increase along the path: 5000 m does not follow 10000 m"),
    ([[0, 160, 0], [6000, 120, 1], [5000, 160, 0]], None, "paths.0.characteristic_sections.2.0: ",
     "positions must increase"),
    ([[0, 160, 0], [0, 120, 1]], None, "paths.0.characteristic_sections.1.0: ", "two sections start at 0 m"),
    ([[0, 160, 0], [10000, 160, 0]], [[999, "a", "front"], [1e9, "far", "front"]],
     "paths.0.points_of_interest.1.0: ", "lies outside the path (0 m to 10000 m)"),
    ([[0, 160, 0], [10000, 160, 0]], [[-5, "neg", "rear"]], "paths.0.points_of_interest.0.0: ",
     "position -5 m lies outside the path"),
    ([[0, 160, 0], [10000, 160, 0]], [[5, "x", "middle"]], "paths.0.points_of_interest.0.2: ",
     "expected front or rear"),
])
def test_railtoolkit_path_out_of_order_or_out_of_route(tmp_path, rows, poi, field, words):
    src = _path_file(tmp_path, rows, poi)
    _refused("railtoolkit", src, tmp_path / "x.yaml", f"{src}: {field}", words)


def test_railtoolkit_point_of_interest_on_a_path_not_starting_at_zero(tmp_path):
    src = _path_file(tmp_path, [[1000, 160, 0], [3000, 160, 0]], [[1000, "start", "front"], [3000, "end", "rear"]])
    result, text = _import("railtoolkit", src, tmp_path / "x.yaml")
    assert result.exit_code == 0, text
    assert "start at 0 m (front); end at 2000 m (rear)" in text


@needs_ttobench
@pytest.mark.parametrize(("key", "value", "field", "words"), [
    ("max deceleration", 0, "max deceleration.value: ", "must be positive"),
    ("max deceleration", -0.5, "max deceleration.value: ", "must be positive"),
    ("num coaches", 10**9, "num coaches.value: ", "at most 500"),
    ("rolling resistance r0", -1000, "rolling resistance r0.value: ", "must not be negative"),
    ("rolling resistance r2", -0.001, "rolling resistance r2.value: ", "must not be negative"),
])
def test_ttobench_train_values_are_named_by_their_own_field(tmp_path, key, value, field, words):
    data = json.loads((TTOBENCH / "trains" / "00_Loco_Dyn.json").read_text())
    data[key]["value"] = value
    src = tmp_path / "train.json"
    src.write_text(json.dumps(data))
    text = _refused("ttobench", src, tmp_path / "x.yaml", f"{src}: {field}", words)
    assert "max reg braking force" not in text


@needs_railtoolkit
@pytest.mark.parametrize("name", ["paths/realworld.yaml", "trains/local.yaml"])
def test_railtoolkit_file_is_parsed_once(monkeypatch, name):
    from ipeep.io import railtoolkit

    calls = []
    real = railtoolkit.load_document

    def counting(path):
        calls.append(path)
        return real(path)

    monkeypatch.setattr(railtoolkit, "load_document", counting)
    railtoolkit.import_file(RAILTOOLKIT / name)
    assert len(calls) == 1


@needs_railtoolkit
def test_imported_yaml_is_exactly_what_safe_dump_writes():
    from ipeep.io import railtoolkit
    from ipeep.io.importing import Imported

    result = railtoolkit.import_file(RAILTOOLKIT / "paths" / "realworld.yaml")
    odd = {"provenance": {"format": "x", "notes": "Brünger, Dahlhaus: « 1 € » " * 20},
           "names": ["Zürich HB", "ÅÄÖ", "yes", "1e3", "", "- dash", "a: b", "12:30"], "n": [1.5e-300, 0.1, 3]}
    for document in (result.document, odd):
        text = yaml.safe_dump(document, sort_keys=False, allow_unicode=True, width=110)
        assert Imported(document, result.model, ()).to_yaml().split("\n", 1)[1] == text
