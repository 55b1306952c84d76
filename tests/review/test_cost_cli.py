"""``ipeep cost STUDY``: output, JSON and exit status."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ipeep.cli import app

DATA = Path(__file__).parents[1] / "criteria" / "data"
STUDY = Path(__file__).parents[2] / "ipeep" / "data" / "studies" / "la-san-diego.yaml"


def _study(tmp_path: Path, economics: str = "") -> Path:
    (tmp_path / "base.yaml").write_text((DATA / "foreign_emu.yaml").read_text())
    cand = (DATA / "foreign_emu.yaml").read_text().replace("name: Fixture UIC trainset", "name: Candidate")
    (tmp_path / "cand.yaml").write_text(cand.replace("rated_power: 4000 kW", "rated_power: 5000 kW"))
    (tmp_path / "route.yaml").write_text((DATA / "nec_like.yaml").read_text())
    path = tmp_path / "study.yaml"
    path.write_text("kind: study\nname: fixture study\ncorridor: route.yaml\nbaseline: base.yaml\n"
                    f"candidates: [cand.yaml]\nuse_curve_speeds: false\n{economics}")
    return path


def test_cost_on_fixture_study(tmp_path):
    out = tmp_path / "cost.json"
    r = CliRunner().invoke(app, ["cost", str(_study(tmp_path)), "--json", str(out)])
    assert r.exit_code == 0, r.output
    assert "net present value" in r.output and "seat-mi" in r.output
    data = json.loads(out.read_text())
    base, cand = data["trainsets"]
    # more power, same train: a shorter run, so a patronage gain 2.5 times the time decrease
    assert cand["schedule_time_s"] < base["schedule_time_s"]
    p = cand["patronage"]
    assert p["patronage_increase_percent"] == pytest.approx(2.5 * p["schedule_time_decrease_percent"])
    assert len(cand["life_cycle_cost"]["cash_flows"]["years"]) == 26
    assert cand["sensitivity"]["rows"][0]["swing_usd"] > 0


@pytest.mark.parametrize("economics, field", [
    ("economics: {discount_rate: -100 %}\n", "economics.discount_rate"),
    ("economics: {discount_rate: -1.0}\n", "economics.discount_rate"),
    ("economics: {horizon_years: 0}\n", "economics.horizon_years"),
    ("economics: {training_cost: -5 USD}\n", "economics.training_cost"),
    ("economics: {crew_cost_per_train_hour: -400 USD/hour}\n", "economics.crew_cost_per_train_hour")])
def test_cost_bad_economics_exit_2(tmp_path, economics, field):
    # a clear error naming the field, no traceback
    r = CliRunner().invoke(app, ["cost", str(_study(tmp_path, economics))])
    assert r.exit_code == 2, r.output
    assert field in r.output and "Traceback" not in r.output


@pytest.mark.skipif(not STUDY.exists(), reason="bundled Los Angeles-San Diego study not present")
def test_cost_bundled_study_si(tmp_path):
    r = CliRunner().invoke(app, ["cost", str(STUDY), "--units", "si"])
    assert r.exit_code == 0, r.output
    assert "seat-km" in r.output
