"""What a finished run leaves: the evolved layer and stack, pictures, recordings, ``--write``."""

from __future__ import annotations

import io
import os
from dataclasses import fields as dc_fields
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from subsume.genetics.schedule import stage_starts, stage_world
from subsume.layer import TableLayer
from subsume.stack import Stack
from subsume.stack_spec import dump_stack, layer_refs_from, robot_ref
from subsume.yamlio import atomic_write, atomic_write_many

__all__ = [
    "effective_states_of",
    "evolved_stack",
    "plot_fitness",
    "show_best",
    "write_into_stack",
    "write_run_outputs",
    "write_targets",
]

SHOW_STREAM = 0x5348


def effective_states_of(layer: TableLayer) -> int | None:
    """Reachable, inequivalent states of the layer (subsume.minimise), or None where that is missing."""
    try:
        from subsume.minimise import effective_states
    except ImportError:  # the minimiser lands separately; a run does not depend on it
        return None
    return int(effective_states(layer))


def _restack(stack: Stack, **changes: Any) -> Stack:
    """A changed copy of a stack (works for a frozen Stack; the graph is rebuilt when there is one)."""
    if "graph" in {f.name for f in dc_fields(stack)}:
        changes.setdefault("graph", None)
    return replace(stack, **changes)


def evolved_stack(prep: Any, layer: TableLayer, notes: str) -> Stack:
    """The run's stack with the evolved layer in it, frozen for whatever is evolved next."""
    layers = dict(prep.stack.layers)
    layers[prep.layer] = replace(layer, name=prep.stack.layers[prep.layer].name)
    return _restack(
        prep.stack,
        layers=layers,
        frozen={**prep.stack.frozen, prep.layer: True},
        layer_files=dict(prep.stack.layer_files),
        robot=prep.stack.robot,
        notes=notes,
    )


def write_run_outputs(evo: Any, rs: Any, best: np.ndarray, fitness: float, terms: dict) -> tuple[TableLayer, Stack]:
    """layers/LAYER.yaml and stack.yaml of a run; the notes describe the evolved layer, not the input's."""
    prep, cfg = evo.prep, evo.prep.config
    chosen = (
        f"the validation champion (generation {rs.champion['total_generation']}, validation score "
        f"{rs.champion['score']:.4f}, reached {rs.champion['terms']['reached']:.0%} of the validation "
        f"scenarios)"
        if rs.champion
        else "the last generation's best"
    )
    notes = (
        f"Evolved by `subsume evolve` (seed {evo.seed}, config {cfg.name}): "
        f"{cfg.ga.selection} GA, population {cfg.ga.population}, "
        f"stages {', '.join(f'{s.name} x{s.generations}' for s in cfg.stages)}. "
        f"This table is {chosen}. Training fitness {fitness:.6f}; reached the goal in "
        f"{terms['reached']:.0%} of its last training scenarios."
    )
    layer = prep.encoding.decode_layer(best, prep.layer, notes)
    layer_path = evo.dir.layer_path(prep.layer)
    stack_notes = (
        f"{prep.base.name} with layer {prep.layer} evolved by `subsume evolve` "
        f"(run {evo.run_dir.name}, seed {evo.seed}): {layer.describe()}. {notes}"
    )
    stack = evolved_stack(prep, layer, stack_notes)
    refs = layer_refs_from(prep.stack, evo.run_dir, {prep.layer: f"layers/{prep.layer}.yaml"})
    stack_path = evo.run_dir / "stack.yaml"
    header = f"{prep.base.name} with layer {prep.layer} evolved (run {evo.run_dir.name})"
    atomic_write_many(
        {
            layer_path: layer.to_yaml(),  # the pair together: never a stack.yaml of another layer
            stack_path: dump_stack(stack, refs, robot_ref(stack, stack_path.parent), header),
        }
    )
    stack = _restack(stack, layer_files={**stack.layer_files, prep.layer: str(layer_path.resolve())})
    return layer, stack


# ------------------------------------------------------------------------------------------
# pictures and recordings of a finished run


