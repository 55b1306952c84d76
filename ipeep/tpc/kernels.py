"""The two loops of the Integration Module (:mod:`ipeep.tpc.integrate`) as plain kernels over flat arrays.

The kernels are written in the subset of Python that numba compiles (floats, ints, indexing, ``math``), and
this module never imports numba: run as they stand they are the pure-Python path; :mod:`ipeep.tpc.jit`
compiles the very same functions (``numba.njit(cache=True)``) for the fast path, so both paths execute one
source and agree bit for bit. They read sequences (lists in the interpreter, arrays when compiled), write
into preallocated output buffers, and report an infeasible case as a negative status instead of raising (the
caller names the place).

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.2 and figures A-6, A-7.
.. [2] E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary Differential Equations I*, Springer, 1993,
   sec. II.1 (Heun's method).
"""

from __future__ import annotations

import math

EPS = 1e-9
"""Shortest step [m] the forward pass splits off at an envelope crossing."""


def table_at(table, x, last):
    """Linear interpolation in an effort table at fractional index ``x`` (held at the last interval).

    Parameters
    ----------
    table : sequence of float
        Effort [N] on the uniform speed grid.
    x : float
        Speed divided by the grid step [-], non-negative.
    last : int
        Index of the last interval's lower end (``len(table) - 2``).

    Returns
    -------
    float
        :math:`T_i + (T_{i+1} - T_i)(x - i)` with :math:`i = \\min(\\lfloor x \\rfloor, last)` [N].
    """
    i = int(x)
    if i > last:
        i = last
    lo = table[i]
    return lo + (table[i + 1] - lo) * (x - i)


def envelope_kernel(s, caps, g, brake, inv, last, a, b, c, inv_m, bmax, fb_min, coast_ratio,
                    env, start_i, start_x, start_v):
    """Backward pass of :func:`ipeep.tpc.integrate.envelope` (same notation and equations).

    Parameters
    ----------
    s, caps, g : sequence of float
        Node positions [m], node caps [m/s], grade plus curve force [N].
    brake : sequence of float
        Service braking effort table [N].
    inv : float
        Inverse of the speed-table step [s/m].
    last : int
        ``len(brake) - 2``.
    a, b, c : float
        Davis coefficients [N], [N s/m], [kg/m].
    inv_m : float
        Inverse effective mass [1/kg].
    bmax : float
        Service deceleration limit [m/s^2].
    fb_min : float
        Least braking effort of the table plus ``a`` [N].
    coast_ratio : float
        Coasting switch as a fraction of the cap [-] (0: no coasting).
    env : mutable sequence of float
        Output: envelope at each node [m/s] (``len(s)``; its last entry must be zero on entry).
    start_i, start_x, start_v : mutable sequences
        Output: node index, position [m] and speed [m/s] of each braking start, in backward order.

    Returns
    -------
    int
        The number of braking starts written, or ``-(i + 1)`` if the brakes cannot hold the train between
        nodes ``i`` and ``i + 1``.
    """
    n = len(s)
    count = 0
    for i in range(n - 2, -1, -1):
        ci = caps[i]
        w = env[i + 1]
        if w >= ci and fb_min + g[i] >= 0.0:
            env[i] = ci
            continue
        ds = s[i + 1] - s[i]
        switch = coast_ratio * ci
        coasting = coast_ratio > 0.0 and w >= switch
        r1 = a + b * w + c * w * w + g[i + 1]
        if coasting:
            d1 = max(r1, 0.0) * inv_m
        else:
            d1 = min(bmax, (table_at(brake, w * inv, last) + r1) * inv_m)
        vp2 = w * w + 2.0 * d1 * ds
        vp = math.sqrt(vp2) if vp2 > 0.0 else 0.0
        r2 = a + b * vp + c * vp * vp + g[i]
        if coasting:
            d2 = max(r2, 0.0) * inv_m
        else:
            d2 = min(bmax, (table_at(brake, vp * inv, last) + r2) * inv_m)
        v2 = w * w + (d1 + d2) * ds
        if coast_ratio > 0.0 and not coasting and v2 > switch * switch > w * w:
            # coasting begins inside this step: brake up to the switch speed, coast the rest of the step
            rc = max(a + b * switch + c * switch * switch + g[i], 0.0)
            x = ds * (switch * switch - w * w) / (v2 - w * w)
            v2 = switch * switch + 2.0 * rc * inv_m * (ds - x)
            if v2 < ci * ci:
                start_i[count] = i
                start_x[count] = s[i + 1] - x
                start_v[count] = switch
                count += 1
        v = math.sqrt(v2) if v2 > 0.0 else 0.0
        if v <= 0.0 < ci:
            return -(i + 1)
        if v >= ci:
            if w < ci and v2 > w * w:
                # the braking curve leaves the cap inside this step: that point becomes a node
                start_i[count] = i
                start_x[count] = s[i + 1] - ds * (ci * ci - w * w) / (v2 - w * w)
                start_v[count] = ci
                count += 1
            v = ci
        env[i] = v
    return count


