"""Power demand (PDM): efficiency tables of speed and effort, regeneration and dynamic braking through the same
chain, diesel and gas-turbine fuel from the fuel-versus-power curve; the ledger closes on each."""

from __future__ import annotations

import pytest
from scipy.integrate import quad

from ipeep.tpc import simulate
from ipeep.units import KWH_J
from tests.tpc.conftest import corridor_doc, make, resistance, trainset_doc

# gear: a function of the effort fraction only (0.8 at half effort, 0.9 at full); motor: of speed only
GEAR = {"speeds": ["0 m/s", "50 m/s"], "effort_fractions": [0.0, 0.5, 1.0], "values": [[0.7, 0.8, 0.9],
                                                                                        [0.7, 0.8, 0.9]]}
MOTOR = {"speeds": ["0 m/s", "40 m/s"], "values": [0.8, 0.9]}


def mapped_train(electric_brake: str):
    """200 t, no resistance, no auxiliaries; 200 kN available, 0.5 m/s^2 limit (100 kN: half effort); braking
    0.5 m/s^2 entirely electric (100 kN = all of the electric brake available: full effort)."""
    doc = trainset_doc(resistance=resistance(), operation={"max_acceleration": "0.5 m/s**2"},
                       braking={"service_deceleration": "0.5 m/s**2", "electric_brake": electric_brake,
                                "electric_brake_effort": [["0 m/s", "200 kN"], ["50 m/s", "200 kN"]]})
    doc["vehicle_types"]["car"] = dict(doc["vehicle_types"]["car"], auxiliary_power="0 kW")
    doc["propulsion"] = dict(doc["propulsion"], rated_power="1 GW", gear_efficiency=GEAR, motor_efficiency=MOTOR,
                             power_conditioner_efficiency=0.95)
    return make(doc)


def eta_m(s: float) -> float:
    """Motor efficiency at the speed v = sqrt(2 a s) = sqrt(s) reached after s metres at 0.5 m/s^2."""
    return 0.8 + 0.1 * min(s**0.5, 40.0) / 40.0


# 0 -> 40 m/s over 1600 m at 100 kN, cruise at zero effort, 40 -> 0 m/s over the last 1600 m at 100 kN
F, D = 100e3, 1600.0
MOTOR_IN = quad(lambda s: F / 0.8 / eta_m(s), 0.0, D)[0]  # gear input F/0.8, then the motor at v(s)
MOTOR_OUT = quad(lambda s: F * 0.9 * eta_m(s), 0.0, D)[0]  # braking: gear at full effort 0.9, then the motor
# The ledger evaluates the tables at each step's mean speed (a midpoint rule; with v = sqrt(s) the error sits in
# the first steps and falls as step^1.5): measured 2.8e-4 on the totals at the default 2 s step, hence 5e-4; the
# motor losses are a difference of two totals (2.1e-3 measured, hence 3e-3). The convergence test shows the
# discrepancy is discretisation, not a wrong chain.
TABLE_REL = 5e-4
LOSS_REL = 3e-3


