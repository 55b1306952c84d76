"""Read and validate input files (YAML with the safe loader, JSON, TOML) into ipeep's schemas.

Every failure becomes an :class:`ipeep.InputError` naming the file, the field path and the problem.
"""

from __future__ import annotations

import difflib
import io
import json
import os
import stat
import tomllib
from importlib import import_module
from pathlib import Path
from typing import Any, BinaryIO

import yaml
from pydantic import BaseModel, ValidationError

from ipeep.errors import InputError, Problem, item_labels

MAX_FILE_BYTES = 50_000_000
MAX_YAML_NODES = 1_000_000
"""Most nodes a YAML document may hold, or expand to through its aliases (a "billion laughs" document is
refused): the largest bundled corridor holds about 20,000."""
MAX_TOML_CHARACTERS = 5_000_000
"""Longest TOML document read [characters]: Python's TOML parser reads about half a megabyte a second here (a
20 MB list took 40 s), so the 50 MB file limit alone would not bound the time."""
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""PyYAML's safe loader, in its C (libyaml) form where available: ten times faster, same documents."""
_CHUNK = 1 << 20


def check_input_file(path: Path, max_bytes: int = MAX_FILE_BYTES) -> None:
    """Refuse, with a clear message and without reading it, an input that is missing, a folder, not a regular
    file (a FIFO, a device, a socket), or larger than ``max_bytes``."""
    name = str(path)
    try:
        st = path.stat()
    except OSError as exc:
        raise InputError(f"cannot read file: {exc.strerror or exc}", file=name) from None
    _check_stat(st, name, max_bytes)


def _check_stat(st: os.stat_result, name: str, max_bytes: int) -> None:
    if stat.S_ISDIR(st.st_mode):
        raise InputError("is a directory, not an input file", file=name)
    if not stat.S_ISREG(st.st_mode):
        raise InputError("is not a regular file (a FIFO, device or socket); ipeep reads input only from files",
                         file=name)
    if st.st_size > max_bytes:
        raise InputError(f"file is larger than {max_bytes / 1e6:g} MB", file=name)


class _BoundedReader(io.RawIOBase):
    """A binary file that fails once more than ``max_bytes`` have been read from it, whatever its size said."""

    def __init__(self, fh: BinaryIO, name: str, max_bytes: int):
        self._fh, self._name, self._left = fh, name, max_bytes

    def readable(self) -> bool:
        return True

    def readinto(self, buffer: Any) -> int:
        view = memoryview(buffer)
        n = self._fh.readinto(view[: min(len(view), self._left + 1)]) or 0
        self._left -= n
        if self._left < 0:
            raise InputError("file grew beyond the size limit while it was read", file=self._name)
        return n

    def close(self) -> None:
        self._fh.close()
        super().close()


def open_input(path: str | Path, max_bytes: int = MAX_FILE_BYTES) -> BinaryIO:
    """Open an input file for reading, refusing non-regular files without reading them and bounding the bytes
    read (not only the size the file system reports).

    Parameters
    ----------
    path : str or Path
        The file.
    max_bytes : int
        Most bytes that may be read from it.

    Raises
    ------
    InputError
        Missing, unreadable, a folder, not a regular file, or larger than ``max_bytes``.
    """
    path = Path(path)
    name = str(path)
    check_input_file(path, max_bytes)
    try:
        # O_NONBLOCK: a FIFO swapped in after the check must not block the open
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise InputError(f"cannot read file: {exc.strerror or exc}", file=name) from None
    fh = os.fdopen(fd, "rb", buffering=0)
    try:
        _check_stat(os.fstat(fd), name, max_bytes)
    except BaseException:
        fh.close()
        raise
    return io.BufferedReader(_BoundedReader(fh, name, max_bytes), _CHUNK)  # type: ignore[return-value]


def read_input_bytes(path: str | Path, max_bytes: int = MAX_FILE_BYTES) -> bytes:
    """The contents of an input file, read as :func:`open_input` does."""
    with open_input(path, max_bytes) as fh:
        try:
            return fh.read()
        except OSError as exc:
            raise InputError(f"cannot read file: {exc.strerror or exc}", file=str(path)) from None


