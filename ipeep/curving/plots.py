"""Plots of the curving safety map (matplotlib, Agg canvas, written atomically)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure

from ipeep.curving.safety import CRITERIA
from ipeep.curving.sweep import SafetyMap
from ipeep.io.output import png_bytes, write_bytes_atomic
from ipeep.units import INCH_M, MPH_M_PER_S, radius_to_degree_of_curve

_LABELS = {"load_ratio": "load ratio", "wheel_l_over_v": "wheel L/V (1.0)", "nadal": "wheel L/V (Nadal)",
           "truck_side_l_over_v": "truck-side L/V", "track_shift": "track shift"}
_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd")


def _save(fig: Figure, path: str | Path) -> Path:
    return write_bytes_atomic(path, png_bytes(fig, 120))


def _degrees(smap: SafetyMap) -> np.ndarray:
    return np.array([math.degrees(radius_to_degree_of_curve(r)) for r in smap.radii_m])


def plot_margin_map(smap: SafetyMap, path: str | Path | None = None, *, title: str = "", ax: Axes | None = None) \
        -> Path | Axes:
    """Governing criterion (colour) over degree of curve and unbalance (or speed), each criterion's limit contour.

    Parameters
    ----------
    smap : SafetyMap
        The map (:func:`~ipeep.curving.sweep.safety_map`).
    path : str or Path, optional
        PNG file to write (atomically); nothing is written without it.
    title : str
        Figure title.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (a new figure otherwise).

    Returns
    -------
    Path or matplotlib.axes.Axes
        The file written when given ``path``, else the axes drawn on.

    References
    ----------
    Report sec. 2.5 (the criteria plotted).
    """
    deg = _degrees(smap)
    ys = smap.axis_values / (INCH_M if smap.axis == "unbalance" else MPH_M_PER_S)
    x, y = np.meshgrid(deg, ys, indexing="ij")
    ax = ax if ax is not None else Figure(figsize=(8, 5.5)).add_subplot()
    fig = ax.figure
    cmap = ListedColormap(_COLOURS)
    gov = np.ma.masked_less(smap.governing, 0)
    mesh = ax.pcolormesh(x, y, gov, cmap=cmap, norm=BoundaryNorm(np.arange(-0.5, len(CRITERIA)), cmap.N),
                         shading="nearest", alpha=0.35)
    for k in range(len(CRITERIA)):
        use = smap.utilisation[k]
        if np.nanmin(use) < 1.0 < np.nanmax(use):
            ax.contour(x, y, use, levels=[1.0], colors=[_COLOURS[k]], linewidths=2)
    margin = ax.contour(x, y, smap.margin, levels=[-0.5, -0.25, 0.0, 0.25, 0.5], colors="k", linewidths=0.6)
    ax.clabel(margin, fmt="%.2f", fontsize=7)
    bar = fig.colorbar(mesh, ax=ax, ticks=range(len(CRITERIA)))
    bar.ax.set_yticklabels([_LABELS[c] for c in CRITERIA])
    bar.set_label("governing criterion")
    ax.set_xlabel("degree of curve [deg]")
    ax.set_ylabel("unbalance [in]" if smap.axis == "unbalance" else "speed [mph]")
    ax.set_title(title or "Curving safety: governing criterion, margin contours (black), limits (colour)")
    fig.tight_layout()
    return ax if path is None else _save(fig, path)


def plot_l_over_v(smap: SafetyMap, path: str | Path | None = None, *, title: str = "", ax: Axes | None = None) \
        -> Path | Axes:
    """Worst wheel and truck-side L/V against unbalance, one curve per radius, with their limits.

    Parameters
    ----------
    smap, path, title, ax
        As for :func:`plot_margin_map`, which also returns the file written (or the axes without a path).

    References
    ----------
    Report sec. 2.5, criteria b and c (wheel and truck-side L/V).
    """
    ax = ax if ax is not None else Figure(figsize=(8, 5)).add_subplot()
    fig = ax.figure
    wheel, side = CRITERIA.index("wheel_l_over_v"), CRITERIA.index("truck_side_l_over_v")
    for i, d in enumerate(_degrees(smap)):
        u = smap.unbalance_m[i] / INCH_M
        line, = ax.plot(u, smap.value[wheel, i], label=f"{d:.1f} deg wheel")
        ax.plot(u, smap.value[side, i], "--", color=line.get_color(), label=f"{d:.1f} deg truck side")
    ax.axhline(1.0, color="k", lw=1)
    nadal = CRITERIA.index("nadal")
    ax.axhline(float(np.nanmax(smap.limit[nadal])), color="k", lw=1, ls=":", label="Nadal limit")
    ax.axhline(float(np.nanmax(smap.limit[side])), color="k", lw=1, ls="--", label="truck-side limit")
    ax.set_xlabel("unbalance [in]")
    ax.set_ylabel("L/V")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(title or "L/V against unbalance")
    fig.tight_layout()
    return ax if path is None else _save(fig, path)