def forward_kernel(s, env, g, tractive, inv, last, a, b, c, inv_m, amax,
                   out_s, out_v, out_src):
    """Forward pass of :func:`ipeep.tpc.integrate.forward` (same notation and equations).

    Parameters
    ----------
    s, env, g : sequence of float
        Node positions [m], braking envelope [m/s], grade plus curve force [N].
    tractive : sequence of float
        Tractive effort table [N].
    inv, last, a, b, c, inv_m : float
        As in :func:`envelope_kernel`.
    amax : float
        Acceleration limit [m/s^2].
    out_s, out_v : mutable sequences of float
        Output: trajectory positions [m] and speeds [m/s] (room for ``2 len(s) - 1`` nodes).
    out_src : mutable sequence of int
        Output: the input node each output node is, or -1 for an envelope crossing inserted by the pass.

    Returns
    -------
    int
        The number of trajectory nodes written; ``-(2 i + 1)`` if the train cannot start at node ``i``,
        ``-(2 i + 2)`` if it stalls before node ``i + 1``.
    """
    n = len(s)
    out_s[0] = s[0]
    out_v[0] = 0.0
    out_src[0] = 0
    k = 1
    vi = 0.0
    for i in range(n - 1):
        ds = s[i + 1] - s[i]
        e0 = env[i]
        e1 = env[i + 1]
        a1 = min(amax, (table_at(tractive, vi * inv, last) - a - b * vi - c * vi * vi - g[i]) * inv_m)
        if vi <= 0.0 and a1 <= 0.0 and e1 > 0.0:
            return -(2 * i + 1)
        vp2 = vi * vi + 2.0 * a1 * ds
        vp = math.sqrt(vp2) if vp2 > 0.0 else 0.0
        a2 = min(amax, (table_at(tractive, vp * inv, last) - a - b * vp - c * vp * vp - g[i + 1]) * inv_m)
        v2 = vi * vi + (a1 + a2) * ds
        e1sq = e1 * e1
        if v2 <= e1sq:
            if v2 <= 0.0 and e1 > 0.0:
                return -(2 * i + 2)
            vi = math.sqrt(v2) if v2 > 0.0 else 0.0
        else:
            v0sq = vi * vi
            e0sq = e0 * e0
            if v0sq < e0sq - EPS:
                # The acceleration varies linearly over the step (a1 -> a2, as grade and effort do), so
                # v^2 = v0^2 + 2 a1 x + (a2 - a1) x^2 / ds; it meets the envelope e^2 = e0^2 + ke x where
                # qa x^2 + qb x + qc = 0. The form -2 qc / (qb + sqrt(disc)) is the crossing inside the step
                # for either sign of qa and tends to -qc / qb as qa -> 0.
                ke = (e1sq - e0sq) / ds
                qa = (a2 - a1) / ds
                qb = 2.0 * a1 - ke
                qc = v0sq - e0sq
                x = -2.0 * qc / (qb + math.sqrt(max(qb * qb - 4.0 * qa * qc, 0.0)))
                if EPS < x < ds - EPS:
                    out_s[k] = s[i] + x
                    out_v[k] = math.sqrt(e0sq + ke * x)
                    out_src[k] = -1
                    k += 1
            vi = e1
        out_s[k] = s[i + 1]
        out_v[k] = vi
        out_src[k] = i + 1
        k += 1
    return k


BLOCK = 64
"""Steps summed into a partial sum before it is added to the run's total (:func:`flush`)."""


