"""`curve_restrictions` computes only the limiting speeds, and gives exactly the full table's restrictions."""

from __future__ import annotations

import pytest

from ipeep.curves import curve_restrictions, curve_table
from ipeep.data import path as bundled
from ipeep.io.study import load_study

STUDIES = ["nec", "la-san-diego", "chicago-detroit", "buffalo-new-york"]


@pytest.mark.parametrize("name", STUDIES)
@pytest.mark.parametrize("options", [{}, {"include_passenger": True}, {"permitted_unbalance_m": 0.1143},
                                     {"limit": "strict", "series": "report"}])
def test_restrictions_equal_the_full_tables(name, options):
    study = load_study(bundled(f"studies/{name}.yaml"))
    for trainset in (study.baseline, *study.trainsets):
        full = curve_table([trainset], study.corridor, **options)
        expected = sorted(full.restrictions(), key=lambda r: r.start_m)
        got = curve_restrictions(trainset, study.corridor, **options)
        assert len(got) == len(study.corridor.curves) > 0
        assert [r.to_dict() for r in got] == [r.to_dict() for r in expected]  # same floats and reasons


def test_vehicle_speeds_are_worked_out_once_per_vehicle_and_geometry():
    """The one-third-rule speeds do not depend on the permitted unbalance nor on the vehicle's empty mass (the
    suspension's carbody mass enters them): a sweep over those computes them once, and the kept speeds give the same
    restrictions as computed afresh; another carbody mass is another vehicle."""
    from ipeep.curves import table
    from ipeep.io.loader import dump, parse
    from ipeep.model import Trainset

    study = load_study(bundled("studies/nec.yaml"))
    corridor = study.corridor
    doc = dump(study.baseline)
    trains = []
    for unbalance, empty, carbody in (("3 in", "80000 kg", "63000 kg"), ("4.5 in", "90000 kg", "63000 kg"),
                                      ("6 in", "80000 kg", "63000 kg"), ("3 in", "80000 kg", "60000 kg")):
        doc["tilt_permitted_unbalance"] = unbalance
        doc["vehicle_types"]["metroliner"]["empty_mass"] = empty
        doc["vehicle_types"]["metroliner"]["suspension"]["carbody_mass"] = carbody
        trains.append(parse(doc, Trainset))
    table._vehicle_speeds.cache_clear()
    fresh = []
    for t in trains:
        table._vehicle_speeds.cache_clear()
        fresh.append([r.to_dict() for r in curve_restrictions(t, corridor)])
    table._vehicle_speeds.cache_clear()
    kept = [[r.to_dict() for r in curve_restrictions(t, corridor)] for t in trains]
    assert kept == fresh
    info = table._vehicle_speeds.cache_info()
    assert (info.misses, info.hits) == (2, 2)
    assert fresh[0] != fresh[2]  # the unbalance does change the curve speeds
    one_third = [curve_table(trains[i], corridor).one_third_speed_m_per_s for i in (0, 3)]
    assert (one_third[0] != one_third[1]).all()  # the carbody mass changes the one-third-rule speeds
