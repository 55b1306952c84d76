"""Linear lumped-parameter systems in the frequency domain, solved for all frequencies at once.

An element joins the degrees of freedom through a relative displacement :math:`\\delta = a^T x - b^T u`
(x the DOFs, u the track inputs) and a complex impedance :math:`Z(\\omega)`; a chain of spring-damper stages in
series (the report's "two complex impedances in series", D.2) has :math:`Z = 1/\\sum_i 1/(k_i + j\\omega c_i)`.
Then

.. math:: \\left[-\\omega^2 M + K_g + \\sum_e Z_e a_e a_e^T\\right] X = \\sum_e Z_e a_e b_e^T \\; U

which is solved by one batched ``numpy.linalg.solve`` over all frequencies.

References
----------
Report appendix D.2 (Laplace-transformed equations solved by matrix inversion).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ipeep.errors import InputError


@dataclass(frozen=True)
class Element:
    """A spring-damper element (or a series chain of them) between DOFs and track inputs.

    Attributes
    ----------
    a : numpy.ndarray
        Coefficients of the DOFs in the relative displacement, shape (n_dof,).
    b : numpy.ndarray
        Coefficients of the track inputs, shape (n_input,).
    stages : tuple of (float, float)
        (stiffness, damping) of each stage in series [N/m, N s/m or N m/rad, N m s/rad].
    """

    a: np.ndarray
    b: np.ndarray
    stages: tuple[tuple[float, float], ...]

    def impedance(self, omega: np.ndarray) -> np.ndarray:
        """Complex dynamic stiffness at circular frequencies [rad/s]."""
        if len(self.stages) == 1:
            k, c = self.stages[0]
            return k + 1j * omega * c
        compliance = sum(1.0 / (k + 1j * omega * c) for k, c in self.stages)
        return 1.0 / compliance


@dataclass(frozen=True)
class LinearSystem:
    """Mass matrix, elements, gravitational stiffness and names of a frequency-domain model."""

    dof_names: tuple[str, ...]
    input_names: tuple[str, ...]
    mass: np.ndarray
    elements: tuple[Element, ...]
    gravity_stiffness: np.ndarray

    def static_stiffness(self) -> np.ndarray:
        """Stiffness matrix at zero frequency [SI]."""
        k = self.gravity_stiffness.copy()
        for e in self.elements:
            k += e.impedance(np.zeros(1))[0].real * np.outer(e.a, e.a)
        return k

    def check_stable(self) -> None:
        """Raise :class:`InputError` when a mode has no (or negative) static stiffness."""
        k = self.static_stiffness()
        scale = np.sqrt(np.abs(np.diag(k)) * np.abs(np.diag(k))[:, None]) + 1e-300
        values, vectors = np.linalg.eigh(k / scale)
        if values[0] <= 1e-9:
            dof = self.dof_names[int(np.argmax(np.abs(vectors[:, 0])))]
            raise InputError(f"the {dof} mode has no restoring stiffness (static stiffness matrix is singular or "
                             "negative: check the suspension stiffnesses and, for roll, the centre-of-gravity "
                             "heights)", field="suspension")

    def receptance(self, frequency_hz: np.ndarray) -> np.ndarray:
        """DOF displacements per unit track input, shape (n_freq, n_dof, n_input), complex.

        .. math:: X(\\omega) = A(\\omega)^{-1} F(\\omega), \\qquad
                  A = -\\omega^2 M + K_g + \\sum_e Z_e(\\omega)\\, a_e a_e^T, \\qquad
                  F = \\sum_e Z_e(\\omega)\\, a_e b_e^T

        Parameters
        ----------
        frequency_hz : numpy.ndarray
            Frequencies [Hz], 1-D, non-negative.

        Returns
        -------
        numpy.ndarray
            Receptances [m/m, rad/m], one batched LAPACK solve over all frequencies.

        References
        ----------
        Report appendix D.2 (the Laplace-transformed equations solved by matrix inversion).
        """
        f = np.asarray(frequency_hz, dtype=float)
        if f.ndim != 1 or np.any(~np.isfinite(f)) or np.any(f < 0):
            raise InputError("frequencies must be a 1-D array of non-negative finite values [Hz]")
        self.check_stable()
        omega = 2 * np.pi * f
        nd, ni = self.mass.shape[0], len(self.input_names)
        # entries on the first axis, frequencies on the last: each element adds its few rows of n_freq values
        # (the same sums, in element order, as adding its blocks to (n_freq, n_dof, n_dof) arrays)
        dynamic = np.zeros((nd * nd, f.size), dtype=complex)
        rhs = np.zeros((nd * ni, f.size), dtype=complex)
        for e in self.elements:
            z = e.impedance(omega)[None, :]
            rows, cols = np.flatnonzero(e.a), np.flatnonzero(e.b)
            dynamic[(rows[:, None] * nd + rows[None, :]).ravel()] += z * np.outer(e.a[rows], e.a[rows]).reshape(-1, 1)
            if cols.size:
                rhs[(rows[:, None] * ni + cols[None, :]).ravel()] += z * np.outer(e.a[rows], e.b[cols]).reshape(-1, 1)
        # the inertia and gravity terms -omega^2 M + K_g, on the entries where they are not zero (adding zero
        # elsewhere changes nothing)
        mass, gravity = self.mass.ravel(), self.gravity_stiffness.ravel()
        at = np.flatnonzero((mass != 0) | (gravity != 0))
        dynamic[at] += -(omega**2)[None, :] * mass[at, None] + gravity[at, None]
        # contiguous (n_freq, n, n) stacks: LAPACK's batched loop copies strided operands slowly
        return np.linalg.solve(np.ascontiguousarray(dynamic.reshape(nd, nd, f.size).transpose(2, 0, 1)),
                               np.ascontiguousarray(rhs.reshape(nd, ni, f.size).transpose(2, 0, 1)))


def unit(n: int, i: int) -> np.ndarray:
    """Unit vector of length n with a 1 at index i."""
    v = np.zeros(n)
    v[i] = 1.0
    return v


def truck_input_factors(frequency_hz: np.ndarray, speed_m_per_s: float | np.ndarray, truck_centres_m: float,
                        truck_wheelbase_m: float) -> np.ndarray:
    """Complex factors of a track irregularity at the front and rear truck, shape (n_freq, 2), or
    (n_speed, n_freq, 2) for an array of speeds.

    .. math::
        E_{front} = \\cos(\\pi b / \\lambda), \\qquad
        E^*_{rear} = E_{front}\\, e^{-j 2\\pi L_T/\\lambda}, \\qquad \\lambda = V/f

    The cosine is the chordal transfer of a truck of wheelbase b (mean of its two axle inputs: the in-phase,
    bounce part; the out-of-phase part would excite truck pitch, which is not a degree of freedom), and the
    exponential is the rear-truck phase shift of sec. D.2 with truck spacing L_T.

    References
    ----------
    Report appendix D.2, :math:`E^* = E(\\cos 2\\pi L_T/\\lambda - j \\sin 2\\pi L_T/\\lambda)`.
    """
    v = np.asarray(speed_m_per_s, dtype=float)
    if not np.all(v > 0):
        raise InputError(f"speed must be positive, got {np.min(v):g} m/s", field="speed")
    f = np.asarray(frequency_hz, dtype=float)
    wavenumber = f / speed_m_per_s if v.ndim == 0 else f[None, :] / v[:, None]  # 1/lambda [cycle/m]
    chord = np.cos(np.pi * truck_wheelbase_m * wavenumber)
    return np.stack([chord, chord * np.exp(-2j * np.pi * truck_centres_m * wavenumber)], axis=-1)
