"""Modification of a foreign trainset for North American operation (sec. 2.9), with its weight progression.

The five areas of sec. 2.9: (a) structural reinforcement to AAR strength, (b) propulsion for 25 kV 60 Hz,
(c) Amtrak interiors and cab signals, (d) doors and steps for high and low platforms, (e) carbody and truck
changes for the corridor's clearances. The added weight is put into a new, re-validated
:class:`~ipeep.model.Trainset`, so the performance calculator can be rerun on the modified train.

The report gives the progression of weight increases qualitatively; the specific masses below are
ipeep's documented engineering estimates (each a parameter of :class:`ModificationFactors`).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from ipeep.criteria.attributes import bool_attribute
from ipeep.criteria.common import Status
from ipeep.criteria.compatibility import cab_signals_required, check_compatibility
from ipeep.criteria.crashworthiness import (
    TABLE_2_4_LBF,
    UIC_BUFF_FRACTION_OF_AAR,
    WEIGHT_CLASS_BOUNDARY_KG,
    built_to_uic,
    requirement_n,
)
from ipeep.economics.study import is_foreign
from ipeep.errors import ConvergenceError, InputError
from ipeep.model import Corridor, PropulsionType, Trainset
from ipeep.model.vehicle import Strength, VehicleType
from ipeep.units import LBF_N

MAX_REINFORCEMENT_RATIO = 10.0
"""Most the table 2-4 buff load may exceed a structure's own for the reinforcement of sec. 2.9 to be estimated
(:math:`\\Delta m_0 = f_s m (F_{AAR}/F - 1)` adds 90 % of the vehicle's mass at the default fraction): a weaker
structure is a new design, not a reinforcement, and its figure more likely a slip of unit."""
DRIVING_TYPES = (VehicleType.LOCOMOTIVE, VehicleType.POWER_CAR, VehicleType.CAB_CAR, VehicleType.MULTIPLE_UNIT)


@dataclass(frozen=True)
class ModificationFactors:
    """Mass estimates of the modifications (ipeep's engineering estimates, not the report's figures).

    Attributes
    ----------
    structural_mass_fraction : float
        Mass of the underframe and end structures that carry buff load, as a fraction of the vehicle's
        empty mass [-]; reinforcement scales it in proportion to the strength ratio. 0.10 puts a UIC car
        (55 % of AAR) about 8 % heavier, the order reported for European cars rebuilt to AAR/FRA strength.
    brake_mass_fraction : float
        Friction brake equipment added per unit of added mass [-] (sec. 2.9: brake capacity "would almost
        certainly have to be increased"); brake mass grows with the mass it must stop.
    truck_mass_fraction : float
        Truck mass added per unit of added mass [-]; 0 in the report's simplest approach (trucks unchanged).
    propulsion_kg_per_w : float
        Specific mass of added propulsion equipment [kg/W], used with ``keep_performance``.
    transformer_kg_per_w : float
        Transformer and rectifier added to a dc train for 25 kV 60 Hz [kg/W of rated power]; 2 kg/kW is
        the order of 1970s ac traction transformers with their rectifiers (est.). Also the mass of an ac
        train's own transformer at its own frequency, which a lower supply frequency makes heavier.
    transformer_frequency_exponent : float
        n of :math:`m \\propto f^{-n}` for a transformer of the same rating at another frequency [-]. 1: the
        transformer EMF equation :math:`E = 4.44 f N A B_{max}` needs a core section :math:`A \\propto 1/f` at
        the same voltage, turns and flux density, so a 25 Hz transformer is about twice as heavy as a 50 Hz one
        (sec. 2.9 b; the NEC's 25 Hz supply south of New York). Real designs trade copper for iron and land
        between n = 0.75 and 1; 1 is the conservative end.
    cab_signal_kg : float
        Cab signal equipment per driving vehicle [kg].
    boarding_kg : float
        Steps, traps and bridging plates per passenger vehicle [kg].
    """

    structural_mass_fraction: float = 0.10
    brake_mass_fraction: float = 0.04
    truck_mass_fraction: float = 0.0
    propulsion_kg_per_w: float = 0.0015
    transformer_kg_per_w: float = 0.002
    transformer_frequency_exponent: float = 1.0
    cab_signal_kg: float = 300.0
    boarding_kg: float = 150.0


@dataclass(frozen=True)
class Modification:
    """One change of sec. 2.9: its area (a-e), what it does, the mass it adds, and whether it resolves
    the incompatibility (False where only a redesign would)."""

    area: str
    title: str
    description: str
    added_mass_kg: dict[str, float] = field(default_factory=dict)
    """Mass added to each vehicle of a type [kg], by vehicle type key."""
    train_added_mass_kg: float = 0.0
    """Mass added to the whole train [kg]."""
    resolved: bool = True
    figures: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"area": self.area, "title": self.title, "description": self.description,
                "added_mass_kg": dict(self.added_mass_kg), "train_added_mass_kg": self.train_added_mass_kg,
                "resolved": self.resolved, "figures": dict(self.figures)}


def weight_progression(primary_kg: float, *, secondary_fraction: float, max_iterations: int = 200,
                       tolerance: float = 1e-10) -> tuple[float, int]:
    """Total added mass [kg] of the progression of weight increases of sec. 2.9.

    A primary increase :math:`\\Delta m_0` (collision-strength reinforcement) calls for secondary increases
    (brakes, trucks, propulsion) in proportion :math:`\\phi` to the whole increase, which call for more:

    .. math:: \\Delta m_{k+1} = \\Delta m_0 + \\phi\\, \\Delta m_k \\;\\to\\; \\Delta m = \\frac{\\Delta m_0}{1 - \\phi}

    Parameters
    ----------
    primary_kg : float
        Primary (cause) increase [kg].
    secondary_fraction : float
        phi, secondary mass per unit of added mass [-].

    Returns
    -------
    (float, int)
        Total added mass [kg] and the iterations used.

    Raises
    ------
    InputError
        phi of 1 or more: the design cannot absorb its own weight growth (the progression diverges).
    ConvergenceError
        Not converged in ``max_iterations``.

    References
    ----------
    Report sec. 2.9 (Progression of Weight Increases: primary cause, secondary effects).
    """
    if not 0 <= secondary_fraction < 1:
        raise InputError(f"secondary mass per unit added mass is {secondary_fraction:g}; from 1 upward the "
                         "progression of weight increases diverges", field="secondary_fraction")
    total = primary_kg
    for k in range(1, max_iterations + 1):
        new = primary_kg + secondary_fraction * total
        if abs(new - total) <= tolerance * max(abs(new), 1.0):
            return new, k
        total = new
    raise ConvergenceError(f"weight progression not converged in {max_iterations} iterations")


def _buff(strength: Strength | None, foreign: bool) -> tuple[float | None, str]:
    """Buff strength [N] of a structure and where the figure comes from."""
    if strength is not None and strength.buff_load is not None:
        return strength.buff_load, "given"
    uic = UIC_BUFF_FRACTION_OF_AAR * TABLE_2_4_LBF["buff_load"][2] * LBF_N
    if built_to_uic(strength):
        return uic, f"{strength.standard}: 55 % of AAR (sec. 2.9)"
    if foreign:
        return uic, "not given; foreign-built, UIC strength (55 % of AAR) assumed"
    return None, "not given"


def _structural(trainset: Trainset, empty_mass_kg: float, factors: ModificationFactors) -> tuple[dict, dict, dict]:
    """Primary reinforcement per vehicle type [kg], new strengths and figures, for a train of this mass."""
    foreign = is_foreign(trainset)
    primary, strengths, figures = {}, {}, {}
    for key in dict.fromkeys(e.type for e in trainset.consist):
        v = trainset.vehicle_types[key]
        actual, source = _buff(v.strength, foreign)
        required = requirement_n("buff_load", empty_mass_kg)
        figures[key] = {"buff_load_n": actual, "buff_source": source, "required_n": required}
        if actual is None or actual >= required * (1 - 1e-9):
            continue
        if required > MAX_REINFORCEMENT_RATIO * actual:
            raise InputError(f"the buff load of {key} is {actual / 1e3:.4g} kN, less than 1/"
                             f"{MAX_REINFORCEMENT_RATIO:g} of the {required / 1e3:.4g} kN of table 2-4: so weak a "
                             "structure cannot be reinforced to AAR strength (sec. 2.9); check the figure and its "
                             "unit",
                             field=f"vehicle_types.{key}.strength.buff_load")
        primary[key] = factors.structural_mass_fraction * v.empty_mass * (required / actual - 1.0)
        old = v.strength.model_dump(exclude_none=True) if v.strength else {}
        update = {item: max(getattr(v.strength, item, None) or 0.0, requirement_n(item, empty_mass_kg))
                  for item in TABLE_2_4_LBF}
        strengths[key] = Strength.model_validate({**old, **{k: f"{x!r} N" for k, x in update.items()},
                                                  "standard": "AAR (reinforced)"})
    return primary, strengths, figures


def modify_for_north_america(trainset: Trainset, corridor: Corridor, *,
                             factors: ModificationFactors | None = None,
                             keep_performance: bool = False) -> tuple[Trainset, list[Modification]]:
    """The modifications sec. 2.9 calls for, and the modified trainset with their weight.

    a. Structural reinforcement: each vehicle type below the table 2-4 buff load (a UIC-built or
       foreign structure without a figure taken at 55 % of AAR) gains
       :math:`\\Delta m_0 = f_s\\, m\\, (F_{AAR}/F - 1)`; all table 2-4 strengths are raised to the minimums.
       The progression :func:`weight_progression` adds brakes, trucks and, with ``keep_performance``,
       propulsion :math:`k_p\\, P\\, \\Delta m / m` (power raised to hold power per unit mass); otherwise the
       report's simplest approach: the propulsion is kept and performance falls. Brake efforts given as
       tables are scaled with the mass so the braking rates hold (brake capacity increased). If the added
       mass puts the train into the 300-ton class, the heavier requirements are applied (bounded loop).
    b. Propulsion for the corridor's supply (25 kV 60 Hz on the NEC): a dc train gains a transformer and
       rectifier (:math:`k_t P`) on its powered vehicles; an ac train of another voltage or frequency has
       its transformer and power circuits adapted; for a lower supply frequency its transformer (taken as
       :math:`k_t P`) grows to :math:`k_t P (f_{train}/f_{supply})^n`, the increase carried through the weight
       progression (brakes, trucks); no credit is taken for a lighter one at a higher frequency. Fuel trains are
       unaffected.
    c. Amtrak interiors (a replacement, no mass change) for foreign trains, and cab signals on the driving
       vehicles where the corridor's signalling needs them.
    d. Doors and steps where compatibility item d or e fails: steps and bridging plates on passenger
       vehicles; a platform above the floor needs a floor redesign (not resolved).
    e. Clearance where item a fails: carbody and truck outlines brought within the diagram (a redesign;
       no mass change, cost not estimated).

    Parameters
    ----------
    trainset : Trainset
        The train as built.
    corridor : Corridor
        The corridor it is to run on.
    factors : ModificationFactors, optional
        Mass estimates; default :class:`ModificationFactors`.
    keep_performance : bool
        Uprate the propulsion to hold power per unit mass (and carry its mass).

    Returns
    -------
    (Trainset, list[Modification])
        The re-validated modified trainset (name suffixed) and the modifications made.

    References
    ----------
    Report sec. 2.9 (five areas, progression of weight increases), sec. 2.10 and table 2-4, sec. 2.2 a-j.
    """
    factors = factors or ModificationFactors()
    mods: list[Modification] = []
    added: Counter[str] = Counter()
    counts = Counter()
    for e in trainset.consist:
        counts[e.type] += e.count
    empty = trainset.empty_mass_kg
    power = trainset.propulsion.rated_power
    updates: dict[str, dict[str, Any]] = {k: {} for k in counts}
    propulsion_update: dict[str, Any] = {}
    attributes = dict(trainset.attributes)

    # a. structural reinforcement and the progression of weight increases
    mass_for_class = empty
    for _ in range(3):
        primary, strengths, figures = _structural(trainset, mass_for_class, factors)
        primary_total = sum(primary[k] * counts[k] for k in primary)
        phi = factors.brake_mass_fraction + factors.truck_mass_fraction
        if keep_performance:
            phi += factors.propulsion_kg_per_w * power / empty
        total, iterations = weight_progression(primary_total, secondary_fraction=phi)
        heavier = empty + total >= WEIGHT_CLASS_BOUNDARY_KG > mass_for_class
        if not heavier:
            break
        mass_for_class = empty + total
    if primary:
        propulsion_mass = factors.propulsion_kg_per_w * power * total / empty if keep_performance else 0.0
        share = total - propulsion_mass
        struct_added = {k: primary[k] * share / primary_total for k in primary}
        powered_axles = {k: trainset.vehicle_types[k].powered_axles * counts[k] for k in counts}
        axle_sum = sum(powered_axles.values())
        for k, axles in powered_axles.items():
            if axles:
                struct_added[k] = struct_added.get(k, 0.0) + propulsion_mass * axles / axle_sum / counts[k]
        for k, m in struct_added.items():
            added[k] += m
        for k, s in strengths.items():
            updates[k]["strength"] = s
        if keep_performance:
            propulsion_update["power_scale"] = (empty + total) / empty
        mods.append(_modification(
            counts, "a", "Structural reinforcement to AAR strength",
            f"buff strength raised to {requirement_n('buff_load', mass_for_class) / LBF_N:,.0f} lbf; "
            f"primary {primary_total:,.0f} kg, with brakes{', trucks' if factors.truck_mass_fraction else ''}"
            f"{' and propulsion' if keep_performance else ''} {total:,.0f} kg in all "
            f"({iterations} steps of the weight progression)"
            + ("" if keep_performance else "; propulsion kept, so performance falls (sec. 2.9 simplest approach)"),
            struct_added, figures={"per_vehicle_type": figures, "primary_kg": primary_total, "total_kg": total,
                     "secondary_fraction": phi}))

    # b. propulsion for the corridor's supply
    prop = trainset.propulsion
    if prop.type is PropulsionType.ELECTRIC and corridor.electrification:
        target = max(corridor.electrification, key=lambda e: e.end - e.start)
        if prop.line_voltage != target.voltage or prop.line_frequency != target.frequency:
            powered = {k: trainset.vehicle_types[k].powered_axles * counts[k] for k in counts}
            axle_sum = sum(powered.values())
            if prop.line_frequency == 0:
                transformer = factors.transformer_kg_per_w * prop.rated_power
                extra = {k: transformer * a / axle_sum / counts[k] for k, a in powered.items() if a}
                text = f"transformer and rectifier added for the ac supply ({transformer:,.0f} kg)"
            elif prop.line_frequency is not None and 0 < target.frequency < prop.line_frequency:
                own = factors.transformer_kg_per_w * prop.rated_power
                ratio = (prop.line_frequency / target.frequency) ** factors.transformer_frequency_exponent
                primary_kg = own * (ratio - 1.0)
                grown, _ = weight_progression(primary_kg, secondary_fraction=factors.brake_mass_fraction
                                              + factors.truck_mass_fraction)
                extra = {k: grown * a / axle_sum / counts[k] for k, a in powered.items() if a}
                text = (f"transformer for {target.frequency:g} Hz about {ratio:.2g} times the mass of the "
                        f"{prop.line_frequency:g} Hz one for the same rating (core section in proportion to 1/f, "
                        f"E = 4.44 f N A B): {own:,.0f} kg becomes {own * ratio:,.0f} kg, +{primary_kg:,.0f} kg, "
                        f"{grown:,.0f} kg with brakes (weight progression); power circuits and smoothing "
                        "reactors adapted")
            else:
                extra = {}
                text = ("transformer, power circuits and smoothing reactors adapted (no mass change estimated; "
                        "no credit for a lighter transformer at a higher frequency)")
            for k, m in extra.items():
                added[k] += m
            propulsion_update.update(line_voltage=target.voltage, line_frequency=target.frequency,
                                     **{k: getattr(prop, k) * target.voltage / prop.line_voltage
                                        for k in ("line_voltage_min", "line_voltage_max")
                                        if getattr(prop, k) is not None})  # the rated range moves with it
            mods.append(_modification(
                counts, "b", f"Propulsion for {target.voltage / 1000:g} kV {target.frequency:g} Hz",
                f"from {prop.line_voltage / 1000:g} kV {'?' if prop.line_frequency is None else prop.line_frequency}"
                f" Hz: {text}", extra,
                figures={"from_voltage_v": prop.line_voltage, "from_frequency_hz": prop.line_frequency,
                         "to_voltage_v": target.voltage, "to_frequency_hz": target.frequency}))

    # c. interiors and cab signals
    if is_foreign(trainset) and bool_attribute(attributes, "amtrak_interiors") is not True:
        attributes["amtrak_interiors"] = True
        mods.append(_modification(
            counts, "c", "Amtrak interiors",
            "seating and food service replaced by Amtrak approved designs (no mass change)"))
    fitted: dict[str, Any] = {}
    if cab_signals_required(corridor) and trainset.cab_signals is not True:
        ends = {trainset.consist[0].type, trainset.consist[-1].type}
        cabs = {k for k in ends if trainset.vehicle_types[k].type in DRIVING_TYPES}
        extra = {k: factors.cab_signal_kg for k in sorted(cabs)}
        for k, m in extra.items():
            added[k] += m
        fitted["cab_signals"] = True
        mods.append(_modification(
            counts, "c", "Cab signals", "Amtrak standard cab signal equipment on the driving vehicles", extra))

    # d, e from the compatibility items
    compat = check_compatibility(trainset, corridor)
    d, e, a = compat.check("d"), compat.check("e"), compat.check("a")
    if Status.FAIL in (d.status, e.status):
        floor_low = "above the floor" in d.note or "overlaps" in e.note
        passenger = [k for k in counts if trainset.vehicle_types[k].seats > 0]
        extra = {k: factors.boarding_kg for k in passenger}
        for k, m in extra.items():
            added[k] += m
        attributes["low_platform_steps"] = True
        attributes["gap_bridging"] = True
        mods.append(_modification(
            counts, "d", "Doors and steps for high and low platforms",
            "steps, traps and gap-bridging plates added" + ("; a platform above the floor or overlapping the "
                                                            "carbody needs a new vestibule (redesign)"
                                                            if floor_low else ""),
            extra, resolved=not floor_low, figures={"platform_height": d.note, "platform_edge": e.note}))
    if a.status is Status.FAIL and corridor.clearance is not None:
        limit = corridor.clearance
        failures = [part for part in a.note.split("; ") if " against " in part]
        short_reach = [part for part in failures if "pantograph reach" in part]
        outline = [part for part in failures if part not in short_reach]
        for k in counts:
            c = trainset.vehicle_types[k].clearance
            if c is None:
                continue
            change: dict[str, float] = {"width": min(c.width, limit.max_width),
                                        "height": min(c.height, limit.max_height)}
            if limit.min_underfloor_height is not None and c.min_underfloor_height is not None:
                change["min_underfloor_height"] = max(c.min_underfloor_height, limit.min_underfloor_height)
            if short_reach and c.pantograph_max_height is not None and limit.catenary_height_max is not None:
                change["pantograph_max_height"] = max(c.pantograph_max_height, limit.catenary_height_max)
            updates[k]["clearance"] = c.model_copy(update=change)
        if short_reach:
            mods.append(_modification(
                counts, "b", "Pantographs for the corridor's catenary heights",
                f"pantograph working range raised to the highest contact wire ({'; '.join(short_reach)}); power "
                "collection equipment, a change whose cost is not estimated", figures={"clearance": a.figures}))
        if outline:
            mods.append(_modification(
                counts, "e", "Carbody and truck changes for clearance",
                f"outline brought within the corridor diagram ({'; '.join(outline)}); a redesign whose cost is not "
                "estimated", figures={"clearance": a.figures}))

    if not mods:
        return trainset, mods
    return _rebuild(trainset, added, updates, propulsion_update, {"attributes": attributes, **fitted}), mods


def _modification(counts: Counter, area: str, title: str, description: str,
                  added_mass_kg: dict[str, float] | None = None, **options: Any) -> Modification:
    """A :class:`Modification` with its train total from the vehicle counts."""
    added = dict(added_mass_kg or {})
    return Modification(area, title, description, added, sum(m * counts[k] for k, m in added.items()), **options)


def _rebuild(trainset: Trainset, added: Counter, updates: dict[str, dict[str, Any]],
             propulsion_update: dict[str, Any], fields: dict[str, Any]) -> Trainset:
    """A new trainset with the added masses and changes (``fields``: trainset fields replaced, such as
    ``attributes`` and ``cab_signals``), re-validated through the schema."""
    old_mass = trainset.empty_mass_kg
    types = {}
    for key, v in trainset.vehicle_types.items():
        change = dict(updates.get(key, {}))
        if added.get(key):
            change["empty_mass"] = v.empty_mass + added[key]
            if v.loaded_mass is not None:
                change["loaded_mass"] = v.loaded_mass + added[key]
        types[key] = v.model_copy(update=change)
    staged = trainset.model_copy(update={**fields, "vehicle_types": types,
                                         "name": f"{trainset.name} (modified for North America)"})
    ratio = staged.empty_mass_kg / old_mass
    prop_change = {k: v for k, v in propulsion_update.items() if k != "power_scale"}
    scale = propulsion_update.get("power_scale")
    prop = trainset.propulsion
    if scale is not None:
        prop_change["rated_power"] = prop.rated_power * scale
        if prop.max_tractive_effort is not None:
            prop_change["max_tractive_effort"] = prop.max_tractive_effort * scale
        if prop.tractive_effort is not None:
            prop_change["tractive_effort"] = [(v, f * scale) for v, f in prop.tractive_effort]
    brk = trainset.braking
    brake_change = {name: [(v, f * ratio) for v, f in getattr(brk, name)]
                    for name in ("service_effort", "emergency_effort") if getattr(brk, name) is not None}
    staged = staged.model_copy(update={"propulsion": prop.model_copy(update=prop_change),
                                       "braking": brk.model_copy(update=brake_change)})
    return Trainset.model_validate(staged.model_dump())
