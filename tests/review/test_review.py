"""The review process end to end: every figure of the report equals the individual model run behind it."""

from __future__ import annotations

import json
import re
import shutil

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.criteria import assess_crashworthiness, modify_for_north_america
from ipeep.curves import curve_restrictions, curve_table
from ipeep.data import bundled_files
from ipeep.economics import TripFigures, trainset_cost
from ipeep.io.study import load_study
from ipeep.review.measures import hms
from ipeep.review.process import running_speeds
from ipeep.ride import ride_quality
from ipeep.tpc import simulate
from tests.review.conftest import review_of

STUDIES = sorted(rel for rel in bundled_files() if rel.startswith("studies/"))
runner = CliRunner()


@pytest.fixture(scope="module", params=STUDIES)
def reviewed(request):
    return review_of(request.param)


def independent_runs(loaded):
    """Each trainset run on its own, the way the report says it was: modified, then with its curve speeds."""
    out = {}
    for trainset in loaded.trainsets:
        modified, _ = modify_for_north_america(trainset, loaded.corridor)
        restrictions = curve_restrictions(modified, loaded.corridor) if loaded.study.use_curve_speeds else ()
        out[trainset.name] = (modified, simulate(modified, loaded.corridor, restrictions=restrictions,
                                                 load_factor=loaded.study.load_factor))
    return out


def test_every_bundled_study_is_reviewed():
    assert len(STUDIES) >= 3


def test_performance_figures_equal_the_model_runs(reviewed):
    loaded, review, doc = reviewed
    runs = independent_runs(loaded)
    matrix_row = next(r for r in doc.matrix if r.measure.startswith("Run time"))
    for train, cell in zip(review.trains, matrix_row.cells, strict=True):
        _, run = runs[train.name]
        perf = doc.data["trains"][review.trains.index(train)]["performance"]
        assert perf["summary"]["run_time_s"] == pytest.approx(run.summary["run_time_s"], rel=1e-12)
        assert perf["energy_kwh"]["net_input"] == pytest.approx(run.energy["net_input"], rel=1e-12)
        assert abs(perf["ledger_residual_kwh"]) < 1e-3 * run.energy["gross_input"]
        assert cell.text == hms(run.summary["run_time_s"])


def test_cost_curve_ride_and_crash_figures_equal_the_model_runs(reviewed):
    loaded, review, doc = reviewed
    runs = independent_runs(loaded)
    base_modified, base_run = runs[loaded.baseline.name]

    def trip(modified, run):
        electric = modified.propulsion.type.value == "electric"
        return TripFigures(run.summary["run_time_s"], run.energy["net_input"] if electric else 0.0,
                           run.energy.get("fuel_gallons", 0.0) if not electric else 0.0)

    for i, train in enumerate(review.trains):
        data = doc.data["trains"][i]
        modified, run = runs[train.name]
        cost = trainset_cost(modified, loaded.corridor, loaded.study.economics, trip(modified, run),
                             trip(base_modified, base_run))
        assert data["cost"]["life_cycle_cost"]["npv_usd"] == pytest.approx(cost.lcc.npv_usd, rel=1e-12)
        assert data["cost"]["patronage"] == pytest.approx(cost.patronage.to_dict())
        table = curve_table([modified], loaded.corridor).to_dict()
        assert [c["limiting_speed_m_per_s"] for c in data["curve_speeds"]["curves"]] == \
            pytest.approx([c["limiting_speed_m_per_s"] for c in table["curves"]])
        top = running_speeds(run)[1]
        seated = {e.type for e in modified.consist if modified.vehicle_types[e.type].seats > 0
                  and modified.vehicle_types[e.type].suspension is not None}
        assert {v["type_key"] for v in data["ride"]["vehicles"]} == seated
        for entry in data["ride"]["vehicles"]:
            ride = ride_quality(modified.vehicle_types[entry["type_key"]], top, corridor=loaded.corridor,
                                load_factor=run.summary["load_factor"])
            assert entry["top"]["wz_vertical_worst"] == pytest.approx(ride.worst_wz("vertical"), rel=1e-12)
        assert data["crashworthiness"]["status"] == assess_crashworthiness(modified).status.value


