"""The review's figures (ipeep.review.figures): a figure sized around its axes is the one a tight bounding box
would crop, pixel for pixel, though drawn once."""

import dataclasses
import io

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from ipeep.review.figures import DPI, PAD_IN, fit_around_axes, png


def _labelled(name: str) -> tuple[Figure, object]:
    fig = Figure(figsize=(4, 2), dpi=DPI)
    ax = fig.subplots()
    ax.barh([0, 1], [3.0, 5.0], label="a bar")
    ax.set_yticks([0, 1], [name, "short"], fontsize=8)
    ax.set_xlabel("energy [kWh]")
    ax.set_title("A title", y=1.0)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    return fig, ax


def _pixels(data: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGBA"))


def test_a_figure_fitted_around_its_axes_equals_the_tight_box_crop():
    for name in ("Metroliner (upgraded, 6 cars): in", "a trainset whose name runs on and on for a long while: in"):
        fig, ax = _labelled(name)
        FigureCanvasAgg(fig)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight", pad_inches=PAD_IN)
        tight = _pixels(buf.getvalue())
        fig, ax = _labelled(name)
        axes_px = ax.get_window_extent(FigureCanvasAgg(fig).get_renderer()).size
        fit_around_axes(fig, ax)
        fitted = _pixels(png(fig))
        assert fitted.shape == tight.shape and np.array_equal(fitted, tight), name
        assert np.allclose(ax.get_window_extent().size, axes_px)  # the axes keep their size; the figure grows


def test_each_trains_ride_figure_started_during_the_review_is_the_one_the_report_uses():
    from concurrent.futures import Future

    from ipeep.review.build import FigureStarter, build_document, figure_jobs
    from tests.review.conftest import review_of

    class Pool:  # records the jobs; each render is a finished future
        def __init__(self):
            self.calls = []

        def render(self, name, *args):
            self.calls.append((name, args))
            done = Future()
            done.set_result(f"{name}-{len(self.calls)}".encode())
            return done

    review = review_of("studies/nec.yaml")[1]
    pool = Pool()
    started = FigureStarter(pool)
    for train in review.trains:  # as review_study calls it, train by train
        started(train)
    assert [name for name, _ in pool.calls] == ["ride_bands"] * 4
    early = {job.name: future for job, future in started.started.values()}
    doc = build_document(review, figures=pool, started=started)
    ride = next(s for s in doc.sections if s.id == "ride")
    assert [f.name for f in ride.figures] == ["ride_0", "ride_1", "ride_2", "ride_3"]
    assert all(f.png == early[f.name].result() for f in ride.figures)
    assert [name for name, _ in pool.calls].count("ride_bands") == 4  # not drawn a second time
    jobs = {j.name: j for j in figure_jobs(review, "us")}
    assert all(started.get(jobs[name]) is early[name] for name in early)
    # a figure of another result is not taken for it
    assert started.get(dataclasses.replace(jobs["ride_0"], source=(review.trains[1].objects["ride_top"],))) is None


UNPICKLE_AND_DRAW = """
import pickle, sys
import ipeep.review.figures as figures
jobs = pickle.loads(sys.stdin.buffer.read())
pngs = [getattr(figures, draw)(*args) for draw, args in jobs]
models = sorted(m for m in sys.modules if m.startswith(("ipeep.model", "ipeep.tpc.run", "ipeep.ride.comfort",
                                                        "ipeep.io.loader", "yaml", "pydantic")))
print(len(pngs), all(p.startswith(b"\\x89PNG") for p in pngs), models)
"""


def test_a_figure_process_draws_every_job_without_importing_the_models():
    """The jobs carry plain copies of the runs and ride results (plotted_run, plotted_ride): a process that
    imports the drawing module unpickles and draws them all without loading a model or the schemas' validation
    library (issue 17: so the review can start it before anything else, and its imports are matplotlib's)."""
    import pickle
    import subprocess
    import sys

    from ipeep.review.build import figure_jobs
    from tests.review.conftest import review_of

    review = review_of("studies/nec.yaml")[1]
    jobs = figure_jobs(review, "us")
    assert {j.draw for j in jobs} >= {"speed_distance", "energy_breakdown", "ride_bands"}
    proc = subprocess.run([sys.executable, "-c", UNPICKLE_AND_DRAW], capture_output=True, timeout=300,
                          input=pickle.dumps([(j.draw, j.args) for j in jobs]))
    assert proc.returncode == 0, proc.stderr.decode()
    assert proc.stdout.decode().split() == [str(len(jobs)), "True", "[]"]
    # and a plain copy draws the very figure its source draws
    from ipeep.review import figures

    for job in (j for j in jobs if j.name in ("speed_distance", "energy_breakdown", "ride_0")):
        real = (list(job.source), *job.args[1:]) if job.draw != "ride_bands" else job.source
        assert np.array_equal(_pixels(getattr(figures, job.draw)(*job.args)),
                              _pixels(getattr(figures, job.draw)(*real))), job.name


def test_every_figure_of_a_review_is_among_the_names_its_folder_is_checked_for():
    """The output folder is checked before the review for every figure it may draw (``figure_names``): each
    bundled study's figures are among them, and so are all of the NEC study's kinds."""
    from ipeep.review.build import FIGURE_NAMES, figure_jobs, figure_names
    from ipeep.review.process import train_count
    from tests.review.conftest import review_of

    drawn = set()
    for study in ("studies/nec.yaml", "studies/la-san-diego.yaml"):
        loaded, review, _ = review_of(study)
        names = [job.name for job in figure_jobs(review, "us")]
        assert len(review.trains) == train_count(loaded)
        assert set(names) <= set(figure_names(train_count(loaded))), names
        drawn |= set(names)
    assert set(FIGURE_NAMES) <= drawn