def test_efficiency_tables_of_speed_and_effort_in_traction_and_regeneration():
    run = simulate(mapped_train("regenerative"), make(corridor_doc(20000.0)))
    e = {k: v * KWH_J for k, v in run.energy.items() if k != "fuel_gallons"}
    assert e["wheel_traction"] == pytest.approx(F * D, rel=1e-9)
    assert e["gear_losses_traction"] == pytest.approx(F * D / 0.8 - F * D, rel=1e-9)  # effort fraction 0.5 -> 0.8
    assert e["motor_losses_traction"] == pytest.approx(MOTOR_IN - F * D / 0.8, rel=LOSS_REL)
    assert e["power_conditioner_losses_traction"] == pytest.approx(MOTOR_IN / 0.95 - MOTOR_IN, rel=TABLE_REL)
    assert e["gross_input"] == pytest.approx(MOTOR_IN / 0.95, rel=TABLE_REL)
    # regeneration back through the same chain, the gear at full effort (0.9)
    assert e["electric_brake_wheel"] == pytest.approx(F * D, rel=1e-9)
    assert e["gear_losses_braking"] == pytest.approx(0.1 * F * D, rel=1e-9)
    assert e["motor_losses_braking"] == pytest.approx(0.9 * F * D - MOTOR_OUT, rel=LOSS_REL)
    assert e["power_conditioner_losses_braking"] == pytest.approx(0.05 * MOTOR_OUT, rel=TABLE_REL)
    assert e["regenerated"] == pytest.approx(0.95 * MOTOR_OUT, rel=TABLE_REL)
    assert e["dynamic_brake_resistors"] == 0.0 and e["friction_brakes"] == pytest.approx(0.0, abs=1e-3)
    assert abs(run.ledger_residual_kwh) < 1e-3 * run.energy["gross_input"]


def test_dynamic_brake_ends_in_the_resistors_after_gear_and_motor():
    run = simulate(mapped_train("dynamic"), make(corridor_doc(20000.0)))
    e = {k: v * KWH_J for k, v in run.energy.items()}
    assert e["regenerated"] == 0.0 and e["power_conditioner_losses_braking"] == 0.0
    assert e["dynamic_brake_resistors"] == pytest.approx(MOTOR_OUT, rel=TABLE_REL)
    assert e["gear_losses_braking"] == pytest.approx(0.1 * F * D, rel=1e-9)
    assert e["net_input"] == e["gross_input"]
    assert abs(run.ledger_residual_kwh) < 1e-3 * run.energy["gross_input"]


def test_table_effect_converges_under_step_refinement():
    def error(step_s: float) -> float:
        run = simulate(mapped_train("regenerative"), make(corridor_doc(20000.0)), step_s=step_s)
        return abs(run.energy["gross_input"] * KWH_J / (MOTOR_IN / 0.95) - 1)

    coarse, fine = error(2.0), error(0.25)
    assert fine < coarse / 10 and fine < 2e-5  # step^1.5: 8x finer step, about 20x smaller error


def thermal_train(kind: str, basis: str, density: str | None = None):
    """The test EMU re-powered: 20 gal/h at idle plus 0.1 gal/kWh (linear, 0-5000 kW), dynamic brake."""
    doc = trainset_doc(braking={"service_deceleration": "1 m/s**2", "electric_brake": "dynamic",
                                "electric_brake_power": "3 MW"})
    doc["propulsion"] = {"type": kind, "max_tractive_effort": "200 kN", "rated_power": "3 MW", "engines": 2,
                         "fuel_curve_basis": basis,
                         "fuel_curve": [{"power": "0 kW", "fuel_rate": "20 gallon/hour"},
                                        {"power": "5000 kW", "fuel_rate": "520 gallon/hour"}]}
    if density is not None:
        doc["propulsion"]["fuel_energy_density"] = density
    return make(doc)


def unwired(dwell: str = "0 s"):
    stations = [{"name": "A", "position": "0 m"}, {"name": "B", "position": "9000 m", "dwell": dwell},
                {"name": "C", "position": "20000 m"}]
    return make(corridor_doc(20000.0, stations=stations, electrification=[]))


@pytest.mark.parametrize(("kind", "density", "kwh_per_gallon"),
                         [("diesel", None, 37.9), ("gas_turbine", "36.5 kWh/gallon", 36.5)])
