"""Import a route from OpenStreetMap railway data (``.osm`` XML or ``.osm.pbf``) into an ipeep corridor.

The route follows ``railway=rail`` ways between two points (station names, ``"lat,lon"`` or ``"node:ID"``)
by the shortest path that never turns back at a switch (consecutive segments deflect at most
:data:`MAX_DEFLECTION_DEG`). The ways' ``maxspeed``, ``gauge``, ``electrified``, ``voltage`` and
``frequency`` tags become speed limits, the gauge (one for the route: a route mixing gauges is refused) and
electrification sections; ``ele`` tags on the route's nodes become elevation points. A way referring to a
node the file lacks is refused unless the file is declared a clipped extract, whose ways are then cut at
the missing nodes (never joined across them).

Curves come from the geometry. OSM gives a polyline, so curvature is the rate of change of heading:

1. Each segment's heading (great-circle forward azimuth) is assigned to its midpoint; headings are unwrapped
   and interpolated linearly in distance, :math:`\\theta(s)`. For points on a circle the chord headings are
   the tangent headings at the chord midpoints, so no projection error enters.
2. Curvature is smoothed by a centred window of length :math:`w` (:data:`DEFAULT_WINDOW_M`):
   :math:`\\kappa_w(s) = [\\theta(s + w/2) - \\theta(s - w/2)] / w`, the moving average of the true curvature.
   This is the local circle fit of the heading over the window.
3. Curves are the runs where :math:`|\\kappa_w|` exceeds :math:`1/R_{max}` with one sign and the heading turns
   by at least :data:`MIN_TURN_DEG`. A spiral-curve-spiral (trapezoidal curvature) keeps its half-height points
   :math:`s_a, s_b` (the spiral midpoints) under a symmetric moving average, and its heading change is
   :math:`\\Delta\\theta = \\kappa_c (s_b - s_a)`; so the body curvature is found by the bounded fixed-point
   iteration :math:`\\kappa_c = |\\Delta\\theta| / (s_b - s_a)` with the crossings of :math:`\\kappa_c/2`, and
   :math:`\\Delta\\theta` is taken from the unsmoothed headings on either side of the run.
4. A spiral of length :math:`L` smoothed by the window rises from 10 % to 90 % of :math:`\\kappa_c` over about
   :math:`0.8 (L + w)`, hence :math:`L \\approx d_{10-90}/0.8 - w` (zero when the rise is the window's alone).
   Spiral lengths are therefore only resolved to about the window length; the body radius is exact for
   circular arcs.

References
----------
AREMA Manual for Railway Engineering (2022), ch. 5, part 3 (curves and spirals).
OpenStreetMap wiki, "Key:railway", "Key:maxspeed", "Key:gauge", "Key:electrified", "Key:voltage".
"""

from __future__ import annotations

import heapq
import math
import re
from collections import defaultdict
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from ipeep.errors import ConvergenceError, InputError
from ipeep.io.importing import Imported, finish, q
from ipeep.io.loader import MAX_FILE_BYTES, check_input_file
from ipeep.units import parse_quantity

LICENSE = "ODbL 1.0 (data (c) OpenStreetMap contributors, openstreetmap.org/copyright)"
ELLIPSOID = "WGS84"
"""The ellipsoid of OSM's coordinates, on which distances and headings are measured (geodesics, Karney 2013)."""
DEFAULT_WINDOW_M = 60.0
MAX_WINDOW_M = 1000.0
"""Longest curvature smoothing window [m] accepted: a longer one would smooth whole curves away."""
MAX_RADIUS_M = 5000.0
"""Flatter than this (smoothed) is tangent track."""
MIN_TURN_DEG = 0.5
MAX_DEFLECTION_DEG = 60.0
DEFAULT_MAX_SPEED = "100 km/h"
_STATION_VALUES = {"station", "halt", "stop"}


@dataclass
class OsmRail:
    """Rail ways of an OSM file: node coordinates and ``ele`` tags, named stations and ways (id, tags, node ids).

    ``dangling`` lists the (way id, node id) references to nodes the file does not contain; ``aliases`` the way
    nodes merged into another at the same coordinates (:func:`_merge_coincident`).
    """

    nodes: dict[int, tuple[float, float]] = field(default_factory=dict)
    stations: dict[int, tuple[str, float, float]] = field(default_factory=dict)
    ways: list[tuple[int, dict[str, str], list[int]]] = field(default_factory=list)
    elevations: dict[int, str] = field(default_factory=dict)
    dangling: list[tuple[int, int]] = field(default_factory=list)
    aliases: dict[int, int] = field(default_factory=dict)
    """Way nodes at the same coordinates as an earlier one, and the node that stands for them."""


