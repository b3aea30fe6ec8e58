"""The compiled contact query is pymunk's ``Shape.segment_query`` bit for bit, and the motion
built on it stops where a per-segment pymunk loop stops."""

import math
import platform

import numpy as np
import pymunk
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from subsume.sim.contact import NO_HIT, sweep_alpha
from subsume.sim.families import generate
from subsume.sim.laser import pymunk_space
from subsume.sim.motion import BACKOFF, Motion
from subsume.sim.robot import load_robot

# pymunk's x86-64 wheels have no fused multiply-adds, and numba contracts none without
# fast-math: the two compute the same doubles. Elsewhere (aarch64 compilers contract by
# default) the answers may differ in the last bits.
EXACT = platform.machine().lower() in ("x86_64", "amd64")


@njit(cache=True, error_model="numpy")
def _alphas(segs, moves, radii):
    out = np.empty(segs.shape[0])
    for i in range(segs.shape[0]):
        s, m = segs[i], moves[i]
        out[i] = sweep_alpha(s[0], s[1], s[2], s[3], m[0], m[1], m[2], m[3], radii[i])
    return out


def pymunk_alphas(segs, moves, radii):
    space = pymunk.Space()
    shapes = [pymunk.Segment(space.static_body, (ax, ay), (bx, by), 0.0) for ax, ay, bx, by in segs.tolist()]
    space.add(*shapes)  # a shape's world-space geometry is cached when it joins a space
    out = np.empty(len(segs))
    for i, (sh, (x, y, ex, ey), r) in enumerate(zip(shapes, moves.tolist(), radii.tolist())):
        q = sh.segment_query((x, y), (ex, ey), r)
        out[i] = NO_HIT if q is None else q.alpha
    return out


def assert_same(got, ref):
    if EXACT:
        assert np.array_equal(got, ref), np.flatnonzero(got != ref)[:10]
    else:  # pragma: no cover - not x86-64
        assert np.array_equal(np.isinf(got), np.isinf(ref))
        np.testing.assert_allclose(got[np.isfinite(ref)], ref[np.isfinite(ref)], rtol=0, atol=1e-12)


def constructed_moves(n, seed):
    """Random segments and moves, and the awkward kinds: axis-aligned and zero-length segments,
    moves along a segment's line, starts exactly a radius from an end."""
    rng = np.random.default_rng(seed)
    segs = rng.uniform(-1, 1, (n, 4))
    moves = np.empty((n, 4))
    moves[:, :2] = rng.uniform(-1.2, 1.2, (n, 2))
    moves[:, 2:] = moves[:, :2] + rng.normal(0, 0.3, (n, 2))
    radii = rng.choice([0.0, 0.05, 0.1, 0.3], n)
    k = n // 6
    segs[:k, 3] = segs[:k, 1]  # horizontal
    segs[k : 2 * k, 2] = segs[k : 2 * k, 0]  # vertical
    segs[2 * k : 3 * k, 2:] = segs[2 * k : 3 * k, :2]  # a point
    on = slice(3 * k, 4 * k)  # along the segment's own line
    u, v = rng.uniform(-0.5, 1.5, (k, 1)), rng.uniform(-0.5, 1.5, (k, 1))
    moves[on, :2] = segs[on, :2] + u * (segs[on, 2:] - segs[on, :2])
    moves[on, 2:] = segs[on, :2] + v * (segs[on, 2:] - segs[on, :2])
    cap = slice(4 * k, 5 * k)  # starting a radius from an end
    ang = rng.uniform(0, 2 * np.pi, k)
    moves[cap, 0] = segs[cap, 0] + radii[cap] * np.cos(ang)
    moves[cap, 1] = segs[cap, 1] + radii[cap] * np.sin(ang)
    moves[cap, 2:] = moves[cap, :2] + rng.normal(0, 0.2, (k, 2))
    return segs, moves, radii


