"""Region reductions: mean (the paper's S_a), min and quantile; a mean is blind to a corner."""

import math

import numpy as np
import pytest

from subsume.sim.laser import Laser, region_values, scan
from subsume.sim.robot import load_robot, parse_robot
from subsume.sim.world_spec import parse_world
from subsume.yamlio import SpecErrors, load_text

WORLD = (
    "arena: [3, 2]\n"
    "obstacles:\n"
    "  - {name: b, rect: [1.0, 1.0, 1.5, 1.5]}\n"
    "starts: [[0.5, 0.5, 0]]\n"
    "goal: {at: [2.5, 1.5]}\n"
)
ROBOT = """inputs:
  F: {degrees: [-45, 45], threshold: 0.25}
  Fmin: {degrees: [-45, 45], threshold: 0.25, reduce: min}
  Fq: {degrees: [-45, 45], threshold: 0.25, reduce: {quantile: 0.1}}
  Fmean: {degrees: [-45, 45], threshold: 0.25, reduce: mean}
"""


def test_min_and_quantile_see_a_corner_the_mean_misses():
    world, robot = parse_world(load_text(WORLD)), parse_robot(load_text(ROBOT))
    pose = np.array([0.9, 0.9, math.radians(45)])  # 9 cm from the box corner, facing it
    rays, bits = scan(world, robot, pose)
    v = region_values(robot, rays)
    assert v["Fmin"] == pytest.approx(math.hypot(0.1, 0.1), abs=2e-3)
    assert v["F"] > 0.4 and v["F"] == v["Fmean"]
    assert list(bits) == [0, 1, 1, 0]


def test_noisy_bits_are_the_statistic_of_the_noisy_readings():
    world, robot = parse_world(load_text(WORLD)), parse_robot(load_text(ROBOT))
    rng = np.random.default_rng(4)
    poses = np.column_stack([rng.uniform(0.6, 0.95, 40), rng.uniform(0.6, 0.95, 40), rng.uniform(-3, 3, 40)])
    seeds = np.arange(40, dtype=np.uint64)
    rays = np.empty((40, robot.rays))
    las = Laser(world, robot)
    las.set_span((0, robot.rays))
    bits = las.sense(poses, seeds, 3, noise=True, rays_out=rays)
    # the same without asking for the rays (the laser keeps its own buffer), and batch-independent
    alone = Laser(world, robot).sense(poses, seeds, 3, noise=True)
    assert np.array_equal(bits, alone)
    for b in range(40):
        v = region_values(robot, rays[b])
        assert list(bits[b]) == [int(v[n] < 0.25) for n in ("F", "Fmin", "Fq", "Fmean")]
    assert bits[:, 1].sum() >= bits[:, 2].sum() >= bits[:, 0].sum()  # min >= q0.1 >= mean, in hits
    assert bits[:, 1].sum() > bits[:, 0].sum()


def test_paper_presets_keep_the_mean_and_bad_reductions_are_located():
    assert all(i.reduce == "mean" for i in load_robot("paper").inputs if i.kind == "region")
    with pytest.raises(SpecErrors, match=r"3:.*reduce is mean, min"):
        parse_robot(load_text("inputs:\n  A: {region: [0, 10], threshold: 0.2,\n      reduce: median}\n"))
    with pytest.raises(SpecErrors, match="quantile is a number from 0 to 1"):
        parse_robot(load_text("inputs:\n  A: {region: [0, 10], threshold: 0.2, reduce: {quantile: 1.5}}\n"))


def test_nav_preset_uses_min_regions_and_sees_the_corner():
    nav = load_robot("nav")
    assert [i.name for i in nav.inputs] == ["F", "L", "R", "GL", "GR", "AT", "LS", "RS", "FC", "LB", "RB", "P"]
    # nearness is a min (a corner is seen); only "which side opens up" (LB, RB) is a mean
    assert all(i.reduce == ("mean" if i.name in ("LB", "RB") else "min") for i in nav.inputs if i.kind == "region")
    world = parse_world(load_text(WORLD))
    # heading for the box corner, 12 cm from it: the front region's min fires
    _, bits = scan(world, nav, np.array([0.915, 0.915, math.radians(45)]))
    assert bits[0] == 1