def read_osm(path: str | Path, *, clipped: bool = False) -> OsmRail:
    """Read the ``railway=rail`` ways, railway stations and node elevations of an ``.osm`` or ``.osm.pbf`` file.

    XML is parsed with :mod:`defusedxml` (no entity expansion); PBF needs the optional ``osmium``
    (pyosmium) package. A way that refers to a node the file lacks is refused, naming the way and the node,
    unless ``clipped`` (an extract cut at its boundary): then the way is cut at its missing nodes into the
    pieces between them, so that no segment joins two nodes the way does not join.
    """
    path = Path(path)
    file = str(path)
    check_input_file(path, 20 * MAX_FILE_BYTES)
    rail = _read_pbf(path) if path.name.lower().endswith(".pbf") else _read_xml(path)
    rail.dangling = [(wid, n) for wid, _, refs in rail.ways for n in refs if n not in rail.nodes]
    if rail.dangling and not clipped:
        wid, nid = rail.dangling[0]
        raise InputError(f"refers to node {nid}, which the file does not contain ({len(rail.dangling)} dangling "
                         "node reference(s) in all); export complete ways, or import the extract as clipped "
                         "(--clipped) to cut its ways at the missing nodes", field=f"way {wid}", file=file)
    if rail.dangling:
        rail.ways = [(wid, tags, piece) for wid, tags, refs in rail.ways for piece in _present_runs(refs, rail.nodes)]
    _merge_coincident(rail)
    if not rail.ways:
        raise InputError("no railway=rail ways in the file", file=file)
    return rail


def _merge_coincident(rail: OsmRail) -> None:
    """Give way nodes at the same coordinates one node (the first met), as the track has one point there.

    Mappers sometimes leave two nodes on one spot (a way split and joined again, a copied junction); the
    zero-length segment between them has no heading, and the route search took it for a reversal. Repeats left
    within a way are dropped, a way left with fewer than two nodes goes, and the elevation tag of a merged node
    passes to the one standing for it when that has none.
    """
    first: dict[tuple[float, float], int] = {}
    for _, _, refs in rail.ways:
        for n in refs:
            if n not in rail.aliases and first.setdefault(rail.nodes[n], n) != n:
                rail.aliases[n] = first[rail.nodes[n]]
    if not rail.aliases:
        return
    for n, kept in rail.aliases.items():
        if n in rail.elevations:
            rail.elevations.setdefault(kept, rail.elevations[n])
    ways = []
    for wid, tags, refs in rail.ways:
        merged = [rail.aliases.get(n, n) for n in refs]
        kept = [n for i, n in enumerate(merged) if i == 0 or n != merged[i - 1]]
        if len(kept) >= 2:
            ways.append((wid, tags, kept))
    rail.ways = ways


def _present_runs(refs: list[int], nodes: dict[int, Any]) -> list[list[int]]:
    """The runs of at least two consecutive node ids of ``refs`` that are all in ``nodes``."""
    runs: list[list[int]] = [[]]
    for n in refs:
        if n in nodes:
            runs[-1].append(n)
        elif runs[-1]:
            runs.append([])
    return [r for r in runs if len(r) >= 2]


def _read_xml(path: Path) -> OsmRail:
    from defusedxml import ElementTree

    rail = OsmRail()
    all_nodes: dict[int, tuple[float, float]] = {}
    try:
        for _, elem in ElementTree.iterparse(str(path), events=("end",)):
            if elem.tag == "node":
                nid = _element_id(elem, "node", path)
                lon, lat = _coordinates(elem.get("lon"), elem.get("lat"), nid, path)
                all_nodes[nid] = (lon, lat)
                tags = {t.get("k"): t.get("v") for t in elem.findall("tag")}
                _node_tags(rail, nid, tags, lon, lat)
                elem.clear()
            elif elem.tag == "way":
                tags = {t.get("k"): t.get("v") for t in elem.findall("tag")}
                if tags.get("railway") == "rail":
                    wid = _element_id(elem, "way", path)
                    rail.ways.append((wid, tags, [_ref(n.get("ref"), wid, path) for n in elem.findall("nd")]))
                elem.clear()
    except InputError:
        raise
    except (ElementTree.ParseError, ValueError, TypeError) as exc:
        raise InputError(f"malformed OSM XML: {exc}", file=str(path)) from None
    except Exception as exc:  # defusedxml refuses entities and DTDs with its own exception types
        raise InputError(f"refused OSM XML: {type(exc).__name__}: {exc}", file=str(path)) from None
    used = {n for _, _, refs in rail.ways for n in refs}
    rail.nodes = {n: all_nodes[n] for n in used if n in all_nodes}
    return rail


def _element_id(elem: Any, what: str, path: Path) -> int:
    raw = elem.get("id")
    try:
        return int(raw)
    except (TypeError, ValueError):
        raise InputError(f"a {what} has the id {raw!r}, not an integer", field=what, file=str(path)) from None


def _ref(raw: Any, wid: int, path: Path) -> int:
    try:
        return int(raw)
    except (TypeError, ValueError):
        raise InputError(f"refers to the node {raw!r}, not an integer id", field=f"way {wid}",
                         file=str(path)) from None


