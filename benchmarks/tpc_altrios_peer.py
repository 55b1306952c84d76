"""ALTRIOS side of ``benchmarks/tpc_speed.py``: run in the benchmark's own venv, never imported by ipeep.

Builds the synthetic 100-mile route as a one-link ALTRIOS network (speed limits, a 1 % grade, a curve from a
heading change) and ALTRIOS's default diesel consist (two ``Locomotive.default()`` and eight
``Intermodal_Empty`` cars, their speed limit raised to the route's), and serves timed runs of
``SpeedLimitTrainSim.walk_timed_path`` at 1-s steps, so that the caller can interleave them with its own runs.

Usage: ``/work/bench-venv/bin/python benchmarks/tpc_altrios_peer.py ROUTE.json``. The first line printed is a
JSON description of the train and of the run (masses, resistance, power, brakes, start and end positions) from
which the caller builds the same train; then every line ``run`` read from stdin is answered by one JSON line
with the run's compute time, run time and wheel energy. Errors are printed as ``{"ok": false, ...}``.
"""

from __future__ import annotations

import json
import math
import sys
import tempfile
import time
from pathlib import Path

TERMINAL_M = 1000.0
CARS = 8
LOCOMOTIVES = 2


def network_doc(route: dict) -> list:
    length = route["length_m"]
    elevs = [{"offset_meters": x, "elev_meters": h} for x, h in route["elevation"]]
    headings = [{"offset_meters": x, "heading_radians": h} for x, h in route["headings"]]
    limits = [{"offset_start_meters": a, "offset_end_meters": b, "speed_meters_per_second": v}
              for a, b, v in route["limits"]]

    def link(idx: int, flip: int, el: list, hd: list, lim: list, nxt: int = 0, prev: int = 0,
             size: float = length) -> dict:
        return {"idx_curr": idx, "idx_flip": flip, "idx_next": nxt, "idx_next_alt": 0, "idx_prev": prev,
                "idx_prev_alt": 0, "length_meters": size, "elevs": el, "headings": hd,
                "speed_set": {"speed_limits": lim, "speed_params": [], "is_head_end": False},
                "cat_power_limits": [], "link_idxs_lockout": []}

    # A -> B is link 1; B lies at the start of the short terminal link 2 (ALTRIOS's own corridor demo layout);
    # links 3 and 4 are the reverse direction
    tail = TERMINAL_M
    end_el = [{"offset_meters": 0.0, "elev_meters": elevs[-1]["elev_meters"]},
              {"offset_meters": tail, "elev_meters": elevs[-1]["elev_meters"]}]
    end_hd = [{"offset_meters": 0.0, "heading_radians": headings[-1]["heading_radians"]},
              {"offset_meters": tail, "heading_radians": headings[-1]["heading_radians"]}]
    end_lim = [{"offset_start_meters": 0.0, "offset_end_meters": tail, "speed_meters_per_second": 5.0}]

    rev_el = [{"offset_meters": length - e["offset_meters"], "elev_meters": e["elev_meters"]} for e in elevs[::-1]]
    rev_hd = [{"offset_meters": length - h["offset_meters"], "heading_radians": (h["heading_radians"] + math.pi)
               % (2 * math.pi)} for h in headings[::-1]]
    rev_lim = [{"offset_start_meters": length - x["offset_end_meters"], "offset_end_meters":
                length - x["offset_start_meters"], "speed_meters_per_second": x["speed_meters_per_second"]}
               for x in limits[::-1]]
    dummy = link(0, 0, [], [], [])
    dummy.update(length_meters=0.0, speed_set=None)
    return [{"max_grade": 0.06, "max_curv_radians_per_meter": 0.01, "max_heading_step_radians": 0.24,
             "max_elev_step_meters": 0.0},
            [dummy, link(1, 4, elevs, headings, limits, nxt=2), link(2, 3, end_el, end_hd, end_lim, prev=1, size=tail),
             link(3, 2, end_el, end_hd, end_lim, nxt=4, size=tail), link(4, 1, rev_el, rev_hd, rev_lim, prev=3)]]


