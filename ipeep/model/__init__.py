"""Validated input schemas (pydantic v2): SI floats inside, quantities with units in files.

The schemas are imported on first use, so that a command builds only those it reads (a run needs the trainset and
the corridor, not the study).
"""

from ipeep._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "corridor": ("Corridor", "Curve", "Grade", "ScheduleTarget", "SpeedLimit", "Station"),
    "study": ("Economics", "Study"),
    "suspension": ("Suspension",),
    "trainset": ("Braking", "Propulsion", "PropulsionType", "RatingBasis", "Resistance", "Trainset"),
    "vehicle": ("Vehicle", "VehicleType"),
})
