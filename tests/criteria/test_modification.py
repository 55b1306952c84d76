"""Modification for North American operation (sec. 2.9): masses, the weight progression, the rebuilt train."""

import pytest
from criteria_helpers import edit

from ipeep.criteria import ModificationFactors, Status, assess_crashworthiness, check_compatibility
from ipeep.criteria import modify_for_north_america as modify
from ipeep.criteria.modification import weight_progression
from ipeep.errors import InputError
from ipeep.model import Trainset
from ipeep.units import LBF_N


def test_weight_progression_is_the_geometric_series():
    total, steps = weight_progression(1000.0, secondary_fraction=0.2)
    assert total == pytest.approx(1000.0 / 0.8, rel=1e-9)
    assert 1 < steps < 200
    assert weight_progression(0.0, secondary_fraction=0.5)[0] == 0.0
    with pytest.raises(InputError):
        weight_progression(1000.0, secondary_fraction=1.0)


def test_structural_reinforcement_masses(foreign, nec):
    modified, mods = modify(foreign, nec)
    a = next(m for m in mods if m.area == "a")
    f = ModificationFactors()
    # power car: UIC structure taken at 55 % of AAR; coach: 2000 kN against 800,000 lbf (heavy class)
    power_primary = f.structural_mass_fraction * 80000 * (1 / 0.55 - 1)
    coach_primary = f.structural_mass_fraction * 42000 * (800_000 * LBF_N / 2.0e6 - 1)
    primary = 2 * power_primary + 4 * coach_primary
    assert a.figures["primary_kg"] == pytest.approx(primary, rel=1e-9)
    assert a.figures["total_kg"] == pytest.approx(primary / (1 - f.brake_mass_fraction), rel=1e-9)
    assert a.added_mass_kg["power"] == pytest.approx(power_primary / (1 - f.brake_mass_fraction), rel=1e-9)
    # every modification's mass is in the rebuilt train, vehicle by vehicle
    counts = {"power": 2, "coach": 4}
    expected = foreign.empty_mass_kg + sum(m.added_mass_kg.get(k, 0.0) * n for m in mods for k, n in counts.items())
    assert modified.empty_mass_kg == pytest.approx(expected, rel=1e-12)
    assert sum(m.train_added_mass_kg for m in mods) == pytest.approx(expected - foreign.empty_mass_kg, rel=1e-12)
    assert modified.empty_mass_kg > foreign.empty_mass_kg * 1.07
    # strengths raised to table 2-4: the modified train passes the frontal-strength checks
    assert assess_crashworthiness(foreign).status is Status.FAIL
    assert assess_crashworthiness(modified).status is Status.PASS


def test_a_structure_far_below_table_2_4_is_refused_naming_its_strength(foreign, nec):
    # 1 N of buff load (a slip of unit) would add 10^10 kg of reinforcement: refused, naming the field
    weak = edit(foreign, "vehicle_types.coach.strength.buff_load", 1.0)
    with pytest.raises(InputError) as err:
        modify(weak, nec)
    assert err.value.problems[0].field == "vehicle_types.coach.strength.buff_load"
    assert "cannot be reinforced" in str(err.value)
    # a tenth of the requirement is still a reinforcement: +90 % of the vehicle's mass at the default fraction
    tenth = edit(foreign, "vehicle_types.coach.strength.buff_load", 800_000 * LBF_N / 10 * (1 + 1e-9))
    a = next(m for m in modify(tenth, nec)[1] if m.area == "a")
    assert a.figures["primary_kg"] > 4 * 0.1 * 42000 * 8.99


def test_zero_or_negative_strengths_are_refused_by_the_schema(tmp_path):
    from typer.testing import CliRunner

    from ipeep.cli import app
    from ipeep.data import bundled_files

    text = bundled_files()["trainsets/tgv-pse.yaml"].read_text()
    assert "buff_load: 2000 kN" in text
    for value in ("0 kN", "-2000 kN"):
        bad = tmp_path / "tgv.yaml"
        bad.write_text(text.replace("buff_load: 2000 kN", f"buff_load: {value}", 1))
        res = CliRunner().invoke(app, ["validate", str(bad)])
        assert res.exit_code == 2 and "strength.buff_load" in res.output and "greater than 0" in res.output, \
            res.output


def test_all_five_areas_and_compatibility_afterwards(foreign, nec):
    modified, mods = modify(foreign, nec)
    assert {m.area for m in mods} == set("abcde")
    assert isinstance(modified, Trainset) and modified.name.endswith("(modified for North America)")
    assert (modified.propulsion.line_voltage, modified.propulsion.line_frequency) == (12e3, 25.0)
    assert foreign.cab_signals is False and modified.cab_signals is True
    before = {c.item: c.status for c in check_compatibility(foreign, nec).checks}
    after = {c.item: c.status for c in check_compatibility(modified, nec).checks}
    assert [k for k, s in before.items() if s is Status.FAIL] == ["a", "e", "h", "i"]
    assert [k for k, s in after.items() if s is Status.FAIL] == []
    # a round trip through the schema gives the same train (the rebuilt model is valid input)
    assert Trainset.model_validate(modified.model_dump()) == modified
    assert all("area" in m.to_dict() for m in mods)


