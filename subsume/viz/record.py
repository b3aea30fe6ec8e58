"""Rerun recordings (.rrd) of recorded episodes, written to a file (no viewer, no server).

Open one with ``rerun FILE.rrd``. Each call of :func:`record_episodes` is a recording of
its own: a fresh recording id (a UUID, unless one is given) and the name "STACK in
WORLD", so two recordings opened together stay apart in the viewer. Timeline ``tick``;
entities:

* static: ``world/arena``, ``world/obstacles``, ``world/walls``, ``world/goal``,
  ``world/goal/tolerance``, ``world/reference`` (the reference paths) and
  ``robots/<b>/trajectory`` (robot b's whole path);
* per tick: ``robots/<b>/pose`` (a circle of the robot's size), ``robots/<b>/heading``
  and ``robots/<b>/laser`` (every ray as a line from the robot, for the robots in
  ``ray_robots``);
* scalars per tick: ``robots/<b>/inputs/<bit>``, ``robots/<b>/motor/{dir,mag,valid}``,
  ``robots/<b>/hit``, ``robots/<b>/layers/<layer>/{state,data,valid}`` (each layer's
  state and output message) and ``robots/<b>/nodes/<node>/won`` (2 = the dominant or
  inhibiting wire passed, 1 = the subordinate one, 0 = nothing).

:func:`read_scalars` reads the scalars back with rerun-sdk alone (``rerun.chunk.RrdReader``);
:func:`recording_ids` lists the recordings in a file.
"""

from __future__ import annotations

import math
import os
import uuid
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from subsume.sim.robot import Robot
from subsume.sim.world import World

_COLOURS = np.array(
    [
        [31, 119, 180],
        [255, 127, 14],
        [44, 160, 44],
        [214, 39, 40],
        [148, 103, 189],
        [140, 86, 75],
        [227, 119, 194],
        [127, 127, 127],
        [188, 189, 34],
        [23, 190, 207],
    ],
    np.uint8,
)


__all__ = ["read_scalars", "record_episodes", "recording_ids"]