class Peer:
    """The ALTRIOS network, consist and timed path of the route, ready for repeated runs."""

    def __init__(self, route: dict):
        import altrios as alt
        import yaml

        self.alt = alt
        tmp = Path(tempfile.mkdtemp())
        net_path = tmp / "network.yaml"
        net_path.write_text(yaml.safe_dump(network_doc(route)))
        loc_path = tmp / "locations.csv"
        loc_path.write_text("Location ID,Link Index,Offset (m),Is Front End,Grid Emissions Region,"
                            "Electricity Price Region,Liquid Fuel Price Region\n"
                            "A,1,0,FALSE,MROWc,MN,MN\nA,4,0,FALSE,MROWc,MN,MN\n"
                            "B,2,0,FALSE,MROWc,MN,MN\nB,3,0,FALSE,MROWc,MN,MN\n")
        self.network = alt.Network.from_file(str(net_path))
        self.location_map = alt.import_locations(str(loc_path))
        car_doc = alt.RailVehicle.from_file(alt.resources_root() / "rolling_stock/Intermodal_Empty.yaml").to_pydict()
        self.car_speed_max = max(v for _, _, v in route["limits"])
        car_doc["speed_max_meters_per_second"] = self.car_speed_max  # the default is 20 m/s, below the route's
        self.car = car_doc
        cars = alt.RailVehicle.from_pydict(car_doc)
        config = alt.TrainConfig(rail_vehicles=[cars], n_cars_by_type={car_doc["car_type"]: CARS},
                                 train_length_meters=None, train_mass_kilograms=None)
        self.loco = alt.Locomotive.default().to_pydict()
        self.builder = alt.TrainSimBuilder(train_id="0", origin_id="A", destination_id="B", train_config=config,
                                           loco_con=alt.Consist([alt.Locomotive.default()] * LOCOMOTIVES))
        probe = self.sim()
        est_time_net, _ = alt.make_est_times(probe, self.network)
        self.timed_path = alt.run_dispatch(self.network, alt.SpeedLimitTrainSimVec([probe]), [est_time_net],
                                           False, False)[0]
        self.initial = probe.to_pydict()

    def sim(self):  # noqa: ANN201 (an ALTRIOS object)
        return self.builder.make_speed_limit_train_sim(location_map=self.location_map, save_interval=None)

    def run(self) -> dict:
        sim = self.sim()
        t0 = time.process_time()  # CPU time, as the caller measures its own runs
        sim.walk_timed_path(network=self.network, timed_path=self.timed_path)
        elapsed = time.process_time() - t0
        state = sim.to_pydict()["state"]
        self.final = state
        return {"ok": True, "compute_s": elapsed, "run_time_s": state["time_seconds"],
                "start_m": self.initial["state"]["offset_meters"], "end_m": state["offset_meters"],
                "wheel_energy_kwh": state["energy_whl_out_pos_joules"] / 3.6e6,
                "wheel_braking_kwh": state["energy_whl_out_neg_joules"] / 3.6e6}

    def describe(self) -> dict:
        """The train as ALTRIOS models it, in the quantities ipeep's trainset takes."""
        state, res = self.initial["state"], self.initial["train_res"]["Strap"]
        loco = self.loco["loco_type"]["ConventionalLoco"]
        wheel_power = (loco["fc"]["pwr_out_max_watts"] * loco["gen"]["eta_interp"][-1]
                       * loco["edrv"]["eta_interp"][-1])
        weight = self.final["weight_static_newtons"]  # ALTRIOS's own gravity
        return {
            "ok": True, "version": getattr(self.alt, "__version__", "?"),
            "locomotives": LOCOMOTIVES, "cars": CARS,
            "locomotive_mass_kg": self.loco["mass_kilograms"], "car_mass_kg": self.car["mass_static_base_kilograms"],
            "car_length_m": self.car["length_meters"], "train_length_m": state["length_meters"],
            "car_axles": self.car["axle_count"],
            "rotating_mass_kg": state["mass_rot_kilograms"], "mass_kg": state["mass_static_kilograms"],
            # Strap resistance: bearing force + rolling ratio x weight (A), no B term, aerodynamic rho CdA v^2
            # (ALTRIOS leaves out the 1/2: 39.2 N/(m/s)^2 at 20 m/s for CdA 32 m^2, rho 1.225 kg/m^3)
            "davis_a_n": res["bearing"]["force_newtons"] + res["rolling"]["ratio"] * weight,
            "davis_b_n_s_per_m": res["davis_b"]["davis_b_seconds_per_meter"] * weight,
            "davis_c_kg_per_m": 1.225 * res["aerodynamic"]["cd_area_square_meters"],
            "wheel_power_w": LOCOMOTIVES * wheel_power,
            "max_tractive_effort_n": LOCOMOTIVES * self.loco["force_max_newtons"],
            "power_ramp_s": loco["fc"]["pwr_ramp_lag_seconds"],
            "brake_force_n": self.initial["fric_brake"]["force_max_newtons"],
            "speed_max_m_per_s": self.car_speed_max,
        }


def main() -> None:
    if len(sys.argv) != 2:
        raise SystemExit("usage: python benchmarks/tpc_altrios_peer.py ROUTE.json (started by benchmarks/tpc_speed.py, "
                         "which times ipeep against it)")
    route = json.loads(Path(sys.argv[1]).read_text())
    peer = Peer(route)
    first = peer.run()  # a warm-up run, which also gives the train's weight as ALTRIOS computes it
    print(json.dumps({**peer.describe(), **first}), flush=True)
    for line in sys.stdin:
        if line.strip() != "run":
            break
        print(json.dumps(peer.run()), flush=True)


if __name__ == "__main__":
    try:
        main()
    except Exception as exc:  # report to the caller, which still times ipeep
        print(json.dumps({"ok": False, "error": f"{type(exc).__name__}: {exc}"}), flush=True)