@pytest.mark.parametrize("basis", ["wheel", "engine"])
def test_fuel_from_the_fuel_curve_in_gallons_and_kwh(kind, density, kwh_per_gallon, basis):
    run = simulate(thermal_train(kind, basis, density), unwired("120 s"))
    e = run.energy
    hours = run.summary["run_time_s"] / 3600.0  # including the dwell at B, where the engine idles
    # the curve is linear: gallons = 20 gal/h x time + 0.1 gal/kWh x the energy the curve's power measures
    drawn = e["wheel_traction"] + e["auxiliaries"] if basis == "wheel" else e["gross_input"]
    assert e["fuel_gallons"] == pytest.approx(20.0 * hours + 0.1 * drawn, rel=1e-9)
    assert e["fuel_energy"] == pytest.approx(e["fuel_gallons"] * kwh_per_gallon, rel=1e-9)
    assert e["dynamic_brake_resistors"] == pytest.approx(e["electric_brake_wheel"] * 0.97 * 0.92, rel=1e-9)
    assert e["regenerated"] == 0.0
    assert abs(run.ledger_residual_kwh) < 1e-3 * e["gross_input"]


@pytest.mark.parametrize("basis", ["wheel", "engine"])
def test_idle_fuel_while_dwelling(basis):
    # 600 s more dwell at B burns the rate at the auxiliary load (80 kW): (20 + 0.1 x 80) gal/h x 1/6 h = 4.667 gal
    short = simulate(thermal_train("diesel", basis), unwired("0 s"))
    long = simulate(thermal_train("diesel", basis), unwired("600 s"))
    assert long.summary["run_time_s"] - short.summary["run_time_s"] == pytest.approx(600.0, rel=1e-12)
    assert long.energy["fuel_gallons"] - short.energy["fuel_gallons"] == pytest.approx(28.0 / 6.0, rel=1e-9)
    assert long.energy["auxiliaries"] - short.energy["auxiliaries"] == pytest.approx(80.0 / 6.0, rel=1e-9)


# --- line receptivity (issue 14 item 6): what the supply refuses goes to the resistors, else to the friction brake

def receptive_line(receptivity: float | None, **section: str):
    wire = {"start": "0 m", "end": "20000 m", "voltage": "25 kV", "frequency": "60 Hz", **section}
    if receptivity is not None:
        wire["receptivity"] = receptivity
    return make(corridor_doc(20000.0, electrification=[wire]))


def regen_train(resistors: bool | None = None, **propulsion: object):
    """The test EMU (20 kW auxiliaries per car, 3 MW regenerative brake) with constant chain efficiencies."""
    doc = trainset_doc()
    if resistors is not None:
        doc["braking"] = dict(doc["braking"], brake_resistors=resistors)
    doc["propulsion"] = dict(doc["propulsion"], **propulsion)
    return make(doc)


CHAIN = 0.97 * 0.92 * 0.96


def test_receptivity_one_reproduces_the_unstated_default_exactly():
    stated, default = simulate(regen_train(), receptive_line(1.0)), simulate(regen_train(), receptive_line(None))
    assert stated.energy == default.energy
    assert stated.energy["regeneration_refused"] == 0.0 and stated.energy["regenerated"] > 0
    assert default.assumptions and "receptivity not stated" in default.assumptions[0]
    assert not any("receptivity" in a for a in stated.assumptions)


