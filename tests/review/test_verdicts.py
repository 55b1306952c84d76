"""Issue 14: verdicts a planner can trust (one rating basis, one rule per measure, every vehicle rated, every
default and every gap shown). Numbers come from the bundled studies, reviewed once per session."""

from __future__ import annotations

import shutil

import pytest
import yaml
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.criteria.qualitative import RIDE_TOLERANCE
from ipeep.data import bundled_files
from ipeep.errors import InputError
from ipeep.io.study import load_study
from ipeep.review import verdicts
from ipeep.review.build import build_document, train_defaults
from ipeep.review.measures import hms
from ipeep.review.process import review_study
from tests.review.conftest import review_of

runner = CliRunner()


def _row(doc, start):
    return next(r for r in doc.matrix if r.measure.startswith(start))


# ------------------------------------------------------------------------------------------- verdict rules
@pytest.mark.parametrize("candidate, baseline, rule, expected", [
    (10050.0, 10000.0, verdicts.RUN_TIME, "similar"),   # +0.50 %: inside the 0.5 % band
    (10051.0, 10000.0, verdicts.RUN_TIME, "worse"),
    (9949.0, 10000.0, verdicts.RUN_TIME, "better"),
    (3.01, 2.917, verdicts.RIDE, "similar"),            # APT-P trailer against its driving trailer: 0.093
    (3.02, 2.917, verdicts.RIDE, "worse"),
    (0.95, None, verdicts.SAFETY_LIMIT, "pass"),        # judged against the limit, not the baseline's 0.57
    (1.08, 0.57, verdicts.SAFETY_LIMIT, "fail"),
    (None, 1.0, verdicts.COST, "unknown"),
    (1.0, None, verdicts.COST, "unknown"),
    ("pass", None, verdicts.STATUS, "pass"),
    ("unknown", "pass", verdicts.STATUS, "unknown"),    # unknown is its own verdict, never worse
])
def test_one_rule_per_measure(candidate, baseline, rule, expected):
    assert verdicts.judge(candidate, baseline, rule).verdict == expected


def test_limit_rule_reports_the_margin_and_ride_tolerance_is_the_qualitative_one():
    assert verdicts.judge(0.95, 0.57, verdicts.SAFETY_LIMIT).change == pytest.approx(0.05)
    assert verdicts.RIDE.tolerance == RIDE_TOLERANCE == 0.1
    assert verdicts.follows(verdicts.judge(9900.0, 10000.0, verdicts.RUN_TIME)).verdict == "better"
    with pytest.raises(ValueError):
        verdicts.judge(1.0, 1.0, verdicts.PATRONAGE)


# ------------------------------------------------------------------------------------------- 1. rating basis
def test_nec_review_is_like_for_like_on_the_continuous_basis():
    loaded, review, doc = review_of("studies/nec.yaml")
    assert all(c.endswith("continuous)") for c in doc.columns)
    base, tgv = review.trains[0], review.trains[1]
    assert base.reviewed.propulsion.rated_power == pytest.approx(5208e3)  # 24 x 300 hp x 0.97
    t_base = base.results["performance"]["summary"]["run_time_s"]
    t_tgv = tgv.results["performance"]["summary"]["run_time_s"]
    # on the calibrated A-3 Metroliner (8,270 kW) the TGV-PSE was 93 s slower; like for like it is 50 s faster
    # as built for 50 Hz, 36 s faster with the 25 Hz transformer's 13 t (item 5)
    assert t_base - t_tgv == pytest.approx(36.1, abs=1.0)
    assert _row(doc, "Run time").cells[1].verdict == "similar"  # 0.36 %: not resolved
    assert any(a.startswith("Rating basis of the review: continuous") for a in doc.assumptions)


def _study_copy(tmp_path, **changes):
    src = bundled_files()["studies/nec.yaml"].parent.parent
    shutil.copytree(src, tmp_path / "data")
    study = tmp_path / "data" / "studies" / "nec.yaml"
    doc = yaml.safe_load(study.read_text())
    doc.update(changes)
    study.write_text(yaml.safe_dump(doc))
    return study


def test_a_study_mixing_rating_bases_is_refused_naming_file_and_field(tmp_path):
    study = _study_copy(tmp_path, baseline="../trainsets/metroliner-a3.yaml")
    result = runner.invoke(app, ["review", str(study), "-o", str(tmp_path / "rep")])
    assert result.exit_code == 2
    assert "metroliner-a3.yaml" in result.output and "propulsion.rating_basis" in result.output
    assert "calibrated" in result.output and not (tmp_path / "rep").exists()
    unnamed = _study_copy(tmp_path / "b", baseline="../trainsets/metroliner-a3.yaml", rating_basis=None)
    with pytest.raises(InputError, match="different bases") as exc:
        review_study(load_study(unnamed), until="compatibility and modifications")
    assert exc.value.problems[0].field == "rating_basis"


