"""Planning: potential fields stuck in front of the obstacle (Fig. 7); map + Dijkstra reach the goal (Fig. 8)."""

import dataclasses
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from support.benchmarks import load_benchmark

from subsume.errors import UserError
from subsume.sim.geometry import segment_grid
from subsume.sim.planning import (
    ROBOT_RADIUS,
    build_map,
    built_map,
    check_place,
    dijkstra_waypoints,
    force,
    potential_field_path,
    reference_path,
    topological_map,
    visible,
)
from subsume.sim.roadmap import clear_from, clear_pairs
from subsume.sim.world import Obstacle, World, arena_walls
from subsume.sim.world_spec import load_world

ROOT = Path(__file__).resolve().parent.parent
LAB = ROOT / "examples" / "lab"  # the lab's own world files


@pytest.fixture(scope="module")
def world():
    return load_world(ROOT / "examples/paper/world.yaml")


def test_potential_fields_alone_get_stuck_in_front_of_the_obstacle(world):
    start, goal = np.array(world.starts[0][:2]), np.array(world.goal)
    pf = potential_field_path(world, start, goal, tol=world.goal_tolerance)
    assert not pf.reached and pf.stuck
    end = pf.path[-1]
    assert 1.0 < end[0] < 1.25 - 0.05 and abs(end[1] - 1.0) < 1e-6  # in front of the face, on the axis
    tail = pf.path[-20:]
    assert np.ptp(tail[:, 0]) > 0.01  # oscillating back and forth
    # the minimum: the attraction wins just outside it, the repulsion just inside it
    fx = np.array([force(world, p, goal)[0] for p in tail])
    assert (fx > 0).any() and (fx < 0).any()
    # unit gradient steps: every move is delta long
    assert np.allclose(np.hypot(*np.diff(pf.path, axis=0).T), 0.02)


def test_potential_fields_reach_the_goal_when_nothing_is_in_the_way(world):
    pf = potential_field_path(world, np.array([2.0, 1.7]), np.array(world.goal), tol=world.goal_tolerance)
    assert pf.reached and not pf.stuck


def test_auto_map_and_dijkstra_go_around(world):
    g = topological_map(world)
    assert world.topo is None and g.number_of_nodes() == 4  # one node off each corner
    for _, d in g.nodes(data=True):
        assert world.clearance(d["pos"]) >= 0.25 - 1e-9
    assert nx.is_connected(g)
    wps = dijkstra_waypoints(world, world.starts[0][:2], world.goal)
    assert np.allclose(wps[0], world.starts[0][:2]) and np.allclose(wps[-1], world.goal)
    assert len(wps) == 4  # start, two corners, goal
    for a, b in zip(wps[:-1], wps[1:]):
        assert visible(world, a, b)
    assert not visible(world, np.array([0.4, 1.0]), np.array([2.6, 1.0]))


def test_reference_path_reaches_the_goal_around_the_obstacle(world):
    for start in world.starts:
        ref = reference_path(world, np.array(start[:2]))
        assert np.allclose(ref[0], start[:2]) and np.allclose(ref[-1], world.goal)
        assert min(world.clearance(p) for p in ref) >= 0.05  # the robot fits everywhere on it
        assert np.hypot(*np.diff(ref, axis=0).T).max() <= 1.5 * 0.02 + 1e-9  # a waypoint is taken within 1.5 steps
        length = np.hypot(*np.diff(ref, axis=0).T).sum()
        assert 2.2 < length < 3.6


def test_lab_map_from_top_file():
    w = load_world(LAB / "obstacle.wrl")  # 4-node map around one square
    start, goal = np.array([0.2, 0.45]), np.array([0.8, 0.45])
    wps = dijkstra_waypoints(w, start, goal, robot_radius=0.02)
    assert len(wps) >= 3  # goes through map nodes
    ref = reference_path(w, start, goal, influence=0.05, eta=1e-6)
    assert np.allclose(ref[-1], goal)
    assert min(w.clearance(p) for p in ref) > 0.0


def test_built_map_for_a_lab_world_without_one():
    w = load_world(LAB / "room.wrl")
    assert w.topo is None
    g = build_map(w, clearance=0.1, robot_radius=0.03)
    assert g.number_of_nodes() == 4 and g.number_of_edges() >= 4
    ref = reference_path(w, np.array([0.2, 0.45]), np.array([0.8, 0.45]), graph=g, influence=0.08, eta=1e-5)
    assert np.allclose(ref[-1], [0.8, 0.45]) and min(w.clearance(p) for p in ref) > 0.03


