"""Writes the table of pint's answers that :mod:`ipeep.units` reads instead of importing pint.

Run ``python -m ipeep.io.unit_table`` after a change to the bundled files, the schemas' defaults or pint;
``tests/test_units.py`` fails while the table is stale.
"""

from __future__ import annotations

import json
from typing import Any

from ipeep.units import UNIT_TABLE, build_unit_table


def bundled_texts() -> list[str]:
    """Every string value of the bundled input files and every text default of the schemas."""
    import yaml

    from ipeep.data import DATA_DIR
    from ipeep.io.loader import input_kinds
    from ipeep.model.base import Spec

    input_kinds()  # imports every schema, so that every subclass of Spec is defined
    texts: list[str] = []
    models = [Spec]
    while models:
        model = models.pop()
        models.extend(model.__subclasses__())
        texts.extend(f.default for f in model.model_fields.values() if isinstance(f.default, str))

    def walk(node: Any) -> None:
        if isinstance(node, str):
            texts.append(node)
        elif isinstance(node, dict):
            for item in node.values():
                walk(item)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    for path in sorted(DATA_DIR.rglob("*.yaml")):
        walk(yaml.safe_load(path.read_text(encoding="utf-8")))
    return texts


def write() -> None:
    """Write :data:`ipeep.units.UNIT_TABLE` from :func:`bundled_texts`."""
    from ipeep.io.output import write_text_atomic

    UNIT_TABLE.parent.mkdir(exist_ok=True)
    write_text_atomic(UNIT_TABLE, json.dumps(build_unit_table(bundled_texts()), indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    write()