@pytest.mark.parametrize("resistors", [None, False, True])
def test_half_receptivity_halves_the_regenerated_term_and_the_ledger_closes(resistors):
    full = simulate(regen_train(resistors), receptive_line(1.0))
    half = simulate(regen_train(resistors), receptive_line(0.5))
    f, h = full.energy, half.energy
    assert h["regenerated"] == pytest.approx(0.5 * f["regenerated"], rel=1e-12)
    assert h["regeneration_refused"] == pytest.approx(0.5 * f["regenerated"], rel=1e-12)
    assert abs(half.ledger_residual_kwh) < 1e-9 * h["gross_input"]
    # the braking effort, hence the run, is the same: only where the braking energy goes changes
    assert half.summary["run_time_s"] == full.summary["run_time_s"]
    assert h["wheel_traction"] == f["wheel_traction"] and h["gross_input"] == pytest.approx(f["gross_input"], rel=1e-12)
    braking = f["electric_brake_wheel"] + f["friction_brakes"]
    assert h["electric_brake_wheel"] + h["friction_brakes"] == pytest.approx(braking, rel=1e-12)
    refused = h["regeneration_refused"]
    if resistors:
        # the resistors take the refused energy at the drive's dc link, before the power conditioner
        assert h["dynamic_brake_resistors"] == pytest.approx(refused / 0.96, rel=1e-12)
        assert h["friction_brakes"] == f["friction_brakes"] and h["electric_brake_wheel"] == f["electric_brake_wheel"]
        assert h["power_conditioner_losses_braking"] == pytest.approx(
            f["power_conditioner_losses_braking"] - refused / 0.96 * 0.04, rel=1e-9)
    else:
        # no resistors: the electric brake gives way to the friction brake by the refused energy at the wheel
        assert h["dynamic_brake_resistors"] == 0.0
        assert h["friction_brakes"] - f["friction_brakes"] == pytest.approx(refused / CHAIN, rel=1e-9)
        assert h["motor_losses_braking"] == pytest.approx(f["motor_losses_braking"] * (1 - refused / CHAIN
                                                                                      / f["electric_brake_wheel"]),
                                                          rel=1e-9)
    if resistors is None:
        assert any("No brake resistors stated" in a for a in half.assumptions)


def test_a_line_that_refuses_everything_returns_nothing():
    run = simulate(regen_train(True), receptive_line(0.0))
    e = run.energy
    assert e["regenerated"] == pytest.approx(0.0, abs=1e-12 * e["gross_input"])  # round-off of aux - (P - refused)
    assert e["dynamic_brake_resistors"] > 0 and abs(run.ledger_residual_kwh) < 1e-9 * e["gross_input"]


def test_receptivity_follows_the_sections():
    # a refusing section over the braking into B only: regeneration there is all refused
    line = make(corridor_doc(20000.0, electrification=[
        {"start": "0 m", "end": "15000 m", "voltage": "25 kV", "frequency": "60 Hz", "receptivity": 1.0},
        {"start": "15000 m", "end": "20000 m", "voltage": "25 kV", "frequency": "60 Hz", "receptivity": 0.0}]))
    split, full = simulate(regen_train(True), line), simulate(regen_train(True), receptive_line(1.0))
    assert 0 < split.energy["regenerated"] < full.energy["regenerated"]
    assert split.energy["regenerated"] + split.energy["regeneration_refused"] == pytest.approx(
        full.energy["regenerated"], rel=1e-12)


def test_a_dynamic_brake_cannot_lack_resistors():
    from ipeep.errors import InputError

    with pytest.raises(InputError, match="brake_resistors"):
        make(trainset_doc(braking={"service_deceleration": "1 m/s**2", "electric_brake": "dynamic",
                                   "electric_brake_power": "3 MW", "brake_resistors": False}))


# --- complex power on an ac line (issue 15 item 8): S = P / pf, Q = P tan(acos pf), plus the auxiliaries' kvar

def ac_train(aux_kw: str = "0 kW", aux_kvar: str | None = None, pf: float = 0.8):
    """The test EMU with a dynamic brake (the converters pass traction only) and stated auxiliaries."""
    doc = trainset_doc(braking={"service_deceleration": "1 m/s**2", "electric_brake": "dynamic",
                                "electric_brake_power": "3 MW"})
    car = dict(doc["vehicle_types"]["car"], auxiliary_power=aux_kw)
    if aux_kvar is not None:
        car["auxiliary_reactive_power"] = aux_kvar
    doc["vehicle_types"]["car"] = car
    doc["propulsion"] = dict(doc["propulsion"], power_factor=pf)
    return make(doc)


