"""What a finished run leaves: the evolved layer and stack in the run directory, and ``--write``'s copies."""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from dataclasses import fields as dc_fields
from pathlib import Path
from typing import Any

import numpy as np

from subsume.atomic import atomic_write_many
from subsume.errors import UserError
from subsume.genetics.checkpoint import Champion
from subsume.genetics.prepare import Prepared
from subsume.genetics.rundir import RunDir
from subsume.layer import TableLayer
from subsume.stack import Stack
from subsume.stack_spec import dump_stack, layer_refs_from, robot_ref

__all__ = [
    "EVOLVE_MARK",
    "WriteTargets",
    "check_write_targets",
    "effective_states_of",
    "evolved_stack",
    "write_into_stack",
    "write_run_outputs",
    "write_targets",
    "written_by_evolve",
]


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


def evolved_stack(prep: Prepared, layer: TableLayer, notes: str) -> Stack:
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


def write_run_outputs(
    prep: Prepared,
    run: RunDir,
    seed: int,
    champion: Champion | None,
    best: np.ndarray,
    fitness: float,
    terms: dict[str, float],
) -> tuple[TableLayer, Stack]:
    """layers/LAYER.yaml and stack.yaml of a run; the notes describe the evolved layer, not the input's."""
    cfg = prep.config
    chosen = (
        f"the validation champion (generation {champion.total_generation}, validation score "
        f"{champion.score:.4f}, reached {champion.terms['reached']:.0%} of the validation "
        f"scenarios)"
        if champion
        else "the last generation's best"
    )
    notes = (
        f"Evolved by `subsume evolve` (seed {seed}, config {cfg.name}): "
        f"{cfg.ga.selection} GA, population {cfg.ga.population}, "
        f"stages {', '.join(f'{s.name} x{s.generations}' for s in cfg.stages)}. "
        f"This table is {chosen}. Training fitness {fitness:.6f}; reached the goal in "
        f"{terms['reached']:.0%} of its last training scenarios."
    )
    layer = prep.encoding.decode_layer(best, prep.layer, notes)
    layer_path = run.layer_path(prep.layer)
    stack_notes = (
        f"{prep.base.name} with layer {prep.layer} evolved by `subsume evolve` "
        f"(run {run.path.name}, seed {seed}): {layer.describe()}. {notes}"
    )
    stack = evolved_stack(prep, layer, stack_notes)
    refs = layer_refs_from(prep.stack, run.path, {prep.layer: f"layers/{prep.layer}.yaml"})
    stack_path = run.path / "stack.yaml"
    header = f"{prep.base.name} with layer {prep.layer} evolved (run {run.path.name})"
    atomic_write_many(
        {
            layer_path: layer.to_yaml(),  # the pair together: never a stack.yaml of another layer
            stack_path: dump_stack(stack, refs, robot_ref(stack, stack_path.parent), header),
        }
    )
    stack = _restack(stack, layer_files={**stack.layer_files, prep.layer: str(layer_path.resolve())})
    return layer, stack


# what every file that `subsume evolve` writes says of itself (a stack's header, a layer's notes)
EVOLVE_MARK = "by `subsume evolve`"


@dataclass(frozen=True)
class WriteTargets:
    """The files ``--write`` writes: the evolved layer and the stack pointed at it."""

    layer: Path
    stack: Path


def write_targets(
    prep: Prepared,
    stack_path: str | os.PathLike,
    layers_dir: str | os.PathLike | None = None,
    out: str | os.PathLike | None = None,
) -> WriteTargets:
    """Where ``--write`` writes: the stack to ``out``, else ``<stack>_evolved.yaml`` beside the input
    stack; the layer to ``LAYERS_DIR/<layer>_evolved.yaml`` (default: the folder of the layer's
    current file, else ``layers/`` beside the stack)."""
    source = Path(stack_path)
    target = Path(out) if out else source.with_name(f"{source.stem}_evolved{source.suffix or '.yaml'}")
    current = prep.base.layer_files.get(prep.layer)
    folder = Path(layers_dir) if layers_dir else (Path(current).parent if current else target.parent / "layers")
    return WriteTargets(layer=folder / f"{prep.layer}_evolved.yaml", stack=target)


def written_by_evolve(path: Path) -> bool:
    """Whether an existing file says that ``subsume evolve`` wrote it (a hand-made one never does)."""
    try:
        return EVOLVE_MARK in path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False


def check_write_targets(targets: WriteTargets, source: str | os.PathLike, force: bool) -> None:
    """Refuse, before any generation runs, a ``--write`` that would replace what it must not.

    Never the stack being evolved, never a file that ``subsume evolve`` did not write; a file it
    did write (another stack may use it) only with ``force``.
    """
    if targets.stack.resolve() == Path(source).resolve():
        raise UserError(
            f"--write {targets.stack}: that is the stack being evolved; the evolved stack goes beside it "
            f"(the default, {Path(source).stem}_evolved.yaml) or to another file you name"
        )
    for path in (targets.layer, targets.stack):
        if path.is_dir():
            raise UserError(f"--write: {path} is a directory")
        if not path.exists():
            continue
        if not written_by_evolve(path):
            raise UserError(
                f"--write would replace {path}, which subsume evolve did not write: a hand-made file is "
                "never replaced; name another file (--write STACK_OUT, --layers-dir DIR)"
            )
        if not force:
            raise UserError(
                f"--write would replace {path}, which exists (another stack may use it): pass --force "
                "to replace it, or --write STACK_OUT / --layers-dir DIR to write elsewhere"
            )


def write_into_stack(prep: Prepared, layer: TableLayer, stack: Stack, run_name: str, targets: WriteTargets) -> None:
    """``--write``: the evolved layer into the layer library, a new stack file pointed at it.

    The stack gets the new geometry's sensors and wires; its header and notes say it was evolved
    from the input stack (whose comments describe the stack before evolution, and are not copied).
    """
    layer_path, stack_path = targets.layer, targets.stack
    rel = os.path.relpath(layer_path, stack_path.parent)
    refs = layer_refs_from(prep.base, stack_path.parent, {prep.layer: rel})
    refs = {n: refs.get(n) for n in stack.layers}
    source = Path(prep.base.source or stack_path).name
    header = [
        f"{source} with layer {prep.layer} evolved {EVOLVE_MARK} (run {run_name}).",
        f"layer {prep.layer}: evolved, see {rel}",
    ]
    stack = _restack(stack, notes=f"{prep.base.name} with layer {prep.layer} evolved: {layer.notes}")
    # both or neither: a stack pointing at a layer file that was not written, or the reverse, is never left
    atomic_write_many(
        {
            layer_path: layer.to_yaml(),
            stack_path: dump_stack(stack, refs, robot_ref(stack, stack_path.parent), "\n".join(header)),
        }
    )
