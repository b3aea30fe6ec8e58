"""A stack on a real board (iCEBreaker): sensor pins in, motor pins out, one decision per command.

Pins (iCEBreaker PMOD connectors, pin numbers as printed on the connector):

* sensors, in declaration order, bit by bit (MSB first): PMOD1A 1-4, 7-10, then PMOD2
  1-4, 7-10; each input passes a two-flip-flop synchronizer;
* with the motor driver (default): PMOD1B 1 ``left_pwm``, 2 ``left_dir``, 3 ``right_pwm``,
  4 ``right_dir``; without it, the motor actuator's fields and valid bit on PMOD1B;
* other actuators' ports on the PMOD pins left over; the green LED shows the motor
  message's valid bit, the red LED that the driver is busy.
* with ``rom="ram"``: the table loader (:mod:`subsume.hdl.gateware.loader`) on the board's UART
  (the FTDI's second channel): ``subsume load STACK --port /dev/ttyUSB1`` then writes new
  tables into the running design; the stack and the driver are held in reset meanwhile.

The stack steps on a clock enable, not on every 12 MHz cycle: one decision per
``1/decision_hz`` seconds (10 Hz = the paper's laser scan rate), and never while the
driver still executes the previous command — as on the paper's robot, where one state
machine clock is one motor command. The command the stack shows after a decision edge
is handed to the driver on the next cycle.
"""

from __future__ import annotations

from amaranth import (
    Cat,
    Elaboratable,
    EnableInserter,
    Module,
    ResetSignal,
    Signal,
    Value,
)
from amaranth.build import Attrs, Pins, Resource
from amaranth.lib import io, wiring
from amaranth.lib.cdc import FFSynchronizer
from amaranth.lib.wiring import In, Out

from subsume.engine import Machine
from subsume.hdl.gateware.motor import MotorDriver, MotorDriverModel, MotorParams
from subsume.hdl.gateware.top import StackTop, actuator_ports
from subsume.layer import unpack_fields
from subsume.stack import Stack, motor_actuator
from subsume.yamlio import SpecError

MOTOR_PINS = ("left_pwm", "left_dir", "right_pwm", "right_dir")

SENSOR_PINS = [(0, p) for p in (1, 2, 3, 4, 7, 8, 9, 10)] + [(2, p) for p in (1, 2, 3, 4, 7, 8, 9, 10)]
OUTPUT_PINS = [(1, p) for p in (1, 2, 3, 4, 7, 8, 9, 10)]
IO = Attrs(IO_STANDARD="SB_LVCMOS")


