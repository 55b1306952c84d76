"""Where a sweep's results live: a journal written as each case completes, and the final table.

The journal is JSON lines next to the output (``results.parquet.journal.jsonl``): a header naming the plan's
fingerprint, then one record per finished case (id, index, overrides, outputs or error). Lines are flushed and
fsync'd as each chunk of cases completes, so an interrupted sweep keeps every finished case; a line torn by a
crash is cut off when the journal is next opened, and a rerun skips the cases it finds. Only one sweep may
write a journal at a time (an exclusive lock). The final table is written atomically at the end, as CSV, or
as parquet when pyarrow is installed, and the journal records its SHA-256 just before (a ``table`` line: the new
table's digest and the one it replaces): the next run replaces a table that still holds what the journal's last
such line says ipeep wrote, and refuses one that was changed since, or that ipeep did not write. A journal of an
earlier version of ipeep records no table and vouches for none: remove the table, and the sweep writes it again
from the journal's cases without running them.
"""

from __future__ import annotations

import csv
import hashlib
import importlib.util
import io
import json
import math
import os
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ipeep.errors import InputError, OutputError
from ipeep.io.output import check_output_file, claim_output_file, csv_bytes, file_digest, write_bytes_atomic

JOURNAL_SUFFIX = ".journal.jsonl"
JOURNAL_VERSION = 1
MAX_HEADER_BYTES = 4096
"""Bytes of a journal's first line read to tell whether it is one (a header line is about 100)."""
_HEADER_START = b'{"fingerprint": '
"""How a header line begins (:func:`_json_line` sorts the keys)."""
FORMATS = (".csv", ".parquet")
TAIL_BYTES = 4096
"""Bytes at the end of a journal searched for its last table line before the whole journal is read (the line is
the last one but for the cases of a resumed run interrupted since)."""
_TABLE_START = b'{"replaces": '
_TABLE_LINE = re.compile(rb'\{"replaces": (?:"([0-9a-f]{64})"|null), "sha256": "([0-9a-f]{64})", "type": "table"\}\n?')
"""A journal's record of the table written from it, and of the table that one replaced (:func:`_json_line` sorts
the keys)."""


def journal_path(output: str | Path) -> Path:
    """The journal kept beside an output file."""
    output = Path(output)
    return output.with_name(output.name + JOURNAL_SUFFIX)


def check_output(output: str | Path) -> None:
    """Refuse, before any case runs, an output the sweep could not write at the end: a wrong suffix, a folder or
    another non-regular file at the path, a folder above it that cannot be written, or a table that does not hold
    what the journal beside it records that ipeep wrote there (:func:`check_table`). A table ipeep wrote and
    nobody changed is replaced (a resumed sweep, --restart)."""
    check_output_file(output)
    journal = journal_path(output)
    check_output_file(journal)
    _check_format(output)
    if Path(output).exists():
        check_table(output, table_digests(journal))


def _check_format(output: str | Path) -> None:
    suffix = Path(output).suffix.lower()
    if suffix not in FORMATS:
        raise InputError(f"cannot write {suffix or 'a file without suffix'}; name the output .csv or .parquet",
                         field="output", file=str(output))
    if suffix == ".parquet" and importlib.util.find_spec("pyarrow") is None:
        raise InputError("writing parquet needs pyarrow (pip install pyarrow); or write -o results.csv",
                         field="output", file=str(output))


def table_digests(journal: str | Path) -> tuple[str, ...]:
    """The SHA-256 digests of a results table that a journal vouches for (:func:`_last_table`); none for a
    journal of an earlier version of ipeep, or one that cannot be read."""
    try:
        fd = os.open(journal, os.O_RDONLY)
    except OSError:
        return ()
    try:
        return _search_table(os.fstat(fd).st_size, lambda offset, count: os.pread(fd, count, offset))
    except OSError:
        return ()
    finally:
        os.close(fd)


def _table_in(fh: Any) -> tuple[str, ...]:
    """:func:`_last_table` of an open journal (:func:`_search_table`)."""
    def read(offset: int, count: int) -> bytes:
        fh.seek(offset)
        return fh.read(count)

    return _search_table(fh.seek(0, os.SEEK_END), read)


def _search_table(size: int, read: Callable[[int, int], bytes]) -> tuple[str, ...]:
    """:func:`_last_table` of a journal of ``size`` bytes that ``read(offset, count)`` reads: its last
    :data:`TAIL_BYTES` searched first, then all of it."""
    digests = _last_table(read(max(0, size - TAIL_BYTES), TAIL_BYTES))
    return digests if digests or size <= TAIL_BYTES else _last_table(read(0, size))


