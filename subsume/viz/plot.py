"""Pictures (matplotlib, PNG): the arena, obstacles, trajectories, reference path and laser rays.

Drawn the way the paper draws its Figs. 7-9, 12 and 13: obstacles as red polygons, the
robot as a circle, the goal as an X, laser readings as lines from the robot.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from subsume.sim.robot import Robot
from subsume.sim.world import World

__all__ = [
    "draw_path",
    "draw_rays",
    "draw_robot",
    "draw_world",
    "figure",
    "plot_episodes",
    "plot_plan",
    "plot_scan",
    "save_png",
]

Point = Sequence[float] | np.ndarray  # a pose (x, y, theta) or a place (x, y)

OBSTACLE = "#d62728"
WALL = "#555555"


def figure(world: World, panels: int = 1, height: float = 4.5) -> tuple[Any, list[Any]]:
    """A matplotlib figure of ``panels`` axes side by side, shaped like the world; (figure, axes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    aspect = world.width / world.height
    fig, axes = plt.subplots(1, panels, figsize=(min(height * aspect, 9.0) * panels, height + 0.6), squeeze=False)
    return fig, list(axes[0])


def draw_world(ax: Any, world: World) -> None:
    """Arena outline, obstacles (red), walls (grey), start poses and the goal."""
    from matplotlib.patches import Circle, Polygon, Rectangle

    ax.add_patch(Rectangle((0, 0), world.width, world.height, fill=False, lw=0.8, ec="#999999"))
    for ob in world.obstacles:
        if ob.closed:
            ax.add_patch(
                Polygon(
                    ob.points,
                    closed=True,
                    fc=OBSTACLE if ob.kind != "wall" else WALL,
                    ec="black",
                    lw=0.6,
                    alpha=0.85 if ob.kind != "wall" else 0.6,
                )
            )
        else:
            ax.plot(ob.points[:, 0], ob.points[:, 1], color=WALL if ob.kind == "wall" else OBSTACLE, lw=2.0)
    if world.goal is not None:
        gx, gy = world.goal
        ax.add_patch(Circle((gx, gy), world.goal_tolerance, fc="#2ca02c", alpha=0.15, ec="#2ca02c", lw=0.8))
        ax.plot([gx], [gy], marker="x", color="#2ca02c", ms=10, mew=2.5, zorder=5)
    ax.set_xlim(-0.02 * world.width, 1.02 * world.width)
    ax.set_ylim(-0.02 * world.height, 1.02 * world.height)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def draw_path(ax: Any, path: np.ndarray, **kw: Any) -> None:
    path = np.asarray(path)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], **kw)


def draw_robot(ax: Any, pose: Point, radius: float, color: Any, alpha: float = 1.0, fill: bool = False) -> None:
    from matplotlib.patches import Circle

    x, y, th = pose
    ax.add_patch(Circle((x, y), radius, fc=color if fill else "none", ec=color, lw=1.0, alpha=alpha, zorder=4))
    ax.plot([x, x + radius * np.cos(th)], [y, y + radius * np.sin(th)], color=color, lw=1.2, alpha=alpha, zorder=4)


def draw_rays(ax: Any, pose: Point, rays: np.ndarray, robot: Robot, color: str = "#1f77b4", stride: int = 4) -> None:
    """Laser readings as lines from the robot centre (every ``stride``-th ray)."""
    from matplotlib.collections import LineCollection

    x, y, th = pose
    a = th + robot.ray_angles()[::stride]
    r = np.asarray(rays)[::stride]
    ends = np.column_stack([x + r * np.cos(a), y + r * np.sin(a)])
    segs = np.stack([np.broadcast_to([x, y], ends.shape), ends], axis=1)
    ax.add_collection(LineCollection(list(segs), colors=color, linewidths=0.4, alpha=0.3, zorder=2))
    hit = r < robot.max_range
    ax.plot(ends[hit, 0], ends[hit, 1], ".", color=color, ms=1.5, zorder=3)


