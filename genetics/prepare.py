"""A run prepared from its inputs: the stack with the evolved layer's geometry wired in, the
chromosome's encoding, the world(s) and robot, and the digests a resume compares.

Every input is checked here, before a run directory is touched: a config whose stages do not
fit the world, a layer the stack does not have, an input the robot does not sense.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from subsume.genetics.config import load_config
from subsume.genetics.encoding import Encoding
from subsume.genetics.model import EvolveConfig, Stage
from subsume.genetics.scoring import MAX_BATCH
from subsume.genetics.worldsets import Subject, TrainingPlan
from subsume.layer import TableLayer
from subsume.sim.batch import check_starts
from subsume.sim.robot import Robot, resolve_robot
from subsume.sim.world import World
from subsume.sim.world_spec import load_world
from subsume.stack import Stack
from subsume.stack_spec import dump_stack, load_stack, replace_layer
from subsume.yamlio import SpecError, SpecErrors, load_file

__all__ = [
    "Prepared",
    "digest_text",
    "input_digests",
    "prepare",
    "stage_starts",
    "stage_world",
    "wire_layer",
]


def digest_text(text: str) -> str:
    """A short sha256 of a text: how run.yaml and the checkpoint name their inputs."""
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Prepared:
    """Everything a run needs, built from the inputs."""

    config: EvolveConfig
    base: Stack  # the input stack
    stack: Stack  # the stack with the evolved layer's geometry wired in
    layer: str
    geometry: TableLayer
    encoding: Encoding
    world: World  # the config's world, else the training set's first
    robot: Robot
    robot_name: str
    stack_digest: str
    env_digest: str  # world file(s) + robot description
    training: TrainingPlan | None = None  # when the config names world sets
    inputs: dict[str, str] = field(default_factory=dict)  # {file: digest} of every file read (input_digests)

    @property
    def subject(self) -> Subject:
        """What the run scores: the evolved layer of the wired stack on the run's robot."""
        return Subject(stack=self.stack, layer=self.layer, robot=self.robot, noise=self.config.noise)


def prepare(stack_path: str | os.PathLike, layer: str, config: EvolveConfig | str | os.PathLike) -> Prepared:
    """The run of ``config`` on layer ``layer`` of the stack in ``stack_path``; every input checked."""
    cfg = config if isinstance(config, EvolveConfig) else load_config(config)
    base = load_stack(stack_path)
    if layer not in base.layers:
        raise SpecError(
            f"the stack has no layer {layer!r} (layers: {', '.join(base.layers)})", str(stack_path), key="--layer"
        )
    geometry = cfg.layer.build(base.layers[layer])
    try:
        constraints = cfg.layer.constraints(geometry)
    except ValueError as exc:
        raise SpecError(f"gene constraints: {exc}", cfg.source, key="layer") from None
    robot, robot_name = resolve_robot(config=cfg.robot, stack=base)
    missing = [n for n, _ in geometry.inputs if n not in robot.input_names]
    if missing:
        raise SpecError(
            f"the robot has no input(s) {', '.join(missing)} (it has {', '.join(robot.input_names)})",
            cfg.source,
            key="layer.inputs",
        )
    stack = wire_layer(base, layer, geometry.with_words(np.zeros(geometry.n_words, np.int64)), frozen=False)
    training = None
    world_text = Path(cfg.world).read_text(encoding="utf-8") if cfg.world else ""
    if cfg.train is not None or cfg.validation is not None:
        training = TrainingPlan(cfg.train, cfg.validation)
        world_text += "\n" + training.digest_text()
    if cfg.world:
        world = load_world(cfg.world)
        _check_stage_poses(cfg, world, robot)
    elif training is not None:
        world = training.first_world()
    else:  # the parser refuses a config without either
        raise SpecError("the config names no world and no training set", cfg.source, key="world")
    if cfg.train is not None:
        for stage in cfg.stages:
            if stage.starts is not None or stage.goal is not None:
                raise SpecError(
                    f"stage {stage.name}: starts and goal come from the training worlds; a stage with a "
                    f"training set cannot set them",
                    cfg.source,
                    key="curriculum",
                )
    return Prepared(
        config=cfg,
        base=base,
        stack=stack,
        layer=layer,
        geometry=geometry,
        encoding=Encoding(geometry, constraints),
        world=world,
        robot=robot,
        robot_name=robot_name,
        stack_digest=digest_text(dump_stack(stack)),
        # what the fitness depends on besides the stack and config: a resume refuses if these changed
        env_digest=digest_text(world_text + "\n" + repr(robot)),
        training=training,
        inputs=input_digests(base, cfg, robot, stack_path),
    )


