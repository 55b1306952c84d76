"""The journal (durable, torn lines cut, one writer, base fingerprint) and the results tables."""

from __future__ import annotations

import csv
import importlib.util
import json

import pytest

from ipeep.errors import InputError, OutputError
from ipeep.sweep import store
from ipeep.sweep.store import Journal, check_output, journal_path, write_table


def record(i: int, **extra) -> dict:
    return {"id": f"case{i}", "index": i, "overrides": {"x": i}, "outputs": {"y": i * 0.1}, "error": None, **extra}


def test_journal_reopens_with_its_records(tmp_path):
    path = tmp_path / "j.jsonl"
    with Journal(path, "fp1") as j:
        j.append([record(1), record(2)])
    with Journal(path, "fp1") as j:
        assert sorted(j.records) == ["case1", "case2"]
        assert j.records["case2"]["outputs"] == {"y": 0.2}
        j.append([record(2, error="retried")])
    lines = path.read_text().splitlines()
    assert json.loads(lines[0]) == {"type": "header", "version": 1, "fingerprint": "fp1"}
    assert len(lines) == 4
    with Journal(path, "fp1") as j:  # the latest record of a case wins
        assert j.records["case2"]["error"] == "retried"


def test_non_finite_outputs_are_journaled_as_null(tmp_path):
    path = tmp_path / "j.jsonl"
    with Journal(path, "fp") as j:
        j.append([record(1), record(2, outputs={"y": float("nan"), "z": [float("-inf"), 1.5]}), record(3)])
    lines = path.read_text().splitlines()
    assert "NaN" not in lines[2] and "Infinity" not in lines[2]
    assert json.loads(lines[2])["outputs"] == {"y": None, "z": [None, 1.5]}
    assert [json.loads(lines[k])["outputs"] for k in (1, 3)] == [{"y": 0.1}, {"y": 3 * 0.1}]
    with Journal(path, "fp") as j:
        assert j.records["case2"]["outputs"] == {"y": None, "z": [None, 1.5]}


@pytest.mark.parametrize("edited", ["NaN", "-Infinity", "1e999"])
def test_a_record_edited_to_a_non_finite_number_is_dropped_and_its_case_runs_again(tmp_path, edited):
    path = tmp_path / "j.jsonl"
    with Journal(path, "fp") as j:
        j.append([record(1), record(2)])
    lines = path.read_text().splitlines()
    assert '"y": 0.2' in lines[2]
    path.write_text("\n".join([*lines[:2], lines[2].replace('"y": 0.2', f'"y": {edited}')]) + "\n")
    with Journal(path, "fp") as j:
        assert list(j.records) == ["case1"] and j.dropped_lines == 1


def test_torn_last_line_is_cut_before_appending(tmp_path):
    path = tmp_path / "j.jsonl"
    with Journal(path, "fp") as j:
        j.append([record(1), record(2)])
    text = path.read_bytes()
    path.write_bytes(text[:-25])  # a crash in the middle of writing the second record
    with Journal(path, "fp") as j:
        assert list(j.records) == ["case1"] and j.dropped_lines == 1
        j.append([record(3)])
    entries = [json.loads(line) for line in path.read_text().splitlines()]  # every line is whole JSON again
    assert [e.get("id") for e in entries] == [None, "case1", "case3"]


def test_other_fingerprint_foreign_file_and_second_writer_are_refused(tmp_path):
    path = tmp_path / "j.jsonl"
    with Journal(path, "fp") as j:
        with pytest.raises(InputError, match="another sweep is writing"):
            Journal(path, "fp")
        j.append([record(1)])
    with pytest.raises(InputError, match="different base"):
        Journal(path, "other")
    with Journal(path, "other", restart=True) as j:
        assert j.records == {}
    foreign = tmp_path / "notes.jsonl"
    foreign.write_text('{"hello": 1}\n')
    with pytest.raises(InputError, match="not a sweep journal"):
        Journal(foreign, "fp")


