"""Robot descriptions: body, laser, inputs built from laser regions, motion scale and noise.

A robot file (YAML) or a preset name gives:

* ``diameter`` (m) of the circular body; the laser sits at its centre;
* ``laser``: ``rays`` readings ``step_deg`` apart (Hokuyo URG-04LX: 682 steps of
  360/1024 degrees, about 239.8 degrees), clipped at ``max_range``. Ray ``i`` points at
  ``(i - (rays-1)/2) * step`` from the heading, so ray 0 is the rightmost and the index
  grows counter-clockwise, as the Hokuyo scans;
* ``inputs``: named bits, in order. A region input is the paper's
  ``S_a(i) = mean(s_j, j = R_i .. R_i + Nr_i - 1)`` compared with a threshold: the bit
  is 1 when the mean range is below ``threshold`` (an obstacle near). ``region:
  [start, count]`` gives the index range, ``degrees: [from, to]`` the same by angle.
  ``reduce:`` picks the region's statistic: ``mean`` (the paper's ``S_a``, the default),
  ``min`` (the nearest reading) or ``{quantile: q}``. A mean is blind to a box corner:
  the corner fills a few rays of a wide region and the far readings beside it lift the
  mean over the threshold while the robot pushes against it. ``min`` sees the corner; a
  low quantile (0.1) sees it too and ignores a single noisy short reading;
  Virtual goal inputs: ``goal_left``, ``goal_right`` (goal bearing beyond
  ``goal_sensor.ahead_deg`` to that side; both 1 when it is beyond ``behind_deg``, i.e.
  behind; both 0 = ahead), ``at_goal`` (within the world's goal tolerance) and
  ``goal_closer`` (nearer the goal than at every earlier tick of the episode, by more than
  ``goal_sensor.closer_m``; 0 at tick 0). ``goal_closer`` is the one input with a memory:
  the episode's best distance so far, as a robot that localises itself (the goal bearing
  needs that already) can keep it. It is what lets a table-driven layer leave a wall
  only when that is progress, which a memoryless goal bearing cannot tell (Bug 0's loops).
  Goal inputs read the true pose, without noise;
* ``motion``: the magnitude -> distance / angle map: linear (``advance`` metres and
  ``turn_deg`` degrees at magnitude 15) or a 16-entry calibration list for either;
* ``noise``: ``range`` (each reading), ``advance`` and ``turn``, each ``{type:
  gaussian|uniform|none, scale: S}`` (sigma, or half-width of the uniform). Defaults are
  the lab simulator's: ranges Gaussian 0.01 m, advance uniform ±0.004 m, turn uniform
  ±0.039 rad. Every draw is seeded per robot episode (see :mod:`subsume.noise`).

Presets (files in ``subsume/sim/robots/``): ``paper`` (inputs LS RS FL FR L R GL GR AT), ``paper2``
(LS RS: the paper's 2-input robot), ``paper4`` (FL FR L R: its 4-input robot) and ``nav``
(F L R GL GR AT LS RS FC LB RB P, mostly ``min`` regions: the navigator of ``examples/navigate``). A stack
uses the subset of a robot's inputs it declares as sensors, matched by name.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

from subsume.sim.noise import NOISE_KINDS
from subsume.sim.robot_model import (
    AT_GOAL,
    FULL_SCALE,
    GOAL_CLOSER,
    GOAL_LEFT,
    GOAL_RIGHT,
    INPUT_KINDS,
    REDUCTIONS,
    REGION,
    Input,
    NoiseSpec,
    Robot,
)
from subsume.spec import check_keys, finite
from subsume.yamlio import SpecError, SpecErrors, Where, YMap, load_file

__all__ = [
    "AT_GOAL",
    "FULL_SCALE",
    "GOAL_CLOSER",
    "GOAL_LEFT",
    "GOAL_RIGHT",
    "INPUT_KINDS",
    "PRESETS",
    "PRESET_DIR",
    "REDUCTIONS",
    "REGION",
    "ROBOT_KEYS",
    "Input",
    "NoiseSpec",
    "Robot",
    "RobotRef",
    "load_robot",
    "parse_robot",
    "resolve_robot",
    "robot_for",
]

ROBOT_KEYS = {"robot", "notes", "diameter", "laser", "motion", "noise", "goal_sensor", "inputs"}
PRESET_DIR = Path(__file__).resolve().parent / "robots"  # package data: presets ship with the wheel
PRESETS = ("paper", "paper2", "paper4", "nav")


# -------------------------------------------------------------------------------------
# loading


def load_robot(path_or_preset: str | os.PathLike | Robot | None = None) -> Robot:
    """A robot from a YAML file, a preset name (``paper``, ``paper2``, ``paper4``) or None (= paper)."""
    if isinstance(path_or_preset, Robot):
        return path_or_preset
    if path_or_preset is None:
        path_or_preset = "paper"
    text = str(path_or_preset)
    if text in PRESETS or (text.isidentifier() and (PRESET_DIR / f"{text}.yaml").exists()):
        path = PRESET_DIR / f"{text}.yaml"
    else:
        path = Path(path_or_preset)
        if not path.exists() and path.name in PRESETS and not path.suffix:
            path = PRESET_DIR / f"{path.name}.yaml"  # a preset named by a stack, resolved as a path
    return parse_robot(load_file(path), str(path))


RobotRef = str | os.PathLike | Robot


def resolve_robot(flag: RobotRef | None = None, config: RobotRef | None = None, stack: Any = None) -> tuple[Robot, str]:
    """The robot a command uses, and how it was named: the one precedence of every command.

    The first of these that is given wins: the command line (``--robot``), the evolve
    config's ``robot:``, the stack's ``robot:``, and finally the ``paper`` preset. Names
    are preset names or robot file paths (a stack's path is already resolved from its file).
    """
    stack_ref = getattr(stack, "robot", None)
    for ref in (flag, config, stack_ref):
        if ref is not None and ref != "":
            name = ref.name if isinstance(ref, Robot) else str(ref)
            return load_robot(ref), name
    return load_robot("paper"), "paper"


def robot_for(stack: Any, override: RobotRef | None = None) -> Robot:
    """The robot a run of ``stack`` uses (:func:`resolve_robot` with the command-line ``override``)."""
    return resolve_robot(flag=override, stack=stack)[0]


def _positive(doc: YMap, key: str, default: float, errors: list[SpecError]) -> float:
    v = doc.get(key, default)
    x = finite(v)
    if x is None or not math.isfinite(x) or x <= 0:
        errors.append(doc.at(key).error("must be a positive number", key))
        return default
    return x


def parse_robot(doc: Any, file: str | None = None) -> Robot:
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise SpecErrors([top.error("a robot file must be a mapping with keys: " + ", ".join(sorted(ROBOT_KEYS)))])
    errors: list[SpecError] = []
    check_keys(doc, ROBOT_KEYS, errors)
    name = str(doc.get("robot", Path(file).stem if file else "robot"))
    diameter = _positive(doc, "diameter", 0.10, errors)

    laser = doc.get("laser", YMap())
    rays, step, max_range = 682, 2 * math.pi / 1024, 4.0
    if not isinstance(laser, YMap):
        errors.append(doc.at("laser").error("laser is {rays:, step_deg:, max_range:}", "laser"))
    else:
        check_keys(laser, {"rays", "step_deg", "max_range"}, errors)
        r = laser.get("rays", 682)
        if isinstance(r, bool) or not isinstance(r, int) or not 1 <= r <= 100000:
            errors.append(laser.at("rays").error("rays must be a positive integer", "rays"))
        else:
            rays = r
        step = math.radians(_positive(laser, "step_deg", 360 / 1024, errors))
        max_range = _positive(laser, "max_range", 4.0, errors)
        if rays * step >= 2 * math.pi + 1e-12:
            errors.append(laser.at("step_deg").error("rays x step_deg must be under 360 degrees", "step_deg"))

    motion = doc.get("motion", YMap())
    advance = tuple(0.10 * m / FULL_SCALE for m in range(16))
    turn = tuple(math.pi / 2 * m / FULL_SCALE for m in range(16))
    if not isinstance(motion, YMap):
        errors.append(doc.at("motion").error("motion is {advance:, turn_deg:|turn:}", "motion"))
    else:
        check_keys(motion, {"advance", "turn", "turn_deg"}, errors)
        if "advance" in motion:
            advance = _scale_map(motion, "advance", 1.0, errors) or advance
        if "turn" in motion and "turn_deg" in motion:
            errors.append(motion.key_at("turn_deg").error("give turn (rad) or turn_deg, not both", "turn_deg"))
        elif "turn" in motion:
            turn = _scale_map(motion, "turn", 1.0, errors) or turn
        elif "turn_deg" in motion:
            turn = _scale_map(motion, "turn_deg", math.pi / 180, errors) or turn

    noise = doc.get("noise", YMap())
    noises = {
        "range": NoiseSpec("gaussian", 0.01),
        "advance": NoiseSpec("uniform", 0.004),
        "turn": NoiseSpec("uniform", 0.039),
    }
    if not isinstance(noise, YMap):
        errors.append(doc.at("noise").error("noise is {range:, advance:, turn:} each {type:, scale:}", "noise"))
    else:
        check_keys(noise, set(noises), errors)
        for key in noises:
            if key in noise:
                noises[key] = _parse_noise(noise[key], noise.at(key), key, errors)

    gs = doc.get("goal_sensor", YMap())
    ahead, behind, closer = math.radians(15.0), math.radians(135.0), 0.03
    if not isinstance(gs, YMap):
        errors.append(doc.at("goal_sensor").error("goal_sensor is {ahead_deg:, behind_deg:, closer_m:}", "goal_sensor"))
    else:
        check_keys(gs, {"ahead_deg", "behind_deg", "closer_m"}, errors)
        ahead = math.radians(_positive(gs, "ahead_deg", 15.0, errors))
        behind = math.radians(_positive(gs, "behind_deg", 135.0, errors))
        closer = _positive(gs, "closer_m", 0.03, errors)
        if not ahead < behind <= math.pi:
            errors.append(gs.where.error("need 0 < ahead_deg < behind_deg <= 180", "goal_sensor"))

    inputs = _parse_inputs(doc.get("inputs"), doc.at("inputs"), rays, step, errors)
    if "inputs" not in doc:
        errors.append(top.error("missing key: inputs", "inputs"))
    if errors:
        raise SpecErrors(errors)
    return Robot(
        name,
        diameter,
        rays,
        step,
        max_range,
        inputs,
        advance,
        turn,
        noises["range"],
        noises["advance"],
        noises["turn"],
        ahead,
        behind,
        closer,
        str(doc.get("notes", "") or ""),
        file,
    )


def _scale_map(doc: YMap, key: str, unit: float, errors: list[SpecError]) -> tuple[float, ...] | None:
    v = doc[key]
    if isinstance(v, list):
        given = [finite(x) for x in v]
        vals = [x for x in given if x is not None and math.isfinite(x) and x >= 0]
        if len(given) != 16 or len(vals) != 16:
            errors.append(doc.at(key).error("a calibration is 16 non-negative numbers, magnitude 0 to 15", key))
            return None
        if vals[0] != 0:
            errors.append(doc.at(key).error("magnitude 0 means no movement: the first entry must be 0", key))
            return None
        return tuple(x * unit for x in vals)
    x = finite(v)
    if x is None or not math.isfinite(x) or x <= 0:
        errors.append(doc.at(key).error("give the full-scale (magnitude 15) value or a list of 16", key))
        return None
    return tuple(x * unit * m / FULL_SCALE for m in range(16))


def _parse_noise(v: Any, at: Where, key: str, errors: list[SpecError]) -> NoiseSpec:
    if v in (None, "none", False):
        return NoiseSpec()
    if not isinstance(v, YMap) or v.get("type") not in NOISE_KINDS:
        errors.append(at.error("noise is {type: gaussian|uniform|none, scale: S}", key))
        return NoiseSpec()
    check_keys(v, {"type", "scale"}, errors)
    scale = finite(v.get("scale", 0.0))
    if scale is None or not math.isfinite(scale) or scale < 0:
        errors.append(v.at("scale").error("scale must be a non-negative number", "scale"))
        return NoiseSpec()
    return NoiseSpec(v["type"], scale)


def _parse_inputs(spec: Any, where: Where, rays: int, step: float, errors: list[SpecError]) -> tuple[Input, ...]:
    if spec is None:
        return ()
    if not isinstance(spec, YMap) or not spec:
        errors.append(
            where.error(
                "inputs maps a bit name to a region {region: [start, count], threshold: M}, "
                "or to goal_left, goal_right, at_goal, goal_closer",
                "inputs",
            )
        )
        return ()
    out = []
    for name, v in spec.items():
        at = spec.at(name)
        if not isinstance(name, str) or not name.isidentifier():
            errors.append(spec.key_at(name).error("input name must be an identifier", str(name)))
            continue
        if isinstance(v, str):
            if v not in INPUT_KINDS[1:]:
                errors.append(at.error("a virtual input is goal_left, goal_right, at_goal or goal_closer", name))
                continue
            out.append(Input(name, v))
            continue
        if not isinstance(v, YMap):
            errors.append(
                at.error("a region input is {region: [start, count] | degrees: [from, to], threshold: M}", name)
            )
            continue
        check_keys(v, {"region", "degrees", "threshold", "reduce"}, errors)
        if ("region" in v) == ("degrees" in v):
            errors.append(at.error("give exactly one of region: [start, count] or degrees: [from, to]", name))
            continue
        if "region" in v:
            r = v["region"]
            ok = isinstance(r, list) and len(r) == 2 and all(isinstance(x, int) and not isinstance(x, bool) for x in r)
            if not ok:
                errors.append(v.at("region").error("region is [start, count], two integers", name))
                continue
            start, count = r
        else:
            d = v["degrees"]
            nums = [finite(x) for x in d] if isinstance(d, list) and len(d) == 2 else None
            lo, hi = (nums[0], nums[1]) if nums is not None else (None, None)
            if lo is None or hi is None or lo >= hi:
                errors.append(v.at("degrees").error("degrees is [from, to] with from < to", name))
                continue
            centre = (rays - 1) / 2
            start = math.ceil(math.radians(lo) / step + centre - 1e-9)
            stop = math.floor(math.radians(hi) / step + centre + 1e-9)
            count = stop - start + 1
        if count < 1 or start < 0 or start + count > rays:
            errors.append(at.error(f"region [{start}, {count}] does not fit rays 0..{rays - 1}", name))
            continue
        thr = finite(v.get("threshold"))
        if thr is None or not math.isfinite(thr) or thr <= 0:
            errors.append(v.at("threshold").error("threshold must be a positive number of metres", name))
            continue
        red, q = _parse_reduce(v, name, errors)
        out.append(Input(name, "region", int(start), int(count), thr, red, q))
    return tuple(out)


def _parse_reduce(v: YMap, name: str, errors: list[SpecError]) -> tuple[str, float]:
    """``reduce: mean | min | {quantile: q}`` (default mean, the paper's S_a)."""
    r = v.get("reduce", "mean")
    if r in ("mean", "min"):
        return r, 0.0 if r == "min" else 0.5
    if isinstance(r, YMap) and set(r) == {"quantile"}:
        q = finite(r["quantile"])
        if q is not None and 0.0 <= q <= 1.0:
            return ("min", 0.0) if q == 0.0 else ("quantile", q)
        errors.append(r.at("quantile").error("quantile is a number from 0 to 1", name))
        return "mean", 0.5
    errors.append(v.at("reduce").error("reduce is mean, min or {quantile: q} with 0 <= q <= 1", name))
    return "mean", 0.5
