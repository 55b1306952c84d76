"""The figure pool (ipeep.report.pool): results, errors and a dying worker reach the futures; nothing hangs.

The jobs here are functions of the standard library or of small modules the tests write, so the tests fork but
never import matplotlib (but for one, where the main process is killed before its first process has imported it).
"""

import os
import signal
import subprocess
import sys
import time
from concurrent.futures import CancelledError
from pathlib import Path

import pytest

from ipeep.report.pool import WATCH_S, FigurePool

ROOT = Path(__file__).resolve().parents[2]


def test_jobs_come_back_in_their_own_futures():
    with FigurePool("math") as pool:
        futures = [pool.render("sqrt", float(k * k)) for k in range(8)]
        assert [f.result(timeout=30) for f in futures] == [float(k) for k in range(8)]
        with pytest.raises(ValueError, match="math domain error"):
            pool.render("sqrt", -1.0).result(timeout=30)
        assert pool.render("hypot", 3.0, 4.0).result(timeout=30) == 5.0  # the worker lives on after an error


def test_a_worker_that_dies_fails_the_figures_waited_for_instead_of_hanging():
    with FigurePool("os", workers=1) as pool:
        t0 = time.perf_counter()
        with pytest.raises(RuntimeError, match="figure worker stopped \\(exit code 3\\)"):
            pool.render("_exit", 3).result(timeout=30)
        with pytest.raises(RuntimeError, match="stopped"):  # no worker left: a later figure fails too
            pool.render("getpid").result(timeout=30)
        assert time.perf_counter() - t0 < 10


def test_a_module_that_cannot_be_imported_fails_every_figure():
    with FigurePool("ipeep_no_such_module") as pool:
        with pytest.raises(ModuleNotFoundError):
            pool.render("anything").result(timeout=30)


def test_closing_on_an_error_cancels_what_was_not_drawn():
    with pytest.raises(KeyError), FigurePool("time", workers=1) as pool:
        slow = [pool.render("sleep", 0.2) for _ in range(20)]
        raise KeyError("the review failed")
    with pytest.raises(CancelledError):
        slow[-1].result(timeout=30)


WARMING_MODULE = '''
import os
WARMED = []
def warm_up():
    WARMED.append(os.getpid())
def warmed():
    return list(WARMED), os.getpid()
'''


def test_the_warm_up_runs_once_before_the_workers_which_inherit_it(tmp_path, monkeypatch):
    (tmp_path / "ipeep_test_warming.py").write_text(WARMING_MODULE)
    monkeypatch.syspath_prepend(str(tmp_path))
    with FigurePool("ipeep_test_warming", workers=2) as pool:
        answers = [f.result(timeout=30) for f in [pool.render("warmed") for _ in range(8)]]
    warmed = {tuple(w) for w, _ in answers}
    assert len(warmed) == 1 and len(next(iter(warmed))) == 1  # one warm-up, seen by every worker
    assert next(iter(warmed))[0] not in {pid for _, pid in answers}  # done in the first process, not a worker
    assert "ipeep_test_warming" not in sys.modules  # and never in this process


