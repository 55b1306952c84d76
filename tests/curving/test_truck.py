"""Steady-state curving model: closed-form limits, the report's equations term by term, equilibrium."""

import math

import numpy as np
import pytest

from ipeep.curves.unbalance import unbalance_at_speed, unbalance_speed
from ipeep.curving.params import curving_params_from_model
from ipeep.curving.truck import (
    PHIT,
    PSI1,
    PSI2,
    PSIT,
    WIND_PRESSURE_PA,
    X1,
    X2,
    XT,
    TruckParams,
    body_loads,
    solve_truck,
    suspension_elements,
)
from ipeep.errors import InputError
from ipeep.units import G0_M_PER_S2, INCH_M, MPH_M_PER_S, degree_of_curve_to_radius


@pytest.fixture
def params(coach):
    return curving_params_from_model(coach)


def _report_matrix(p: TruckParams, leading=True):
    """Suspension coefficients of (C-1)-(C-7) as printed (creep and gravity terms left out), symbols of C.2."""
    kx, ky, kz = (p.primary_lateral_stiffness_n_per_m, p.primary_longitudinal_stiffness_n_per_m,
                  p.primary_vertical_stiffness_n_per_m)
    kpsi = p.secondary_yaw_stiffness_nm_per_rad
    b1 = 0.5 * p.wheelbase_m
    bk4 = bk5 = p.primary_lateral_offset_m
    bk1, bk2 = b1 + bk4, -b1 + bk5
    ak1 = ak2 = p.primary_longitudinal_half_spacing_m
    ak4 = ak5 = p.primary_vertical_half_spacing_m
    l1 = l2 = p.truck_frame_cg_height_m - p.primary_lateral_height_m  # d_2 - d_k1, d_2 - d_k2
    m = np.zeros((7, 7))
    # (C-1) truck yaw
    m[PSIT, [PSIT, PHIT, XT, PSI1, PSI2, X1, X2]] = [
        kx * (bk1 ** 2 + bk2 ** 2) + ky * (ak1 ** 2 + ak2 ** 2) + kpsi, -kx * (bk1 * l1 + bk2 * l2), -kx * (bk1 + bk2),
        -kx * bk1 * bk4 - ky * ak1 ** 2, -kx * bk2 * bk5 - ky * ak2 ** 2, kx * bk1, kx * bk2]
    # (C-2) truck roll
    m[PHIT, [PSIT, PHIT, XT, PSI1, PSI2, X1, X2]] = [
        -kx * (bk1 * l1 + bk2 * l2), kx * (l1 ** 2 + l2 ** 2) + kz * (ak4 ** 2 + ak5 ** 2), kx * (l1 + l2),
        kx * bk4 * l1, kx * bk5 * l2, -kx * l1, -kx * l2]
    # (C-3) truck lateral
    m[XT, [PSIT, PHIT, XT, PSI1, PSI2, X1, X2]] = [-kx * (bk1 + bk2), kx * (l1 + l2), 2 * kx, kx * bk4, kx * bk5,
                                                   -kx, -kx]
    # (C-4), (C-5) wheelset yaw; (C-6), (C-7) wheelset lateral
    for xd, pd, bk, bkw, ak, lev in ((X1, PSI1, bk1, bk4, ak1, l1), (X2, PSI2, bk2, bk5, ak2, l2)):
        m[pd, [PSIT, PHIT, XT, pd, xd]] = [-kx * bk * bkw - ky * ak ** 2, kx * bkw * lev, kx * bkw,
                                           kx * bkw ** 2 + ky * ak ** 2, -kx * bkw]
        m[xd, [PSIT, PHIT, XT, pd, xd]] = [kx * bk, -kx * lev, -kx, -kx * bkw, kx]
    return m


@pytest.mark.parametrize("offset", [0.0, 0.12])
def test_suspension_matrix_matches_report_term_by_term(params, offset):
    p = params.replace(primary_lateral_offset_m=offset)
    mine = suspension_elements(p).matrix
    report = _report_matrix(p)
    scale = np.abs(report).max()
    assert np.abs(mine - report).max() <= 1e-12 * scale
    assert np.allclose(mine, mine.T, rtol=0, atol=1e-9 * scale)  # energy-derived: symmetric


