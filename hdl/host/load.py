"""``subsume load``: send a stack's tables to a running ``--rom ram`` design (pyserial).

The port is anything :func:`serial.serial_for_url` opens: a device (``/dev/ttyUSB1``,
the iCEBreaker's second FTDI channel) or ``socket://HOST:PORT``. The host first asks the design
whether it has the stack's geometry (layer count, each table's size and word width) and
stops with an error if not; then it holds the stack in reset (halt), sends every word of every
layer as one frame and waits for its
answer, sends a frame again after a ``NAK`` or a silence (after a pause that makes the
loader drop any half frame), and finally lets the stack run from reset with the new
tables. The design must have been built from a stack of the same geometry (layers in
the same order, same states, inputs, fields and valid mode): loading changes tables,
not wiring, which is what an evolved champion differs in.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from subsume.errors import MissingExtra, UserError
from subsume.hdl.host.protocol import (
    ACK,
    GAP_BITS,
    NAK,
    check_frames,
    control_frame,
    geometry_of,
    stack_frames,
)
from subsume.stack import Stack

__all__ = ["LoadReport", "load_tables", "open_port"]


@dataclass
class LoadReport:
    frames: int  # frames acknowledged (tables + the two control frames)
    words: int  # table words written
    retries: int  # frames sent again after a NAK or no answer
    seconds: float


def open_port(url: str, baud: int, timeout: float):
    try:
        import serial
    except ImportError:
        raise MissingExtra("subsume load needs pyserial: pip install 'subsume-afsm[hdl]'") from None
    try:
        return serial.serial_for_url(url, baudrate=baud, timeout=timeout)
    except (serial.SerialException, ValueError, OSError) as exc:
        raise UserError(f"cannot open {url}: {exc}") from None


def _send(port, data: bytes, retries: int, gap: float, what: str, refused: str | None = None) -> int:
    """One frame until it is acknowledged; returns how many times it was sent again.

    ``refused`` is the error when every try got a NAK (default: a generic one).
    """
    for attempt in range(retries + 1):
        port.write(data)
        port.flush()
        answer = port.read(1)
        if answer == bytes([ACK]):
            return attempt
        # NAK, silence or a stray byte: let the loader drop any half frame, forget what
        # came in, and send the frame again
        time.sleep(gap)
        port.reset_input_buffer()
    if answer == bytes([NAK]) and refused:
        raise UserError(refused)
    last = {b"": "no answer", bytes([NAK]): "NAK (refused)"}.get(answer, f"unexpected byte {answer.hex()}")
    raise UserError(
        f"{what}: {last} after {retries + 1} tries; is the design built with --rom ram from a stack of "
        f"this geometry, and is the port and baud rate right?"
    )


def load_tables(
    stack: Stack,
    port_url: str,
    *,
    baud: int = 115200,
    timeout: float = 0.5,
    retries: int = 3,
    progress: Callable[[int, int], None] | None = None,
    port=None,
) -> LoadReport:
    """Send every table word of ``stack`` through ``port_url``; raises UserError when the design refuses."""
    try:
        geometry_of(stack)
    except ValueError as exc:
        raise UserError(str(exc)) from None
    frames = stack_frames(stack)
    gap = max(0.01, 2 * GAP_BITS / baud)
    t0 = time.monotonic()
    own = port is None
    port = open_port(port_url, baud, timeout) if own else port
    retried = 0
    geometry = geometry_of(stack)
    try:
        # the design's geometry first: nothing is halted or written if it is not this stack's
        checks = check_frames(stack)
        retried += _send(
            port,
            checks[0],
            retries,
            gap,
            "layer count",
            f"the design does not have {len(geometry)} layers: build it with --rom ram from a stack "
            f"of {stack.name}'s geometry",
        )
        for g, f in zip(geometry, checks[1:]):
            retried += _send(
                port,
                f,
                retries,
                gap,
                f"layer {g.name}",
                f"the design's layer {g.name} is not a table of {g.n_words} words x {g.word_bits} bits "
                f"(hardware word): build it with --rom ram from a stack of {stack.name}'s geometry",
            )
        retried += _send(port, control_frame(True), retries, gap, "halt")
        for i, f in enumerate(frames):
            retried += _send(port, f, retries, gap, f"layer {f[0]} address {(f[1] << 8) | f[2]}")
            if progress:
                progress(i + 1, len(frames))
        retried += _send(port, control_frame(False), retries, gap, "release")
    finally:
        if own:
            port.close()
    return LoadReport(
        frames=len(frames) + len(checks) + 2, words=len(frames), retries=retried, seconds=time.monotonic() - t0
    )
