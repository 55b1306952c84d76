"""Running the cases of a sweep: the base loaded once, overrides applied per case, outputs picked.

Everything here runs in a worker (a process of the pool or a Dask worker) as well as in-process, so the
context sent to workers is a frozen, picklable dataclass of validated models and the case function.

Outputs under ``cost.`` are the economics of the case (report sec. 2.2, 2.4, 2.8): the case's trip figures
and those of the base trainset (the study's baseline) on the case's corridor go through
:func:`ipeep.economics.trainset_cost` with the case's economics, and the outputs are picked from its
``to_dict()`` (e.g. ``cost.life_cycle_cost.npv_usd``, ``cost.patronage.patronage_increase_percent``).
"""

from __future__ import annotations

import hashlib
import inspect
import json
import pickle
import threading
import time
import weakref
from collections import OrderedDict
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from ipeep.economics.study import TripFigures, trainset_cost, trip_from_run
from ipeep.errors import InputError, Problem
from ipeep.io.kept import load_kept
from ipeep.io.loader import dump, parse, resolve_reference
from ipeep.io.study import load_study
from ipeep.model import Corridor, Economics, Trainset
from ipeep.sweep.plan import FILE_AXES, Case, RunOptions, SweepPlan
from ipeep.sweep.sharing import share, shared

COST_ROOT = "cost"
"""Outputs under this name are picked from the case's :class:`ipeep.economics.TrainsetCost`."""


@dataclass(frozen=True)
class CaseInputs:
    """The validated inputs of one case, handed to the case function."""

    trainset: Trainset
    corridor: Corridor
    economics: Economics
    options: RunOptions


CaseFunction = Callable[[CaseInputs], Mapping[str, Any]]
"""A function of one case's inputs returning a (nested) mapping of results, like ``Run.to_dict()``."""


def simulate_case(inputs: CaseInputs) -> dict[str, Any]:
    """Run the train performance calculator on one case (the default case function).

    Curve speeds (appendix B) are applied when ``options.use_curve_speeds`` is set; ``options.control``
    is passed to :func:`ipeep.tpc.simulate` as keyword arguments.

    Parameters
    ----------
    inputs : CaseInputs
        The case's validated trainset, corridor, economics (unused here) and run options (``use_curve_speeds``,
        ``load_factor`` [-], ``control``).

    Returns
    -------
    dict
        :meth:`ipeep.tpc.Run.to_dict` of the run (SI, unit-suffixed keys: ``summary.run_time_s``,
        ``energy_kwh.net_input``, ...).

    Raises
    ------
    InputError
        ``options.control`` holds a keyword :func:`ipeep.tpc.simulate` does not take, or the run's inputs are
        invalid.
    """
    from ipeep.tpc import simulate

    opts = inputs.options
    restrictions = curve_speeds(inputs.trainset, inputs.corridor) if opts.use_curve_speeds else ()
    kwargs = {"restrictions": restrictions, "load_factor": opts.load_factor, **opts.control}
    problem = _refused_keywords(tuple(kwargs))
    if problem:
        raise InputError(f"simulate does not take these options: {problem}", field="options.control")
    return simulate(inputs.trainset, inputs.corridor, **kwargs).to_dict()


CURVE_SPEEDS_KEPT = 8
"""Curve speed restrictions :func:`curve_speeds` keeps (of the most recent train and route pairs)."""
_curve_speeds: OrderedDict[tuple[int, int], tuple[Trainset, Corridor, tuple[Any, ...]]] = OrderedDict()
_curve_speeds_lock = threading.Lock()


