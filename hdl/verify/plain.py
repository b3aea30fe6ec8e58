"""Plain Verilog testbenches for the emitted top: no cocotb, what a new user would write.

:func:`bench_source` turns :class:`~subsume.hdl.verify.vectors.Vectors` (from reset, no deposits)
into one self-checking Verilog module plus two ``$readmemh`` files, and :func:`run_plain`
compiles it with Icarus (``-g2005`` or ``-g2012``) next to the emitted top and runs it.
Per tick the bench applies the sensors and ``rst``, checks that no port and no register
is ``x``/``z``, gives one rising edge, and compares every actuator port and every
observed register (layer state/data/valid, node hold counters, read through
hierarchical names from the register map) with :class:`subsume.engine.Machine`.

Two reset styles, because both are what people write:

* ``"assert"``: ``reg rst;`` set to 1 by an ``initial`` block; checked from the first
  reset edge on;
* ``"init"``: declaration initialisers (``reg rst = 1;``); checked from time 0, before
  any edge, since every register of the design has a defined initial value.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

from subsume.atomic import atomic_write
from subsume.hdl.build.emit import emit, top_name
from subsume.hdl.gateware.names import verilog_name
from subsume.hdl.verify.vectors import Vectors
from subsume.stack import Stack

__all__ = ["GENERATIONS", "STYLES", "PlainResult", "bench_source", "run_bench", "run_plain"]

STYLES = ("assert", "init")
GENERATIONS = ("2005", "2012")
MAX_REPORTS = 20


@dataclass
class PlainResult:
    ticks: int = 0
    errors: int = 0  # compared values that differ from the model
    unknown: int = 0  # checks that saw an x or z bit
    lines: list[str] = field(default_factory=list)  # the bench's own messages
    log: str = ""

    @property
    def passed(self) -> bool:
        return self.ticks > 0 and self.errors == 0 and self.unknown == 0


def _width(v: int) -> int:
    return max(1, int(v).bit_length())


def _observed(stack: Stack, vectors: Vectors, ports: dict, regmap: dict) -> tuple[list, list, list]:
    """(name, Verilog expression, width) of the compared values, and the x-checked registers."""
    comp = [(p, f"dut.{verilog_name(p)}", ports[p][1]) for p in vectors.outputs]
    for inst, sig in vectors.regs:
        if inst in stack.layers:
            lay = stack.layers[inst]
            w = {"state": lay.n_state_bits, "data": lay.data_bits, "valid": 1}[sig]
        else:
            w = _width(stack.nodes[inst].hold)
        name = regmap["read"][inst][sig]
        where = f"dut.{verilog_name(regmap['instances'][inst])}."
        # a register the design does not have (the counter of a hold-0 node) reads as 0
        comp.append((f"{inst}.{sig}", where + verilog_name(name) if name else f"{w}'d0", w))
    hidden = [
        (f"{inst}.{reg}", f"dut.{verilog_name(regmap['instances'][inst])}.{verilog_name(name)}")
        for inst, regs in regmap["deposit"].items()
        for reg, name in regs.items()
    ]
    return comp, hidden, [(s, stack.sensors[s]) for s in vectors.inputs]


def _hexline(values: list[tuple[int, int]]) -> str:
    word = 0
    for v, w in values:
        word = (word << w) | (int(v) & ((1 << w) - 1))
    return f"{word:x}"


def bench_source(
    stack: Stack, vectors: Vectors, ports: dict, regmap: dict, style: str, in_file: str, out_file: str
) -> tuple[str, str, str]:
    """(bench Verilog, input image, expected image) for ``vectors`` on the emitted top."""
    if style not in STYLES:
        raise ValueError(f"style must be one of {STYLES}")
    if any("dep" in t for t in vectors.ticks):
        raise ValueError("a plain bench replays from reset: vectors with deposits need the cocotb bench")
    if not vectors.ticks or not vectors.ticks[0]["rst"]:
        raise ValueError("the vectors must start with a reset tick")
    comp, hidden, sensors = _observed(stack, vectors, ports, regmap)
    iw = 1 + sum(w for _, w in sensors)
    ow = sum(w for _, _, w in comp)
    n = len(vectors.ticks)
    in_img = "".join(
        _hexline([(t["rst"], 1)] + list(zip(t["in"], [w for _, w in sensors]))) + "\n" for t in vectors.ticks
    )
    out_img = "".join(_hexline(list(zip(t["out"] + t["regs"], [w for _, _, w in comp]))) + "\n" for t in vectors.ticks)
    init = style == "init"
    first = vectors.ticks[0]["in"]
    lines = ["`timescale 1ns/1ps", "module tb;"]
    lines.append("  reg clk = 1'b0;" if init else "  reg clk;")
    lines.append("  reg rst = 1'b1;" if init else "  reg rst;")
    for k, ((_s, w), v) in enumerate(zip(sensors, first)):
        lines.append(f"  reg [{w - 1}:0] in{k}" + (f" = {w}'d{v};" if init else ";"))
    lines.append(f"  reg [{iw - 1}:0] vin [0:{n - 1}];")
    lines.append(f"  reg [{ow - 1}:0] vexp [0:{n - 1}];")
    lines.append(f"  wire [{ow - 1}:0] obs = {{{', '.join(e for _, e, _ in comp)}}};")
    lines.append(f"  wire [{len(hidden) + ow - 1}:0] every = {{obs" + "".join(f", {e}" for _, e in hidden) + "};")
    conns = [".clk(clk)", ".rst(rst)"] + [f".{verilog_name(s)}(in{k})" for k, (s, _) in enumerate(sensors)]
    lines.append(f"  {verilog_name(top_name(stack))} dut ({', '.join(conns)});")
    names = [name for name, _, _ in comp]
    lines += [
        "  integer k, errors, unknown, reports;",
        "  task check_known(input integer tick, input integer phase);",
        "    begin",
        "      if (^every === 1'bx) begin",
        "        unknown = unknown + 1;",
        f"        if (reports < {MAX_REPORTS}) begin reports = reports + 1;",
        '          $display("XZ tick %0d phase %0d obs=%b regs=%b", tick, phase, obs, every); end',
        "      end",
        "    end",
        "  endtask",
        "  initial begin",
        f'    $readmemh("{in_file}", vin);',
        f'    $readmemh("{out_file}", vexp);',
        "    errors = 0; unknown = 0; reports = 0;",
    ]
    if not init:
        lines.append("    clk = 1'b0; {rst" + "".join(f", in{k}" for k in range(len(sensors))) + "} = vin[0];")
    else:
        # declaration initialisers only: before any edge the design shows its initial values,
        # which are the reset state, so tick 0's expectation already holds
        lines += [
            "    #1 check_known(-1, 0);",
            "    if (obs !== vexp[0]) begin errors = errors + 1;",
            '      $display("DIFF tick -1 obs=%b exp=%b", obs, vexp[0]); end',
        ]
    lines += [
        f"    for (k = 0; k < {n}; k = k + 1) begin",
        "      {rst" + "".join(f", in{k}" for k in range(len(sensors))) + "} = vin[k];",
        "      #2;",
        "      if (k > 0" + (" || 1" if init else "") + ") check_known(k, 1);",
        "      clk = 1'b1;",
        "      #2;",
        "      check_known(k, 2);",
        "      if (obs !== vexp[k]) begin",
        "        errors = errors + 1;",
        f"        if (reports < {MAX_REPORTS}) begin reports = reports + 1;",
        '          $display("DIFF tick %0d obs=%b exp=%b", k, obs, vexp[k]); end',
        "      end",
        "      #1 clk = 1'b0;",
        "      #1;",
        "    end",
        '    $display("RESULT ticks=%0d errors=%0d unknown=%0d", k, errors, unknown);',
        "    $finish;",
        "  end",
        "endmodule",
        "// compared, most significant first: " + ", ".join(names),
    ]
    return "\n".join(lines) + "\n", in_img, out_img


def run_plain(
    stack: Stack,
    vectors: Vectors,
    work_dir: str | os.PathLike,
    *,
    rom: str = "bram",
    styles: tuple[str, ...] = STYLES,
    generations: tuple[str, ...] = GENERATIONS,
    tables=None,
) -> dict[tuple[str, str], PlainResult]:
    """Emit ``stack`` once, then for each reset style and ``iverilog -g<generation>``
    compile a plain bench and run it with vvp; returns {(style, generation): result}."""
    for g in generations:
        if g not in GENERATIONS:
            raise ValueError(f"generation must be one of {GENERATIONS}")
    work = Path(work_dir)
    files = emit(stack, work / "hdl", rom=rom, tables=tables)
    ports = {p["name"]: (p["dir"], p["width"]) for p in json.loads(files["ports"].read_text())["ports"]}
    regmap = json.loads(files["regmap"].read_text())
    results = {}
    for style in styles:
        tb, vin, vexp = bench_source(stack, vectors, ports, regmap, style, "vin.hex", "vexp.hex")
        run_dir = work / style
        atomic_write(run_dir / "tb.v", tb)
        atomic_write(run_dir / "vin.hex", vin)
        atomic_write(run_dir / "vexp.hex", vexp)
        for g in generations:
            results[(style, g)] = run_bench(run_dir, files["verilog"].resolve(), g)
    return results


def run_bench(run_dir: Path, top_verilog: Path, generation: str) -> PlainResult:
    """Compile ``run_dir``/tb.v (from :func:`bench_source`) with ``top_verilog``, run it, parse its result."""
    res = PlainResult()
    image = f"tb{generation}.vvp"
    comp = subprocess.run(
        ["iverilog", f"-g{generation}", "-o", image, "-s", "tb", "tb.v", str(top_verilog)],
        cwd=run_dir,
        capture_output=True,
        text=True,
        check=False,
    )
    if comp.returncode != 0:
        res.log = comp.stdout + comp.stderr
        res.errors = 1
        res.lines = ["iverilog failed: " + res.log.strip()[-800:]]
        return res
    run = subprocess.run(["vvp", "-n", image], cwd=run_dir, capture_output=True, text=True, check=False)
    res.log = run.stdout + run.stderr
    res.lines = [ln for ln in res.log.splitlines() if ln.startswith(("DIFF", "XZ"))]
    m = re.search(r"RESULT ticks=(\d+) errors=(\d+) unknown=(\d+)", res.log)
    if not m:
        res.errors = 1
        res.lines.append("no RESULT line: " + res.log.strip()[-800:])
        return res
    res.ticks, res.errors, res.unknown = (int(g) for g in m.groups())
    return res
