"""The batched solves of the safety map against the point-by-point solution (issue 5: 50 x 50 map under 5 s)."""

import math

import numpy as np
import pytest

from ipeep.curves.unbalance import unbalance_speed
from ipeep.curving import assess_curving, curving_params_from_model, safety_map
from ipeep.curving.truck import WIND_PRESSURE_PA, TruckModel
from ipeep.errors import ConvergenceError, InputError
from ipeep.units import INCH_M, degree_of_curve_to_radius

RADII = [degree_of_curve_to_radius(math.radians(d)) for d in (0.5, 2.0, 5.0, 9.0, 12.0)]
UNBALANCES = np.array([-2.0, 0.0, 3.0, 7.0, 12.0]) * INCH_M


def test_safety_map_equals_the_point_by_point_assessment(coach):
    smap = safety_map(coach, RADII, UNBALANCES, superelevation_m=4 * INCH_M)
    params = curving_params_from_model(coach)
    contacts, limited = set(), False
    for i, radius in enumerate(RADII):
        for j, u in enumerate(UNBALANCES):
            v = unbalance_speed(radius, 4 * INCH_M, u, params.gauge)
            a = assess_curving(coach, radius, 4 * INCH_M, v)
            got = smap.utilisation[:, i, j]
            want = np.array([c.utilisation for c in a.criteria])
            assert np.abs(got - want).max() <= 1e-9 * np.abs(want).max()
            assert np.abs(smap.value[:, i, j] - [c.value for c in a.criteria]).max() <= \
                1e-9 * np.abs([c.value for c in a.criteria]).max()
            contacts |= {r.flange_contact for r in a.results}
            limited |= any(min(r.creep_scale) < 1.0 for r in a.results)
    # the grid exercises several flanging configurations and the adhesion limit, not only the linear case
    assert len(contacts) >= 2 and limited


def test_solve_many_equals_solve_field_by_field(coach):
    model = TruckModel(curving_params_from_model(coach), leading=False)
    radii = np.array([RADII[0], RADII[2], RADII[4], RADII[3]])
    cants = np.array([0.0, 4.0, 6.0, 2.0]) * INCH_M
    speeds = np.array([45.0, 30.0, 12.0, 28.0])
    batch = model.solve_many(radii, cants, speeds, wind_pressure_pa=WIND_PRESSURE_PA, buff_force_n=1e5)
    for k, b in enumerate(batch):
        one = model.solve(radii[k], cants[k], speeds[k], wind_pressure_pa=WIND_PRESSURE_PA, buff_force_n=1e5)
        assert b.iterations == one.iterations and b.flange_contact == one.flange_contact
        for name in ("displacements", "lateral_creep_n", "longitudinal_creep_n", "flange_n", "gravitational_n",
                     "vertical_n", "creep_scale"):
            x, y = np.array(getattr(b, name)), np.array(getattr(one, name))
            assert np.abs(x - y).max() <= 1e-9 * max(np.abs(y).max(), 1e-300), name


def test_unsettled_points_are_reported_not_raised_in_a_batch(coach, monkeypatch):
    import ipeep.curving.truck as truck

    model = TruckModel(curving_params_from_model(coach))
    # one step allowed: tangent track settles at once (no creep, scale 1), an adhesion-limited 12-deg curve cannot
    monkeypatch.setattr(truck, "MAX_ADHESION_ITERATIONS", 1)
    out = model.solve_many([1e12, RADII[4]], [0.0, 4 * INCH_M], [0.0, 30.0])
    assert out[0].iterations == 1
    assert isinstance(out[1], ConvergenceError) and "did not settle in 1 steps" in str(out[1])
    with pytest.raises(ConvergenceError):
        model.solve(RADII[4], 4 * INCH_M, 30.0)
    smap = safety_map(coach, [1e12, RADII[4]], np.array([0.0]), superelevation_m=0.0)
    assert smap.unsolved == 1 and np.isnan(smap.utilisation[:, 1, 0]).all()
    assert np.isfinite(smap.utilisation[:, 0, 0]).all()


def test_solve_many_rejects_bad_input(coach):
    model = TruckModel(curving_params_from_model(coach))
    with pytest.raises(InputError):
        model.solve_many([500.0, 0.0], [0.0, 0.0], [20.0, 25.0])
    with pytest.raises(InputError):
        model.solve_many([500.0, 800.0], [0.0, 2.0], [20.0])
    with pytest.raises(InputError):
        model.solve_many([500.0], [2.0], [20.0])  # 2 m of superelevation on a 1.5-m gauge