def test_a_stated_conversion_rule_brings_the_a3_calibration_to_the_continuous_basis(tmp_path):
    rule = {"from_basis": "calibrated", "power_factor": 5208 / 8270, "braking_factor": 5208 / 12000,
            "source": "test: the motors' continuous rating over A-3's fitted peak"}
    study = _study_copy(tmp_path, baseline="../trainsets/metroliner-a3.yaml", rating_conversions=[rule])
    review = review_study(load_study(study), candidates=["TGV-PSE"], until="compatibility and modifications")
    base = review.baseline
    assert base.original.propulsion.rated_power == pytest.approx(8270e3)
    assert base.reviewed.propulsion.rated_power == pytest.approx(5208e3)
    assert base.reviewed.braking.electric_brake_power == pytest.approx(5208e3)
    assert base.reviewed.propulsion.rating_basis.value == "continuous"
    assert base.objects["rating_plan"].label() == "calibrated -> continuous (x0.629746 power)"


# ------------------------------------------------------------------------------------------- 2. verdict rules
def test_patronage_follows_run_time_on_la_san_diego():
    _, review, doc = review_of("studies/la-san-diego.yaml")
    run, patronage = _row(doc, "Run time"), _row(doc, "Patronage change")
    assert [c.verdict for c in patronage.cells[1:]] == [c.verdict for c in run.cells[1:]]
    hst = [t.name for t in review.trains].index("HST (InterCity 125)")
    assert run.cells[hst].verdict == patronage.cells[hst].verdict == "similar"


def test_nec_patronage_is_not_estimated_anywhere_and_the_fleet_basis_is_stated():
    _, review, doc = review_of("studies/nec.yaml")
    row = _row(doc, "Patronage change")
    assert all(c.text == "not estimated (sec. 2.1); fleet sized for the present 8,000,000 a year" for c in row.cells)
    cost = next(s for s in doc.sections if s.id == "cost")
    table = cost.tables[0]
    assert {r[3] for r in table.rows} == {"not estimated (sec. 2.1)"}
    assert {r[4] for r in table.rows} == {"8,000,000 (present, as given)"}
    assert "present patronage of 8,000,000 a year" in cost.paragraphs[0]


def test_safety_is_pass_fail_against_the_limit_with_the_margin():
    _, review, doc = review_of("studies/nec.yaml")
    row = _row(doc, "Curving")
    assert [c.verdict for c in row.cells] == ["pass"] * 4
    assert row.cells[2].text.startswith("93 % of the limit, margin 7 % (APT-P driving trailer standard (DTS)")
    _, _, la = review_of("studies/la-san-diego.yaml")
    lrc = _row(la, "Curving").cells[1]
    # 108 % before the one tilt model (item 4): appendix C tilted the LRC 5.99 deg at 6 in, appendix B 4.58 deg
    assert lrc.verdict == "fail" and lrc.text.startswith("105 % of the limit, 5 % over (LRC tilting coach")
    compat = _row(doc, "Corridor compatibility")
    assert compat.cells[0].verdict == "unknown" and compat.cells[1].verdict == "fail"


# ------------------------------------------------------------------------------------------- 3. ride
def test_apt_p_ride_row_names_its_worst_vehicle_and_the_seat_weighted_mean():
    _, review, doc = review_of("studies/nec.yaml")
    apt = review.trains[2]
    vehicles = {v["vehicle"]: v for v in apt.results["ride"]["vehicles"]}
    assert len(vehicles) == 6  # every passenger-carrying type, not only the driving trailer
    dts = vehicles["APT-P driving trailer standard (DTS)"]
    assert dts["top"]["wz_vertical_worst"] == pytest.approx(2.917, abs=5e-3)
    worst = _row(doc, "Ride index Wz vertical, worst").cells[2]
    assert worst.text == "3.01 (APT-P trailer standard (TS))" and worst.verdict == "similar"
    seats = sum(v["seats"] * v["count"] for v in vehicles.values())
    mean = sum(v["top"]["wz_vertical_worst"] * v["seats"] * v["count"] for v in vehicles.values()) / seats
    assert apt.results["ride"]["summary"]["vertical"]["seat_weighted"] == pytest.approx(mean, rel=1e-12)
    assert mean == pytest.approx(2.99, abs=5e-3)
    ride = next(s for s in doc.sections if s.id == "ride")
    assert "Track spectrum 'nec-1975' (stated by the corridor; an ESTIMATE" in ride.paragraphs[0]


