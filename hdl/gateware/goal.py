"""The goal front end: the robot's goal inputs (GL, GR, P, AT) from a distance and a bearing.

In the simulator the goal inputs come from the pose (``subsume.sim.laser``): ``goal_left``
and ``goal_right`` from the goal's bearing, ``at_goal`` from its distance, and
``goal_closer`` (P) from the distance and the best distance of the episode so far, the one
goal input with a memory. On a board they come from whatever localises the robot
(odometry, beacons, a camera), which gives a distance and a bearing to the goal. This
module is the hardware between those numbers and the stack's input bits:

* inputs ``distance`` (unsigned, :attr:`GoalFormat.distance_bits` bits, one count =
  :attr:`GoalFormat.lsb_m` metres, saturating) and ``bearing`` (two's complement,
  :attr:`GoalFormat.bearing_bits` bits, a full turn = 2**bits counts, positive = to the left);
* ``goal_left`` = bearing > ahead or abs(bearing) > behind; ``goal_right`` = bearing <
  -ahead or abs(bearing) > behind; ``at_goal`` = distance <= tolerance;
* ``goal_closer`` = distance + margin < best, where ``best`` is a register holding the
  smallest distance of the earlier ticks (all ones after reset, and P is 0 on the first
  tick after reset): reset the design at the start of every run.

All outputs are combinational from the inputs and ``best``; ``best`` takes ``min(best,
distance)`` at every clock edge, the edge at which the stack latches its inputs, so one
edge is one tick as in the simulator. :class:`GoalFrontEndModel` is the same in Python,
:class:`GoalCheck` the harness that proves the gateware equal to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from amaranth import Module, Signal
from amaranth.hdl import Assert
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

__all__ = ["GoalCheck", "GoalFormat", "GoalFrontEnd", "GoalFrontEndModel", "GOAL_OUTPUTS"]

GOAL_OUTPUTS = ("goal_left", "goal_right", "goal_closer", "at_goal")


@dataclass(frozen=True)
class GoalFormat:
    """The number formats of the two inputs and the thresholds, in input counts."""

    distance_bits: int = 12
    lsb_m: float = 0.001  # 1 mm a count: 4.095 m full scale
    bearing_bits: int = 10  # a full turn in 1024 counts (0.35 degrees)
    ahead: int = 43  # counts: 15 degrees
    behind: int = 384  # counts: 135 degrees
    margin: int = 30  # counts: P needs 3 cm of progress
    tolerance: int = 150  # counts: the goal's radius, 0.15 m

    def __post_init__(self) -> None:
        if not 2 <= self.distance_bits <= 32 or not 3 <= self.bearing_bits <= 32:
            raise ValueError("distance_bits in 2..32 and bearing_bits in 3..32")
        half = 1 << (self.bearing_bits - 1)
        if not 0 <= self.ahead < self.behind <= half:
            raise ValueError(f"need 0 <= ahead < behind <= {half} (half a turn)")
        top = (1 << self.distance_bits) - 1
        if not (0 <= self.margin <= top and 0 <= self.tolerance <= top) or self.lsb_m <= 0:
            raise ValueError("margin and tolerance are distance counts; lsb_m > 0")

    @classmethod
    def of(
        cls,
        *,
        ahead_rad: float,
        behind_rad: float,
        margin_m: float,
        tolerance_m: float,
        distance_bits: int = 12,
        lsb_m: float = 0.001,
        bearing_bits: int = 10,
    ) -> GoalFormat:
        """The format for a robot's goal sensor (angles in radians, distances in metres)."""
        turn = 1 << bearing_bits
        return cls(
            distance_bits=distance_bits,
            lsb_m=lsb_m,
            bearing_bits=bearing_bits,
            ahead=round(ahead_rad / (2 * math.pi) * turn),
            behind=round(behind_rad / (2 * math.pi) * turn),
            margin=round(margin_m / lsb_m),
            tolerance=round(tolerance_m / lsb_m),
        )

    def quantize(self, distance_m: float, bearing_rad: float) -> tuple[int, int]:
        """The input words for a distance (saturating) and a bearing (wrapped to half a turn)."""
        d = min(max(round(distance_m / self.lsb_m), 0), (1 << self.distance_bits) - 1)
        turn = 1 << self.bearing_bits
        b = round(bearing_rad / (2 * math.pi) * turn) % turn
        return d, b

    def signed(self, bearing: int) -> int:
        """A bearing word as a signed count."""
        half = 1 << (self.bearing_bits - 1)
        return bearing - (1 << self.bearing_bits) if bearing >= half else bearing


