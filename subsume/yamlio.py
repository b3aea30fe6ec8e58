"""YAML loading that remembers where every key and value came from.

Every error a user sees about a file names the file, the line and the column, so
the loader keeps PyYAML's marks on the containers it builds instead of throwing
them away as ``yaml.safe_load`` does.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import yaml

from subsume.errors import UserError


class SpecError(UserError):
    """A problem in a user's file, reported as ``file:line:col: [key] message``."""

    def __init__(self, message: str, file: str | os.PathLike | None = None,
                 line: int | None = None, col: int | None = None, key: str | None = None):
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


def _make_loader(file: str | None) -> type:
    class Loader(yaml.SafeLoader):
        pass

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
                raise _where(file, key_node).error(
                    f"duplicate key (first at line {out.key_where[key].line})", str(key))
            out[key] = loader.construct_object(value_node, deep=True)
            out.key_where[key] = _where(file, key_node)
            out.value_where[key] = _where(file, value_node)
        return out

    def construct_sequence(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> YList:
        out = YList(loader.construct_object(child, deep=True) for child in node.value)
        out.where = _where(file, node)
        out.item_where = [_where(file, child) for child in node.value]
        return out

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct_mapping)
    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, construct_sequence)
    return Loader


def load_text(text: str, file: str | None = None) -> Any:
    """Parse YAML text into YMap/YList containers; syntax errors become SpecError."""
    try:
        return yaml.load(text, Loader=_make_loader(file))  # noqa: S506 - SafeLoader subclass
    except SpecError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        col = mark.column + 1 if mark else None
        raise SpecError(f"YAML syntax error: {exc.problem or exc.context}", file, line, col) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"YAML error: {exc}", file) from None


def load_file(path: str | os.PathLike) -> Any:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError("file not found", path) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(f"cannot read file: {exc}", path) from None
    return load_text(text, str(path))


def atomic_write(path: str | os.PathLike, data: str | bytes) -> Path:
    """Write a file so a reader sees either the old or the new content, never half of one."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        # mkstemp makes 0600 files; a written result should have the mode any new file gets
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return path
