"""The four curving safety criteria of sec. 2.5, with margins, a verdict and the governing criterion.

Each criterion is expressed as a utilisation (demand over capacity, 1 at the limit) and a margin
``1 - utilisation`` (positive is safe):

a. overturning: load ratio of each wheel (curve load over tangent load) at least 0.4 with the 15-psf
   wind; utilisation ``(1 - ratio_min) / (1 - 0.4)``;
b. wheel climb: L/V of each wheel at most 1.0 (the report), and at most Nadal's limit
   ``(tan d - mu) / (1 + mu tan d)`` for the flange angle ``d`` and friction ``mu``;
c. rail rollover: truck-side L/V at most ``0.55 + 2300 / P_w`` (``P_w`` static wheel load, lb);
d. track shift: lateral force of any wheel at most ``F_c = A (0.4 P + 2700)`` lb (new or newly worked wood
   tie track) or ``A (0.7 P + 6600)`` lb (compacted), ``P`` the axle load in lb, ``A = 1`` for bolted rail
   and ``0.96 - 0.020 D`` for CWR (``D`` the degree of curve).

Both trucks are solved (leading and trailing) and the worse value of each criterion is kept. The wind,
when on, acts in every check (the report states it for the load ratio; applying it throughout is
conservative).

References
----------
Report sec. 2.5, "Safety Criteria for Curving" (after Dean and Ahlbeck, 1977); M. J. Nadal, "Théorie de
la stabilité des locomotives", Annales des Mines 10 (1896) 232.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from ipeep.curving.contact import nadal_limit
from ipeep.curving.params import curving_params_from_model
from ipeep.curving.truck import (
    WIND_PRESSURE_PA,
    CurvingResult,
    TruckModel,
    TruckParams,
    _columns,
    _solved,
    truck_model,
)
from ipeep.errors import ConvergenceError, InputError
from ipeep.model.corridor import Corridor
from ipeep.model.vehicle import Vehicle
from ipeep.units import LBF_N, radius_to_degree_of_curve

if TYPE_CHECKING:
    from ipeep.curving.modern import CurveTransitionComfort, ModernCheck

LOAD_RATIO_LIMIT = 0.4
WHEEL_L_OVER_V_LIMIT = 1.0
CRITERIA = ("load_ratio", "wheel_l_over_v", "nadal", "truck_side_l_over_v", "track_shift")


def truck_side_limit(static_wheel_load_n: float) -> float:
    """Truck-side L/V limit :math:`0.55 + 2300/P_w`, ``P_w`` the static wheel load in lb (report sec. 2.5).

    .. math:: \\left(\\frac{\\sum L}{\\sum V}\\right)_{max} = 0.55 + \\frac{2300\\ \\text{lb}}{P_w}

    Parameters
    ----------
    static_wheel_load_n : float
        Static wheel load :math:`P_w` [N].

    Returns
    -------
    float
        Limit of the truck-side L/V [-].

    References
    ----------
    Report sec. 2.5, criterion c (rail rollover, after Dean and Ahlbeck 1977).
    """
    if not static_wheel_load_n > 0:
        raise InputError("static wheel load must be positive", field="static_wheel_load")
    return 0.55 + 2300.0 / (static_wheel_load_n / LBF_N)


def track_shift_limit_n(axle_load_n: float, radius_m: float, *, rail: Literal["cwr", "bolted"] = "cwr",
                        ties: Literal["new", "compacted"] = "compacted") -> float:
    """Largest lateral wheel force [N] without permanent track shift (report sec. 2.5).

    .. math::

        F_c = A (0.4 P + 2700)\\ \\text{lb (new wood ties)}, \\quad A (0.7 P + 6600)\\ \\text{lb (compacted)}, \\\\
        A = 1\\ \\text{(bolted)}, \\quad A = 0.96 - 0.020 D\\ \\text{(CWR, D in degrees of curve)}

    Parameters
    ----------
    axle_load_n : float
        Axle load P [N].
    radius_m : float
        Curve radius [m] (for the degree of curve D, 100-ft chord).
    rail : {"cwr", "bolted"}
    ties : {"new", "compacted"}

    Returns
    -------
    float
        :math:`F_c` [N].

    Raises
    ------
    InputError
        Unknown rail or tie type, or a curve so sharp that the CWR factor is not positive.

    References
    ----------
    Report sec. 2.5, criterion d (track shift, after Dean and Ahlbeck 1977).
    """
    if rail not in ("cwr", "bolted"):
        raise InputError(f"rail must be 'cwr' or 'bolted', got {rail!r}", field="rail")
    if ties not in ("new", "compacted"):
        raise InputError(f"ties must be 'new' or 'compacted', got {ties!r}", field="ties")
    p_lb = axle_load_n / LBF_N
    base = 0.4 * p_lb + 2700.0 if ties == "new" else 0.7 * p_lb + 6600.0
    factor = 1.0 if rail == "bolted" else 0.96 - 0.020 * math.degrees(radius_to_degree_of_curve(radius_m))
    if factor <= 0.0:
        raise InputError(f"the CWR factor A = 0.96 - 0.020 D is not positive for a {radius_m:g} m curve",
                         field="radius")
    return factor * base * LBF_N


@dataclass(frozen=True)
class Criterion:
    """One safety criterion: the worst value over both trucks, its limit, utilisation and margin."""

    name: str
    value: float
    limit: float
    utilisation: float
    truck: str  # "leading" or "trailing", where the worst value occurs
    wheel: str  # wheel or rail side of the worst value

    @property
    def margin(self) -> float:
        return 1.0 - self.utilisation

    @property
    def passed(self) -> bool:
        return self.utilisation <= 1.0

    def to_dict(self) -> dict:
        return {"name": self.name, "value": self.value, "limit": self.limit, "utilisation": self.utilisation,
                "margin": self.margin, "passed": self.passed, "truck": self.truck, "where": self.wheel}


@dataclass(frozen=True)
class SafetyAssessment:
    """Verdict of the curving safety criteria at one curve and speed."""

    radius_m: float
    superelevation_m: float
    speed_m_per_s: float
    unbalance_m: float
    rail: str
    ties: str
    wind: bool
    criteria: tuple[Criterion, ...]
    results: tuple[CurvingResult, ...]
    modern: tuple[ModernCheck, ...] = ()
    """Today's limits (49 CFR, Weinstock) beside the 1979 criteria; they do not enter the verdict."""
    comfort_on_curve: CurveTransitionComfort | None = None
    """EN 12299 P_CT of the curve's transition, when its length is given."""

    @property
    def governing(self) -> Criterion:
        return max(self.criteria, key=lambda c: c.utilisation)

    @property
    def safe(self) -> bool:
        return all(c.passed for c in self.criteria)

    @property
    def verdict(self) -> str:
        return "safe" if self.safe else "unsafe"

    @property
    def wheel_unloaded(self) -> bool:
        """Whether a wheel or a truck side carries no vertical load (the vehicle overturns): its L/V, and so the
        criteria's values and margins, are infinite."""
        return not all(math.isfinite(c.value) and math.isfinite(c.margin) for c in self.criteria)

    def to_frame(self) -> Any:
        """The criteria as a pandas DataFrame indexed by name (:func:`ipeep.frames.safety_frame`)."""
        from ipeep.frames import safety_frame

        return safety_frame(self)

    def criterion(self, name: str) -> Criterion:
        return next(c for c in self.criteria if c.name == name)

    def to_dict(self) -> dict:
        return {
            "radius_m": self.radius_m, "superelevation_m": self.superelevation_m,
            "speed_m_per_s": self.speed_m_per_s, "unbalance_m": self.unbalance_m, "rail": self.rail,
            "ties": self.ties, "wind": self.wind, "verdict": self.verdict, "governing": self.governing.name,
            "criteria": [c.to_dict() for c in self.criteria],
            "modern_limits": [m.to_dict() for m in self.modern],
            "comfort_on_curve": None if self.comfort_on_curve is None else self.comfort_on_curve.to_dict(),
            "trucks": [r.to_dict() for r in self.results],
        }


