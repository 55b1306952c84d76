"""What a review holds: the findings for one trainset (:class:`TrainReview`), the review of a study
(:class:`Review`), the context its steps share (:class:`ReviewContext`), and the reading of a run that several
steps make (:func:`running_speed_in`).

The steps of :mod:`ipeep.review.process` and :mod:`ipeep.review.chapter2` fill these records; the report's
builders read them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ipeep.io.study import LoadedStudy
from ipeep.model import Corridor, Trainset


@dataclass
class TrainReview:
    """Everything the review found for one trainset; sections hold the models' ``to_dict()`` output (SI)."""

    name: str
    role: str
    original: Trainset
    reviewed: Trainset
    results: dict[str, Any] = field(default_factory=dict)
    objects: dict[str, Any] = field(default_factory=dict)
    missing: dict[str, str] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "role": self.role, **self.results, "missing": dict(self.missing)}


@dataclass
class Review:
    """The review of a study: the baseline first, then the candidates."""

    loaded: LoadedStudy
    trains: list[TrainReview]

    @property
    def baseline(self) -> TrainReview:
        return self.trains[0]

    @property
    def candidates(self) -> list[TrainReview]:
        return self.trains[1:]

    def to_dict(self) -> dict[str, Any]:
        study = self.loaded.study
        return {"study": {"name": study.name, "description": study.description,
                          "corridor": self.loaded.corridor.name, "baseline": self.baseline.name,
                          "candidates": [t.name for t in self.candidates]},
                "trains": [t.to_dict() for t in self.trains]}


@dataclass
class ReviewContext:
    """What the steps of one review share: the study, and the baseline's review once it is done."""

    loaded: LoadedStudy
    baseline: TrainReview | None = None

    @property
    def corridor(self) -> Corridor:
        return self.loaded.corridor


def running_speed_in(run: Any, start_m: float, end_m: float) -> float:
    """Highest speed [m/s] of the head within ``[start_m, end_m]`` of a run's trajectory."""
    traj = run.trajectory
    pos, speed = np.asarray(traj.position_m), np.asarray(traj.speed_m_per_s)
    inside = (pos >= start_m) & (pos <= end_m)
    candidates = [float(np.interp(x, pos, speed)) for x in (start_m, end_m)]
    if inside.any():
        candidates.append(float(speed[inside].max()))
    return max(candidates)