def _coordinates(lon: Any, lat: Any, nid: int, path: Path | str) -> tuple[float, float]:
    """A node's (lon, lat) [deg]: finite numbers within [-180, 180] and [-90, 90], else refused naming the node."""
    try:
        x, y = float(lon), float(lat)
    except (TypeError, ValueError):
        x = y = math.nan
    if not (math.isfinite(x) and math.isfinite(y) and -180.0 <= x <= 180.0 and -90.0 <= y <= 90.0):
        raise InputError(f"has the coordinates lon={lon!r}, lat={lat!r}; a node needs a finite longitude in "
                         "[-180, 180] and latitude in [-90, 90] degrees", field=f"node {nid}", file=str(path))
    return x, y


def _node_tags(rail: OsmRail, nid: int, tags: Any, lon: float, lat: float) -> None:
    """Record a node's station name and ``ele`` tag."""
    if tags.get("railway") in _STATION_VALUES and tags.get("name"):
        rail.stations[nid] = (tags["name"], lon, lat)
    if tags.get("ele"):
        rail.elevations[nid] = tags["ele"]


def _read_pbf(path: Path) -> OsmRail:
    try:
        import osmium
    except ImportError:
        raise InputError("reading .osm.pbf needs the optional package 'osmium' (pip install osmium)",
                         file=str(path)) from None
    rail = OsmRail()

    class Handler(osmium.SimpleHandler):
        def node(self, n: Any) -> None:
            _node_tags(rail, n.id, n.tags, n.location.lon, n.location.lat)

        def way(self, w: Any) -> None:
            if w.tags.get("railway") != "rail":
                return
            for n in w.nodes:
                if n.location.valid():
                    rail.nodes[n.ref] = _coordinates(n.location.lon, n.location.lat, n.ref, path)
            rail.ways.append((w.id, dict(w.tags), [n.ref for n in w.nodes]))

    try:
        Handler().apply_file(str(path), locations=True)
    except RuntimeError as exc:
        raise InputError(f"cannot read OSM PBF: {exc}", file=str(path)) from None
    return rail


def _distance_heading(lon1: np.ndarray, lat1: np.ndarray, lon2: np.ndarray, lat2: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Geodesic distance [m] on the WGS84 ellipsoid and heading [rad, clockwise from north] at the segment midpoint.

    Distances are pyproj's geodesics (Karney's algorithm, accurate to nanometres); the heading at the midpoint
    is the mean direction of the forward azimuth at the start and the arrival azimuth at the end, exact to second
    order in the segment length (OSM segments are metres to a few hundred metres).

    References
    ----------
    C. F. F. Karney, "Algorithms for geodesics", J. Geodesy 87, 43-55 (2013); NIMA TR8350.2 (WGS84).
    """
    lon1, lat1, lon2, lat2 = (np.asarray(a, dtype=float) for a in (lon1, lat1, lon2, lat2))
    forward, back, dist = _geod().inv(lon1, lat1, lon2, lat2)
    a1, a2 = np.radians(forward), np.radians(np.asarray(back) + 180.0)
    heading = np.arctan2(np.sin(a1) + np.sin(a2), np.cos(a1) + np.cos(a2))
    return np.asarray(dist, dtype=float), heading


@cache
def _geod() -> Any:
    from pyproj import Geod

    return Geod(ellps=ELLIPSOID)


def check_window(window_m: Any, field: str = "--window") -> float:
    """The curvature smoothing window [m] if it is a finite length in (0, :data:`MAX_WINDOW_M`], else refused
    naming ``field``."""
    try:
        value = float(window_m)
    except (TypeError, ValueError):
        raise InputError(f"smoothing window {window_m!r} is not a number of metres", field=field) from None
    if not (math.isfinite(value) and 0 < value <= MAX_WINDOW_M):
        raise InputError(f"smoothing window {value:g} m must be a finite length above 0 m and at most "
                         f"{MAX_WINDOW_M:g} m", field=field)
    return value


def curvature_profile(lon: np.ndarray, lat: np.ndarray, window_m: float = DEFAULT_WINDOW_M
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Distances along a polyline and its window-smoothed signed curvature.

    Parameters
    ----------
    lon, lat : numpy.ndarray
        Point coordinates [deg] in order along the route.
    window_m : float
        Smoothing window :math:`w` [m].

    Returns
    -------
    (s_nodes, s_grid, kappa, theta)
        Node distances [m]; a grid [m] at spacing min(w/10, 5 m); the smoothed curvature [1/m] there
        (positive: right-hand); and the heading interpolant :math:`\\theta` [rad] on the grid.

    Notes
    -----
    .. math:: \\kappa_w(s) = \\frac{\\theta(s + w/2) - \\theta(s - w/2)}{w}
    """
    check_window(window_m)
    dist, heading = _distance_heading(lon[:-1], lat[:-1], lon[1:], lat[1:])
    s_nodes = np.concatenate([[0.0], np.cumsum(dist)])
    s_mid = (s_nodes[:-1] + s_nodes[1:]) / 2
    theta_mid = np.unwrap(heading)
    step = min(window_m / 10.0, 5.0)
    s_grid = np.arange(0.0, s_nodes[-1] + step / 2, step)
    theta = np.interp(s_grid, s_mid, theta_mid)
    half = window_m / 2
    kappa = (np.interp(s_grid + half, s_mid, theta_mid) - np.interp(s_grid - half, s_mid, theta_mid)) / window_m
    return s_nodes, s_grid, kappa, theta


