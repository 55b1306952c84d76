"""The review under uncertainty (issue 18, ``ipeep review STUDY --uncertainty N``).

>>> from ipeep.uncertainty import review_uncertainty                   # doctest: +SKIP
>>> summary = review_uncertainty(review, 1000, seed=1)                 # doctest: +SKIP
>>> summary.frame()                                                    # doctest: +SKIP

Uncertain inputs and their syntax are read with the input files (:mod:`ipeep.model.uncertain`, whose names are
offered here too); this package holds the Latin-hypercube design
(:mod:`ipeep.uncertainty.sampling`), the draws on the sweep executors (:mod:`ipeep.uncertainty.draws`), and
their statistics and sensitivity (:mod:`ipeep.uncertainty.summary`); the report section is
:mod:`ipeep.review.uncertainty`.
"""

from ipeep._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "draws": ("UncertaintyRun", "run_uncertainty"),
    "ipeep.model.uncertain": ("DEFAULT_RANGES", "Distribution", "UncertainInput", "nominal_document"),
    "run": ("review_uncertainty",),
    "sampling": ("Design", "StudyInputs", "make_design", "study_inputs"),
    "summary": ("UncertaintySummary", "summarize"),
})
