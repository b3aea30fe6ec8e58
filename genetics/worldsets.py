"""Evolution over many worlds: a training set resampled as the run goes, a validation set apart.

An evolve config may name, instead of (or beside) one ``world``::

    train:                       # the worlds the GA scores on
      generate: {family: all, count: 10, seed: 7, params: {}}   # subsume.sim.families spec
      resample: 1                # a new sample every K generations (0: never)
      starts: 2                  # start poses used per world (0: all the world has)
    validation:                  # chooses the champion that is reported and written
      worlds: ../worlds/val/     # a folder, a glob, or a list of files (or generate: {...})
      starts: 0
      noise_draws: 1
      max_steps: 400             # default: the last stage's

A folder or glob as training set is sampled (``sample: N`` worlds per resampling, 0 =
all). A generated training set draws new worlds for every resampling: the family spec's
seed, the run seed and the resampling's number are hashed into the set's seed, so two
GA seeds train on different worlds and a resumed run sees the same ones. A test set is
never named here: ``evolve`` does not read one, and a validation set may not share a
world file or a generator seed with the training set.
"""

from __future__ import annotations

import glob
import hashlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from subsume.genetics.fitness import ScenarioSet
from subsume.genetics.parallel import EvalContext, InProcess, Timing
from subsume.yamlio import SpecError, Where, YMap

__all__ = [
    "MultiContext",
    "TrainingPlan",
    "Validator",
    "WorldSetSpec",
    "parse_world_set",
    "resolve_worlds",
    "world_files",
]

SET_KEYS = {"worlds", "generate", "sample", "resample", "starts", "noise_draws", "max_steps"}
TRAIN_STREAM, VALID_STREAM = 0x5457, 0x5641


@dataclass(frozen=True)
class WorldSetSpec:
    role: str  # "train" or "validation"
    files: tuple[str, ...] = ()  # world files (resolved), or
    generate: tuple = ()  # a families.from_spec spec as sorted items
    sample: int = 0
    resample: int = 0
    starts: int = 0
    noise_draws: int | None = None
    max_steps: int | None = None

    @property
    def spec(self) -> dict:
        return _thaw(self.generate)


def _freeze(v: Any) -> Any:
    if isinstance(v, dict):
        return tuple(sorted((str(k), _freeze(x)) for k, x in v.items()))
    if isinstance(v, list):
        return ("__list__",) + tuple(_freeze(x) for x in v)
    return v


def _thaw(v: Any) -> Any:
    if isinstance(v, tuple) and v and v[0] == "__list__":
        return [_thaw(x) for x in v[1:]]
    if isinstance(v, tuple):
        return {k: _thaw(x) for k, x in v}
    return v


def world_files(text: str | list, base: Path) -> list[str]:
    """World files named by a folder, a glob or a list, relative to ``base``; sorted, resolved."""
    items = text if isinstance(text, list) else [text]
    out: list[str] = []
    for item in items:
        p = Path(os.path.expanduser(str(item)))
        p = p if p.is_absolute() else base / p
        if p.is_dir():
            found = sorted(str(q) for q in p.iterdir() if q.suffix in (".yaml", ".yml", ".wrl"))
        else:
            found = sorted(glob.glob(str(p)))
        out.extend(str(Path(f).resolve()) for f in found)
    return out


def parse_world_set(spec: Any, where: Where, base: Path, role: str, errors: list) -> WorldSetSpec | None:
    from subsume.spec import check_keys, number

    if not isinstance(spec, YMap):
        errors.append(
            where.error(f"{role} must be a mapping with worlds: (folder, glob, list) or generate: {{...}}", role)
        )
        return None
    check_keys(spec, SET_KEYS, errors, role)
    files: list[str] = []
    gen: Any = ()
    if ("worlds" in spec) == ("generate" in spec):
        errors.append(where.error(f"{role} needs exactly one of worlds: or generate:", role))
        return None
    if "worlds" in spec:
        v = spec["worlds"]
        if not (isinstance(v, str) or (isinstance(v, list) and v and all(isinstance(x, str) for x in v))):
            errors.append(spec.at("worlds").error("worlds is a folder, a glob or a list of world files", "worlds"))
            return None
        files = world_files(v, base)
        if not files:
            errors.append(spec.at("worlds").error(f"no world files found for {v!r}", "worlds"))
            return None
    else:
        g = spec["generate"]
        if not isinstance(g, dict) or "family" not in g:
            errors.append(
                spec.at("generate").error("generate is a spec {family:, count:, seed:, params: {}}", "generate")
            )
            return None
        gen = _freeze(_plain(g))
    return WorldSetSpec(
        role,
        tuple(files),
        gen,
        number(spec, "sample", errors, 0, integer=True, lo=0, hi=100000),
        number(spec, "resample", errors, 0, integer=True, lo=0, hi=100000),
        number(spec, "starts", errors, 0, integer=True, lo=0, hi=10000),
        number(spec, "noise_draws", errors, None, integer=True, lo=1, hi=10000, allow_none=True),
        number(spec, "max_steps", errors, None, integer=True, lo=1, hi=1_000_000, allow_none=True),
    )


