"""The sweep plan's schema: a base case (a study, or a trainset and a corridor) plus axes of variation.

The plan is an input file like any other (``kind: sweep``), validated here with the other schemas; expanding it
into cases and running them is :mod:`ipeep.sweep`'s work.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, field_validator, model_validator

from ipeep.errors import InputError
from ipeep.model.base import Name, Spec
from ipeep.units import Ratio

MAX_CASES = 1_000_000
ROOTS = ("trainset", "corridor", "economics", "options")
FILE_AXES = ("trainset", "corridor")
DEFAULT_OUTPUTS = ("summary.run_time_s", "energy_kwh.net_input", "intensity.wh_per_seat_mile")

Number = Annotated[float, Field(ge=-1e15, le=1e15)]
"""A plain number in a plan (finite, bounded: the fields it changes check their own ranges)."""
Scalar = str | Annotated[int, Field(ge=-10**15, le=10**15)] | Number | bool


class Range(Spec):
    """Evenly spaced values from ``start`` to ``stop`` (both included): ``num`` of them, or every ``step``."""

    start: str | Number
    stop: str | Number
    num: int | None = Field(None, ge=1, le=MAX_CASES)
    step: str | Number | None = None

    @model_validator(mode="after")
    def _check(self) -> Range:
        if (self.num is None) == (self.step is None):
            raise InputError("give exactly one of num and step")
        return self


class Distribution(Spec):
    """``n`` random samples (Monte Carlo) drawn with numpy's PCG64 generator from ``seed``.

    normal needs ``mean`` and ``std``; uniform needs ``low`` and ``high``; triangular needs ``low``,
    ``mode`` and ``high``. Parameters may carry units (all of the same dimension).
    """

    type: Literal["normal", "uniform", "triangular"]
    n: int = Field(ge=1, le=MAX_CASES)
    seed: int = Field(0, ge=0, le=2**63 - 1)
    mean: str | Number | None = None
    std: str | Number | None = None
    low: str | Number | None = None
    mode: str | Number | None = None
    high: str | Number | None = None

    @model_validator(mode="after")
    def _check(self) -> Distribution:
        needs = {"normal": ("mean", "std"), "uniform": ("low", "high"), "triangular": ("low", "mode", "high")}
        wanted = needs[self.type]
        missing = [p for p in wanted if getattr(self, p) is None]
        extra = [p for p in ("mean", "std", "low", "mode", "high") if p not in wanted and getattr(self, p) is not None]
        if missing:
            raise InputError(f"a {self.type} distribution needs {' and '.join(missing)}")
        if extra:
            raise InputError(f"a {self.type} distribution takes {', '.join(wanted)}, not {', '.join(extra)}")
        return self


class Axis(Spec):
    """One input varied: a dotted ``path`` into the case and its values (a list, a range or a distribution).

    Axes sharing a ``group`` are zipped together (equal lengths); groups are combined as the plan says.
    The path ``trainset`` (or ``corridor``) varies the file itself: values are paths relative to the plan,
    or, with a study base, names of the study's trainsets.
    """

    path: str = Field(min_length=1)
    values: list[Scalar] | None = Field(None, min_length=1, max_length=MAX_CASES)
    range: Range | None = None
    distribution: Distribution | None = None
    group: str | None = None

    @model_validator(mode="after")
    def _check(self) -> Axis:
        given = [n for n in ("values", "range", "distribution") if getattr(self, n) is not None]
        if len(given) != 1:
            raise InputError("give exactly one of values, range and distribution"
                             + (f" (got {', '.join(given)})" if given else ""))
        parts = self.path.split(".")
        if parts[0] not in ROOTS or any(not p for p in parts):
            raise InputError(f"path {self.path!r} must start with one of {', '.join(ROOTS)} "
                             f"(e.g. 'trainset.operation.max_acceleration')")
        if len(parts) == 1 and parts[0] not in FILE_AXES:
            raise InputError(f"path {self.path!r} names a whole section; name a field in it")
        if self.path in FILE_AXES and self.values is None:
            raise InputError(f"the {self.path} file axis takes a list of values (files or names)")
        return self


class Base(Spec):
    """The unmodified case: a study file, or a trainset file and a corridor file (paths relative to the plan)."""

    study: str | None = None
    trainset: str | None = None
    corridor: str | None = None

    @model_validator(mode="after")
    def _check(self) -> Base:
        if self.study is not None and (self.trainset or self.corridor):
            raise InputError("give a study, or a trainset and a corridor, not both")
        if self.study is None and not (self.trainset and self.corridor):
            raise InputError("give a study, or both a trainset and a corridor")
        return self


class Control(Spec):
    """Keyword arguments of :func:`ipeep.tpc.simulate` a plan may set for every case (SI values)."""

    cruise_speed_m_per_s: float | None = Field(None, gt=0, le=200, description="cruising speed cap [m/s]")
    coast_ratio: float | None = Field(None, ge=0, le=1, description="coasting ahead of braking (0 none)")
    max_acceleration_m_per_s2: float | None = Field(None, gt=0, le=100, description="acceleration limit [m/s^2]")
    service_deceleration_m_per_s2: float | None = Field(None, gt=0, le=100, description="service brake rate "
                                                        "[m/s^2]")
    step_s: float | None = Field(None, ge=0.01, le=60, description="nominal integration time step [s]")
    mode: Literal["min_time", "time_allowance"] | None = None
    target_run_time_s: float | None = Field(None, gt=0, le=3.2e9, description="run time to meet in "
                                            "time_allowance mode [s]")


class RunOptions(Spec):
    """How each case is run; ``None`` takes the study's setting (or the default without a study)."""

    use_curve_speeds: bool | None = Field(None, description="apply curve speed restrictions (appendix B)")
    load_factor: Ratio | None = Field(None, ge=0, le=1.5, description="passenger load factor")
    control: dict[str, Any] = Field(default_factory=dict, description="further keyword arguments of simulate "
                                    "(the fields of Control, in SI)")

    @field_validator("control", mode="before")
    @classmethod
    def _control(cls, value: Any) -> Any:
        """Check the keyword arguments as fully as the run would, keeping those given as a plain mapping."""
        if isinstance(value, Control):
            return value.model_dump(exclude_unset=True)
        return Control.model_validate(value).model_dump(exclude_unset=True)


class SweepPlan(Spec):
    kind: Literal["sweep"] = "sweep"
    name: Name
    description: str = ""
    base: Base
    options: RunOptions = RunOptions()
    axes: list[Axis] = []
    combine: Literal["product", "zip"] = "product"
    outputs: list[str] = Field(default_factory=lambda: list(DEFAULT_OUTPUTS), min_length=1)

    @model_validator(mode="after")
    def _check(self) -> SweepPlan:
        paths = [a.path for a in self.axes]
        twice = sorted({p for p in paths if paths.count(p) > 1})
        if twice:
            raise InputError(f"path(s) {twice} appear on more than one axis")
        if len(set(self.outputs)) != len(self.outputs):
            raise InputError("outputs are listed more than once")
        clash = sorted(set(paths) & {*self.outputs, "case_id", "baseline", "error"})
        if clash:
            raise InputError(f"{clash} name both an axis and a column of the results; rename the output")
        return self
