"""Loaders and exporters: ipeep's own YAML/JSON/TOML files, and importers for third-party formats.

The loader's names are imported on first use, so that the writers (:mod:`ipeep.io.output`, which the figure
processes of ``ipeep review`` use) load neither pydantic's models nor YAML."""

from ipeep._lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {"loader": ("dump", "load", "load_document", "parse")})
