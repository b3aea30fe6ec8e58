"""A robot model as data: its body, laser, inputs, motion scale and noise (see :mod:`subsume.sim.robot`).

:mod:`subsume.sim.robot` reads these from robot files and presets; everything that senses or
moves a robot reads these records only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from subsume.sim.noise import NOISE_KINDS
from subsume.yamlio import SpecError, SpecErrors

__all__ = [
    "AT_GOAL",
    "FULL_SCALE",
    "GOAL_CLOSER",
    "GOAL_LEFT",
    "GOAL_RIGHT",
    "INPUT_KINDS",
    "REDUCTIONS",
    "REGION",
    "Input",
    "NoiseSpec",
    "Robot",
]

INPUT_KINDS = ("region", "goal_left", "goal_right", "at_goal", "goal_closer")
REDUCTIONS = ("mean", "min", "quantile")
REGION, GOAL_LEFT, GOAL_RIGHT, AT_GOAL, GOAL_CLOSER = range(5)
FULL_SCALE = 15


@dataclass(frozen=True)
class NoiseSpec:
    kind: str = "none"  # none | gaussian | uniform
    scale: float = 0.0  # sigma, or half-width of the uniform

    @property
    def code(self) -> int:
        return NOISE_KINDS.index(self.kind) if self.scale > 0 else 0


@dataclass(frozen=True)
class Input:
    name: str
    kind: str  # one of INPUT_KINDS
    start: int = 0  # region: first ray index
    count: int = 0  # region: number of rays
    threshold: float = 0.0  # region: bit = reduced range < threshold (m)
    reduce: str = "mean"  # region: mean (the paper's S_a), min, or quantile
    q: float = 0.5  # region: the quantile when reduce == "quantile" (min = quantile 0)

    @property
    def reduction(self) -> str:
        return f"quantile {self.q:g}" if self.reduce == "quantile" else self.reduce


@dataclass(frozen=True)
class Robot:
    name: str
    diameter: float = 0.10
    rays: int = 682
    ray_step: float = 2 * math.pi / 1024
    max_range: float = 4.0
    inputs: tuple[Input, ...] = ()
    advance: tuple[float, ...] = tuple(0.10 * m / FULL_SCALE for m in range(16))
    turn: tuple[float, ...] = tuple(math.pi / 2 * m / FULL_SCALE for m in range(16))
    range_noise: NoiseSpec = NoiseSpec("gaussian", 0.01)
    advance_noise: NoiseSpec = NoiseSpec("uniform", 0.004)
    turn_noise: NoiseSpec = NoiseSpec("uniform", 0.039)
    goal_ahead: float = math.radians(15.0)
    goal_behind: float = math.radians(135.0)
    goal_closer: float = 0.03  # m: goal_closer is 1 this much nearer than the best distance so far
    notes: str = field(default="", compare=False)
    source: str | None = field(default=None, compare=False)

    @property
    def radius(self) -> float:
        return self.diameter / 2

    @property
    def input_names(self) -> list[str]:
        return [i.name for i in self.inputs]

    def ray_angles(self) -> np.ndarray:
        """Angle of each ray from the heading (rad); ray 0 is the rightmost."""
        return (np.arange(self.rays) - (self.rays - 1) / 2) * self.ray_step

    @property
    def span_deg(self) -> float:
        return math.degrees(self.rays * self.ray_step)

    def input(self, name: str) -> Input:
        for i in self.inputs:
            if i.name == name:
                return i
        raise KeyError(name)

    def input_columns(self, stack: Any) -> list[int]:
        """Column of each of the stack's sensors in this robot's input bits, in the stack's order.

        Raises SpecError when the stack wants a sensor the robot lacks or one wider than a bit.
        """
        names = self.input_names
        cols, errors = [], []
        for s, width in stack.sensors.items():
            if s not in names:
                errors.append(
                    SpecError(
                        f"stack sensor {s} is not an input of robot {self.name} (it has {', '.join(names)})",
                        stack.source,
                        key=s,
                    )
                )
            elif width != 1:
                errors.append(
                    SpecError(
                        f"stack sensor {s} is {width} bits; robot {self.name}'s inputs are 1 bit", stack.source, key=s
                    )
                )
            else:
                cols.append(names.index(s))
        if errors:
            raise SpecErrors(errors)
        return cols

    def describe(self) -> str:
        lines = [
            f"robot {self.name}: diameter {self.diameter:g} m, laser {self.rays} rays x "
            f"{math.degrees(self.ray_step):.7g} deg = {self.span_deg:.1f} deg, max range {self.max_range:g} m"
        ]
        a = self.ray_angles()
        for i in self.inputs:
            if i.kind == "region":
                lo, hi = math.degrees(a[i.start]), math.degrees(a[i.start + i.count - 1])
                lines.append(
                    f"  {i.name}: {i.reduction} of rays {i.start}..{i.start + i.count - 1} ({lo:+.1f}..{hi:+.1f} deg)"
                    f" < {i.threshold:g} m"
                )
            elif i.kind == "goal_closer":
                lines.append(f"  {i.name}: goal_closer (by more than {self.goal_closer:g} m)")
            else:
                lines.append(f"  {i.name}: {i.kind}")
        lines.append(f"  magnitude 15: advance {self.advance[15]:g} m, turn {math.degrees(self.turn[15]):g} deg")
        lines.append(
            f"  noise: range {self.range_noise.kind} {self.range_noise.scale:g}, advance "
            f"{self.advance_noise.kind} {self.advance_noise.scale:g}, turn {self.turn_noise.kind} "
            f"{self.turn_noise.scale:g}"
        )
        return "\n".join(lines)
