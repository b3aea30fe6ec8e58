"""Table layers: the paper's "addressing by trajectory" state machine.

A layer is a memory addressed by ``present state ‖ inputs`` whose words hold
``next state ‖ output fields [‖ valid]``. Everything the simulator, the GA and the
hardware do with a layer goes through the word layout defined here.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from subsume.atomic import atomic_write
from subsume.spec import MAX_ADDRESS_BITS

__all__ = [
    "DIRECTIONS",
    "Field",
    "MOTOR_FIELDS",
    "SpecDumper",
    "TableLayer",
    "VALID_MODES",
    "bit_string",
    "fields_width",
    "pack_fields",
    "state_bits",
    "unpack_fields",
]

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
            raise ValueError(
                f"unknown value {value!r} for field {self.name!r}"
                + (f" (one of {', '.join(n for n, _ in self.values)})" if self.values else "")
            )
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


@dataclass(frozen=True, eq=False)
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
    words: np.ndarray = field(default=None)  # type: ignore[arg-type]  # None: all zero, made an array in __post_init__
    notes: str = ""
    source: str | None = None

    def __post_init__(self) -> None:
        if self.valid not in VALID_MODES:
            raise ValueError(f"valid must be one of {VALID_MODES}")
        if self.n_address_bits > MAX_ADDRESS_BITS:
            raise ValueError(f"layer {self.name}: {self.n_address_bits} address bits, at most {MAX_ADDRESS_BITS}")
        words = np.zeros(self.n_words, dtype=np.int64) if self.words is None else np.array(self.words, dtype=np.int64)
        if words.shape != (self.n_words,):
            raise ValueError(f"layer {self.name}: {words.shape[0]} words, geometry needs {self.n_words}")
        words.flags.writeable = False  # a layer is a value: change it with with_words()
        object.__setattr__(self, "inputs", tuple((str(n), int(w)) for n, w in self.inputs))
        object.__setattr__(self, "fields", tuple(self.fields))
        object.__setattr__(self, "words", words)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, TableLayer):
            return NotImplemented
        return (self.name, self.n_states, self.inputs, self.fields, self.valid, self.notes) == (
            other.name,
            other.n_states,
            other.inputs,
            other.fields,
            other.valid,
            other.notes,
        ) and np.array_equal(self.words, other.words)

    __hash__ = None  # type: ignore[assignment]  # unhashable on purpose: it holds an array

    def same_geometry(self, other: TableLayer) -> bool:
        """Same states, inputs, output fields and valid mode: the tables are interchangeable."""
        return (self.n_states, self.inputs, self.fields, self.valid) == (
            other.n_states,
            other.inputs,
            other.fields,
            other.valid,
        )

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

    def address(self, state: Any, inputs: Any) -> Any:
        """The memory address of ``state ‖ inputs`` (ints or int arrays)."""
        return (state << self.n_input_bits) | inputs

    def pack_inputs(self, values: Iterable[Any]) -> Any:
        """The input bits from one value per declared input, first input most significant.

        Works on ints and on int arrays alike; each value is masked to its input's width.
        """
        packed: Any = 0
        for (_, width), v in zip(self.inputs, values, strict=True):
            packed = (packed << width) | (v & ((1 << width) - 1))
        return packed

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

    def with_words(self, words: np.ndarray | Sequence[int]) -> TableLayer:
        """The same layer with another table of the same geometry."""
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
        return (
            f"{self.name}: {self.n_states} states (N_b={self.n_state_bits}), inputs {ins} "
            f"(N_i={self.n_input_bits}), outputs {outs}; memory {self.n_words} words x "
            f"{self.word_bits} bits = {self.memory_bits} bits"
        )

    def memory_image(self, states: Iterable[int] | None = None) -> str:
        """The memory as a text table in the layout of the paper's Table I."""
        nb, ni = self.n_state_bits, self.n_input_bits
        in_names = " ".join(n for n, _ in self.inputs)
        field_heads = [f.name.upper() for f in self.fields] + (["V"] if self.valid == "stored" else [])
        head_addr = f"{'STATE':<{max(5, 2 * nb)}} {in_names:<{max(len(in_names), 2 * ni)}}"
        lines = [
            f"{head_addr} | {'NEXT':<{max(4, 2 * nb)}} "
            + " ".join(f"{h:<{max(len(h), 2 * w)}}" for h, w in zip(field_heads, self._field_widths()))
        ]
        lines.append("-" * len(lines[0]))
        for state in range(self.n_states) if states is None else states:
            for inputs in range(1 << ni):
                nxt, values, valid = self.entry(state, inputs)
                cols = [values[f.name] for f in self.fields] + ([int(valid)] if self.valid == "stored" else [])
                addr = (
                    f"{bit_string(state, nb):<{max(5, 2 * nb)}} {bit_string(inputs, ni):<{max(len(in_names), 2 * ni)}}"
                )
                body = " ".join(
                    f"{bit_string(v, w):<{max(len(h), 2 * w)}}"
                    for v, w, h in zip(cols, self._field_widths(), field_heads)
                )
                lines.append(f"{addr} | {bit_string(nxt, nb):<{max(4, 2 * nb)}} {body}")
        return "\n".join(lines)

    def _field_widths(self) -> list[int]:
        return [f.width for f in self.fields] + ([1] if self.valid == "stored" else [])

    # YAML -------------------------------------------------------------------------
    def to_dict(self) -> dict:
        """The layer in its editable form: rows per state, 'any' where inputs do not matter."""
        ni = self.n_input_bits
        table: dict = {}
        for state in range(self.n_states):
            entries = [self._entry_dict(state, i) for i in range(1 << ni)]
            if all(e == entries[0] for e in entries):
                table[state] = {"any": entries[0]}
            else:
                table[state] = {bit_string(i, ni, sep=""): e for i, e in enumerate(entries)}
        out: dict = {
            "layer": self.name,
            "states": self.n_states,
            "inputs": [n if w == 1 else {n: w} for n, w in self.inputs],
        }
        if self.fields != MOTOR_FIELDS:
            out["outputs"] = {
                f.name: ({"width": f.width, "values": dict(f.values)} if f.values else f.width) for f in self.fields
            }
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
        return yaml.dump(self.to_dict(), Dumper=SpecDumper, sort_keys=False, width=100)

    def save(self, path: str | os.PathLike) -> Path:
        return atomic_write(path, self.to_yaml())


def bit_string(value: int, width: int, sep: str = " ") -> str:
    """``value`` as ``width`` binary digits, most significant first, joined by ``sep`` (``-`` for width 0)."""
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
