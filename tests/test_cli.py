"""The CLI core: validate, schema, examples, --version, exit statuses."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import yaml
from typer.testing import CliRunner

import ipeep
from ipeep.cli import app
from ipeep.data import bundled_files

runner = CliRunner()


def test_version():
    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0
    assert ipeep.__version__ in result.output


def test_validate_good_and_bad(tmp_path, trainset_doc, corridor_doc):
    good = tmp_path / "t.yaml"
    good.write_text(yaml.safe_dump(trainset_doc))
    corridor_doc["stations"][2]["position"] = "5 mi"
    bad = tmp_path / "c.yaml"
    bad.write_text(yaml.safe_dump(corridor_doc))
    result = runner.invoke(app, ["validate", str(good), "--json", str(tmp_path / "out.json")])
    assert result.exit_code == 0, result.output
    result = runner.invoke(app, ["validate", str(good), str(bad), "--json", str(tmp_path / "out.json")])
    assert result.exit_code == 2
    assert "stations out of order" in result.output
    report = json.loads((tmp_path / "out.json").read_text())
    assert [f["valid"] for f in report["files"]] == [True, False]


def test_validate_missing_file_exits_2(tmp_path):
    result = runner.invoke(app, ["validate", str(tmp_path / "missing.yaml")])
    assert result.exit_code == 2
    assert "cannot read file" in result.output


def test_schema():
    result = runner.invoke(app, ["schema", "trainset"])
    assert result.exit_code == 0
    assert json.loads(result.output)["title"] == "Trainset"
    assert json.loads(runner.invoke(app, ["schema", "sweep"]).output)["title"] == "SweepPlan"
    assert runner.invoke(app, ["schema", "nope"]).exit_code == 2


def test_every_bundled_file_validates():
    files = bundled_files()
    assert files, "no bundled data found"
    result = runner.invoke(app, ["validate", *map(str, files.values())])
    assert result.exit_code == 0, result.output


def test_examples_copy(tmp_path):
    result = runner.invoke(app, ["examples", "--copy", str(tmp_path / "ex")])
    assert result.exit_code == 0, result.output
    assert sorted(p.relative_to(tmp_path / "ex").as_posix() for p in (tmp_path / "ex").rglob("*.yaml")) == \
        sorted(bundled_files())
    again = runner.invoke(app, ["examples", "--copy", str(tmp_path / "ex")])
    assert again.exit_code == 2


def test_console_script_exit_status(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("kind: trainset\nname: x\n")
    proc = subprocess.run([sys.executable, "-m", "ipeep", "validate", str(bad)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr


def test_the_command_process_tunes_its_garbage_collector():
    """``ipeep`` collects less often than Python's default and skips the collection at exit (gc.freeze)."""
    from ipeep.cli import GC_THRESHOLDS

    code = ("import atexit, gc, sys; atexit.register(lambda: print(gc.get_threshold(), gc.get_freeze_count() > 0)); "
            "sys.argv = ['ipeep', '--version']; from ipeep.cli import main; main()")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[-1] == f"{GC_THRESHOLDS} True"


def test_input_path_accepts_files_and_bundled_names(tmp_path):
    from ipeep import InputError
    from ipeep.cliutil import input_path

    own = tmp_path / "nec"
    own.write_text("x")
    assert input_path(own) == own
    assert input_path("nec", "studies") == bundled_files()["studies/nec.yaml"]
    assert input_path("la-san-diego", "corridors") == bundled_files()["corridors/la-san-diego.yaml"]
    assert input_path("trainsets/lrc.yaml") == bundled_files()["trainsets/lrc.yaml"]
    with pytest.raises(InputError, match="no bundled file of that name"):
        input_path("no-such-study", "studies")


def test_commands_take_bundled_names(tmp_path):
    out = tmp_path / "run.json"
    result = runner.invoke(app, ["run", "metroliner", "nec-washington-new-york", "--json", str(out)])
    assert result.exit_code == 0, result.output
    assert json.loads(out.read_text())["summary"]["vehicles"] == 6
    assert runner.invoke(app, ["run", "no-such-train", "nec-washington-new-york"]).exit_code == 2


def test_packages_export_lazily_and_consistently():
    import importlib
    import subprocess
    import sys

    code = ("import sys, ipeep.cli; heavy = [m for m in ('scipy', 'matplotlib', 'pint') if m in sys.modules]; "
            "print(','.join(heavy))")
    heavy = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120).stdout.strip()
    assert heavy == "", f"the CLI imports {heavy} before running a command"
    module = importlib.import_module("ipeep.economics.sensitivity")  # must not shadow the function of its name
    economics = importlib.import_module("ipeep.economics")
    assert callable(economics.sensitivity) and economics.sensitivity is module.sensitivity
    for package in ("ipeep", "ipeep.tpc", "ipeep.curves", "ipeep.curving", "ipeep.ride", "ipeep.economics",
                    "ipeep.criteria", "ipeep.sweep", "ipeep.review"):
        mod = importlib.import_module(package)
        assert all(getattr(mod, name) is not None for name in mod.__all__)


