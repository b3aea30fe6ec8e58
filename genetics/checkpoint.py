"""A run's state and its record: the checkpoint (``checkpoint.npz``) and the history (``history.csv``).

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
import zipfile
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from subsume.atomic import atomic_write
from subsume.genetics.ga import GAState
from subsume.yamlio import SpecError

__all__ = [
    "CHECKPOINT_VERSION",
    "DETERMINISTIC_FIELDS",
    "Champion",
    "HISTORY_FIELDS",
    "HistoryRow",
    "RunState",
    "StageBest",
    "bits_to_hex",
    "hex_to_bits",
    "load_checkpoint",
    "read_history",
    "save_checkpoint",
    "write_history",
]

CHECKPOINT_VERSION = 1


@dataclass(frozen=True)
class HistoryRow:
    """One generation of a run, as history.csv and the checkpoint record it.

    The validation columns are None for a run without a validation set (empty in the CSV, absent
    from the checkpoint's JSON).
    """

    stage: int
    stage_name: str
    generation: int
    total_generation: int
    best: float
    mean: float
    worst: float
    diversity: float
    best_reached: float
    best_path: float
    validation: float | None = None
    validation_reached: float | None = None
    champion_validation: float | None = None
    new_evaluations: int = 0
    sim_s: float = 0.0
    fitness_s: float = 0.0
    wall_s: float = 0.0

    def to_json(self) -> dict[str, Any]:
        """The row as the checkpoint stores it."""
        return {k: v for k, v in asdict(self).items() if v is not None}

    @classmethod
    def from_json(cls, doc: Mapping[str, Any]) -> HistoryRow:
        """A row of a checkpoint (TypeError when the keys are not a row's)."""
        return cls(**doc)


HISTORY_FIELDS = tuple(f.name for f in fields(HistoryRow))
# the columns that must agree between an interrupted-and-resumed run and an uninterrupted one
DETERMINISTIC_FIELDS = HISTORY_FIELDS[: HISTORY_FIELDS.index("champion_validation") + 1]


@dataclass(frozen=True)
class Champion:
    """The individual with the best validation score so far (ties: the earlier)."""

    bits: str  # the chromosome, as bits_to_hex wrote it
    score: float  # its validation fitness
    terms: dict[str, float]  # its mean fitness terms on the validation set
    stage: int
    generation: int
    total_generation: int

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, doc: Mapping[str, Any]) -> Champion:
        return cls(**doc)


@dataclass(frozen=True)
class StageBest:
    """How a curriculum stage ended: its best, after how many generations, and that best's terms."""

    stage: str
    generations: int
    best: float
    stopped_early: bool
    terms: dict[str, float]

    def to_json(self) -> dict[str, Any]:
        """The record as the checkpoint and result.json store it (the terms beside the other keys)."""
        return {
            "stage": self.stage,
            "generations": self.generations,
            "best": self.best,
            "stopped_early": self.stopped_early,
            **self.terms,
        }

    @classmethod
    def from_json(cls, doc: Mapping[str, Any]) -> StageBest:
        known = ("stage", "generations", "best", "stopped_early")
        return cls(
            stage=str(doc["stage"]),
            generations=int(doc["generations"]),
            best=float(doc["best"]),
            stopped_early=bool(doc["stopped_early"]),
            terms={k: float(v) for k, v in doc.items() if k not in known},
        )


@dataclass
class RunState:
    """Where a run is: the stage, the GA state, what has been recorded, the validation champion."""

    stage: int
    ga: GAState
    history: list[HistoryRow] = field(default_factory=list)
    stage_bests: list[StageBest] = field(default_factory=list)
    done: bool = False
    elapsed: float = 0.0
    champion: Champion | None = None  # with a validation set


def save_checkpoint(path: str | os.PathLike, rs: RunState, meta: Mapping[str, Any]) -> Path:
    """The run state, atomically; ``meta`` (seed, digests, ...) is stored beside it for a resume to compare."""
    info = {
        "version": CHECKPOINT_VERSION,
        "stage": rs.stage,
        "generation": rs.ga.generation,
        "rng_state": rs.ga.rng_state,
        "best_history": rs.ga.best_history,
        "evaluations": rs.ga.evaluations,
        "history": [row.to_json() for row in rs.history],
        "stage_bests": [s.to_json() for s in rs.stage_bests],
        "done": rs.done,
        "elapsed": rs.elapsed,
        "champion": rs.champion.to_json() if rs.champion is not None else None,
        **meta,
    }
    buf = io.BytesIO()
    np.savez_compressed(
        buf,
        population=np.packbits(rs.ga.population, axis=1),
        fitness=rs.ga.fitness,
        length=np.array(rs.ga.population.shape[1]),
        info=np.array(json.dumps(info)),
    )
    return atomic_write(path, buf.getvalue())


CHECKPOINT_ARRAYS = {"population": np.uint8, "fitness": np.floating, "length": np.integer, "info": np.str_}


def _corrupt(path: Path, why: str) -> SpecError:
    return SpecError(
        f"the checkpoint is damaged or not a checkpoint ({why}); it cannot be resumed: start afresh with --fresh",
        str(path),
    )


def load_checkpoint(path: str | os.PathLike) -> tuple[RunState, dict[str, Any]]:
    """The state in a checkpoint, verified (format, arrays, shapes, JSON fields) before any of it is used.

    Never unpickles: ``allow_pickle=False`` and every array must be of its plain dtype.
    A truncated, zeroed or foreign file is a :class:`SpecError` naming it.
    """
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            if not isinstance(z, np.lib.npyio.NpzFile):
                raise _corrupt(path, "not an .npz archive")
            missing = [k for k in CHECKPOINT_ARRAYS if k not in z.files]
            if missing:
                raise _corrupt(path, "no " + ", ".join(missing))
            arrays = {k: z[k] for k in CHECKPOINT_ARRAYS}
    except SpecError:
        raise
    except (ValueError, OSError, EOFError, KeyError, zipfile.BadZipFile) as exc:
        # a zeroed file makes numpy suggest allow_pickle=True: never follow that for a user's file
        raise _corrupt(path, type(exc).__name__) from None
    for k, kind in CHECKPOINT_ARRAYS.items():
        if not np.issubdtype(arrays[k].dtype, kind):
            raise _corrupt(path, f"{k} has dtype {arrays[k].dtype}")
    try:
        info = json.loads(str(arrays["info"]))
        length = int(arrays["length"])
        packed, fit = arrays["population"], arrays["fitness"].astype(np.float64)
        if packed.ndim != 2 or fit.shape != (packed.shape[0],) or not 0 < length <= packed.shape[1] * 8:
            raise ValueError("array shapes do not agree")
        pop = np.unpackbits(packed, axis=1)[:, :length].astype(np.uint8)
        if info.get("version") != CHECKPOINT_VERSION:
            raise SpecError(f"checkpoint version {info.get('version')} is not {CHECKPOINT_VERSION}", str(path))
        ga = GAState(int(info["generation"]), pop, fit, info["rng_state"], info["best_history"], info["evaluations"])
        rs = RunState(
            stage=int(info["stage"]),
            ga=ga,
            history=[HistoryRow.from_json(row) for row in info["history"]],
            stage_bests=[StageBest.from_json(s) for s in info["stage_bests"]],
            done=bool(info["done"]),
            elapsed=float(info["elapsed"]),
            champion=Champion.from_json(info["champion"]) if info.get("champion") else None,
        )
    except SpecError:
        raise
    except (ValueError, TypeError, KeyError, AttributeError) as exc:
        raise _corrupt(path, str(exc) or type(exc).__name__) from None
    return rs, info


def read_history(path: str | os.PathLike) -> list[dict[str, str]]:
    """The rows of a history.csv as written (strings); [] when there is none."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        return []
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(f"cannot read the history: {exc}", str(path)) from None
    return list(csv.DictReader(io.StringIO(text)))


def write_history(path: str | os.PathLike, history: list[HistoryRow]) -> Path:
    """history.csv: one line per row, an empty cell for a missing validation score."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=HISTORY_FIELDS, lineterminator="\n")
    w.writeheader()
    for row in history:
        w.writerow({k: "" if v is None else v for k, v in asdict(row).items()})
    return atomic_write(path, buf.getvalue())


def bits_to_hex(bits: np.ndarray) -> str:
    """A chromosome as hex text (its bits packed)."""
    return np.packbits(np.asarray(bits, dtype=np.uint8)).tobytes().hex()


def hex_to_bits(text: str, length: int) -> np.ndarray:
    """The chromosome of ``length`` bits that :func:`bits_to_hex` wrote."""
    return np.unpackbits(np.frombuffer(bytes.fromhex(text), dtype=np.uint8))[:length].astype(np.uint8)
