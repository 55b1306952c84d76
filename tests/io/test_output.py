"""Outputs lose nothing: output folders are ipeep's only by their marker, swaps are atomic under a kill,
output paths are checked before anything runs, and no non-finite number is written."""

from __future__ import annotations

import errno
import json
import os
import signal
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ipeep.errors import OutputError
from ipeep.io import output
from ipeep.io.output import (
    MARKER,
    NonFiniteError,
    check_output_file,
    check_output_folder,
    recover_output_folder,
    write_csv_atomic,
    write_folder_atomic,
    write_json_atomic,
)

OLD = {"report.html": b"old html", "figures/a.png": b"old a", "figures/b.png": b"old b"}
NEW = {"report.html": b"new html", "figures/a.png": b"new a", "report.json": b"{}"}


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def ours(files: dict[str, bytes]) -> dict[str, bytes]:
    return {k: v for k, v in files.items() if k != MARKER}


names = st.text(st.sampled_from("abcxyz_-."), min_size=1, max_size=8).filter(lambda n: n not in (".", ".."))
user_trees = st.dictionaries(st.lists(names, min_size=1, max_size=3).map("/".join), st.binary(max_size=64),
                             min_size=1, max_size=6)


def _plant(folder: Path, tree: dict[str, bytes]) -> dict[str, bytes]:
    planted = {}
    for rel, data in tree.items():
        path = folder / rel
        if any(p.is_file() for p in [*path.parents][: len(Path(rel).parts) - 1]) or path.is_dir():
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
        planted[rel] = data
    return planted


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(tree=user_trees, force=st.booleans(), earlier=st.booleans())
def test_a_folder_of_user_files_keeps_every_byte(tmp_path_factory, tree, force, earlier):
    out = tmp_path_factory.mktemp("out")
    if earlier:
        write_folder_atomic(out, OLD)
    planted = _plant(out, tree)
    clash = [n for n in NEW if n in planted or any(n.startswith(p + "/") for p in planted)]
    if not force or clash:
        with pytest.raises(OutputError):
            write_folder_atomic(out, NEW, force=force)
    else:
        write_folder_atomic(out, NEW, force=True)
        after = snapshot(out)
        assert {k: after[k] for k in NEW} == NEW
        assert not {k for k in OLD if k not in NEW and k not in planted} & set(after)  # stale ipeep files go
    after = snapshot(out)
    assert {k: after.get(k) for k in planted} == planted
    assert not [p for p in out.parent.iterdir() if p.name.startswith(f".{out.name}.")]


def test_empty_or_missing_or_own_folder_is_replaced_whole(tmp_path):
    out = tmp_path / "rep"
    write_folder_atomic(out, OLD)
    assert ours(snapshot(out)) == OLD
    write_folder_atomic(out, NEW)
    assert ours(snapshot(out)) == NEW
    assert json.loads((out / MARKER).read_text())["files"] == sorted(NEW)
    empty = tmp_path / "empty"
    empty.mkdir()
    write_folder_atomic(empty, NEW)
    assert ours(snapshot(empty)) == NEW
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty", "rep"]


def test_a_file_is_never_replaced_by_a_folder(tmp_path):
    target = tmp_path / "notes.txt"
    target.write_text("mine")
    for force in (False, True):
        with pytest.raises(OutputError, match="is a file, not a folder"):
            check_output_folder(target, force=force)
        with pytest.raises(OutputError):
            write_folder_atomic(target, NEW, force=force)
    assert target.read_text() == "mine"


