"""Exporters of results for spreadsheets: a run's trajectory as CSV at the integrator's nodes or at a constant
step, and Excel workbooks (openpyxl) of a review and of a sweep, one sheet per section.

Every file is written atomically (:mod:`ipeep.io.output`); every number written is finite (a missing
figure is an empty cell).
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from ipeep.errors import InputError
from ipeep.io.output import write_bytes_atomic, write_text_atomic
from ipeep.units import parse_quantity

SHEET_NAME_MAX = 31
"""Excel's limit on a sheet name's length."""


def parse_step(text: str, field: str = "--every") -> dict[str, float]:
    """A constant output step from text: a time (``"1 s"``, ``"0.5 min"``) or a distance (``"100 m"``, ``"0.1 mi"``).

    Parameters
    ----------
    text : str
        The step with its unit.
    field : str
        Name of the option, for the message.

    Returns
    -------
    dict
        ``{"every_s": ...}`` or ``{"every_m": ...}`` (SI), for :meth:`ipeep.tpc.run.Run.to_frame`.

    Raises
    ------
    InputError
        A value without a unit of time or length.
    """
    for kind, key in (("time", "every_s"), ("distance", "every_m")):
        try:
            value = parse_quantity(text, kind, field)
        except InputError:
            continue
        return {key: value}
    raise InputError(f"{text!r} is neither a time nor a distance (e.g. '1 s' or '100 m')", field=field)


def frame_csv(df: pd.DataFrame, *, index: bool = False) -> str:
    """CSV text of a DataFrame, with NaN and infinity as empty cells and floats at full (round-trip) precision.

    Parameters
    ----------
    df : pandas.DataFrame
        The table.
    index : bool
        Write the index as the first column.
    """
    clean = df.replace([math.inf, -math.inf], math.nan)
    return clean.to_csv(index=index, lineterminator="\n")


def write_run_csv(run: Any, path: str | Path, every: str | None = None) -> Path:
    """The trajectory of a run as CSV (SI columns), at its nodes or every ``every`` (see :func:`parse_step`).

    Parameters
    ----------
    run : ipeep.tpc.run.Run
        The run.
    path : str or Path
        The CSV file.
    every : str, optional
        Constant step in time or distance (``"1 s"``, ``"100 m"``).
    """
    df = run.to_frame(**parse_step(every)) if every else run.to_frame()
    return write_text_atomic(path, frame_csv(df))


def _sheet_name(title: str, used: set[str]) -> str:
    base = re.sub(r"[\[\]:*?/\\]", " ", title).strip()[:SHEET_NAME_MAX] or "sheet"
    name, k = base, 2
    while name.lower() in used:
        suffix = f" ({k})"
        name, k = base[:SHEET_NAME_MAX - len(suffix)] + suffix, k + 1
    used.add(name.lower())
    return name


def write_workbook(sheets: Mapping[str, pd.DataFrame | list[pd.DataFrame]], path: str | Path, *,
                   titles: Mapping[str, list[str]] | None = None) -> Path:
    """Write :func:`workbook_bytes` to ``path`` atomically.

    Parameters
    ----------
    sheets : mapping of str -> DataFrame or list of DataFrame
        Sheet name -> its table(s).
    path : str or Path
        The .xlsx file.
    titles : mapping of str -> list of str, optional
        A title line above each table of a sheet.
    """
    return write_bytes_atomic(path, workbook_bytes(sheets, titles=titles))


def workbook_bytes(sheets: Mapping[str, pd.DataFrame | list[pd.DataFrame]], *,
                   titles: Mapping[str, list[str]] | None = None) -> bytes:
    """An Excel workbook (openpyxl), one sheet per entry; a sheet of several tables stacks them with their titles.

    Parameters
    ----------
    sheets : mapping of str -> DataFrame or list of DataFrame
        Sheet name -> its table(s) (infinite values written as empty cells, as NaN is).
    titles : mapping of str -> list of str, optional
        A title line above each table of a sheet.
    """
    buf = io.BytesIO()
    used: set[str] = set()
    with pd.ExcelWriter(buf, engine="openpyxl") as writer:
        for name, tables in sheets.items():
            tables = tables if isinstance(tables, list) else [tables]
            heads = (titles or {}).get(name, [])
            sheet = _sheet_name(name, used)
            row = 0
            for k, df in enumerate(tables):
                if k < len(heads):
                    pd.DataFrame([[heads[k]]]).to_excel(writer, sheet_name=sheet, startrow=row, index=False,
                                                        header=False)
                    row += 1
                clean = df.replace([math.inf, -math.inf], math.nan)
                clean.to_excel(writer, sheet_name=sheet, startrow=row, index=not isinstance(df.index, pd.RangeIndex))
                row += len(df) + 3
            ws = writer.sheets[sheet]
            for col in ws.columns:
                width = max((len(str(c.value)) for c in col if c.value is not None), default=8)
                ws.column_dimensions[col[0].column_letter].width = min(max(width + 2, 8), 60)
    return buf.getvalue()


def _table_frame(table: Any) -> pd.DataFrame:
    header = list(table.header)
    seen: dict[str, int] = {}
    for i, h in enumerate(header):  # a blank or repeated header would collide in the sheet
        key = h or f"column {i + 1}"
        seen[key] = seen.get(key, 0) + 1
        header[i] = key if seen[key] == 1 else f"{key} ({seen[key]})"
    return pd.DataFrame([list(r) for r in table.rows], columns=header)


def review_sheets(doc: Any) -> tuple[dict[str, list[pd.DataFrame]], dict[str, list[str]]]:
    """The sheets of a review workbook: the summary matrix (text, verdict, value and unit), one sheet per
    section of the report with its tables, then the assumptions and the provenance of the inputs.

    Parameters
    ----------
    doc : ipeep.report.document.ReportDocument
        The report's content (:func:`ipeep.review.build.build_document`).

    Returns
    -------
    tuple of dict
        Sheet name -> tables, and sheet name -> the tables' titles.
    """
    sheets: dict[str, list[pd.DataFrame]] = {"Summary": [doc.matrix_frame()]}
    titles: dict[str, list[str]] = {"Summary": [doc.title]}
    for section in doc.sections:
        if not section.tables:
            continue
        name = section.id.replace("_", " ").capitalize()
        sheets[name] = [_table_frame(t) for t in section.tables]
        titles[name] = [t.title for t in section.tables]
    sheets["Assumptions"] = [pd.DataFrame({"assumption": list(doc.assumptions)})]
    sheets["Provenance"] = [_table_frame(t) for t in doc.provenance]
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
