"""The sensitivity of a difference to the inputs, on synthetic draws with a known answer (no model runs)."""

from __future__ import annotations

import numpy as np
import pytest

from ipeep.model.uncertain import Distribution, UncertainInput
from ipeep.uncertainty.draws import UncertaintyRun
from ipeep.uncertainty.sampling import Column, Design, StudyInputs
from ipeep.uncertainty.summary import TOP_INPUTS, _rbd_fast, sensitivity

KEY = "life_cycle_cost_net_present_value"


def _run(n: int, inputs: int, seed: int = 4) -> tuple[UncertaintyRun, np.ndarray]:
    """Draws of ``inputs`` uniform inputs of the candidate; its NPV is 2 u0 + u1 above the baseline's."""
    from scipy.stats import qmc

    unit = qmc.LatinHypercube(d=inputs, seed=np.random.default_rng(seed)).random(n)
    columns = tuple(Column(UncertainInput("B", ("x", j), "number", 0.5, Distribution("uniform", (0.0, 1.0)),
                                          "test", False), ("B",)) for j in range(inputs))
    design = Design(columns, unit, unit.copy(), seed, True)
    y = 2.0 * unit[:, 0] + unit[:, 1]
    records = tuple({"id": f"draw-{i}", "index": i, "outputs": {"A": {KEY: 1.0}, "B": {KEY: 1.0 + y[i]}}}
                    for i in range(n))
    return UncertaintyRun(StudyInputs((), (), {}), design, ("A", "B"), records, "test", None, 0), unit


def test_first_order_indices_of_an_additive_difference():
    run, unit = _run(1000, 2 * TOP_INPUTS + 10)
    drivers = sensitivity(run, "B", KEY)
    assert len(drivers) == 2 * TOP_INPUTS
    assert [d.input for d in drivers[:2]] == ["B: x.0", "B: x.1"]
    # y = 2 u0 + u1 with independent uniforms: the variance shares are 4/5 and 1/5
    assert drivers[0].sobol_first_order == pytest.approx(0.8, abs=0.05)
    assert drivers[1].sobol_first_order == pytest.approx(0.2, abs=0.05)
    assert all(abs(d.sobol_first_order) < 0.05 for d in drivers[2:])
    # the indices of the kept inputs are those RBD-FAST gives over every input
    every = _rbd_fast(unit, (1.0 + (2.0 * unit[:, 0] + unit[:, 1])) - 1.0)
    labels = [c.label for c in run.design.columns]
    for d in drivers:
        assert d.sobol_first_order == every[labels.index(d.input)]


def test_a_review_without_the_runs_trains_is_refused_clearly():
    from types import SimpleNamespace

    from ipeep.errors import InputError
    from ipeep.uncertainty.summary import summarize

    run, _ = _run(10, 2)
    with pytest.raises(InputError, match="the review has no trainset 'B'"):
        summarize(run, SimpleNamespace(trains=[SimpleNamespace(name="A")]))