def test_working_directory_is_written_in_place(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.txt").write_text("mine")
    with pytest.raises(OutputError, match="mine.txt"):
        write_folder_atomic(".", NEW)
    write_folder_atomic(".", NEW, force=True)
    assert (tmp_path / "mine.txt").read_text() == "mine" and Path.cwd() == tmp_path


OPS = ("rename", "replace", "unlink", "rmdir", "mkdir", "_exchange", "write")


def _killed_write(target: Path, kill_at: int, use_exchange: bool) -> None:
    """Fork; in the child count file-system operations and die (no clean-up of any kind) at ``kill_at``."""
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        try:
            count = [0]

            def counted(fn):
                def inner(*a, **k):
                    count[0] += 1
                    if count[0] == kill_at:
                        os.kill(os.getpid(), signal.SIGKILL)
                    return fn(*a, **k)
                return inner

            for name in OPS[:-2]:
                setattr(os, name, counted(getattr(os, name)))
            output._exchange = counted(output._exchange) if use_exchange else (lambda a, b: False)
            output._write_plain = counted(output._write_plain)
            write_folder_atomic(target, NEW)
        finally:
            os._exit(0)
    os.waitpid(pid, 0)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(kill_at=st.integers(1, 40), use_exchange=st.booleans())
def test_a_kill_at_any_point_of_the_swap_leaves_old_or_new(tmp_path_factory, kill_at, use_exchange):
    base = tmp_path_factory.mktemp("kill")
    out = base / "rep"
    write_folder_atomic(out, OLD)
    _killed_write(out, kill_at, use_exchange)
    if use_exchange:  # an atomic exchange: old or new at every instant, before any recovery
        assert ours(snapshot(out)) in (OLD, NEW)
    recover_output_folder(out)
    assert ours(snapshot(out)) in (OLD, NEW)
    assert sorted(p.name for p in base.iterdir()) == ["rep"]
    write_folder_atomic(out, NEW)
    assert ours(snapshot(out)) == NEW


def test_leftover_old_folder_of_a_killed_swap_is_restored(tmp_path):
    out = tmp_path / "rep"
    write_folder_atomic(out, OLD)
    os.rename(out, tmp_path / ".rep.old")
    check_output_folder(out)
    assert ours(snapshot(out)) == OLD


def test_output_file_checks(tmp_path):
    (tmp_path / "dir").mkdir()
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="is a folder"):
        check_output_file(tmp_path / "dir")
    with pytest.raises(OutputError, match="not a regular file"):
        check_output_file(tmp_path / "fifo")
    with pytest.raises(OutputError, match="not a folder|Not a directory"):
        check_output_file(tmp_path / "file" / "out.json")
    check_output_file(tmp_path / "new" / "out.json")


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EFBIG])
def test_full_disk_is_an_output_error(tmp_path, monkeypatch, code):
    def full(*args):
        raise OSError(code, os.strerror(code))

    monkeypatch.setattr(output.os, "fsync", full)
    with pytest.raises(OutputError, match=os.strerror(code)):
        write_json_atomic(tmp_path / "r.json", {"a": 1})
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_numbers_are_refused_by_name(tmp_path, bad):
    import numpy as np

    with pytest.raises(NonFiniteError) as err:
        write_json_atomic(tmp_path / "r.json", {"summary": {"run_time_s": np.float64(bad)}})
    assert err.value.problems[0].field == "summary.run_time_s"
    with pytest.raises(NonFiniteError, match="row 2"):
        write_csv_atomic(tmp_path / "r.csv", ["a"], [[1.0], [bad]])
    assert list(tmp_path.iterdir()) == []


def _run_json(path, *extra):
    from typer.testing import CliRunner

    from ipeep.cli import app

    return CliRunner().invoke(app, ["curve-speeds", "metroliner", "nec-washington-new-york", "--json", str(path),
                                    *extra])


def test_an_output_file_ipeep_did_not_write_is_never_replaced(tmp_path):
    """--json onto a user's file: exit 2 before any model runs, naming the file; every byte stays."""
    mine = tmp_path / "notes.json"
    mine.write_bytes(b'{"my": "notes"}\n')
    result = _run_json(mine)
    assert result.exit_code == 2
    assert "was not written by ipeep" in result.output and "notes.json" in result.output
    assert mine.read_bytes() == b'{"my": "notes"}\n'