def test_apparent_power_is_real_power_over_the_power_factor():
    run = simulate(ac_train(), make(corridor_doc()))
    i, e = run.intensity, run.energy
    assert i["peak_apparent_power_kva"] == pytest.approx(i["peak_power_kw"] / 0.8, rel=1e-12)
    assert i["reactive_energy_kvarh"] == pytest.approx(e["gross_input"] * 0.75, rel=1e-12)  # tan(acos 0.8) = 0.75
    assert i["average_power_factor"] == pytest.approx(0.8, rel=1e-12)


def test_auxiliary_reactive_load_adds_to_the_propulsion_reactive_power():
    # 4 cars x (20 kW, 10 kvar): reactive = 0.75 x traction input + 40 kvar x run time
    run = simulate(ac_train("20 kW", "10 kvar", pf=0.8), make(corridor_doc()))
    e, i = run.energy, run.intensity
    hours = run.summary["run_time_s"] / 3600.0
    traction_in = e["gross_input"] - e["auxiliaries"]
    assert e["auxiliaries"] == pytest.approx(80.0 * hours, rel=1e-12)
    assert i["reactive_energy_kvarh"] == pytest.approx(0.75 * traction_in + 40.0 * hours, rel=1e-12)
    # between the propulsion's 0.8 and the auxiliaries' 20 / sqrt(20^2 + 10^2) = 0.894
    assert 0.8 < i["average_power_factor"] < 20 / 500**0.5
    assert not any("reactive power not stated" in a for a in run.assumptions)


def test_unity_power_factor_and_dc_lines():
    unity = simulate(ac_train(pf=1.0), make(corridor_doc()))
    assert unity.intensity["reactive_energy_kvarh"] == 0.0
    assert unity.intensity["peak_apparent_power_kva"] == pytest.approx(unity.intensity["peak_power_kw"], rel=1e-12)
    dc = make(corridor_doc(electrification=[{"start": "0 m", "end": "20000 m", "voltage": "25 kV",
                                             "frequency": "0 Hz"}]))
    run = simulate(ac_train(), dc)
    assert run.intensity["peak_apparent_power_kva"] is None and run.intensity["reactive_energy_kvarh"] is None


def test_reactive_power_closed_form():
    import numpy as np

    from ipeep.tpc.supply import complex_power

    q, s = complex_power(np.array([1000.0, -500.0]), np.array([1000.0, -500.0]), 0.6, 0.0)
    assert q == pytest.approx([1000.0 * 4 / 3, 500.0 * 4 / 3], rel=1e-12)  # tan(acos 0.6) = 4/3
    assert s == pytest.approx([1000.0 / 0.6, 500.0 / 0.6], rel=1e-12)


# --- line voltage (issue 15 item 8): the power-limited effort scales with the voltage at the pantograph

def test_power_limited_effort_scales_with_the_useful_line_voltage():
    from ipeep.tpc.capability import capability
    from ipeep.tpc.supply import voltage_factor

    train = regen_train()  # 25 kV nominal, 5 MW, 200 kN
    low = receptive_line(1.0, useful_voltage="20 kV")
    k = voltage_factor(train, low, 0.0, 20000.0)
    assert k == pytest.approx(0.8, rel=1e-12)
    cap = capability(train, voltage_factor=k)
    assert cap.lookup(cap.tractive, 40.0) == pytest.approx(0.8 * 5e6 / 40.0, rel=1e-12)  # 100 kN at 40 m/s
    assert cap.lookup(cap.tractive, 10.0) == pytest.approx(200e3, rel=1e-12)  # below the (lower) base speed
    # at or above the nominal voltage the rating binds
    assert voltage_factor(train, receptive_line(1.0, useful_voltage="27.5 kV"), 0.0, 20000.0) == 1.0
    assert voltage_factor(train, receptive_line(1.0), 0.0, 20000.0) == 1.0
    run, nominal = simulate(train, low), simulate(train, receptive_line(1.0))
    assert run.summary["line_voltage_factor"] == pytest.approx(0.8, rel=1e-12)
    assert run.summary["run_time_s"] > nominal.summary["run_time_s"]
    assert abs(run.ledger_residual_kwh) < 1e-9 * run.energy["gross_input"]


