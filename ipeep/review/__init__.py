"""The review process of figure 2-1 (sec. 2.2) and the content of its report."""

from ipeep._lazy import lazy_exports

FIGURES_MODULE = "ipeep.review.figures"
"""The module whose functions draw the report's figures (imported by a pool's workers, or on first use); named
here, where importing it loads nothing, so that ``ipeep review`` can start its figure pool before any model."""

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "record": ("Review", "TrainReview"),
    "process": ("review_study",),
    "build": ("build_document",),
})
