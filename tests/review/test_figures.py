"""The review's figures (ipeep.review.figures): a figure sized around its axes is the one a tight bounding box
would crop, pixel for pixel, though drawn once."""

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
