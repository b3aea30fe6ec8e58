"""The motor driver against its Python reference model, cycle for cycle."""

from __future__ import annotations

import numpy as np
import pytest
from amaranth.sim import Simulator

from subsume.hdl.gateware.motor import (
    MotorDriver,
    MotorDriverModel,
    MotorParams,
    linear_durations,
)


def _compare(params: MotorParams, cycles: int, seed: int, p_start: float = 0.3) -> tuple[list, dict]:
    dut, model = MotorDriver(params), MotorDriverModel(params)
    rng = np.random.default_rng(seed)
    bad: list = []
    seen = {"busy_cycles": 0, "commands": 0, "dirs": set()}

    async def bench(ctx) -> None:
        for t in range(cycles):
            d, mag = int(rng.integers(4)), int(rng.integers(16))
            valid, start = bool(rng.random() < 0.8), bool(rng.random() < p_start)
            for sig, v in ((dut.dir, d), (dut.mag, mag), (dut.valid, valid), (dut.start, start)):
                ctx.set(sig, v)
            was_busy = model.busy
            await ctx.tick()
            want = model.step(d, mag, valid, start)
            got = {k: ctx.get(getattr(dut, k)) for k in want}
            if got != want:
                bad.append((t, want, got))
            seen["busy_cycles"] += want["busy"]
            if want["busy"] and not was_busy:
                seen["commands"] += 1
                seen["dirs"].add(model.cmd_dir)

    sim = Simulator(dut)
    sim.add_clock(1e-6)
    sim.add_testbench(bench)
    sim.run()
    return bad, seen


@pytest.mark.parametrize(
    "params",
    [
        MotorParams(linear_durations(3), linear_durations(2), period=4, duty=3),
        MotorParams(tuple(range(0, 32, 2)), (0, 1, 1, 2, 3, 5, 8, 13, 21, 34, 1, 1, 1, 1, 1, 40), period=5, duty=5),
    ],
    ids=["linear", "calibration-table"],
)
def test_driver_equals_model(params: MotorParams) -> None:
    bad, seen = _compare(params, 4000, seed=1)
    assert not bad, bad[:5]
    assert seen["commands"] > 50 and seen["dirs"] == {0, 1, 2, 3}


def test_duration_proportional_to_magnitude() -> None:
    """A lone command keeps the wheels running mag x unit cycles, PWM at duty/period."""
    params = MotorParams(linear_durations(10), linear_durations(4), period=5, duty=2)
    for d, mag, unit, pins in ((0, 15, 10, (1, 1)), (3, 7, 10, (0, 0)), (1, 5, 4, (0, 1)), (2, 1, 4, (1, 0))):
        model = MotorDriverModel(params)
        trace = [model.step(d, mag, True, True)] + [model.step(0, 0, False, False) for _ in range(200)]
        busy = [c for c in trace if c["busy"]]
        assert len(busy) == mag * unit
        assert {(c["left_dir"], c["right_dir"]) for c in busy} == {pins}
        assert sum(c["left_pwm"] for c in busy) == pytest.approx(len(busy) * 2 / 5, abs=2)
    # no motion for magnitude 0 or an invalid message
    model = MotorDriverModel(params)
    assert not model.step(0, 0, True, True)["busy"] and not model.step(0, 9, False, True)["busy"]
