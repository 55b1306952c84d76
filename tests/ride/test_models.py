"""Vehicle models: SDOF against its analytic transfer function, static limits, truck phase, linearity, errors."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from ipeep.errors import InputError
from ipeep.ride.comfort import ride_quality, ride_sweep, vehicle_transfer
from ipeep.ride.lateral import lateral_system
from ipeep.ride.params import ride_params_from_model
from ipeep.ride.system import Element, LinearSystem, truck_input_factors
from ipeep.ride.track import BilinearComponent, TrackSpectrum, get_spectrum
from ipeep.ride.vertical import bending_shape, vertical_system
from ipeep.ride.weighting import frequency_weighting
from ipeep.units import MPH_M_PER_S
from tests.ride.vehicles import metroliner


@pytest.fixture(scope="module")
def params():
    return ride_params_from_model(metroliner())


def test_single_dof_against_analytic_transfer_function():
    m, k, c = 1000.0, 4.0e5, 2.0e3
    system = LinearSystem(("z",), ("u",), np.array([[m]]), (Element(np.array([1.0]), np.array([1.0]), ((k, c),)),),
                          np.zeros((1, 1)))
    f = np.geomspace(0.1, 50, 300)
    w = 2 * np.pi * f
    analytic = (k + 1j * w * c) / (k - w**2 * m + 1j * w * c)
    assert np.allclose(system.receptance(f)[:, 0, 0], analytic, rtol=1e-12)


def test_receptance_equals_a_dense_solve_frequency_by_frequency(params):
    # A = -w^2 M + K_g + sum_e Z_e a_e a_e^T and F = sum_e Z_e a_e b_e^T built whole at each frequency
    f = np.array([0.0, 0.7, 1.3, 9.0, 45.0])
    for system in (vertical_system(params), lateral_system(params)):
        got = system.receptance(f)
        # round-off of either solver: relative to the largest response of the same DOF (same units) on the grid
        scale = np.max(np.abs(got), axis=(0, 2))[:, None]
        for i, w in enumerate(2 * np.pi * f):
            z = [e.impedance(np.array([w]))[0] for e in system.elements]
            a = -(w**2) * system.mass + system.gravity_stiffness + sum(
                zi * np.outer(e.a, e.a) for zi, e in zip(z, system.elements, strict=True))
            rhs = sum(zi * np.outer(e.a, e.b) for zi, e in zip(z, system.elements, strict=True))
            assert np.all(np.abs(got[i] - np.linalg.solve(a, rhs)) <= 1e-12 * scale)


def test_series_impedance_is_the_sum_of_compliances():
    e = Element(np.array([1.0]), np.array([1.0]), ((3.0e6, 0.0), (6.0e6, 0.0)))
    assert e.impedance(np.array([0.0]))[0] == pytest.approx(2.0e6, rel=1e-12)  # 1/(1/3 + 1/6) MN/m


def test_vertical_bounce_reduces_to_sdof_when_trucks_are_rigid_and_light(params):
    # trucks and wheelsets nearly massless, primary and track nearly rigid, no flex or suspended mass:
    # in-phase unit input at both trucks, the carbody bounce is the SDOF of mass m_c on 2 k_s, 2 c_s
    p = params.replace(truck_frame_mass_kg=1e-3, wheelset_mass_kg=1e-3, primary_vertical_stiffness_n_per_m=1e12,
                       track_vertical_stiffness_n_per_m=1e12, bending_frequency_hz=None, suspended_mass_kg=None)
    f = np.geomspace(0.2, 5.0, 100)
    x = vertical_system(p).receptance(f)
    w = 2 * np.pi * f
    k, c = 2 * p.secondary_vertical_stiffness_n_per_m, 2 * p.secondary_vertical_damping_n_s_per_m
    analytic = (k + 1j * w * c) / (k - w**2 * p.carbody_mass_kg + 1j * w * c)
    # the 1e12 N/m elements add a compliance of order 2 k_s / 1e12 ~ 2e-6 relative to the secondary
    assert np.allclose(x[:, 0, :].sum(axis=1), analytic, rtol=1e-5)


def test_vertical_static_limit(params):
    s = vertical_system(params)
    x0 = s.receptance(np.array([0.0]))[0]
    both = x0.sum(axis=1)  # equal inputs at both trucks: the whole vehicle rises by the input
    i = {n: k for k, n in enumerate(s.dof_names)}
    for name in ("bounce", "front_truck", "rear_truck", "front_unsprung", "suspended"):
        assert both[i[name]].real == pytest.approx(1.0, abs=1e-9)
    for name in ("pitch", "bending"):
        assert abs(both[i[name]]) < 1e-9
    front = x0[:, 0]  # front input only: the carbody rotates about the rear truck
    assert front[i["bounce"]].real == pytest.approx(0.5, abs=1e-9)
    assert front[i["pitch"]].real == pytest.approx(1.0 / params.truck_centres_m, rel=1e-9)


def test_lateral_static_limit_without_gravity(params):
    p = params.replace(gravity_m_per_s2=0.0)
    s = lateral_system(p)
    x0 = s.receptance(np.array([0.0]))[0]
    i = {n: k for k, n in enumerate(s.dof_names)}
    shift = x0[:, 0] + x0[:, 2]  # unit alignment at both trucks: rigid lateral translation
    for name in ("lateral", "front_truck_lateral", "front_unsprung_lateral"):
        assert shift[i[name]].real == pytest.approx(1.0, abs=1e-9)
    for name in ("roll", "yaw", "front_truck_roll", "front_unsprung_roll"):
        assert abs(shift[i[name]]) < 1e-9
    tilt = x0[:, 1] + x0[:, 3]  # unit roll of the track at both trucks: rigid rotation about the rail level
    heights = {"lateral": p.carbody_cg_height_m, "front_truck_lateral": p.truck_frame_cg_height_m,
               "front_unsprung_lateral": p.wheel_radius_m}
    for name, h in heights.items():
        assert tilt[i[name]].real == pytest.approx(-h, abs=1e-9)
    for name in ("roll", "front_truck_roll", "front_unsprung_roll"):
        assert tilt[i[name]].real == pytest.approx(1.0, abs=1e-9)
    yaw = x0[:, 0]  # front alignment only: the carbody yaws about the rear truck
    assert yaw[i["yaw"]].real == pytest.approx(1.0 / p.truck_centres_m, rel=1e-9)


def test_gravity_makes_the_body_lean_further_than_the_track(params):
    x0 = lateral_system(params).receptance(np.array([0.0]))[0]
    assert (x0[1, 1] + x0[1, 3]).real > 1.0  # carbody roll per unit track roll exceeds 1 with gravity


def test_rear_truck_phase_cancels_bounce_and_doubles_pitch():
    lt, v = 18.0, 40.0
    for k in range(3):
        wavelength = 2 * lt / (2 * k + 1)  # the truck spacing is an odd number of half wavelengths
        e = truck_input_factors(np.array([v / wavelength]), v, lt, 0.0)[0]
        assert abs(e[0] + e[1]) < 1e-12          # bounce input (sum of the truck inputs) vanishes
        assert abs(e[0] - e[1]) == pytest.approx(2.0, rel=1e-12)  # pitch input doubles
    e = truck_input_factors(np.array([v / lt]), v, lt, 0.0)[0]  # a whole wavelength between the trucks
    assert abs(e[0] - e[1]) < 1e-12 and abs(e[0] + e[1]) == pytest.approx(2.0)


def test_chordal_transfer_of_the_wheelbase():
    wb, v = 2.6, 30.0
    e = truck_input_factors(np.array([v / wb, v / (2 * wb)]), v, 18.0, wb)
    assert abs(e[1, 0]) < 1e-12  # axles half a wavelength apart cancel
    assert e[0, 0].real == pytest.approx(-1.0)  # a full wavelength: in phase, sign of cos(pi)


def test_bending_mode_shape_is_orthogonal_to_rigid_modes():
    x = np.linspace(-10, 10, 4001)
    phi = bending_shape(x, 20.0)
    assert abs(np.trapezoid(phi, x)) < 1e-5  # the trapezoid rule's error is about 2e-6 here
    assert abs(np.trapezoid(phi * x, x)) < 1e-5
    assert np.trapezoid(phi**2, x) / 20.0 == pytest.approx(1.0, rel=1e-6)
    assert bending_shape(10.0, 20.0) == pytest.approx(2.0)


def _scaled(spectrum: TrackSpectrum, factor: float) -> TrackSpectrum:
    spec = spectrum.bilinear
    comps = {}
    for name in ("surface", "alignment", "cross_level"):
        c: BilinearComponent = getattr(spec, name)
        comps[name] = c.model_copy(update={"coefficient": c.coefficient * factor**2,
                                           "harmonics_rms": [h * factor for h in c.harmonics_rms]})
    scaled = spec.model_copy(update=comps)
    return dataclasses.replace(spectrum, name="scaled", bilinear=scaled)


def test_responses_scale_with_track_amplitude():
    vehicle = metroliner()
    base = get_spectrum("nec-1975")
    r1 = ride_quality(vehicle, 100 * MPH_M_PER_S, base)
    r3 = ride_quality(vehicle, 100 * MPH_M_PER_S, _scaled(base, 3.0))
    for pos in r1.positions:
        a, b = r1.positions[pos], r3.positions[pos]
        assert np.allclose(b.psd_vertical_g2_per_hz, 9 * a.psd_vertical_g2_per_hz, rtol=1e-10)
        assert np.allclose(b.psd_lateral_g2_per_hz, 9 * a.psd_lateral_g2_per_hz, rtol=1e-10)
        assert np.allclose(b.band_rms_vertical_g, 3 * a.band_rms_vertical_g, rtol=1e-10)
        assert b.awk_vertical_m_per_s2 == pytest.approx(3 * a.awk_vertical_m_per_s2, rel=1e-10)
        assert b.wz_vertical_report == pytest.approx(3**0.3 * a.wz_vertical_report, rel=1e-10)


def test_a_sweep_equals_its_speeds_one_at_a_time():
    # all speeds are evaluated as one array: each result is the single-speed result, bit for bit
    vehicle, f = metroliner(), np.geomspace(0.4, 100.0, 300)
    speeds = [40 * MPH_M_PER_S, 90 * MPH_M_PER_S, 125 * MPH_M_PER_S]
    swept = ride_sweep(vehicle, speeds, "fra-class-5", frequencies_hz=f)
    for speed, result in zip(speeds, swept, strict=True):
        assert result.to_dict() == ride_quality(vehicle, speed, "fra-class-5", frequencies_hz=f).to_dict()


def test_transfers_on_one_grid_share_its_read_only_weightings(params):
    f = np.geomspace(0.4, 100.0, 300)
    first, second = vehicle_transfer(params, f), vehicle_transfer(params.replace(carbody_mass_kg=4e4), f.copy())
    for name, w in first.weightings.items():
        assert w is second.weightings[name] and not w.flags.writeable
        assert np.array_equal(w, frequency_weighting(f, name))


def test_seat_off_centreline_adds_roll_to_vertical():
    r = ride_quality(metroliner(), 110 * MPH_M_PER_S, seat_offset_m=1.0)
    front, seat = r.positions["front"], r.positions["seat"]
    assert seat.rms_vertical_g > front.rms_vertical_g
    assert seat.rms_lateral_g == pytest.approx(front.rms_lateral_g, rel=1e-12)  # same x and height
    zero = ride_quality(metroliner(), 110 * MPH_M_PER_S, seat_offset_m=0.0)
    assert zero.positions["seat"].rms_vertical_g == pytest.approx(front.rms_vertical_g, rel=1e-12)


def test_missing_inertias_use_box_estimates():
    p = ride_params_from_model(metroliner())
    m, length = p.carbody_mass_kg, 85 * 0.3048
    assert p.carbody_pitch_inertia_kg_m2 == pytest.approx(m * (length**2 + 3.0**2) / 12)
    q = ride_params_from_model(metroliner(carbody_pitch_inertia="2.0e6 kg*m**2"))
    assert q.carbody_pitch_inertia_kg_m2 == pytest.approx(2.0e6)


@pytest.mark.parametrize("change, field", [
    ({"carbody_mass_kg": -1.0}, "carbody_mass_kg"),
    ({"truck_frame_mass_kg": 0.0}, "truck_frame_mass_kg"),
    ({"secondary_vertical_stiffness_n_per_m": 0.0}, "secondary_vertical_stiffness_n_per_m"),
    ({"bending_frequency_hz": 0.0}, "bending_frequency_hz"),
    ({"suspended_stiffness_n_per_m": 0.0}, "suspended_stiffness_n_per_m"),
    ({"secondary_vertical_damping_n_s_per_m": -5.0}, "secondary_vertical_damping_n_s_per_m"),
])
def test_bad_parameters_are_input_errors(params, change, field):
    with pytest.raises(InputError) as err:
        params.replace(**change)
    assert err.value.problems[0].field == field


def test_roll_mode_without_net_stiffness_is_an_input_error(params):
    soft = params.replace(carbody_cg_height_m=30.0, secondary_vertical_stiffness_n_per_m=1e4)
    with pytest.raises(InputError, match="roll"):
        lateral_system(soft).receptance(np.array([1.0]))


def test_zero_speed_and_negative_schema_mass_are_input_errors():
    with pytest.raises(InputError, match="speed"):
        ride_quality(metroliner(), 0.0)
    with pytest.raises(InputError, match="carbody_mass"):
        metroliner(carbody_mass="-5 short_ton")
    with pytest.raises(InputError, match="track spectrum"):
        ride_quality(metroliner(), 40.0, "no-such-track")
