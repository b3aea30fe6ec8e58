"""Lint and types: ``ruff check``, ``ruff format --check`` and mypy on the package pass
(their settings are in pyproject.toml), and every remaining suppression says why."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _tool(name: str) -> str:
    path = shutil.which(name, path=str(Path(sys.executable).parent)) or shutil.which(name)
    assert path, f"{name} is not installed (the test extra installs it)"
    return path


def _run(*cmd: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)


def test_ruff_check() -> None:
    r = _run(_tool("ruff"), "check", "--no-cache", ".")
    assert r.returncode == 0, r.stdout + r.stderr


def test_ruff_format() -> None:
    r = _run(_tool("ruff"), "format", "--check", "--no-cache", ".")
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.slow
def test_mypy() -> None:
    r = _run(_tool("mypy"), "--no-incremental")
    assert r.returncode == 0, r.stdout[-5000:] + r.stderr


def test_every_suppression_gives_a_reason() -> None:
    bare = []
    files = [p for d in ("subsume", "genetics", "hdl", "tests", "benchmarks") for p in (ROOT / d).rglob("*.py")]
    for path in sorted({p.resolve() for p in files}):
        for n, line in enumerate(path.read_text().splitlines(), 1):
            m = re.search(r"#\s*(noqa(?::\s*[A-Z0-9, ]+)?|type:\s*ignore(?:\[[\w, -]+\])?)(.*)$", line)
            # a reason is words after the codes, e.g. "E402 - imported after sys.path is set"
            if m and not re.search(r"[a-z]{3,}", m.group(2)):
                bare.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert bare == []
