"""First contact of a swept circle with a segment, compiled: Chipmunk's segment query, operation for operation.

:func:`sweep_alpha` is what pymunk's ``Shape.segment_query(a, b, radius)`` answers for a
static segment of radius 0 (``cpShapeSegmentQuery`` of Chipmunk 7 / Munk2D): the fraction of
the move a-b at which a circle of ``radius`` first touches the segment, or ``inf`` when it
does not. The arithmetic is Chipmunk's, in its order and on doubles (no fused multiply-adds:
numba does not contract without fast-math, and x86-64 pymunk builds have none), so the
answer is pymunk's bit for bit; ``tests/test_sim_contact.py`` holds the two equal on random
and constructed moves. Compiled, a robot's contact is resolved inside the motion kernel
instead of through one Python call per candidate segment.
"""

from __future__ import annotations

import math

from numba import njit

__all__ = ["NO_HIT", "sweep_alpha"]

NO_HIT = math.inf
_DBL_MIN = 2.2250738585072014e-308  # CPFLOAT_MIN: cpvnormalize adds it so a zero vector stays finite


@njit(inline="always", cache=True)
def _circle_alpha(cx: float, cy: float, x: float, y: float, ex: float, ey: float, r2: float) -> float:
    # CircleSegmentQuery with r1 = 0 (a segment's end cap): the first t in [0, 1] at distance r2
    dax, day = x - cx, y - cy
    dbx, dby = ex - cx, ey - cy
    rsum = 0.0 + r2
    aa = dax * dax + day * day
    ab = dax * dbx + day * dby
    bb = dbx * dbx + dby * dby
    qa = aa - 2.0 * ab + bb
    qb = ab - aa
    det = qb * qb - qa * (aa - rsum * rsum)
    if det >= 0.0:
        t = (-qb - math.sqrt(det)) / qa
        if 0.0 <= t and t <= 1.0:
            return t
    return NO_HIT


@njit(cache=True, error_model="numpy")
def sweep_alpha(
    ax: float, ay: float, bx: float, by: float, x: float, y: float, ex: float, ey: float, radius: float
) -> float:
    """Fraction of the move (x, y) -> (ex, ey) at which a circle of ``radius`` first touches a-b (``inf``: never)."""
    # the start's nearest point on the segment (cpSegmentShapePointQuery): touching already = 0
    dx, dy = ax - bx, ay - by
    t = (dx * (x - bx) + dy * (y - by)) / (dx * dx + dy * dy)
    t = 1.0 if not t < 1.0 else t  # cpfclamp01 = cpfmax(0, cpfmin(t, 1)): NaN -> 1
    t = 0.0 if 0.0 > t else t
    px, py = x - (bx + dx * t), y - (by + dy * t)
    if math.sqrt(px * px + py * py) - 0.0 <= radius:
        return 0.0
    # cpSegmentShapeSegmentQuery, the segment's own radius 0
    vx, vy = bx - ax, by - ay
    inv = 1.0 / (math.sqrt(vx * vx + vy * vy) + _DBL_MIN)
    nx, ny = vy * inv, -(vx * inv)  # cpvrperp(cpvnormalize(b - a))
    d = (ax - x) * nx + (ay - y) * ny
    r = 0.0 + radius
    fx, fy = (-nx, -ny) if d > 0.0 else (nx, ny)
    ox, oy = fx * r - x, fy * r - y
    sax, say = ax + ox, ay + oy
    sbx, sby = bx + ox, by + oy
    mx, my = ex - x, ey - y
    if (mx * say - my * sax) * (mx * sby - my * sbx) <= 0.0:
        d_off = d + (-r if d > 0.0 else r)
        ad = -d_off
        bd = (mx * nx + my * ny) - d_off
        if ad * bd < 0.0:
            return ad / (ad - bd)
        return NO_HIT
    if r != 0.0:
        a1 = _circle_alpha(ax, ay, x, y, ex, ey, radius)
        a2 = _circle_alpha(bx, by, x, y, ex, ey, radius)
        # Chipmunk keeps the second cap unless the first is strictly earlier; a miss is alpha 1
        # there, so a first-cap contact at exactly 1 loses to a second-cap miss
        if (a1 if a1 != NO_HIT else 1.0) < (a2 if a2 != NO_HIT else 1.0):
            return a1
        return a2
    return NO_HIT
