"""Train safety in curves (sec. 2.5, appendix C): wheel/rail contact, the two-axle steady-state curving model,
the safety criteria and safety maps."""

from ipeep._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "contact": ("ContactPatch", "hertz_contact", "kalker_coefficients", "nadal_limit"),
    "params": ("curving_params_from_model",),
    "safety": ("Criterion", "SafetyAssessment", "assess_curves", "assess_curving", "assess_vehicles",
               "governing_assessments"),
    "sweep": ("SafetyMap", "safety_map"),
    "truck": ("CurvingResult", "TruckModel", "TruckParams", "solve_models", "solve_truck"),
})
