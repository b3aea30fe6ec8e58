"""Pictures and recordings of a finished run: the fitness curve, the champion's paths (needs ``[viz]``)."""

from __future__ import annotations

import io
import os
from pathlib import Path

import numpy as np

from subsume.atomic import atomic_write
from subsume.genetics.checkpoint import HistoryRow
from subsume.genetics.prepare import Prepared, stage_starts, stage_world
from subsume.sim.episodes import Episodes, Recorder, run_episodes
from subsume.stack import Stack

__all__ = ["SHOW_STREAM", "plot_fitness", "show_best"]

SHOW_STREAM = 0x5348


def plot_fitness(path: str | os.PathLike, history: list[HistoryRow], title: str = "") -> Path:
    """Best (-) and population mean (+) fitness per generation, stage boundaries marked (paper Fig. 11);
    with a validation set, the best individual's validation score (--) beside its training score."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    stages = sorted({r.stage for r in history})
    for k in stages:
        # each stage scores on its own scenarios: its curve is not joined to the previous stage's
        rows = [r for r in history if r.stage == k]
        x = [r.total_generation for r in rows]
        ax.plot(x, [r.best for r in rows], "-", color="#1f4e9c", label="best" if k == stages[0] else None)
        ax.plot(
            x,
            [r.mean for r in rows],
            "+",
            color="#c0392b",
            markersize=7,
            label="population average" if k == stages[0] else None,
        )
        val = [(xi, r.validation) for xi, r in zip(x, rows) if r.validation is not None]
        if val:
            # the validation set is scored by the same formula on worlds the GA never trains on
            ax.plot(
                [v[0] for v in val],
                [v[1] for v in val],
                "--",
                color="#27ae60",
                label="best, on the validation set" if k == stages[0] else None,
            )
        if k != stages[0]:
            ax.axvline(x[0], color="0.6", lw=0.8, ls=":")
        ax.annotate(
            f"stage {rows[0].stage_name}",
            (x[0], 0.0),
            xycoords=("data", "axes fraction"),
            xytext=(3, 5),
            textcoords="offset points",
            fontsize=8,
            color="0.35",
        )
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness")
    ax.set_title(title or "fitness of the best individual and the population average")
    ax.legend(loc="best")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return atomic_write(path, buf.getvalue())


def show_best(
    prep: Prepared,
    stack: Stack,
    seed: int,
    stage_index: int | None = None,
    png: str | os.PathLike | None = None,
    rrd: str | os.PathLike | None = None,
) -> Episodes:
    """Run the best table once from every start of a stage (noise on), then picture and record it."""
    stage_index = len(prep.config.stages) - 1 if stage_index is None else stage_index
    stage = prep.config.stages[stage_index]
    world = stage_world(prep.world, stage)
    starts = stage_starts(world, stage)
    seeds = np.random.SeedSequence([seed, SHOW_STREAM]).generate_state(len(starts)).astype(np.int64)
    eps = run_episodes(
        stack,
        world,
        prep.robot,
        starts,
        seeds,
        max_steps=stage.max_steps,
        noise=prep.config.noise,
        observers=[Recorder()],
    )
    if png:
        from subsume.sim.planning import reference_path
        from subsume.viz.plot import plot_episodes

        refs = [np.asarray(reference_path(world, s[:2], np.asarray(world.goal)[:2])) for s in starts]
        plot_episodes(
            png,
            world,
            eps,
            reference=refs,
            robot=prep.robot,
            title=f"best {prep.layer} of {prep.config.name} (seed {seed}), stage {stage.name}",
        )
    if rrd:
        from subsume.sim.planning import reference_path
        from subsume.viz.record import record_episodes

        refs = [np.asarray(reference_path(world, s[:2], np.asarray(world.goal)[:2])) for s in starts]
        record_episodes(rrd, stack, world, prep.robot, eps, reference=refs)
    return eps
