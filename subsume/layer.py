"""Table layers: the paper's "addressing by trajectory" state machine.

A layer is a memory addressed by ``present state ‖ inputs`` whose words hold
``next state ‖ output fields [‖ valid]``. Everything the simulator, the GA and the
hardware do with a layer goes through the word layout defined here.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Iterable

import numpy as np
import yaml

from subsume.yamlio import (
    SpecError,
    SpecErrors,
    Where,
    YList,
    YMap,
    atomic_write,
    load_file,
)

VALID_MODES = ("always", "stored")


@dataclass(frozen=True)
class Field:
    """One output field of a layer's message, optionally with named values."""

    name: str
    width: int
    values: tuple[tuple[str, int], ...] = ()

    def encode(self, value: Any) -> int:
        if isinstance(value, str):
            for name, number in self.values:
                if name == value:
                    return number
            raise ValueError(f"unknown value {value!r} for field {self.name!r}"
                             + (f" (one of {', '.join(n for n, _ in self.values)})" if self.values else ""))
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"field {self.name!r} needs an integer or a value name, got {value!r}")
        if not 0 <= value < (1 << self.width):
            raise ValueError(f"value {value} does not fit field {self.name!r} of {self.width} bits")
        return value

    def decode(self, number: int) -> int | str:
        for name, value in self.values:
            if value == number:
                return name
        return number


DIRECTIONS = (("forward", 0), ("left", 1), ("right", 2), ("backward", 3))
MOTOR_FIELDS: tuple[Field, ...] = (Field("dir", 2, DIRECTIONS), Field("mag", 4))


def fields_width(fields: Iterable[Field]) -> int:
    return sum(f.width for f in fields)


def pack_fields(fields: tuple[Field, ...], values: dict[str, int]) -> int:
    """Pack field values into message data, first field in the most significant bits."""
    data = 0
    for f in fields:
        data = (data << f.width) | values[f.name]
    return data


def unpack_fields(fields: tuple[Field, ...], data: Any) -> dict[str, Any]:
    """Split message data (an int or an int array) into its fields."""
    out: dict[str, Any] = {}
    shift = fields_width(fields)
    for f in fields:
        shift -= f.width
        out[f.name] = (data >> shift) & ((1 << f.width) - 1)
    return out


def state_bits(n_states: int) -> int:
    """N_b = ceil(log2 N_s), at least one bit so a one-state layer still has a register."""
    return max(1, math.ceil(math.log2(n_states)))