def plot_fitness(path: str | os.PathLike, history: list[dict], title: str = "") -> Path:
    """Best (-) and population mean (+) fitness per generation, stage boundaries marked (paper Fig. 11);
    with a validation set, the best individual's validation score (--) beside its training score."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    stages = sorted({r["stage"] for r in history})
    for k in stages:
        # each stage scores on its own scenarios: its curve is not joined to the previous stage's
        rows = [r for r in history if r["stage"] == k]
        x = [r["total_generation"] for r in rows]
        ax.plot(x, [r["best"] for r in rows], "-", color="#1f4e9c", label="best" if k == stages[0] else None)
        ax.plot(
            x,
            [r["mean"] for r in rows],
            "+",
            color="#c0392b",
            markersize=7,
            label="population average" if k == stages[0] else None,
        )
        val = [(xi, float(r["validation"])) for xi, r in zip(x, rows) if r.get("validation") not in (None, "")]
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
            f"stage {rows[0]['stage_name']}",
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
    prep: Any,
    result: Any,
    seed: int,
    stage_index: int | None = None,
    png: str | os.PathLike | None = None,
    rrd: str | os.PathLike | None = None,
) -> Any:
    """Run the best table once from every start of a stage (noise on), then picture and record it."""
    from subsume.sim.episodes import run_episodes

    stage_index = len(prep.config.stages) - 1 if stage_index is None else stage_index
    stage = prep.config.stages[stage_index]
    world = stage_world(prep.world, stage)
    starts = stage_starts(world, stage)
    seeds = np.random.SeedSequence([seed, SHOW_STREAM]).generate_state(len(starts)).astype(np.int64)
    eps = run_episodes(
        result.stack, world, prep.robot, starts, seeds, max_steps=stage.max_steps, noise=prep.config.noise, record=True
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
        record_episodes(rrd, result.stack, world, prep.robot, eps, reference=refs)
    return eps


def write_targets(
    prep: Any,
    stack_path: str | os.PathLike,
    layers_dir: str | os.PathLike | None = None,
    out: str | os.PathLike | None = None,
) -> tuple[Path, Path]:
    """The files ``--write`` would write: (the layer file, the stack file)."""
    source = Path(stack_path)
    stack_path = Path(out) if out else source
    current = prep.base.layer_files.get(prep.layer)
    folder = Path(layers_dir) if layers_dir else (Path(current).parent if current else stack_path.parent / "layers")
    return folder / f"{prep.layer}_evolved.yaml", stack_path


def write_into_stack(
    prep: Any,
    result: Any,
    stack_path: str | os.PathLike,
    layers_dir: str | os.PathLike | None = None,
    out: str | os.PathLike | None = None,
) -> tuple[Path, Path]:
    """``--write``: the evolved layer into the layer library, the stack file pointed at it.

    The layer goes to ``LAYERS_DIR/<layer>_evolved.yaml`` (default: the folder of the layer's current
    file, else ``layers/`` next to the stack); the stack file is rewritten in place (or written to
    ``out``) with the new geometry's sensors and wires. Its leading comment block is kept, other
    comments are not.
    """
    source = Path(stack_path)
    layer_path, stack_path = write_targets(prep, source, layers_dir, out)
    stack = result.stack
    refs = layer_refs_from(prep.base, stack_path.parent, {prep.layer: os.path.relpath(layer_path, stack_path.parent)})
    refs = {n: refs.get(n) for n in stack.layers}
    header_lines = []
    if out:
        # a new file: the source's comments and notes describe the stack before evolution
        header_lines.append(
            f"{source.name} with layer {prep.layer} evolved by `subsume evolve` (run {result.run_dir.name})."
        )
        stack = _restack(stack, notes=f"{prep.base.name} with layer {prep.layer} evolved: {result.layer.notes}")
    else:
        # rewritten in place: the user's notes stay, with one line saying which layer is evolved now
        mark = f"Layer {prep.layer} is evolved:"
        kept = [ln for ln in (prep.base.notes or "").splitlines() if not ln.startswith(mark)]
        said = (
            f"{mark} {os.path.relpath(layer_path, stack_path.parent)} ({result.layer.describe()}), "
            f"run {result.run_dir.name}."
        )
        stack = _restack(stack, notes="\n".join(kept).rstrip() + ("\n" if kept else "") + said)
        for line in source.read_text(encoding="utf-8").splitlines():
            if not line.startswith("#"):
                break
            header_lines.append(line[2:] if line.startswith("# ") else line[1:])
    note = f"layer {prep.layer}: evolved, see {os.path.relpath(layer_path, stack_path.parent)}"
    if note not in header_lines:  # writing again does not pile up notes
        header_lines.append(note)
    # both or neither: a stack pointing at a layer file that was not written, or the reverse, is never left
    atomic_write_many(
        {
            layer_path: result.layer.to_yaml(),
            stack_path: dump_stack(stack, refs, robot_ref(stack, stack_path.parent), "\n".join(header_lines)),
        }
    )
    return layer_path, stack_path