class GoalFrontEndModel:
    """The front end in Python, tick by tick: :meth:`step` gives the four bits, :meth:`reset` starts a run."""

    def __init__(self, fmt: GoalFormat):
        self.fmt = fmt
        self.reset()

    def reset(self) -> None:
        self.best = (1 << self.fmt.distance_bits) - 1
        self.seen = False

    def outputs(self, distance: int, bearing: int) -> dict[str, int]:
        """The bits for these inputs now (changes nothing)."""
        f = self.fmt
        b = f.signed(bearing)
        behind = abs(b) > f.behind
        return {
            "goal_left": int(b > f.ahead or behind),
            "goal_right": int(b < -f.ahead or behind),
            "goal_closer": int(self.seen and distance + f.margin < self.best),
            "at_goal": int(distance <= f.tolerance),
        }

    def step(self, distance: int, bearing: int) -> dict[str, int]:
        """The bits of this tick, then the clock edge."""
        out = self.outputs(distance, bearing)
        self.best = min(self.best, distance)
        self.seen = True
        return out


class GoalFrontEnd(wiring.Component):
    """The front end's gateware; see the module docstring. Ports: ``distance``, ``bearing`` in; the four bits out."""

    def __init__(self, fmt: GoalFormat):
        self.fmt = fmt
        super().__init__(
            {
                "distance": In(fmt.distance_bits),
                "bearing": In(fmt.bearing_bits),
                **{name: Out(1) for name in GOAL_OUTPUTS},
            }
        )
        self.best = Signal(fmt.distance_bits, init=(1 << fmt.distance_bits) - 1)
        self.seen = Signal()

    def elaborate(self, platform: object) -> Module:
        f = self.fmt
        m = Module()
        b = self.bearing.as_signed()
        behind = abs(b) > f.behind
        m.d.comb += [
            self.goal_left.eq((b > f.ahead) | behind),
            self.goal_right.eq((b < -f.ahead) | behind),
            # the sum is one bit wider than distance: it never wraps
            self.goal_closer.eq(self.seen & ((self.distance + f.margin) < self.best)),
            self.at_goal.eq(self.distance <= f.tolerance),
        ]
        m.d.sync += self.seen.eq(1)
        with m.If(self.distance < self.best):
            m.d.sync += self.best.eq(self.distance)
        return m


class GoalCheck(wiring.Component):
    """The gateware against the spec, for every input sequence and every reachable state.

    The spec keeps its own ``spec_best`` (the smallest distance since reset, all ones at
    reset) and ``spec_seen`` and states each output as the module docstring does (the
    bearing's magnitude as two comparisons, not ``abs``); the harness asserts the
    gateware's outputs and registers equal the spec's on every cycle.
    """

    def __init__(self, fmt: GoalFormat, hw: GoalFrontEnd | None = None):
        self.fmt = fmt
        self.hw = hw if hw is not None else GoalFrontEnd(fmt)
        super().__init__({"distance": In(fmt.distance_bits), "bearing": In(fmt.bearing_bits)})

    def elaborate(self, platform: object) -> Module:
        f = self.fmt
        m = Module()
        m.submodules.hw = hw = self.hw
        m.d.comb += [hw.distance.eq(self.distance), hw.bearing.eq(self.bearing)]
        spec_best = Signal(f.distance_bits, init=(1 << f.distance_bits) - 1)
        spec_seen = Signal()
        m.d.sync += spec_seen.eq(1)
        with m.If(self.distance < spec_best):
            m.d.sync += spec_best.eq(self.distance)
        signed = self.bearing.as_signed()
        left = (signed > f.ahead) | (signed > f.behind) | (signed < -f.behind)
        right = (signed < -f.ahead) | (signed > f.behind) | (signed < -f.behind)
        # from the first edge on (registers start at their init values, the reset is free)
        started = Signal(init=0)
        m.d.sync += started.eq(1)
        with m.If(started):
            m.d.comb += [
                Assert(hw.best == spec_best),
                Assert(hw.seen == spec_seen),
                Assert(hw.goal_left == left),
                Assert(hw.goal_right == right),
                Assert(hw.at_goal == (self.distance <= f.tolerance)),
                Assert(hw.goal_closer == (spec_seen & (self.distance + f.margin < spec_best))),
            ]
        return m