# -------------------------------------------------------------------------------------
# the map at scale: grid visibility, lazy and once-per-world maps, bad places


def clutter(n_boxes: int, seed: int = 0, box: float = 0.12) -> World:
    rng = np.random.default_rng(seed)
    side = max(3.0, np.sqrt(n_boxes) * 0.5)
    obs = []
    for i in range(n_boxes):
        x, y = rng.uniform(0.3, side - 0.3 - box, 2)
        w, h = rng.uniform(0.3 * box, box, 2)
        obs.append(Obstacle(f"b{i}", "obstacle", np.array([[x, y], [x + w, y], [x + w, y + h], [x, y + h]]), True))
    obs.append(Obstacle("fence", "segment", np.array([[1.0, 2.2], [2.2, 1.0]]), False))  # a diagonal one
    return World("clutter", (side, side), tuple(obs) + tuple(arena_walls(side, side)), goal=(side - 0.15, side - 0.15))


def test_grid_visibility_answers_as_the_all_segments_test():
    w = clutter(25, seed=3)
    rng = np.random.default_rng(0)
    pts = rng.uniform(0.05, w.width - 0.05, (24, 2))
    # and points just off segments: where a wrong grid would skip a segment that blocks
    k = rng.integers(0, len(w.segments), 12)
    t = rng.uniform(0, 1, 12)[:, None]
    on = w.segments[k, :2] + t * (w.segments[k, 2:] - w.segments[k, :2])
    pts = np.vstack([pts, on + rng.normal(0, 0.06, on.shape)])
    for radius in (0.05, 0.2):
        got = {tuple(e) for e in clear_pairs(w.segments, radius, pts).tolist()}
        want = {(u, v) for u in range(len(pts)) for v in range(u + 1, len(pts)) if visible(w, pts[u], pts[v], radius)}
        assert got == want and 0 < len(want) < len(pts) * (len(pts) - 1) // 2
        assert clear_from(w.segments, radius, pts[0], pts).tolist() == [visible(w, pts[0], q, radius) for q in pts]
        grid = segment_grid(w.segments, reach=radius)  # the one grid, listing every segment within reach
        for p in pts:
            near = set(grid.near(p).tolist())
            within = {k for k, s in enumerate(w.segments) if _pt_seg(p, s) <= radius}
            assert within <= near


def _pt_seg(p: np.ndarray, s: np.ndarray) -> float:
    """Distance from p to segment s (x1 y1 x2 y2), written out plainly."""
    a, b = s[:2], s[2:]
    e = b - a
    t = min(max(float(np.dot(p - a, e) / np.dot(e, e)), 0.0), 1.0)
    return float(np.hypot(*(a + t * e - p)))


def test_a_cluttered_world_plans_around_every_obstacle():
    w = clutter(200)  # 805 segments
    g = topological_map(w)
    assert g.number_of_nodes() > 500 and nx.is_connected(g)
    for u, v in list(g.edges)[::97]:
        assert visible(w, g.nodes[u]["pos"], g.nodes[v]["pos"])
    start = np.array([0.15, 0.15])
    wps = dijkstra_waypoints(w, start, w.goal)
    assert len(wps) > 3 and not visible(w, start, np.array(w.goal))
    assert all(visible(w, a, b) for a, b in zip(wps[:-1], wps[1:]))
    ref = reference_path(w, start)
    assert np.allclose(ref[-1], w.goal) and min(w.clearance(p) for p in ref) >= ROBOT_RADIUS


def test_the_map_is_built_only_when_needed_and_once():
    w = load_world(ROOT / "examples/paper/world.yaml")
    reference_path(w, np.array([2.0, 1.7]))  # sees the goal: no map
    assert built_map(w) is None
    reference_path(w, np.array([0.4, 1.0]))  # behind the box
    g = built_map(w)
    assert g is not None and topological_map(w) is g and g.number_of_nodes() == 4
    dijkstra_waypoints(w, np.array([0.4, 0.3]), np.array(w.goal), g)  # borrowed and given back
    assert sorted(g.nodes) == [0, 1, 2, 3] and g.number_of_edges() == 4
    other = dataclasses.replace(w, obstacles=w.obstacles[1:])  # no box: a world of its own
    assert built_map(other) is None and topological_map(other).number_of_nodes() == 0