_WHEEL_NAMES = ("front outer", "front inner", "rear outer", "rear inner")
_SIDE_NAMES = ("outer rail", "inner rail")


def evaluate_criteria(results: tuple[CurvingResult, ...], params: TruckParams, *, rail: str, ties: str) \
        -> tuple[Criterion, ...]:
    """The five checks of sec. 2.5 over the solved trucks (worst value of each).

    Utilisations (1 at the limit):

    .. math:: u_{a} = \\frac{1 - \\min N/N_0}{1 - 0.4}, \\quad u_{b} = \\frac{\\max L/V}{1.0}, \\quad
              u_{b'} = \\frac{\\max L/V}{(L/V)_{Nadal}}, \\quad
              u_{c} = \\frac{\\max \\sum L/\\sum V}{0.55 + 2300/P_w}, \\quad u_{d} = \\frac{\\max |L|}{F_c}

    Parameters
    ----------
    results : tuple of CurvingResult
        The solved trucks (leading and trailing).
    params : TruckParams
        Vehicle parameters (flange angle, friction).
    rail : {"cwr", "bolted"}
        Rail type.
    ties : {"new", "compacted"}
        Tie condition.

    Returns
    -------
    tuple of Criterion
        In the order of :data:`CRITERIA`.

    References
    ----------
    Report sec. 2.5, criteria a-d.
    """
    n0 = results[0].static_wheel_load_n
    limits = _limits(params, n0, np.array([float(results[0].radius_m)]), rail=rail, ties=ties)
    lateral = np.array([[r.lateral_n] for r in results], dtype=float)
    vertical = np.array([[r.vertical_n] for r in results], dtype=float)
    c = _criteria_columns(lateral, vertical, np.array([n0], dtype=float), limits)
    return _criteria_of(c, ["leading" if r.leading else "trailing" for r in results], [0])[0]


