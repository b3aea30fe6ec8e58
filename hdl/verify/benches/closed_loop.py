"""A whole episode with the emitted Verilog in the loop: laser -> input bits -> design ->
motor command -> motion, beside the same episode driven by the Python tick engine.

Environment: ``SUBSUME_LOOP`` (a JSON file: stack, world, robot, start, seed, max_steps,
noise) and ``SUBSUME_RESULT`` (where the two trajectories and the comparison go).

Each step: both simulated robots sense (``RobotEnv.sense``); the hardware's sensor ports
get its bits; one rising clock edge; the motor ports are read and carried out
(``RobotEnv.act``); the reference robot does the same with ``Machine.step``. Bits,
commands and poses are compared at every step.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import cocotb
from cocotb.triggers import Timer

from subsume.engine import Machine
from subsume.layer import unpack_fields
from subsume.sim.episodes import RobotEnv, require_motor
from subsume.sim.world_spec import load_world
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
    world = load_world(cfg["world"])
    motor = require_motor(stack)
    fields = stack.actuators[motor]
    hw_env = RobotEnv(world, cfg["robot"], cfg["start"], cfg["seed"], noise=cfg["noise"])
    ref_env = RobotEnv(world, cfg["robot"], cfg["start"], cfg["seed"], noise=cfg["noise"])
    machine = Machine(stack)
    ports = {f.name: dut[f"{motor}_{f.name}"] for f in fields}
    valid_port = dut[f"{motor}_valid"]
    sensors = {s: dut[s] for s in stack.sensors}

    dut.clk.value = 0
    dut.rst.value = 1
    for h in sensors.values():
        h.value = 0
    await _edge(dut)
    dut.rst.value = 0

    steps, first_diff, commands = 0, None, []
    for t in range(cfg["max_steps"]):
        if hw_env.counters["reached"] and ref_env.counters["reached"]:
            break
        bits = hw_env.sense()
        for s, h in sensors.items():
            h.value = bits[s]
        await _edge(dut)
        cmd = {n: int(h.value) for n, h in ports.items()}
        valid = bool(int(valid_port.value))
        hw_env.act(cmd["dir"], cmd["mag"], valid)

        ref_bits = ref_env.sense()
        msg = machine.step({s: ref_bits[s] for s in stack.sensors})[motor]
        ref_cmd = {k: int(v) for k, v in unpack_fields(fields, msg.data).items()}
        ref_env.act(ref_cmd["dir"], ref_cmd["mag"], msg.valid)
        commands.append([cmd["dir"], cmd["mag"], int(valid)])
        steps += 1
        same = (bits == ref_bits and cmd == ref_cmd and valid == bool(msg.valid) and hw_env.pose == ref_env.pose)
        if not same and first_diff is None:
            first_diff = {"step": t, "hw": [bits, cmd, valid, hw_env.pose],
                          "ref": [ref_bits, ref_cmd, bool(msg.valid), ref_env.pose]}
    result = {"steps": steps, "first_difference": first_diff, "hw_trajectory": hw_env.trajectory,
              "ref_trajectory": ref_env.trajectory, "hw_counters": hw_env.counters,
              "ref_counters": ref_env.counters, "commands": commands}
    Path(os.environ["SUBSUME_RESULT"]).write_text(json.dumps(result))
    assert first_diff is None, f"hardware and Machine diverge: {first_diff}"