def load_document(path: str | Path) -> dict[str, Any]:
    """Read a YAML, JSON or TOML file into a mapping; never executes anything in it.

    Parameters
    ----------
    path : str or Path
        The file; its suffix picks the format (``.json``, ``.toml``, anything else YAML).

    Raises
    ------
    InputError
        Missing, not a regular file, unreadable, too large, not UTF-8, malformed (with line and column), a
        duplicate key (naming both lines), or not a mapping.
    """
    path = Path(path)
    return document_from_bytes(read_input_bytes(path), path)


def document_from_bytes(content: bytes, path: str | Path) -> dict[str, Any]:
    """:func:`load_document` of the bytes already read from ``path`` (its suffix picks the format, its name labels
    the messages).

    Raises
    ------
    InputError
        Not UTF-8, malformed, a duplicate key, or not a mapping (as :func:`load_document`).
    """
    path = Path(path)
    try:
        text = content.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError("file is not UTF-8 text", file=str(path)) from None
    return parse_text(text, path.suffix.lower(), str(path))


class _Refused(yaml.YAMLError):
    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def _construct_mapping(loader: Any, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
    """PyYAML's safe mapping constructor, refusing a key given twice in one mapping (merge keys may override)."""
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue
        key = loader.construct_object(key_node, deep=True)
        try:
            first = seen.get(key)
        except TypeError:  # an unhashable key: the safe constructor reports it
            break
        line = key_node.start_mark.line + 1
        if first is not None:
            raise _Refused(f"duplicate key {key!r} on line {line} (first given on line {first}); "
                                "each field may be given once")
        seen[key] = line
    return yaml.constructor.SafeConstructor.construct_mapping(loader, node, deep=deep)


class _Loader(_SAFE_LOADER):  # type: ignore[misc, valid-type]
    """The safe loader, refusing duplicate keys."""


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _expanded_size(node: yaml.Node, memo: dict[int, int]) -> int:
    """Nodes of a composed YAML document with every alias expanded (computed without expanding them)."""
    key = id(node)
    if key not in memo:
        memo[key] = 0  # a recursive alias counts once
        if isinstance(node, yaml.SequenceNode):
            children = node.value
        elif isinstance(node, yaml.MappingNode):
            children = [n for pair in node.value for n in pair]
        else:
            children = []
        memo[key] = min(1 + sum(_expanded_size(c, memo) for c in children), 10 * MAX_YAML_NODES)
    return memo[key]


_NODE_EVENTS = (yaml.ScalarEvent, yaml.SequenceStartEvent, yaml.MappingStartEvent, yaml.AliasEvent)


def _holds_more_nodes(text: str, limit: int) -> bool:
    """Whether a YAML text holds more than ``limit`` nodes (each alias counted once), from its parse events,
    stopping at the limit: bounded in time and memory whatever the text's size, where composing it is not."""
    count = 0
    for event in yaml.parse(text, Loader=_SAFE_LOADER):
        if isinstance(event, _NODE_EVENTS):
            count += 1
            if count > limit:
                return True
    return False


def _load_yaml(text: str) -> Any:
    # a node takes a character of text at least ("{a,b}" holds four): a shorter text cannot hold too many
    if len(text) > MAX_YAML_NODES and _holds_more_nodes(text, MAX_YAML_NODES):
        raise _Refused(f"the document holds more than {MAX_YAML_NODES:,} values, more than ipeep reads from one "
                       "file")
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        size = _expanded_size(node, {})
        if size > MAX_YAML_NODES:
            raise _Refused(f"the document expands to more than {MAX_YAML_NODES:,} values through its aliases "
                                "(&anchor / *alias); write the values out")
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise InputError(f"malformed JSON: duplicate key {key!r}; each field may be given once")
        out[key] = value
    return out


def parse_text(text: str, suffix: str, name: str = "") -> dict[str, Any]:
    """Parse document text by file suffix (``.json``, ``.toml``, else YAML) into a mapping.

    Keys given twice in one mapping are refused (YAML, JSON and TOML alike), as are YAML documents that expand
    to more than :data:`MAX_YAML_NODES` values through aliases.
    """
    try:
        if suffix == ".json":
            data = json.loads(text, object_pairs_hook=_json_pairs)
        elif suffix == ".toml":
            if len(text) > MAX_TOML_CHARACTERS:
                raise InputError(f"a TOML document of {len(text):,} characters is longer than the "
                                 f"{MAX_TOML_CHARACTERS:,} ipeep reads; write it as YAML or JSON", file=name)
            data = tomllib.loads(text)
        else:
            data = _load_yaml(text)
    except InputError as exc:
        raise exc.in_file(name) from None
    except _Refused as exc:
        raise InputError(f"malformed YAML: {exc.message}", file=name) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise InputError(f"malformed YAML: {where}{exc.problem or exc}", file=name) from None
    except yaml.YAMLError as exc:
        raise InputError(f"malformed YAML: {exc}", file=name) from None
    except json.JSONDecodeError as exc:
        raise InputError(f"malformed JSON: line {exc.lineno}, column {exc.colno}: {exc.msg}", file=name) from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"malformed TOML: {exc}", file=name) from None
    except (RecursionError, MemoryError):
        raise InputError("document is nested too deeply", file=name) from None
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping of fields at the top level, got {type(data).__name__}", file=name)
    return data