def test_a_supply_of_another_system_is_run_as_if_equipped_for_it():
    # a 25 kV train under 11 kV (outside 25 kV +- 5 %, no range stated): not scaled by 0.44, but named
    from ipeep.tpc.supply import rated_voltage_range, voltage_factor

    train = regen_train()
    assert rated_voltage_range(train) == pytest.approx((23750.0, 26250.0), rel=1e-12)
    foreign = receptive_line(1.0, voltage="11 kV")
    assert voltage_factor(train, foreign, 0.0, 20000.0) == 1.0
    run = simulate(train, foreign)
    assert any("not the train's own" in a and "sec. 2.9 b" in a for a in run.assumptions)
    ranged = regen_train(line_voltage_min="19 kV", line_voltage_max="27.5 kV")
    assert voltage_factor(ranged, receptive_line(1.0, voltage="20 kV"), 0.0, 20000.0) == pytest.approx(0.8)


def test_the_lowest_section_voltage_of_the_run_applies():
    from ipeep.tpc.supply import voltage_factor

    stations = [{"name": "A", "position": "0 m"}, {"name": "B", "position": "20000 m"}]
    line = make(corridor_doc(30000.0, length="30000 m", stations=stations, electrification=[
                                 {"start": "0 m", "end": "10000 m", "voltage": "25 kV", "frequency": "60 Hz"},
                                 {"start": "10000 m", "end": "20000 m", "voltage": "25 kV", "frequency": "60 Hz",
                                  "useful_voltage": "22.5 kV"},
                                 {"start": "20000 m", "end": "30000 m", "voltage": "12.5 kV", "frequency": "60 Hz"}]))
    # 22.5 / 25 = 0.9, not the 12.5 kV beyond B (another system, and off the run)
    assert voltage_factor(regen_train(), line, 0.0, 20000.0) == pytest.approx(0.9, rel=1e-12)


def test_the_figure_a3_printout_shows_complex_power_and_assumptions():
    from typer.testing import CliRunner

    from tests.tpc.test_cli import _app

    res = CliRunner().invoke(_app(), ["run", "metroliner", "nec-washington-new-york", "--civil-only"])
    assert res.exit_code == 0, res.output
    text = " ".join(res.output.split())
    assert "peak apparent power (ac line)" in text and "kVA" in text and "kvarh" in text
    assert "refused by the line" in text and "line voltage factor on rated power 1.000" in text
    assert "assumed: Auxiliary reactive power not stated" in text


# --- on-board storage (figure A-3: "lost transferring into and out of storage")

def stored_train(initial: float, capacity: str = "1 kWh"):
    """The dynamic-brake EMU (no auxiliaries) with a store far more powerful than the train, of small capacity:
    the capacity binds, so the energy moved in and out is known in closed form."""
    doc = trainset_doc(braking={"service_deceleration": "1 m/s**2", "electric_brake": "dynamic",
                                "electric_brake_power": "3 MW"})
    doc["vehicle_types"]["car"] = dict(doc["vehicle_types"]["car"], auxiliary_power="0 kW")
    doc["propulsion"] = dict(doc["propulsion"], energy_storage={
        "capacity": capacity, "max_power": "100 MW", "charge_efficiency": 0.9, "discharge_efficiency": 0.8,
        "initial_charge": initial})
    return make(doc)


def test_an_empty_store_fills_from_braking_and_the_ledger_closes():
    run, plain = simulate(stored_train(0.0), make(corridor_doc())), simulate(ac_train(), make(corridor_doc()))
    e, p = run.energy, plain.energy
    c = 1.0  # kWh: the store ends full, having taken c / 0.9 from the dc link
    assert e["storage_energy_reduction"] == pytest.approx(-c, rel=1e-9)
    assert e["storage_losses"] == pytest.approx(c / 0.9 * 0.1, rel=1e-9)
    assert e["dynamic_brake_resistors"] == pytest.approx(p["dynamic_brake_resistors"] - c / 0.9, rel=1e-9)
    assert e["gross_input"] == pytest.approx(p["gross_input"], rel=1e-12)  # nothing stored to give back
    assert abs(run.ledger_residual_kwh) < 1e-9 * e["gross_input"]


