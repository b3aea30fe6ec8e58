"""A route from a start to a goal, planned three ways: what ``subsume plan`` shows.

Potential fields alone (the paper's Fig. 7, which a local minimum can stop), the
topological map with its Dijkstra waypoints (Fig. 8), and potential fields between the
waypoints: the reference path the metrics compare trajectories with (Fig. 12).
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import numpy as np

from subsume.sim.planning import (
    FieldPath,
    dijkstra_waypoints,
    potential_field_path,
    reference_path,
    topological_map,
    visible,
)
from subsume.sim.world import World

__all__ = ["Route", "plan_route"]


@dataclass(frozen=True, kw_only=True)
class Route:
    """What :func:`plan_route` returns."""

    start: np.ndarray  # (2,)
    goal: np.ndarray  # (2,)
    fields: FieldPath  # potential fields alone, start to goal
    graph: nx.Graph  # the topological map
    map_source: str  # "from the world file" or "built from the obstacles"
    waypoints: np.ndarray  # (n, 2) Dijkstra waypoints, start and goal included
    found: bool  # False: the map has no way through, and the waypoints are the straight line
    reference: np.ndarray  # (m, 2) potential fields between the waypoints
    length: float  # of the reference path (m)


def plan_route(world: World, start: np.ndarray, goal: np.ndarray) -> Route:
    """Plan from ``start`` to ``goal`` (checked places, see :func:`subsume.sim.planning.check_place`)."""
    fields = potential_field_path(world, start, goal, tol=world.goal_tolerance)
    graph = topological_map(world)
    waypoints = dijkstra_waypoints(world, start, goal, graph)
    # the planner falls back to the straight line when the map has no way through
    found = len(waypoints) > 2 or visible(world, start, goal)
    ref = reference_path(world, start, goal, graph=graph)
    return Route(
        start=start,
        goal=goal,
        fields=fields,
        graph=graph,
        map_source="from the world file" if world.topo is not None else "built from the obstacles",
        waypoints=waypoints,
        found=found,
        reference=ref,
        length=float(np.sum(np.hypot(*np.diff(ref, axis=0).T))),
    )