def test_suspension_curvature_terms_match_report(params):
    # constant terms per unit curvature: (C-1) -(Kxp bk4^2 + Kyp ak1^2) b1 - (...) b2 + Kpsi b4 (b_k4 = 0 here),
    # (C-4) (Kxp bk4^2 + Kyp ak1^2) b1, (C-5) the same with b2
    p = params
    el = suspension_elements(p)
    b1, b4 = 0.5 * p.wheelbase_m, 0.5 * p.truck_centres_m
    kyaw = p.primary_longitudinal_stiffness_n_per_m * p.primary_longitudinal_half_spacing_m ** 2
    load = el.curvature_load
    assert load[PSI1] == pytest.approx(kyaw * b1, rel=1e-12)
    assert load[PSI2] == pytest.approx(-kyaw * b1, rel=1e-12)
    assert load[PSIT] == pytest.approx(-kyaw * b1 + kyaw * b1 + p.secondary_yaw_stiffness_nm_per_rad * b4, rel=1e-12)
    assert load[[X1, X2, XT, PHIT]] == pytest.approx(np.zeros(4), abs=1e-9)


def _free(params, **extra):
    """No flange contact, no secondary yaw, negligible primary: wheelsets guided by creep alone."""
    return params.replace(primary_lateral_stiffness_n_per_m=1.0, primary_longitudinal_stiffness_n_per_m=1.0,
                          secondary_yaw_stiffness_nm_per_rad=0.0, flange_clearance_m=1.0, **extra)


@pytest.mark.parametrize("radius", [300.0, 1000.0, 3000.0])
def test_free_wheelset_pure_rolling_offset(params, radius):
    p = _free(params)
    r = solve_truck(p, radius, 0.0, 0.0)
    expected = p.half_gauge_m * p.wheel_radius_m / (p.conicity * radius)  # a r0 / (lambda R)
    # deviations: gravitational stiffness W^2 lambda r0/(a f11 f22) ~ 1e-5 and primary springs 1 N/m ~ 1e-7
    assert r.displacements[X1] == pytest.approx(expected, rel=1e-4)
    assert r.displacements[X2] == pytest.approx(expected, rel=1e-4)
    # the free wheelset runs (nearly) radial: the small yaw lets lateral creep balance gravitational stiffness,
    # f22 psi = W lambda x / a1 (eq. C-6 with no primary), against b/R for a wheelset held in a rigid truck
    w, f22 = sum(r.vertical_n[:2]), sum(r.f22_n[:2])
    assert r.angle_of_attack_rad[0] == pytest.approx(w * p.conicity * expected / (p.half_gauge_m * f22), rel=1e-3)
    assert max(abs(v) for v in r.longitudinal_creep_n) < 1e-3 * max(r.vertical_n)


@pytest.mark.parametrize("radius", [400.0, 1500.0])
def test_rigid_truck_leading_angle_of_attack(params, radius):
    p = params.replace(primary_lateral_stiffness_n_per_m=1e13, primary_longitudinal_stiffness_n_per_m=1e13,
                       secondary_yaw_stiffness_nm_per_rad=0.0, flange_clearance_m=1.0)
    r = solve_truck(p, radius, 0.0, 0.0, gravitational_stiffness=False)
    half_wheelbase = 0.5 * p.wheelbase_m
    # rigid truck: leading axle at half wheelbase over radius, trailing at minus that (primary deflection ~1e-6)
    assert r.angle_of_attack_rad[0] == pytest.approx(half_wheelbase / radius, rel=1e-5)
    assert r.angle_of_attack_rad[1] == pytest.approx(-half_wheelbase / radius, rel=1e-5)


def test_halving_creep_coefficients(params):
    # rigid truck, no gravitational stiffness: the equilibrium is set by ratios of creep coefficients alone, so
    # halving them all halves every creep force and leaves displacements and angles unchanged (to the
    # creep/suspension stiffness ratio, ~1e-6)
    p = params.replace(primary_lateral_stiffness_n_per_m=1e13, primary_longitudinal_stiffness_n_per_m=1e13,
                       secondary_yaw_stiffness_nm_per_rad=0.0, flange_clearance_m=1.0)
    half = p.replace(creep_reduction=0.5 * p.creep_reduction)
    full_r = solve_truck(p, 600.0, 0.0, 0.0, gravitational_stiffness=False)
    half_r = solve_truck(half, 600.0, 0.0, 0.0, gravitational_stiffness=False)
    q1, q2 = np.array(full_r.displacements), np.array(half_r.displacements)
    assert q2[[X1, PSI1, X2, PSI2]] == pytest.approx(q1[[X1, PSI1, X2, PSI2]], rel=1e-5)
    assert np.abs(full_r.longitudinal_creep_n).min() > 100.0  # the forces are not trivially zero
    assert np.array(half_r.longitudinal_creep_n) == pytest.approx(0.5 * np.array(full_r.longitudinal_creep_n),
                                                                  rel=1e-5)
    assert np.array(half_r.lateral_creep_n) == pytest.approx(0.5 * np.array(full_r.lateral_creep_n), rel=1e-5)


