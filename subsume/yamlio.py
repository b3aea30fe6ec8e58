"""YAML loading that remembers where every key and value came from.

Every error a user sees about a file names the file, the line and the column, so
the loader keeps PyYAML's marks on the containers it builds instead of throwing
them away as ``yaml.safe_load`` does.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any

import yaml

from subsume.errors import UserError

__all__ = [
    "MAX_ALIAS_NODES",
    "MAX_NODES",
    "MAX_DEPTH",
    "MAX_FILE_BYTES",
    "SpecError",
    "SpecErrors",
    "Where",
    "YList",
    "YMap",
    "load_file",
    "load_text",
    "read_bytes",
    "read_text",
]

# Bounds on what a user's file may cost before it is refused. A real stack, layer, world,
# robot or lab map is kilobytes; these limits only stop hostile or mistaken input
# (/dev/zero, a 1.5 KB alias bomb, 20,000 nested brackets) from eating memory or the stack.
MAX_FILE_BYTES = 16 * 1024 * 1024
MAX_DEPTH = 64
# values a document may hold, written out (bounds the parse time) or once its aliases are expanded
MAX_NODES = 200_000  # values in one document, written out or through aliases
MAX_ALIAS_NODES = MAX_NODES


class SpecError(UserError):
    """A problem in a user's file, reported as ``file:line:col: [key] message``."""

    def __init__(
        self,
        message: str,
        file: str | os.PathLike | None = None,
        line: int | None = None,
        col: int | None = None,
        key: str | None = None,
    ):
        self.message = message
        self.file = str(file) if file is not None else None
        self.line = line
        self.col = col
        self.key = key
        super().__init__(self.render())

    def render(self) -> str:
        where = self.file or "<input>"
        if self.line is not None:
            where += f":{self.line}"
            if self.col is not None:
                where += f":{self.col}"
        key = f" '{self.key}'" if self.key else ""
        return f"{where}:{key} {self.message}" if key else f"{where}: {self.message}"


class SpecErrors(UserError):
    """Several independent problems found in one pass, so a user fixes them all at once."""

    def __init__(self, errors: list[SpecError]):
        self.errors = errors
        super().__init__("\n".join(e.render() for e in errors))


class Where:
    """A position in a file: 1-based line and column."""

    __slots__ = ("file", "line", "col")

    def __init__(self, file: str | None, line: int | None, col: int | None):
        self.file, self.line, self.col = file, line, col

    def error(self, message: str, key: str | None = None) -> SpecError:
        return SpecError(message, self.file, self.line, self.col, key)


class YMap(dict):
    """A mapping that knows where it, each key and each value stand in the file."""

    where: Where
    key_where: dict
    value_where: dict

    def at(self, key: Any) -> Where:
        return self.value_where.get(key, self.where)

    def key_at(self, key: Any) -> Where:
        return self.key_where.get(key, self.where)


class YList(list):
    """A sequence that knows where it and each item stand in the file."""

    where: Where
    item_where: list

    def at(self, index: int) -> Where:
        return self.item_where[index] if index < len(self.item_where) else self.where


def _where(file: str | None, node: yaml.Node) -> Where:
    return Where(file, node.start_mark.line + 1, node.start_mark.column + 1)


def _expanded_size(root: yaml.Node, file: str | None, limit: int) -> int:
    """Nodes of the document with every alias expanded, without expanding it (shared nodes counted once each use)."""
    size: dict[int, int] = {}
    busy: set[int] = set()
    todo: list[tuple[yaml.Node, bool]] = [(root, False)]
    while todo:
        node, done = todo.pop()
        key = id(node)
        children = (
            [c for pair in node.value for c in pair]
            if isinstance(node, yaml.MappingNode)
            else list(node.value)
            if isinstance(node, yaml.SequenceNode)
            else []
        )
        if done:
            busy.discard(key)
            size[key] = 1 + sum(size[id(c)] for c in children)
            if size[key] > limit:
                raise _where(file, root).error(
                    f"the document's aliases expand to more than {limit:,} values; write the data out instead"
                )
            continue
        if key in size:
            continue
        if key in busy:
            raise _where(file, node).error("an alias refers to a node that contains it")
        busy.add(key)
        todo.append((node, True))
        todo.extend((c, False) for c in reversed(children) if id(c) not in size)
    return size[id(root)]


# libyaml's parser where PyYAML has it: the pure-Python scanner takes minutes on a file
# near the size cap (a long comment, a long scalar, 200,000 keys); libyaml takes a second
_C_LOADER: type | None = getattr(yaml, "CSafeLoader", None)


