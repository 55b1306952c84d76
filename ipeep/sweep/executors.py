"""One executor interface for sweeps: in-process, a local process pool (the default), or Dask distributed.

An executor takes a function of ``(context, chunk)`` (a chunk is a list of cases) and yields each chunk's
records as soon as that chunk completes, in whatever order chunks finish. The context (base models and case
function) is pickled once per sweep for the pool (:class:`Shipped`: it goes to each worker with its first chunk,
which unpickles it once and keeps it for the chunks that follow) and scattered once to a Dask cluster. At most
a few chunks per worker are in flight, so an interrupted sweep loses little and memory stays bounded. Workers
pay the first-use costs (imports, the unit registry, the compiled kernels) before their first case
(:mod:`ipeep.sweep.preload`). Dask is imported only when a Dask executor is made.

The workers of a local pool can also hand each other small results of a sweep through the parent
(:mod:`ipeep.sweep.sharing`), e.g. the baseline's trip that every case's cost compares with, so that a worker
need not compute again what another has just computed.
"""

from __future__ import annotations

import importlib.util
import itertools
import math
import multiprocessing
import os
import pickle
import secrets
import select
import signal
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from ipeep.errors import InputError
from ipeep.sweep import sharing
from ipeep.sweep.sharing import MAX_SHARED

T = TypeVar("T")
ChunkFunction = Callable[[Any, list[Any]], list[dict[str, Any]]]

IN_FLIGHT_PER_WORKER = 2
CHUNKS_PER_WORKER = 8
"""Chunks a plan is cut into per worker (fewer when that would make chunks longer than :data:`MAX_CHUNK`, or
shorter than :data:`MIN_CHUNK`): enough that the last chunks leave little tail."""
MAX_CHUNK = 64
MIN_CHUNK = 2
"""Cases per chunk at least, once a plan has that many for every worker twice over: each chunk costs the parent
its pipe messages (about 40 us of CPU, :class:`PoolExecutor`) and a journal append with its fsync (about 0.1 ms);
a smaller plan runs in chunks of one case, spread over every worker. (Chunks of one and of two cases measured
within noise of each other on the bundled NEC plan.)"""
MAX_FORWARD_BYTES = 1024
"""Largest shared value (with its key) the parent forwards to the other workers [bytes]. A forward is only sent
where it cannot block: to a worker whose pipe the system reports writable (at least a quarter of its buffer of
about 200 KB free on Linux), so the parent never waits on a worker busy with a long chunk (:meth:`PoolExecutor.
_forward`); a worker that gets no forward computes the value itself."""
CLOSE_POLL_S = 0.05
"""How often [s] :meth:`PoolExecutor.close` looks again for room in a busy worker's pipe to send it the stop."""
CLOSE_TIMEOUT_S = 60.0
"""How long :meth:`PoolExecutor.close` lets its workers finish the chunks they hold before it terminates them [s]."""
MAX_WORKERS_PER_CPU = 4
"""Most processes a local pool may start per CPU of the machine (:func:`max_workers`): more only share the same
cores, each holding its own copy of the models, and a mistyped count (``--workers 100000``) would fork until the
machine stalls."""
SCHEDULER_TIMEOUT_S = 20.0
"""How long a Dask executor waits for its scheduler to answer before the address is refused [s]."""
PRELOAD = ("ipeep.sweep.preload",)
"""Modules the pool's fork server imports before it forks a worker (:mod:`ipeep.sweep.preload`)."""


def max_workers() -> int:
    """The most processes a local pool may start: :data:`MAX_WORKERS_PER_CPU` per CPU of this machine."""
    return MAX_WORKERS_PER_CPU * (os.cpu_count() or 1)


def check_workers(workers: Any, name: str = "workers", option: str = "--workers") -> int:
    """A pool's number of processes checked: a whole number from 1 to :func:`max_workers` (``name`` the
    parameter, ``option`` the CLI's option, for the message)."""
    from ipeep import arguments

    n = arguments.integer(workers, name, low=1)
    limit = max_workers()
    if n > limit:
        raise InputError(f"{n} worker processes ({option}) are more than this machine runs usefully: at most "
                         f"{limit}, {MAX_WORKERS_PER_CPU} per CPU of its {os.cpu_count() or 1}", field=name)
    return n


