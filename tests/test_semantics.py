"""Suppress and inhibit, tick by tick, against traces computed by hand.

Each "gate" layer below has one state and echoes a sensor bit as a valid message:
whatever the sensor is at tick t, the layer's message is valid at tick t (the table
word is latched at the clock edge of the same step). So a trace of sensor bits is a
trace of which layers speak, and the expected outputs follow from the rules alone:

- suppress S(T): out = by if by is valid; otherwise nothing for T ticks after by's
  last valid message; otherwise in.
- inhibit I(T): out = nothing while by is valid or was within the last T ticks; else in.
"""

import numpy as np
import pytest

from subsume import BatchMachine, Machine, loads_stack


def gate(value: int, port: str = "e") -> str:
    return f"""{{states: 1, inputs: [{port}], valid: stored, outputs: {{x: 2}},
      table: {{0: {{"0": {{next: 0, x: 0, valid: false}}, "1": {{next: 0, x: {value}}}}}}}}}"""


def run(stack_text: str, streams: dict[str, str]) -> list[int | None]:
    """Step the stack through the sensor bit strings; return out.x per tick (None = no message)."""
    stack = loads_stack(stack_text)
    ticks = len(next(iter(streams.values())))
    single = Machine(stack)
    batch = BatchMachine(stack, 2)
    trace = []
    for t in range(ticks):
        bits = {n: int(s[t]) for n, s in streams.items()}
        m = single.step(bits)["out"]
        b = batch.step({n: np.array([v, v]) for n, v in bits.items()})["out"]
        assert (bool(b.valid[0]), int(b.data[0])) == (m.valid, m.data)  # both engines, every tick
        trace.append(m.data if m.valid else None)
    return trace


def suppress_stack(hold: int) -> str:
    return f"""
sensors: {{A: 1, B: 1}}
actuators: {{out: {{x: 2}}}}
layers:
  sub: {gate(2)}
  dom: {gate(1)}
nodes:
  s: {{type: suppress, hold: {hold}}}
wires: [B -> sub.e, A -> dom.e, sub -> s.in, dom -> s.by, s -> out]
"""


_ = None
A = "1000100001000"
B = "1111111111110"


@pytest.mark.parametrize(
    "hold, expected",
    [
        # tick:   0  1  2  3  4  5  6  7  8  9 10 11 12
        (0, [1, 2, 2, 2, 1, 2, 2, 2, 2, 1, 2, 2, _]),
        (1, [1, _, 2, 2, 1, _, 2, 2, 2, 1, _, 2, _]),
        (3, [1, _, _, _, 1, _, _, _, 2, 1, _, _, _]),
    ],
)
def test_suppressor_hold(hold, expected):
    assert run(suppress_stack(hold), {"A": A, "B": B}) == expected


def test_suppressor_passes_dominant_even_while_holding():
    # by speaks again inside the hold window: it wins at once and the window restarts
    assert run(suppress_stack(3), {"A": "10100000", "B": "11111111"}) == [1, _, 1, _, _, _, 2, 2]


def test_suppressor_chain_of_three_layers():
    text = f"""
sensors: {{A0: 1, A1: 1, A2: 1}}
actuators: {{out: {{x: 2}}}}
layers:
  l0: {gate(1)}
  l1: {gate(2)}
  l2: {gate(3)}
nodes:
  s1: {{type: suppress, hold: 1}}
  s2: {{type: suppress, hold: 2}}
wires: [A0 -> l0.e, A1 -> l1.e, A2 -> l2.e, l0 -> s1.in, l1 -> s1.by, s1 -> s2.in, l2 -> s2.by, s2 -> out]
"""
    streams = {"A0": "1111111111", "A1": "0110001000", "A2": "0000100000"}
    # l1 wins at 1-2, holds l0 off at 3; l2 wins at 4 and holds everything off at 5-6;
    # l1 at 6 is hidden by s2's hold, but s1's window still runs, so l0 only returns at 8
    assert run(text, streams) == [1, 2, 2, _, 3, _, _, _, 1, 1]


def test_inhibitor_on_a_layer_input():
    text = f"""
sensors: {{A: 1, B: 1}}
actuators: {{out: {{x: 2}}}}
layers:
  guard: {gate(1)}
  echo: {gate(2)}
nodes:
  i: {{type: inhibit, hold: 1}}
wires: [A -> guard.e, B -> i.in, guard -> i.by, i -> echo.e, echo -> out]
"""
    # guard's message of tick t reaches the inhibitor before the edge of tick t+1, so
    # echo goes silent at t+1 and, with hold 1, at t+2 too
    streams = {"A": "1000100000", "B": "1111111101"}
    assert run(text, streams) == [2, _, _, 2, 2, _, _, 2, _, 2]


def test_inhibitor_on_an_output_wire_with_hold_zero():
    text = f"""
sensors: {{A: 1, B: 1}}
actuators: {{out: {{x: 2}}}}
layers:
  stop: {gate(1)}
  go: {gate(3)}
nodes:
  i: {{type: inhibit, hold: 0}}
wires: [A -> stop.e, B -> go.e, go -> i.in, stop -> i.by, i -> out]
"""
    assert run(text, {"A": "0110010", "B": "1111111"}) == [3, _, _, 3, 3, _, 3]


def test_reset_state_is_silent_and_reset_restores_it():
    stack = loads_stack(suppress_stack(3))
    m = Machine(stack)
    m.step({"A": 1, "B": 1})
    m.step({"A": 0, "B": 1})
    assert m.count["s"] == 3 and m.state == {"sub": 0, "dom": 0}
    m.reset()
    assert m.count["s"] == 0 and all(not msg.valid for msg in m.out.values())


def test_layers_decide_in_one_tick_whatever_the_depth():
    # two layers side by side react to the same tick's sensors in that tick
    text = f"""
sensors: {{A: 1, B: 1}}
actuators: {{out: {{x: 2}}}}
layers:
  a: {gate(1)}
  b: {gate(2)}
nodes:
  s: {{type: suppress, hold: 0}}
wires: [A -> a.e, B -> b.e, b -> s.in, a -> s.by, s -> out]
"""
    assert run(text, {"A": "01", "B": "10"}) == [2, 1]