@pytest.mark.parametrize("target", ["nowhere.json", "notes.json", "sub"])
def test_a_symbolic_link_at_the_output_path_is_neither_replaced_nor_followed(tmp_path, target):
    # a link pointing nowhere, at a user's file or at a folder: exit 2 naming it, the link and its target as they were
    (tmp_path / "notes.json").write_text("mine")
    (tmp_path / "sub").mkdir()
    link = tmp_path / "out.json"
    link.symlink_to(tmp_path / target)
    with pytest.raises(OutputError, match="is a symbolic link"):
        write_json_atomic(link, {"a": 1})
    result = _run_json(link)
    said = " ".join(result.output.replace("│", " ").split())  # the option's error box wraps the message
    assert result.exit_code == 2 and "is a symbolic link" in said and "out.json" in said
    assert link.is_symlink() and os.readlink(link) == str(tmp_path / target)
    assert (tmp_path / "notes.json").read_text() == "mine" and list((tmp_path / "sub").iterdir()) == []
    assert not (tmp_path / "nowhere.json").exists()


def test_ipeep_replaces_its_own_output_file_but_not_once_it_was_edited(tmp_path):
    out, table = tmp_path / "speeds.json", tmp_path / "speeds.csv"
    assert _run_json(out, "--csv", str(table)).exit_code == 0
    first = json.loads(out.read_text())
    assert _run_json(out, "--csv", str(table)).exit_code == 0  # its own results: replaced
    assert json.loads(out.read_text()) == first
    with out.open("a") as fh:
        fh.write(" ")  # edited by the user since
    edited = out.read_bytes()
    result = _run_json(out)
    assert result.exit_code == 2 and "changed since" in result.output
    assert out.read_bytes() == edited


def test_the_record_of_written_files_is_bounded_and_keeps_the_newest(tmp_path, monkeypatch):
    monkeypatch.setenv("IPEEP_STATE_DIR", str(tmp_path / "state"))
    monkeypatch.setattr(output, "MAX_RECORDED", 3)
    monkeypatch.setattr(output, "_CLAIMED", set())
    paths = [tmp_path / f"out{i}.json" for i in range(5)]
    for path in paths:
        output.claim_output_file(path)
        output.write_json_atomic(path, {"i": path.name})
    record = json.loads(output.written_record().read_text())
    assert list(record) == [str(p) for p in paths[-3:]]
    monkeypatch.setattr(output, "_CLAIMED", set())
    output.claim_output_file(paths[-1])  # remembered: may be replaced
    with pytest.raises(OutputError, match="was not written by ipeep"):
        output.claim_output_file(paths[0])  # forgotten: refused, never lost
    monkeypatch.setattr(output, "MAX_HASHED_BYTES", 4)
    with pytest.raises(OutputError, match="was not written by ipeep"):
        output.claim_output_file(paths[-1])  # too large to be read back: refused too


def test_plots_into_a_user_folder_keep_the_users_files(tmp_path):
    """--plot DIR: a file of the user's under a name ipeep would write is refused (exit 2) and kept; ipeep's own
    plots are replaced on the next run."""
    from typer.testing import CliRunner

    from ipeep.cli import app

    folder = tmp_path / "plots"
    args = ["run", "metroliner", "nec-washington-new-york", "--plot", str(folder)]
    assert CliRunner().invoke(app, args).exit_code == 0
    names = sorted(p.name for p in folder.iterdir())
    assert names and CliRunner().invoke(app, args).exit_code == 0  # its own plots: replaced
    mine = folder / names[0]
    mine.write_bytes(b"my figure")
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2 and "was not written by ipeep" in result.output
    assert mine.read_bytes() == b"my figure"


def test_a_record_that_cannot_be_kept_is_named_in_the_refusal(tmp_path, monkeypatch):
    state = tmp_path / "state"
    state.mkdir()
    monkeypatch.setenv("IPEEP_STATE_DIR", str(state / "ipeep"))
    monkeypatch.setattr(output.os, "access", lambda path, mode: Path(path) != state)
    out = tmp_path / "out.json"
    out.write_text("{}")
    with pytest.raises(OutputError, match="cannot keep its record .* set IPEEP_STATE_DIR"):
        output.claim_output_file(out)