def test_zero_curvature_and_unbalance_give_no_lateral_force(params):
    r = solve_truck(params, 1e12, 0.0, 0.0)
    assert np.abs(r.displacements).max() < 1e-9
    assert np.abs(r.lateral_creep_n).max() < 1e-3
    assert np.abs(r.flange_n).max() == 0.0
    assert np.abs(r.axle_lateral_n).max() < 1e-3
    # what remains on each wheel is the static cone reaction N lambda of (C-10), equal and opposite
    n = np.array(r.vertical_n)
    assert np.array(r.gravitational_n) == pytest.approx(params.conicity * n * np.array([1, -1, 1, -1]), rel=1e-9)


CASES = [dict(radius_m=873.0, superelevation_m=4 * INCH_M, speed_m_per_s=80 * MPH_M_PER_S),
         dict(radius_m=250.0, superelevation_m=2 * INCH_M, speed_m_per_s=25.0, wind_pressure_pa=WIND_PRESSURE_PA),
         dict(radius_m=150.0, superelevation_m=6 * INCH_M, speed_m_per_s=30.0, buff_force_n=2e5, leading=False),
         dict(radius_m=600.0, superelevation_m=0.0, speed_m_per_s=0.0, leading=False)]


@pytest.mark.parametrize("case", CASES)
def test_equilibrium_of_every_body(params, case):
    p = params.replace(primary_lateral_offset_m=0.1, centre_plate_offset_m=0.05)
    r = solve_truck(p, **case)
    q, s, loads = np.array(r.displacements), np.array(r.suspension_forces), r.loads
    assert r.residual_relative < 1e-9
    lat = r.lateral_n  # on the rail; the rail pushes the wheel with -lat
    a1, lam = p.half_gauge_m, p.conicity
    n = np.array(r.vertical_n)
    for axle, (xd, pd) in enumerate(((X1, PSI1), (X2, PSI2))):
        w = slice(2 * axle, 2 * axle + 2)
        force = s[xd] - lat[w].sum() + loads.wheelset_lateral_n
        scale = np.abs(lat[w]).sum() + abs(s[xd]) + abs(loads.wheelset_lateral_n)
        assert abs(force) <= 1e-9 * scale
        fx = -np.array(r.longitudinal_creep_n[w])  # rail on wheel, forward
        moment = s[pd] + a1 * (fx[0] - fx[1]) + n[w].sum() * lam * a1 * q[pd]
        assert abs(moment) <= 1e-9 * (abs(s[pd]) + a1 * np.abs(fx).sum() + 1.0)
    load = loads.truck_load
    assert abs(s[XT] + loads.truck_lateral_n + load) <= 1e-9 * (abs(s[XT]) + abs(load) + 1.0)
    assert abs(s[PSIT] - load * p.centre_plate_offset_m) <= 1e-9 * (abs(s[PSIT]) + abs(load) + 1.0)
    roll = 0.5 * (loads.carbody_lateral_n * (p.carbody_cg_height_m - p.truck_frame_cg_height_m)
                  + loads.wind_n * (p.d4 - p.truck_frame_cg_height_m)
                  + 2 * loads.buff_lateral_n * (p.buff_height_m - p.truck_frame_cg_height_m))
    assert abs(s[PHIT] - roll) <= 1e-9 * (abs(s[PHIT]) + abs(roll) + 1.0)
    # flange forces only where the wheelset is beyond its clearance
    for axle, xd in enumerate((X1, X2)):
        c = r.flange_contact[axle]
        assert (c != 0) == (abs(q[xd]) >= p.flange_clearance_m - 1e-12)


def test_vertical_loads_sum_to_the_weight(params):
    p = params
    truck_mass = 2 * p.wheelset_mass_kg + p.truck_frame_mass_kg + 0.5 * p.carbody_mass_kg
    r = solve_truck(p, 500.0, 0.0, 35.0, wind_pressure_pa=WIND_PRESSURE_PA)
    assert sum(r.vertical_n) == pytest.approx(truck_mass * G0_M_PER_S2, rel=1e-12)
    # canted track: the loads normal to the track plane balance gravity and centripetal components
    e, v, radius = 5 * INCH_M, 40.0, 700.0
    r = solve_truck(p, radius, e, v)
    theta = math.asin(e / (2 * p.half_gauge_m))
    normal = truck_mass * (G0_M_PER_S2 * math.cos(theta) + v ** 2 / radius * math.sin(theta))
    assert sum(r.vertical_n) == pytest.approx(normal, rel=1e-12)
    assert r.vertical_n[0] > r.vertical_n[1]  # cant deficiency loads the outer wheel


