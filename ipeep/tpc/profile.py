"""Track profile seen by the train (A.1.1 e): restrictions, grade and curvature averaged over its length.

Positions are those of the train's head along the corridor [m]. Grade and curvature act on the whole
train, so each is averaged over the stretch ``[s - L, s]`` that the train occupies (the mass is taken
as spread uniformly along the train). With the elevation ``h`` piecewise linear the mean grade is exact:

.. math::
    F_g(s) = m g_0 \\, \\frac{1}{L}\\int_{s-L}^{s} h'(x)\\,dx = m g_0 \\, \\frac{h(s) - h(s - L)}{L}

and the curve resistance uses the mean US degree of curve :math:`D` (spirals ramp linearly), with
:math:`k` the specific curve resistance per degree (AREMA: 0.8 lb/ton):

.. math::
    F_c(s) = k\\, m\\, \\frac{1}{L}\\int_{s-L}^{s} D(x)\\,dx

Grade resistance in this form is the AREMA 20 lb/ton per percent.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.1.1 e (track profiles) and A.2 (TCM).
.. [2] AREMA Manual for Railway Engineering, ch. 16: grade and curve resistance.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ipeep.errors import InputError
from ipeep.model.corridor import Corridor
from ipeep.restrictions import SpeedRestriction, least_limits, limits_table, milepost, sorted_unique


def place(position_m: float, stations: Sequence[tuple[str, float]] = ()) -> str:
    """A place for an error message: the milepost and where it lies relative to the stations.

    ``"mile 41.27 (66412 m), at Trenton"``, ``"... , 3.2 km past Trenton"`` or ``"... , 1.0 km before A"``
    (before the first station). Stations are ``(name, position [m])`` pairs in route order.
    """
    where = milepost(position_m)
    if not stations:
        return where
    behind = [(name, x) for name, x in stations if x <= position_m + 0.5]
    name, x = behind[-1] if behind else stations[0]
    gap = position_m - x
    if abs(gap) <= 0.5:
        return f"{where}, at {name}"
    return f"{where}, {abs(gap) / 1e3:.1f} km {'past' if gap > 0 else 'before'} {name}"


@dataclass(frozen=True)
class PiecewiseLinear:
    """A piecewise-linear function (held constant beyond its ends) and its exact running integral.

    ``xs`` may repeat a position to describe a jump.
    """

    xs: np.ndarray
    ys: np.ndarray

    def __call__(self, x: np.ndarray) -> np.ndarray:
        return np.interp(x, self.xs, self.ys)

    @cached_property
    def _pieces(self) -> tuple[np.ndarray, np.ndarray]:
        """The integral at each breakpoint (trapezoids are exact for the linear pieces) and the slope of the
        piece that starts there (zero for a jump and beyond the last breakpoint)."""
        xs, ys = self.xs, self.ys
        width = np.diff(xs)
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (ys[1:] + ys[:-1]) * width)))
        slope = np.append(np.where(width > 0, np.diff(ys) / np.where(width > 0, width, 1.0), 0.0), 0.0)
        return cum, slope

    def integral(self, x: np.ndarray) -> np.ndarray:
        """:math:`\\int_{x_0}^{x} y\\,dx` (negative before ``x_0``), exact for the linear pieces."""
        xs, ys = self.xs, self.ys
        cum, slope = self._pieces
        x = np.asarray(x, dtype=float)
        j = np.maximum(np.searchsorted(xs, x, side="right") - 1, 0)
        dx = x - xs[j]
        k = np.where(x < xs[0], 0.0, slope[j])
        return cum[j] + (ys[j] * dx + 0.5 * k * dx * dx)

    def rise_over(self, s: np.ndarray, length: float) -> np.ndarray:
        """:math:`y(s) - y(s - length)` (head and tail evaluated in one call)."""
        s = np.asarray(s, dtype=float)
        y = self(_ends(s, length))
        return (y[:s.size] - y[s.size:]).reshape(s.shape)

    def mean_over(self, s: np.ndarray, length: float) -> np.ndarray:
        """Mean of the function over ``[s - length, s]`` (head and tail evaluated in one call)."""
        s = np.asarray(s, dtype=float)
        c = self.integral(_ends(s, length))
        return ((c[:s.size] - c[s.size:]) / length).reshape(s.shape)


def _ends(s: np.ndarray, length: float) -> np.ndarray:
    """The heads ``s`` and the tails ``s - length`` of a train, flat, heads first."""
    flat = s.ravel()
    return np.concatenate((flat, flat - length))


def elevation_profile(corridor: Corridor) -> PiecewiseLinear:
    """Elevation [m] along the corridor from its grades (level between them) or elevation points."""
    if corridor.elevation:
        xs = np.array([p.position for p in corridor.elevation])
        hs = np.array([p.elevation for p in corridor.elevation])
        return PiecewiseLinear(xs, hs)
    xs, hs, h = [0.0], [0.0], 0.0
    for g in sorted(corridor.grades, key=lambda g: g.start):
        if g.start > xs[-1]:
            xs.append(g.start)
            hs.append(h)
        h += g.grade * (g.end - g.start)
        xs.append(g.end)
        hs.append(h)
    end = corridor.route_length_m
    if end > xs[-1]:
        xs.append(end)
        hs.append(h)
    return PiecewiseLinear(np.array(xs), np.array(hs))


def curvature_profile(corridor: Corridor) -> PiecewiseLinear:
    """US degree of curve [rad] along the corridor; spirals ramp linearly (clothoid curvature)."""
    xs, ys = [0.0], [0.0]
    for c in sorted(corridor.curves, key=lambda c: c.start):
        a, b = c.extent
        d = c.degree_rad
        xs += [a, c.start, c.end, b]
        ys += [0.0, d, d, 0.0]
    end = corridor.route_length_m
    xs.append(max(end, xs[-1]))
    ys.append(0.0)
    return PiecewiseLinear(np.array(xs), np.array(ys))


def breakpoints(corridor: Corridor) -> np.ndarray:
    """Positions where the unaveraged grade or curvature profile has a kink or jump [m]."""
    pts = [p.position for p in corridor.elevation]
    for g in corridor.grades:
        pts += [g.start, g.end]
    for c in corridor.curves:
        a, b = c.extent
        pts += [a, c.start, c.end, b]
    return np.array(pts, dtype=float)


MIN_SEGMENT_INTERVALS = 32
"""Fewest integration intervals between two stops where the uniform spacing is too coarse (:func:`build_grid`)."""
RAMP_SAFETY = 2.0
"""How much steeper than the train's starting acceleration the envelope's first step out of a stop must rise."""


def build_grid(start_m: float, end_m: float, fixed: np.ndarray, restrictions: Sequence[SpeedRestriction],
               length_m: float, step_s: float, stops: Sequence[float] = (),
               refine: Sequence[tuple[float, float, int]] = (), acceleration_m_per_s2: float = 1.0,
               deceleration_m_per_s2: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Nodes of the integration and the speed cap of each interval between them.

    Parameters
    ----------
    start_m, end_m : float
        Run from the first to the last stop [m].
    fixed : numpy.ndarray
        Positions that must be nodes [m] (stations, profile breakpoints and those plus the train length).
    restrictions : sequence of SpeedRestriction
        Limits; each holds for head positions in ``[start_m, end_m + L]`` (the tail rule).
    length_m : float
        Train length [m].
    step_s : float
        Nominal time step [s]: an interval is divided so that a train at its speed cap takes about
        ``step_s`` per node (at least 1 m per node).
    stops : sequence of float
        Positions of the stops [m], increasing.
    refine : sequence of (float, float, int)
        Stretches ``(start [m], end [m], factor)`` whose spacing is divided by ``factor`` (the run's answer
        to a step that needed more effort than the train has, see :func:`ipeep.tpc.run.simulate`).
    acceleration_m_per_s2, deceleration_m_per_s2 : float
        The train's starting acceleration and service deceleration [m/s^2] (spacing near stops).

    Returns
    -------
    nodes : numpy.ndarray
        Positions [m], strictly increasing, including every restriction boundary.
    caps : numpy.ndarray
        Speed cap [m/s] of each interval (``len(nodes) - 1``).

    Notes
    -----
    Between two nodes the integrator takes the braking envelope as linear in :math:`v^2`; on the first
    interval out of a stop that line rises from zero, and where the interval is long (stops a few steps apart,
    or a coarse step) it would hold a departing train below its own acceleration. Where the line's slope
    :math:`v_1^2 / 2 w_1` (first interval ``w_1``, ``v_1`` the lesser of its cap and the speed from which the
    service brakes stop the train at the next stop) is below :data:`RAMP_SAFETY` times the starting acceleration
    ``a``, or where the uniform spacing puts fewer than :data:`MIN_SEGMENT_INTERVALS` intervals between the
    stops, the stretch between the two stops gets nodes where a train starting from rest at ``a`` is at equal
    time steps :math:`\\tau`, from both stops towards the midpoint:

    .. math:: x_k = \\tfrac{1}{2} a (k \\tau)^2, \\qquad
              \\tau = \\min\\left(\\Delta t, \\sqrt{L / a} / N\\right)

    (:math:`\\Delta t` = ``step_s``, ``L`` the stops' distance, ``N`` = half of :data:`MIN_SEGMENT_INTERVALS`),
    until they are as far apart as the uniform spacing. Stops closer than a few steps are then resolved by
    ``N`` nodes per half whatever the step, so their run time, and whether the brakes hold, do not depend on
    the step; elsewhere the grid is the uniform one.
    """
    plain, refined = uniform_grids(start_m, end_m, fixed, restrictions, length_m, step_s, refine)
    return stop_grid(plain, refined, stops, step_s, acceleration_m_per_s2, deceleration_m_per_s2)


