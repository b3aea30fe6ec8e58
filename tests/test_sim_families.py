"""World families: seeded, solvable, blocked, recorded; the worlds command from a user's side."""

import math

import numpy as np
import pytest

from subsume.cli.main import main
from subsume.errors import UserError
from subsume.sim import families as fam
from subsume.sim.planning import visible
from subsume.sim.solvable import free_grid, grid_path_length, solvable
from subsume.sim.world_spec import load_world, parse_world
from subsume.yamlio import load_text


@pytest.mark.parametrize("family", fam.FAMILIES)
def test_each_family_is_seeded_solvable_and_recorded(family):
    a, b = fam.generate(family, 7), fam.generate(family, 7)
    assert fam.world_yaml(fam.world_to_dict(a)) == fam.world_yaml(fam.world_to_dict(b))
    assert fam.world_yaml(fam.world_to_dict(a)) != fam.world_yaml(fam.world_to_dict(fam.generate(family, 8)))
    assert fam.family_of(a) == family
    assert len(a.starts) == 5 and a.goal is not None
    assert solvable(a, 0.10)
    for s in a.starts:
        assert a.clearance(s) > 0.05 and a.inside_obstacle(s) is None


def test_straight_line_blocked_in_most_worlds():
    worlds = fam.generate_set("all", 25, 3)
    blocked = sum(not visible(w, np.array(w.starts[0][:2]), np.array(w.goal), 0.05) for w in worlds)
    assert blocked >= 20
    assert {fam.family_of(w) for w in worlds} == set(fam.TEST_FAMILIES)


def test_u_trap_opens_toward_the_start():
    for seed in range(6):
        w = fam.generate("u-trap", seed, flip=False)
        back = next(o for o in w.obstacles if o.name == "u_back")
        south = next(o for o in w.obstacles if o.name == "u_south")
        mouth_x = south.points[:, 0].min()
        assert back.points[:, 0].min() > mouth_x  # closed side east, open side west
        for x, y, _ in w.starts:
            assert x < mouth_x  # every start faces the mouth
            assert south.points[:, 1].max() < y  # and lies between the arms
        assert w.goal[0] > back.points[:, 0].max()


def test_solvability_sees_a_closed_wall_and_a_narrow_gap():
    text = (
        "arena: [2.0, 1.0]\nobstacles:\n  - {name: w, rect: [0.95, %s, 1.05, 1.0]}\n"
        "  - {name: v, rect: [0.95, 0.0, 1.05, %s]}\nstarts: [[0.3, 0.5, 0]]\ngoal: {at: [1.7, 0.5]}\n"
    )
    closed = parse_world(load_text(text % ("0.5", "0.5")))
    narrow = parse_world(load_text(text % ("0.54", "0.46")))  # an 8 cm gap: narrower than the robot
    wide = parse_world(load_text(text % ("0.6", "0.4")))  # 20 cm
    assert not solvable(closed, 0.10)
    assert not solvable(narrow, 0.10) and solvable(narrow, 0.03)
    assert solvable(wide, 0.10)
    assert grid_path_length(wide, 0.10, wide.starts[0]) >= 1.2
    assert math.isinf(grid_path_length(closed, 0.10, closed.starts[0]))
    g = free_grid(wide, 0.05)
    assert not g.free[g.cell((1.0, 0.2))] and g.free[g.cell((1.0, 0.5))]


def test_bad_parameters_are_user_errors():
    with pytest.raises(UserError, match="no parameter 'gap'"):
        fam.generate("clutter", 1, gap=0.3)
    with pytest.raises(UserError, match="unknown world family"):
        fam.generate("forest", 1)
    with pytest.raises(UserError, match="no solvable world"):
        fam.generate("doors", 1, door=0.09)


def test_generate_and_show_commands(tmp_path, capsys):
    out = tmp_path / "w"
    assert (
        main(
            [
                "worlds",
                "generate",
                "--family",
                "clutter",
                "--family",
                "u-trap",
                "--count",
                "4",
                "--seed",
                "2",
                "--param",
                "density=0.2",
                "-o",
                str(out),
            ]
        )
        == 0
    )
    files = sorted(out.iterdir())
    assert [f.name for f in files] == ["000-clutter.yaml", "001-u-trap.yaml", "002-clutter.yaml", "003-u-trap.yaml"]
    w = load_world(files[0])
    assert fam.family_of(w) == "clutter" and "density=0.2" in w.notes
    assert w.segments.shape == fam.generate("clutter", fam.set_seed(2, 0), density=0.2).segments.shape
    assert main(["worlds", "show", str(out), "-o", str(tmp_path / "s.png")]) == 0
    assert (tmp_path / "s.png").read_bytes()[:4] == b"\x89PNG"
    assert main(["worlds", "generate", "--family", "clutter", "--param", "bogus", "-o", str(out)]) == 2
    assert "k=v" in capsys.readouterr().err