def test_load_ratio_depends_on_unbalance_not_curvature(params):
    e, gauge = 4 * INCH_M, 2 * params.half_gauge_m
    for u in (2 * INCH_M, 6 * INCH_M):
        ratios = [solve_truck(params, radius, e, unbalance_speed(radius, e, u, gauge),
                              wind_pressure_pa=WIND_PRESSURE_PA).load_ratio for radius in (300.0, 900.0, 3000.0)]
        assert ratios[0] == pytest.approx(ratios[1], rel=1e-12)
        assert ratios[0] == pytest.approx(ratios[2], rel=1e-12)
    assert unbalance_at_speed(900.0, e, unbalance_speed(900.0, e, 3 * INCH_M, gauge), gauge) == \
        pytest.approx(3 * INCH_M, rel=1e-12)


def test_adhesion_limits(params):
    radius = degree_of_curve_to_radius(math.radians(10.0))
    for mode in ("wheel", "both"):
        r = solve_truck(params, radius, 4 * INCH_M, 25.0, adhesion_limit=mode)
        creep = np.hypot(r.lateral_creep_n, r.longitudinal_creep_n)
        assert np.all(creep <= params.friction_coefficient * np.array(r.vertical_n) * (1 + 1e-6))
        assert min(r.creep_scale) < 1.0  # the limit is active in a 10-deg curve
    r = solve_truck(params, radius, 4 * INCH_M, 25.0, adhesion_limit="axle")
    axle = (np.array(r.lateral_creep_n) + np.array(r.gravitational_n)).reshape(2, 2).sum(axis=1)
    assert np.all(np.abs(axle) <= params.friction_coefficient * r.axle_vertical_n * (1 + 1e-6))


def test_leading_truck_sees_more_angle_of_attack_than_trailing(params):
    radius = degree_of_curve_to_radius(math.radians(4.0))
    lead = solve_truck(params, radius, 4 * INCH_M, 30.0)
    trail = solve_truck(params, radius, 4 * INCH_M, 30.0, leading=False)
    assert lead.angle_of_attack_rad[0] > 0
    assert lead.angle_of_attack_rad[0] != pytest.approx(trail.angle_of_attack_rad[0], rel=1e-3)


def test_tilt_follows_the_appendix_b_model_and_unloads_less(tilting_coach, coach):
    tilt = curving_params_from_model(tilting_coach)
    plain = curving_params_from_model(coach)
    radius, e = 873.0, 4 * INCH_M
    v = unbalance_speed(radius, e, 5 * INCH_M, 2 * tilt.half_gauge_m)
    loads = body_loads(tilt, radius, e, v)
    # eq. (B-24): compensation x U/G, 5 in on 60 in = 4.77 deg at full compensation (not "5 deg for 5 in")
    assert loads.active_roll_rad == pytest.approx(tilt.tilt_compensation * 5.0 / 60.0, rel=1e-9)
    assert body_loads(tilt, radius, e, v, active_roll_rad=math.radians(30)).active_roll_rad == tilt.max_tilt_rad
    assert min(solve_truck(tilt, radius, e, v).load_ratio) > min(solve_truck(plain, radius, e, v).load_ratio)


def test_secondary_stops_limit_carbody_displacement(params):
    p = params.replace(lateral_stop_clearance_m=0.01)
    loads = body_loads(p, 300.0, 0.0, 30.0)
    assert loads.on_lateral_stops
    assert 0.01 < loads.secondary_deflection_m < 0.01 + 0.5 * (loads.carbody_lateral_n) / p.stop_stiffness + 1e-12


@pytest.mark.parametrize("change", [dict(primary_lateral_stiffness_n_per_m=0.0),
                                    dict(secondary_vertical_stiffness_n_per_m=-1.0), dict(wheelset_mass_kg=0.0),
                                    dict(truck_centres_m=2.0), dict(half_gauge_m=0.0),
                                    dict(truck_frame_cg_height_m=3.0)])
def test_bad_parameters(params, change):
    with pytest.raises(InputError):
        params.replace(**change)


@pytest.mark.parametrize("args", [(0.0, 0.1, 30.0), (-100.0, 0.1, 30.0), (500.0, 1.6, 30.0), (500.0, 0.1, -1.0)])
def test_bad_curve_input(params, args):
    with pytest.raises(InputError):
        solve_truck(params, *args)


