"""Evolution on a real Dask cluster: the ``dask scheduler`` and ``dask worker`` programs on
127.0.0.1, a worker killed with SIGKILL mid-run, the scheduler killed mid-run, an address
where nobody listens. Every wait is bounded; every process is killed."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from support.genetics_helpers import PAPER_STACK, ROOT, cli, deterministic_history, result, tiny_config

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow

pytest.importorskip("distributed")

DASK = str(Path(sys.executable).with_name("dask"))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    """A scheduler and two workers (no nanny: a killed worker stays dead)."""

    def __init__(self) -> None:
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        kw = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True, env=env, cwd=ROOT)
        self.scheduler = subprocess.Popen(
            [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(self.port), "--no-dashboard"], **kw
        )
        self.workers = [
            subprocess.Popen(
                [DASK, "worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", f"w{k}"],
                **kw,
            )
            for k in range(2)
        ]

    def wait_for_workers(self, n: int, timeout: float = 90.0) -> None:
        from distributed import Client

        with Client(self.address, timeout=timeout) as c:
            c.wait_for_workers(n, timeout=timeout)

    def wait_busy(self, name: str, timeout: float = 60.0) -> bool:
        """True once worker ``name`` is computing a task (polled through the scheduler)."""
        from distributed import Client

        with Client(self.address, timeout=timeout) as c:
            deadline = time.monotonic() + timeout
            while time.monotonic() < deadline:
                addr = [a for a, w in c.scheduler_info()["workers"].items() if w.get("name") == name]
                if addr and c.processing(workers=addr).get(addr[0]):
                    return True
                time.sleep(0.005)
        return False

    def kill(self) -> None:
        for p in [*self.workers, self.scheduler]:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=30)


@pytest.fixture
def cluster():
    c = Cluster()
    try:
        c.wait_for_workers(2)
        yield c
    finally:
        c.kill()


def _args(cfg: Path, out: Path, *extra: str) -> list[str]:
    return [
        "evolve",
        str(PAPER_STACK),
        "--layer",
        "avoider",
        "--config",
        str(cfg),
        "--seed",
        "5",
        "--out",
        str(out),
        "--trials",
        "0",
        "--no-pictures",
        "--quiet",
        *extra,
    ]


def _start(args: list[str]) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "subsume.cli.main", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )


def _wait_rows(proc: subprocess.Popen, run: Path, rows: int, timeout: float = 180.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        hist = run / "history.csv"
        if hist.exists() and len(hist.read_text().splitlines()) - 1 >= rows:
            return
        time.sleep(0.01)
    raise AssertionError(f"the run did not reach generation {rows} (exit {proc.poll()})")


def _finish(proc: subprocess.Popen, timeout: float = 300.0) -> tuple[str, str]:
    try:
        return proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)


def _same_run(a: Path, b: Path) -> None:
    assert deterministic_history(a) == deterministic_history(b)
    assert result(a)["best_chromosome_sha256"] == result(b)["best_chromosome_sha256"]
    assert (a / "layers/avoider.yaml").read_bytes() == (b / "layers/avoider.yaml").read_bytes()


def test_a_worker_killed_mid_run_changes_nothing(tmp_path, cluster):
    cfg = tiny_config(tmp_path, population=32, generations=6, max_steps=80)
    local, dask = tmp_path / "local", tmp_path / "dask"
    cli(*_args(cfg, local))
    proc = _start(_args(cfg, dask, "--dask", cluster.address))
    try:
        _wait_rows(proc, dask, 2)
        assert cluster.wait_busy("w0"), "worker w0 never got a chunk"
        victim = cluster.workers[0]
        os.killpg(victim.pid, signal.SIGKILL)  # while it computes a chunk of a generation
        victim.wait(timeout=30)
        out, err = _finish(proc)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 0, err
    assert len(deterministic_history(dask)) > 3
    _same_run(local, dask)


def test_scheduler_lost_is_a_clear_error_and_resume_continues_exactly(tmp_path, cluster):
    cfg = tiny_config(tmp_path, population=32, generations=8, max_steps=80)
    local, cut = tmp_path / "local", tmp_path / "cut"
    cli(*_args(cfg, local))
    proc = _start(_args(cfg, cut, "--dask", cluster.address))
    try:
        _wait_rows(proc, cut, 2)
        os.killpg(cluster.scheduler.pid, signal.SIGKILL)
        cluster.scheduler.wait(timeout=30)
        out, err = _finish(proc, timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 2, err
    assert "error:" in err and "Dask scheduler" in err and "--resume" in err
    assert "Traceback" not in err
    assert not (cut / "result.json").exists()
    cli("evolve", "--resume", str(cut), "--trials", "0", "--no-pictures", "--quiet")
    _same_run(local, cut)


def test_unreachable_address_fails_fast(tmp_path):
    cfg = tiny_config(tmp_path, generations=1)
    port = free_port()  # nobody listens there
    r = cli(*_args(cfg, tmp_path / "run", "--dask", f"tcp://127.0.0.1:{port}"), check=False, timeout=25)
    assert r.returncode == 2
    assert "cannot reach the Dask scheduler" in r.stderr and "Traceback" not in r.stderr
