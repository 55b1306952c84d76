"""Which implementation of the integration kernels a run uses: the pure-Python one or the compiled one.

The kernels of :mod:`ipeep.tpc.kernels` run as they stand, or compiled by numba (``njit(cache=True)``: the
machine code is cached on disk beside the module, so only the first process ever pays the compilation). Both
execute the same source and agree bit for bit (``tests/tpc/test_jit.py``).

Importing numba and loading (or compiling) the kernels costs a few tenths of a second (seconds for the very
first compilation), more than a whole single run costs in pure Python (about 3 µs per node, 15 ms for
Washington - New York). So the policy is chosen by the environment variable ``IPEEP_JIT``:

``auto`` (default)
    Runs use the pure kernels until this process has integrated :data:`AUTO_THRESHOLD_NODES` nodes (a few
    dozen runs: a sweep, a time-allowance search, a notebook loop); then a background thread imports numba
    and loads the kernels, and runs switch to them as soon as they are ready. A single ``ipeep run`` never
    imports numba, so the compiler adds no latency to it. Sweep workers get the compiled kernels from the
    pool's fork server, which loads them once (:func:`preload`).
``eager``
    Load the compiled kernels at the first run and wait for them (benchmarks).
``off`` (or ``IPEEP_NO_JIT=1``)
    Never compile: the pure kernels only.

While numba compiles or loads the kernels, LLVM (llvmlite) switches the whole process to the C locale for
moments. ipeep names the encoding of every file it reads or writes, but another thread of the process that reads
or writes text in the locale's encoding at that moment (``open()`` without ``encoding=``, beside the ``auto``
policy's background thread) gets ASCII instead of UTF-8. A program that does so can load the kernels first
(``eager``, or :func:`compile_now`) or keep the pure ones (``off``).

Where numba is missing or fails to compile, the pure kernels are used throughout (the failure is kept in
:func:`status`).
"""

from __future__ import annotations

import os
import threading
from types import SimpleNamespace
from typing import Any

from ipeep.tpc import kernels as _pure

AUTO_THRESHOLD_NODES = 150_000
"""Nodes integrated in pure Python (about 0.4 s of work) after which ``auto`` loads the compiled kernels."""

HELPERS = ("table_at", "flush")

KERNELS = ("envelope_kernel", "forward_kernel", "steps_kernel", "flows_kernel", "power_kernel", "trajectory_kernel",
           "merge_kernel")

PURE = SimpleNamespace(**{name: getattr(_pure, name) for name in KERNELS}, compiled=False)

_lock = threading.Lock()
_state: dict[str, Any] = {"compiled": None, "thread": None, "error": None, "nodes": 0}


def mode() -> str:
    """The policy from the environment: ``"auto"``, ``"eager"`` or ``"off"``.

    Returns
    -------
    str
        ``IPEEP_JIT`` (``auto``, ``eager``, ``off``/``0``), ``off`` when ``IPEEP_NO_JIT`` is set to a true value.
    """
    if os.environ.get("IPEEP_NO_JIT", "").strip().lower() not in ("", "0", "false", "no"):
        return "off"
    value = os.environ.get("IPEEP_JIT", "auto").strip().lower()
    if value in ("0", "off", "false", "no", "pure"):
        return "off"
    return "eager" if value in ("eager", "1", "on", "true", "yes") else "auto"


def _compile() -> None:
    """Import numba and compile (or load from its cache) every kernel; record a failure instead of raising."""
    try:
        import numba
        from numba.extending import register_jitable

        for helper in HELPERS:  # callable from the compiled kernels, unchanged for Python callers
            register_jitable(getattr(_pure, helper))
        compiled = {name: numba.njit(cache=True, nogil=True)(getattr(_pure, name)) for name in KERNELS}
        _warm(compiled)
        _state["compiled"] = SimpleNamespace(**compiled, compiled=True)
    except Exception as exc:  # numba missing, too old for this Python, or a compiler error: stay pure
        _state["error"] = f"{type(exc).__name__}: {exc}"


def inputs(k: SimpleNamespace, *arrays: Any) -> list:
    """Arrays for the kernels ``k``: float arrays as they are when compiled, lists (fast scalar access) when pure.

    Parameters
    ----------
    k : types.SimpleNamespace
        The kernels of :func:`kernels`.
    *arrays : array_like
        Inputs of the kernel, converted to contiguous float64 arrays.

    Returns
    -------
    list
        One array (compiled) or list (pure) per input.
    """
    import numpy as np

    if k.compiled:
        return [np.ascontiguousarray(x, dtype=np.float64) for x in arrays]
    return [np.asarray(x, dtype=np.float64).tolist() for x in arrays]


