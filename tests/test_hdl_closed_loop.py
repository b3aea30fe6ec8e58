"""Closed loop: the emitted Verilog (cocotb + Icarus) drives the simulated robot for a whole
episode in the paper world; the trajectory equals the pure-Python run step for step."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from subsume.hdl.verify.closed_loop import run_closed_loop
from subsume.sim.episodes import run_episodes
from subsume.sim.world_spec import load_world
from subsume.stack_spec import load_stack

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent


def test_verilog_in_the_loop_equals_python(tmp_path: Path) -> None:
    stack_path = ROOT / "examples" / "three_layers.yaml"  # arrive over avoid over seek
    world_path = ROOT / "examples" / "paper" / "world.yaml"
    world = load_world(world_path)
    stack = load_stack(stack_path)
    start, max_steps = world.starts[0], 400
    # prefer an episode that ends at the goal (the first noise seed with which the Python run
    # gets there); otherwise the episode is the full max_steps
    ep = run_episodes(stack, world, "paper", np.array([start] * 8), np.arange(8), max_steps=max_steps)
    seed = int(np.flatnonzero(ep.reached)[0]) if ep.reached.any() else 0
    res = run_closed_loop(stack_path, world_path, tmp_path, start=start, seed=seed, max_steps=max_steps)
    assert res.passed, res.report.get("first_difference")
    rep = res.report
    hw = np.array(rep["hw_trajectory"])
    assert np.array_equal(hw, np.array(rep["ref_trajectory"]))
    # a whole episode: to the goal or to max_steps, with the avoid layer taking over on the way
    assert rep["steps"] == (len(hw) - 1) and (rep["hw_counters"]["reached"] or rep["steps"] == max_steps)
    assert rep["hw_counters"]["reached"] == bool(ep.reached[seed])  # the same as in the batch of 8
    assert rep["hw_counters"]["n_back"] > 0
    assert len({tuple(c) for c in rep["commands"]}) >= 3
    assert np.hypot(*(hw[-1, :2] - hw[0, :2])) > 0.3  # it went somewhere
    # and the batched simulator (run_episodes, BatchMachine) gives the same trajectory
    ep = run_episodes(stack, world, "paper", np.array([start]), np.array([seed]), max_steps=max_steps)
    assert ep.lengths[0] == len(hw)
    assert np.array_equal(ep.poses[0, : ep.lengths[0]], hw)
