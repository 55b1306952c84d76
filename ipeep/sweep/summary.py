"""Summary tables and plots of a sweep: output statistics, the effect of each axis, the baseline marked.

For each output: count, mean, standard deviation, extremes and percentiles over the successful cases, and
the baseline's value. For each axis: the mean of every output at each level (the "main effect", for axes
of at most ``MAX_LEVELS`` distinct values), and for numeric axes the least-squares slope and the Pearson
correlation of each output against the axis over all cases (a first-order sensitivity; for Monte Carlo axes
the squared correlation is the share of the output's variance the axis explains linearly).

``summary.json`` holds the values as the results table does (SI, unit-suffixed names). The CSV files, the
Markdown tables, the workbook and the plots show them as a reader expects (:mod:`ipeep.sweep.display`): each
axis in the unit the plan writes it in, a trainset or corridor axis by the file's name rather than its path,
and each output in the display units of ``units``, its unit in its column's name (``summary.run_time_s [s]``).
The pivot holds each output's mean over the cases of every combination of the categorical axes (trainset by
corridor, say), so that no figure is averaged across corridors.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ipeep.io.output import json_bytes, png_bytes, write_folder_atomic
from ipeep.sweep.display import Shown, output_display

MAX_LEVELS = 20
MAX_PLOTTED_OUTPUTS = 6
PERCENTILES = (5, 50, 95)


@dataclass(frozen=True)
class Summary:
    """Statistics of a sweep's outputs and the effects of its axes."""

    stats: tuple[dict[str, Any], ...]
    effects: tuple[dict[str, Any], ...]
    sensitivities: tuple[dict[str, Any], ...]
    cases: int
    failed: int

    def to_dict(self) -> dict[str, Any]:
        return {"cases": self.cases, "failed": self.failed, "stats": list(self.stats),
                "effects": list(self.effects), "sensitivities": list(self.sensitivities)}


def _number(v: Any) -> float | None:
    if isinstance(v, bool) or v is None:
        return None
    if isinstance(v, int | float):
        return float(v) if math.isfinite(v) else None
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def _numeric(values: Sequence[Any]) -> bool:
    present = [v for v in values if v is not None and v != ""]
    return bool(present) and all(_number(v) is not None for v in present)


def summarize(columns: Sequence[str], rows: Sequence[Sequence[Any]], axes: Sequence[str],
              outputs: Sequence[str]) -> Summary:
    """Summarize a results table (as written by the sweep: ``baseline`` and ``error`` columns, one per axis
    and output). Statistics and effects are over the swept cases; the baseline is reported beside them.

    The sample standard deviation uses :math:`n - 1`; the slope is the least-squares fit
    :math:`y \\approx a + b\\,x` and the correlation Pearson's :math:`r` over the cases where both are finite.

    Parameters
    ----------
    columns : sequence of str
        Column names of the table; must include ``baseline``, ``error`` and every name in ``axes`` and
        ``outputs``.
    rows : sequence of sequences
        The table's rows, values in the order of ``columns`` (stored units: SI, unit-suffixed names). A row
        whose ``error`` is empty or None is a successful case; a ``baseline`` of True (or ``"True"``) marks the
        baseline.
    axes : sequence of str
        Axis columns (dotted override paths): main effects for axes of at most ``MAX_LEVELS`` distinct values,
        slopes and correlations for numeric ones.
    outputs : sequence of str
        Output columns summarized; non-numeric values count as missing.

    Returns
    -------
    Summary
        Statistics per output, effects and sensitivities per axis and output, in the stored units.
    """
    col = {name: [row[j] for row in rows] for j, name in enumerate(columns)}
    base = next((i for i, b in enumerate(col["baseline"]) if b in (True, "True")), None)
    ok = [i for i, e in enumerate(col["error"]) if e in (None, "") and i != base]
    y = {o: np.array([_number(col[o][i]) for i in ok], dtype=float) for o in outputs}
    stats = []
    for o in outputs:
        v = y[o][np.isfinite(y[o])]
        entry: dict[str, Any] = {"output": o, "n": int(v.size)}
        if v.size:
            entry.update(mean=float(v.mean()), std=float(v.std(ddof=1)) if v.size > 1 else 0.0,
                         min=float(v.min()), max=float(v.max()))
            entry.update({f"p{p}": float(np.percentile(v, p)) for p in PERCENTILES})
        entry["baseline"] = _number(col[o][base]) if base is not None else None
        stats.append(entry)
    effects, sensitivities = [], []
    for a in axes:
        xs = [col[a][i] for i in ok]
        levels = list(dict.fromkeys(xs))
        if len(levels) <= MAX_LEVELS:
            for level in levels:
                idx = [k for k, x in enumerate(xs) if x == level]
                row = {"axis": a, "value": level, "n": len(idx)}
                for o in outputs:
                    sel = y[o][idx]
                    sel = sel[np.isfinite(sel)]
                    row[o] = float(sel.mean()) if sel.size else None
                effects.append(row)
        if _numeric(xs):
            x = np.array([_number(v) for v in xs], dtype=float)
            for o in outputs:
                good = np.isfinite(x) & np.isfinite(y[o])
                slope = corr = None
                if good.sum() > 1 and np.ptp(x[good]) > 0:
                    slope = float(np.polyfit(x[good], y[o][good], 1)[0])
                    if np.ptp(y[o][good]) > 0:
                        corr = float(np.corrcoef(x[good], y[o][good])[0, 1])
                sensitivities.append({"axis": a, "output": o, "slope": slope, "correlation": corr})
    failed = sum(1 for e in col["error"] if e not in (None, ""))
    return Summary(tuple(stats), tuple(effects), tuple(sensitivities), len(rows), failed)


