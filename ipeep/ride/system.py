"""Linear lumped-parameter systems in the frequency domain, solved for all frequencies at once.

An element joins the degrees of freedom through a relative displacement :math:`\\delta = a^T x - b^T u`
(x the DOFs, u the track inputs) and a complex impedance :math:`Z(\\omega)`; a chain of spring-damper stages in
series (the report's "two complex impedances in series", D.2) has :math:`Z = 1/\\sum_i 1/(k_i + j\\omega c_i)`.
Then

.. math:: \\left[-\\omega^2 M + K_g + \\sum_e Z_e a_e a_e^T\\right] X = \\sum_e Z_e a_e b_e^T \\; U

which is solved for all frequencies at once by sparse symmetric elimination (the truck and wheelset DOFs
condensed onto the carbody, :meth:`LinearSystem.receptance`), with ``numpy.linalg.solve`` on the whole
matrices as the reference and the fallback (:meth:`LinearSystem.dense_receptance`).

References
----------
Report appendix D.2 (Laplace-transformed equations solved by matrix inversion); G. H. Golub and C. F. Van Loan,
*Matrix Computations*, 4th ed. (2013), sec. 4.1 and 11.1.
"""

from __future__ import annotations

from collections.abc import Sequence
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

    def static_stiffness(self) -> float:
        """The impedance at zero frequency, :math:`1/\\sum_i 1/k_i` [N/m or N m/rad] (zero if a stage is)."""
        stiffness = [k for k, _ in self.stages]
        if len(stiffness) == 1:
            return float(stiffness[0])
        return 0.0 if 0.0 in stiffness else 1.0 / sum(1.0 / k for k in stiffness)

    def impedance(self, omega: np.ndarray) -> np.ndarray:
        """Complex dynamic stiffness at circular frequencies [rad/s]."""
        if len(self.stages) == 1:
            return _stage(*self.stages[0], omega)
        compliance = sum(1.0 / _stage(k, c, omega) for k, c in self.stages)
        return 1.0 / compliance