@pytest.mark.parametrize("text", ["precious\n", "precious", "precious\nmore\n", "[1, 2]\n"])
@pytest.mark.parametrize("restart", [False, True])
def test_a_file_ipeep_did_not_write_at_the_journal_path_is_left_alone(tmp_path, text, restart):
    # a user's file where the journal would go: neither appended to nor discarded by --restart, not even its last
    # line cut off as if torn
    path = tmp_path / "results.csv.journal.jsonl"
    path.write_text(text)
    with pytest.raises(InputError, match="not a sweep journal") as exc:
        Journal(path, "fp", restart=restart)
    assert exc.value.problems[0].file == str(path)
    assert path.read_text() == text


def test_a_header_torn_by_an_interrupted_first_write_starts_the_journal_again(tmp_path):
    path = tmp_path / "j.jsonl"
    path.write_text('{"fingerprint": "f')  # the sweep was killed while writing its first line
    with Journal(path, "fp") as j:
        assert j.records == {} and j.dropped_lines == 1
    assert json.loads(path.read_text()) == {"fingerprint": "fp", "type": "header", "version": 1}


def test_output_formats(tmp_path, monkeypatch):
    assert journal_path(tmp_path / "r.csv").name == "r.csv.journal.jsonl"
    with pytest.raises(InputError, match="name the output .csv or .parquet"):
        check_output(tmp_path / "r.xlsx")
    monkeypatch.setattr(store.importlib.util, "find_spec", lambda name: None)
    with pytest.raises(InputError, match="writing parquet needs pyarrow"):
        check_output(tmp_path / "r.parquet")


def test_csv_table_round_trips_floats(tmp_path):
    path = write_table(tmp_path / "r.csv", ["a", "b", "error"], [[0.1 + 0.2, "x", None], [1e-300, "y", "bad"]])
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["a", "b", "error"]
    assert float(rows[1][0]) == 0.1 + 0.2 and float(rows[2][0]) == 1e-300 and rows[1][2] == ""


@pytest.mark.skipif(importlib.util.find_spec("pyarrow") is None, reason="pyarrow is not installed")
def test_parquet_table_keeps_types_and_writes_mixed_columns_as_text(tmp_path):
    import pyarrow.parquet as pq

    path = write_table(tmp_path / "r.parquet", ["n", "mixed", "flag"], [[1, "a", True], [2.5, 3.0, False]])
    table = pq.read_table(path).to_pydict()
    assert table == {"n": [1.0, 2.5], "mixed": ["a", "3.0"], "flag": [True, False]}


# ---- the results table is replaced only if ipeep wrote it and nobody changed it since (audit8 D5) -------------

TABLE_AXES = [{"path": "trainset.vehicle_types.car.empty_mass", "values": ["80 short_ton", "92.5 short_ton"]}]


