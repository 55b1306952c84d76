"""The vertical (pitch/bounce) 7-DOF model of figure D-1.

Degrees of freedom (x forward, z up, pitch such that a point at x moves :math:`z_c + x\\theta`):

``bounce`` carbody z_c [m]; ``pitch`` carbody theta [rad]; ``bending`` modal coordinate q of the first
free-free bending mode [m at the mode's end value 2]; ``front_truck`` and ``rear_truck`` sprung masses [m];
``front_unsprung`` the wheelsets of the front truck as one mass [m]; ``suspended`` the midcar suspended
mass [m]. The bending and suspended DOFs are present when the vehicle has them.

Inputs: the surface irregularity at the front and rear truck centres (after the chordal transfer), ``u_f`` and
``u_r``. The front unsprung mass rests on the track stiffness; the rear truck frame rests on its primary
suspension and the track in series (two complex impedances, the rear unsprung mass neglected).

References
----------
Report appendix D.2, figure D-1; R. D. Blevins, *Formulas for Natural Frequency and Mode Shape* (1979),
table 8-1 (free-free beam, :math:`\\beta_1 L = 4.73004`).
"""

from __future__ import annotations

import functools

import numpy as np

from ipeep.ride.params import RideParams
from ipeep.ride.system import Element, LinearSystem, unit

BETA1 = 4.730040744862704
"""First root of cos(x) cosh(x) = 1 (free-free beam)."""
SIGMA1 = (np.cosh(BETA1) - np.cos(BETA1)) / (np.sinh(BETA1) - np.sin(BETA1))


def bending_shape(x_m: np.ndarray | float, length_m: float) -> np.ndarray:
    """First free-free bending mode shape at x from the carbody centre [-] (value 2 at the ends).

    .. math:: \\phi(\\xi) = \\cosh\\beta\\xi + \\cos\\beta\\xi - \\sigma(\\sinh\\beta\\xi + \\sin\\beta\\xi),
              \\qquad \\xi = x/L + 1/2

    normalised so that :math:`\\int_0^1 \\phi^2 d\\xi = 1` (modal mass = carbody mass for a uniform body).
    """
    xi = np.asarray(x_m, dtype=float) / length_m + 0.5
    bx = BETA1 * xi
    return np.cosh(bx) + np.cos(bx) - SIGMA1 * (np.sinh(bx) + np.sin(bx))


@functools.lru_cache(maxsize=64)
def modal_mass_fraction(length_m: float) -> float:
    """Modal mass of the bending mode per unit carbody mass [-] (1 for the exact shape; the trapezoidal rule
    on 2,001 points, computed once per length).

    .. math:: \\frac{M_q}{m_c} = \\frac{1}{L}\\int_{-L/2}^{L/2} \\phi(x)^2\\, dx
    """
    xi = np.linspace(-0.5, 0.5, 2001) * length_m
    return float(np.trapezoid(bending_shape(xi, length_m) ** 2, xi) / length_m)


def vertical_system(p: RideParams) -> LinearSystem:
    """Assemble the vertical model of figure D-1.

    .. math::
        M\\ddot x + \\sum_e (k_e + c_e \\tfrac{d}{dt})\\, a_e (a_e^T x - b_e^T u) = 0

    Elements: secondary suspension of each truck between the truck frame and the carbody point
    :math:`z_c \\pm l\\theta + \\phi(\\pm l) q` (l = L_T/2); primary suspension of the front truck
    (two axles); track under the front unsprung mass (two axles); rear primary and track in series; the bending-mode
    modal stiffness :math:`M_q\\omega_b^2` with damping :math:`2\\zeta\\omega_b M_q`; the suspended mass.

    References
    ----------
    Report appendix D.2, figure D-1.
    """
    names = ["bounce", "pitch"]
    if p.bending_frequency_hz is not None:
        names.append("bending")
    names += ["front_truck", "rear_truck", "front_unsprung"]
    if p.suspended_mass_kg is not None:
        names.append("suspended")
    n = len(names)
    idx = {name: i for i, name in enumerate(names)}
    half = 0.5 * p.truck_centres_m
    no_input = np.zeros(2)

    def body_point(x: float) -> np.ndarray:
        a = unit(n, idx["bounce"]) + x * unit(n, idx["pitch"])
        if "bending" in idx:
            a = a + float(bending_shape(x, p.carbody_length_m)) * unit(n, idx["bending"])
        return a

    k2, c2 = p.secondary_vertical_stiffness_n_per_m, p.secondary_vertical_damping_n_s_per_m
    k1, c1 = 2 * p.primary_vertical_stiffness_n_per_m, 2 * p.primary_vertical_damping_n_s_per_m
    kt, ct = 2 * p.track_vertical_stiffness_n_per_m, 2 * p.track_vertical_damping_n_s_per_m
    elements = [
        Element(unit(n, idx["front_truck"]) - body_point(half), no_input, ((k2, c2),)),
        Element(unit(n, idx["rear_truck"]) - body_point(-half), no_input, ((k2, c2),)),
        Element(unit(n, idx["front_unsprung"]) - unit(n, idx["front_truck"]), no_input, ((k1, c1),)),
        Element(unit(n, idx["front_unsprung"]), unit(2, 0), ((kt, ct),)),
        Element(unit(n, idx["rear_truck"]), unit(2, 1), ((k1, c1), (kt, ct))),
    ]
    masses = {"bounce": p.carbody_mass_kg, "pitch": p.carbody_pitch_inertia_kg_m2,
              "front_truck": p.truck_frame_mass_kg, "rear_truck": p.truck_frame_mass_kg,
              "front_unsprung": 2 * p.wheelset_mass_kg}
    if "bending" in idx:
        modal_mass = p.carbody_mass_kg * modal_mass_fraction(p.carbody_length_m)
        wb = 2 * np.pi * p.bending_frequency_hz
        masses["bending"] = modal_mass
        elements.append(Element(unit(n, idx["bending"]), no_input,
                                ((modal_mass * wb**2, 2 * p.bending_damping_ratio * wb * modal_mass),)))
    if "suspended" in idx:
        masses["suspended"] = p.suspended_mass_kg
        elements.append(Element(unit(n, idx["suspended"]) - body_point(p.suspended_position_m), no_input,
                                ((p.suspended_stiffness_n_per_m, p.suspended_damping_n_s_per_m),)))
    mass = np.diag([masses[name] for name in names])
    return LinearSystem(tuple(names), ("surface_front", "surface_rear"), mass, tuple(elements), np.zeros((n, n)))


def vertical_displacement_row(system: LinearSystem, x_m: float, length_m: float) -> np.ndarray:
    """Coefficients giving the carbody vertical displacement at x [m] from the DOFs."""
    idx = {name: i for i, name in enumerate(system.dof_names)}
    row = np.zeros(len(idx))
    row[idx["bounce"]] = 1.0
    row[idx["pitch"]] = x_m
    if "bending" in idx:
        row[idx["bending"]] = float(bending_shape(x_m, length_m))
    return row
