"""Planning time against world size: the automatic topological map and a reference path.

Worlds are generated clutter: small random boxes in a walled square arena whose side grows
with the count (about one box per 0.25 m^2), a start in one corner and the goal in the
other, so the reference path needs the map. For each size this run measures

* ``plan s``: a fresh world's map (nodes off the convex corners, the visibility edges
  through the segment grid) plus the reference path (Dijkstra waypoints and potential
  fields between them): what ``subsume plan`` and the fitness's Path term pay once per world;
* ``brute s``: the reference, the same edges tested pair by pair against every segment
  with numpy (:func:`subsume.sim.planning.visible`, what the map did before), timed on a
  sample of pairs in this run and scaled to all pairs; ``ratio`` is brute over the grid's
  edge time, and ``agree`` says whether the sampled pairs got the same answers both ways.

The floor: 2,000 segments plan in at most 2 s, judged on the process's CPU
seconds (``cpu s``; the planner is single-threaded, so on an idle machine that is the wall
time, while on the shared 2 cores the wall time ``plan s`` also counts other jobs' turns).

    python benchmarks/planning.py [--quick] [--sizes N ...]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from subsume.sim import planning  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.roadmap import clear_pairs  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.world import Obstacle, World, arena_walls  # noqa: E402 - imported after the line that makes it possible

FLOOR_SEGMENTS = 2000
FLOOR_SECONDS = 2.0
SIZES = (8, 100, 500, 2000, 5000)
QUICK = (8, 100, 500)
BOX = 0.12  # m, the largest box side


def clutter(segments: int, seed: int = 0) -> World:
    """About ``segments`` segments: (segments - 4) / 4 boxes and the four walls."""
    rng = np.random.default_rng(seed)
    n = max((segments - 4) // 4, 1)
    side = max(3.0, float(np.sqrt(n)) * 0.5)
    obs = []
    for i in range(n):
        x, y = rng.uniform(0.3, side - 0.3 - BOX, 2)
        w, h = rng.uniform(0.3 * BOX, BOX, 2)
        obs.append(Obstacle(f"box{i}", "obstacle", np.array([[x, y], [x + w, y], [x + w, y + h], [x, y + h]]), True))
    return World(
        f"clutter{segments}", (side, side), tuple(obs) + tuple(arena_walls(side, side)), goal=(side - 0.15, side - 0.15)
    )


def brute_time(world: World, pts: np.ndarray, sample: int, rng: np.random.Generator) -> tuple[float, bool]:
    """Seconds the all-segments test would take for every pair, and whether it agrees with the grid."""
    n = len(pts)
    pairs = n * (n - 1) // 2
    k = min(sample, pairs)
    u = rng.integers(0, n, k)
    v = (u + 1 + rng.integers(0, n - 1, k)) % n
    t0 = time.perf_counter()
    ref = [planning.visible(world, pts[a], pts[b], planning.ROBOT_RADIUS) for a, b in zip(u, v)]
    dt = time.perf_counter() - t0
    edges = {tuple(e) for e in clear_pairs(world.segments, planning.ROBOT_RADIUS, pts).tolist()}
    agree = all(r == ((min(a, b), max(a, b)) in edges) for r, a, b in zip(ref, u.tolist(), v.tolist()))
    return dt / k * pairs, agree


@dataclass(frozen=True, kw_only=True)
class SizeResult:
    """One world size's timings (seconds) and checks."""

    segments: int
    nodes: int
    edges: int
    map_s: float
    path_s: float
    plan_s: float
    plan_cpu: float
    edge_s: float
    brute_s: float
    ratio: float  # brute_s / edge_s: the grid's edge tests against testing every segment per pair
    agree: bool  # the sampled pairs got the same answers both ways
    reached: bool  # the reference path ends at the goal
    clearance: float  # the path's least distance to a segment (m)

    @property
    def ok(self) -> bool:
        return self.agree and self.reached and self.clearance >= planning.ROBOT_RADIUS - 1e-9


