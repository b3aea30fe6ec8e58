"""The segment grid: the laser and the motion give bit for bit what a loop over every segment
gives; poses on edge lines; a robot that starts touching a wall can leave it."""

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from subsume.sim.families import generate
from subsume.sim.geometry import chain_grid, segment_grid
from subsume.sim.laser import Laser, pymunk_space, reference_scan, scan
from subsume.sim.motion import Motion
from subsume.sim.robot import load_robot
from subsume.sim.world import Obstacle, World, arena_walls
from subsume.sim.world_spec import load_world

ROOT = Path(__file__).resolve().parent.parent
LAB = ROOT / "examples" / "lab"


def flat(segs):
    """The motion's grid with one cell: the kernel loops over every segment (the reference)."""
    return segment_grid(np.asarray(segs)[:, :4], cell=1e9).arrays()


def flat_chains(segs, max_edges=8):
    """The laser's grid with one cell: the kernel tests every segment (the reference)."""
    return chain_grid(np.asarray(segs)[:, :4], cell=1e9, max_edges=max_edges)


def random_poses(world, n, seed):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        p = (rng.uniform(0, world.width), rng.uniform(0, world.height), rng.uniform(-math.pi, math.pi))
        if world.inside_obstacle(p) is None:
            out.append(p)
    return np.array(out)


@pytest.fixture(scope="module")
def robot():
    return load_robot("paper")


@pytest.fixture(scope="module")
def clutter():
    w = generate("clutter", 5, size=[6.0, 4.0], density=0.35)
    assert len(w.segments) > 150
    return w


def test_grid_is_a_real_index(clutter):
    g = segment_grid(clutter.segments)
    assert not g.flat and g.nx * g.ny > 50
    counts = np.diff(g.starts)
    assert counts.max() < len(clutter.segments) / 5  # a cell lists a few segments, not all
    assert segment_grid(clutter.segments) is g  # built once per world
    assert segment_grid(np.array(clutter.segments)[:8]).flat


@pytest.mark.parametrize("span", [None, (0, 682)])
def test_laser_through_the_grid_is_bit_for_bit_the_flat_loop(clutter, robot, span):
    poses = random_poses(clutter, 150, seed=1)
    seeds = np.arange(150, dtype=np.uint64)
    las = Laser(clutter, robot)
    las.set_span(span)  # None: the regions' rays only
    a, b = np.zeros((150, robot.rays)), np.zeros((150, robot.rays))
    bits_a = las.sense(poses, seeds, 4, rays_out=a).copy()
    las.grid = flat_chains(las.segs, max_edges=1)  # every segment on its own, every end found twice
    bits_b = las.sense(poses, seeds, 4, rays_out=b)
    assert np.array_equal(a, b) and np.array_equal(bits_a, bits_b)
    assert (a[:, 100:500] < robot.max_range).mean() > 0.5 and las.n_cast > 300


def test_chains_are_runs_of_segments_that_continue_each_other(clutter):
    segs = np.asarray(clutter.segments)
    ox, oy, cs, nx, ny, cstart, citems, gstart, gclosed = chain_grid(segs)
    assert gstart[0] == 0 and gstart[-1] == len(segs) and np.all(np.diff(gstart) >= 1)
    assert np.diff(gstart).max() <= 8 and np.diff(gstart).mean() > 3  # the boxes' edges go together
    for g in range(len(gstart) - 1):
        s, e = gstart[g], gstart[g + 1]
        assert np.array_equal(segs[s + 1 : e, :2], segs[s : e - 1, 2:])  # each starts where the last ended
        assert bool(gclosed[g]) == bool(np.array_equal(segs[e - 1, 2:], segs[s, :2]))
    # a cell lists every chain with a segment the segment grid lists there
    g = segment_grid(segs)
    owner = np.repeat(np.arange(len(gstart) - 1), np.diff(gstart))
    for c in range(nx * ny):
        want = np.unique(owner[g.items[g.starts[c] : g.starts[c + 1]]])
        assert np.array_equal(citems[cstart[c] : cstart[c + 1]], want)


def test_laser_through_the_grid_matches_pymunk(clutter, robot):
    poses = random_poses(clutter, 25, seed=2)
    rays, _ = scan(clutter, robot, poses)
    space = pymunk_space(clutter)
    ref = np.array([reference_scan(space, robot, p) for p in poses])
    assert np.abs(rays - ref).max() < 1e-9