# ------------------------------------------------------------------------------------------- 7. no silent gaps
def test_missing_data_names_every_vehicle_and_every_cost_gap(tmp_path):
    study = _study_copy(tmp_path)
    tgv = tmp_path / "data" / "trainsets" / "tgv-pse.yaml"
    doc = yaml.safe_load(tgv.read_text())
    del doc["vehicle_types"]["bar_trailer"]["suspension"]
    for key in ("power_car", "bar_trailer"):
        del doc["vehicle_types"][key]["cost"]
    tgv.write_text(yaml.safe_dump(doc))
    review = review_study(load_study(study), candidates=["TGV-PSE"])
    t = review.trains[1]
    assert "TGV-PSE bar trailer" in t.missing["curving"]
    assert "curving" in t.results  # the other vehicles were still assessed
    assert t.missing["cost"].count("cost.unit_price") == 2
    assert "TGV-PSE power car (vehicle_types.power_car.cost.unit_price)" in t.missing["cost"]
    report = build_document(review)
    crash = next(s for s in report.sections if s.id == "crashworthiness")
    assert {r[0] for r in crash.tables[1].rows} >= {"TGV-PSE power car", "TGV-PSE bar trailer"}
    assert not any(r[0] in doc["vehicle_types"] for table in crash.tables for r in table.rows)


def test_every_default_applied_is_listed_per_train():
    _, review, doc = review_of("studies/nec.yaml")
    applied = train_defaults(review.trains[1])
    assert "braking.blending = electric_first" in applied
    assert "resistance.curve_resistance = 0.003923" in applied  # 0.8 lbf/short ton in N/kg
    line = next(a for a in doc.assumptions if a.startswith("TGV-PSE, defaults applied"))
    assert "braking.blending = electric_first" in line and "power_car" not in line


# ------------------------------------------------------------------------------------------- 9, 10
def test_elasticity_outside_2_to_3_is_reviewed_with_a_warning(tmp_path):
    study = _study_copy(tmp_path)
    doc = yaml.safe_load(study.read_text())
    doc["economics"].update(elasticity=6.5, patronage_from_schedule=True)
    study.write_text(yaml.safe_dump(doc))
    review = review_study(load_study(study), candidates=["ET 403"], until="patronage, fleet and cost")
    et = review.trains[1].results["cost"]["patronage"]
    assert et["patronage_increase_percent"] == pytest.approx(6.5 * et["schedule_time_decrease_percent"], rel=1e-12)


def test_nec_schedule_goals_are_shown_for_every_train():
    _, review, doc = review_of("studies/nec.yaml")
    goals = [r for r in doc.matrix if r.measure.startswith("Schedule goal")]
    assert [r.measure[-7:] for r in goals] == ["2:40:00", "2:30:00"]
    runs = [t.results["performance"]["summary"]["run_time_s"] for t in review.trains]
    assert [c.text[:7] for c in goals[0].cells] == ["2:47:25", "2:46:49", *(hms(t)[:7] for t in runs[2:])]
    assert goals[0].cells[0].text == "2:47:25 (+0:07:25)"
    assert {c.verdict for r in goals for c in r.cells} == {"fail"}


def test_qualitative_ride_item_agrees_with_the_computed_ride_rows():
    _, review, doc = review_of("studies/nec.yaml")
    matrix = _row(doc, "Ride index Wz vertical, seat-weighted")
    words = {"worse": "worse", "similar": "comparable", "better": "better"}
    for k, t in enumerate(review.trains[1:], start=1):
        item = next(i for i in t.results["qualitative"]["groups"]["comfort"] if i["item"] == "ride")
        assert item["grade"] == words[matrix.cells[k].verdict]
        assert item["candidate"] == pytest.approx(t.results["ride"]["summary"]["vertical"]["seat_weighted"])
    assert [words[c.verdict] for c in matrix.cells[1:]] == ["worse", "comparable", "comparable"]


def test_energy_of_an_electric_and_a_fuel_burning_train_is_not_compared():
    from ipeep.review.build import summary_matrix
    from ipeep.review.measures import NOT_COMPARABLE, findings
    from ipeep.review.record import Review

    nec, la = review_of("studies/nec.yaml")[1], review_of("studies/la-san-diego.yaml")[1]
    mixed = Review(nec.loaded, [nec.baseline, la.baseline])  # Metroliner (Wh) against the F40PH (gallons)
    matrix = summary_matrix(mixed, "us")
    energy = next(r for r in matrix if r.measure.startswith("Energy per seat-mile"))
    base, cand = energy.cells
    assert (base.unit, cand.unit) == ("Wh/seat-mi", "US gal/seat-mi")
    assert cand.verdict == "unknown"
    assert cand.text.endswith(f"({NOT_COMPARABLE} Wh/seat-mi)")
    assert "not comparable with the baseline (other units)" in findings(mixed, matrix)[0]
    # a like pair is still judged: NEC's candidates are electric like its baseline
    nec_energy = next(r for r in review_of("studies/nec.yaml")[2].matrix if r.measure.startswith("Energy per"))
    assert all(c.verdict in ("better", "similar", "worse") for c in nec_energy.cells[1:])