def test_matrix_verdicts_follow_the_figures(reviewed):
    _, review, doc = reviewed
    row = next(r for r in doc.matrix if r.measure.startswith("Run time"))
    base = doc.data["trains"][0]["performance"]["summary"]["run_time_s"]
    assert row.cells[0].verdict == "baseline"
    for cell, data in zip(row.cells[1:], doc.data["trains"][1:], strict=True):
        change = data["performance"]["summary"]["run_time_s"] / base - 1
        expected = "similar" if abs(change) <= 0.005 else ("better" if change < 0 else "worse")
        assert cell.verdict == expected


def test_report_sections_and_figures(reviewed):
    _, review, doc = reviewed
    ids = [s.id for s in doc.sections]
    assert ids == ["compatibility", "performance", "curve_speeds", "cost", "curving", "ride", "crashworthiness",
                   "qualitative", "special_features", "revenue", "support", "operational_safety", "appeal",
                   "environment", "operations", "crash_indicators"]
    names = {f.name for f in doc.figures}
    assert {"speed_distance", "energy_breakdown", "curve_speeds", "cash_flows", "curving_margins"} <= names
    assert all(f.png[:8] == b"\x89PNG\r\n\x1a\n" and len(f.png) > 2000 for f in doc.figures)


def test_cli_review_with_candidate_filter(tmp_path):
    study = bundled_files()["studies/la-san-diego.yaml"]
    loaded = load_study(study)
    name = loaded.candidates[0].name
    result = runner.invoke(app, ["review", str(study), "-o", str(tmp_path / "rep"), "--candidate", name,
                                 "--units", "si", "--json", str(tmp_path / "r.json")])
    assert result.exit_code == 0, result.output
    data = json.loads((tmp_path / "rep" / "report.json").read_text())
    assert [t["name"] for t in data["trains"]] == [loaded.baseline.name, name]
    assert json.loads((tmp_path / "r.json").read_text()) == data
    assert "km/h" in (tmp_path / "rep" / "report.md").read_text()
    bad = runner.invoke(app, ["review", str(study), "-o", str(tmp_path / "x"), "--candidate", "No Such Train"])
    assert bad.exit_code == 2 and "No Such Train" in bad.output


def test_broken_trainset_file_is_named_and_old_report_kept(tmp_path):
    src = bundled_files()["studies/la-san-diego.yaml"].parent.parent
    shutil.copytree(src, tmp_path / "data")
    study = tmp_path / "data" / "studies" / "la-san-diego.yaml"
    out = tmp_path / "rep"
    assert runner.invoke(app, ["review", str(study), "-o", str(out)]).exit_code == 0
    before = (out / "report.html").read_bytes()
    doc = yaml.safe_load(study.read_text())
    broken = tmp_path / "data" / doc["candidates"][0].replace("../", "")
    text, n = re.subn(r"(?m)^max_speed: .*$", "max_speed: 120 kg", broken.read_text())
    assert n == 1
    broken.write_text(text)
    missing = dict(doc, candidates=[*doc["candidates"], "../trainsets/nope.yaml"])
    study.write_text(yaml.safe_dump(missing))
    result = runner.invoke(app, ["review", str(study), "-o", str(out)])
    assert result.exit_code == 2
    assert str(broken.resolve()) in result.output and "nope.yaml" in result.output
    assert (out / "report.html").read_bytes() == before


