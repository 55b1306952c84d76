"""Render a :class:`ReportDocument` to a self-contained HTML page, Markdown and JSON, written atomically."""

from __future__ import annotations

import base64
import re
from functools import cache
from pathlib import Path

import jinja2

from ipeep.io.output import json_bytes, write_folder_atomic
from ipeep.report.document import ReportDocument
from ipeep.report.workbook import review_workbook_bytes

TEMPLATES = Path(__file__).resolve().parent / "templates"


@cache
def _environment() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters["b64"] = lambda data: base64.b64encode(data).decode("ascii")
    return env


def render_html(doc: ReportDocument) -> str:
    """One HTML page with every plot embedded as a data URI: it works offline and can be mailed.

    Parameters
    ----------
    doc : ReportDocument
        The report's content.
    """
    return _environment().get_template("report.html.j2").render(doc=doc)


_MD_TAG = re.compile(r"<(?=[A-Za-z/!?])")
"""A ``<`` that would open raw HTML or an autolink in Markdown (``<script>``, ``</a>``, ``<!--``, ``<http:...>``);
``<=`` and ``< 5`` are text."""


def _md_text(text: str) -> str:
    """Free text for the Markdown report, inert whatever the inputs put in it (a trainset's or a curve's name, a
    note): no raw HTML or autolink (:data:`_MD_TAG`, as ``&lt;``) and no inline link (``](`` escaped); a viewer
    shows the same characters."""
    return _MD_TAG.sub("&lt;", text).replace("](", "]\\(")


def _md_escape(text: str) -> str:
    """Text for a cell of a Markdown table: inert (:func:`_md_text`), on one line, its bars escaped."""
    return _md_text(text).replace("|", "\\|").replace("\n", " ")


def figure_file(name: str, folder: str = "figures") -> str:
    """The path of figure ``name`` in a report's folder: ``figures/<name>.png``."""
    return f"{folder}/{name}.png"


def render_markdown(doc: ReportDocument, figure_dir: str = "figures") -> str:
    """Markdown of the same content; figures are referenced as ``<figure_dir>/<name>.png``.

    Parameters
    ----------
    doc : ReportDocument
        The report's content.
    figure_dir : str
        Folder of the PNG files, relative to the Markdown file.
    """
    out = [f"# {_md_text(doc.title)}", "", _md_text(doc.subtitle), "", "## Summary (table 2-1 criteria)", ""]
    out.append("| Issue | Measure | " + " | ".join(map(_md_escape, doc.columns)) + " |")
    out.append("|" + "---|" * (len(doc.columns) + 2))
    for row in doc.matrix:
        cells = [f"{c.text} ({c.verdict})" if c.verdict not in ("baseline", "n/a", "", c.text) else c.text
                 for c in row.cells]
        measure = f"{row.measure} [{row.rule}]" if row.rule else row.measure
        out.append(f"| {_md_escape(row.issue)} | {_md_escape(measure)} | "
                   + " | ".join(map(_md_escape, cells)) + " |")
    if doc.findings:
        out += ["", "### Findings", ""] + [f"- {_md_text(f)}" for f in doc.findings]
    for section in doc.sections:
        out += ["", f"## {_md_text(section.title)}", "", f"*{_md_text(section.reference)}*", ""]
        out += [_md_text(p) + "\n" for p in section.paragraphs]
        for missing in section.missing:
            out.append(f"> Data missing: {_md_text(missing)}\n")
        for table in section.tables:
            out += _md_table(table)
        for fig in section.figures:
            out += [f"![{_md_escape(fig.caption)}]({figure_file(fig.name, figure_dir)})", "",
                    f"*{_md_text(fig.caption)}*", ""]
    out += ["", "## Assumptions", ""] + [f"- {_md_text(a)}" for a in doc.assumptions]
    out += ["", "## Provenance of inputs", ""]
    for table in doc.provenance:
        out += _md_table(table)
    return "\n".join(out) + "\n"


def _md_table(table) -> list[str]:
    lines = [f"**{_md_text(table.title)}**", "", "| " + " | ".join(map(_md_escape, table.header)) + " |",
             "|" + "---|" * len(table.header)]
    lines += ["| " + " | ".join(map(_md_escape, row)) + " |" for row in table.rows]
    if table.note:
        lines += ["", f"*{_md_text(table.note)}*"]
    return lines + [""]


REPORT_FILES = ("report.html", "report.md", "report.json", "report.xlsx")
"""The report's files besides its figures (:func:`figure_file`)."""


def write_report(doc: ReportDocument, out_dir: str | Path, *, force: bool = False) -> Path:
    """Write ``report.html``, ``report.md``, ``report.json``, ``report.xlsx`` (one sheet per section) and
    ``figures/*.png`` into ``out_dir``.

    The report is assembled beside the folder and exchanged with it atomically (:func:`ipeep.io.output.
    write_folder_atomic`): an interrupted or failed run never leaves a half-written report and never destroys the
    previous one. A folder holding files ipeep did not write is refused unless ``force``, and even then those
    files are left untouched.

    Parameters
    ----------
    doc : ReportDocument
        The report's content.
    out_dir : str or Path
        The report folder.
    force : bool
        Write the report into a folder that holds other files, beside them.

    Raises
    ------
    OutputError
        The folder may not or cannot be written; a number of the report is not finite.
    """
    out_dir = Path(out_dir).resolve()
    # the files without figures first, while figures may still be drawn in a pool's workers
    files = {"report.json": json_bytes(doc.data, str(out_dir / "report.json")),
             "report.xlsx": review_workbook_bytes(doc),
             "report.md": render_markdown(doc).encode("utf-8")}
    files["report.html"] = render_html(doc).encode("utf-8")
    for fig in doc.figures:
        files[figure_file(fig.name)] = fig.png
    return write_folder_atomic(out_dir, files, force=force)