def _stage(k: float, c: float, omega: np.ndarray) -> np.ndarray:
    """:math:`k + j\\omega c`, written part by part (the same values as the complex arithmetic gives)."""
    z = np.empty(omega.shape, dtype=complex)
    z.real = k
    np.multiply(omega, c, out=z.imag)
    return z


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
            k += e.static_stiffness() * np.outer(e.a, e.a)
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

    def receptance(self, frequency_hz: np.ndarray, dofs: Sequence[str] | None = None) -> np.ndarray:
        """DOF displacements per unit track input, shape (n_freq, n_dof, n_input), complex.

        .. math:: X(\\omega) = A(\\omega)^{-1} F(\\omega), \\qquad
                  A = -\\omega^2 M + K_g + \\sum_e Z_e(\\omega)\\, a_e a_e^T, \\qquad
                  F = \\sum_e Z_e(\\omega)\\, a_e b_e^T

        A is symmetric and sparse: the truck frames and wheelsets couple to the carbody only through their
        suspension stages. It is factored by symmetric Gaussian elimination (:math:`A = L D L^T`, no pivoting)
        over its non-zero entries only, with every operation applied to all frequencies at once, in a
        minimum-degree order (:func:`elimination_order`) that takes the requested DOFs last: the wheelsets,
        truck frames and suspended mass are condensed onto the carbody. Eliminating DOF d updates its
        neighbours i, j

        .. math:: A_{ij} \\leftarrow A_{ij} - \\frac{A_{id} A_{dj}}{A_{dd}}, \\qquad
                  F_i \\leftarrow F_i - \\frac{A_{id}}{A_{dd}} F_d

        and back-substitution in the reverse order gives :math:`X_d = (F_d - \\sum_j A_{dj} X_j)/A_{dd}`,
        for the requested DOFs only. Where a pivot falls below :data:`PIVOT_TOLERANCE` times the magnitude of
        its diagonal's terms (a DOF near the resonance of its own stages with the others held, undamped or
        nearly so), or a result is not finite, that frequency is solved again by LAPACK with partial pivoting
        (:meth:`dense_receptance`).

        Parameters
        ----------
        frequency_hz : numpy.ndarray
            Frequencies [Hz], 1-D, non-negative.
        dofs : sequence of str, optional
            The DOFs wanted (names of :attr:`dof_names`), in that order; default all.

        Returns
        -------
        numpy.ndarray
            Receptances [m/m, rad/m]: a view, ordered (n_freq, n_dof, n_input), of an array stored
            (n_dof, n_input, n_freq) (each DOF's response to each input contiguous over the frequencies).

        References
        ----------
        Report appendix D.2 (the Laplace-transformed equations solved by matrix inversion); G. H. Golub and
        C. F. Van Loan, *Matrix Computations*, 4th ed. (2013), sec. 4.1 (LDL^T) and 11.1 (sparse elimination,
        minimum degree).
        """
        f = np.asarray(frequency_hz, dtype=float)
        if f.ndim != 1 or np.any(~np.isfinite(f)) or np.any(f < 0):
            raise InputError("frequencies must be a 1-D array of non-negative finite values [Hz]")
        unknown = [] if dofs is None else [d for d in dofs if d not in self.dof_names]
        if unknown:
            raise InputError(f"unknown DOF(s) {unknown}; the model has {', '.join(self.dof_names)}")
        self.check_stable()
        omega = 2 * np.pi * f
        nd = self.mass.shape[0]
        wanted = list(range(nd)) if dofs is None else [self.dof_names.index(d) for d in dofs]
        a, rhs = self._entries(omega)
        order = elimination_order(set(a), nd, last=wanted)
        steps, pivots = [], np.empty((nd, f.size), dtype=complex)
        out = np.zeros((len(wanted), len(self.input_names), f.size), dtype=complex)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # flagged below, solved again
            for k, d in enumerate(order):
                pivot = pivots[k] = a.pop((d, d))
                inverse = 1.0 / pivot
                column = {i: a.pop(key) for i in range(nd) if (key := (min(i, d), max(i, d))) in a}
                force = rhs.pop(d, {})
                neighbours = sorted(column)
                for m, i in enumerate(neighbours):
                    ratio = column[i] * inverse
                    for j in neighbours[m:]:
                        _subtract(a, (i, j), ratio * column[j])
                    row = rhs.setdefault(i, {})
                    for c, value in force.items():
                        _subtract(row, c, ratio * value)
                steps.append((d, inverse, column, force))
            # back-substitution for the wanted DOFs, eliminated last: their neighbours are wanted DOFs too
            x: dict[int, dict[int, np.ndarray]] = {}
            for d, inverse, column, force in reversed(steps[len(steps) - len(wanted):]):
                xd = x[d] = {}
                for c in sorted(set(force).union(*(x[j] for j in column))):
                    total = force.get(c)
                    for j, value in column.items():
                        if c in x[j]:
                            term = value * x[j][c]
                            np.subtract(0.0 if total is None else total, term, out=term)
                            total = term
                    xd[c] = np.multiply(total, inverse, out=out[wanted.index(d), c])
        # |A_dd|^2 < (tolerance x bound of its terms)^2, for every pivot at once; a non-finite value makes its sum so
        squares = np.square(pivots.view(float))
        stiffness, damping, inertia = (np.array(terms)[order, None] for terms in self._diagonal_terms())
        size = (stiffness + damping * omega + inertia * omega**2) * PIVOT_TOLERANCE
        doubtful = np.any(squares[:, 0::2] + squares[:, 1::2] < np.square(size, out=size), axis=0)
        doubtful |= ~np.isfinite(out.reshape(-1, f.size).sum(axis=0))
        if np.any(doubtful):
            at = np.flatnonzero(doubtful)
            out[:, :, at] = self.dense_receptance(f[at])[:, wanted, :].transpose(1, 2, 0)
        return out.transpose(2, 0, 1)

    def dense_receptance(self, frequency_hz: np.ndarray) -> np.ndarray:
        """The receptances of :meth:`receptance` by LAPACK: the whole matrices, solved with partial pivoting.

        .. math:: X(\\omega) = A(\\omega)^{-1} F(\\omega)

        Parameters
        ----------
        frequency_hz : numpy.ndarray
            Frequencies [Hz], 1-D, non-negative (not checked: the caller has).

        Returns
        -------
        numpy.ndarray
            Receptances [m/m, rad/m], shape (n_freq, n_dof, n_input); one batched ``numpy.linalg.solve``.

        References
        ----------
        Report appendix D.2.
        """
        omega = 2 * np.pi * np.asarray(frequency_hz, dtype=float)
        nd, ni = self.mass.shape[0], len(self.input_names)
        dynamic = np.zeros((omega.size, nd, nd), dtype=complex)
        forcing = np.zeros((omega.size, nd, ni), dtype=complex)
        for e in self.elements:
            z = e.impedance(omega)[:, None, None]
            dynamic += z * np.outer(e.a, e.a)
            forcing += z * np.outer(e.a, e.b)
        dynamic += -(omega**2)[:, None, None] * self.mass + self.gravity_stiffness
        return np.linalg.solve(dynamic, forcing)

    def _entries(self, omega: np.ndarray) -> tuple[dict, dict]:
        """The non-zero entries of A (i <= j) and of F (DOF -> input -> values) over the frequencies.

        Each element adds its terms in element order, then the inertia and gravity terms are added: the sums
        of the dense assembly (:meth:`dense_receptance`), in the same order, so the same values."""
        a: dict[tuple[int, int], np.ndarray] = {}
        rhs: dict[int, dict[int, np.ndarray]] = {}
        for e in self.elements:
            z = e.impedance(omega)
            dof, inp = e.a.tolist(), e.b.tolist()
            rows = [i for i, value in enumerate(dof) if value != 0.0]
            cols = [c for c, value in enumerate(inp) if value != 0.0]
            for k, i in enumerate(rows):
                for j in rows[k:]:
                    _add(a, (i, j), z, dof[i] * dof[j])
                row = rhs.setdefault(i, {})
                for c in cols:
                    _add(row, c, z, dof[i] * inp[c])
        w2 = omega**2
        for i, j in zip(*np.nonzero(np.triu((self.mass != 0) | (self.gravity_stiffness != 0))), strict=True):
            term = -w2 * self.mass[i, j] + self.gravity_stiffness[i, j]
            key = (int(i), int(j))
            if key in a:
                a[key] += term
            else:
                a[key] = term.astype(complex)
        return a, rhs

    def _diagonal_terms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Bounds on the terms of each diagonal entry of A [SI]: stiffness, damping and inertia per DOF, whose
        :math:`k_d + \\omega c_d + \\omega^2 m_d` bounds their magnitudes, with each element's first stage (a
        series chain's impedance is at most :math:`\\sqrt 2` times any stage's)."""
        stiffness, damping = np.abs(np.diag(self.gravity_stiffness)), np.zeros(self.mass.shape[0])
        for e in self.elements:
            k, c = e.stages[0]
            stiffness = stiffness + e.a**2 * abs(k)
            damping = damping + e.a**2 * abs(c)
        return stiffness.tolist(), damping.tolist(), np.abs(np.diag(self.mass)).tolist()


PIVOT_TOLERANCE = 1e-3
"""Smallest pivot of the elimination in :meth:`LinearSystem.receptance`, relative to the magnitudes of the terms
of its diagonal entry, below which a frequency is solved by LAPACK instead (the elimination's error grows as the
inverse of this ratio)."""


def _add(entries: dict, key, z: np.ndarray, coefficient: float) -> None:
    """entries[key] += coefficient z, or = coefficient z for a new entry (a new array)."""
    if key not in entries:
        entries[key] = z * coefficient
    elif coefficient == 1.0:
        entries[key] += z
    elif coefficient == -1.0:
        entries[key] -= z
    else:
        entries[key] += z * coefficient


def _subtract(entries: dict, key, value: np.ndarray) -> None:
    """entries[key] -= value, or = -value for a new entry (fill-in); ``value`` may be overwritten."""
    if key in entries:
        entries[key] -= value
    else:
        entries[key] = np.subtract(0.0, value, out=value)


def elimination_order(pattern: set[tuple[int, int]], n: int, last: Sequence[int] = ()) -> list[int]:
    """Minimum-degree elimination order of a symmetric sparsity pattern (ties: the lower index first), the DOFs
    ``last`` after all the others.

    Parameters
    ----------
    pattern : set of (int, int)
        Structurally non-zero entries (i, j), i <= j.
    n : int
        Number of DOFs.
    last : sequence of int
        DOFs to eliminate after every other one (in minimum-degree order among themselves).

    Returns
    -------
    list of int
        The DOFs in the order they are eliminated. Each eliminated DOF joins its remaining neighbours into a
        clique (the fill-in of Gaussian elimination).

    References
    ----------
    Golub and Van Loan (2013), sec. 11.1.
    """
    adjacent = {i: set() for i in range(n)}
    for i, j in pattern:
        if i != j:
            adjacent[i].add(j)
            adjacent[j].add(i)
    order, late = [], set(last)
    while adjacent:
        d = min(adjacent, key=lambda k: (k in late, len(adjacent[k]), k))
        neighbours = adjacent.pop(d)
        for i in neighbours:
            adjacent[i] |= neighbours - {i}
            adjacent[i].discard(d)
        order.append(d)
    return order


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
