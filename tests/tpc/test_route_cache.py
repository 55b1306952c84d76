"""The route's part of a run's setup is built once per corridor object and shared by every train on it, with the
very same results as a run that builds it afresh."""

from __future__ import annotations

import numpy as np
import pytest

from ipeep.data import path as bundled
from ipeep.io.loader import dump, parse
from ipeep.io.study import load_study
from ipeep.model import Corridor, Trainset
from ipeep.tpc import run as tpc_run
from ipeep.tpc import simulate


@pytest.fixture(scope="module")
def nec():
    study = load_study(bundled("studies/nec.yaml"))
    return study.baseline, study.corridor


def heavier(trainset: Trainset, factor: float) -> Trainset:
    """The same train with every vehicle type's empty mass scaled (a new validated object)."""
    doc = dump(trainset)
    for vehicle in doc["vehicle_types"].values():
        value, unit = vehicle["empty_mass"].split(" ", 1)
        vehicle["empty_mass"] = f"{float(value) * factor!r} {unit}"
    return parse(doc, Trainset)


def fresh(trainset: Trainset, corridor: Corridor, **kwargs):
    """The run with no route or setup kept from before."""
    tpc_run._routes.clear()
    tpc_run._setups.clear()
    return simulate(trainset, corridor, **kwargs)


def same(a, b) -> None:
    assert a.to_dict() == b.to_dict()
    for column in a.trajectory.COLUMNS:
        np.testing.assert_array_equal(getattr(a.trajectory, column), getattr(b.trajectory, column))


@pytest.mark.parametrize("restrictions", [[], None])
def test_trains_differing_in_mass_share_the_route_and_match_fresh_runs(nec, restrictions):
    base, corridor = nec
    light, heavy = heavier(base, 0.9), heavier(base, 1.1)
    expected = [fresh(t, corridor, restrictions=restrictions) for t in (light, heavy)]
    tpc_run._routes.clear()
    tpc_run._setups.clear()
    got = [simulate(t, corridor, restrictions=restrictions) for t in (light, heavy)]
    for a, b in zip(got, expected, strict=True):
        same(a, b)
    assert got[0].summary["mass_kg"] < got[1].summary["mass_kg"]
    assert list(tpc_run._routes) == [id(corridor)]
    setups = list(tpc_run._setups.values())
    assert len(setups) == 2 and setups[0].route is setups[1].route
    if restrictions == []:  # the same speed limits and train length: one grid, one profile geometry at its nodes
        assert setups[0].nodes is setups[1].nodes
        assert len(setups[0].route._geometry) == 1
        assert not np.array_equal(setups[0].grade_n, setups[1].grade_n)  # the mass scales the forces


def test_an_equal_corridor_object_gets_its_own_route(nec):
    base, corridor = nec
    twin = parse(dump(corridor), Corridor)
    tpc_run._routes.clear()
    same(simulate(base, corridor, restrictions=[]), simulate(base, twin, restrictions=[]))
    assert set(tpc_run._routes) == {id(corridor), id(twin)}


def test_routes_kept_are_bounded(nec):
    base, corridor = nec
    tpc_run._routes.clear()
    twins = [parse(dump(corridor), Corridor) for _ in range(tpc_run.ROUTES_KEPT + 2)]
    for twin in twins:
        tpc_run._route(twin)
    assert len(tpc_run._routes) == tpc_run.ROUTES_KEPT
    assert all(r.corridor is t for r, t in zip(tpc_run._routes.values(), twins[2:], strict=True))
