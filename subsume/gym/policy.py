"""``StackPolicy(stack)``: a behaviour stack as a policy for the ``bits`` observation.

Each call steps the stack once on the observed input bits (``BatchMachine``, one stack
state per env) and returns its motor command as an action; no valid motor message is
``mag`` 0 (stand still), as in the simulator. Driving ``NavigateEnv`` from ``reset`` to the
end of the episode reproduces ``run_episodes`` for the same start and noise seed.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from subsume.sim.control import StackController
from subsume.sim.robot import Robot, load_robot
from subsume.stack import Stack

__all__ = ["StackPolicy"]


class StackPolicy:
    """``policy(obs) -> action`` for one env (obs (n_inputs,)) or a vector of ``n`` (obs (n, n_inputs)).

    The stack steps as the simulator's :class:`~subsume.sim.control.StackController` (it is one)."""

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
        assert isinstance(stack, Stack)
        self.stack, self.robot, self.n, self.action = stack, load_robot(robot), int(n), action
        self.controller = StackController(stack, tables)
        self.controller.bind(self.robot, self.n)
        self._rows = np.arange(self.n)

    def reset(self, mask: Any = None) -> None:
        """Every stack back to its reset state, or only those where ``mask`` is true."""
        assert self.controller.machine is not None
        self.controller.machine.reset(None if mask is None else np.asarray(mask, bool).reshape(self.n))

    def __call__(self, obs: Any) -> np.ndarray:
        bits = np.asarray(obs, dtype=np.int64)
        single = bits.ndim == 1
        bits = bits.reshape(self.n, -1)
        dirs, mags, valid = self.controller.act(self._rows, np.zeros((self.n, 3)), bits, 0)
        d = np.asarray(dirs, np.int64)
        m = np.where(valid, np.asarray(mags, np.int64), 0)
        a = d * 16 + m if self.action == "discrete" else np.stack([d, m], axis=1)
        return a[0] if single else a