def flush(part, sums):
    """Add the partial sums ``part`` to the totals ``sums`` and clear them.

    Summing each block of :data:`BLOCK` steps apart and then the blocks keeps the round-off of a sum of ``n``
    positive terms near :math:`(B + n / B)\\,\\epsilon` rather than the :math:`n \\epsilon` of one running sum (the
    ledger's totals agree with numpy's pairwise sums to about 1e-15, and the ledger closes to round-off).

    Parameters
    ----------
    part, sums : mutable sequences of float
        Partial sums of the current block and the totals, of one length.
    """
    for j in range(len(part)):
        sums[j] += part[j]
        part[j] = 0.0


STEP_DT, STEP_ROLLING, STEP_AERO, STEP_CURVE, STEP_TRACTION = range(5)
"""Indices of the sums :func:`steps_kernel` accumulates: time [s], rolling, aerodynamic, curve and wheel traction
work [J]."""
STEP_SUMS = 5

(FLOW_LINE_IN, FLOW_LINE_OUT, FLOW_PC_TRACTION, FLOW_MOTOR_TRACTION, FLOW_GEAR_TRACTION, FLOW_PC_BRAKING,
 FLOW_MOTOR_BRAKING, FLOW_GEAR_BRAKING, FLOW_RESISTORS, FLOW_REFUSED, FLOW_FRICTION, FLOW_ELECTRIC, FLOW_CHARGE_LOSS,
 FLOW_DELIVER_LOSS) = range(14)
"""Indices of the sums :func:`flows_kernel` accumulates [J]: line energy drawn and returned, traction losses
(power conditioner, motor, gear), braking losses (same), brake resistors, regeneration refused, friction brakes,
electric brake at the wheel, storage losses charging and delivering."""
FLOW_SUMS = 14


def steps_kernel(s, v, grade_n, curve_n, tractive, brake, electric_table, inv, last, a, b, c, m_eff, proportional,
                 tolerance, dt, vm, acceleration, effort, traction, electric, friction, frac, part, sums, bad):
    """Per-step mechanics of the ledger (:func:`ipeep.tpc.ledger.ledger`): work, effort, brake split, effort fraction.

    Each step between nodes ``i`` and ``i + 1`` has :math:`v^2` linear in distance, so with the resistances
    averaged by the trapezoidal rule the work at the wheels and the control effort are

    .. math:: W = \\tfrac12 m_e (v_1^2 - v_0^2) + (a + b \\bar v)\\Delta s + \\tfrac12 c (v_0^2 + v_1^2)\\Delta s
              + \\bar F_{curve} \\Delta s + \\bar F_{grade} \\Delta s, \\qquad F_c = W / \\Delta s

    with :math:`\\Delta t = 2 \\Delta s / (v_0 + v_1)`. Braking work :math:`\\max(-W, 0)` goes to the electric
    brake up to its effort at the mean speed (or in proportion of electric to service effort), the rest to the
    friction brake.

    Parameters
    ----------
    s, v, grade_n, curve_n : sequence of float
        Node positions [m], speeds [m/s], grade and curve resistance [N] (``n + 1`` nodes).
    tractive, brake, electric_table : sequence of float
        Tractive, service braking and electric braking effort tables [N] on the uniform speed grid.
    inv, last : float, int
        Inverse table step [s/m] and ``len(table) - 2`` (:func:`table_at`).
    a, b, c : float
        Davis coefficients [N], [N s/m], [kg/m].
    m_eff : float
        Effective mass [kg].
    proportional : bool
        Electric and friction brakes share braking in proportion (else the electric brake first).
    tolerance : float
        Relative margin by which an effort may exceed the tables before a step is refused [-].
    dt, vm, acceleration, effort, traction, electric, friction, frac : mutable sequences of float
        Output per step: time [s], mean speed [m/s], acceleration [m/s^2], control effort [N], traction work
        [J], electric and friction braking work [J], effort as a fraction of the available one [-].
    part, sums : mutable sequences of float
        Zeros on entry (length :data:`STEP_SUMS`); on return ``sums`` holds the sums indexed by ``STEP_*``
        (:func:`flush`).
    bad : mutable sequence of int
        Output: first step needing more tractive effort, and first step needing more braking effort, than the
        tables give (-1 for none).

    Returns
    -------
    int
        The number of steps.
    """
    n = len(s) - 1
    bad[0] = -1
    bad[1] = -1
    for i in range(n):
        ds = s[i + 1] - s[i]
        v0 = v[i]
        v1 = v[i + 1]
        mean = 0.5 * (v0 + v1)
        step_t = 2.0 * ds / max(v0 + v1, 1e-300)
        rolling = (a + b * mean) * ds
        aero = c * 0.5 * (v0 * v0 + v1 * v1) * ds
        curve = 0.5 * (curve_n[i] + curve_n[i + 1]) * ds
        grade = 0.5 * (grade_n[i] + grade_n[i + 1]) * ds
        work = 0.5 * m_eff * (v1 * v1 - v0 * v0) + rolling + aero + curve + grade
        f = work / ds
        x0 = v0 * inv
        x1 = v1 * inv
        xm = mean * inv
        if bad[0] < 0 and f > max(table_at(tractive, x0, last), table_at(tractive, x1, last)) * (1.0 + tolerance) + 1.0:
            bad[0] = i
        if bad[1] < 0 and -f > max(table_at(brake, x0, last), table_at(brake, x1, last)) * (1.0 + tolerance) + 1.0:
            bad[1] = i
        pull = max(work, 0.0)
        braking = max(-work, 0.0)
        available = table_at(electric_table, xm, last) * ds
        if proportional:
            service = table_at(brake, xm, last)
            share = available / (service * ds) if service > 0.0 else 0.0
            e = braking * min(max(share, 0.0), 1.0)
        else:
            e = min(braking, available)
        if work > 0.0:
            full = table_at(tractive, xm, last)
            frac[i] = f / full if full > 0.0 else 0.0
        else:
            frac[i] = e / available if available > 0.0 else 0.0
        dt[i] = step_t
        vm[i] = mean
        acceleration[i] = (v1 * v1 - v0 * v0) / (2.0 * ds)
        effort[i] = f
        traction[i] = pull
        electric[i] = e
        friction[i] = braking - e
        part[STEP_DT] += step_t
        part[STEP_ROLLING] += rolling
        part[STEP_AERO] += aero
        part[STEP_CURVE] += curve
        part[STEP_TRACTION] += pull
        if i % BLOCK == BLOCK - 1:
            flush(part, sums)
    flush(part, sums)
    return n