def test_a_run_does_not_load_numpy_masked_arrays():
    """``np.unique`` imports numpy.ma on first use (a tenth of a cold ``ipeep run``): a run sorts its grid bounds
    and the electrification's section ends with ``ipeep.restrictions.sorted_unique`` instead."""
    import subprocess
    import sys

    code = ("import sys; from ipeep.cli import main; sys.argv = ['ipeep', 'run', 'metroliner', "
            "'nec-washington-new-york']\ntry:\n    main()\nexcept SystemExit:\n    pass\n"
            "sys.stderr.write('masked ' + str('numpy.ma' in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert "masked False" in proc.stderr, proc.stderr[-2000:]


def test_examples_json_and_bundled_sweep_names(tmp_path):
    out = tmp_path / "examples.json"
    assert runner.invoke(app, ["examples", "--json", str(out)]).exit_code == 0
    listed = {e["file"]: e["kind"] for e in json.loads(out.read_text())["examples"]}
    assert listed == {rel: listed[rel] for rel in bundled_files()} and listed["studies/nec.yaml"] == "study"
    dry = runner.invoke(app, ["sweep", "nec-mass", "--dry-run", "-o", str(tmp_path / "x.csv")])
    assert dry.exit_code == 0, dry.output
    assert dry.output.strip().endswith("cases")


def _files(tmp_path, trainset_doc, corridor_doc):
    train, route = tmp_path / "t.yaml", tmp_path / "c.yaml"
    train.write_text(yaml.safe_dump(trainset_doc))
    route.write_text(yaml.safe_dump(corridor_doc))
    return str(train), str(route)


def test_closed_pipe_keeps_the_json_and_exit_status(tmp_path, trainset_doc, corridor_doc):
    train, route = _files(tmp_path, trainset_doc, corridor_doc)
    out = tmp_path / "r.json"
    script = f"{sys.executable} -m ipeep run {train} {route} --json {out} | head -c 1 >/dev/null; " \
             "echo ${PIPESTATUS[0]}"
    result = subprocess.run(["bash", "-c", script], capture_output=True, text=True, timeout=120,
                            env={**__import__("os").environ, "COLUMNS": "200"})
    assert result.stdout.strip() == "0", result.stderr
    assert json.loads(out.read_text())["summary"]["run_time_s"] > 0
    assert "Traceback" not in result.stderr and "internal error" not in result.stderr


def test_si_output_prints_si_labels(tmp_path, trainset_doc, corridor_doc):
    train, route = _files(tmp_path, trainset_doc, corridor_doc)
    result = runner.invoke(app, ["run", train, route, "--units", "si"])
    assert result.exit_code == 0, result.output
    assert "m/s²" in result.output and "kWh / car-km" in result.output and "Wh / gross t-km" in result.output
    assert "** 2" not in result.output and "mile" not in result.output and "mph" not in result.output


def test_output_paths_are_checked_before_any_model_runs(tmp_path, trainset_doc, corridor_doc, monkeypatch):
    train, route = _files(tmp_path, trainset_doc, corridor_doc)
    monkeypatch.setattr("ipeep.tpc.simulate", lambda *a, **k: pytest.fail("a model ran"))
    (tmp_path / "dir.csv").mkdir()
    result = runner.invoke(app, ["run", train, route, "--json", str(tmp_path)])
    assert result.exit_code == 2 and "is a folder" in result.output
    mine = tmp_path / "mine.txt"
    mine.write_text("mine")
    result = runner.invoke(app, ["examples", "--copy", str(mine)])
    assert result.exit_code == 2 and "is a file" in result.output and mine.read_text() == "mine"
    plan = bundled_files()["sweeps/nec-mass.yaml"]
    for target, message in ((tmp_path / "dir.csv", "is a folder"), (mine.with_suffix(".csv"), "not written by ipeep")):
        if target.suffix == ".csv" and not target.exists() and "ipeep" in message:
            target.write_text("a,b\n")
        result = runner.invoke(app, ["sweep", str(plan), "-o", str(target)])
        assert result.exit_code == 2 and message in result.output, result.output
    assert mine.with_suffix(".csv").read_text() == "a,b\n"


def test_review_refuses_a_folder_of_user_files_before_reviewing(tmp_path, monkeypatch):
    monkeypatch.setattr("ipeep.review.process.review_study", lambda *a, **k: pytest.fail("the review ran"))
    (tmp_path / "notes.txt").write_text("mine")
    result = runner.invoke(app, ["review", "-o", str(tmp_path)])
    assert result.exit_code == 2 and "notes.txt" in result.output and "--force" in result.output
    (tmp_path / "report.html").write_text("my own page")
    result = runner.invoke(app, ["review", "-o", str(tmp_path), "--force"])
    assert result.exit_code == 2 and "report.html" in result.output and "does not overwrite" in result.output
    assert (tmp_path / "report.html").read_text() == "my own page"


def test_a_full_file_system_is_exit_2(tmp_path, trainset_doc, corridor_doc):
    import resource

    train, route = _files(tmp_path, trainset_doc, corridor_doc)
    out = tmp_path / "r.json"

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))

    result = subprocess.run([sys.executable, "-m", "ipeep", "run", train, route, "--json", str(out)],
                            capture_output=True, text=True, timeout=120, preexec_fn=limit)
    assert result.returncode == 2, result.stderr
    assert "File too large" in result.stderr and "internal error" not in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.yaml", "t.yaml"]


