"""run / scan / plan refuse bad inputs with a clear message and exit 2, before any work.

Each probe is what a careless user types. It must end as ``error: ...`` (ours) or
``COMMAND: error: argument ...`` (argparse) on standard error, exit status 2, no
traceback, before anything is simulated, and nothing may be written.
"""

from pathlib import Path

import pytest

from subsume.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "examples/paper"
STACK, WORLD = str(PAPER / "stack.yaml"), str(PAPER / "world.yaml")
RUN = ["run", STACK, "--world", WORLD, "--steps", "5"]


def probe(argv: list[str], capsys) -> tuple[int, str]:
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    err = capsys.readouterr().err
    return code, err


RUN_PROBES = {
    # a bad --start is an argument error, not an error in the stack file
    "start inside the box": (["--start", "1.5", "1.0", "0"], "--start (1.5, 1, 0) is inside obstacle box"),
    "start outside the arena": (["--start", "-5", "-5", "0"], "outside the arena"),
    "start overlapping a wall": (["--start", "0.02", "1.0", "0"], "less than the robot's radius"),
    "start nan": (["--start", "nan", "1", "0"], "not a finite number"),
    "start inf theta": (["--start", "0.4", "1", "inf"], "not a finite number"),
    "second start bad": (["--start", "0.4", "1", "0", "--start", "1.5", "1", "0"], "--start number 2"),
    "steps huge": (["--steps", "1000000000"], "argument --steps"),
    "steps zero": (["--steps", "0"], "argument --steps"),
    "seed negative": (["--seed", "-1"], "argument --seed"),
    "seed huge": (["--seed", "99999999999999999999999"], "argument --seed"),
    "seed 401 digits": (["--seed", "9" * 401], "argument --seed"),
    "trials negative": (["--trials", "-3"], "argument --trials"),
    "trials zero": (["--trials", "0"], "argument --trials"),
    "trials x steps": (["--trials", "1000000", "--steps", "300"], "robot-steps"),
    "rays-at beyond the steps": (["--png", "x.png", "--rays-at", "50"], "--rays-at 50"),
    "rays-at negative": (["--rays-at", "-1"], "argument --rays-at"),
    # a flag that would do nothing in the combination given
    "rays-at without a picture": (["--rays-at", "3"], "--rays-at draws the laser in the picture"),
    "seed without noise": (["--seed", "3", "--no-noise"], "--no-noise switches it off"),
}


