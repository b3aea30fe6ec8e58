"""Planning: potential fields stuck in front of the obstacle (Fig. 7); map + Dijkstra reach the goal (Fig. 8)."""

from pathlib import Path

import networkx as nx
import numpy as np
import pytest

from subsume.sim.planning import (
    build_map,
    dijkstra_waypoints,
    force,
    potential_field_path,
    reference_path,
    topological_map,
    visible,
)
from subsume.sim.world_spec import load_world

ROOT = Path(__file__).resolve().parent.parent
LAB = ROOT / "examples" / "lab"   # the lab's own world files


@pytest.fixture(scope="module")
def world():
    return load_world(ROOT / "examples/paper/world.yaml")


def test_potential_fields_alone_get_stuck_in_front_of_the_obstacle(world):
    start, goal = np.array(world.starts[0][:2]), np.array(world.goal)
    pf = potential_field_path(world, start, goal, tol=world.goal_tolerance)
    assert not pf.reached and pf.stuck
    end = pf.path[-1]
    assert 1.0 < end[0] < 1.25 - 0.05 and abs(end[1] - 1.0) < 1e-6      # in front of the face, on the axis
    tail = pf.path[-20:]
    assert np.ptp(tail[:, 0]) > 0.01                                     # oscillating back and forth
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
    assert world.topo is None and g.number_of_nodes() == 4             # one node off each corner
    for _, d in g.nodes(data=True):
        assert world.clearance(d["pos"]) >= 0.25 - 1e-9
    assert nx.is_connected(g)
    wps = dijkstra_waypoints(world, world.starts[0][:2], world.goal)
    assert np.allclose(wps[0], world.starts[0][:2]) and np.allclose(wps[-1], world.goal)
    assert len(wps) == 4                                                 # start, two corners, goal
    for a, b in zip(wps[:-1], wps[1:]):
        assert visible(world, a, b)
    assert not visible(world, np.array([0.4, 1.0]), np.array([2.6, 1.0]))


def test_reference_path_reaches_the_goal_around_the_obstacle(world):
    for start in world.starts:
        ref = reference_path(world, np.array(start[:2]))
        assert np.allclose(ref[0], start[:2]) and np.allclose(ref[-1], world.goal)
        assert min(world.clearance(p) for p in ref) >= 0.05           # the robot fits everywhere on it
        assert np.hypot(*np.diff(ref, axis=0).T).max() <= 1.5 * 0.02 + 1e-9  # a waypoint is taken within 1.5 steps
        length = np.hypot(*np.diff(ref, axis=0).T).sum()
        assert 2.2 < length < 3.6


def test_lab_map_from_top_file():
    w = load_world(LAB / "obstacle.wrl")                                 # 4-node map around one square
    start, goal = np.array([0.2, 0.45]), np.array([0.8, 0.45])
    wps = dijkstra_waypoints(w, start, goal, robot_radius=0.02)
    assert len(wps) >= 3                                                 # goes through map nodes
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
