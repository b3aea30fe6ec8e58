"""The run directory: every file an evolution run reads back or leaves behind.

::

    run.yaml            what was run: inputs (paths + digests), seed, layer, geometry
    config.yaml         the evolve config as given
    base_stack.yaml     the stack to evolve (new layer geometry wired in), self-contained
    checkpoint.npz      the run state after the last finished generation
    history.csv         stage, generation, best, mean, worst, diversity, ... per generation
    layers/LAYER.yaml   the champion's table, in the layers/ library form
    stack.yaml          the stack with the evolved layer (references layers/LAYER.yaml)
    result.json         champion fitness, its terms, stage bests, timing

The checkpoint is an ``.npz`` without pickles: the population packed to bits, the fitness,
and one JSON document with the RNG state, history and bookkeeping. It is written
atomically after every generation, so a run killed at any moment resumes from its last
finished generation and ends as an uninterrupted run with the same seed would.
"""

from __future__ import annotations

import csv
import io
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import yaml

from genetics.ga import GAState
from subsume.yamlio import SpecError, atomic_write

__all__ = ["CHECKPOINT_VERSION", "HISTORY_FIELDS", "DETERMINISTIC_FIELDS", "RESUME_KEYS", "RunState", "RunDir",
           "save_checkpoint", "load_checkpoint", "write_history"]

CHECKPOINT_VERSION = 1
HISTORY_FIELDS = ("stage", "stage_name", "generation", "total_generation", "best", "mean", "worst", "diversity",
                  "best_reached", "best_path", "validation", "validation_reached", "champion_validation",
                  "new_evaluations", "sim_s", "fitness_s", "wall_s")
# the columns that must agree between an interrupted-and-resumed run and an uninterrupted one
DETERMINISTIC_FIELDS = ("stage", "stage_name", "generation", "total_generation", "best", "mean", "worst",
                        "diversity", "best_reached", "best_path", "validation", "validation_reached",
                        "champion_validation")
# what a resume compares between the checkpoint and the inputs given now
RESUME_KEYS = ("seed", "stack_digest", "config_digest", "env_digest", "length", "layer")


@dataclass
class RunState:
    """Where a run is: the stage, the GA state, what has been recorded, the validation champion."""

    stage: int
    ga: GAState
    history: list[dict] = field(default_factory=list)
    stage_bests: list[dict] = field(default_factory=list)
    done: bool = False
    elapsed: float = 0.0
    # the individual with the best validation score so far: {"bits": hex, "score", "stage", "generation", ...}
    champion: dict | None = None


def save_checkpoint(path: str | os.PathLike, rs: RunState, meta: Mapping[str, Any]) -> Path:
    info = {"version": CHECKPOINT_VERSION, "stage": rs.stage, "generation": rs.ga.generation,
            "rng_state": rs.ga.rng_state, "best_history": rs.ga.best_history, "evaluations": rs.ga.evaluations,
            "history": rs.history, "stage_bests": rs.stage_bests, "done": rs.done, "elapsed": rs.elapsed,
            "champion": rs.champion, **meta}
    buf = io.BytesIO()
    np.savez_compressed(buf, population=np.packbits(rs.ga.population, axis=1), fitness=rs.ga.fitness,
                        length=np.array(rs.ga.population.shape[1]), info=np.array(json.dumps(info)))
    return atomic_write(path, buf.getvalue())


def load_checkpoint(path: str | os.PathLike) -> tuple[RunState, dict]:
    path = Path(path)
    with np.load(path, allow_pickle=False) as z:
        info = json.loads(str(z["info"]))
        length = int(z["length"])
        pop = np.unpackbits(z["population"], axis=1)[:, :length].astype(np.uint8)
        fit = z["fitness"].astype(np.float64)
    if info.get("version") != CHECKPOINT_VERSION:
        raise SpecError(f"checkpoint version {info.get('version')} is not {CHECKPOINT_VERSION}", str(path))
    ga = GAState(info["generation"], pop, fit, info["rng_state"], info["best_history"], info["evaluations"])
    rs = RunState(info["stage"], ga, info["history"], info["stage_bests"], info["done"], info["elapsed"],
                  info.get("champion"))
    return rs, info


def write_history(path: str | os.PathLike, history: list[dict]) -> Path:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=HISTORY_FIELDS, lineterminator="\n")
    w.writeheader()
    for row in history:
        w.writerow({k: row.get(k, "") for k in HISTORY_FIELDS})
    return atomic_write(path, buf.getvalue())


def bits_to_hex(bits: np.ndarray) -> str:
    return np.packbits(np.asarray(bits, dtype=np.uint8)).tobytes().hex()


def hex_to_bits(text: str, length: int) -> np.ndarray:
    return np.unpackbits(np.frombuffer(bytes.fromhex(text), dtype=np.uint8))[:length].astype(np.uint8)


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
        atomic_write(self.path / "run.yaml", yaml.safe_dump(dict(info), sort_keys=False, width=100))
        atomic_write(self.path / "config.yaml", config_text)
        atomic_write(self.path / "base_stack.yaml", base_stack_text)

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

    def resume(self, meta: Mapping[str, Any]) -> RunState:
        """The checkpointed state, refused if the inputs differ from the run's."""
        rs, info = self.load()
        for key in RESUME_KEYS:
            if info.get(key) != meta.get(key):
                raise SpecError(f"cannot resume: {key} differs from the run's ({info.get(key)!r} vs "
                                f"{meta.get(key)!r}); the inputs changed since the run started", str(self.checkpoint))
        return rs

    # outputs ---------------------------------------------------------------------------
    def layer_path(self, layer: str) -> Path:
        return self.path / "layers" / f"{layer}.yaml"

    def write_result(self, doc: Mapping[str, Any]) -> Path:
        return atomic_write(self.path / "result.json", json.dumps(doc, indent=2))

    def write_json(self, name: str, doc: Any) -> Path:
        return atomic_write(self.path / name, json.dumps(doc, indent=2))
