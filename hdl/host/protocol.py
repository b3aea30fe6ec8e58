"""The table loader's wire protocol, and :class:`LoaderModel`, the reference model of the gateware.

A frame is six bytes, sent 8N1 over a UART::

    layer id | address (2 bytes, big-endian) | word (2 bytes, big-endian) | CRC-8

The CRC is CRC-8 with polynomial x^8 + x^2 + x + 1 (0x07), initial value 0, no
reflection, over the five bytes before it. The design answers every complete frame with
one byte: ``ACK`` once the word is written, ``NAK`` when the CRC is wrong, the layer,
address or word does not exist in it, or the word is one the model cannot hold (nothing
is written then, and the old word stays). A word the model can hold is canonical: its
valid bit is 1, or it is 0 with all-zero data in a ``valid: stored`` layer (an invalid
message carries zero data, and a ``valid: always`` layer always speaks), exactly the
words :func:`hardware_words` gives.

Layer ids count the stack's layers in declaration order. Addresses are the table's
(``state ‖ inputs``); words are the hardware word: ``next state ‖ data ‖ valid``, where
valid is the stored bit of a ``valid: stored`` layer and 1 for a ``valid: always`` one.
Layer id ``CONTROL`` (0xFF), address 0 is the run control: word 1 holds the stack in
reset (halt), word 0 lets it run from reset. Layer id ``CHECK`` (0xFE) asks, without
writing anything, whether the design has the stack's geometry: address ``COUNT``
(0xFFFF) with word N is acknowledged when the design has N layers, address i with word
``address bits << 8 | always << 7 | word bits`` when its layer i has that table size,
word width and valid mode (``always`` is 1 for a ``valid: always`` layer).

Framing: the receiver counts six bytes to a frame and starts the next frame after it,
ACK or NAK alike, so a corrupted byte costs one frame. A lost or extra byte shifts the
boundary, and then frames are NAK'd until a pause longer than ``GAP_BITS`` bit times,
which drops the bytes of a frame received so far. So the rule for a host: after a NAK
(or no answer), stay silent for at least ``GAP_BITS`` bit times, then send the frame again.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

__all__ = [
    "ACK",
    "CHECK",
    "CONTROL",
    "COUNT",
    "FRAME_BYTES",
    "GAP_BITS",
    "NAK",
    "LayerGeometry",
    "LoaderModel",
    "check_frames",
    "control_frame",
    "crc8",
    "frame",
    "geometry_of",
    "hardware_words",
    "stack_frames",
]

ACK = 0x06
NAK = 0x15
CONTROL = 0xFF
CHECK = 0xFE
COUNT = 0xFFFF
FRAME_BYTES = 6
GAP_BITS = 40  # four byte times of silence inside a frame restart it
POLY = 0x07
MAX_WORD_BITS = 16
MAX_ADDRESS_BITS = 16


def crc8(data: Iterable[int], crc: int = 0) -> int:
    """CRC-8/SMBUS (poly 0x07, init 0) of ``data``: ``crc8(b"123456789") == 0xF4``."""
    for byte in data:
        crc ^= byte & 0xFF
        for _ in range(8):
            crc = ((crc << 1) ^ POLY) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc


def frame(layer: int, address: int, word: int) -> bytes:
    """One write frame, CRC included."""
    if not (0 <= layer <= 0xFF and 0 <= address < 1 << 16 and 0 <= word < 1 << 16):
        raise ValueError(f"frame fields out of range: layer {layer}, address {address}, word {word}")
    body = bytes([layer, address >> 8, address & 0xFF, word >> 8, word & 0xFF])
    return body + bytes([crc8(body)])


def control_frame(halt: bool) -> bytes:
    return frame(CONTROL, 0, int(bool(halt)))


def check_frames(stack) -> list[bytes]:
    """The geometry questions for ``stack``: its layer count, then each layer's size."""
    geometry = geometry_of(stack)
    return [frame(CHECK, COUNT, len(geometry))] + [frame(CHECK, i, g.check_word) for i, g in enumerate(geometry)]


