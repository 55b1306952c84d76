"""A review's Excel workbook: the report's summary matrix in long form and its display tables, one sheet per
section (written by :func:`ipeep.io.export.workbook_bytes`, without pandas, so ``ipeep review`` never imports it)."""

from __future__ import annotations

from typing import Any

from ipeep.io.export import Grid, workbook_bytes
from ipeep.report.document import MATRIX_COLUMNS


def _table_grid(table: Any) -> Grid:
    header = list(table.header)
    seen: dict[str, int] = {}
    for i, h in enumerate(header):  # a blank or repeated header would collide in the sheet
        key = h or f"column {i + 1}"
        seen[key] = seen.get(key, 0) + 1
        header[i] = key if seen[key] == 1 else f"{key} ({seen[key]})"
    return header, table.rows


def review_sheets(doc: Any) -> tuple[dict[str, list[Grid]], dict[str, list[str]]]:
    """The sheets of a review workbook: the summary matrix in long form (:meth:`ipeep.report.document.
    ReportDocument.matrix_records`: text, verdict, value and unit per cell), one sheet per section of the report
    with its tables, then the assumptions and the provenance of the inputs.

    Parameters
    ----------
    doc : ipeep.report.document.ReportDocument
        The report's content (:func:`ipeep.review.build.build_document`).

    Returns
    -------
    tuple of dict
        Sheet name -> tables (header and rows, :data:`Grid`), and sheet name -> the tables' titles.
    """
    records = [[r[c] for c in MATRIX_COLUMNS] for r in doc.matrix_records()]
    sheets: dict[str, list[Grid]] = {"Summary": [(MATRIX_COLUMNS, records)]}
    titles: dict[str, list[str]] = {"Summary": [doc.title]}
    for section in doc.sections:
        if not section.tables:
            continue
        name = section.id.replace("_", " ").capitalize()
        sheets[name] = [_table_grid(t) for t in section.tables]
        titles[name] = [t.title for t in section.tables]
    sheets["Assumptions"] = [(("assumption",), [[a] for a in doc.assumptions])]
    sheets["Provenance"] = [_table_grid(t) for t in doc.provenance]
    titles["Provenance"] = [t.title for t in doc.provenance]
    return sheets, titles


def review_workbook_bytes(doc: Any) -> bytes:
    """An Excel workbook of a review, one sheet per section (see :func:`review_sheets`).

    Parameters
    ----------
    doc : ipeep.report.document.ReportDocument
        The report's content.
    """
    sheets, titles = review_sheets(doc)
    return workbook_bytes(sheets, titles=titles)
