"""Ride plots (figure 2-3 style limits, PSDs, Wz versus speed), written atomically as PNG (matplotlib's
object interface with the Agg renderer: no pyplot state).

``*_figure`` functions build the matplotlib figure; each ``plot_*`` function takes a result and a figure path,
writes its figure with :func:`ipeep.io.output.write_bytes_atomic` and returns the path.

The log-log figures are drawn cheaply: fixed major ticks with plain-text labels (no minor tick objects, no
mathtext), fixed margins instead of a tight bounding box (which draws the figure twice) and titles at a fixed
height (``y=1.0``, where matplotlib would place them, without measuring the axis beneath). That takes a band
figure from about 1 s to about 0.1 s of CPU, the bulk of ``ipeep review``'s report time (issue 17).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

from ipeep.io.output import png_bytes, write_bytes_atomic
from ipeep.ride.weighting import (
    WZ_REPORT_CONSTANT,
    iso1974_reduced_comfort_limit_g,
    janeway_limit_g,
    sperling_weighting,
)
from ipeep.units import convert

if TYPE_CHECKING:
    from ipeep.ride.comfort import RideResult

DIRECTIONS = ("vertical", "lateral")
BAND_TICKS_HZ = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5, 63.0)
"""Frequency ticks of the band figures: the octave-band centres (IEC 61260-1 nominal values) in 0.5-80 Hz."""
_SUPERSCRIPTS = str.maketrans("-0123456789", "\u207b\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079")


def _speed(speed_m_per_s: float, units: str) -> str:
    value, unit = convert(speed_m_per_s, "speed", units)
    return f"{value:.0f} {unit}"


def _save(fig, path: str | Path) -> Path:
    return write_bytes_atomic(path, png_bytes(fig, 110))


def _decade_label(value: float, _position=None) -> str:
    """``10⁻³`` for 0.001: a decade tick label in plain text (no mathtext parsing)."""
    return "10" + str(round(math.log10(value))).translate(_SUPERSCRIPTS)


def _log_ticks(ax, x_ticks: Sequence[float], y_values: Sequence[np.ndarray]) -> None:
    """Fixed log-axis ticks: ``x_ticks`` labelled as numbers, decades on y spanning ``y_values``; no minor ticks."""
    positive = np.concatenate([np.asarray(v, dtype=float).ravel() for v in y_values])
    positive = positive[np.isfinite(positive) & (positive > 0)]
    lo, hi = (np.floor(np.log10(positive.min())), np.ceil(np.log10(positive.max()))) if positive.size else (-3, 0)
    if hi <= lo:
        hi = lo + 1
    ax.set_ylim(10.0**lo, 10.0**hi)
    ax.yaxis.set_major_locator(FixedLocator(10.0 ** np.arange(lo, hi + 1)))
    ax.yaxis.set_major_formatter(FuncFormatter(_decade_label))
    ax.xaxis.set_major_locator(FixedLocator(list(x_ticks)))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _p=None: f"{v:g}"))
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_minor_locator(NullLocator())


def wz_limit_g(frequency_hz: np.ndarray, direction: str, wz: float = 2.5) -> np.ndarray:
    """Single-component acceleration giving the report's Wz [g rms]: :math:`(W_z/7.89)^{1/0.3} / B(f)`."""
    return (wz / WZ_REPORT_CONSTANT) ** (1 / 0.3) / sperling_weighting(frequency_hz, direction)


