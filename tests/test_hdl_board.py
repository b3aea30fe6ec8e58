"""The board logic (stack on a clock enable + motor driver) against Machine + MotorDriverModel."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from amaranth.sim import Simulator
from support.boardsim import compare_with_model

from subsume.hdl.gateware.board import PacedStack, PacedStackModel
from subsume.hdl.gateware.motor import MotorParams, linear_durations
from subsume.stack_spec import load_stack

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("name", ["avoid", "three_layers"])
def test_paced_stack_equals_model(name: str) -> None:
    stack = load_stack(ROOT / "examples" / f"{name}.yaml")
    params = MotorParams(linear_durations(3), linear_durations(2), period=4, duty=3)
    dut = PacedStack(stack, period=7, params=params)
    model = PacedStackModel(stack, period=7, params=params)
    rng = np.random.default_rng(2)
    sensors = {s: 0 for s in stack.sensors}
    bad: list = []
    ports = None

    async def bench(ctx) -> None:
        nonlocal ports
        ports = await compare_with_model(ctx, dut, model, sensors, rng, 4000, bad)

    sim = Simulator(dut)
    sim.add_clock(1e-6)
    sim.add_testbench(bench)
    sim.run()
    assert not bad, bad[:3]
    assert "left_pwm" in ports and model.decisions > 100
    # decisions are paced: never more than one per period
    assert model.decisions <= 4000 // 7 + 1
