"""Validated files kept by content: an unchanged file gives back the same object, a changed one (whatever its
modification time) is read afresh, the cache is bounded, and bad files are reported every time."""

from __future__ import annotations

import os
import shutil

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.data import path as bundled
from ipeep.errors import InputError
from ipeep.io import kept
from ipeep.io.kept import clear_kept, kept_files, load_kept
from ipeep.io.loader import load
from ipeep.io.study import load_study
from ipeep.model import Trainset


@pytest.fixture(autouse=True)
def empty_cache():
    clear_kept()
    yield
    clear_kept()


def _rewrite_keeping_mtime(path, text: str) -> None:
    """Write ``text`` to ``path`` and put its modification time back: only the content says it changed."""
    st = path.stat()
    path.write_text(text)
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def test_an_unchanged_file_gives_the_same_object_and_a_changed_one_is_read_again(tmp_path):
    path = tmp_path / "t.yaml"
    shutil.copy(bundled("trainsets/metroliner.yaml"), path)
    first = load_kept(path, Trainset)
    assert first == load(path, Trainset) and load_kept(path, Trainset) is first
    path.write_text(path.read_text())  # rewritten, same bytes: still the same object
    assert load_kept(path, Trainset) is first
    text = path.read_text()
    assert "max_speed: 120 mph" in text
    _rewrite_keeping_mtime(path, text.replace("max_speed: 120 mph", "max_speed: 121 mph"))  # same length
    second = load_kept(path, Trainset)
    assert second is not first and second.max_speed == pytest.approx(121 * 0.44704, rel=1e-12)
    assert first.max_speed == pytest.approx(120 * 0.44704, rel=1e-12)


def test_the_kept_files_are_bounded_in_number_and_bytes(tmp_path, monkeypatch):
    monkeypatch.setattr(kept, "FILES_KEPT", 3)
    paths = []
    for i in range(5):
        paths.append(tmp_path / f"t{i}.yaml")
        shutil.copy(bundled("trainsets/metroliner.yaml"), paths[-1])
    objects = [load_kept(p, Trainset) for p in paths]
    assert kept_files() == 3
    assert load_kept(paths[4], Trainset) is objects[4]  # among the three most recent
    assert load_kept(paths[0], Trainset) is not objects[0]  # the least recently used went first
    size = paths[0].stat().st_size
    monkeypatch.setattr(kept, "KEPT_BYTES", 2 * size)
    clear_kept()
    for p in paths[:3]:
        load_kept(p, Trainset)
    assert kept_files() == 2  # the bytes of three files exceed the bound
    monkeypatch.setattr(kept, "KEPT_BYTES", size - 1)
    clear_kept()
    big = load_kept(paths[0], Trainset)
    assert kept_files() == 0 and load_kept(paths[0], Trainset) is not big  # larger than the bound: never kept


def test_a_bad_file_is_reported_every_time_and_never_kept(tmp_path):
    path = tmp_path / "t.yaml"
    text = bundled("trainsets/metroliner.yaml").read_text()
    path.write_text(text.replace("max_speed: 120 mph", "max_speed: -120 mph"))
    for _ in range(2):
        with pytest.raises(InputError) as info:
            load_kept(path, Trainset)
        [problem] = info.value.problems
        assert problem.file == str(path) and problem.field == "max_speed" and "greater than 0" in problem.message
    assert kept_files() == 0
    path.write_text(text)
    assert load_kept(path, Trainset).max_speed > 0


def _study_copy(tmp_path):
    """The bundled NEC study with its corridor and trainsets copied beside it."""
    data = bundled("studies/nec.yaml").parents[1]
    for folder in ("studies", "corridors", "trainsets"):
        shutil.copytree(data / folder, tmp_path / folder)
    return tmp_path / "studies" / "nec.yaml"


def test_a_study_loaded_again_shares_its_unchanged_files_and_reads_a_changed_one(tmp_path):
    study = _study_copy(tmp_path)
    first = load_study(study)
    again = load_study(study)
    assert again.corridor is first.corridor and again.baseline is first.baseline
    assert all(a is b for a, b in zip(again.candidates, first.candidates, strict=True))
    apt = tmp_path / "trainsets" / "apt-p.yaml"
    text = apt.read_text()
    assert "name: APT-P" in text
    _rewrite_keeping_mtime(apt, text.replace("name: APT-P", "name: APT-Q"))
    changed = load_study(study)
    assert [t.name for t in changed.candidates] == ["TGV-PSE", "APT-Q", "ET 403"]
    assert changed.candidates[1] is not first.candidates[1] and changed.candidates[0] is first.candidates[0]
    clear_kept()
    fresh = load_study(study)  # read afresh from every file: an equal study
    assert fresh.baseline is not changed.baseline and fresh == changed


def test_a_study_file_broken_after_a_good_load_is_refused_naming_file_field_and_item(tmp_path):
    study = _study_copy(tmp_path)
    load_study(study)
    corridor = tmp_path / "corridors" / "nec-washington-new-york.yaml"
    doc = yaml.safe_load(corridor.read_text())
    curve = next(i for i, c in enumerate(doc["curves"]) if c.get("name"))
    doc["curves"][curve]["degree"] = "-1 deg"
    corridor.write_text(yaml.safe_dump(doc, sort_keys=False))
    result = CliRunner().invoke(app, ["validate", str(study)])
    assert result.exit_code == 2, result.output
    out = " ".join(result.output.split())
    assert "nec-washington-new-york.yaml" in out and f"curves.{curve}.degree" in out
    assert f"curve {curve + 1} {doc['curves'][curve]['name']!r}" in out