def test_generate_from_a_yaml_spec(tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_text("family: [baffles, rooms]\ncount: 2\nseed: 4\nparams: {gap: 0.5}\n")
    assert main(["worlds", "generate", "--spec", str(spec), "-o", str(tmp_path / "w")]) == 0
    names = sorted(p.name for p in (tmp_path / "w").iterdir())
    assert names == ["000-baffles.yaml", "001-rooms.yaml"]
    assert "gap=0.5" in load_world(tmp_path / "w" / names[0]).notes
    spec.write_text("family: clutter\ncolour: red\n")
    assert main(["worlds", "generate", "--spec", str(spec), "-o", str(tmp_path / "w")]) == 2
    assert "unknown key(s) in world generator spec: colour" in capsys.readouterr().err


def test_robot_diameter_sets_the_solvability_check(tmp_path):
    robot = tmp_path / "big.yaml"
    robot.write_text("robot: big\ndiameter: 0.42\ninputs:\n  A: {region: [0, 10], threshold: 0.3}\n")
    out = tmp_path / "w"
    assert main(["worlds", "generate", "--family", "doors", "--count", "1", "--robot", str(robot), "-o", str(out)]) == 2
    assert (
        main(
            [
                "worlds",
                "generate",
                "--family",
                "doors",
                "--count",
                "1",
                "--param",
                "door=0.6",
                "--robot",
                str(robot),
                "-o",
                str(out),
            ]
        )
        == 0
    )
    w = load_world(next(out.iterdir()))
    assert "diameter=0.42" in w.notes and solvable(w, 0.42)


def test_parameters_have_ranges_in_every_front_end():
    for family, params, what in [
        ("baffles", {"count": 100_000_000}, "count = 100000000 is out of range"),
        ("clutter", {"starts": 100_000_000}, "starts = 100000000 is out of range"),
        ("rooms", {"grid": [1000, 1000]}, "grid = 1000,1000 is out of range"),
        ("maze", {"cell": 0.001}, "cell = 0.001 is out of range"),
        ("clutter", {"box": [0.4, 0.1]}, "box is [smallest, largest]"),
        ("doors", {"walls": 2.5}, "whole numbers"),
    ]:
        with pytest.raises(UserError, match=what.replace("[", r"\[").replace("]", r"\]")):
            fam.generate(family, 1, **params)
    with pytest.raises(UserError, match="1 to 10000 worlds"):
        fam.generate_set("clutter", 10**8, 1)
    with pytest.raises(UserError, match="count must be a whole number"):
        fam.from_spec({"family": "clutter", "count": 100_000_000})
    with pytest.raises(UserError, match="count = 50 is out of range"):
        fam.from_spec({"family": "baffles", "count": 2, "params": {"count": 50}})


def test_a_parameter_named_like_an_argument_is_a_parameter():
    (w,) = fam.generate_set("baffles", 1, 2, count=5)  # the baffles' count, not the set's
    assert sum(o.name.startswith("baffle") for o in w.obstacles) == 5
    assert "count=5" in w.notes


def test_all_is_the_six_families_and_combines_with_others():
    assert [f for f, _ in fam.recipes("all")] == list(fam.FAMILIES) and "maze" in fam.FAMILIES
    assert [f for f, _ in fam.recipes("all,maze")] == [*fam.FAMILIES, "maze"]
    assert [f for f, _ in fam.recipes(["doors", "all"])][:2] == ["doors", "clutter"]


@pytest.mark.parametrize("k", range(len(fam.HARD)))
def test_the_hard_preset_gives_solvable_worlds_of_its_kind(k):
    family, params = fam.HARD[k]
    worlds = fam.generate_set("hard", len(fam.HARD) * 2, 5)
    for w in worlds[k :: len(fam.HARD)]:
        assert fam.family_of(w) == family and solvable(w, 0.10)
        for key, value in params.items():
            assert f"{key}={fam.format_param(value)}" in w.notes
