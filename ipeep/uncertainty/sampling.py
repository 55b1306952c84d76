"""The uncertain inputs of a whole study, and the Latin-hypercube design of N coherent input sets.

Each uncertain input is one column of the design. A study or corridor input is one column for every train
(the same energy price for the baseline and the candidates in a draw: paired comparisons); a trainset's own
inputs are its own columns. ``paired=False`` gives each train its own column of the shared inputs too (for
showing what pairing buys).
"""

from __future__ import annotations

import copy
import hashlib
import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from ipeep.io.study import LoadedStudy
from ipeep.model.uncertain import CORRIDOR_DEFAULTS, STUDY_DEFAULTS, UncertainInput, uncertain_inputs


@dataclass(frozen=True)
class StudyInputs:
    """Every uncertain input of a study, the estimates held at their value, and the nominal documents.

    Attributes
    ----------
    inputs : tuple of UncertainInput
        Study inputs first, then the corridor's, then each trainset's (baseline first).
    held : tuple of dict
        Inputs marked as estimates whose kind has no default range (held at their value).
    documents : dict
        Document name -> the nominal document as read (uncertain quantities replaced by their value).
    """

    inputs: tuple[UncertainInput, ...]
    held: tuple[dict, ...]
    documents: dict[str, dict] = field(repr=False)

    @property
    def varying(self) -> tuple[UncertainInput, ...]:
        """The inputs with a range wider than zero."""
        return tuple(i for i in self.inputs if not i.distribution.degenerate)

    def fingerprint(self) -> str:
        """Hash of the documents and the distributions (a journal of other inputs is not mixed in)."""
        payload = {"documents": self.documents,
                   "inputs": [[i.document, list(i.path), i.kind, repr(i.nominal), i.distribution.name,
                               [repr(p) for p in i.distribution.params], [list(a) for a in i.aliases]]
                              for i in self.inputs]}
        return hashlib.sha256(json.dumps(payload, sort_keys=True, default=str).encode()).hexdigest()


def study_inputs(loaded: LoadedStudy) -> StudyInputs:
    """Collect the uncertain inputs of a loaded study from its files (stated uncertainties, estimate marks and
    the study-level defaults).

    Parameters
    ----------
    loaded : LoadedStudy
        The study as :func:`ipeep.io.study.load_study` loaded it.

    Raises
    ------
    InputError
        A malformed uncertainty entry in any of the files.
    """
    from ipeep.io.loader import load_document
    from ipeep.model.uncertain import nominal_document

    files = [("study", loaded.path, loaded.study, STUDY_DEFAULTS),
             ("corridor", loaded.files["corridor"], loaded.corridor, CORRIDOR_DEFAULTS),
             (loaded.baseline.name, loaded.files["baseline"], loaded.baseline, None)]
    files += [(t.name, loaded.files[f"candidates.{i}"], t, None) for i, t in enumerate(loaded.candidates)]
    inputs: list[UncertainInput] = []
    held: list[dict] = []
    documents: dict[str, dict] = {}
    for name, path, obj, defaults in files:
        path = Path(path)
        raw = load_document(path)
        text = path.read_text(encoding="utf-8") if path.suffix.lower() in (".yaml", ".yml") else None
        found, kept = uncertain_inputs(name, raw, obj, text, defaults=defaults, file=str(path))
        documents[name] = nominal_document(raw)
        inputs += merge_aliases(found, documents[name])
        held += kept
    return StudyInputs(tuple(inputs), tuple(held), documents)


def merge_aliases(found: list[UncertainInput], document: dict) -> list[UncertainInput]:
    """One input for each entry of a document: inputs whose paths reach the same field of one shared block
    (a YAML anchor and its aliases read as one object) become the first of them, with the others as its
    aliases. Writing the drawn value at any of the paths sets it at all of them, so separate draws of the
    aliases would leave all but the last without effect.

    Parameters
    ----------
    found : list of UncertainInput
        The inputs of one document, in file order.
    document : dict
        The nominal document (:func:`ipeep.model.uncertain.nominal_document`), aliases shared as read.
    """
    def owner(path: tuple) -> tuple:
        target: Any = document
        for part in path[:-1]:
            try:
                target = target[part]
            except (KeyError, IndexError, TypeError):
                return ("path", path)  # a default on a block the file leaves out: its own entry
        return ("block", id(target), path[-1])

    groups: dict[tuple, list[UncertainInput]] = {}
    for item in found:
        groups.setdefault(owner(item.path), []).append(item)
    return [replace(first, aliases=tuple(i.path for i in rest)) if rest else first
            for first, *rest in groups.values()]


