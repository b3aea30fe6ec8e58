"""``subsume run``, ``subsume scan``, ``subsume plan``: the simulator from the command line.

Each command prints its result (a table, or JSON with ``--json``) and writes a file only
when one is named: ``run --png/--rrd``, ``scan --png``, ``plan -o``. The simulator needs
``[sim]``; a picture or a recording also needs ``[viz]``, checked before anything runs.
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from subsume.cli import args as A
from subsume.cli.args import Subcommands
from subsume.errors import UserError

__all__ = ["cmd_plan", "cmd_run", "cmd_scan", "register"]


def register(sub: Subcommands) -> None:
    """Add ``run``, ``scan`` and ``plan`` to the ``subsume`` command."""
    p = sub.add_parser(
        "run",
        help="run a stack in a world: metrics table, optional picture and rerun recording",
        description="Run a stack's robots in a world (one episode per trial, starts taken in turn "
        "from the world file) and print the paper's metrics per trial. Writes a PNG with --png and a "
        "rerun recording with --rrd; nothing else.",
    )
    p.add_argument("stack", help="stack file (YAML)")
    p.add_argument("--world", required=True, help="world file (YAML, or a lab .wrl)")
    p.add_argument("--robot", help="robot file or preset (default: the stack's robot:, else paper)")
    p.add_argument("--trials", type=A.trials, help="number of episodes (default: one per start pose)")
    p.add_argument("--seed", type=A.seed, help="seed of trial 0; trial i uses seed + i (default: 1)")
    p.add_argument("--steps", type=A.steps, default=300, help="step limit K")
    p.add_argument(
        "--start",
        type=A.finite_float,
        nargs=3,
        metavar=("X", "Y", "THETA"),
        action="append",
        help="start pose, THETA in radians (repeatable; default: the world's starts)",
    )
    p.add_argument("--no-noise", action="store_true", help="switch all noise off (then --seed does nothing)")
    p.add_argument("--png", metavar="FILE.png", help="write a picture of the first ten trials' paths")
    p.add_argument(
        "--rrd",
        metavar="FILE.rrd",
        help="write a rerun recording: every trial, or the first ten of more than 50 (view: rerun FILE.rrd)",
    )
    p.add_argument(
        "--rays-at",
        type=A.nonneg_int,
        nargs="*",
        metavar="T",
        help="with --png: ticks at which the picture shows robot 0's laser, none for no laser "
        "(default: 0 and the first contact)",
    )
    p.add_argument("--json", action="store_true", help="print the metrics as JSON instead of a table")
    p.set_defaults(func=cmd_run, extras=("sim",))

    p = sub.add_parser(
        "scan",
        help="the 682 laser readings and input bits at a pose",
        description="Cast the robot's laser at one pose and print every reading, the region means and the "
        "input bits. Draws the scan with --png.",
    )
    p.add_argument("world", help="world file (YAML, or a lab .wrl)")
    p.add_argument(
        "--pose",
        type=A.finite_float,
        nargs=3,
        required=True,
        metavar=("X", "Y", "THETA"),
        help="the robot's pose, THETA in radians",
    )
    p.add_argument("--robot", default="paper", help="robot file or preset")
    p.add_argument("--noise", action="store_true", help="add the robot's range noise, drawn from --seed and --tick")
    p.add_argument("--seed", type=A.seed, help="with --noise: the noise seed (default: 1)")
    p.add_argument("--tick", type=A.ticks, help="with --noise: the tick of the noise draw (default: 0)")
    p.add_argument("--png", metavar="FILE.png", help="also draw the scan into this PNG")
    p.add_argument("--json", action="store_true", help="print JSON (readings, means, bits) instead of text")
    p.set_defaults(func=cmd_scan, extras=("sim",))

    p = sub.add_parser(
        "plan",
        help="potential fields, topological map and Dijkstra path of a world",
        description="Potential fields from start to goal (paper Fig. 7), the topological map with "
        "its Dijkstra waypoints and potential fields between them (Fig. 8). Prints the route; "
        "-o draws the three panels.",
    )
    p.add_argument("world", help="world file (YAML, or a lab .wrl)")
    p.add_argument("--start", type=A.finite_float, nargs=2, metavar=("X", "Y"), help="default: the world's first start")
    p.add_argument("--goal", type=A.finite_float, nargs=2, metavar=("X", "Y"), help="default: the world's goal")
    p.add_argument("-o", "--output", metavar="FILE.png", help="write the picture (a file)")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(func=cmd_plan, extras=("sim",))


def _output(path: str | None, option: str) -> None:
    """A picture's path, refused before any work: a missing directory, a directory, or no [viz]."""
    if path is None:
        return
    from subsume.cli.outputs import output_file, require_viz

    output_file(path, option)
    require_viz(option)