def test_the_ray_table_window_is_bit_for_bit_the_atan2_window(clutter, robot):
    """Windows from pseudo-angles (atan2 only near a ray) read what the exact end angles read,
    also when a ray goes through a vertex or the robot stands on an edge's line."""
    rng = np.random.default_rng(7)
    poses = list(random_poses(clutter, 150, seed=5))
    ang = robot.ray_angles()
    for ax, ay, bx, by in np.asarray(clutter.segments)[rng.choice(len(clutter.segments), 60, replace=False)]:
        p = random_poses(clutter, 1, seed=int(rng.integers(1 << 30)))[0]
        k = int(rng.integers(0, robot.rays))
        poses.append((p[0], p[1], math.atan2(ay - p[1], ax - p[0]) - ang[k]))  # ray k through vertex a
        s = rng.uniform(1.2, 2.0)
        x, y = ax + s * (bx - ax), ay + s * (by - ay)  # on the edge's line
        if 0 < x < clutter.width and 0 < y < clutter.height and clutter.inside_obstacle((x, y, 0.0)) is None:
            poses.append((x, y, math.atan2(ay - by, ax - bx) - ang[k]))
    poses = np.array(poses)
    seeds = np.arange(len(poses), dtype=np.uint64)
    las = Laser(clutter, robot)
    las.set_span((0, robot.rays))
    a, b = np.zeros((len(poses), robot.rays)), np.zeros((len(poses), robot.rays))
    las.sense(poses, seeds, 2, rays_out=a)
    assert las.fan[2] > 0.0  # the table is in use for this robot
    las.fan = (np.full(1, np.inf), np.zeros(1, np.int64), 0.0)  # scale 0: every window from atan2
    las.sense(poses, seeds, 2, rays_out=b)
    assert np.array_equal(a, b)


def test_motion_through_the_grid_is_bit_for_bit_the_flat_loop(clutter, robot):
    starts = np.array([p for p in random_poses(clutter, 400, seed=3) if clutter.clearance(p) > robot.radius])[:120]
    n = len(starts)
    rng = np.random.default_rng(4)
    a, b = Motion(clutter, robot), Motion(clutter, robot)
    b.grid = flat(b.segs)
    pa, pb = starts.copy(), starts.copy()
    seeds, rows = np.arange(n, dtype=np.uint64), np.arange(n)
    hits = 0
    for t in range(60):
        dirs, mags = rng.integers(0, 4, n), rng.integers(0, 16, n)
        ha, _ = a.move(rows, pa, seeds, t, dirs, mags, np.ones(n, bool))
        hb, _ = b.move(rows, pb, seeds, t, dirs, mags, np.ones(n, bool))
        assert np.array_equal(pa, pb) and np.array_equal(ha, hb)
        hits += ha.sum()
    assert hits > 20  # the robots met the boxes


def test_issue_example_robot_on_an_edge_line(robot):
    # the centre lies on the line of edge 16, ray 446 runs along it: the edge is seen end-on
    # (nothing to cross), the ray meets the shared vertex of the next edge, 0.3 m away
    world = load_world(LAB / "obstacles.wrl")
    pose = np.array([0.5978951900809736, 0.5473262148356999, 2.371189757679656])
    rays, _ = scan(world, robot, pose)
    assert rays[446] == pytest.approx(0.3, abs=1e-9)
    ref = reference_scan(pymunk_space(world), robot, pose)
    others = np.arange(robot.rays) != 446
    assert np.abs(rays[others] - ref[others]).max() < 1e-9


def _edge_oracle(world, robot, pose, ref):
    """The exact first contact: pymunk's readings, except that a ray along an edge ignores that
    edge (pymunk divides rounding by rounding there and may report a hit short of the edge) and
    a ray through a vertex hits it (pymunk's answer there depends on rounding). Rays that pass
    near, not through, a vertex are reported as ambiguous (not exact)."""
    from pymunk import ShapeFilter

    x, y, th = pose
    ang = th + robot.ray_angles()
    d = np.stack([np.cos(ang), np.sin(ang)], 1)
    out, exact = ref.copy(), np.ones(robot.rays, bool)
    segs = world.segments
    lengths = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
    along_all = (
        np.abs(d[:, :1] * (segs[:, 3] - segs[:, 1]) - d[:, 1:] * (segs[:, 2] - segs[:, 0])) <= 1e-9 * lengths
    )  # (rays, segments)
    for k in np.flatnonzero(along_all.any(axis=1)):
        space, shapes = pymunk_space(world, with_shapes=True)
        space.remove(*[shapes[j] for j in np.flatnonzero(along_all[k])])
        end = (x + robot.max_range * d[k, 0], y + robot.max_range * d[k, 1])
        hit = space.segment_query_first((x, y), end, 0.0, ShapeFilter())
        out[k] = robot.max_range if hit is None else hit.alpha * robot.max_range
    for j, (ax, ay, bx, by) in enumerate(segs):
        along = along_all[:, j]
        for vx, vy in ((ax, ay), (bx, by)):
            v = np.array([vx - x, vy - y])
            r = math.hypot(*v)
            if r == 0 or r >= robot.max_range:
                continue
            off = np.abs(d[:, 0] * v[1] - d[:, 1] * v[0]) / r
            front = d @ v > 0
            graze = front & (off < 1e-12) & ~along
            out[graze] = np.minimum(out[graze], r)
            exact &= ~(front & (off < 1e-7) & ~graze & ~along)
    return out, exact


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(st.integers(0, 10_000), st.floats(1.02, 4.0), st.booleans(), st.integers(0, 681))
def test_poses_on_edge_lines_read_like_pymunk(edge, s, flip, ray):
    world = _EDGE_WORLD
    rob = _ROBOT
    segs = world.segments
    ax, ay, bx, by = segs[edge % len(segs)]
    if flip:
        ax, ay, bx, by = bx, by, ax, ay
    # a point on the edge's line beyond b, looking back along the edge with ray `ray`
    px, py = ax + s * (bx - ax), ay + s * (by - ay)
    if not (0 < px < world.width and 0 < py < world.height) or world.inside_obstacle((px, py)) is not None:
        return
    th = math.atan2(ay - py, ax - px) - rob.ray_angles()[ray]
    pose = np.array([px, py, th])
    rays, _ = scan(world, rob, pose)
    ref = reference_scan(_SPACE, rob, pose)
    want, exact = _edge_oracle(world, rob, pose, ref)
    assert np.abs(rays - want)[exact].max() < 1e-9
    assert exact[ray]