@dataclass
class TableLayer:
    """A table-driven AFSM layer with its memory image.

    ``words`` holds one integer per memory address; address = ``state << n_input_bits |
    inputs`` with the first declared input in the most significant input bit, word =
    ``next_state << out_bits | data << v | valid`` where ``v`` is 1 only when the valid
    bit is stored. Addresses of states ``>= n_states`` hold zero (go to state 0, no
    output): they are unreachable from reset.
    """

    name: str
    n_states: int
    inputs: tuple[tuple[str, int], ...]
    fields: tuple[Field, ...] = MOTOR_FIELDS
    valid: str = "always"
    words: np.ndarray = field(default=None)  # type: ignore[assignment]
    notes: str = ""
    source: str | None = None

    def __post_init__(self) -> None:
        if self.valid not in VALID_MODES:
            raise ValueError(f"valid must be one of {VALID_MODES}")
        if self.words is None:
            self.words = np.zeros(self.n_words, dtype=np.int64)
        self.words = np.asarray(self.words, dtype=np.int64)
        if self.words.shape != (self.n_words,):
            raise ValueError(f"layer {self.name}: {self.words.shape[0]} words, geometry needs {self.n_words}")

    # geometry -------------------------------------------------------------------
    @property
    def n_state_bits(self) -> int:
        return state_bits(self.n_states)

    @property
    def n_input_bits(self) -> int:
        return sum(w for _, w in self.inputs)

    @property
    def n_address_bits(self) -> int:
        return self.n_state_bits + self.n_input_bits

    @property
    def n_words(self) -> int:
        return 1 << self.n_address_bits

    @property
    def data_bits(self) -> int:
        return fields_width(self.fields)

    @property
    def out_bits(self) -> int:
        return self.data_bits + (1 if self.valid == "stored" else 0)

    @property
    def word_bits(self) -> int:
        return self.n_state_bits + self.out_bits

    @property
    def memory_bits(self) -> int:
        return self.n_words * self.word_bits

    def address(self, state: int, inputs: int) -> int:
        return (state << self.n_input_bits) | inputs

    # words ------------------------------------------------------------------------
    def make_word(self, next_state: int, values: dict[str, int], valid: bool = True) -> int:
        word = (next_state << self.data_bits) | pack_fields(self.fields, values)
        if self.valid == "stored":
            word = (word << 1) | int(valid)
        return word

    def split_word(self, word: int) -> tuple[int, dict[str, int], bool]:
        valid = True
        if self.valid == "stored":
            valid = bool(word & 1)
            word >>= 1
        data = word & ((1 << self.data_bits) - 1)
        return word >> self.data_bits, unpack_fields(self.fields, data), valid

    def decoded(self, words: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(next_state, data, valid) arrays for ``words`` (default: this layer's); works on any shape."""
        w = self.words if words is None else np.asarray(words, dtype=np.int64)
        if self.valid == "stored":
            valid = (w & 1).astype(bool)
            w = w >> 1
        else:
            valid = np.ones(w.shape, dtype=bool)
        # an invalid message carries zero data everywhere (model, hardware ports), so two
        # implementations can be compared on every output bit, not just the valid ones
        data = np.where(valid, w & ((1 << self.data_bits) - 1), 0)
        return w >> self.data_bits, data, valid

    def with_words(self, words: np.ndarray) -> "TableLayer":
        return replace(self, words=np.array(words, dtype=np.int64))

    def entry(self, state: int, inputs: int) -> tuple[int, dict[str, int], bool]:
        return self.split_word(int(self.words[self.address(state, inputs)]))

    def used_addresses(self) -> np.ndarray:
        """Addresses of reachable states, in address order (what the GA encodes)."""
        return np.arange(self.n_states << self.n_input_bits)

    # presentation -----------------------------------------------------------------
    def describe(self) -> str:
        ins = ", ".join(f"{n}" if w == 1 else f"{n}[{w}]" for n, w in self.inputs)
        outs = " ".join(f"{f.name}[{f.width}]" for f in self.fields)
        if self.valid == "stored":
            outs += " valid[1]"
        return (f"{self.name}: {self.n_states} states (N_b={self.n_state_bits}), inputs {ins} "
                f"(N_i={self.n_input_bits}), outputs {outs}; memory {self.n_words} words x "
                f"{self.word_bits} bits = {self.memory_bits} bits")

    def memory_image(self, states: Iterable[int] | None = None) -> str:
        """The memory as a text table in the layout of the paper's Table I."""
        nb, ni = self.n_state_bits, self.n_input_bits
        in_names = " ".join(n for n, _ in self.inputs)
        field_heads = [f.name.upper() for f in self.fields] + (["V"] if self.valid == "stored" else [])
        head_addr = f"{'STATE':<{max(5, 2 * nb)}} {in_names:<{max(len(in_names), 2 * ni)}}"
        lines = [f"{head_addr} | {'NEXT':<{max(4, 2 * nb)}} " + " ".join(
            f"{h:<{max(len(h), 2 * w)}}" for h, w in zip(field_heads, self._field_widths()))]
        lines.append("-" * len(lines[0]))
        for state in (range(self.n_states) if states is None else states):
            for inputs in range(1 << ni):
                nxt, values, valid = self.entry(state, inputs)
                cols = [values[f.name] for f in self.fields] + ([int(valid)] if self.valid == "stored" else [])
                addr = f"{_bits(state, nb):<{max(5, 2 * nb)}} {_bits(inputs, ni):<{max(len(in_names), 2 * ni)}}"
                body = " ".join(f"{_bits(v, w):<{max(len(h), 2 * w)}}"
                                for v, w, h in zip(cols, self._field_widths(), field_heads))
                lines.append(f"{addr} | {_bits(nxt, nb):<{max(4, 2 * nb)}} {body}")
        return "\n".join(lines)

    def _field_widths(self) -> list[int]:
        return [f.width for f in self.fields] + ([1] if self.valid == "stored" else [])

    # YAML -------------------------------------------------------------------------
    def to_yaml_dict(self) -> dict:
        """The layer in its editable form: rows per state, 'any' where inputs do not matter."""
        ni = self.n_input_bits
        table: dict = {}
        for state in range(self.n_states):
            entries = [self._entry_dict(state, i) for i in range(1 << ni)]
            if all(e == entries[0] for e in entries):
                table[state] = {"any": entries[0]}
            else:
                table[state] = {_bits(i, ni, sep=""): e for i, e in enumerate(entries)}
        out: dict = {"layer": self.name, "states": self.n_states,
                     "inputs": [n if w == 1 else {n: w} for n, w in self.inputs]}
        if self.fields != MOTOR_FIELDS:
            out["outputs"] = {f.name: ({"width": f.width, "values": dict(f.values)} if f.values else f.width)
                              for f in self.fields}
        if self.valid != "always":
            out["valid"] = self.valid
        if self.notes:
            out["notes"] = self.notes
        out["table"] = table
        return out

    def _entry_dict(self, state: int, inputs: int) -> dict:
        nxt, values, valid = self.entry(state, inputs)
        entry: dict = {"next": nxt}
        for f in self.fields:
            entry[f.name] = f.decode(values[f.name])
        if self.valid == "stored":
            entry["valid"] = valid
        return entry

    def to_yaml(self) -> str:
        return yaml.dump(self.to_yaml_dict(), Dumper=SpecDumper, sort_keys=False, width=100)

    def save(self, path: str | os.PathLike) -> Path:
        return atomic_write(path, self.to_yaml())


def _bits(value: int, width: int, sep: str = " ") -> str:
    return sep.join(format(value, f"0{width}b")) if width else "-"


class SpecDumper(yaml.SafeDumper):
    """The house style of every file we write for people: one table row per line."""


def _represent_dict(dumper: yaml.SafeDumper, data: dict) -> yaml.Node:
    # Table entries are short: one line each reads like a row of the paper's table.
    flow = all(not isinstance(v, (dict, list)) for v in data.values()) and "next" in data
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flow)


def _represent_str(dumper: yaml.SafeDumper, data: str) -> yaml.Node:
    style = "|" if "\n" in data else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", data, style=style)


SpecDumper.add_representer(dict, _represent_dict)
SpecDumper.add_representer(str, _represent_str)


# ---------------------------------------------------------------------------------
# parsing

LAYER_KEYS = {"layer", "states", "inputs", "outputs", "valid", "notes", "table"}
ENTRY_RESERVED = {"next", "valid"}


def parse_fields(spec: Any, where: Where, errors: list[SpecError]) -> tuple[Field, ...]:
    """``motor`` (the paper's dir+mag) or a mapping of field name to width or {width, values}."""
    if spec is None or spec == "motor":
        return MOTOR_FIELDS
    if not isinstance(spec, YMap) or not spec:
        errors.append(where.error("outputs must be 'motor' or a mapping of field name to width", "outputs"))
        return MOTOR_FIELDS
    fields = []
    for name, value in spec.items():
        at = spec.at(name)
        if name in ENTRY_RESERVED:
            errors.append(spec.key_at(name).error("field name is reserved", str(name)))
            continue
        values: tuple = ()
        if isinstance(value, YMap):
            unknown = set(value) - {"width", "values"}
            for k in unknown:
                errors.append(value.key_at(k).error("unknown key (expected width, values)", str(k)))
            width = value.get("width")
            vals = value.get("values") or {}
            if not isinstance(vals, dict) or not all(isinstance(v, int) for v in vals.values()):
                errors.append(value.at("values").error("values must map names to integers", "values"))
                vals = {}
            values = tuple((str(k), int(v)) for k, v in vals.items())
        else:
            width = value
        if isinstance(width, bool) or not isinstance(width, int) or width < 1 or width > 16:
            errors.append(at.error("field width must be an integer from 1 to 16", str(name)))
            continue
        fields.append(Field(str(name), width, values))
    return tuple(fields) or MOTOR_FIELDS


def parse_ports(spec: Any, where: Where, errors: list[SpecError], what: str) -> tuple[tuple[str, int], ...]:
    """A list of names (1 bit each) or of ``{name: width}``, or a mapping name -> width."""
    ports: list[tuple[str, int]] = []
    items: list[tuple[Any, Any, Where]] = []
    if isinstance(spec, YList):
        for i, item in enumerate(spec):
            if isinstance(item, YMap) and len(item) == 1:
                (k, v), = item.items()
                items.append((k, v, spec.at(i)))
            else:
                items.append((item, 1, spec.at(i)))
    elif isinstance(spec, YMap):
        items = [(k, v, spec.at(k)) for k, v in spec.items()]
    elif spec is None:
        items = []
    else:
        errors.append(where.error(f"{what} must be a list of names or a mapping of name to width", what))
        return ()
    seen = set()
    for name, width, at in items:
        if not isinstance(name, str) or not name.isidentifier():
            errors.append(at.error(f"{what} name must be an identifier, got {name!r}", what))
            continue
        if isinstance(width, bool) or not isinstance(width, int) or not 1 <= width <= 16:
            errors.append(at.error("width must be an integer from 1 to 16", name))
            continue
        if name in seen:
            errors.append(at.error(f"{what} declared twice", name))
            continue
        seen.add(name)
        ports.append((name, width))
    return tuple(ports)


def parse_layer(doc: Any, file: str | None = None, name: str | None = None) -> TableLayer:
    """Build a TableLayer from a parsed layer document; collects every problem before raising."""
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise top.error("a layer file must be a mapping with keys: " + ", ".join(sorted(LAYER_KEYS)))
    errors: list[SpecError] = []
    for key in doc:
        if key not in LAYER_KEYS:
            errors.append(doc.key_at(key).error(f"unknown key (expected one of {', '.join(sorted(LAYER_KEYS))})",
                                                str(key)))
    lname = doc.get("layer", name or (Path(file).stem if file else "layer"))
    if not isinstance(lname, str) or not lname.isidentifier():
        errors.append(doc.at("layer").error("layer name must be an identifier", "layer"))
        lname = "layer"
    n_states = doc.get("states")
    if isinstance(n_states, bool) or not isinstance(n_states, int) or not 1 <= n_states <= 1 << 12:
        raise SpecErrors(errors + [doc.at("states").error("states must be an integer from 1 to 4096", "states")])
    inputs = parse_ports(doc.get("inputs"), doc.at("inputs"), errors, "inputs")
    fields = parse_fields(doc.get("outputs"), doc.at("outputs"), errors)
    valid = doc.get("valid", "always")
    if valid not in VALID_MODES:
        errors.append(doc.at("valid").error(f"valid must be one of {', '.join(VALID_MODES)}", "valid"))
        valid = "always"
    notes = doc.get("notes", "") or ""
    layer = TableLayer(lname, n_states, inputs, fields, valid, notes=str(notes), source=file)
    if layer.n_address_bits > 20:
        errors.append(doc.where.error(f"{layer.n_address_bits} address bits is more memory than a layer may have"))
        raise SpecErrors(errors)
    table = doc.get("table")
    if table is None:
        errors.append(doc.where.error("missing table", "table"))
    elif not isinstance(table, YMap):
        errors.append(doc.at("table").error("table must map each state number to its rows", "table"))
    else:
        _fill_table(layer, table, errors)
    if errors:
        raise SpecErrors(errors)
    return layer


def _fill_table(layer: TableLayer, table: YMap, errors: list[SpecError]) -> None:
    ni = layer.n_input_bits
    words = np.zeros(layer.n_words, dtype=np.int64)
    for state_key, rows in table.items():
        kw = table.key_at(state_key)
        if isinstance(state_key, bool) or not isinstance(state_key, int):
            errors.append(kw.error("state keys must be integers", str(state_key)))
            continue
        if not 0 <= state_key < layer.n_states:
            errors.append(kw.error(f"state {state_key} is outside 0..{layer.n_states - 1}: the table does not "
                                   f"match the declared {layer.n_states} states", str(state_key)))
            continue
        if not isinstance(rows, YMap):
            errors.append(table.at(state_key).error("a state's rows must map input patterns to entries",
                                                    str(state_key)))
            continue
        assigned: dict[int, tuple[int, Where]] = {}
        for pattern, entry in rows.items():
            pw = rows.key_at(pattern)
            matches = _pattern_inputs(pattern, ni, pw, errors)
            if matches is None:
                continue
            word = _parse_entry(layer, entry, rows.at(pattern), errors)
            if word is None:
                continue
            for i in matches:
                if i in assigned and assigned[i][0] != word:
                    errors.append(pw.error(f"conflicts with the entry at line {assigned[i][1].line} for inputs "
                                           f"{_bits(i, ni, '')}", str(pattern)))
                    break
                assigned[i] = (word, pw)
        missing = [i for i in range(1 << ni) if i not in assigned]
        if missing and not any(e.line == kw.line for e in errors):
            shown = ", ".join(_bits(i, ni, "") for i in missing[:4]) + (" ..." if len(missing) > 4 else "")
            errors.append(kw.error(f"no entry for inputs {shown} (add them or an 'any' row)", str(state_key)))
        for i, (word, _) in assigned.items():
            words[layer.address(state_key, i)] = word
    listed = {k for k in table if isinstance(k, int) and not isinstance(k, bool)}
    absent = [s for s in range(layer.n_states) if s not in listed]
    if absent:
        errors.append(table.where.error(
            f"the table has no rows for state(s) {', '.join(map(str, absent[:8]))}: it does not match the "
            f"declared {layer.n_states} states", "table"))
    layer.words = words


def _pattern_inputs(pattern: Any, ni: int, where: Where, errors: list[SpecError]) -> list[int] | None:
    if pattern == "any":
        return list(range(1 << ni))
    if not isinstance(pattern, str):
        errors.append(where.error(f"input pattern must be a quoted bit string of {ni} characters "
                                  f"(0, 1, or - for either) or 'any'; YAML read {pattern!r}", str(pattern)))
        return None
    p = pattern.replace(" ", "")
    if len(p) != ni or any(c not in "01-x" for c in p):
        errors.append(where.error(f"input pattern must have {ni} characters of 0, 1 or - (got {pattern!r}); "
                                  f"the table does not match the declared inputs", pattern))
        return None
    out = []
    for i in range(1 << ni):
        bits = format(i, f"0{ni}b") if ni else ""
        if all(c in "-x" or c == b for c, b in zip(p, bits)):
            out.append(i)
    return out


def _parse_entry(layer: TableLayer, entry: Any, where: Where, errors: list[SpecError]) -> int | None:
    if not isinstance(entry, YMap):
        errors.append(where.error("an entry must be a mapping like {next: 0, dir: forward, mag: 15}"))
        return None
    names = {f.name for f in layer.fields}
    ok = True
    for key in entry:
        if key not in names | {"next"} | ({"valid"} if layer.valid == "stored" else set()):
            errors.append(entry.key_at(key).error(
                f"unknown key (expected next, {', '.join(sorted(names))}"
                + (", valid" if layer.valid == "stored" else "") + ")", str(key)))
            ok = False
    nxt = entry.get("next")
    if isinstance(nxt, bool) or not isinstance(nxt, int):
        errors.append(entry.at("next").error("next must be a state number", "next"))
        return None
    if not 0 <= nxt < layer.n_states:
        errors.append(entry.at("next").error(f"next state {nxt} is outside 0..{layer.n_states - 1}", "next"))
        return None
    values = {}
    for f in layer.fields:
        if f.name not in entry:
            errors.append(entry.where.error(f"missing field {f.name!r}", f.name))
            ok = False
            continue
        try:
            values[f.name] = f.encode(entry[f.name])
        except ValueError as exc:
            errors.append(entry.at(f.name).error(str(exc), f.name))
            ok = False
    valid = entry.get("valid", True)
    if not isinstance(valid, bool):
        errors.append(entry.at("valid").error("valid must be true or false", "valid"))
        ok = False
    return layer.make_word(nxt, values, bool(valid)) if ok else None


def load_layer(path: str | os.PathLike, name: str | None = None) -> TableLayer:
    return parse_layer(load_file(path), str(path), name)
