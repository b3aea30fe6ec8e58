"""Controllers: what decides each robot's motor command in the simulation loop.

A :class:`Controller` is told the episode's robots once (:meth:`~Controller.reset`) and
then, every tick, gives a command ``(dir, mag, valid)`` for each robot from its input bits
or its true pose (:meth:`~Controller.act`). Three kinds ship:

* :class:`StackController`: a behaviour stack (one ``BatchMachine`` state, and optionally
  one table, per robot), reading the sensor bits the stack declares;
* the potential fields of :mod:`subsume.sim.baselines`, which read the true pose and the
  world's segments;
* :class:`PolicyController`: any Python function of the input bits.

Every controller moves under the same motion model, noise draws and hit counting: a
comparison of two of them on the same starts and seeds is the controllers', not the dice's.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Protocol, runtime_checkable

import numpy as np

from subsume.engine import BatchMachine
from subsume.layer import unpack_fields
from subsume.sim.robot import Robot
from subsume.sim.world import World
from subsume.stack import Stack, motor_actuator
from subsume.yamlio import SpecError

__all__ = ["Command", "Controller", "PolicyController", "StackController", "as_controller", "require_motor"]

Command = tuple[np.ndarray, np.ndarray, np.ndarray]  # (dir, mag, valid), each (B,)


@runtime_checkable
class Controller(Protocol):
    """Decides B robots' motor commands, tick by tick."""

    @property
    def wants(self) -> Sequence[str]:
        """The robot inputs it reads, by name (may be empty): only those bits are sensed."""
        ...

    def reset(self, world: World, robot: Robot, starts: np.ndarray) -> None:
        """A new batch of episodes from ``starts`` (B, 3) in ``world``."""
        ...

    def act(self, rows: np.ndarray, poses: np.ndarray, bits: np.ndarray, tick: int) -> Command:
        """Commands over all B robots (only ``rows``, the robots still running, are read)."""
        ...

    def probes(self) -> dict[str, np.ndarray]:
        """Named (B,) arrays of its internal state after the last ``act`` (a recording keeps them)."""
        ...


def require_motor(stack: Stack) -> str:
    """The motor actuator the simulator drives (:func:`subsume.stack.motor_actuator`)."""
    motor = motor_actuator(stack)
    if motor is None:
        raise SpecError(f"stack {stack.name} has no motor actuator (type motor: dir[2] + mag[4])", stack.source)
    return motor


class StackController:
    """A behaviour stack as a controller: one stack state per robot, stepped on its sensor bits.

    ``tables`` goes to ``BatchMachine(stack, B, tables)`` (a (B, W) array gives each robot
    its own table for that layer). Every robot's stack steps every tick, including those
    already at the goal (their commands are not carried out)."""

    def __init__(self, stack: Stack, tables: Mapping[str, np.ndarray] | None = None):
        self.stack, self.tables = stack, tables
        self.motor = require_motor(stack)
        self.fields = stack.actuators[self.motor]
        self.sensors = list(stack.sensors)
        self.machine: BatchMachine | None = None
        self.columns: list[int] = []

    @property
    def wants(self) -> Sequence[str]:
        return self.sensors

    def reset(self, world: World, robot: Robot, starts: np.ndarray) -> None:
        self.bind(robot, len(starts))

    def bind(self, robot: Robot, n: int) -> None:
        """Fresh stack states for ``n`` robots of ``robot`` (its input columns checked)."""
        self.columns = robot.input_columns(self.stack)
        self.machine = BatchMachine(self.stack, n, self.tables)

    def act(self, rows: np.ndarray, poses: np.ndarray, bits: np.ndarray, tick: int) -> Command:
        assert self.machine is not None, "reset() first"
        out = self.machine.step({n: bits[:, c] for n, c in zip(self.sensors, self.columns)})[self.motor]
        f = unpack_fields(self.fields, out.data)
        return f["dir"], f["mag"], out.valid

    def probes(self) -> dict[str, np.ndarray]:
        """``state/<layer>``, ``data/<layer>``, ``valid/<layer>`` for each layer, ``won/<node>`` for each node."""
        m = self.machine
        if m is None:
            return {}
        out: dict[str, np.ndarray] = {}
        for n in self.stack.layers:
            out[f"state/{n}"], out[f"data/{n}"], out[f"valid/{n}"] = m.state[n], m.data[n], m.valid[n]
        for n in self.stack.nodes:
            out[f"won/{n}"] = m.won[n]
        return out

    def probe_names(self) -> list[str]:
        """The names :meth:`probes` gives, known before the first ``act``."""
        names = [f"{k}/{n}" for n in self.stack.layers for k in ("state", "data", "valid")]
        return names + [f"won/{n}" for n in self.stack.nodes]


class PolicyController:
    """A Python function as a controller: ``policy(bits) -> (dir, mag, valid)`` for the running robots.

    ``bits`` is (len(rows), len(wants)), the wanted inputs of the robots still running, in
    ``wants``' order; the policy returns one command per row (``valid`` may be omitted: a
    pair ``(dir, mag)`` is always valid)."""

    def __init__(self, policy: Callable[[np.ndarray], tuple[np.ndarray, ...]], wants: Sequence[str]):
        self.policy, self._wants = policy, list(wants)
        self.columns: list[int] = []
        self.command: Command = (np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, bool))

    @property
    def wants(self) -> Sequence[str]:
        return self._wants

    def reset(self, world: World, robot: Robot, starts: np.ndarray) -> None:
        self.columns = [robot.input_names.index(n) for n in self._wants]
        n = len(starts)
        self.command = (np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, bool))

    def act(self, rows: np.ndarray, poses: np.ndarray, bits: np.ndarray, tick: int) -> Command:
        out = self.policy(bits[np.ix_(rows, np.asarray(self.columns, np.int64))])
        d, m, v = self.command
        d[rows], m[rows] = out[0], out[1]
        v[rows] = out[2] if len(out) > 2 else True
        return self.command

    def probes(self) -> dict[str, np.ndarray]:
        return {}


def as_controller(controller: Controller | Stack) -> Controller:
    """A stack as its :class:`StackController`; a controller as it is."""
    return StackController(controller) if isinstance(controller, Stack) else controller
