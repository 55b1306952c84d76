"""review_uncertainty / run_uncertainty and ``ipeep review --uncertainty`` refuse bad draw counts, seeds and
executor options with an InputError naming them (no numpy ValueError, no MemoryError), before any work."""

from __future__ import annotations

import math

import pytest
from typer.testing import CliRunner

from ipeep.cli import app
from ipeep.data import path
from ipeep.errors import InputError
from ipeep.io.study import load_study
from ipeep.review.process import review_study
from ipeep.uncertainty import review_uncertainty, run_uncertainty
from ipeep.uncertainty.draws import MAX_DRAWS

STUDY = path("studies/la-san-diego.yaml")


@pytest.fixture(scope="module")
def review():
    return review_study(load_study(STUDY))


@pytest.mark.parametrize(("n", "kwargs", "field"), [
    (1.5, {}, "n"), (math.nan, {}, "n"), ("10", {}, "n"), (10**9, {}, "n"), (0, {}, "n"), (None, {}, "n"),
    (MAX_DRAWS + 1, {}, "n"), (2, {"seed": -1}, "seed"), (2, {"seed": math.nan}, "seed"), (2, {"seed": "x"}, "seed"),
    (2, {"seed": 1.0}, "seed"), (2, {"seed": 2**64}, "seed"),
    (2, {"scheduler": "bogus://"}, "scheduler"), (2, {"workers": 10**5}, "workers"), (2, {"workers": 0}, "workers"),
])
def test_bad_draw_arguments_name_the_parameter(review, n, kwargs, field):
    with pytest.raises(InputError) as err:
        review_uncertainty(review, n, in_process="workers" not in kwargs and "scheduler" not in kwargs, **kwargs)
    assert [p.field for p in err.value.problems] == [field]


def test_run_uncertainty_checks_its_arguments_too(review):
    with pytest.raises(InputError) as err:
        run_uncertainty(review.loaded, 10**9)
    assert err.value.problems[0].field == "n"
    with pytest.raises(InputError) as err:
        run_uncertainty(None, 2)
    assert err.value.problems[0].field == "loaded"


def test_review_uncertainty_needs_a_review():
    with pytest.raises(InputError, match="expected a Review") as err:
        review_uncertainty(None, 2)
    assert err.value.problems[0].field == "review"


@pytest.mark.parametrize(("args", "option"), [
    (["--uncertainty", "1", "--seed", "-1"], "--seed"),
    (["--uncertainty", "1000000000"], "--uncertainty"),
    (["--uncertainty", "2", "--scheduler", "bogus://"], "--scheduler"),
    (["--uncertainty", "2", "--scheduler", "tcp://"], "--scheduler"),
])
def test_review_refuses_bad_uncertainty_options_at_once(tmp_path, args, option):
    out = tmp_path / "rep"
    res = CliRunner().invoke(app, ["review", str(STUDY), "-o", str(out), *args])
    assert res.exit_code == 2, res.output
    assert option in res.output
    assert not out.exists()


def test_the_review_help_states_the_maximum_number_of_draws():
    res = CliRunner().invoke(app, ["review", "--help"], env={"COLUMNS": "200"})
    assert f"{MAX_DRAWS:,}" in res.output
