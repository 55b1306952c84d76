"""pandas views of results (issue 16 item 2): columns and units, the constant-step view against the
integrator's own nodes, the ledger as a flow that closes, and the other models' tables against their arrays."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import ipeep
from ipeep.curves import curve_restrictions, curve_table
from ipeep.data import bundled_files
from ipeep.errors import InputError
from ipeep.frames import MAX_RESAMPLED_ROWS, resample, unit_of
from ipeep.tpc.flow import energy_flow
from ipeep.tpc.run import Trajectory

FILES = bundled_files()


@pytest.fixture(scope="module")
def nec():
    return ipeep.load(FILES["corridors/nec-washington-new-york.yaml"])


@pytest.fixture(scope="module")
def metroliner_run(nec):
    train = ipeep.load(FILES["trainsets/metroliner.yaml"])
    return ipeep.simulate(train, nec, restrictions=curve_restrictions(train, nec))


@pytest.fixture(scope="module")
def diesel_run():
    train = ipeep.load(FILES["trainsets/f40ph-amfleet.yaml"])
    route = ipeep.load(FILES["corridors/la-san-diego.yaml"])
    return ipeep.simulate(train, route)


def test_unit_suffixes():
    assert [unit_of(c) for c in ("speed_m_per_s", "acceleration_m_per_s2", "position_m", "time_s", "effort_n",
                                 "power_w", "energy_j", "net_input_kwh", "npv_usd", "load_ratio")] == \
        ["m/s", "m/s²", "m", "s", "N", "W", "J", "kWh", "USD", "-"]


def test_run_frame_is_the_trajectory_with_units(metroliner_run):
    df = metroliner_run.to_frame()
    assert tuple(df.columns) == Trajectory.COLUMNS
    assert df.attrs["units"] == {"position_m": "m", "time_s": "s", "speed_m_per_s": "m/s",
                                 "acceleration_m_per_s2": "m/s²", "effort_n": "N", "power_w": "W", "energy_j": "J"}
    t = metroliner_run.trajectory
    assert np.array_equal(df["speed_m_per_s"].to_numpy(), t.speed_m_per_s)
    assert df["time_s"].iloc[-1] == metroliner_run.summary["run_time_s"]


def test_stations_and_ledger_frames(metroliner_run):
    st = metroliner_run.stations_frame()
    assert st.index[0] == "Washington Union Station" and st["stop"].dtype == bool
    assert st["dwell_s"].sum() == pytest.approx(metroliner_run.summary["dwell_time_s"])
    led = metroliner_run.ledger_frame()
    assert led.loc["net_input", "energy_kwh"] == metroliner_run.energy["net_input"]
    supply = led.loc[led["side"] == "supply", "energy_kwh"].sum()
    sinks = led.loc[led["side"].isin(["loss", "return"]), "energy_kwh"].sum()
    assert supply - sinks == pytest.approx(metroliner_run.ledger_residual_kwh, abs=1e-6)
    assert led.loc["regenerated", "side"] == "return"


def test_a_diesels_flow_closes_on_the_fuel_with_the_engine_loss(diesel_run):
    e = diesel_run.energy
    flow = {term: (value, side) for term, value, side in energy_flow(diesel_run)}
    assert flow["fuel_energy"] == (e["fuel_energy"], "supply") and "gross_input" not in flow
    assert flow["engine_losses"][0] == pytest.approx(e["fuel_energy"] - e["gross_input"])
    assert flow["engine_losses"][0] > 0.4 * e["fuel_energy"]  # a diesel engine turns well under 60 % into power
    supply = sum(v for v, s in flow.values() if s == "supply")
    sinks = sum(v for v, s in flow.values() if s != "supply")
    assert supply - sinks == pytest.approx(diesel_run.ledger_residual_kwh, abs=1e-6)
    assert diesel_run.ledger_frame().attrs["fuel_gallons"] == e["fuel_gallons"]


def _at_node_times(run, nodes, step):
    fine = run.to_frame(every_s=step)
    moving = nodes["speed_m_per_s"] > 1.0
    t = nodes.loc[moving, "time_s"].to_numpy()
    return (np.abs(np.interp(t, fine["time_s"], fine["position_m"]) - nodes.loc[moving, "position_m"]).max(),
            np.abs(np.interp(t, fine["time_s"], fine["speed_m_per_s"]) - nodes.loc[moving, "speed_m_per_s"]).max())


def test_constant_time_step_follows_the_nodes(metroliner_run):
    nodes = metroliner_run.to_frame()
    fine = metroliner_run.to_frame(every_s=0.2)
    assert np.allclose(np.diff(fine["time_s"].to_numpy()[:-1]), 0.2)
    assert fine["time_s"].iloc[-1] == pytest.approx(metroliner_run.summary["run_time_s"])
    assert fine["position_m"].iloc[-1] == pytest.approx(nodes["position_m"].iloc[-1])
    assert fine["energy_j"].iloc[-1] == pytest.approx(nodes["energy_j"].iloc[-1])
    assert fine["speed_m_per_s"].min() >= 0.0 and np.all(np.diff(fine["position_m"]) >= 0)
    # interpolated back to the nodes' own times the constant-step view gives the nodes: v is linear in t within
    # a step, so the only error is where two samples straddle a change of acceleration, |a1 - a2| dt / 4
    # (under 0.8 m/s^2 x 0.2 s / 4 here), and it shrinks with the step
    coarse_x, coarse_v = _at_node_times(metroliner_run, nodes, 0.2)
    fine_x, fine_v = _at_node_times(metroliner_run, nodes, 0.05)
    assert coarse_v < 0.2 * 0.8 / 4 * 1.5 and coarse_x < 0.05
    assert fine_v < coarse_v / 3 and fine_x < coarse_x / 3


def test_constant_distance_step_gives_passing_times(metroliner_run):
    nodes = metroliner_run.to_frame()
    every = metroliner_run.to_frame(every_m=10.0)
    assert np.allclose(np.diff(every["position_m"].to_numpy()[:-1]), 10.0)
    assert np.all(np.diff(every["time_s"]) >= 0)
    assert every["energy_j"].iloc[-1] == pytest.approx(nodes["energy_j"].iloc[-1])
    moving = nodes["speed_m_per_s"] > 1.0
    x = nodes.loc[moving, "position_m"].to_numpy()

    def error(step):
        df = metroliner_run.to_frame(every_m=step)
        v2 = np.interp(x, df["position_m"], df["speed_m_per_s"] ** 2)  # v^2 linear in s within a step
        return (np.abs(np.interp(x, df["position_m"], df["time_s"]) - nodes.loc[moving, "time_s"]).max(),
                np.abs(np.sqrt(v2) - nodes.loc[moving, "speed_m_per_s"]).max())

    (coarse_t, coarse_v), (fine_t, fine_v) = error(10.0), error(2.5)
    assert coarse_t < 0.1 and coarse_v < 0.3  # samples straddling a change of acceleration
    assert fine_t < coarse_t / 3 and fine_v < coarse_v / 3


@pytest.mark.parametrize("kw", [{}, {"every_s": 1.0, "every_m": 1.0}, {"every_s": 0.0}, {"every_m": -5.0},
                                {"every_s": math.nan}, {"every_m": 1e-6}])
def test_bad_steps_are_refused(metroliner_run, kw):
    with pytest.raises(InputError):
        resample(metroliner_run, **kw)


def test_a_step_too_fine_for_the_run_is_refused_with_the_finest_it_allows(metroliner_run):
    # the NEC run (about 2.7 h) at 5 ms would be some two million rows (a 200 MB CSV): refused, naming a step that
    # fits, which is itself accepted
    run_time = metroliner_run.summary["run_time_s"]
    with pytest.raises(InputError, match="needs a step of at least") as err:
        resample(metroliner_run, every_s=0.005)
    assert err.value.problems[0].field == "every"
    finest = float(str(err.value).split("at least ")[1].split()[0])
    assert finest == pytest.approx(run_time / MAX_RESAMPLED_ROWS, rel=1e-2)
    assert len(resample(metroliner_run, every_s=finest * 1.01)) <= MAX_RESAMPLED_ROWS + 1


def test_curve_table_frame(nec):
    train = ipeep.load(FILES["trainsets/metroliner.yaml"])
    table = curve_table(train, nec)
    df = table.to_frame()
    assert len(df) == len(table.curves) * len(table.vehicles)
    assert df["limiting_speed_m_per_s"].dtype == float and df.attrs["units"]["radius_m"] == "m"
    lowest = df[df["lowest_of_curve"]].groupby("curve")["limiting_speed_m_per_s"].min().to_numpy()
    assert lowest == pytest.approx(table.lowest_speed_m_per_s)


def test_cash_flow_and_ride_and_curving_frames(metroliner_run):
    from ipeep.curving import assess_curving
    from ipeep.economics.lcc import LifeCycleCost
    from ipeep.ride import ride_quality
    from ipeep.units import INCH_M, MPH_M_PER_S

    train = ipeep.load(FILES["trainsets/metroliner.yaml"])
    coach = train.vehicles[0]
    ride = ride_quality(coach, 100 * MPH_M_PER_S, "nec-1975")
    bands = ride.to_frame()
    assert bands.index.name == "centre_hz" and len(bands) == len(ride.bands.centre_hz)
    for name, p in ride.positions.items():
        assert bands[f"{name}_vertical_g"].to_numpy() == pytest.approx(p.band_rms_vertical_g)
    a = assess_curving(coach, 582.0, 4 * INCH_M, 60 * MPH_M_PER_S)
    wheels = a.results[0].to_frame()
    assert list(wheels.index) == ["front_outer", "front_inner", "rear_outer", "rear_inner"]
    assert wheels["l_over_v"].to_numpy() == pytest.approx(a.results[0].l_over_v)
    assert wheels["lateral_n"].to_numpy() == pytest.approx(
        wheels[["lateral_creep_n", "flange_n", "gravitational_n"]].sum(axis=1).to_numpy())
    assert wheels.attrs["units"]["vertical_n"] == "N"
    crit = a.to_frame()
    assert crit["utilisation"].max() == pytest.approx(a.governing.utilisation)
    assert crit.attrs["verdict"] == a.verdict
    years = np.arange(3)
    flows = {k: np.array([1.0, 2.0, 3.0]) for k in ("capital_usd", "operation_support_usd", "maintenance_usd",
                                                      "energy_usd", "crew_usd", "salvage_flow_usd", "total_usd")}
    lcc = LifeCycleCost(capital=None, horizon_years=2, discount_rate=0.1, salvage_usd=0.0, present_value_usd={},
                        npv_usd=1 + 2 / 1.1 + 3 / 1.21, equivalent_annual_cost_usd=0.0, cost_usd_per_seat_m=None,
                        years=years, discounted_usd=np.array([1.0, 2 / 1.1, 3 / 1.21]), **flows)
    cf = lcc.to_frame()
    assert cf["cumulative_discounted_usd"].iloc[-1] == pytest.approx(lcc.npv_usd)
    assert list(cf.index) == [0, 1, 2] and cf.attrs["units"]["total_usd"] == "USD"


def test_frames_are_pandas(metroliner_run):
    assert isinstance(metroliner_run.to_frame(every_m=1000.0), pd.DataFrame)
