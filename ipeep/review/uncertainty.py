"""The report of a review under uncertainty (``ipeep review --uncertainty N``): the matrix cells with their
median, 5-95 % interval and the probability of the candidate's verdict, a section with the tables, a tornado
chart per candidate, every input's range, and every draw's outputs in the JSON.
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from collections.abc import Callable
from typing import Any

from ipeep.io.output import png_bytes
from ipeep.model.uncertain import DEFAULT_RANGES, UncertainInput
from ipeep.report.document import Figure, MatrixCell, MatrixRow, ReportDocument, Section, Table
from ipeep.uncertainty.draws import measure_key
from ipeep.uncertainty.summary import INTERVAL, LEVEL, SENSITIVITY_TARGETS, TOP_INPUTS, UncertaintySummary, draw_rows

SOURCE_OF_PATRONAGE = measure_key("Run time (stops included)")
"""The measure the patronage row derives from (:data:`ipeep.review.verdicts.PATRONAGE`)."""


def _formatters(review: Any) -> dict[tuple[str, str], Callable[[float], str]]:
    """Each (train, measure key)'s text of a figure, as the matrix writes it without the deterministic
    figure's context in brackets (the worst vehicle of one draw need not be that of another)."""
    from ipeep.review.measures import measures

    def text(m: Any, t: Any) -> Callable[[float], str]:
        return lambda v: m.text(v, t).split(" (")[0]

    return {(t.name, measure_key(m.measure)): text(m, t) for m in measures() for t in review.trains}


def probabilities_text(shares: dict[str, float]) -> str:
    """``"P(better/similar/worse) 12/88/0 %"`` or ``"P(pass/fail) 100/0 %"`` for a cell's verdict shares.

    Parameters
    ----------
    shares : dict
        Verdict -> share of the draws.
    """
    words = ("pass", "fail") if set(shares) & {"pass", "fail"} else ("better", "similar", "worse")
    other = sum(q for w, q in shares.items() if w not in words)
    text = f"P({'/'.join(words)}) {'/'.join(f'{shares.get(w, 0.0) * 100:.0f}' for w in words)} %"
    return text + (f", {other * 100:.0f} % without data" if other else "")


def _cell_text(cell: Any, fmt: Callable[[float], str]) -> str:
    if cell.median is None:
        return "no data in the draws"
    text = f"median {fmt(cell.median)}, {INTERVAL[0]:g}-{INTERVAL[1]:g} %: {fmt(cell.low)} to {fmt(cell.high)}"
    if cell.probabilities:
        text += f"; {probabilities_text(cell.probabilities)}"
    return text


def annotate_matrix(matrix: tuple[MatrixRow, ...], review: Any, summary: UncertaintySummary) \
        -> tuple[MatrixRow, ...]:
    """The matrix with each numeric cell's draws beside its deterministic figure, and the candidate's verdict
    called only where its probability reaches :data:`~ipeep.uncertainty.summary.LEVEL` ("uncertain" else).

    Parameters
    ----------
    matrix : tuple of MatrixRow
        The deterministic matrix (:func:`ipeep.review.build.summary_matrix`).
    review : Review
        The deterministic review.
    summary : UncertaintySummary
        The draws' summary.
    """
    from ipeep.review.verdicts import PATRONAGE

    fmt = _formatters(review)
    names = [t.name for t in review.trains]
    rows = []
    for row in matrix:
        key = measure_key(row.measure)
        if not any((name, key) in summary.cells for name in names):
            rows.append(row)
            continue
        cells = []
        for name, cell in zip(names, row.cells, strict=True):
            s = summary.cells.get((name, key))
            if s is None or cell.text == "no data":
                cells.append(cell)
                continue
            verdict = cell.verdict if s.verdict in ("baseline", "n/a") else s.verdict
            cells.append(MatrixCell(f"{cell.text} [{_cell_text(s, fmt[(name, key)])}]", verdict))
        rows.append(dataclasses.replace(row, cells=tuple(cells)))
    run_time = next((r for r in rows if measure_key(r.measure) == SOURCE_OF_PATRONAGE), None)
    if run_time is not None:  # patronage follows run time's verdict (sec. 2.4), under uncertainty too
        rows = [dataclasses.replace(r, cells=tuple(
            dataclasses.replace(c, verdict=src.verdict) if c.verdict not in ("baseline", "unknown", "")
            and src.verdict in ("better", "similar", "worse", "uncertain") else c
            for c, src in zip(r.cells, run_time.cells, strict=True))) if r.rule == PATRONAGE.describe() else r
                for r in rows]
    return tuple(rows)


def _value_text(item: UncertainInput, value: float, units: str) -> str:
    from ipeep.units import KINDS, display

    if item.kind in KINDS and item.kind != "ratio":
        return display(value, item.kind, units, 3 if abs(value) < 10 else 0)
    return f"{value:.4g}"


def _field_text(item: UncertainInput) -> str:
    if not item.aliases:
        return item.field
    return f"{item.field} (one entry, also at {', '.join('.'.join(map(str, a)) for a in item.aliases)})"


