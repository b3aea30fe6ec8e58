"""The evolution driver on the real simulator: resume after a real kill, Dask, determinism, --write."""

from __future__ import annotations

import json
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from support.genetics_helpers import (
    PAPER_STACK,
    ROOT,
    cli,
    deterministic_history,
    result,
    tiny_config,
)

from subsume.genetics.checkpoint import load_checkpoint
from subsume.genetics.evolve import Evolution
from subsume.genetics.parallel import DaskBackend, InProcess
from subsume.genetics.prepare import prepare
from subsume.stack_spec import load_stack
from subsume.yamlio import SpecError


def _evolve_args(cfg: Path, out: Path, *extra: str) -> list[str]:
    return [
        "evolve",
        str(PAPER_STACK),
        "--layer",
        "avoider",
        "--config",
        str(cfg),
        "--seed",
        "3",
        "--out",
        str(out),
        "--trials",
        "0",
        "--no-pictures",
        *extra,
    ]


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM, signal.SIGINT], ids=["SIGKILL", "SIGTERM", "SIGINT"])
def test_killed_run_resumes_to_the_uninterrupted_result(tmp_path, sig):
    cfg = tiny_config(tmp_path, population=24, generations=30, max_steps=60)
    full, cut = tmp_path / "full", tmp_path / "cut"
    cli(*_evolve_args(cfg, full, "--quiet"))

    # the same run, killed by a real signal once a few generations are checkpointed
    proc = subprocess.Popen(
        [sys.executable, "-m", "subsume.cli.main", *_evolve_args(cfg, cut, "--quiet")],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    deadline = time.monotonic() + 120
    rows = 0
    while time.monotonic() < deadline and proc.poll() is None:
        hist = cut / "history.csv"
        rows = len(hist.read_text().splitlines()) - 1 if hist.exists() else 0
        if rows >= 6:
            break
        time.sleep(0.005)
    assert proc.poll() is None, "the run ended before it could be interrupted"
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode != 0
    if sig == signal.SIGINT:  # Ctrl-C: the exact command that continues the run
        assert proc.returncode == 130 and f"subsume evolve --resume {cut} --trials 0 --no-pictures" in err.decode()
    assert not (cut / "result.json").exists(), "the signal landed after the run finished"
    state, _ = load_checkpoint(cut / "checkpoint.npz")
    done = len(state.history)
    assert 6 <= done < len(deterministic_history(full))

    out = cli("evolve", "--resume", str(cut), "--trials", "0", "--no-pictures").stdout
    assert "obstacle gen" in out
    # finished exactly as if never stopped: same history, same best, same layer file
    assert deterministic_history(cut) == deterministic_history(full)
    assert result(cut)["best_chromosome_sha256"] == result(full)["best_chromosome_sha256"]
    assert result(cut)["best_fitness"] == result(full)["best_fitness"]
    assert (cut / "layers/avoider.yaml").read_bytes() == (full / "layers/avoider.yaml").read_bytes()
    a, _ = load_checkpoint(full / "checkpoint.npz")
    b, _ = load_checkpoint(cut / "checkpoint.npz")
    assert np.array_equal(a.ga.population, b.ga.population) and np.array_equal(a.ga.fitness, b.ga.fitness)


def test_resume_refuses_changed_inputs(tmp_path):
    cfg = tiny_config(tmp_path, generations=1)
    run = tmp_path / "run"
    cli(*_evolve_args(cfg, run, "--quiet"))
    # a fresh start over an existing run is refused too
    r = cli(*_evolve_args(cfg, run, "--quiet"), check=False)
    assert r.returncode == 2 and "--resume" in r.stderr
    cfg.write_text(cfg.read_text().replace("mutation: 0.02", "mutation: 0.03"))
    r = cli("evolve", "--resume", str(run), "--trials", "0", "--no-pictures", check=False)
    assert r.returncode == 2 and "config_digest differs" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.slow
def test_dask_local_cluster_equals_in_process(tmp_path):
    from distributed import Client, LocalCluster

    prep = prepare(PAPER_STACK, "avoider", tiny_config(tmp_path, generations=3))
    ref = Evolution(prep, 5, tmp_path / "inproc", InProcess(chunk=3)).run()
    again = Evolution(prep, 5, tmp_path / "again", InProcess()).run()
    assert np.array_equal(ref.best, again.best) and ref.history[-1].best == again.history[-1].best

    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster,
        Client(cluster) as client,
    ):
        backend = DaskBackend(client=client, chunk=5)  # 5 tables per task: many tasks on both workers
        res = Evolution(prep, 5, tmp_path / "dask", backend).run()
        assert len(client.scheduler_info()["workers"]) == 2
    assert np.array_equal(res.best, ref.best)
    assert [r.best for r in res.history] == [r.best for r in ref.history]
    assert [r.mean for r in res.history] == [r.mean for r in ref.history]
    other = Evolution(prep, 6, tmp_path / "other", InProcess()).run()
    assert [r.mean for r in other.history] != [r.mean for r in ref.history]