def cmd_run(args: argparse.Namespace) -> int:
    """``subsume run``: :func:`subsume.sim.trials.run_trials`, printed as a table or JSON."""
    from subsume.cli.console import progress_bar
    from subsume.cli.outputs import check_outputs
    from subsume.sim.robot import robot_for
    from subsume.sim.trials import run_trials, trial_starts
    from subsume.sim.world_spec import load_world
    from subsume.stack_spec import load_stack

    if args.rays_at is not None and not args.png:
        raise UserError("--rays-at draws the laser in the picture: give --png FILE too")
    if args.seed is not None and args.no_noise:
        raise UserError("--seed seeds the noise, and --no-noise switches it off: give one of them")
    check_outputs(png=args.png, rrd=args.rrd)
    _output(args.png, "--png")
    _output(args.rrd, "--rrd")
    stack = load_stack(args.stack)
    world = load_world(args.world)
    robot = robot_for(stack, args.robot)
    starts = trial_starts(stack, world, robot, args.start, args.trials)
    A.check_budget(len(starts), args.steps)
    if args.rays_at and max(args.rays_at) >= args.steps:
        raise UserError(f"--rays-at {max(args.rays_at)}: the ticks are 0..{args.steps - 1} (--steps {args.steps})")
    with progress_bar() as report:
        run = run_trials(
            stack,
            world,
            robot,
            starts,
            seed=1 if args.seed is None else args.seed,
            steps=args.steps,
            noise=not args.no_noise,
            record=bool(args.png or args.rrd),
            progress=lambda t, k: report(f"{len(starts)} episodes, ticks", t, k),
        )
    written = _pictures(run, args.png, args.rrd, args.rays_at)
    if args.json:
        doc = dict(
            stack=stack.name,
            world=world.name,
            robot=robot.name,
            steps=run.steps,
            noise=run.noise,
            summary=run.summary.as_dict(),
            trials=[t.as_dict() for t in run.trials],
            files=[str(p) for p in written],
        )
        print(json.dumps(doc, indent=2))
        return 0
    _print_run(run, written)
    return 0


def _pictures(run: Any, png: str | None, rrd: str | None, rays_at: list[int] | None) -> list[Any]:
    written = []
    pic = run.recorded
    if png:
        import numpy as np

        from subsume.viz.plot import plot_episodes

        if rays_at is None:
            hits = np.flatnonzero(pic.ticks["bits"][0, :, :].any(axis=1))
            rays_at = [0] + ([int(hits[0])] if len(hits) else [])
        title = f"{run.stack.name} in {run.world.name}: {run.summary.reached}/{run.summary.trials} reached"
        shown = list(range(min(pic.batch, 10)))
        written.append(
            plot_episodes(
                png, run.world, pic, run.references, rays_at=rays_at, robot=run.robot, robots=shown, title=title
            )
        )
    if rrd:
        from subsume.viz.record import record_episodes

        ray_robots = range(min(pic.batch, 3))
        written.append(
            record_episodes(rrd, run.stack, run.world, run.robot, pic, reference=run.references, ray_robots=ray_robots)
        )
    return written


def _print_run(run: Any, written: list[Any]) -> None:
    from rich.table import Table

    from subsume.cli.console import console

    con = console()
    noise = "on" if run.noise else "off"
    table = Table(
        title=f"{run.stack.name} on robot {run.robot.name} in world {run.world.name} (K = {run.steps}, noise {noise})"
    )
    for col in ("trial", "start x y θ", "seed", "reached", "DistDest", "nSteps", "nStuck", "nBack", "Path"):
        table.add_column(col, justify="right")
    for t in run.trials:
        table.add_row(
            str(t.index),
            f"{t.start[0]:.2f} {t.start[1]:.2f} {t.start[2]:+.2f}",
            str(t.seed),
            "yes" if t.reached else "no",
            f"{t.dist_dest:.3f}",
            str(t.n_steps),
            str(t.n_stuck),
            str(t.n_back),
            f"{t.path:.3f}",
        )
    con.print(table)
    s = run.summary
    con.print(
        f"reached {s.reached}/{s.trials}; mean DistDest {s.mean_dist_dest:.3f} m, nSteps {s.mean_n_steps:.1f}, "
        f"nStuck {s.mean_n_stuck:.1f}, nBack {s.mean_n_back:.1f}, Path {s.mean_path:.3f}"
    )
    for p in written:
        con.print(f"wrote {p}")