def _range_text(item: UncertainInput, units: str) -> str:
    low, high = item.distribution.bounds()
    shape = item.distribution.name
    return f"{shape}, {_value_text(item, low, units)} to {_value_text(item, high, units)}"


def noise_level(draws: int) -> float:
    """The rank correlation [-] that chance alone reaches about one time in twenty over ``draws`` independent
    draws, 2/√N (the standard error of Spearman's rho is about 1/√(N − 1)).

    Parameters
    ----------
    draws : int
        Number of draws N.
    """
    return 2.0 / max(draws, 1) ** 0.5


def tornado_name(index: int) -> str:
    """The name of the ranked sensitivity figure of the ``index``-th candidate (from 0)."""
    return f"uncertainty_tornado_{index}"


def _tornado(summary: UncertaintySummary, candidate: str, index: int) -> Figure | None:
    """The ranked sensitivity chart of one candidate, drawn once at margins measured from its labels (a tight
    layout or bounding box would lay the figure out two or three times)."""

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure as MplFigure
    from matplotlib.font_manager import FontProperties

    panels = [(label, summary.drivers.get((candidate, key)) or ()) for key, label in SENSITIVITY_TARGETS]
    panels = [(label, drivers[:TOP_INPUTS]) for label, drivers in panels if drivers]
    if not panels:
        return None
    width_in, panel_in, head_in, foot_in, dpi = 10.0, 2.6, 0.35, 0.75, 110
    height_in = head_in + foot_in + panel_in * len(panels)
    fig = MplFigure(figsize=(width_in, height_in), dpi=dpi)
    renderer = FigureCanvasAgg(fig).get_renderer()
    label_px = max(renderer.get_text_width_height_descent(d.input, FontProperties(size=7), ismath=False)[0]
                   for _, drivers in panels for d in drivers)
    fig.subplots_adjust(left=min(0.75, (label_px + 12.0 * dpi / 72.0) / (width_in * dpi)), right=0.98,
                        top=1.0 - head_in / height_in, bottom=foot_in / height_in, hspace=0.35)
    axes = fig.subplots(len(panels), 1, squeeze=False)[:, 0]
    base = summary.run.trains[0]
    noise = noise_level(len(summary.run.records))
    for ax, (label, drivers) in zip(axes, panels, strict=True):
        ax.axvspan(-noise, noise, color="0.88", zorder=0)
        names = [d.input for d in drivers][::-1]
        rho = [d.spearman for d in drivers][::-1]
        ax.barh(range(len(names)), rho, color=["#b2182b" if r > 0 else "#2166ac" for r in rho])
        ax.set_yticks(range(len(names)), names, fontsize=7)
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlim(-1, 1)
        ax.set_title(f"{label}: {candidate} minus {base}", fontsize=9)
        ax.grid(axis="x", alpha=0.3)
    fig.text(0.5, 0.15 / height_in, f"Spearman rank correlation with the difference (red: raises it; grey: within "
             f"±{noise:.2f}, indistinguishable from chance at this number of draws)", ha="center", fontsize=8)
    return Figure(tornado_name(index), f"{candidate}: the inputs that drive its differences from the "
                  "baseline (ranked sensitivity over the draws)", png_bytes(fig, dpi))


