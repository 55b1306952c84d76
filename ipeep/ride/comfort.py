"""Responses and comfort indices (sec. 2.7, appendix D): PSDs, third-octave rms, Wz, ISO 2631, EN 12299.

The flow of figure D-4: track PSDs -> temporal input PSDs at the speed -> transfer functions of the vertical
and lateral models (chordal transfer and rear-truck phase) -> acceleration PSDs at the carbody points by
mean-square addition over the inputs (no cross spectra, as in the report) -> third-octave band rms ->
comfort indices.

Two forms of Sperling's index are computed:

``report``  :math:`W_z = 7.89\\,[\\sum_i (B_i A_i)^2]^{0.15}`, A_i third-octave rms in g (sec. 2.7);
``sperling`` Sperling's per-component sum :math:`W_z = [\\sum_i W_{z,i}^{10}]^{1/10}`,
:math:`W_{z,i} = 0.896\\,(b_i^3 F(f_i)/f_i)^{1/10}`, b_i the peak band acceleration in cm/s^2
(:math:`b_i = 100 g_0 \\sqrt 2 A_i`).

They agree for a single band up to the constants (0.9 vs 0.896, 0.4 %): the report sums the squares of the
weighted components (an energy sum) and raises it to 0.15, Sperling sums the cubes and raises to 0.1, so
for a broad spectrum of N equal bands the report's form grows as N^0.15 and Sperling's as N^0.1 -- the
report's Wz is the larger for spectra.

References
----------
.. [1] Report sec. 2.7 and appendix D.
.. [2] ISO 2631-1:1997 sec. 6 and 8 (weighted rms, comfort); EN 12299:2009 sec. 6 (mean comfort N_MV,
   standard method: :math:`N_{MV} = 6\\sqrt{(a^{W_d}_{XP95})^2 + (a^{W_d}_{YP95})^2 + (a^{W_b}_{ZP95})^2}`).
.. [3] J. S. Bendat and A. G. Piersol, *Random Data*, 4th ed., Wiley (2010), sec. 8.2 (variance of a
   mean-square estimate, :math:`\\varepsilon^2 = 1/(B_e T)`).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ipeep.errors import InputError
from ipeep.ride.bands import BandReader, Bands, third_octave_bands, trapezoid_weights
from ipeep.ride.lateral import DOFS as LATERAL_DOFS
from ipeep.ride.lateral import lateral_displacement_row, lateral_system
from ipeep.ride.params import RideParams, corridor_track_values, ride_params_from_model
from ipeep.ride.system import LinearSystem, truck_input_factors
from ipeep.ride.track import TrackSpectrum, get_spectrum
from ipeep.ride.vertical import vertical_displacement_row, vertical_system
from ipeep.ride.weighting import (
    ISO1974_RC_TIME,
    SPERLING_CLASSIC_CONSTANT,
    WZ_REPORT_CONSTANT,
    frequency_weighting,
    iso1974_weighting,
    janeway_limit_g,
    sperling_factor,
    sperling_weighting,
)
from ipeep.units import G0_M_PER_S2

POSITIONS = ("front", "midcar", "rear", "seat")
DEFAULT_TRACK = "nec-1975"
"""Spectrum used when neither a track nor a corridor is given (the report's NEC set, figure D-3)."""
DEFAULT_FREQUENCIES_HZ = np.geomspace(0.4, 100.0, 2000)
"""Default analysis grid: 2,000 log-spaced frequencies covering the 0.5-80 Hz third-octave bands."""
ISO1974_RANGE_HZ = (1.0, 80.0)
JANEWAY_RANGE_HZ = {"vertical": (1.0, 50.0), "lateral": (1.0, 80.0)}
EN12299_WINDOW_S = 5.0
"""EN 12299 evaluates the 95th percentile of 5-s rms values."""
Z95 = 1.6448536269514722
"""Standard normal 95th percentile."""
ISO_WEIGHTINGS = ("Wk", "Wd", "Wb", "Wf")
"""The ISO 2631-1 / EN 12299 weightings a ride result uses (Wk, Wf vertical; Wd lateral; Wb in N_MV)."""


# ---------------------------------------------------------------------------------------------- indices
def _scalar(value):
    """A 0-d result as a Python scalar; arrays (one value per row of a batched input) as they are."""
    return value.item() if isinstance(value, np.ndarray) and value.ndim == 0 else value


@dataclass(frozen=True)
class _BandWeights:
    """The weightings of the indices at a set of band centres in one direction (read-only arrays)."""

    centre_hz: np.ndarray
    sperling: np.ndarray
    factor: np.ndarray
    iso1974_bands: np.ndarray
    iso1974: np.ndarray
    janeway_bands: np.ndarray
    janeway_g: np.ndarray


@functools.lru_cache(maxsize=16)
def _band_weights_of(key: bytes, direction: str) -> _BandWeights:
    f = np.frombuffer(key)
    sperling = sperling_weighting(f, direction)  # an unknown direction is an InputError here
    iso = (f >= ISO1974_RANGE_HZ[0] * 0.99) & (f <= ISO1974_RANGE_HZ[1] * 1.01)
    lo, hi = JANEWAY_RANGE_HZ[direction]
    janeway = (f >= lo * 0.99) & (f <= hi * 1.01)
    out = _BandWeights(f, sperling, sperling_factor(f, direction), iso, iso1974_weighting(f[iso], direction),
                       janeway, janeway_limit_g(f[janeway], direction))
    for a in out.__dict__.values():
        a.flags.writeable = False
    return out


def _band_weights(centre_hz: np.ndarray, direction: str) -> _BandWeights:
    """Sperling's B and F, the ISO 2631 (1974) weighting and Janeway's limit at the band centres [Hz], with the
    bands each index reads, computed once per set of centres and direction (the last few are kept)."""
    return _band_weights_of(np.ascontiguousarray(centre_hz, dtype=float).tobytes(), direction)


def wz_report(band_rms_g: np.ndarray, centre_hz: np.ndarray, direction: str) -> float | np.ndarray:
    """The report's Wz from third-octave rms accelerations.

    .. math:: W_z = 7.89\\,\\left[\\sum_i (B_i A_i)^2\\right]^{0.15}, \\quad B_i = (F(f_i)/f_i)^{1/3}

    Parameters
    ----------
    band_rms_g : numpy.ndarray
        Third-octave band rms accelerations A_i [g], shape (..., n_bands): the bands on the last axis, one Wz
        per leading index (a float for a 1-D input).
    centre_hz : numpy.ndarray
        Band centre frequencies [Hz].
    direction : str
        ``'vertical'`` or ``'lateral'``.

    References
    ----------
    Report sec. 2.7; constant :data:`ipeep.ride.weighting.WZ_REPORT_CONSTANT`.
    """
    b = _band_weights(centre_hz, direction).sperling
    return _scalar(WZ_REPORT_CONSTANT * np.sum((b * np.asarray(band_rms_g)) ** 2, axis=-1) ** 0.15)


def wz_sperling(band_rms_g: np.ndarray, centre_hz: np.ndarray, direction: str) -> float | np.ndarray:
    """Sperling's classic Wz, the tenth-power sum of per-band indices (bands on the last axis).

    .. math:: W_z = \\left[\\sum_i \\left(0.896 (b_i^3 F(f_i)/f_i)^{0.1}\\right)^{10}\\right]^{0.1},
              \\quad b_i = 100\\,g_0\\sqrt{2}\\,A_i \\;[\\text{cm/s}^2]

    References
    ----------
    Sperling (1968), report ref. 4.
    """
    b_cm = 100.0 * G0_M_PER_S2 * math.sqrt(2.0) * np.asarray(band_rms_g)
    w = _band_weights(centre_hz, direction)
    total = np.sum(SPERLING_CLASSIC_CONSTANT**10 * b_cm**3 * w.factor / w.centre_hz, axis=-1)
    return _scalar(total**0.1)


def iso1974_weighted_g(band_rms_g: np.ndarray, centre_hz: np.ndarray, direction: str) -> float | np.ndarray:
    """ISO 2631 (1974) overall weighted acceleration :math:`A_{iso} = \\sqrt{\\sum_i (C_i A_i)^2}` [g rms],
    over the standard's 1-80 Hz bands (report sec. 2.7); bands on the last axis."""
    w = _band_weights(centre_hz, direction)
    return _scalar(np.sqrt(np.sum((w.iso1974 * np.asarray(band_rms_g)[..., w.iso1974_bands]) ** 2, axis=-1)))


def reduced_comfort_time_h(band_rms_g: np.ndarray, centre_hz: np.ndarray, direction: str) -> float | np.ndarray:
    """ISO 2631 (1974) reduced-comfort time, the smallest over the 1-80 Hz bands [h] (bands on the last axis).

    .. math:: T_{RC} = \\min_i D_t / (C_i A_i)^n

    with (D_t, n) = (0.01833, 1.32) vertical and (0.00946, 1.37) lateral; infinite for zero acceleration.

    References
    ----------
    Report sec. 2.7.
    """
    dt, n = ISO1974_RC_TIME[direction]
    w = _band_weights(centre_hz, direction)
    worst = np.max(w.iso1974 * np.asarray(band_rms_g)[..., w.iso1974_bands], axis=-1)
    return _scalar(np.where(worst > 0, dt / np.where(worst > 0, worst, 1.0) ** n, math.inf))


def _squared_weighting(frequency_hz: np.ndarray, weighting: str | np.ndarray) -> np.ndarray:
    if isinstance(weighting, str):
        return frequency_weighting(frequency_hz, weighting) ** 2
    return np.asarray(weighting, dtype=float) ** 2


def weighted_rms(frequency_hz: np.ndarray, psd: np.ndarray, weighting: str | np.ndarray) -> float | np.ndarray:
    """Frequency-weighted rms of a one-sided PSD: :math:`a_w = \\sqrt{\\int W(f)^2 S(f) df}` [unit].

    ``weighting`` is a name of :func:`ipeep.ride.weighting.frequency_weighting` or its magnitudes on the grid;
    ``psd`` may hold several spectra, frequencies on the last axis.

    References
    ----------
    ISO 2631-1:1997 eq. (1) in the frequency domain.
    """
    w2 = _squared_weighting(frequency_hz, weighting)
    return _scalar(np.sqrt((w2 * psd) @ trapezoid_weights(frequency_hz)))


def p95_of_short_rms(frequency_hz: np.ndarray, psd: np.ndarray, weighting: str | np.ndarray,
                     window_s: float = EN12299_WINDOW_S) -> float | np.ndarray:
    """95th percentile of the weighted rms over windows of ``window_s`` for a stationary Gaussian response.

    .. math::
        a_{P95} \\approx a_w \\left(1 + \\frac{z_{95}}{2\\sqrt{B_e T}}\\right), \\qquad
        B_e = \\frac{(\\int S_w df)^2}{\\int S_w^2 df}

    A T-second mean-square estimate of a Gaussian process has normalised standard deviation
    :math:`1/\\sqrt{B_e T}` (Bendat and Piersol sec. 8.2), so its square root varies by half that. This is the
    frequency-domain counterpart of EN 12299's 95th percentile of 5-s rms values (an approximation: the
    standard works on measured time histories). Several spectra: frequencies on the last axis.
    """
    sw = _squared_weighting(frequency_hz, weighting) * psd
    trapezoid = trapezoid_weights(frequency_hz)
    ms = sw @ trapezoid
    positive = ms > 0
    safe = np.where(positive, ms, 1.0)
    # B_e is a ratio of integrals of S_w and S_w^2: formed on S_w scaled to its peak, so that neither squares
    # underflow (or overflow) for a very small (or large) spectrum
    peak = np.max(np.abs(sw), axis=-1, keepdims=True)
    unit = sw / np.where(peak > 0, peak, 1.0)
    unit_ms = unit @ trapezoid
    be = unit_ms**2 / np.where(positive, (unit * unit) @ trapezoid, 1.0)
    return _scalar(np.where(positive, np.sqrt(safe) * (1.0 + Z95 / (2.0 * np.sqrt(be * window_s))), 0.0))


def mean_comfort_nmv(ay_p95_wd_m_per_s2: float | np.ndarray, az_p95_wb_m_per_s2: float | np.ndarray,
                     ax_p95_wd_m_per_s2: float | np.ndarray = 0.0) -> float | np.ndarray:
    """EN 12299 mean comfort index (standard method), :math:`N_{MV} = 6\\sqrt{a_X^2 + a_Y^2 + a_Z^2}`.

    The accelerations are 95th percentiles of 5-s weighted rms values [m/s^2] (Wd for x and y, Wb for z).
    The longitudinal term is zero unless given (the report's models have no longitudinal motion).

    References
    ----------
    EN 12299:2009, eq. (2); ratings: < 1 very comfortable, 1-2 comfortable, 2-4 medium, 4-5 uncomfortable.
    """
    return _scalar(6.0 * np.sqrt(np.asarray(ax_p95_wd_m_per_s2, dtype=float) ** 2 + np.asarray(ay_p95_wd_m_per_s2) ** 2
                                 + np.asarray(az_p95_wb_m_per_s2) ** 2))


def janeway_ok(band_rms_g: np.ndarray, centre_hz: np.ndarray, direction: str) -> bool | np.ndarray:
    """Whether every third-octave rms lies at or below Janeway's limit in its stated range (sec. 2.7); bands on
    the last axis.

    This check also stands in for the JNR "Category 1" (very good) limits of figure 2-3. What stands in and
    why:

    - The report plots the JNR Category 1 curves in figure 2-3 (not in the available text) and cites
      Matsudaira (1964, report ref. 7) for them; it says only that they "are based on the older limits
      established by Janeway" and gives the JNR longitudinal limit in words
      (:func:`ipeep.ride.weighting.jnr_longitudinal_limit_g`; the models have no longitudinal motion).
    - A search of public sources found no citable statement of the JNR category limits (the RTRI 1963 riding
      comfort standard is published only as a chart, read as peak or peak-to-peak amplitude), so they are
      not implemented as numbers.
    - What is checked is the Janeway comfort limit the report prints in sec. 2.7 (Janeway 1975, refs. 8, 9,
      14): 0.145/f g rms (1-5 Hz) and 0.0058 f g rms (5-50 Hz) vertical; 0.02, 0.02 (f/2)^1.5 and
      0.224 (f/10)^2 g rms lateral (1-2, 2-10, above 10 Hz). It is about three times the ISO reduced-comfort
      boundary (sec. 2.7), so passing it is necessary for, not proof of, a Category 1 ride.
    - Janeway's limits were set for single sinusoids (sec. 2.7): each third-octave band is compared on its
      own, the broad-band sum is not.
    """
    w = _band_weights(centre_hz, direction)
    return _scalar(np.all(np.asarray(band_rms_g)[..., w.janeway_bands] <= w.janeway_g, axis=-1))


# ---------------------------------------------------------------------------------------------- results
@dataclass(frozen=True)
class PositionResult:
    """Responses and indices at one carbody point (accelerations in g unless the name says otherwise).

    ``awf_vertical_m_per_s2`` is the ISO 2631-1 motion-sickness (Wf) weighted vertical acceleration over the
    analysis grid only (from 0.4 Hz by default): the 0.1-0.4 Hz range where Wf peaks comes from the route's
    vertical alignment and its curves, which the appendix D model does not represent, so it is a lower bound.
    """

    name: str
    x_m: float
    y_m: float
    psd_vertical_g2_per_hz: np.ndarray
    psd_lateral_g2_per_hz: np.ndarray
    band_rms_vertical_g: np.ndarray
    band_rms_lateral_g: np.ndarray
    rms_vertical_g: float
    rms_lateral_g: float
    wz_vertical_report: float
    wz_lateral_report: float
    wz_vertical_sperling: float
    wz_lateral_sperling: float
    iso1974_vertical_g: float
    iso1974_lateral_g: float
    t_rc_vertical_h: float
    t_rc_lateral_h: float
    awk_vertical_m_per_s2: float
    awd_lateral_m_per_s2: float
    awf_vertical_m_per_s2: float
    n_mv: float
    janeway_vertical_ok: bool
    janeway_lateral_ok: bool

    def wz(self, direction: str, form: str = "report") -> float:
        """Wz in ``direction`` in the chosen form (``'report'`` or ``'sperling'``)."""
        return getattr(self, f"wz_{direction}_{form}")

    @property
    def t_rc_h(self) -> float:
        """Reduced-comfort time, the smaller of vertical and lateral [h]."""
        return min(self.t_rc_vertical_h, self.t_rc_lateral_h)

    def to_dict(self, *, spectra: bool = True) -> dict:
        out = {k: v for k, v in self.__dict__.items() if not isinstance(v, np.ndarray)}
        out["t_rc_h"] = self.t_rc_h
        out["band_rms_vertical_g"] = self.band_rms_vertical_g.tolist()
        out["band_rms_lateral_g"] = self.band_rms_lateral_g.tolist()
        if spectra:
            out["psd_vertical_g2_per_hz"] = self.psd_vertical_g2_per_hz.tolist()
            out["psd_lateral_g2_per_hz"] = self.psd_lateral_g2_per_hz.tolist()
        return out


@dataclass(frozen=True)
class RideResult:
    """Ride quality of one vehicle at one speed on one track (sec. 2.7)."""

    vehicle: str
    speed_m_per_s: float
    track: str
    wz_form: str
    frequency_hz: np.ndarray
    bands: Bands
    positions: dict[str, PositionResult]

    def to_frame(self) -> Any:
        """Third-octave band rms accelerations of every position as a pandas DataFrame
        (:func:`ipeep.frames.ride_bands_frame`)."""
        from ipeep.frames import ride_bands_frame

        return ride_bands_frame(self)

    def worst_wz(self, direction: str) -> float:
        """The largest Wz over the positions, in the result's form."""
        return max(p.wz(direction, self.wz_form) for p in self.positions.values())

    def to_dict(self, *, spectra: bool = True) -> dict:
        out = {"vehicle": self.vehicle, "speed_m_per_s": self.speed_m_per_s, "track": self.track,
               "wz_form": self.wz_form, "band_centre_hz": self.bands.centre_hz.tolist(),
               "wz_vertical_worst": self.worst_wz("vertical"), "wz_lateral_worst": self.worst_wz("lateral"),
               "positions": {k: p.to_dict(spectra=spectra) for k, p in self.positions.items()}}
        if spectra:
            out["frequency_hz"] = self.frequency_hz.tolist()
        return out


# ---------------------------------------------------------------------------------------------- model
@dataclass(frozen=True)
class VehicleTransfer:
    """Receptances of the two models on a frequency grid (independent of speed and track)."""

    params: RideParams
    frequency_hz: np.ndarray
    vertical_system: LinearSystem
    lateral_system: LinearSystem
    vertical: np.ndarray
    lateral: np.ndarray
    weightings: dict[str, np.ndarray]
    """Magnitudes of the ISO weightings ``'Wk'``, ``'Wd'``, ``'Wb'``, ``'Wf'`` on the grid (speed independent)."""


@dataclass(frozen=True)
class _Grid:
    """What every evaluation on one frequency grid shares, whatever the vehicle and speed (read-only arrays):
    the trapezoid weights and the ISO weightings."""

    key: bytes
    trapezoid: np.ndarray
    weightings: dict[str, np.ndarray]

    @property
    def bands(self) -> tuple[Bands, BandReader]:
        """The third-octave bands the grid covers (:func:`_prepare`) and their reader (computed once)."""
        return _bands_of(self.key)


@functools.lru_cache(maxsize=8)
def _grid_of(key: bytes) -> _Grid:
    f = np.frombuffer(key)
    arrays = [trapezoid_weights(f), *(frequency_weighting(f, name) for name in ISO_WEIGHTINGS)]
    for a in arrays:
        a.flags.writeable = False
    return _Grid(key, arrays[0], dict(zip(ISO_WEIGHTINGS, arrays[1:], strict=True)))


@functools.lru_cache(maxsize=8)
def _bands_of(key: bytes) -> tuple[Bands, BandReader]:
    f = np.frombuffer(key)
    bands = third_octave_bands(max(0.5, f[0] * 10 ** (1 / 20)), min(80.0, f[-1] * 10 ** (-1 / 20)))
    return bands, BandReader(f, bands)


def _grid(frequency_hz: np.ndarray) -> _Grid:
    """What a grid's evaluations share (:class:`_Grid`), computed once per grid (the last few are kept)."""
    return _grid_of(np.ascontiguousarray(frequency_hz, dtype=float).tobytes())


class _Same:
    """A key that matches only the very object it holds (and keeps it alive while it is cached)."""

    __slots__ = ("value",)

    def __init__(self, value: Any):
        self.value = value

    def __hash__(self) -> int:
        return id(self.value)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _Same) and other.value is self.value


