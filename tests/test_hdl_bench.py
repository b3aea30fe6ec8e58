"""Smoke test of benchmarks/hdl_scaling.py at a tiny size (1 and 2 layers)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_hdl_scaling_quick(tmp_path: Path) -> None:
    png, rows_json, md = tmp_path / "scaling.png", tmp_path / "rows.json", tmp_path / "table.md"
    proc = subprocess.run(
        [
            sys.executable,
            str(ROOT / "benchmarks" / "hdl_scaling.py"),
            "--quick",
            "--work",
            str(tmp_path / "work"),
            "--plot",
            str(png),
            "--json",
            str(rows_json),
            "--md",
            str(md),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = json.loads(rows_json.read_text())
    assert [r["layers"] for r in rows] == [1, 2]
    for r in rows:
        assert r["bram"] == r["layers"]  # one BRAM per paper-sized layer
        assert r["latency_bare"] == 1 and r["latency_registered"] == 2
        assert r["fmax_mhz"] > 0 and r["machine_per_s"] > 0 and r["batch_per_s"] > 0
        assert 0 < r["fmax_min_mhz"] <= r["fmax_mhz"]
        # the pipelined mode: 4 stages, latency 1 + 4 edges whatever the depth
        assert r["pipeline"] == 4 and r["latency_pipeline"] == 5 and 0 < r["pipe_fmax_min_mhz"] <= r["pipe_fmax_mhz"]
    assert png.stat().st_size > 10_000
    assert "| layers |" in md.read_text() and "latency constant: True" in proc.stdout
    assert "pipeline latency constant: True ([5] edges; expected 5)" in proc.stdout