def parse(data: dict[str, Any], model: type[BaseModel] | None = None, *, file: str = "",
          nominal: bool = True) -> BaseModel:
    """Validate a mapping against ``model`` (default: chosen by its ``kind`` field).

    Parameters
    ----------
    data : dict
        The document, quantities written with units.
    model : pydantic model class, optional
        The schema; default the one named by ``data["kind"]`` (:func:`input_kinds`).
    file : str
        File name for the messages.
    nominal : bool
        Replace each uncertain quantity (``{value: ..., uncertainty: ...}``) by its nominal value first
        (:func:`ipeep.model.uncertain.nominal_document`); False skips that walk for a document known to hold
        none (e.g. one dumped from a validated model, with plain values set in it).

    Raises
    ------
    InputError
        One problem per invalid field, each naming the field path (with a close match for unknown fields).
    """
    if model is None:
        kinds = list(INPUT_KINDS)
        kind = data.get("kind")
        if kind is None:
            raise InputError(f"missing field 'kind' (one of {', '.join(kinds)})", field="kind", file=file)
        if not isinstance(kind, str) or kind not in kinds:
            hint = _suggest(str(kind), kinds)
            raise InputError(f"unknown kind {kind!r}{hint}; expected one of {', '.join(kinds)}",
                             field="kind", file=file)
        model = input_model(kind)
    from ipeep.model.uncertain import nominal_document

    try:
        return model.model_validate(nominal_document(data) if nominal else data)
    except ValidationError as exc:
        raise InputError([_problem(err, model, file, data) for err in exc.errors()]) from None
    except RecursionError:
        raise InputError("document is nested too deeply", file=file) from None


INPUT_KINDS = {"trainset": ("ipeep.model.trainset", "Trainset", "trainsets"),
               "corridor": ("ipeep.model.corridor", "Corridor", "corridors"),
               "study": ("ipeep.model.study", "Study", "studies"),
               "vehicle": ("ipeep.model.vehicle", "Vehicle", "vehicles"),
               "sweep": ("ipeep.model.sweep", "SweepPlan", "sweeps"),
               "track_spectrum": ("ipeep.ride.track", "BilinearSpectrum", "")}
"""Every input kind a file may declare with ``kind:``: the module and class of its schema, imported when a file
of that kind is read (a run builds the trainset and corridor schemas only), and the bundled folder of its
files."""


def bundled_folder(model: type[BaseModel] | None) -> str:
    """The bundled folder of a schema's files (``"studies"`` for :class:`~ipeep.model.study.Study`); empty for
    None or a schema that is not an input kind."""
    if model is None:
        return ""
    return next((folder for _, name, folder in INPUT_KINDS.values() if name == model.__name__), "")


def input_model(kind: str) -> type[BaseModel]:
    """The schema of an input kind (a key of :data:`INPUT_KINDS`)."""
    module, name, _ = INPUT_KINDS[kind]
    return getattr(import_module(module), name)


def input_kinds() -> dict[str, type[BaseModel]]:
    """Every input kind a file may declare with ``kind:`` and its schema: the model kinds and the sweep plan."""
    return {kind: input_model(kind) for kind in INPUT_KINDS}


def check_path_argument(arg: Any, name: str = "path") -> None:
    """Refuse a path argument that is not a non-empty ``str`` or ``os.PathLike`` of text (``None``, a number,
    bytes, a mapping): an :class:`InputError` with ``field`` ``name``, not a ``TypeError`` from pathlib."""
    text = os.fspath(arg) if isinstance(arg, str | os.PathLike) else None
    if not isinstance(text, str):
        got = "None" if arg is None else f"{type(arg).__name__} {arg!r:.60}"
        raise InputError(f"expected a file path (str or pathlib.Path) or a bundled file's name, not {got}",
                         field=name)
    if not text.strip():
        raise InputError("expected a file path or a bundled file's name, not an empty string", field=name)