def section_uncertainty(review: Any, summary: UncertaintySummary, units: str,
                        shown: set[str] | None = None) -> Section:
    """The section of the report on the review under uncertainty.

    Parameters
    ----------
    review : Review
        The deterministic review.
    summary : UncertaintySummary
        The draws' summary.
    units : {"us", "si"}
        Display units.
    shown : set of str, optional
        The measure keys the matrix shows figures for (a measure the study does not estimate, such as the
        NEC's patronage, is left out here too); default all.
    """
    from ipeep.review.measures import measures

    run = summary.run
    fmt = _formatters(review)
    labels = {measure_key(m.measure): m.measure for m in measures()}
    rows = []
    for (name, key), cell in summary.cells.items():
        if shown is not None and key not in shown:
            continue
        f = fmt[(name, key)]

        def show(v: float | None, f: Callable[[float], str] = f) -> str:
            return "n/a" if v is None else f(v)

        rows.append((labels[key], name, show(cell.deterministic), show(cell.median),
                     f"{show(cell.low)} to {show(cell.high)}",
                     probabilities_text(cell.probabilities) if cell.probabilities else "", cell.verdict))
    rows.sort(key=lambda r: list(labels.values()).index(r[0]))
    tables = [Table("The matrix measures over the draws",
                    ("Measure", "Trainset", "Deterministic", "Median", f"{INTERVAL[0]:g}-{INTERVAL[1]:g} %",
                     "Verdict over the draws", "Verdict"), tuple(rows),
                    f"P(...) is the share of draws in which the measure's verdict rule, applied to the candidate "
                    f"and the baseline of the same draw, gives that verdict; a verdict is called where one "
                    f"reaches {LEVEL * 100:g} %, else 'uncertain'.")]
    figures = []
    for k, name in enumerate(run.trains[1:]):
        drv_rows = []
        for key, label in SENSITIVITY_TARGETS:
            for d in (summary.drivers.get((name, key)) or ())[:TOP_INPUTS]:
                drv_rows.append((label, d.input, f"{d.spearman:+.2f}",
                                 "n/a" if d.sobol_first_order is None else f"{d.sobol_first_order:.2f}"))
        if drv_rows:
            tables.append(Table(f"{name}: inputs that drive its differences from {run.trains[0]}",
                                ("Difference", "Input", "Spearman rho", "First-order Sobol index (RBD-FAST)"),
                                tuple(drv_rows), "Strongest rank correlation first; a correlation within "
                                f"±{noise_level(len(run.records)):.2f} (2/√N) is indistinguishable from chance at "
                                "this number of draws; Sobol indices where there are enough draws."))
        fig = _tornado(summary, name, k)
        if fig is not None:
            figures.append(fig)
    inputs = run.inputs
    tables.append(Table("Uncertain inputs and their ranges",
                        ("File", "Field", "Value", "Range", "Source of the range"),
                        tuple((i.document, _field_text(i), _value_text(i, i.nominal, units),
                               _range_text(i, units), i.source) for i in inputs.inputs)))
    held = Counter(h["kind"].replace("_", " ") for h in inputs.held)
    paras = [
        f"{run.design.n:,} draws (Latin hypercube, seed {run.design.seed}) of {len(run.design.columns)} uncertain "
        f"inputs, each reviewed by every model of figure 2-1 ({run.executor}). Study and corridor inputs "
        f"(prices, discount rate, elasticity, load factor, fare) take the same draw for every train, so each "
        f"comparison is paired." + (f" {run.resumed} draws were taken from the journal of an interrupted run."
                                    if run.resumed else ""),
        "Inputs marked as estimates without a stated range get a default by kind: "
        + "; ".join(d.describe() for d in DEFAULT_RANGES) + ". Estimates of other kinds are held at their value"
        + (f" ({', '.join(f'{n} {k}' for k, n in sorted(held.items()))})." if held else "."),
    ]
    missing = tuple(f"draw {r['index']}: {r['error']}" for r in summary.failed[:20])
    if len(summary.failed) > 20:
        missing += (f"... and {len(summary.failed) - 20} more draws the models refused",)
    return Section("uncertainty", "How sure is each verdict: the review under uncertainty",
                   "Report sec. 2.2 (figure 2-1), every model on each draw", tuple(paras), tuple(tables),
                   tuple(figures), missing)


def uncertainty_data(summary: UncertaintySummary) -> dict[str, Any]:
    """The JSON of the run: settings, inputs, the summary and every draw's outputs (``pandas.DataFrame(
    data["draws"])`` gives one row per draw and train).

    Parameters
    ----------
    summary : UncertaintySummary
    """
    run = summary.run
    return {
        "draws_requested": run.design.n, "seed": run.design.seed, "paired": run.design.paired, "level": LEVEL,
        "interval_percent": list(INTERVAL), "executor": run.executor, "resumed_draws": run.resumed,
        "inputs": [{"document": i.document, "field": i.field, "kind": i.kind, "value_si": i.nominal,
                    "distribution": i.distribution.name, "parameters_si": list(i.distribution.params),
                    "source": i.source, "default": i.default,
                    "aliases": [".".join(map(str, a)) for a in i.aliases]} for i in run.inputs.inputs],
        "held_estimates": list(run.inputs.held),
        "columns": [c.label for c in run.design.columns],
        "input_draws": [list(map(float, row)) for row in run.design.values],
        "cells": [c.to_dict() for c in summary.cells.values()],
        "drivers": [{"candidate": c, "measure": k, "inputs": [d.to_dict() for d in drivers]}
                    for (c, k), drivers in summary.drivers.items()],
        "failed_draws": list(summary.failed),
        "draws": draw_rows(run),
    }


def with_uncertainty(doc: ReportDocument, review: Any, summary: UncertaintySummary, units: str) -> ReportDocument:
    """The report with the uncertainty of every numeric matrix cell, its section and its data.

    Parameters
    ----------
    doc : ReportDocument
        The deterministic report (:func:`ipeep.review.build.build_document`).
    review : Review
        The deterministic review.
    summary : UncertaintySummary
        The draws' summary.
    units : {"us", "si"}
        Display units.
    """
    matrix = annotate_matrix(doc.matrix, review, summary)
    shown = {measure_key(new.measure) for old, new in zip(doc.matrix, matrix, strict=True) if new != old}
    data = dict(doc.data)
    data["matrix"] = [{"issue": r.issue, "measure": r.measure,
                       "cells": {t.name: {"text": c.text, "verdict": c.verdict}
                                 for t, c in zip(review.trains, r.cells, strict=True)}} for r in matrix]
    data["uncertainty"] = uncertainty_data(summary)
    assumptions = (*doc.assumptions,
                   f"Under uncertainty a verdict is called only where its probability over the draws reaches "
                   f"{LEVEL * 100:g} %; estimates without a range vary by the defaults of the uncertainty section.")
    from ipeep.review.measures import findings

    section = section_uncertainty(review, summary, units, shown)
    return dataclasses.replace(doc, matrix=matrix, findings=findings(review, matrix),
                               sections=(*doc.sections, section), data=data, assumptions=assumptions)
