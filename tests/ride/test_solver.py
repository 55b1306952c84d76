"""The sparse elimination of LinearSystem.receptance against LAPACK (numpy.linalg.solve, partial pivoting).

numpy.linalg.solve on the whole matrices (``LinearSystem.dense_receptance``, the solver ride used before) is the
independent reference. Both are exact up to round-off, which is compared relative to the largest response of the
same DOF at the same frequency (one unit per row; a small cross-response such as the rear truck's to the front
input carries the round-off of the large ones).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ipeep.data import path
from ipeep.io.loader import load
from ipeep.ride import comfort
from ipeep.ride.comfort import CARBODY_DOFS, ride_sweep
from ipeep.ride.lateral import lateral_system
from ipeep.ride.params import ride_params_from_model
from ipeep.ride.system import LinearSystem, elimination_order, truck_input_factors
from ipeep.ride.track import COMPONENTS, get_spectrum
from ipeep.ride.vertical import vertical_system
from ipeep.units import G0_M_PER_S2
from tests.ride.vehicles import metroliner

F = np.geomspace(0.4, 100.0, 2000)
# bending mode and suspended mass (both models 7-DOF); a power car; a light articulated trailer; a tilting car
BUNDLED = [("metroliner.yaml", "metroliner"), ("hst.yaml", "power_car"), ("tgv-pse.yaml", "trailer_second"),
           ("apt-p.yaml", "dts")]


def bundled(file, key):
    return load(path(f"trainsets/{file}")).vehicle_types[key]


def row_error(got, want):
    """Largest difference relative to the largest response of the same DOF at the same frequency."""
    return float(np.max(np.abs(got - want) / np.max(np.abs(want), axis=-1, keepdims=True)))


@pytest.mark.parametrize(("file", "key"), BUNDLED)
def test_elimination_equals_lapack_on_bundled_vehicles(file, key):
    p = ride_params_from_model(bundled(file, key), load_factor=0.7)
    for system in (vertical_system(p), lateral_system(p)):
        assert row_error(system.receptance(F), system.dense_receptance(F)) <= 1e-12


def test_carbody_dofs_alone_equal_the_full_solve():
    p = ride_params_from_model(metroliner())
    for system, dofs in ((vertical_system(p), CARBODY_DOFS["vertical"]), (lateral_system(p), CARBODY_DOFS["lateral"])):
        full = system.receptance(F)
        part = system.receptance(F, dofs)
        assert part.shape == (F.size, 3, len(system.input_names))
        assert row_error(part, full[:, [system.dof_names.index(d) for d in dofs]]) <= 1e-13


def test_elimination_condenses_wheelsets_and_trucks_onto_the_carbody():
    s = vertical_system(ride_params_from_model(metroliner()))
    names = s.dof_names
    order = [names[i] for i in elimination_order(set(s._entries(np.ones(1))[0]), len(names), last=[0, 1, 2])]
    assert order[0] == "front_unsprung"  # a leaf: only the front truck frame is its neighbour
    assert set(order[-3:]) == {"bounce", "pitch", "bending"}


def test_undamped_resonance_on_a_grid_frequency_is_solved_by_lapack(monkeypatch):
    # the suspended mass without damping, held by the carbody, resonates at sqrt(k/m): its pivot is exactly zero
    p = ride_params_from_model(metroliner()).replace(suspended_damping_n_s_per_m=0.0)
    s = vertical_system(p)
    f0 = math.sqrt(p.suspended_stiffness_n_per_m / p.suspended_mass_kg) / (2 * math.pi)
    f = np.sort(np.append(np.geomspace(0.4, 100.0, 200), f0))
    calls = []
    dense = LinearSystem.dense_receptance
    monkeypatch.setattr(LinearSystem, "dense_receptance", lambda self, fr: calls.append(fr) or dense(self, fr))
    got = s.receptance(f)
    assert [c.tolist() for c in calls] == [[f0]]
    assert np.all(np.isfinite(got))
    assert row_error(got, dense(s, f)) <= 1e-12


def test_lightly_damped_bending_and_suspended_mass_resonances_equal_lapack():
    p = ride_params_from_model(metroliner()).replace(bending_damping_ratio=1e-4, suspended_damping_n_s_per_m=5.0)
    fb = p.bending_frequency_hz
    fs = math.sqrt(p.suspended_stiffness_n_per_m / p.suspended_mass_kg) / (2 * math.pi)
    f = np.sort(np.concatenate([F, fb * (1 + np.linspace(-1e-3, 1e-3, 21)), fs * (1 + np.linspace(-1e-3, 1e-3, 21))]))
    for system in (vertical_system(p), lateral_system(p.replace(secondary_lateral_damping_n_s_per_m=10.0))):
        assert row_error(system.receptance(f), system.dense_receptance(f)) <= 1e-12


def magnitudes(vehicle, speeds, track):
    """The PSDs of every point [g^2/Hz] with the front- and rear-truck terms added in magnitude,
    :math:`\\sum_c (|H_f E| + |H_r E^*|)^2 P_c`: the scale of their round-off where they cancel.
    Shape (speed, direction, position, frequency)."""
    p = ride_params_from_model(vehicle, load_factor=0.7)
    coords = comfort._position_coordinates(p, None, 1.0)
    rec = comfort.point_receptances(comfort.vehicle_transfer(p, F), [coords[pos] for pos in comfort.POSITIONS])
    e = np.abs(np.moveaxis(truck_input_factors(F, np.array(speeds), p.truck_centres_m, p.truck_wheelbase_m), -1, 0))
    spectrum = get_spectrum(track)
    inputs = {c: spectrum.temporal_psd(c, F, np.array(speeds))[:, None, :] for c in COMPONENTS}

    def term(h):
        return (np.abs(h[0]) * e[0][:, None, :] + np.abs(h[1]) * e[1][:, None, :]) ** 2

    vertical = term(rec.vertical) * inputs["surface"] + sum(
        rec.vertical_per_roll**2 * term(rec.roll[c][:, None, :]) * inputs[c] for c in COMPONENTS[1:])
    lateral = sum(term(rec.lateral[c]) * inputs[c] for c in COMPONENTS[1:])
    return np.stack([vertical, lateral], axis=1) / G0_M_PER_S2**2


def test_ride_results_equal_those_of_the_lapack_solve(monkeypatch):
    """Every index within 1e-12 of the results with numpy.linalg.solve, every flag the same; the spectra and
    bands within their round-off: the PSD relative to the magnitude of its terms (it is a difference where the
    front- and rear-truck inputs cancel), a band's mean square relative to the running integral it is read from
    (:func:`ipeep.ride.bands.band_mean_squares`)."""
    vehicles = [bundled(*BUNDLED[0]), bundled(*BUNDLED[2])]
    speeds = [30.0, 62.0]

    def results():
        return [ride_sweep(v, speeds, "nec-1975", load_factor=0.7) for v in vehicles]

    fast = results()
    scales = [magnitudes(v, speeds, "nec-1975") for v in vehicles]
    monkeypatch.setattr(LinearSystem, "receptance", lambda self, f, dofs=None: self.dense_receptance(f)[
        :, [self.dof_names.index(d) for d in (dofs or self.dof_names)]])
    reference = results()
    checked = 0
    for got_sweep, want_sweep, scale in zip(fast, reference, scales, strict=True):
        for i, (got, want) in enumerate(zip(got_sweep, want_sweep, strict=True)):
            for k, (pos, w) in enumerate(want.positions.items()):
                g = got.positions[pos]
                for key, value in w.to_dict(spectra=False).items():
                    if isinstance(value, bool | str):
                        assert g.to_dict(spectra=False)[key] == value, key
                    elif isinstance(value, float):
                        assert g.to_dict(spectra=False)[key] == pytest.approx(value, rel=1e-12, abs=0.0), key
                        checked += 1
                for d, direction in enumerate(("vertical", "lateral")):
                    psd, psd_ref = getattr(g, f"psd_{direction}_g2_per_hz"), getattr(w, f"psd_{direction}_g2_per_hz")
                    assert np.all(np.abs(psd - psd_ref) <= 1e-12 * scale[i, d, k])
                    band = getattr(g, f"band_rms_{direction}_g") ** 2
                    band_ref = getattr(w, f"band_rms_{direction}_g") ** 2
                    assert np.all(np.abs(band - band_ref) <= 1e-12 * band_ref + 1e-15 * band_ref.sum())
    assert checked == 2 * 2 * 4 * 17
