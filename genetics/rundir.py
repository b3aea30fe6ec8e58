"""The run directory: every file an evolution run reads back or leaves behind.

::

    run.yaml            what was run: inputs (paths + digests), seed, layer, geometry
    config.yaml         the evolve config as given
    base_stack.yaml     the stack to evolve (new layer geometry wired in), self-contained
    checkpoint.npz      the run state after the last finished generation (subsume.genetics.checkpoint)
    history.csv         stage, generation, best, mean, worst, diversity, ... per generation
    layers/LAYER.yaml   the champion's table, in the layers/ library form
    stack.yaml          the stack with the evolved layer (references layers/LAYER.yaml)
    result.json         champion fitness, its terms, stage bests, timing
    evaluation.json     the champion's evaluation (unless --trials 0)

Every write is atomic; :class:`~subsume.genetics.runlock.RunLock` keeps a second run out.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from subsume.atomic import atomic_write, atomic_write_many
from subsume.genetics.checkpoint import (
    DETERMINISTIC_FIELDS,
    RunState,
    load_checkpoint,
    read_history,
    save_checkpoint,
    write_history,
)
from subsume.yamlio import SpecError

__all__ = ["RESUME_KEYS", "RunDir"]

# what a resume compares between the checkpoint and the inputs given now
RESUME_KEYS = ("seed", "stack_digest", "config_digest", "env_digest", "length", "layer", "inputs")


class RunDir:
    """One run directory's files; every write is atomic."""

    CHECKPOINT = "checkpoint.npz"
    OUTPUTS = ("checkpoint.npz", "history.csv", "result.json")

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)

    def __truediv__(self, name: str) -> Path:
        return self.path / name

    @property
    def checkpoint(self) -> Path:
        return self.path / self.CHECKPOINT

    def has_checkpoint(self) -> bool:
        return self.checkpoint.exists()

    def create(self) -> None:
        self.path.mkdir(parents=True, exist_ok=True)

    def clear(self) -> None:
        """``--force``: forget a previous run's state (its inputs are written again)."""
        for name in self.OUTPUTS:
            (self.path / name).unlink(missing_ok=True)

    # inputs ----------------------------------------------------------------------------
    def write_inputs(self, info: Mapping[str, Any], config_text: str, base_stack_text: str) -> None:
        """run.yaml, config.yaml and base_stack.yaml: what this run is, for people and for --resume."""
        self.create()
        # all three or none: a resume reads them as one description of the run
        atomic_write_many(
            {
                self.path / "run.yaml": yaml.safe_dump(dict(info), sort_keys=False, width=100),
                self.path / "config.yaml": config_text,
                self.path / "base_stack.yaml": base_stack_text,
            }
        )

    def read_info(self) -> dict:
        p = self.path / "run.yaml"
        if not p.exists():
            raise SpecError("not a run directory (no run.yaml)", str(self.path), key="--resume")
        return yaml.safe_load(p.read_text(encoding="utf-8"))

    # state -----------------------------------------------------------------------------
    def save(self, rs: RunState, meta: Mapping[str, Any]) -> None:
        save_checkpoint(self.checkpoint, rs, meta)

    def save_generation(self, rs: RunState, meta: Mapping[str, Any]) -> None:
        """After a generation: the checkpoint first (the truth), then the human-readable history."""
        save_checkpoint(self.checkpoint, rs, meta)
        write_history(self.path / "history.csv", rs.history)

    def load(self) -> tuple[RunState, dict]:
        return load_checkpoint(self.checkpoint)

    def holds_run(self) -> bool:
        """Whether the directory holds any state of a run (a checkpoint, history rows or a result)."""
        return (
            self.has_checkpoint()
            or (self.path / "result.json").exists()
            or bool(read_history(self.path / "history.csv"))
        )

    def check_restart(self) -> None:
        """``--resume`` without a checkpoint: a fresh start only if no generation was ever recorded."""
        if not self.has_checkpoint() and self.holds_run():
            raise SpecError(
                "the run has a history but no checkpoint.npz: it cannot be resumed exactly; start afresh with --fresh",
                str(self.path),
                key="--resume",
            )

    def resume(self, meta: Mapping[str, Any]) -> RunState:
        """The checkpointed state, refused if the inputs differ from the run's, or if it does not
        belong with the history beside it."""
        rs, info = self.load()
        for key in RESUME_KEYS:
            if key != "inputs" and info.get(key) != meta.get(key):
                raise SpecError(
                    f"cannot resume: {key} differs from the run's ({info.get(key)!r} vs "
                    f"{meta.get(key)!r}); the inputs changed since the run started",
                    str(self.checkpoint),
                )
        # the files themselves: a .wrl, a layer file or a robot file can change what the digests above do not see
        old, new = info.get("inputs"), meta.get("inputs")
        if old != new:
            old, new = old if isinstance(old, dict) else {}, new if isinstance(new, dict) else {}
            changed = sorted(k for k in old.keys() | new.keys() if old.get(k) != new.get(k)) or ["(unrecorded)"]
            raise SpecError(
                "cannot resume: an input file changed since the run started: "
                + ", ".join(changed[:4])
                + (f" and {len(changed) - 4} more" if len(changed) > 4 else ""),
                str(self.checkpoint),
            )
        self._check_history(rs)
        return rs

    def _check_history(self, rs: RunState) -> None:
        # the checkpoint is written before history.csv, so a kill between the two leaves one row fewer
        rows = read_history(self.path / "history.csv")
        n = len(rs.history)
        if not n - 1 <= len(rows) <= n:
            raise SpecError(
                f"the checkpoint records {n} generations but history.csv has {len(rows)}: the two are "
                "from different runs or moments; start afresh with --fresh",
                str(self.checkpoint),
            )
        for i, row in enumerate(rows):
            for k in DETERMINISTIC_FIELDS:
                want = getattr(rs.history[i], k)
                if ("" if want is None else str(want)) != row.get(k, ""):
                    raise SpecError(
                        f"history.csv row {i + 1} ({k}) does not match the checkpoint: the two are from "
                        "different runs; start afresh with --fresh",
                        str(self.checkpoint),
                    )
        # the history beside the state is the state's (a resume that ends at once still leaves them agreeing)
        write_history(self.path / "history.csv", rs.history)

    # outputs ---------------------------------------------------------------------------
    def layer_path(self, layer: str) -> Path:
        return self.path / "layers" / f"{layer}.yaml"

    def write_result(self, doc: Mapping[str, Any]) -> Path:
        return atomic_write(self.path / "result.json", json.dumps(doc, indent=2))

    def write_json(self, name: str, doc: Any) -> Path:
        return atomic_write(self.path / name, json.dumps(doc, indent=2))
