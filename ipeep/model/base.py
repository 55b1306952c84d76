"""Shared base of the input schemas: strict (unknown fields refused), frozen, SI floats inside."""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from ipeep.errors import InputError
from ipeep.units import Force, Ratio, Speed

MAX_COUNT = 10_000
"""Largest count any field takes (axles, seats, motors, trains per day); a field may narrow it."""


class Spec(BaseModel):
    """Base of every input schema: unknown fields are errors, instances are immutable, numbers are finite.

    Every scalar has a physical range, checked at load by one mechanism: quantities by their kind
    (:class:`ipeep.units.Kind`: a limit on the magnitude and a smallest meaningful value), narrowed per field by
    pydantic constraints (``Field(gt=0, le=1)``) or by the bounded types below; plain numbers by constraints on
    both sides (a meta-test checks that every numeric field of every schema is bounded).
    """

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True, allow_inf_nan=False, defer_build=True)


Count = Annotated[int, Field(ge=0, le=MAX_COUNT)]
"""A number of things (seats, motors, engines): 0 to :data:`MAX_COUNT`."""
PositiveCount = Annotated[int, Field(gt=0, le=MAX_COUNT)]
"""A number of things of which there is at least one."""
Efficiency = Annotated[Ratio, Field(gt=0, le=1, description="an efficiency, in (0, 1]")]
"""An efficiency: a fraction in (0, 1] (0 would divide by zero, above 1 would create energy)."""
Fraction = Annotated[Ratio, Field(ge=0, le=1)]
"""A fraction of a whole, in [0, 1]."""


def _named(text: str) -> str:
    if not text.strip():
        raise ValueError("a name cannot be empty or blank: the report and its messages tell things apart by it")
    return text


Name = Annotated[str, AfterValidator(_named)]
"""The name of a train, vehicle, station, route, study or plan: text with at least one character that is not a
space."""


SpeedForceTable = list[tuple[Speed, Force]]
"""A curve of force [N] against speed [m/s], as ``[["0 mph", "60000 lbf"], ["40 mph", "45000 lbf"], ...]``."""


AMBIENT_RANGE_K = (173.15, 343.15)
"""Ambient temperatures an input may state [K] (a corridor's climate, a train's rating): -100 to +70 degC, around
the records of the Earth's surface (-89.2 degC at Vostok, 1983; +56.7 degC at Death Valley, 1913; World
Meteorological Organization archive)."""


def check_temperatures(low: float | None, high: float | None, low_name: str, high_name: str) -> None:
    """Refuse a temperature [K] outside :data:`AMBIENT_RANGE_K`, or a lowest above a highest (either may be None).

    Raises
    ------
    InputError
        Naming the field (``low_name`` or ``high_name``).
    """
    for name, value in ((low_name, low), (high_name, high)):
        if value is not None and not AMBIENT_RANGE_K[0] <= value <= AMBIENT_RANGE_K[1]:
            raise InputError(f"{value - 273.15:g} degC is not an ambient temperature (it must lie within "
                             f"{AMBIENT_RANGE_K[0] - 273.15:g} to {AMBIENT_RANGE_K[1] - 273.15:g} degC)", field=name)
    if low is not None and high is not None and low > high:
        raise InputError(f"{low_name} ({low - 273.15:g} degC) lies above {high_name} ({high - 273.15:g} degC)",
                         field=low_name)


def check_increasing(values: list[float], what: str, *, strict: bool = True) -> None:
    """Raise a clear error unless ``values`` increase (strictly, by default)."""
    for i in range(1, len(values)):
        if values[i] < values[i - 1] or (strict and values[i] == values[i - 1]):
            raise InputError(f"{what} must increase: entry {i} ({values[i]:g}) does not follow "
                             f"entry {i - 1} ({values[i - 1]:g}) (SI units)")


def check_table(table: list[tuple[float, float]] | None, what: str) -> None:
    """A speed table: at least two points, speeds strictly increasing from zero or above, efforts non-negative."""
    if table is None:
        return
    if len(table) < 2:
        raise InputError(f"{what} needs at least two points")
    speeds = [s for s, _ in table]
    if speeds[0] < 0:
        raise InputError(f"{what} starts at a negative speed")
    check_increasing(speeds, f"{what} speeds")
    if any(f < 0 for _, f in table):
        raise InputError(f"{what} has a negative force; efforts are magnitudes")