def plot_episodes(
    path: str | os.PathLike,
    world: World,
    episodes: Any,
    reference: Any = None,
    rays_at: Iterable[int] = (),
    *,
    robot: Robot | None = None,
    robots: Iterable[int] | None = None,
    ray_robots: Iterable[int] = (0,),
    title: str | None = None,
    every: int = 10,
) -> Path:
    """Write a PNG of the episodes' trajectories.

    ``reference``: an (m, 2) path or a list of them (dashed). ``rays_at``: ticks at which
    to draw the laser of the robots in ``ray_robots`` (recorded rays when a Recorder
    observed the episodes, else noiseless rays recomputed for ``robot``).
    ``every``: draw the robot's outline every so many ticks.
    """
    import matplotlib.pyplot as plt

    from subsume.sim.laser import scan

    fig, (ax,) = figure(world)
    draw_world(ax, world)
    radius = robot.radius if robot is not None else 0.05
    refs = [] if reference is None else ([reference] if np.asarray(reference[0]).ndim == 1 else list(reference))
    for k, ref in enumerate(refs):
        draw_path(ax, ref, color="black", ls="--", lw=1.2, label="reference" if k == 0 else None, zorder=3)
    robots = list(range(episodes.batch)) if robots is None else list(robots)
    cmap = plt.get_cmap("tab10")
    for n, b in enumerate(robots):
        col = cmap(n % 10)
        traj = episodes.poses[b, : episodes.lengths[b]]
        ok = "reached" if episodes.reached[b] else f"{episodes.dist_dest[b]:.2f} m left"
        draw_path(ax, traj, color=col, lw=1.3, label=f"robot {b}: {episodes.n_steps[b]} steps, {ok}", zorder=3)
        for t in range(0, len(traj), max(every, 1)):
            draw_robot(ax, traj[t], radius, col, alpha=0.25)
        draw_robot(ax, traj[0], radius, col, alpha=1.0)
        draw_robot(ax, traj[-1], radius, col, alpha=1.0, fill=True)
    for b in ray_robots:
        if b >= episodes.batch:
            continue
        for t in rays_at:
            t = min(int(t), int(episodes.lengths[b]) - 1)
            pose = episodes.poses[b, t]
            if episodes.ticks is not None and t < episodes.ticks["rays"].shape[1]:
                rays = episodes.ticks["rays"][b, t]
            elif robot is not None:
                rays, _ = scan(world, robot, pose)
            else:
                raise ValueError("rays_at needs episodes observed by a Recorder, or robot=")
            draw_rays(ax, pose, rays, robot if robot is not None else Robot("paper"))
            ax.annotate(f"t={t}", (pose[0], pose[1]), xytext=(4, 4), textcoords="offset points", fontsize=7)
    ax.set_title(title or world.name)
    if len(robots) <= 10:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), fontsize=7, ncol=2, frameon=False)
    return save_png(fig, path)


def plot_plan(
    path: str | os.PathLike,
    world: World,
    graph: Any,
    waypoints: np.ndarray,
    pf_path: np.ndarray,
    ref_path: np.ndarray,
    start: Point,
    *,
    title: str | None = None,
    pf_stuck: bool = False,
) -> Path:
    """Three panels as in the paper's Figs. 7, 8 and 12: potential fields alone, the
    topological map with the Dijkstra waypoints, and potential fields between the waypoints."""
    fig, axes = figure(world, panels=3, height=3.6)
    for ax in axes:
        draw_world(ax, world)
        ax.plot([start[0]], [start[1]], "o", color="#1f77b4", ms=6, zorder=5)
    ax1, ax2, ax3 = axes
    draw_path(ax1, pf_path, color="#1f77b4", lw=1.2)
    if len(pf_path):
        ax1.plot(pf_path[-1, 0], pf_path[-1, 1], "o", mfc="none", mec="#1f77b4", ms=8)
    ax1.set_title("potential fields" + (": stuck in a local minimum" if pf_stuck else ""), fontsize=9)
    pos = {n: d["pos"] for n, d in graph.nodes(data=True)}
    if graph.number_of_edges():
        from matplotlib.collections import LineCollection

        # one artist for all edges: a big world's map has 10^4-10^5 of them
        dense = graph.number_of_edges() > 2000  # thin and faint, or the map hides the world
        ax2.add_collection(
            LineCollection(
                [(pos[u], pos[v]) for u, v in graph.edges()],
                colors="#7f7f7f",
                linewidths=0.2 if dense else 0.7,
                alpha=0.4 if dense else 1.0,
                zorder=2,
            )
        )
    if pos:
        xy = np.array(list(pos.values()))
        ax2.plot(xy[:, 0], xy[:, 1], "o", color="#7f7f7f", ms=4, zorder=3)
    draw_path(ax2, waypoints, color="#ff7f0e", lw=2.0, marker="o", ms=5, zorder=4)
    ax2.set_title(f"topological map ({graph.number_of_nodes()} nodes), Dijkstra", fontsize=9)
    draw_path(ax3, ref_path, color="#1f77b4", lw=1.2)
    ax3.plot(waypoints[:, 0], waypoints[:, 1], "o", color="#ff7f0e", ms=4, zorder=4)
    ax3.set_title("potential fields between waypoints", fontsize=9)
    if title:
        fig.suptitle(title, fontsize=10)
    return save_png(fig, path)


def plot_scan(
    path: str | os.PathLike, world: World, robot: Robot, pose: Point, rays: np.ndarray, bits: dict[str, int]
) -> Path:
    """Write a PNG of one laser scan: the world, every second ray from ``pose``, the robot, the input bits."""
    fig, (ax,) = figure(world)
    draw_world(ax, world)
    draw_rays(ax, pose, rays, robot, stride=2)
    draw_robot(ax, pose, robot.radius, "#1f77b4", fill=True)
    ax.set_title(
        f"{robot.name} at ({pose[0]:.2f}, {pose[1]:.2f}, {pose[2]:+.2f}): "
        + " ".join(f"{n}={v}" for n, v in bits.items()),
        fontsize=9,
    )
    return save_png(fig, path)


def save_png(fig: Any, path: str | os.PathLike) -> Path:
    """Write a figure to a PNG (atomically: a reader never sees half a file) and close it."""
    import io

    import matplotlib.pyplot as plt

    from subsume.atomic import atomic_write

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=130, bbox_inches="tight")  # keeps the legend below the axes
    plt.close(fig)
    return atomic_write(path, buf.getvalue())