def find_input(arg: str | Path, folder: str = "") -> Path:
    """The file an argument names: an existing path, else a bundled file by name.

    Parameters
    ----------
    arg : str or Path
        A path, a bundled file's relative name (``"trainsets/metroliner.yaml"``) or its bare name
        (``"metroliner"``), looked up first in the bundled ``folder``.
    folder : str
        The bundled folder to look in first (``"trainsets"``, ``"corridors"``, ``"studies"``, ``"sweeps"``).

    Raises
    ------
    InputError
        ``arg`` is not a str or path (``field="path"``), or no such file and no bundled file of that name.
    """
    check_path_argument(arg)
    path = Path(arg)
    if path.exists() or path.is_symlink() or path.is_absolute():
        return path
    from ipeep.data import bundled_files
    from ipeep.data import path as bundled

    files = bundled_files()
    if f"{folder}/{arg}.yaml" in files:
        return files[f"{folder}/{arg}.yaml"]
    try:
        return bundled(str(arg))
    except InputError:
        raise InputError("no such file, and no bundled file of that name (`ipeep examples` lists them)",
                         file=str(arg)) from None


def resolve_reference(folder: str | Path, ref: str, kind_folder: str = "") -> Path:
    """The file a reference inside an input file names: a path relative to ``folder`` where it exists, else a
    bundled file by name (:func:`find_input`), else the relative path (for the message of whoever reads it).

    Parameters
    ----------
    folder : str or Path
        The folder of the file holding the reference.
    ref : str
        The reference as written (``"../trainsets/x.yaml"``, ``"metroliner"``).
    kind_folder : str
        The bundled folder to look in first (``"trainsets"``).
    """
    target = Path(folder) / ref
    if target.exists():
        return target
    try:
        return find_input(ref, kind_folder)
    except InputError:
        return target


def load(path: str | Path, model: type[BaseModel] | None = None) -> BaseModel:
    """Load and validate any ipeep input file, or a bundled one by name; the kind is read from its ``kind`` field.

    Parameters
    ----------
    path : str or Path
        A YAML, JSON or TOML file, or the name of a bundled file (``"metroliner"``, ``"corridors/nec-...``;
        :func:`find_input`).
    model : pydantic model class, optional
        The expected schema; default chosen by the file's ``kind``.

    Returns
    -------
    pydantic model
        The validated object, SI floats inside (an uncertain quantity, ``{value: ..., uncertainty: ...}``,
        holds its nominal value; :mod:`ipeep.model.uncertain` keeps the uncertainty). Relative file
        references inside a study are resolved by :func:`ipeep.io.study.load_study`.

    Raises
    ------
    InputError
        ``path`` is not a path or a name (``field="path"``), ``model`` is not a schema (``field="model"``), or the
        file is missing or invalid (each problem naming the file).
    """
    if model is not None and not (isinstance(model, type) and issubclass(model, BaseModel)):
        raise InputError(f"expected a schema class such as ipeep.model.Trainset, not {model!r:.60}", field="model")
    path = find_input(path, bundled_folder(model))
    return load_from_bytes(read_input_bytes(path), path, model)


def load_from_bytes(content: bytes, path: str | Path, model: type[BaseModel] | None = None) -> BaseModel:
    """:func:`load` of the bytes already read from the file ``path`` (which names it in the messages).

    Parameters
    ----------
    content : bytes
        The file's contents.
    path : str or Path
        The file they were read from: its suffix picks the format.
    model : pydantic model class, optional
        The expected schema; default chosen by the document's ``kind``.

    Raises
    ------
    InputError
        As :func:`load`, each problem naming ``path``.
    """
    data = document_from_bytes(content, path)
    obj = parse(data, model, file=str(path))
    from ipeep.model.uncertain import check_stated_uncertainties

    check_stated_uncertainties(data, obj, file=str(path))
    return obj


def dump(obj: BaseModel) -> dict[str, Any]:
    """A mapping that :func:`parse` reads back to an equal object (quantities written in SI with units).

    Parameters
    ----------
    obj : pydantic model
        Any validated input object.
    """
    return obj.model_dump(mode="json", exclude_none=True)