def _criteria_of(c: CriteriaArrays, trucks: list[str], columns: list[int]) -> list[tuple[Criterion, ...]]:
    """The :class:`Criterion` tuples of the problems ``columns`` of :func:`_criteria_columns`'s arrays, ``trucks``
    naming the trucks ("leading", "trailing") in their order."""
    value, limit, use = (x[:, columns].tolist() for x in (c.value, c.limit, c.utilisation))
    truck, where = c.truck[:, columns].tolist(), c.where[:, columns].tolist()
    places = [_SIDE_NAMES if name == "truck_side_l_over_v" else _WHEEL_NAMES for name in CRITERIA]
    return [tuple(Criterion(name, value[i][k], limit[i][k], use[i][k], trucks[truck[i][k]], places[i][where[i][k]])
                  for i, name in enumerate(CRITERIA)) for k in range(len(columns))]


@dataclass(frozen=True)
class CriteriaArrays:
    """The criteria of sec. 2.5 over many problems: arrays ``(len(CRITERIA), n)``.

    ``truck`` indexes the trucks given, ``where`` the wheel (``front outer, front inner, rear outer, rear
    inner``) or, for the truck-side L/V, the rail side (outer, inner) of the worst value.
    """

    value: np.ndarray
    limit: np.ndarray
    utilisation: np.ndarray
    truck: np.ndarray
    where: np.ndarray