def axis_figure(axis: str, columns: Sequence[str], rows: Sequence[Sequence[Any]], outputs: Sequence[str], *,
                units: str = "us", axis_shown: Shown | None = None) -> Figure:
    """Each output against one axis, one panel per output: every case, the mean at each level, the baseline
    marked (a dashed line at its value, and a star where its axis value is known).

    Parameters
    ----------
    axis : str
        The axis column.
    columns : sequence of str
        Column names of the results table (as for :func:`summarize`).
    rows : sequence of sequences
        The table's rows (stored units).
    outputs : sequence of str
        Outputs drawn (the first ``MAX_PLOTTED_OUTPUTS``), in the display units of ``units``.
    units : {"us", "si"}
        Display units of the outputs.
    axis_shown : Shown, optional
        Display of the axis (plan unit, file labels); default as stored.

    Returns
    -------
    matplotlib.figure.Figure
    """
    j = {name: k for k, name in enumerate(columns)}
    shown = list(outputs)[:MAX_PLOTTED_OUTPUTS]
    base = next((r for r in rows if r[j["baseline"]] in (True, "True")), None)
    ok = [r for r in rows if r[j["error"]] in (None, "") and r is not base]
    xs = [r[j[axis]] for r in ok]
    numeric = _numeric(xs)
    axis_shown = axis_shown or Shown()
    if numeric:
        def place(v: Any) -> float:
            return _number(v) * axis_shown.scale if _number(v) is not None else math.nan
    else:
        levels = list(dict.fromkeys(str(v) for v in xs))

        def place(v: Any) -> float:
            return float(levels.index(str(v))) if str(v) in levels else math.nan
    fig = Figure(figsize=(7, 2.6 * len(shown) + 0.6))
    axs = fig.subplots(len(shown), 1, sharex=True, squeeze=False)
    for ax, o in zip(axs[:, 0], shown, strict=True):
        out_shown = output_display(o, units)
        x = np.array([place(v) for v in xs], dtype=float)
        y = out_shown.scale * np.array([_number(r[j[o]]) if _number(r[j[o]]) is not None else math.nan for r in ok],
                                       dtype=float)
        ax.plot(x, y, "o", ms=3, alpha=0.5, color="tab:blue", label="cases")
        uniq = np.unique(x[np.isfinite(x)])
        if 1 < uniq.size <= MAX_LEVELS:
            means = [np.nanmean(y[x == u]) if np.isfinite(y[x == u]).any() else math.nan for u in uniq]
            ax.plot(uniq, means, "-", color="tab:blue", lw=1.5, label="mean at level")
        if base is not None and _number(base[j[o]]) is not None:
            by = _number(base[j[o]]) * out_shown.scale
            ax.axhline(by, color="tab:red", ls="--", lw=1, label="baseline")
            bx = place(base[j[axis]])
            if math.isfinite(bx):
                ax.plot([bx], [by], "*", ms=12, color="tab:red")
        ax.set_ylabel(out_shown.label(o).replace(" [", "\n["), fontsize=8)
        ax.grid(True, alpha=0.3)
    axs[0, 0].legend(fontsize=7, loc="best")
    axs[0, 0].set_title(f"outputs versus {axis}", fontsize=9)
    last = axs[-1, 0]
    last.set_xlabel(axis_shown.label(axis) if numeric else axis, fontsize=8)
    if not numeric:
        last.set_xticks(range(len(levels)), [str(axis_shown.show(v)) for v in levels], rotation=20, ha="right",
                        fontsize=7)
    fig.tight_layout()
    return fig


