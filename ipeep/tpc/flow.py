"""A run's energy ledger as a flow (figure A-3): what entered the train, where it went, what it returned.

Plain data for the energy-flow figure (:func:`ipeep.tpc.plots.plot_energy`) and for tables; no pandas, so
that the figures' processes need not import it.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, figure A-3 (the energy ledger).
"""

from __future__ import annotations

from typing import Any

LOSS_TERMS = ("auxiliaries", "power_conditioner_losses", "motor_losses", "gear_losses", "dynamic_brake_resistors",
              "friction_brakes", "aerodynamic", "rolling", "curvature")
"""The sinks of the ledger, in the order of figure A-3."""


def energy_flow(run: Any) -> list[tuple[str, float, str]]:
    """The ledger as a flow: ``(term, kWh, side)`` with side ``supply``, ``loss`` or ``return``.

    Supplies (left side of the balance, :mod:`ipeep.tpc.ledger`) are the gross input drawn from the line or
    the engine, and the reductions of potential and kinetic energy; the sinks are the losses and the
    regeneration returned to the supply. For a fuel-burning train the fuel's energy is the supply and the
    engine loss ``fuel_energy - gross_input`` a sink, so the flow closes on the fuel:

    .. math:: E_{fuel} + \\Delta PE + \\Delta KE = L_{engine} + \\sum L_i + E_{regen}

    Returns
    -------
    list of tuple
        Supplies first, then the losses, then the return; the supplies and the sinks differ by the ledger
        residual only.
    """
    e = run.energy
    out: list[tuple[str, float, str]] = []
    fuel = e.get("fuel_energy")
    if fuel is not None:
        out.append(("fuel_energy", fuel, "supply"))
    else:
        out.append(("gross_input", e["gross_input"], "supply"))
    out += [("potential_energy_reduction", e["potential_energy_reduction"], "supply"),
            ("kinetic_energy_reduction", e["kinetic_energy_reduction"], "supply")]
    if fuel is not None:
        out.append(("engine_losses", fuel - e["gross_input"], "loss"))
    out += [(k, e.get(k, 0.0), "loss") for k in LOSS_TERMS]
    out.append(("regenerated", e["regenerated"], "return"))
    return out