def outputs(k: SimpleNamespace, size: int, count: int, integer: bool = False) -> list:
    """``count`` output buffers of ``size`` entries for the kernels ``k`` (float64 or int64 arrays, or lists).

    Parameters
    ----------
    k : types.SimpleNamespace
        The kernels of :func:`kernels`.
    size, count : int
        Length and number of the buffers.
    integer : bool
        Integer (int64) buffers instead of float64 ones.

    Returns
    -------
    list
        Zero-filled numpy arrays (compiled) or lists (pure).
    """
    import numpy as np

    if k.compiled:
        return list(np.zeros((count, size), dtype=np.int64 if integer else np.float64))  # one allocation
    return [[0 if integer else 0.0] * size for _ in range(count)]


def _warm(compiled: dict[str, Any]) -> None:
    """Call each kernel once on a two-node case so that its machine code is built (or loaded) now."""
    import numpy as np

    s = np.array([0.0, 10.0])
    table = np.array([1e5, 1e5, 1e5])
    env = np.zeros(2)
    idx = np.zeros(2, dtype=np.int64)
    compiled["envelope_kernel"](s, np.array([10.0, 0.0]), np.zeros(2), table, 20.0, 1, 100.0, 1.0, 1.0, 1e-5,
                                1.0, 1e5, 0.0, env, idx, np.zeros(2), np.zeros(2))
    compiled["forward_kernel"](s, np.array([0.0, 1.0]), np.zeros(2), table, 20.0, 1, 100.0, 1.0, 1.0, 1e-5, 1.0,
                               np.zeros(3), np.zeros(3), np.zeros(3, dtype=np.int64))
    v = np.array([0.0, 10.0])
    one = np.ones(1)
    compiled["steps_kernel"](s, v, np.zeros(2), np.zeros(2), table, table, table, 20.0, 1, 100.0, 1.0, 1.0, 1e5,
                             False, 0.01, *[np.zeros(1) for _ in range(8)], np.zeros(5), np.zeros(5),
                             np.zeros(2, dtype=np.int64))
    compiled["flows_kernel"](one, np.zeros(1), np.zeros(1), one, one, one, one, one, 0.0, True, False, False,
                             1.0, 1.0, 1.0, 1.0, 0.0, np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1),
                             np.zeros(14), np.zeros(14))
    compiled["power_kernel"](one, one, one, one, 0.0, 0.0, np.zeros(3), np.zeros(3))
    compiled["trajectory_kernel"](s, v, one, one, one, one, np.array([0.0, 0.0]), 0.0,
                                  *[np.zeros(2) for _ in range(7)])
    compiled["merge_kernel"](s, s, s, np.ones(1, dtype=np.int64), one, one, one, np.zeros(3), np.zeros(3), np.zeros(3),
                             np.zeros(3, dtype=np.int64))


def compile_now() -> bool:
    """Load the compiled kernels in this process and wait for them (the ``eager`` policy).

    Returns
    -------
    bool
        Whether compiled kernels are available (False without numba or under ``off``).
    """
    if mode() == "off":
        return False
    with _lock:
        thread = _state["thread"]
    if thread is not None:
        thread.join()
    elif _state["compiled"] is None and _state["error"] is None:
        with _lock:
            if _state["compiled"] is None and _state["error"] is None:
                _compile()
    return _state["compiled"] is not None


def kernels(nodes: int) -> SimpleNamespace:
    """The kernels for a run of ``nodes`` nodes, applying the policy of :func:`mode`.

    Parameters
    ----------
    nodes : int
        Nodes the run integrates (counted towards the ``auto`` threshold).

    Returns
    -------
    types.SimpleNamespace
        The kernels named in :data:`KERNELS` and ``compiled`` (bool).
    """
    policy = mode()
    compiled = _state["compiled"]
    if policy == "off":
        return PURE
    if compiled is not None:
        return compiled
    if _state["error"] is not None:
        return PURE
    if policy == "eager":
        compile_now()
        return _state["compiled"] or PURE
    with _lock:
        _state["nodes"] += nodes
        if _state["thread"] is None and _state["nodes"] >= AUTO_THRESHOLD_NODES:
            thread = threading.Thread(target=_compile, name="ipeep-jit", daemon=True)
            _state["thread"] = thread
            thread.start()
    return PURE


def preload() -> None:
    """Load the compiled kernels now unless the policy is ``off`` (sweep pools' fork server imports this)."""
    if mode() != "off":
        compile_now()


def status() -> dict[str, Any]:
    """What this process uses: ``{"mode", "compiled", "error", "pure_nodes"}`` (for benchmarks and reports).

    Returns
    -------
    dict
        The policy, whether compiled kernels are loaded, why not (if they failed) and the nodes run pure.
    """
    return {"mode": mode(), "compiled": _state["compiled"] is not None, "error": _state["error"],
            "pure_nodes": _state["nodes"]}
