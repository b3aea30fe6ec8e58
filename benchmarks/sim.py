"""Simulator speed: robot-steps per second, batched and compiled, against a plain reference.

The reference is what a straightforward simulator does: per robot, per tick, one pymunk
segment query per laser ray (682), the region means in numpy, the stack stepped by the
plain ``Machine``, the move swept by a pymunk query. Both run the paper's world, the
paper robot with all 682 rays cast, noise on, the hand-designed avoider, in this run.

The segments sweep runs the same at B = 300 in the paper world (8 segments) and
in clutter worlds of about 100, 500, 2,000 and 10,000 segments (random rotated boxes, built
here from data at a fixed density, so a bigger world is a bigger floor plan, not a denser
one), each against the pymunk reference in the same world, with each tick's robots shared
by all numba threads (``run_episodes(parallel=True)``): the issue's floors are for 2 cores
(``--one-thread``: on one). Each size is timed once a round, the sizes in turn, over five
rounds, and its best round is given (see ``sweep``). Each line also gives robot-steps per
CPU-second. Last, ``RobotEnv`` (B = 1, stepped from Python: one replay a round, the best).
``--parallel`` adds rows of the paper-world batches run the same way.

    python benchmarks/sim.py [--quick] [--parallel] [--one-thread]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from subsume import Machine, load_stack  # noqa: E402 - imported after the line that makes it possible
from subsume.layer import unpack_fields  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.episodes import Recorder, ScanAll, run_episodes  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.laser import pymunk_space, reference_scan  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.robot import load_robot  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.robot_env import RobotEnv  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.world_spec import load_world  # noqa: E402 - imported after the line that makes it possible

FLOOR_RATE = 100_000  # robot-steps/s at B = 100
FLOOR_RATIO = 100.0  # x the reference
SWEEP = (8, 100, 500, 2000, 10_000)
SWEEP_FLOORS = {8: 400_000, 2000: 100_000, 10_000: 40_000}  # robot-steps/s at B = 300 on 2 cores
ENV_FLOOR = 50_000  # RobotEnv steps/s at B = 1


def clutter_world(n_segments: int, seed: int = 0, side: float = 0.25, per_box: float = 0.64):
    """About n_segments segments: boxes of ``side`` m at one per ``per_box`` m^2, none overlapping, walls."""
    from dataclasses import replace

    from subsume.sim.world import Obstacle, World, arena_walls

    nb = max((n_segments - 4) // 4, 1)
    size = math.sqrt(nb * per_box)
    rng = np.random.default_rng(seed)
    centres: list[np.ndarray] = []
    arr = np.zeros((0, 2))
    while len(centres) < nb:
        p = rng.uniform(side, size - side, 2)
        if len(centres) == 0 or ((arr - p) ** 2).sum(axis=1).min() >= (1.8 * side) ** 2:
            centres.append(p)
            arr = np.vstack([arr, p])
    obstacles = []
    for k, (cx, cy) in enumerate(centres):
        a = rng.uniform(0, math.pi / 2)
        c, s = math.cos(a) * side / 2, math.sin(a) * side / 2
        pts = np.array(
            [[cx + c - s, cy + s + c], [cx - c - s, cy - s + c], [cx - c + s, cy - s - c], [cx + c + s, cy + s - c]]
        )
        obstacles.append(Obstacle(f"box{k}", "obstacle", pts))
    world = World(
        f"clutter{n_segments}",
        (size, size),
        tuple(obstacles) + tuple(arena_walls(size, size)),
        goal=(size / 2, size / 2),
    )
    starts = []
    while len(starts) < 64:
        p = (rng.uniform(0.1, size - 0.1), rng.uniform(0.1, size - 0.1), rng.uniform(-math.pi, math.pi))
        if world.inside_obstacle(p) is None and world.clearance(p) > 0.06:
            starts.append(p)
    return replace(world, starts=tuple(starts))


def env_replay(stack, world, robot, steps: int):
    """A function that times one ``RobotEnv`` replay of the avoider's commands: steps/s
    (sense() then act() from Python, B = 1).

    The commands come from a recorded ``run_episodes`` of the same start and seed, so the
    replay drives the same path (checked) with the avoider's real share of wall contacts.
    """
    start, seed = world.starts[0], 1
    ep = run_episodes(stack, world, robot, [start], [seed], max_steps=steps, observers=[Recorder()])
    n = int(ep.n_steps[0])
    cmds = list(
        zip(ep.ticks["dir"][0, :n].tolist(), ep.ticks["mag"][0, :n].tolist(), ep.ticks["valid"][0, :n].tolist())
    )
    path = ep.poses[0, : n + 1]
    RobotEnv(world, robot, start, seed=seed).sense()  # load the kernels

    def replay() -> float:
        env = RobotEnv(world, robot, start, seed=seed)
        t0 = time.perf_counter()
        for d, m, v in cmds:
            env.sense()
            env.act(d, m, v)
        rate = n / (time.perf_counter() - t0)
        assert np.array_equal(np.array(env.trajectory), path), "the replay left the recorded path"
        return rate

    return replay


@dataclass(frozen=True, kw_only=True)
class SweepRow:
    """One world of the segments sweep: the best batched rate against the reference, and its floor."""

    segments: int
    rate: float  # robot-steps/s, batched
    reference: float  # robot-steps/s of the per-ray pymunk simulator in the same world
    cpu_rate: float  # robot-steps per CPU-second of this process (all threads)
    floor: int | None  # robot-steps/s it must reach, when checked

    @property
    def ratio(self) -> float:
        return self.rate / self.reference

    @property
    def floor_met(self) -> bool:
        return self.floor is None or self.rate >= self.floor


def sweep(
    stack,
    robot,
    paper_world,
    batch: int,
    steps: int,
    rounds: int,
    ref_robots: int,
    ref_steps: int,
    sizes: tuple[int, ...],
    check: bool,
    parallel: bool,
    each_round=None,
) -> list[SweepRow]:
    """Each size's best of ``rounds``, the sizes timed in turn in every round.

    This machine is shared: its speed changes by up to 2x from one minute to the next, and
    one of its two cores is often slower than the other. Taking the sizes in turn spreads
    each size's timings over the whole sweep, so a slow spell does not sink one size, and
    the best of them is the rate of the code on these cores (interference only ever slows
    a run down). ``each_round()``, if given, runs at the end of every round."""
    runs = []
    for n in sizes:
        world = paper_world if n == 8 else clutter_world(n)
        base = np.array(world.starts)
        starts = base[np.arange(batch) % len(base)]
        ref = reference_rate(stack, world, robot, base[np.arange(ref_robots) % len(base)], ref_steps)
        run_episodes(
            stack, world, robot, starts, np.arange(len(starts)), max_steps=2, observers=[ScanAll()], parallel=parallel
        )  # compile, and build the world's caches
        runs.append((n, world, starts, ref))
    best = {n: (0.0, 0.0) for n in sizes}
    for _ in range(rounds):
        for n, world, starts, _ref in runs:
            rate, _, cpu = fast_rate(stack, world, robot, starts, steps, 1, parallel=parallel, warm=False)
            best[n] = (max(best[n][0], rate), max(best[n][1], cpu))
        if each_round is not None:
            each_round()
    return [
        SweepRow(
            segments=len(world.segments),
            rate=best[n][0],
            reference=ref,
            cpu_rate=best[n][1],
            floor=SWEEP_FLOORS.get(n) if check else None,
        )
        for n, world, _starts, ref in runs
    ]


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
            bits = {name: int(rays[s : s + c].mean() < thr) for name, s, c, thr in regions}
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
                    hits = [
                        q.alpha
                        for q in (sh.segment_query((x, y), (ex, ey), robot.radius) for sh in shapes)
                        if q is not None
                    ]
                    a = max(min(hits) - 1e-9 / abs(s), 0.0) if hits else 1.0
                    x, y = x + a * (ex - x), y + a * (ey - y)
            n += 1
    return n / (time.perf_counter() - t0)


def fast_rate(
    stack, world, robot, starts: np.ndarray, steps: int, repeats: int, parallel: bool = False, warm: bool = True
) -> tuple[float, int, float]:
    """(best robot-steps/s, robot-steps of a run, best robot-steps per CPU-second) of ``repeats`` runs."""
    seeds = np.arange(len(starts))
    if warm:  # compile, and build the world's caches
        run_episodes(stack, world, robot, starts[:2], seeds[:2], max_steps=2, observers=[ScanAll()], parallel=parallel)
    best, total, cpu = 0.0, 0, 0.0
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        ep = run_episodes(stack, world, robot, starts, seeds, max_steps=steps, observers=[ScanAll()], parallel=parallel)
        dt, dc = time.perf_counter() - t0, time.process_time() - c0
        best = max(best, ep.n_steps.sum() / dt)
        cpu = max(cpu, ep.n_steps.sum() / max(dc, 1e-9))
        total = int(ep.n_steps.sum())
    return best, total, cpu


@dataclass(frozen=True, kw_only=True)
class BatchRow:
    """One batch size in the paper world."""

    batch: int
    parallel: bool
    rate: float  # best robot-steps/s
    steps: int  # robot-steps of a run
    floor_met: bool | None  # the B = 100 floors (rate and ratio), when checked


@dataclass(frozen=True, kw_only=True)
class Result:
    """Everything :func:`run` measured."""

    segments: int  # of the paper world
    reference: float  # robot-steps/s of the per-ray pymunk simulator in the paper world
    batches: tuple[BatchRow, ...]
    sweep: tuple[SweepRow, ...]
    env_rate: float  # RobotEnv steps/s at B = 1, best round
    env_rounds: int
    env_steps: int
    env_floor_met: bool | None

    @property
    def ok(self) -> bool:
        return (
            all(b.floor_met is not False for b in self.batches)
            and all(r.floor_met for r in self.sweep)
            and self.env_floor_met is not False
        )


def run(quick: bool = False, parallel: bool = False, one_thread: bool = False) -> Result:
    """The whole benchmark (``quick``: tiny sizes, no floors checked)."""
    world = load_world(ROOT / "examples/paper/world.yaml")
    robot = load_robot("paper")
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    base = np.array(world.starts)
    steps, repeats, ref_robots, ref_steps = (20, 1, 2, 3) if quick else (300, 3, 10, 20)
    ref = reference_rate(stack, world, robot, base[np.arange(ref_robots) % len(base)], ref_steps)
    batches = []
    for b in (10,) if quick else (100, 2000):
        starts = base[np.arange(b) % len(base)]
        for par in [False, True] if parallel else [False]:
            rate, n, _ = fast_rate(stack, world, robot, starts, steps, repeats, par)
            check = b == 100 and not par and not quick
            good = rate >= FLOOR_RATE and rate / ref >= FLOOR_RATIO if check else None
            batches.append(BatchRow(batch=b, parallel=par, rate=rate, steps=n, floor_met=good))
    # RobotEnv runs on one thread, so on whichever core it lands: one replay a round, in turn
    # with the sweep's sizes, like them
    env_steps = 300 if quick else 20_000
    replay, env = env_replay(stack, world, robot, env_steps), []

    def each_round() -> None:
        env.append(replay())

    if quick:
        rows = sweep(stack, robot, world, 30, 10, 2, 1, 2, (8, 100, 500), False, not one_thread, each_round)
    else:
        rows = sweep(stack, robot, world, 300, 100, 5, 4, 10, SWEEP, True, not one_thread, each_round)
    return Result(
        segments=len(world.segments),
        reference=ref,
        batches=tuple(batches),
        sweep=tuple(rows),
        env_rate=max(env),
        env_rounds=len(env),
        env_steps=env_steps,
        env_floor_met=None if quick else max(env) >= ENV_FLOOR,
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="tiny sizes (a smoke test, no floors checked)")
    ap.add_argument(
        "--parallel",
        action="store_true",
        help="also time the paper-world batches with the robots split over all threads",
    )
    ap.add_argument(
        "--one-thread",
        action="store_true",
        help="run the segments sweep on one thread (by default "
        "its robots are split over every numba thread: the floors are for 2 cores)",
    )
    args = ap.parse_args(argv)
    r = run(args.quick, args.parallel, args.one_thread)
    print(f"paper world: {r.segments} segments; robot paper: 682 rays cast, noise on; the paper avoider")
    print(f"reference (per robot, per ray pymunk segment queries): {r.reference:12,.0f} robot-steps/s")
    for b in r.batches:
        line = (
            f"batched B = {b.batch:4d}{' parallel' if b.parallel else ''}: {b.rate:12,.0f} robot-steps/s  "
            f"({b.steps:,} steps)  ratio {b.rate / r.reference:7.1f}x"
        )
        if b.floor_met is not None:
            line += f"   floors >= {FLOOR_RATE:,}/s and >= {FLOOR_RATIO:.0f}x: {'PASS' if b.floor_met else 'FAIL'}"
        print(line)
    print("segments sweep (each size's best round; the CPU-second rate counts every thread)")
    for w in r.sweep:
        line = (
            f"segments {w.segments:6d}: batched {w.rate:12,.0f} robot-steps/s  reference {w.reference:10,.0f}  "
            f"ratio {w.ratio:8.1f}x  ({w.cpu_rate:,.0f} per CPU-second)"
        )
        if w.floor is not None:
            line += f"   floor >= {w.floor:,}/s: {'PASS' if w.floor_met else 'FAIL'}"
        print(line)
    line = (
        f"RobotEnv B = 1: {r.env_rate:12,.0f} steps/s  (up to {r.env_steps:,} steps of sense + act, the avoider's "
        f"commands, best of {r.env_rounds} rounds)"
    )
    if r.env_floor_met is not None:
        line += f"   floor >= {ENV_FLOOR:,}/s: {'PASS' if r.env_floor_met else 'FAIL'}"
    print(line)
    return 0 if r.ok else 1


if __name__ == "__main__":
    sys.exit(main())