def _prescan(text: str, file: str | None) -> int:
    """Depth and size bounded before the C composer (which recurses) builds anything; the aliases counted.

    Composing and constructing cost about 50 us a value: the value count is what bounds the
    time a file near the size cap takes (the largest shipped file has 26,000)."""
    depth = aliases = values = 0
    for event in yaml.parse(text, Loader=_C_LOADER):
        if isinstance(event, (yaml.ScalarEvent, yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            values += 1
            if values > MAX_NODES:
                mark = event.start_mark
                raise SpecError(
                    f"more than {MAX_NODES:,} values: too big for a stack, layer, world or config file",
                    file,
                    mark.line + 1,
                    mark.column + 1,
                )
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                mark = event.start_mark
                raise SpecError(f"nested more than {MAX_DEPTH} levels deep", file, mark.line + 1, mark.column + 1)
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
        elif isinstance(event, yaml.AliasEvent):
            aliases += 1
    return aliases


def _make_loader(file: str | None, aliases: int | None = None) -> type:
    """A loader that builds YMap/YList with positions: libyaml's when ``aliases`` (from :func:`_prescan`) is given."""

    class PyLoader(yaml.SafeLoader):
        _depth = 0
        _aliases = 0

        def compose_node(self, parent: Any, index: Any) -> Any:
            # the composer recurses once per level: bound it before Python's own limit is hit
            if self.check_event(yaml.AliasEvent):
                self._aliases += 1
            self._depth += 1
            try:
                if self._depth > MAX_DEPTH:
                    mark = self.peek_event().start_mark
                    raise SpecError(f"nested more than {MAX_DEPTH} levels deep", file, mark.line + 1, mark.column + 1)
                return super().compose_node(parent, index)
            finally:
                self._depth -= 1

        def get_single_node(self) -> Any:
            node = super().get_single_node()
            if node is not None and self._aliases:
                _expanded_size(node, file, MAX_ALIAS_NODES)
            return node

    Loader: type = PyLoader
    if aliases is not None and _C_LOADER is not None:

        class CLoader(_C_LOADER):  # type: ignore[valid-type,misc]  # a class PyYAML builds at import
            def get_single_node(self) -> Any:
                node = super().get_single_node()
                if node is not None and aliases:
                    _expanded_size(node, file, MAX_ALIAS_NODES)
                return node

        Loader = CLoader

    def construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> YMap:
        loader.flatten_mapping(node)
        out = YMap()
        out.where = _where(file, node)
        out.key_where, out.value_where = {}, {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            try:
                hash(key)
            except TypeError:
                raise _where(file, key_node).error("a mapping key must be a plain value") from None
            if key in out:
                raise _where(file, key_node).error(f"duplicate key (first at line {out.key_where[key].line})", str(key))
            out[key] = loader.construct_object(value_node, deep=True)
            out.key_where[key] = _where(file, key_node)
            out.value_where[key] = _where(file, value_node)
        return out

    def construct_sequence(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> YList:
        out = YList(loader.construct_object(child, deep=True) for child in node.value)
        out.where = _where(file, node)
        out.item_where = [_where(file, child) for child in node.value]
        return out

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct_mapping)  # type: ignore[attr-defined]  # PyYAML's loaders have it
    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, construct_sequence)  # type: ignore[attr-defined]  # PyYAML's loaders have it
    return Loader


def load_text(text: str, file: str | None = None) -> Any:
    """Parse YAML text into YMap/YList containers; syntax errors become SpecError.

    With libyaml (PyYAML's C extension, in every wheel) the parse takes about a second at
    the size cap; without it, the pure-Python parser is used.
    """
    try:
        loader = _make_loader(file, _prescan(text, file)) if _C_LOADER is not None else _make_loader(file)
        return yaml.load(text, Loader=loader)
    except SpecError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        col = mark.column + 1 if mark else None
        raise SpecError(f"YAML syntax error: {exc.problem or exc.context}", file, line, col) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"YAML error: {exc}", file) from None


def read_bytes(path: str | os.PathLike, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes; anything else is a :class:`SpecError`.

    Refuses directories, devices (``/dev/zero``), FIFOs and sockets before reading, and
    never reads more than ``limit + 1`` bytes, so a file that grows while it is read is
    refused too.
    """
    path = Path(path)
    try:
        # O_NONBLOCK: opening a FIFO with no writer would otherwise wait for ever
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise SpecError("file not found", path) from None
    except OSError as exc:
        raise SpecError(f"cannot read file: {exc.strerror or exc}", path) from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise SpecError("is a directory, not a file", path)
        if not stat.S_ISREG(st.st_mode):
            raise SpecError("is not a regular file (a device, FIFO or socket); give a file", path)
        if st.st_size > limit:
            raise SpecError(f"file is too big ({st.st_size:,} bytes; at most {limit:,})", path)
        chunks, total = [], 0
        while total <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
        if total > limit:
            raise SpecError(f"file is too big (more than {limit:,} bytes)", path)
        return b"".join(chunks)
    except OSError as exc:
        raise SpecError(f"cannot read file: {exc.strerror or exc}", path) from None
    finally:
        os.close(fd)


def read_text(path: str | os.PathLike, limit: int = MAX_FILE_BYTES, errors: str = "strict") -> str:
    """A bounded :func:`read_bytes` decoded as UTF-8; a file that is not text is a :class:`SpecError`."""
    data = read_bytes(path, limit)
    try:
        return data.decode("utf-8", errors=errors)
    except UnicodeDecodeError as exc:
        raise SpecError(f"not a UTF-8 text file (byte {exc.start})", path) from None


def load_file(path: str | os.PathLike) -> Any:
    """Parse a user's YAML file (bounded: see :func:`read_bytes`) into YMap/YList containers."""
    path = Path(path)
    return load_text(read_text(path), str(path))