def plot_axis(axis: str, columns: Sequence[str], rows: Sequence[Sequence[Any]], outputs: Sequence[str], *,
              units: str = "us", axis_shown: Shown | None = None) -> bytes:
    """PNG bytes of :func:`axis_figure` (same parameters)."""
    return png_bytes(axis_figure(axis, columns, rows, outputs, units=units, axis_shown=axis_shown), 110)


def _md(value: Any, scale: float = 1.0) -> str:
    x = _number(value)
    if x is None:
        return "" if value is None else str(value).replace("|", "\\|")
    return f"{x * scale:.6g}"


def categorical_axes(columns: Sequence[str], rows: Sequence[Sequence[Any]], axes: Sequence[str]) -> list[str]:
    """The axes whose values are not all numbers (trainset and corridor files, names, text options).

    Parameters
    ----------
    columns : sequence of str
        Column names of the results table.
    rows : sequence of sequences
        Its rows.
    axes : sequence of str
        The axis columns.
    """
    j = {name: k for k, name in enumerate(columns)}
    return [a for a in axes if not _numeric([r[j[a]] for r in rows])]


def pivot(columns: Sequence[str], rows: Sequence[Sequence[Any]], axes: Sequence[str],
          outputs: Sequence[str]) -> list[dict[str, Any]]:
    """Mean of each output over the swept cases of every combination of the categorical axes (stored units).

    Parameters
    ----------
    columns : sequence of str
        Column names of the results table (with ``baseline`` and ``error``).
    rows : sequence of sequences
        Its rows.
    axes : sequence of str
        The axis columns; only the categorical ones (:func:`categorical_axes`) group the cases, numeric axes
        varying within a group are averaged over.
    outputs : sequence of str
        Output columns.

    Returns
    -------
    list of dict
        One record per combination, in the order of first appearance: the categorical axes' values, ``n``
        (successful cases) and each output's mean (None where no case gave a number). Empty without a
        categorical axis.
    """
    groups = categorical_axes(columns, rows, axes)
    if not groups:
        return []
    j = {name: k for k, name in enumerate(columns)}
    cells: dict[tuple, list[Sequence[Any]]] = {}
    for r in rows:
        if r[j["baseline"]] in (True, "True") or r[j["error"]] not in (None, ""):
            continue
        cells.setdefault(tuple(r[j[a]] for a in groups), []).append(r)
    out = []
    for key, members in cells.items():
        record: dict[str, Any] = dict(zip(groups, key, strict=True))
        record["n"] = len(members)
        for o in outputs:
            v = [x for x in (_number(m[j[o]]) for m in members) if x is not None]
            record[o] = sum(v) / len(v) if v else None
        out.append(record)
    return out


def _pivot_grids(records: Sequence[Mapping[str, Any]], groups: Sequence[str], outputs: Sequence[str]) \
        -> list[tuple[str, list[Any], list[Any], dict[tuple, float | None]]]:
    """For two or more categorical axes: each output as a grid, first axis down, second across (mean over
    the others)."""
    if len(groups) < 2:
        return []
    a, b = groups[0], groups[1]
    rows_ = list(dict.fromkeys(r[a] for r in records))
    cols = list(dict.fromkeys(r[b] for r in records))
    grids = []
    for o in outputs:
        sums: dict[tuple, list[float]] = {}
        for r in records:
            if r[o] is not None:
                sums.setdefault((r[a], r[b]), []).append(r[o])
        grids.append((o, rows_, cols, {k: sum(v) / len(v) for k, v in sums.items()}))
    return grids