_EDGE_WORLD = load_world(LAB / "obstacles.wrl")
_ROBOT = load_robot("paper")
_SPACE = pymunk_space(_EDGE_WORLD)


def test_free_segment_seen_end_on_is_invisible(robot):
    # documented in docs/sim.md: a zero-thickness segment has nothing to cross end-on
    world = World(
        "end-on",
        (3.0, 3.0),
        (Obstacle("s", "segment", np.array([[1.0, 1.5], [2.0, 1.5]]), False),) + tuple(arena_walls(3.0, 3.0)),
    )
    k = int(np.argmin(np.abs(robot.ray_angles())))
    rays, _ = scan(world, robot, np.array([0.5, 1.5, -robot.ray_angles()[k]]))
    assert rays[k] == pytest.approx(2.5, abs=1e-9)  # the far wall, through the segment
    ref = reference_scan(pymunk_space(world), robot, np.array([0.5, 1.5, -robot.ray_angles()[k]]))
    assert ref[k] == pytest.approx(2.5, abs=1e-9)  # pymunk sees through it too


def test_a_robot_touching_a_wall_can_leave_it(robot):
    world = World("box", (2.0, 2.0), tuple(arena_walls(2.0, 2.0)))
    r = robot.radius
    for heading, free in ((0.0, True), (math.pi / 2, True), (math.pi, False), (0.3, True), (2.5, False)):
        mo = Motion(world, robot)
        p = np.array([[r, 1.0, heading]])  # touching the wall x = 0
        hit, _ = mo.move(
            np.zeros(1, np.int64),
            p,
            np.zeros(1, np.uint64),
            0,
            np.zeros(1, np.int64),
            np.full(1, 15),
            np.ones(1, bool),
            noise=False,
        )
        moved = math.hypot(p[0, 0] - r, p[0, 1] - 1.0)
        if free:
            assert not hit[0] and moved == pytest.approx(robot.advance[15], abs=1e-12), heading
        else:
            assert hit[0] and moved < 1e-6, heading
        assert p[0, 0] >= r - 1e-12  # never into the wall


def test_benchmark_smoke_measures_the_sweep():
    from support.benchmarks import load_benchmark

    r = load_benchmark("sim").run(quick=True)
    assert r.segments == 8 and r.reference > 0 and r.ok
    assert [b.batch for b in r.batches] == [10] and r.batches[0].rate > 0 and r.batches[0].steps > 0
    assert [w.segments for w in r.sweep][0] == 8 and len(r.sweep) == 3
    assert all(w.rate > 0 and w.reference > 0 and w.cpu_rate > 0 and w.floor is None for w in r.sweep)
    assert r.env_rate > 0 and r.env_rounds == 2 and r.env_floor_met is None


def test_clearance_near_a_start_through_the_grid_is_the_full_clearance(clutter, robot):
    from subsume.sim.batch import check_starts
    from subsume.sim.geometry import near_d2

    rng = np.random.default_rng(9)
    pts = np.stack([rng.uniform(0, clutter.width, 3000), rng.uniform(0, clutter.height, 3000)], 1)
    full = clutter.clearances(pts)
    for r in (robot.radius, 0.3):
        near = np.sqrt(near_d2(pts, r, clutter.segments, segment_grid(clutter.segments).arrays()))
        inside = full <= r
        assert inside.any() and (~inside).any()
        assert np.allclose(near[inside], full[inside], rtol=0, atol=1e-12) and np.isinf(near[~inside]).all()
    # a start that overlaps a box is refused, with its true clearance
    k = next(
        int(k)
        for k in np.flatnonzero((full < robot.radius - 1e-3) & (full > 1e-3))
        if clutter.inside_obstacle(pts[k]) is None
    )
    with pytest.raises(ValueError, match=f"clearance {full[k]:.3f} m"):
        check_starts(clutter, robot, np.array([[pts[k, 0], pts[k, 1], 0.0]]))
