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
import errno
import fcntl
import hashlib
import io
import json
import os
import socket
import time
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from subsume.errors import UserError
from subsume.genetics.ga import GAState
from subsume.yamlio import SpecError, atomic_write, atomic_write_many, load_file

__all__ = [
    "CHECKPOINT_VERSION",
    "DETERMINISTIC_FIELDS",
    "HISTORY_FIELDS",
    "RESUME_KEYS",
    "RunDir",
    "RunLock",
    "RunState",
    "input_digests",
    "load_checkpoint",
    "read_history",
    "save_checkpoint",
    "write_history",
]

CHECKPOINT_VERSION = 1
HISTORY_FIELDS = (
    "stage",
    "stage_name",
    "generation",
    "total_generation",
    "best",
    "mean",
    "worst",
    "diversity",
    "best_reached",
    "best_path",
    "validation",
    "validation_reached",
    "champion_validation",
    "new_evaluations",
    "sim_s",
    "fitness_s",
    "wall_s",
)
# the columns that must agree between an interrupted-and-resumed run and an uninterrupted one
DETERMINISTIC_FIELDS = (
    "stage",
    "stage_name",
    "generation",
    "total_generation",
    "best",
    "mean",
    "worst",
    "diversity",
    "best_reached",
    "best_path",
    "validation",
    "validation_reached",
    "champion_validation",
)
# what a resume compares between the checkpoint and the inputs given now
RESUME_KEYS = ("seed", "stack_digest", "config_digest", "env_digest", "length", "layer", "inputs")
LOCK = ".lock"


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
    info = {
        "version": CHECKPOINT_VERSION,
        "stage": rs.stage,
        "generation": rs.ga.generation,
        "rng_state": rs.ga.rng_state,
        "best_history": rs.ga.best_history,
        "evaluations": rs.ga.evaluations,
        "history": rs.history,
        "stage_bests": rs.stage_bests,
        "done": rs.done,
        "elapsed": rs.elapsed,
        "champion": rs.champion,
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
        f"the checkpoint is damaged or not a checkpoint ({why}); it cannot be resumed: start afresh with --force",
        str(path),
    )


def load_checkpoint(path: str | os.PathLike) -> tuple[RunState, dict]:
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
            int(info["stage"]),
            ga,
            list(info["history"]),
            list(info["stage_bests"]),
            bool(info["done"]),
            float(info["elapsed"]),
            info.get("champion"),
        )
    except SpecError:
        raise
    except (ValueError, TypeError, KeyError, AttributeError) as exc:
        raise _corrupt(path, str(exc) or type(exc).__name__) from None
    return rs, info


def read_history(path: str | os.PathLike) -> list[dict[str, str]]:
    """The rows of a history.csv (strings); [] when there is none."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        return []
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(f"cannot read the history: {exc}", str(path)) from None
    return list(csv.DictReader(io.StringIO(text)))


def _file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:16]


def _world_files(path: Path) -> list[Path]:
    """A world file and the lab files it references (``wrl:``/``top:``, or the .top beside a .wrl)."""
    out = [path]
    if path.suffix.lower() == ".wrl":
        top = path.with_suffix(".top")
        return out + ([top] if top.is_file() else [])
    try:
        doc = load_file(path)
    except SpecError:
        return out
    if isinstance(doc, dict):
        for key in ("wrl", "top"):
            if isinstance(doc.get(key), str):
                ref = path.parent / doc[key]
                out.append(ref)
                if key == "wrl" and "top" not in doc and ref.with_suffix(".top").is_file():
                    out.append(ref.with_suffix(".top"))
    return out


def input_digests(
    stack: Any, config: Any, robot: Any = None, stack_path: str | os.PathLike | None = None
) -> dict[str, str]:
    """``{file: sha256 prefix}`` of every file a run reads: the config, the stack, each of its layer
    files, the world and the lab files it references, and the robot file. A resume compares them."""
    files: list[Path] = []
    for p in (getattr(config, "source", None), stack_path or getattr(stack, "source", None)):
        if p:
            files.append(Path(p))
    for p in getattr(stack, "layer_files", {}).values():
        if p:
            files.append(Path(p))
    if getattr(config, "world", None):
        files.extend(_world_files(Path(config.world)))
    if getattr(robot, "source", None):
        files.append(Path(robot.source))
    out: dict[str, str] = {}
    for p in files:
        key = str(p.resolve())
        try:
            out[key] = _file_digest(p)
        except OSError:
            out[key] = "missing"
    return dict(sorted(out.items()))


class RunLock:
    """An exclusive lock on a run directory, held for the life of a run (``with RunLock(dir):``).

    ``flock`` on ``DIR/.lock``: the kernel releases it whenever the holder ends, however it
    ends (SIGKILL included), so a lock left by a killed run is simply taken: there is no
    stale state to judge. The file names the holder (pid, host, start) for the message a
    second run gets; it is never removed, because removing it would let two runs lock two
    different files of one name.
    """

    def __init__(self, run_dir: str | os.PathLike):
        self.path = Path(run_dir) / LOCK
        self.fd: int | None = None
        self.took_over: str | None = None  # the holder of a lock left by a run that ended without releasing

    def acquire(self) -> RunLock:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise UserError(f"{self.path.parent}: cannot lock the run directory: {exc.strerror or exc}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _read_holder(fd)
            os.close(fd)
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise UserError(
                    f"{self.path.parent}: the run directory is in use by another run"
                    f"{' (' + holder + ')' if holder else ''}; wait for it to end, or use another --out"
                ) from None
            raise UserError(f"{self.path.parent}: cannot lock the run directory: {exc.strerror or exc}") from None
        self.took_over = _read_holder(fd) or None
        os.ftruncate(fd, 0)
        os.pwrite(
            fd, f"pid {os.getpid()} on {socket.gethostname()} since {time.strftime('%Y-%m-%d %H:%M:%S')}\n".encode(), 0
        )
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is not None:
            try:
                os.ftruncate(self.fd, 0)
            finally:
                os.close(self.fd)  # closing releases the flock
                self.fd = None

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


def _read_holder(fd: int) -> str:
    try:
        return os.pread(fd, 200, 0).decode("utf-8", "replace").strip()
    except OSError:
        return ""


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
                "the run has a history but no checkpoint.npz: it cannot be resumed exactly; start afresh with --force",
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
                "from different runs or moments; start afresh with --force",
                str(self.checkpoint),
            )
        for i, row in enumerate(rows):
            for k in DETERMINISTIC_FIELDS:
                want = rs.history[i].get(k)
                if ("" if want is None else str(want)) != row.get(k, ""):
                    raise SpecError(
                        f"history.csv row {i + 1} ({k}) does not match the checkpoint: the two are from "
                        "different runs; start afresh with --force",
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
