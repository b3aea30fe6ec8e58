"""One closed-loop episode, the design under cocotb beside the Python tick engine (shared by
the closed-loop and the loader benches; no cocotb tests here).

Each step: both simulated robots sense (``RobotEnv.sense``); the hardware's sensor ports get
its bits; ``edge()`` advances one decision edge; the motor ports are read and carried out
(``RobotEnv.act``); the reference robot does the same with ``Machine.step``. Bits, commands
and poses are compared at every step.
"""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from typing import Any

from subsume.engine import Machine
from subsume.layer import unpack_fields
from subsume.sim.control import require_motor
from subsume.sim.robot_env import RobotEnv
from subsume.sim.world_spec import load_world
from subsume.stack import Stack

__all__ = ["side_by_side"]


async def side_by_side(dut: Any, stack: Stack, cfg: dict, edge: Callable[[], Awaitable[None]]) -> dict[str, Any]:
    """Run the episode ``cfg`` (world, robot, start, seed, noise, max_steps) on a design just out of reset."""
    world = load_world(cfg["world"])
    motor = require_motor(stack)
    fields = stack.actuators[motor]
    hw_env = RobotEnv(world, cfg["robot"], cfg["start"], cfg["seed"], noise=cfg["noise"])
    ref_env = RobotEnv(world, cfg["robot"], cfg["start"], cfg["seed"], noise=cfg["noise"])
    machine = Machine(stack)
    ports = {f.name: dut[f"{motor}_{f.name}"] for f in fields}
    valid_port = dut[f"{motor}_valid"]
    sensors = {s: dut[s] for s in stack.sensors}
    steps, first_diff, commands = 0, None, []
    for t in range(cfg["max_steps"]):
        if hw_env.counters["reached"] and ref_env.counters["reached"]:
            break
        bits = hw_env.sense()
        for s, h in sensors.items():
            h.value = bits[s]
        await edge()
        cmd = {n: int(h.value) for n, h in ports.items()}
        valid = bool(int(valid_port.value))
        hw_env.act(cmd["dir"], cmd["mag"], valid)

        ref_bits = ref_env.sense()
        msg = machine.step({s: ref_bits[s] for s in stack.sensors})[motor]
        ref_cmd = {k: int(v) for k, v in unpack_fields(fields, msg.data).items()}
        ref_env.act(ref_cmd["dir"], ref_cmd["mag"], msg.valid)
        commands.append([cmd["dir"], cmd["mag"], int(valid)])
        steps += 1
        same = bits == ref_bits and cmd == ref_cmd and valid == bool(msg.valid) and hw_env.pose == ref_env.pose
        if not same and first_diff is None:
            first_diff = {
                "step": t,
                "hw": [bits, cmd, valid, hw_env.pose],
                "ref": [ref_bits, ref_cmd, bool(msg.valid), ref_env.pose],
            }
    return {
        "steps": steps,
        "first_difference": first_diff,
        "hw_trajectory": hw_env.trajectory,
        "ref_trajectory": ref_env.trajectory,
        "hw_counters": hw_env.counters,
        "ref_counters": ref_env.counters,
        "commands": commands,
    }
