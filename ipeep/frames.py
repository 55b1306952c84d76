"""pandas views of ipeep's results, for notebooks and spreadsheets.

The models compute with plain numpy arrays and return frozen dataclasses; the ``to_frame()`` methods of
those results call the functions here. Every column name carries its unit as a suffix (``speed_m_per_s``,
``position_m``, ``energy_kwh``), as in the JSON files, and ``DataFrame.attrs["units"]`` maps each column to
its unit in words (``"m/s"``, ``"kWh"``, ``"-"`` for a ratio, ``""`` for a label).

:func:`resample` gives a run at a constant step in time or in distance, exactly on the integrator's
motion: within each step the acceleration is constant (``v`` linear in time, ``v^2`` linear in distance,
sec. A.2 of the report), the per-step effort and power are held, and the cumulative energy is linear in time.

Each builder takes the result it views (a :class:`ipeep.tpc.run.Run`, a
:class:`ipeep.curving.truck.CurvingResult`, ...) without importing its module: the results' ``to_frame()``
methods import this one, so the arrows run one way.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.1.2 (outputs of the TPC) and A.2 (integration).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ipeep.errors import InputError

SUFFIX_UNITS = (("_m_per_s2", "m/s²"), ("_m_per_s", "m/s"), ("_kwh", "kWh"), ("_kw", "kW"), ("_usd", "USD"),
                ("_g2_per_hz", "g²/Hz"), ("_hz", "Hz"), ("_kg", "kg"), ("_m", "m"), ("_s", "s"), ("_n", "N"),
                ("_w", "W"), ("_j", "J"), ("_h", "h"), ("_g", "g"), ("_percent", "%"), ("_deg", "deg"),
                ("_gallons", "US gal"))
"""Column-name suffix -> unit, longest first (the naming convention of DEVELOPERS.md)."""

MAX_RESAMPLED_ROWS = 1_000_000
"""A constant-step view longer than this is refused (every loop and every output is bounded): a second's step over
eleven days of running, a metre's over 1,000 km; as CSV about 100 MB, written in a few seconds."""


def unit_of(column: str) -> str:
    """The unit a column name states by its suffix, ``"-"`` if none (a ratio, a count or a label).

    Parameters
    ----------
    column : str
        A unit-suffixed name such as ``speed_m_per_s``.

    Returns
    -------
    str
        ``"m/s"`` for ``speed_m_per_s``, ``"kWh"`` for ``net_input_kwh``, ``"-"`` for ``load_ratio``.
    """
    for suffix, unit in SUFFIX_UNITS:
        if column.endswith(suffix):
            return unit
    return "-"


def frame(data: Mapping[str, Any] | Sequence[Mapping[str, Any]], *, index: str | None = None,
          labels: Iterable[str] = ()) -> pd.DataFrame:
    """A DataFrame of columns or records with ``attrs["units"]`` filled from the column names.

    Parameters
    ----------
    data : mapping of column -> values, or sequence of records
        The table.
    index : str, optional
        Column to use as the index.
    labels : iterable of str
        Columns that hold text (unit ``""`` rather than ``"-"``).
    """
    df = pd.DataFrame(data)
    if index is not None:
        df = df.set_index(index)
    text = set(labels)
    df.attrs["units"] = {c: "" if c in text or df[c].dtype == object else unit_of(c) for c in df.columns}
    return df


# ------------------------------------------------------------------------------------------------ runs
def run_frame(run: Any) -> pd.DataFrame:
    """The trajectory at its nodes, with the columns of :attr:`ipeep.tpc.run.Trajectory.COLUMNS` (SI): the
    same layout as ``ipeep run --csv``.

    A stop appears twice (arrival and departure); per-step values (acceleration, effort, power) belong
    to the step that starts at the row.
    """
    t = run.trajectory
    return frame({c: np.asarray(getattr(t, c), dtype=float) for c in t.COLUMNS})


def stations_frame(run: Any) -> pd.DataFrame:
    """One row per station passed: ``position_m``, ``arrival_s``, ``departure_s``, ``dwell_s``, ``stop``."""
    df = frame([{**s, "dwell_s": s["departure_s"] - s["arrival_s"]} for s in run.stations], index="name",
               labels=("stop",))
    df.attrs["units"]["stop"] = ""
    return df


def segments_frame(run: Any) -> pd.DataFrame:
    """Station-to-station legs between stops (see :meth:`ipeep.tpc.run.Run.segments`)."""
    return frame(run.segments(), labels=("from", "to"))


