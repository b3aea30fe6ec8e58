"""``subsume run``, ``subsume scan``, ``subsume plan``: the simulator from the command line."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from subsume.cli import args as A


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "run",
        help="run a stack in a world: metrics table, PNG picture, rerun recording",
        description="Run a stack's robots in a world (one episode per trial, starts taken in turn "
        "from the world file), print the metrics, write a PNG and a .rrd recording.",
    )
    p.add_argument("stack", help="stack file (YAML)")
    p.add_argument("--world", required=True, help="world file (YAML, or a lab .wrl)")
    p.add_argument("--robot", help="robot file or preset (default: the stack's robot:, else paper)")
    p.add_argument("--trials", type=A.trials, help="number of episodes (default: one per start pose)")
    p.add_argument("--seed", type=A.seed, default=1, help="seed of trial 0; trial i uses seed + i (default 1)")
    p.add_argument("--steps", type=A.steps, default=300, help="step limit K (default 300)")
    p.add_argument(
        "--start",
        type=A.finite_float,
        nargs=3,
        metavar=("X", "Y", "THETA"),
        action="append",
        help="start pose (repeatable); default: the world's starts",
    )
    p.add_argument("--no-noise", action="store_true", help="switch all noise off")
    p.add_argument("--png", help="picture path (default STACK-WORLD.png)")
    p.add_argument("--rrd", help="rerun recording path (default STACK-WORLD.rrd)")
    p.add_argument("--no-png", action="store_true")
    p.add_argument("--no-rrd", action="store_true")
    p.add_argument(
        "--rays-at",
        type=A.nonneg_int,
        nargs="*",
        default=None,
        metavar="T",
        help="ticks at which the picture shows robot 0's laser (default: 0 and the first contact)",
    )
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.set_defaults(func=cmd_run, extras=("sim", "viz"))

    p = sub.add_parser(
        "scan",
        help="the 682 laser readings and input bits at a pose",
        description="Cast the robot's laser at one pose and show every reading, the region means and the input bits.",
    )
    p.add_argument("world", help="world file")
    p.add_argument(
        "--pose",
        type=A.finite_float,
        nargs=3,
        required=True,
        metavar=("X", "Y", "THETA"),
        help="pose, THETA in radians",
    )
    p.add_argument("--robot", default="paper", help="robot file or preset (default paper)")
    p.add_argument("--noise", action="store_true", help="add the robot's range noise (seeded)")
    p.add_argument("--seed", type=A.seed, default=1, help="noise seed (default 1)")
    p.add_argument("--tick", type=A.ticks, default=0, help="tick of the noise draw (default 0)")
    p.add_argument("--png", help="also draw the scan into this PNG")
    p.add_argument("--json", action="store_true", help="print JSON (readings, means, bits)")
    p.set_defaults(func=cmd_scan, extras=("sim", "viz"))

    p = sub.add_parser(
        "plan",
        help="potential fields, topological map and Dijkstra path of a world",
        description="Potential fields from start to goal (paper Fig. 7), the topological map with "
        "its Dijkstra waypoints and potential fields between them (Fig. 8).",
    )
    p.add_argument("world", help="world file")
    p.add_argument("--start", type=A.finite_float, nargs=2, metavar=("X", "Y"), help="default: the world's first start")
    p.add_argument("--goal", type=A.finite_float, nargs=2, metavar=("X", "Y"), help="default: the world's goal")
    p.add_argument("-o", "--output", help="picture path (default WORLD-plan.png)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_plan, extras=("sim", "viz"))


def _world(path: str):
    from subsume.sim.world_spec import load_world

    return load_world(path)


def _output(path: str | None, flag: str) -> None:
    """Refuse an output path whose directory is missing (a typo must not create directories)."""
    from subsume.errors import UserError

    if path is None:
        return
    p = Path(path)
    if p.is_dir():
        raise UserError(f"{flag} {p}: is a directory; give a file name")
    parent = p.parent
    if not parent.exists():
        raise UserError(f"{flag} {p}: the directory {parent} does not exist (create it first)")
    if not parent.is_dir():
        raise UserError(f"{flag} {p}: {parent} is not a directory")


def _place(world: Any, p: Any, what: str, radius: float) -> Any:
    from subsume.sim.planning import check_place

    return check_place(world, p, what, radius)


def _default_trial_starts(world: Any, args: argparse.Namespace, radius: float) -> list[tuple[float, float, float]]:
    from subsume.yamlio import SpecError

    given = bool(args.start)
    starts = [tuple(s) for s in args.start] if given else list(world.starts)
    if not starts:
        raise SpecError("the world has no start poses: give --start X Y THETA", world.source)
    for i, s in enumerate(starts):
        what = (
            ("--start" if len(starts) == 1 else f"--start number {i + 1}")
            if given
            else f"start {i} of world {world.name}"
        )
        _place(world, s, what, radius)
    n = args.trials if args.trials is not None else len(starts)
    A.check_budget(n, args.steps)
    return [starts[i % len(starts)] for i in range(n)]


def cmd_run(args: argparse.Namespace) -> int:
    import numpy as np
    from rich.console import Console
    from rich.table import Table

    from subsume.cli.outputs import check_outputs
    from subsume.errors import UserError
    from subsume.sim.episodes import run_episodes
    from subsume.sim.metrics import path_similarity
    from subsume.sim.planning import reference_path
    from subsume.sim.robot import robot_for
    from subsume.stack_spec import load_stack
    from subsume.yamlio import SpecError

    stack = load_stack(args.stack)
    world = _world(args.world)
    if world.goal is None:
        raise SpecError("the world has no goal (a YAML world with goal: {at: [x, y]})", world.source)
    robot = robot_for(stack, args.robot)
    robot.input_columns(stack)
    starts = np.array(_default_trial_starts(world, args, robot.radius), float)
    if args.rays_at and max(args.rays_at) >= args.steps:
        raise UserError(f"--rays-at {max(args.rays_at)}: the ticks are 0..{args.steps - 1} (--steps {args.steps})")
    stem = f"{stack.name}-{world.name}"
    png = None if args.no_png else (args.png or f"{stem}.png")
    rrd = None if args.no_rrd else (args.rrd or f"{stem}.rrd")
    check_outputs(png=png, rrd=rrd)
    _output(png, "--png")
    _output(rrd, "--rrd")
    seeds = args.seed + np.arange(len(starts))
    record = len(starts) <= 50
    from subsume.viz.progress import progress_bar

    # the starts were checked above: an error from here on is not the user's
    with progress_bar() as report:
        ep = run_episodes(
            stack,
            world,
            robot,
            starts,
            seeds,
            max_steps=args.steps,
            noise=not args.no_noise,
            record=record,
            progress=lambda t, k: report(f"{len(starts)} episodes, ticks", t, k),
        )
    # one reference path per start; the map is built only for a start that does not see the goal
    refs: dict[tuple, Any] = {}
    path_sim = np.empty(ep.batch)
    for b in range(ep.batch):
        key = tuple(np.round(starts[b, :2], 9))
        if key not in refs:
            refs[key] = reference_path(world, starts[b, :2], robot_radius=robot.radius)
        path_sim[b] = path_similarity(ep.trajectory(b), refs[key])

    summary = dict(
        trials=ep.batch,
        reached=int(ep.reached.sum()),
        reached_rate=float(ep.reached.mean()),
        mean_dist_dest=float(ep.dist_dest.mean()),
        mean_n_steps=float(ep.n_steps.mean()),
        mean_n_stuck=float(ep.n_stuck.mean()),
        mean_n_back=float(ep.n_back.mean()),
        mean_path=float(path_sim.mean()),
    )
    rows = ep.rows()
    for b, row in enumerate(rows):
        row.update(start=[float(v) for v in starts[b]], seed=int(seeds[b]), path=float(path_sim[b]))

    written = []
    if png or rrd:
        pic = ep
        if not record:  # too many trials to keep every tick: re-run the first ten, recorded (same results)
            pic = run_episodes(
                stack, world, robot, starts[:10], seeds[:10], max_steps=args.steps, noise=not args.no_noise, record=True
            )
        if png:
            from subsume.viz.plot import plot_episodes

            rays_at = args.rays_at
            if rays_at is None:
                hits = np.flatnonzero(pic.ticks["bits"][0, :, :].any(axis=1))
                rays_at = [0] + ([int(hits[0])] if len(hits) else [])
            shown = list(range(min(pic.batch, 10)))
            written.append(
                plot_episodes(
                    png,
                    world,
                    pic,
                    list(refs.values()),
                    rays_at=rays_at,
                    robot=robot,
                    robots=shown,
                    title=f"{stack.name} in {world.name}: {summary['reached']}/{ep.batch} reached",
                )
            )
        if rrd:
            from subsume.viz.record import record_episodes

            written.append(
                record_episodes(
                    rrd, stack, world, robot, pic, reference=list(refs.values()), ray_robots=range(min(pic.batch, 3))
                )
            )
    if args.json:
        print(
            json.dumps(
                dict(
                    stack=stack.name,
                    world=world.name,
                    robot=robot.name,
                    steps=args.steps,
                    noise=not args.no_noise,
                    summary=summary,
                    trials=rows,
                    files=[str(p) for p in written],
                ),
                indent=2,
            )
        )
        return 0
    con = Console(width=max(Console().width, 100))
    table = Table(
        title=f"{stack.name} on robot {robot.name} in world {world.name} "
        f"(K = {args.steps}, noise {'off' if args.no_noise else 'on'})"
    )
    for col in ("trial", "start x y θ", "seed", "reached", "DistDest", "nSteps", "nStuck", "nBack", "Path"):
        table.add_column(col, justify="right")
    for b, row in enumerate(rows):
        s = row["start"]
        table.add_row(
            str(b),
            f"{s[0]:.2f} {s[1]:.2f} {s[2]:+.2f}",
            str(row["seed"]),
            "yes" if row["reached"] else "no",
            f"{row['dist_dest']:.3f}",
            str(row["n_steps"]),
            str(row["n_stuck"]),
            str(row["n_back"]),
            f"{row['path']:.3f}",
        )
    con.print(table)
    con.print(
        f"reached {summary['reached']}/{ep.batch}; mean DistDest {summary['mean_dist_dest']:.3f} m, "
        f"nSteps {summary['mean_n_steps']:.1f}, nStuck {summary['mean_n_stuck']:.1f}, "
        f"nBack {summary['mean_n_back']:.1f}, Path {summary['mean_path']:.3f}"
    )
    for p in written:
        con.print(f"wrote {p}")
    return 0


def cmd_scan(args: argparse.Namespace) -> int:
    import numpy as np

    from subsume.sim.laser import region_means, scan
    from subsume.sim.robot import load_robot

    _output(args.png, "--png")
    world = _world(args.world)
    robot = load_robot(args.robot)
    pose = np.array(args.pose, float)
    _place(world, pose, "--pose", robot.radius)
    rays, bits = scan(world, robot, pose, seeds=args.seed, tick=args.tick, noise=args.noise)
    means = region_means(robot, rays)
    bitmap = {n: int(v) for n, v in zip(robot.input_names, bits)}
    if args.png:
        from subsume.viz.plot import _figure, _save, draw_rays, draw_robot, draw_world

        fig, (ax,) = _figure(world)
        draw_world(ax, world)
        draw_rays(ax, pose, rays, robot, stride=2)
        draw_robot(ax, pose, robot.radius, "#1f77b4", fill=True)
        ax.set_title(
            f"{robot.name} at ({pose[0]:.2f}, {pose[1]:.2f}, {pose[2]:+.2f}): "
            + " ".join(f"{n}={v}" for n, v in bitmap.items()),
            fontsize=9,
        )
        _save(fig, args.png)
    if args.json:
        print(
            json.dumps(
                dict(
                    world=world.name,
                    robot=robot.name,
                    pose=list(map(float, pose)),
                    noise=args.noise,
                    seed=args.seed,
                    tick=args.tick,
                    readings=[round(float(r), 6) for r in rays],
                    angles_deg=[round(math.degrees(a), 6) for a in robot.ray_angles()],
                    region_means=means,
                    bits=bitmap,
                ),
                indent=1,
            )
        )
        return 0
    print(
        f"{robot.name} at x={pose[0]:g} y={pose[1]:g} theta={pose[2]:g} rad in {world.name}; "
        f"{robot.rays} readings (m), ray 0 = {math.degrees(robot.ray_angles()[0]):+.1f} deg (right), "
        f"noise {f'on (seed {args.seed:d}, tick {args.tick:d})' if args.noise else 'off'}"
    )
    per = 10
    for i in range(0, robot.rays, per):
        print(f"{i:4d}: " + " ".join(f"{r:5.3f}" for r in rays[i : i + per]))
    print("inputs:")
    for inp in robot.inputs:
        extra = f"mean {means[inp.name]:.3f} m vs threshold {inp.threshold:g}" if inp.kind == "region" else inp.kind
        print(f"  {inp.name} = {bitmap[inp.name]}   ({extra})")
    if args.png:
        print(f"wrote {args.png}")
    return 0


def cmd_plan(args: argparse.Namespace) -> int:
    import numpy as np

    from subsume.sim.planning import (
        dijkstra_waypoints,
        potential_field_path,
        reference_path,
        topological_map,
        visible,
    )
    from subsume.viz.plot import plot_plan
    from subsume.yamlio import SpecError

    world = _world(args.world)
    out = Path(args.output or f"{world.name}-plan.png")
    _output(str(out), "-o")
    start = np.array(args.start if args.start else (world.starts[0][:2] if world.starts else []), float)
    goal = np.array(args.goal if args.goal else (world.goal if world.goal is not None else []), float)
    if start.shape != (2,) or goal.shape != (2,):
        raise SpecError("need a start and a goal: from the world file or --start X Y --goal X Y", world.source)
    # refuse what no robot can do (a place inside an obstacle or off the arena); closer to an
    # obstacle than the planner's disc is allowed: the lab's 1 m worlds are tight for it, and
    # such a place joins the map through its nearest node
    start = _place(world, start, "--start" if args.start else f"the first start of world {world.name}", 0.0)
    goal = _place(world, goal, "--goal" if args.goal else f"the goal of world {world.name}", 0.0)
    pf = potential_field_path(world, start, goal, tol=world.goal_tolerance)
    graph = topological_map(world)
    wps = dijkstra_waypoints(world, start, goal, graph)
    # the planner falls back to the straight line when the map has no way through: say so
    found = len(wps) > 2 or visible(world, start, goal)
    ref = reference_path(world, start, goal, graph=graph)
    length = float(np.sum(np.hypot(*np.diff(ref, axis=0).T)))
    plot_plan(
        out,
        world,
        graph,
        wps,
        pf.path,
        ref,
        start,
        pf_stuck=pf.stuck,
        title=f"{world.name}: start ({start[0]:g}, {start[1]:g}) -> goal ({goal[0]:g}, {goal[1]:g})",
    )
    src = "from the world file" if world.topo is not None else "built from the obstacles"
    if args.json:
        print(
            json.dumps(
                dict(
                    world=world.name,
                    start=start.tolist(),
                    goal=goal.tolist(),
                    potential_fields=dict(
                        steps=len(pf.path) - 1, reached=pf.reached, stuck=pf.stuck, end=pf.path[-1].tolist()
                    ),
                    map=dict(source=src, nodes=graph.number_of_nodes(), edges=graph.number_of_edges()),
                    found=found,
                    waypoints=wps.tolist(),
                    reference=dict(points=len(ref), length=length),
                    picture=str(out),
                ),
                indent=2,
            )
        )
        return 0
    state = "reached the goal" if pf.reached else ("stuck in a local minimum" if pf.stuck else "ran out of steps")
    print(
        f"potential fields alone: {state} after {len(pf.path) - 1} steps, at ({pf.path[-1][0]:.3f}, "
        f"{pf.path[-1][1]:.3f})"
    )
    print(f"topological map ({src}): {graph.number_of_nodes()} nodes, {graph.number_of_edges()} edges")
    print("Dijkstra waypoints: " + " -> ".join(f"({x:.2f}, {y:.2f})" for x, y in wps))
    if not found:
        print("no way from the start to the goal through the map for the robot: the straight line is shown")
    print(
        f"potential fields between waypoints: {len(ref)} points, {length:.3f} m, ends at "
        f"({ref[-1][0]:.3f}, {ref[-1][1]:.3f})"
    )
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    from subsume.cli.main import main

    sys.exit(main(["run", *sys.argv[1:]]))