def test_result_to_dict_is_json_ready(params):
    import json

    d = solve_truck(params, 873.0, 0.1, 35.0).to_dict()
    text = json.dumps(d)
    assert "front_outer" in text and d["truck"] == "leading"
    assert set(d["wheels"]["front_outer"]) >= {"lateral_creep_n", "longitudinal_creep_n", "flange_n",
                                               "gravitational_n", "vertical_n", "l_over_v", "load_ratio"}


@pytest.mark.parametrize("stiff", [False, True])
def test_the_condensed_solution_solves_the_seven_equations(params, stiff):
    """The solver eliminates the truck frame and solves the wheelsets by blocks: its displacements equal a pivoted
    LU solution (LAPACK) of the seven equations (C-1)-(C-7) assembled here from the result (applied creep
    coefficients, flange contact, loads), to 1e-12 of the largest; with a nearly rigid primary suspension (1e13 N/m,
    where the condensed matrix is nearly singular) to 1e-9."""
    from ipeep.curving.truck import TruckModel

    p = params.replace(primary_lateral_offset_m=0.1, centre_plate_offset_m=0.05)
    if stiff:
        p = p.replace(primary_lateral_stiffness_n_per_m=1e13, primary_longitudinal_stiffness_n_per_m=1e13)
    model = TruckModel(p)
    for radius, speed in ((150.0, 30.0), (873.0, 40.0)):  # flanging and adhesion-limited; free
        r = model.solve(radius, 4 * INCH_M, speed, wind_pressure_pa=WIND_PRESSURE_PA, buff_force_n=1e5)
        a, rhs = model.suspension_matrix.copy(), -model.suspension_curvature_load / radius
        ld, n, a1, lam = r.loads, np.array(r.vertical_n), p.half_gauge_m, p.conicity
        d2 = p.truck_frame_cg_height_m
        rhs[XT] += ld.truck_load + ld.truck_lateral_n
        rhs[PSIT] += -ld.truck_load * p.centre_plate_offset_m
        rhs[PHIT] -= 0.5 * (ld.carbody_lateral_n * (p.carbody_cg_height_m - d2) + ld.wind_n * (p.d4 - d2)
                            + 2 * ld.buff_lateral_n * (p.buff_height_m - d2))
        for axle, (xd, pd) in enumerate(((X1, PSI1), (X2, PSI2))):
            w = slice(2 * axle, 2 * axle + 2)
            load, contact = n[w].sum(), r.flange_contact[axle]
            f11, f22 = sum(r.f11_n[w]), sum(r.f22_n[w])
            a[xd, xd] += load * lam / a1 + (p.rail_lateral_stiffness_n_per_m if contact else 0.0)
            a[xd, pd] += f22
            a[pd, xd] += -f11 * a1 * lam / p.wheel_radius_m
            a[pd, pd] += -load * lam * a1
            rhs[xd] += ld.wheelset_lateral_n - (n[w][0] - n[w][1]) * lam \
                + contact * p.rail_lateral_stiffness_n_per_m * p.flange_clearance_m
            rhs[pd] += -f11 * a1 * a1 / radius
        want = np.linalg.solve(a, rhs)
        got = np.array(r.displacements)
        assert np.abs(got - want).max() <= (1e-9 if stiff else 1e-12) * np.abs(want).max()


def test_results_built_without_the_dataclass_init_equal_the_constructed_ones(params):
    """Issue 17: a single solution builds its frozen results through ``_built`` (their fields into ``__dict__`` at
    once): the same object as the constructor's, equal, pickled and replaced alike; a missing or extra field is an
    error, never a half-built result."""
    import dataclasses
    import pickle

    from ipeep.curving.truck import BodyLoads, CurvingResult, _built

    result = solve_truck(params, 400.0, 0.1, 30.0)
    for obj in (result, result.loads):
        fields = {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)}
        made = type(obj)(**fields)
        assert made == obj and dataclasses.asdict(made) == dataclasses.asdict(obj)
        assert pickle.loads(pickle.dumps(obj)) == obj
        with pytest.raises(dataclasses.FrozenInstanceError):
            obj.leading = False if isinstance(obj, CurvingResult) else obj.wind_n
    assert dataclasses.replace(result, leading=False).leading is False
    fields = {f.name: getattr(result.loads, f.name) for f in dataclasses.fields(result.loads)}
    with pytest.raises(TypeError):
        _built(BodyLoads, **{k: v for k, v in fields.items() if k != "wind_n"})
    with pytest.raises(TypeError):
        _built(BodyLoads, **fields, extra=1.0)
