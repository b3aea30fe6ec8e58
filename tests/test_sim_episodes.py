"""Episodes: batched runs equal single-robot runs step for step; motion, contact, goal."""

import math
from pathlib import Path

import numpy as np
import pytest

from subsume import Machine, load_stack
from subsume.layer import unpack_fields
from subsume.sim.baselines import baseline
from subsume.sim.control import StackController
from subsume.sim.episodes import Recorder, run_episodes
from subsume.sim.robot import load_robot
from subsume.sim.robot_env import RobotEnv
from subsume.sim.world_spec import load_world

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def world():
    return load_world(ROOT / "examples/paper/world.yaml")


def drive(stack, world, robot, start, seed, steps, noise=True):
    """One robot: RobotEnv sensed and moved, Machine deciding; returns (poses, counters)."""
    env = RobotEnv(world, robot, start, seed, noise=noise)
    m = Machine(stack)
    for _ in range(steps):
        if env.counters["reached"]:
            break
        bits = env.sense()
        msg = m.step({s: bits[s] for s in stack.sensors})["motors"]
        f = unpack_fields(stack.actuators["motors"], msg.data)
        env.act(int(f["dir"]), int(f["mag"]), msg.valid)
    return np.array(env.trajectory), env.counters, env.dist_dest


def random_tables(layer, b, rng):
    """b random tables for the paper's evolvable layer (next states within the 12 used ones)."""
    return np.array(
        [
            [
                layer.make_word(int(rng.integers(12)), {"dir": int(rng.integers(4)), "mag": int(rng.integers(16))})
                for _ in range(layer.n_words)
            ]
            for _ in range(b)
        ]
    )


def assert_same(ep, b, traj, counters, dist):
    n = int(ep.lengths[b])
    assert len(traj) == n
    assert np.array_equal(ep.poses[b, :n], traj)  # bit for bit, every step
    assert (ep.n_steps[b], ep.n_stuck[b], ep.n_back[b], bool(ep.reached[b])) == (
        counters["n_steps"],
        counters["n_stuck"],
        counters["n_back"],
        counters["reached"],
    )
    assert ep.dist_dest[b] == dist


@pytest.mark.parametrize("stack_file", ["examples/paper/stack.yaml", "examples/three_layers.yaml"])
def test_batch_equals_single_robots_step_for_step(world, stack_file):
    stack = load_stack(ROOT / stack_file)
    robot = load_robot("paper")
    starts = np.array(list(world.starts) + [(2.2, 1.0, 0.1), (2.0, 1.7, -0.3)])
    seeds = np.arange(len(starts)) * 7 + 3
    ep = run_episodes(stack, world, robot, starts, seeds, max_steps=120)
    assert ep.n_stuck.sum() > 0 and ep.n_back.sum() > 0  # contacts and backing up were exercised
    for b in range(len(starts)):
        assert_same(ep, b, *drive(stack, world, robot, starts[b], seeds[b], 120))


def test_per_robot_tables_equal_single_robots_with_those_tables(world):
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    robot = load_robot("paper")
    layer = stack.layers["avoider"]
    b = 6
    words = random_tables(layer, b, np.random.default_rng(0))
    starts = np.array(world.starts[:3] * 2)
    seeds = np.arange(b) + 100
    ep = run_episodes(StackController(stack, {"avoider": words}), world, robot, starts, seeds, max_steps=80)
    for k in range(b):
        single = stack.with_layer("avoider", layer.with_words(words[k]))
        assert_same(ep, k, *drive(single, world, robot, starts[k], seeds[k], 80))
    assert len({ep.poses[k, -1, 0] for k in range(b)}) > 1  # the tables really differed


def test_noise_seeds(world):
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    s = np.array([world.starts[0]] * 3)
    a = run_episodes(stack, world, "paper", s, [1, 1, 2], max_steps=60)
    assert np.array_equal(a.poses[0], a.poses[1]) and not np.array_equal(a.poses[0], a.poses[2])
    quiet = run_episodes(stack, world, "paper", s, [1, 1, 2], max_steps=60, noise=False)
    assert np.array_equal(quiet.poses[0], quiet.poses[2])
    assert quiet.poses[0, 1, 0] == pytest.approx(world.starts[0][0] + 0.10, abs=1e-12)