def test_a_problem_found_while_reviewing_names_the_trains_file(tmp_path):
    # the schema leaves ``attributes`` free; the environment criterion (sec. 2.1) refuses a noise level that is
    # not a number while the review runs, and the problem is in the candidate's file, not the study's
    src = bundled_files()["studies/la-san-diego.yaml"].parent.parent
    shutil.copytree(src, tmp_path / "data")
    study = tmp_path / "data" / "studies" / "la-san-diego.yaml"
    candidate = tmp_path / "data" / yaml.safe_load(study.read_text())["candidates"][0].replace("../", "")
    doc = yaml.safe_load(candidate.read_text())
    doc.setdefault("attributes", {})["exterior_noise_dba_100ft"] = "loud"
    candidate.write_text(yaml.safe_dump(doc, sort_keys=False))
    result = runner.invoke(app, ["review", str(study), "-o", str(tmp_path / "rep")])
    assert result.exit_code == 2, result.output
    said = " ".join(result.output.split())
    assert "attributes.exterior_noise_dba_100ft" in said and candidate.name in said, said


def test_a_problem_in_a_corridor_field_found_while_reviewing_names_the_corridors_file(tmp_path):
    # a published schedule time shorter than a candidate's time saving: the cost step (sec. 2.4) refuses it,
    # and the problem is in the corridor's file
    src = bundled_files()["studies/la-san-diego.yaml"].parent.parent
    shutil.copytree(src, tmp_path / "data")
    study = tmp_path / "data" / "studies" / "la-san-diego.yaml"
    corridor = tmp_path / "data" / yaml.safe_load(study.read_text())["corridor"].replace("../", "")
    text, n = re.subn(r"(?m)^  schedule_time: .*$", "  schedule_time: 1 min", corridor.read_text())
    assert n == 1
    corridor.write_text(text)
    result = runner.invoke(app, ["review", str(study), "-o", str(tmp_path / "rep")])
    assert result.exit_code == 2, result.output
    said = " ".join(result.output.split())
    assert f"{corridor.name}: service.schedule_time: " in said and "time saving" in said, said


def test_a_vehicle_that_overturns_at_its_curve_speed_is_refused_naming_its_suspension(tmp_path):
    # a near-zero secondary lateral stiffness unloads a wheel of the RTL power car at the appendix-B curve speed:
    # its L/V is infinite, which neither the matrix nor report.json can hold; refused before any output
    src = bundled_files()["studies/la-san-diego.yaml"].parent.parent
    shutil.copytree(src, tmp_path / "data")
    train = tmp_path / "data" / "trainsets" / "turboliner-rtl.yaml"
    doc = yaml.safe_load(train.read_text())
    doc["vehicle_types"]["power_car"]["suspension"]["secondary"]["lateral_stiffness"] = "630 N/m"
    train.write_text(yaml.safe_dump(doc, sort_keys=False))
    study = tmp_path / "data" / "studies" / "la-san-diego.yaml"
    study.write_text(yaml.safe_dump(dict(yaml.safe_load(study.read_text()),
                                         candidates=["../trainsets/turboliner-rtl.yaml"])))
    out = tmp_path / "rep"
    result = runner.invoke(app, ["review", str(study), "-o", str(out), "--json", str(tmp_path / "r.json")])
    said = " ".join(result.output.split())
    assert result.exit_code == 2, said
    assert f"{train.name}: vehicle_types.power_car.suspension: " in said and "overturns in" in said, said
    assert not out.exists() and not (tmp_path / "r.json").exists()


def test_findings_name_each_candidate_and_follow_the_verdicts(reviewed):
    _, review, doc = reviewed
    assert len(doc.findings) == len(review.candidates)
    run_row = next(r for r in doc.matrix if r.measure.startswith("Run time"))
    for k, (t, text) in enumerate(zip(review.candidates, doc.findings, strict=True), start=1):
        assert text.startswith(f"{t.name}: ")
        verdict = run_row.cells[k].verdict
        if verdict in ("better", "worse"):
            before, _, after = text.partition("; worse on ")
            assert ("Run time" in (before if verdict == "better" else after))