@pytest.mark.parametrize(("text", "refused"), [
    ("run time  nan min", True), ("peak power  -inf kW", True), ("Infinity", True), ("NaN", True),
    ("maxspeed values not understood: ['nan', 'fast']", False), ('the value "inf" was read as text', False),
    ("nanoliner, info", False), ("12.5 mph", False)])
def test_printed_output_refuses_a_non_finite_number_but_not_quoted_text(text, refused):
    from rich.table import Table

    from ipeep.cliutil import _FiniteHook
    from ipeep.io.output import NonFiniteError

    table = Table("what")
    table.add_row(text)
    for item in (text, table):
        if refused:
            with pytest.raises(NonFiniteError, match="not a finite number"):
                _FiniteHook().process_renderables([item])
        else:
            assert _FiniteHook().process_renderables([item]) == [item]


def test_two_outputs_at_one_path_are_refused_before_any_model_runs(tmp_path, trainset_doc, corridor_doc,
                                                                   monkeypatch):
    # one would silently replace the other (the JSON kept in place of the results table, the CSV of the workbook)
    train, route = _files(tmp_path, trainset_doc, corridor_doc)
    monkeypatch.setattr("ipeep.tpc.simulate", lambda *a, **k: pytest.fail("a model ran"))
    monkeypatch.setattr("ipeep.sweep.runner.run_sweep", lambda *a, **k: pytest.fail("a sweep ran"))
    same = tmp_path / "same.out"
    plan = str(bundled_files()["sweeps/nec-mass.yaml"])
    for args, flags in (
            (["run", train, route, "--json", str(same), "--csv", str(same)], ("--csv", "--json")),
            (["compare", train, train, route, "--xlsx", str(same), "--csv", str(tmp_path / "." / "same.out")],
             ("--csv", "--xlsx")),
            (["sweep", plan, "-o", str(tmp_path / "s.csv"), "--json", str(tmp_path / "s.csv"), "--in-process"],
             ("--output", "--json")),
            (["sweep", plan, "-o", str(tmp_path / "s.csv"), "--json", str(tmp_path / "s.csv.journal.jsonl")],
             (".journal.jsonl beside --output", "--json")),
            (["sweep", plan, "-o", str(tmp_path / "s.csv"), "--summary", str(tmp_path / "s.csv")],
             ("--output", "--summary")),
            (["review", "nec", "-o", str(same), "--json", str(same)], ("--out", "--json")),
            (["import", "ttobench", str(tmp_path / "t.json"), "-o", str(same), "--json", str(same)],
             ("--output", "--json"))):
        result = runner.invoke(app, args)
        said = " ".join(result.output.split())
        assert result.exit_code == 2 and "name the same file" in said and all(f in said for f in flags), said
    # an output inside a folder another writes as a whole: refused before any model runs, as the folder would be
    rep, summary = tmp_path / "rep", tmp_path / "summary"
    for args, flags in (
            (["review", "nec", "-o", str(rep), "--json", str(rep / "r.json")], ("--json", "--out")),
            (["sweep", plan, "-o", str(summary / "s.csv"), "--summary", str(summary)], ("--output", "--summary")),
            (["sweep", plan, "-o", str(tmp_path / "s.csv"), "--summary", str(summary), "--json",
              str(summary / "deep" / "s.json")], ("--json", "--summary"))):
        result = runner.invoke(app, args)
        said = " ".join(result.output.split())
        assert result.exit_code == 2 and "lies inside the folder" in said and all(f in said for f in flags), said
    assert list(tmp_path.glob("s.csv*")) == [] and not same.exists() and not rep.exists() and not summary.exists()
    monkeypatch.undo()
    ok = runner.invoke(app, ["run", train, route, "--json", str(tmp_path / "r.json"), "--csv", str(tmp_path / "r.csv")])
    assert ok.exit_code == 0, ok.output