def test_assess_curves_equals_assess_curving_curve_by_curve(coach):
    from ipeep.curving import assess_curves

    radii = [degree_of_curve_to_radius(math.radians(d)) for d in (1.0, 4.0, 8.0)]
    cants, speeds, spirals = [4 * INCH_M, 6 * INCH_M, 2 * INCH_M], [45.0, 30.0, 20.0], [120.0, None, 60.0]
    batch = assess_curves(coach, radii, cants, speeds, transitions_m=spirals)
    for a, r, e, v, s in zip(batch, radii, cants, speeds, spirals, strict=True):
        assert a.to_dict() == assess_curving(coach, r, e, v, transition_m=s).to_dict()


_FIELDS = ("displacements", "angle_of_attack_rad", "lateral_creep_n", "longitudinal_creep_n", "flange_n",
           "gravitational_n", "vertical_n", "creep_scale", "f11_n", "f22_n", "f23_nm", "suspension_forces")


def _bundled_vehicle(name: str):
    from ipeep.data import bundled_files
    from ipeep.io.loader import load

    return next(iter(load(bundled_files()[f"trainsets/{name}.yaml"]).vehicle_types.values()))


@pytest.mark.parametrize("vehicle", ["coach", "tilting", "metroliner", "lrc", "tgv-pse"])
@pytest.mark.parametrize("leading", [True, False])
def test_one_point_equals_its_row_of_a_batch(vehicle, leading, coach, tilting_coach, monkeypatch):
    """Issue 17 target 5: a single solution (``solve``, on floats) equals its row of a batch solved on numpy columns
    (``solve_batch``, where the point shares the numpy calls with others that converge at other steps or fail) to
    1e-12 relative, over radii, superelevations, speeds from stopped to well over balance, wind, buff and draft, both
    trucks."""
    import ipeep.curving.truck as truck

    monkeypatch.setattr(truck, "SCALAR_BATCH_SIZE", 0)  # this grid would otherwise be solved point by point
    veh = {"coach": coach, "tilting": tilting_coach}.get(vehicle) or _bundled_vehicle(vehicle)
    model = TruckModel(curving_params_from_model(veh), leading=leading)
    radii = [degree_of_curve_to_radius(math.radians(d)) for d in (0.5, 4.0, 12.0)]
    grid = [(r, e, v) for r in radii for e in (0.0, 5 * INCH_M) for v in (0.0, 25.0, 50.0)]
    radius, cant, speed = (np.array(x) for x in zip(*grid, strict=True))
    seen_contacts, seen_limited = set(), False
    for wind, buff in ((0.0, 0.0), (WIND_PRESSURE_PA, 2e5), (WIND_PRESSURE_PA, -2e5)):
        batch = model.solve_batch(radius, cant, speed, wind_pressure_pa=wind, buff_force_n=buff)
        rows = model.solve_many(radius, cant, speed, wind_pressure_pa=wind, buff_force_n=buff)
        for k, (r, e, v) in enumerate(grid):
            try:
                one = model.solve(r, e, v, wind_pressure_pa=wind, buff_force_n=buff)
            except ConvergenceError as exc:
                assert not batch.solved[k] and str(exc) == batch.failure[k]
                continue
            assert batch.solved[k]
            assert one.iterations == batch.iterations[k] and one.flange_contact == tuple(batch.flange_contact[k])
            assert one.to_dict() == rows[k].to_dict()
            for name in _FIELDS:
                x, y = np.array(getattr(one, name)), np.array(getattr(rows[k], name))
                assert np.all(np.abs(x - y) <= 1e-12 * np.abs(y) + 1e-300), name
            seen_contacts.add(one.flange_contact)
            seen_limited |= min(one.creep_scale) < 1.0
    # the grid reaches flanging and the adhesion limit, not only the free linear case
    assert len(seen_contacts) >= 2 and seen_limited