def test_translation_stops_at_contact_and_counts_a_hit(world):
    env = RobotEnv(world, "paper", (1.03, 1.0, 0.0), seed=0, noise=False)
    env.act(0, 15)
    assert env.pose[0] == pytest.approx(1.13) and env.counters["n_stuck"] == 0
    env.act(0, 15)  # the face is at x = 1.25: contact at 1.20
    assert env.pose[0] == pytest.approx(1.25 - 0.05, abs=2e-9) and env.counters["n_stuck"] == 1
    env.act(0, 15)  # pushing again: no motion, another hit
    assert env.pose[0] == pytest.approx(1.20, abs=2e-9) and env.counters["n_stuck"] == 2
    env.act(1, 15)  # turn in place, pi/2 left
    assert env.pose[:2] == pytest.approx((1.20, 1.0), abs=2e-9) and env.pose[2] == pytest.approx(math.pi / 2)
    env.act(0, 15)  # slide along the face: free
    assert env.pose[1] == pytest.approx(1.10) and env.counters["n_stuck"] == 2
    env.act(2, 15)
    env.act(3, 15)  # backward, away from the face
    assert env.pose[0] == pytest.approx(1.10, abs=2e-9) and env.counters["n_back"] == 1
    env.act(0, 0)  # magnitude 0 and invalid messages: no movement
    env.act(0, 15, valid=False)
    env.act(3, 0)
    assert env.pose[0] == pytest.approx(1.10, abs=2e-9) and env.counters["n_back"] == 1
    assert env.counters["n_steps"] == 10


def test_motion_noise_bounds(world):
    adv, turn = [], []
    for seed in range(200):
        env = RobotEnv(world, "paper", (0.5, 1.0, 0.0), seed)
        env.act(0, 15)
        adv.append(env.pose[0] - 0.5)
        env.act(1, 15)
        turn.append(env.pose[2])
    adv, turn = np.array(adv), np.array(turn)
    assert np.all(np.abs(adv - 0.10) <= 0.004) and adv.std() > 0.001
    assert np.all(np.abs(turn - math.pi / 2) <= 0.039) and turn.std() > 0.01


def test_goal_freezes_the_robot(world):
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    ep = run_episodes(stack, world, "paper", np.array([[2.3, 1.0, 0.0], [0.4, 1.0, 0.0]]), [0, 1], max_steps=50)
    assert ep.reached.tolist() == [True, False]
    assert ep.n_steps.tolist() == [2, 50] and ep.lengths.tolist() == [3, 51]
    assert np.all(ep.poses[0, 2:] == ep.poses[0, 2])  # frozen rows repeat the last pose
    assert ep.dist_dest[0] <= world.goal_tolerance
    ep = run_episodes(stack, world, "paper", np.array([[2.55, 1.0, 0.0]]), [0], max_steps=5)
    assert ep.reached[0] and ep.n_steps[0] == 0 and ep.lengths[0] == 1


def test_record_keeps_every_tick(world):
    stack = load_stack(ROOT / "examples/three_layers.yaml")
    robot = load_robot("paper")
    starts = np.array(world.starts[:2])
    ep = run_episodes(stack, world, robot, starts, [4, 5], max_steps=40, observers=[Recorder()])
    t = ep.ticks
    assert t["rays"].shape == (2, 40, 682) and t["bits"].shape == (2, 40, 9)
    m = Machine(stack)
    env = RobotEnv(world, robot, starts[0], 4)
    for k in range(40):
        bits = env.sense()
        assert np.allclose(t["rays"][0, k], env.rays, atol=1e-6)
        assert list(t["bits"][0, k]) == [bits[n] for n in robot.input_names]
        msg = m.step({s: bits[s] for s in stack.sensors})["motors"]
        f = unpack_fields(stack.actuators["motors"], msg.data)
        env.act(int(f["dir"]), int(f["mag"]), msg.valid)
        assert all(t[f"state/{n}"][0, k] == m.state[n] for n in stack.layers)
        assert all(t[f"won/{n}"][0, k] == m.won[n] for n in stack.nodes)
        assert (t["dir"][0, k], t["mag"][0, k], t["valid"][0, k]) == (f["dir"], f["mag"], msg.valid)


def test_starts_that_overlap_an_obstacle_are_refused(world):
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    with pytest.raises(ValueError, match="overlaps an obstacle"):
        run_episodes(stack, world, "paper", np.array([[1.22, 1.0, 0.0]]), [0], max_steps=5)
    with pytest.raises(ValueError, match="seeds must be"):
        run_episodes(stack, world, "paper", np.array([[0.4, 1.0, 0.0]]), [0, 1], max_steps=5)


