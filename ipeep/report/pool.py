"""Render a report's figures in worker processes while the main process runs the models and writes the
tables (issue 17: drawing the figures is most of a report's time, and matplotlib is slow to import).

:class:`FigurePool` starts its workers at once, forked where the platform allows it, and each imports the
module of the drawing functions while the main process loads the study and runs the models; the main process
never imports matplotlib. A figure is a job: the name of a function of that module that returns PNG bytes,
and its (picklable) arguments; :meth:`FigurePool.render` returns its :class:`concurrent.futures.Future`,
which a :class:`~ipeep.report.document.Figure` holds until the report is written.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import Future, ProcessPoolExecutor
from importlib import import_module
from typing import Any

WORKERS = 2
"""Worker processes of a pool: the machines ipeep targets have two cores or more, and a report has a handful
of figures."""


def _draw(module: str, name: str, args: tuple[Any, ...]) -> bytes:
    """Run in a worker: the figure drawn by function ``name`` of ``module``, as PNG bytes."""
    return getattr(import_module(module), name)(*args)


class FigurePool:
    """Worker processes that draw figures, beside the main process.

    Parameters
    ----------
    module : str
        The module of the drawing functions (which imports matplotlib); each worker imports it on starting.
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
        self._executor = ProcessPoolExecutor(workers, mp_context=context, initializer=import_module,
                                             initargs=(module,))
        self._executor.submit(int)  # a first (empty) job starts the workers now, to import while the models run

    def render(self, name: str, *args: Any) -> Future[bytes]:
        """Queue one figure: function ``name`` of the pool's module called with ``args`` in a worker, its PNG
        bytes in the returned future."""
        return self._executor.submit(_draw, self.module, name, args)

    def close(self, *, cancel: bool = False) -> None:
        """Stop the workers once the figures under way are drawn; ``cancel`` drops those not yet started."""
        self._executor.shutdown(wait=True, cancel_futures=cancel)

    def __enter__(self) -> FigurePool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close(cancel=exc[0] is not None)