def flows_kernel(traction, electric, friction, dt, eta_g, eta_m, eta_p, receptivity, aux_w, regenerative,
                 resistors_fitted, storage, capacity, limit_w, eta_c, eta_d, stored, line, propulsion, drive,
                 motor_in, part, sums):
    """Energy flows of each step from the wheels to the line (:func:`ipeep.tpc.ledger.ledger`, same notation).

    Traction work passes the gear, motors and power conditioner, :math:`E_{pc,in} = (W_t / (\\eta_g \\eta_m)
    - E_{deliver}) / \\eta_p`; electric braking work comes back, :math:`E_{pc,out} = (W_e \\eta_g \\eta_m - E_{charge}
    - E_{res}) \\eta_p`, and the line gives :math:`E_{line} = E_{pc,in} + P_{aux} \\Delta t - E_{pc,out}`. On-board
    storage charges from braking and delivers in traction within its power limit and capacity; on a regenerative
    train the supply refuses :math:`(1 - r)` of the surplus after the auxiliaries, which goes to the resistors
    (:math:`E_{res} = E_{ref} / \\eta_p`) or back to the friction brake (:math:`E_{ref} / (\\eta_g \\eta_m
    \\eta_p)` at the wheel).

    Parameters
    ----------
    traction : sequence of float
        Traction work per step [J].
    electric, friction : mutable sequences of float
        Electric and friction braking work per step [J]; updated where refused regeneration moves to the friction
        brake.
    dt : sequence of float
        Step times [s].
    eta_g, eta_m, eta_p : sequence of float
        Gear, motor and power-conditioner efficiency of each step [-].
    receptivity : sequence of float
        Fraction of the regenerated surplus the supply accepts on each step [-].
    aux_w : float
        Auxiliary power [W].
    regenerative, resistors_fitted, storage : bool
        Regenerative electric brake; brake resistors fitted; on-board storage fitted.
    capacity, limit_w, eta_c, eta_d, stored : float
        Storage capacity [J], power limit [W], charge and discharge efficiency [-], energy stored at the start [J].
    line, propulsion, drive, motor_in : mutable sequences of float
        Output per step: line energy [J] (negative returned), energy through the power conditioner [J],
        traction energy at the dc link from the line [J] (after storage) and motor input [J].
    part, sums : mutable sequences of float
        Zeros on entry (length :data:`FLOW_SUMS`); on return ``sums`` holds the sums indexed by ``FLOW_*``
        (:func:`flush`).

    Returns
    -------
    float
        The energy stored at the end [J] (``stored`` without storage).
    """
    n = len(dt)
    e = stored
    for i in range(n):
        g = eta_g[i]
        m = eta_m[i]
        p = eta_p[i]
        step = dt[i]
        gear_in = traction[i] / g
        into_motor = gear_in / m
        charge = 0.0
        deliver = 0.0
        if storage:
            limit = limit_w * step
            spare = electric[i] * g * m
            if spare > 0.0:
                charge = min(spare, limit, max(capacity - e, 0.0) / eta_c)
                e = min(e + charge * eta_c, capacity)
            elif into_motor > 0.0:
                deliver = min(into_motor, limit, e * eta_d)
                e = max(e - deliver / eta_d, 0.0)
        pc_in = (into_motor - deliver) / p
        resistors = 0.0
        refused = 0.0
        eb = electric[i]
        fb = friction[i]
        if regenerative:
            surplus = max((eb * g * m - charge) * p - aux_w * step - pc_in, 0.0)
            refused = (1.0 - receptivity[i]) * surplus
            if resistors_fitted:
                resistors = refused / p
            else:
                cut = refused / (g * m * p)
                eb = eb - cut
                fb = fb + cut
        gear_out = eb * g
        motor_out = gear_out * m
        if not regenerative:
            resistors = motor_out - charge
        pc_out = (motor_out - charge - resistors) * p
        energy = pc_in + aux_w * step - pc_out
        electric[i] = eb
        friction[i] = fb
        line[i] = energy
        propulsion[i] = pc_in - pc_out
        drive[i] = into_motor - deliver
        motor_in[i] = into_motor
        if energy > 0.0:
            part[FLOW_LINE_IN] += energy
        elif energy < 0.0:
            part[FLOW_LINE_OUT] -= energy
        part[FLOW_PC_TRACTION] += pc_in - (into_motor - deliver)
        part[FLOW_MOTOR_TRACTION] += into_motor - gear_in
        part[FLOW_GEAR_TRACTION] += gear_in - traction[i]
        part[FLOW_PC_BRAKING] += motor_out - charge - resistors - pc_out
        part[FLOW_MOTOR_BRAKING] += gear_out - motor_out
        part[FLOW_GEAR_BRAKING] += eb - gear_out
        part[FLOW_RESISTORS] += resistors
        part[FLOW_REFUSED] += refused
        part[FLOW_FRICTION] += fb
        part[FLOW_ELECTRIC] += eb
        part[FLOW_CHARGE_LOSS] += charge * (1.0 - eta_c)
        part[FLOW_DELIVER_LOSS] += deliver * (1.0 / eta_d - 1.0)
        if i % BLOCK == BLOCK - 1:
            flush(part, sums)
    flush(part, sums)
    return e


