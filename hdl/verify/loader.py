"""Load a stack into the ``--rom ram`` design over its UART, then run an episode with it in the loop.

:func:`run_load_loop` emits :class:`subsume.hdl.gateware.loader.LoadableTop` built with
``initial`` tables (hardware only: what the design holds before the load, e.g. all
zeros), compiles it with Icarus and runs :mod:`subsume.hdl.verify.benches.loader`.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from amaranth.back import verilog

from subsume.atomic import atomic_write
from subsume.hdl.build.emit import top_name
from subsume.hdl.gateware.loader import LoadableTop
from subsume.hdl.host.protocol import hardware_words
from subsume.hdl.verify.cosim import CocotbResult, build, run_test
from subsume.stack_spec import load_stack

__all__ = ["run_load_loop"]


def run_load_loop(
    stack_path: str | os.PathLike,
    world_path: str | os.PathLike,
    work_dir: str | os.PathLike,
    *,
    start: Sequence[float],
    seed: int,
    max_steps: int,
    initial: Mapping[str, Sequence[int]] | None = None,
    robot: str = "paper",
    noise: bool = True,
    divisor: int = 10,
    clk_ns: int = 10,
) -> CocotbResult:
    """``initial`` gives the table words (model format) the design is built with, per layer."""
    work = Path(work_dir)
    stack = load_stack(stack_path)
    name = top_name(stack)
    top = LoadableTop(stack, divisor=divisor, tables=initial)
    src = atomic_write(work / "hdl" / f"{name}.v", verilog.convert(top, name=name, emit_src=False))
    built = [
        hardware_words(stack.layers[n].with_words(list(initial[n])) if initial and n in initial else stack.layers[n])
        for n in stack.layers
    ]
    cfg = {
        "stack": str(Path(stack_path).resolve()),
        "world": str(Path(world_path).resolve()),
        "robot": robot,
        "start": list(map(float, start)),
        "seed": int(seed),
        "max_steps": int(max_steps),
        "noise": bool(noise),
        "divisor": int(divisor),
        "clk_ns": int(clk_ns),
        "initial": built,
    }
    cfg_path = atomic_write(work / "load.json", json.dumps(cfg))
    runner = build([src], name, work / "sim")
    report = work / "load_loop.json"
    return run_test(
        runner,
        name,
        "subsume.hdl.verify.benches.loader",
        work / "sim",
        {"SUBSUME_LOAD": str(cfg_path.resolve()), "SUBSUME_RESULT": str(report.resolve())},
        report,
        name="load_loop",
    )
