"""A layer's table as a bit chromosome (paper §III.1), and back.

The chromosome is one segment per memory word of a *reachable* state (addresses
``0 .. n_states·2^N_i − 1``, in address order); a segment is that word's genes, most
significant bit first: next state (N_b bits), then each output field in declared order,
then the stored valid bit. With no constraints the segment is exactly the memory word,
so the paper's 8-state, 4-input layer is 128 segments × 9 bits = 1152 bits.

Constraints from the evolve config narrow what a gene may hold:

* ``fixed: {field: value}`` — the field takes no bits; every word gets that value;
* ``allowed: {field: [values]}`` (``directions:`` is sugar for ``allowed: {dir: ...}``) — the
  gene is an index into the allowed list, ``ceil(log2 len)`` bits;
* ``range: {field: [lo, hi]}`` (``magnitude:`` is sugar for ``range: {mag: ...}``) — the
  gene is an offset from ``lo``.

When a gene's value count is not a power of two some codes are out of range; they
decode modulo the count, and :meth:`Encoding.canonical` rewrites them to the in-range
code, so ``encode(decode(c)) == canonical(c)`` for every bit string and
``decode(encode(t)) == t`` for every table that meets the constraints.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from subsume.layer import Field, TableLayer

__all__ = ["RANDOM_STREAM", "Constraints", "Encoding", "Gene", "random_layer"]


@dataclass(frozen=True)
class Gene:
    """One gene of a segment: ``bits`` bits whose code ``k`` means ``values[k % len(values)]``."""

    name: str
    bits: int
    values: tuple[int, ...]

    @property
    def lut(self) -> np.ndarray:
        """code -> value for every code the gene's bits can spell."""
        return np.array([self.values[k % len(self.values)] for k in range(1 << self.bits)], dtype=np.int64)


@dataclass(frozen=True)
class Constraints:
    """What the evolved words may contain: fixed fields, allowed values, value ranges."""

    fixed: tuple[tuple[str, int], ...] = ()
    allowed: tuple[tuple[str, tuple[int, ...]], ...] = ()

    @staticmethod
    def build(
        fields: Sequence[Field],
        valid_stored: bool,
        fixed: Mapping[str, Any] | None = None,
        allowed: Mapping[str, Sequence[Any]] | None = None,
        ranges: Mapping[str, Sequence[int]] | None = None,
    ) -> Constraints:
        """Resolve value names (``forward``) and ranges into plain numbers; raises ValueError."""
        by_name = {f.name: f for f in fields}
        if valid_stored:
            by_name["valid"] = Field("valid", 1)
        out_fixed: dict[str, int] = {}
        out_allowed: dict[str, tuple[int, ...]] = {}
        for name, value in (fixed or {}).items():
            f = _field(by_name, name)
            out_fixed[name] = int(value) if name == "valid" and isinstance(value, bool) else f.encode(value)
        for name, values in (allowed or {}).items():
            f = _field(by_name, name)
            nums = sorted({int(v) if name == "valid" and isinstance(v, bool) else f.encode(v) for v in values})
            if not nums:
                raise ValueError(f"allowed values for {name!r} are empty")
            out_allowed[name] = tuple(nums)
        for name, bounds in (ranges or {}).items():
            f = _field(by_name, name)
            if len(bounds) != 2:
                raise ValueError(f"range for {name!r} must be [lo, hi]")
            lo, hi = (f.encode(int(b)) for b in bounds)
            if lo > hi:
                raise ValueError(f"range for {name!r}: lo {lo} > hi {hi}")
            span = tuple(range(lo, hi + 1))
            if name in out_allowed:  # both given: the intersection
                span = tuple(v for v in span if v in out_allowed[name])
                if not span:
                    raise ValueError(f"allowed values and range for {name!r} do not overlap")
            out_allowed[name] = span
        both = set(out_fixed) & set(out_allowed)
        if both:
            raise ValueError(f"field(s) {', '.join(sorted(both))} are both fixed and constrained")
        return Constraints(tuple(sorted(out_fixed.items())), tuple(sorted(out_allowed.items())))


