"""Third-octave bands and band mean squares of a power spectral density.

References
----------
.. [1] IEC 61260-1:2014, *Octave-band and fractional-octave-band filters* (base-10 band centres).
.. [2] Report sec. 2.7 ("individual third-octave rms acceleration values").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ipeep.errors import InputError


@dataclass(frozen=True)
class Bands:
    """Third-octave bands: exact base-10 centres, lower and upper edges [Hz], and nominal labels."""

    centre_hz: np.ndarray
    lower_hz: np.ndarray
    upper_hz: np.ndarray

    @property
    def nominal_hz(self) -> np.ndarray:
        """Nominal (rounded, three significant figures) band centres used on charts and in tables."""
        return np.array([float(f"{c:.3g}") for c in self.centre_hz])

    def to_dict(self) -> dict[str, list[float]]:
        return {"centre_hz": self.centre_hz.tolist(), "lower_hz": self.lower_hz.tolist(),
                "upper_hz": self.upper_hz.tolist()}


def third_octave_bands(f_min_hz: float = 0.5, f_max_hz: float = 80.0) -> Bands:
    """The third-octave bands whose centres lie in [f_min, f_max].

    .. math:: f_c = 10^{n/10}, \\qquad f_{lo,hi} = f_c \\, 10^{\\mp 1/20}

    Parameters
    ----------
    f_min_hz, f_max_hz : float
        Range of band centre frequencies [Hz]; a centre within 1 % of a limit is included.

    Returns
    -------
    Bands

    References
    ----------
    IEC 61260-1:2014 (base-10 system).
    """
    if not (f_min_hz > 0 and f_max_hz > f_min_hz and np.isfinite(f_max_hz)):
        raise InputError(f"third-octave band range must satisfy 0 < f_min < f_max, got {f_min_hz:g}, {f_max_hz:g}")
    n_lo = int(np.ceil(10 * np.log10(f_min_hz) - 0.05))
    n_hi = int(np.floor(10 * np.log10(f_max_hz) + 0.05))
    if n_hi - n_lo > 200:
        raise InputError("more than 200 third-octave bands requested")
    centre = 10.0 ** (np.arange(n_lo, n_hi + 1) / 10.0)
    return Bands(centre, centre * 10 ** (-1 / 20), centre * 10 ** (1 / 20))


def trapezoid_weights(frequency_hz: np.ndarray) -> np.ndarray:
    """Weights of the trapezoidal rule on a grid: :math:`\\int S\\,df \\approx \\sum_j w_j S_j`,
    :math:`w_j = (f_{j+1} - f_{j-1})/2` inside, half an interval at the ends.

    ``psd @ trapezoid_weights(f)`` integrates every spectrum of a stack in one matrix-vector product (the
    same sum as :func:`numpy.trapezoid`, in another order).
    """
    d = np.diff(np.asarray(frequency_hz, dtype=float))
    w = np.zeros(d.size + 1)
    w[:-1] += 0.5 * d
    w[1:] += 0.5 * d
    return w


def cumulative_integral(frequency_hz: np.ndarray, psd: np.ndarray) -> np.ndarray:
    """Running trapezoidal integral of ``psd`` over the last axis, zero at the first frequency."""
    return _running(np.asarray(psd, dtype=float), np.diff(np.asarray(frequency_hz, dtype=float)))


def _running(p: np.ndarray, width: np.ndarray) -> np.ndarray:
    """The running trapezoidal integral of ``p`` over intervals of widths ``width`` (last axis)."""
    out = np.zeros(p.shape)
    np.cumsum(0.5 * (p[..., 1:] + p[..., :-1]) * width, axis=-1, out=out[..., 1:])
    return out


def band_mean_squares(frequency_hz: np.ndarray, psd: np.ndarray, bands: Bands) -> np.ndarray:
    """Mean square in each band: the integral of a one-sided PSD between the band edges.

    .. math:: A_i^2 = \\int_{f_{lo,i}}^{f_{hi,i}} S(f)\\,df

    The integral is the trapezoidal rule on the given frequency grid, read at the band edges by linear
    interpolation of the running integral, so the band mean squares of adjacent bands add up exactly to the
    trapezoidal integral over their union (Parseval on the grid). Bands outside the grid get zero.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Increasing frequencies [Hz], shape (n,).
    psd : numpy.ndarray
        One-sided PSD [unit^2/Hz], shape (..., n).
    bands : Bands
        Band edges [Hz] (e.g. from :func:`third_octave_bands`); edges beyond the grid are clipped to it.

    Returns
    -------
    numpy.ndarray
        Band mean squares [unit^2], shape (..., n_bands).

    References
    ----------
    Report sec. 2.7 (third-octave rms acceleration values); IEC 61260-1:2014 (band edges).
    """
    return BandReader(frequency_hz, bands)(psd)


class BandReader:
    """:func:`band_mean_squares` on one grid and set of bands, with what does not depend on the PSD (the
    interval widths, the grid interval of each band edge and its interpolation weights) computed once.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Increasing frequencies [Hz], shape (n,).
    bands : Bands
        Band edges [Hz]; edges beyond the grid are clipped to it.
    """

    def __init__(self, frequency_hz: np.ndarray, bands: Bands):
        f = np.asarray(frequency_hz, dtype=float)
        if f.ndim != 1 or f.size < 2 or np.any(np.diff(f) <= 0):
            raise InputError("frequencies must be a strictly increasing 1-D array of at least two values")
        self.width_hz = np.diff(f)
        self.n_bands = bands.centre_hz.size
        # numpy.interp's formula at the edges x: left + slope (x - f_j) on the interval j, the right value at
        # its end
        x = np.clip(np.concatenate([bands.upper_hz, bands.lower_hz]), f[0], f[-1])
        self.j = np.clip(np.searchsorted(f, x, side="right") - 1, 0, f.size - 2)
        self.offset_hz = x - f[self.j]
        self.interval_hz = f[self.j + 1] - f[self.j]
        self.at_end = x == f[self.j + 1]

    def __call__(self, psd: np.ndarray) -> np.ndarray:
        """Band mean squares [unit^2], shape (..., n_bands), of PSDs [unit^2/Hz] shape (..., n)."""
        running = _running(np.asarray(psd, dtype=float), self.width_hz)
        left, right = running[..., self.j], running[..., self.j + 1]
        slope = (right - left) / self.interval_hz
        edges = np.where(self.at_end, right, slope * self.offset_hz + left)
        return edges[..., :self.n_bands] - edges[..., self.n_bands:]