@dataclass(frozen=True)
class LayerGeometry:
    """What the loader knows of one layer memory: its name, words and word width."""

    name: str
    n_words: int
    word_bits: int
    data_bits: int  # the data field between the next state (above) and the valid bit (bit 0)
    always_valid: bool  # a ``valid: always`` layer: its words' valid bit must be 1

    @property
    def address_bits(self) -> int:
        return self.n_words.bit_length() - 1

    @property
    def check_word(self) -> int:
        """The word a ``CHECK`` frame carries for this layer: address bits ‖ always ‖ word bits."""
        return (self.address_bits << 8) | (int(self.always_valid) << 7) | self.word_bits

    def holds(self, word: int) -> bool:
        """``word`` fits this layer and is canonical (see the module docstring)."""
        if not 0 <= word < 1 << self.word_bits:
            return False
        return bool(word & 1) or (not self.always_valid and (word >> 1) & ((1 << self.data_bits) - 1) == 0)


def geometry_of(stack) -> list[LayerGeometry]:
    """The loader's view of a stack's layers (declaration order = layer id)."""
    out = []
    for name, lay in stack.layers.items():
        g = LayerGeometry(name, lay.n_words, lay.n_state_bits + lay.data_bits + 1, lay.data_bits, lay.valid == "always")
        if g.word_bits > MAX_WORD_BITS or lay.n_address_bits > MAX_ADDRESS_BITS:
            raise ValueError(
                f"layer {name}: {g.word_bits}-bit words at {lay.n_address_bits} address bits do not "
                f"fit the loader's frame ({MAX_WORD_BITS}-bit words, {MAX_ADDRESS_BITS}-bit addresses)"
            )
        out.append(g)
    if len(out) >= CHECK:
        raise ValueError(f"{len(out)} layers: the loader addresses at most {CHECK}")
    return out


def hardware_words(layer) -> list[int]:
    """A layer's table as the hardware stores it (next ‖ data ‖ valid; invalid data cleared)."""
    import numpy as np

    nxt, data, valid = layer.decoded()
    return [int(w) for w in (((np.asarray(nxt) << layer.data_bits) | np.asarray(data)) << 1) | np.asarray(valid)]


def stack_frames(stack) -> list[bytes]:
    """Every word of every layer of ``stack`` as frames, layer by layer in address order."""
    geometry_of(stack)
    return [frame(i, a, w) for i, lay in enumerate(stack.layers.values()) for a, w in enumerate(hardware_words(lay))]


class LoaderModel:
    """The loader gateware in plain Python: bytes in, answer bytes out, memories and halt flag.

    ``memories[i]`` is layer ``i``'s table in hardware words (``initial`` or zeros).
    :meth:`feed` takes one received byte and returns the answer (``b""`` until a frame
    is complete); :meth:`gap` is a pause longer than ``GAP_BITS`` bit times.
    """

    def __init__(self, layers: Sequence[LayerGeometry], initial: Sequence[Sequence[int]] | None = None):
        self.layers = list(layers)
        self.memories = [
            list(initial[i]) if initial is not None else [0] * g.n_words for i, g in enumerate(self.layers)
        ]
        self.halt = False
        self._buf: list[int] = []
        self.frames = self.acks = self.naks = 0

    def gap(self) -> None:
        self._buf = []

    def feed(self, byte: int) -> bytes:
        self._buf.append(byte & 0xFF)
        if len(self._buf) < FRAME_BYTES:
            return b""
        body, crc, self._buf = self._buf[:5], self._buf[5], []
        self.frames += 1
        layer, address, word = body[0], (body[1] << 8) | body[2], (body[3] << 8) | body[4]
        ok = crc8(body) == crc
        if ok and layer == CONTROL:
            ok = address == 0 and word <= 1
            if ok:
                self.halt = bool(word)
        elif ok and layer == CHECK:
            ok = (
                (word == len(self.layers))
                if address == COUNT
                else (address < len(self.layers) and word == self.layers[address].check_word)
            )
        elif ok:
            ok = layer < len(self.layers) and address < self.layers[layer].n_words and self.layers[layer].holds(word)
            if ok:
                self.memories[layer][address] = word
        if ok:
            self.acks += 1
            return bytes([ACK])
        self.naks += 1
        return bytes([NAK])

    def feed_all(self, data: bytes) -> bytes:
        return b"".join(self.feed(b) for b in data)
