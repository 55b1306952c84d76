"""``ipeep review --uncertainty N``: the matrix cells carry the draws, the section its tables and tornado
charts, the JSON every draw (loadable in pandas); a rerun takes the draws from the journal. The HTML in a
headless browser where chromium is installed."""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import pandas as pd
import pytest
from typer.testing import CliRunner

from ipeep.cli import app
from tests.uncertainty.conftest import write_study

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def reviewed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("u")
    loaded = write_study(tmp / "study", study={("economics", "electricity_price"): "±30 %"}, trainsets={
        "tgv-pse": {("vehicle_types", "power_car", "empty_mass"): "±10 %",
                    ("propulsion", "rated_power"): "± 500 kW"}})
    out = tmp / "report"
    args = ["review", str(loaded.path), "-o", str(out), "--uncertainty", "4", "--seed", "9",
            "--json", str(tmp / "r.json")]
    first = CliRunner().invoke(app, args)
    assert first.exit_code == 0, first.output
    data = json.loads((tmp / "r.json").read_text())
    second = CliRunner().invoke(app, args)
    assert second.exit_code == 0, second.output
    return out, data, json.loads((tmp / "r.json").read_text())


def test_matrix_cells_show_median_interval_and_probabilities(reviewed):
    _, data, _ = reviewed
    run_time = next(r for r in data["matrix"] if r["measure"].startswith("Run time"))
    cell = run_time["cells"]["TGV-PSE"]
    assert re.search(r"median \d:\d\d:\d\d, 5-95 %: \d:\d\d:\d\d to \d:\d\d:\d\d; P\(better/similar/worse\) "
                     r"\d+/\d+/\d+ %", cell["text"])
    assert cell["verdict"] in ("better", "similar", "worse", "uncertain")
    cells = {(c["train"], c["measure"]): c for c in data["uncertainty"]["cells"]}
    c = cells[("TGV-PSE", "run_time_stops_included")]
    assert sum(c["probabilities"].values()) == pytest.approx(1.0)
    assert set(c["probabilities"]) <= {"better", "similar", "worse"}
    assert c["low"] <= c["median"] <= c["high"]
    called = [v for v, p in c["probabilities"].items() if p >= 0.9]
    assert cell["verdict"] == (called[0] if called else "uncertain")
    # the NEC study estimates no patronage (sec. 2.4): its row keeps saying so, draws or not
    patronage = next(r for r in data["matrix"] if r["measure"] == "Patronage change")
    assert patronage["cells"]["TGV-PSE"]["text"].startswith("not estimated (sec. 2.1)")
    assert "median" not in patronage["cells"]["TGV-PSE"]["text"]


def test_json_carries_every_draw_for_pandas(reviewed):
    _, data, _ = reviewed
    u = data["uncertainty"]
    frame = pd.DataFrame(u["draws"])
    assert len(frame) == 4 * 2 and set(frame["train"]) == {"Metroliner (upgraded, 6 cars)", "TGV-PSE"}
    assert frame.groupby("train")["draw"].nunique().tolist() == [4, 4]
    # SI figures under unit-suffixed columns (sec. 2.3: energy in Wh per seat-mile for electric trains)
    assert {"run_time_stops_included_s", "life_cycle_cost_net_present_value_usd",
            "energy_per_seat_mile_electricity_or_fuel_wh_per_seat_mi",
            "curving_highest_utilisation_of_a_sec_2_5_limit"} <= set(frame)
    assert len(u["input_draws"]) == 4 and len(u["input_draws"][0]) == len(u["columns"]) == 3
    assert {i["field"] for i in u["inputs"] if not i["default"]} >= {"propulsion.rated_power",
                                                                     "economics.electricity_price"}


def test_rerun_takes_the_draws_from_the_journal(reviewed):
    out, first, second = reviewed
    assert second["uncertainty"]["resumed_draws"] == 4
    assert second["uncertainty"]["cells"] == first["uncertainty"]["cells"]
    assert len(list(out.parent.glob("report.uncertainty-*.jsonl"))) == 1


def test_section_has_tables_and_a_tornado_per_candidate(reviewed):
    out, _, _ = reviewed
    html = (out / "report.html").read_text()
    assert "How sure is each verdict" in html and "Uncertain inputs and their ranges" in html
    assert (out / "figures" / "uncertainty_tornado_0.png").stat().st_size > 10_000
    from ipeep.review.build import figure_names  # what the output folder is checked for before the review

    drawn = {p.stem for p in (out / "figures").glob("*.png")}
    assert "uncertainty_tornado_0" in drawn and drawn <= set(figure_names(2, uncertainty=True))
    md = (out / "report.md").read_text()
    assert "P(better/similar/worse)" in md and "Spearman rho" in md


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt-get install chromium)")
def test_uncertainty_report_in_a_headless_browser(reviewed, tmp_path):
    out, _, _ = reviewed
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
             f"--user-data-dir={tmp_path / 'p'}"]
    probe = tmp_path / "probe.html"
    html = (out / "report.html").read_text()
    probe.write_text(html.replace("</body>", "<script>document.title = 'CHECK:' + "
                                  "[...document.images].filter(i => i.alt.includes('drive') && i.naturalWidth > 100)"
                                  ".length + ':' + [...document.querySelectorAll('td')].filter(t => "
                                  "t.textContent.includes('P(better/similar/worse)')).length;</script></body>", 1))
    dom = subprocess.run([CHROMIUM, *flags, "--dump-dom", probe.as_uri()], capture_output=True, text=True,
                         timeout=120).stdout
    charts, cells = map(int, re.search(r"<title>CHECK:(\d+):(\d+)</title>", dom).groups())
    assert charts == 1 and cells >= 4


def test_patronage_follows_run_times_verdict_under_uncertainty():
    from ipeep.data import bundled_files
    from ipeep.io.study import load_study
    from ipeep.review.build import build_document
    from ipeep.review.process import review_study
    from ipeep.uncertainty.draws import run_uncertainty
    from ipeep.uncertainty.summary import summarize

    loaded = load_study(bundled_files()["studies/la-san-diego.yaml"])
    review = review_study(loaded, candidates=["LRC"])
    run = run_uncertainty(loaded, 3, seed=4, candidates=["LRC"])
    doc = build_document(review, uncertainty=summarize(run, review))
    rows = {r.measure: r for r in doc.matrix}
    run_time, patronage = rows["Run time (stops included)"], rows["Patronage change"]
    assert "median" in run_time.cells[1].text
    assert patronage.cells[1].verdict == run_time.cells[1].verdict
