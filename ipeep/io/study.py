"""Resolve a study file: load its corridor, baseline and candidate trainsets (paths relative to the study).

Each file is read every time, and validated again only when its bytes changed (:func:`ipeep.io.kept.load_kept`):
a study loaded again from unchanged files holds the same validated objects.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ipeep.errors import InputError, Problem
from ipeep.io.kept import load_kept
from ipeep.io.loader import bundled_folder, find_input, resolve_reference
from ipeep.model import Corridor, Study, Trainset


@dataclass(frozen=True)
class LoadedStudy:
    """A study with every file it names loaded and validated."""

    study: Study
    corridor: Corridor
    baseline: Trainset
    candidates: tuple[Trainset, ...]
    path: Path
    files: dict[str, Path]

    @property
    def trainsets(self) -> tuple[Trainset, ...]:
        """Baseline first, then the candidates."""
        return (self.baseline, *self.candidates)


def load_study(path: str | Path) -> LoadedStudy:
    """Load a study and the files it references (paths relative to the study, or bundled names); all problems are
    reported together, before any model runs.

    Raises
    ------
    InputError
        The study or any file it names is missing or invalid; each problem names its file.
    """
    path = find_input(path, "studies")
    study = load_kept(path, Study)
    base = path.parent
    problems: list[Problem] = []
    files: dict[str, Path] = {}

    def resolve(rel: str, model: type, field: str):
        target = resolve_reference(base, rel, bundled_folder(model)).resolve()
        if not target.exists():
            problems.append(Problem(f"names {rel!r}, which does not exist ({target}) and is not the name of a "
                                    "bundled file", field, str(path)))
            return None
        files[field] = target
        try:
            return load_kept(target, model)
        except InputError as exc:
            problems.extend(exc.in_file(str(target)).problems)
            return None

    if not study.baseline.strip():
        problems.append(Problem("names no baseline trainset", "baseline", str(path)))
    corridor = resolve(study.corridor, Corridor, "corridor")
    baseline = resolve(study.baseline, Trainset, "baseline")
    candidates = [resolve(rel, Trainset, f"candidates.{i}") for i, rel in enumerate(study.candidates)]
    if corridor is not None:
        problems.extend(spectrum_problems(corridor, files["corridor"]))
    if problems:
        raise InputError(problems)
    names = [t.name for t in (baseline, *candidates)]
    if len(set(names)) != len(names):
        raise InputError("trainset names in a study must differ (baseline and candidates)", field="candidates",
                         file=str(path))
    return LoadedStudy(study, corridor, baseline, tuple(candidates), path, files)


def spectrum_problems(corridor: Corridor, file: str | Path) -> list[Problem]:
    """Problems with a corridor's track spectrum: an unknown name or a missing or bad spectrum file (relative to
    the corridor file), found before the ride model needs it."""
    from ipeep.ride.track import get_spectrum

    name = corridor.track_quality
    candidate = Path(file).parent / name
    try:
        get_spectrum(str(candidate) if candidate.suffix and candidate.exists() else name)
    except InputError as exc:
        return [Problem(p.message, "track_quality", p.file or str(file)) for p in exc.problems]
    return []