class BoardTop(Elaboratable):
    def __init__(
        self,
        stack: Stack,
        *,
        platform_clk_hz: float = 12e6,
        motor: bool = True,
        rom: str = "bram",
        decision_hz: float = 10.0,
        params: MotorParams | None = None,
        baud: int = 115200,
    ):
        self.stack = stack
        self.motor = motor
        self.params = params or MotorParams.for_clock(platform_clk_hz)
        self.period = max(1, round(platform_clk_hz / decision_hz))
        self.motor_actuator = motor_actuator_of(stack, motor)
        self.paced = PacedStack(
            stack, period=self.period, params=self.params, motor=motor, rom="bram" if rom == "ram" else rom
        )
        # --rom ram: the paced stack (driver included) behind the table loader on the UART
        self.loadable = None
        if rom == "ram":
            from subsume.hdl.gateware.loader import Loadable, divisor_for
            from subsume.hdl.host.protocol import geometry_of

            try:
                geometry = geometry_of(stack)
            except ValueError as exc:
                raise SpecError(str(exc), stack.source) from None
            self.loadable = Loadable(
                self.paced, list(self.paced.top.layer_hw.values()), geometry, divisor=divisor_for(platform_clk_hz, baud)
            )
        bits = sum(stack.sensors.values())
        if bits > len(SENSOR_PINS):
            raise SpecError(f"{bits} sensor bits do not fit the board's {len(SENSOR_PINS)} input pins", stack.source)
        # plan the pins once, so the summary can list them
        self.pin_map: dict[str, str] = {}
        free_in = list(SENSOR_PINS)
        self._sensor_pins = {}
        for s, w in stack.sensors.items():
            self._sensor_pins[s] = [free_in.pop(0) for _ in range(w)]
            self.pin_map[s] = " ".join(f"PMOD{_name(c)}.{p}" for c, p in self._sensor_pins[s])
        free_out = list(OUTPUT_PINS) + free_in  # PMOD2 pins no sensor took are outputs
        self._out_pins: dict[str, list[tuple[int, int]]] = {}
        ports = actuator_ports(stack)
        names: list[tuple[str, int]] = []
        if motor:
            names += [(n, 1) for n in MOTOR_PINS]
        for a, fs in stack.actuators.items():
            if motor and a == self.motor_actuator:
                continue
            names += [(p, w) for p, w in zip(ports[a], [f.width for f in fs] + [1])]
        for n, w in names:
            if len(free_out) < w:
                raise SpecError(f"the actuator ports do not fit the board's free pins (at {n})", stack.source)
            self._out_pins[n] = [free_out.pop(0) for _ in range(w)]
            self.pin_map[n] = " ".join(f"PMOD{_name(c)}.{p}" for c, p in self._out_pins[n])
        self.pin_map["led_g"] = f"{self.motor_actuator}_valid" if self.motor_actuator else "-"
        self.pin_map["led_r"] = "motor driver busy" if motor else "-"
        if rom == "ram":
            self.pin_map["uart"] = f"table loader, {baud} baud 8N1 on the FTDI UART (rx pin 6, tx pin 9)"

    def elaborate(self, platform) -> Module:
        m = Module()
        sensed = {s: Signal(w, name=f"sensed_{s}") for s, w in self.stack.sensors.items()}
        # one resource per bit, so a multi-bit port may span two connectors
        for s, pins in self._sensor_pins.items():
            bits = _pmod_bits(m, platform, f"sensor_{s}", f"pin_{s}", pins, "i")
            m.submodules[f"sync_{s}"] = FFSynchronizer(bits, sensed[s])
        outs = {n: _pmod_bits(m, platform, f"out_{n}", f"pin_{n}", pins, "o") for n, pins in self._out_pins.items()}
        m.submodules.paced = paced = self.loadable or self.paced
        if self.loadable is not None:
            uart = platform.request("uart", 0, dir="-")
            m.submodules.uart_rx = rx = io.Buffer("i", uart.rx)
            m.submodules.uart_tx = tx = io.Buffer("o", uart.tx)
            m.d.comb += [paced.uart_rx.eq(rx.i), tx.o.eq(paced.uart_tx)]
        for s in self.stack.sensors:
            m.d.comb += getattr(paced, s).eq(sensed[s])
        for n, o in outs.items():
            m.d.comb += o.eq(getattr(paced, n))
        a = self.motor_actuator
        busy = paced.busy
        m.submodules.led_g = led_g = io.Buffer("o", platform.request("led_g", 0, dir="-"))
        m.submodules.led_r = led_r = io.Buffer("o", platform.request("led_r", 0, dir="-"))
        if a is not None:
            m.d.comb += led_g.o.eq(getattr(paced, f"{a}_valid"))
        m.d.comb += led_r.o.eq(busy)
        return m


def motor_actuator_of(stack: Stack, motor: bool) -> str | None:
    found = motor_actuator(stack)
    if motor and found is None:
        raise SpecError("--board with the motor driver needs an actuator of type motor (dir[2] + mag[4])", stack.source)
    return found


