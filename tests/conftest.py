"""Shared fixtures: small valid documents that tests mutate (never the bundled files)."""

from __future__ import annotations

import copy

import pytest

TRAINSET = {
    "kind": "trainset",
    "name": "Test MU",
    "max_speed": "120 mph",
    "vehicle_types": {
        "car": {
            "name": "MU car",
            "type": "multiple_unit",
            "length": "85 ft",
            "truck_centres": "59.5 ft",
            "truck_wheelbase": "8.5 ft",
            "axles": 4,
            "powered_axles": 4,
            "motors": 4,
            "empty_mass": "92.5 short_ton",
            "seats": 76,
            "auxiliary_power": "50 kW",
        }
    },
    "consist": [{"type": "car", "count": 6}],
    "propulsion": {
        "type": "electric",
        "rated_power": "6000 kW",
        "max_tractive_effort": "60000 lbf",
        "line_voltage": "11 kV",
        "line_frequency": "25 Hz",
    },
    "braking": {"service_deceleration": "2.07 mph/s", "electric_brake": "regenerative",
                "electric_brake_power": "6000 kW"},
}

CORRIDOR = {
    "kind": "corridor",
    "name": "Test line",
    "max_speed": "120 mph",
    "stations": [
        {"name": "A", "position": "0 mi"},
        {"name": "B", "position": "10 mi", "dwell": "2 min"},
        {"name": "C", "position": "25 mi"},
    ],
    "speed_limits": [{"start": "4 mi", "end": "5 mi", "speed": "60 mph"}],
    "grades": [{"start": "12 mi", "end": "14 mi", "grade": "1 %"}],
    "curves": [{"start": "2 mi", "end": "2.2 mi", "degree": "1 deg", "superelevation": "4 in",
                "spiral_in": "300 ft", "spiral_out": "300 ft"}],
    "electrification": [{"start": "0 mi", "end": "25 mi", "voltage": "11 kV", "frequency": "25 Hz"}],
}


@pytest.fixture
def trainset_doc() -> dict:
    return copy.deepcopy(TRAINSET)


@pytest.fixture
def corridor_doc() -> dict:
    return copy.deepcopy(CORRIDOR)


@pytest.fixture(autouse=True, scope="session")
def _kernels_loaded_first():
    """Load (on a fresh install, compile) the compiled kernels before any test, in the main thread. Otherwise the
    ``auto`` policy compiles them in a background thread midway through the session, and while numba compiles,
    LLVM switches the whole process to the C locale for moments: a test reading a UTF-8 file in the locale's
    encoding meanwhile read ASCII (a CI run failed so). Results are the same either way (``tests/tpc/test_jit.py``)."""
    from ipeep.tpc import jit

    if jit.mode() != "off":
        jit.compile_now()


@pytest.fixture(autouse=True, scope="session")
def _state_folder(tmp_path_factory):
    """ipeep's record of the files it wrote (:func:`ipeep.io.output.written_record`) in a folder of the test
    session, not the user's; subprocesses inherit it."""
    import os

    folder = tmp_path_factory.mktemp("ipeep-state")
    old = os.environ.get("IPEEP_STATE_DIR")
    os.environ["IPEEP_STATE_DIR"] = str(folder)
    yield folder
    if old is None:
        os.environ.pop("IPEEP_STATE_DIR", None)
    else:
        os.environ["IPEEP_STATE_DIR"] = old