Grid = tuple[np.ndarray, np.ndarray]
"""Nodes [m] and the speed cap [m/s] of each interval between them."""


def uniform_grids(start_m: float, end_m: float, fixed: np.ndarray, restrictions: Sequence[SpeedRestriction],
                  length_m: float, step_s: float, refine: Sequence[tuple[float, float, int]] = ()
                  ) -> tuple[Grid, Grid]:
    """The uniform part of :func:`build_grid`: the grid without and with the refinements (the same grid when
    there are none); they depend on the route, the restrictions, the train length and the step only.

    Parameters
    ----------
    start_m, end_m, fixed, restrictions, length_m, step_s, refine
        As :func:`build_grid` takes them.

    Returns
    -------
    plain, refined : tuple of numpy.ndarray
        ``(nodes [m], caps [m/s])`` of each.
    """
    bounds = [start_m, end_m, *fixed.tolist()]
    for r in restrictions:
        bounds += [r.start_m, r.end_m + length_m]
    plain = _uniform(bounds, start_m, end_m, restrictions, length_m, step_s, ())
    return plain, (_uniform(bounds, start_m, end_m, restrictions, length_m, step_s, refine) if refine else plain)


def stop_grid(plain: Grid, refined: Grid, stops: Sequence[float], step_s: float, acceleration_m_per_s2: float,
              deceleration_m_per_s2: float) -> Grid:
    """The grid of :func:`build_grid` from its :func:`uniform_grids`: the refined grid with the nodes near the
    stops added where the plain grid's first interval out of a stop is too long (the refined grid itself, the
    same objects, where none is).

    Parameters
    ----------
    plain, refined : tuple of numpy.ndarray
        From :func:`uniform_grids`.
    stops, step_s, acceleration_m_per_s2, deceleration_m_per_s2
        As :func:`build_grid` takes them.

    Returns
    -------
    nodes, caps : numpy.ndarray
        As :func:`build_grid` returns them.
    """
    extra = _stop_nodes(*plain, np.asarray(stops, dtype=float), step_s, acceleration_m_per_s2,
                        deceleration_m_per_s2)
    nodes, caps = refined
    if extra.size:  # apart from the grid they join (the refined one: its refinements may meet them)
        extra = _apart(extra, nodes)
    if extra.size == 0:
        return nodes, caps
    merged = np.union1d(nodes, extra)
    interval = np.searchsorted(nodes, 0.5 * (merged[1:] + merged[:-1])) - 1
    return merged, caps[interval]