@dataclass(frozen=True)
class FittedCurve:
    """A curve found in the geometry: body from ``start_m`` to ``end_m`` with spirals outside it."""

    start_m: float
    end_m: float
    radius_m: float
    spiral_in_m: float
    spiral_out_m: float
    right: bool

    def to_dict(self) -> dict[str, Any]:
        return {"start_m": self.start_m, "end_m": self.end_m, "radius_m": self.radius_m,
                "spiral_in_m": self.spiral_in_m, "spiral_out_m": self.spiral_out_m,
                "direction": "right" if self.right else "left"}


def _crossing(s: np.ndarray, k: np.ndarray, level: float, first: bool) -> float:
    """Interpolated first (or last) position where ``k`` reaches ``level``."""
    idx = np.nonzero(k >= level)[0]
    i = idx[0] if first else idx[-1]
    j = i - 1 if first else i + 1
    if j < 0 or j >= len(k) or k[j] == k[i]:
        return float(s[i])
    return float(s[j] + (level - k[j]) * (s[i] - s[j]) / (k[i] - k[j]))


def fit_curves(s_grid: np.ndarray, kappa: np.ndarray, theta: np.ndarray, window_m: float = DEFAULT_WINDOW_M,
               max_radius_m: float = MAX_RADIUS_M, min_turn_deg: float = MIN_TURN_DEG) -> list[FittedCurve]:
    """Segment a smoothed curvature profile into tangents, spirals and circular curves (module method)."""
    threshold = 1.0 / max_radius_m
    sign = np.where(kappa > threshold, 1, np.where(kappa < -threshold, -1, 0))
    runs, i = [], 0
    while i < len(sign):
        if sign[i] == 0:
            i += 1
            continue
        j = i
        while j + 1 < len(sign) and sign[j + 1] == sign[i]:
            j += 1
        runs.append((i, j, int(sign[i])))
        i = j + 1
    half = window_m / 2
    curves: list[FittedCurve] = []
    for i, j, sgn in runs:
        while i > 0 and sgn * kappa[i - 1] > 0.1 * threshold:  # the run's tails, down to near zero curvature
            i -= 1
        while j + 1 < len(kappa) and sgn * kappa[j + 1] > 0.1 * threshold:
            j += 1
        s, k = s_grid[i:j + 1], sgn * kappa[i:j + 1]
        turn = abs(float(np.interp(s[-1] + half, s_grid, theta) - np.interp(s[0] - half, s_grid, theta)))
        if math.degrees(turn) < min_turn_deg:
            continue
        k_c = float(k.max())
        for _ in range(50):
            s_a, s_b = _crossing(s, k, k_c / 2, True), _crossing(s, k, k_c / 2, False)
            new = turn / max(s_b - s_a, s_grid[1] - s_grid[0])
            if abs(new - k_c) <= 1e-9 * new:
                break
            k_c = new
        else:
            raise ConvergenceError(f"the curve near {s[0]:.0f} m did not settle on a radius in 50 iterations")
        k_c = new
        top = min(k_c, float(k.max()))
        ramps = [spiral_length(abs(_crossing(s, k, 0.9 * top, first) - _crossing(s, k, 0.1 * top, first)), window_m)
                 for first in (True, False)]
        l_in, l_out = ramps
        start, end = s_a + l_in / 2, s_b - l_out / 2
        if end - start < 1.0:  # spirals meeting at a point: keep a 1 m body at the peak
            mid = (start + end) / 2
            l_in, l_out = max(0.0, l_in - (start - mid + 0.5) * 2), max(0.0, l_out - (mid + 0.5 - end) * 2)
            start, end = mid - 0.5, mid + 0.5
        curves.append(FittedCurve(start, end, 1.0 / k_c, l_in, l_out, sgn > 0))
    return _separate(curves, float(s_grid[-1]))


def spiral_length(rise_m: float, window_m: float) -> float:
    """Length [m] of a linear spiral whose curvature, smoothed by a window ``window_m`` [m], rises from 10 % to
    90 % of the body's over ``rise_m`` [m].

    A ramp of length :math:`L` convolved with a box of length :math:`w` rises 10-90 % over
    :math:`d = L + w - 2\\sqrt{0.2 w L}` while :math:`L/5 \\le w \\le 5 L`, over :math:`0.8 \\max(L, w)`
    otherwise; inverted for :math:`L \\ge w/5` (shorter spirals are not resolved and give 0).
    """
    if rise_m <= 0.8 * window_m:
        return 0.0
    length = (math.sqrt(0.2 * window_m) + math.sqrt(rise_m - 0.8 * window_m)) ** 2
    return rise_m / 0.8 if length > 5 * window_m else length


