"""The evolve config as data: frozen dataclasses, built by :mod:`subsume.genetics.config` from YAML.

Nothing here reads a file: :func:`subsume.genetics.config.load_config` parses and checks a config
and returns an :class:`EvolveConfig`; the run's parts (:mod:`subsume.genetics.schedule`,
:mod:`subsume.genetics.worldsets`, :mod:`subsume.genetics.evolve`) read these records only.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any

from subsume.genetics.encoding import Constraints
from subsume.genetics.ga import GAParams
from subsume.layer import Field, TableLayer
from subsume.sim.fitness import Weights  # the one formula's weights, with its defaults

__all__ = ["EvolveConfig", "LayerSpec", "Stage", "Weights", "WorldSetSpec", "thaw"]


@dataclass(frozen=True)
class Stage:
    """One curriculum stage: its own scenario set (starts × noise draws) and generation budget."""

    name: str
    generations: int
    starts: tuple[tuple[float, float, float], ...] | None = None  # None: the world's start poses
    goal: tuple[float, ...] | None = None  # None: the world's goal
    noise_draws: int = 1
    max_steps: int = 100
    weights: Weights = Weights()
    epsilon: float | None = None
    patience: int = 5


@dataclass(frozen=True)
class LayerSpec:
    """The evolved layer's geometry (None: keep the stack's) and its gene constraints."""

    states: int | None = None
    inputs: tuple[tuple[str, int], ...] | None = None
    fields: tuple[Field, ...] | None = None
    valid: str | None = None
    fixed: tuple[tuple[str, Any], ...] = ()
    allowed: tuple[tuple[str, tuple[Any, ...]], ...] = ()
    ranges: tuple[tuple[str, tuple[int, int]], ...] = ()
    init: str = "random"  # "random" or "stack": start from the stack's own table (same geometry)

    def build(self, current: TableLayer) -> TableLayer:
        """An empty layer of the declared geometry, defaulting to the stack's layer's."""
        return TableLayer(
            current.name,
            self.states or current.n_states,
            self.inputs if self.inputs is not None else current.inputs,
            self.fields or current.fields,
            self.valid or current.valid,
        )

    def constraints(self, layer: TableLayer) -> Constraints:
        """The gene constraints on ``layer``'s fields (ValueError when they do not fit them)."""
        return Constraints.build(
            layer.fields,
            layer.valid == "stored",
            dict(self.fixed),
            {k: list(v) for k, v in self.allowed},
            {k: list(v) for k, v in self.ranges},
        )


def thaw(v: Any) -> Any:
    """A generator spec stored as nested sorted tuples (hashable, frozen), back as dicts and lists."""
    if isinstance(v, tuple) and v and v[0] == "__list__":
        return [thaw(x) for x in v[1:]]
    if isinstance(v, tuple):
        return {k: thaw(x) for k, x in v}
    return v


@dataclass(frozen=True)
class WorldSetSpec:
    """A training or validation set: named world files, or a generator spec (see :mod:`subsume.genetics.worldsets`)."""

    role: str  # "train" or "validation"
    files: tuple[str, ...] = ()  # world files (resolved), or
    generate: tuple[Any, ...] = ()  # a families.from_spec spec, frozen (see thaw)
    sample: int = 0
    resample: int = 0
    starts: int = 0
    noise_draws: int | None = None
    max_steps: int | None = None

    @property
    def spec(self) -> dict[str, Any]:
        """The generator spec as plain data (``{}`` for a set of files)."""
        return thaw(self.generate) if self.generate else {}


@dataclass(frozen=True)
class EvolveConfig:
    """One evolve config: what is evolved, how, on which worlds."""

    name: str
    world: str  # absolute path ("" when the training set's worlds replace it)
    robot: str | None
    layer: LayerSpec
    ga: GAParams
    stages: tuple[Stage, ...]
    chunk: int = 0  # individuals per simulator batch (0: automatic)
    noise: bool = True  # sensor and motion noise during evolution
    seed: int | None = None
    source: str | None = None
    text: str = ""
    train: WorldSetSpec | None = None  # evolve over many worlds
    validation: WorldSetSpec | None = None  # the set that picks the champion

    @property
    def total_generations(self) -> int:
        return sum(s.generations for s in self.stages)

    def digest(self) -> str:
        """The config text's digest: a resume refuses a changed config."""
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]