def _uniform(bounds: list[float], start_m: float, end_m: float, restrictions: Sequence[SpeedRestriction],
             length_m: float, step_s: float, refine: Sequence[tuple[float, float, int]]
             ) -> tuple[np.ndarray, np.ndarray]:
    """Nodes spaced ``step_s`` times the cap between the bounds (finer by the factors of ``refine``)."""
    for lo, hi, _ in refine:
        bounds = [*bounds, lo, hi]
    b = sorted_unique(np.clip(np.array(bounds, dtype=float), start_m, end_m))
    mids = 0.5 * (b[1:] + b[:-1])
    caps = least_limits(mids, restrictions, length_m)
    widths = np.diff(b)
    counts = np.maximum(1, np.ceil(widths / np.maximum(step_s * caps, 1.0))).astype(int)
    for lo, hi, factor in refine:
        counts[(mids > lo) & (mids < hi)] *= factor
    total = int(counts.sum())
    owner = np.repeat(np.arange(len(widths)), counts)
    first = np.concatenate(([0], np.cumsum(counts)[:-1]))
    frac = (np.arange(total) - first[owner]) / counts[owner]
    nodes = np.concatenate((b[:-1][owner] + frac * widths[owner], [end_m]))
    return nodes, caps[owner]


def _stop_nodes(nodes: np.ndarray, caps: np.ndarray, stops: np.ndarray, step_s: float, accel: float,
                decel: float) -> np.ndarray:
    """Extra nodes between consecutive stops whose first uniform interval is too long (see :func:`build_grid`)."""
    if stops.size < 2:
        return np.empty(0)
    a = max(accel, 1e-3)
    half_n = MIN_SEGMENT_INTERVALS // 2
    at = np.searchsorted(nodes, stops)
    extra = []
    for j in range(len(stops) - 1):
        lo, hi = stops[j], stops[j + 1]
        gap = hi - lo
        w1 = nodes[at[j] + 1] - lo
        v1sq = min(caps[at[j]] ** 2, 2.0 * decel * max(gap - w1, 0.0))
        if at[j + 1] - at[j] >= MIN_SEGMENT_INTERVALS and v1sq >= RAMP_SAFETY * a * 2.0 * w1:
            continue
        tau = min(step_s, math.sqrt(gap / a) / half_n)
        k = np.arange(1, int(math.ceil(math.sqrt(gap / a) / tau)) + 1)
        x = 0.5 * a * (k * tau) ** 2
        spacing = np.diff(x, prepend=0.0)
        x = x[(x < 0.5 * gap * (1.0 - 1e-6)) & (spacing < w1)]
        extra.append(np.concatenate((lo + x, [lo + 0.5 * gap], hi - x)))
    if not extra:
        return np.empty(0)
    return np.concatenate(extra)


