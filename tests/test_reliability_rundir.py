"""Run directories: owned by one run, resumed only from a verified checkpoint of unchanged inputs.

One real tiny evolution (the paper stack in a lab ``.wrl`` world) is run once; each probe
works on a copy of its run directory. Locks are taken by real processes and released by
real kills; worker processes are real ``--workers`` pools.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from support.genetics_helpers import PAPER_STACK, ROOT, cli

from subsume.cli.main import main
from subsume.genetics.runlock import RunLock

CONFIG = """evolve: tiny
world: {world}
robot: paper
layer: {{states: 4, inputs: [FL, FR, L, R], directions: [forward, left, right], fixed: {{mag: 15}}}}
ga: {{population: 8, crossover: 0.8, mutation: 0.02}}
fitness: {{K1: 10, K2: 200, K3: 3, K4: 0.5, K5: 0, max_steps: 20}}
curriculum:
  - {{name: one, generations: 3, starts: [[0.15, 0.2, 0.0]]}}
"""
WORLD = "world: labbox\nwrl: obstacle.wrl\nstarts: [[0.15, 0.2, 0.0]]\ngoal: [0.85, 0.8]\n"


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("inputs")
    for name in ("obstacle.wrl", "obstacle.top"):
        shutil.copy(ROOT / "examples/lab" / name, d / name)
    (d / "world.yaml").write_text(WORLD)
    (d / "tiny.yaml").write_text(CONFIG.format(world=d / "world.yaml"))
    run = d / "run"
    cli(
        "evolve",
        str(PAPER_STACK),
        "--layer",
        "avoider",
        "--config",
        str(d / "tiny.yaml"),
        "--out",
        str(run),
        "--trials",
        "0",
        "--no-pictures",
        "--quiet",
    )
    return run


@pytest.fixture
def run_copy(finished: Path, tmp_path: Path) -> Path:
    """A copy of the finished run, with its inputs (the config names the world by absolute path)."""
    run = tmp_path / "run"
    shutil.copytree(finished, run)
    return run


def resume(run: Path, capsys: pytest.CaptureFixture, *extra: str) -> tuple[int, str]:
    try:
        rc = main(["evolve", "--resume", str(run), "--trials", "0", "--no-pictures", "--quiet", *extra])
    except SystemExit as exc:
        rc = exc.code
    return rc, capsys.readouterr().err


def refused(run: Path, capsys: pytest.CaptureFixture, *says: str) -> str:
    rc, err = resume(run, capsys)
    assert rc == 2 and "error:" in err and "Traceback" not in err, err
    for word in says:
        assert word in err, f"{word!r} not in {err!r}"
    return err


def test_an_unchanged_finished_run_resumes(run_copy, capsys):
    rc, err = resume(run_copy, capsys)
    assert rc == 0, err


def test_a_locked_run_directory_is_refused(run_copy, capsys):
    with RunLock(run_copy):
        err = refused(run_copy, capsys, "in use by another run", f"pid {os.getpid()}")
        rc = main(
            [
                "evolve",
                str(PAPER_STACK),
                "--layer",
                "avoider",
                "--config",
                str(run_copy / "config.yaml"),
                "--out",
                str(run_copy),
                "--fresh",
                "--trials",
                "0",
                "--quiet",
            ]
        )
        assert rc == 2 and "in use" in capsys.readouterr().err
    assert (run_copy / "checkpoint.npz").exists(), err  # the refused --fresh deleted nothing


def test_a_killed_runs_lock_is_taken_over(tmp_path):
    code = (
        "import time\nfrom subsume.genetics.runlock import RunLock\n"
        f"RunLock({str(tmp_path)!r}).acquire()\nprint('locked', flush=True)\ntime.sleep(60)"
    )
    holder = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(Exception, match="in use"):
            RunLock(tmp_path).acquire()
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    lock = RunLock(tmp_path).acquire()
    try:
        assert lock.took_over and f"pid {holder.pid}" in lock.took_over
    finally:
        lock.release()


def test_a_changed_wrl_is_refused(run_copy, finished, capsys):
    wrl = finished.parent / "obstacle.wrl"
    text = wrl.read_text()
    try:
        wrl.write_text(text.replace("obs1 .40 .55", "obs1 .42 .55"))
        refused(run_copy, capsys, "input file changed", "obstacle.wrl")
    finally:
        wrl.write_text(text)


@pytest.mark.parametrize("damage", ["zeroed", "truncated", "foreign"])
def test_a_damaged_checkpoint_is_a_clear_error(run_copy, capsys, damage):
    ck = run_copy / "checkpoint.npz"
    data = ck.read_bytes()
    ck.write_bytes(
        {"zeroed": bytes(len(data)), "truncated": data[: len(data) // 2], "foreign": b"PK\x03\x04 not a checkpoint"}[
            damage
        ]
    )
    err = refused(run_copy, capsys, "checkpoint is damaged")
    assert "allow_pickle" not in err


def test_a_checkpoint_without_its_history_rows_is_refused(run_copy, capsys):
    lines = (run_copy / "history.csv").read_text().splitlines()
    (run_copy / "history.csv").write_text("\n".join(lines[:-2]) + "\n")  # two generations behind
    refused(run_copy, capsys, "history.csv has")


def test_a_deleted_checkpoint_is_not_a_silent_restart(run_copy, capsys):
    (run_copy / "checkpoint.npz").unlink()
    refused(run_copy, capsys, "no checkpoint")
    assert (run_copy / "history.csv").read_text().count("\n") > 1


def test_a_fresh_run_into_a_used_directory_needs_fresh(run_copy, capsys):
    (run_copy / "checkpoint.npz").unlink()  # history alone is still a run
    rc = main(
        [
            "evolve",
            str(PAPER_STACK),
            "--layer",
            "avoider",
            "--config",
            str(run_copy / "config.yaml"),
            "--out",
            str(run_copy),
            "--trials",
            "0",
            "--quiet",
        ]
    )
    assert rc == 2 and "--fresh" in capsys.readouterr().err


@pytest.mark.parametrize(
    "bad",
    [("--layer", "avoid"), ("--config", "missing.yaml"), ("--write", "{run}/config.yaml")],
    ids=["layer", "config", "write"],
)
def test_a_fresh_run_with_a_bad_input_leaves_the_old_run_as_it_was(run_copy, capsys, bad):
    before = {p: p.read_bytes() for p in run_copy.rglob("*") if p.is_file() and p.name != ".lock"}
    args = {"--layer": "avoider", "--config": str(run_copy / "config.yaml")}
    flag, value = bad[0], bad[1].format(run=run_copy)
    extra = [flag, value] if flag == "--write" else []
    if flag != "--write":
        args[flag] = value
    argv = ["evolve", str(PAPER_STACK), "--layer", args["--layer"], "--config", args["--config"]]
    rc = main([*argv, "--out", str(run_copy), "--fresh", "--trials", "0", "--quiet", *extra])
    err = capsys.readouterr().err
    assert rc == 2 and "error:" in err, err
    after = {p: p.read_bytes() for p in run_copy.rglob("*") if p.is_file() and p.name != ".lock"}
    assert after == before


ORPHAN = """
import os, signal
from subsume.genetics.parallel import Processes
if __name__ == "__main__":
    backend = Processes(2)
    pids = {f.result() for f in [backend.pool.submit(os.getpid) for _ in range(16)]}
    print(" ".join(map(str, pids)), flush=True)
    os.kill(os.getpid(), signal.SIGKILL)
