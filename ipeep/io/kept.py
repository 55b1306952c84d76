"""Validated input files kept by their content, so a process that reads the same unchanged file again (sweeps
run one after the other from the Python API or a notebook, a pool worker's next sweep) does not parse and
validate it again.

Every call reads the file again (bounded, as :func:`ipeep.io.loader.load` does) and compares a hash of its bytes
with the one it was validated from: a changed file is read afresh whatever its modification time says, and an
unchanged file gives back the very object validated before. The schemas are frozen, so sharing it is safe, and
the models' identity-keyed caches downstream (a corridor's route, its curve speeds) are kept with it. At most
:data:`FILES_KEPT` files of at most :data:`KEPT_BYTES` bytes together are kept, the least recently used going
first; a larger file is never kept, and a file that fails to load is never kept (its problems are reported
every time).
"""

from __future__ import annotations

import hashlib
import os
import threading
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from ipeep.io.loader import bundled_folder, find_input, load_from_bytes, read_input_bytes

FILES_KEPT = 32
"""Validated files kept (the most recently used)."""
KEPT_BYTES = 16_000_000
"""Most bytes of file content the kept files may add up to; a file larger than this is not kept."""

_kept: OrderedDict[tuple[str, type[BaseModel] | None, Any], tuple[bytes, int, BaseModel]] = OrderedDict()
_lock = threading.Lock()


def load_kept(path: str | Path, model: type[BaseModel] | None = None) -> BaseModel:
    """:func:`ipeep.io.loader.load`, the validated object kept while the file's bytes stay the same.

    Parameters
    ----------
    path : str or Path
        A YAML, JSON or TOML file, or the name of a bundled file (:func:`ipeep.io.loader.find_input`).
    model : pydantic model class, optional
        The expected schema; default chosen by the file's ``kind``.

    Returns
    -------
    pydantic model
        The object :func:`~ipeep.io.loader.load` gives; the same object as the last call for the same file and
        schema when the file's bytes (SHA-256) have not changed since.

    Raises
    ------
    InputError
        As :func:`~ipeep.io.loader.load`, each problem naming the file.
    """
    return read_kept(find_input(path, bundled_folder(model)), model, load_from_bytes)


Build = Callable[[bytes, Path, "type[BaseModel] | None"], BaseModel]
"""How a file's bytes become a validated object: ``build(content, path, model)``."""


def read_kept(path: Path, model: type[BaseModel] | None, build: Build) -> BaseModel:
    """``build(content, path, model)`` of the bytes of the file ``path``, kept while they stay the same.

    Parameters
    ----------
    path : Path
        The file, read every time (bounded: :func:`ipeep.io.loader.read_input_bytes`).
    model : pydantic model class or None
        The schema, passed to ``build``.
    build : callable
        Validates the bytes (e.g. :func:`ipeep.io.loader.load_from_bytes`); part of the key, with the file's
        absolute path and the schema.

    Raises
    ------
    InputError
        The file cannot be read, or ``build`` refuses it.
    """
    content = read_input_bytes(path)
    digest = hashlib.sha256(content).digest()
    key = (os.path.abspath(path), model, build)  # only finds the entry: the hash decides whether it still holds
    with _lock:
        held = _kept.get(key)
        if held is not None and held[0] == digest:
            _kept.move_to_end(key)
            return held[2]
    obj = build(content, path, model)
    if len(content) <= KEPT_BYTES:
        with _lock:
            _kept[key] = (digest, len(content), obj)
            _kept.move_to_end(key)
            while len(_kept) > FILES_KEPT or sum(size for _, size, _ in _kept.values()) > KEPT_BYTES:
                _kept.popitem(last=False)
    return obj


def kept_files() -> int:
    """How many validated files are kept now."""
    with _lock:
        return len(_kept)


def clear_kept() -> None:
    """Forget every kept file (the next load of each reads and validates it afresh)."""
    with _lock:
        _kept.clear()
