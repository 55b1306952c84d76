"""Imported once in a process that will run sweep cases: pay every first-use cost before the first case.

A sweep pool's fork server imports this before it forks any worker (:data:`ipeep.sweep.executors.PRELOAD`), so
the workers start with it all done and shared; a Dask worker imports it with the first chunk it receives. Without
it, each worker paid at its first case what the parent had paid already:

- the pint registry (:func:`ipeep.units.registry`, about 1 to 3 CPU-seconds on this machine: importing pint
  imports dask), built at the first quantity text an override or a dumped document holds;
- the scale of the SI, US and display units of every kind, for every kind of the same dimension (a length may
  be written in inches): re-validating a dumped document reads the SI ones, and axis values are mostly written
  in the others (:func:`ipeep.units.parse_quantity` caches each unit's scale; the
  first use of each goes through pint);
- the compiled integration kernels (:func:`ipeep.tpc.jit.preload`; nothing under ``IPEEP_JIT=off``), which the
  ``auto`` policy would otherwise load only after some 150,000 nodes in pure Python;
- the modules the cases use (schemas, performance calculator, curve speeds, economics, the loader's uncertainty
  marks) and the bundled price indices the cost outputs read (:func:`ipeep.economics.prices.price_index`).

Last, everything loaded so far is moved out of the garbage collector's sight (:func:`gc.freeze`): it lives as
long as the process, and a worker's full collections would otherwise walk it all again (some 180,000 objects,
about 50 ms each on this machine) and, by writing to each object's header, copy the fork server's memory pages
into every worker.
"""

from __future__ import annotations

import gc

import ipeep.economics.study  # noqa: F401 - each imported for its side effect: loaded once, before workers fork
import ipeep.model.uncertain  # noqa: F401
import ipeep.sweep.cases  # noqa: F401
import ipeep.tpc.run  # noqa: F401
from ipeep.curves import curve_restrictions  # noqa: F401 - the lazy package loads its table module here
from ipeep.economics.prices import price_index
from ipeep.errors import InputError
from ipeep.model.study import available_indices
from ipeep.tpc.jit import preload as _load_kernels
from ipeep.units import KINDS, parse_quantity, registry


def warm() -> None:
    """Build the pint registry, read one quantity of every kind in each of its units, read the bundled price
    indices and load the kernels."""
    registry()
    for name in available_indices():
        price_index(name)
    units: dict[str, dict[str, None]] = {}
    for spec in KINDS.values():
        units.setdefault(spec.dimensionality, {}).update(dict.fromkeys((spec.si_unit, spec.us_unit, spec.si_display)))
    for kind, spec in KINDS.items():
        for unit in filter(None, units[spec.dimensionality]):
            try:
                parse_quantity(f"1 {unit}", kind)
            except InputError:  # 1 of the unit is outside the kind's range: its scale is cached all the same
                pass
    _load_kernels()


warm()
gc.freeze()