class PacedStack(wiring.Component):
    """The stack stepped on a clock enable: one decision per ``period`` cycles, never while
    the motor driver is busy; the command is handed to the driver one cycle after the
    decision edge. Ports: the top's, plus (with ``motor``) the four motor pins, and
    ``busy`` and ``tick`` (the enable) for observation."""

    def __init__(self, stack: Stack, *, period: int, params: MotorParams, motor: bool = True, rom: str = "bram"):
        self.stack, self.period, self.params, self.motor = stack, max(1, int(period)), params, motor
        self.motor_actuator = motor_actuator_of(stack, motor)
        self.top = StackTop(stack, rom=rom)
        members = dict(self.top.signature.members)
        if motor:
            members.update({n: Out(1) for n in MOTOR_PINS})
        members.update(busy=Out(1), tick=Out(1))
        super().__init__(members)

    def elaborate(self, platform) -> Module:
        m = Module()
        top = self.top
        # enabled in reset too, so a reset always reaches the layers (a BRAM layer is reset
        # through its read port, which the enable gates)
        m.submodules.stack = EnableInserter(self.tick | ResetSignal())(top)
        for name, member in top.signature.members.items():
            if member.flow == In:
                m.d.comb += getattr(top, name).eq(getattr(self, name))
            else:
                m.d.comb += getattr(self, name).eq(getattr(top, name))
        gap = Signal(range(self.period + 1))
        pending = Signal()
        m.d.comb += self.tick.eq((gap == 0) & ~self.busy & ~pending)
        m.d.sync += pending.eq(self.tick)
        with m.If(self.tick):
            m.d.sync += gap.eq(self.period - 1)
        with m.Elif(gap != 0):
            m.d.sync += gap.eq(gap - 1)
        if self.motor:
            a = self.motor_actuator
            m.submodules.driver = drv = MotorDriver(self.params)
            m.d.comb += [
                drv.dir.eq(getattr(top, f"{a}_dir")),
                drv.mag.eq(getattr(top, f"{a}_mag")),
                drv.valid.eq(getattr(top, f"{a}_valid")),
                drv.start.eq(pending),
                self.busy.eq(drv.busy),
            ]
            for n in MOTOR_PINS:
                m.d.comb += getattr(self, n).eq(getattr(drv, n))
        return m


class PacedStackModel:
    """:class:`PacedStack` in plain Python (Machine + MotorDriverModel), one step per clock cycle."""

    def __init__(self, stack: Stack, *, period: int, params: MotorParams, motor: bool = True):
        self.stack, self.period, self.motor = stack, max(1, int(period)), motor
        self.motor_actuator = motor_actuator_of(stack, motor)
        self.machine = Machine(stack)
        self.driver = MotorDriverModel(params)
        self.gap, self.pending = 0, False
        self.decisions = 0

    def step(self, sensors: dict[str, int]) -> dict[str, int]:
        """One clock edge; returns the ports after it (motor pins, busy, the actuator ports)."""
        tick = self.gap == 0 and not self.driver.busy and not self.pending
        if self.motor:
            a = self.motor_actuator
            assert a is not None  # motor_actuator_of refused a stack without one
            # what the driver sees before the edge: the stack's outputs on its current registers
            before = self.machine.network(sensors)[self.stack.driver(a)]
            cmd = unpack_fields(self.stack.actuators[a], before.data)
            self.driver.step(cmd["dir"], cmd["mag"], bool(before.valid), self.pending)
        if tick:
            self.machine.step(sensors)
            self.decisions += 1
        self.pending = tick
        self.gap = self.period - 1 if tick else max(self.gap - 1, 0)
        out = dict(self.driver.pins()) if self.motor else {"busy": 0}
        msgs = self.machine.network(sensors)
        for act, fields in self.stack.actuators.items():
            msg = msgs[self.stack.driver(act)]
            for f, v in unpack_fields(fields, msg.data).items():
                out[f"{act}_{f}"] = int(v)
            out[f"{act}_valid"] = int(msg.valid)
        return out


def _name(conn: int) -> str:
    return {0: "1A", 1: "1B", 2: "2"}[conn]


def _pmod_bits(m: Module, platform, resource: str, submodule: str, pins, direction: str) -> Value:
    """One PMOD resource and buffer per bit (pins listed MSB first), joined into one value."""
    bits = []
    for i, (c, p) in enumerate(pins):
        platform.add_resources([Resource(resource, i, Pins(str(p), dir=direction, conn=("pmod", c)), IO)])
        m.submodules[f"{submodule}_{i}"] = buf = io.Buffer(direction, platform.request(resource, i, dir="-"))
        bits.append(buf.i if direction == "i" else buf.o)
    return Cat(*reversed(bits))
