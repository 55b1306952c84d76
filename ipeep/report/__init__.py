"""The review report (sec. 2.2): one document rendered as self-contained HTML, Markdown and JSON.

Its names are imported on first use, so that :mod:`ipeep.report.pool` (the figure workers, which ``ipeep review``
starts before anything else) is importable without jinja2 and the exporters."""

from ipeep._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "document": ("Figure", "ReportDocument", "Section", "Table"),
    "render": ("render_html", "render_markdown", "write_report"),
})