def _last_table(data: bytes) -> tuple[str, ...]:
    """The digests of the last table line in ``data``: the table written, and the one it replaced (still there
    if a kill fell between the line and the table's rename)."""
    end = len(data)
    while (start := data.rfind(_TABLE_START, 0, end)) >= 0:
        found = _TABLE_LINE.fullmatch(data, start, data.find(b"\n", start) + 1 or len(data))
        if found and (start == 0 or data[start - 1:start] == b"\n"):
            return tuple(dict.fromkeys(g.decode() for g in found.groups()[::-1] if g))
        end = start
    return ()


def check_table(output: str | Path, digests: Sequence[str]) -> str | None:
    """Refuse an existing results table whose SHA-256 is not one of ``digests`` (what the journal beside it
    vouches for): a file ipeep did not write, or one changed since.

    Returns
    -------
    str or None
        The SHA-256 of the table, None when there is none.

    Raises
    ------
    OutputError
        Naming the table, and how to have it written again.
    """
    digest = file_digest(output)
    if digest is not None and digest in digests:
        return digest
    if digest is None and not Path(output).exists():
        return None
    journal = journal_path(output)
    kept = (f" (the cases in its journal {journal.name} are kept: with the table removed, the next run writes it "
            "from them)") if journal.is_file() else ""
    raise OutputError("exists and was not written by ipeep (or was changed since ipeep wrote it); ipeep does not "
                      f"overwrite it: remove it, or name a new file{kept}", file=str(output))


class Journal:
    """The append-only record of finished cases of one sweep output.

    Parameters
    ----------
    path : Path
        The journal file (created if absent).
    fingerprint : str
        Hash of the sweep's base; a journal written for another base is refused rather than mixed in.
    restart : bool
        Discard an existing journal and start again.
    """

    def __init__(self, path: str | Path, fingerprint: str, *, restart: bool = False):
        self.path = Path(path)
        self.fingerprint = fingerprint
        self.records: dict[str, dict[str, Any]] = {}
        self.table_digests: tuple[str, ...] = ()
        """SHA-256 of the results tables the journal vouches for (:func:`write_table`, :func:`table_digests`)."""
        self.dropped_lines = 0
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(self.path, "a+b")  # noqa: SIM115 - held open for the life of the journal
        try:
            self._lock()
            if restart:
                self._fh.seek(0)
                self._check_header(self._fh.readline(MAX_HEADER_BYTES))
                kept = _table_in(self._fh)
                self._fh.truncate(0)
                self._read()
                if kept:  # the table written from the discarded cases is still ipeep's, to be replaced
                    self._write([{"type": "table", "sha256": kept[0], "replaces": kept[1] if kept[1:] else None}],
                                sync=False)  # as record_table's line
                    self.table_digests = kept
            else:
                self._read()
        except BaseException:
            self._fh.close()
            raise

    def _lock(self) -> None:
        try:
            import fcntl
        except ImportError:  # not POSIX: no lock
            return
        try:
            fcntl.flock(self._fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise InputError("another sweep is writing this journal; wait for it or choose another output",
                             file=str(self.path)) from None

    def _check_header(self, first: bytes) -> None:
        """Refuse a file whose first line is not a sweep journal's header (another file at the journal's path,
        which ipeep did not write and must neither append to nor discard); an empty file, or a header line torn
        by an interrupted first write, is a journal just begun."""
        if not first or (not first.endswith(b"\n") and first.startswith(_HEADER_START)):
            return
        try:
            entry = json.loads(first)
        except (json.JSONDecodeError, UnicodeDecodeError):
            entry = None
        if not (isinstance(entry, dict) and entry.get("type") == "header"):
            raise InputError("is not a sweep journal (its first line is not a journal header) and ipeep did not "
                             "write it; move it away or name another output", file=str(self.path))

    def _read(self) -> None:
        self._fh.seek(0)
        data = self._fh.read()
        self._check_header(data[:data.find(b"\n") + 1] if b"\n" in data else data)
        end = data.rfind(b"\n") + 1
        if end < len(data):  # a line torn by an interrupted write: cut it off before appending
            self._fh.truncate(end)
            self.dropped_lines += 1
            data = data[:end]
        header = None
        for line in data.splitlines():
            try:
                entry = json.loads(line, parse_constant=_not_finite, parse_float=_finite_float)
            except (ValueError, UnicodeDecodeError):  # not JSON, or a number edited to NaN: the case runs again
                self.dropped_lines += 1
                continue
            if not isinstance(entry, dict):
                self.dropped_lines += 1
            elif entry.get("type") == "header":
                header = header or entry
            elif entry.get("type") == "case" and isinstance(entry.get("id"), str):
                self.records[entry["id"]] = entry
            elif entry.get("type") == "table" and _TABLE_LINE.fullmatch(line):
                self.table_digests = _last_table(line)
            else:
                self.dropped_lines += 1
        if header is None:
            self._write([{"type": "header", "version": JOURNAL_VERSION, "fingerprint": self.fingerprint}])
        elif header.get("fingerprint") != self.fingerprint:
            raise InputError("was written for a different base, outputs or case function than this plan now "
                             "has; rerun with --restart to discard it, or choose another output",
                             file=str(self.path))

    def append(self, records: Sequence[dict[str, Any]]) -> None:
        """Record finished cases durably (written, flushed and fsync'd before returning)."""
        entries = [{"type": "case", **r} for r in records]
        self._write(entries)
        for entry in entries:
            self.records[entry["id"]] = entry

    def record_table(self, digest: str, replaces: str | None = None) -> None:
        """Record that ipeep is writing the results table with this SHA-256, before the table is renamed into
        place (a kill between the two leaves the previous table, which the line names as the one it replaces).
        The line is not fsync'd: a power loss that drops it only makes the next run refuse the table, never lose
        it."""
        self._write([{"type": "table", "sha256": digest, "replaces": replaces}], sync=False)
        self.table_digests = (digest, replaces) if replaces and replaces != digest else (digest,)

    def _write(self, entries: Sequence[dict[str, Any]], sync: bool = True) -> None:
        text = "".join(_json_line(e) for e in entries)
        self._fh.seek(0, os.SEEK_END)
        self._fh.write(text.encode("utf-8"))
        self._fh.flush()
        if sync:
            os.fsync(self._fh.fileno())

    def close(self) -> None:
        self._fh.close()

    def __enter__(self) -> Journal:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _not_finite(text: str) -> float:
    """Refuse ``NaN`` and ``Infinity`` in a journal line (ipeep writes them as null)."""
    raise ValueError(f"{text} in a journal line")


def _finite_float(text: str) -> float:
    """A journal line's number, refused if it overflows to infinity (``1e999``)."""
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text} in a journal line")
    return value