def test_a_small_batch_solved_point_by_point_equals_the_columns(coach, monkeypatch):
    """Batches of up to SCALAR_BATCH_SIZE problems are solved one at a time: the same arrays, bit for bit, as the
    numpy columns give; with a failing point the columns give the whole batch (its last iterate is kept)."""
    import ipeep.curving.truck as truck

    model = TruckModel(curving_params_from_model(coach))
    radii, cants, speeds = [RADII[0], RADII[3], RADII[4]], [4 * INCH_M, 0.0, 6 * INCH_M], [45.0, 28.0, 12.0]
    small = model.solve_batch(radii, cants, speeds, wind_pressure_pa=WIND_PRESSURE_PA)
    monkeypatch.setattr(truck, "SCALAR_BATCH_SIZE", 0)
    columns = model.solve_batch(radii, cants, speeds, wind_pressure_pa=WIND_PRESSURE_PA)
    for name in ("radius_m", "unbalance_m", "displacements", "flange_contact", "lateral_creep_n", "flange_n",
                 "gravitational_n", "vertical_n", "creep_scale", "f11_n", "f23_nm", "suspension_forces",
                 "residual_relative", "iterations"):
        assert np.array_equal(getattr(small, name), getattr(columns, name)), name
    assert small.loads == columns.loads and small.failure == columns.failure == (None,) * 3
    monkeypatch.setattr(truck, "SCALAR_BATCH_SIZE", 24)
    monkeypatch.setattr(truck, "MAX_ADHESION_ITERATIONS", 1)
    failing = model.solve_batch([1e12, RADII[4]], [0.0, 4 * INCH_M], [0.0, 30.0])
    assert failing.failure[0] is None and "did not settle in 1 steps" in failing.failure[1]
    assert np.isfinite(failing.displacements).all()


def test_the_trucks_of_several_vehicles_in_one_batch_equal_their_point_solutions(coach, tilting_coach, monkeypatch):
    """Issue 18: ``solve_models`` solves the trucks of several vehicles (each with its own constants) on the same
    numpy columns; every problem equals its single solution on floats bit for bit (iterations, flanging, every
    output), and a problem that fails is reported with the single solution's reason while the others solve."""
    import ipeep.curving.truck as truck
    from ipeep.curving.truck import solve_models

    monkeypatch.setattr(truck, "SCALAR_BATCH_SIZE", 0)
    vehicles = [coach, tilting_coach, _bundled_vehicle("metroliner"), _bundled_vehicle("lrc")]
    models = [TruckModel(curving_params_from_model(v), leading=leading) for v in vehicles for leading in (True, False)]
    radii = [degree_of_curve_to_radius(math.radians(d)) for d in (0.5, 4.0, 4.0, 12.0, 8.0)]
    cants, speeds = [0.0, 5 * INCH_M, 2 * INCH_M, 5 * INCH_M, 0.0], [50.0, 25.0, 42.0, 30.0, 0.0]
    out = solve_models(models, radii, cants, speeds, wind_pressure_pa=WIND_PRESSURE_PA, buff_force_n=2e5)
    contacts, steps = set(), set()
    for model, results in zip(models, out, strict=True):
        for got, r, e, v in zip(results, radii, cants, speeds, strict=True):
            one = model.solve(r, e, v, wind_pressure_pa=WIND_PRESSURE_PA, buff_force_n=2e5)
            assert got.to_dict() == one.to_dict()
            for name in _FIELDS:
                assert np.array_equal(getattr(got, name), getattr(one, name)), name
            contacts.add(one.flange_contact)
            steps.add(one.iterations)
    # the problems settle at different steps and flange differently, so the columns are compacted under way
    assert len(contacts) >= 2 and len(steps) >= 3
    monkeypatch.setattr(truck, "MAX_ADHESION_ITERATIONS", 1)
    failing = solve_models(models[:3], [1e12, RADII[4]], [0.0, 4 * INCH_M], [0.0, 30.0])
    for model, (settled, unsettled) in zip(models[:3], failing, strict=True):
        assert settled.to_dict() == model.solve(1e12, 0.0, 0.0).to_dict()
        with pytest.raises(ConvergenceError) as exc:
            model.solve(RADII[4], 4 * INCH_M, 30.0)
        assert isinstance(unsettled, ConvergenceError) and str(unsettled) == str(exc.value)