def _separate(curves: list[FittedCurve], length_m: float) -> list[FittedCurve]:
    """Shorten spirals so that no curve's extent overlaps the next or leaves the route."""
    out: list[FittedCurve] = []
    for c in curves:
        s_in = min(c.spiral_in_m, c.start_m)
        s_out = min(c.spiral_out_m, max(0.0, length_m - c.end_m))
        if out:
            prev = out[-1]
            gap = c.start_m - prev.end_m
            if prev.spiral_out_m + s_in > gap:
                share = max(0.0, gap) / 2
                out[-1] = FittedCurve(prev.start_m, prev.end_m, prev.radius_m, prev.spiral_in_m,
                                      min(prev.spiral_out_m, share), prev.right)
                s_in = min(s_in, max(0.0, gap) - out[-1].spiral_out_m)
        if c.end_m <= c.start_m or (out and c.start_m < out[-1].end_m):
            continue
        out.append(FittedCurve(c.start_m, min(c.end_m, length_m), c.radius_m, s_in, s_out, c.right))
    return out


def _endpoint(spec: str, rail: OsmRail, graph_nodes: set[int], file: str, which: str) -> tuple[int, str]:
    """A graph node for ``--from``/``--to``: ``node:ID``, ``lat,lon`` or a station name."""
    text = spec.strip()
    if text.lower().startswith("node:"):
        try:
            nid = int(text[5:])
        except ValueError:
            raise InputError(f"{spec!r} is not node:ID", field=which, file=file) from None
        if rail.aliases.get(nid, nid) not in graph_nodes:
            raise InputError(f"node {nid} is not on a railway=rail way of the file", field=which, file=file)
        return rail.aliases.get(nid, nid), f"node {nid}"
    parts = text.split(",")
    coordinates = None
    if len(parts) == 2:
        try:
            coordinates = float(parts[0]), float(parts[1])
        except ValueError:
            pass  # not numbers: a station name with a comma
    if coordinates is not None:
        lat, lon = coordinates
        if not (-90.0 <= lat <= 90.0 and -180.0 <= lon <= 180.0):  # NaN fails too
            raise InputError(f"{spec!r} is not a position: 'lat,lon' needs a finite latitude in [-90, 90] and "
                             "longitude in [-180, 180] degrees", field=which, file=file)
        return _nearest(lon, lat, rail, graph_nodes), f"{lat:.6f},{lon:.6f}"
    matches = [v for v in rail.stations.values() if v[0].casefold() == text.casefold()]
    if not matches:
        names = sorted({v[0] for v in rail.stations.values()})
        raise InputError(f"no station named {spec!r} (stations in the file: {names or 'none'}); give 'lat,lon' "
                         "or 'node:ID' instead", field=which, file=file)
    name, lon, lat = matches[0]
    return _nearest(lon, lat, rail, graph_nodes), name


def _nearest(lon: float, lat: float, rail: OsmRail, graph_nodes: set[int]) -> int:
    ids = np.array(sorted(graph_nodes))
    pts = np.array([rail.nodes[n] for n in ids])
    dist, _ = _distance_heading(np.full(len(ids), lon), np.full(len(ids), lat), pts[:, 0], pts[:, 1])
    return int(ids[int(np.argmin(dist))])


