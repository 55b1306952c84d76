"""The review process of figure 2-1 (sec. 2.2) and the content of its report."""

from ipeep._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "record": ("Review", "TrainReview"),
    "process": ("review_study",),
    "build": ("build_document",),
})