def test_findings_flag_curving_limits_exceeded(reviewed):
    _, review, doc = reviewed
    for t, text in zip(review.candidates, doc.findings, strict=True):
        unsafe = [c for c in (t.results.get("curving") or {}).get("curves", []) if c["verdict"] != "safe"]
        assert ("exceeds a sec. 2.5 curving limit" in text) == bool(unsafe)


def test_line_supply_rows_and_supply_assumptions_follow_the_runs(reviewed):
    _, review, doc = reviewed
    electric = [t for t in review.trains if t.results["performance"]["summary"]["propulsion"] == "electric"]
    tables = {t.title: t for s in doc.sections for t in s.tables}
    if not electric:
        assert "Line supply (appendix A, power demand module)" not in tables
        return
    rows = {r[0]: r for r in tables["Line supply (appendix A, power demand module)"].rows}
    for t in electric:
        perf = t.results["performance"]
        assert rows[t.name][1] == f"{perf['summary']['line_voltage_factor']:.3f}"
        assert rows[t.name][3] == f"{perf['intensity']['peak_apparent_power_kva']:,.0f}"
        for text in perf["assumptions"]:
            assert f"{t.name}: {text}" in doc.assumptions
    ledger = {r[0]: r for r in tables["Energy ledger [kWh] (figure A-3 components)"].rows}
    assert "regeneration refused" in ledger


CHAPTER2_ROWS = ("Revenue less life-cycle cost", "Benefit-cost ratio over the baseline", "Enclosed space and ease",
                 "CO2 per passenger-mile", "Exterior noise against", "Operational safety a-i", "Collision kinetic",
                 "Longitudinal strength-to-weight", "Signal blocks against", "Friction brake energy",
                 "Propulsion up-rating")


def test_chapter2_rows_sections_and_missing_data_named(reviewed):
    """Issue 15: every new criterion has its matrix row and section; a datum not given is named, not guessed."""
    loaded, review, doc = reviewed
    for start in CHAPTER2_ROWS:
        assert any(r.measure.startswith(start) for r in doc.matrix), start
    sections = {s.id: s for s in doc.sections}
    for key in ("revenue", "support", "operational_safety", "appeal", "environment", "operations",
                "crash_indicators"):
        assert key in sections
    for table in sections["operational_safety"].tables[1:]:
        for row in table.rows:
            assert row[3] == "fail" or row[4].startswith("data missing: vehicle_types."), row
    econ, fare = loaded.study.economics, loaded.corridor.service.average_fare
    for train in review.trains:
        cb = train.results["revenue"]["cost_benefit"]
        cost = train.results["cost"]
        patronage = (cost["patronage"]["candidate_patronage_per_year"] if econ.patronage_from_schedule
                     else cost["patronage"]["baseline_patronage_per_year"])
        pv = sum(patronage * fare / (1 + econ.discount_rate) ** t for t in range(1, econ.horizon_years + 1))
        assert cb["revenue_pv_usd"] == pytest.approx(pv, rel=1e-9)
        assert cb["net_npv_usd"] == pytest.approx(pv - cost["life_cycle_cost"]["npv_usd"], rel=1e-9)
        if train is not review.baseline:
            rows = train.results["revenue"]["sensitivity"]["rows"]
            assert {"average_fare", "discount_rate"} <= {r["parameter"] for r in rows}
            assert all(r["bcr_low_case"] and r["bcr_high_case"] for r in rows)
        ke = train.results["crash_indicators"]["kinetic_energy_j"]
        assert ke == pytest.approx(0.5 * train.reviewed.mass_kg(loaded.study.load_factor)
                                   * loaded.study.collision_speed ** 2, rel=1e-12)
        env = train.results["environment"]["emissions"]
        if train.reviewed.propulsion.type.value != "electric":
            fuel = train.results["performance"]["energy_kwh"]["fuel_gallons"]
            assert env["co2_kg_per_trip"] == pytest.approx(fuel * 10.21, rel=5e-4)
        for block in train.results["operations"]["blocks"]:
            f = block["figures"]
            if f["braking_distance_m"] is None:
                assert block["status"] == "fail"
            elif "available_m" in f:
                assert (block["status"] == "fail") == (f["braking_distance_m"] > f["available_m"])
            else:
                assert block["note"].startswith("data missing: signalling.")


