"""Motor driver: a motor command (dir, mag) as PWM and direction pins for two wheels.

The paper's robot (§V) drives two wheels from the state machine's output word; its hard
part was "the setting of the PWM clocks ... that matched the distances" of the
simulator. Here a command runs both motors for ``durations[kind][mag]`` clock cycles
(linear by default: ``mag × unit`` — the magnitude→time map is the calibration), with
PWM of ``duty``/``period`` on both wheels and the direction pins set per command:

=========  ========  =========
dir        left_dir  right_dir
=========  ========  =========
forward    1         1          (1 = wheel turns forward)
left       0         1          (spin on the axis)
right      1         0
backward   0         0
=========  ========  =========

Cycle behaviour (identical in :class:`MotorDriver` and :class:`MotorDriverModel`): on a
clock edge where ``start`` is high and the driver is idle, a valid command with ``mag >
0`` is latched and the driver is busy for its duration; any other command, or ``start``
while busy, is ignored. All outputs are functions of the registers (after the edge).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amaranth import Array, Const, Module, Mux, Signal
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

MOVE_DIRS = (0, 3)  # forward, backward: translation; 1, 2 turn on the axis
LEFT_DIR = (1, 0, 1, 0)  # left wheel forward for dir forward, left, right, backward
RIGHT_DIR = (1, 1, 0, 0)


def linear_durations(unit: int) -> tuple[int, ...]:
    """Cycles for mag 0..15 with a linear scale: 15 = full scale."""
    return tuple(m * unit for m in range(16))


@dataclass(frozen=True)
class MotorParams:
    """Timing of the driver; ``move``/``turn`` are 16 cycle counts indexed by mag."""

    move: tuple[int, ...] = field(default_factory=lambda: linear_durations(16))
    turn: tuple[int, ...] = field(default_factory=lambda: linear_durations(8))
    period: int = 8  # PWM period in cycles
    duty: int = 6  # cycles high per period

    def __post_init__(self) -> None:
        for name in ("move", "turn"):
            table = getattr(self, name)
            if len(table) != 16 or any(int(c) < 0 for c in table):
                raise ValueError(f"{name} needs 16 non-negative cycle counts (one per magnitude)")
        if not 1 <= self.duty <= self.period:
            raise ValueError("duty must be 1..period")

    @classmethod
    def for_clock(
        cls, clk_hz: float, full_move_s: float = 1.0, full_turn_s: float = 0.5, pwm_hz: float = 20e3, duty: float = 0.75
    ) -> MotorParams:
        """Linear timing for a real clock: full-scale move/turn take the given seconds."""
        period = max(2, round(clk_hz / pwm_hz))
        return cls(
            linear_durations(round(clk_hz * full_move_s / 15)),
            linear_durations(round(clk_hz * full_turn_s / 15)),
            period,
            max(1, min(period, round(period * duty))),
        )

    @property
    def max_cycles(self) -> int:
        return max(max(self.move), max(self.turn))


class MotorDriver(wiring.Component):
    """(dir, mag, valid) + ``start`` in; ``left_pwm``, ``left_dir``, ``right_pwm``,
    ``right_dir`` and ``busy`` out."""

    def __init__(self, params: MotorParams = MotorParams()):
        self.params = params
        super().__init__(
            {
                "dir": In(2),
                "mag": In(4),
                "valid": In(1),
                "start": In(1),
                "left_pwm": Out(1),
                "left_dir": Out(1),
                "right_pwm": Out(1),
                "right_dir": Out(1),
                "busy": Out(1),
            }
        )

    def elaborate(self, platform) -> Module:
        p = self.params
        m = Module()
        remaining = Signal(range(p.max_cycles + 1))
        phase = Signal(range(p.period))
        cmd_dir = Signal(2)
        move = Array(Const(c, remaining.shape()) for c in p.move)
        turn = Array(Const(c, remaining.shape()) for c in p.turn)
        duration = Signal.like(remaining)
        is_move = (self.dir == 0) | (self.dir == 3)
        m.d.comb += duration.eq(Mux(is_move, move[self.mag], turn[self.mag]))
        with m.If(self.busy):
            m.d.sync += [remaining.eq(remaining - 1), phase.eq(Mux(phase == p.period - 1, 0, phase + 1))]
            with m.If(remaining == 1):
                m.d.sync += self.busy.eq(0)
        with m.Elif(self.start & self.valid & (duration != 0)):
            m.d.sync += [remaining.eq(duration), cmd_dir.eq(self.dir), phase.eq(0), self.busy.eq(1)]
        on = self.busy & (phase < p.duty)
        m.d.comb += [
            self.left_pwm.eq(on),
            self.right_pwm.eq(on),
            self.left_dir.eq(self.busy & Array(Const(b, 1) for b in LEFT_DIR)[cmd_dir]),
            self.right_dir.eq(self.busy & Array(Const(b, 1) for b in RIGHT_DIR)[cmd_dir]),
        ]
        return m


class MotorDriverModel:
    """The same driver in plain Python, one :meth:`step` per clock edge."""

    def __init__(self, params: MotorParams = MotorParams()):
        self.params = params
        self.reset()

    def reset(self) -> None:
        self.busy, self.remaining, self.phase, self.cmd_dir = False, 0, 0, 0

    def step(self, dir: int, mag: int, valid: bool, start: bool) -> dict[str, int]:
        p = self.params
        if self.busy:
            self.remaining -= 1
            self.phase = 0 if self.phase == p.period - 1 else self.phase + 1
            if self.remaining == 0:
                self.busy = False
        elif start and valid:
            duration = (p.move if dir in MOVE_DIRS else p.turn)[mag]
            if duration:
                self.remaining, self.cmd_dir, self.phase, self.busy = duration, dir, 0, True
        return self.pins()

    def pins(self) -> dict[str, int]:
        on = int(self.busy and self.phase < self.params.duty)
        return {
            "left_pwm": on,
            "right_pwm": on,
            "left_dir": int(self.busy and LEFT_DIR[self.cmd_dir]),
            "right_dir": int(self.busy and RIGHT_DIR[self.cmd_dir]),
            "busy": int(self.busy),
        }