def _plain(v: Any) -> Any:
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


def resolve_worlds(files: list[str] | tuple[str, ...]) -> list[Any]:
    from subsume.sim.world_spec import load_world

    return [load_world(f) for f in files]


def _seed_of(*parts: int) -> int:
    return int(np.random.SeedSequence([int(p) for p in parts]).generate_state(1)[0] % (2**31 - 1))


# ------------------------------------------------------------------------------------------
# scoring on many worlds


@dataclass
class _Size:
    size: int


@dataclass
class MultiContext:
    """One scoring context over several worlds: ``parts`` are single-world contexts; the
    fitness of a table is the mean over every scenario of every part (each episode counts once)."""

    stack: Any
    layer: str
    parts: list[EvalContext]
    weights: Any
    token: str = ""
    names: list[str] = field(default_factory=list)

    @property
    def scenarios(self) -> _Size:
        return _Size(sum(p.scenarios.size for p in self.parts))


def world_scenarios(
    world: Any, starts: int, noise_draws: int, seed_key: list[int], max_steps: int, noise: bool, references: bool
) -> ScenarioSet:
    """A world's start poses (at most ``starts``, 0 = all) × noise draws; reference paths only if scored."""
    from subsume.genetics.fitness import make_scenarios

    if world.goal is None:
        raise SpecError("a world of the training or validation set has no goal", world.source)
    poses = np.asarray(world.starts, dtype=np.float64).reshape(-1, 3)
    if len(poses) == 0:
        raise SpecError("a world of the training or validation set has no start poses", world.source)
    if starts:
        poses = poses[:starts]
    if references:
        return make_scenarios(world, poses, noise_draws, seed_key, max_steps, noise)
    seeds = np.random.SeedSequence(seed_key).generate_state(len(poses) * noise_draws, dtype=np.uint32)
    idx = np.repeat(np.arange(len(poses)), noise_draws)
    return ScenarioSet(poses[idx], seeds.astype(np.int64), idx, [], max_steps, noise)


def multi_context(
    prep: Any, worlds: list[Any], spec: WorldSetSpec, stage: Any, key: list[int], token: str
) -> MultiContext:
    draws = spec.noise_draws or stage.noise_draws
    steps = spec.max_steps or stage.max_steps
    refs = stage.weights.K5 != 0
    parts = []
    for i, w in enumerate(worlds):
        sc = world_scenarios(w, spec.starts, draws, key + [i], steps, prep.config.noise, refs)
        parts.append(EvalContext(prep.stack, prep.layer, w, prep.robot, sc, stage.weights, f"{token}-{i}"))
    return MultiContext(prep.stack, prep.layer, parts, stage.weights, token, [w.name for w in worlds])


class Validator:
    """Scores a chromosome on the validation set (in this process, memoised)."""

    def __init__(self, ctx: MultiContext, encoding: Any):
        from subsume.genetics.cache import FitnessCache

        self.context = ctx
        self.cache = FitnessCache(encoding, InProcess(), Timing())
        self.cache.use("validation", ctx)

    def score(self, chromosome: np.ndarray) -> tuple[float, dict]:
        f = float(self.cache.evaluate(chromosome[None, :])[0])
        return f, self.cache.terms_of(chromosome)


