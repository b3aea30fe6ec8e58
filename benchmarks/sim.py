"""Simulator speed: robot-steps per second, batched and compiled, against a plain reference.

The reference is what a straightforward simulator does: per robot, per tick, one pymunk
segment query per laser ray (682), the region means in numpy, the stack stepped by the
plain ``Machine``, the move swept by a pymunk query. Both run the paper's world, the
paper robot with all 682 rays cast, noise on, the hand-designed avoider, in this run.

    python benchmarks/sim.py [--quick]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from subsume import Machine, load_stack  # noqa: E402
from subsume.layer import unpack_fields  # noqa: E402
from subsume.sim.episodes import run_episodes  # noqa: E402
from subsume.sim.laser import pymunk_space, reference_scan  # noqa: E402
from subsume.sim.robot import load_robot  # noqa: E402
from subsume.sim.world import load_world  # noqa: E402

FLOOR_RATE = 100_000     # robot-steps/s at B = 100 (issue 3)
FLOOR_RATIO = 100.0      # x the reference


def reference_rate(stack, world, robot, starts: np.ndarray, steps: int, seed: int = 0) -> float:
    """Robot-steps/s of the plain per-robot, per-ray pymunk simulator."""
    space, shapes = pymunk_space(world, with_shapes=True)
    rng = np.random.default_rng(seed)
    regions = [(i.name, i.start, i.count, i.threshold) for i in robot.inputs if i.kind == "region"]
    fields = stack.actuators["motors"]
    n = 0
    t0 = time.perf_counter()
    for start in starts:
        x, y, th = (float(v) for v in start)
        m = Machine(stack)
        for _ in range(steps):
            rays = reference_scan(space, robot, np.array([x, y, th]))
            hit = rays < robot.max_range
            rays[hit] = np.clip(rays[hit] + rng.normal(0, robot.range_noise.scale, hit.sum()), 0, robot.max_range)
            bits = {name: int(rays[s:s + c].mean() < thr) for name, s, c, thr in regions}
            out = m.step({k: bits[k] for k in stack.sensors})["motors"]
            f = unpack_fields(fields, out.data)
            d, mag = int(f["dir"]), int(f["mag"])
            if out.valid and mag:
                if d in (1, 2):
                    a = robot.turn[mag] + rng.uniform(-1, 1) * robot.turn_noise.scale
                    th += a if d == 1 else -a
                else:
                    s = (robot.advance[mag] + rng.uniform(-1, 1) * robot.advance_noise.scale) * (1 if d == 0 else -1)
                    ex, ey = x + s * math.cos(th), y + s * math.sin(th)
                    hits = [q.alpha for q in (sh.segment_query((x, y), (ex, ey), robot.radius) for sh in shapes)
                            if q is not None]
                    a = max(min(hits) - 1e-9 / abs(s), 0.0) if hits else 1.0
                    x, y = x + a * (ex - x), y + a * (ey - y)
            n += 1
    return n / (time.perf_counter() - t0)


def fast_rate(stack, world, robot, starts: np.ndarray, steps: int, repeats: int, parallel: bool = False
              ) -> tuple[float, int]:
    seeds = np.arange(len(starts))
    run_episodes(stack, world, robot, starts[:2], seeds[:2], max_steps=2, cast_all=True)  # compile/load
    best, total = 0.0, 0
    for _ in range(repeats):
        t0 = time.perf_counter()
        ep = run_episodes(stack, world, robot, starts, seeds, max_steps=steps, cast_all=True, parallel=parallel)
        dt = time.perf_counter() - t0
        best = max(best, ep.n_steps.sum() / dt)
        total = int(ep.n_steps.sum())
    return best, total


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="tiny sizes (a smoke test, no floors checked)")
    ap.add_argument("--parallel", action="store_true", help="also time the multi-threaded laser")
    args = ap.parse_args(argv)
    world = load_world(ROOT / "examples/paper/world.yaml")
    robot = load_robot("paper")
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    base = np.array(world.starts)
    steps, repeats, ref_robots, ref_steps = (20, 1, 2, 3) if args.quick else (300, 3, 10, 20)
    sizes = (10,) if args.quick else (100, 2000)
    print(f"world {world.name}: {len(world.segments)} segments; robot {robot.name}: {robot.rays} rays cast, "
          f"noise on; stack {stack.name}; K = {steps}")
    ref = reference_rate(stack, world, robot, base[np.arange(ref_robots) % len(base)], ref_steps)
    print(f"reference (per robot, per ray pymunk segment queries): {ref:12,.0f} robot-steps/s "
          f"({ref_robots} robots x {ref_steps} steps)")
    ok = True
    for b in sizes:
        starts = base[np.arange(b) % len(base)]
        modes = [False, True] if args.parallel else [False]
        for par in modes:
            rate, n = fast_rate(stack, world, robot, starts, steps, repeats, par)
            tag = f"B = {b:4d}{' parallel' if par else ''}"
            line = f"batched {tag}: {rate:12,.0f} robot-steps/s  ({n:,} steps, best of {repeats})  " \
                   f"ratio {rate / ref:7.1f}x"
            if b == 100 and not par and not args.quick:
                good = rate >= FLOOR_RATE and rate / ref >= FLOOR_RATIO
                ok &= good
                line += f"   floors >= {FLOOR_RATE:,}/s and >= {FLOOR_RATIO:.0f}x: {'PASS' if good else 'FAIL'}"
            print(line)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