def curve_speeds(trainset: Trainset, corridor: Corridor) -> tuple[Any, ...]:
    """The appendix-B curve speed restrictions of a train on a route (:func:`ipeep.curves.curve_restrictions`),
    worked out once for the cases that share the same validated train and route objects (the models are frozen,
    and a case cache hands equal overrides the same objects), e.g. cases differing only in the run options.

    Parameters
    ----------
    trainset : Trainset
        The case's train.
    corridor : Corridor
        The case's route.

    Returns
    -------
    tuple of SpeedRestriction
        As :func:`ipeep.curves.curve_restrictions` gives them.

    References
    ----------
    Appendix B (curve speeds from the permitted unbalance and the carbody roll).
    """
    key = (id(trainset), id(corridor))
    with _curve_speeds_lock:
        held = _curve_speeds.get(key)
        if held is not None and held[0] is trainset and held[1] is corridor:
            _curve_speeds.move_to_end(key)
            return held[2]
    from ipeep.curves import curve_restrictions

    restrictions = tuple(curve_restrictions(trainset, corridor))
    with _curve_speeds_lock:
        _curve_speeds[key] = (trainset, corridor, restrictions)
        while len(_curve_speeds) > CURVE_SPEEDS_KEPT:
            _curve_speeds.popitem(last=False)
    return restrictions


@lru_cache(maxsize=64)
def _refused_keywords(names: tuple[str, ...]) -> str:
    """Why :func:`ipeep.tpc.simulate` refuses keyword arguments of these names ("" if it takes them); checked
    once per set of names (it depends on the names only)."""
    from ipeep.tpc import simulate

    try:
        inspect.signature(simulate).bind(None, None, **dict.fromkeys(names))
    except TypeError as exc:
        return str(exc)
    return ""


@dataclass(frozen=True)
class SweepContext:
    """What every worker needs: the base models, the plan's folder, the outputs and the case function."""

    file: str
    folder: Path
    trainset: Trainset
    corridor: Corridor
    economics: Economics
    options: RunOptions
    outputs: tuple[str, ...]
    case_function: CaseFunction = simulate_case
    study_trainsets: dict[str, Trainset] = field(default_factory=dict)

    def __reduce__(self) -> tuple[Any, ...]:
        """Pickled with each base model as the bytes it was pickled to once (:class:`Packed`): a sweep of an
        unchanged base (the same model objects, :func:`ipeep.io.kept.load_kept`) is not pickled again, and a
        worker that unpickled the same bytes before gets back the same models, with what it worked out from them
        (a route's grids, curve speeds). Every unpickling makes a new context, so a sweep's case cache
        (:func:`chunk_cache`) starts empty."""
        trainsets = {name: Packed.of(t) for name, t in self.study_trainsets.items()}
        return (_unpacked_context, (self.file, self.folder, Packed.of(self.trainset), Packed.of(self.corridor),
                                    Packed.of(self.economics), self.options, self.outputs, self.case_function,
                                    trainsets))

    def fingerprint(self) -> str:
        """A hash of everything a finished case's record depends on besides its overrides.

        It hashes the canonical JSON (sorted keys, compact) of ``{"trainset": dump(trainset), "corridor": ...,
        "economics": ..., "options": ..., "outputs": [...], "study_trainsets": {name: dump(...)},
        "case_function": "module.name"}``, put together from each model's own canonical JSON
        (:func:`canonical_json`, made once per model object while kept).
        """
        fn = self.case_function
        trainsets = _json_object({k: canonical_json(v) for k, v in sorted(self.study_trainsets.items())})
        parts = {"trainset": canonical_json(self.trainset), "corridor": canonical_json(self.corridor),
                 "economics": canonical_json(self.economics), "options": _canonical(dump(self.options)),
                 "outputs": _canonical(list(self.outputs)), "study_trainsets": trainsets,
                 "case_function": _canonical(f"{fn.__module__}.{fn.__qualname__}")}
        return hashlib.sha256(_json_object(parts).encode("utf-8")).hexdigest()[:16]