@pytest.mark.parametrize(
    "place, message",
    [
        ((1.5, 1.0), "inside obstacle box"),
        ((-5, -5), "outside the arena"),
        ((np.nan, 1.0), "NaN or infinite"),
        ((0.03, 1.0), "less than the robot's radius"),
        ((3.5, 1.0), "outside the arena"),
    ],
)
def test_check_place_refuses(world, place, message):
    with pytest.raises(UserError, match=message):
        check_place(world, place, "start")
    assert np.allclose(check_place(world, (0.4, 1.0, 0.3)), [0.4, 1.0])


def test_planning_benchmark_smoke():
    bench = load_benchmark("planning")
    res = bench.run(bench.QUICK, sample=50)
    assert [r.segments for r in res.rows] == [8, 100, 500] and res.floor_met is None and res.ok
    for r in res.rows:
        assert r.agree and r.reached  # the grid agrees with the reference; the goal is reached
        assert r.nodes > 0 and r.edges >= r.nodes - 1 and r.plan_s > 0 and r.clearance >= ROBOT_RADIUS
        assert r.plan_s == pytest.approx(r.map_s + r.path_s)
        if r.segments >= 100:
            assert r.ratio >= 10, r  # the grid beats testing every segment per pair


# (start, points, length, sum of y) of each reference path, from the planner before the grid map:
# the fitness's Path term compares robots with these, so they must not move
PAPER_PATHS = {
    "world.yaml": [
        ((0.4, 1.0), 147, 2.920937271229855, 73.5),
        ((0.4, 0.8), 140, 2.774409665419913, 64.8345164333503),
        ((0.4, 1.2), 140, 2.7744096654199133, 215.16548356664975),
        ((0.4, 0.6), 136, 2.701283961158773, 63.591100474738894),
        ((0.4, 1.4), 136, 2.7012839611587722, 208.40889952526118),
        ((0.3, 1.0), 150, 2.986382862049087, 75.4744910008416),
    ],
    "world_evolve.yaml": [
        ((0.4, 1.0), 129, 2.560468635614927, 207.36640034103476),
        ((0.4, 0.8), 137, 2.7236102527122115, 212.5910582133539),
        ((0.4, 1.2), 122, 2.4139410298049855, 202.03188390768452),
        ((0.4, 0.6), 146, 2.897112177107285, 217.6319296004829),
        ((0.4, 1.4), 118, 2.3408153255438453, 195.27529986629594),
    ],
}


@pytest.mark.parametrize("name", list(PAPER_PATHS))
def test_the_paper_reference_paths_are_unchanged(name):
    w = load_world(ROOT / "examples/paper" / name)
    for start, points, length, ysum in PAPER_PATHS[name]:
        ref = reference_path(w, np.array(start))
        assert len(ref) == points
        assert np.hypot(*np.diff(ref, axis=0).T).sum() == pytest.approx(length, rel=1e-12, abs=0)
        assert ref[:, 1].sum() == pytest.approx(ysum, rel=1e-12, abs=0)  # the same side of the box


def test_run_and_plan_answer_on_a_world_of_200_obstacles(tmp_path, capsys):
    """The issue's probe: this world gave no answer in 150 s."""
    import json

    import yaml

    from subsume.cli.main import main

    w = clutter(200, seed=5)
    boxes = [
        {"name": o.name, "rect": [float(v) for v in (*o.points[0], *o.points[2])]}
        for o in w.obstacles
        if o.kind == "obstacle"
    ]
    path = tmp_path / "clutter.yaml"
    path.write_text(
        yaml.safe_dump(
            {
                "world": "clutter",
                "arena": [float(v) for v in w.size],
                "obstacles": boxes,
                "starts": [[0.15, 0.15, 0.0]],
                "goal": {"at": [float(v) for v in w.goal]},
            }
        )
    )
    assert (
        main(
            [
                "run",
                str(ROOT / "examples/paper/stack.yaml"),
                "--world",
                str(path),
                "--steps",
                "5",
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert 0 < out["trials"][0]["path"] < 1
    assert main(["plan", str(path), "-o", str(tmp_path / "plan.png"), "--json"]) == 0
    plan = json.loads(capsys.readouterr().out)
    assert plan["found"] and plan["map"]["nodes"] > 500 and len(plan["waypoints"]) > 3


def test_the_planner_refuses_a_start_or_goal_no_robot_can_be_at(world):
    for start, goal, message in (
        ((1.5, 1.0), world.goal, "start .* inside obstacle box"),
        ((0.4, 1.0), (1.3, 0.7), "goal .* inside obstacle box"),
        ((-5.0, -5.0), world.goal, "start .* outside the arena"),
        ((0.4, np.nan), world.goal, "start .* NaN"),
    ):
        with pytest.raises(UserError, match=message):
            reference_path(world, np.array(start), np.array(goal))