def cmd_scan(args: argparse.Namespace) -> int:
    """``subsume scan``: one laser scan, printed (and drawn with ``--png``)."""
    import numpy as np

    from subsume.sim.laser import region_means, scan
    from subsume.sim.planning import check_place
    from subsume.sim.robot import load_robot
    from subsume.sim.world_spec import load_world

    if not args.noise and (args.seed is not None or args.tick is not None):
        raise UserError("--seed and --tick choose the noise draw: give --noise too")
    seed = 1 if args.seed is None else args.seed
    tick = 0 if args.tick is None else args.tick
    _output(args.png, "--png")
    world = load_world(args.world)
    robot = load_robot(args.robot)
    pose = np.array(args.pose, float)
    check_place(world, pose, "--pose", robot.radius)
    rays, bits = scan(world, robot, pose, seeds=seed, tick=tick, noise=args.noise)
    means = region_means(robot, rays)
    bitmap = {n: int(v) for n, v in zip(robot.input_names, bits)}
    if args.png:
        from subsume.viz.plot import plot_scan

        plot_scan(args.png, world, robot, pose, rays, bitmap)
    if args.json:
        doc = dict(
            world=world.name,
            robot=robot.name,
            pose=list(map(float, pose)),
            noise=args.noise,
            seed=seed,
            tick=tick,
            readings=[round(float(r), 6) for r in rays],
            angles_deg=[round(math.degrees(a), 6) for a in robot.ray_angles()],
            region_means=means,
            bits=bitmap,
        )
        print(json.dumps(doc, indent=1))
        return 0
    print(
        f"{robot.name} at x={pose[0]:g} y={pose[1]:g} theta={pose[2]:g} rad in {world.name}; "
        f"{robot.rays} readings (m), ray 0 = {math.degrees(robot.ray_angles()[0]):+.1f} deg (right), "
        f"noise {f'on (seed {seed:d}, tick {tick:d})' if args.noise else 'off'}"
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
    """``subsume plan``: :func:`subsume.sim.routes.plan_route`, printed (and drawn with ``-o``)."""
    import numpy as np

    from subsume.sim.planning import check_place
    from subsume.sim.routes import plan_route
    from subsume.sim.world_spec import load_world
    from subsume.yamlio import SpecError

    _output(args.output, "-o")
    world = load_world(args.world)
    start = np.array(args.start if args.start else (world.starts[0][:2] if world.starts else []), float)
    goal = np.array(args.goal if args.goal else (world.goal if world.goal is not None else []), float)
    if start.shape != (2,) or goal.shape != (2,):
        raise SpecError("need a start and a goal: from the world file or --start X Y --goal X Y", world.source)
    # refuse what no robot can do (a place inside an obstacle or off the arena); closer to an
    # obstacle than the planner's disc is allowed: the lab's 1 m worlds are tight for it, and
    # such a place joins the map through its nearest node
    start = check_place(world, start, "--start" if args.start else f"the first start of world {world.name}", 0.0)
    goal = check_place(world, goal, "--goal" if args.goal else f"the goal of world {world.name}", 0.0)
    route = plan_route(world, start, goal)
    pf, graph, ref = route.fields, route.graph, route.reference
    if args.output:
        from subsume.viz.plot import plot_plan

        title = f"{world.name}: start ({start[0]:g}, {start[1]:g}) -> goal ({goal[0]:g}, {goal[1]:g})"
        plot_plan(args.output, world, graph, route.waypoints, pf.path, ref, start, pf_stuck=pf.stuck, title=title)
    if args.json:
        doc = dict(
            world=world.name,
            start=start.tolist(),
            goal=goal.tolist(),
            potential_fields=dict(steps=len(pf.path) - 1, reached=pf.reached, stuck=pf.stuck, end=pf.path[-1].tolist()),
            map=dict(source=route.map_source, nodes=graph.number_of_nodes(), edges=graph.number_of_edges()),
            found=route.found,
            waypoints=route.waypoints.tolist(),
            reference=dict(points=len(ref), length=route.length),
            picture=args.output,
        )
        print(json.dumps(doc, indent=2))
        return 0
    state = "reached the goal" if pf.reached else ("stuck in a local minimum" if pf.stuck else "ran out of steps")
    end = pf.path[-1]
    print(f"potential fields alone: {state} after {len(pf.path) - 1} steps, at ({end[0]:.3f}, {end[1]:.3f})")
    print(f"topological map ({route.map_source}): {graph.number_of_nodes()} nodes, {graph.number_of_edges()} edges")
    print("Dijkstra waypoints: " + " -> ".join(f"({x:.2f}, {y:.2f})" for x, y in route.waypoints))
    if not route.found:
        print("no way from the start to the goal through the map for the robot: the straight line is shown")
    print(
        f"potential fields between waypoints: {len(ref)} points, {route.length:.3f} m, ends at "
        f"({ref[-1][0]:.3f}, {ref[-1][1]:.3f})"
    )
    if args.output:
        print(f"wrote {args.output}")
    return 0
