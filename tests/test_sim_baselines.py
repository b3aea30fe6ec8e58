"""Baselines run through run_episodes on the same starts, goals and noise as a stack."""

from pathlib import Path

import numpy as np
import pytest

from subsume.errors import UserError
from subsume.sim import families as fam
from subsume.sim.baselines import baseline, run_baseline
from subsume.sim.control import Controller, PolicyController
from subsume.sim.episodes import Recorder, run_episodes
from subsume.sim.world_spec import load_world, parse_world
from subsume.stack_spec import load_stack
from subsume.yamlio import load_text

ROOT = Path(__file__).resolve().parent.parent


class Replay:
    """Plays back recorded motor commands: a controller must then move exactly as the stack did."""

    wants = ("LS",)

    def __init__(self, ticks):
        self.ticks = ticks

    def reset(self, world, robot, starts):
        self.n = len(starts)

    def act(self, rows, poses, bits, tick):
        return self.ticks["dir"][:, tick], self.ticks["mag"][:, tick], self.ticks["valid"][:, tick]

    def probes(self):
        return {}


def test_a_controller_moves_under_the_same_motion_and_noise_as_the_stack():
    stack = load_stack(ROOT / "examples" / "layered" / "seek_avoid.yaml")
    world = load_world(ROOT / "examples" / "layered" / "world.yaml")
    starts, seeds = np.array(world.starts), np.arange(6, dtype=np.uint64) + 40
    ref = run_episodes(stack, world, "paper", starts, seeds, max_steps=60, observers=[Recorder()])
    assert isinstance(Replay(ref.ticks), Controller)
    rep = run_episodes(Replay(ref.ticks), world, "paper", starts, seeds, max_steps=60)
    assert np.array_equal(ref.poses, rep.poses)
    assert np.array_equal(ref.n_stuck, rep.n_stuck) and np.array_equal(ref.reached, rep.reached)
    other = run_episodes(Replay(ref.ticks), world, "paper", starts, seeds + 1, max_steps=60)
    assert not np.array_equal(ref.poses, other.poses)  # the noise is the seeds'


def test_a_python_policy_is_a_controller_of_the_running_robots():
    world = load_world(ROOT / "examples" / "paper" / "world.yaml")
    starts, seeds = np.array(world.starts[:3]), np.arange(3) + 2
    seen = []

    def policy(bits):  # forward at full scale, a left turn when something is near on the left
        seen.append(bits.shape)
        return np.where(bits[:, 0] == 1, 1, 0), np.full(len(bits), 15)

    ep = run_episodes(
        PolicyController(policy, ["LS"]), world, "paper", starts, seeds, max_steps=60, observers=[Recorder()]
    )
    t = ep.ticks
    assert seen[0] == (3, 1) and all(w == 1 for _, w in seen)
    replay = run_episodes(Replay(t), world, "paper", starts, seeds, max_steps=60)
    assert np.array_equal(ep.poses, replay.poses) and (t["dir"] == 1).any()
    ls = ep.input_names.index("LS")
    n = int(ep.n_steps[0])
    assert np.array_equal(t["dir"][0, :n], np.where(t["bits"][0, :n, ls] == 1, 1, 0))


def test_potential_fields_reach_an_open_goal_and_stick_in_a_u_trap():
    open_world = parse_world(load_text("arena: [3, 2]\nstarts: [[0.4, 1.0, 2.0]]\ngoal: {at: [2.5, 1.2]}\n"))
    ep = run_baseline(
        "potential-fields", open_world, "paper", np.array(open_world.starts), np.array([1], np.uint64), max_steps=80
    )
    assert ep.reached.all() and ep.n_stuck.sum() == 0 and ep.n_steps[0] < 40
    trap = fam.generate("u-trap", 5, flip=False)
    starts, seeds = np.array(trap.starts), np.arange(5, dtype=np.uint64)
    pf = run_baseline("potential-fields", trap, "paper", starts, seeds, max_steps=250)
    pfm = run_baseline("potential-fields+map", trap, "paper", starts, seeds, max_steps=250)
    assert pf.reached.sum() == 0  # the local minimum inside the U (paper Fig. 7)
    assert pfm.reached.sum() >= 4  # waypoints lead around it (Fig. 8)
    rec = run_baseline("potential-fields", trap, "paper", starts[:2], seeds[:2], max_steps=30, observers=[Recorder()])
    assert np.array_equal(
        rec.poses, run_baseline("potential-fields", trap, "paper", starts[:2], seeds[:2], max_steps=30).poses
    )
    assert rec.ticks["valid"][:, : rec.n_steps.min()].all() and set(np.unique(rec.ticks["dir"])) <= {0, 1, 2}


def test_unknown_baseline_is_a_user_error():
    with pytest.raises(UserError, match="one of potential-fields, potential-fields\\+map"):
        baseline("bug2")