def stage_world(world: World, stage: Stage) -> World:
    """The world with the stage's goal ``(x, y[, tolerance])``, if the stage sets one."""
    if stage.goal is None:
        return world
    if len(stage.goal) == 3:
        return replace(world, goal=(stage.goal[0], stage.goal[1]), goal_tolerance=stage.goal[2])
    return replace(world, goal=(stage.goal[0], stage.goal[1]))


def stage_starts(world: World, stage: Stage) -> np.ndarray:
    """A stage's start poses, (S, 3): its own, else the world's."""
    if stage.starts is not None:
        return np.asarray(stage.starts, dtype=np.float64)
    return np.asarray(world.starts, dtype=np.float64).reshape(-1, 3)


def _check_stage_poses(cfg: EvolveConfig, world: World, robot: Robot) -> None:
    """Each curriculum stage's starts and goal fit its world: refused before any generation runs."""
    width, height = world.size
    for stage in cfg.stages:
        if stage.goal is not None:
            x, y = stage.goal[:2]
            if not (0 <= x <= width and 0 <= y <= height):
                raise SpecError(
                    f"curriculum stage {stage.name}: goal ({x:g}, {y:g}) is outside the arena {width:g} x {height:g}",
                    cfg.source,
                    key="goal",
                )
            if (inside := world.inside_obstacle((x, y))) is not None:
                raise SpecError(
                    f"curriculum stage {stage.name}: goal ({x:g}, {y:g}) is inside obstacle {inside}",
                    cfg.source,
                    key="goal",
                )
        starts = stage_starts(world, stage)
        if len(starts) * stage.noise_draws > MAX_BATCH:
            raise SpecError(
                f"curriculum stage {stage.name}: {len(starts)} starts x {stage.noise_draws} noise draws = "
                f"{len(starts) * stage.noise_draws:,} episodes per table is more than one batch "
                f"({MAX_BATCH:,}); use fewer",
                cfg.source,
                key="noise_draws",
            )
        for k, (x, y, _) in enumerate(starts):
            if not (0 <= x <= width and 0 <= y <= height):
                raise SpecError(
                    f"curriculum stage {stage.name}: start {k} ({x:g}, {y:g}) is outside the arena "
                    f"{width:g} x {height:g}",
                    cfg.source,
                    key="starts",
                )
        try:
            check_starts(stage_world(world, stage), robot, starts)
        except ValueError as exc:
            raise SpecError(f"curriculum stage {stage.name}: {exc}", cfg.source, key="starts") from None


def wire_layer(stack: Stack, name: str, layer: TableLayer, frozen: bool = False) -> Stack:
    """``stack`` with layer ``name`` replaced by ``layer`` of the evolved geometry, inputs wired from sensors
    (:func:`subsume.stack_spec.replace_layer`), mistakes said in the evolve config's terms."""
    old = stack.layers[name]
    if layer.data_bits != old.data_bits:
        raise SpecError(
            f"layer {name}: the evolved outputs are {layer.data_bits} bits, the stack wires "
            f"{old.data_bits}-bit messages from it",
            stack.source,
        )
    for port, width in layer.inputs:
        have = stack.sensors.get(port)
        if have is not None and have != width:
            raise SpecError(f"layer {name}: input {port} is {width} bits but sensor {port} is {have}", stack.source)
    try:
        return replace_layer(stack, name, layer, frozen=frozen)
    except SpecErrors as exc:
        raise SpecError(f"layer {name}: the stack with the evolved layer is not valid: {exc}", stack.source) from None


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
    stack: Stack, config: EvolveConfig, robot: Robot, stack_path: str | os.PathLike | None = None
) -> dict[str, str]:
    """``{file: sha256 prefix}`` of every file a run reads: the config, the stack, each of its layer
    files, the world and the lab files it references, and the robot file. A resume compares them."""
    files: list[Path] = []
    for p in (config.source, stack_path or stack.source):
        if p:
            files.append(Path(p))
    for p in stack.layer_files.values():
        if p:
            files.append(Path(p))
    if config.world:
        files.extend(_world_files(Path(config.world)))
    if robot.source:
        files.append(Path(robot.source))
    out: dict[str, str] = {}
    for p in files:
        key = str(p.resolve())
        try:
            out[key] = _file_digest(p)
        except OSError:
            out[key] = "missing"
    return dict(sorted(out.items()))
