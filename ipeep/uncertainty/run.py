"""One call for the review under uncertainty: draws on the chosen executor, then their summary."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any


def review_uncertainty(review: Any, n: int, *, seed: int = 0, scheduler: str | None = None,
                       workers: int | None = None, in_process: bool = False, local_cluster: int | None = None,
                       report_dir: str | Path | None = None, candidates: list[str] | None = None,
                       paired: bool = True, progress: Callable[[int], None] | None = None) -> Any:
    """Review ``n`` draws of the uncertain inputs of a reviewed study and summarise them against it.

    Parameters
    ----------
    review : Review
        The deterministic review (:func:`ipeep.review.process.review_study`).
    n : int
        Number of draws, 1 to :data:`ipeep.uncertainty.draws.MAX_DRAWS` (100,000).
    seed : int
        Seed of the Latin-hypercube design, a non-negative integer.
    scheduler : str, optional
        A running Dask scheduler's address; default the local process pool.
    workers : int, optional
        Processes of the local pool (default the number of CPUs).
    in_process : bool
        Run every draw in this process.
    local_cluster : int, optional
        Start a Dask ``LocalCluster`` of this many workers.
    report_dir : str or Path, optional
        The report folder: the journal that makes the run resumable is kept beside it.
    candidates : list of str, optional
        The candidates reviewed (default all of the study's).
    paired : bool
        Shared inputs take one draw for every train.
    progress : callable, optional
        Called with the number of draws each finished chunk held.

    Returns
    -------
    UncertaintySummary

    Raises
    ------
    InputError
        ``review`` is not a review, ``n`` or ``seed`` is not a whole number within its bounds, a bad executor
        option (:func:`ipeep.sweep.executors.make_executor`), or the draws' own input problems.
    """
    from ipeep import arguments
    from ipeep.review.record import Review
    from ipeep.sweep.executors import make_executor
    from ipeep.uncertainty.draws import check_draws, run_uncertainty
    from ipeep.uncertainty.summary import summarize

    arguments.instance(review, "review", Review, "a Review (ipeep.review_study(...))")
    n, seed = check_draws(n, seed)

    with make_executor(in_process=in_process, workers=workers, scheduler=scheduler,
                       local_cluster=local_cluster) as executor:
        run = run_uncertainty(review.loaded, n, seed=seed, candidates=candidates, executor=executor,
                              report_dir=report_dir, paired=paired, progress=progress)
    return summarize(run, review)