def _worst(values: np.ndarray, largest: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Worst of ``values[truck, problem, place]`` per problem: the value, its truck and its place.

    Ties go to the first place within a truck and, across trucks, to the first truck for a minimum and the last
    for a maximum.
    """
    within = values.argmax(axis=2) if largest else values.argmin(axis=2)
    best = np.take_along_axis(values, within[..., None], axis=2)[..., 0]
    if largest:
        truck = best.shape[0] - 1 - best[::-1].argmax(axis=0)
    else:
        truck = best.argmin(axis=0)
    cols = np.arange(best.shape[1])
    return best[truck, cols], truck, within[truck, cols]


def _limits(params: TruckParams, static_wheel_load_n: float, radii: np.ndarray, *, rail: str, ties: str,
            unique: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The limits of :data:`CRITERIA` at each problem's radius, ``(len(CRITERIA), n)`` (see :func:`criteria_arrays`);
    ``unique`` the radii's ``np.unique(radii, return_inverse=True)`` when known."""
    n = radii.size
    unique, inverse = np.unique(radii, return_inverse=True) if unique is None else unique
    shift = np.array([track_shift_limit_n(2.0 * static_wheel_load_n, r, rail=rail, ties=ties) for r in unique])
    return np.array([np.full(n, LOAD_RATIO_LIMIT), np.full(n, WHEEL_L_OVER_V_LIMIT),
                     np.full(n, nadal_limit(params.flange_angle_rad, params.friction_coefficient)),
                     np.full(n, truck_side_limit(static_wheel_load_n)), shift[inverse].reshape(n)])


def criteria_arrays(lateral_n: np.ndarray, vertical_n: np.ndarray, static_wheel_load_n: float, radius_m: np.ndarray,
                    params: TruckParams, *, rail: str, ties: str) -> CriteriaArrays:
    """The five checks of sec. 2.5 for many problems at once (the worst over the trucks of each).

    .. math:: \\frac{N}{N_0}, \\quad \\frac{|L|}{N}, \\quad \\frac{|L_1 + L_3|}{N_1 + N_3}, \\
              \\frac{|L_2 + L_4|}{N_2 + N_4}, \\quad |L|

    with the utilisations of :func:`evaluate_criteria` (an unloaded wheel or side has an infinite L/V).

    Parameters
    ----------
    lateral_n, vertical_n : array
        Lateral force on the rail [N] and vertical load [N] of each wheel, ``(trucks, problems, 4)``.
    static_wheel_load_n : float
        Static wheel load :math:`N_0 = P_w` [N].
    radius_m : array
        Curve radius of each problem [m] (for the CWR factor of the track-shift limit).
    params : TruckParams
        Vehicle parameters (flange angle, friction).
    rail : {"cwr", "bolted"}
        Rail type.
    ties : {"new", "compacted"}
        Tie condition.

    Returns
    -------
    CriteriaArrays

    References
    ----------
    Report sec. 2.5, criteria a-d.
    """
    radii = np.asarray(radius_m, dtype=float)
    limits = _limits(params, static_wheel_load_n, radii, rail=rail, ties=ties)
    return _criteria_columns(lateral_n, vertical_n, np.full(radii.size, float(static_wheel_load_n)), limits)


def _criteria_columns(lateral_n: np.ndarray, vertical_n: np.ndarray, static: np.ndarray, limits: np.ndarray) \
        -> CriteriaArrays:
    """:func:`criteria_arrays` with each problem's static wheel load [N] and limits given: problems of several
    vehicles in one call."""
    lat, vert = np.asarray(lateral_n, dtype=float), np.asarray(vertical_n, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        lv = np.where(vert > 0.0, np.abs(lat) / np.where(vert > 0.0, vert, 1.0), np.inf)
        side_v = np.stack([vert[..., 0] + vert[..., 2], vert[..., 1] + vert[..., 3]], axis=2)
        side_l = np.abs(np.stack([lat[..., 0] + lat[..., 2], lat[..., 1] + lat[..., 3]], axis=2))
        side = np.where(side_v > 0.0, side_l / np.where(side_v > 0.0, side_v, 1.0), np.inf)
    ratio = _worst(vert / static[:, None], largest=False)
    wheel = _worst(lv, largest=True)
    worst = [ratio, wheel, wheel, _worst(side, largest=True), _worst(np.abs(lat), largest=True)]
    value = np.array([w[0] for w in worst])
    use = value / limits
    use[0] = (1.0 - value[0]) / (1.0 - LOAD_RATIO_LIMIT)
    return CriteriaArrays(value=value, limit=limits, utilisation=use, truck=np.array([w[1] for w in worst]),
                          where=np.array([w[2] for w in worst]))


MAX_COUPLER_FORCE_N = 1_000_000 * LBF_N
"""Largest coupler force (buff or draft) the curving model takes [N], 1,000,000 lbf: beyond the strength of any
coupler and carbody end (49 CFR 238.203 asks passenger equipment for 800,000 lbf of static buff strength; a
type E or F coupler breaks in draft below 1,000,000 lbf). Larger forces unload wheels until the model has no
finite L/V."""


def check_coupler_force(force_n: Any, name: str = "buff_force_n") -> float:
    """A coupler force [N] checked (:mod:`ipeep.arguments`): a finite number within
    ±:data:`MAX_COUPLER_FORCE_N`; ``name`` the parameter (or option) for the message."""
    from ipeep import arguments

    force = arguments.number(force_n, name, unit="N")
    if abs(force) > MAX_COUPLER_FORCE_N * (1.0 + 1e-12):  # (1,000,000 lbf itself, converted, is taken)
        raise InputError(f"a coupler force of {force / LBF_N:,.0f} lbf ({force:,.0f} N) is beyond any coupler's or "
                         f"carbody's strength: at most {MAX_COUPLER_FORCE_N / LBF_N:,.0f} lbf of buff or draft",
                         field=name)
    return force


def _params(vehicle: Vehicle | TruckParams, corridor: Corridor | None, load_factor: float) -> TruckParams:
    if isinstance(vehicle, TruckParams):
        return vehicle
    return curving_params_from_model(vehicle, corridor=corridor, load_factor=load_factor)


def assess_curving(vehicle: Vehicle | TruckParams, radius_m: float, superelevation_m: float, speed_m_per_s: float,
                   *, rail: Literal["cwr", "bolted"] = "cwr", ties: Literal["new", "compacted"] = "compacted",
                   wind: bool = True, wind_pressure_pa: float = WIND_PRESSURE_PA, buff_force_n: float = 0.0,
                   active_roll_rad: float | None = None, corridor: Corridor | None = None,
                   load_factor: float = 0.0, models: tuple[TruckModel, TruckModel] | None = None,
                   transition_m: float | None = None) -> SafetyAssessment:
    """Curving safety of a vehicle at one curve and speed (sec. 2.5): both trucks solved, five checks.

    Parameters
    ----------
    vehicle : Vehicle or TruckParams
        The vehicle (with a ``suspension`` block) or its curving parameters.
    radius_m : float
        Curve radius [m].
    superelevation_m : float
        Superelevation [m].
    speed_m_per_s : float
        Speed [m/s].
    rail : {"cwr", "bolted"}
        Rail type for the track-shift factor A.
    ties : {"new", "compacted"}
        Tie condition for the track-shift limit.
    wind : bool
        Apply the side wind (``wind_pressure_pa``, default the report's 15 psf).
    wind_pressure_pa : float
        Side wind pressure on the carbody [Pa], acting outward; used only when ``wind`` is true. Default the
        report's 15 psf (77 mi/h wind), about 718 Pa (:data:`~ipeep.curving.truck.WIND_PRESSURE_PA`).
    buff_force_n : float
        Coupler force [N], positive buff.
    active_roll_rad : float or None
        Active roll angle [rad]; None: the report's first approximation for tilting cars.
    corridor : Corridor or None
        Supplies the effective gauge and the lateral rail stiffness.
    load_factor : float
        Passenger load factor on the carbody mass.
    models : pair of TruckModel, optional
        Pre-built leading and trailing truck models (for sweeps).
    transition_m : float, optional
        Length of the curve's transition (the shorter spiral) [m]: adds EN 12299's P_CT
        (:func:`ipeep.curving.modern.curve_transition_comfort`).

    Returns
    -------
    SafetyAssessment

    Notes
    -----
    The verdict is "safe" when every utilisation of :func:`evaluate_criteria` is at most 1; the governing
    criterion is the one of largest utilisation, :math:`\\max_k u_k`. Today's limits
    (:func:`ipeep.curving.modern.modern_checks`: 49 CFR 213.57, 213.333, Part 238 app. C, Weinstock) are
    evaluated on the same solution and reported beside them, without entering the verdict.

    References
    ----------
    Report sec. 2.5 (criteria; the 15 psf wind with the load-ratio limit 0.4) and App. C (the two-axle truck
    curving model solved for each truck).
    """
    return assess_curves(vehicle, [radius_m], [superelevation_m], [speed_m_per_s], rail=rail, ties=ties,
                         wind=wind, wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n,
                         active_roll_rad=active_roll_rad, corridor=corridor, load_factor=load_factor, models=models,
                         transitions_m=[transition_m])[0]


def assess_curves(vehicle: Vehicle | TruckParams, radii_m, superelevations_m, speeds_m_per_s, *,
                  rail: Literal["cwr", "bolted"] = "cwr", ties: Literal["new", "compacted"] = "compacted",
                  wind: bool = True, wind_pressure_pa: float = WIND_PRESSURE_PA, buff_force_n: float = 0.0,
                  active_roll_rad: float | None = None, corridor: Corridor | None = None, load_factor: float = 0.0,
                  models: tuple[TruckModel, TruckModel] | None = None,
                  transitions_m=None) -> list[SafetyAssessment]:
    """:func:`assess_curving` at several curves and speeds of one vehicle, each truck solved in one batch.

    Each problem iterates on its own inside the batch (:meth:`~ipeep.curving.truck.TruckModel.solve_batch`),
    so every assessment equals the one :func:`assess_curving` gives alone.

    Parameters
    ----------
    vehicle : Vehicle or TruckParams
        The vehicle (with a ``suspension`` block) or its curving parameters.
    radii_m, superelevations_m, speeds_m_per_s : sequence of float
        Curve radius [m], superelevation [m] and speed [m/s] of each problem (equal lengths).
    transitions_m : sequence of float or None, optional
        Transition (shorter spiral) length of each curve [m], None where unknown; P_CT is left out at a stand.
    rail, ties, wind, wind_pressure_pa, buff_force_n, active_roll_rad, corridor, load_factor, models
        As for :func:`assess_curving`.

    Returns
    -------
    list of SafetyAssessment

    Raises
    ------
    ConvergenceError
        A problem has no solution (the first such problem's reason).

    References
    ----------
    Report sec. 2.5 and App. C.
    """
    return assess_vehicles([vehicle], radii_m, superelevations_m, speeds_m_per_s, rail=rail, ties=ties, wind=wind,
                           wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n,
                           active_roll_rad=active_roll_rad, corridor=corridor, load_factor=load_factor,
                           models=None if models is None else [models], transitions_m=transitions_m)[0]


def assess_vehicles(vehicles, radii_m, superelevations_m, speeds_m_per_s, *,
                    rail: Literal["cwr", "bolted"] = "cwr", ties: Literal["new", "compacted"] = "compacted",
                    wind: bool = True, wind_pressure_pa: float = WIND_PRESSURE_PA, buff_force_n: float = 0.0,
                    active_roll_rad: float | None = None, corridor: Corridor | None = None, load_factor: float = 0.0,
                    models=None, transitions_m=None) -> list[list[SafetyAssessment]]:
    """:func:`assess_curves` of several vehicles on the same curves and speeds: the trucks of all the vehicles
    solved in one batch (:func:`~ipeep.curving.truck.solve_models`), the criteria and today's limits of all the
    problems evaluated as columns.

    Each problem iterates on its own inside the batch, so every assessment equals the one :func:`assess_curving`
    gives alone, bit for bit.

    Parameters
    ----------
    vehicles : sequence of Vehicle or TruckParams
        The vehicles (each with a ``suspension`` block) or their curving parameters.
    radii_m, superelevations_m, speeds_m_per_s : sequence of float
        Curve radius [m], superelevation [m] and speed [m/s] of each problem (equal lengths).
    models : sequence of pairs of TruckModel, optional
        Pre-built leading and trailing truck models of each vehicle (their parameters are then used).
    transitions_m, rail, ties, wind, wind_pressure_pa, buff_force_n, active_roll_rad, corridor, load_factor
        As for :func:`assess_curves`.

    Returns
    -------
    list of list of SafetyAssessment
        ``out[j][k]``: vehicle ``j`` on problem ``k``.

    Raises
    ------
    ConvergenceError
        A problem has no solution (the first vehicle's first such problem's reason).

    References
    ----------
    Report sec. 2.5 and App. C.
    """
    built = _assess(vehicles, radii_m, superelevations_m, speeds_m_per_s, None, rail=rail, ties=ties, wind=wind,
                    wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n, active_roll_rad=active_roll_rad,
                    corridor=corridor, load_factor=load_factor, models=models, transitions_m=transitions_m)
    out: list[list[SafetyAssessment]] = [[] for _ in (vehicles if models is None else models)]
    for j, assessment in built:
        out[j].append(assessment)
    return out


def governing_assessments(vehicles, radii_m, superelevations_m, speeds_m_per_s, *,
                          rail: Literal["cwr", "bolted"] = "cwr", ties: Literal["new", "compacted"] = "compacted",
                          wind: bool = True, wind_pressure_pa: float = WIND_PRESSURE_PA, buff_force_n: float = 0.0,
                          active_roll_rad: float | None = None, corridor: Corridor | None = None,
                          load_factor: float = 0.0, transitions_m=None) -> list[tuple[int, SafetyAssessment]]:
    """On each curve and speed, the vehicle closest to a limit and its assessment (the review's curving step).

    The vehicle kept on problem ``k`` is the one of largest governing utilisation,
    :math:`\\arg\\max_j \\max_i u_{i}(j, k)` (the first on a tie); its assessment is the one
    :func:`assess_vehicles` gives, bit for bit, and only the kept assessments are built.

    Parameters
    ----------
    vehicles : sequence of Vehicle or TruckParams
        The vehicles (each with a ``suspension`` block) or their curving parameters.
    radii_m, superelevations_m, speeds_m_per_s : sequence of float
        Curve radius [m], superelevation [m] and speed [m/s] of each problem (equal lengths).
    transitions_m, rail, ties, wind, wind_pressure_pa, buff_force_n, active_roll_rad, corridor, load_factor
        As for :func:`assess_curves`.

    Returns
    -------
    list of (int, SafetyAssessment)
        For each problem, the index of the governing vehicle in ``vehicles`` and its assessment.

    Raises
    ------
    ConvergenceError
        A problem has no solution for some vehicle (the first vehicle's first such problem's reason).

    References
    ----------
    Report sec. 2.5 (criteria a-d) and App. C.
    """
    return _assess(vehicles, radii_m, superelevations_m, speeds_m_per_s, "governing", rail=rail, ties=ties,
                   wind=wind, wind_pressure_pa=wind_pressure_pa, buff_force_n=buff_force_n,
                   active_roll_rad=active_roll_rad, corridor=corridor, load_factor=load_factor, models=None,
                   transitions_m=transitions_m)


def _assess(vehicles, radii_m, superelevations_m, speeds_m_per_s, keep: str | None, *, rail: str, ties: str,
            wind: bool, wind_pressure_pa: float, buff_force_n: float, active_roll_rad: float | None,
            corridor: Corridor | None, load_factor: float, models, transitions_m) \
        -> list[tuple[int, SafetyAssessment]]:
    """The assessments of :func:`assess_vehicles` as ``(vehicle index, assessment)``, vehicle after vehicle
    (``keep`` None), or only each problem's governing vehicle's (``keep`` "governing")."""
    from ipeep.curving.modern import checks_of, curve_transition_comfort, modern_columns

    buff_force_n = check_coupler_force(buff_force_n)
    if models is None:
        params = [_params(v, corridor, load_factor) for v in vehicles]
        models = [(truck_model(p, leading=True), truck_model(p, leading=False)) for p in params]
    else:
        params = [pair[0].params for pair in models]
    pressure = wind_pressure_pa if wind else 0.0
    options = dict(wind_pressure_pa=pressure, buff_force_n=buff_force_n, active_roll_rad=active_roll_rad,
                   yaw_torque_nm=0.0, adhesion_limit="both", gravitational_stiffness=True)
    radii, cants, speeds = _columns(radii_m, superelevations_m, speeds_m_per_s)
    trucks = [m for pair in models for m in pair]
    solved = _solved(trucks, radii, cants, speeds, options)
    n = radii.size
    limits, static = [], []
    unique = np.unique(radii, return_inverse=True)
    for j, p in enumerate(params):
        front, rear = solved[2 * j][0], solved[2 * j + 1][0]
        for k in range(n):
            for batch in (front, rear):
                if batch.failure[k] is not None:
                    raise ConvergenceError(batch.failure[k])
        limits.append(_limits(p, front.static_wheel_load_n, radii, rail=rail, ties=ties, unique=unique))
        static.append(np.full(n, front.static_wheel_load_n))
    static_column = np.concatenate(static)
    lateral = np.array([np.concatenate([solved[2 * j + t][0].lateral_n for j in range(len(params))])
                        for t in (0, 1)]).reshape(2, len(params) * n, 4)
    vertical = np.array([np.concatenate([solved[2 * j + t][0].vertical_n for j in range(len(params))])
                         for t in (0, 1)]).reshape(2, len(params) * n, 4)
    c = _criteria_columns(lateral, vertical, static_column, np.concatenate(limits, axis=1))
    if keep is None:
        chosen = [(j, k) for j in range(len(params)) for k in range(n)]
    else:
        governing = c.utilisation.max(axis=0).reshape(len(params), n)
        chosen = [(j, k) for k, j in enumerate(governing.argmax(axis=0).tolist())]
    columns = [j * n + k for j, k in chosen]
    criteria = _criteria_of(c, ["leading", "trailing"], columns)
    modern = modern_columns(vertical[:, columns], lateral[:, columns], static_column[columns]).T.tolist()
    kept = _results_at(trucks, solved, chosen, options)
    transitions = [None] * n if transitions_m is None else list(transitions_m)
    out = []
    for i, (j, k) in enumerate(chosen):
        results = (kept[2 * j, k], kept[2 * j + 1, k])
        radius, cant, speed, transition = radii_m[k], superelevations_m[k], speeds_m_per_s[k], transitions[k]
        unbalance = results[0].unbalance_m
        p = params[j]
        out.append((j, SafetyAssessment(
            radius_m=radius, superelevation_m=cant, speed_m_per_s=speed, unbalance_m=unbalance, rail=rail,
            ties=ties, wind=wind, criteria=criteria[i], results=results,
            modern=checks_of(p, results[0].static_wheel_load_n, unbalance, modern[i]),
            comfort_on_curve=None if transition is None or not speed > 0 else curve_transition_comfort(
                p, radius, cant, speed, transition, active_roll_rad=active_roll_rad))))
    return out


def _results_at(trucks: list[TruckModel], solved: list[tuple], chosen: list[tuple[int, int]], options: dict) \
        -> dict[tuple[int, int], CurvingResult]:
    """The results ``{(truck, problem): result}`` of both trucks of each chosen ``(vehicle, problem)``, from the
    ``(batch, results)`` of :func:`~ipeep.curving.truck._solved` (built from a batch's arrays only where kept)."""
    rows: dict[int, list[int]] = {}
    for j, k in chosen:
        for t in (2 * j, 2 * j + 1):
            rows.setdefault(t, []).append(k)
    out = {}
    for t, ks in rows.items():
        batch, results = solved[t]
        if results is None:
            results = dict(zip(ks, trucks[t]._results(batch, options["wind_pressure_pa"], options["buff_force_n"],
                                                      options["adhesion_limit"], rows=ks), strict=True))
        out.update({(t, k): results[k] for k in ks})
    return out