def _json_line(entry: dict[str, Any]) -> str:
    """One journal line: ``entry`` as JSON with sorted keys, NaN and infinity as null (:func:`_finite`, walked only
    for an entry that holds one)."""
    try:
        return json.dumps(entry, sort_keys=True, allow_nan=False) + "\n"
    except ValueError:
        return json.dumps(_finite(entry), sort_keys=True, allow_nan=False) + "\n"


def _finite(obj: Any) -> Any:
    """NaN and infinity become null (JSON has neither)."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite(v) for v in obj]
    return obj


def write_table(path: str | Path, columns: Sequence[str], rows: Sequence[Sequence[Any]],
                journal: Journal | None = None) -> Path:
    """Write the results atomically as CSV or parquet (by suffix); a column of mixed types is written as text.

    Parameters
    ----------
    path : str or Path
        The table; an existing one is replaced only if ``journal`` records that ipeep wrote it as it is.
    columns, rows
        The table's header and rows.
    journal : Journal, optional
        The open journal of the sweep the table is written from (beside it): it records the table's SHA-256, so
        that the next run may replace it. Without it the table is an output file like ``--csv``
        (:func:`ipeep.io.output.claim_output_file`: ipeep's record of the files it wrote vouches for it).

    Raises
    ------
    OutputError
        The table exists and is not the one the journal (or the record) says ipeep wrote, or it cannot be
        written.
    """
    path = Path(path)
    _check_format(path)
    if journal is None:
        claim_output_file(path)
    else:
        check_output_file(path)
        replaced = check_table(path, journal.table_digests)
    if path.suffix.lower() == ".csv":
        data = csv_bytes(columns, ([("" if v is None else v) for v in row] for row in rows), str(path))
    else:
        data = _parquet_bytes(columns, rows)
    if journal is not None:
        journal.record_table(hashlib.sha256(data).hexdigest(), replaced)
    return write_bytes_atomic(path, data)


def _parquet_bytes(columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> bytes:
    import pyarrow as pa
    import pyarrow.parquet as pq

    data = {}
    for j, name in enumerate(columns):
        values = [row[j] for row in rows]
        kinds = {type(v) for v in values if v is not None}
        if kinds == {int, float}:
            values = [None if v is None else float(v) for v in values]
        elif len(kinds) > 1:
            values = [None if v is None else str(v) for v in values]
        data[name] = values
    buf = io.BytesIO()
    pq.write_table(pa.table(data), buf)
    return buf.getvalue()


def read_table(path: str | Path) -> tuple[list[str], list[list[Any]]]:
    """Read back a table written by :func:`write_table` (CSV cells as text, parquet cells typed)."""
    path = Path(path)
    if path.suffix.lower() == ".parquet":
        import pyarrow.parquet as pq

        table = pq.read_table(path)
        return list(table.column_names), [list(r.values()) for r in table.to_pylist()]
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.reader(fh)
        columns = next(reader)
        return columns, [list(r) for r in reader]
