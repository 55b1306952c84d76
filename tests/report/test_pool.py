"""The figure pool (ipeep.report.pool): results, errors and a dying worker reach the futures; nothing hangs.

The jobs here are functions of the standard library, so the tests fork but never import matplotlib.
"""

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
