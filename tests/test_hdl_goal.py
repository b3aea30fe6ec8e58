"""The goal front end: the gateware equals its Python model tick for tick (Amaranth's
simulator, with resets), is proved equal to its spec by k-induction (a mutant is refused),
and the model fed the quantised distance and bearing of a simulated episode gives the
simulator's goal bits wherever the float value is more than one count from a threshold."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from amaranth import ClockDomain, Module
from amaranth.sim import Simulator

from subsume.engine import Machine
from subsume.hdl.gateware.goal import GOAL_OUTPUTS, GoalCheck, GoalFormat, GoalFrontEnd, GoalFrontEndModel
from subsume.hdl.verify.formal import prove
from subsume.layer import unpack_fields
from subsume.sim.families import generate
from subsume.sim.geometry import wrap_angle
from subsume.sim.robot import load_robot
from subsume.sim.robot_env import RobotEnv
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent
SMALL = GoalFormat(distance_bits=6, lsb_m=0.01, bearing_bits=5, ahead=2, behind=12, margin=3, tolerance=4)


def stream(rng: np.random.Generator, fmt: GoalFormat, n: int) -> list[tuple[int, int]]:
    """Distances that mostly shrink (with stalls and jumps back), bearings anywhere."""
    d, out = (1 << fmt.distance_bits) - 1, []
    for _ in range(n):
        d = int(np.clip(d + rng.integers(-6, 3), 0, (1 << fmt.distance_bits) - 1))
        out.append((d, int(rng.integers(0, 1 << fmt.bearing_bits))))
    return out


@pytest.mark.parametrize("fmt", [SMALL, GoalFormat()])
def test_gateware_equals_its_model(fmt: GoalFormat) -> None:
    dut = GoalFrontEnd(fmt)
    model = GoalFrontEndModel(fmt)
    ticks = stream(np.random.default_rng(1), fmt, 600)
    diffs: list[str] = []

    async def bench(ctx) -> None:  # type: ignore[no-untyped-def]  # amaranth's context has no public type
        for t, (d, b) in enumerate(ticks):
            if t % 150 == 149:  # a new run
                ctx.set(dut_domain.rst, 1)
                await ctx.tick()
                ctx.set(dut_domain.rst, 0)
                model.reset()
            ctx.set(dut.distance, d)
            ctx.set(dut.bearing, b)
            want = model.step(d, b)
            got = {name: ctx.get(getattr(dut, name)) for name in GOAL_OUTPUTS}
            if got != want:
                diffs.append(f"tick {t}: {got} != {want}")
            await ctx.tick()

    top = Module()
    top.domains.sync = dut_domain = ClockDomain("sync")
    top.submodules.dut = dut
    sim = Simulator(top)
    sim.add_clock(1e-6)
    sim.add_testbench(bench)
    sim.run()
    assert diffs == []


def test_the_stream_sets_every_output() -> None:
    model = GoalFrontEndModel(SMALL)
    seen = {name: set() for name in GOAL_OUTPUTS}
    for d, b in stream(np.random.default_rng(1), SMALL, 600):
        for name, v in model.step(d, b).items():
            seen[name].add(v)
    assert all(v == {0, 1} for v in seen.values())


class LateBest(GoalFrontEnd):
    """A mutant: P compares with ``<=`` (a stall counts as progress)."""

    def elaborate(self, platform: object) -> Module:
        m = super().elaborate(platform)
        m.d.comb += self.goal_closer.eq(self.seen & ((self.distance + self.fmt.margin) <= self.best))
        return m


@pytest.mark.slow
def test_proved_for_every_state_and_a_mutant_is_refused(tmp_path: Path) -> None:
    assert prove(GoalCheck(SMALL), tmp_path, name="goal", depth=3).passed
    bad = prove(GoalCheck(SMALL, hw=LateBest(SMALL)), tmp_path, name="goal_mutant", depth=3)
    assert not bad.passed and bad.status == "FAIL"


@pytest.mark.slow
def test_model_on_a_simulated_episode_gives_the_simulators_bits() -> None:
    stack = load_stack(ROOT / "examples" / "navigate" / "stack.yaml")
    robot, world = load_robot("nav"), generate("doors", 4)
    fmt = GoalFormat.of(
        ahead_rad=robot.goal_ahead,
        behind_rad=robot.goal_behind,
        margin_m=robot.goal_closer,
        tolerance_m=world.goal_tolerance,
    )
    names = {i.kind: i.name for i in robot.inputs if i.kind in GOAL_OUTPUTS}
    fields = stack.actuators["motors"]
    count = 2 * math.pi / (1 << fmt.bearing_bits)  # one bearing count, in radians
    compared = near = 0
    for k, start in enumerate(world.starts[:3]):
        env, machine, model = RobotEnv(world, robot, start, seed=k), Machine(stack), GoalFrontEndModel(fmt)
        best = math.inf
        for _ in range(300):
            x, y, th = env.pose
            dist = math.hypot(world.goal[0] - x, world.goal[1] - y)
            bearing = wrap_angle(math.atan2(world.goal[1] - y, world.goal[0] - x) - th)
            bits = env.sense()
            hw = model.step(*fmt.quantize(dist, bearing))
            # within a count of a threshold the rounding may fall either way
            edge = (
                min(abs(abs(bearing) - robot.goal_ahead), abs(abs(bearing) - robot.goal_behind)) < count
                or abs(dist - (best - robot.goal_closer)) < 2 * fmt.lsb_m
                or abs(dist - world.goal_tolerance) < 2 * fmt.lsb_m
            )
            best = min(best, dist)
            if edge:
                near += 1
            else:
                compared += 1
                assert {kind: hw[kind] for kind in names} == {kind: bits[name] for kind, name in names.items()}
            out = machine.step({s: bits[s] for s in stack.sensors})["motors"]
            cmd = unpack_fields(fields, out.data)
            env.act(int(cmd["dir"]), int(cmd["mag"]), out.valid)
            if env.counters["reached"]:
                break
    assert compared > 200 and near < compared / 4
