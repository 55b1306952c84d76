"""Writers that lose nothing: an output file is either the old one or the complete new one, never half
written; a folder of outputs is ipeep's only if its marker says so; every number written is finite.

Output folders (the review's report, a sweep's summary) follow one rule. A folder ipeep writes carries a marker
file, :data:`MARKER`, listing the files ipeep put there and the SHA-256 of each. A folder that is missing, empty,
or holds nothing but what its marker lists, each file as ipeep wrote it, is ipeep's, and a new version replaces
the old one as a whole by an atomic exchange of two folders (``renameat2(RENAME_EXCHANGE)`` on Linux), so that at
every instant the path holds the old or the new folder. A folder holding anything else (a file of the user's, or
one of ipeep's changed since) is refused unless the caller forces it; forced, ipeep adds its files beside the
others, never overwrites a file it did not write or that was changed since, and deletes nothing but its own
unchanged files. A marker of a version before the digests (names only) vouches for the files it names whatever
they hold, as those versions had it; the next write records their digests. Folders left
beside the target by a killed run are recognised by name and marker and restored or removed on the next run.

Output files named on the command line (``--json``, ``--csv``, ``--xlsx``, ``import -o``, each plot of a
``--plot`` folder) follow the same rule
through a record of what ipeep wrote: :func:`claim_output_file` refuses an existing file unless the record holds
its exact content (its SHA-256) at that path, so ipeep replaces its own results but never a file it did not
write, or one edited since. The record, :func:`written_record`, lives in the user's state folder.
"""

from __future__ import annotations

import csv
import ctypes
import errno
import hashlib
import io
import json
import math
import os
import shutil
import stat
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from ipeep.errors import OutputError

MARKER = ".ipeep-output.json"
"""Name of the file that marks a folder as written by ipeep; it lists the files ipeep wrote there (``files``) and
the SHA-256 of each (``sha256``)."""
STAGING_TAG = ".ipeep-staging-"
OLD_SUFFIX = ".old"
MAX_LISTED = 5


MAX_RECORDED = 10_000
"""Files the record of written files remembers; the oldest are forgotten first (ipeep then refuses to replace
them, the safe side)."""
MAX_HASHED_BYTES = 1 << 30
"""An existing output file larger than this is refused without being read."""
_CLAIMED: set[str] = set()
_CLAIMED_FOLDERS: set[str] = set()


def written_record() -> Path:
    """The record of the output files ipeep wrote: ``$IPEEP_STATE_DIR/written-files.json``, by default under
    ``$XDG_STATE_HOME/ipeep`` (``~/.local/state/ipeep``)."""
    base = os.environ.get("IPEEP_STATE_DIR") or str(
        Path(os.environ.get("XDG_STATE_HOME") or Path.home() / ".local" / "state") / "ipeep")
    return Path(base) / "written-files.json"


def _read_record() -> dict[str, str]:
    path = written_record()
    try:
        if path.stat().st_size > 100 * MAX_RECORDED * 4:
            return {}
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    if not isinstance(data, dict):
        return {}
    return {k: v for k, v in data.items() if isinstance(k, str) and isinstance(v, str)}


def file_digest(path: str | Path) -> str | None:
    """SHA-256 (hex) of a file, None if it is larger than :data:`MAX_HASHED_BYTES` or cannot be read: how ipeep
    tells that a file it wrote still holds what it wrote (the record of written files, an output folder's
    marker, a sweep journal's record of its table)."""
    return _digest(Path(path))