def find_route(rail: OsmRail, start: int, end: int, file: str = "") -> tuple[list[int], list[int]]:
    """Shortest path of nodes from ``start`` to ``end`` that never deflects more than the allowed angle.

    Dijkstra over directed segments (a state is the segment last travelled), so a switch may be passed but
    not used to reverse. Returns the nodes and, per segment, the index of the way it lies on.
    """
    adj: dict[int, list[tuple[int, int]]] = defaultdict(list)
    for w, (_, _, refs) in enumerate(rail.ways):
        for a, b in zip(refs, refs[1:], strict=False):
            if a != b:
                adj[a].append((b, w))
                adj[b].append((a, w))
    if start == end:
        raise InputError("the route's start and end are the same point", file=file)

    def seg(a: int, b: int) -> tuple[float, float]:
        (x1, y1), (x2, y2) = rail.nodes[a], rail.nodes[b]
        d, h = _distance_heading(np.array([x1]), np.array([y1]), np.array([x2]), np.array([y2]))
        return float(d[0]), float(h[0])

    limit = math.radians(MAX_DEFLECTION_DEG)
    best: dict[tuple[int, int], float] = {}
    back: dict[tuple[int, int], tuple[int, int] | None] = {}
    ways_of: dict[tuple[int, int], int] = {}
    heap: list[tuple[float, int, int]] = []
    for b, w in adj[start]:
        d, _ = seg(start, b)
        state = (start, b)
        if d < best.get(state, math.inf):
            best[state], back[state], ways_of[state] = d, None, w
            heapq.heappush(heap, (d, start, b))
    goal = None
    while heap:
        cost, a, b = heapq.heappop(heap)
        if cost > best.get((a, b), math.inf):
            continue
        if b == end:
            goal = (a, b)
            break
        _, h_in = seg(a, b)
        for c, w in adj[b]:
            if c == a:
                continue
            d, h_out = seg(b, c)
            turn = abs((h_out - h_in + math.pi) % (2 * math.pi) - math.pi)
            if turn > limit or cost + d >= best.get((b, c), math.inf):
                continue
            best[(b, c)], back[(b, c)], ways_of[(b, c)] = cost + d, (a, b), w
            heapq.heappush(heap, (cost + d, b, c))
    if goal is None:
        raise InputError("no rail route connects the two points without reversing", file=file)
    states = []
    state: tuple[int, int] | None = goal
    while state is not None:
        states.append(state)
        state = back[state]
    states.reverse()
    return [states[0][0]] + [b for _, b in states], [ways_of[s] for s in states]


_SPEED_UNITS = {"mph": "mph", "km/h": "km/h", "kmh": "km/h", "kph": "km/h", "knots": "knot"}
NO_FIXED_LIMIT = ("none", "signals")
"""``maxspeed`` values that set no fixed limit (no limit; set by the signals): the line speed applies."""


def parse_maxspeed(tag: str) -> float | None:
    """A ``maxspeed`` tag [m/s]: km/h by default, ``mph``, ``km/h`` (``kmh``, ``kph``) and ``knots`` suffixes.

    ``none`` and ``signals`` (see :data:`NO_FIXED_LIMIT`) give None. A list (``100;80``: several values for
    different conditions) gives its lowest value, the one that always holds.

    Raises
    ------
    ValueError
        A value that is not a positive speed (e.g. a zone such as ``DE:urban``).
    """
    speeds = []
    for item in tag.split(";"):
        text = item.strip().lower()
        if text in NO_FIXED_LIMIT:
            continue
        unit = "km/h"
        for suffix, name in _SPEED_UNITS.items():
            if text.endswith(suffix):
                text, unit = text[: -len(suffix)].strip(), name
                break
        value = float(text)  # ValueError for anything but a number
        if not math.isfinite(value) or value <= 0:
            raise ValueError(f"not a positive speed: {item!r}")
        speeds.append(parse_quantity(f"{value!r} {unit}", "speed"))
    return min(speeds) if speeds else None


def _speeds(tags: list[dict[str, str]], notes: list[str]) -> list[float | None]:
    """Per route segment, its way's ``maxspeed`` [m/s] (None: no fixed limit), with notes on what was read."""
    out, unknown, loose, lists = [], set(), set(), set()
    for t in tags:
        tag = t.get("maxspeed", "")
        try:
            value = parse_maxspeed(tag) if tag else None
        except ValueError:
            unknown.add(tag)
            value = None
        if tag.strip().lower() in NO_FIXED_LIMIT:
            loose.add(tag)
        elif ";" in tag and value is not None:
            lists.add(tag)
        out.append(value)
    _note(notes, lists, "maxspeed lists {} taken at their lowest value")
    _note(notes, loose, "maxspeed {} sets no fixed limit: the line speed applies there")
    _note(notes, unknown, "maxspeed values not understood and ignored (line speed applies): {}")
    return out


NOT_FINITE_TAG = "<a value that is not a finite number>"
"""How a note shows a tag value such as ``nan`` or ``inf``: never as the raw text, which reads as a number."""
_NON_FINITE_WORD = re.compile(r"(?<![\w.])[-+]?(?:nan|inf|infinity)(?!\w)", re.IGNORECASE)


def _shown(value: Any) -> str:
    """A tag value as a note quotes it: its text, or :data:`NOT_FINITE_TAG` when it spells NaN or infinity."""
    text = str(value)
    return NOT_FINITE_TAG if _NON_FINITE_WORD.search(text) else repr(value)


def _note(notes: list[str], values: set[Any], message: str) -> None:
    """Add ``message`` with ``{}`` replaced by the sorted ``values`` to ``notes``, if there are any values (a value
    spelling NaN or infinity shown as :data:`NOT_FINITE_TAG`)."""
    if values:
        notes.append(message.format("[" + ", ".join(dict.fromkeys(_shown(v) for v in sorted(values))) + "]"))