def test_contact_query_is_pymunks_bit_for_bit():
    segs, moves, radii = constructed_moves(30_000, seed=0)
    ref = pymunk_alphas(segs, moves, radii)
    got = _alphas(segs, moves, radii)
    assert_same(got, ref)
    hit = np.isfinite(ref)
    # misses, touching starts (alpha 0) and contacts along the move all occur
    assert (~hit).sum() > 5000 and (ref == 0.0).sum() > 3000 and ((ref > 0) & hit).sum() > 1000


coord = st.floats(-2.0, 2.0, allow_nan=False, allow_subnormal=False)


@settings(max_examples=400, deadline=None)
@given(
    ax=coord,
    ay=coord,
    bx=coord,
    by=coord,
    s=st.floats(-0.5, 1.5),
    off=st.floats(0.0, 0.4),
    heading=st.floats(-math.pi, math.pi),
    length=st.floats(1e-6, 0.5),
    radius=st.sampled_from([0.0, 0.05, 0.1]),
)
def test_grazing_moves_match_pymunk(ax, ay, bx, by, s, off, heading, length, radius):
    # starts at a chosen distance from the segment's line (often exactly the radius), any heading
    dx, dy = bx - ax, by - ay
    norm = math.hypot(dx, dy) or 1.0
    x = ax + s * dx - off * dy / norm
    y = ay + s * dy + off * dx / norm
    move = np.array([[x, y, x + length * math.cos(heading), y + length * math.sin(heading)]])
    seg, r = np.array([[ax, ay, bx, by]]), np.array([radius])
    assert_same(_alphas(seg, move, r), pymunk_alphas(seg, move, r))


def reference_move(shapes, robot, x, y, ex, ey):
    """Where a move ends by a pymunk query against every segment (the motion's contract):
    the earliest contact, 1e-9 m short of it, skipping a segment the start touches and heads away from."""
    best = None
    for sh in shapes:
        q = sh.segment_query((x, y), (ex, ey), robot.radius)
        if q is None:
            continue
        if q.alpha == 0.0:
            near = sh.point_query((x, y))
            nx, ny = x - near.point.x, y - near.point.y
            if (nx or ny) and (ex - x) * nx + (ey - y) * ny >= 0.0:
                continue
        best = q.alpha if best is None else min(best, q.alpha)
    if best is None:
        return ex, ey, False
    f = max(best - BACKOFF / math.hypot(ex - x, ey - y), 0.0)
    return x + f * (ex - x), y + f * (ey - y), True


@pytest.mark.parametrize("family", ["clutter", "rooms"])
def test_motion_stops_where_pymunk_does(family):
    robot = load_robot("paper")
    world = generate(family, 5)
    rng = np.random.default_rng(1)
    poses = []
    while len(poses) < 400:  # many near a wall, so that most moves meet one
        p = (rng.uniform(0, world.width), rng.uniform(0, world.height), rng.uniform(-math.pi, math.pi))
        if world.inside_obstacle(p) is None and robot.radius <= world.clearance(p) < robot.radius + 0.03:
            poses.append(p)
    poses = np.array(poses)
    poses[:50, :2] = poses[:50, :2].round(1)  # some on grid lines, the walls' coordinates
    poses = np.array([p for p in poses if world.inside_obstacle(p) is None and world.clearance(p) >= robot.radius])
    n = len(poses)
    mags = rng.integers(1, 16, n)
    dirs = rng.choice([0, 3], n)
    before = poses.copy()
    hit, _ = Motion(world, robot).move(
        np.arange(n), poses, np.arange(n, dtype=np.uint64), 0, dirs, mags, np.ones(n, bool), noise=False
    )
    _, shapes = pymunk_space(world, with_shapes=True)
    for b in range(n):
        x, y, th = before[b]
        dist = robot.advance[mags[b]] * (-1.0 if dirs[b] == 3 else 1.0)
        rx, ry, rhit = reference_move(shapes, robot, x, y, x + dist * math.cos(th), y + dist * math.sin(th))
        assert bool(hit[b]) == rhit and (poses[b, 0], poses[b, 1]) == (rx, ry), b
    assert 50 < hit.sum() < n - 50