def test_a_full_store_gives_back_before_the_line_and_fills_again():
    run, plain = simulate(stored_train(1.0), make(corridor_doc())), simulate(ac_train(), make(corridor_doc()))
    e, p = run.energy, plain.energy
    c = 1.0  # kWh: c x 0.8 delivered to the dc link in the first acceleration, then refilled in braking
    assert p["gross_input"] - e["gross_input"] == pytest.approx(c * 0.8 / 0.96, rel=1e-9)
    assert e["storage_energy_reduction"] == pytest.approx(0.0, abs=1e-9)
    assert e["storage_losses"] == pytest.approx(c * (1 - 0.8) + c / 0.9 * 0.1, rel=1e-9)
    assert abs(run.ledger_residual_kwh) < 1e-9 * e["gross_input"]


def test_the_store_power_limit_binds():
    # 10 kW store on a 20 km run: it charges at most 10 kW x the braking time
    doc = trainset_doc(braking={"service_deceleration": "1 m/s**2", "electric_brake": "dynamic",
                                "electric_brake_power": "3 MW"})
    doc["propulsion"] = dict(doc["propulsion"], energy_storage={
        "capacity": "1 MWh", "max_power": "10 kW", "charge_efficiency": 1.0, "discharge_efficiency": 1.0})
    run = simulate(make(doc), make(corridor_doc()))
    braking_s = 40.0 / 1.0  # from the 40 m/s line speed at about 1 m/s^2
    assert 0 < -run.energy["storage_energy_reduction"] <= 10.0 * braking_s * 1.05 / 3600.0
    assert run.energy["storage_losses"] == 0.0
    assert abs(run.ledger_residual_kwh) < 1e-9 * run.energy["gross_input"]


@pytest.mark.parametrize("sections", [
    [],
    [(0.0, 15000.0, 1.0, 60.0), (15000.0, 20000.0, 0.0, 60.0)],
    [(1000.0, 9000.0, None, 60.0), (5000.0, 12000.0, 0.5, 0.0), (14000.0, 18000.0, 0.8, 25.0)],
    [(0.0, 20000.0, 0.9, 60.0), (3000.0, 3000.5, 0.1, 0.0), (3000.5, 6000.0, None, 0.0)],
])
def test_the_sections_lookup_is_the_rule_at_and_between_every_end(sections):
    """``Sections.index`` (one binary search) gives the section of the plain rule (the later of two overlapping
    sections, a boundary belonging to the later one, -1 in a gap) at every end, on both sides of it and inside."""
    import numpy as np

    from ipeep.tpc.supply import Sections, _section_index

    corridor = make(corridor_doc(20000.0, electrification=[
        {"start": f"{a} m", "end": f"{b} m", "voltage": "25 kV" if f else "3 kV", "frequency": f"{f} Hz",
         **({} if r is None else {"receptivity": r})} for a, b, r, f in sections]))
    ends = np.array([x for a, b, _, _ in sections for x in (a, b)] + [0.0, 20000.0])
    x = np.concatenate((ends, np.nextafter(ends, -np.inf), np.nextafter(ends, np.inf),
                        np.random.default_rng(2).uniform(-100.0, 20100.0, 2000)))
    lookup = Sections.of(corridor)
    assert np.array_equal(lookup.index(x), _section_index(corridor, x))
    assert lookup.receptivity.tolist() == [1.0 if r is None else r for _, _, r, _ in sections] + [0.0]
    assert lookup.frequency.tolist() == [f for *_, f in sections] + [0.0]
