"""Render a report's figures in worker processes while the main process loads the study, runs the models and
writes the tables (issue 17: drawing the figures is most of a report's time, and matplotlib is slow to import).

:class:`FigurePool` starts one process at once (forked where the platform allows it) that imports the module
of the drawing functions, and so matplotlib, a single time, then starts the workers from itself: they share
that import, and the main process never imports matplotlib. A figure is a job: the name of a function of that
module that returns PNG bytes, and its (picklable) arguments; :meth:`FigurePool.render` returns its
:class:`concurrent.futures.Future`, which a :class:`~ipeep.report.document.Figure` holds until the report is
written. The first process watches its workers: a worker that dies fails the figures still waited for, so
nothing waits for ever. Nor do the pool's processes outlive the main process, however it ends (``kill``, a batch
scheduler, the OOM killer): a thread of the first process waits on the pipe from the main process that
:mod:`multiprocessing` gives every child (:func:`multiprocessing.parent_process`, at end of file once the main
process is gone), then stops the workers and ends the first process; a worker ends by itself once its first
process is gone. Where the pipe cannot tell (another process holds a copy of its write end), a process that has
a new parent (POSIX) ends within :data:`WATCH_S`.
"""

from __future__ import annotations

import gc
import itertools
import multiprocessing
import os
import pickle
import queue
import signal
import threading
from concurrent.futures import Future
from importlib import import_module
from multiprocessing.connection import wait
from typing import Any

WORKERS = 2
"""Worker processes of a pool: the machines ipeep targets have two cores or more, and a report has a handful
of figures."""
POLL_S = 0.25
"""How often [s] the main process checks that the pool is alive while it waits for a figure."""
STOP_S = 10.0
"""How long [s] closing the pool waits for its processes to end before stopping them, and for its thread that
receives the figures to hand over the last ones."""
WATCH_S = 0.5
"""How often [s] a pool's process that waits checks that its parent is alive, where the pipe from the parent
alone cannot tell (a copy of its write end held by another process the parent forked); a check is a system call
or two, and waiting on a job or on the pipe returns as soon as it is ready, so this delays no figure."""


def _picklable(exc: BaseException) -> BaseException:
    """The exception itself if it can be sent to the main process, else a RuntimeError with its text."""
    try:
        pickle.dumps(exc)
    except Exception:
        return RuntimeError(f"{type(exc).__name__}: {exc}")
    return exc


def _orphaned(ppid: int) -> bool:
    """Whether this process's parent has ended: the pipe from it is at end of file, or (POSIX) this process has
    another parent than ``ppid``, the one it started with."""
    parent = multiprocessing.parent_process()
    return (parent is not None and not parent.is_alive()) or os.getppid() != ppid


def _watch(procs: list[Any], ppid: int) -> None:
    """A thread of the first process: once the main process is gone, stop the workers of ``procs`` started so
    far and end the first process at once (nothing is left to send the figures to, and a queue's thread could
    wait for ever on a full pipe that nobody reads); a worker started meanwhile ends by itself (:func:`_serve`)."""
    parent = multiprocessing.parent_process()
    sentinels = [] if parent is None else [parent.sentinel]
    while not wait(sentinels, timeout=WATCH_S) and not _orphaned(ppid):
        pass
    try:
        for proc in list(procs):
            if proc.pid is not None:
                proc.terminate()
    finally:
        os._exit(0)


def _flush(results: Any, ppid: int) -> None:
    """Wait until what this worker has sent to ``results`` is in the pipe, as leaving would; but end this worker
    at once if its first process is gone while it waits: the main process has then stopped reading (it cancelled
    the pool, or is gone), and the worker would wait for ever."""
    results.close()
    flushed = threading.Thread(target=results.join_thread, name="ipeep-figures-flush", daemon=True)
    flushed.start()
    while flushed.join(WATCH_S) is None and flushed.is_alive():
        if _orphaned(ppid):
            os._exit(0)


def _serve(module: str, jobs: Any, results: Any) -> None:
    """A worker: draw the jobs of ``jobs`` (key, function name, arguments) until a None, each PNG or error to
    ``results`` under its key; end at once when the first process is gone (checked every :data:`WATCH_S` while
    no job comes, or while what was sent waits for a reader: :func:`_flush`)."""
    ppid = os.getppid()
    mod = import_module(module)
    try:
        while True:
            try:
                job = jobs.get(timeout=WATCH_S)
            except queue.Empty:
                if _orphaned(ppid):  # the first process is gone: nothing would stop this one
                    os._exit(0)
                continue
            if job is None:
                _flush(results, ppid)
                return
            key, name, args = job
            try:
                results.put((key, None, getattr(mod, name)(*args)))
            except Exception as exc:  # raised in the main process, from the figure's future
                results.put((key, _picklable(exc), None))
    except (KeyboardInterrupt, EOFError, OSError):  # interrupted, or the main process is gone
        return