def check_scheduler(address: Any, name: str = "scheduler") -> str:
    """A Dask scheduler's address checked without connecting: a string ``scheme://host:port`` (or
    ``host:port``) of a scheme Dask knows (tcp, tls, ws, wss, inproc, ucx).

    Raises
    ------
    InputError
        Not a string, an unknown scheme, or no host; ``field`` is ``name``.
    """
    from ipeep import arguments

    arguments.instance(address, name, str, "a Dask scheduler address such as tcp://host:8786")
    try:
        from distributed.comm.addressing import parse_address
        from distributed.comm.registry import get_backend
    except ImportError:
        raise InputError("running on Dask needs dask.distributed: pip install 'ipeep[dask]'", field=name) from None
    try:
        scheme, location = parse_address(address)
        get_backend(scheme)
    except (ValueError, TypeError, ImportError) as exc:
        raise InputError(f"{address!r} is not a Dask scheduler address (--scheduler tcp://host:8786): {exc}",
                         field=name) from None
    if not location.strip(":/"):
        raise InputError(f"{address!r} names no host (--scheduler tcp://host:8786)", field=name)
    return address


def chunked(items: Sequence[T], size: int) -> list[list[T]]:
    """Consecutive chunks of ``size`` items (the last may be shorter)."""
    if size < 1:
        raise InputError(f"chunk size must be at least 1, got {size}", field="chunk_size")
    return [list(items[i:i + size]) for i in range(0, len(items), size)]


def default_chunk_size(cases: int, workers: int) -> int:
    """About :data:`CHUNKS_PER_WORKER` chunks per worker, at most :data:`MAX_CHUNK` cases each, and at least
    :data:`MIN_CHUNK` when every worker still gets two chunks of that size (small per-chunk overhead: the
    context goes to each worker once per sweep; fair balance)."""
    workers = max(1, workers)
    size = max(1, min(MAX_CHUNK, math.ceil(cases / (CHUNKS_PER_WORKER * workers))))
    return max(size, MIN_CHUNK) if cases >= 2 * MIN_CHUNK * workers else size


@dataclass(frozen=True)
class Shipped:
    """A sweep context pickled once by the parent, with a token new to each sweep.

    A pool worker's first chunk of a sweep carries these bytes, its later chunks the token alone (an empty
    payload); the worker unpickles them only when the token is new to it (:func:`call_shipped`), so the
    validated models are rebuilt once per worker and sweep rather than once per chunk, and the same context
    object reaches every chunk the worker runs (and with it the worker's case cache,
    :func:`ipeep.sweep.cases.chunk_cache`). The token is random, not a hash of the bytes: a sweep run again on
    the same pool starts from a fresh context and computes every case again.
    """

    token: str
    payload: bytes

    @classmethod
    def of(cls, context: Any) -> Shipped:
        return cls(secrets.token_hex(16), pickle.dumps(context, protocol=pickle.HIGHEST_PROTOCOL))


_received: dict[str, Any] = {}
"""The context this worker process unpickled last, by token (one at a time: a pool runs one sweep at a time)."""


def call_shipped(fn: ChunkFunction, shipped: Shipped, chunk: list[Any]) -> list[dict[str, Any]]:
    """``fn(context, chunk)`` in a worker, the context unpickled from ``shipped`` only if its token is new here."""
    if shipped.token not in _received:
        context = pickle.loads(shipped.payload)
        _received.clear()
        _received[shipped.token] = context
    sharing.enter(shipped.token)
    return fn(_received[shipped.token], chunk)