def test_dc_train_gains_a_transformer(foreign, nec):
    dc = edit(foreign, "propulsion", foreign.propulsion.model_copy(update={"line_voltage": 3000.0,
                                                                           "line_frequency": 0.0}))
    _, mods = modify(dc, nec)
    b = next(m for m in mods if m.area == "b")
    # 2 kg/kW x 4000 kW = 8000 kg shared by the two power cars (all the powered axles)
    assert b.train_added_mass_kg == pytest.approx(8000.0)
    assert b.added_mass_kg == {"power": pytest.approx(4000.0)}


def test_keep_performance_uprates_power_and_adds_more_mass(foreign, nec):
    plain, mods_plain = modify(foreign, nec)
    kept, mods_kept = modify(foreign, nec, keep_performance=True)
    assert kept.empty_mass_kg > plain.empty_mass_kg
    a = next(m for m in mods_kept if m.area == "a")
    ratio = (foreign.empty_mass_kg + a.figures["total_kg"]) / foreign.empty_mass_kg
    assert kept.propulsion.rated_power == pytest.approx(foreign.propulsion.rated_power * ratio)
    assert plain.propulsion.rated_power == foreign.propulsion.rated_power


def test_domestic_train_that_complies_needs_nothing(foreign, nec):
    strong = foreign
    for key in foreign.vehicle_types:
        s = foreign.vehicle_types[key].strength.model_validate(
            {"buff_load": "900000 lbf", "anticlimber": "1e5 lbf", "collision_post_attachment": "3e5 lbf",
             "truck_attachment": "2.5e5 lbf", "coupler_carrier": "1e5 lbf", "standard": "AAR"})
        strong = edit(strong, f"vehicle_types.{key}.strength", s)
    strong = edit(strong, "country", "USA")
    strong = edit(strong, "propulsion", strong.propulsion.model_copy(update={"line_voltage": 12e3,
                                                                             "line_frequency": 25.0}))
    strong = edit(edit(strong, "cab_signals", True), "attributes", {**strong.attributes, "gap_bridging": True})
    for key in strong.vehicle_types:
        c = strong.vehicle_types[key].clearance
        strong = edit(strong, f"vehicle_types.{key}.clearance", c.model_copy(update={"min_underfloor_height": 0.15}))
    modified, mods = modify(strong, nec)
    assert mods == []
    assert modified.empty_mass_kg == strong.empty_mass_kg


def test_short_pantograph_reach_is_a_power_collection_change_not_a_new_outline(foreign, nec):
    c = foreign.vehicle_types["power"].clearance
    short = edit(foreign, "vehicle_types.power.clearance", c.model_copy(update={"pantograph_max_height": 5.0}))
    modified, mods = modify(short, nec)
    pantograph = [m for m in mods if m.title.startswith("Pantographs")]
    assert len(pantograph) == 1 and pantograph[0].area == "b"
    assert "pantograph reach 5.000 m" in pantograph[0].description
    assert not any("pantograph" in m.description for m in mods if m.area == "e")
    raised = modified.vehicle_types["power"].clearance.pantograph_max_height
    assert raised == pytest.approx(nec.clearance.catenary_height_max)
    reach = next(x for x in check_compatibility(modified, nec).checks if x.item == "a")
    assert "pantograph reach" not in reach.note


def test_a_50_hz_train_on_the_25_hz_nec_gains_a_transformer_twice_as_heavy(foreign, nec):
    # sec. 2.9 b: same rating at half the frequency needs twice the core section (E = 4.44 f N A B)
    ac50 = edit(foreign, "propulsion", foreign.propulsion.model_copy(update={"line_voltage": 25e3,
                                                                             "line_frequency": 50.0}))
    f = ModificationFactors()
    _, mods = modify(ac50, nec)
    b = next(m for m in mods if m.area == "b")
    own = 0.002 * 4000e3  # 8,000 kg at 50 Hz becomes 16,000 kg at 25 Hz: +8,000 kg, then the brakes
    assert b.train_added_mass_kg == pytest.approx(own / (1 - f.brake_mass_fraction), rel=1e-9)
    assert b.added_mass_kg == {"power": pytest.approx(own / (1 - f.brake_mass_fraction) / 2, rel=1e-9)}
    assert "16,000 kg" in b.description and "weight progression" in b.description
    # the 16.7 Hz train moving to 25 Hz takes no credit for a lighter transformer
    _, mods = modify(foreign, nec)
    assert next(m for m in mods if m.area == "b").train_added_mass_kg == 0.0