def _field(by_name: Mapping[str, Field], name: str) -> Field:
    if name not in by_name:
        raise ValueError(f"no output field {name!r} (the layer has {', '.join(by_name) or 'none'})")
    return by_name[name]


class Encoding:
    """Bit chromosome <-> table words for one layer geometry under constraints."""

    def __init__(self, layer: TableLayer, constraints: Constraints | None = None):
        self.layer = layer
        self.constraints = constraints or Constraints()
        fixed = dict(self.constraints.fixed)
        allowed = dict(self.constraints.allowed)
        slots: list[tuple[str, int]] = [("next", layer.n_state_bits)]
        slots += [(f.name, f.width) for f in layer.fields]
        if layer.valid == "stored":
            slots.append(("valid", 1))
        self.slots = tuple(slots)  # word layout, most significant first
        genes: list[Gene] = []
        self.fixed_word = 0  # the bits every word carries from fixed fields
        shift = sum(w for _, w in slots)
        self._slot_shift: dict[str, int] = {}
        for name, width in slots:
            shift -= width
            self._slot_shift[name] = shift
            if name == "next":
                values = tuple(range(layer.n_states))
            elif name in fixed:
                self.fixed_word |= fixed[name] << shift
                continue
            else:
                values = allowed.get(name, tuple(range(1 << width)))
            genes.append(Gene(name, math.ceil(math.log2(len(values))) if len(values) > 1 else 0, values))
        self.genes = tuple(g for g in genes if g.bits > 0)
        # a gene with a single allowed value carries no bits: it behaves as fixed
        for g in genes:
            if g.bits == 0:
                self.fixed_word |= g.values[0] << self._slot_shift[g.name]
        self._slot_width = dict(slots)
        self.segment_bits = sum(g.bits for g in self.genes)
        self.n_segments = layer.n_states << layer.n_input_bits
        self.length = self.segment_bits * self.n_segments
        self._luts = [g.lut for g in self.genes]
        self._inverse = []
        for g in self.genes:
            inv = {v: k for k, v in enumerate(g.values)}
            self._inverse.append(inv)

    def describe(self) -> str:
        parts = " + ".join(f"{g.name}[{g.bits}]" for g in self.genes) or "nothing"
        fixed = ", ".join(f"{n}={v}" for n, v in self.constraints.fixed)
        return f"{self.n_segments} segments x {self.segment_bits} bits ({parts}) = {self.length} bits" + (
            f"; fixed {fixed}" if fixed else ""
        )

    # decoding --------------------------------------------------------------------------
    def codes(self, chromosomes: np.ndarray) -> list[np.ndarray]:
        """Each gene's code, shape (..., n_segments), from bit chromosomes (..., length)."""
        bits = np.asarray(chromosomes, dtype=np.int64)
        seg = bits.reshape(bits.shape[:-1] + (self.n_segments, self.segment_bits))
        out, off = [], 0
        for g in self.genes:
            weights = 1 << np.arange(g.bits - 1, -1, -1, dtype=np.int64)
            out.append(seg[..., off : off + g.bits] @ weights)
            off += g.bits
        return out

    def decode(self, chromosomes: np.ndarray) -> np.ndarray:
        """Table words (..., n_words) for bit chromosomes (..., length); unreachable states hold 0."""
        chromosomes = np.asarray(chromosomes)
        if chromosomes.shape[-1] != self.length:
            raise ValueError(f"chromosome of {chromosomes.shape[-1]} bits, encoding needs {self.length}")
        words = np.full(chromosomes.shape[:-1] + (self.n_segments,), self.fixed_word, dtype=np.int64)
        for g, lut, code in zip(self.genes, self._luts, self.codes(chromosomes)):
            words |= lut[code] << self._slot_shift[g.name]
        full = np.zeros(chromosomes.shape[:-1] + (self.layer.n_words,), dtype=np.int64)
        full[..., : self.n_segments] = words
        return full

    def decode_layer(self, chromosome: np.ndarray, name: str | None = None, notes: str = "") -> TableLayer:
        """The layer of one chromosome (named ``name`` and with ``notes``, when given)."""
        layer = self.layer.with_words(self.decode(chromosome))
        if name:
            layer = replace(layer, name=name)
        return replace(layer, notes=notes) if notes else layer

    # encoding --------------------------------------------------------------------------
    def encode(self, words: np.ndarray) -> np.ndarray:
        """Bit chromosome (..., length) uint8 for table words (..., n_words); ValueError if a word
        breaks a constraint (a fixed field with another value, a value not allowed)."""
        words = np.asarray(words, dtype=np.int64)
        if words.shape[-1] != self.layer.n_words:
            raise ValueError(f"table of {words.shape[-1]} words, layer needs {self.layer.n_words}")
        reach = words[..., : self.n_segments]
        for name, value in self.constraints.fixed:
            got = (reach >> self._slot_shift[name]) & ((1 << self._slot_width[name]) - 1)
            if np.any(got != value):
                raise ValueError(f"field {name!r} is fixed to {value} but the table holds other values")
        ns = (reach >> self._slot_shift["next"]) & ((1 << self._slot_width["next"]) - 1)
        if np.any(ns >= self.layer.n_states):
            raise ValueError("a next state is outside the layer's states")
        bits = np.zeros(reach.shape + (self.segment_bits,), dtype=np.uint8)
        off = 0
        for g, inv in zip(self.genes, self._inverse):
            values = (reach >> self._slot_shift[g.name]) & ((1 << self._slot_width[g.name]) - 1)
            lut = np.full(1 << self._slot_width[g.name], -1, dtype=np.int64)
            for v, k in inv.items():
                lut[v] = k
            code = lut[values]
            if np.any(code < 0):
                bad = sorted(set(values[code < 0].ravel().tolist()))
                raise ValueError(f"field {g.name!r} holds {bad}, not among the allowed {list(g.values)}")
            for b in range(g.bits):
                bits[..., off + b] = (code >> (g.bits - 1 - b)) & 1
            off += g.bits
        return bits.reshape(reach.shape[:-1] + (self.length,))

    def canonical(self, chromosomes: np.ndarray) -> np.ndarray:
        """The same chromosomes with every out-of-range gene code replaced by the code it decodes as."""
        chromosomes = np.array(chromosomes, dtype=np.uint8)
        if all(len(g.values) == 1 << g.bits for g in self.genes):
            return chromosomes
        seg = chromosomes.reshape(chromosomes.shape[:-1] + (self.n_segments, self.segment_bits))
        off = 0
        for g, code in zip(self.genes, self.codes(chromosomes)):
            n = len(g.values)
            if n != 1 << g.bits:
                code = code % n
                for b in range(g.bits):
                    seg[..., off + b] = (code >> (g.bits - 1 - b)) & 1
            off += g.bits
        return chromosomes

    def random(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` chromosomes drawn uniformly over valid tables (each gene uniform over its values)."""
        bits = np.zeros((n, self.n_segments, self.segment_bits), dtype=np.uint8)
        off = 0
        for g in self.genes:
            code = rng.integers(0, len(g.values), size=(n, self.n_segments))
            for b in range(g.bits):
                bits[..., off + b] = (code >> (g.bits - 1 - b)) & 1
            off += g.bits
        return bits.reshape(n, self.length)

    def segment_of(self, address: int) -> slice:
        """The chromosome bits of one memory address (for showing or seeding a word)."""
        return slice(address * self.segment_bits, (address + 1) * self.segment_bits)


RANDOM_STREAM = 0x524E


def random_layer(layer: TableLayer, seed: int) -> TableLayer:
    """``layer`` with a table drawn uniformly over its valid tables from ``seed`` (a baseline row)."""
    enc = Encoding(layer)
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), RANDOM_STREAM]))
    return layer.with_words(enc.decode(enc.random(rng, 1))[0])
