"""Plots of runs (A.1.2): speed versus distance with the limits and the route's profile beneath it, the
stringline (time against distance) of several trains, the time gap between two trains along the route,
line power, the level-track effort and acceleration curves of figure A-4, and the energy ledger of figure
A-3 drawn as a flow from the supply to the losses.

Every function draws on the caller's matplotlib ``ax`` (or ``fig`` for the multi-panel figure), makes
its own when given none, returns it, and writes a PNG atomically only when given a ``path``. Nothing here
selects a matplotlib backend or keeps global figure state, so the functions work in a notebook as in a
script::

    fig, ax = plt.subplots()
    plot_speed([run_a, run_b], ax=ax, labels=["A", "B"])

The functions of runs read a run's attributes only (``trajectory``, ``restrictions``, ``stations``,
``summary``, ``energy``), so any object that has them draws alike: the review's figure processes draw from
plain copies of them (:func:`ipeep.review.build.plotted_run`) and never import the models.

Titles of axes with no ticks on top stand at a fixed height (``y=1.0``, where matplotlib would place them),
which spares matplotlib measuring the axis beneath each title at every draw.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.1.2 (outputs: speed, time, power and energy versus
   distance), figures A-3 and A-4.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ipeep.io.output import png_bytes, write_bytes_atomic
from ipeep.restrictions import limit_profile
from ipeep.tpc.flow import energy_flow
from ipeep.units import MILE_M, MPH_M_PER_S, radius_to_degree_of_curve

if TYPE_CHECKING:
    from ipeep.model.corridor import Corridor
    from ipeep.tpc.run import Run

_AXES = {"us": (MILE_M, "distance [mi]", MPH_M_PER_S, "speed [mph]", 4.4482216152605e3, "effort [klbf]",
                MPH_M_PER_S, "[mph/s]", 0.3048, "elevation [ft]"),
         "si": (1e3, "distance [km]", 1 / 3.6, "speed [km/h]", 1e3, "effort [kN]", 1.0, "[m/s²]", 1.0,
                "elevation [m]")}

FLOW_LABELS = {"gross_input": "drawn from the supply", "fuel_energy": "fuel burnt",
               "potential_energy_reduction": "potential energy given up",
               "kinetic_energy_reduction": "kinetic energy given up", "engine_losses": "engine (fuel to power)",
               "auxiliaries": "auxiliaries", "power_conditioner_losses": "power conditioners",
               "motor_losses": "motors", "gear_losses": "gear trains", "dynamic_brake_resistors": "brake resistors",
               "friction_brakes": "friction brakes", "aerodynamic": "aerodynamic", "rolling": "rolling",
               "curvature": "curvature", "regenerated": "returned by regeneration"}
"""Legend text of each term of :func:`ipeep.tpc.flow.energy_flow`."""


def _runs(runs: Run | Sequence[Run]) -> list[Run]:
    return [runs] if hasattr(runs, "trajectory") else list(runs)


def _labels(runs: list[Run], labels: Sequence[str] | None) -> list[str]:
    return list(labels) if labels is not None else [r.summary["train"] for r in runs]


def _axes(ax: Axes | None, size: tuple[float, float]) -> Axes:
    if ax is not None:
        return ax
    return Figure(figsize=size).subplots()


def save(fig: Figure, path: str | Path, dpi: int = 110) -> Path:
    """Write a figure as PNG atomically (the figure stays open and unchanged).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or Path
        The PNG file.
    dpi : int
        Resolution [dots per inch].
    """
    return write_bytes_atomic(path, png_bytes(fig, dpi, tight=True))


def _done(ax: Any, path: str | Path | None) -> Any:
    if path is not None:
        save(ax if isinstance(ax, Figure) else ax.figure, path)
    return ax


def _distance(run: Run, dx: float) -> np.ndarray:
    return (run.trajectory.position_m - run.trajectory.position_m[0]) / dx


def plot_speed(runs: Run | Sequence[Run], path: str | Path | None = None, *, ax: Axes | None = None,
               labels: Sequence[str] | None = None, units: str = "us") -> Axes:
    """Speed versus distance with each run's speed limit (dashed, in the run's colour) and the stops.

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs over the same route, overlaid.
    path : str or Path, optional
        PNG file to write; nothing is written without it.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (a new figure otherwise).
    labels : sequence of str, optional
        Legend labels (default the trainset names).
    units : {"us", "si"}
        Axis units (mi and mph, or km and km/h).

    Returns
    -------
    matplotlib.axes.Axes
    """
    items = _runs(runs)
    dx, xl, sv, sl, *_ = _AXES[units]
    ax = _axes(ax, (12, 4.5))
    first = items[0]
    for run, label in zip(items, _labels(items, labels), strict=True):
        line, = ax.plot(_distance(run, dx), run.trajectory.speed_m_per_s / sv, lw=1.2, label=label)
        x0 = run.trajectory.position_m[0]
        xs, vs = limit_profile(run.restrictions, x0, run.trajectory.position_m[-1])
        ax.plot((xs - x0) / dx, vs / sv, color=line.get_color(), lw=0.8, ls="--", alpha=0.7,
                label=f"{label}: speed limit")
    x0 = first.trajectory.position_m[0]
    top = max(float(np.max(r.trajectory.speed_m_per_s)) for r in items) / sv * 1.12
    for st in first.stations:
        if st["stop"]:
            x = (st["position_m"] - x0) / dx
            ax.axvline(x, color="0.85", lw=0.8, zorder=0)
            ax.text(x, top * 0.99, st["name"], rotation=90, fontsize=7, va="top", ha="right", color="0.4")
    ax.set_ylim(0, top)
    ax.set_xlabel(xl)
    ax.set_ylabel(sl)
    ax.set_title(f"Speed versus distance: {first.summary['route']}", y=1.0)
    ax.legend(loc="lower right", fontsize=7, ncols=2)
    return _done(ax, path)


def plot_speed_profile(runs: Run | Sequence[Run], corridor: Corridor, path: str | Path | None = None, *,
                       fig: Figure | None = None, labels: Sequence[str] | None = None, units: str = "us") -> Figure:
    """Speed versus distance with the limits drawn, and beneath it on the same distance axis the elevation
    (grade shaded: uphill red, downhill blue) and the curves (degree of curve, right-hand up, left down).

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs over ``corridor``.
    corridor : Corridor
        The route the runs were made on (elevation and curves).
    path : str or Path, optional
        PNG file to write.
    fig : matplotlib.figure.Figure, optional
        An empty figure to fill with the three panels (a new one otherwise).
    labels : sequence of str, optional
        Legend labels.
    units : {"us", "si"}
        Axis units.

    Returns
    -------
    matplotlib.figure.Figure
        With ``fig.axes`` = speed, elevation, curves.
    """
    from ipeep.tpc.profile import elevation_profile  # the route's model: only where a corridor is drawn

    items = _runs(runs)
    dx, xl, *_, ev, el = _AXES[units]
    fig = fig if fig is not None else Figure(figsize=(12, 7))
    ax_v, ax_e, ax_c = fig.subplots(3, 1, sharex=True, gridspec_kw={"height_ratios": (4, 1.3, 1)})
    plot_speed(items, ax=ax_v, labels=labels, units=units)
    ax_v.set_xlabel("")
    x0 = items[0].trajectory.position_m[0]
    x1 = items[0].trajectory.position_m[-1]
    xs = np.linspace(x0, x1, 2000)
    z = elevation_profile(corridor)(xs)
    grade = np.gradient(z, xs)
    ax_e.plot((xs - x0) / dx, z / ev, color="0.3", lw=0.9)
    low = float(np.min(z / ev))
    ax_e.fill_between((xs - x0) / dx, low, z / ev, where=grade > 0, color="#d9534f", alpha=0.35, lw=0,
                      label="uphill")
    ax_e.fill_between((xs - x0) / dx, low, z / ev, where=grade < 0, color="#4a7bd0", alpha=0.35, lw=0,
                      label="downhill")
    ax_e.set_ylabel(el, fontsize=8)
    ax_e.legend(fontsize=7, loc="upper right")
    for c in corridor.curves:
        a, b = c.extent
        if b < x0 or a > x1:
            continue
        degree = math.degrees(radius_to_degree_of_curve(c.radius_m))
        sign = 1.0 if c.direction == "right" else -1.0
        ax_c.fill_between([(a - x0) / dx, (c.start - x0) / dx, (c.end - x0) / dx, (b - x0) / dx],
                          0, [0, sign * degree, sign * degree, 0], color="#7a5195", lw=0)
    ax_c.axhline(0, color="0.5", lw=0.6)
    ax_c.set_ylabel("curve [deg]", fontsize=8)
    ax_c.set_xlabel(xl)
    fig.align_ylabels()
    return _done(fig, path)


def plot_stringline(runs: Run | Sequence[Run], path: str | Path | None = None, *, ax: Axes | None = None,
                    labels: Sequence[str] | None = None, departures_s: Sequence[float] | None = None,
                    units: str = "us") -> Axes:
    """Time-distance diagram (stringline) of several trains, time running down the page.

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs over the same route.
    path : str or Path, optional
        PNG file to write.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    labels : sequence of str, optional
        Legend labels.
    departures_s : sequence of float, optional
        Departure time of each train from the first stop [s] (default all at 0, which overlays the runs).
    units : {"us", "si"}
        Distance units.

    Returns
    -------
    matplotlib.axes.Axes
    """
    items = _runs(runs)
    dx, xl, *_ = _AXES[units]
    offsets = list(departures_s) if departures_s is not None else [0.0] * len(items)
    ax = _axes(ax, (10, 6))
    for run, label, t0 in zip(items, _labels(items, labels), offsets, strict=True):
        ax.plot(_distance(run, dx), (run.trajectory.time_s + t0) / 60.0, lw=1.1, label=label)
    x0 = items[0].trajectory.position_m[0]
    names, ticks = [], []
    for st in items[0].stations:
        if st["stop"]:
            ax.axvline((st["position_m"] - x0) / dx, color="0.88", lw=0.8, zorder=0)
            names.append(st["name"])
            ticks.append((st["position_m"] - x0) / dx)
    top = ax.secondary_xaxis("top")
    top.set_xticks(ticks, names, rotation=60, fontsize=7, ha="left")
    ax.invert_yaxis()
    ax.set_xlabel(xl)
    ax.set_ylabel("time [min]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _done(ax, path)


def time_gap(run_a: Run, run_b: Run, positions_m: np.ndarray) -> np.ndarray:
    """Time by which ``run_b`` trails ``run_a`` at each position, both leaving the first stop together [s].

    Parameters
    ----------
    run_a, run_b : Run
        Runs over the same route.
    positions_m : numpy.ndarray
        Distances from the first stop [m].

    Returns
    -------
    numpy.ndarray
        ``t_b(x) - t_a(x)`` [s]: the time each train's head reaches ``x`` (its arrival where it stops),
        interpolated linearly between nodes. Positive where ``b`` is behind.

    References
    ----------
    FRA (1979), *IPEEP Methodology*, sec. A.1.2 (time versus distance).
    """
    def passing(run: Run) -> np.ndarray:
        t = run.trajectory
        s = t.position_m - t.position_m[0]
        keep = np.concatenate(([True], np.diff(s) > 0))  # the first of each repeated position: the arrival
        return np.interp(positions_m, s[keep], t.time_s[keep])

    return passing(run_b) - passing(run_a)


def plot_time_gap(run_a: Run, run_b: Run, path: str | Path | None = None, *, ax: Axes | None = None,
                  labels: Sequence[str] | None = None, units: str = "us") -> Axes:
    """The time gap between two trains along the route (:func:`time_gap`), with the stops marked.

    Parameters
    ----------
    run_a, run_b : Run
        The reference train and the compared one.
    path : str or Path, optional
        PNG file to write.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    labels : sequence of str, optional
        The two trains' names.
    units : {"us", "si"}
        Distance units.

    Returns
    -------
    matplotlib.axes.Axes
    """
    dx, xl, *_ = _AXES[units]
    la, lb = _labels([run_a, run_b], labels)
    ax = _axes(ax, (10, 3.5))
    end = min(run_a.summary["distance_m"], run_b.summary["distance_m"])
    x = np.linspace(0.0, end, 2000)
    gap = time_gap(run_a, run_b, x)
    ax.plot(x / dx, gap / 60.0, color="#7a5195", lw=1.2)
    ax.fill_between(x / dx, 0, gap / 60.0, alpha=0.2, color="#7a5195", lw=0)
    x0 = run_a.trajectory.position_m[0]
    for st in run_a.stations:
        if st["stop"]:
            ax.axvline((st["position_m"] - x0) / dx, color="0.85", lw=0.8, zorder=0)
    ax.axhline(0.0, color="0.4", lw=0.6)
    ax.set_xlabel(xl)
    ax.set_ylabel("time gap [min]")
    ax.set_title(f"{lb} behind {la} along the route (at the end {gap[-1] / 60:+.1f} min)", fontsize=10)
    ax.grid(alpha=0.3)
    return _done(ax, path)


def plot_power(runs: Run | Sequence[Run], path: str | Path | None = None, *, ax: Axes | None = None,
               labels: Sequence[str] | None = None, units: str = "us") -> Axes:
    """Line power versus distance (negative while regenerating), A.1.2 c.

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs, overlaid.
    path : str or Path, optional
        PNG file to write.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    labels : sequence of str, optional
        Legend labels.
    units : {"us", "si"}
        Distance units.

    Returns
    -------
    matplotlib.axes.Axes
    """
    items = _runs(runs)
    dx, xl, *_ = _AXES[units]
    ax = _axes(ax, (12, 4))
    for run, label in zip(items, _labels(items, labels), strict=True):
        ax.step(_distance(run, dx), run.trajectory.power_w / 1e3, where="post", lw=0.8, label=label)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel(xl)
    ax.set_ylabel("line power [kW]")
    ax.set_title("Power demand versus distance")
    ax.legend(fontsize=8)
    return _done(ax, path)


def plot_capability(runs: Run | Sequence[Run], path: str | Path | None = None, *, fig: Figure | None = None,
                    labels: Sequence[str] | None = None, units: str = "us") -> Figure:
    """Effort versus speed and acceleration versus speed on level tangent track (figure A-4).

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs whose capability curves to draw.
    path : str or Path, optional
        PNG file to write.
    fig : matplotlib.figure.Figure, optional
        An empty figure to fill with the two panels.
    labels : sequence of str, optional
        Legend labels.
    units : {"us", "si"}
        Axis units.

    Returns
    -------
    matplotlib.figure.Figure
    """
    items = _runs(runs)
    _, _, sv, sl, fu, fl, au, al, *_ = _AXES[units]
    fig = fig if fig is not None else Figure(figsize=(12, 4.5))
    ax1, ax2 = fig.subplots(1, 2)
    for run, label in zip(items, _labels(items, labels), strict=True):
        c = run.capability
        v = c["speed_m_per_s"] / sv
        line, = ax1.plot(v, c["tractive_effort_n"] / fu, label=f"{label}: tractive")
        ax1.plot(v, -c["braking_effort_n"] / fu, color=line.get_color(), ls="--", label=f"{label}: service brake")
        ax1.plot(v, -c["electric_brake_effort_n"] / fu, color=line.get_color(), ls=":", label=f"{label}: electric")
        ax2.plot(v, c["acceleration_m_per_s2"] / au, color=line.get_color(), label=f"{label}: acceleration")
        ax2.plot(v, -c["deceleration_m_per_s2"] / au, color=line.get_color(), ls="--", label=f"{label}: braking")
    for ax, ylabel in ((ax1, fl), (ax2, f"acceleration {al}")):
        ax.axhline(0.0, color="0.5", lw=0.6)
        ax.set_xlabel(sl)
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
    ax1.set_title("Maximum effort versus speed")
    ax2.set_title("Acceleration versus speed, level tangent track (fig. A-4)")
    return _done(fig, path)


def plot_energy(runs: Run | Sequence[Run], path: str | Path | None = None, *, ax: Axes | None = None,
                labels: Sequence[str] | None = None) -> Axes:
    """The ledger as a flow (figure A-3): for each run, what entered the train, stacked (the supply's gross
    input, or the fuel burnt, and the potential and kinetic energy given up), beside where it went (each
    loss, a fuel-burning train's engine loss first) and the regeneration returned to the supply, hatched.
    The two bars are equal to within the ledger residual; the net input is the gross input less the return.

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs to draw, one pair of bars each.
    path : str or Path, optional
        PNG file to write.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    labels : sequence of str, optional
        Run labels.

    Returns
    -------
    matplotlib.axes.Axes
    """
    items = _runs(runs)
    names = _labels(items, labels)
    ax = _axes(ax, (10, 1.6 + 1.3 * len(items)))
    colours: dict[str, Any] = {}
    cmap = {"supply": iter(("#2f4b7c", "#8fa8d6", "#c5d3ec", "#5d6f91")),
            "loss": iter([f"C{i}" for i in range(10)] + ["#999999"])}
    ticks, ticklabels, shown = [], [], set()
    for k, (run, name) in enumerate(zip(items, names, strict=True)):
        flow = energy_flow(run)
        for row, side in ((0, "supply"), (1, "sink")):
            y = k * 3 + row
            ticks.append(y)
            ticklabels.append(f"{name}: in" if side == "supply" else f"out (net {run.energy['net_input']:,.0f} kWh)")
            left = 0.0
            for term, value, kind in flow:
                if (kind == "supply") != (side == "supply") or value <= 0:
                    continue
                if term not in colours:
                    colours[term] = "white" if kind == "return" else next(cmap["supply" if kind == "supply"
                                                                               else "loss"])
                label = FLOW_LABELS.get(term, term)
                ax.barh(y, value, left=left, color=colours[term], edgecolor="0.3" if kind == "return" else "white",
                        hatch="//" if kind == "return" else None, lw=0.6, label=None if label in shown else label)
                shown.add(label)
                left += value
    ax.set_yticks(ticks, ticklabels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("energy [kWh]")
    ax.set_title("Energy: where the input went (figure A-3 ledger)", y=1.0)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    return _done(ax, path)


def write_plots(runs: Run | Sequence[Run], directory: str | Path, *, labels: Sequence[str] | None = None,
                units: str = "us", corridor: Corridor | None = None) -> list[Path]:
    """The standard plots as PNG files in ``directory``.

    Parameters
    ----------
    runs : Run or sequence of Run
        Runs, overlaid.
    directory : str or Path
        Folder to write into: ``speed.png``, ``power.png``, ``capability.png``, ``energy.png``, with
        ``profile.png`` (speed above elevation and curves) when ``corridor`` is given, and ``stringline.png``
        and ``time_gap.png`` for several runs.
    labels : sequence of str, optional
        Legend labels.
    units : {"us", "si"}
        Axis units.
    corridor : Corridor, optional
        The route, for the profile plot.

    Returns
    -------
    list of Path
        The files written.
    """
    d = Path(directory)
    items = _runs(runs)
    out = [d / "speed.png", d / "power.png", d / "capability.png", d / "energy.png"]
    plot_speed(items, out[0], labels=labels, units=units)
    plot_power(items, out[1], labels=labels, units=units)
    plot_capability(items, out[2], labels=labels, units=units)
    plot_energy(items, out[3], labels=labels)
    if corridor is not None:
        out.append(d / "profile.png")
        plot_speed_profile(items, corridor, out[-1], labels=labels, units=units)
    if len(items) > 1:
        plot_stringline(items, d / "stringline.png", labels=labels, units=units)
        plot_time_gap(items[0], items[1], d / "time_gap.png", labels=_labels(items, labels)[:2], units=units)
        out += [d / "stringline.png", d / "time_gap.png"]
    return out