def bands_figure(result: RideResult, *, hours: float = 2.5, units: str = "us") -> Figure:
    """Third-octave rms spectra against the ISO reduced-comfort boundary, Wz = 2.5 and Janeway's limits
    (figure 2-3; Janeway's 1975 proposal of sec. 2.7 stands in for the JNR "Category 1" curve, see
    :func:`ipeep.ride.comfort.janeway_ok`). Speed in the title in ``units`` (``'us'`` mph, ``'si'`` km/h).
    ``result`` may be any object with a ride result's ``vehicle``, ``speed_m_per_s``, ``track``,
    ``bands.centre_hz`` and ``positions`` (each with ``name`` and ``band_rms_{vertical,lateral}_g``): the
    review draws from such plain copies (:func:`ipeep.review.build.plotted_ride`)."""
    fig = Figure(figsize=(11, 4.5))
    fig.subplots_adjust(left=0.075, right=0.99, bottom=0.12, top=0.86, wspace=0.06)
    axes = fig.subplots(1, 2, sharey=True)
    f = np.geomspace(0.5, 80, 200)
    plotted = []
    for ax, direction in zip(axes, DIRECTIONS, strict=True):
        for pos in result.positions.values():
            levels = getattr(pos, f"band_rms_{direction}_g")
            ax.loglog(result.bands.centre_hz, levels, marker="o", ms=3, label=pos.name)
            plotted.append(levels)
        limits = (iso1974_reduced_comfort_limit_g(f, direction, hours), wz_limit_g(f, direction),
                  janeway_limit_g(f, direction))
        ax.loglog(f, limits[0], "k--", label=f"ISO 2631 (1974) {hours:g}-h reduced comfort")
        ax.loglog(f, limits[1], "k:", label="Wz = 2.5")
        ax.loglog(f, limits[2], "k-.", label="Janeway 1975 (for JNR Category 1)")
        plotted += limits
        ax.set_title(f"{direction.capitalize()}, {_speed(result.speed_m_per_s, units)}, {result.track}", y=1.0)
        ax.set_xlabel("third-octave band centre frequency [Hz]")
        ax.grid(True, alpha=0.3)
    for ax in axes:
        _log_ticks(ax, BAND_TICKS_HZ, plotted)
    axes[0].set_ylabel("third-octave band rms acceleration [g]")
    axes[1].legend(fontsize=7, loc="upper left")
    fig.suptitle(result.vehicle)
    return fig


def plot_bands(result: RideResult, path: str | Path, *, hours: float = 2.5, units: str = "us") -> Path:
    """Write :func:`bands_figure` as PNG to ``path``."""
    return _save(bands_figure(result, hours=hours, units=units), path)


def psd_figure(result: RideResult, *, units: str = "us") -> Figure:
    """Vertical and lateral acceleration PSDs at each position (one-sided, g^2/Hz)."""
    fig = Figure(figsize=(11, 4.5))
    axes = fig.subplots(1, 2)
    for ax, direction in zip(axes, DIRECTIONS, strict=True):
        for pos in result.positions.values():
            ax.loglog(result.frequency_hz, getattr(pos, f"psd_{direction}_g2_per_hz"), label=pos.name)
        ax.set_title(f"{direction.capitalize()} acceleration PSD")
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("acceleration PSD, one-sided [g²/Hz]")
        ax.grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle(f"{result.vehicle}, {_speed(result.speed_m_per_s, units)}, {result.track}")
    return fig


def plot_psds(result: RideResult, path: str | Path, *, units: str = "us") -> Path:
    """Write :func:`psd_figure` as PNG to ``path``."""
    return _save(psd_figure(result, units=units), path)


def wz_speed_figure(results: Sequence[RideResult], *, units: str = "us") -> Figure:
    """Worst Wz over the positions versus speed (in ``units``: mph or km/h), vertical and lateral, with the
    Wz = 2.5 line."""
    converted = [convert(r.speed_m_per_s, "speed", units) for r in results]
    speeds = np.array([value for value, _ in converted])
    fig = Figure(figsize=(6, 4))
    ax = fig.subplots()
    for direction in DIRECTIONS:
        ax.plot(speeds, [r.worst_wz(direction) for r in results], marker="o", label=direction)
    ax.axhline(2.5, color="k", ls=":", label="Wz = 2.5")
    ax.set_xlabel(f"speed [{converted[0][1]}]")
    ax.set_ylabel(f"Wz, worst position ({results[0].wz_form} form) [-]")
    ax.set_title(f"{results[0].vehicle} on {results[0].track}")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def plot_wz_speed(results: Sequence[RideResult], path: str | Path, *, units: str = "us") -> Path:
    """Write :func:`wz_speed_figure` as PNG to ``path``."""
    return _save(wz_speed_figure(results, units=units), path)
