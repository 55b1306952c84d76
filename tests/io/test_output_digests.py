"""A file ipeep wrote in an output folder stays ipeep's only while it holds what ipeep wrote (its SHA-256 in the
folder's marker): changed since, it is the user's, refused, never overwritten or deleted (audit8 D7)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ipeep.errors import OutputError
from ipeep.io import output
from ipeep.io.output import MARKER, check_output_folder, write_folder_atomic

OLD = {"report.html": b"old html", "report.md": b"old md", "figures/a.png": b"old a", "figures/b.png": b"old b"}
NEW = {"report.html": b"new html", "report.md": b"new md", "figures/a.png": b"new a"}


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name != MARKER}


def marker(folder: Path) -> dict:
    return json.loads((folder / MARKER).read_text())


def test_the_marker_records_each_files_sha256(tmp_path):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    data = marker(out)
    assert data["files"] == sorted(OLD)  # as every version of ipeep reads it
    assert data["sha256"] == {name: hashlib.sha256(content).hexdigest() for name, content in OLD.items()}
    write_folder_atomic(out, NEW)  # nothing changed: replaced whole
    assert snapshot(out) == NEW and marker(out)["files"] == sorted(NEW)


@pytest.mark.parametrize("force", [False, True])
def test_a_file_changed_since_ipeep_wrote_it_is_never_overwritten(tmp_path, force):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    (out / "report.md").write_bytes(b"old md\nMY NOTES\n")
    before = snapshot(out)
    for call in (lambda: check_output_folder(out, force=force, names=["report.md"]),
                 lambda: write_folder_atomic(out, NEW, force=force)):
        with pytest.raises(OutputError, match=r"report.md, changed since ipeep wrote it.*even with --force") as err:
            call()
        assert str(out) in str(err.value)
    assert snapshot(out) == before
    assert not [p for p in tmp_path.iterdir() if p.name != "rep"]  # no staging folder left behind


def test_a_changed_file_ipeep_no_longer_writes_stays_forced(tmp_path):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    (out / "figures/b.png").write_bytes(b"my b")
    with pytest.raises(OutputError, match=r"changed since ipeep wrote them \(figures/b.png\).*--force"):
        write_folder_atomic(out, NEW)
    write_folder_atomic(out, NEW, force=True)  # written beside it; the changed file is neither deleted nor listed
    assert snapshot(out) == {**NEW, "figures/b.png": b"my b"}
    assert "figures/b.png" not in marker(out)["files"]
    with pytest.raises(OutputError, match="files ipeep did not write .figures/b.png."):
        write_folder_atomic(out, NEW)


def test_earlier_files_ipeep_no_longer_writes_go_when_forced_if_unchanged(tmp_path):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    (out / "notes.txt").write_text("mine")
    write_folder_atomic(out, {"report.html": b"x"}, force=True)  # ipeep's earlier files, unchanged, are removed
    assert snapshot(out) == {"report.html": b"x", "notes.txt": b"mine"}


@pytest.mark.parametrize("how", ["listed_by_hand", "wrong_digest", "link"])
def test_a_file_the_marker_does_not_vouch_for_is_the_users(tmp_path, how):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    data = marker(out)
    if how == "link":  # a link where ipeep's file was: ipeep deletes neither it nor what it points to
        (tmp_path / "mine.txt").write_text("mine")
        (out / "figures/b.png").unlink()
        (out / "figures/b.png").symlink_to(tmp_path / "mine.txt")
    else:
        (out / "mine.txt").write_text("mine")
        data["files"].append("mine.txt")  # a name added to the marker by hand
        if how == "wrong_digest":
            data["sha256"]["mine.txt"] = hashlib.sha256(b"something else").hexdigest()
        (out / MARKER).write_text(json.dumps(data))
    name = "figures/b.png" if how == "link" else "mine.txt"
    with pytest.raises(OutputError, match=name):
        write_folder_atomic(out, NEW)
    write_folder_atomic(out, NEW, force=True)
    assert (out / name).is_symlink() if how == "link" else (out / name).read_text() == "mine"
    assert (tmp_path / "mine.txt").read_text() == "mine" if how == "link" else True


def test_a_marker_of_an_earlier_version_lists_names_only_and_is_trusted(tmp_path):
    out = tmp_path / "rep"
    for name, data in OLD.items():
        (out / name).parent.mkdir(parents=True, exist_ok=True)
        (out / name).write_bytes(data)
    (out / "report.md").write_bytes(b"edited under the earlier version")
    (out / MARKER).write_text(json.dumps({"written_by": "ipeep", "files": sorted(OLD)}))
    write_folder_atomic(out, NEW)  # an upgrade does not lock the user out: its files count as ipeep's, as before
    assert snapshot(out) == NEW and set(marker(out)["sha256"]) == set(NEW)


def test_a_file_changed_while_the_new_folder_is_written_is_kept(tmp_path, monkeypatch):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    plain = output._write_plain

    def write_and_edit(path, data):
        plain(path, data)
        (out / "figures/b.png").write_bytes(b"edited meanwhile")

    monkeypatch.setattr(output, "_write_plain", write_and_edit)
    with pytest.raises(OutputError, match="figures/b.png"):
        write_folder_atomic(out, NEW)
    assert snapshot(out) == {**OLD, "figures/b.png": b"edited meanwhile"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]


def test_review_refuses_an_edited_report_before_any_model_runs(tmp_path, monkeypatch):
    from ipeep.cli import app
    from ipeep.report.render import REPORT_FILES

    monkeypatch.setattr("ipeep.review.process.review_study", lambda *a, **k: pytest.fail("the review ran"))
    out = write_folder_atomic(tmp_path / "r1", {name: b"ipeep's" for name in REPORT_FILES})
    with (out / "report.md").open("ab") as fh:
        fh.write(b"MINE\n")
    for extra in ([], ["--force"]):
        result = CliRunner().invoke(app, ["review", "la-san-diego", "-o", str(out), *extra])
        said = " ".join(result.output.replace("│", " ").split())
        assert result.exit_code == 2, result.output
        assert "report.md, changed since ipeep wrote it" in said and "--force" in said and str(out) in said
        assert (out / "report.md").read_bytes() == b"ipeep'sMINE\n"


def test_review_refuses_an_edited_figure_it_would_draw_again_before_any_model_runs(tmp_path, monkeypatch):
    """Even forced, a figure the review may draw and that was changed since ipeep wrote it is refused before the
    review runs. A changed figure it cannot draw (a ride figure of a train not reviewed: la-san-diego has five
    trains, two with one candidate named twice) and a file ipeep never wrote are left for the report's writing."""
    from ipeep.cli import app
    from ipeep.report.render import REPORT_FILES

    class Ran(Exception):
        pass

    def review(*a, **k):
        raise Ran

    monkeypatch.setattr("ipeep.review.process.review_study", review)
    figures = {f"figures/{name}.png": b"png" for name in ("speed_distance", "ride_2", "ride_9")}
    out = write_folder_atomic(tmp_path / "r1", {**{name: b"ipeep's" for name in REPORT_FILES}, **figures})
    (out / "figures/ride_2.png").write_bytes(b"my figure")
    (out / "figures/ride_9.png").write_bytes(b"my figure")
    (out / "figures/cash_flows.png").write_bytes(b"mine: ipeep never wrote it")
    result = CliRunner().invoke(app, ["review", "la-san-diego", "-o", str(out), "--force"])
    said = " ".join(result.output.replace("│", " ").split())
    assert result.exit_code == 2 and "holds figures/ride_2.png, changed since ipeep wrote it;" in said, said
    result = CliRunner().invoke(app, ["review", "la-san-diego", "-o", str(out), "--force",
                                      "--candidate", "LRC", "--candidate", "LRC"])
    assert "internal error: Ran" in result.output  # the review started (and stopped here)
    assert (out / "figures/ride_2.png").read_bytes() == b"my figure"


