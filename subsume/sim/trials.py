"""Trials of one stack in one world, scored by the paper's metrics: what ``subsume run`` reports.

:func:`run_trials` runs one episode per start (seed ``seed + i`` for trial ``i``), then
compares each trajectory with the reference path from its start (potential fields between
Dijkstra waypoints, one per distinct start) and returns a :class:`TrialRun`: a
:class:`Trial` per episode, their :class:`Summary`, and the episodes themselves for
pictures and recordings.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from subsume.sim.episodes import Episodes, Recorder, run_episodes
from subsume.sim.metrics import path_similarity
from subsume.sim.planning import check_place, reference_path
from subsume.sim.robot import Robot
from subsume.sim.world import World
from subsume.stack import Stack
from subsume.yamlio import SpecError

__all__ = ["RECORD_ALL", "RECORD_FIRST", "Summary", "Trial", "TrialRun", "check_run", "run_trials", "trial_starts"]

# a run of at most RECORD_ALL trials keeps every tick of all of them; a bigger one is run
# again for its first RECORD_FIRST trials with every tick kept (the same results: seeded)
RECORD_ALL = 50
RECORD_FIRST = 10

Pose = tuple[float, float, float]


@dataclass(frozen=True, kw_only=True)
class Trial:
    """One episode: where it started, its seed and the paper's metrics."""

    index: int
    start: Pose
    seed: int
    reached: bool
    dist_dest: float  # final distance to the goal (m)
    n_steps: int  # ticks until the goal, or the step limit
    n_stuck: int  # translations stopped by contact
    n_back: int  # backward moves
    path: float  # similarity of the trajectory to the reference path, 0..1

    def as_dict(self) -> dict[str, Any]:
        """The trial as JSON data (``robot`` is the trial's index)."""
        return dict(
            robot=self.index,
            reached=self.reached,
            dist_dest=self.dist_dest,
            n_steps=self.n_steps,
            n_stuck=self.n_stuck,
            n_back=self.n_back,
            start=list(self.start),
            seed=self.seed,
            path=self.path,
        )


@dataclass(frozen=True, kw_only=True)
class Summary:
    """Means over the trials."""

    trials: int
    reached: int
    reached_rate: float
    mean_dist_dest: float
    mean_n_steps: float
    mean_n_stuck: float
    mean_n_back: float
    mean_path: float

    def as_dict(self) -> dict[str, Any]:
        """The summary as JSON data."""
        return dict(
            trials=self.trials,
            reached=self.reached,
            reached_rate=self.reached_rate,
            mean_dist_dest=self.mean_dist_dest,
            mean_n_steps=self.mean_n_steps,
            mean_n_stuck=self.mean_n_stuck,
            mean_n_back=self.mean_n_back,
            mean_path=self.mean_path,
        )


@dataclass(frozen=True, kw_only=True)
class TrialRun:
    """What :func:`run_trials` returns."""

    stack: Stack
    world: World
    robot: Robot
    steps: int
    noise: bool
    trials: list[Trial]
    summary: Summary
    references: list[np.ndarray]  # one reference path (m, 2) per distinct start, in order of first use
    episodes: Episodes  # every trial
    recorded: Episodes | None  # with every tick kept (a Recorder observed it): all trials, or the first RECORD_FIRST


def check_run(stack: Stack, world: World, robot: Robot) -> None:
    """Raise :class:`~subsume.yamlio.SpecError` for a world without a goal or a robot without a sensor of the stack."""
    if world.goal is None:
        raise SpecError("the world has no goal (a YAML world with goal: {at: [x, y]})", world.source)
    robot.input_columns(stack)


def trial_starts(
    stack: Stack, world: World, robot: Robot, given: Sequence[Sequence[float]] | None, trials: int | None
) -> list[Pose]:
    """The start pose of each trial: ``given`` (else the world's starts) taken in turn, ``trials`` of them
    (default one per start), after :func:`check_run`. Raises :class:`~subsume.errors.UserError` for a start
    no robot can stand on."""
    check_run(stack, world, robot)
    starts: list[Pose] = [(s[0], s[1], s[2]) for s in given] if given else list(world.starts)
    if not starts:
        raise SpecError("the world has no start poses: give --start X Y THETA", world.source)
    for i, s in enumerate(starts):
        if given:
            what = "--start" if len(starts) == 1 else f"--start number {i + 1}"
        else:
            what = f"start {i} of world {world.name}"
        check_place(world, s, what, robot.radius)
    n = trials if trials is not None else len(starts)
    return [starts[i % len(starts)] for i in range(n)]


def run_trials(
    stack: Stack,
    world: World,
    robot: Robot,
    starts: Sequence[Pose],
    *,
    seed: int,
    steps: int,
    noise: bool = True,
    record: bool = False,
    progress: Callable[[int, int], None] | None = None,
) -> TrialRun:
    """Run one episode from each start (trial ``i`` has seed ``seed + i``) and score it.

    ``record`` keeps every tick (rays, bits, motor, each layer's state) of all trials when
    there are at most :data:`RECORD_ALL`, else of the first :data:`RECORD_FIRST`, for
    :func:`subsume.viz.plot.plot_episodes` and :func:`subsume.viz.record.record_episodes`.
    ``progress(tick, steps)`` is called after every tick of the main run.
    """
    check_run(stack, world, robot)
    start_array = np.array(starts, float).reshape(-1, 3)
    seeds = seed + np.arange(len(start_array))
    keep_all = record and len(start_array) <= RECORD_ALL
    ep = run_episodes(
        stack,
        world,
        robot,
        start_array,
        seeds,
        max_steps=steps,
        noise=noise,
        observers=[Recorder()] if keep_all else (),
        progress=progress,
    )
    recorded = ep if keep_all else None
    if record and not keep_all:
        recorded = run_episodes(
            stack,
            world,
            robot,
            start_array[:RECORD_FIRST],
            seeds[:RECORD_FIRST],
            max_steps=steps,
            noise=noise,
            observers=[Recorder()],
        )
    # one reference path per start; the map is built only for a start that does not see the goal
    refs: dict[tuple[float, ...], np.ndarray] = {}
    path_sim = np.empty(ep.batch)
    for b in range(ep.batch):
        key = tuple(np.round(start_array[b, :2], 9))
        if key not in refs:
            refs[key] = reference_path(world, start_array[b, :2], robot_radius=robot.radius)
        path_sim[b] = path_similarity(ep.trajectory(b), refs[key])
    trials = [
        Trial(
            index=b,
            start=(float(start_array[b, 0]), float(start_array[b, 1]), float(start_array[b, 2])),
            seed=int(seeds[b]),
            reached=bool(ep.reached[b]),
            dist_dest=float(ep.dist_dest[b]),
            n_steps=int(ep.n_steps[b]),
            n_stuck=int(ep.n_stuck[b]),
            n_back=int(ep.n_back[b]),
            path=float(path_sim[b]),
        )
        for b in range(ep.batch)
    ]
    summary = Summary(
        trials=ep.batch,
        reached=int(ep.reached.sum()),
        reached_rate=float(ep.reached.mean()),
        mean_dist_dest=float(ep.dist_dest.mean()),
        mean_n_steps=float(ep.n_steps.mean()),
        mean_n_stuck=float(ep.n_stuck.mean()),
        mean_n_back=float(ep.n_back.mean()),
        mean_path=float(path_sim.mean()),
    )
    return TrialRun(
        stack=stack,
        world=world,
        robot=robot,
        steps=steps,
        noise=noise,
        trials=trials,
        summary=summary,
        references=list(refs.values()),
        episodes=ep,
        recorded=recorded,
    )
