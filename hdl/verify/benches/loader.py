"""Load a stack's tables through the UART (cocotbext-uart), then run a whole episode with the
loaded design in the simulator's loop, beside the Python tick engine.

Environment: ``SUBSUME_LOAD`` (a JSON file: stack, world, robot, start, seed, max_steps,
noise, divisor, clk_ns, initial — the hardware words the design was built with) and
``SUBSUME_RESULT``.

The clock runs freely (the UART needs it). First, frames go in one at a time, each answer
byte compared with :class:`subsume.hdl.host.protocol.LoaderModel` fed the same bytes: a frame with a
bad CRC and one for a layer that does not exist (both refused), the geometry questions
(``check_frames``), halt, every word of the
stack, release. Then an episode as in the closed-loop bench: a reset edge, and per step
the sensor bits set half a cycle before a rising edge and the motor ports read half a cycle
after it.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, First, RisingEdge, Timer
from cocotbext.uart import UartSink, UartSource

from subsume.hdl.host.protocol import (
    LoaderModel,
    check_frames,
    control_frame,
    frame,
    geometry_of,
    stack_frames,
)
from subsume.hdl.verify.benches.episode import side_by_side
from subsume.stack_spec import load_stack


async def _answer(sink: UartSink, timeout_ns: int) -> bytes:
    read = cocotb.start_soon(sink.read(1))
    await First(read, Timer(timeout_ns, "ns"))
    if not read.done():
        read.cancel()
        return b""
    return bytes(read.result())


@cocotb.test()
async def load_then_episode(dut) -> None:
    cfg = json.loads(Path(os.environ["SUBSUME_LOAD"]).read_text())
    stack = load_stack(cfg["stack"])
    geometry = geometry_of(stack)
    bit_ns = cfg["divisor"] * cfg["clk_ns"]
    baud = 1e9 / bit_ns
    dut.uart_rx.value = 1
    dut.rst.value = 1
    sensors = {s: dut[s] for s in stack.sensors}
    for h in sensors.values():
        h.value = 0
    Clock(dut.clk, cfg["clk_ns"], unit="ns").start()
    source = UartSource(dut.uart_rx, baud=baud, bits=8)
    sink = UartSink(dut.uart_tx, baud=baud, bits=8)
    for _ in range(3):
        await RisingEdge(dut.clk)
    await FallingEdge(dut.clk)
    dut.rst.value = 0

    model = LoaderModel(geometry, cfg["initial"])
    bad = bytearray(frame(0, 1, 1))
    bad[-1] ^= 0x5A
    frames = [
        bytes(bad),
        frame(len(geometry), 0, 1),
        *check_frames(stack),
        control_frame(True),
        *stack_frames(stack),
        control_frame(False),
    ]
    answers, mismatches, halted_while_loading = [], [], True
    for i, f in enumerate(frames):
        await source.write(f)
        await source.wait()
        got = await _answer(sink, 40 * bit_ns)
        want = model.feed_all(f)
        answers.append(got.hex())
        if got != want:
            mismatches.append({"frame": i, "sent": f.hex(), "hw": got.hex(), "model": want.hex()})
        if 2 + len(geometry) + 1 <= i < len(frames) - 1:
            halted_while_loading &= int(dut.loader_halt.value) == 1

    await FallingEdge(dut.clk)
    dut.rst.value = 1
    await RisingEdge(dut.clk)
    await FallingEdge(dut.clk)
    dut.rst.value = 0

    async def edge() -> None:
        await RisingEdge(dut.clk)
        await FallingEdge(dut.clk)

    episode = await side_by_side(dut, stack, cfg, edge)
    result = {
        "frames": len(frames),
        "answers": answers,
        "answer_mismatches": mismatches,
        "model_acks": model.acks,
        "model_naks": model.naks,
        "halted_while_loading": halted_while_loading,
        "memories_equal_stack": model.memories == [list(m) for m in _stack_words(stack)],
        **episode,
    }
    Path(os.environ["SUBSUME_RESULT"]).write_text(json.dumps(result))
    assert not mismatches, f"loader answers differ from the model: {mismatches[:3]}"
    assert episode["first_difference"] is None, f"loaded design and Machine diverge: {episode['first_difference']}"


def _stack_words(stack):
    from subsume.hdl.host.protocol import hardware_words

    return [hardware_words(lay) for lay in stack.layers.values()]
