"""Integration Module (IM) of sec. A.2: the speed-distance trajectory of figure A-7.

The state is the kinetic energy per unit mass, ``v^2 / 2``, integrated in distance with Heun's
method (second order), which is exact for constant acceleration:

.. math:: \\frac{d(v^2/2)}{ds} = \\frac{F(s, v)}{m_e}

1. *Backwards* from the last stop, one pass builds the braking envelope: at every node the lesser
   of the node's speed cap and the braking curve integrated backwards from the node ahead, using
   the same braking effort and resistances that apply forwards (figure A-7, segments CF and BE).
   With coasting enabled (A.1.1 g, "coasting initiation and termination"), the backward curve runs at
   zero effort wherever it lies between ``coast_ratio`` times the local cap and the cap: forwards, the
   train *initiates* coasting where its speed meets that curve (below the cap, or on leaving the cap)
   and *terminates* coasting where the curve has fallen to ``coast_ratio`` times the cap, at which point
   service braking takes over down to the restriction or stop. Where grade would accelerate a coasting
   train the brakes hold its speed. The rule depends only on the speed relative to the local cap, so
   run time and energy vary continuously with ``coast_ratio``.
2. *Forwards* from the first stop at the effort the control philosophy selects (full tractive effort
   up to the acceleration limit); where the forward step would cross the envelope, the exact
   intersection (of the two piecewise-quadratic ``v(s)`` arcs) becomes a node, and the train follows
   the envelope from there (points E and F of figure A-7).

Both passes visit each node once: the work is bounded by the number of nodes. The loops themselves are the
kernels of :mod:`ipeep.tpc.kernels`, run in pure Python or compiled by numba (:mod:`ipeep.tpc.jit` chooses;
both give the same bits).

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.2 and figures A-6, A-7.
.. [2] E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary Differential Equations I*, Springer,
   1993, sec. II.1 (Heun's method).
"""

from __future__ import annotations

from collections.abc import Sequence
from types import SimpleNamespace

import numpy as np

from ipeep.errors import InputError
from ipeep.tpc import jit
from ipeep.tpc.capability import SPEED_TABLE_STEP_M_PER_S, Capability
from ipeep.tpc.kernels import EPS
from ipeep.tpc.profile import place


def _params(cap: Capability) -> tuple[float, int, float, float, float, float]:
    """Scalars of the kernels: inverse table step, last table interval, Davis a, b, c, inverse effective mass."""
    d = cap.davis
    return (1.0 / SPEED_TABLE_STEP_M_PER_S, len(cap.speeds) - 2, d.a_n, d.b_n_s_per_m, d.c_kg_per_m,
            1.0 / cap.effective_mass_kg)