@pytest.mark.slow
def test_workers_flag_equals_in_process(tmp_path):
    cfg = tiny_config(tmp_path, generations=2)
    cli(*_evolve_args(cfg, tmp_path / "a", "--quiet"))
    cli(*_evolve_args(cfg, tmp_path / "b", "--quiet", "--workers", "2"))
    assert deterministic_history(tmp_path / "a") == deterministic_history(tmp_path / "b")
    assert result(tmp_path / "a")["best_chromosome_sha256"] == result(tmp_path / "b")["best_chromosome_sha256"]


@pytest.mark.slow
def test_run_directory_pictures_and_write(tmp_path):
    # a private copy of the paper stack: --write writes beside it
    work = tmp_path / "proj"
    (work / "layers").mkdir(parents=True)
    shutil.copy(ROOT / "layers/avoider_lab.yaml", work / "layers/avoider_lab.yaml")
    text = PAPER_STACK.read_text().replace("../../layers/", "layers/")
    (work / "stack.yaml").write_text(text)
    hand_made = (work / "stack.yaml").read_bytes()
    cfg = tiny_config(tmp_path, generations=2)
    run = tmp_path / "run"
    out = cli(
        "evolve",
        str(work / "stack.yaml"),
        "--layer",
        "avoider",
        "--config",
        str(cfg),
        "--out",
        str(run),
        "--trials",
        "20",
        "--write",
    ).stdout
    assert "best" in out and "mean" in out and "rate [95% CI]" in out
    for name in (
        "run.yaml",
        "config.yaml",
        "base_stack.yaml",
        "checkpoint.npz",
        "history.csv",
        "result.json",
        "stack.yaml",
        "layers/avoider.yaml",
        "fitness.png",
        "paths.png",
        "best.rrd",
        "evaluation.json",
    ):
        assert (run / name).stat().st_size > 0, name
    assert (run / "fitness.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    header = (run / "history.csv").read_text().splitlines()[0]
    assert header.startswith("stage,stage_name,generation,total_generation,best,mean,worst,diversity")
    evolved = load_stack(run / "stack.yaml")
    assert set(evolved.sensors) == {"FL", "FR", "L", "R"}
    assert evolved.layers["avoider"].n_states == 4
    # the run's stack describes the evolved layer, not the hand-designed one it replaced
    hand = load_stack(PAPER_STACK).notes.strip().splitlines()[0]
    assert "evolved by `subsume evolve`" in evolved.notes and hand not in evolved.notes
    assert hand not in (run / "layers/avoider.yaml").read_text()
    # --write: the layer in the library form, and a stack beside the input pointed at it with the new wiring
    written = work / "layers/avoider_evolved.yaml"
    assert written.exists()
    stack = load_stack(work / "stack_evolved.yaml")
    assert stack.layer_files["avoider"] == str(written.resolve())
    assert np.array_equal(stack.layers["avoider"].words, evolved.layers["avoider"].words)
    assert (work / "stack.yaml").read_bytes() == hand_made  # the hand-designed stack is never rewritten
    assert "evolved by `subsume evolve`" in (work / "stack_evolved.yaml").read_text().splitlines()[0]
    assert json.loads((run / "evaluation.json").read_text())["rows"][0]["trials"] == 20


def test_unknown_layer_and_robot_inputs_are_spec_errors(tmp_path):
    cfg = tiny_config(tmp_path, generations=1)
    with pytest.raises(SpecError, match="no layer 'avoid'"):
        prepare(PAPER_STACK, "avoid", cfg)
    cfg.write_text(cfg.read_text().replace("inputs: [FL, FR, L, R]", "inputs: [FL, XX]"))
    with pytest.raises(SpecError, match="no input"):
        prepare(PAPER_STACK, "avoider", cfg)


@pytest.mark.slow
def test_write_never_replaces_a_hand_made_file(tmp_path):
    work = tmp_path / "proj"
    (work / "layers").mkdir(parents=True)
    shutil.copy(ROOT / "layers/avoider_lab.yaml", work / "layers/avoider_lab.yaml")
    (work / "stack.yaml").write_text(PAPER_STACK.read_text().replace("../../layers/", "layers/"))
    (work / "mine.yaml").write_text("# my own notes\n")
    cfg = tiny_config(tmp_path, generations=1)
    before = {p: p.read_bytes() for p in work.rglob("*.yaml")}

    def evolve(out: str, *extra: str) -> subprocess.CompletedProcess:
        args = ["evolve", str(work / "stack.yaml"), "--layer", "avoider", "--config", str(cfg)]
        return cli(
            *args, "--out", str(tmp_path / out), "--trials", "0", "--no-pictures", "--quiet", *extra, check=False
        )

    for extra, said in (
        (("--write", str(work / "stack.yaml"), "--force"), "the stack being evolved"),
        (("--write", str(work / "mine.yaml"), "--force"), "did not write"),
        (("--force",), "only applies with --write"),
        (("--layers-dir", str(work)), "only applies with --write"),
    ):
        r = evolve("refused", *extra)
        assert r.returncode == 2 and said in r.stderr and "Traceback" not in r.stderr, (extra, r.stderr)
        assert not (tmp_path / "refused" / "history.csv").exists()  # refused before any generation
    assert {p: p.read_bytes() for p in work.rglob("*.yaml")} == before
    assert evolve("a", "--write").returncode == 0
    # a second --write meets the files the first one wrote: replaced only with --force
    r = evolve("b", "--write")
    assert r.returncode == 2 and "--force" in r.stderr and "avoider_evolved.yaml" in r.stderr
    assert evolve("b", "--write", "--force").returncode == 0
    assert (work / "stack.yaml").read_bytes() == before[work / "stack.yaml"]


@pytest.mark.parametrize(
    ("argv", "said"),
    [
        (["evolve", "--resume", "{run}", "--fresh"], "--fresh does not apply with --resume"),
        (["evolve", "--resume", "{run}", "--out", "{run}"], "--out does not apply with --resume"),
        (
            ["evolve", str(PAPER_STACK), "--layer", "avoider", "--config", "x.yaml", "--force"],
            "only applies with --write",
        ),
        (["evaluate", str(PAPER_STACK), "--world", "w.yaml", "--force"], "--force only applies with --save"),
    ],
    ids=["resume-fresh", "resume-out", "force-alone", "evaluate-force-alone"],
)
def test_a_flag_that_would_do_nothing_is_an_error(tmp_path, capsys, argv, said):
    from subsume.cli.main import main

    assert main([a.format(run=tmp_path) for a in argv]) == 2
    err = capsys.readouterr().err
    assert said in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []  # refused before anything was touched