@dataclass(frozen=True)
class Column:
    """One column of the design: an input, and the trains it serves (all of them for a paired shared input)."""

    input: UncertainInput
    trains: tuple[str, ...]

    @property
    def label(self) -> str:
        unpaired = self.input.shared and len(self.trains) == 1
        return self.input.label + (f" (for {self.trains[0]})" if unpaired else "")


@dataclass(frozen=True)
class Design:
    """N coherent input sets: the unit-hypercube sample and the input values [SI] it maps to.

    Attributes
    ----------
    columns : tuple of Column
    unit : ndarray, shape (n, d)
        The Latin-hypercube sample in (0, 1).
    values : ndarray, shape (n, d)
        Each column's values [SI] (the inverse CDF of its distribution at ``unit``).
    seed : int
    paired : bool
    """

    columns: tuple[Column, ...]
    unit: np.ndarray
    values: np.ndarray
    seed: int
    paired: bool

    @property
    def n(self) -> int:
        return int(self.values.shape[0])

    def draw(self, index: int) -> tuple[float, ...]:
        """The input values of draw ``index`` [SI], one per column."""
        return tuple(float(v) for v in self.values[index])


def make_design(inputs: StudyInputs, trains: list[str], n: int, *, seed: int = 0, paired: bool = True) -> Design:
    """Latin-hypercube sample of ``n`` input sets over the varying inputs (``scipy.stats.qmc``).

    Parameters
    ----------
    inputs : StudyInputs
        The study's uncertain inputs.
    trains : list of str
        The trains reviewed, baseline first.
    n : int
        Number of draws, at least 1.
    seed : int
        Seed of the sampler: the same seed gives the same draws.
    paired : bool
        One column of each shared (study, corridor) input for every train; False gives each train its own.

    References
    ----------
    McKay, Beckman & Conover (1979), "A comparison of three methods for selecting values of input variables
    in the analysis of output from a computer code", Technometrics 21(2).
    """
    from scipy.stats import qmc

    from ipeep.errors import InputError

    if n < 1:
        raise InputError(f"the number of draws must be at least 1, got {n}", field="uncertainty")
    columns: list[Column] = []
    for item in inputs.varying:
        if item.shared:
            if paired:
                columns.append(Column(item, tuple(trains)))
            else:
                columns += [Column(item, (t,)) for t in trains]
        elif item.document in trains:
            columns.append(Column(item, (item.document,)))
    d = len(columns)
    if d == 0:
        unit = np.full((n, 0), 0.5)
    else:
        unit = qmc.LatinHypercube(d=d, seed=np.random.default_rng(seed)).random(n)
    values = np.empty_like(unit)
    for j, column in enumerate(columns):
        values[:, j] = column.input.distribution.ppf(unit[:, j])
    return Design(tuple(columns), unit, values, seed, paired)


def drawn_documents(inputs: StudyInputs, design: Design, values: tuple[float, ...], train: str) \
        -> dict[str, dict[str, Any]]:
    """The documents one train sees in one draw: copies of the nominal ones with the drawn values written in.

    Only documents with a drawn value are returned (the others are the nominal objects). Only the blocks on the
    way to a drawn value are copied (the rest is shared with the nominal document, which is never written);
    a value in a block shared through YAML aliases is written at each of its paths (the input's aliases).

    Parameters
    ----------
    inputs : StudyInputs
    design : Design
    values : tuple of float
        One row of the design [SI].
    train : str
        The train the draw is for (the columns serving it apply).
    """
    from ipeep.units import format_si

    changed: dict[str, dict[str, Any]] = {}
    copies: set[int] = set()  # ids of this draw's own blocks (alive in ``changed``), safe to write into
    for column, value in zip(design.columns, values, strict=True):
        if train not in column.trains:
            continue
        item = column.input
        if value == item.nominal:
            continue
        doc = changed.get(item.document)
        if doc is None:
            doc = changed[item.document] = dict(inputs.documents[item.document])
            copies.add(id(doc))
        plain = item.kind in ("ratio", "efficiency", "number")
        text = value if plain else format_si(value, item.kind)
        for path in (item.path, *item.aliases):
            target = doc
            for part in path[:-1]:  # a default on a field the file leaves out creates its block
                block = target.get(part) if isinstance(part, str) else target[part]
                if block is None or id(block) not in copies:
                    block = {} if block is None else copy.copy(block)
                    target[part] = block
                    copies.add(id(block))
                target = block
            target[path[-1]] = text
    return changed