def call_warmed(fn: ChunkFunction, context: Any, chunk: list[Any]) -> list[dict[str, Any]]:
    """``fn(context, chunk)`` on a Dask worker, after the worker's first-use costs are paid (importing
    :mod:`ipeep.sweep.preload` pays them at the worker's first chunk; later imports are free)."""
    import ipeep.sweep.preload  # noqa: F401

    return fn(context, chunk)


class Executor:
    """Base of the executors: a context manager whose :meth:`map_unordered` yields chunk results."""

    workers: int = 1
    description: str = ""

    def map_unordered(self, fn: ChunkFunction, context: Any, chunks: Iterable[list[Any]]) -> Iterator[list[dict]]:
        raise NotImplementedError

    def close(self) -> None:
        """Release workers (nothing to release by default)."""

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class InProcessExecutor(Executor):
    """Runs every chunk in the calling process, in order (tiny plans, debugging)."""

    description = "in-process"

    def map_unordered(self, fn: ChunkFunction, context: Any, chunks: Iterable[list[Any]]) -> Iterator[list[dict]]:
        for chunk in chunks:
            yield fn(context, chunk)


class PoolError(RuntimeError):
    """A pool worker process stopped before it answered (killed, out of memory, a crash in compiled code)."""


def _serve(conn: Any) -> None:
    """A pool worker's loop: run each ``(seq, fn, shipped, chunk)`` sent on ``conn`` and send back ``(seq, ok,
    result or exception)``, until ``None`` or the parent's end of the pipe closes. Interrupts from the terminal
    are left to the parent (it stops the pool)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    inbox = sharing.serve(conn)
    while True:
        try:
            message = inbox.next()
        except (EOFError, OSError):
            return
        if message is None:
            return
        seq, fn, shipped, chunk = message
        try:
            answer = (seq, True, call_shipped(fn, shipped, chunk))
        except BaseException as exc:  # noqa: BLE001 - the parent raises it
            answer = (seq, False, exc)
        try:
            conn.send(answer)
        except OSError:  # the parent is gone
            return
        except Exception as exc:  # an unpicklable result or exception: say what it was
            try:
                conn.send((seq, False, PoolError(f"a chunk's result could not be sent back: "
                                                 f"{type(exc).__name__}: {exc}")))
            except OSError:
                return


@dataclass
class _Worker:
    """One worker process of a :class:`PoolExecutor`, its end of the pipe and what the parent knows of it."""

    process: Any
    conn: Any
    in_flight: set[int]
    token: str = ""
    """The token of the last sweep context sent to it (later chunks of that sweep go without the payload)."""


class PoolExecutor(Executor):
    """A local pool of worker processes, each fed through its own pipe.

    Workers start (at the first sweep) from a fork server that has already imported ipeep, so starting them is
    cheap and no thread of the parent (e.g. a progress bar) is forked. The parent sends each chunk straight to a
    worker with room (at most :data:`IN_FLIGHT_PER_WORKER` chunks in flight each) and waits on the workers'
    pipes for the results: it runs no thread of its own, and a chunk's round trip costs it about 40 us of CPU on
    this machine (about 260 us through ``concurrent.futures``' queues and threads). Each worker gets the sweep's
    context bytes with its first chunk of the sweep only (:class:`Shipped`).

    A worker may also send a value it shares with the others (:func:`~ipeep.sweep.sharing.share`, ``("share",
    token, key, value)``): the parent forwards the first value of each key, up to :data:`MAX_SHARED` keys per
    sweep, to every other worker at once (``("shared", token, key, value)``) where that cannot block
    (:meth:`_forward`), and :func:`~ipeep.sweep.sharing.shared` finds it there without a round trip. A value of
    an earlier sweep is not forwarded.

    A worker that stops before it answers breaks the pool: the sweep raises :class:`PoolError` (the cases
    journaled so far are kept) and so does every later sweep on this pool.
    """

    def __init__(self, workers: int | None = None):
        workers = check_workers(workers) if workers is not None else (os.cpu_count() or 1)
        self.workers = workers
        self.description = f"process pool of {workers}"
        methods = multiprocessing.get_all_start_methods()
        self._ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        if "forkserver" in methods:
            self._ctx.set_forkserver_preload([m for m in PRELOAD if importlib.util.find_spec(m) is not None])
            # start the fork server now: it imports ipeep and loads the compiled kernels while the caller
            # goes on (e.g. loads the plan), instead of when the first chunk is sent
            from multiprocessing import forkserver

            forkserver.ensure_running()
        self._pool: list[_Worker] = []
        self._broken: str | None = None
        self._seq = itertools.count()
        self._sweep = ""
        self._shared: set[str] = set()

    def _start(self) -> list[_Worker]:
        if self._broken is not None:
            raise PoolError(self._broken)
        while len(self._pool) < self.workers:
            parent, child = self._ctx.Pipe()
            process = self._ctx.Process(target=_serve, args=(child,), daemon=True, name="ipeep-sweep-worker")
            process.start()
            child.close()
            self._pool.append(_Worker(process, parent, set()))
        return self._pool

    def _lost(self, worker: _Worker) -> PoolError:
        """Mark the pool broken by the loss of ``worker``."""
        worker.process.join(1.0)
        self._broken = (f"sweep worker {worker.process.pid} stopped unexpectedly (exit code "
                        f"{worker.process.exitcode}); the cases journaled so far are kept, run the sweep again to "
                        "finish it")
        return PoolError(self._broken)

    def _send(self, worker: _Worker, message: tuple[Any, ...]) -> None:
        try:
            worker.conn.send(message)
        except OSError:
            raise self._lost(worker) from None

    def _receive(self, worker: _Worker) -> tuple[int, bool, Any] | None:
        """The next answer of ``worker``, or None for a value it shares (forwarded here to the other workers);
        a worker gone quiet breaks the pool."""
        try:
            message = worker.conn.recv()
        except (EOFError, OSError):
            raise self._lost(worker) from None
        if message[0] == "share":
            _, sweep, key, value = message
            if sweep == self._sweep and key not in self._shared and len(self._shared) < MAX_SHARED:
                self._shared.add(key)
                data = pickle.dumps(("shared", sweep, key, value), protocol=pickle.HIGHEST_PROTOCOL)
                if len(data) <= MAX_FORWARD_BYTES:
                    for other in self._pool:
                        if other is not worker:
                            self._forward(other, data)
            return None
        seq, ok, value = message
        worker.in_flight.discard(seq)
        return seq, ok, value

    @staticmethod
    def _writable(worker: _Worker) -> bool | None:
        """Whether a small message to ``worker`` goes into its pipe without waiting (the system reports the pipe
        writable); None where that cannot be told (Windows pipes, which ``select`` does not take, or a pipe
        already closed)."""
        try:
            return bool(select.select([], [worker.conn.fileno()], [], 0)[1])
        except (OSError, ValueError):
            return None

    def _forward(self, worker: _Worker, data: bytes) -> None:
        """Send ``data`` (a pickled shared value) to ``worker`` if that cannot block; a worker that is busy with
        a full pipe, or gone, is skipped (it computes the value itself; a gone worker is found when it owes an
        answer)."""
        if self._writable(worker) is True:
            try:
                worker.conn.send_bytes(data)
            except OSError:
                pass

    def map_unordered(self, fn: ChunkFunction, context: Any, chunks: Iterable[list[Any]]) -> Iterator[list[dict]]:
        from multiprocessing.connection import wait

        todo = iter(chunks)
        first = next(todo, None)
        if first is None:  # nothing to run: no worker is started for it
            return
        todo = itertools.chain([first], todo)
        pool = self._start()
        shipped = Shipped.of(context)
        light = Shipped(shipped.token, b"")
        self._sweep, self._shared = shipped.token, set()
        mine: set[int] = set()  # this sweep's chunks in flight (a worker may still owe one of an abandoned sweep)
        left = True  # chunks not yet sent

        def fill(worker: _Worker) -> None:
            """Send ``worker`` chunks up to its limit (the context's bytes with its first of this sweep)."""
            nonlocal left
            while left and len(worker.in_flight) < IN_FLIGHT_PER_WORKER:
                chunk = next(todo, None)
                if chunk is None:
                    left = False
                    return
                seq = next(self._seq)
                self._send(worker, (seq, fn, light if worker.token == shipped.token else shipped, chunk))
                worker.token = shipped.token
                worker.in_flight.add(seq)
                mine.add(seq)

        for worker in pool:
            fill(worker)
        while mine or (left and any(w.in_flight for w in pool)):  # (workers that still owe an old sweep's)
            busy = {w.conn: w for w in pool if w.in_flight}
            for conn in wait(list(busy)):
                worker = busy[conn]
                answer = self._receive(worker)
                if answer is None:
                    continue
                seq, ok, value = answer
                fill(worker)  # before the caller gets the answer: journaling it takes a while (fsync)
                if seq not in mine:
                    continue  # the answer to a chunk of a sweep its caller stopped reading
                mine.discard(seq)
                if not ok:
                    raise value
                yield value

    def worker_cpu_seconds(self) -> float | None:
        """CPU time [s] the pool's live worker processes have used so far (user plus system), from ``/proc``.

        Returns
        -------
        float or None
            None where ``/proc`` is not available (not Linux).
        """
        times = self.worker_cpu_times()
        return None if times is None else sum(times.values())

    def worker_cpu_times(self) -> dict[int, float] | None:
        """CPU time [s] each live worker process has used so far, by process id.

        Read from ``/proc/PID/task/*/schedstat`` (each thread's time on a CPU, in nanoseconds) where the kernel
        keeps it, else from ``/proc/PID/stat`` (user plus system time, in clock ticks of 10 ms).

        Returns
        -------
        dict of int to float, or None
            None where ``/proc`` is not available (not Linux).
        """
        times = {w.process.pid: _cpu_seconds(w.process.pid) for w in self._pool if w.process.is_alive()}
        return None if None in times.values() else times  # type: ignore[return-value]

    def close(self, timeout_s: float = CLOSE_TIMEOUT_S) -> None:
        """Stop the workers: each finishes the chunks it holds (their answers are read and dropped) and exits;
        one still running after ``timeout_s`` [s] is terminated."""
        from multiprocessing.connection import wait

        pool, self._pool = self._pool, []
        deadline = time.monotonic() + timeout_s
        running = {w.process.sentinel for w in pool}
        owing = [w.conn for w in pool]  # answers still to come are read and dropped, so no worker blocks on them
        unstopped = list(pool)  # the stop (None) goes to a worker once its pipe has room (where that can be told)
        while running and time.monotonic() < deadline:
            for worker in list(unstopped):
                if self._writable(worker) is not False or not worker.process.is_alive():
                    unstopped.remove(worker)
                    try:
                        worker.conn.send(None)
                    except OSError:  # already gone
                        pass
            wake = min(deadline - time.monotonic(), CLOSE_POLL_S if unstopped else math.inf)
            for item in wait([*running, *owing], timeout=max(0.0, wake)):
                if item in running:
                    running.discard(item)
                    continue
                try:
                    item.recv()
                except (EOFError, OSError):
                    owing.remove(item)
        for worker in pool:
            if worker.process.is_alive():
                worker.process.terminate()
            worker.process.join()
            worker.conn.close()


def _cpu_seconds(pid: int) -> float | None:
    """CPU time [s] of a live process: its threads' ``schedstat`` (ns), else ``stat`` (ticks); None off Linux."""
    try:
        threads = [int(t.read_text().split()[0]) for t in Path(f"/proc/{pid}/task").glob("*/schedstat")]
    except (OSError, ValueError, IndexError):
        threads = []
    if threads:
        return sum(threads) * 1e-9
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


class DaskExecutor(Executor):
    """Chunks on a Dask distributed cluster: an existing scheduler, or a ``LocalCluster`` started here.

    Parameters
    ----------
    scheduler : str, optional
        Address of a running scheduler, e.g. ``tcp://host:8786``.
    local_cluster : int, optional
        Start a ``dask.distributed.LocalCluster`` of this many single-threaded worker processes.
    """

    def __init__(self, scheduler: str | None = None, local_cluster: int | None = None):
        if (scheduler is None) == (local_cluster is None):
            raise InputError("give a scheduler address or a local cluster size, not both or neither")
        if scheduler is not None:
            check_scheduler(scheduler)
        else:
            check_workers(local_cluster, "local_cluster", "--local-cluster")
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise InputError("running on Dask needs dask.distributed: pip install 'ipeep[dask]'") from None
        self._cluster = None
        if local_cluster is not None:
            self._cluster = LocalCluster(n_workers=local_cluster, threads_per_worker=1, processes=True,
                                         dashboard_address=None)
            address: Any = self._cluster
        else:
            address = scheduler
        try:
            self._client = Client(address, timeout=f"{SCHEDULER_TIMEOUT_S:g}s")
        except (OSError, TimeoutError, ValueError) as exc:
            self.close()
            raise InputError(f"cannot reach the Dask scheduler {scheduler!r} (--scheduler) within "
                             f"{SCHEDULER_TIMEOUT_S:g} s: {exc}", field="scheduler") from None
        self.workers = max(1, sum(self._client.nthreads().values()))
        where = "local cluster" if local_cluster is not None else f"scheduler {scheduler}"
        self.description = f"Dask {where} ({self.workers} workers)"

    def map_unordered(self, fn: ChunkFunction, context: Any, chunks: Iterable[list[Any]]) -> Iterator[list[dict]]:
        from dask.distributed import as_completed

        shared = self._client.scatter(context, broadcast=True)
        todo = iter(chunks)
        limit = IN_FLIGHT_PER_WORKER * self.workers
        first = [self._client.submit(call_warmed, fn, shared, chunk, pure=False)
                 for chunk in itertools.islice(todo, limit)]
        flow = as_completed(first)
        try:
            for future in flow:
                result = future.result()
                nxt = next(todo, None)
                if nxt is not None:
                    flow.add(self._client.submit(call_warmed, fn, shared, nxt, pure=False))
                future.release()
                yield result
        finally:
            for future in flow.futures:
                future.cancel()

    def close(self) -> None:
        client = getattr(self, "_client", None)
        if client is not None:
            client.close()
        if self._cluster is not None:
            self._cluster.close()


def make_executor(*, in_process: bool = False, workers: int | None = None, scheduler: str | None = None,
                  local_cluster: int | None = None) -> Executor:
    """The executor the options ask for: Dask if given a scheduler or cluster size, in-process, else a pool.

    Parameters
    ----------
    in_process : bool
        Run every chunk in this process, one after the other (:class:`InProcessExecutor`).
    workers : int, optional
        Processes of the local pool (:class:`PoolExecutor`), 1 to :func:`max_workers` (:data:`MAX_WORKERS_PER_CPU`
        per CPU); default the number of CPUs. Not used by the other executors (a Dask cluster counts its own
        workers).
    scheduler : str, optional
        Address of a running Dask scheduler, e.g. ``tcp://host:8786`` (:class:`DaskExecutor`); one that does not
        answer within :data:`SCHEDULER_TIMEOUT_S` is refused.
    local_cluster : int, optional
        Start a Dask ``LocalCluster`` of this many single-threaded worker processes instead.

    Returns
    -------
    Executor

    Raises
    ------
    InputError
        ``in_process`` together with a Dask option, both ``scheduler`` and ``local_cluster``, a number of
        workers that is not a whole number from 1 to :func:`max_workers`, a malformed or unreachable scheduler.
    """
    if scheduler is not None or local_cluster is not None:
        if in_process:
            raise InputError("--in-process and a Dask scheduler exclude each other")
        return DaskExecutor(scheduler=scheduler, local_cluster=local_cluster)
    if in_process:
        return InProcessExecutor()
    return PoolExecutor(workers)
