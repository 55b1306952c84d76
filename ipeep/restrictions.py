"""Speed restrictions exchanged between the models: curve speeds (appendix B) feed the TPC (appendix A); the
least of them along a route (the TPC's grid, the plots' limit lines)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from ipeep.errors import InputError
from ipeep.units import MILE_M


@dataclass(frozen=True)
class SpeedRestriction:
    """A speed limit over a stretch of route.

    Attributes
    ----------
    start_m, end_m : float
        Extent along the route [m], ``start_m < end_m``.
    speed_m_per_s : float
        Limit [m/s]; it applies to the whole train (head and tail).
    reason : str
        Where it comes from (``"civil"``, ``"curve 12: one-third rule"``, ``"signalling"``...).
    """

    start_m: float
    end_m: float
    speed_m_per_s: float
    reason: str = ""

    def to_dict(self) -> dict[str, float | str]:
        return asdict(self)


def milepost(position_m: float) -> str:
    """A position for an error message: ``"mile 41.27 (66412 m)"``."""
    return f"mile {position_m / MILE_M:.2f} ({position_m:.0f} m)"


def limits_table(restrictions: Sequence[SpeedRestriction]) -> np.ndarray:
    """The restrictions as the rows of a float array, shape (n, 3): start [m], end [m], speed [m/s]."""
    return np.array([(r.start_m, r.end_m, r.speed_m_per_s) for r in restrictions], dtype=float).reshape(-1, 3)


def least_limits(mids: np.ndarray, restrictions: Sequence[SpeedRestriction], length_m: float) -> np.ndarray:
    """The least restriction over each interval (by its midpoint ``mids``, increasing) [m/s], each restriction
    held ``length_m`` beyond its end (a train's tail)."""
    limits = limits_table(restrictions)
    limits[:, 1] += length_m
    first = np.searchsorted(mids, limits[:, 0], side="right")
    stop = np.searchsorted(mids, limits[:, 1], side="left")
    caps = np.full(mids.shape, np.inf)
    # fastest first, so that each interval ends with the least speed covering it (linear, not R x M)
    for k in np.argsort(-limits[:, 2], kind="stable"):
        caps[first[k]:stop[k]] = limits[k, 2]
    if np.any(~np.isfinite(caps)):
        where = mids[~np.isfinite(caps)][0]
        raise InputError(f"no speed limit covers {milepost(where)}; give the corridor's max_speed")
    return caps


def sorted_unique(values: np.ndarray) -> np.ndarray:
    """The distinct values, ascending, as ``np.unique`` gives them, without the masked-array module numpy 2.4's
    ``unique`` imports on first use (a tenth of a cold run)."""
    return np.array(sorted(set(values.tolist())), dtype=float)


def limit_profile(restrictions: Sequence[SpeedRestriction], start_m: float, end_m: float
                  ) -> tuple[np.ndarray, np.ndarray]:
    """The least restriction at each head position as a step line (for plots): positions [m], speeds [m/s]."""
    b = sorted_unique(np.clip([start_m, end_m, *[x for r in restrictions for x in (r.start_m, r.end_m)]],
                               start_m, end_m))
    caps = least_limits(0.5 * (b[1:] + b[:-1]), restrictions, 0.0)
    return np.repeat(b, 2)[1:-1], np.repeat(caps, 2)
