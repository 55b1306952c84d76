"""Report rendering: one content model, three formats, written atomically."""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from ipeep.errors import OutputError  # noqa: E402
from ipeep.report import Figure, ReportDocument, Section, Table, render_html, render_markdown, write_report  # noqa: E402
from ipeep.report.document import MatrixCell, MatrixRow  # noqa: E402
from ipeep.report.render import _md_text  # noqa: E402


def document() -> ReportDocument:
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    return ReportDocument(
        title="Review <of> & test",
        subtitle="corridor X",
        columns=("Baseline", "Candidate"),
        matrix=(MatrixRow("Schedule time", "Run time", (MatrixCell("2:45:00", "baseline"),
                                                        MatrixCell("2:30:00", "better"))),),
        sections=(Section("perf", "Performance", "sec. 2.3", ("Some text.",),
                          (Table("Times", ("Train", "Time"), (("A", "1"), ("B|x", "2"))),),
                          (Figure.from_matplotlib("speed", "Speed versus distance", fig),),
                          ("no data for B",)),),
        assumptions=("gamma = 2.5",),
        provenance=(Table("Files", ("File", "Source"), (("a.yaml", "figure A-3"),)),),
        data={"answer": 42},
    )


def test_html_is_self_contained_and_escaped():
    html = render_html(document())
    assert "Review &lt;of&gt; &amp; test" in html
    assert html.count("data:image/png;base64,iVBOR") == 1
    assert "http://" not in html and "https://" not in html
    assert 'class="better"' in html and "Data missing: no data for B" in html


def test_markdown_has_the_same_content():
    md = render_markdown(document())
    assert "| Schedule time | Run time | 2:45:00 | 2:30:00 (better) |" in md
    assert "B\\|x" in md
    assert "![Speed versus distance](figures/speed.png)" in md
    assert "> Data missing: no data for B" in md


def test_markdown_keeps_names_from_the_inputs_inert():
    # a trainset or curve name is the user's text: in report.md it must not become raw HTML or a link
    doc = document()
    evil = "<script>alert(1)</script> [click](javascript:alert(2))"
    section = Section("perf", evil, "sec. 2.3", (f"{evil} ran.",), (Table(evil, ("Train",), ((evil,),), evil),),
                      (), (evil,))
    md = render_markdown(ReportDocument(doc.title, evil, doc.columns, doc.matrix, (section,), (evil,),
                                        doc.provenance, doc.data, findings=(evil,)))
    assert "<script>" not in md and "](javascript:" not in md
    assert md.count("&lt;script>alert(1)&lt;/script> [click]\\(javascript:alert(2))") >= 7
    assert "Review &lt;of> & test" in md
    assert _md_text("L/V <= 1.0, R&D, a < b > c") == "L/V <= 1.0, R&D, a < b > c"  # text, left as it is


def test_write_report_replaces_its_own_folder_and_refuses_others(tmp_path):
    out = tmp_path / "rep"
    write_report(document(), out)
    write_report(document(), out)
    assert sorted(p.name for p in out.iterdir()) == [".ipeep-output.json", "figures", "report.html", "report.json",
                                                     "report.md", "report.xlsx"]
    assert json.loads((out / "report.json").read_text()) == {"answer": 42}
    assert (out / "figures" / "speed.png").read_bytes()[:4] == b"\x89PNG"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    (out / "notes.txt").write_text("mine")
    with pytest.raises(OutputError, match=r"notes.txt.*--force"):
        write_report(document(), out)
    write_report(document(), out, force=True)
    assert (out / "notes.txt").read_text() == "mine"


def test_failed_write_keeps_previous_report(tmp_path, monkeypatch):
    out = tmp_path / "rep"
    write_report(document(), out)
    before = (out / "report.html").read_text()

    def broken(doc):
        raise RuntimeError("renderer failed")

    monkeypatch.setattr("ipeep.report.render.render_markdown", broken)
    with pytest.raises(RuntimeError):
        write_report(document(), out)
    assert (out / "report.html").read_text() == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