POWER_REACTIVE, POWER_APPARENT, POWER_ACTIVE = range(3)
"""Indices of the sums :func:`power_kernel` accumulates over the ac steps: reactive [var s], apparent [VA s] and
real energy [J] (its magnitude)."""
POWER_SUMS = 3


def power_kernel(dt, line, propulsion, ac, tan_phi, q_aux, part, sums):
    """Complex power of the ac steps (:func:`ipeep.tpc.ledger.ledger`; the formula of
    :func:`ipeep.tpc.supply.complex_power`).

    On step ``i`` with real power :math:`P = E_{line} / \\Delta t` at the pantograph and :math:`P_{prop} =
    E_{prop} / \\Delta t` through the converters, :math:`Q = |P_{prop}| \\tan\\varphi + Q_{aux}` and
    :math:`S = \\sqrt{P^2 + Q^2}`.

    Parameters
    ----------
    dt, line, propulsion : sequence of float
        Per step: time [s], line energy [J], energy through the power conditioner [J].
    ac : sequence of float
        1.0 on a step of an ac section, 0.0 elsewhere (those steps are left out).
    tan_phi : float
        :math:`\\tan(\\arccos \\mathrm{pf})` of the propulsion converters [-].
    q_aux : float
        Reactive load of the auxiliaries [var].
    part, sums : mutable sequences of float
        Zeros on entry (length :data:`POWER_SUMS`); on return ``sums`` holds :math:`\\sum Q \\Delta t`,
        :math:`\\sum S \\Delta t` and :math:`\\sum |E_{line}|` (indexed by ``POWER_*``; blocks of :data:`BLOCK`
        ac steps, :func:`flush`).

    Returns
    -------
    float
        The highest apparent power of the ac steps [VA] (0.0 if there are none).
    """
    peak = 0.0
    j = 0
    for i in range(len(dt)):
        if ac[i] > 0.0:
            step = dt[i]
            p = line[i] / step
            q = abs(propulsion[i] / step) * tan_phi + q_aux
            s = math.sqrt(p * p + q * q)
            part[POWER_REACTIVE] += q * step
            part[POWER_APPARENT] += s * step
            part[POWER_ACTIVE] += abs(line[i])
            if s > peak:
                peak = s
            if j % BLOCK == BLOCK - 1:
                flush(part, sums)
            j += 1
    flush(part, sums)
    return peak