def test_short_move_into_a_wall_is_caught(world):
    # the move ends 0.02 m from the face, inside the robot's radius: pymunk's space-level
    # query missed such moves before pymunk 7.4 (it culled by the bounding box without the
    # radius); the motion asks each segment near the swept circle, so it is caught
    env = RobotEnv(world, "paper", (1.13, 1.0, 0.0), seed=0, noise=False)
    env.act(0, 15)
    assert env.pose[0] == pytest.approx(1.20, abs=2e-9) and env.counters["n_stuck"] == 1


def test_parallel_episodes_are_the_serial_ones(world):
    # the threads claim robots 8 (sensing) or 16 (moving) at a time: every field, the
    # recording and per-robot tables are those of one thread (45 robots: a last short chunk)
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    layer = stack.layers["avoider"]
    b = 45
    words = random_tables(layer, b, np.random.default_rng(3))
    starts = np.array((world.starts * 7)[:b])
    seeds = np.arange(b) + 7
    a = run_episodes(
        StackController(stack, {"avoider": words}), world, "paper", starts, seeds, max_steps=60, observers=[Recorder()]
    )
    ticks = []
    c = run_episodes(
        StackController(stack, {"avoider": words}),
        world,
        "paper",
        starts,
        seeds,
        max_steps=60,
        observers=[Recorder()],
        parallel=True,
        progress=lambda t, k: ticks.append(t),
    )
    for name in ("dist_dest", "n_steps", "n_stuck", "n_back", "reached", "poses", "lengths", "starts", "seeds"):
        assert np.array_equal(getattr(a, name), getattr(c, name)), name
    assert a.ticks.keys() == c.ticks.keys() and all(np.array_equal(a.ticks[k], c.ticks[k]) for k in a.ticks)
    assert ticks == list(range(1, len(ticks) + 1)) and len(ticks) > 10
    assert len({a.poses[k, -1, 0] for k in range(b)}) > 1  # the tables really differed
    with pytest.raises(ValueError, match=r"table shape \(6, 64\)"):
        run_episodes(
            StackController(stack, {"avoider": words[:6]}), world, "paper", starts, seeds, max_steps=5, parallel=True
        )


def test_a_parallel_controller_moves_as_a_serial_one(world):
    # a controller acts on all robots at once; the threads still share its robots' sensing
    # and moving (record: all rays cast)
    starts = np.array((world.starts * 5)[:30])
    seeds = np.arange(30) + 11
    a = run_episodes(baseline("potential-fields"), world, "paper", starts, seeds, max_steps=50, observers=[Recorder()])
    c = run_episodes(
        baseline("potential-fields"), world, "paper", starts, seeds, max_steps=50, observers=[Recorder()], parallel=True
    )
    assert np.array_equal(a.poses, c.poses) and np.array_equal(a.ticks["rays"], c.ticks["rays"])
    assert np.array_equal(a.n_stuck, c.n_stuck) and a.n_stuck.sum() > 0


def test_the_paper_world_goal_is_reachable_around_the_obstacle(world):
    """A scripted driver (turn toward the next Dijkstra waypoint, else go straight) with
    the robot's own commands and noise gets around the box to the goal from every start."""
    from subsume.sim.planning import dijkstra_waypoints

    robot = load_robot("paper")
    for k, start in enumerate(world.starts):
        env = RobotEnv(world, robot, start, seed=k)
        wps = list(dijkstra_waypoints(world, start[:2], world.goal)[1:])
        for _ in range(200):
            if env.counters["reached"]:
                break
            x, y, th = env.pose
            if len(wps) > 1 and math.hypot(wps[0][0] - x, wps[0][1] - y) < 0.08:
                wps.pop(0)
            gx, gy = wps[0]
            bearing = (math.atan2(gy - y, gx - x) - th + math.pi) % (2 * math.pi) - math.pi
            if abs(bearing) > math.radians(8):
                env.act(1 if bearing > 0 else 2, max(1, min(15, round(abs(bearing) / (math.pi / 2) * 15))))
            else:
                env.act(0, max(1, min(15, round(math.hypot(gx - x, gy - y) / 0.10 * 15))))
        assert env.counters["reached"], (start, env.pose)
        assert env.counters["n_stuck"] == 0
