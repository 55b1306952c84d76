"""Track spectra: unit conventions, forms, named sets, temporal conversion P_in(f) = P(lambda)/V."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from ipeep.errors import InputError
from ipeep.ride.track import (
    FRA_CLASSES,
    SPECTRA,
    bilinear_psd,
    get_spectrum,
    harmonic_psd,
    load_track_spectrum,
    psd_to_si,
    spatial_frequency_to_cycles_per_m,
    track_psd,
)
from ipeep.units import FOOT_M, INCH_M


def _variance(spectrum, component, n1, n2):
    return quad(lambda n: float(spectrum.psd(component, np.array([n]))[0]), n1, n2, limit=400)[0]


def test_spatial_frequency_units():
    assert spatial_frequency_to_cycles_per_m(2 * math.pi, "rad/m") == pytest.approx(1.0)
    assert spatial_frequency_to_cycles_per_m(1.0, "cycle/ft") == pytest.approx(1 / 0.3048)
    assert spatial_frequency_to_cycles_per_m(2 * math.pi, "rad/ft") == pytest.approx(1 / 0.3048)
    with pytest.raises(InputError):
        spatial_frequency_to_cycles_per_m(1.0, "Hz")


def test_psd_units_preserve_variance():
    # a flat PSD of 1 in^2/(cycle/ft) from 0.01 to 0.1 cycle/ft holds 0.09 in^2, whatever the units
    si = psd_to_si(1.0, "in^2/(cycle/ft)")
    band_cyc_per_m = (0.1 - 0.01) / FOOT_M
    assert si * band_cyc_per_m == pytest.approx(0.09 * INCH_M**2, rel=1e-12)
    # per radian: 1 m^2/(rad/m) over 2 pi rad/m = 1 cycle/m holds 2 pi m^2
    assert psd_to_si(1.0, "m^2/(rad/m)") * 1.0 == pytest.approx(2 * math.pi)
    assert psd_to_si(1.0, "cm^2/(rad/m)") == pytest.approx(2 * math.pi * 1e-4)
    # a two-sided spectrum holds half the variance on the positive frequencies
    assert psd_to_si(1.0, "m^2/(cycle/m)", two_sided=True) == pytest.approx(2.0)
    with pytest.raises(InputError):
        psd_to_si(1.0, "m/(cycle/m)")


def test_track_psd_round_trips_between_unit_systems():
    n_ft = np.array([0.01, 0.05, 0.2])
    report = track_psd("fra-class-4", n_ft, "surface", unit="cycle/ft", psd_unit="in^2/(cycle/ft)")
    si = track_psd("fra-class-4", n_ft / FOOT_M, "surface")
    assert np.allclose(report * INCH_M**2 * FOOT_M, si, rtol=1e-12)
    radian = track_psd("fra-class-4", 2 * np.pi * n_ft / FOOT_M, "surface", unit="rad/m", psd_unit="m^2/(rad/m)")
    assert np.allclose(radian * 2 * np.pi, si, rtol=1e-12)
    two = track_psd("fra-class-4", n_ft / FOOT_M, "surface", two_sided=True)
    assert np.allclose(2 * two, si)


def test_fra_form_matches_its_formula_in_si_reading():
    a_v, _, _, om_c = FRA_CLASSES[6]
    om = 0.5  # rad/m
    expected_cm2_per_rad = 0.25 * a_v * om_c**2 / (om**2 * (om**2 + om_c**2))
    got = track_psd("fra-class-6", om, "surface", unit="rad/m", psd_unit="cm^2/(rad/m)")
    assert float(got) == pytest.approx(expected_cm2_per_rad, rel=1e-12)


def test_fra_classes_are_ordered_and_plausible():
    # surface standard deviation in the 3-25 m waveband (EN 13848-6 D1 band) [mm]: class 6 about 1.4 mm,
    # class 4 about 5.7 mm (plausible for 110 mph and 80 mph track; see fra_psd notes)
    sd = {c: 1e3 * math.sqrt(_variance(SPECTRA[f"fra-class-{c}"], "surface", 1 / 25, 1 / 3)) for c in range(1, 7)}
    assert all(sd[c] > sd[c + 1] for c in range(1, 6))
    assert sd[6] == pytest.approx(1.43, rel=0.02)
    assert sd[4] == pytest.approx(5.69, rel=0.02)


def test_erri_levels_and_cross_level_conversion():
    low = _variance(SPECTRA["erri-low"], "surface", 1 / 25, 1 / 3)
    high = _variance(SPECTRA["erri-high"], "surface", 1 / 25, 1 / 3)
    assert high / low == pytest.approx(1.080e-6 / 4.032e-7, rel=1e-9)
    om = 0.3  # rad/m: cross-level height difference is (2 b)^2 times the cross-level angle spectrum
    angle = 4.032e-7 / 0.75**2 * 0.8246**2 * om**2 / ((om**2 + 0.0206**2) * (om**2 + 0.8246**2) * (om**2 + 0.438**2))
    got = track_psd("erri-low", om, "cross_level", unit="rad/m", psd_unit="m^2/(rad/m)")
    assert float(got) == pytest.approx(1.5**2 * angle, rel=1e-12)


def test_bilinear_form_and_harmonics():
    lam_b = 25 * FOOT_M
    n = np.array([1 / (100 * FOOT_M), 1 / (50 * FOOT_M)])
    p = bilinear_psd(n, 1e-4, 2.0, 4.0, lam_b) / psd_to_si(1.0, "in^2/(cycle/ft)")
    assert p == pytest.approx([1e-4 * 100**2, 1e-4 * 50**2])  # C lambda^N in the report's units
    eps = 1e-9
    around = bilinear_psd(np.array([1 / (lam_b * (1 + eps)), 1 / (lam_b * (1 - eps))]), 1e-4, 2.0, 4.0, lam_b)
    assert around[0] == pytest.approx(around[1], rel=1e-6)  # continuous at the break
    rail = 39 * FOOT_M
    rms = (0.002, 0.001)
    total = quad(lambda x: float(harmonic_psd(np.array([x]), rms, rail)[0]), 0.5 / rail, 2.5 / rail,
                 points=[1 / rail, 2 / rail], limit=200)[0]
    assert total == pytest.approx(0.002**2 + 0.001**2, rel=1e-6)


def test_harmonic_peaks_are_their_formula_everywhere():
    # each peak is evaluated only near its centre: the sum equals the formula evaluated at every point, exactly,
    # on an (n_speed, n_freq) grid reaching far into the tails, and for a scalar
    rail, rms = 39 * FOOT_M, (0.002, 0.001, 0.0005)
    n = np.geomspace(0.4, 100.0, 900)[None, :] / np.array([15.0, 40.0, 70.0])[:, None]
    centres = [k / rail for k in range(1, len(rms) + 1)]
    full = sum(sigma**2 / (math.sqrt(2 * math.pi) * (0.02 * c)) * np.exp(-0.5 * ((n - c) / (0.02 * c)) ** 2)
               for c, sigma in zip(centres, rms, strict=True))
    assert np.array_equal(harmonic_psd(n, rms, rail), full)
    assert float(harmonic_psd(1 / rail, rms, rail)) == pytest.approx(0.002**2 / (math.sqrt(2 * math.pi) * 0.02 / rail))


def test_nec_set_has_the_four_39_ft_harmonics():
    nec = SPECTRA["nec-1975"]
    rail = 39 * FOOT_M
    for k in range(1, 5):
        peak = float(nec.psd("surface", np.array([k / rail]))[0])
        off = float(nec.psd("surface", np.array([(k + 0.5) / rail]))[0])
        assert peak > 10 * off


def test_temporal_psd_preserves_variance():
    nec, v = SPECTRA["nec-1975"], 40.0
    n1, n2 = 1 / 60, 1 / 3
    spatial = _variance(nec, "alignment", n1, n2)
    temporal = quad(lambda f: float(nec.temporal_psd("alignment", np.array([f]), v)[0]), v * n1, v * n2,
                    points=[v * k / (39 * FOOT_M) for k in range(1, 5)], limit=400)[0]
    assert temporal == pytest.approx(spatial, rel=1e-5)  # adaptive quadrature of narrow joint peaks: ~3e-6
    with pytest.raises(InputError):
        nec.temporal_psd("alignment", np.array([1.0]), 0.0)


def test_spectrum_file(tmp_path):
    path = tmp_path / "mine.yaml"
    comp = "{coefficient: 1.0e-4, exponent_long: 2, exponent_short: 4, breakpoint: 25 ft, harmonics_rms: [0.05 in]}"
    path.write_text(f"kind: track_spectrum\nname: mine\nsurface: {comp}\nalignment: {comp}\ncross_level: {comp}\n")
    spec = load_track_spectrum(path)
    assert get_spectrum(str(path)).name == "mine"
    n = np.array([0.05])
    assert np.allclose(spec.psd("surface", n), spec.psd("alignment", n))
    path.write_text("kind: track_spectrum\nname: bad\nsurface: {coefficient: -1}\n")
    with pytest.raises(InputError) as err:
        load_track_spectrum(path)
    assert err.value.problems[0].file == str(path)


def test_bad_component_and_frequency():
    with pytest.raises(InputError, match="component"):
        track_psd("nec-1975", 0.1, "gauge")
    with pytest.raises(InputError, match="positive"):
        track_psd("nec-1975", 0.0)


def test_a_spectrum_file_of_implausible_size_is_refused_by_ride_and_validate(tmp_path):
    # C = 1e-300 made every acceleration underflow (NaN out of the EN 12299 percentile); C = 1e6 lambda^10 with
    # a 1e5 m break overflowed: both are refused with the component named, by ride --track and by validate
    from typer.testing import CliRunner

    from ipeep.cli import app

    for name, comp in (("tiny", "{coefficient: 1.0e-300, exponent_long: 0, exponent_short: 0, breakpoint: 1 m}"),
                       ("huge", "{coefficient: 1.0e6, exponent_long: 10, exponent_short: -10, breakpoint: 1e5 m}")):
        path = tmp_path / f"{name}.yaml"
        path.write_text(f"kind: track_spectrum\nname: {name}\nsurface: {comp}\nalignment: {comp}\n"
                        f"cross_level: {comp}\n")
        for args in (["validate", str(path)], ["ride", "metroliner", "--speed", "110 mph", "--track", str(path)]):
            res = CliRunner().invoke(app, args)
            said = " ".join(res.output.split())
            assert res.exit_code == 2 and f"{path}: surface: the spectrum's rms irregularity" in said, said


def test_the_rms_irregularity_of_the_nec_surface_is_its_closed_form():
    # P = C lambda^2 beyond 25 ft, C 25^-2 lambda^4 below (in^2/(cycle/ft), lambda in ft; appendix D.3):
    # int P dn over n = 1/300..1/3 cycle/ft = C (300 - 25) + C 25^-2 (25^3 - 3^3) / 3
    c = 1.0e-4
    mean_square_in2 = c * (300 - 25) + c / 25**2 * (25**3 - 3**3) / 3
    assert SPECTRA["nec-1975"].bilinear.component_rms_m("surface") == pytest.approx(
        math.sqrt(mean_square_in2) * INCH_M, rel=1e-4)
