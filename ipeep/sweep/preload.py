"""Imported once in a process that will run sweep cases: pay every first-use cost before the first case.

A sweep pool's fork server imports this before it forks any worker (:data:`ipeep.sweep.executors.PRELOAD`), so
the workers start with it all done and shared; a Dask worker imports it with the first chunk it receives. Without
it, each worker paid at its first case what the parent had paid already:

- the pint registry (:func:`ipeep.units.registry`, about 1 to 3 CPU-seconds on this machine: importing pint
  imports dask), built at the first quantity text an override or a dumped document holds;
- the scale of every kind's SI, US and display unit: re-validating a dumped document reads the SI ones, and axis
  values are mostly written in the others (:func:`ipeep.units.parse_quantity` caches each unit's scale; the
  first use of each goes through pint);
- the compiled integration kernels (:func:`ipeep.tpc.jit.preload`; nothing under ``IPEEP_JIT=off``), which the
  ``auto`` policy would otherwise load only after some 150,000 nodes in pure Python;
- the modules the cases use (schemas, performance calculator, curve speeds, economics).
"""

from __future__ import annotations

import ipeep.curves  # noqa: F401 - imported for its side effect: loaded once, before workers fork
import ipeep.economics.study  # noqa: F401
import ipeep.sweep.cases  # noqa: F401
import ipeep.tpc.run  # noqa: F401
from ipeep.errors import InputError
from ipeep.tpc.jit import preload as _load_kernels
from ipeep.units import KINDS, parse_quantity, registry


def warm() -> None:
    """Build the pint registry, read one quantity of every kind in each of its units, and load the kernels."""
    registry()
    for kind, spec in KINDS.items():
        for unit in dict.fromkeys(u for u in (spec.si_unit, spec.us_unit, spec.si_display) if u):
            try:
                parse_quantity(f"1 {unit}", kind)
            except InputError:  # 1 of the unit is outside the kind's range: its scale is cached all the same
                pass
    _load_kernels()


warm()