class TrainingPlan:
    """The training and validation sets of one config, as the schedule and the loop use them."""

    def __init__(self, train: WorldSetSpec | None, validation: WorldSetSpec | None):
        self.train = train
        self.validation = validation
        self._train_worlds = resolve_worlds(train.files) if train is not None and train.files else None
        self._valid_worlds: list[Any] | None = None
        self._check_apart()

    @classmethod
    def from_config(cls, cfg: Any, robot: Any = None) -> TrainingPlan:
        return cls(getattr(cfg, "train", None), getattr(cfg, "validation", None))

    def _check_apart(self) -> None:
        t, v = self.train, self.validation
        if t is None or v is None:
            return
        shared = set(t.files) & set(v.files)
        if shared:
            raise SpecError(
                f"the validation set shares {len(shared)} world file(s) with the training set "
                f"(e.g. {min(shared)}): the champion must be chosen on worlds the GA never "
                f"trained on",
                None,
                key="validation",
            )
        if t.generate and v.generate and t.spec.get("seed", 1) == v.spec.get("seed", 1) and not t.resample:
            raise SpecError(
                "the validation generator uses the training generator's seed: give it another seed",
                None,
                key="validation.generate.seed",
            )

    # training ---------------------------------------------------------------------------
    def applies(self, stage_index: int) -> bool:
        return self.train is not None

    def resample_every(self, stage_index: int) -> int:
        return self.train.resample if self.train is not None else 0

    def train_worlds(self, stage_index: int, epoch: int, seed: int) -> list[Any]:
        t = self.train
        assert t is not None
        if t.generate:
            from subsume.sim.families import from_spec

            spec = t.spec
            s = _seed_of(int(spec.get("seed", 1)), seed, stage_index, epoch) if t.resample else spec.get("seed", 1)
            return from_spec(spec, seed=s)
        worlds = self._train_worlds or []
        if t.sample and t.sample < len(worlds):
            rng = np.random.default_rng([seed, TRAIN_STREAM, stage_index, epoch])
            return [worlds[i] for i in sorted(rng.choice(len(worlds), size=t.sample, replace=False))]
        return list(worlds)

    def context(self, prep: Any, stage: Any, stage_index: int, epoch: int, seed: int, token: str) -> MultiContext:
        if stage.starts is not None or stage.goal is not None:
            raise SpecError(
                f"stage {stage.name}: starts and goal come from the training worlds; a stage with a "
                f"training set cannot set them",
                prep.config.source,
                key="curriculum",
            )
        worlds = self.train_worlds(stage_index, epoch, seed)
        return multi_context(prep, worlds, self.train, stage, [seed, TRAIN_STREAM, stage_index, epoch], token)

    # validation -------------------------------------------------------------------------
    def validation_worlds(self) -> list[Any]:
        v = self.validation
        if v is None:
            return []
        if self._valid_worlds is None:
            if v.generate:
                from subsume.sim.families import from_spec

                self._valid_worlds = from_spec(v.spec)
            else:
                self._valid_worlds = resolve_worlds(v.files)
        return self._valid_worlds

    def validator(self, prep: Any, seed: int) -> Validator | None:
        if self.validation is None:
            return None
        stage = prep.config.stages[-1]
        # the validation dice do not depend on the GA seed: every seed's champion is judged alike
        ctx = multi_context(
            prep, self.validation_worlds(), self.validation, stage, [VALID_STREAM], f"{prep.stack_digest}-validation"
        )
        return Validator(ctx, prep.encoding)

    # bookkeeping ------------------------------------------------------------------------
    def any_world(self) -> Any:
        if self.train is not None:
            return self.train_worlds(0, 0, 0)[0] if self.train.generate else (self._train_worlds or [None])[0]
        worlds = self.validation_worlds()
        return worlds[0] if worlds else None

    def digest_text(self) -> str:
        """What the sets are, for the resume digest: the spec, and every named file's bytes."""
        h = hashlib.sha256()
        for s in (self.train, self.validation):
            if s is None:
                continue
            h.update(repr((s.role, s.generate, s.sample, s.resample, s.starts, s.noise_draws, s.max_steps)).encode())
            for f in s.files:
                h.update(f.encode() + b"\0" + Path(f).read_bytes())
        return h.hexdigest()

    def describe(self) -> dict:
        out = {}
        for s in (self.train, self.validation):
            if s is not None:
                out[s.role] = {"generate": s.spec} if s.generate else {"worlds": len(s.files), "first": s.files[0]}
                out[s.role].update({"sample": s.sample, "resample": s.resample, "starts": s.starts})
        return out
