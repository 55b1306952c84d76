"""Third-octave bands (Parseval), weighting shapes, comfort index forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from ipeep.errors import InputError
from ipeep.ride.bands import band_mean_squares, third_octave_bands
from ipeep.ride.comfort import (
    iso1974_weighted_g,
    mean_comfort_nmv,
    p95_of_short_rms,
    reduced_comfort_time_h,
    weighted_rms,
    wz_report,
    wz_sperling,
)
from ipeep.ride.weighting import frequency_weighting, iso1974_reduced_comfort_limit_g, janeway_limit_g


def test_third_octave_bands_are_contiguous_base_10():
    b = third_octave_bands(0.5, 80)
    assert b.centre_hz.size == 23
    assert b.centre_hz[0] == pytest.approx(10**-0.3) and b.centre_hz[-1] == pytest.approx(10**1.9)
    assert np.allclose(b.upper_hz[:-1], b.lower_hz[1:])
    assert b.nominal_hz[0] == 0.501 and b.nominal_hz[10] == 5.01
    with pytest.raises(InputError):
        third_octave_bands(0, 10)


def test_parseval_band_mean_squares_add_to_the_integral():
    f = np.geomspace(0.3, 120, 4000)

    def psd(x):
        return 1e-4 / (1 + ((x - 6.0) / 1.5) ** 2) + 2e-6 / (1 + x)

    b = third_octave_bands(0.5, 80)
    ms = band_mean_squares(f, psd(f), b)
    exact = quad(psd, b.lower_hz[0], b.upper_hz[-1], limit=400, points=[6.0])[0]
    assert ms.sum() == pytest.approx(exact, rel=1e-5)  # trapezoid on 4000 log points: error ~1e-6
    for i in (3, 12, 20):
        assert ms[i] == pytest.approx(quad(psd, b.lower_hz[i], b.upper_hz[i])[0], rel=1e-4)


def test_white_noise_band_mean_square_is_level_times_bandwidth():
    f = np.linspace(0.1, 100, 5)  # linear PSD: trapezoid and interpolation are exact
    b = third_octave_bands(1, 50)
    ms = band_mean_squares(f, np.full(f.size, 3.0), b)
    assert np.allclose(ms, 3.0 * (b.upper_hz - b.lower_hz), rtol=1e-12)


def test_weighted_rms_of_a_narrow_line_equals_weighting_times_rms():
    f = np.geomspace(0.5, 80, 20000)
    f0, sigma, width = 4.0, 0.2, 0.01
    psd = sigma**2 / (math.sqrt(2 * math.pi) * width) * np.exp(-0.5 * ((f - f0) / width) ** 2)
    assert weighted_rms(f, psd, "Wk") == pytest.approx(sigma * float(frequency_weighting(f0, "Wk")), rel=1e-4)


def test_wz_forms_agree_for_a_single_component_and_differ_for_spectra():
    c = third_octave_bands(0.5, 30).centre_hz
    one = np.zeros(c.size)
    one[10] = 0.02
    assert wz_report(one, c, "vertical") / wz_sperling(one, c, "vertical") == pytest.approx(0.9 / 0.896, rel=1e-3)
    many = np.zeros(c.size)
    many[8:12] = 0.02
    ratio_report = wz_report(many, c, "vertical") / wz_report(one, c, "vertical")
    ratio_sperling = wz_sperling(many, c, "vertical") / wz_sperling(one, c, "vertical")
    # equal weighted components: N^0.15 versus N^0.1 (weightings differ a little between the bands)
    b = frequency_weighting(c[8:12], "sperling_vertical")
    assert ratio_report == pytest.approx((np.sum(b**2) / b[2] ** 2) ** 0.15, rel=1e-12)
    assert ratio_sperling == pytest.approx((np.sum(b**3) / b[2] ** 3) ** 0.1, rel=1e-12)
    assert ratio_report > ratio_sperling


def test_reduced_comfort_time_matches_its_boundary():
    c = third_octave_bands(0.5, 80).centre_hz
    a = np.zeros(c.size)
    i = int(np.argmin(abs(c - 5.0)))
    a[i] = float(iso1974_reduced_comfort_limit_g(c[i], "vertical", 2.5))
    assert reduced_comfort_time_h(a, c, "vertical") == pytest.approx(2.5, rel=1e-12)
    assert iso1974_weighted_g(a, c, "vertical") == pytest.approx(a[i])  # C = 1 from 4 to 8 Hz
    assert reduced_comfort_time_h(np.zeros(c.size), c, "lateral") == math.inf


def test_janeway_limits_are_continuous():
    assert float(janeway_limit_g(5.0 - 1e-9, "vertical")) == pytest.approx(0.029, rel=1e-6)
    assert float(janeway_limit_g(5.0, "vertical")) == pytest.approx(0.029, rel=1e-6)
    assert float(janeway_limit_g(10.0 - 1e-9, "lateral")) == pytest.approx(float(janeway_limit_g(10.0, "lateral")),
                                                                         rel=2e-3)


def test_en12299_nmv_and_p95():
    assert mean_comfort_nmv(0.1, 0.1) == pytest.approx(6 * math.sqrt(0.02))
    f = np.linspace(1, 11, 2001)
    psd = np.full(f.size, 1e-3)  # flat 10 Hz band, no weighting effect ignored: compare with its own rms
    rms = weighted_rms(f, psd, "Wd")
    w2 = frequency_weighting(f, "Wd") ** 2 * psd
    be = np.trapezoid(w2, f) ** 2 / np.trapezoid(w2**2, f)
    assert p95_of_short_rms(f, psd, "Wd") == pytest.approx(rms * (1 + 1.6448536 / (2 * math.sqrt(5 * be))))


def test_unknown_weighting_is_an_input_error():
    with pytest.raises(InputError, match="weighting"):
        frequency_weighting(1.0, "Wz")


def test_the_short_rms_percentile_scales_with_the_spectrum_down_to_the_smallest_doubles():
    # a_P95 is a_w times a factor of B_e, a ratio of integrals that a scale of the PSD leaves unchanged: so
    # a_P95(c S) = sqrt(c) a_P95(S), also where the squares of c S underflow (they had given 0/0 = NaN)
    f = np.linspace(0.5, 80.0, 400)
    psd = 1e-3 / (1.0 + (f / 4.0) ** 2)
    base = p95_of_short_rms(f, psd, "Wd")
    for scale in (1e-300, 1e-200, 1e200):
        assert p95_of_short_rms(f, scale * psd, "Wd") == pytest.approx(math.sqrt(scale) * base, rel=1e-12)
