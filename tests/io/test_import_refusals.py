"""``ipeep import`` refuses bad source files and options with exit status 2, a message naming the file, the field
(or option) and the item, and writes nothing (the robustness audit's cases)."""

from __future__ import annotations

import copy
from functools import cache

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from tests.io.conftest import RAILTOOLKIT, needs_railtoolkit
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