def _sweep(plan, output, **kw):
    from ipeep.sweep.executors import InProcessExecutor
    from ipeep.sweep.runner import run_sweep
    from tests.sweep.fakes import fake_run

    return run_sweep(plan, output, executor=InProcessExecutor(), case_function=fake_run, **kw)


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
def test_ipeep_replaces_its_own_table_resumed_or_restarted(write_plan, base_dir, suffix):
    if suffix == ".parquet" and importlib.util.find_spec("pyarrow") is None:
        pytest.skip("pyarrow is not installed")
    plan, output = write_plan(TABLE_AXES), base_dir / f"r{suffix}"
    first = _sweep(plan, output)
    table = output.read_bytes()
    assert _sweep(plan, output).skipped == first.total  # resumed: every case from the journal, the table replaced
    assert _sweep(plan, output, restart=True).computed == first.total  # restarted: every case run again
    assert output.read_bytes() == table
    assert store.table_digests(journal_path(output)) == (store.file_digest(output),)


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
@pytest.mark.parametrize("restart", [False, True])
def test_a_table_changed_since_ipeep_wrote_it_is_refused_before_any_case_runs(write_plan, base_dir, monkeypatch,
                                                                               suffix, restart):
    if suffix == ".parquet" and importlib.util.find_spec("pyarrow") is None:
        pytest.skip("pyarrow is not installed")
    from tests.sweep.fakes import CALLS_ENV

    plan, output = write_plan(TABLE_AXES), base_dir / f"r{suffix}"
    _sweep(plan, output)
    with output.open("ab") as fh:
        fh.write(b"my notes\n")
    edited, journal = output.read_bytes(), journal_path(output).read_bytes()
    calls = base_dir / "calls.txt"
    monkeypatch.setenv(CALLS_ENV, str(calls))
    with pytest.raises(OutputError, match="was not written by ipeep .or was changed since"):
        check_output(output)
    with pytest.raises(OutputError, match="changed since") as err:
        _sweep(plan, output, restart=restart)
    assert str(output) in str(err.value) and journal_path(output).name in str(err.value)
    assert output.read_bytes() == edited and journal_path(output).read_bytes() == journal and not calls.exists()
    output.unlink()  # as the message says: the table is written again from the journal's cases, none run
    assert _sweep(plan, output).computed == 0 and not calls.exists()


def test_a_users_file_at_the_path_of_a_journal_is_refused(write_plan, base_dir):
    plan, output = write_plan(TABLE_AXES), base_dir / "r.csv"
    _sweep(plan, output)
    output.unlink()
    output.write_text("a,b\n1,2\n")  # the user's own table where the old one was, its journal still beside it
    with pytest.raises(OutputError, match="was not written by ipeep"):
        _sweep(plan, output)
    assert output.read_text() == "a,b\n1,2\n"
    journal_path(output).unlink()  # no journal at all: refused too
    with pytest.raises(OutputError, match="was not written by ipeep"):
        _sweep(plan, output)
    assert output.read_text() == "a,b\n1,2\n"


def test_a_kill_between_the_journal_line_and_the_rename_leaves_a_table_ipeep_replaces(write_plan, base_dir,
                                                                                      monkeypatch):
    plan, output = write_plan(TABLE_AXES), base_dir / "r.csv"
    _sweep(plan, output)
    old = output.read_bytes()
    plan = write_plan(TABLE_AXES, outputs=["summary.run_time_s"])  # another table from the same cases
    with pytest.raises(InputError):  # another fingerprint: the journal is refused
        _sweep(plan, output)

    def killed(path, data):
        raise KeyboardInterrupt  # the journal has the new table's line, the old table is still in place

    monkeypatch.setattr(store, "write_bytes_atomic", killed)
    with pytest.raises(KeyboardInterrupt):
        _sweep(plan, output, restart=True)
    assert output.read_bytes() == old and len(store.table_digests(journal_path(output))) == 2
    monkeypatch.undo()
    _sweep(plan, output)
    assert output.read_bytes() != old


def test_a_journal_of_an_earlier_version_vouches_for_no_table(write_plan, base_dir):
    plan, output = write_plan(TABLE_AXES), base_dir / "r.csv"
    _sweep(plan, output)
    journal = journal_path(output)
    journal.write_text("".join(line + "\n" for line in journal.read_text().splitlines()
                               if json.loads(line)["type"] != "table"))
    with pytest.raises(OutputError, match="the next run writes it from them"):
        _sweep(plan, output)
    output.unlink()
    assert _sweep(plan, output).computed == 0 and output.exists()


def test_write_table_without_a_journal_is_an_output_file_like_csv(tmp_path):
    path = write_table(tmp_path / "t.csv", ["a"], [[1]])
    write_table(path, ["a"], [[2]])  # ipeep's own: replaced
    path.write_text("a\nmine\n")
    with pytest.raises(OutputError, match="was not written by ipeep"):
        write_table(path, ["a"], [[3]])
    assert path.read_text() == "a\nmine\n"