def _suggest(word: str, options: list[str]) -> str:
    close = difflib.get_close_matches(word, options, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


_TAGS = ("float", "str", "int", "list", "dict", "bool")


def _field_path(loc: tuple[Any, ...], data: Any = None) -> str:
    """The document path of a pydantic error location.

    pydantic inserts union-member and validator tags (``function-after[...]``, ``EfficiencyMap``, ``float``) into
    locations; a part is kept when the document has it at that place (so ``Max_speed`` or ``float`` written as
    keys keep their names), and otherwise only when it does not look like such a tag.
    """
    parts: list[str] = []
    current = data
    for p in loc:
        if isinstance(current, dict) and p in current:
            current = current[p]
        elif isinstance(current, list) and isinstance(p, int) and 0 <= p < len(current):
            current = current[p]
        elif isinstance(p, str) and ("[" in p or p[:1].isupper() or p in _TAGS):
            continue
        else:
            current = None
        parts.append(str(p))
    return ".".join(parts)


def _raw_value(data: Any, path: str) -> Any:
    current = data
    for part in path.split(".") if path else []:
        if isinstance(current, dict) and part in current:
            current = current[part]
        elif isinstance(current, list) and part.isdigit() and int(part) < len(current):
            current = current[int(part)]
        else:
            return None
    return current


def _fields_at(model: type[BaseModel], loc: tuple[Any, ...]) -> list[str]:
    """The field names of the (sub)model reached by ``loc``, for close-match suggestions."""
    current: Any = model
    for part in loc:
        if isinstance(part, int) or not (isinstance(current, type) and issubclass(current, BaseModel)):
            continue
        field = current.model_fields.get(str(part))
        if field is None:
            break
        current = _model_in(field.annotation)
    if isinstance(current, type) and issubclass(current, BaseModel):
        return list(current.model_fields)
    return []


def _model_in(annotation: Any) -> Any:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()) or ():
        found = _model_in(arg)
        if found is not None:
            return found
    return None


def _problem(err: dict[str, Any], model: type[BaseModel], file: str, data: Any = None) -> Problem:
    loc = tuple(err.get("loc", ()))
    kind = err.get("type", "")
    msg = str(err.get("msg", "invalid value"))
    if kind == "extra_forbidden":
        name = str(loc[-1]) if loc else ""
        msg = "unknown field" + _suggest(name, _fields_at(model, loc[:-1]))
    elif kind == "missing":
        msg = "missing field"
    elif msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
        cause = (err.get("ctx") or {}).get("error")
        if isinstance(cause, InputError) and len(cause.problems) == 1 and cause.problems[0].field:
            # a validator that knows which item is wrong names it below the model's own location
            msg = cause.problems[0].message
            loc = (*loc, *cause.problems[0].field.split("."))
    elif kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        got = err.get("input")
        got = f"{got:.8g}" if isinstance(got, float) else repr(got)
        raw = _raw_value(data, _field_path(loc, data))
        given = f"{raw!r}, which is {got}" if isinstance(raw, str) and len(raw) <= 60 else got
        msg = f"{msg.replace('Input should be', 'must be')} (in SI units; got {given})"
    elif kind in ("model_type", "dict_type"):
        msg = f"expected a mapping of fields, got {type(err.get('input')).__name__}"
    elif kind == "literal_error" or kind == "enum":
        msg = f"{msg} (got {err.get('input')!r})"
    path = _field_path(loc, data)
    raw = _raw_value(data, path)
    if isinstance(raw, str) and kind != "extra_forbidden" and len(raw) <= 60 and raw not in msg:
        msg = f"{msg} (given as {raw!r})"
    named = _named_items(data, path)
    if named:
        msg = f"{msg} ({named})"
    return Problem(msg, path, file)


def _named_items(data: Any, path: str) -> str:
    """The items of ``path`` counted from 1 with their names, where the document names them
    (``"curve 3 'Hell Gate'"``); empty when no item on the path has a name."""
    parts = path.split(".") if path else []
    labels, any_name = [], False
    for i in range(1, len(parts)):
        if not parts[i].isdigit():
            continue
        item = _raw_value(data, ".".join(parts[: i + 1]))
        label = item_labels(".".join(parts[i - 1: i + 1]))
        name = item.get("name") if isinstance(item, dict) else None
        if isinstance(name, str) and name:
            label, any_name = f"{label} {name[:60]!r}", True
        labels.append(label)
    return ", ".join(labels) if any_name else ""