def test_assess_vehicles_equals_assess_curving_vehicle_by_vehicle_and_curve_by_curve(coach, tilting_coach,
                                                                                   monkeypatch):
    """The review's batch of every vehicle of a trainset on its critical curves (``assess_vehicles``, trucks on
    numpy columns, criteria and today's limits as columns) equals each assessment made alone."""
    import ipeep.curving.truck as truck
    from ipeep.curving import assess_vehicles

    monkeypatch.setattr(truck, "SCALAR_BATCH_SIZE", 0)
    vehicles = [coach, tilting_coach, _bundled_vehicle("tgv-pse")]
    radii = [degree_of_curve_to_radius(math.radians(d)) for d in (1.0, 4.0, 8.0)]
    cants, speeds, spirals = [4 * INCH_M, 6 * INCH_M, 2 * INCH_M], [45.0, 30.0, 20.0], [120.0, None, 60.0]
    out = assess_vehicles(vehicles, radii, cants, speeds, transitions_m=spirals, buff_force_n=-1e5, load_factor=1.0)
    for vehicle, row in zip(vehicles, out, strict=True):
        for a, r, e, v, s in zip(row, radii, cants, speeds, spirals, strict=True):
            alone = assess_curving(vehicle, r, e, v, transition_m=s, buff_force_n=-1e5, load_factor=1.0)
            assert a.to_dict() == alone.to_dict()
    # the vehicles differ in what governs and in how many adhesion steps their trucks take
    assert {a.governing.name for row in out for a in row} == {"load_ratio", "nadal"}
    assert {r.iterations for row in out for a in row for r in a.results} == {1, 6, 7}


def test_governing_assessments_keep_the_vehicle_closest_to_a_limit_as_assessed_alone(coach, tilting_coach):
    """The review's curving step: on each curve the vehicle of largest governing utilisation (the first on a tie),
    with the assessment ``assess_vehicles`` gives it (only the kept assessments are built)."""
    from ipeep.curving import assess_vehicles, governing_assessments

    vehicles = [tilting_coach, coach, _bundled_vehicle("lrc"), coach]  # the repeated coach ties with the second
    radii = [degree_of_curve_to_radius(math.radians(d)) for d in (1.0, 4.0, 8.0, 2.0)]
    cants, speeds = [4 * INCH_M, 6 * INCH_M, 2 * INCH_M, 0.0], [45.0, 30.0, 20.0, 40.0]
    spirals = [120.0, None, 60.0, 90.0]
    every = assess_vehicles(vehicles, radii, cants, speeds, transitions_m=spirals)
    kept = governing_assessments(vehicles, radii, cants, speeds, transitions_m=spirals)
    for k, (j, assessment) in enumerate(kept):
        want = max(range(len(vehicles)), key=lambda i: every[i][k].governing.utilisation)
        assert j == want and assessment.to_dict() == every[want][k].to_dict()
    assert [j for j, _ in kept] == [1, 1, 1, 1]  # the coach governs, and its copy never wins the tie


@pytest.mark.parametrize("mode", ["axle", "wheel"])
def test_one_point_equals_its_row_of_a_batch_under_each_adhesion_limit(mode, coach, monkeypatch):
    """Issue 17: the single problem's unrolled adhesion iteration (``equilibrium.iterate_one``) takes the same steps
    as a batch's under the report's per-axle limit and under Coulomb's per-wheel limit alone, bit for bit."""
    import ipeep.curving.truck as truck

    monkeypatch.setattr(truck, "SCALAR_BATCH_SIZE", 0)
    model = TruckModel(curving_params_from_model(coach), leading=False)
    radii = [degree_of_curve_to_radius(math.radians(d)) for d in (0.5, 4.0, 8.0, 12.0)]
    speeds = [50.0, 30.0, 12.0, 28.0]
    batch = model.solve_many(radii, [4 * INCH_M] * 4, speeds, wind_pressure_pa=WIND_PRESSURE_PA,
                             adhesion_limit=mode)
    limited = False
    for b, r, v in zip(batch, radii, speeds, strict=True):
        one = model.solve(r, 4 * INCH_M, v, wind_pressure_pa=WIND_PRESSURE_PA, adhesion_limit=mode)
        assert one.to_dict() == b.to_dict() and one.iterations == b.iterations
        for name in _FIELDS:
            assert np.array_equal(getattr(one, name), getattr(b, name)), name
        limited |= min(one.creep_scale) < 1.0
    assert limited


def test_no_consistent_flanging_configuration_is_a_convergence_error(coach):
    """A single problem whose flanging trials are all inconsistent raises the batch's reason."""
    model = TruckModel(curving_params_from_model(coach))
    radius = degree_of_curve_to_radius(math.radians(12.0))
    assert model.solve(radius, 0.0, 30.0).flange_contact != (0, 0)
    model._trials = {first: trials[:1] for first, trials in model._trials.items()}  # only the previous step's
    with pytest.raises(ConvergenceError, match="no flanging configuration"):
        model.solve(radius, 0.0, 30.0)
