"""The goal_closer input: nearer the goal than at every earlier tick of the episode, by a margin."""

import math

import numpy as np
import pytest

from subsume.sim.episodes import Recorder, run_episodes
from subsume.sim.laser import Laser
from subsume.sim.robot import load_robot, parse_robot
from subsume.sim.robot_env import RobotEnv
from subsume.sim.world_spec import parse_world
from subsume.stack_spec import loads_stack
from subsume.yamlio import SpecErrors, load_text

WORLD = (
    "arena: [3, 2]\n"
    "obstacles:\n"
    "  - {name: b, rect: [1.4, 0.2, 1.6, 0.6]}\n"
    "starts: [[0.5, 1.0, 0]]\n"
    "goal: {at: [2.5, 1.0]}\n"
)
ROBOT = "goal_sensor: {closer_m: 0.05}\ninputs:\n  F: {degrees: [-20, 20], threshold: 0.2}\n  P: goal_closer\n"


def expected(poses: np.ndarray, goal, margin: float) -> list[int]:
    """The definition, from the poses alone: d_t < min(d_0 .. d_{t-1}) - margin, 0 at t = 0."""
    d = np.hypot(poses[:, 0] - goal[0], poses[:, 1] - goal[1])
    return [0] + [int(d[t] < d[:t].min() - margin) for t in range(1, len(d))]


def test_parse_margin_and_errors():
    r = parse_robot(load_text(ROBOT))
    assert r.goal_closer == 0.05 and r.input("P").kind == "goal_closer"
    assert "goal_closer (by more than 0.05 m)" in r.describe()
    assert load_robot("nav").goal_closer == 0.03
    with pytest.raises(SpecErrors, match="closer_m"):
        parse_robot(load_text("goal_sensor: {closer_m: -1}\ninputs:\n  P: goal_closer\n"))
    with pytest.raises(SpecErrors, match="goal_closer"):
        parse_robot(load_text("inputs:\n  P: goal_nearer\n"))


def test_robot_env_forward_turn_back():
    world, robot = parse_world(load_text(WORLD)), parse_robot(load_text(ROBOT))
    env = RobotEnv(world, robot, (0.5, 1.0, 0.0), seed=3, noise=False)
    seen = []
    for d, m in [(0, 15), (0, 15), (1, 15), (1, 15), (0, 15), (1, 15), (1, 15), (0, 15), (0, 15), (0, 15)]:
        p1 = env.sense()["P"]
        assert env.sense()["P"] == p1  # sensing a tick again changes nothing
        seen.append(p1)
        env.act(d, m)
    # tick 0: no history; two steps toward the goal; two quarter turns (no progress); a step
    # away; turn back; steps toward the goal: only a step that beats the best distance counts
    poses = np.array(env.trajectory[: len(seen)])
    assert seen == expected(poses, world.goal, robot.goal_closer)
    assert seen[:3] == [0, 1, 1] and seen[3:6] == [0, 0, 0]


def test_batch_equals_definition_and_resets_at_tick_zero():
    world = parse_world(load_text(WORLD))
    robot = parse_robot(load_text(ROBOT))
    # forward while that is progress, else turn and step in turn: progress comes and goes
    rows = {
        0: {
            "00": "{next: 1, dir: left, mag: 7}",
            "01": "{next: 0, dir: forward, mag: 15}",
            "10": "{next: 0, dir: right, mag: 9}",
            "11": "{next: 0, dir: left, mag: 9}",
        },
        1: {
            "00": "{next: 0, dir: forward, mag: 12}",
            "01": "{next: 1, dir: forward, mag: 15}",
            "10": "{next: 0, dir: left, mag: 9}",
            "11": "{next: 0, dir: left, mag: 9}",
        },
    }
    table = "".join(f"      {s}:\n" + "".join(f'        "{a}": {e}\n' for a, e in r.items()) for s, r in rows.items())
    stack = loads_stack(
        "stack: s\nsensors: {F: 1, P: 1}\nactuators: {motors: motor}\nlayers:\n"
        "  l:\n    states: 2\n    inputs: [F, P]\n    table:\n" + table + "wires: [F -> l.F, P -> l.P, l -> motors]\n"
    )
    starts = np.array([[0.5, 1.0, 0.0], [0.4, 0.5, 1.0], [2.0, 1.6, -2.0]])
    eps = run_episodes(stack, world, robot, starts, np.array([1, 2, 3]), max_steps=60, observers=[Recorder()])
    col = robot.input_names.index("P")
    seen = []
    for b in range(3):
        n = int(eps.n_steps[b])
        seen += eps.ticks["bits"][b, :n, col].tolist()
        assert eps.ticks["bits"][b, :n, col].tolist() == expected(eps.poses[b, :n], world.goal, robot.goal_closer)
    assert 0 < sum(seen) < len(seen)
    # per-robot ticks (the gym): a robot whose tick goes back to 0 starts a new episode
    las = Laser(world, robot)
    poses = np.array([[0.5, 1.0, 0.0], [0.5, 1.0, 0.0]])
    las.sense(poses, np.array([1, 2], np.uint64), np.array([0, 0]))
    poses[:, 0] += 0.2
    bits = las.sense(poses, np.array([1, 2], np.uint64), np.array([1, 1]))
    assert bits[:, col].tolist() == [1, 1]
    bits = las.sense(poses, np.array([1, 2], np.uint64), np.array([2, 0]))
    assert bits[:, col].tolist() == [0, 0]  # robot 0: no progress; robot 1: a new episode's tick 0


def test_world_without_goal_reads_zero():
    world = parse_world(load_text("arena: [3, 2]\nstarts: [[0.5, 1.0, 0]]\n"))
    robot = parse_robot(load_text(ROBOT))
    las = Laser(world, robot)
    for t in range(3):
        bits = las.sense(np.array([[0.5 + 0.2 * t, 1.0, math.pi / 2]]), np.array([1], np.uint64), t)
        assert bits[0, robot.input_names.index("P")] == 0