def envelope(nodes: np.ndarray, node_caps: np.ndarray, forces: np.ndarray, cap: Capability,
             coast_ratio: float = 0.0, stations: Sequence[tuple[str, float]] = (), *,
             kernels: SimpleNamespace | None = None) -> tuple[np.ndarray, list[tuple[int, float, float]]]:
    """Braking envelope [m/s] at each node, integrated backwards from the last node (a stop).

    Returns the envelope and the points where a braking curve leaves its cap or coasting gives way to
    braking, as (node index before the point, position [m], speed [m/s]); :func:`insert_brake_starts`
    makes them nodes, so that every step of the trajectory has one uniform acceleration.

    Parameters
    ----------
    nodes : numpy.ndarray
        Head positions [m], increasing.
    node_caps : numpy.ndarray
        Speed cap at each node [m/s] (zero at stops).
    forces : numpy.ndarray
        Grade plus curve resistance at each node [N] (train-length averages).
    cap : Capability
        Brake and resistance tables.
    coast_ratio : float
        0 disables coasting; otherwise the backward curve coasts once it exceeds this fraction of
        the node's cap [-].
    stations : sequence of (str, float)
        Name and position [m] of every station (error messages).
    kernels : types.SimpleNamespace, optional
        The kernels to run (:func:`ipeep.tpc.jit.kernels`; a run passes the ones it uses throughout); default
        those of the policy for ``len(nodes)`` nodes.

    Returns
    -------
    envelope : numpy.ndarray
        Highest speed at each node from which the train can still obey everything ahead [m/s].
    starts : list of (int, float, float)
        Braking-curve departures from a cap and coasting-to-braking switches.

    Raises
    ------
    InputError
        The service brakes cannot bring the train to a stop on the down grade approaching a stop (the
        backward curve cannot rise from zero), naming the place.

    Notes
    -----
    Backwards from node ``i + 1`` (speed ``w``) Heun's step in ``u = v^2/2`` is

    .. math::
        d_1 &= \\min\\left(b,\\; \\frac{F_b(w) + R(w) + F_{g+c}(s_{i+1})}{m_e}\\right), \\qquad
        \\tilde v^2 = w^2 + 2 d_1 \\Delta s \\\\
        d_2 &= \\min\\left(b,\\; \\frac{F_b(\\tilde v) + R(\\tilde v) + F_{g+c}(s_i)}{m_e}\\right), \\qquad
        v_i^2 = w^2 + (d_1 + d_2) \\Delta s

    and the envelope is :math:`\\min(v_i, \\bar v_i)` with the cap :math:`\\bar v_i`. While coasting, the
    brake effort :math:`F_b` is left out (``d = (R + F_{g+c}) / m_e``, where that is positive).

    References
    ----------
    Sec. A.2 and figure A-7 (segments CF and BE computed "backwards") [1]_; Heun's method [2]_.
    """
    n = len(nodes)
    k = kernels or jit.kernels(n)
    inv, last, a, b, c, inv_m = _params(cap)
    s, caps, g, brake = jit.inputs(k, nodes, node_caps, forces, cap.brake)
    env, start_x, start_v = jit.outputs(k, n, 3)
    (start_i,) = jit.outputs(k, n, 1, integer=True)
    fb_min = cap.least_brake_n + a
    count = k.envelope_kernel(s, caps, g, brake, inv, last, a, b, c, inv_m, cap.service_deceleration_m_per_s2,
                              fb_min, float(coast_ratio), env, start_i, start_x, start_v)
    if count < 0:
        i = -count - 1
        ahead = [name for name, x in stations if x >= float(nodes[i + 1]) - 0.5]
        what = f" before {ahead[0]}" if ahead else ""
        raise InputError(f"the service brakes cannot hold the train on the down grade{what}: at "
                         f"{place(float(nodes[i]), stations)}, braking effort and resistance do not overcome the grade")
    index, at, speed = (np.asarray(x[:count])[::-1].tolist() for x in (start_i, start_x, start_v))
    return np.asarray(env, dtype=float), list(zip(index, at, speed, strict=True))