def test_todays_limits_shown_beside_the_1979_criteria(reviewed):
    # issue 15 item 9: 49 CFR 213.57 / 213.333 / Part 238, Weinstock, EN 12299 P_CT and ISO 2631-1 Wf rows, each
    # with its source, in every bundled review (or "data missing" naming the field)
    _, review, doc = reviewed
    sections = {s.id: s for s in doc.sections}
    titles = [t.title for t in sections["curving"].tables]
    curving_trains = [t for t in review.trains if (t.results.get("curving") or {}).get("curves")]
    if curving_trains:
        limits = next(t for t in sections["curving"].tables if t.title.startswith("Today's limits"))
        sources = {row[2] for row in limits.rows}
        assert {"49 CFR 213.57(d)(1)(i); 213.329(d)(1)(i)", "49 CFR 213.333 table 1; Part 238 app. C",
                "Weinstock (1984), ASME 84-WA/RT-1"} <= sources
        assert len(limits.rows) == 8 * len(curving_trains)
        pct = next(t for t in sections["curving"].tables if t.title.startswith("Comfort on curve transitions"))
        for row, train in zip(pct.rows, curving_trains, strict=True):
            curves = train.results["curving"]["curves"]
            if any(c["comfort_on_curve"] for c in curves):
                worst = max(c["comfort_on_curve"]["p_ct_standing_percent"] for c in curves if c["comfort_on_curve"])
                assert row[5] == f"{worst:.1f} %"
            else:
                assert "spiral_in" in row[1]
    else:
        assert not any(t.startswith("Today's limits") for t in titles)
    ride_trains = [t for t in review.trains if t.results.get("ride")]
    if ride_trains:
        sickness = next(t for t in sections["ride"].tables if t.title.startswith("Motion sickness"))
        assert len(sickness.rows) == len(ride_trains) and "P_DE" in sickness.note


def test_matrix_cells_carry_the_number_and_unit_behind_the_text(reviewed):
    from ipeep.review.measures import measures

    loaded, review, doc = reviewed
    numeric = {m.measure for m in measures()}
    frame = doc.matrix_frame()
    for row in doc.matrix:
        for t, cell in zip(review.trains, row.cells, strict=True):
            if row.measure in numeric and cell.text != "no data":
                assert cell.value is not None and cell.unit, (row.measure, t.name)
            if row.measure == "Run time (stops included)":
                assert cell.value == t.results["performance"]["summary"]["run_time_s"] and cell.unit == "s"
    cells = doc.data["matrix"][0]["cells"]
    assert all({"text", "verdict", "value", "unit"} <= set(c) for c in cells.values())
    assert len(frame) == len(doc.matrix) * len(review.trains)
    assert set(frame.columns) == {"issue", "measure", "trainset", "text", "verdict", "value", "unit"}


def test_review_workbook_has_a_sheet_per_section(reviewed, tmp_path):
    import openpyxl

    from ipeep.report.workbook import review_sheets, review_workbook_bytes

    _, review, doc = reviewed
    sheets, titles = review_sheets(doc)
    assert list(sheets)[0] == "Summary" and list(sheets)[-2:] == ["Assumptions", "Provenance"]
    assert len(sheets) == 3 + sum(1 for s in doc.sections if s.tables)
    (tmp_path / "r.xlsx").write_bytes(review_workbook_bytes(doc))
    wb = openpyxl.load_workbook(tmp_path / "r.xlsx")
    assert wb.sheetnames[0] == "Summary" and "Performance" in wb.sheetnames
    perf = [[c.value for c in row] for row in wb["Performance"].iter_rows()]
    assert any(review.baseline.name in (r[0] or "") for r in perf if r and isinstance(r[0], str))
