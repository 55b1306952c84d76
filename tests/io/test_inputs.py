"""Input files: non-regular files refused unread, reads bounded, duplicate keys and alias bombs refused, bundled
names accepted everywhere, and validate catching what a review or sweep would refuse."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import ipeep
from ipeep.cli import app
from ipeep.errors import InputError
from ipeep.io.loader import load_document, parse_text, read_input_bytes
from ipeep.io.study import load_study

runner = CliRunner()

keys = st.text(st.sampled_from("abcdefgh_"), min_size=1, max_size=6)
scalars = st.one_of(st.integers(-5, 5), st.sampled_from(["x", "120 mph", "12 mph", "true"]))


@settings(max_examples=80, deadline=None)
@given(mapping=st.dictionaries(keys, scalars, min_size=1, max_size=6), dup=st.data(), nest=st.integers(0, 2))
def test_any_yaml_document_with_a_duplicate_key_is_refused_naming_both_lines(mapping, dup, nest):
    pairs = list(mapping.items())
    i = dup.draw(st.integers(0, len(pairs) - 1))
    key = pairs[i][0]
    pairs = [p for p in pairs if p[0] != key]
    position = dup.draw(st.integers(0, len(pairs)))
    entries = [*pairs[:position], (key, 1), *pairs[position:], (key, 2)]
    unique = list(dict.fromkeys(k for k, _ in entries))
    indent = "  " * nest
    lines = [f"{'  ' * d}n{d}:" for d in range(nest)] + [f"{indent}{k}: {json.dumps(v)}" for k, v in entries]
    first = nest + entries.index((key, 1)) + 1
    second = nest + len(entries)
    assert len(unique) == len(entries) - 1
    with pytest.raises(InputError, match=rf"duplicate key '{key}' on line {second} \(first given on line {first}\)"):
        parse_text("\n".join(lines) + "\n", ".yaml", "f.yaml")


def test_merge_keys_may_override_and_json_duplicates_are_refused():
    assert parse_text("base: &b {a: 1, b: 2}\nx:\n  <<: *b\n  a: 3\n", ".yaml")["x"] == {"a": 3, "b": 2}
    with pytest.raises(InputError, match="duplicate key 'a'"):
        parse_text('{"a": 1, "a": 2}', ".json", "f.json")


def test_an_alias_bomb_is_refused_quickly():
    levels = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    levels += [f"{c}: &{c} [{', '.join(['*' + p] * 10)}]" for p, c in zip("abcdefgh", "bcdefghi", strict=True)]
    start = time.perf_counter()
    with pytest.raises(InputError, match="expands to more than"):
        parse_text("\n".join(levels), ".yaml")
    assert time.perf_counter() - start < 1.0


def test_a_document_of_too_many_values_is_refused_from_its_parse_events(monkeypatch):
    # composing a 20 MB flat list took 53 s and 3.7 GB before the count refused it; the events stop at the limit
    import ipeep.io.loader as loader

    monkeypatch.setattr(loader, "MAX_YAML_NODES", 1000)
    composed = []
    monkeypatch.setattr(loader._Loader, "get_single_node", lambda self: composed.append(1))
    flat = "kind: trainset\nx: [" + "1," * 5000 + "1]\n"
    with pytest.raises(InputError, match="holds more than 1,000 values"):
        parse_text(flat, ".yaml", "f.yaml")
    assert composed == []  # refused before the document was composed
    monkeypatch.undo()
    monkeypatch.setattr(loader, "MAX_YAML_NODES", 1000)
    long_text = "kind: trainset\nnote: " + "x" * 5000 + "\nx: [" + "1," * 900 + "1]\n"  # long, few values
    assert len(parse_text(long_text, ".yaml", "f.yaml")["x"]) == 901
    monkeypatch.setattr(loader, "MAX_TOML_CHARACTERS", 100)
    with pytest.raises(InputError, match="TOML document of 1,028 characters is longer than the 100"):
        parse_text('kind = "trainset"\nnote = "' + "x" * 1000 + '"\n', ".toml", "f.toml")


def test_fifo_and_devices_are_refused_without_reading(tmp_path):
    fifo = tmp_path / "t.yaml"
    os.mkfifo(fifo)
    done = []
    worker = threading.Thread(target=lambda: done.append(pytest.raises(InputError, load_document, fifo)))
    worker.start()
    worker.join(5)
    assert done, "reading a FIFO blocked"
    for device in ("/dev/zero", "/dev/null"):
        with pytest.raises(InputError, match="not a regular file"):
            load_document(device)
    result = runner.invoke(app, ["validate", str(fifo), "/dev/zero"])
    assert result.exit_code == 2 and result.output.count("not a regular file") == 2


def test_reads_are_bounded_by_bytes_read(tmp_path, monkeypatch):
    path = tmp_path / "big.yaml"
    path.write_bytes(b"a: 1\n" * 1000)
    with pytest.raises(InputError, match="larger than"):
        read_input_bytes(path, max_bytes=100)
    # a file that reports one size and yields more (growing while read) is cut at the limit
    import ipeep.io.loader as loader

    monkeypatch.setattr(loader, "_check_stat", lambda st, name, max_bytes: None)
    with pytest.raises(InputError, match="grew beyond"):
        read_input_bytes(path, max_bytes=100)


def test_odd_keys_keep_their_field_path(trainset_doc):
    from ipeep.io.loader import parse

    trainset_doc["Max_speed"] = "1 mph"
    trainset_doc["propulsion"]["float"] = 1
    with pytest.raises(InputError) as err:
        parse(trainset_doc, file="t.yaml")
    fields = {p.field for p in err.value.problems}
    assert {"Max_speed", "propulsion.float"} <= fields


def test_bundled_names_everywhere(tmp_path):
    assert ipeep.load("metroliner").kind == "trainset"
    study = tmp_path / "s.yaml"
    study.write_text(yaml.safe_dump({"kind": "study", "name": "s", "corridor": "nec-washington-new-york",
                                     "baseline": "metroliner", "candidates": ["hst", "trainsets/tgv-pse.yaml"]}))
    loaded = load_study(study)
    assert [t.name for t in loaded.candidates] == [ipeep.load("hst").name, ipeep.load("tgv-pse").name]


def _study(tmp_path, **changes):
    doc = {"kind": "study", "name": "s", "corridor": "nec-washington-new-york", "baseline": "metroliner",
           "candidates": ["hst"], **changes}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.mark.parametrize(("changes", "message"), [
    ({"baseline": "no-such-train.yaml"}, "baseline: names 'no-such-train.yaml', which does not exist"),
    ({"candidates": ["hst", "missing.yaml"]}, "candidates.1: names 'missing.yaml'"),
    ({"candidates": ["metroliner"]}, "trainset names in a study must differ"),
])
def test_validate_catches_what_the_review_would_refuse(tmp_path, changes, message):
    result = runner.invoke(app, ["validate", str(_study(tmp_path, **changes))])
    assert result.exit_code == 2 and message in result.output, result.output


def test_validate_catches_an_unknown_track_spectrum(tmp_path, corridor_doc):
    corridor_doc["track_quality"] = "nec-1957"
    corridor = tmp_path / "c.yaml"
    corridor.write_text(yaml.safe_dump(corridor_doc))
    result = runner.invoke(app, ["validate", str(corridor), str(_study(tmp_path, corridor="c.yaml"))])
    assert result.exit_code == 2
    assert result.output.count("track_quality: unknown track spectrum 'nec-1957'; did you mean 'nec-1975'?") == 2


def test_validate_checks_a_sweep_plan_against_its_base(tmp_path):
    plan = {"kind": "sweep", "name": "p", "base": {"trainset": "metroliner", "corridor": "nec-washington-new-york"},
            "axes": [{"path": "trainset.max_speed", "values": ["100 mph", "-5 mph"]}]}
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(plan))
    result = runner.invoke(app, ["validate", str(path)])
    expected = "case 2 {'trainset.max_speed': '-5 mph'}: trainset.max_speed: must be greater than 0"
    assert result.exit_code == 2 and expected in result.output, \
        result.output
    plan["axes"] = [{"path": "trainset.max_speed", "values": ["100 mph"]}]
    plan["options"] = {"control": {"max_acceleration_m_per_s2": "fast"}}
    path.write_text(yaml.safe_dump(plan))
    result = runner.invoke(app, ["validate", str(path)])
    assert result.exit_code == 2 and "options.control.max_acceleration_m_per_s2" in result.output
    plan["options"] = {"control": {"coast_ratio": 0.2}}
    plan["axes"] = [{"path": "trainset.max_speed", "range": {"start": "-1e15 mph", "stop": "1e15 mph",
                                                            "step": "1e-300 mph"}}]
    path.write_text(yaml.safe_dump(plan))
    result = runner.invoke(app, ["validate", str(path)])
    assert result.exit_code == 2 and "more than 1,000,000 values" in result.output, result.output


def test_control_options_match_what_simulate_takes():
    from ipeep.model.sweep import Control
    from ipeep.tpc.run import CONTROL_KEYS

    assert set(CONTROL_KEYS) <= set(Control.model_fields)


def test_loader_and_sweep_plan_do_not_import_each_other():
    code = ("import sys, ipeep.io.loader as l; l.input_kinds(); "
            "print(any(m.startswith('ipeep.sweep') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_a_bundled_study_loads_by_name_from_python_with_its_bundled_files(tmp_path, monkeypatch):
    """``ipeep.load_study("la-san-diego")`` as ``ipeep review la-san-diego``: the bundled study, its references
    resolved beside it (not in the working folder); ``ipeep.load(name, Study)`` looks in the studies folder."""
    import ipeep
    from ipeep.data import path as bundled
    from ipeep.io.loader import load
    from ipeep.model.study import Study

    monkeypatch.chdir(tmp_path)
    loaded = ipeep.load_study("la-san-diego")
    assert loaded.path == bundled("studies/la-san-diego.yaml")
    assert all(p.is_relative_to(bundled("studies/la-san-diego.yaml").parents[1]) for p in loaded.files.values())
    assert isinstance(load("nec", Study), Study)


def test_parse_reads_uncertain_quantities_as_nominal_unless_told_there_are_none(trainset_doc):
    from ipeep.io.loader import parse
    from ipeep.model import Trainset

    doc = {**trainset_doc, "max_speed": {"value": "100 mph", "uncertainty": "5 mph"}}
    assert parse(doc, Trainset).max_speed == pytest.approx(100 * 0.44704, rel=1e-12)
    with pytest.raises(InputError) as info:  # nominal=False: the document is validated as it is
        parse(doc, Trainset, nominal=False)
    assert info.value.problems[0].field.startswith("max_speed")