def _gauge(route_ways: list[tuple[int, dict[str, str]]], file: str, notes: list[str]) -> float | None:
    """The one gauge [mm] every way of the route carries (dual-gauge ways carry several, ``1435;1668``).

    Raises
    ------
    InputError
        Two ways of the route have no gauge in common.
    """
    common: set[float] | None = None
    first: tuple[int, list[float]] | None = None
    untagged, unknown = 0, set()
    for wid, tags in route_ways:
        tag = tags.get("gauge")
        if not tag:
            untagged += 1
            continue
        try:
            values = [float(g) for g in tag.split(";")]
        except ValueError:
            values = []
        if not values or not all(math.isfinite(g) and g > 0 for g in values):
            unknown.add(tag)
            continue
        if first is None:
            first, common = (wid, values), set(values)
        elif not common & set(values):
            raise InputError(f"the route mixes gauges: way {first[0]} has {tag_text(first[1])} mm, way {wid} has "
                             f"{tag_text(values)} mm; an ipeep corridor has one gauge, so choose endpoints on "
                             "track of one gauge", field=f"way {wid}.gauge", file=file)
        else:
            common &= set(values)
    if untagged and first is not None:
        notes.append(f"{untagged} way(s) of the route have no gauge tag (taken as the others' gauge)")
    _note(notes, unknown, "gauge values not understood and ignored: {}")
    if first is None:
        return None
    gauge = next(g for g in first[1] if g in common)
    if len(common) > 1:
        notes.append(f"dual-gauge track throughout ({tag_text(sorted(common))} mm): {gauge:g} mm used")
    return gauge


def tag_text(values: list[float]) -> str:
    """Numbers as an OSM list (``1435;1668``)."""
    return ";".join(f"{v:g}" for v in values)


def _supply(tags: list[dict[str, str]], notes: list[str]) -> list[tuple[float, float] | None]:
    """Per route segment, the (voltage [V], frequency [Hz]) of its way's electrification, None if not electrified.

    ``electrified`` other than ``no`` with a ``voltage`` makes a way electrified; the first of a list of
    voltages (``25000;1500``: a dual-system line) and the matching frequency are used; no ``frequency`` is
    direct current (0 Hz).
    """
    out, no_voltage, dc_assumed, dual = [], set(), set(), set()
    for t in tags:
        if t.get("electrified", "no") == "no":
            out.append(None)
            continue
        volts, hz = _first_number(t.get("voltage")), _first_number(t.get("frequency"))
        if volts is None or volts <= 0:
            no_voltage.add(t.get("voltage", "none"))
            out.append(None)
            continue
        if ";" in t.get("voltage", ""):
            dual.add(t["voltage"])
        if hz is None:
            dc_assumed.add(volts)
        out.append((volts, hz if hz is not None and hz >= 0 else 0.0))
    _note(notes, no_voltage, "electrified ways without a usable voltage (voltage tags {}) imported as not electrified")
    _note(notes, dual, "dual-system voltages {}: the first system used")
    _note(notes, dc_assumed, "no frequency tag with voltage {} V: direct current (0 Hz) assumed")
    return out


def _elevation(nodes: list[int], s_nodes: np.ndarray, rail: OsmRail, notes: list[str]) -> list[dict[str, str]]:
    """Elevation points from the ``ele`` tags [m unless a unit is given] of the route's nodes."""
    points: list[tuple[float, float]] = []
    bad = set()
    for n, s in zip(nodes, s_nodes, strict=True):
        tag = rail.elevations.get(n)
        if tag is None:
            continue
        try:
            height = float(tag)
        except ValueError:
            try:
                height = parse_quantity(tag, "length")
            except InputError:
                height = math.nan
        if not math.isfinite(height):
            bad.add(tag)
            continue
        if not points or s > points[-1][0]:
            points.append((float(s), height))
    _note(notes, bad, "ele values not understood and ignored: {}")
    if len(points) < 2:
        notes.append(f"{len(points)} ele tag(s) on the route's nodes: too few for a profile, level track assumed")
        return []
    pos, h = np.array(points).T
    steepest = float(np.max(np.abs(np.diff(h) / np.diff(pos))))
    notes.append(f"elevation from {len(points)} ele tags on the route's nodes, linear between them and level "
                 f"beyond the first and last (steepest grade between tags {steepest * 1000:.1f} permille)")
    return [{"position": q(p, "m"), "elevation": q(e, "m")} for p, e in points]


def _sections(values: list[Any], s_nodes: np.ndarray) -> list[tuple[float, float, Any]]:
    out: list[tuple[float, float, Any]] = []
    for i, v in enumerate(values):
        a, b = float(s_nodes[i]), float(s_nodes[i + 1])
        if out and out[-1][2] == v:
            out[-1] = (out[-1][0], b, v)
        else:
            out.append((a, b, v))
    return out


