"""Every command against bad arguments, bad paths and hostile files (the first sweep of hostile probes).

Each probe runs the real ``subsume`` entry point in this process and must end with exit
status 2, an ``error:`` line on standard error and no traceback; files the user already
had must be byte for byte what they were. The hostile inputs are real: ``/dev/zero``, a
FIFO nobody writes, a directory, a 1.5 KB alias bomb, 20,000 nested brackets.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest
from support.genetics_helpers import tiny_config

from subsume.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "examples/paper"
STACK = str(PAPER / "stack.yaml")
WORLD = str(PAPER / "world.yaml")
LAYER = str(ROOT / "layers/avoid.yaml")

ALIAS_BOMB = (
    "\n".join(
        ["notes: x", "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
        + [f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 9) + "]" for i in range(8)]
    )
    + "\n"
)


@pytest.fixture(scope="module")
def hostile(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    d = tmp_path_factory.mktemp("hostile")
    fifo = d / "fifo.yaml"
    os.mkfifo(fifo)
    (d / "bomb.yaml").write_text(ALIAS_BOMB)
    assert len(ALIAS_BOMB) < 1600
    (d / "deep.yaml").write_text("[" * 20000 + "]" * 20000 + "\n")
    (d / "digits.yaml").write_text(Path(WORLD).read_text().replace("[3.0, 2.0]", "[" + "9" * 401 + ", 2.0]"))
    nan = tiny_config(d, name="nan_config.yaml")
    nan.write_text(nan.read_text().replace("K1: 10", "K1: .nan"))
    assert "K1: .nan" in nan.read_text()
    for name, old, new in [
        ("tournament", "population: 16,", "population: 16, tournament: 500,"),
        ("inside", "starts: [[0.4, 1.75, 0.0]]", "starts: [[1.5, 1.0, 0.0]]"),
        ("far_goal", "starts: [[0.4, 1.75, 0.0]]", "starts: [[0.4, 1.75, 0.0]], goal: [9.0, 9.0]"),
        ("draws", "noise_draws: 2", "noise_draws: 10000"),
    ]:
        p = tiny_config(d, name=f"{name}.yaml")
        assert old in p.read_text()
        p.write_text(p.read_text().replace(old, new))
    draws = d / "draws.yaml"  # 6 starts x 10,000 draws: more episodes per table than one batch
    assert "[0.4, 0.6, 0.0]]" in draws.read_text()
    draws.write_text(
        draws.read_text().replace(
            "[0.4, 0.6, 0.0]]", "[0.4, 0.6, 0.0], [0.4, 0.7, 0.0], [0.4, 0.8, 0.0], [0.4, 1.2, 0.0]]"
        )
    )
    inputs = ", ".join(f"i{k}" for k in range(40))
    (d / "wide.yaml").write_text(
        f"layer: wide\nstates: 2\ninputs: [{inputs}]\n"
        "table:\n  0: {any: {next: 0, dir: forward, mag: 0}}\n"
        "  1: {any: {next: 0, dir: forward, mag: 0}}\n"
    )
    (d / "adir").mkdir()
    robot = (ROOT / "subsume/sim/robots/paper.yaml").read_text()
    assert "rays: 682" in robot
    (d / "rays.yaml").write_text(robot.replace("rays: 682", "rays: 1000000000"))
    (d / "unicode.yaml").write_text(
        "layer: u\nstates: 1\ninputs: [\u00e9]\ntable:\n  0: {any: {next: 0, dir: forward, mag: 0}}\n"
    )
    return {
        k: str(v)
        for k, v in {
            "fifo": fifo,
            "bomb": d / "bomb.yaml",
            "deep": d / "deep.yaml",
            "digits": d / "digits.yaml",
            "nan_config": d / "nan_config.yaml",
            "tournament": d / "tournament.yaml",
            "inside": d / "inside.yaml",
            "far_goal": d / "far_goal.yaml",
            "draws": d / "draws.yaml",
            "rays": d / "rays.yaml",
            "unicode": d / "unicode.yaml",
            "wide": d / "wide.yaml",
            "dir": d / "adir",
        }.items()
    }


def run(argv: list[str], capsys: pytest.CaptureFixture) -> tuple[int, str]:
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse's own errors
        rc = exc.code
    return rc, capsys.readouterr().err


def refused(argv: list[str], capsys: pytest.CaptureFixture, *says: str) -> str:
    rc, err = run(argv, capsys)
    assert rc == 2, f"exit {rc} for {argv}: {err}"
    assert "error:" in err and "Traceback" not in err, err
    for word in says:
        assert word in err, f"{word!r} not in {err!r}"
    return err


# (name, argv with {placeholders} from the hostile fixture, words the message must hold)
PROBES = [
    # hostile files, in each file kind
    ("stack /dev/zero", ["check", "/dev/zero"], "not a regular file"),
    ("stack fifo", ["check", "{fifo}"], "not a regular file"),
    ("stack directory", ["check", "{dir}"], "directory"),
    ("alias bomb", ["check", "{bomb}"], "aliases expand"),
    ("deep nesting", ["check", "{deep}"], "nest"),  # ours past 64 levels, or libyaml's own limit while it reads ahead
    ("layer 40 inputs", ["table", "{wide}"], "inputs"),
    ("layer /dev/urandom", ["table", "/dev/urandom"], "not a regular file"),
    ("world /dev/zero", ["scan", "/dev/zero", "--pose", "1", "1", "0"], "not a regular file"),
    ("world 401 digits", ["scan", "{digits}", "--pose", "1", "1", "0"], "arena"),
    ("robot /dev/zero", ["scan", WORLD, "--pose", "1", "1", "0", "--robot", "/dev/zero"], "not a regular file"),
    ("robot 10^9 rays", ["scan", WORLD, "--pose", "1", "1", "0", "--robot", "{rays}"], "rays"),
    ("layer unicode name", ["check", "{unicode}"], "identifier"),
    (
        "config /dev/zero",
        ["evolve", STACK, "--layer", "avoider", "--config", "/dev/zero", "--out", "{dir}/r"],
        "not a regular file",
    ),
    ("config K1 nan", ["evolve", STACK, "--layer", "avoider", "--config", "{nan_config}", "--out", "{dir}/r"], "K1"),
    (
        "config tournament > population",
        ["evolve", STACK, "--layer", "avoider", "--config", "{tournament}", "--out", "{dir}/r"],
        "tournament",
    ),
    (
        "curriculum start in obstacle",
        ["evolve", STACK, "--layer", "avoider", "--config", "{inside}", "--out", "{dir}/r"],
        "inside obstacle",
    ),
    (
        "curriculum goal outside",
        ["evolve", STACK, "--layer", "avoider", "--config", "{far_goal}", "--out", "{dir}/r"],
        "outside the arena",
    ),
    (
        "curriculum episodes per table",
        ["evolve", STACK, "--layer", "avoider", "--config", "{draws}", "--out", "{dir}/r"],
        "episodes per table",
    ),
    ("evaluate world fifo", ["evaluate", STACK, "--world", "{fifo}", "--trials", "1"], "not a regular file"),
    # numbers out of range
    ("evaluate negative trials", ["evaluate", STACK, "--world", WORLD, "--trials", "-1"], "--trials"),
    ("evaluate huge trials", ["evaluate", STACK, "--world", WORLD, "--trials", "100000000"], "--trials"),
    (
        "evaluate trials x steps",
        ["evaluate", STACK, "--world", WORLD, "--trials", "1000000", "--max-steps", "1000"],
        "robot-steps",
    ),
    ("evaluate huge seed", ["evaluate", STACK, "--world", WORLD, "--seed", "9" * 30], "--seed"),
    ("evaluate negative seed", ["evaluate", STACK, "--world", WORLD, "--seed", "-3"], "--seed"),
    ("evaluate steps 1e9", ["evaluate", STACK, "--world", WORLD, "--max-steps", "1000000000"], "--max-steps"),
    ("evaluate starts nan", ["evaluate", STACK, "--world", WORLD, "--starts", "nan,1,0"], "--starts"),
    ("evolve workers 0", ["evolve", STACK, "--workers", "0"], "--workers"),
    ("evolve workers -2", ["evolve", STACK, "--workers", "-2"], "--workers"),
    ("evolve seed -1", ["evolve", STACK, "--seed", "-1"], "--seed"),
    ("hdl check -5", ["hdl", STACK, "--check", "-5"], "--check"),
    ("synth freq nan", ["synth", STACK, "--freq", "nan"], "--freq"),
    ("synth seeds 0", ["synth", STACK, "--seeds", "0"], "--seeds"),
    ("run steps 1e9", ["run", STACK, "--world", WORLD, "--steps", "1000000000"], "--steps"),
    ("run seed huge", ["run", STACK, "--world", WORLD, "--seed", "9" * 40], "--seed"),
    ("scan pose nan", ["scan", WORLD, "--pose", "nan", "1", "0"], "nan"),
    ("scan tick -1", ["scan", WORLD, "--pose", "1", "1", "0", "--tick", "-1"], "--tick"),
    ("plan start outside", ["plan", WORLD, "--start", "-5", "-5"], "outside"),
    # output paths
    ("graph unknown format", ["graph", STACK, "-o", "{dir}/g.xyz"], "format"),
    ("graph into a directory", ["graph", STACK, "-o", "{dir}"], "is a directory"),
    ("graph into a missing directory", ["graph", STACK, "-o", "/nonexistent-subsume/d/g.png"], "does not exist"),
    ("schema into a missing directory", ["schema", "-o", "/nonexistent-subsume/d/s.json"], "does not exist"),
    (
        "table -o into a missing directory",
        ["table", LAYER, "--minimise", "-o", "/nonexistent-subsume/d/l.yaml"],
        "does not exist",
    ),
    ("schema into /proc", ["schema", "-o", "/proc/subsume-schema.json"], "/proc"),
    ("hdl -o a file", ["hdl", STACK, "-o", LAYER], "is a file"),
    ("synth -o a file", ["synth", STACK, "-o", LAYER], "is a file"),
    (
        "synth json = md",
        ["synth", STACK, "-o", "{dir}/s", "--json", "{dir}/r.json", "--md", "{dir}/r.json"],
        "one file",
    ),
    ("evaluate save not json", ["evaluate", STACK, "--world", WORLD, "--save", "{dir}/notes.md"], ".json"),
    (
        "evaluate save missing dir",
        ["evaluate", STACK, "--world", WORLD, "--save", "/nonexistent/dir/r.json"],
        "does not exist",
    ),
    (
        "evolve out is a file",
        ["evolve", STACK, "--layer", "avoider", "--config", str(PAPER / "evolve.yaml"), "--out", LAYER],
        "is a file",
    ),
    ("resume not a run", ["evolve", "--resume", "{dir}"], "run directory"),
]


@pytest.mark.parametrize("argv, says", [(p[1], p[2:]) for p in PROBES], ids=[p[0] for p in PROBES])
def test_probe_is_a_clear_error(argv, says, hostile, capsys):
    before = {p: p.read_bytes() for p in (Path(STACK), Path(WORLD), Path(LAYER))}
    refused([a.format(**hostile) for a in argv], capsys, *[s for s in says if s])
    assert {p: p.read_bytes() for p in before} == before
    assert not Path("/nonexistent-subsume").exists()


def test_broken_pipe_is_quiet(tmp_path):
    import subprocess
    import sys

    # a reader that goes away after one line: no BrokenPipeError traceback, success
    p = subprocess.run(
        f"{sys.executable} -m subsume.cli.main table {LAYER} --format bin | head -1",
        shell=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    assert p.stdout.count("\n") == 1 and "Traceback" not in p.stderr and "Error" not in p.stderr


def test_evaluate_save_keeps_a_users_table_and_writes_json_and_md_together(tmp_path, capsys):
    (tmp_path / "results.md").write_text("my notes\n")
    refused(
        [
            "evaluate",
            STACK,
            "--world",
            WORLD,
            "--trials",
            "1",
            "--max-steps",
            "5",
            "--save",
            str(tmp_path / "results.json"),
        ],
        capsys,
        "--force",
    )
    assert (tmp_path / "results.md").read_text() == "my notes\n" and not (tmp_path / "results.json").exists()
    # a new name: both files; again: its own table is replaced without --force
    out = tmp_path / "fresh.json"
    for _ in range(2):
        rc, err = run(
            ["evaluate", STACK, "--world", WORLD, "--trials", "1", "--max-steps", "5", "--save", str(out)], capsys
        )
        assert rc == 0, err
    doc = json.loads(out.read_text())
    assert isinstance(doc, dict) and len(doc["rows"]) == 1 and "| controller |" in out.with_suffix(".md").read_text()
    assert not list(tmp_path.glob(".*.tmp"))


def test_hdl_out_replaces_only_its_own_files(tmp_path, capsys):
    out = tmp_path / "build"
    out.mkdir()
    (out / "mine.txt").write_text("keep")
    refused(["hdl", STACK, "-o", str(out)], capsys, "mine.txt", "--force")
    assert sorted(p.name for p in out.iterdir()) == ["mine.txt"]

    fresh = tmp_path / "hw"
    assert run(["hdl", str(ROOT / "examples/three_layers.yaml"), "-o", str(fresh)], capsys)[0] == 0
    first = {p.relative_to(fresh).as_posix() for p in fresh.rglob("*") if p.is_file()}
    assert run(["hdl", STACK, "-o", str(fresh)], capsys)[0] == 0
    second = {p.relative_to(fresh).as_posix() for p in fresh.rglob("*") if p.is_file()}
    # the earlier stack's files are gone, the new stack's are there; nothing of anyone else was touched
    assert "layers/seek.v" in first and "layers/seek.v" not in second and "layers/avoider.v" in second
    assert not any(".subsume-staging-" in p for p in second)
    assert run(["hdl", STACK, "-o", str(out), "--force"], capsys)[0] == 0
    assert (out / "mine.txt").read_text() == "keep"


def test_evolve_write_refuses_a_layer_file_another_stack_uses(tmp_path, capsys):
    # a copy of the paper example: stack_evolved.yaml points at layers/avoider_evolved.yaml
    shutil.copytree(PAPER, tmp_path / "examples/paper")
    shutil.copytree(ROOT / "layers", tmp_path / "layers")
    target = tmp_path / "layers/avoider_evolved.yaml"
    before = target.read_bytes()
    refused(
        [
            "evolve",
            str(tmp_path / "examples/paper/stack_evolved.yaml"),
            "--layer",
            "avoider",
            "--config",
            str(PAPER / "evolve.yaml"),
            "--out",
            str(tmp_path / "run"),
            "--write",
        ],
        capsys,
        "--force",
        str(target),
    )
    assert target.read_bytes() == before