def record_episodes(
    path: str | os.PathLike,
    stack: Any,
    world: World,
    robot: Robot,
    episodes: Any,
    *,
    reference: Any = None,
    robots: Iterable[int] | None = None,
    ray_robots: Iterable[int] = (0,),
    ray_stride: int = 1,
    application_id: str = "subsume",
    recording_id: str | None = None,
) -> Path:
    """Write episodes observed by a :class:`~subsume.sim.episodes.Recorder` to an .rrd file; returns its path.

    ``recording_id`` defaults to a fresh UUID: every call is a recording of its own.
    """
    import rerun as rr

    if episodes.ticks is None:
        raise ValueError("record_episodes needs episodes observed by a Recorder (every tick kept)")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rec = rr.RecordingStream(application_id, recording_id=recording_id or str(uuid.uuid4()))
    tmp = path.with_name(f".{path.name}.tmp")
    rec.save(str(tmp))
    rec.send_recording_name(f"{stack.name} in {world.name}")

    # the world, static
    obstacles = [
        np.vstack([o.points, o.points[:1]]) if o.closed else o.points for o in world.obstacles if o.kind != "wall"
    ]
    walls = [np.vstack([o.points, o.points[:1]]) if o.closed else o.points for o in world.obstacles if o.kind == "wall"]
    if obstacles:
        rec.log("world/obstacles", rr.LineStrips2D(obstacles, colors=[214, 39, 40], radii=0.01), static=True)
    if walls:
        rec.log("world/walls", rr.LineStrips2D(walls, colors=[90, 90, 90], radii=0.01), static=True)
    rec.log(
        "world/arena",
        rr.LineStrips2D(
            [np.array([[0, 0], [world.width, 0], [world.width, world.height], [0, world.height], [0, 0]], float)],
            colors=[160, 160, 160],
            radii=0.003,
        ),
        static=True,
    )
    if world.goal is not None:
        a = np.linspace(0, 2 * math.pi, 49)
        circle = np.column_stack(
            [world.goal[0] + world.goal_tolerance * np.cos(a), world.goal[1] + world.goal_tolerance * np.sin(a)]
        )
        rec.log("world/goal", rr.Points2D([world.goal], radii=0.02, colors=[44, 160, 44], labels=["goal"]), static=True)
        rec.log("world/goal/tolerance", rr.LineStrips2D([circle], colors=[44, 160, 44], radii=0.003), static=True)
    if reference is not None:
        refs = [reference] if np.asarray(reference[0]).ndim == 1 else list(reference)
        rec.log(
            "world/reference",
            rr.LineStrips2D([np.asarray(r)[:, :2] for r in refs], colors=[0, 0, 0], radii=0.004),
            static=True,
        )

    ticks = episodes.ticks
    ray_robots = set(ray_robots)
    ang = robot.ray_angles()[:: max(ray_stride, 1)]
    for b in range(episodes.batch) if robots is None else robots:
        n = int(episodes.lengths[b]) - 1  # ticks this robot ran
        if n <= 0:
            continue
        col = _COLOURS[b % len(_COLOURS)]
        base = f"robots/{b}"
        seq = np.arange(n)
        times = [rr.TimeColumn("tick", sequence=seq)]
        poses = episodes.poses[b, :n]  # pose at the start of each tick (what the laser saw)
        rec.send_columns(
            f"{base}/pose",
            indexes=times,
            columns=rr.Points2D.columns(
                positions=poses[:, :2], radii=np.full(n, robot.radius), colors=np.tile(col, (n, 1))
            ),
        )
        heads = np.column_stack([robot.radius * np.cos(poses[:, 2]), robot.radius * np.sin(poses[:, 2])])
        rec.send_columns(
            f"{base}/heading",
            indexes=times,
            columns=rr.Arrows2D.columns(origins=poses[:, :2], vectors=heads, colors=np.tile(col, (n, 1))),
        )
        trail = episodes.poses[b, : n + 1, :2]
        rec.log(f"{base}/trajectory", rr.LineStrips2D([trail], colors=col, radii=0.004), static=True)
        if b in ray_robots:
            r = ticks["rays"][b, :n, :: max(ray_stride, 1)].astype(np.float64)
            a = poses[:, 2:3] + ang[None, :]
            ends = np.stack([poses[:, 0:1] + r * np.cos(a), poses[:, 1:2] + r * np.sin(a)], axis=-1)
            starts = np.broadcast_to(poses[:, None, :2], ends.shape)
            strips = np.stack([starts, ends], axis=2).reshape(-1, 2, 2)
            rec.send_columns(
                f"{base}/laser",
                indexes=times,
                columns=rr.LineStrips2D.columns(
                    strips=strips,
                    radii=np.full(len(strips), 0.001),
                    colors=np.tile([31, 119, 180, 90], (len(strips), 1)),
                ).partition(np.full(n, len(ang))),
            )
        scalars: dict[str, np.ndarray] = {
            "motor/dir": ticks["dir"][b, :n],
            "motor/mag": ticks["mag"][b, :n],
            "motor/valid": ticks["valid"][b, :n],
            "hit": ticks["hit"][b, :n],
        }
        for i, name in enumerate(episodes.input_names):
            scalars[f"inputs/{name}"] = ticks["bits"][b, :n, i]
        for layer in stack.layers:
            for what in ("state", "data", "valid"):
                scalars[f"layers/{layer}/{what}"] = ticks[f"{what}/{layer}"][b, :n]
        for node in stack.nodes:
            scalars[f"nodes/{node}/won"] = ticks[f"won/{node}"][b, :n]
        for name, values in scalars.items():
            rec.send_columns(
                f"{base}/{name}", indexes=times, columns=rr.Scalars.columns(scalars=values.astype(np.float64))
            )
    rec.flush()
    rec.disconnect()
    os.replace(tmp, path)
    return path


def recording_ids(path: str | os.PathLike) -> list[str]:
    """The recording id of each recording in an .rrd file."""
    import rerun as rr

    return [entry.recording_id for entry in rr.chunk.RrdReader(str(path)).recordings()]


def read_scalars(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Every scalar entity of an .rrd file (``robots/0/hit``, ...) as an array indexed by tick.

    Reads the file's first recording with rerun-sdk alone (``rerun.chunk.RrdReader``, no
    server, no ``[catalog]`` extra); ticks an entity has no value at are NaN.
    """
    import rerun as rr

    found: dict[str, dict[int, float]] = {}
    for chunk in rr.chunk.RrdReader(str(path)).stream().to_chunks():
        batch = chunk.to_record_batch()
        names = batch.schema.names
        if "Scalars:scalars" not in names or "tick" not in names:
            continue
        values = found.setdefault(chunk.entity_path.lstrip("/"), {})
        for t, v in zip(batch.column("tick").to_pylist(), batch.column("Scalars:scalars").to_pylist()):
            values[int(t)] = float(v[0])
    out = {}
    for name, values in found.items():
        arr = np.full(max(values) + 1, np.nan)
        arr[list(values)] = list(values.values())
        out[name] = arr
    return out
