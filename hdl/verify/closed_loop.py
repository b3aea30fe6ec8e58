"""Run an episode with the stack's emitted Verilog in the simulator's loop (cocotb + Icarus).

:func:`run_closed_loop` emits the stack, builds it with Icarus and runs
:mod:`subsume.hdl.cocotb_benches.closed_loop`, which steps a :class:`subsume.sim.robot_env.RobotEnv`
from the hardware's motor ports and a second one from :class:`subsume.engine.Machine`,
comparing them at every step.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path

from subsume.atomic import atomic_write
from subsume.hdl.build.emit import emit, top_name
from subsume.hdl.verify.cosim import CocotbResult, build, run_test
from subsume.stack_spec import load_stack


def run_closed_loop(
    stack_path: str | os.PathLike,
    world_path: str | os.PathLike,
    work_dir: str | os.PathLike,
    *,
    start: Sequence[float],
    seed: int,
    max_steps: int,
    robot: str = "paper",
    noise: bool = True,
    rom: str = "bram",
) -> CocotbResult:
    work = Path(work_dir)
    stack = load_stack(stack_path)
    files = emit(stack, work / "hdl", rom=rom)
    cfg = {
        "stack": str(Path(stack_path).resolve()),
        "world": str(Path(world_path).resolve()),
        "robot": robot,
        "start": list(map(float, start)),
        "seed": int(seed),
        "max_steps": int(max_steps),
        "noise": bool(noise),
    }
    cfg_path = atomic_write(work / "loop.json", json.dumps(cfg))
    name = top_name(stack)
    runner = build([files["verilog"]], name, work / "sim")
    report = work / "closed_loop.json"
    return run_test(
        runner,
        name,
        "subsume.hdl.verify.benches.closed_loop",
        work / "sim",
        {"SUBSUME_LOOP": str(cfg_path.resolve()), "SUBSUME_RESULT": str(report.resolve())},
        report,
        name="closed_loop",
    )
