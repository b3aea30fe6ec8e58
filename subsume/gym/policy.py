"""``StackPolicy(stack)``: a behaviour stack as a policy for the ``bits`` observation.

Each call steps the stack once on the observed input bits (``BatchMachine``, one stack
state per env) and returns its motor command as an action; no valid motor message is
``mag`` 0 (stand still), as in the simulator. Driving ``NavigateEnv`` from ``reset`` to the
end of the episode reproduces ``run_episodes`` for the same start and noise seed.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from subsume.engine import BatchMachine
from subsume.layer import unpack_fields
from subsume.sim.control import require_motor
from subsume.sim.robot import Robot, load_robot
from subsume.stack import Stack

__all__ = ["StackPolicy"]


class StackPolicy:
    """``policy(obs) -> action`` for one env (obs (n_inputs,)) or a vector of ``n`` (obs (n, n_inputs))."""

    def __init__(
        self,
        stack: Stack | str,
        robot: Robot | str | None = "paper",
        n: int = 1,
        action: str = "multidiscrete",
        tables: dict[str, np.ndarray] | None = None,
    ):
        if isinstance(stack, str) or hasattr(stack, "__fspath__"):
            from subsume.stack_spec import load_stack

            stack = load_stack(stack)
        if action not in ("multidiscrete", "discrete"):
            raise ValueError(f"action must be 'multidiscrete' or 'discrete', not {action!r}")
        self.stack, self.robot, self.n, self.action = stack, load_robot(robot), int(n), action
        self.cols = self.robot.input_columns(stack)
        self.motor = require_motor(stack)
        self.fields = stack.actuators[self.motor]
        self.machine = BatchMachine(stack, self.n, tables)
        self.sensors = list(stack.sensors)

    def reset(self, mask: Any = None) -> None:
        """Every stack back to its reset state, or only those where ``mask`` is true."""
        self.machine.reset(None if mask is None else np.asarray(mask, bool).reshape(self.n))

    def __call__(self, obs: Any) -> np.ndarray:
        bits = np.asarray(obs, dtype=np.int64)
        single = bits.ndim == 1
        bits = bits.reshape(self.n, -1)
        out = self.machine.step({s: bits[:, c] for s, c in zip(self.sensors, self.cols)})[self.motor]
        f = unpack_fields(self.fields, out.data)
        d = np.asarray(f["dir"], np.int64)
        m = np.where(out.valid, np.asarray(f["mag"], np.int64), 0)
        a = d * 16 + m if self.action == "discrete" else np.stack([d, m], axis=1)
        return a[0] if single else a