def _apart(extra: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """The nodes of ``extra`` that do not (nearly) coincide with one of ``nodes``: such a node adds nothing but a
    vanishing step, over which the ledger's effort (work over length) is rounding noise."""
    i = np.clip(np.searchsorted(nodes, extra), 1, len(nodes) - 1)
    near = np.minimum(np.abs(extra - nodes[i]), np.abs(extra - nodes[i - 1]))
    return extra[near > 1e-6 * np.maximum(np.abs(extra), 1.0)]


def check_restrictions(restrictions: Sequence[SpeedRestriction], stops: Sequence[tuple[str, float]],
                       stations: Sequence[tuple[str, float]] = (), *, table: np.ndarray | None = None) -> None:
    """Refuse restrictions that no train can obey: zero speed, zero or negative length, not finite.

    Parameters
    ----------
    restrictions : sequence of SpeedRestriction
        All limits of the run.
    stops : sequence of (str, float)
        Name and position [m] of each stop (a zero-speed zone around one is named as such).
    stations : sequence of (str, float)
        Name and position [m] of every station, for naming the place in the message.
    table : numpy.ndarray, optional
        :func:`ipeep.restrictions.limits_table` of ``restrictions``, when the caller has it.

    Raises
    ------
    InputError
        Naming the restriction's reason and its place (milepost and nearest station).
    """
    table = limits_table(restrictions) if table is None else table
    if np.isfinite(table).all() and (table[:, 1] > table[:, 0]).all() and (table[:, 2] > 0).all():
        return  # all obeyable (the common case); otherwise name the first that is not
    for r in restrictions:
        if not (math.isfinite(r.start_m) and math.isfinite(r.end_m) and math.isfinite(r.speed_m_per_s)):
            raise InputError(f"speed restriction {r.reason!r} has a non-finite start, end or speed")
        if not r.end_m > r.start_m:
            raise InputError(f"speed restriction {r.reason!r} from {place(r.start_m, stations)} to "
                             f"{milepost(r.end_m)} has no length (its end is not beyond its start)")
        if r.speed_m_per_s <= 0:
            inside = [name for name, pos in stops if r.start_m <= pos <= r.end_m]
            what = f" around the stop at {inside[0]}" if inside else ""
            raise InputError(f"zero-speed zone{what} from {place(r.start_m, stations)} to {milepost(r.end_m)} "
                             f"({r.reason or 'restriction'}): the train can neither pass nor leave it")
