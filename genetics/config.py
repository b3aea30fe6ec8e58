"""The evolve config (YAML): the evolved layer's geometry and gene constraints, the GA,
the fitness constants and the curriculum. Every problem is reported at its line.

```yaml
evolve: paper-avoid              # a name for run directories
world: world.yaml                # relative to this file (optional with train:)
train: {generate: {family: all, count: 10, seed: 7}, resample: 1}   # optional: many worlds
validation: {worlds: ../worlds/val/}                                 # optional: picks the champion
robot: paper                     # optional: a preset or a robot file (default: the stack's robot)
layer:                           # optional: the evolved layer's geometry (default: the stack's layer)
  states: 8
  inputs: [FL, FR, L, R]         # robot input names, wired from the same-named sensors
  outputs: motor                 # or {field: width}
  valid: always                  # or stored
  directions: [forward, left, right, backward]   # gene constraints (optional)
  magnitude: [0, 15]
  fixed: {}                      # {field: value}
ga: {selection: vasconcelos, population: 100, crossover: 0.8, mutation: 0.01, generations: 20}
fitness: {K1: 1, K2: 1, K3: 1, K4: 1, K5: 1, max_steps: 120, noise: true, noise_draws: 2}
curriculum:                      # optional; stages run in order, each seeding the next
  - {name: straight, generations: 5, starts: [[0.3, 1.0, 0.0]]}
  - {name: obstacle, generations: 15}
```
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from typing import Any

from subsume.genetics.encoding import Constraints
from subsume.genetics.ga import CROSSOVERS, MUTATIONS, SELECTIONS, GAParams
from subsume.genetics.model import EvolveConfig, LayerSpec, Stage, Weights, WorldSetSpec
from subsume.genetics.sets_config import parse_world_set
from subsume.layer import MOTOR_FIELDS
from subsume.layer_spec import parse_fields, parse_ports
from subsume.spec import check_keys, number
from subsume.yamlio import SpecError, SpecErrors, Where, YList, YMap, load_file

__all__ = ["load_config", "parse_config"]

TOP_KEYS = {"evolve", "notes", "world", "robot", "layer", "ga", "fitness", "curriculum", "seed", "train", "validation"}
LAYER_KEYS = {"states", "inputs", "outputs", "valid", "fixed", "allowed", "range", "directions", "magnitude", "init"}
GA_KEYS = {
    "selection",
    "population",
    "generations",
    "crossover",
    "mutation",
    "mutation_mode",
    "crossover_kind",
    "tournament",
    "elitism",
    "stop",
}
STOP_KEYS = {"epsilon", "patience"}
WEIGHT_KEYS = ("K1", "K2", "K3", "K4", "K5", "K6")
FITNESS_KEYS = set(WEIGHT_KEYS) | {"max_steps", "noise", "noise_draws", "path_scale", "chunk"}
STAGE_KEYS = {"name", "generations", "starts", "goal", "noise_draws", "max_steps", "fitness", "stop", "notes"}


def load_config(path: str | os.PathLike) -> EvolveConfig:
    """The evolve config in ``path``, checked (every problem a :class:`SpecError` at its line)."""
    path = Path(path)
    doc = load_file(path)
    cfg = parse_config(doc, str(path))
    return replace(cfg, text=path.read_text(encoding="utf-8"))


def parse_config(doc: Any, file: str | None = None) -> EvolveConfig:
    """An evolve config from its parsed YAML (``file``: where it came from, for messages and paths)."""
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise SpecErrors([top.error("an evolve config must be a mapping with keys: " + ", ".join(sorted(TOP_KEYS)))])
    errors: list[SpecError] = []
    check_keys(doc, TOP_KEYS, errors)
    base = Path(file).parent if file else Path.cwd()
    name = doc.get("evolve", Path(file).stem if file else "evolve")
    if not isinstance(name, str) or not name or any(c in name for c in "/\\ "):
        errors.append(doc.at("evolve").error("evolve must be a name without spaces or slashes", "evolve"))
        name = "evolve"
    world = doc.get("world")
    world_path = ""
    sets = _parse_world_sets(doc, base, errors)
    if world is None and sets[0] is not None:
        pass  # the training set's worlds replace the single world
    elif not isinstance(world, str):
        errors.append(
            (doc.at("world") if "world" in doc else top).error("world must be the path of a world file", "world")
        )
    else:
        world_path = str((base / world).resolve())
        if not Path(world_path).exists():
            errors.append(doc.at("world").error(f"world file not found: {world}", "world"))
    robot = doc.get("robot")
    if robot is not None:
        if not isinstance(robot, str):
            errors.append(doc.at("robot").error("robot must be a preset name or a robot file path", "robot"))
            robot = None
        elif robot.endswith((".yaml", ".yml")):
            robot = str((base / robot).resolve())
    seed = doc.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
        errors.append(doc.at("seed").error("seed must be a non-negative integer", "seed"))
        seed = None

    layer = _parse_layer_spec(doc.get("layer"), doc.at("layer"), errors)
    ga, stop = _parse_ga(doc.get("ga"), doc.at("ga"), errors)
    weights, fit_opts = _parse_fitness(doc.get("fitness"), doc.at("fitness"), Weights(), errors)
    stages = _parse_curriculum(doc, ga, stop, weights, fit_opts, errors)
    if errors:
        raise SpecErrors(errors)
    return EvolveConfig(
        name=str(name),
        world=world_path,
        robot=robot,
        layer=layer,
        ga=ga,
        stages=tuple(stages),
        chunk=int(fit_opts.get("chunk", 0)),
        noise=bool(fit_opts.get("noise", True)),
        seed=seed,
        source=file,
        train=sets[0],
        validation=sets[1],
    )


def _parse_world_sets(
    doc: YMap, base: Path, errors: list[SpecError]
) -> tuple[WorldSetSpec | None, WorldSetSpec | None]:
    """``train:`` and ``validation:`` (see :mod:`subsume.genetics.worldsets`)."""
    train, validation = (
        parse_world_set(doc[k], doc.at(k), base, k, errors) if k in doc else None for k in ("train", "validation")
    )
    return train, validation


def _parse_layer_spec(spec: Any, where: Where, errors: list[SpecError]) -> LayerSpec:
    if spec is None:
        return LayerSpec()
    if not isinstance(spec, YMap):
        errors.append(where.error("layer must be a mapping (states, inputs, outputs, valid, constraints)", "layer"))
        return LayerSpec()
    check_keys(spec, LAYER_KEYS, errors, "layer")
    states = number(spec, "states", errors, None, integer=True, lo=1, hi=4096)
    inputs = parse_ports(spec["inputs"], spec.at("inputs"), errors, "inputs") if "inputs" in spec else None
    fields = parse_fields(spec["outputs"], spec.at("outputs"), errors) if "outputs" in spec else None
    valid = spec.get("valid")
    if valid is not None and valid not in ("always", "stored"):
        errors.append(spec.at("valid").error("valid must be always or stored", "valid"))
        valid = None
    fixed = spec.get("fixed") or {}
    if not isinstance(fixed, dict):
        errors.append(spec.at("fixed").error("fixed must map a field name to its value", "fixed"))
        fixed = {}
    allowed = dict(spec.get("allowed") or {}) if isinstance(spec.get("allowed") or {}, dict) else None
    if allowed is None:
        errors.append(spec.at("allowed").error("allowed must map a field name to a list of values", "allowed"))
        allowed = {}
    ranges = dict(spec.get("range") or {}) if isinstance(spec.get("range") or {}, dict) else None
    if ranges is None:
        errors.append(spec.at("range").error("range must map a field name to [lo, hi]", "range"))
        ranges = {}
    if "directions" in spec:
        allowed["dir"] = spec["directions"]
    if "magnitude" in spec:
        ranges["mag"] = spec["magnitude"]
    for k, v in list(allowed.items()):
        if not isinstance(v, list) or not v:
            errors.append(
                spec.at("directions" if k == "dir" and "directions" in spec else "allowed").error(
                    f"allowed values for {k} must be a non-empty list", str(k)
                )
            )
            allowed.pop(k)
    for k, v in list(ranges.items()):
        if not isinstance(v, list) or len(v) != 2 or not all(isinstance(x, int) and not isinstance(x, bool) for x in v):
            errors.append(
                spec.at("magnitude" if k == "mag" and "magnitude" in spec else "range").error(
                    f"range for {k} must be [lo, hi] integers", str(k)
                )
            )
            ranges.pop(k)
    init = spec.get("init", "random")
    if init not in ("random", "stack"):
        errors.append(spec.at("init").error("init must be random or stack", "init"))
        init = "random"
    out = LayerSpec(
        states=states,
        inputs=inputs,
        fields=fields,
        valid=valid,
        fixed=tuple(fixed.items()),
        allowed=tuple((k, tuple(v)) for k, v in allowed.items()),
        ranges=tuple((k, (int(v[0]), int(v[1]))) for k, v in ranges.items()),
        init=init,
    )
    # check the constraints against the declared fields now, so the error points at the config
    try:
        Constraints.build(
            fields or MOTOR_FIELDS,
            (valid or "always") == "stored",
            dict(out.fixed),
            {k: list(v) for k, v in out.allowed},
            {k: list(v) for k, v in out.ranges},
        )
    except ValueError as exc:
        errors.append(where.error(f"gene constraints: {exc}", "layer"))
    return out


def _parse_ga(spec: Any, where: Where, errors: list[SpecError]) -> tuple[GAParams, dict]:
    if spec is None:
        return GAParams(), {}
    if not isinstance(spec, YMap):
        errors.append(where.error("ga must be a mapping", "ga"))
        return GAParams(), {}
    check_keys(spec, GA_KEYS, errors, "ga")
    d = GAParams()
    kw: dict[str, Any] = {}
    for key, choices in (("selection", SELECTIONS), ("crossover_kind", CROSSOVERS), ("mutation_mode", MUTATIONS)):
        if key in spec:
            if spec[key] not in choices:
                errors.append(spec.at(key).error(f"{key} must be one of {', '.join(choices)}", key))
            else:
                kw[key] = spec[key]
    kw["population"] = number(spec, "population", errors, d.population, integer=True, lo=2, hi=100000)
    kw["generations"] = number(spec, "generations", errors, d.generations, integer=True, lo=0, hi=100000)
    kw["crossover"] = number(spec, "crossover", errors, d.crossover, lo=0, hi=1)
    kw["mutation"] = number(spec, "mutation", errors, d.mutation, lo=0, hi=1)
    kw["tournament"] = number(
        spec, "tournament", errors, d.tournament, integer=True, lo=1, hi=max(1, min(1000, kw["population"]))
    )  # a tournament draws from the population
    kw["elitism"] = number(spec, "elitism", errors, d.elitism, integer=True, lo=0, hi=kw["population"])
    stop: dict = {}
    if "stop" in spec:
        s = spec["stop"]
        if not isinstance(s, YMap):
            errors.append(spec.at("stop").error("stop must be {epsilon: E, patience: G}", "stop"))
        else:
            check_keys(s, STOP_KEYS, errors, "stop")
            stop["epsilon"] = number(s, "epsilon", errors, None, lo=0, allow_none=True)
            stop["patience"] = number(s, "patience", errors, d.patience, integer=True, lo=1, hi=100000)
    kw.update(stop)
    try:
        return GAParams(**kw), stop
    except ValueError as exc:
        errors.append(where.error(str(exc), "ga"))
        return GAParams(), stop


def _parse_fitness(
    spec: Any, where: Where, base: Weights, errors: list[SpecError], stage: bool = False
) -> tuple[Weights, dict]:
    if spec is None:
        return base, {}
    if not isinstance(spec, YMap):
        errors.append(where.error("fitness must be a mapping of K1..K6 and options", "fitness"))
        return base, {}
    keys = set(WEIGHT_KEYS) if stage else FITNESS_KEYS
    check_keys(spec, keys, errors, "fitness")
    w = {k: number(spec, k, errors, getattr(base, k)) for k in WEIGHT_KEYS}
    opts: dict[str, Any] = {}
    if not stage:
        opts["max_steps"] = number(spec, "max_steps", errors, 100, integer=True, lo=1, hi=1_000_000)
        opts["noise_draws"] = number(spec, "noise_draws", errors, 1, integer=True, lo=1, hi=10_000)
        opts["chunk"] = number(spec, "chunk", errors, 0, integer=True, lo=0, hi=1_000_000)
        if "noise" in spec and not isinstance(spec["noise"], bool):
            errors.append(spec.at("noise").error("noise must be true or false", "noise"))
        opts["noise"] = bool(spec.get("noise", True))
    return Weights(**w), opts


def _starts(v: Any, where: Where, errors: list[SpecError]) -> tuple | None:
    ok = (
        isinstance(v, list)
        and v
        and all(
            isinstance(p, list)
            and len(p) in (2, 3)
            and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in p)
            for p in v
        )
    )
    if not ok:
        errors.append(where.error("starts must be a list of [x, y, theta] poses (theta in radians)", "starts"))
        return None
    return tuple((float(p[0]), float(p[1]), float(p[2]) if len(p) == 3 else 0.0) for p in v)


def _parse_curriculum(
    doc: YMap, ga: GAParams, stop: dict, weights: Weights, opts: dict, errors: list[SpecError]
) -> list[Stage]:
    defaults = dict(
        max_steps=opts.get("max_steps", 100),
        noise_draws=opts.get("noise_draws", 1),
        weights=weights,
        epsilon=ga.epsilon,
        patience=ga.patience,
    )
    spec = doc.get("curriculum")
    if spec is None:
        return [Stage(name="main", generations=ga.generations, **defaults)]
    if not isinstance(spec, YList) or not spec:
        errors.append(doc.at("curriculum").error("curriculum must be a non-empty list of stages", "curriculum"))
        return []
    stages = []
    names = set()
    for i, s in enumerate(spec):
        at = spec.at(i)
        if not isinstance(s, YMap):
            errors.append(at.error("a stage is a mapping (name, generations, starts, ...)", "curriculum"))
            continue
        check_keys(s, STAGE_KEYS, errors, "stage")
        name = s.get("name", f"stage{i + 1}")
        if not isinstance(name, str) or name in names:
            errors.append(s.at("name").error("stage names must be distinct strings", "name"))
        names.add(name)
        if "generations" not in s:
            errors.append(at.error("a stage needs generations", "generations"))
        gens = number(s, "generations", errors, 1, integer=True, lo=0, hi=100000)
        starts = _starts(s["starts"], s.at("starts"), errors) if "starts" in s else None
        goal = None
        if "goal" in s:
            g = s["goal"]
            if not (
                isinstance(g, list)
                and len(g) in (2, 3)
                and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in g)
            ):
                errors.append(s.at("goal").error("goal must be [x, y] or [x, y, tolerance]", "goal"))
            else:
                goal = tuple(float(x) for x in g)
        w, _ = _parse_fitness(s.get("fitness"), s.at("fitness"), weights, errors, stage=True)
        eps, pat = defaults["epsilon"], defaults["patience"]
        if "stop" in s:
            st = s["stop"]
            if isinstance(st, YMap):
                check_keys(st, STOP_KEYS, errors, "stop")
                eps = number(st, "epsilon", errors, eps, lo=0, allow_none=True)
                pat = number(st, "patience", errors, pat, integer=True, lo=1, hi=100000)
            else:
                errors.append(s.at("stop").error("stop must be {epsilon: E, patience: G}", "stop"))
        stages.append(
            Stage(
                name=str(name),
                generations=gens,
                starts=starts,
                goal=goal,
                noise_draws=number(s, "noise_draws", errors, defaults["noise_draws"], integer=True, lo=1, hi=10000),
                max_steps=number(s, "max_steps", errors, defaults["max_steps"], integer=True, lo=1, hi=1_000_000),
                weights=w,
                epsilon=eps,
                patience=pat,
            )
        )
    return stages