def test_a_failing_warm_up_fails_every_figure(tmp_path, monkeypatch):
    (tmp_path / "ipeep_test_cold.py").write_text("def warm_up():\n    raise OSError('no fonts')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with FigurePool("ipeep_test_cold") as pool:
        with pytest.raises(OSError, match="no fonts"):
            pool.render("anything").result(timeout=30)


# --- the main process killed (audit8 D4): no process of the pool outlives it ---------------------------------------

POOL_MAIN = """
import os, sys, time
from ipeep.report.pool import WATCH_S, FigurePool
pool = FigurePool(sys.argv[1], workers=2)
if sys.argv[2:]:
    pool.render(*sys.argv[2:3], float(sys.argv[3]))  # one worker busy drawing, the other waiting for a job
print(os.getpid(), pool._first.pid, flush=True)
time.sleep(120)
"""
linux_proc = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc")


def _stat(pid: int) -> tuple[str, int] | None:
    """State and parent of a running process (None once it has ended, a zombie included)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()
    except (FileNotFoundError, ProcessLookupError):
        return None
    return None if fields[0] in "ZXx" else (fields[0], int(fields[1]))


def _children(pid: int) -> set[int]:
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and (stat := _stat(int(entry.name))) is not None and stat[1] == pid:
            found.add(int(entry.name))
    return found


def _until(condition, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while not (done := condition()) and time.monotonic() < end:
        time.sleep(0.05)
    return bool(done)


def _start_pool(tmp_path: Path, *args: str) -> tuple[subprocess.Popen, int, int]:
    """A process holding a pool (``args``: its module and an optional job), its pid and its first process's."""
    (tmp_path / "tmp").mkdir()
    env = {**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(tmp_path / "tmp")}
    main = subprocess.Popen([sys.executable, "-c", POOL_MAIN, *args], stdout=subprocess.PIPE, text=True, env=env,
                            cwd=tmp_path)
    pids = main.stdout.readline().split()
    assert len(pids) == 2, f"the pool's process did not start (exit code {main.poll()})"
    return main, int(pids[0]), int(pids[1])


def _gone(pool: set[int], first: int) -> bool:
    """Whether every process of ``pool`` has ended, after adding to it the workers ``first`` has started."""
    if _stat(first) is not None:
        pool |= _children(first)
    return all(_stat(pid) is None for pid in pool)


def _kill_all(pids: set[int]) -> None:
    for pid in pids:
        if _stat(pid) is not None:
            os.kill(pid, signal.SIGKILL)


@linux_proc
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_the_pool_ends_with_its_main_process_however_killed(tmp_path, sig):
    main, main_pid, first = _start_pool(tmp_path, "time", "sleep", "60")
    pool = {first}
    try:
        assert _until(lambda: len(_children(first)) == 2, 30), "the workers did not start"
        pool |= _children(first)
        os.kill(main_pid, sig)  # the main process alone, as `kill PID`, a batch scheduler or the OOM killer do
        main.wait(10)
        assert _until(lambda: _gone(pool, first), 3), \
            f"pool processes left running: {[pid for pid in pool if _stat(pid) is not None]}"
        assert list((tmp_path / "tmp").iterdir()) == []
    finally:
        _kill_all(pool | {main_pid})
        main.wait(10)


@linux_proc
def test_the_pool_ends_with_its_main_process_killed_while_it_imports_the_figures(tmp_path):
    main, main_pid, first = _start_pool(tmp_path, "ipeep.review.figures")  # the real module: matplotlib
    pool = {first}
    try:
        os.kill(main_pid, signal.SIGKILL)
        main.wait(10)
        # the first process ends without finishing the import (or stops the workers it has started)
        assert _until(lambda: _gone(pool, first), 3), \
            f"pool processes left running: {[pid for pid in pool if _stat(pid) is not None]}"
    finally:
        _kill_all(pool | _children(first) | {main_pid})
        main.wait(10)


@linux_proc
def test_workers_end_by_themselves_once_their_first_process_is_gone_too(tmp_path):
    main, main_pid, first = _start_pool(tmp_path, "time")  # both workers waiting for a job
    pool = {first}
    try:
        assert _until(lambda: len(_children(first)) == 2, 30), "the workers did not start"
        workers = _children(first)
        pool |= workers
        os.kill(first, signal.SIGKILL)  # e.g. the OOM killer, twice
        os.kill(main_pid, signal.SIGKILL)
        main.wait(10)
        assert _until(lambda: all(_stat(pid) is None for pid in workers), 2 + 2 * WATCH_S), \
            f"workers left running: {[pid for pid in workers if _stat(pid) is not None]}"
    finally:
        _kill_all(pool | {main_pid})
        main.wait(10)


BIG_RESULT_MODULE = """
import os, time
def big(delay, size):
    time.sleep(delay)
    return os.urandom(size)
"""
CANCEL_WITHOUT_FIRST = """
import os, signal, sys, time
from ipeep.report.pool import FigurePool
pool = FigurePool("ipeep_test_big", workers=1)
pool.render("big", 0.0, 1).result(30)  # the worker is up
print(os.getpid(), pool._first.pid, flush=True)
sys.stdin.readline()
pool.render("big", 1.0, 8_000_000)  # far more than a pipe holds, sent once nobody reads
time.sleep(0.3)  # the worker has taken it
os.kill(pool._first.pid, signal.SIGKILL)  # the first process dies (the OOM killer; or SIGTERM as it starts)
pool._first.join()
pool.close(cancel=True)  # the review fails meanwhile: the main process stops reading
print("closed", flush=True)
time.sleep(120)
"""


@linux_proc
def test_a_worker_whose_first_process_is_gone_does_not_wait_for_ever_to_send(tmp_path):
    (tmp_path / "ipeep_test_big.py").write_text(BIG_RESULT_MODULE)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), str(ROOT)])}
    main = subprocess.Popen([sys.executable, "-c", CANCEL_WITHOUT_FIRST], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, env=env, cwd=tmp_path)
    main_pid, first = (int(pid) for pid in main.stdout.readline().split())
    workers = set()
    try:
        assert _until(lambda: len(_children(first)) == 1, 30), "the worker did not start"
        workers = _children(first)
        main.stdin.write("go\n")
        main.stdin.flush()
        assert main.stdout.readline() == "closed\n"
        assert _until(lambda: all(_stat(pid) is None for pid in workers), 3 + 2 * WATCH_S), \
            f"worker left waiting to send: {[pid for pid in workers if _stat(pid) is not None]}"
    finally:
        _kill_all(workers | {first, main_pid})
        main.wait(10)


def test_closing_does_not_wait_for_ever_on_a_result_that_never_ends(monkeypatch):
    """A pool process killed while it writes a figure into the pipe leaves the main process's receiver reading a
    message that never ends; closing the pool waits for it :data:`STOP_S` at most, then leaves it."""
    import threading

    from ipeep.report import pool as pool_module

    class Stuck:
        """The results queue, whose reads never return (a message cut off midway)."""

        def __init__(self, queue):
            self.queue = queue

        def get(self, timeout=None):
            threading.Event().wait()

        def __getattr__(self, name):
            return getattr(self.queue, name)

    monkeypatch.setattr(pool_module, "STOP_S", 1.0)
    pool = FigurePool("time", workers=1)
    assert pool.render("sleep", 0.0).result(timeout=30) is None
    waiting = pool.render("sleep", 3.0)
    pool._results = Stuck(pool._results)
    time.sleep(2 * pool_module.POLL_S)  # the receiver's next read is the stuck one
    t0 = time.perf_counter()
    pool.close()
    assert time.perf_counter() - t0 < 5.0 and not pool._first.is_alive()
    with pytest.raises(RuntimeError, match="figure pool is closed"):
        waiting.result(timeout=1)
