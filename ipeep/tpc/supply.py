"""The line supply as the power demand module sees it (sec. A.1.1 a-b, A.1.2 a, A.2 PDM).

Three properties of the electrification reach the train's energy and capability:

- **Receptivity** ``r`` of each section: the fraction of the regenerated power (after the train's own
  auxiliaries) the supply accepts. What it refuses goes to the train's brake resistors where fitted, else the
  electric brake gives way to the friction brake (:func:`ipeep.tpc.ledger.ledger`). Unstated, ``r`` is
  :data:`DEFAULT_RECEPTIVITY`, figure A-3's own assumption (it credits every kWh regenerated).
- **Line voltage**: the power-limited tractive effort scales with the voltage at the pantograph against the
  train's nominal (:func:`voltage_factor`).
- **Frequency**: on an ac section the PDM gives complex power (kVA) from the propulsion's power factor and
  the auxiliaries' reactive load (:func:`complex_power`); on dc it is real power only.

References
----------
.. [1] FRA (1979), *IPEEP Methodology*, sec. A.1.1 a ("auxiliary power requirements (KW, KVAR)"), A.1.2 a
   ("line voltage"), A.2 (PDM: "the real power (dc line) or complex power (ac line) being supplied").
.. [2] EN 50388-1:2022, *Railway applications - Fixed installations and rolling stock - Technical criteria for
   the coordination between electric traction power supply systems and rolling stock*, sec. 8 (mean useful
   voltage) and 14 (regenerative braking: the train may feed back only what the supply accepts).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ipeep.model.corridor import Corridor, Station
from ipeep.model.trainset import PropulsionType, Trainset
from ipeep.restrictions import sorted_unique

DEFAULT_RECEPTIVITY = 1.0
"""Receptivity [-] of a section that states none: figure A-3 credits all regenerated energy to the supply."""

VOLTAGE_TOLERANCE = 0.05
"""Relative difference of nominal line voltages taken as the same system when the train gives no range."""

DEFAULT_POWER_FACTOR = 1.0
"""Power factor [-] of propulsion converters that state none (figure A-3 prints real power only)."""


@dataclass(frozen=True, eq=False)
class Supply:
    """The supply along a run, per step of the trajectory.

    Attributes
    ----------
    receptivity : numpy.ndarray
        Fraction of the regenerated power the supply accepts on each step [-].
    ac : numpy.ndarray of bool
        Whether each step runs on an ac section (complex power applies).
    dwell_ac_s : float
        Dwell time at intermediate stops on ac sections [s] (the auxiliaries' reactive load continues).
    """

    receptivity: np.ndarray
    ac: np.ndarray
    dwell_ac_s: float = 0.0


def _section_index(corridor: Corridor, x: np.ndarray) -> np.ndarray:
    """Index into ``corridor.electrification`` of the section under each position (-1 off the wire).

    Where two sections meet, a position on the boundary belongs to the later one.
    """
    idx = np.full(x.shape, -1, dtype=int)
    for i, e in enumerate(corridor.electrification):
        idx[(x >= e.start) & (x <= e.end)] = i
    return idx


@dataclass(frozen=True, eq=False)
class Sections:
    """The electrification of a corridor as a step function of position: :func:`_section_index` worked out once
    at the sections' ends and between them, so that a run looks its steps up with one binary search.

    Attributes
    ----------
    ends : numpy.ndarray
        The sections' starts and ends, sorted, each once [m].
    at_end : numpy.ndarray of int
        The section index at each of ``ends`` (-1 off the wire).
    between : numpy.ndarray of int
        The section index before the first end, between consecutive ends and after the last
        (``len(ends) + 1`` entries; within one interval it cannot change).
    receptivity, frequency : numpy.ndarray
        Per section and a last entry for off the wire (index -1): receptivity [-] (:data:`DEFAULT_RECEPTIVITY`
        where unstated; 0 off the wire) and frequency [Hz] (0 off the wire and on dc).
    """

    ends: np.ndarray
    at_end: np.ndarray
    between: np.ndarray
    receptivity: np.ndarray
    frequency: np.ndarray

    @classmethod
    def of(cls, corridor: Corridor) -> Sections:
        """The sections of ``corridor`` (:func:`_section_index` at every end and inside every interval)."""
        sections = corridor.electrification
        ends = sorted_unique(np.array([x for e in sections for x in (e.start, e.end)], dtype=float))
        inside = (np.concatenate(([ends[0] - 1.0], 0.5 * (ends[:-1] + ends[1:]), [ends[-1] + 1.0])) if ends.size
                  else np.zeros(1))
        r = [DEFAULT_RECEPTIVITY if e.receptivity is None else e.receptivity for e in sections]
        return cls(ends=ends, at_end=_section_index(corridor, ends), between=_section_index(corridor, inside),
                   receptivity=np.array([*r, 0.0]), frequency=np.array([*(e.frequency for e in sections), 0.0]))

    def index(self, x: np.ndarray) -> np.ndarray:
        """Index of the section under each position ``x`` [m] (-1 off the wire), as :func:`_section_index`."""
        x = np.asarray(x, dtype=float)
        j = np.searchsorted(self.ends, x)
        if not self.ends.size:
            return self.between[j]
        end = np.minimum(j, len(self.ends) - 1)
        return np.where(self.ends[end] == x, self.at_end[end], self.between[j])


def line_supply(corridor: Corridor, s: np.ndarray, stops: Sequence[Station] = (),
                sections: Sections | None = None) -> Supply:
    """The supply under the head of the train at each step's midpoint.

    Parameters
    ----------
    corridor : Corridor
        Its ``electrification`` sections (receptivity, frequency).
    s : numpy.ndarray
        Node positions of the trajectory [m].
    stops : sequence of Station
        Intermediate stops (their dwell time counts toward ``dwell_ac_s`` where the section is ac).
    sections : Sections, optional
        ``Sections.of(corridor)``, when the caller keeps it for many runs.

    Returns
    -------
    Supply
        Off the wire a step has receptivity 0 and is not ac.

    Notes
    -----
    The positions ``s`` are increasing, so where no section starts or ends strictly between the first and the last
    node every step's midpoint lies between the same two ends and every step has the same section.
    """
    sections = sections or Sections.of(corridor)
    ends, f = sections.ends, sections.frequency
    at = sections.index(np.array([st.position for st in stops], dtype=float)).tolist()
    dwell_ac = float(sum(st.dwell for st, i in zip(stops, at, strict=True) if i >= 0 and f[i] > 0))
    first = int(np.searchsorted(ends, s[0], side="right"))
    n = len(s) - 1
    if first >= np.searchsorted(ends, s[-1]):  # no section end between the first and the last node: one section
        i = int(sections.between[first])
        return Supply(receptivity=np.full(n, sections.receptivity[i]), ac=np.full(n, f[i] > 0), dwell_ac_s=dwell_ac)
    idx = sections.index(0.5 * (s[:-1] + s[1:]))
    return Supply(receptivity=sections.receptivity[idx], ac=f[idx] > 0, dwell_ac_s=dwell_ac)


def rated_voltage_range(trainset: Trainset) -> tuple[float, float]:
    """The line voltages [V] an electric train is built for: its stated ``line_voltage_min`` and
    ``line_voltage_max``, else its nominal :math:`\\pm` :data:`VOLTAGE_TOLERANCE`.

    Parameters
    ----------
    trainset : Trainset
        An electric trainset (``propulsion.line_voltage`` set).

    Returns
    -------
    tuple of float
        Lowest and highest nominal line voltage of the train's own supply system [V].
    """
    prop = trainset.propulsion
    return (prop.line_voltage_min or prop.line_voltage * (1 - VOLTAGE_TOLERANCE),
            prop.line_voltage_max or prop.line_voltage * (1 + VOLTAGE_TOLERANCE))


def _own_system(trainset: Trainset, voltage_v: float) -> bool:
    low, high = rated_voltage_range(trainset)
    return low <= voltage_v <= high


def voltage_factor(trainset: Trainset, corridor: Corridor, start_m: float, end_m: float) -> float:
    """Factor [-] on the train's rated (power-limited) tractive effort for the line voltage it runs on.

    A drive at its current limit delivers power in proportion to its supply voltage; at or above its nominal
    voltage the rating (thermal) binds, so

    .. math:: k = \\min\\left(1,\\; \\min_{sections} \\frac{U_{useful}}{U_{n}}\\right), \\qquad
              F_t(v) = \\min\\left(F_{curve}(v),\\; k P / v,\\; \\mu m_{drive} g_0\\right)

    with :math:`U_{useful}` the section's mean useful voltage (its nominal voltage where it states none) and
    :math:`U_n` the train's nominal ``line_voltage``. The effort below the base speed (builder's curve,
    adhesion) is unchanged; the base speed falls with ``k``. One capability table serves a run, so the lowest
    factor of the sections between ``start_m`` and ``end_m`` applies throughout (conservative where sections
    differ).

    The scaling holds on the train's own supply system, a section whose nominal voltage lies in the train's
    :func:`rated_voltage_range`. A section of another system (a 25 kV train under 11 kV) is one the train could
    not run on as built; the run takes it as equipped for that supply, as the review does (sec. 2.9 b), at
    ``k = 1`` there, and :func:`assumptions` says so.

    Parameters
    ----------
    trainset : Trainset
        Its ``propulsion.line_voltage`` (nominal) for an electric train.
    corridor : Corridor
        Its ``electrification`` sections.
    start_m, end_m : float
        The run's first and last stop [m].

    Returns
    -------
    float
        1.0 for trains that are not electric, and on a line at or above the train's nominal voltage.

    References
    ----------
    Sec. A.1.1 b (power control: input voltage versus output), A.1.2 a (line voltage) [1]_; EN 50388-1, sec. 8
    (mean useful voltage at the pantograph) [2]_.
    """
    prop = trainset.propulsion
    if prop.type is not PropulsionType.ELECTRIC or prop.line_voltage is None:
        return 1.0
    ratios = [(e.useful_voltage or e.voltage) / prop.line_voltage for e in corridor.electrification
              if e.end > start_m and e.start < end_m and _own_system(trainset, e.voltage)]
    return min([1.0, *ratios])


def complex_power(line_w: np.ndarray, propulsion_w: np.ndarray, power_factor: float,
                  auxiliary_reactive_var: float) -> tuple[np.ndarray, np.ndarray]:
    """Reactive [var] and apparent [VA] power on an ac line.

    The propulsion converters draw reactive power in proportion to the real power they pass, in traction and
    regeneration alike (a phase-controlled converter lags in both); the auxiliaries add their own reactive load:

    .. math:: Q = |P_{prop}| \\tan(\\arccos \\mathrm{pf}) + Q_{aux}, \\qquad S = \\sqrt{P_{line}^2 + Q^2}

    so that a train without auxiliaries has :math:`S = |P| / \\mathrm{pf}`.

    Parameters
    ----------
    line_w : numpy.ndarray
        Real power at the pantograph [W] (propulsion plus auxiliaries; negative when regenerating).
    propulsion_w : numpy.ndarray
        Real power through the propulsion converters [W].
    power_factor : float
        Displacement power factor of the propulsion converters [-], in (0, 1].
    auxiliary_reactive_var : float
        Reactive load of the auxiliaries [var].

    Returns
    -------
    tuple of numpy.ndarray
        Reactive power ``Q`` [var] and apparent power ``S`` [VA].

    References
    ----------
    Sec. A.1.1 a (auxiliary kW and kVAR), A.2 (PDM: complex power on an ac line) [1]_.
    """
    q = np.abs(propulsion_w) * math.tan(math.acos(power_factor)) + auxiliary_reactive_var
    return q, np.sqrt(line_w * line_w + q * q)


def assumptions(trainset: Trainset, corridor: Corridor, start_m: float, end_m: float,
                refused_j: float) -> list[str]:
    """The supply defaults a run applied, in words for the report's assumptions.

    Parameters
    ----------
    trainset, corridor : Trainset, Corridor
        The run's inputs.
    start_m, end_m : float
        The run's first and last stop [m].
    refused_j : float
        Regenerated energy the supply refused over the run [J] (the brake-resistor default matters only then).

    Returns
    -------
    list of str
        Empty for a train that is not electric.
    """
    prop, brk = trainset.propulsion, trainset.braking
    if prop.type is not PropulsionType.ELECTRIC:
        return []
    sections = [e for e in corridor.electrification if e.end > start_m and e.start < end_m]
    out = []
    if brk.electric_brake == "regenerative" and any(e.receptivity is None for e in sections):
        out.append(f"Line receptivity not stated for {corridor.name}: {DEFAULT_RECEPTIVITY:g} assumed (all "
                   "regenerated energy accepted, as in figure A-3).")
    if brk.electric_brake == "regenerative" and brk.brake_resistors is None and refused_j > 0:
        out.append("No brake resistors stated: the regeneration the line refuses is taken over by the friction "
                   "brakes.")
    low, high = rated_voltage_range(trainset)
    for e in sections:
        if not _own_system(trainset, e.voltage):
            out.append(f"The {e.voltage / 1e3:g} kV supply from {e.start / 1e3:.1f} km is not the train's own "
                       f"({low / 1e3:g}-{high / 1e3:g} kV): run as if equipped for it (sec. 2.9 b), at its rated "
                       "power.")
    if any(e.useful_voltage is None for e in sections):
        out.append("Line voltage at the train taken as the nominal voltage of the supply (no mean useful voltage "
                   "stated).")
    ac = any(e.frequency > 0 for e in sections)
    if ac and prop.power_factor is None:
        out.append(f"Propulsion power factor not stated: {DEFAULT_POWER_FACTOR:g} assumed (no reactive power).")
    if ac and any(v.auxiliary_reactive_power is None and v.auxiliary_power > 0 for v in trainset.vehicles):
        out.append("Auxiliary reactive power not stated: 0 kvar (auxiliaries at unity power factor).")
    return out