def trajectory_kernel(s, v, dt, line, acceleration, effort, dwell, aux_w, position, time, speed, accel, force,
                      power, energy):
    """The trajectory's columns with the dwells inserted (:meth:`ipeep.tpc.run._Setup._trajectory`).

    A node with a dwell appears twice (arrival, departure) with a dwell segment between them at zero
    acceleration and effort and the auxiliary power; time and net line energy are running sums of the
    segments, power is each segment's energy over its time.

    Parameters
    ----------
    s, v : sequence of float
        Node positions [m] and speeds [m/s].
    dt, line, acceleration, effort : sequence of float
        Per step: time [s], line energy [J], acceleration [m/s^2], control effort [N].
    dwell : sequence of float
        Dwell at each node [s] (zero where none).
    aux_w : float
        Auxiliary power [W].
    position, time, speed, accel, force, power, energy : mutable sequences of float
        Output columns (``len(s)`` plus the number of dwells): [m], [s], [m/s], [m/s^2], [N], [W], [J].

    Returns
    -------
    int
        The number of rows written.
    """
    n = len(s)
    k = 0
    t = 0.0
    e = 0.0
    for i in range(n):
        position[k] = s[i]
        speed[k] = v[i]
        time[k] = t
        energy[k] = e
        wait = dwell[i]
        if wait > 0.0:
            drawn = aux_w * wait
            accel[k] = 0.0
            force[k] = 0.0
            power[k] = drawn / wait
            t += wait
            e += drawn
            k += 1
            position[k] = s[i]
            speed[k] = v[i]
            time[k] = t
            energy[k] = e
        if i < n - 1:
            step = dt[i]
            accel[k] = acceleration[i]
            force[k] = effort[i]
            power[k] = line[i] / step if step > 0.0 else line[i] / 1.0
            t += step
            e += line[i]
        else:
            accel[k] = 0.0
            force[k] = 0.0
            power[k] = 0.0
        k += 1
    return k


def merge_kernel(nodes, env, forces, idx, pos, at, fat, out_nodes, out_env, out_forces, origin):
    """Insert points into the node columns (:func:`ipeep.tpc.integrate.insert_brake_starts`): a copy, no arithmetic.

    Parameters
    ----------
    nodes, env, forces : sequence of float
        Node positions [m], envelope [m/s], grade plus curve force [N].
    idx : sequence of int
        For each inserted point (increasing) the node it goes before.
    pos, at, fat : sequence of float
        Position [m], envelope [m/s] and force [N] of each inserted point.
    out_nodes, out_env, out_forces : mutable sequences of float
        Output columns (``len(nodes) + len(idx)``).
    origin : mutable sequence of int
        Output: the input node of each output node, -1 for an inserted point.

    Returns
    -------
    int
        The number of output nodes.
    """
    n = len(nodes)
    m = len(idx)
    k = 0
    j = 0
    for i in range(n):
        while j < m and idx[j] == i:
            out_nodes[k] = pos[j]
            out_env[k] = at[j]
            out_forces[k] = fat[j]
            origin[k] = -1
            k += 1
            j += 1
        out_nodes[k] = nodes[i]
        out_env[k] = env[i]
        out_forces[k] = forces[i]
        origin[k] = i
        k += 1
    return k