def insert_brake_starts(nodes: np.ndarray, env: np.ndarray, forces: np.ndarray,
                        starts: list[tuple[int, float, float]], *, kernels: SimpleNamespace | None = None
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Add the points where braking curves leave their caps or coasting ends (from :func:`envelope`) as nodes.

    The envelope there is the given speed (the cap, or the coasting-to-braking switch speed); the grade and
    curve force is interpolated linearly between the neighbouring nodes (the integrator's forces; the ledger
    evaluates the profile exactly there).

    Parameters
    ----------
    nodes : numpy.ndarray
        Head positions [m], increasing.
    env : numpy.ndarray
        Envelope at the nodes [m/s].
    forces : numpy.ndarray
        Grade plus curve resistance at the nodes [N].
    starts : list of (int, float, float)
        The braking starts of :func:`envelope`.
    kernels : types.SimpleNamespace, optional
        As :func:`envelope` takes them.

    Returns
    -------
    nodes, env, forces
        With the starts inserted.
    origin : numpy.ndarray
        Index of each returned node among the given ones, -1 for an inserted start.
    """
    if not starts:
        return nodes, env, forces, np.arange(len(nodes))
    table = np.array(starts, dtype=float)  # node indices are far below 2**53: exact as floats
    idx, pos, at = table[:, 0].astype(np.int64) + 1, table[:, 1], table[:, 2]
    keep = (pos > nodes[idx - 1] + EPS) & (pos < nodes[idx] - EPS)
    idx, pos, at = idx[keep], pos[keep], at[keep]
    fat = np.interp(pos, nodes, forces)
    k = kernels or jit.kernels(0)
    if not k.compiled:  # the kernel's numpy twin (a copy either way): one insertion into the stacked columns
        merged = np.insert(np.stack((nodes, env, forces, np.arange(len(nodes), dtype=float))), idx,
                           np.stack((pos, at, fat, np.full(len(idx), -1.0))), axis=1)
        return merged[0], merged[1], merged[2], merged[3].astype(np.int64)
    size = len(nodes) + len(idx)
    out_nodes, out_env, out_forces = jit.outputs(k, size, 3)
    (origin,) = jit.outputs(k, size, 1, integer=True)
    k.merge_kernel(*jit.inputs(k, nodes, env, forces), idx.astype(np.int64), *jit.inputs(k, pos, at, fat),
                   out_nodes, out_env, out_forces, origin)
    return out_nodes, out_env, out_forces, origin


def forward(nodes: np.ndarray, env: np.ndarray, forces: np.ndarray, cap: Capability,
            stations: Sequence[tuple[str, float]] = (), *, kernels: SimpleNamespace | None = None
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Forward pass at full (acceleration-limited) tractive effort, bounded by the envelope.

    Parameters
    ----------
    nodes : numpy.ndarray
        Head positions [m].
    env : numpy.ndarray
        Braking envelope at the nodes [m/s] (:func:`envelope`).
    forces : numpy.ndarray
        Grade plus curve resistance at each node [N].
    cap : Capability
        Effort and resistance tables.
    stations : sequence of (str, float)
        Name and position [m] of every station (error messages name the milepost and the station).
    kernels : types.SimpleNamespace, optional
        As :func:`envelope` takes them.

    Returns
    -------
    positions, speeds : numpy.ndarray
        The trajectory nodes (the input nodes plus every forward/envelope intersection) [m], [m/s].
    source : numpy.ndarray
        For each trajectory node the index of the input node it is, or -1 for an intersection.

    Raises
    ------
    InputError
        The train cannot start at a stop or stalls on a grade (naming the place).

    Notes
    -----
    With :math:`a(s, v) = \\min\\left(a_{max}, (F_t(v) - R(v) - F_{g+c}(s)) / m_e\\right)` the step is

    .. math::
        \\tilde v^2 = v_i^2 + 2 a(s_i, v_i) \\Delta s, \\qquad
        v_{i+1}^2 = v_i^2 + \\left(a(s_i, v_i) + a(s_{i+1}, \\tilde v)\\right) \\Delta s

    and the train follows the envelope where this would exceed it.

    References
    ----------
    Sec. A.2 steps a-f and figures A-6, A-7 [1]_; Heun's method [2]_.
    """
    n = len(nodes)
    k = kernels or jit.kernels(n)
    inv, last, a, b, c, inv_m = _params(cap)
    s, e, g, tractive = jit.inputs(k, nodes, env, forces, cap.tractive)
    out_s, out_v = jit.outputs(k, 2 * n - 1, 2)
    (out_src,) = jit.outputs(k, 2 * n - 1, 1, integer=True)
    count = k.forward_kernel(s, e, g, tractive, inv, last, a, b, c, inv_m, cap.max_acceleration_m_per_s2,
                             out_s, out_v, out_src)
    if count < 0:
        i, stalls = divmod(-count - 1, 2)
        if stalls:
            raise InputError(f"the train stalls on the grade before {place(float(nodes[i + 1]), stations)}: "
                             f"tractive effort cannot hold any speed there")
        raise InputError(f"the train cannot start at {place(float(nodes[i]), stations)}: tractive effort does not "
                         f"overcome resistance and grade there")
    return (np.asarray(out_s[:count], dtype=float), np.asarray(out_v[:count], dtype=float),
            np.asarray(out_src[:count], dtype=np.int64))