def _start(module: str, workers: int, jobs: Any, results: Any, method: str) -> None:
    """The pool's first process: import ``module`` once and call its ``warm_up()`` if it has one, start the
    workers from here (sharing the import and what the warm-up loaded, frozen out of the garbage collector's
    sight: :func:`gc.freeze`), and report a worker that ends abnormally (the main process then fails the figures
    it waits for). From the start, a thread (:func:`_watch`) ends this process and its workers once the main
    process is gone."""
    procs: list[Any] = []
    threading.Thread(target=_watch, args=(procs, os.getppid()), name="ipeep-figures-watch", daemon=True).start()
    try:
        warm_up = getattr(import_module(module), "warm_up", None)
        if warm_up is not None:
            warm_up()
        # what is loaded now lives as long as the workers: their collections need not traverse it (and do
        # not touch the pages they share with this process)
        gc.freeze()
    except Exception as exc:
        results.put((None, _picklable(exc), None))
        return
    except KeyboardInterrupt:
        return
    context = multiprocessing.get_context(method)
    for _ in range(workers):
        proc = context.Process(target=_serve, args=(module, jobs, results))
        proc.start()
        procs.append(proc)

    def stop(*_: object) -> None:  # the pool is closed on an error: the workers stop at once, with this process
        for proc in procs:
            proc.terminate()
        os._exit(0)  # not SystemExit: leaving would wait for what this process sent, which nobody reads now

    signal.signal(signal.SIGTERM, stop)  # only here: the workers, forked before, keep the default
    running = {proc.sentinel: proc for proc in procs}
    while running:
        try:
            ended = wait(list(running))
        except KeyboardInterrupt:
            continue
        for sentinel in ended:
            proc = running.pop(sentinel)
            proc.join()
            if proc.exitcode != 0:
                results.put((None, RuntimeError(f"a figure worker stopped (exit code {proc.exitcode})"), None))


class FigurePool:
    """Worker processes that draw figures, beside the main process.

    Parameters
    ----------
    module : str
        The module of the drawing functions (which imports matplotlib), imported once for all workers; its
        ``warm_up()``, if it has one, is called once before the workers start (to load what a first drawing loads).
    workers : int
        Number of worker processes.

    Examples
    --------
    >>> with FigurePool("ipeep.review.figures") as pool:  # doctest: +SKIP
    ...     doc = build_document(review_study(load_study(path)), figures=pool)
    ...     write_report(doc, "out")
    """

    def __init__(self, module: str, workers: int = WORKERS) -> None:
        methods = multiprocessing.get_all_start_methods()
        context = multiprocessing.get_context("fork" if "fork" in methods else None)
        self.module = module
        self.workers = workers
        self._jobs = context.Queue()
        self._results = context.Queue()
        self._futures: dict[int, Future[bytes]] = {}
        self._keys = itertools.count()
        self._lock = threading.Lock()
        self._closed = threading.Event()
        self._cancelled = threading.Event()
        self._first = context.Process(target=_start, name="ipeep-figures",
                                      args=(module, workers, self._jobs, self._results, context.get_start_method()))
        self._first.start()  # now: it imports matplotlib while the main process goes on
        self._receiver: threading.Thread | None = None

    def render(self, name: str, *args: Any) -> Future[bytes]:
        """Queue one figure: function ``name`` of the pool's module called with ``args`` in a worker, its PNG
        bytes in the returned future."""
        future: Future[bytes] = Future()
        with self._lock:
            key = next(self._keys)
            self._futures[key] = future
            if self._receiver is None:  # a thread of the main process, started after the pool's fork
                self._receiver = threading.Thread(target=self._receive, name="ipeep-figures-results", daemon=True)
                self._receiver.start()
        self._jobs.put((key, name, args))
        return future

    def _fail_all(self, exc: BaseException) -> None:
        with self._lock:
            pending, self._futures = self._futures, {}
        for future in pending.values():
            if not future.done():
                future.set_exception(exc)

    def _receive(self) -> None:
        """Hand each PNG (or error) to its future; fail those waited for if the pool dies. Ends once the pool is
        closed and every result sent is handed over."""
        while not self._cancelled.is_set():
            try:
                key, exc, png = self._results.get(timeout=POLL_S)
            except queue.Empty:
                if self._closed.is_set():
                    return
                if not self._first.is_alive() and self._futures:
                    self._fail_all(RuntimeError(f"the figure workers stopped (exit code {self._first.exitcode})"))
                continue
            except (EOFError, OSError):
                return
            if key is None:
                if exc is None:  # closing: every result sent before is handed over
                    return
                self._fail_all(exc)
                continue
            with self._lock:
                future = self._futures.pop(key, None)
            if future is None or future.done():
                continue
            if exc is not None:
                future.set_exception(exc)
            else:
                future.set_result(png)

    def close(self, *, cancel: bool = False) -> None:
        """Stop the workers once the figures queued are drawn; ``cancel`` drops those not yet drawn and stops
        the pool at once."""
        if cancel:
            self._cancelled.set()
            with self._lock:
                pending, self._futures = self._futures, {}
            for future in pending.values():
                future.cancel()
        for _ in range(self.workers):
            self._jobs.put(None)
        self._first.join(0 if cancel else STOP_S)
        stopped = self._first.is_alive()
        if stopped:  # a process stopped while sending may hold a queue's lock: the queues are abandoned
            self._cancelled.set()
            self._first.terminate()
            self._first.join(STOP_S)
            if self._first.is_alive():  # its SIGTERM handler did not run: SIGKILL cannot be caught
                self._first.kill()
                self._first.join()
        self._closed.set()
        if self._receiver is not None:
            if not stopped:
                self._results.put((None, None, None))
            # a process killed while it wrote a result leaves the receiver reading a message that never ends:
            # it is a daemon thread, left behind, and the queues are abandoned
            self._receiver.join(STOP_S)
            if self._receiver.is_alive():
                self._cancelled.set()
                stopped = True
        self._fail_all(RuntimeError("the figure pool is closed"))
        for q in (self._jobs, self._results):
            if stopped:
                q.cancel_join_thread()
            q.close()
            if not stopped:
                q.join_thread()

    def __enter__(self) -> FigurePool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close(cancel=exc[0] is not None)
