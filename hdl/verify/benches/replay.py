"""Replay test vectors (from :mod:`subsume.hdl.vectors`) on the emitted Verilog of a stack top.

Environment: ``SUBSUME_VECTORS`` (vectors JSON), ``SUBSUME_REGMAP`` (register map from
:func:`subsume.hdl.emit.register_map`), ``SUBSUME_RESULT`` (where to write the mismatch list).

The clock is driven by hand, one tick per loop: with clk low, deposit registers (if the
tick has a deposit), set the sensor inputs and rst; wait 5 ns; raise clk; wait 5 ns so
the combinational outputs settle; read and compare; lower clk.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import cocotb
from cocotb.triggers import Timer


def _int(handle) -> int:
    try:
        return int(handle.value)
    except ValueError:  # X or Z bits
        return -1


@cocotb.test()
async def replay(dut) -> None:
    vec = json.loads(Path(os.environ["SUBSUME_VECTORS"]).read_text())
    regmap = json.loads(Path(os.environ["SUBSUME_REGMAP"]).read_text())
    ins = [dut[n] for n in vec["inputs"]]
    outs = [dut[n] for n in vec["outputs"]]
    sub = {part: dut[name] for part, name in regmap["instances"].items()}
    reads = [sub[inst][regmap["read"][inst][sig]] if regmap["read"][inst][sig] else None for inst, sig in vec["regs"]]
    deposit = {inst: {reg: sub[inst][name] for reg, name in regs.items()} for inst, regs in regmap["deposit"].items()}
    names = vec["outputs"] + [f"{i}.{s}" for i, s in vec["regs"]]
    mismatches: list[dict] = []
    dut.clk.value = 0
    dut.rst.value = 0
    await Timer(1, "ns")
    for k, t in enumerate(vec["ticks"]):
        for inst, regs in t.get("dep", {}).items():
            for reg, value in regs.items():
                deposit[inst][reg].value = value
        for h, v in zip(ins, t["in"]):
            h.value = v
        dut.rst.value = t["rst"]
        await Timer(5, "ns")
        dut.clk.value = 1
        await Timer(5, "ns")
        got = [_int(h) for h in outs] + [(_int(h) if h is not None else 0) for h in reads]
        for name, g, want in zip(names, got, t["out"] + t["regs"]):
            if g != want:
                mismatches.append({"tick": k, "what": name, "expected": want, "got": g})
        dut.clk.value = 0
        if len(mismatches) >= 50:
            break
    Path(os.environ["SUBSUME_RESULT"]).write_text(json.dumps({"ticks": k + 1, "mismatches": mismatches}))
    assert not mismatches, f"{len(mismatches)} mismatches, first: {mismatches[0]}"