def markdown_summary(summary: Summary, outputs: Sequence[str], *, units: str = "us",
                     axis_shown: Mapping[str, Shown] | None = None,
                     pivot_records: Sequence[Mapping[str, Any]] = (), groups: Sequence[str] = ()) -> str:
    """The statistics, the axis effects and the pivot as Markdown tables, in display units (6 significant digits).

    Parameters
    ----------
    summary : Summary
        From :func:`summarize`.
    outputs : sequence of str
        Output columns.
    units : {"us", "si"}
        Display units of the outputs.
    axis_shown : mapping of str to Shown, optional
        Display of each axis (plan unit, file labels).
    pivot_records : sequence of dict
        From :func:`pivot`; with two or more categorical axes each output is tabulated first axis by second.
    groups : sequence of str
        The categorical axes of ``pivot_records``.
    """
    axis_shown = axis_shown or {}
    shown = {o: output_display(o, units) for o in outputs}
    lines = [f"# Sweep summary: {summary.cases} cases, {summary.failed} failed", "",
             "Statistics over the swept cases (the baseline beside them).", "",
             "| output | unit | n | mean | std | min | p5 | p50 | p95 | max | baseline |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for s in summary.stats:
        sc = shown[s["output"]]
        cells = [s["output"], sc.unit, str(s["n"]),
                 *(_md(s.get(k), sc.scale) for k in ("mean", "std", "min", "p5", "p50", "p95", "max", "baseline"))]
        lines.append("| " + " | ".join(cells) + " |")
    for axis in dict.fromkeys(e["axis"] for e in summary.effects):
        ax = axis_shown.get(axis, Shown())
        lines += ["", f"## Mean of each output at each value of {ax.label(axis)}", "",
                  "| value | n | " + " | ".join(shown[o].label(o) for o in outputs) + " |",
                  "|---|---:|" + "---:|" * len(outputs)]
        for e in (e for e in summary.effects if e["axis"] == axis):
            lines.append("| " + " | ".join([_md(ax.show(e["value"])), str(e["n"]),
                                            *(_md(e[o], shown[o].scale) for o in outputs)]) + " |")
    for o, down, across, grid in _pivot_grids(pivot_records, groups, outputs):
        a, b = (axis_shown.get(g, Shown()) for g in groups[:2])
        lines += ["", f"## {shown[o].label(o)} by {groups[0]} and {groups[1]}", "",
                  f"| {groups[0]} | " + " | ".join(_md(b.show(c)) for c in across) + " |",
                  "|---|" + "---:|" * len(across)]
        for r in down:
            lines.append(f"| {_md(a.show(r))} | " + " | ".join(_md(grid.get((r, c)), shown[o].scale) for c in across)
                         + " |")
    return "\n".join(lines) + "\n"


def shown_table(columns: Sequence[str], rows: Sequence[Sequence[Any]], axes: Sequence[str], outputs: Sequence[str],
                *, units: str = "us",
                axis_shown: Mapping[str, Shown] | None = None) -> tuple[list[str], list[list[Any]]]:
    """A table in display units: axes as the plan writes them (file axes by name), outputs in ``units``, each
    unit in its column's name; other columns as they are.

    Parameters
    ----------
    columns : sequence of str
        Column names (stored units).
    rows : sequence of sequences
        Rows in stored units.
    axes : sequence of str
        Axis columns (shown by ``axis_shown``).
    outputs : sequence of str
        Output columns (shown by :func:`~ipeep.sweep.display.output_display`).
    units : {"us", "si"}
        Display units of the outputs.
    axis_shown : mapping of str to Shown, optional
        Display of each axis.

    Returns
    -------
    tuple
        Header and rows.
    """
    axis_shown = axis_shown or {}
    shows = [axis_shown.get(c, Shown()) if c in axes else output_display(c, units) if c in outputs else None
             for c in columns]
    header = [sh.label(c) if sh is not None else c for c, sh in zip(columns, shows, strict=True)]
    body = [[v if sh is None else (sh.show(_number(v)) if _number(v) is not None else sh.show(v))
             for v, sh in zip(r, shows, strict=True)] for r in rows]
    return header, body


SUMMARY_FILES = ("summary.json", "cases.csv", "stats.csv", "effects.csv", "pivot.csv", "summary.md", "summary.xlsx")
"""The summary's files besides its plots (``axis-<path>.png``); ``pivot.csv`` only with a categorical axis."""


def write_summary(folder: str | Path, columns: Sequence[str], rows: Sequence[Sequence[Any]], axes: Sequence[str],
                  outputs: Sequence[str], *, units: str = "us",
                  axis_shown: Mapping[str, Shown] | None = None, force: bool = False) -> list[Path]:
    """Write ``summary.json`` (stored units), ``cases.csv``, ``stats.csv``, ``effects.csv``, ``pivot.csv`` (with
    a categorical axis), ``summary.md``, ``summary.xlsx`` (one sheet each) and one ``axis-<path>.png`` per axis,
    as one folder swapped in atomically (:func:`ipeep.io.output.write_folder_atomic`: a folder of other files is
    refused unless ``force``); all but the JSON in display units (axes as the plan writes them, outputs in
    ``units``).

    Parameters
    ----------
    folder : str or pathlib.Path
        Folder the files are written in.
    columns : sequence of str
        Column names of the results table (with ``baseline`` and ``error``), as for :func:`summarize`.
    rows : sequence of sequences
        The table's rows in stored units, values in the order of ``columns``.
    axes : sequence of str
        Axis columns; one plot is drawn per axis.
    outputs : sequence of str
        Output columns summarized (the first ``MAX_PLOTTED_OUTPUTS`` are plotted).
    units : {"us", "si"}
        Display units of the outputs (:func:`~ipeep.sweep.display.output_display`).
    axis_shown : mapping of str to Shown, optional
        Display scale, unit and labels of each axis column (:func:`~ipeep.sweep.display.axis_display`); an
        axis not given is shown as stored.
    force : bool
        Write into a folder that holds files ipeep did not write (they are left untouched).

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    import pandas as pd

    from ipeep.io.export import frame_csv, workbook_bytes

    folder = Path(folder)
    axis_shown = axis_shown or {}
    summary = summarize(columns, rows, axes, outputs)
    shown = {o: output_display(o, units) for o in outputs}
    files = {"summary.json": json_bytes(summary.to_dict(), str(folder / "summary.json"))}
    header, body = shown_table(columns, rows, axes, outputs, units=units, axis_shown=axis_shown)
    cases = pd.DataFrame(body, columns=header)
    stat_cols = ["mean", "std", "min", *(f"p{p}" for p in PERCENTILES), "max", "baseline"]
    stats = pd.DataFrame([{"output": st["output"], "unit": shown[st["output"]].unit, "n": st["n"],
                           **{c: None if st.get(c) is None else st[c] * shown[st["output"]].scale
                              for c in stat_cols}} for st in summary.stats],
                         columns=["output", "unit", "n", *stat_cols])
    effects = pd.DataFrame([{"axis": e["axis"], "value": axis_shown.get(e["axis"], Shown()).show(e["value"]),
                             "unit": axis_shown.get(e["axis"], Shown()).unit, "n": e["n"],
                             **{shown[o].label(o): None if e[o] is None else e[o] * shown[o].scale for o in outputs}}
                            for e in summary.effects],
                           columns=["axis", "value", "unit", "n", *(shown[o].label(o) for o in outputs)])
    groups = categorical_axes(columns, rows, axes)
    records = pivot(columns, rows, axes, outputs)
    sheets: dict[str, Any] = {"Cases": cases, "Statistics": stats, "Effects": effects}
    for name, table in (("cases.csv", cases), ("stats.csv", stats), ("effects.csv", effects)):
        files[name] = frame_csv(table).encode("utf-8")
    titles: dict[str, list[str]] = {}
    if records:
        piv = pd.DataFrame([{**{g: axis_shown.get(g, Shown()).show(r[g]) for g in groups}, "n": r["n"],
                             **{shown[o].label(o): None if r[o] is None else r[o] * shown[o].scale for o in outputs}}
                            for r in records])
        files["pivot.csv"] = frame_csv(piv).encode("utf-8")
        sheets["Pivot"] = piv
        grids = _pivot_grids(records, groups, outputs)
        if grids:
            a, b = (axis_shown.get(g, Shown()) for g in groups[:2])
            tables = []
            for o, down, across, grid in grids:
                values = [[None if grid.get((r, c)) is None else grid[(r, c)] * shown[o].scale for c in across]
                          for r in down]
                tables.append(pd.DataFrame(values, index=pd.Index([a.show(r) for r in down], name=groups[0]),
                                           columns=[b.show(c) for c in across]))
            sheets["Pivot grids"] = tables
            titles["Pivot grids"] = [f"{shown[o].label(o)} by {groups[0]} (down) and {groups[1]} (across)"
                                     for o, *_ in grids]
    files["summary.md"] = markdown_summary(summary, outputs, units=units, axis_shown=axis_shown,
                                           pivot_records=records, groups=groups).encode("utf-8")
    files["summary.xlsx"] = workbook_bytes(sheets, titles=titles)
    for a in axes:
        files[f"axis-{a}.png"] = plot_axis(a, columns, rows, outputs, units=units, axis_shown=axis_shown.get(a))
    write_folder_atomic(folder, files, force=force)
    return [folder / name for name in files]
