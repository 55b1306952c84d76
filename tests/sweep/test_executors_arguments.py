"""make_executor refuses a number of workers beyond the machine's (not a hang) and a malformed or unreachable
Dask scheduler (not a ValueError), naming the parameter; the sweep CLI exits 2 naming the option."""

from __future__ import annotations

import os
import time

import pytest
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.data import path
from ipeep.errors import InputError
from ipeep.sweep import executors
from ipeep.sweep.executors import MAX_WORKERS_PER_CPU, PoolExecutor, make_executor, max_workers

PLAN = str(path("sweeps/fuel-trains-every-corridor.yaml"))


def test_the_most_workers_is_a_multiple_of_the_cpus():
    assert max_workers() == MAX_WORKERS_PER_CPU * (os.cpu_count() or 1)


@pytest.mark.parametrize("workers", [0, -1, max_workers() + 1, 100000, 2.5, "4", True])
def test_bad_worker_counts_are_refused(workers):
    with pytest.raises(InputError) as err:
        make_executor(workers=workers)
    assert err.value.problems[0].field == "workers"
    with pytest.raises(InputError):
        PoolExecutor(workers)


def test_the_most_workers_is_accepted():
    with make_executor(workers=max_workers()) as ex:  # the pool starts its workers only at the first sweep
        assert ex.workers == max_workers()


@pytest.mark.parametrize("address", ["bogus://", "bogus://host:8786", "tcp://", "", 8786, None])
def test_malformed_scheduler_addresses_are_refused_without_connecting(address):
    if address is None:
        with pytest.raises(InputError) as err:
            executors.check_scheduler(None)
    else:
        with pytest.raises(InputError) as err:
            make_executor(scheduler=address)
    assert err.value.problems[0].field == "scheduler"


def test_an_unreachable_scheduler_is_refused_within_the_timeout(monkeypatch):
    pytest.importorskip("dask.distributed")
    monkeypatch.setattr(executors, "SCHEDULER_TIMEOUT_S", 1.0)
    start = time.monotonic()
    with pytest.raises(InputError, match="cannot reach") as err:
        make_executor(scheduler="tcp://127.0.0.1:1")
    assert err.value.problems[0].field == "scheduler"
    assert time.monotonic() - start < 30.0


@pytest.mark.parametrize(("args", "option"), [(["--scheduler", "bogus://"], "--scheduler"),
                                              (["--workers", "100000"], "--workers"),
                                              (["--local-cluster", "100000"], "--local-cluster")])
def test_sweep_exits_2_naming_the_option(tmp_path, args, option):
    out = tmp_path / "g.csv"
    start = time.monotonic()
    res = CliRunner().invoke(app, ["sweep", PLAN, "-o", str(out), *args])
    assert res.exit_code == 2, res.output
    assert option in res.output
    assert time.monotonic() - start < 60.0
    assert not out.exists()
