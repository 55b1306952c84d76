"""Track geometry spectra (appendix D.3): the report's bilinear form with rail-joint harmonics, FRA and ERRI sets.

Convention inside ipeep: **one-sided** PSDs over spatial frequency ``n`` in **cycles per metre**, in
**m^2/(cycle/m)**, so that the variance is :math:`\\sigma^2 = \\int_0^\\infty S(n)\\,dn`. Three components:

``surface``
    vertical profile of the track centreline (mean of the two rails) [m];
``alignment``
    lateral position of the track centreline [m];
``cross_level``
    height difference between the two rails [m] (divide by the contact-point spacing for the roll angle).

Conversions (each tested):

- radians: :math:`\\Omega = 2\\pi n`, :math:`S_n(n) = 2\\pi S_\\Omega(2\\pi n)`;
- feet: :math:`n_{ft} = 0.3048\\,n`, :math:`S_{m}(n) = S_{ft}(0.3048 n) \\cdot 0.3048` with lengths squared
  converted;
- two-sided spectra over :math:`-\\infty<n<\\infty` are half the one-sided ones.

The input to a vehicle at speed V is the temporal PSD :math:`P_{in}(f) = S(n = f/V)/V` (report sec. D.3).

References
----------
.. [1] Report appendix D.3 and figure D-3 (NEC 1974-75, DOT T-3 car; bilinear PSD plus 39-ft harmonics).
.. [2] A. Hamid et al., *Analytical descriptions of track geometry variations*, DOT/FRA/ORD-83/03.1 (1983);
   V. K. Garg and R. V. Dukkipati, *Dynamics of Railway Vehicle Systems*, Academic Press (1984), ch. 4.
.. [3] ERRI B176/DT 290 (1993), low and high disturbance spectra; e.g. W. Zhai, *Vehicle-Track Coupled
   Dynamics*, Springer (2020), sec. 3.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from ipeep.errors import InputError
from ipeep.model.base import Spec
from ipeep.ride.bands import trapezoid_weights
from ipeep.units import FOOT_M, INCH_M, Length, SmallLength

COMPONENTS = ("surface", "alignment", "cross_level")

RAIL_LENGTH_FT = 39.0
"""The standard US bolted rail length of the report (39 ft)."""

HARMONIC_RELATIVE_WIDTH = 0.02
"""Standard deviation of the Gaussian line shape of a rail-joint harmonic, as a fraction of its spatial
frequency: joints are not exactly 39 ft apart, so the lines have a finite width; the value is an estimate."""

HARMONIC_SPAN = 40.0
"""Half-width of the evaluated part of a harmonic peak, in line widths: exp(-40^2/2) is far below the smallest
double (exp underflows to zero below -745.1), so the peak is exactly zero outside it."""

ERRI_HALF_CONTACT_SPACING_M = 0.75
"""b of the ERRI cross-level formula (half the distance between the rail contact points) [m]."""


# ---------------------------------------------------------------------------------------------- conversions
def spatial_frequency_to_cycles_per_m(value: np.ndarray | float, unit: str) -> np.ndarray:
    """Convert a spatial frequency to cycles per metre.

    Parameters
    ----------
    value : array_like
        Spatial frequency in ``unit``.
    unit : str
        ``'cycle/m'``, ``'rad/m'``, ``'cycle/ft'`` or ``'rad/ft'``.
    """
    factors = {"cycle/m": 1.0, "rad/m": 1.0 / (2 * math.pi), "cycle/ft": 1.0 / FOOT_M,
               "rad/ft": 1.0 / (2 * math.pi * FOOT_M)}
    if unit not in factors:
        raise InputError(f"unknown spatial frequency unit {unit!r}; expected one of {', '.join(factors)}")
    return np.asarray(value, dtype=float) * factors[unit]


def psd_to_si(psd: np.ndarray | float, unit: str, *, two_sided: bool = False) -> np.ndarray:
    """Convert a spatial PSD value to one-sided m^2/(cycle/m).

    Parameters
    ----------
    psd : array_like
        PSD in ``unit``.
    unit : str
        ``'m^2/(cycle/m)'``, ``'m^2/(rad/m)'``, ``'cm^2/(rad/m)'``, ``'in^2/(cycle/ft)'`` or ``'in^2/(rad/ft)'``.
    two_sided : bool
        Whether ``psd`` is a two-sided spectrum (defined over negative and positive frequencies).

    Notes
    -----
    A PSD per unit of spatial frequency transforms with the Jacobian: per radian -> per cycle multiplies by
    2 pi; per (cycle/ft) -> per (cycle/m) multiplies by 1/(cycles per metre in one cycle per foot) = 0.3048.
    """
    length2 = {"m": 1.0, "cm": 1e-4, "in": INCH_M**2}
    per = {"cycle/m": 1.0, "rad/m": 2 * math.pi, "cycle/ft": FOOT_M, "rad/ft": 2 * math.pi * FOOT_M}
    try:
        num, den = unit.split("^2/(")
        factor = length2[num] * per[den.rstrip(")")]
    except (ValueError, KeyError):
        raise InputError(f"unknown PSD unit {unit!r}; write e.g. 'in^2/(cycle/ft)' or 'm^2/(rad/m)'") from None
    return np.asarray(psd, dtype=float) * factor * (2.0 if two_sided else 1.0)


# ---------------------------------------------------------------------------------------------- forms
def bilinear_psd(n_cyc_per_m: np.ndarray, coefficient: float, exponent_long: float, exponent_short: float,
                 breakpoint_m: float) -> np.ndarray:
    """The report's two-slope PSD P(lambda) = C lambda^N, in the report's units.

    .. math:: P(\\lambda) = C \\lambda^{N_1} \\;(\\lambda \\ge \\lambda_b), \\qquad
              C \\lambda_b^{N_1 - N_2} \\lambda^{N_2} \\;(\\lambda < \\lambda_b)

    with :math:`\\lambda` in ft and P in in^2/(cycle/ft), continuous at the break wavelength.

    Parameters
    ----------
    n_cyc_per_m : numpy.ndarray
        Spatial frequency [cycle/m], positive.
    coefficient : float
        C [in^2/(cycle/ft)/ft^N1].
    exponent_long, exponent_short : float
        N1 for wavelengths longer than the break, N2 for shorter ones [-].
    breakpoint_m : float
        Break wavelength [m].

    Returns
    -------
    numpy.ndarray
        PSD [m^2/(cycle/m)], one-sided.

    References
    ----------
    Report appendix D.3, :math:`P_i(\\lambda) = C\\lambda^N`.
    """
    lam_ft = 1.0 / (np.asarray(n_cyc_per_m, dtype=float) * FOOT_M)
    lb = breakpoint_m / FOOT_M
    long = lam_ft >= lb
    p = np.empty_like(lam_ft)
    # each branch evaluated only where it applies (the powers are the costly part)
    p[long] = coefficient * lam_ft[long] ** exponent_long
    p[~long] = coefficient * lb ** (exponent_long - exponent_short) * lam_ft[~long] ** exponent_short
    return psd_to_si(p, "in^2/(cycle/ft)")


def harmonic_psd(n_cyc_per_m: np.ndarray, rms_m: tuple[float, ...], rail_length_m: float) -> np.ndarray:
    """Narrow peaks at the harmonics k / L_rail (k = 1, 2, ...) holding the given rms amplitudes.

    .. math:: S(n) = \\sum_k \\frac{\\sigma_k^2}{\\sqrt{2\\pi}\\,s_k}
              \\exp\\left(-\\frac{(n - k/L)^2}{2 s_k^2}\\right), \\qquad s_k = 0.02\\,k/L

    Each peak integrates to :math:`\\sigma_k^2`. A peak is evaluated only within
    :data:`HARMONIC_SPAN` line widths of its centre: beyond that the exponential underflows to exactly zero, so
    the result is the same as evaluating it everywhere.
    """
    n = np.asarray(n_cyc_per_m, dtype=float)
    out = np.zeros_like(n)
    for k, sigma in enumerate(rms_m, start=1):
        centre = k / rail_length_m
        s = HARMONIC_RELATIVE_WIDTH * centre
        near = np.flatnonzero((n >= centre - HARMONIC_SPAN * s) & (n <= centre + HARMONIC_SPAN * s))
        x = np.take(n, near)
        peak = sigma**2 / (math.sqrt(2 * math.pi) * s) * np.exp(-0.5 * ((x - centre) / s) ** 2)
        np.put(out, near, np.take(out, near) + peak)
    return out


FRA_CLASSES = {
    # class: (A_v, A_a [cm^2 rad/m], Omega_s, Omega_c [rad/m])
    1: (1.2107, 3.3634, 0.6046, 0.8245),
    2: (1.0181, 1.2107, 0.9308, 0.8245),
    3: (0.6816, 0.4128, 0.8520, 0.8245),
    4: (0.5376, 0.3027, 1.1312, 0.8245),
    5: (0.2095, 0.0762, 0.8209, 0.8245),
    6: (0.0339, 0.0339, 0.4380, 0.8245),
}
"""FRA track-class spectrum parameters (Hamid et al. 1983; Garg and Dukkipati 1984, ch. 4)."""

FRA_K = 0.25
"""Scale factor k of the SI form of the FRA spectra (cm^2/(rad/m), k = 0.25)."""


def fra_psd(n_cyc_per_m: np.ndarray, component: str, track_class: int) -> np.ndarray:
    """FRA track-class spectra (classes 1-6).

    .. math::
        S_v = \\frac{k A_v \\Omega_c^2}{\\Omega^2(\\Omega^2+\\Omega_c^2)}, \\quad
        S_a = \\frac{k A_a \\Omega_c^2}{\\Omega^2(\\Omega^2+\\Omega_c^2)}, \\quad
        S_c = \\frac{k A_v \\Omega_c^2}{(\\Omega^2+\\Omega_c^2)(\\Omega^2+\\Omega_s^2)}

    in cm^2/(rad/m) with :math:`\\Omega` in rad/m and k = 0.25, one-sided.

    Notes
    -----
    The same coefficients circulate with three unit readings (in^2/(cycle/ft), in^2/(rad/ft), and the SI
    reading used here). ipeep uses the SI reading because it is the only one of the three that gives
    plausible amplitudes for all components: in the 3-25 m waveband the class 6 surface standard deviation
    is 1.4 mm and the class 4 one 5.7 mm, and cross level stays at a few millimetres; the cycle/ft reading
    would give 0.4 mm for class 6 surface and 0.1 mm for class 4 cross level, far smoother than any measured
    track. The test suite checks these band rms values.

    References
    ----------
    Hamid et al., DOT/FRA/ORD-83/03.1 (1983); Garg and Dukkipati (1984); Zhai (2020) for the SI form.
    """
    if track_class not in FRA_CLASSES:
        raise InputError(f"FRA track class must be 1 to 6, got {track_class!r}")
    a_v, a_a, om_s, om_c = FRA_CLASSES[track_class]
    om = 2 * math.pi * np.asarray(n_cyc_per_m, dtype=float)
    if component == "surface":
        s = FRA_K * a_v * om_c**2 / (om**2 * (om**2 + om_c**2))
    elif component == "alignment":
        s = FRA_K * a_a * om_c**2 / (om**2 * (om**2 + om_c**2))
    elif component == "cross_level":
        s = FRA_K * a_v * om_c**2 / ((om**2 + om_c**2) * (om**2 + om_s**2))
    else:
        raise InputError(f"unknown track component {component!r}; expected one of {', '.join(COMPONENTS)}")
    return psd_to_si(s, "cm^2/(rad/m)")


ERRI_LEVELS = {"low": (4.032e-7, 2.119e-7), "high": (1.080e-6, 6.125e-7)}
"""ERRI B176 (A_v, A_a) [m^2 rad/m] of the low and high disturbance spectra."""

ERRI_OMEGA = (0.8246, 0.0206, 0.4380)
"""ERRI B176 (Omega_c, Omega_r, Omega_s) [rad/m]."""


def erri_psd(n_cyc_per_m: np.ndarray, component: str, level: str) -> np.ndarray:
    """ERRI B176 low/high disturbance spectra.

    .. math::
        S_{v,a} = \\frac{A_{v,a}\\Omega_c^2}{(\\Omega^2+\\Omega_r^2)(\\Omega^2+\\Omega_c^2)}, \\qquad
        S_{\\phi} = \\frac{(A_v/b^2)\\Omega_c^2\\Omega^2}{(\\Omega^2+\\Omega_r^2)(\\Omega^2+\\Omega_c^2)
        (\\Omega^2+\\Omega_s^2)}

    in m^2/(rad/m) (rad^2/(rad/m) for the cross-level angle :math:`\\phi`), one-sided. The cross-level
    height difference is :math:`(2b)^2 S_\\phi` with b = 0.75 m.

    References
    ----------
    ERRI B176/DT 290 (1993); Zhai (2020).
    """
    if level not in ERRI_LEVELS:
        raise InputError(f"ERRI level must be 'low' or 'high', got {level!r}")
    a_v, a_a = ERRI_LEVELS[level]
    om_c, om_r, om_s = ERRI_OMEGA
    om = 2 * math.pi * np.asarray(n_cyc_per_m, dtype=float)
    base = om_c**2 / ((om**2 + om_r**2) * (om**2 + om_c**2))
    if component == "surface":
        s = a_v * base
    elif component == "alignment":
        s = a_a * base
    elif component == "cross_level":
        b = ERRI_HALF_CONTACT_SPACING_M
        s = (2 * b) ** 2 * (a_v / b**2) * base * om**2 / (om**2 + om_s**2)
    else:
        raise InputError(f"unknown track component {component!r}; expected one of {', '.join(COMPONENTS)}")
    return psd_to_si(s, "m^2/(rad/m)")


# ---------------------------------------------------------------------------------------------- spectra
class BilinearComponent(Spec):
    """One component of a report-style spectrum: P(lambda) = C lambda^N (in^2/(cycle/ft), lambda in ft)."""

    coefficient: float = Field(gt=0, le=1e6,
                               description="C of P = C lambda^N1 at long wavelengths [in^2/(cycle/ft)/ft^N1]")
    exponent_long: float = Field(ge=-10, le=10, description="N1, slope for wavelengths longer than the break")
    exponent_short: float = Field(ge=-10, le=10, description="N2, slope for wavelengths shorter than the break")
    breakpoint: Length = Field(gt=0, description="break wavelength between the two slopes")
    harmonics_rms: list[SmallLength] = Field(
        default_factory=list, description="rms amplitude of the rail-length harmonics 1, 2, ... (report: four)")


TRACK_RMS_RANGE_M = (2.5e-6, 0.5)
"""Range [m] of a spectrum component's rms irregularity over wavelengths of 3-300 ft (:meth:`BilinearSpectrum
.component_rms_m`): 0.1 mil to 20 in, about the report's class-6 surface (4 mm) divided or multiplied by a
thousand. Outside it the spectrum is a slip of unit or of exponent, and its accelerations may not even be
representable as numbers."""
RMS_WAVELENGTHS_FT = (3.0, 300.0)
"""Wavelengths [ft] over which :meth:`BilinearSpectrum.component_rms_m` integrates a spectrum."""


class BilinearSpectrum(Spec):
    """A track spectrum file (``--track FILE``): the report's form for each of the three components."""

    kind: Literal["track_spectrum"] = "track_spectrum"
    name: str
    description: str = ""
    rail_length: Length = Field(f"{RAIL_LENGTH_FT} ft", gt=0, description="rail length of the joint harmonics")
    surface: BilinearComponent
    alignment: BilinearComponent
    cross_level: BilinearComponent

    @model_validator(mode="after")
    def _plausible(self) -> BilinearSpectrum:
        low, high = TRACK_RMS_RANGE_M
        for name in ("surface", "alignment", "cross_level"):
            rms = self.component_rms_m(name)
            if not low <= rms <= high:
                raise InputError(f"the spectrum's rms irregularity over {RMS_WAVELENGTHS_FT[0]:g}-"
                                 f"{RMS_WAVELENGTHS_FT[1]:g} ft wavelengths is {rms:.3g} m, outside {low:g}-{high:g} "
                                 "m; check its coefficient (in^2/(cycle/ft)/ft^N1), exponents and breakpoint",
                                 field=name)
        return self

    def component_rms_m(self, name: str) -> float:
        """The rms irregularity [m] of component ``name`` (without its harmonics) over the wavelengths of
        :data:`RMS_WAVELENGTHS_FT`: :math:`\\sqrt{\\int P\\,dn}` of :func:`bilinear_psd`, on 400 log-spaced
        spatial frequencies (trapezoidal rule, :func:`ipeep.ride.bands.trapezoid_weights`)."""
        comp = getattr(self, name)
        n = np.geomspace(1.0 / RMS_WAVELENGTHS_FT[1], 1.0 / RMS_WAVELENGTHS_FT[0], 400) / FOOT_M
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            psd = bilinear_psd(n, comp.coefficient, comp.exponent_long, comp.exponent_short, comp.breakpoint)
            mean_square = float(psd @ trapezoid_weights(n))
        return math.sqrt(mean_square) if math.isfinite(mean_square) and mean_square >= 0 else math.inf


@dataclass(frozen=True)
class TrackSpectrum:
    """A named set of track spectra for the three components.

    Attributes
    ----------
    name : str
    form : str
        ``'bilinear'`` (report), ``'fra'`` or ``'erri'``.
    description : str
        Provenance.
    parameter : int or str
        FRA class or ERRI level (forms ``'fra'``, ``'erri'``).
    bilinear : BilinearSpectrum or None
        The report-form data (form ``'bilinear'``).
    """

    name: str
    form: str
    description: str
    parameter: int | str | None = None
    bilinear: BilinearSpectrum | None = field(default=None, repr=False)

    def psd(self, component: str, n_cyc_per_m: np.ndarray | float) -> np.ndarray:
        """One-sided PSD [m^2/(cycle/m)] of a component at spatial frequencies [cycle/m] (> 0)."""
        if component not in COMPONENTS:
            raise InputError(f"unknown track component {component!r}; expected one of {', '.join(COMPONENTS)}")
        n = np.asarray(n_cyc_per_m, dtype=float)
        if np.any(~np.isfinite(n)) or np.any(n <= 0):
            raise InputError("spatial frequencies must be positive and finite")
        if self.form == "fra":
            return fra_psd(n, component, int(self.parameter))
        if self.form == "erri":
            return erri_psd(n, component, str(self.parameter))
        spec = self.bilinear
        comp: BilinearComponent = getattr(spec, component)
        return (bilinear_psd(n, comp.coefficient, comp.exponent_long, comp.exponent_short, comp.breakpoint)
                + harmonic_psd(n, tuple(comp.harmonics_rms), spec.rail_length))

    def temporal_psd(self, component: str, frequency_hz: np.ndarray,
                     speed_m_per_s: float | np.ndarray) -> np.ndarray:
        """Input PSD seen by a vehicle at speed V [m^2/Hz]: :math:`P_{in}(f) = S(f/V)/V` (report D.3).

        ``speed_m_per_s`` may be an array of speeds, shape (n_speed,): the result is then (n_speed, n_freq).
        """
        v = np.asarray(speed_m_per_s, dtype=float)
        if not np.all(v > 0):
            raise InputError(f"speed must be positive, got {np.min(v):g} m/s", field="speed")
        f = np.asarray(frequency_hz, dtype=float)
        if v.ndim == 0:
            return self.psd(component, f / speed_m_per_s) / speed_m_per_s
        return self.psd(component, f[None, :] / v[:, None]) / v[:, None]


NEC_1975 = BilinearSpectrum(
    name="nec-1975",
    description=(
        "Representative Northeast Corridor track of 1974-75 (DOT T-3 car, RG-125/RG-145 surveys), the report's "
        "figure D-3. The figure is not reproduced in the available text, so this set is an ESTIMATE: the "
        "random background follows the two-slope form with the slopes of the FRA spectra (surface and "
        "alignment lambda^2 long, lambda^4 short; cross level flat long, lambda^4 short; break 25 ft) at a "
        "level between FRA classes 5 and 6 (the NEC of the period carried 80-110 mph on class 5-6 track); the "
        "39-ft joint harmonics have rms amplitudes (0.05 in down to 0.01 in) typical of bolted rail with "
        "moderate joint dips."),
    surface=BilinearComponent(coefficient=1.0e-4, exponent_long=2.0, exponent_short=4.0, breakpoint="25 ft",
                              harmonics_rms=["0.05 in", "0.035 in", "0.025 in", "0.018 in"]),
    alignment=BilinearComponent(coefficient=6.0e-5, exponent_long=2.0, exponent_short=4.0, breakpoint="25 ft",
                                harmonics_rms=["0.03 in", "0.02 in", "0.015 in", "0.01 in"]),
    cross_level=BilinearComponent(coefficient=0.1, exponent_long=0.0, exponent_short=4.0, breakpoint="25 ft",
                                  harmonics_rms=["0.03 in", "0.02 in", "0.015 in", "0.01 in"]),
)


def _bundled() -> dict[str, TrackSpectrum]:
    spectra = {"nec-1975": TrackSpectrum("nec-1975", "bilinear", NEC_1975.description, bilinear=NEC_1975)}
    for cls in FRA_CLASSES:
        spectra[f"fra-class-{cls}"] = TrackSpectrum(
            f"fra-class-{cls}", "fra", f"FRA track class {cls} (Hamid et al. 1983; Garg and Dukkipati 1984)", cls)
    for level in ERRI_LEVELS:
        spectra[f"erri-{level}"] = TrackSpectrum(
            f"erri-{level}", "erri", f"ERRI B176 {level} disturbance spectrum (European high-speed lines)", level)
    return spectra


SPECTRA: dict[str, TrackSpectrum] = _bundled()
"""The bundled named spectra."""


def load_track_spectrum(path: str | Path) -> TrackSpectrum:
    """Read a report-form spectrum file (YAML/JSON/TOML, ``kind: track_spectrum``).

    The file gives, for each of ``surface``, ``alignment`` and ``cross_level``, the coefficient C, the exponents
    N1 and N2 and the break wavelength of the report's two-slope PSD (:func:`bilinear_psd`, in^2/(cycle/ft)),
    plus the rms amplitudes of the rail-length harmonics (see :class:`BilinearSpectrum`); lengths carry their
    units (``"25 ft"``, ``"0.05 in"``).

    Parameters
    ----------
    path : str or pathlib.Path
        Path of the spectrum file.

    Returns
    -------
    TrackSpectrum
        A spectrum of form ``'bilinear'`` named by the file's ``name`` field.

    Raises
    ------
    InputError
        The file is missing or unreadable, or a field is invalid (the error names the file and the field).

    References
    ----------
    Report appendix D.3 and figure D-3 (bilinear PSD form with 39-ft rail-joint harmonics).
    """
    from ipeep.io.loader import load_document, parse

    data = load_document(path)
    spec = parse(data, BilinearSpectrum, file=str(path))
    return TrackSpectrum(spec.name, "bilinear", spec.description, bilinear=spec)


def get_spectrum(name_or_spec: str | Path | TrackSpectrum) -> TrackSpectrum:
    """A spectrum by bundled name, from a file path, or passed through.

    Parameters
    ----------
    name_or_spec : str, pathlib.Path or TrackSpectrum
        A bundled name (``'nec-1975'``, ``'fra-class-1'`` ... ``'fra-class-6'``, ``'erri-low'``,
        ``'erri-high'``; see :data:`SPECTRA`), the path of a spectrum file ending in ``.yaml``, ``.yml``,
        ``.json`` or ``.toml`` (read by :func:`load_track_spectrum`), or a :class:`TrackSpectrum`, returned as is.

    Returns
    -------
    TrackSpectrum

    Raises
    ------
    InputError
        An unknown name (field ``track``, with the closest bundled name as a hint) or a bad spectrum file.

    References
    ----------
    Report appendix D.3 (NEC 1974-75 spectrum); Hamid et al., DOT/FRA/ORD-83/03.1 (1983) (FRA classes);
    ERRI B176/DT 290 (1993) (ERRI levels).
    """
    if isinstance(name_or_spec, TrackSpectrum):
        return name_or_spec
    key = str(name_or_spec)
    if key in SPECTRA:
        return SPECTRA[key]
    if Path(key).suffix.lower() in (".yaml", ".yml", ".json", ".toml"):
        return load_track_spectrum(key)
    close = difflib.get_close_matches(key.lower(), list(SPECTRA), n=1, cutoff=0.5)
    hint = f"did you mean {close[0]!r}? " if close else ""
    raise InputError(f"unknown track spectrum {key!r}; {hint}expected one of {', '.join(SPECTRA)} or a spectrum "
                     "file", field="track")


def track_psd(name_or_spec: str | Path | TrackSpectrum, spatial_frequency: np.ndarray | float,
              component: str = "surface", *, unit: str = "cycle/m", psd_unit: str = "m^2/(cycle/m)",
              two_sided: bool = False) -> np.ndarray:
    """Track geometry PSD of a named spectrum.

    Parameters
    ----------
    name_or_spec : str, path or TrackSpectrum
        ``'nec-1975'``, ``'fra-class-1'`` ... ``'fra-class-6'``, ``'erri-low'``, ``'erri-high'``, a spectrum
        file, or a :class:`TrackSpectrum`.
    spatial_frequency : array_like
        Spatial frequency in ``unit`` (positive).
    component : str
        ``'surface'``, ``'alignment'`` or ``'cross_level'``.
    unit : str
        Unit of ``spatial_frequency``: ``'cycle/m'`` (default), ``'rad/m'``, ``'cycle/ft'``, ``'rad/ft'``.
    psd_unit : str
        Unit of the result, e.g. ``'m^2/(cycle/m)'`` (default) or the report's ``'in^2/(cycle/ft)'``.
    two_sided : bool
        Return the two-sided spectrum (half the one-sided value).

    Returns
    -------
    numpy.ndarray
        PSD in ``psd_unit``.

    References
    ----------
    Report appendix D.3; see the module references for the named sets.
    """
    n = spatial_frequency_to_cycles_per_m(spatial_frequency, unit)
    si = get_spectrum(name_or_spec).psd(component, n)
    return si / psd_to_si(1.0, psd_unit, two_sided=two_sided)
