"""The report's content model: what is shown, independent of the output format."""

from __future__ import annotations

from concurrent.futures import Future
from dataclasses import dataclass, field
from typing import Any

from ipeep.io.output import png_bytes


@dataclass(frozen=True)
class Table:
    """A table of display strings (units already applied)."""

    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    note: str = ""


@dataclass(frozen=True)
class Figure:
    """A plot as PNG bytes, embedded in HTML and written beside the Markdown."""

    name: str
    caption: str
    image: bytes | Future[bytes] = field(repr=False)
    """The PNG bytes, or the render under way in a worker (:class:`ipeep.report.pool.FigurePool`)."""
    chart: dict[str, Any] | None = field(default=None, compare=False)
    """Data of a zoomable chart drawn in the HTML page beside the PNG (:mod:`ipeep.report.zoom`)."""

    @property
    def png(self) -> bytes:
        """The PNG bytes, once the render under way (if any) is done."""
        return self.image if isinstance(self.image, bytes) else self.image.result()

    @classmethod
    def from_matplotlib(cls, name: str, caption: str, fig: Any, dpi: int = 110) -> Figure:
        """Render a matplotlib figure to PNG (cropped to its content), and close it if pyplot manages it."""
        png = png_bytes(fig, dpi, tight=True)
        if fig.canvas.manager is not None:
            import matplotlib.pyplot as plt

            plt.close(fig)
        return cls(name, caption, png)


@dataclass(frozen=True)
class Section:
    """One criterion's section: text, tables, figures, and the data it lacked."""

    id: str
    title: str
    reference: str
    paragraphs: tuple[str, ...] = ()
    tables: tuple[Table, ...] = ()
    figures: tuple[Figure, ...] = ()
    missing: tuple[str, ...] = ()


@dataclass(frozen=True)
class MatrixCell:
    """One cell of the summary matrix: the text shown, the verdict, and the number behind the text with its
    unit (``value`` None for a ranked or qualitative measure)."""

    text: str
    verdict: str  # better | similar | worse | pass | fail | unknown | baseline (ipeep.review.verdicts.VERDICTS)
    value: float | None = None
    unit: str = ""


@dataclass(frozen=True)
class MatrixRow:
    """One line of the table 2-1 summary matrix."""

    issue: str
    measure: str
    cells: tuple[MatrixCell, ...]
    rule: str = ""
    """The verdict rule of the row with its tolerance, printed beside the measure."""


MATRIX_COLUMNS = ("issue", "measure", "trainset", "text", "verdict", "value", "unit")
"""The fields of the summary matrix in long form: one record per measure and trainset."""


@dataclass(frozen=True)
class ReportDocument:
    title: str
    subtitle: str
    columns: tuple[str, ...]
    matrix: tuple[MatrixRow, ...]
    sections: tuple[Section, ...]
    assumptions: tuple[str, ...]
    provenance: tuple[Table, ...]
    data: dict[str, Any] = field(default_factory=dict)
    findings: tuple[str, ...] = ()

    @property
    def figures(self) -> list[Figure]:
        return [f for s in self.sections for f in s.figures]

    def matrix_records(self) -> list[dict[str, Any]]:
        """The summary matrix in long form, one record of :data:`MATRIX_COLUMNS` per measure and trainset
        (``value`` None for a measure that is not a number), as :meth:`matrix_frame` tabulates it."""
        return [{"issue": row.issue, "measure": row.measure, "trainset": train, "text": cell.text,
                 "verdict": cell.verdict, "value": None if cell.value is None else float(cell.value),
                 "unit": cell.unit} for row in self.matrix for train, cell in zip(self.columns, row.cells, strict=True)]

    def matrix_frame(self) -> Any:
        """The summary matrix as a long pandas DataFrame (:func:`ipeep.frames.matrix_frame`)."""
        from ipeep.frames import matrix_frame

        return matrix_frame(self.matrix_records(), MATRIX_COLUMNS)
