"""The review report's figures, each drawn from plain data straight to PNG bytes: lists, and the plain copies of
runs and ride results that :func:`ipeep.review.build.plotted_run` and :func:`~ipeep.review.build.plotted_ride`
make, so that the figure processes import matplotlib and the drawing code only, never the models.

Every function here is a picklable job for :class:`ipeep.report.pool.FigurePool`, which runs them in worker
processes beside the models and the report's tables; :func:`ipeep.review.build.build_document` calls them in
the main process when given no pool. They draw cheaply (issue 17): the matplotlib object interface on an
Agg canvas with fixed margins instead of a tight bounding box (which draws the figure twice); the energy
flow, whose tick labels carry the trainsets' names of any length, is sized around its axes from the measured
extents of its labels and legend (:func:`fit_around_axes`), and drawn once.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ipeep.io.output import png_bytes
from ipeep.ride.plots import bands_figure
from ipeep.tpc.plots import plot_energy, plot_speed

if TYPE_CHECKING:
    from ipeep.ride.comfort import RideResult
    from ipeep.tpc.run import Run

DPI = 110
"""Resolution of every figure of the report [dots per inch]."""
PAD_IN = 0.1
"""Margin [in] around the content of a figure sized to it (as matplotlib's ``pad_inches`` for a tight box)."""


def png(fig: Figure) -> bytes:
    """The figure as PNG bytes at :data:`DPI`, at its own size and margins (:func:`ipeep.io.output.png_bytes`).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    """
    return png_bytes(fig, DPI)


def warm_up() -> None:
    """Draw one small figure with text of each kind the report's figures use (tick labels, axis labels, title,
    legend) and encode it, discarding it: :class:`ipeep.report.pool.FigurePool` calls this once in its first
    process, so that its workers inherit the fonts, font lookups and PNG writer a first drawing loads instead
    of each loading them again (about 0.1 s of CPU per worker)."""
    fig = Figure(figsize=(2, 1), dpi=DPI)
    ax = fig.subplots()
    ax.plot([1, 2], [1, 2], "o-", label="a")
    ax.set_title("a")
    ax.set_xlabel("a")
    ax.legend(fontsize=8)
    fig.suptitle("a")
    png(fig)


def fit_around_axes(fig: Figure, ax: Axes) -> None:
    """Resize ``fig`` around its axes (kept at their size) so that what is drawn outside them (tick labels,
    axis labels, title, a legend beside them) fits with :data:`PAD_IN` to spare: the figure a tight bounding
    box would crop, from the text extents the Agg renderer measures, without drawing the figure first.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure at :data:`DPI` with the one axes ``ax``, drawn on.
    ax : matplotlib.axes.Axes
        Its axes.
    """
    renderer = FigureCanvasAgg(fig).get_renderer()
    box, outer = ax.get_window_extent(renderer), ax.get_tightbbox(renderer)
    pad = PAD_IN * fig.dpi
    left, right = max(box.x0 - outer.x0, 0.0) + pad, max(outer.x1 - box.x1, 0.0) + pad
    bottom, top = max(box.y0 - outer.y0, 0.0) + pad, max(outer.y1 - box.y1, 0.0) + pad
    width, height = box.width + left + right, box.height + bottom + top
    fig.set_size_inches(width / fig.dpi, height / fig.dpi)
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height, top=1 - top / height)


def speed_distance(runs: Sequence[Run], labels: Sequence[str], units: str) -> bytes:
    """Speed versus distance of the runs with their limits and the stops (:func:`ipeep.tpc.plots.plot_speed`).

    Parameters
    ----------
    runs : sequence of Run
        The trainsets' runs over the corridor, or their plain copies (:func:`ipeep.review.build.plotted_run`).
    labels : sequence of str
        Their names.
    units : {"us", "si"}
        Axis units.
    """
    fig = Figure(figsize=(12, 4.5))
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.12, top=0.92)
    plot_speed(list(runs), ax=fig.subplots(), labels=labels, units=units)
    return png(fig)


def energy_breakdown(runs: Sequence[Run], labels: Sequence[str]) -> bytes:
    """The energy ledger of each run as a flow (:func:`ipeep.tpc.plots.plot_energy`).

    Parameters
    ----------
    runs : sequence of Run
        The trainsets' runs, or their plain copies (:func:`ipeep.review.build.plotted_run`).
    labels : sequence of str
        Their names.
    """
    fig = Figure(figsize=(10, 1.6 + 1.3 * len(runs)), dpi=DPI)
    ax = fig.subplots()
    plot_energy(list(runs), ax=ax, labels=labels)
    fit_around_axes(fig, ax)
    return png(fig)


def curve_speeds(series: Sequence[tuple[str, Sequence[float], Sequence[float]]], distance_unit: str,
                 speed_unit: str) -> bytes:
    """The most restrictive speed of each curve against its position, one marker series per trainset.

    Parameters
    ----------
    series : sequence of (name, positions, speeds)
        Per trainset, the curves' start positions and restrictive speeds in display units.
    distance_unit, speed_unit : str
        The display units' symbols (``mi``, ``mph``).
    """
    fig = Figure(figsize=(10, 4))
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.12, top=0.97)
    ax = fig.subplots()
    for name, xs, speeds in series:
        ax.plot(xs, speeds, "o", ms=4, label=name)
    ax.set_xlabel(f"position [{distance_unit}]")
    ax.set_ylabel(f"restrictive curve speed [{speed_unit}]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return png(fig)


def cash_flows(series: Sequence[tuple[str, Sequence[float], Sequence[float]]]) -> bytes:
    """Cumulative discounted cash flows of the life-cycle cost, one line per trainset.

    Parameters
    ----------
    series : sequence of (name, years, cumulative million USD)
        Per trainset, the cash flow years and the running total of the discounted costs [million USD].
    """
    fig = Figure(figsize=(10, 4))
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.12, top=0.97)
    ax = fig.subplots()
    for name, years, cumulative in series:
        ax.plot(years, cumulative, marker=".", label=name)
    ax.set_xlabel("year")
    ax.set_ylabel("cumulative discounted cost [million USD]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return png(fig)


def curving_margins(criteria: Sequence[str], bars: Sequence[tuple[str, Sequence[float]]]) -> bytes:
    """Worst utilisation of each curving criterion, a group of bars per criterion, one bar per trainset.

    Parameters
    ----------
    criteria : sequence of str
        The criteria's names (the groups).
    bars : sequence of (name, utilisations)
        Per trainset, its worst utilisation of each criterion [%].
    """
    fig = Figure(figsize=(10, 4))
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.14, top=0.97)
    ax = fig.subplots()
    width = 0.8 / len(bars)
    for k, (name, worst) in enumerate(bars):
        ax.bar([i + k * width for i in range(len(criteria))], worst, width, label=name)
    ax.axhline(100, color="k", ls="--", lw=1)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(criteria))], criteria, rotation=15, fontsize=8)
    ax.set_ylabel("utilisation of the limit [%]")
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    return png(fig)


def ride_bands(result: RideResult) -> bytes:
    """Third-octave rms accelerations against the comfort limits (:func:`ipeep.ride.plots.bands_figure`).

    Parameters
    ----------
    result : RideResult
        The ride result of one vehicle at one speed, or its plain copy (:func:`ipeep.review.build.plotted_ride`).
    """
    return png(bands_figure(result))
