"""examples/navigate: its files load on the nav robot, and layers/follow.yaml is what make_follow.py's rule writes."""

from __future__ import annotations

import importlib.util
import itertools

import numpy as np
import pytest
from support.genetics_helpers import ROOT

from subsume.layer_spec import build_layer, load_layer
from subsume.sim.robot import resolve_robot
from subsume.stack_spec import load_stack

NAV = ROOT / "examples/navigate"


def _make_follow():
    spec = importlib.util.spec_from_file_location("make_follow", NAV / "make_follow.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize(
    "name", ["seek.yaml", "avoid.yaml", "avoid_over_seek.yaml", "stack.yaml", "stack_evolved.yaml"]
)
@pytest.mark.slow
def test_stacks_load_on_their_robot(name):
    stack = load_stack(NAV / name)
    robot = resolve_robot(stack=stack)[0]
    assert robot.name == "nav"
    assert len(robot.input_columns(stack)) == len(stack.sensors)


@pytest.mark.slow
def test_follow_yaml_is_the_rule():
    mf = _make_follow()
    committed = load_layer(NAV / "layers/follow.yaml")
    assert np.array_equal(np.asarray(build_layer(mf.layer_doc()).words), np.asarray(committed.words))


def test_rule_leaves_the_wall_only_on_progress_with_the_way_clear():
    mf = _make_follow()
    for state, bits in itertools.product(range(1, 5), itertools.product((0, 1), repeat=len(mf.INPUTS))):
        v = dict(zip(mf.INPUTS, bits))
        nxt, _, _, valid = mf.rule(state, v)
        clear = not (v["F"] or v["FC"])
        assert (nxt == 0) == (bool(v["P"]) and clear)  # leaves exactly then
        assert valid == (nxt != 0)  # and speaks whenever it follows
    # free: silent until something is ahead, then it takes a wall
    for bits in itertools.product((0, 1), repeat=len(mf.INPUTS)):
        v = dict(zip(mf.INPUTS, bits))
        nxt, _, _, valid = mf.rule(0, v)
        assert valid == bool(v["F"] or v["FC"]) and (nxt != 0) == valid