@dataclass(frozen=True, kw_only=True)
class Result:
    """What :func:`run` measured: a row per size, and the floor's verdict (None: no size near it)."""

    rows: tuple[SizeResult, ...]
    floor_met: bool | None

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.rows) and self.floor_met is not False


def measure(segments: int, sample: int, seed: int = 0) -> SizeResult:
    """Plan once in a fresh clutter world of about ``segments`` segments."""
    world = clutter(segments, seed)
    start = np.array([0.15, 0.15])
    c0, t0 = time.process_time(), time.perf_counter()
    g = planning.topological_map(world)
    t1 = time.perf_counter()
    ref = planning.reference_path(world, start)
    c2, t2 = time.process_time(), time.perf_counter()
    pts = np.array([g.nodes[n]["pos"] for n in g.nodes], float).reshape(-1, 2)
    # the grid's share of the map: the edge tests alone (on the grid the map built)
    t3 = time.perf_counter()
    clear_pairs(world.segments, planning.ROBOT_RADIUS, pts)
    edge_s = time.perf_counter() - t3
    brute, agree = brute_time(world, pts, sample, np.random.default_rng(seed)) if len(pts) > 1 else (0.0, True)
    return SizeResult(
        segments=len(world.segments),
        nodes=g.number_of_nodes(),
        edges=g.number_of_edges(),
        map_s=t1 - t0,
        path_s=t2 - t1,
        plan_s=t2 - t0,
        plan_cpu=c2 - c0,
        edge_s=edge_s,
        brute_s=brute,
        ratio=brute / edge_s if edge_s > 0 else float("inf"),
        agree=agree,
        reached=bool(np.allclose(ref[-1], world.goal)),
        clearance=min(world.clearance(p) for p in ref),
    )


def run(sizes: tuple[int, ...] = SIZES, sample: int = 400) -> Result:
    """Each size measured once, after a warm-up that compiles (or loads) the grid's kernels."""
    measure(100, 10)
    rows = tuple(measure(n, sample) for n in sizes)
    near = [r for r in rows if FLOOR_SEGMENTS <= r.segments <= 1.1 * FLOOR_SEGMENTS]
    return Result(rows=rows, floor_met=all(r.plan_cpu <= FLOOR_SECONDS for r in near) if near else None)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help=f"sizes {QUICK} (the smoke test)")
    ap.add_argument("--sizes", type=int, nargs="+", help=f"segment counts (default {SIZES})")
    ap.add_argument("--sample", type=int, default=400, help="pairs timed with the all-segments test (default 400)")
    a = ap.parse_args(argv)
    res = run(tuple(a.sizes or (QUICK if a.quick else SIZES)), a.sample)
    print("planning: automatic map + reference path in generated clutter; reference = all-segments test per pair")
    print(
        f"{'segments':>8} {'nodes':>6} {'edges':>7} {'map s':>7} {'path s':>7} {'plan s':>7} {'cpu s':>7} "
        f"{'edges s':>8} {'brute s':>8} {'ratio':>7} agree reached clearance"
    )
    for r in res.rows:
        print(
            f"{r.segments:8d} {r.nodes:6d} {r.edges:7d} {r.map_s:7.3f} {r.path_s:7.3f} "
            f"{r.plan_s:7.3f} {r.plan_cpu:7.3f} {r.edge_s:8.3f} {r.brute_s:8.2f} {r.ratio:7.1f} "
            f"{'yes' if r.agree else 'NO':>5} {'yes' if r.reached else 'NO':>7} {r.clearance:9.3f}"
        )
        if FLOOR_SEGMENTS <= r.segments <= 1.1 * FLOOR_SEGMENTS:
            met = r.plan_cpu <= FLOOR_SECONDS
            print(
                f"floor: {r.segments} segments plan in {r.plan_cpu:.3f} s of CPU ({r.plan_s:.3f} s wall) "
                f"(<= {FLOOR_SECONDS:g} s): {'PASS' if met else 'FAIL'}"
            )
    print("result: " + ("PASS" if res.ok else "FAIL"))
    return 0 if res.ok else 1


if __name__ == "__main__":
    sys.exit(main())
