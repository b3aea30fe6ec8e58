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

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from subsume.genetics.cache import FitnessCache
from subsume.genetics.encoding import Encoding
from subsume.genetics.fitness import ScenarioSet, make_scenarios
from subsume.genetics.model import Stage, WorldSetSpec
from subsume.genetics.parallel import InProcess
from subsume.genetics.scoring import EvalContext, MultiContext, Timing
from subsume.sim.families import from_spec
from subsume.sim.robot import Robot
from subsume.sim.world import World
from subsume.sim.world_spec import load_world
from subsume.stack import Stack
from subsume.yamlio import SpecError

__all__ = ["Subject", "TrainingPlan", "Validator", "multi_context", "resolve_worlds", "world_scenarios"]

TRAIN_STREAM, VALID_STREAM = 0x5457, 0x5641


def resolve_worlds(files: list[str] | tuple[str, ...]) -> list[World]:
    """The worlds in ``files``, loaded and checked."""
    return [load_world(f) for f in files]


def _seed_of(*parts: int) -> int:
    return int(np.random.SeedSequence([int(p) for p in parts]).generate_state(1)[0] % (2**31 - 1))


@dataclass(frozen=True)
class Subject:
    """What is scored: layer ``layer`` of ``stack`` on ``robot``, with noise or without."""

    stack: Stack
    layer: str
    robot: Robot
    noise: bool


def world_scenarios(
    world: World, starts: int, noise_draws: int, seed_key: list[int], max_steps: int, noise: bool, references: bool
) -> ScenarioSet:
    """A world's start poses (at most ``starts``, 0 = all) × noise draws; reference paths only if scored."""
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
    return ScenarioSet(
        starts=poses[idx], seeds=seeds.astype(np.int64), start_index=idx, max_steps=max_steps, noise=noise
    )


def multi_context(
    subject: Subject, worlds: list[World], spec: WorldSetSpec, stage: Stage, key: list[int], token: str
) -> MultiContext:
    """The context scoring ``subject`` on every world of a set, each world's scenarios seeded from ``key``."""
    draws = spec.noise_draws or stage.noise_draws
    steps = spec.max_steps or stage.max_steps
    refs = stage.weights.K5 != 0
    parts = []
    for i, w in enumerate(worlds):
        sc = world_scenarios(w, spec.starts, draws, key + [i], steps, subject.noise, refs)
        parts.append(
            EvalContext(
                stack=subject.stack,
                layer=subject.layer,
                world=w,
                robot=subject.robot,
                scenarios=sc,
                weights=stage.weights,
                token=f"{token}-{i}",
            )
        )
    return MultiContext(parts=parts, token=token, names=[w.name for w in worlds])


class Validator:
    """Scores a chromosome on the validation set (in this process, memoised)."""

    def __init__(self, ctx: MultiContext, encoding: Encoding):
        self.context = ctx
        self.cache = FitnessCache(encoding, InProcess(), Timing())
        self.cache.use("validation", ctx)

    def score(self, chromosome: np.ndarray) -> tuple[float, dict[str, float]]:
        """The chromosome's validation fitness and its mean terms."""
        f = float(self.cache.evaluate(chromosome[None, :])[0])
        return f, self.cache.terms_of(chromosome)


class TrainingPlan:
    """The training and validation sets of one config, as the schedule and the loop use them."""

    def __init__(self, train: WorldSetSpec | None, validation: WorldSetSpec | None):
        self.train = train
        self.validation = validation
        self._train_worlds = resolve_worlds(train.files) if train is not None and train.files else None
        self._valid_worlds: list[World] | None = None
        self._check_apart()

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
    @property
    def resample_every(self) -> int:
        """Generations between two samples of the training set (0: one sample for the whole run)."""
        return self.train.resample if self.train is not None else 0

    def train_worlds(self, stage_index: int, epoch: int, seed: int) -> list[World]:
        """The training sample scoring ``epoch`` of stage ``stage_index`` of a run with ``seed``."""
        t = self.train
        if t is None:
            return []
        if t.generate:
            spec = t.spec
            s = _seed_of(int(spec.get("seed", 1)), seed, stage_index, epoch) if t.resample else spec.get("seed", 1)
            return from_spec(spec, seed=s)
        worlds = self._train_worlds or []
        if t.sample and t.sample < len(worlds):
            rng = np.random.default_rng([seed, TRAIN_STREAM, stage_index, epoch])
            return [worlds[i] for i in sorted(rng.choice(len(worlds), size=t.sample, replace=False))]
        return list(worlds)

    def context(
        self, subject: Subject, stage: Stage, stage_index: int, epoch: int, seed: int, token: str
    ) -> MultiContext:
        """The training context of one stage and epoch."""
        assert self.train is not None, "a training context needs a training set"
        worlds = self.train_worlds(stage_index, epoch, seed)
        return multi_context(subject, worlds, self.train, stage, [seed, TRAIN_STREAM, stage_index, epoch], token)

    # validation -------------------------------------------------------------------------
    def validation_worlds(self) -> list[World]:
        """The validation set's worlds ([] without one)."""
        v = self.validation
        if v is None:
            return []
        if self._valid_worlds is None:
            self._valid_worlds = from_spec(v.spec) if v.generate else resolve_worlds(v.files)
        return self._valid_worlds

    def validator(self, subject: Subject, stage: Stage, encoding: Encoding, token: str) -> Validator | None:
        """Scores champions on the validation set with ``stage``'s weights and limits (None without a set)."""
        if self.validation is None:
            return None
        # the validation dice do not depend on the GA seed: every seed's champion is judged alike
        ctx = multi_context(subject, self.validation_worlds(), self.validation, stage, [VALID_STREAM], token)
        return Validator(ctx, encoding)

    # bookkeeping ------------------------------------------------------------------------
    def first_world(self) -> World:
        """A world of the training set: the run's world when the config names none."""
        if self.train is None:
            raise ValueError("no training set")
        return self.train_worlds(0, 0, 0)[0] if self.train.generate else (self._train_worlds or [])[0]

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

    def describe(self) -> dict[str, dict[str, object]]:
        """The sets, for run.yaml."""
        out: dict[str, dict[str, object]] = {}
        for s in (self.train, self.validation):
            if s is not None:
                out[s.role] = {"generate": s.spec} if s.generate else {"worlds": len(s.files), "first": s.files[0]}
                out[s.role].update({"sample": s.sample, "resample": s.resample, "starts": s.starts})
        return out