def ledger_frame(run: Any) -> pd.DataFrame:
    """The energy ledger of figure A-3, one row per term with its value [kWh] (the fuel burnt in US gallons
    in ``attrs["fuel_gallons"]``).

    Columns ``energy_kwh`` and ``side``: ``supply`` for what enters the train (gross input, the reductions
    of potential and kinetic energy, and for a fuel-burning train the fuel's energy), ``return`` for
    regeneration, ``loss`` for each sink, ``total`` for the net input. For a diesel or gas-turbine train
    the engine's loss is ``fuel_energy - gross_input`` (the fuel burnt less the energy the engine delivered
    to the train's electrical or mechanical supply).
    """
    rows = [{"term": k, "energy_kwh": v, "side": side} for k, v, side in run.energy_flow()]
    rows.append({"term": "net_input", "energy_kwh": run.energy["net_input"], "side": "total"})
    rows.append({"term": "ledger_residual", "energy_kwh": run.ledger_residual_kwh, "side": "total"})
    df = frame(rows, index="term", labels=("side",))
    if "fuel_gallons" in run.energy:
        df.attrs["fuel_gallons"] = run.energy["fuel_gallons"]
    return df


def resample(run: Any, *, every_s: float | None = None, every_m: float | None = None) -> pd.DataFrame:
    """The trajectory at a constant step in time or distance, so that runs compare row by row.

    Parameters
    ----------
    run : Run
        A result of :func:`ipeep.simulate`.
    every_s : float, optional
        Time step [s]; rows at 0, ``every_s``, ... up to the run time (and its last instant).
    every_m : float, optional
        Distance step [m]; rows at 0, ``every_m``, ... from the start up to the distance run. A row that
        falls on a stop gives the departure.

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`run_frame`. Within a step of the integrator the acceleration ``a`` is
        constant: ``v(t) = v_i + a (t - t_i)``, ``s(t) = s_i + v_i (t - t_i) + a (t - t_i)^2 / 2`` and
        ``v(s)^2 = v_i^2 + 2 a (s - s_i)``; effort and power are those of the step, energy is linear in time.

    Raises
    ------
    InputError
        Neither or both steps given, a step that is not positive, or more than :data:`MAX_RESAMPLED_ROWS` rows.
    """
    if (every_s is None) == (every_m is None):
        raise InputError("give one of every_s or every_m", field="every")
    step = float(every_s if every_s is not None else every_m)
    if not (math.isfinite(step) and step > 0):
        raise InputError(f"the step must be positive, got {step!r}", field="every")
    t = run.trajectory
    s0 = t.position_m - t.position_m[0]
    span = float(t.time_s[-1] if every_s is not None else s0[-1])
    if span / step > MAX_RESAMPLED_ROWS:
        raise InputError(f"a step of {step:g} {'s' if every_s is not None else 'm'} gives more than "
                         f"{MAX_RESAMPLED_ROWS:,} rows; this run needs a step of at least "
                         f"{span / MAX_RESAMPLED_ROWS:.3g} {'s' if every_s is not None else 'm'}", field="every")
    grid = np.arange(0.0, span, step)
    grid = np.append(grid, span)
    v = t.speed_m_per_s
    ds = np.diff(s0)
    dt = np.diff(t.time_s)
    # each step's constant acceleration, from its end speeds and length (zero over a dwell)
    acc = np.where(ds > 0, (v[1:] ** 2 - v[:-1] ** 2) / (2.0 * np.where(ds > 0, ds, 1.0)), 0.0)
    if every_s is not None:
        i = np.clip(np.searchsorted(t.time_s, grid, side="right") - 1, 0, len(dt) - 1)
        tau = np.clip(grid - t.time_s[i], 0.0, dt[i])
        speed = np.maximum(v[i] + acc[i] * tau, 0.0)
        dist = np.minimum(s0[i] + v[i] * tau + 0.5 * acc[i] * tau ** 2, s0[i + 1])
        time = grid
    else:
        i = np.clip(np.searchsorted(s0, grid, side="right") - 1, 0, len(ds) - 1)
        # a distance on a dwell (ds == 0) belongs to the step after it; move to the moving step that holds it
        i = np.where((ds[i] == 0) & (i + 1 < len(ds)), i + 1, i)
        sigma = np.clip(grid - s0[i], 0.0, ds[i])
        speed = np.sqrt(np.maximum(v[i] ** 2 + 2.0 * acc[i] * sigma, 0.0))
        vm = v[i] + speed
        tau = np.where(vm > 0, 2.0 * sigma / np.where(vm > 0, vm, 1.0), 0.0)
        time = t.time_s[i] + np.minimum(tau, dt[i])
        dist = grid
    frac = np.where(dt[i] > 0, (time - t.time_s[i]) / np.where(dt[i] > 0, dt[i], 1.0), 0.0)
    energy = t.energy_j[i] + frac * (t.energy_j[i + 1] - t.energy_j[i])
    cols = {"position_m": t.position_m[0] + dist, "time_s": time, "speed_m_per_s": speed,
            "acceleration_m_per_s2": np.where(dt[i] > 0, acc[i], 0.0), "effort_n": t.effort_n[i],
            "power_w": t.power_w[i], "energy_j": energy}
    return frame(cols)


