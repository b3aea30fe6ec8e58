"""A whole episode with the emitted Verilog in the loop: laser -> input bits -> design ->
motor command -> motion, beside the same episode driven by the Python tick engine.

Environment: ``SUBSUME_LOOP`` (a JSON file: stack, world, robot, start, seed, max_steps,
noise) and ``SUBSUME_RESULT`` (where the two trajectories and the comparison go).

After a reset edge, :func:`subsume.hdl.verify.benches.episode.side_by_side` runs the episode with
one rising clock edge per decision.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import cocotb
from cocotb.triggers import Timer

from subsume.hdl.verify.benches.episode import side_by_side
from subsume.stack_spec import load_stack


async def _edge(dut) -> None:
    await Timer(5, "ns")
    dut.clk.value = 1
    await Timer(5, "ns")
    dut.clk.value = 0


@cocotb.test()
async def episode(dut) -> None:
    cfg = json.loads(Path(os.environ["SUBSUME_LOOP"]).read_text())
    stack = load_stack(cfg["stack"])
    dut.clk.value = 0
    dut.rst.value = 1
    for s in stack.sensors:
        dut[s].value = 0
    await _edge(dut)
    dut.rst.value = 0
    result = await side_by_side(dut, stack, cfg, lambda: _edge(dut))
    Path(os.environ["SUBSUME_RESULT"]).write_text(json.dumps(result))
    assert result["first_difference"] is None, f"hardware and Machine diverge: {result['first_difference']}"