@functools.lru_cache(maxsize=8)
def _inputs_of(spectrum: _Same, grid_key: bytes, speeds: tuple[float, ...]) -> dict[str, np.ndarray]:
    f, v = np.frombuffer(grid_key), np.array(speeds)
    inputs = {c: spectrum.value.temporal_psd(c, f, v) for c in ("surface", "alignment", "cross_level")}
    for a in inputs.values():
        a.flags.writeable = False
    return inputs


def _track_inputs(spectrum: TrackSpectrum, grid: _Grid, speeds_m_per_s: np.ndarray) -> dict[str, np.ndarray]:
    """The temporal track PSDs (n_speed, n_freq) [m^2/Hz] of the three components at the speeds
    (:meth:`ipeep.ride.track.TrackSpectrum.temporal_psd`): they depend on the spectrum, grid and speeds only,
    so the vehicles of a train rated at the same speeds share them (the last few are kept, read-only; a spectrum
    is immutable, and is matched by identity)."""
    return _inputs_of(_Same(spectrum), grid.key, tuple(speeds_m_per_s.tolist()))


def vehicle_transfer(params: RideParams, frequency_hz: np.ndarray) -> VehicleTransfer:
    """Solve both 7-DOF models for all frequencies (one batched solve each).

    Parameters
    ----------
    params : RideParams
        The vehicle's ride parameters.
    frequency_hz : numpy.ndarray
        Analysis grid [Hz], shape (n_freq,).

    Returns
    -------
    VehicleTransfer
        The receptances :math:`X(\\omega) = A(\\omega)^{-1} F(\\omega)` of both models and the grid's ISO
        weightings (computed once per grid and shared, read-only).

    References
    ----------
    Report appendix D.2 (figures D-1, D-2).
    """
    vs, ls = vertical_system(params), lateral_system(params)
    return VehicleTransfer(params, frequency_hz, vs, ls, vs.receptance(frequency_hz), ls.receptance(frequency_hz),
                           dict(_grid(frequency_hz).weightings))