# ------------------------------------------------------------------------------------------ other models
def curve_table_frame(table: Any) -> pd.DataFrame:
    """The appendix B table, one row per curve and vehicle (the columns of ``CurveTable.csv_rows``)."""
    header, rows = table.csv_rows()
    df = pd.DataFrame(rows, columns=header)
    for c in header:
        if c.endswith(("_m", "_m_per_s", "_deg")):
            df[c] = pd.to_numeric(df[c].replace("", np.nan))
    df["lowest_of_curve"] = df["lowest_of_curve"].astype(bool)
    return frame(df.to_dict("list"), labels=("name", "vehicle", "limiting_criterion", "lowest_of_curve"))


def safety_frame(assessment: Any) -> pd.DataFrame:
    """The sec. 2.5 criteria of one curving assessment: ``value``, ``limit``, ``utilisation``, ``margin``,
    ``passed``, ``truck`` and ``where`` of the worst value, indexed by criterion."""
    df = frame([c.to_dict() for c in assessment.criteria], index="name",
               labels=("passed", "truck", "where"))
    df.attrs.update(radius_m=assessment.radius_m, speed_m_per_s=assessment.speed_m_per_s,
                    unbalance_m=assessment.unbalance_m, verdict=assessment.verdict)
    return df


def wheels_frame(result: Any, wheels: Sequence[str]) -> pd.DataFrame:
    """The wheels of one truck's curving equilibrium (appendix C), indexed ``front_outer`` ... ``rear_inner``:
    lateral creep, longitudinal creep, flange, gravitational, total lateral and vertical forces on the rail [N]
    (lateral positive outward), ``l_over_v`` and ``load_ratio``.

    Parameters
    ----------
    result : ipeep.curving.truck.CurvingResult
        One truck's equilibrium.
    wheels : sequence of str
        The wheels' names, in the order of the result's arrays (:data:`ipeep.curving.truck.WHEELS`).
    """
    cols = {"wheel": list(wheels), "lateral_creep_n": result.lateral_creep_n,
            "longitudinal_creep_n": result.longitudinal_creep_n, "flange_n": result.flange_n,
            "gravitational_n": result.gravitational_n, "lateral_n": result.lateral_n,
            "vertical_n": result.vertical_n, "l_over_v": result.l_over_v, "load_ratio": result.load_ratio}
    df = frame({k: np.asarray(v) if k != "wheel" else v for k, v in cols.items()}, index="wheel")
    df.attrs.update(truck="leading" if result.leading else "trailing", speed_m_per_s=result.speed_m_per_s,
                    radius_m=result.radius_m)
    return df


def ride_bands_frame(result: Any) -> pd.DataFrame:
    """Third-octave rms accelerations [g] of every position, one row per band, columns
    ``<position>_vertical_g`` and ``<position>_lateral_g``, indexed by the band centre [Hz]."""
    cols: dict[str, Any] = {"centre_hz": result.bands.centre_hz, "nominal_hz": result.bands.nominal_hz,
                            "lower_hz": result.bands.lower_hz, "upper_hz": result.bands.upper_hz}
    for name, p in result.positions.items():
        cols[f"{name}_vertical_g"] = p.band_rms_vertical_g
        cols[f"{name}_lateral_g"] = p.band_rms_lateral_g
    df = frame(cols)
    df = df.set_index("centre_hz")
    df.attrs["units"] = {c: unit_of(c) for c in df.columns}
    df.attrs.update(vehicle=result.vehicle, speed_m_per_s=result.speed_m_per_s, track=result.track)
    return df


CASH_FLOWS = ("capital_usd", "operation_support_usd", "maintenance_usd", "energy_usd", "crew_usd",
              "salvage_flow_usd", "total_usd", "discounted_usd")


def cash_flow_frame(lcc: Any) -> pd.DataFrame:
    """Yearly cash flows of a life-cycle cost [USD], indexed by year, with ``cumulative_discounted_usd``."""
    cols = {"year": np.asarray(lcc.years, dtype=int), **{c: np.asarray(getattr(lcc, c), dtype=float)
                                                         for c in CASH_FLOWS}}
    cols["cumulative_discounted_usd"] = np.cumsum(cols["discounted_usd"])
    df = frame(cols, index="year")
    df.attrs.update(npv_usd=lcc.npv_usd, discount_rate=lcc.discount_rate)
    return df


def matrix_frame(records: Sequence[Mapping[str, Any]], columns: Sequence[str]) -> pd.DataFrame:
    """The table 2-1 summary matrix in long form: one row per measure and trainset, with ``text``,
    ``verdict``, ``value`` and ``unit`` (``value`` NaN for a measure that is not a number).

    Parameters
    ----------
    records : sequence of mapping
        :meth:`ipeep.report.document.ReportDocument.matrix_records`.
    columns : sequence of str
        Their fields (:data:`ipeep.report.document.MATRIX_COLUMNS`).
    """
    df = pd.DataFrame([{**r, "value": math.nan if r["value"] is None else r["value"]} for r in records],
                      columns=list(columns))
    df.attrs["units"] = {c: "" for c in df.columns}
    return df