def import_route(path: str | Path, start: str, end: str, *, window_m: float = DEFAULT_WINDOW_M,
                 max_radius_m: float = MAX_RADIUS_M, max_speed: str = DEFAULT_MAX_SPEED,
                 clipped: bool = False) -> Imported:
    """A corridor along the rail ways of an OSM file from ``start`` to ``end`` (see the module for the method).

    Per way: ``maxspeed`` (:func:`parse_maxspeed`) gives the speed limits, ``electrified``/``voltage``/
    ``frequency`` the electrification sections, ``gauge`` the corridor's gauge (one for the whole route);
    ``ele`` tags on the route's nodes give elevation points (level track without them).

    Parameters
    ----------
    path : str or Path
        ``.osm`` (XML) or ``.osm.pbf`` file.
    start, end : str
        Station name (``railway=station|halt|stop`` with ``name``), ``"lat,lon"`` [deg] or ``"node:ID"``.
    window_m : float
        Curvature smoothing window [m].
    max_radius_m : float
        Curves flatter than this radius [m] are treated as tangent.
    max_speed : str
        Line speed where no way on the route has a fixed ``maxspeed``.
    clipped : bool
        Accept an extract whose ways refer to nodes outside it (see :func:`read_osm`).

    Raises
    ------
    InputError
        Unreadable or malformed file, dangling node references, unknown endpoint, no route between the
        points, a route mixing gauges.
    """
    file = str(path)
    window_m = check_window(window_m)
    rail = read_osm(path, clipped=clipped)
    graph_nodes = {n for _, _, refs in rail.ways for n in refs}
    a, a_name = _endpoint(start, rail, graph_nodes, file, "--from")
    b, b_name = _endpoint(end, rail, graph_nodes, file, "--to")
    nodes, ways = find_route(rail, a, b, file)
    lon = np.array([rail.nodes[n][0] for n in nodes])
    lat = np.array([rail.nodes[n][1] for n in nodes])
    s_nodes, s_grid, kappa, theta = curvature_profile(lon, lat, window_m)
    length = float(s_nodes[-1])
    curves = fit_curves(s_grid, kappa, theta, window_m, max_radius_m)
    tags = [rail.ways[w][1] for w in ways]
    notes = [f"route {a_name} -> {b_name}: {len(nodes)} nodes on {len(set(ways))} railway=rail way(s)",
             f"curves from the geometry: heading smoothed over {window_m:g} m, radii above {max_radius_m:g} m "
             "treated as tangent; spiral lengths resolved to about the window",
             "no superelevation in OSM: curves imported with 0 in cant"]
    if rail.dangling:
        notes.append(f"clipped extract: ways cut at {len(rail.dangling)} node reference(s) outside the file")
    speeds = _speeds(tags, notes)
    known = [v for v in speeds if v is not None]
    doc: dict[str, Any] = {
        "kind": "corridor",
        "name": f"{a_name} - {b_name}",
        "description": f"OpenStreetMap railway route from {a_name} to {b_name}",
        "length": q(length, "m"),
        "max_speed": q(max(known), "m/s") if known else max_speed,
        "stations": [{"name": a_name, "position": "0.0 m"}, {"name": b_name, "position": q(length, "m")}],
        "speed_limits": [{"start": q(s0, "m"), "end": q(s1, "m"), "speed": q(v, "m/s"), "reason": "OSM maxspeed"}
                         for s0, s1, v in _sections(speeds, s_nodes) if v is not None],
        "curves": [{"start": q(c.start_m, "m"), "end": q(c.end_m, "m"), "radius": q(c.radius_m, "m"),
                    "direction": "right" if c.right else "left", "spiral_in": q(c.spiral_in_m, "m"),
                    "spiral_out": q(c.spiral_out_m, "m")} for c in curves],
        "elevation": _elevation(nodes, s_nodes, rail, notes),
    }
    if not known:
        notes.append(f"no fixed maxspeed on the route: line speed {max_speed} assumed")
    elif len(known) < len(speeds):
        notes.append("parts of the route have no fixed maxspeed: the line speed (the highest limit) applies there")
    route_ways = [rail.ways[w][:2] for i, w in enumerate(ways) if i == 0 or ways[i - 1] != w]
    gauge = _gauge(route_ways, file, notes)
    if gauge is not None:
        doc["gauge"] = q(gauge, "mm")
    else:
        notes.append("no gauge tags on the route: ipeep's default gauge (56.5 in) kept")
    doc["electrification"] = [{"start": q(s0, "m"), "end": q(s1, "m"), "voltage": q(v[0], "V"),
                               "frequency": q(v[1], "Hz")}
                              for s0, s1, v in _sections(_supply(tags, notes), s_nodes) if v]
    return finish(doc, file=file, fmt="osm", license=LICENSE, notes=notes, window_m=f"{window_m:g}",
                  route_nodes=" ".join(str(n) for n in (nodes[0], nodes[-1])))


def _first_number(tag: str | None) -> float | None:
    """The first number of a tag such as ``voltage=15000;750`` (None if absent or not a number)."""
    if not tag:
        return None
    try:
        value = float(tag.split(";")[0].strip())
    except ValueError:
        return None
    return value if math.isfinite(value) else None
