"""Data of the report's zoomable speed-distance chart: each run's speed and speed limit against distance, and
the stops, in display units, thinned for the page and embedded in it as JSON.

The HTML report draws it as an inline SVG with a small inline script (``templates/report.html.j2``): the
mouse wheel or the buttons zoom the distance axis, dragging pans, a double click resets. Nothing is fetched;
the page stays self-contained and works offline.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ipeep.restrictions import limit_profile
from ipeep.units import MILE_M, MPH_M_PER_S

MAX_POINTS = 6000
"""Points kept per run: at least one every ``1 / MAX_POINTS`` of the route, and every local extreme of speed
(so stops and peaks survive the thinning)."""

COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f")
UNITS = {"us": (MILE_M, "mi", MPH_M_PER_S, "mph"), "si": (1e3, "km", 1 / 3.6, "km/h")}


def thin(x: np.ndarray, y: np.ndarray, step: float) -> np.ndarray:
    """Indices of the points to keep: the ends, each local minimum or maximum of ``y``, and at least one point
    every ``step`` of ``x``.

    Parameters
    ----------
    x, y : numpy.ndarray
        A polyline, ``x`` non-decreasing.
    step : float
        Largest gap in ``x`` between kept points (where the data have points).
    """
    n = len(x)
    if n <= 2:
        return np.arange(n)
    dy_prev, dy_next = y[1:-1] - y[:-2], y[2:] - y[1:-1]
    extreme = np.concatenate(([True], (dy_prev * dy_next <= 0) & ((dy_prev != 0) | (dy_next != 0)), [True]))
    bucket = np.floor((x - x[0]) / step).astype(np.int64)
    first_in_bucket = np.concatenate(([True], bucket[1:] != bucket[:-1]))
    return np.nonzero(extreme | first_in_bucket)[0]


def speed_chart(runs: Sequence[Any], labels: Sequence[str], units: str = "us") -> dict[str, Any]:
    """The chart's data: one series per run (distance, speed), its speed limit as a step line, the stops.

    Parameters
    ----------
    runs : sequence of Run
        Runs over the same route.
    labels : sequence of str
        One name per run.
    units : {"us", "si"}
        Display units (mi and mph, or km and km/h).

    Returns
    -------
    dict
        ``xlabel``, ``ylabel``, ``xmax``, ``ymax``, ``series`` (``label``, ``colour``, ``x``, ``y``,
        ``limit_x``, ``limit_y``) and ``stations`` (``name``, ``x``); numbers rounded to what the chart shows.
    """
    dx, xu, sv, su = UNITS[units]
    series = []
    xmax = ymax = 0.0
    for k, (run, label) in enumerate(zip(runs, labels, strict=True)):
        t = run.trajectory
        x0 = float(t.position_m[0])
        x = (t.position_m - x0) / dx
        v = t.speed_m_per_s / sv
        keep = thin(x, v, float(x[-1] - x[0]) / MAX_POINTS if x[-1] > x[0] else 1.0)
        lx, lv = limit_profile(run.restrictions, x0, float(t.position_m[-1]))
        series.append({"label": label, "colour": COLOURS[k % len(COLOURS)],
                       "x": np.round(x[keep], 4).tolist(), "y": np.round(v[keep], 2).tolist(),
                       "limit_x": np.round((lx - x0) / dx, 4).tolist(), "limit_y": np.round(lv / sv, 2).tolist()})
        xmax = max(xmax, float(x[-1]))
        ymax = max(ymax, float(np.max(v)), float(np.max(lv / sv)) if len(lv) else 0.0)
    first = runs[0]
    x0 = float(first.trajectory.position_m[0])
    stations = [{"name": s["name"], "x": round((s["position_m"] - x0) / dx, 4)} for s in first.stations if s["stop"]]
    return {"xlabel": f"distance [{xu}]", "ylabel": f"speed [{su}]", "xmax": round(xmax, 4),
            "ymax": round(ymax * 1.08, 2), "series": series, "stations": stations}
