"""Robot-ticks per second of the batched tick engine against a plain per-robot Python loop.

Both run the three-layer example (arrive over avoid over seek) on the same random
sensor stream in the same process; the loop steps one Machine per robot.

    python benchmarks/tick.py [--batch 1000] [--ticks 200] [--quick]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from subsume import BatchMachine, Machine, load_stack

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # the random sensor streams the tests use too
from support.randstack import random_sensor_stream  # noqa: E402 - imported after the line that makes it possible

FLOOR = 30  # batched robot-ticks/s over the per-robot loop, at B = 1000


@dataclass(frozen=True, kw_only=True)
class Result:
    """Robot-ticks per second of each side, and their ratio against the floor."""

    batch: int
    ticks: int
    batched: float  # BatchMachine, robot-ticks/s
    loop: float  # one Machine per robot in a Python loop, robot-ticks/s
    ratio: float  # batched / loop

    @property
    def floor_met(self) -> bool:
        return self.ratio >= FLOOR


def run(batch: int, ticks: int, loop_robots: int, seed: int = 1, repeat: int = 5) -> Result:
    """Time both sides on one random sensor stream of ``ticks`` ticks for ``batch`` robots."""
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    rng = np.random.default_rng(seed)
    stream = random_sensor_stream(rng, stack, ticks, batch)

    # best of `repeat` runs of each side: a burst of load elsewhere on the machine slows one
    # run, not the figure
    bm = BatchMachine(stack, batch)
    best = float("inf")
    for _ in range(repeat):
        bm.reset()
        t0 = time.perf_counter()
        for sensors in stream:
            bm.step(sensors)
        best = min(best, time.perf_counter() - t0)
    batched = batch * ticks / best

    # the loop is slow: time it on a slice of the robots, same ticks, same stream
    machines = [Machine(stack) for _ in range(loop_robots)]
    per_robot = [[{n: int(v[b]) for n, v in sensors.items()} for sensors in stream] for b in range(loop_robots)]
    best = float("inf")
    for _ in range(repeat):
        for m in machines:
            m.reset()
        t0 = time.perf_counter()
        for t in range(ticks):
            for b, m in enumerate(machines):
                m.step(per_robot[b][t])
        best = min(best, time.perf_counter() - t0)
    loop = loop_robots * ticks / best
    return Result(batch=batch, ticks=ticks, batched=batched, loop=loop, ratio=batched / loop)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=1000, help="robots in the batch (default 1000)")
    ap.add_argument("--ticks", type=int, default=200, help="ticks of the sensor stream (default 200)")
    ap.add_argument("--loop-robots", type=int, default=100, help="robots timed in the per-robot loop (default 100)")
    ap.add_argument("--quick", action="store_true", help="tiny sizes, for the smoke test")
    args = ap.parse_args(argv)
    if args.quick:
        args.batch, args.ticks, args.loop_robots = 1000, 20, 5  # big enough a batch for the floor to hold
    r = run(args.batch, args.ticks, args.loop_robots)
    print(f"three-layer stack, batch {r.batch}, {r.ticks} ticks")
    print(f"  batched engine  : {r.batched:>14,.0f} robot-ticks/s")
    print(f"  per-robot loop  : {r.loop:>14,.0f} robot-ticks/s")
    print(f"  ratio           : {r.ratio:>14.1f} x   (floor {FLOOR} x: {'ok' if r.floor_met else 'FAIL'})")
    return 0 if r.floor_met else 1


if __name__ == "__main__":
    sys.exit(main())
