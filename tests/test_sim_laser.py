"""The batched laser against one pymunk segment query per ray; noise; input bits."""

import math
from pathlib import Path

import numpy as np
import pytest

from subsume.sim.laser import Laser, pymunk_space, reference_scan, region_means, scan
from subsume.sim.noise import STREAM_RANGE, as_seeds, sample
from subsume.sim.robot import load_robot
from subsume.sim.world_spec import load_world

ROOT = Path(__file__).resolve().parent.parent
LAB = ROOT / "examples" / "lab"  # the lab's own world files


def free_poses(world, n, seed, margin=0.0):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        p = np.array([rng.uniform(0, world.width), rng.uniform(0, world.height), rng.uniform(-math.pi, math.pi)])
        if world.inside_obstacle(p) is None and world.clearance(p) > margin:
            out.append(p)
    return np.array(out)


@pytest.fixture(scope="module")
def paper():
    return load_world(ROOT / "examples/paper/world.yaml"), load_robot("paper")


@pytest.mark.parametrize("world_file", [ROOT / "examples/paper/world.yaml", LAB / "obstacles.wrl", LAB / "bug.wrl"])
def test_batched_laser_matches_pymunk_reference(world_file):
    world, robot = load_world(world_file), load_robot("paper")
    poses = free_poses(world, 60, seed=7)
    rays, _ = scan(world, robot, poses)  # all robots at once, compiled
    space = pymunk_space(world)
    ref = np.array([reference_scan(space, robot, p) for p in poses])
    assert np.abs(rays - ref).max() < 1e-9
    assert (ref < robot.max_range).mean() > 0.5  # the test saw hits, not only max-range readings


def test_laser_with_free_segments_and_short_range(tmp_path):
    p = tmp_path / "w.yaml"
    p.write_text(
        "arena: [3, 3]\nwalls: false\nobstacles:\n"
        "  - {name: a, segment: [1.0, 0.2, 1.0, 2.8]}\n  - {name: b, segment: [0.5, 2.0, 2.5, 1.5]}\n"
        "  - {name: c, polygon: [[2, 0.3], [2.6, 0.5], [2.2, 1.0]]}\n"
    )
    world = load_world(p)
    robot = load_robot("paper")
    poses = free_poses(world, 60, seed=3)
    rays, _ = scan(world, robot, poses)
    space = pymunk_space(world)
    ref = np.array([reference_scan(space, robot, q) for q in poses])
    assert np.abs(rays - ref).max() < 1e-9
    assert (ref == robot.max_range).any()  # open world: some rays see nothing


def test_bits_are_region_means_below_threshold(paper):
    world, robot = paper
    poses = free_poses(world, 40, seed=11, margin=0.05)
    for noise in (False, True):
        rays, bits = scan(world, robot, poses, seeds=np.arange(40), tick=2, noise=noise)
        for i, inp in enumerate(robot.inputs):
            if inp.kind == "region":
                mean = rays[:, inp.start : inp.start + inp.count].mean(axis=1)
                assert np.array_equal(bits[:, i], (mean < inp.threshold).astype(int))
    # in front of the obstacle's face both front halves fire, the sides do not
    _, b = scan(world, robot, np.array([1.1, 1.0, 0.0]))
    got = dict(zip(robot.input_names, b))
    assert (got["LS"], got["RS"], got["FL"], got["FR"], got["L"], got["R"]) == (1, 1, 1, 1, 0, 0)
    # obstacle face on the right only: RS, not LS (the paper's 01)
    _, b = scan(world, robot, np.array([1.15, 1.55, -0.6]))
    got = dict(zip(robot.input_names, b))
    assert (got["LS"], got["RS"]) == (0, 1)
    assert region_means(robot, scan(world, robot, np.array([1.1, 1.0, 0.0]))[0])["LS"] < 0.25


def test_range_noise_is_counter_based_and_gaussian(paper):
    world, robot = paper
    pose = np.array([0.6, 1.0, 0.2])
    clean, _ = scan(world, robot, pose)
    noisy, _ = scan(world, robot, pose, seeds=5, tick=9, noise=True)
    again, _ = scan(world, robot, pose, seeds=5, tick=9, noise=True)
    other, _ = scan(world, robot, pose, seeds=5, tick=10, noise=True)
    assert np.array_equal(noisy, again)
    assert not np.array_equal(noisy, other)
    hit = clean < robot.max_range
    draws = sample("gaussian", 0.01, 5, 9, STREAM_RANGE, robot.rays)[0]
    assert np.allclose((noisy - clean)[hit], draws[hit], atol=1e-12)
    x = sample("gaussian", 1.0, np.arange(64), 3, STREAM_RANGE, 4096).ravel()
    assert abs(x.mean()) < 0.01 and abs(x.std() - 1.0) < 0.01
    assert abs((np.abs(x) > 1.96).mean() - 0.05) < 0.005
    u = sample("uniform", 0.5, np.arange(64), 3, STREAM_RANGE, 4096).ravel()
    assert u.min() >= -0.5 and u.max() <= 0.5 and abs(u.std() - 0.5 / math.sqrt(3)) < 0.003


def test_casting_only_wanted_regions_gives_the_same_bits(paper):
    world, robot = paper
    poses = free_poses(world, 50, seed=5, margin=0.05)
    seeds = as_seeds(np.arange(50))
    full = Laser(world, robot)
    full.set_span((0, robot.rays))
    ref = full.sense(poses, seeds, 4)
    for wanted in (["LS", "RS"], ["FL", "FR", "L", "R"], ["R", "GL"]):
        want = np.array([n in wanted for n in robot.input_names])
        las = Laser(world, robot, want)
        assert las.n_cast < robot.rays
        bits = las.sense(poses, seeds, 4)
        assert np.array_equal(bits[:, want], ref[:, want])


def test_goal_bits(paper):
    world, robot = paper  # goal at (2.6, 1.0), tolerance 0.15
    cases = [
        ((2.0, 1.0, 0.0), (0, 0, 0)),  # ahead
        ((2.0, 1.0, -0.5), (1, 0, 0)),  # goal 29 deg to the left
        ((2.0, 1.0, 0.5), (0, 1, 0)),  # to the right
        ((2.0, 1.0, math.pi), (1, 1, 0)),  # behind
        ((2.55, 1.0, 0.0), (0, 0, 1)),
    ]  # within tolerance
    for pose, want in cases:
        _, b = scan(world, robot, np.array(pose))
        got = dict(zip(robot.input_names, b))
        assert (got["GL"], got["GR"], got["AT"]) == want, pose