def _canonical(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"))


def _json_object(members: Mapping[str, str]) -> str:
    """The canonical JSON of a mapping whose values are given as their canonical JSON texts: the same text as
    ``_canonical`` of the mapping of the values."""
    return "{" + ",".join(f"{_canonical(k)}:{members[k]}" for k in sorted(members)) + "}"


MODELS_KEPT = 16
"""Models whose canonical JSON (:func:`canonical_json`) or pickled bytes (:meth:`Packed.of`) are kept, and models
kept by the hash of those bytes (:meth:`Packed.model`): each the most recently used."""
_json_kept: OrderedDict[Any, Any] = OrderedDict()
_packed: OrderedDict[Any, Any] = OrderedDict()
_unpacked: OrderedDict[Any, Any] = OrderedDict()
_memo_lock = threading.Lock()


def _memo(held: OrderedDict[Any, Any], key: Any, make: Callable[[], Any], valid: Callable[[Any], bool]) -> Any:
    """``held[key]`` if ``valid`` of it, else ``make()``, kept there; the :data:`MODELS_KEPT` most recent kept."""
    with _memo_lock:
        found = held.get(key)
        if found is not None and valid(found):
            held.move_to_end(key)
            return found
    found = make()
    with _memo_lock:
        held[key] = found
        held.move_to_end(key)
        while len(held) > MODELS_KEPT:
            held.popitem(last=False)
    return found


def canonical_json(model: BaseModel) -> str:
    """The canonical JSON (sorted keys, compact) of :func:`ipeep.io.loader.dump` of a model, made once per model
    object while kept: the models are frozen, and an unchanged input file gives back the same object
    (:func:`ipeep.io.kept.load_kept`), so sweeps of the same base do not dump it again."""
    return _memo(_json_kept, id(model), lambda: (model, _canonical(dump(model))), lambda held: held[0] is model)[1]


@dataclass(frozen=True)
class Packed:
    """A validated model pickled once, with the SHA-256 of its bytes (how a :class:`SweepContext` travels)."""

    digest: str
    data: bytes

    @classmethod
    def of(cls, model: BaseModel) -> Packed:
        """The model's bytes, pickled once per model object while kept (the models are frozen)."""
        def make() -> tuple[BaseModel, Packed]:
            data = pickle.dumps(model, protocol=pickle.HIGHEST_PROTOCOL)
            return model, cls(hashlib.sha256(data).hexdigest(), data)

        return _memo(_packed, id(model), make, lambda held: held[0] is model)[1]

    def model(self) -> BaseModel:
        """The model of these bytes: the one unpickled from the same bytes before while kept, else unpickled."""
        return _memo(_unpacked, self.digest, lambda: pickle.loads(self.data), lambda held: True)


def _unpacked_context(file: str, folder: Path, trainset: Packed, corridor: Packed, economics: Packed,
                      options: RunOptions, outputs: tuple[str, ...], case_function: CaseFunction,
                      study_trainsets: dict[str, Packed]) -> SweepContext:
    """A :class:`SweepContext` from what its ``__reduce__`` gave."""
    return SweepContext(file, folder, trainset.model(), corridor.model(), economics.model(), options, outputs,
                        case_function, {name: t.model() for name, t in study_trainsets.items()})


def build_context(plan: SweepPlan, file: str | Path, case_function: CaseFunction | None = None) -> SweepContext:
    """Load the plan's base files (relative to the plan) into a context; a study's settings become defaults.

    With a study base the context holds the study's baseline trainset, corridor and economics, and the study's
    ``use_curve_speeds`` and ``load_factor`` fill the run options the plan leaves unset; with a trainset and a
    corridor the economics are the defaults of :class:`~ipeep.model.Economics` and curve speeds are on.

    Parameters
    ----------
    plan : SweepPlan
        The validated plan.
    file : str or pathlib.Path
        Path of the plan file: its folder resolves the base paths, its name labels errors.
    case_function : callable, optional
        Function of a :class:`CaseInputs` returning a nested mapping of results; default
        :func:`simulate_case`. It must be picklable to run in worker processes.

    Returns
    -------
    SweepContext

    Raises
    ------
    InputError
        A base file cannot be loaded; the problem names the ``base.*`` field and the file.
    """
    file = Path(file)
    folder = file.parent.resolve()
    base = plan.base
    options = plan.options
    if base.study is not None:
        study = _loaded(lambda: load_study(resolve_reference(folder, base.study, "studies")), "base.study", file)
        trainset, corridor, economics = study.baseline, study.corridor, study.study.economics
        study_trainsets = {t.name: t for t in study.trainsets}
        defaults = {"use_curve_speeds": study.study.use_curve_speeds, "load_factor": study.study.load_factor}
    else:
        trainset = _loaded(lambda: load_kept(resolve_reference(folder, base.trainset, "trainsets"), Trainset),
                           "base.trainset", file)
        corridor = _loaded(lambda: load_kept(resolve_reference(folder, base.corridor, "corridors"), Corridor),
                           "base.corridor", file)
        economics, study_trainsets = Economics(), {}
        defaults = {"use_curve_speeds": True, "load_factor": None}
    resolved = options.model_copy(update={k: v for k, v in defaults.items() if getattr(options, k) is None})
    return SweepContext(str(file), folder, trainset, corridor, economics, resolved, tuple(plan.outputs),
                        case_function or simulate_case, study_trainsets)


def case_context(context: SweepContext, plan: SweepPlan) -> SweepContext:
    """The context the plan's cases need (what goes to the workers): without the study's trainsets unless an axis
    chooses the trainset (they enter the journal's fingerprint, and no case otherwise reads them)."""
    if not context.study_trainsets or any(axis.path == "trainset" for axis in plan.axes):
        return context
    return replace(context, study_trainsets={})


def _loaded(fn: Callable[[], Any], field_name: str, file: Path) -> Any:
    try:
        return fn()
    except InputError as exc:
        raise InputError([Problem(p.message, p.field or field_name, p.file or str(file)) for p in exc.problems]) \
            from None


_MODELS: dict[str, type[BaseModel]] = {"trainset": Trainset, "corridor": Corridor, "economics": Economics,
                                       "options": RunOptions}


MAX_CACHED = 256
"""Validated documents, results and the baseline's trips a :class:`CaseCache` keeps (each; the most recently
used)."""


class CaseCache:
    """Validated documents of the cases one worker runs, keyed by the overrides that made them (cases share many),
    and the results of the case function, keyed by :func:`run_key` (cases differing only in costs share a run).

    A worker keeps one cache for all the chunks of a sweep it runs (:func:`run_chunk`), bounded to the
    :data:`MAX_CACHED` most recently used entries of each kind; the baseline's run (the key of no overrides,
    which every case's cost outputs compare with) is always kept. The baseline's trip figures on each corridor
    and options (``trips``, by :func:`run_key`) are what the costs read of the baseline's runs; a cache made
    for a sweep's chunks (:func:`chunk_cache`) has a ``scope``, the hash of the sweep's base
    (:meth:`SweepContext.fingerprint`), and shares those trips with the sweep's other pool workers under it.
    """

    def __init__(self, limit: int = MAX_CACHED, scope: str | None = None) -> None:
        self.limit = limit
        self.scope = scope
        self.baseline: dict[str, Mapping[str, Any]] = {}
        self.models: OrderedDict[str, BaseModel] = OrderedDict()
        self.computed: OrderedDict[str, Mapping[str, Any]] = OrderedDict()
        self.trips: OrderedDict[str, TripFigures] = OrderedDict()

    def _keep(self, held: OrderedDict[Any, Any], key: Any, value: Any) -> Any:
        held[key] = value
        if len(held) > self.limit:
            held.popitem(last=False)
        return value

    def model(self, key: str) -> BaseModel | None:
        """The validated model cached under ``key`` (None if absent), marked as just used."""
        found = self.models.get(key)
        if found is not None:
            self.models.move_to_end(key)
        return found

    def keep_model(self, key: str, model: BaseModel) -> BaseModel:
        """Cache ``model`` under ``key`` (the least recently used entry goes beyond :attr:`limit`)."""
        return self._keep(self.models, key, model)

    def run(self, fn: CaseFunction, inputs: CaseInputs, overrides: Mapping[str, Any]) -> Mapping[str, Any]:
        """``fn(inputs)`` for a case of these overrides, computed once per :func:`run_key` while cached."""
        key = run_key(fn, overrides)
        if key in self.baseline:
            return self.baseline[key]
        found = self.computed.get(key)
        if found is not None:
            self.computed.move_to_end(key)
            return found
        if key == NO_OVERRIDES:
            found = self.baseline[key] = fn(inputs)
            return found
        return self._keep(self.computed, key, fn(inputs))

    def _shared_key(self, key: str) -> str:
        """The name under which the sweep's workers share the baseline's trip of run key ``key``: a digest of
        the cache's scope and the key (short whatever the overrides' length)."""
        return hashlib.sha256(f"{self.scope}\0{key}".encode()).hexdigest()[:32]

    def baseline_trip(self, key: str, compute: Callable[[], TripFigures]) -> TripFigures:
        """The baseline's trip figures of run key ``key``: kept here, else shared by another worker of the sweep
        (:func:`~ipeep.sweep.sharing.shared`, for a cache with a ``scope``), else computed (``compute()``),
        kept and shared."""
        found = self.trips.get(key)
        if found is not None:
            self.trips.move_to_end(key)
            return found
        found = None if self.scope is None else shared(self._shared_key(key))
        return self.keep_trip(key, compute()) if found is None else self._keep(self.trips, key, found)

    def keep_trip(self, key: str, trip: TripFigures) -> TripFigures:
        """Keep the baseline's trip figures of run key ``key``; a cache with a ``scope`` shares them with the other
        workers of the sweep the first time it keeps them (:func:`~ipeep.sweep.sharing.share`)."""
        if key not in self.trips and self.scope is not None:
            share(self._shared_key(key), trip)
        return self._keep(self.trips, key, trip)


def _is_cost_path(path: str) -> bool:
    """Whether an override path names only money: the economics, or a vehicle's ``cost`` block."""
    parts = path.split(".")
    return parts[0] == "economics" or (parts[:2] == ["trainset", "vehicle_types"] and parts[3:4] == ["cost"])


NO_OVERRIDES = "{}"
"""The :func:`run_key` of the baseline (no overrides)."""


def run_key(fn: CaseFunction, overrides: Mapping[str, Any]) -> str:
    """The overrides a case function's results depend on, as canonical JSON.

    The train performance calculator (:func:`simulate_case`) reads neither the economics nor the vehicles'
    ``cost`` blocks, so overrides of those are left out of its key: a Monte Carlo over costs runs the train
    once per chunk. Any other case function is keyed by all the overrides.
    """
    kept = {p: v for p, v in overrides.items() if not (fn is simulate_case and _is_cost_path(p))}
    return json.dumps(kept, sort_keys=True, separators=(",", ":")) if kept else NO_OVERRIDES


def _holds_models(value: Any) -> bool:
    if isinstance(value, BaseModel):
        return True
    items = value.values() if isinstance(value, dict) else value if isinstance(value, list | tuple) else ()
    return any(isinstance(v, BaseModel) for v in items)


_opened_kept: OrderedDict[Any, Any] = OrderedDict()


def _opened(model: BaseModel) -> dict[str, Any]:
    """A fresh copy of :func:`_shallow` of ``model``, whose dump is made once per model object while kept (the
    :data:`MODELS_KEPT` most recent): the base models and their sub-models are frozen and kept from one sweep
    to the next (:mod:`ipeep.io.kept`, :meth:`Packed.model`), so a worker dumps them once, not once per sweep.

    A top-level copy suffices: :func:`_set_path` copies every container it descends into.
    """
    return dict(_memo(_opened_kept, id(model), lambda: (model, _shallow(model)), lambda held: held[0] is model)[1])


def _shallow(model: BaseModel) -> dict[str, Any]:
    """The dumped document of ``model`` one level deep: sub-models (alone or in lists and mappings) are kept
    as validated instances, which pydantic takes as they are, so validating the document again re-checks
    only the fields set here and the levels an override descends through (:func:`_set_path` opens those).
    """
    doc = dump(model)
    for name in doc:
        value = getattr(model, name)
        if _holds_models(value):
            doc[name] = dict(value) if isinstance(value, dict) else list(value) if isinstance(value, list | tuple) \
                else value
    return doc


def case_inputs(context: SweepContext, overrides: Mapping[str, Any], cache: CaseCache | None = None) -> CaseInputs:
    """Apply a case's overrides to the base and validate each changed document again.

    Parameters
    ----------
    context : SweepContext
        The base models, the plan's folder and file (from :func:`build_context`).
    overrides : mapping of str to value
        The case's overrides: dotted path (``trainset.operation.max_acceleration``) -> value as written in the
        plan (a number or a quantity string such as ``"0.8 mph/s"``); the paths ``trainset`` and ``corridor``
        name a file (relative to the plan) or a study trainset.
    cache : CaseCache, optional
        Validated documents shared by the cases of one chunk; default a fresh one.

    Returns
    -------
    CaseInputs

    Raises
    ------
    InputError
        A value the schema refuses, a path that leads nowhere, or a file that cannot be loaded; the
        problem's field is the override's dotted path.
    """
    cache = cache or CaseCache()
    by_root: dict[str, dict[str, Any]] = {root: {} for root in _MODELS}
    for path, value in overrides.items():
        if path not in FILE_AXES:
            root, rest = path.split(".", 1)
            by_root[root][rest] = value
    built: dict[str, Any] = {}
    for root, model in _MODELS.items():
        choice = overrides.get(root) if root in FILE_AXES else None
        if choice is None and not by_root[root]:  # the base document as it is
            built[root] = getattr(context, root)
            continue
        key = json.dumps([choice, by_root[root]], sort_keys=True)
        cache_key = f"{root}:{key}"
        found = cache.model(cache_key)
        if found is None:
            base = _chosen(context, root, choice, cache)
            if by_root[root]:
                doc = _opened(base)
                for rest, value in by_root[root].items():
                    _set_path(doc, rest, value, f"{root}.{rest}", context.file)
                try:  # the base documents are dumps of validated models: only an override may be uncertain
                    base = parse(doc, model, file=context.file,
                                 nominal=any(isinstance(v, dict | list) for v in by_root[root].values()))
                except InputError as exc:
                    raise InputError([Problem(p.message, f"{root}.{p.field}" if p.field else root, p.file)
                                      for p in exc.problems]) from None
            found = cache.keep_model(cache_key, base)
        built[root] = found
    return CaseInputs(**built)


def _chosen(context: SweepContext, root: str, choice: Any, cache: CaseCache) -> BaseModel:
    """The base document of ``root``: the context's, or the file (or study trainset) a file axis names."""
    if choice is None:
        return getattr(context, root)
    if root == "trainset" and choice in context.study_trainsets:
        return context.study_trainsets[choice]
    if not isinstance(choice, str):
        raise InputError(f"expected a file name, got {choice!r}", field=root, file=context.file)
    key = f"file:{root}:{choice}"
    found = cache.model(key)
    if found is None:
        target = resolve_reference(context.folder, choice, f"{root}s")
        if not target.exists():
            known = f" or one of the study's trainsets {sorted(context.study_trainsets)}" \
                if root == "trainset" and context.study_trainsets else ""
            raise InputError(f"{choice!r} is not a file ({target}){known}", field=root, file=context.file)
        try:
            found = cache.keep_model(key, load_kept(target, _MODELS[root]))
        except InputError as exc:
            raise exc.in_file(str(target)) from None
    return found


def _set_path(doc: dict[str, Any], path: str, value: Any, field_name: str, file: str) -> None:
    """Set ``doc[a][b][0]...`` for the dotted ``path`` ``a.b.0``; missing mapping keys are created.

    Sub-models met on the way are opened into copies of their :func:`_shallow` documents (:func:`_opened`)
    and containers copied, so neither the base models nor the kept documents are ever changed.
    """
    parts = path.split(".")
    node: Any = doc
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        if isinstance(node, dict):
            key: Any = part
            if last:
                node[key] = value
                return
            node.setdefault(key, {})
        elif isinstance(node, list):
            if not part.lstrip("-").isdigit() or not -len(node) <= int(part) < len(node):
                raise InputError(f"{part!r} is not an entry of the list at {'.'.join(parts[:i]) or 'top'} "
                                 f"(it has {len(node)} entries, numbered from 0)", field=field_name, file=file)
            key = int(part)
            if last:
                node[key] = value
                return
        else:
            raise InputError(f"{'.'.join(parts[:i])} holds {node!r}, which has no field {part!r}", field=field_name,
                             file=file)
        child = node[key]
        if isinstance(child, BaseModel):
            child = _opened(child)
        elif isinstance(child, dict | list):
            child = dict(child) if isinstance(child, dict) else list(child)
        node[key] = child
        node = child


def pick(results: Mapping[str, Any], path: str) -> Any:
    """The value at a dotted ``path`` of a nested results mapping.

    Raises
    ------
    InputError
        The path is not in the results, or leads to a mapping or list rather than one value.
    """
    node: Any = results
    for i, part in enumerate(path.split(".")):
        if isinstance(node, Mapping) and part in node:
            node = node[part]
        elif isinstance(node, list | tuple) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            here = ".".join(path.split(".")[:i])
            keys = sorted(node) if isinstance(node, Mapping) else []
            raise InputError(f"output {path!r}: {here or 'the results'} has no {part!r}"
                             + (f" (it has {', '.join(map(str, keys))})" if keys else ""), field="outputs")
    if isinstance(node, Mapping) or isinstance(node, list | tuple):
        entries = list(node)[:12] if isinstance(node, Mapping) else range(min(len(node), 12))
        raise InputError(f"output {path!r} holds several values; name one of them: "
                         + ", ".join(f"{path}.{k}" for k in entries), field="outputs")
    if hasattr(node, "item") and callable(node.item):
        node = node.item()
    return node


def case_cost(context: SweepContext, inputs: CaseInputs, overrides: Mapping[str, Any], results: Mapping[str, Any],
              cache: CaseCache | None = None) -> dict[str, Any]:
    """The economics of one case: :func:`ipeep.economics.trainset_cost` of the case's trainset against the
    base trainset (the study's baseline), both run on the case's corridor with the case's options.

    The baseline trip is the case function run on the base trainset with the case's corridor and options
    (``overrides`` without the trainset ones): once per sweep for each where another pool worker has shared it
    by then (:meth:`CaseCache.baseline_trip`), else once per worker; the case's own trip comes from ``results``
    (and is the baseline's when the case runs the base trainset). Electric trains pay for the net
    energy drawn, fuel-burning trains for their fuel (:func:`ipeep.economics.trip_from_run`).

    Parameters
    ----------
    context : SweepContext
        The sweep context: the base trainset, the case function and the requested outputs.
    inputs : CaseInputs
        The case's validated inputs (from :func:`case_inputs`).
    overrides : mapping of str to value
        The case's overrides (dotted path -> value as written); those under ``trainset`` are dropped for the
        baseline run.
    results : mapping
        The case function's results for this case (``Run.to_dict()`` layout: ``summary.run_time_s`` [s],
        ``energy_kwh.net_input`` [kWh] or ``energy_kwh.fuel_gallons`` [US gal]).
    cache : CaseCache, optional
        Runs and documents shared by the cases of one chunk, so the baseline is run once per corridor and
        options; default a fresh one.

    Returns
    -------
    dict
        ``TrainsetCost.to_dict()``: ``patronage``, ``fleet``, ``first_year_usd``, ``life_cycle_cost``, ...;
        ``sensitivity`` is computed only when an output of the context lies under ``cost.sensitivity`` (None
        otherwise), as no other figure depends on it.

    Raises
    ------
    InputError
        Life-cycle cost outputs are asked for but a vehicle of the consist has no ``cost`` block, or the
        corridor has no service block (from :func:`~ipeep.economics.trainset_cost`).

    References
    ----------
    Report sec. 2.2 (figure 2-1: performance -> patronage -> fleet -> cost), sec. 2.4, sec. 2.8.
    """
    cache = cache or CaseCache()
    trip = trip_from_run(dict(results), inputs.trainset)
    kept = {p: v for p, v in overrides.items() if p.split(".", 1)[0] != "trainset"}
    key = run_key(context.case_function, kept)
    if inputs.trainset is context.trainset:
        baseline_trip = cache.keep_trip(key, trip)
    else:
        base_inputs = CaseInputs(context.trainset, inputs.corridor, inputs.economics, inputs.options)
        baseline_trip = cache.baseline_trip(key, lambda: trip_from_run(
            dict(cache.run(context.case_function, base_inputs, kept)), context.trainset))
    sensitivity = any(_under(p, f"{COST_ROOT}.sensitivity") for p in context.outputs)
    cost = trainset_cost(inputs.trainset, inputs.corridor, inputs.economics, trip, baseline_trip,
                         with_sensitivity=sensitivity)
    priced = [p for p in context.outputs if _under(p, f"{COST_ROOT}.life_cycle_cost")
              or _under(p, f"{COST_ROOT}.sensitivity")]
    if cost.lcc is None and priced:
        raise InputError(f"{priced[0]} needs the price of every vehicle of {inputs.trainset.name}; missing "
                         + ", ".join(cost.missing), field=f"trainset.{cost.missing[0]}")
    return cost.to_dict()


def _under(path: str, prefix: str) -> bool:
    """Whether the dotted ``path`` is ``prefix`` or lies below it."""
    return path == prefix or path.startswith(prefix + ".")


@dataclass
class _Started:
    """A case of a chunk whose run is done (or failed) and whose costs and outputs are still to come."""

    case: Case
    record: dict[str, Any]
    inputs: CaseInputs | None = None
    results: Mapping[str, Any] | None = None


def _failed(record: dict[str, Any], exc: Exception) -> None:
    """Record a case's error: the model's refusal (``input``) or anything else (``internal``)."""
    if isinstance(exc, InputError):
        record.update(outputs=None, error="; ".join(str(p) for p in exc.problems), error_kind="input")
    else:
        record.update(outputs=None, error=f"{type(exc).__name__}: {exc}", error_kind="internal")


def _start(context: SweepContext, case: Case, cache: CaseCache) -> _Started:
    """A case's validated inputs and the case function's results (its run), or the error they raised."""
    begin = time.perf_counter()
    started = _Started(case, {"id": case.id, "index": case.index, "overrides": case.overrides})
    try:
        started.inputs = case_inputs(context, case.overrides, cache)
        started.results = cache.run(context.case_function, started.inputs, case.overrides)
    except Exception as exc:  # a failing case is recorded and the sweep goes on
        _failed(started.record, exc)
    started.record["elapsed_s"] = time.perf_counter() - begin
    return started


def _finish(context: SweepContext, started: _Started, cache: CaseCache) -> dict[str, Any]:
    """The journal record of a started case: its costs (if asked for) and outputs, or its error."""
    record = started.record
    if "error" in record:  # its inputs or its run failed
        return record
    begin = time.perf_counter()
    try:
        results = started.results
        if any(p.split(".", 1)[0] == COST_ROOT for p in context.outputs):
            results = {**results, COST_ROOT: case_cost(context, started.inputs, started.case.overrides, results,
                                                        cache)}
        record["outputs"] = {path: pick(results, path) for path in context.outputs}
        record["error"] = None
    except Exception as exc:  # a failing case is recorded and the sweep goes on
        _failed(record, exc)
    record["elapsed_s"] += time.perf_counter() - begin
    return record


def run_case(context: SweepContext, case: Case, cache: CaseCache | None = None) -> dict[str, Any]:
    """One case's journal record: its id, index, overrides, either its outputs or its error, and the time it
    took (``elapsed_s`` [s])."""
    cache = cache or CaseCache()
    return _finish(context, _start(context, case, cache), cache)


_local = threading.local()
"""Per thread: ``shared``, the context whose chunks it runs (weakly held) and their :class:`CaseCache`."""


def chunk_cache(context: SweepContext) -> CaseCache:
    """The cache of this thread for the chunks of ``context``: made at its first chunk and kept for the next.

    A pool or Dask worker is handed the same context object for every chunk of a sweep
    (:func:`ipeep.sweep.executors.call_shipped`, a scattered context), and so are in-process chunks; a new context
    (another sweep) starts a new cache, and the cache is dropped with its context.
    """
    held = _local.__dict__
    kept = held.get("shared")
    if kept is None or kept[0]() is not context:
        kept = held["shared"] = (weakref.ref(context, lambda _: held.pop("shared", None)),
                                 CaseCache(scope=context.fingerprint()))
    return kept[1]


def run_chunk(context: SweepContext, cases: list[Case]) -> list[dict[str, Any]]:
    """The records of several cases, run one after the other in this process (the unit of parallel work).

    Every case's run comes before any case's costs: the worker that runs the baseline case shares the
    baseline's trip as soon as it has it, and the other workers, busy with their own cases' runs meanwhile,
    find it shared when their first costs need it (:meth:`CaseCache.baseline_trip`) rather than running the
    baseline again.
    """
    cache = chunk_cache(context)
    return [_finish(context, started, cache) for started in [_start(context, case, cache) for case in cases]]