"""


def test_workers_die_with_a_killed_parent(tmp_path):
    script = tmp_path / "parent.py"
    script.write_text(ORPHAN)
    parent = subprocess.Popen(
        [sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT
    )
    pids = [int(p) for p in parent.stdout.readline().split()]
    parent.wait()
    assert pids and parent.returncode == -signal.SIGKILL
    alive = list(pids)
    for _ in range(100):  # a wait, not a timed assertion: they must go, however long it takes here
        alive = [p for p in alive if _alive(p)]
        if not alive:
            break
        time.sleep(0.1)
    for p in alive:  # never leave them behind, even when the test fails
        os.kill(p, signal.SIGKILL)
    assert not alive


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie is dead; only the re-parented orphan reaps it
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except OSError:
        return False


def test_a_big_population_is_scored_in_bounded_batches_with_the_same_fitness():
    from support.genetics_helpers import EVOLVE_WORLD

    from subsume.genetics.encoding import Encoding
    from subsume.genetics.fitness import make_scenarios
    from subsume.genetics.model import Weights
    from subsume.genetics.prepare import wire_layer
    from subsume.genetics.scoring import EvalContext, evaluate_words
    from subsume.layer import TableLayer
    from subsume.sim.robot import load_robot
    from subsume.sim.world_spec import load_world
    from subsume.stack_spec import load_stack

    geom = TableLayer("avoider", 4, (("FL", 1), ("FR", 1), ("L", 1), ("R", 1)))
    world = load_world(EVOLVE_WORLD)
    sc = make_scenarios(world, np.array([[0.4, 1.0, 0.0], [0.4, 1.4, 0.0]]), 2, [1, 2], max_steps=30, noise=True)
    ctx = EvalContext(
        wire_layer(load_stack(PAPER_STACK), "avoider", geom),
        "avoider",
        world,
        load_robot("paper"),
        sc,
        Weights(K1=10, K2=200, K3=3, K4=0.5, K5=1),
    )
    enc = Encoding(geom)
    words = enc.decode(enc.random(np.random.default_rng(5), 7))
    whole = evaluate_words(ctx, words, max_batch=10_000)
    pieces = evaluate_words(ctx, words, max_batch=sc.size * 2)  # 4 batches of <= 2 tables
    assert np.array_equal(whole.fitness, pieces.fitness)
    assert whole.robot_steps == pieces.robot_steps


def test_resume_takes_over_the_lock_of_a_killed_run(run_copy, capsys):
    code = (
        f"from subsume.genetics.runlock import RunLock\nRunLock({str(run_copy)!r}).acquire()\n"
        "import os, signal\nos.kill(os.getpid(), signal.SIGKILL)\n"
    )
    killed = subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=False)
    assert killed.returncode == -signal.SIGKILL
    rc = main(["evolve", "--resume", str(run_copy), "--trials", "0", "--no-pictures"])
    err = capsys.readouterr().err
    assert rc == 0 and "taking it over" in err, err
