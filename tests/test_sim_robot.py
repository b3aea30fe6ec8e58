"""Robot descriptions: presets, regions, the magnitude map, noise settings, stack matching."""

import math
from pathlib import Path

import pytest

from subsume import loads_stack
from subsume.sim.robot import load_robot, robot_for
from subsume.yamlio import SpecErrors

ROOT = Path(__file__).resolve().parent.parent


def test_paper_preset():
    r = load_robot("paper")
    assert r.input_names == ["LS", "RS", "FL", "FR", "L", "R", "GL", "GR", "AT"]
    assert r.diameter == 0.10 and r.rays == 682
    assert r.span_deg == pytest.approx(682 * 360 / 1024)
    a = r.ray_angles()
    assert a[0] < 0 < a[-1] and a[0] == pytest.approx(-a[-1])  # ray 0 rightmost
    ls, rs = r.input("LS"), r.input("RS")
    assert a[ls.start] > 0 and math.degrees(a[ls.start + ls.count - 1]) == pytest.approx(45, abs=0.5)
    assert a[rs.start + rs.count - 1] < 0 and math.degrees(a[rs.start]) == pytest.approx(-45, abs=0.5)
    assert r.input("L").start > 341 and r.input("R").start + r.input("R").count < 341
    # the paper: magnitude 15 = 10 cm or pi/2, linear by default
    assert r.advance[15] == pytest.approx(0.10) and r.turn[15] == pytest.approx(math.pi / 2)
    assert r.turn[3] == pytest.approx(3 / 15 * math.pi / 2)
    # DESIGN.md noise defaults
    assert (r.range_noise.kind, r.range_noise.scale) == ("gaussian", 0.01)
    assert (r.advance_noise.kind, r.advance_noise.scale) == ("uniform", 0.004)
    assert (r.turn_noise.kind, r.turn_noise.scale) == ("uniform", 0.039)


def test_small_presets_are_subsets_of_paper():
    full = load_robot("paper")
    for name, inputs in (("paper2", ["LS", "RS"]), ("paper4", ["FL", "FR", "L", "R"])):
        r = load_robot(name)
        assert r.input_names == inputs
        assert all(r.input(n) == full.input(n) for n in inputs)
    assert load_robot(ROOT / "subsume/sim/robots/paper.yaml") == full


def test_robot_file_options(tmp_path):
    p = tmp_path / "r.yaml"
    cal = [0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.065, 0.07, 0.075, 0.08, 0.085, 0.09, 0.093, 0.097, 0.1]
    p.write_text(f"""
robot: mine
diameter: 0.2
laser: {{rays: 100, step_deg: 2.0, max_range: 2.0}}
motion: {{advance: {cal}, turn_deg: 45}}
noise: {{range: none, advance: {{type: gaussian, scale: 0.002}}}}
inputs:
  F: {{degrees: [-10, 10], threshold: 0.3}}
  G: goal_left
""")
    r = load_robot(p)
    assert r.radius == 0.1 and r.max_range == 2.0
    assert r.advance == tuple(cal) and r.turn[15] == pytest.approx(math.pi / 4)
    assert r.range_noise.code == 0 and r.advance_noise.kind == "gaussian"
    f = r.input("F")
    a = r.ray_angles()
    assert math.degrees(a[f.start]) >= -10 and math.degrees(a[f.start + f.count - 1]) <= 10
    assert math.degrees(a[f.start - 1]) < -10 and math.degrees(a[f.start + f.count]) > 10


@pytest.mark.parametrize(
    "body, message",
    [
        ("inputs: {X: {region: [680, 10], threshold: 0.2}}", "does not fit"),
        ("inputs: {X: {region: [0, 10]}}", "threshold"),
        ("inputs: {X: goal_up}", "virtual input"),
        ("motion: {advance: [0, 1, 2]}\ninputs: {X: at_goal}", "16"),
        ("noise: {range: {type: pink, scale: 1}}\ninputs: {X: at_goal}", "noise is"),
        ("diameter: -1\ninputs: {X: at_goal}", "positive"),
    ],
)
def test_bad_robot_files(tmp_path, body, message):
    p = tmp_path / "bad.yaml"
    p.write_text(body + "\n")
    with pytest.raises(SpecErrors, match=message) as exc:
        load_robot(p)
    assert str(p) in str(exc.value)


def test_stack_names_a_preset_or_a_file(tmp_path):
    base = (
        "sensors: {LS: 1, RS: 1}\nactuators: {motors: motor}\nlayers:\n  a: {file: %s}\n"
        "wires: [LS -> a.LS, RS -> a.RS, a -> motors]\n" % (ROOT / "layers/avoider_lab.yaml")
    )
    st = loads_stack("robot: paper2\n" + base, str(tmp_path / "s.yaml"))
    assert st.robot == "paper2" and robot_for(st).name == "paper2"
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots/r.yaml").write_text(
        (ROOT / "subsume/sim/robots/paper2.yaml").read_text().replace("paper2", "mine")
    )
    st = loads_stack("robot: robots/r.yaml\n" + base, str(tmp_path / "s.yaml"))
    assert st.robot == str((tmp_path / "robots/r.yaml").resolve()) and robot_for(st).name == "mine"
    assert robot_for(st, "paper").name == "paper"  # a flag overrides the stack
    assert robot_for(loads_stack(base, str(tmp_path / "s.yaml"))).name == "paper"


def test_stack_sensor_missing_from_robot(tmp_path):
    st = loads_stack(
        "sensors: {LS: 1, RS: 1}\nactuators: {motors: motor}\nlayers:\n  a: {file: %s}\n"
        "wires: [LS -> a.LS, RS -> a.RS, a -> motors]\n" % (ROOT / "layers/avoider_lab.yaml")
    )
    assert load_robot("paper").input_columns(st) == [0, 1]
    with pytest.raises(SpecErrors, match="not an input of robot paper4"):
        load_robot("paper4").input_columns(st)
