"""A study's economics and trains that the cost analysis cannot use are refused naming the file and the field the
user wrote, by ``ipeep validate`` and by the commands that run the cost analysis (exit status 2)."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from ipeep import InputError
from ipeep.io.loader import parse
from ipeep.model import Economics

DATA = Path(__file__).parents[1] / "criteria" / "data"


def _study(tmp_path: Path, economics: str = "", candidate=lambda text: text) -> Path:
    (tmp_path / "base.yaml").write_text((DATA / "foreign_emu.yaml").read_text())
    cand = (DATA / "foreign_emu.yaml").read_text().replace("name: Fixture UIC trainset", "name: Candidate")
    (tmp_path / "cand.yaml").write_text(candidate(cand))
    (tmp_path / "route.yaml").write_text((DATA / "nec_like.yaml").read_text())
    path = tmp_path / "study.yaml"
    path.write_text("kind: study\nname: fixture study\ncorridor: route.yaml\nbaseline: base.yaml\n"
                    f"candidates: [cand.yaml]\nuse_curve_speeds: false\n{economics}")
    return path


def _invoke(*args):
    from ipeep.cli import app

    result = CliRunner().invoke(app, [str(a) for a in args])
    return result, " ".join(result.output.split())


ECONOMICS = {
    "reporting year outside the index": (
        "economics: {reporting_year: 2100, price_year: 1978, price_index: us-cpi-u}",
        "economics.reporting_year: ", "covers 1960-2024, not 2100"),
    "price year outside the index": (
        "economics: {reporting_year: 1978, price_year: 1950, price_index: us-cpi-u}",
        "economics.price_year: ", "covers 1960-2024, not 1950"),
    "unknown price index": ("economics: {price_index: eu-hicp}", "economics.price_index: ", "no bundled price index"),
    "negative turnaround time": (
        "economics: {turnaround_times: {double_ended_trainset: -5 min}}",
        "economics.turnaround_times.double_ended_trainset: ", "must be zero or positive"),
    "unknown turnaround configuration": (
        "economics: {turnaround_times: {double_ended_trainsets: 5 min}}",
        "economics.turnaround_times.double_ended_trainsets: ", "unknown turnaround configuration"),
}


@pytest.mark.parametrize("case", ECONOMICS, ids=str)
@pytest.mark.parametrize("command", ["validate", "cost"])
def test_bad_economics_name_the_study_file_and_field(tmp_path, case, command):
    economics, field, words = ECONOMICS[case]
    study = _study(tmp_path, economics)
    result, text = _invoke(command, study)
    assert result.exit_code == 2, text
    assert f"{study}: {field}" in text and words in text, text


def test_review_of_bad_economics_writes_nothing(tmp_path):
    study = _study(tmp_path, ECONOMICS["negative turnaround time"][0])
    out = tmp_path / "review"
    result, text = _invoke("review", study, "-o", out)
    assert result.exit_code == 2, text
    assert "economics.turnaround_times.double_ended_trainset" in text
    assert not out.exists()


def test_schema_refuses_the_years_outside_the_index():
    with pytest.raises(InputError) as err:
        parse({"reporting_year": 2100, "price_index": "us-cpi-u"}, Economics)
    assert err.value.problems[0].field == "reporting_year"
    assert parse({"reporting_year": 2024, "price_year": 1960, "price_index": "us-cpi-u"}, Economics).reporting_year \
        == 2024
    assert parse({"reporting_year": 2100}, Economics).reporting_year == 2100  # no index: nothing to cover


def test_trainset_without_seats_is_named_in_its_file(tmp_path):
    study = _study(tmp_path, candidate=lambda text: text.replace("seats: 80", "seats: 0"))
    result, text = _invoke("cost", study)
    assert result.exit_code == 2, text
    assert f"{tmp_path / 'cand.yaml'}: vehicle_types." in text and ".seats: " in text, text
    assert "the trainset has no seats" in text
