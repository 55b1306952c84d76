"""Hertz contact and Kalker's creep coefficients against published values."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from ipeep.curving.contact import _eccentricity_squared, elliptic_ke, hertz_contact, kalker_coefficients, shear_modulus
from ipeep.errors import InputError

# Timoshenko & Goodier, Theory of Elasticity, 3rd ed. (1970), sec. 140, table of the Hertz coefficients m, n
# with cos(theta) = (B - A)/(A + B) and a = m [3 P (1 - nu^2) / (2 E (A + B))]^(1/3), b = n [...]^(1/3).
TIMOSHENKO_MN = [(30, 2.731, 0.493), (40, 2.136, 0.567), (45, 1.926, 0.604),
                 (50, 1.754, 0.641), (60, 1.486, 0.717), (70, 1.284, 0.802), (75, 1.202, 0.846), (80, 1.128, 0.893),
                 (90, 1.0, 1.0)]


@pytest.mark.parametrize(("theta_deg", "m", "n"), TIMOSHENKO_MN)
def test_hertz_semi_axes_match_timoshenko_table(theta_deg, m, n):
    e_mod, nu, load = 2.07e11, 0.3, 1.0e4
    c = math.cos(math.radians(theta_deg))
    a_curv, b_curv = 1.0 - c, 1.0 + c  # A + B = 2, rolling-direction curvature A = 1/(2 r_w)
    patch = hertz_contact(1.0 / (2.0 * a_curv), 1.0 / (2.0 * b_curv), load, e_mod, nu)
    base = (1.5 * load * (1.0 - nu ** 2) / (e_mod * (a_curv + b_curv))) ** (1.0 / 3.0)
    # the table is printed to 3-4 digits and its 70-deg entries carry a rounding of about 0.3 %
    assert patch.a_m / base == pytest.approx(m, rel=3e-3)
    assert patch.b_m / base == pytest.approx(n, rel=3e-3)


def test_hertz_circle_limit_and_pressure():
    # equal curvatures: a = b = (3 P R / (4 E*))^(1/3), E* = E / (2 (1 - nu^2)), R = 1/(A + B) (Johnson eq. 4.22)
    patch = hertz_contact(0.5, 0.5, 5.0e4, 2.0e11, 0.3)
    radius, e_star = 0.5, 2.0e11 / (2 * (1 - 0.09))  # A = B = 1 1/m, R = 1/(A + B)
    a = (3 * 5.0e4 * radius / (4 * e_star)) ** (1 / 3)
    assert patch.a_m == pytest.approx(a, rel=1e-9)
    assert patch.b_m == pytest.approx(a, rel=1e-9)
    assert patch.max_pressure_pa == pytest.approx(3 * 5.0e4 / (2 * math.pi * a * a), rel=1e-12)
    assert patch.approach_m == pytest.approx(a * a / radius, rel=1e-6)


def test_elliptic_integrals_at_the_lemniscatic_point_match_closed_forms():
    # m = 1/2: K = Gamma(1/4)^2 / (4 sqrt(pi)), and Legendre's relation gives E = K/2 + pi/(4K)
    # (Abramowitz & Stegun 1964, 17.3.34 and 17.3.13; 1.8540746773 and 1.3506438810 in their table 17.1)
    k = math.gamma(0.25) ** 2 / (4.0 * math.sqrt(math.pi))
    assert elliptic_ke(0.5) == pytest.approx((k, k / 2.0 + math.pi / (4.0 * k)), rel=2e-16)
    assert elliptic_ke(0.0) == (math.pi / 2.0, math.pi / 2.0)


def test_elliptic_integrals_match_scipy_over_the_parameter_range():
    ms = np.concatenate([[0.0], np.geomspace(1e-300, 1e-3, 60), np.linspace(1e-3, 0.999, 400),
                         1.0 - np.geomspace(1e-3, 1e-15, 60)])
    got = np.array([elliptic_ke(float(m)) for m in ms])
    assert got[:, 0] == pytest.approx(ellipk(ms), rel=1e-15)
    assert got[:, 1] == pytest.approx(ellipe(ms), rel=1e-14)


def _reference_eccentricity(ratio):
    def mismatch(m):
        return ellipe(m) / (1.0 - m) - ellipk(m) - ratio * (ellipk(m) - ellipe(m))
    return brentq(mismatch, 1e-14, 1.0 - 1e-15, xtol=1e-16, rtol=1e-15, maxiter=200)


@pytest.mark.parametrize("ratio", [1.1, 1.5, 1.8, 3.0, 10.0, 100.0, 1e4])
def test_eccentricity_solves_the_hertz_ratio_as_scipy_does(ratio):
    # scipy's elliptic integrals and root search, where the first form of the ratio is well conditioned
    assert _eccentricity_squared(ratio) == pytest.approx(_reference_eccentricity(ratio), rel=1e-13)


@pytest.mark.parametrize("excess", [1e-9, 1e-6, 1e-3])
def test_eccentricity_of_a_near_circular_contact_follows_its_series(excess):
    # (E/(1-m) - K)/(K - E) = 1 + 3m/4 + O(m^2) (series of K and E, A&S 17.3.11-12): m -> 4 (B/A - 1)/3; the
    # first form of the ratio loses this to cancellation (scipy's root search cannot bracket it below ~1.03)
    m = _eccentricity_squared(1.0 + excess)
    assert m == pytest.approx(4.0 * excess / 3.0, rel=2.0 * excess)
    patch = hertz_contact(0.5, 0.5 / (1.0 + excess), 5.0e4, 2.0e11, 0.3)
    circle = hertz_contact(0.5, 0.5, 5.0e4, 2.0e11, 0.3)
    assert patch.a_m / circle.a_m == pytest.approx(1.0, abs=2.0 * excess)


def test_wheel_on_rail_ellipse_is_long_in_the_rolling_direction_and_scales_with_load():
    small = hertz_contact(0.4572, 0.254, 5.0e4)
    big = hertz_contact(0.4572, 0.254, 4.0e5)
    assert small.a_m > small.b_m  # the rail crown (10 in) is more curved than the 36-in wheel
    assert big.a_m / small.a_m == pytest.approx(2.0, rel=1e-9)  # a ~ P^(1/3)
    assert big.f11_n / small.f11_n == pytest.approx(4.0, rel=1e-9)  # f11 ~ a b ~ P^(2/3)


# Kalker (1990), Three-Dimensional Elastic Bodies in Rolling Contact, Table E.3 (also Garg & Dukkipati 1984,
# Table 5.1): (a/b, nu, C11, C22, C23)
KALKER_ENTRIES = [(1.0, 0.0, 3.40, 3.40, 1.33), (1.0, 0.25, 4.12, 3.67, 1.47), (1.0, 0.5, 5.20, 3.98, 1.63),
                  (0.5, 0.25, 3.62, 3.01, 0.929), (0.2, 0.5, 4.81, 2.66, 0.809), (2.0, 0.5, 6.11, 5.56, 2.96),
                  (1.0 / 0.3, 0.25, 6.34, 6.40, 4.32), (10.0, 0.0, 10.7, 10.7, 12.2)]


# whole rows of Kalker's Table E.3 (columns nu = 0, 0.25, 0.5 for C11, then C22, then C23); the a/b = 0.8 row has
# C23 = 1.25 at nu = 0.25 (some reprints carry a misprinted 1.15, which breaks the monotone column)
KALKER_ROWS = {
    ("a/b", 0.1): (2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731),
    ("a/b", 0.5): (2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07),
    ("a/b", 0.8): (3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40),
    ("b/a", 0.1): (10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0),
    ("b/a", 0.2): (6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89),
    ("b/a", 0.6): (4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50),
    ("b/a", 0.9): (3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77),
}


@pytest.mark.parametrize(("side", "g"), list(KALKER_ROWS))
def test_kalker_whole_rows(side, g):
    row = KALKER_ROWS[(side, g)]
    a_over_b = g if side == "a/b" else 1.0 / g
    for k, nu in enumerate((0.0, 0.25, 0.5)):
        # exact table points: the interpolation must return them unchanged
        assert kalker_coefficients(a_over_b, nu) == pytest.approx((row[k], row[3 + k], row[6 + k]), rel=1e-9)


@pytest.mark.parametrize(("g", "nu", "c11", "c22", "c23"), KALKER_ENTRIES)
def test_kalker_table_entries(g, nu, c11, c22, c23):
    assert kalker_coefficients(g, nu) == pytest.approx((c11, c22, c23), rel=1e-9)


def test_kalker_interpolation_and_nu_zero_identity():
    # for nu = 0 Kalker's theory gives C11 = C22 at every a/b (Kalker 1967); the interpolation keeps it
    for g in (0.15, 0.55, 1.7, 4.2):
        c11, c22, _ = kalker_coefficients(g, 0.0)
        assert c11 == pytest.approx(c22, rel=1e-12)
    # midway between rows 0.5 and 0.6 at nu = 0.25, linear in g
    assert kalker_coefficients(0.55, 0.25)[0] == pytest.approx(0.5 * (3.62 + 3.72), rel=1e-12)
    # monotone in Poisson's ratio between the tabulated columns
    assert kalker_coefficients(1.0, 0.25)[0] < kalker_coefficients(1.0, 0.3)[0] < kalker_coefficients(1.0, 0.5)[0]


def test_creep_coefficients_use_the_shear_modulus():
    patch = hertz_contact(0.4572, 0.254, 7.0e4, 2.07e11, 0.3)
    g = shear_modulus(2.07e11, 0.3)
    assert g == pytest.approx(7.9615e10, rel=1e-4)
    assert patch.f11_n == pytest.approx(g * patch.a_m * patch.b_m * patch.c11, rel=1e-12)
    assert patch.f22_n == pytest.approx(g * patch.a_m * patch.b_m * patch.c22, rel=1e-12)
    assert patch.f23_nm == pytest.approx(g * (patch.a_m * patch.b_m) ** 1.5 * patch.c23, rel=1e-12)
    # order of magnitude of published values for a 36-in wheel on a worn rail: about 1e7 N
    assert 5e6 < patch.f11_n < 5e7


@pytest.mark.parametrize("kwargs", [dict(wheel_load_n=0.0), dict(wheel_load_n=-1.0), dict(wheel_radius_m=0.0),
                                    dict(rail_crown_radius_m=-0.2), dict(poisson_ratio=0.5)])
def test_bad_contact_input(kwargs):
    args = dict(wheel_radius_m=0.45, rail_crown_radius_m=0.25, wheel_load_n=5e4) | kwargs
    with pytest.raises(InputError):
        hertz_contact(**args)


def test_kalker_out_of_table():
    with pytest.raises(InputError):
        kalker_coefficients(0.05, 0.3)
    with pytest.raises(InputError):
        kalker_coefficients(1.0, 0.6)
