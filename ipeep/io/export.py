"""Exporters of results for spreadsheets: a run's trajectory as CSV at the integrator's nodes or at a constant
step, and Excel workbooks (XlsxWriter) of tables or frames, one sheet per section (a sweep's, a comparison's, and
a review's from its display tables, :mod:`ipeep.report.workbook`).

Every file is written atomically (:mod:`ipeep.io.output`); every number written is finite (a missing
figure is an empty cell). Tables given as (header, rows) need no pandas, so ``ipeep review`` never imports it
(issue 17).
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ipeep.errors import InputError
from ipeep.io.output import write_bytes_atomic, write_text_atomic
from ipeep.units import parse_quantity

if TYPE_CHECKING:
    import pandas as pd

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


Grid = tuple[Sequence[Any], Sequence[Sequence[Any]]]
"""A table as its header and its rows of cells (text, numbers, booleans; None for an empty cell)."""


def _frame_grid(df: Any) -> Grid:
    """The header and rows of a DataFrame as pandas' ``to_excel`` lays them out: the index (named levels) as the
    first columns unless it is a plain range."""
    import pandas as pd

    body = df.astype(object).where(df.notna(), None).to_numpy().tolist()
    if isinstance(df.index, pd.RangeIndex):
        return list(df.columns), body
    index = [list(i) if isinstance(i, tuple) else [i] for i in df.index]
    return list(df.index.names) + list(df.columns), [i + r for i, r in zip(index, body, strict=True)]


def _write_cell(ws: Any, row: int, col: int, value: Any) -> str:
    """Write one cell (nothing for None, NaN or infinity); return its text for the column width."""
    if value is None:
        return ""
    if isinstance(value, str):
        if value:
            ws.write_string(row, col, value)
        return value
    if isinstance(value, (bool, np.bool_)):
        ws.write_boolean(row, col, bool(value))
        return str(bool(value))
    if isinstance(value, (int, float, np.integer, np.floating)):
        if not math.isfinite(value):
            return ""
        ws.write_number(row, col, value)
        return str(value.item() if isinstance(value, np.generic) else value)
    text = str(value)
    ws.write_string(row, col, text)
    return text


def write_workbook(sheets: Mapping[str, Any], path: str | Path, *, titles: Mapping[str, list[str]] | None = None
                   ) -> Path:
    """Write :func:`workbook_bytes` to ``path`` atomically.

    Parameters
    ----------
    sheets : mapping of str -> table or list of tables
        Sheet name -> its table(s): pandas DataFrames or (header, rows) pairs.
    path : str or Path
        The .xlsx file.
    titles : mapping of str -> list of str, optional
        A title line above each table of a sheet.
    """
    return write_bytes_atomic(path, workbook_bytes(sheets, titles=titles))


def workbook_bytes(sheets: Mapping[str, Any], *, titles: Mapping[str, list[str]] | None = None) -> bytes:
    """An Excel workbook (XlsxWriter), one sheet per entry; a sheet of several tables stacks them with their
    titles, two empty rows apart.

    Parameters
    ----------
    sheets : mapping of str -> table or list of tables
        Sheet name -> its table(s): pandas DataFrames (their index written as the first columns unless it is a
        plain range) or (header, rows) pairs (:data:`Grid`). NaN and infinite values are written as empty cells.
    titles : mapping of str -> list of str, optional
        A title line above each table of a sheet.
    """
    import xlsxwriter

    buf = io.BytesIO()
    used: set[str] = set()
    book = xlsxwriter.Workbook(buf, {"in_memory": True})
    for name, tables in sheets.items():
        tables = tables if isinstance(tables, list) else [tables]
        heads = (titles or {}).get(name, [])
        ws = book.add_worksheet(_sheet_name(name, used))
        widths: dict[int, int] = {}

        def cell(r: int, c: int, value: Any) -> None:
            widths[c] = max(widths.get(c, 0), len(_write_cell(ws, r, c, value)))  # noqa: B023

        row = 0
        for k, table in enumerate(tables):
            if k < len(heads):
                cell(row, 0, heads[k])
                row += 1
            header, body = table if isinstance(table, tuple) else _frame_grid(table)
            for c, value in enumerate(header):
                cell(row, c, value)
            for r, values in enumerate(body, start=row + 1):
                for c, value in enumerate(values):
                    cell(r, c, value)
            row += len(body) + 3
        for c, width in widths.items():
            ws.set_column(c, c, min(max(width + 2, 8), 60))
    book.close()
    return buf.getvalue()