def test_sweep_refuses_an_edited_summary_before_any_case_runs(tmp_path, monkeypatch):
    from ipeep.cli import app
    from ipeep.data import path as bundled

    monkeypatch.setattr("ipeep.sweep.runner.run_sweep", lambda *a, **k: pytest.fail("the sweep ran"))
    out = write_folder_atomic(tmp_path / "sum", {"summary.md": b"ipeep's", "axis-x.png": b"png"})
    (out / "axis-x.png").write_bytes(b"my png")
    result = CliRunner().invoke(app, ["sweep", str(bundled("sweeps/nec-mass.yaml")), "-o", str(tmp_path / "s.csv"),
                                      "--summary", str(out)])
    said = " ".join(result.output.replace("│", " ").split())
    assert result.exit_code == 2 and "axis-x.png" in said and "changed since ipeep wrote" in said, result.output
    assert (out / "axis-x.png").read_bytes() == b"my png"


def test_a_staging_folder_a_kill_left_with_a_half_written_file_is_removed(tmp_path):
    out = write_folder_atomic(tmp_path / "rep", OLD)
    staging = tmp_path / ".rep.ipeep-staging-x1"
    (staging / "figures").mkdir(parents=True)
    (staging / MARKER).write_bytes(output._marker_bytes({n: {hashlib.sha256(d).hexdigest()} for n, d in NEW.items()}))
    (staging / "report.html").write_bytes(NEW["report.html"])
    (staging / "figures/a.png").write_bytes(NEW["figures/a.png"][:2])  # killed while writing it
    check_output_folder(out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"] and snapshot(out) == OLD
    (staging / "figures").mkdir(parents=True)  # a file the marker does not list: left alone
    (staging / MARKER).write_bytes(output._marker_bytes({}))
    (staging / "figures/mine.png").write_bytes(b"mine")
    check_output_folder(out)
    assert (staging / "figures/mine.png").read_bytes() == b"mine"
