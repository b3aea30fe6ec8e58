"""Back faces: the laser skips a polygon's edges seen from its inside, and every reading of a
pose a robot can take stays bit for bit what testing every edge gives."""

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from subsume.sim.families import FAMILIES, generate
from subsume.sim.geometry import chain_grid
from subsume.sim.laser import Laser
from subsume.sim.robot import load_robot
from subsume.sim.world import Obstacle, World, arena_walls
from subsume.sim.world_spec import load_world

ROOT = Path(__file__).resolve().parent.parent
ROBOT = load_robot("paper")


def readings(world, poses, cull, max_edges=None):
    las = Laser(world, ROBOT, cull=cull)
    las.set_span((0, ROBOT.rays))
    if max_edges is not None:
        las.grid = chain_grid(world.segments, max_edges=max_edges)
    out = np.zeros((len(poses), ROBOT.rays))
    las.sense(np.asarray(poses, float), np.arange(len(poses), dtype=np.uint64), 3, rays_out=out)
    return out


def robot_poses(world, n, seed):
    """Poses a robot of the paper's radius can take: outside every obstacle, clear of every segment."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        p = (rng.uniform(0, world.width), rng.uniform(0, world.height), rng.uniform(-math.pi, math.pi))
        if world.inside_obstacle(p) is None and world.clearance(p) >= ROBOT.radius:
            out.append(p)
    return out


def hard_poses(world, n, seed):
    """Poses whose rays go exactly through polygon vertices (silhouettes among them), and poses
    on the line of an edge, looking along it: where a back face and a front face meet."""
    rng = np.random.default_rng(seed)
    ang = ROBOT.ray_angles()
    segs = world.segments[world.segment_sides != 0]
    out = []
    while len(out) < n:
        ax, ay, bx, by = segs[rng.integers(len(segs))]
        k = int(rng.integers(0, ROBOT.rays))
        if rng.random() < 0.5:
            x, y, _ = robot_poses(world, 1, int(rng.integers(1 << 30)))[0]
        else:
            s = rng.uniform(1.05, 3.0)
            x, y = ax + s * (bx - ax), ay + s * (by - ay)
        p = (x, y, math.atan2(ay - y, ax - x) - ang[k])
        if (
            0 < x < world.width
            and 0 < y < world.height
            and world.inside_obstacle(p) is None
            and world.clearance(p) >= ROBOT.radius
        ):
            out.append(p)
    return out


def test_sides_of_polygons_and_segments():
    ccw = Obstacle("ccw", "obstacle", np.array([[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]))
    cw = Obstacle("cw", "obstacle", np.array([[3.0, 1.0], [3.0, 2.0], [4.0, 2.0], [4.0, 1.0]]))
    bow = Obstacle("bow", "obstacle", np.array([[1.0, 3.0], [2.0, 4.0], [2.0, 3.0], [1.0, 4.0]]))  # self-crossing
    fence = Obstacle("fence", "segment", np.array([[3.0, 3.0], [4.0, 3.5]]), False)
    w = World("sides", (5.0, 5.0), (ccw, cw, bow, fence) + tuple(arena_walls(5.0, 5.0)))
    assert w.segment_sides.tolist() == [1.0] * 4 + [-1.0] * 4 + [0.0] * 4 + [0.0] + [0.0] * 4


@pytest.mark.parametrize("family", FAMILIES)
def test_culled_readings_are_the_full_readings(family):
    world = generate(family, 11)
    assert (world.segment_sides != 0).any()
    poses = robot_poses(world, 120, seed=1) + hard_poses(world, 120, seed=2)
    assert np.array_equal(readings(world, poses, True), readings(world, poses, False))


@pytest.mark.parametrize("name", ["obstacles.wrl", "room.wrl", "bug.wrl", "obstacle.wrl", "empty.wrl"])
def test_culled_readings_are_the_full_readings_in_the_lab(name):
    world = load_world(ROOT / "examples" / "lab" / name)
    assert (world.segment_sides != 0).all()  # the lab's walls are polygons too
    poses = robot_poses(world, 150, seed=3) + hard_poses(world, 150, seed=4)
    assert np.array_equal(readings(world, poses, True), readings(world, poses, False))


@settings(max_examples=60, deadline=None)
@given(st.integers(3, 9), st.integers(0, 2**31), st.booleans())
def test_random_polygons(n, seed, clockwise):
    """Star-shaped polygons (convex and not) of either orientation, seen from around them."""
    rng = np.random.default_rng(seed)
    a = (np.arange(n) + rng.uniform(0.1, 0.9, n)) * (2 * math.pi / n)  # the centre inside
    r = rng.uniform(0.2, 1.0, n)
    pts = np.stack([2.5 + r * np.cos(a), 2.5 + r * np.sin(a)], 1)
    pts = pts[::-1] if clockwise else pts
    world = World("poly", (5.0, 5.0), (Obstacle("p", "obstacle", pts),) + tuple(arena_walls(5.0, 5.0)))
    assert (world.segment_sides[:n] == (-1.0 if clockwise else 1.0)).all()
    poses = robot_poses(world, 10, seed) + hard_poses(world, 10, seed + 1)
    assert np.array_equal(readings(world, poses, True), readings(world, poses, False))


def test_culling_is_in_effect():
    """Seen from inside a box (no robot gets there), a culled scan sees through the box's
    walls: the check above compares two different computations, not one twice."""
    box = Obstacle("box", "obstacle", np.array([[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]))
    world = World("inside", (3.0, 3.0), (box,) + tuple(arena_walls(3.0, 3.0)))
    pose = [(1.5, 1.5, 0.0)]
    full, culled = readings(world, pose, False)[0], readings(world, pose, True)[0]
    assert full.max() < 0.75  # every ray meets the box
    assert culled.min() > 0.9  # every ray leaves it: the arena walls


@pytest.mark.parametrize("world", [f"family:{f}" for f in FAMILIES] + ["lab:obstacles.wrl", "lab:room.wrl"])
def test_chains_read_what_lone_segments_read(world):
    """The laser's grid lists chains (a vertex two edges share is looked up once): readings,
    also through vertices and along edge lines, are those of every segment on its own."""
    kind, name = world.split(":")
    w = generate(name, 12) if kind == "family" else load_world(ROOT / "examples" / "lab" / name)
    gs = chain_grid(w.segments)[7]
    assert np.diff(gs).max() > 1  # there are chains to share vertices
    poses = robot_poses(w, 100, seed=5) + hard_poses(w, 100, seed=6)
    assert np.array_equal(readings(w, poses, True), readings(w, poses, True, max_edges=1))
    assert np.array_equal(readings(w, poses, False), readings(w, poses, False, max_edges=1))
