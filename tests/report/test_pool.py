"""The figure pool (ipeep.report.pool): results, errors and a dying worker reach the futures; nothing hangs.

The jobs here are functions of the standard library or of small modules the tests write, so the tests fork but
never import matplotlib.
"""

import sys
import time
from concurrent.futures import CancelledError

import pytest

from ipeep.report.pool import FigurePool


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