def acceleration_transfer(tr: VehicleTransfer, speed_m_per_s: float | np.ndarray, x_m: float, y_m: float,
                          height_m: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Carbody acceleration per unit track irregularity at (x, y, height), by track component.

    Returns ``{component: (vertical, lateral)}`` complex arrays [(m/s^2)/m] over the grid, shape (n_freq,), or
    (n_speed, n_freq) for an array of speeds. The lateral acceleration is the one a carbody-fixed
    accelerometer senses, :math:`\\ddot y + g_0\\phi_c`; the vertical one at a lateral offset y adds
    :math:`y\\ddot\\phi_c`.

    .. math:: H_a(f) = -\\omega^2 \\left[r^T X_f(f)\\, E(f) + r^T X_r(f)\\, E^*(f)\\right]

    The point's receptances :math:`r^T X` do not depend on the speed (:func:`point_receptances`); only the
    chordal transfer and rear-truck phase :math:`E, E^*` do (:func:`ipeep.ride.system.truck_input_factors`).

    References
    ----------
    Report appendix D.2 (chordal transfer, rear-truck phase shift).
    """
    p = tr.params
    e = np.moveaxis(truck_input_factors(tr.frequency_hz, speed_m_per_s, p.truck_centres_m, p.truck_wheelbase_m),
                    -1, 0)
    rec = point_receptances(tr, [(x_m, y_m, height_m)])
    surface = _combine(rec.vertical[:, 0], e)
    out = {"surface": (surface, np.zeros_like(surface))}
    for c in ("alignment", "cross_level"):
        out[c] = (rec.vertical_per_roll[0] * _combine(rec.roll[c], e), _combine(rec.lateral[c][:, 0], e))
    return out


@dataclass(frozen=True)
class PointReceptances:
    """Carbody accelerations at output points per unit track input at the front and rear truck, before the
    chordal transfer and rear-truck phase of a speed: arrays (2, ..., n_freq) over (front, rear), complex.

    ``vertical`` (2, n_point, n_freq) from surface; ``roll`` {alignment, cross_level: (2, n_freq)} the carbody
    roll angle (the same at every point); ``lateral`` {alignment, cross_level: (2, n_point, n_freq)} the sensed
    lateral acceleration :math:`\\ddot y + g_0 \\phi_c`; ``vertical_per_roll`` (n_point, n_freq) the
    vertical acceleration per unit roll at each point's offset, :math:`-\\omega^2 y`.
    """

    vertical: np.ndarray
    roll: dict[str, np.ndarray]
    lateral: dict[str, np.ndarray]
    vertical_per_roll: np.ndarray


CARBODY_DOFS = {"vertical": ("bounce", "pitch", "bending"), "lateral": ("lateral", "roll", "yaw")}
"""The DOFs a carbody point moves with (:func:`ipeep.ride.vertical.vertical_displacement_row`,
:func:`ipeep.ride.lateral.lateral_displacement_row`); the truck and suspended-mass DOFs only act through them."""


def point_receptances(tr: VehicleTransfer, points: Sequence[tuple[float, float, float]]) -> PointReceptances:
    """The speed-independent part of :func:`acceleration_transfer` at points (x, y, height) [m].

    .. math:: -\\omega^2 r_v^T X_v, \\qquad r_\\phi^T X_l, \\qquad -\\omega^2 r_y^T X_l + g_0 r_\\phi^T X_l

    with the rows :math:`r` of :func:`ipeep.ride.vertical.vertical_displacement_row` and
    :func:`ipeep.ride.lateral.lateral_displacement_row`; cross-level inputs per unit height difference
    (divided by the contact spacing 2b).

    References
    ----------
    Report appendix D.2.
    """
    return _points(tr.params, tr.frequency_hz, tr.vertical_system, tr.vertical_system.dof_names,
                   tr.vertical.transpose(1, 2, 0), LATERAL_DOFS, tr.lateral.transpose(1, 2, 0), points)


def _carbody_points(p: RideParams, f: np.ndarray, points: Sequence[tuple[float, float, float]]) -> PointReceptances:
    """:func:`point_receptances` of the vehicle ``p``, solving both models for the carbody DOFs only."""
    vs, ls = vertical_system(p), lateral_system(p)
    vertical = [d for d in vs.dof_names if d in CARBODY_DOFS["vertical"]]
    lateral = list(CARBODY_DOFS["lateral"])
    return _points(p, f, vs, vertical, vs.receptance(f, vertical).transpose(1, 2, 0), lateral,
                   ls.receptance(f, lateral).transpose(1, 2, 0), points)


def _points(p: RideParams, f: np.ndarray, vs: LinearSystem, vertical_dofs: Sequence[str], xv: np.ndarray,
            lateral_dofs: Sequence[str], xl: np.ndarray, points: Sequence[tuple[float, float, float]]
            ) -> PointReceptances:
    """:func:`point_receptances` from the receptances ``xv`` (n_dof, 2, n_freq) of the vertical DOFs
    ``vertical_dofs`` and ``xl`` (n_dof, 4, n_freq) of the lateral DOFs ``lateral_dofs``."""
    w2 = (2 * np.pi * f) ** 2
    minus_w2 = (-w2).astype(complex)  # -omega^2 as complex: the same products, without a cast per element
    names = list(vs.dof_names)
    rows_v = np.array([vertical_displacement_row(vs, x, p.carbody_length_m) for x, _, _ in points])
    rows_l = np.array([lateral_displacement_row(x, h, p) for x, _, h in points])
    vertical = _at_points(rows_v[:, [names.index(d) for d in vertical_dofs]], xv)
    lateral = _at_points(rows_l[:, [LATERAL_DOFS.index(d) for d in lateral_dofs]], xl)
    roll = xl[list(lateral_dofs).index("roll")]
    rolls, sensed = {}, {}
    for name, (inputs, scale) in {"alignment": (slice(0, None, 2), 1.0),
                                  "cross_level": (slice(1, None, 2), 2 * p.half_contact_spacing_m)}.items():
        # x / scale as x * (1/scale): numpy divides a complex by a real through its reciprocal, the same bits
        rolls[name] = roll[inputs] * (1.0 / scale)
        sensed[name] = (minus_w2 * lateral[inputs] + p.gravity_m_per_s2 * roll[inputs, None, :]) * (1.0 / scale)
    return PointReceptances(minus_w2 * vertical, rolls, sensed,
                            -w2[None, :] * np.array([pt[1] for pt in points])[:, None])


def _at_points(rows: np.ndarray, receptance: np.ndarray) -> np.ndarray:
    """The displacements :math:`r^T X` of points, (n_input, n_point, n_freq), from their rows (n_point, n_dof)
    and the receptances (n_dof, n_input, n_freq): one real matrix product over the real and imaginary parts."""
    n_dof, n_input, n_freq = receptance.shape
    parts = np.ascontiguousarray(receptance).view(float).reshape(n_dof, 2 * n_input * n_freq)
    return (rows @ parts).view(complex).reshape(rows.shape[0], n_input, n_freq).transpose(1, 0, 2)


def _combine(front_rear: np.ndarray, e: np.ndarray) -> np.ndarray:
    """:math:`H_f E + H_r E^*`: a receptance pair (2, ...) under the truck input factors ``e`` (2, ...)."""
    return front_rear[0] * e[0] + front_rear[1] * e[1]


def _abs2(z: np.ndarray, out: np.ndarray, scratch: np.ndarray) -> np.ndarray:
    """:math:`|z|^2 = \\Re(z)^2 + \\Im(z)^2` into the real array ``out`` (``scratch`` of the same shape is
    overwritten)."""
    np.multiply(z.real, z.real, out=out)
    out += np.multiply(z.imag, z.imag, out=scratch)
    return out


def _phased(front_rear: np.ndarray, phase: np.ndarray, out: np.ndarray) -> np.ndarray:
    """:math:`H_f + H_r e^{-j 2\\pi L_T/\\lambda}` of a receptance pair (2, ...) into ``out``."""
    np.multiply(front_rear[1], phase, out=out)
    out += front_rear[0]
    return out


def _response_psds(rec: PointReceptances, phase: np.ndarray, inputs: dict[str, np.ndarray], out: np.ndarray,
                   roll2: np.ndarray) -> None:
    """Vertical and lateral acceleration PSDs [(m/s^2)^2/Hz] at one speed: the mean-square sum over the track
    components (no cross spectra, report D.2).

    .. math:: S_a(f) = \\sum_c |H_{a,c}(f)|^2 P_{in,c}(f), \\qquad
              |H_{a,c}|^2 = |H_f E + H_r E^*|^2 = |H_f + H_r e^{-j 2\\pi L_T/\\lambda}|^2 E^2

    ``phase`` holds the rear-truck phase factor (n_freq,), ``inputs`` the temporal track PSDs times the
    squared chordal transfer :math:`E^2 P_{in,c}` (n_freq,) at the speed, and ``roll2`` the squared vertical
    acceleration per unit roll at the points (n_point, n_freq); the PSDs are written to ``out``
    (2, n_point, n_freq), vertical then lateral.
    """
    sv, sl = out
    h, small = np.empty(sv.shape, dtype=complex), np.empty(phase.shape, dtype=complex)
    scratch, second = np.empty(sv.shape), np.empty(sv.shape)
    roll, roll_scratch = np.empty(phase.shape), np.empty(phase.shape)
    _abs2(_phased(rec.vertical, phase, h), sv, scratch)
    sv *= inputs["surface"]
    for k, c in enumerate(("alignment", "cross_level")):
        _abs2(_phased(rec.roll[c], phase, small), roll, roll_scratch)
        roll *= inputs[c]
        sv += np.multiply(roll2, roll, out=scratch)
        target = sl if k == 0 else second
        _abs2(_phased(rec.lateral[c], phase, h), target, scratch)
        target *= inputs[c]
    sl += second


def _position_coordinates(p: RideParams, seat_x_m: float | None, seat_offset_m: float) -> dict[str, tuple]:
    """(x, y, height) of each output point [m]: the centreline points at the carbody centre of gravity (as the
    report computed them), the seat point off the centreline at :attr:`RideParams.seat_height`."""
    half = 0.5 * p.truck_centres_m
    seat_x = half if seat_x_m is None else seat_x_m
    if abs(seat_x) > 0.5 * p.carbody_length_m:
        raise InputError(f"seat position {seat_x:g} m lies outside the carbody", field="seat_x_m")
    hc = p.carbody_cg_height_m
    return {"front": (half, 0.0, hc), "midcar": (0.0, 0.0, hc), "rear": (-half, 0.0, hc),
            "seat": (seat_x, seat_offset_m, p.seat_height)}


def _evaluate(name: str, p: RideParams, f: np.ndarray, spectrum: TrackSpectrum, speeds_m_per_s: Sequence[float],
              positions: Sequence[str], seat_x_m: float | None, seat_offset_m: float, wz_form: str,
              bands: Bands) -> list[RideResult]:
    """Responses and indices at every speed and position, batched: arrays (speed, position, frequency)."""
    for speed in speeds_m_per_s:
        if not (isinstance(speed, int | float) and math.isfinite(speed) and speed > 0):
            raise InputError(f"speed must be positive and finite, got {speed!r} m/s", field="speed")
    v = np.array(speeds_m_per_s, dtype=float)
    grid = _grid(f)
    reader = grid.bands[1]
    coords = _position_coordinates(p, seat_x_m, seat_offset_m)
    rec = _carbody_points(p, f, [coords[pos] for pos in positions])
    # the truck input factors E = cos(pi b / lambda) and E* = E exp(-j 2 pi L_T / lambda): the squared chordal
    # transfer goes with the input PSDs, the rear-truck phase with the receptances
    wavenumber = f[None, :] / v[:, None]
    chord2 = np.cos(np.pi * p.truck_wheelbase_m * wavenumber) ** 2
    phase = np.exp(-2j * np.pi * p.truck_centres_m * wavenumber)
    inputs = {c: psd * chord2 for c, psd in _track_inputs(spectrum, grid, v).items()}
    # vertical and lateral stacked on a first axis of two: (direction, speed, position, frequency); the spectra
    # and band mean squares one speed at a time, so that the (position, frequency) arrays stay in cache
    g2 = G0_M_PER_S2**2
    responses, psds = np.empty((2, 2, v.size, len(positions), f.size))
    band_ms = np.empty((2, v.size, len(positions), bands.centre_hz.size))
    roll2 = rec.vertical_per_roll**2
    for i in range(v.size):
        _response_psds(rec, phase[i], {c: value[i] for c, value in inputs.items()}, responses[:, i], roll2)
        np.divide(responses[:, i], g2, out=psds[:, i])
        band_ms[:, i] = reader(psds[:, i])
    sv, sl = responses
    psd_v, psd_l = psds
    bv, bl = np.sqrt(band_ms)
    w, trapezoid = grid.weightings, grid.trapezoid
    rms_v, rms_l = np.sqrt(responses @ trapezoid / g2)
    per_speed = {
        "rms_vertical_g": rms_v, "rms_lateral_g": rms_l,
        "awk_vertical_m_per_s2": weighted_rms(f, sv, w["Wk"]), "awd_lateral_m_per_s2": weighted_rms(f, sl, w["Wd"]),
        "awf_vertical_m_per_s2": weighted_rms(f, sv, w["Wf"]),
        "n_mv": mean_comfort_nmv(p95_of_short_rms(f, sl, w["Wd"]), p95_of_short_rms(f, sv, w["Wb"])),
    }
    c = bands.centre_hz
    columns = {
        **per_speed,
        "wz_vertical_report": wz_report(bv, c, "vertical"), "wz_lateral_report": wz_report(bl, c, "lateral"),
        "wz_vertical_sperling": wz_sperling(bv, c, "vertical"), "wz_lateral_sperling": wz_sperling(bl, c, "lateral"),
        "iso1974_vertical_g": iso1974_weighted_g(bv, c, "vertical"),
        "iso1974_lateral_g": iso1974_weighted_g(bl, c, "lateral"),
        "t_rc_vertical_h": reduced_comfort_time_h(bv, c, "vertical"),
        "t_rc_lateral_h": reduced_comfort_time_h(bl, c, "lateral"),
        "janeway_vertical_ok": janeway_ok(bv, c, "vertical"), "janeway_lateral_ok": janeway_ok(bl, c, "lateral"),
    }
    values = {key: column.tolist() for key, column in columns.items()}
    out = []
    for i, speed in enumerate(v):
        results = {}
        for k, pos in enumerate(positions):
            x, y, _ = coords[pos]
            results[pos] = PositionResult(
                name=pos, x_m=x, y_m=y, psd_vertical_g2_per_hz=psd_v[i, k], psd_lateral_g2_per_hz=psd_l[i, k],
                band_rms_vertical_g=bv[i, k], band_rms_lateral_g=bl[i, k],
                **{key: column[i][k] for key, column in values.items()})
        out.append(RideResult(name, float(speed), spectrum.name, wz_form, f, bands, results))
    return out


def _prepare(vehicle, frequencies_hz, positions, wz_form, load_factor, corridor):
    if isinstance(vehicle, RideParams):
        params = vehicle.replace(**corridor_track_values(corridor)) if corridor is not None else vehicle
    else:
        params = ride_params_from_model(vehicle, load_factor=load_factor, corridor=corridor)
    name = getattr(vehicle, "name", "vehicle")
    f = DEFAULT_FREQUENCIES_HZ if frequencies_hz is None else np.asarray(frequencies_hz, dtype=float)
    if f.ndim != 1 or f.size < 2 or np.any(np.diff(f) <= 0) or f[0] <= 0 or not np.all(np.isfinite(f)):
        raise InputError("frequencies_hz must be a strictly increasing array of positive frequencies",
                         field="frequencies_hz")
    unknown = [p for p in positions if p not in POSITIONS]
    if unknown or not positions:
        raise InputError(f"unknown position(s) {unknown}; expected some of {', '.join(POSITIONS)}", field="positions")
    if wz_form not in ("report", "sperling"):
        raise InputError(f"wz_form must be 'report' or 'sperling', got {wz_form!r}", field="wz_form")
    return name, params, f, _grid(f).bands[0]


def _track(track, corridor) -> TrackSpectrum:
    if track is None:
        track = corridor.track_quality if corridor is not None else DEFAULT_TRACK
    return get_spectrum(track)


def ride_quality(vehicle, speed_m_per_s: float, track: str | TrackSpectrum | None = None, *,
                 frequencies_hz: np.ndarray | None = None, positions: Sequence[str] = POSITIONS,
                 seat_offset_m: float = 1.0, seat_x_m: float | None = None, wz_form: str = "report",
                 load_factor: float = 0.0, corridor=None) -> RideResult:
    """Ride quality of a vehicle at a speed on a track (sec. 2.7, appendix D).

    Parameters
    ----------
    vehicle : ipeep.model.Vehicle or RideParams
        A vehicle with a ``suspension`` block, or ride parameters.
    speed_m_per_s : float
        Speed [m/s], positive.
    track : str or TrackSpectrum, optional
        Spectrum name (``'nec-1975'``, ``'fra-class-1'`` ... ``'fra-class-6'``, ``'erri-low'``,
        ``'erri-high'``), a spectrum file, or a spectrum; default the corridor's ``track_quality``, else
        ``'nec-1975'``.
    frequencies_hz : numpy.ndarray, optional
        Analysis grid [Hz]; default 2,000 log-spaced values from 0.4 to 100 Hz.
    positions : sequence of str
        Any of ``'front'`` (carbody over the front truck), ``'midcar'``, ``'rear'``, ``'seat'``.
    seat_offset_m : float
        Lateral offset of the seat from the centreline [m] (the report's D.5 shortcoming: measurements were
        3-4 ft off the centreline).
    seat_x_m : float, optional
        Longitudinal seat position from the carbody centre [m]; default over the front truck.
    wz_form : str
        Which Wz form ``RideResult.worst_wz`` reports: ``'report'`` or ``'sperling'`` (both are computed).
    load_factor : float
        Passenger load factor when ``vehicle`` is a model vehicle.
    corridor : ipeep.model.Corridor, optional
        The corridor run over: its ``track_vertical_stiffness``, ``track_vertical_damping`` and
        ``rail_lateral_stiffness`` replace the ride model's track constants
        (:func:`ipeep.ride.params.corridor_track_values`) and its ``track_quality`` is the default spectrum.

    Returns
    -------
    RideResult

    References
    ----------
    Report sec. 2.7, appendix D (flow chart figure D-4).
    """
    name, params, f, bands = _prepare(vehicle, frequencies_hz, positions, wz_form, load_factor, corridor)
    return _evaluate(name, params, f, _track(track, corridor), [speed_m_per_s], positions, seat_x_m, seat_offset_m,
                     wz_form, bands)[0]


def ride_sweep(vehicle, speeds_m_per_s: Sequence[float], track: str | TrackSpectrum | None = None, *,
               frequencies_hz: np.ndarray | None = None, positions: Sequence[str] = POSITIONS,
               seat_offset_m: float = 1.0, seat_x_m: float | None = None, wz_form: str = "report",
               load_factor: float = 0.0, corridor=None) -> list[RideResult]:
    """:func:`ride_quality` at several speeds; the vehicle's transfer functions are solved once.

    At each speed V the track input is the temporal PSD :math:`P_{in}(f) = S(n = f/V)/V` and the response
    PSD at a point is :math:`\\sum_c |H_c(f, V)|^2 P_{in,c}(f)` over the three track components; only the
    speed-dependent phasing of the front- and rear-truck inputs (:func:`acceleration_transfer`) differs between
    speeds, and all speeds are evaluated together as arrays (speed, position, frequency).

    Parameters
    ----------
    vehicle : ipeep.model.Vehicle or RideParams
        A vehicle with a ``suspension`` block, or ride parameters.
    speeds_m_per_s : sequence of float
        Speeds [m/s], each positive; at least one.
    track : str or TrackSpectrum, optional
        Spectrum name (``'nec-1975'``, ``'fra-class-1'`` ... ``'fra-class-6'``, ``'erri-low'``,
        ``'erri-high'``), a spectrum file, or a spectrum; default the corridor's ``track_quality``, else
        ``'nec-1975'``.
    frequencies_hz : numpy.ndarray, optional
        Analysis grid [Hz]; default 2,000 log-spaced values from 0.4 to 100 Hz.
    positions : sequence of str
        Any of ``'front'`` (carbody over the front truck), ``'midcar'``, ``'rear'``, ``'seat'``.
    seat_offset_m : float
        Lateral offset of the seat from the centreline [m].
    seat_x_m : float, optional
        Longitudinal seat position from the carbody centre [m]; default over the front truck.
    wz_form : str
        Which Wz form ``RideResult.worst_wz`` reports: ``'report'`` or ``'sperling'`` (both are computed).
    load_factor : float
        Passenger load factor [-] (fraction of full load) when ``vehicle`` is a model vehicle.
    corridor : ipeep.model.Corridor, optional
        The corridor run over: supplies the track stiffness, damping and lateral rail stiffness of the ride
        model and the default spectrum (as for :func:`ride_quality`).

    Returns
    -------
    list of RideResult
        One result per speed, in the order given.

    Raises
    ------
    InputError
        No speeds, a non-positive speed, or a bad grid, position, Wz form or track.

    References
    ----------
    Report sec. 2.7 and appendix D (D.3 for the temporal track input, flow chart figure D-4).
    """
    if len(speeds_m_per_s) == 0:
        raise InputError("give at least one speed", field="speeds")
    name, params, f, bands = _prepare(vehicle, frequencies_hz, positions, wz_form, load_factor, corridor)
    return _evaluate(name, params, f, _track(track, corridor), speeds_m_per_s, positions, seat_x_m, seat_offset_m,
                     wz_form, bands)