def _digest(path: Path) -> str | None:
    """SHA-256 of a regular file, None if it is larger than :data:`MAX_HASHED_BYTES` or cannot be read."""
    digest = hashlib.sha256()
    try:
        fd = os.open(path, os.O_RDONLY)  # unbuffered: half the time of open() on the small files ipeep writes
    except OSError:
        return None
    try:
        for _ in range(MAX_HASHED_BYTES // (1 << 20) + 1):
            block = os.read(fd, 1 << 20)
            if not block:
                return digest.hexdigest()
            digest.update(block)
    except OSError:
        return None
    finally:
        os.close(fd)
    return None


def claim_output_file(path: str | Path) -> Path:
    """Check an output file named by the user (:func:`check_output_file`) and refuse it if it exists and ipeep did
    not write it; what ipeep then writes there is recorded, so that the next run may replace it.

    Parameters
    ----------
    path : str or Path
        The output file.

    Raises
    ------
    OutputError
        The path cannot be written, or it holds a file ipeep did not write (or that was changed since).
    """
    path = check_output_file(path)
    key = str(path.absolute())
    if path.exists():
        digest = _digest(path)
        if digest is None or _read_record().get(key) != digest:
            record = written_record()
            folder = next((p for p in record.parents if p.exists()), record.parent)
            hint = "" if os.access(folder, os.W_OK) else (
                f" (ipeep cannot keep its record of the files it wrote in {record.parent}: set IPEEP_STATE_DIR to a "
                "writable folder)")
            raise OutputError("exists and was not written by ipeep (or was changed since ipeep wrote it); ipeep "
                              f"does not overwrite it: remove it, or name a new file{hint}", file=str(path))
    _CLAIMED.add(key)
    return path


def claim_output_folder_files(folder: str | Path) -> Path:
    """Check a folder named by the user for loose output files (``--plot DIR``): it must be a folder or not exist,
    and each file ipeep later writes directly in it is refused if it exists and ipeep did not write it
    (:func:`claim_output_file`), and recorded once written.

    Parameters
    ----------
    folder : str or Path
        The folder.

    Raises
    ------
    OutputError
        The path is a file, or the folder cannot be written.
    """
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise OutputError("is a file; name a folder for the plots", file=str(folder))
    _check_writable_parent(folder / MARKER)
    _CLAIMED_FOLDERS.add(str(folder.absolute()))
    return folder


def _record(path: Path, data: bytes) -> None:
    """Remember that ipeep wrote ``data`` to a claimed ``path``; a record that cannot be written is skipped (the
    file is then refused next time, never lost)."""
    record = _read_record()
    record.pop(str(path), None)
    record[str(path)] = hashlib.sha256(data).hexdigest()
    kept = dict(list(record.items())[-MAX_RECORDED:])
    try:
        write_bytes_atomic(written_record(), json.dumps(kept, indent=0).encode("utf-8"))
    except OutputError:
        pass


def _write_error(path: Path | str, exc: OSError) -> OutputError:
    return OutputError(f"cannot write: {exc.strerror or exc}", file=str(path))


def write_bytes_atomic(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and an atomic rename.

    Raises
    ------
    OutputError
        The path is a folder or not a regular file, or the file system refuses the write (permissions, no
        space, file too large); the message names the path.
    """
    path = Path(path)
    if str(path.absolute().parent) in _CLAIMED_FOLDERS:
        claim_output_file(path)
    check_output_file(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:
        raise _write_error(path, exc) from None
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise _write_error(path, exc) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    if str(path.absolute()) in _CLAIMED:
        _record(path.absolute(), data)
    return path


def check_output_file(path: str | Path) -> Path:
    """Refuse, before anything is computed, an output file path ipeep could not write or must not replace.

    The path must not be a folder, a symbolic link (even one pointing nowhere: replacing it would drop the user's
    link) or another non-regular file (a FIFO, a device), and the nearest existing folder above it must be a
    writable folder.

    Raises
    ------
    OutputError
        Naming the path and what is wrong with it.
    """
    path = Path(path)
    if path.is_symlink():
        raise OutputError("is a symbolic link; ipeep writes regular files and does not replace a link or what it "
                          "points to: name the file itself, or a new file", file=str(path))
    try:
        st = path.stat()
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise _write_error(path, exc) from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise OutputError("is a folder; name a file to write", file=str(path))
        if not stat.S_ISREG(st.st_mode):
            raise OutputError("is not a regular file (a device, FIFO or socket); name a file to write",
                              file=str(path))
    _check_writable_parent(path)
    return path


def _check_writable_parent(path: Path) -> None:
    parent = path.absolute().parent
    while not parent.exists():
        if parent.is_symlink() or parent == parent.parent:
            break
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(f"cannot write: {parent} is not a folder", file=str(path))
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"cannot write: the folder {parent} is not writable", file=str(path))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text_atomic(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically, as :func:`write_bytes_atomic`."""
    return write_bytes_atomic(path, text.encode("utf-8"))


class NonFiniteError(OutputError):
    """A result holds NaN or infinity: the inputs describe a case the models cannot compute."""


def finite_data(obj: Any, where: str = "") -> Any:
    """``obj`` as plain JSON data (numpy arrays and scalars converted), refusing any non-finite number.

    Parameters
    ----------
    obj : any
        Mappings, sequences, numpy arrays and scalars, numbers, strings, booleans and None.
    where : str
        Dotted path of ``obj`` in the output, for the message.

    Raises
    ------
    NonFiniteError
        A number is NaN or infinite; the message names its path in the output.
    """
    return _finite(obj, (where,) if where else ())


def _finite(obj: Any, at: tuple) -> Any:
    # ``at`` is the path as nested pairs (parent, key), joined with dots only for a message
    kind = type(obj)
    if kind is float:
        if math.isfinite(obj):
            return obj
    elif kind is str or kind is int or kind is bool or obj is None:
        return obj
    elif isinstance(obj, Mapping):
        return {str(k): _finite(v, (at, k)) for k, v in obj.items()}
    elif isinstance(obj, list | tuple):
        return [_finite(v, (at, i)) for i, v in enumerate(obj)]
    elif hasattr(obj, "tolist"):
        return _finite(obj.tolist(), at)
    elif hasattr(obj, "item") and callable(obj.item):
        return _finite(obj.item(), at)
    elif not isinstance(obj, float) or math.isfinite(obj):
        return obj
    where = _dotted(at)
    raise NonFiniteError(f"the result {where or 'value'} is {obj!r}, not a finite number: the inputs describe "
                         "a case the models cannot compute", field=where)


def _dotted(at: tuple) -> str:
    keys = []
    while len(at) == 2:
        at, key = at
        keys.append(str(key))
    return ".".join([*at, *reversed(keys)])


def json_bytes(data: Any, file: str = "") -> bytes:
    """``data`` as indented UTF-8 JSON (numpy arrays and scalars converted); a NaN or infinity is refused.

    Raises
    ------
    NonFiniteError
        Naming ``file`` and the path of the non-finite number in it.
    """
    try:
        return (json.dumps(finite_data(data), indent=2, allow_nan=False) + "\n").encode("utf-8")
    except NonFiniteError as exc:
        raise NonFiniteError(exc.problems[0].message, field=exc.problems[0].field, file=file) from None


PNG_COMPRESS_LEVEL = 3
"""zlib level of every PNG ipeep writes: the report's figures encode in about 60 % of the time of PIL's default
(6), for about 3 % more bytes; the pixels are the same."""


def png_bytes(fig: Any, dpi: float, *, tight: bool = False) -> bytes:
    """A matplotlib figure as PNG bytes (rendered by matplotlib's Agg backend at :data:`PNG_COMPRESS_LEVEL`).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure (it stays open and unchanged).
    dpi : float
        Resolution [dots per inch].
    tight : bool
        Crop the figure to its content (matplotlib's tight bounding box, which draws the figure twice);
        otherwise it keeps its own size and margins.
    """
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight" if tight else None,
                pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
    return buf.getvalue()


def write_json_atomic(path: str | Path, data: Any) -> Path:
    """Write JSON atomically (:func:`json_bytes`): nothing is written if a number is not finite."""
    return write_bytes_atomic(path, json_bytes(data, str(path)))


def csv_bytes(header: Sequence[str], rows: Iterable[Sequence[Any]], file: str = "") -> bytes:
    """A CSV table as UTF-8 bytes; a NaN or infinity in a cell is refused (None is written empty).

    Raises
    ------
    NonFiniteError
        Naming ``file`` and the row (counted from 1) of the non-finite number.
    """
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    for i, row in enumerate(rows):
        try:
            writer.writerow(finite_data(list(row), f"row {i + 1}"))
        except NonFiniteError as exc:
            raise NonFiniteError(exc.problems[0].message, field=exc.problems[0].field, file=file) from None
    return buf.getvalue().encode("utf-8")


def write_csv_atomic(path: str | Path, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> Path:
    """Write a CSV table atomically (:func:`csv_bytes`): nothing is written if a number is not finite."""
    return write_bytes_atomic(path, csv_bytes(header, rows, str(path)))


# ---- output folders ------------------------------------------------------------------------------------------

def _read_marker(folder: Path) -> dict[str, frozenset[str]] | None:
    """What a folder's marker says ipeep wrote: each file's relative path and the SHA-256 digests its content may
    have (an empty set for a marker of an earlier version, which lists names only: any content is taken as
    ipeep's); None when the folder has no (readable) marker."""
    marker = folder / MARKER
    try:
        if not marker.is_file() or marker.stat().st_size > 10_000_000:
            return None
        data = json.loads(marker.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        return None
    if "sha256" not in data:  # written by an earlier version of ipeep (names only)
        return dict.fromkeys(files, frozenset())
    digests = data["sha256"]
    if not isinstance(digests, dict):
        return None
    owned = {}
    for name, value in digests.items():
        value = [value] if isinstance(value, str) else value
        if not isinstance(value, list) or not value or not all(isinstance(v, str) and v for v in value):
            return None
        owned[name] = frozenset(value)
    return owned  # a name listed in "files" without a digest is not ipeep's (added to the marker by hand)


def _contents(folder: Path) -> tuple[set[str], set[str]]:
    """Relative paths of the files and of the folders below ``folder`` (symlinks count as files)."""
    files, dirs = set(), set()
    for root, subdirs, names in os.walk(folder, followlinks=False):
        rel = Path(root).relative_to(folder)
        for d in list(subdirs):
            if (Path(root) / d).is_symlink():
                subdirs.remove(d)
                names.append(d)
            else:
                dirs.add((rel / d).as_posix())
        files.update((rel / n).as_posix() for n in names)
    return files, dirs


def _unchanged(path: Path, digests: frozenset[str]) -> bool:
    """Whether a file the marker lists still holds what ipeep wrote: a regular file (not a link) whose SHA-256 is
    one the marker gives (any content, for a marker of an earlier version without digests)."""
    try:
        if not stat.S_ISREG(path.lstat().st_mode):
            return False
    except OSError:
        return False
    return not digests or _digest(path) in digests


def _audit(folder: Path) -> tuple[list[str], list[str], dict[str, frozenset[str]]]:
    """The files of ``folder`` that are not ipeep's (all of them when it has no marker), those of them that ipeep
    wrote but that were changed since (a subset), and the marker's entries of the files that are ipeep's."""
    owned = _read_marker(folder) or {}
    files, _ = _contents(folder)
    foreign, changed, ours = [], [], {}
    for name in sorted(files - {MARKER}):
        if name not in owned:
            foreign.append(name)
        elif _unchanged(folder / name, owned[name]):
            ours[name] = owned[name]
        else:
            foreign.append(name)
            changed.append(name)
    return foreign, changed, ours


def _foreign(folder: Path) -> list[str]:
    """Files of ``folder`` that ipeep did not write, or that were changed since (all of them without a marker)."""
    return _audit(folder)[0]


def _siblings(target: Path, tag: str) -> list[Path]:
    prefix = f".{target.name}{tag}"
    try:
        return sorted(p for p in target.parent.iterdir() if p.name.startswith(prefix) and p.is_dir()
                      and not p.is_symlink())
    except OSError:
        return []


def _old_path(target: Path) -> Path:
    """Where the two-rename swap parks the previous folder (the name earlier versions of ipeep used too)."""
    return target.with_name(f".{target.name}{OLD_SUFFIX}")


def _ours(folder: Path, *, by_name: bool = False) -> bool:
    """A folder ipeep may delete: empty, or holding only what its marker lists, as ipeep wrote it (or, ``by_name``,
    whatever those files hold: a staging folder, whose files a kill may have left half written)."""
    files, _ = _contents(folder)
    if not files:
        return True
    marker = _read_marker(folder)
    if marker is None:
        return False
    if by_name:
        return files - {MARKER} <= set(marker)
    return not _foreign(folder)


def recover_output_folder(target: str | Path) -> None:
    """Put right what a killed run left beside ``target``: restore the previous folder when the target is missing,
    and remove staging folders that hold nothing but ipeep's files.

    Parameters
    ----------
    target : str or Path
        The output folder.
    """
    target = Path(target).absolute()
    old = _old_path(target)
    if old.is_dir() and not old.is_symlink():
        if not target.exists() and not target.is_symlink():
            os.rename(old, target)  # a kill fell between the two renames of a swap: the old folder goes back
        elif _ours(old):
            shutil.rmtree(old)
    for staging in _siblings(target, STAGING_TAG):
        if _ours(staging, by_name=True):
            shutil.rmtree(staging)


def _listed(names: Sequence[str]) -> str:
    return ", ".join(names[:MAX_LISTED]) + (f" and {len(names) - MAX_LISTED} more" if len(names) > MAX_LISTED else "")


def _them(names: Sequence[str]) -> str:
    return "it" if len(names) == 1 else "them"


def _mode(target: Path, force: bool, names: Iterable[str] = (), may_write: Iterable[str] = ()) -> str:
    """How a folder of outputs goes to ``target``: ``"swap"`` (replaced whole) or ``"add"`` (files added); refused
    when the folder holds files that are not ipeep's (without ``force``), or (even with it) under a name in
    ``names``, or a file ipeep wrote and that was changed since under a name in ``may_write``."""
    if target.is_symlink() and not target.is_dir():
        raise OutputError("is a symbolic link to something that is not a folder; name a folder", file=str(target))
    if target.exists() and not target.is_dir():
        raise OutputError("is a file, not a folder; name a folder for the output (ipeep does not replace a file "
                          "it did not write)", file=str(target))
    _check_writable_parent(target / MARKER)
    if not target.exists():
        return "swap"
    foreign, changed, _ = _audit(target)
    clash = sorted(set(names) & set(foreign) | set(may_write) & set(changed))
    if clash:
        edited = [n for n in clash if n in changed]
        other = [n for n in clash if n not in changed]
        what = "; ".join(([f"{_listed(edited)}, changed since ipeep wrote {_them(edited)}"] if edited else [])
                         + ([f"{_listed(other)}, which ipeep did not write"] if other else []))
        raise OutputError(f"holds {what}; ipeep does not overwrite {_them(clash)}, even with --force: move "
                          f"{_them(clash)} away, or name another folder", file=str(target))
    if foreign:
        if not force:
            other = [n for n in foreign if n not in changed]
            if changed:
                what = f"files changed since ipeep wrote them ({_listed(changed)})" + (
                    f" and files ipeep did not write ({_listed(other)})" if other else "")
                raise OutputError(f"the folder holds {what}; move the changed files away, or name a new or empty "
                                  "folder (--force writes beside files that are not ipeep's, and never over them)",
                                  file=str(target))
            raise OutputError(f"the folder holds files ipeep did not write ({_listed(foreign)}); name a new or empty "
                              "folder, or pass --force to write beside them (they are left untouched)",
                              file=str(target))
        return "add"
    cwd = Path.cwd().resolve()
    if target.resolve() == cwd or target.resolve() in cwd.parents or os.path.ismount(target):
        return "add"
    return "swap"


def check_output_folder(target: str | Path, *, force: bool = False, names: Iterable[str] = (),
                        may_write: Iterable[str] = ()) -> None:
    """Refuse, before anything is computed, an output folder ipeep may not write; recover a killed run's leftovers.

    A file ipeep wrote in the folder stays ipeep's while it holds what ipeep wrote (its SHA-256, in the folder's
    marker); once changed it counts as the user's. A marker written by an earlier version of ipeep lists names
    only: the files it names count as ipeep's whatever they hold (as those versions had it), until ipeep next
    writes the folder and records their digests.

    Parameters
    ----------
    target : str or Path
        The output folder.
    force : bool
        Accept a folder holding other files; ipeep's files are added beside them.
    names : iterable of str
        Relative paths ipeep is about to write; any that exists and is not ipeep's is refused, even forced.
    may_write : iterable of str
        Relative paths ipeep may write, depending on what it computes (a report's figures); one that ipeep wrote
        and that was changed since is refused, even forced. (A file ipeep never wrote under such a name is
        found when the folder is written, against the names then written.)

    Raises
    ------
    OutputError
        The path is a file, its folder is not writable, or the folder holds files ipeep did not write or that were
        changed since (without ``force``, or, with it, under a name ipeep would write).
    """
    target = Path(target).absolute()
    recover_output_folder(target)
    _mode(target, force, names, may_write)


def write_folder_atomic(target: str | Path, files: Mapping[str, bytes], *, force: bool = False) -> Path:
    """Write a folder of outputs (relative path -> content) to ``target`` and mark it as ipeep's.

    A missing, empty or earlier ipeep folder is replaced as a whole: the new folder is written beside it and the
    two are exchanged atomically, so ``target`` holds the old or the new folder at every instant. A folder with
    other files is refused unless ``force``; then the files are added one by one (each atomically), ipeep's
    earlier files that are no longer produced are removed, and nothing else is touched.

    Parameters
    ----------
    target : str or Path
        The output folder.
    files : mapping of str to bytes
        Relative POSIX paths (``"figures/speed.png"``) and their contents.
    force : bool
        Accept a folder holding other files.

    Raises
    ------
    OutputError
        As :func:`check_output_folder`, or the file system refuses the write; the message names the path.
    """
    target = Path(target).absolute()
    for name in files:
        if name == MARKER or Path(name).is_absolute() or ".." in Path(name).parts:
            raise ValueError(f"not a relative output name: {name!r}")
    recover_output_folder(target)
    try:
        if _mode(target, force, files) == "add":
            _add_files(target, files)
        else:
            _swap_in(target, files, force)
    except OSError as exc:
        raise _write_error(getattr(exc, "filename", None) or target, exc) from None
    return target


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _marker_bytes(entries: Mapping[str, Iterable[str]]) -> bytes:
    """The marker of a folder: the files ipeep wrote there (``files``, as every version of ipeep reads it) and
    the SHA-256 of each (``sha256``; two digests for a file about to be replaced, its old and its new content)."""
    digests = {name: sorted(d)[0] if len(set(d)) == 1 else sorted(set(d)) for name, d in sorted(entries.items())}
    return (json.dumps({"written_by": "ipeep", "files": sorted(entries), "sha256": digests}, indent=1)
            + "\n").encode("utf-8")


def _write_plain(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def _swap_in(target: Path, files: Mapping[str, bytes], force: bool = False) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}{STAGING_TAG}", dir=target.parent))
    try:
        os.chmod(staging, 0o777 & ~_umask())
        _write_plain(staging / MARKER, _marker_bytes({name: {_sha256(data)} for name, data in files.items()}))
        for name, data in files.items():
            _write_plain(staging / name, data)
        _fsync_dir(staging)
        if not target.exists():
            os.rename(staging, target)
        else:
            # the old folder is deleted once swapped out: checked again now, in case a file in it was changed
            # while the new one was written
            _mode(target, force, files)
            if not _exchange(staging, target):
                # no atomic exchange here: two renames; a kill between them leaves the old folder beside the
                # target, which recover_output_folder restores on the next run
                old = _old_path(target)
                if old.exists() or old.is_symlink():
                    raise OutputError(f"{old.name} beside the folder is in the way of the swap and was not written "
                                      "by ipeep; move it away", file=str(target))
                os.rename(target, old)
                os.rename(staging, target)
                staging = old
        _fsync_dir(target.parent)
    finally:
        if staging.exists() and staging != target:
            shutil.rmtree(staging, ignore_errors=True)


def _add_files(target: Path, files: Mapping[str, bytes]) -> None:
    """Forced into a folder of other files: add ipeep's files, remove its earlier files that are no longer
    produced (those still holding what ipeep wrote), touch nothing else."""
    _, _, earlier = _audit(target)
    new = {name: {_sha256(data)} for name, data in files.items()}
    # until every file is written the marker allows each its old content or its new (a kill leaves either)
    write_bytes_atomic(target / MARKER, _marker_bytes(
        {name: set(earlier.get(name, ())) | new.get(name, set()) for name in {*earlier, *new}
         if name in new or earlier[name]}))
    for name, data in files.items():
        write_bytes_atomic(target / name, data)
    for stale in sorted(set(earlier) - set(files)):
        if _unchanged(target / stale, earlier[stale]):
            (target / stale).unlink(missing_ok=True)
    write_bytes_atomic(target / MARKER, _marker_bytes(new))


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Exchange two paths atomically (Linux ``renameat2`` with ``RENAME_EXCHANGE``); False where unsupported."""
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (AttributeError, OSError):
        return False
    renameat2.argtypes = (ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint)
    if renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(code, os.strerror(code), str(b))
