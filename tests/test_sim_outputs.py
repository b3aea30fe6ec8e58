"""Pictures, rerun recordings and the run / scan / plan commands, on real files."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest

from subsume import load_stack
from subsume.cli.main import main
from subsume.sim.episodes import Recorder, run_episodes
from subsume.sim.planning import reference_path
from subsume.sim.robot import load_robot
from subsume.sim.world_spec import load_world
from subsume.viz.plot import plot_episodes
from subsume.viz.record import read_scalars, record_episodes, recording_ids

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "examples/paper"


def png_shape(path: Path) -> tuple:
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return mpimg.imread(path).shape


def rrd_ok(path: Path) -> str:
    """Check the file with rerun's own tools; returns its entity listing."""
    assert path.read_bytes()[:4] == b"RRF2"
    rerun = shutil.which("rerun") or str(Path(sys.executable).parent / "rerun")
    res = subprocess.run([rerun, "rrd", "verify", str(path)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    res = subprocess.run([rerun, "rrd", "print", str(path)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    return res.stdout


@pytest.fixture(scope="module")
def recorded():
    world, robot = load_world(PAPER / "world.yaml"), load_robot("paper")
    stack = load_stack(ROOT / "examples/three_layers.yaml")
    ep = run_episodes(stack, world, robot, np.array(world.starts[:2]), [1, 2], max_steps=30, observers=[Recorder()])
    return stack, world, robot, ep


def test_plot_episodes_png(tmp_path, recorded):
    stack, world, robot, ep = recorded
    out = plot_episodes(
        tmp_path / "ep.png",
        world,
        ep,
        reference=reference_path(world, world.starts[0][:2]),
        rays_at=[0, 10],
        robot=robot,
    )
    h, w, _ = png_shape(out)
    assert w > 500 and h > 300
    # without recorded rays the laser is recast for the poses
    quiet = run_episodes(stack, world, robot, np.array(world.starts[:1]), [1], max_steps=5)
    png_shape(plot_episodes(tmp_path / "q.png", world, quiet, rays_at=[2], robot=robot))
    with pytest.raises(ValueError, match="observed by a Recorder"):
        plot_episodes(tmp_path / "x.png", world, quiet, rays_at=[2])


def test_record_episodes_rrd(tmp_path, recorded):
    stack, world, robot, ep = recorded
    out = record_episodes(
        tmp_path / "ep.rrd",
        stack,
        world,
        robot,
        ep,
        reference=reference_path(world, world.starts[0][:2]),
        ray_robots=(0, 1),
    )
    listing = rrd_ok(out)
    assert out.stat().st_size > 100_000  # 2 robots x 30 ticks x 682 rays and the scalars
    for entity in (
        "/robots/0/pose",
        "/robots/1/laser",
        "/robots/0/layers/seek/state",
        "/robots/0/layers/avoid/data",
        "/robots/0/layers/arrive/valid",
        "/robots/1/nodes/s_avoid/won",
        "/robots/0/nodes/s_arrive/won",
        "/robots/0/inputs/GL",
        "/robots/0/motor/dir",
        "/world/obstacles",
        "/world/reference",
        "/robots/0/trajectory",
        "/robots/1/heading",
    ):
        assert entity in listing, entity
    # what the module docstring names is what the file holds
    import subsume.viz.record as record

    for entity in ("robots/<b>/trajectory", "robots/<b>/pose", "world/arena", "world/goal/tolerance"):
        assert entity in record.__doc__, entity
    assert "robots/<b>/path" not in record.__doc__
    # read back from Python with rerun-sdk alone: the scalars are the recorded ticks
    scalars = read_scalars(out)
    n = int(ep.lengths[0]) - 1
    assert np.array_equal(scalars["robots/0/hit"], ep.ticks["hit"][0, :n].astype(float))
    assert np.array_equal(scalars["robots/1/layers/avoid/state"], ep.ticks["state/avoid"][1, : int(ep.lengths[1]) - 1])
    assert np.array_equal(scalars["robots/0/inputs/GL"], ep.ticks["bits"][0, :n, ep.input_names.index("GL")])
    # every recording has an id of its own, so two of them opened together stay apart
    again = record_episodes(tmp_path / "again.rrd", stack, world, robot, ep)
    (first,), (second,) = recording_ids(out), recording_ids(again)
    assert first != second and len(first) == 36
    assert recording_ids(record_episodes(tmp_path / "fixed.rrd", stack, world, robot, ep, recording_id="r1")) == ["r1"]
    with pytest.raises(ValueError, match="observed by a Recorder"):
        record_episodes(
            tmp_path / "x.rrd",
            stack,
            world,
            robot,
            run_episodes(stack, world, robot, np.array(world.starts[:1]), [1], max_steps=3),
        )


def test_run_command(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    base = ["run", str(PAPER / "stack.yaml"), "--world", str(PAPER / "world.yaml")]
    rc = main([*base, "--trials", "3", "--steps", "40", "--seed", "5", "--json", "--png", "p.png", "--rrd", "r.rrd"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["robot"] == "paper" and out["summary"]["trials"] == 3 and len(out["trials"]) == 3
    row = out["trials"][0]
    assert set(row) >= {"dist_dest", "n_steps", "n_stuck", "n_back", "reached", "path", "seed", "start"}
    assert row["seed"] == 5 and 0 < row["path"] <= 1
    assert out["files"] == ["p.png", "r.rrd"]
    png_shape(tmp_path / "p.png")
    rrd_ok(tmp_path / "r.rrd")
    # nothing is written unless asked, and the numbers do not depend on the pictures
    (tmp_path / "p.png").unlink()
    (tmp_path / "r.rrd").unlink()
    assert main([*base, "--trials", "3", "--steps", "40", "--seed", "5", "--json"]) == 0
    quiet = json.loads(capsys.readouterr().out)
    assert quiet["files"] == [] and quiet["trials"] == out["trials"] and list(tmp_path.iterdir()) == []
    # the table form, other output paths (in a directory that exists: a missing one is refused)
    (tmp_path / "a").mkdir()
    rc = main([*base, "--trials", "2", "--steps", "20", "--png", "a/b.png", "--no-noise"])
    assert rc == 0 and (tmp_path / "a/b.png").exists()
    text = capsys.readouterr().out
    assert "DistDest" in text and "reached 0/2" in text


def test_run_tables_keep_whole_lines_in_a_log(tmp_path):
    """Piped into a file, the table is as wide as its cells, not cut to 80 columns."""
    env = {**os.environ, "COLUMNS": ""}
    env.pop("COLUMNS")
    argv = ["run", str(PAPER / "stack.yaml"), "--world", str(PAPER / "world.yaml"), "--steps", "5"]
    res = subprocess.run([sys.executable, "-m", "subsume.cli", *argv], capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stderr
    assert "…" not in res.stdout and "start x y θ" in res.stdout
    assert max(map(len, res.stdout.splitlines())) > 80


def test_scan_command(tmp_path, capsys):
    world = str(PAPER / "world.yaml")
    assert main(["scan", world, "--pose", "1.1", "1.0", "0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["readings"]) == 682 and out["bits"]["LS"] == 1 and out["bits"]["RS"] == 1
    assert min(out["readings"]) == pytest.approx(0.15, abs=1e-5)  # the face is 0.15 m ahead
    assert main(["scan", world, "--pose", "0.5", "1.0", "0", "--noise", "--png", str(tmp_path / "s.png")]) == 0
    text = capsys.readouterr().out
    assert "LS = 0" in text and "681:" not in text and " 680: " in text
    png_shape(tmp_path / "s.png")


def test_plan_command(tmp_path, capsys):
    out = tmp_path / "plan.png"
    assert main(["plan", str(PAPER / "world.yaml"), "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "stuck in a local minimum" in text and "4 nodes" in text
    h, w, _ = png_shape(out)
    assert w > 2 * h
    assert main(["plan", str(PAPER / "world.yaml"), "--start", "0.4", "0.3", "-o", str(out), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["waypoints"][-1] == [2.6, 1.0] and data["reference"]["length"] > 2.2


def test_user_errors_exit_2(tmp_path, capsys):
    bad = tmp_path / "w.yaml"
    bad.write_text("arena: [1, 1]\nobstacles: [{name: tri, polygon: [[0.1, 0.1], [0.2, 0.2]]}]\n")
    assert main(["plan", str(bad)]) == 2
    assert "tri" in capsys.readouterr().err
    assert (
        main(
            [
                "run",
                str(PAPER / "stack.yaml"),
                "--world",
                str(PAPER / "world.yaml"),
                "--robot",
                "paper4",
            ]
        )
        == 2
    )
    assert "not an input of robot paper4" in capsys.readouterr().err
