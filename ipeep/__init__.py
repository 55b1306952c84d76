"""ipeep: review passenger trains on a rail corridor with the FRA IPEEP methodology (1979).

Public functions (imported on first use):

- ``load(path)``: a trainset, corridor, vehicle, study or sweep file, validated (:mod:`ipeep.io.loader`);
- ``simulate(trainset, corridor, **options)``: the train performance calculator, a :class:`~ipeep.tpc.run.Run`
  with ``summary``, ``energy``, ``trajectory`` (numpy) and ``to_frame()`` (pandas);
- ``compare(trainsets, corridor)``: several trains on one corridor, one table (:mod:`ipeep.comparison`);
- ``load_study(path)`` and ``review_study(loaded)``: the review of figure 2-1 (:mod:`ipeep.review`), whose
  report :func:`ipeep.review.build.build_document` builds and :func:`ipeep.report.write_report` writes.

Plots draw on a matplotlib ``ax`` given to them (:mod:`ipeep.tpc.plots`); :mod:`ipeep.frames` holds the
pandas views of results and :mod:`ipeep.io.export` the CSV and Excel exporters.

The package mirrors the report: :mod:`ipeep.tpc` (sec. 2.3, appendix A), :mod:`ipeep.curves`
(appendix B), :mod:`ipeep.curving` (sec. 2.5, appendix C), :mod:`ipeep.ride` (sec. 2.7, appendix D),
:mod:`ipeep.economics` (sec. 2.4, 2.8), :mod:`ipeep.criteria` (sec. 2.1, 2.6, 2.9, 2.10) and
:mod:`ipeep.review` (sec. 2.2, figure 2-1).
"""

from typing import Any

from ipeep._lazy import lazy_exports
from ipeep.errors import ConvergenceError, InputError, OutputError, Problem

_getattr, __dir__, _lazy_names = lazy_exports(__name__, {"io.loader": ("load",), "tpc": ("simulate",),
                                                         "comparison": ("compare",),
                                                         "review.process": ("review_study",),
                                                         "io.study": ("load_study",)})


def __getattr__(name: str) -> Any:
    # the version is read from the installed metadata on first use: importlib.metadata costs a tenth of a second
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            value = version("ipeep")
        except PackageNotFoundError:  # running from a source tree that was not installed
            value = "0.0.0"
        globals()["__version__"] = value
        return value
    return _getattr(name)

__all__ = ["ConvergenceError", "InputError", "OutputError", "Problem", "__version__", *_lazy_names]