@pytest.mark.parametrize("name", list(RUN_PROBES))
def test_run_refuses(name, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    extra, message = RUN_PROBES[name]
    code, err = probe(RUN + extra, capsys)
    assert code == 2, err
    assert "error:" in err and message in err, err
    assert "Traceback" not in err
    assert "stack.yaml" not in err  # never blamed on the stack file
    assert list(tmp_path.iterdir()) == []


def test_run_output_paths(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    base = ["run", STACK, "--world", WORLD, "--steps", "5", "--trials", "1"]
    missing = Path("/nonexistent-subsume-probe")
    assert not missing.exists()
    for extra, message in (
        (["--png", f"{missing}/dir/x.png"], "does not exist"),
        (["--rrd", f"{missing}/x.rrd"], "does not exist"),
        (["--png", str(tmp_path)], "is a directory"),
        (["--png", "same", "--rrd", "same"], "name one file"),
        (["--png", "f/x.png"], "is not a directory"),
    ):
        if extra[1] == "f/x.png":
            (tmp_path / "f").write_text("a file, not a directory")
        code, err = probe(base + extra, capsys)
        assert code == 2 and message in err and "Traceback" not in err, (extra, err)
    assert not missing.exists()  # no directories made at the filesystem root
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f"]


SCAN_PROBES = {
    "pose nan": (["--pose", "nan", "1", "0"], "not a finite number"),
    "pose outside the arena": (["--pose", "-5", "-5", "0"], "outside the arena"),
    "pose inside the box": (["--pose", "1.5", "1.0", "0"], "inside obstacle box"),
    "pose in a wall": (["--pose", "0.01", "1.0", "0"], "less than the robot's radius"),
    "tick negative": (["--pose", "0.5", "1", "0", "--tick", "-1"], "argument --tick"),
    "seed negative": (["--pose", "0.5", "1", "0", "--seed", "-7"], "argument --seed"),
    "seed without noise": (["--pose", "0.5", "1", "0", "--seed", "7"], "give --noise too"),
    "tick without noise": (["--pose", "0.5", "1", "0", "--tick", "7"], "give --noise too"),
    "png in a missing directory": (
        ["--pose", "0.5", "1", "0", "--png", "/nonexistent-subsume-probe/s.png"],
        "does not exist",
    ),
    "png is a directory": (["--pose", "0.5", "1", "0", "--png", "."], "is a directory"),
}


@pytest.mark.parametrize("name", list(SCAN_PROBES))
def test_scan_refuses(name, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    extra, message = SCAN_PROBES[name]
    code, err = probe(["scan", WORLD] + extra, capsys)
    assert code == 2 and "error:" in err and message in err and "Traceback" not in err, err
    assert list(tmp_path.iterdir()) == [] and not Path("/nonexistent-subsume-probe").exists()


PLAN_PROBES = {
    "start outside the arena": (["--start", "-5", "-5"], "--start (-5, -5) is outside the arena"),
    "start inside the box": (["--start", "1.5", "1.0"], "--start (1.5, 1) is inside obstacle box"),
    "start just off the arena": (["--start", "3.01", "1.0"], "outside the arena [0, 3] x [0, 2]"),
    "goal inside the box": (["--goal", "1.3", "0.6"], "--goal (1.3, 0.6) is inside obstacle box"),
    "goal nan": (["--goal", "nan", "1"], "not a finite number"),
    "goal 401 digits": (["--goal", "1" * 401, "1"], "argument --goal"),
    "output in a missing directory": (["-o", "/nonexistent-subsume-probe/p.png"], "does not exist"),
    "output is a directory": (["-o", "."], "is a directory"),
}


@pytest.mark.parametrize("name", list(PLAN_PROBES))
def test_plan_refuses(name, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    extra, message = PLAN_PROBES[name]
    code, err = probe(["plan", WORLD] + extra, capsys)
    assert code == 2 and "error:" in err and message in err and "Traceback" not in err, err
    assert list(tmp_path.iterdir()) == [] and not Path("/nonexistent-subsume-probe").exists()


def test_good_inputs_still_run(tmp_path, monkeypatch, capsys):
    """The same commands with valid values answer (so the probes above fail for their reason)."""
    monkeypatch.chdir(tmp_path)
    assert main(RUN + ["--start", "0.4", "1.0", "0", "--seed", str(2**32 - 10), "--trials", "2"]) == 0
    assert main(["scan", WORLD, "--pose", "0.5", "1", "0", "--tick", "3", "--noise"]) == 0
    assert main(["plan", WORLD, "--start", "0.4", "0.3", "--goal", "2.6", "1.7", "-o", "p.png"]) == 0
    # the lab's documented example: a start nearer a wall than the planner's disc is fine for plan
    assert (
        main(
            [
                "plan",
                str(ROOT / "examples/lab/obstacles.wrl"),
                "--start",
                "0.1",
                "0.1",
                "--goal",
                "0.9",
                "0.9",
                "-o",
                "lab.png",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert "reached" in out and "inputs:" in out and "Dijkstra waypoints" in out
    assert (tmp_path / "p.png").exists()


def test_plan_says_when_the_map_has_no_way(tmp_path, capsys):
    world = tmp_path / "walled.yaml"
    world.write_text(
        "world: walled\narena: [3.0, 2.0]\nobstacles:\n  - {name: wall, rect: [1.4, 0.0, 1.6, 2.0]}\n"
        "starts: [[0.4, 1.0, 0.0]]\ngoal: {at: [2.6, 1.0]}\n"
    )
    assert main(["plan", str(world), "-o", str(tmp_path / "p.png")]) == 0
    assert "no way from the start to the goal" in capsys.readouterr().out
    assert main(["plan", str(PAPER / "world.yaml"), "-o", str(tmp_path / "p.png")]) == 0
    assert "no way" not in capsys.readouterr().out
