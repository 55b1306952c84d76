"""Copies of the bundled NEC study for the uncertainty tests, written without the files' comments (so no
input is marked as an estimate) and with the uncertainties each test states."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from ipeep.data import bundled_files
from ipeep.io.loader import load_document
from ipeep.io.study import load_study

ZERO = "±0 %"
STUDY_DEFAULTS_ZERO = {("economics", "elasticity"): ZERO, ("economics", "discount_rate"): ZERO,
                       ("economics", "electricity_price"): ZERO, ("economics", "fuel_price"): ZERO,
                       ("load_factor",): ZERO}
"""The study parameters that vary by default, held at their value."""


def _set(doc: dict, path: tuple, spec) -> None:
    target = doc
    for part in path[:-1]:
        target = target.setdefault(part, {}) if isinstance(part, str) else target[part]
    value = target.get(path[-1])
    if value is None:  # a default the file leaves out: write it as the schema's default text
        value = {"fuel_price": "2.50 USD/gallon"}.get(path[-1], value)
    target[path[-1]] = {"value": value, "uncertainty": spec}


def write_study(tmp: Path, *, study: dict | None = None, trainsets: dict | None = None,
                candidates: tuple[str, ...] = ("tgv-pse",), corridor: dict | None = None):
    """The NEC study in ``tmp`` with the given uncertainties (path tuple -> uncertainty entry); every other
    default-varying study parameter is held at zero uncertainty. Returns the loaded study."""
    files = bundled_files()
    for sub in ("studies", "corridors", "trainsets"):
        (tmp / sub).mkdir(parents=True, exist_ok=True)
    doc = copy.deepcopy(load_document(files["studies/nec.yaml"]))
    doc["candidates"] = [f"../trainsets/{c}.yaml" for c in candidates]
    for path, spec in {**STUDY_DEFAULTS_ZERO, **(study or {})}.items():
        _set(doc, path, spec)
    (tmp / "studies" / "nec.yaml").write_text(yaml.safe_dump(doc, allow_unicode=True), encoding="utf-8")
    cor = load_document(files["corridors/nec-washington-new-york.yaml"])
    for path, spec in {("service", "average_fare"): ZERO, **(corridor or {})}.items():
        _set(cor, path, spec)
    (tmp / "corridors" / "nec-washington-new-york.yaml").write_text(yaml.safe_dump(cor, allow_unicode=True),
                                                                    encoding="utf-8")
    for name in ("metroliner", *candidates):
        train = load_document(files[f"trainsets/{name}.yaml"])
        for path, spec in ((trainsets or {}).get(name) or {}).items():
            _set(train, path, spec)
        (tmp / "trainsets" / f"{name}.yaml").write_text(yaml.safe_dump(train, allow_unicode=True),
                                                        encoding="utf-8")
    return load_study(tmp / "studies" / "nec.yaml")


@pytest.fixture
def nec_copy(tmp_path):
    """``write_study`` bound to a fresh folder."""
    return lambda **kw: write_study(tmp_path / "study", **kw)
