"""Wheel/rail contact: Hertz's contact ellipse, Kalker's linear creep coefficients and Nadal's flange-climb limit
(sec. 2.5, appendix C).

The report takes its creep coefficients "as a function of wheel radius and wheel load as established by
Kalker" and halves them for contaminated rail. The coefficients of Kalker's linear theory are

.. math::

    f_{11} = G a b C_{11}, \\qquad f_{22} = G a b C_{22}, \\qquad f_{23} = G (ab)^{3/2} C_{23},

with :math:`G` the shear modulus, :math:`a` the semi-axis of the Hertz contact ellipse in the rolling
direction, :math:`b` the lateral semi-axis and :math:`C_{ij}` Kalker's dimensionless coefficients,
tabulated against :math:`a/b` and Poisson's ratio.

References
----------
.. [1] J. J. Kalker, "On the Rolling Contact of Two Elastic Bodies in the Presence of Dry Friction",
   Doctoral dissertation, TH Delft, 1967 (the report's footnote 2).
.. [2] J. J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*, Kluwer, 1990, Table E.3
   (the coefficient table reproduced here; also in V. K. Garg and R. V. Dukkipati, *Dynamics of Railway
   Vehicle Systems*, Academic Press, 1984, Table 5.1).
.. [3] K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, sec. 4.2 (Hertz's
   elliptical contact).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np

from ipeep.errors import InputError

_G_ROWS = np.linspace(0.1, 1.0, 10)
_NU_COLS = np.array([0.0, 0.25, 0.5])

# Kalker's Table E.3 [2]: rows g = 0.1 ... 1.0; for each row C11 (nu = 0, 0.25, 0.5), C22 (same), C23 (same).
# _KALKER_A_LT_B: g = a/b with a <= b; _KALKER_A_GT_B: g = b/a with a >= b (row 1.0 is the circle in both).
_KALKER_A_LT_B = np.array([
    [2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731],
    [2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809],
    [2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889],
    [2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977],
    [2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07],
    [2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18],
    [3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29],
    [3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40],
    [3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51],
    [3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63],
])
_KALKER_A_GT_B = np.array([
    [10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0],
    [6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89],
    [5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01],
    [4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70],
    [4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96],
    [4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50],
    [3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18],
    [3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94],
    [3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77],
    [3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63],
])


def shear_modulus(youngs_modulus_pa: float, poisson_ratio: float) -> float:
    """Shear modulus [Pa] of an isotropic material, :math:`G = E / (2(1+\\nu))`.

    Parameters
    ----------
    youngs_modulus_pa : float
        Young's modulus E [Pa].
    poisson_ratio : float
        Poisson's ratio :math:`\\nu` [-].

    Returns
    -------
    float
        Shear modulus G [Pa], the modulus of Kalker's :math:`f_{11} = G a b C_{11}`.

    References
    ----------
    J. J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*, Kluwer, 1990, ch. 1 (G in the creep
    coefficients); report sec. 2.5.
    """
    return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio))


def kalker_coefficients(a_over_b: float, poisson_ratio: float) -> tuple[float, float, float]:
    """Kalker's linear-theory creep coefficients :math:`C_{11}, C_{22}, C_{23}` [-].

    Linear interpolation in :math:`g` (:math:`a/b` below 1, :math:`b/a` above) between the rows of
    Kalker's table, and quadratic (Lagrange) interpolation through its three Poisson's ratios
    0, 0.25 and 0.5, which reproduces every tabulated entry exactly.

    Parameters
    ----------
    a_over_b : float
        Ratio of the contact semi-axis in the rolling direction to the lateral one [-], 0.1 to 10.
    poisson_ratio : float
        Poisson's ratio of wheel and rail [-], 0 to 0.5.

    Returns
    -------
    tuple of float
        ``(C11, C22, C23)``.

    Raises
    ------
    InputError
        ``a_over_b`` outside the table (0.1 to 10) or ``poisson_ratio`` outside [0, 0.5].

    References
    ----------
    Kalker (1990), Table E.3; Kalker (1967); Garg & Dukkipati (1984), Table 5.1.
    """
    if not (math.isfinite(a_over_b) and 0.1 - 1e-12 <= a_over_b <= 10.0 + 1e-9):
        raise InputError(f"contact ellipse ratio a/b = {a_over_b:.4g} lies outside Kalker's table (0.1 to 10)",
                         field="a_over_b")
    if not 0.0 <= poisson_ratio <= 0.5:
        raise InputError(f"Poisson's ratio {poisson_ratio:g} outside [0, 0.5]", field="poisson_ratio")
    if a_over_b <= 1.0:
        table, g = _KALKER_A_LT_B, a_over_b
    else:
        table, g = _KALKER_A_GT_B, 1.0 / a_over_b
    g = min(max(g, 0.1), 1.0)
    row = np.array([np.interp(g, _G_ROWS, table[:, k]) for k in range(9)]).reshape(3, 3)
    nu = poisson_ratio
    n0, n1, n2 = _NU_COLS
    weights = np.array([
        (nu - n1) * (nu - n2) / ((n0 - n1) * (n0 - n2)),
        (nu - n0) * (nu - n2) / ((n1 - n0) * (n1 - n2)),
        (nu - n0) * (nu - n1) / ((n2 - n0) * (n2 - n1)),
    ])
    c11, c22, c23 = row @ weights
    return float(c11), float(c22), float(c23)


@dataclass(frozen=True)
class ContactPatch:
    """Hertz contact ellipse and Kalker creep coefficients of one wheel/rail contact.

    Attributes
    ----------
    a_m, b_m : float
        Semi-axes of the contact ellipse in the rolling and lateral directions [m].
    max_pressure_pa : float
        Peak Hertz pressure :math:`p_0 = 3P/(2\\pi ab)` [Pa].
    approach_m : float
        Normal approach of distant points [m].
    c11, c22, c23 : float
        Kalker's coefficients [-].
    f11_n, f22_n : float
        Longitudinal and lateral creep coefficients [N] (per unit creepage).
    f23_nm : float
        Lateral/spin creep coefficient [N m].
    """

    a_m: float
    b_m: float
    max_pressure_pa: float
    approach_m: float
    c11: float
    c22: float
    c23: float
    f11_n: float
    f22_n: float
    f23_nm: float

    def to_dict(self) -> dict[str, float]:
        return asdict(self)


AGM_STEPS = 40
"""Bound on the arithmetic-geometric mean's steps in :func:`elliptic_ke` (it converges quadratically: 4 to 6
steps for a parameter up to 0.999, under 10 for 1 - 1e-15)."""
ROOT_STEPS = 200
"""Bound on the bisection steps of the ellipse's eccentricity (about 100 halve [0, 1) to the relative
tolerance for the smallest eccentricity that is not a circle)."""


def _agm(m: float) -> tuple[float, float]:
    """:math:`K(m)` and the sum :math:`s = \\sum_{n \\ge 0} 2^{n-1} c_n^2` of the arithmetic-geometric mean, with
    :math:`E = K (1 - s)` (:func:`elliptic_ke`). Each :math:`c_{n+1} = c_n^2 / (4 a_{n+1})`, the same as
    :math:`(a_n - b_n)/2` without its cancellation, so :math:`s` and :math:`K - E = K s` keep their relative
    precision down to :math:`m \\to 0`."""
    a, b, c = 1.0, math.sqrt(1.0 - m), math.sqrt(m)
    total, weight = 0.5 * m, 0.5
    for _ in range(AGM_STEPS):
        if c <= 1e-17 * a:
            break
        a, b = 0.5 * (a + b), math.sqrt(a * b)
        c = c * c / (4.0 * a)
        weight *= 2.0
        total += weight * c * c
    return math.pi / (2.0 * a), total


def elliptic_ke(m: float) -> tuple[float, float]:
    """Complete elliptic integrals of the first and second kind, :math:`K(m)` and :math:`E(m)`, of the parameter
    :math:`m = e^2` in [0, 1), by the arithmetic-geometric mean [4]:

    .. math::

        a_0 = 1,\\ b_0 = \\sqrt{1-m},\\ c_0 = \\sqrt{m}; \\quad
        a_{n+1} = \\tfrac12 (a_n + b_n),\\ b_{n+1} = \\sqrt{a_n b_n},\\ c_{n+1} = \\tfrac12 (a_n - b_n);

        K = \\frac{\\pi}{2 a_N}, \\qquad E = K \\Big(1 - \\sum_{n=0}^{N} 2^{n-1} c_n^2\\Big).

    Written here rather than taken from ``scipy.special`` (``ellipk``, ``ellipe``, which the tests compare it
    with): importing scipy's special functions costs about 0.35 s, and with scipy's root search 0.8 s, of a
    review that should take 2.5 s (issue 17); these two integrals are all the review needs of scipy.

    Parameters
    ----------
    m : float
        Parameter (eccentricity squared) [-], 0 <= m < 1.

    Returns
    -------
    (K, E) : tuple of float

    References
    ----------
    .. [4] M. Abramowitz and I. A. Stegun, *Handbook of Mathematical Functions*, NBS, 1964, sec. 17.6.
    """
    k, total = _agm(m)
    return k, k * (1.0 - total)


@lru_cache(maxsize=256)
def _eccentricity_squared(curvature_ratio: float) -> float:
    """Squared eccentricity :math:`m = e^2 = 1 - (b/a)^2` of the ellipse for a ratio B/A >= 1 of relative
    curvatures (kept for the wheel and rail profiles met again: the ratio does not depend on the load).

    With :math:`E = K (1 - s)` (:func:`_agm`) the ratio :math:`(E/(1-m) - K)/(K - E)` is
    :math:`(m - s) / ((1 - m) s)`, free of the cancellation of the first form as :math:`m \\to 0` (near-circular
    contacts, :math:`B/A - 1 \\approx 3m/4`). It rises monotonically from 1 at :math:`m = 0` to infinity as
    :math:`m \\to 1`, so its one root is bracketed by [0, 1) and found by bisection to a relative width of
    1e-15 (:data:`ROOT_STEPS` at most)."""
    if curvature_ratio - 1.0 < 1e-12:
        return 0.0

    def mismatch(m: float) -> float:
        total = _agm(m)[1]
        return (m - total) - curvature_ratio * (1.0 - m) * total

    lo, hi = 0.0, 1.0 - 1e-16
    for _ in range(ROOT_STEPS):
        mid = 0.5 * (lo + hi)
        if hi - lo <= 1e-15 * hi or mid in (lo, hi):
            break
        if mismatch(mid) < 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def hertz_contact(wheel_radius_m: float, rail_crown_radius_m: float, wheel_load_n: float,
                  youngs_modulus_pa: float = 2.07e11, poisson_ratio: float = 0.3,
                  wheel_transverse_radius_m: float = math.inf) -> ContactPatch:
    """Hertz contact ellipse of a wheel on a rail and its Kalker creep coefficients.

    The relative curvatures are :math:`A = 1/(2 r_w)` in the rolling direction (the rail is straight
    along its length) and :math:`B = \\tfrac12 (1/R_r + 1/R_w')` laterally (rail crown plus wheel tread,
    the tread flat for a coned wheel). With :math:`e` the eccentricity of the ellipse (semi-major axis
    :math:`\\alpha` along the smaller curvature, :math:`\\beta = \\alpha\\sqrt{1-e^2}`) and
    :math:`E^* = E / (2(1-\\nu^2))` for like materials,

    .. math::

        \\frac{\\max(A,B)}{\\min(A,B)} = \\frac{E(e)/(1-e^2) - K(e)}{K(e) - E(e)}, \\qquad
        \\alpha^3 = \\frac{3 P \\,(K(e) - E(e))}{2 \\pi \\min(A,B)\\, E^* e^2},

    with :math:`K, E` the complete elliptic integrals (circle limit :math:`\\alpha^3 = 3PR/(4E^*)`).

    Parameters
    ----------
    wheel_radius_m : float
        Rolling radius of the wheel [m].
    rail_crown_radius_m : float
        Transverse crown radius of the rail head [m].
    wheel_load_n : float
        Normal load on the contact [N], positive.
    youngs_modulus_pa : float
        Young's modulus of wheel and rail [Pa].
    poisson_ratio : float
        Poisson's ratio [-].
    wheel_transverse_radius_m : float
        Transverse radius of the wheel tread [m]; infinite for a coned tread.

    Returns
    -------
    ContactPatch

    Raises
    ------
    InputError
        Non-positive load, radius or modulus.

    References
    ----------
    Johnson (1985), sec. 4.2, eqs. (4.36)-(4.39); Kalker (1967); report sec. 2.5.
    """
    for name, value in (("wheel_radius_m", wheel_radius_m), ("rail_crown_radius_m", rail_crown_radius_m),
                        ("wheel_load_n", wheel_load_n), ("youngs_modulus_pa", youngs_modulus_pa),
                        ("wheel_transverse_radius_m", wheel_transverse_radius_m)):
        if not value > 0.0 or math.isnan(value):
            raise InputError(f"{name} must be positive, got {value:g}", field=name)
    if not 0.0 <= poisson_ratio < 0.5:
        raise InputError(f"Poisson's ratio {poisson_ratio:g} outside [0, 0.5)", field="poisson_ratio")
    curv_long = 0.5 / wheel_radius_m
    curv_lat = 0.5 * (1.0 / rail_crown_radius_m + 1.0 / wheel_transverse_radius_m)
    small, large = min(curv_long, curv_lat), max(curv_long, curv_lat)
    e_star = youngs_modulus_pa / (2.0 * (1.0 - poisson_ratio ** 2))
    m = _eccentricity_squared(large / small)
    if m == 0.0:
        major = (3.0 * wheel_load_n / (4.0 * e_star * 2.0 * small)) ** (1.0 / 3.0)
        minor = major
        approach = major ** 2 * 2.0 * small
    else:
        k, total = _agm(m)  # K - E = K s, without the cancellation of a near-circular ellipse
        major = (3.0 * wheel_load_n * k * total / (2.0 * math.pi * small * e_star * m)) ** (1.0 / 3.0)
        minor = major * math.sqrt(1.0 - m)
        p0 = 3.0 * wheel_load_n / (2.0 * math.pi * major * minor)
        approach = p0 * minor * k / e_star
    # the major axis lies along the direction of smaller relative curvature
    a, b = (major, minor) if curv_long <= curv_lat else (minor, major)
    c11, c22, c23 = kalker_coefficients(a / b, poisson_ratio)
    g_mod = shear_modulus(youngs_modulus_pa, poisson_ratio)
    return ContactPatch(
        a_m=a, b_m=b, max_pressure_pa=3.0 * wheel_load_n / (2.0 * math.pi * a * b), approach_m=approach,
        c11=c11, c22=c22, c23=c23,
        f11_n=g_mod * a * b * c11, f22_n=g_mod * a * b * c22, f23_nm=g_mod * (a * b) ** 1.5 * c23,
    )


def nadal_limit(flange_angle_rad: float, friction_coefficient: float) -> float:
    """Nadal's single-wheel L/V limit for flange climb [-].

    .. math:: \\left(\\frac{L}{V}\\right)_{max} = \\frac{\\tan\\delta - \\mu}{1 + \\mu\\tan\\delta}

    Parameters
    ----------
    flange_angle_rad : float
        Flange contact angle :math:`\\delta` [rad].
    friction_coefficient : float
        Flange/rail friction coefficient :math:`\\mu` [-].

    Returns
    -------
    float
        Largest wheel L/V before flange climb [-].

    References
    ----------
    Nadal (1896); report sec. 2.5 (wheel-climb criterion).
    """
    t = math.tan(flange_angle_rad)
    return (t - friction_coefficient) / (1.0 + friction_coefficient * t)
