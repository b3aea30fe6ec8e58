"""Smoke test of benchmarks/formal.py at a tiny size (1 and 2 layers)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_formal_benchmark_quick(tmp_path: Path) -> None:
    rows_json = tmp_path / "rows.json"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "formal.py"), "--quick", "--json", str(rows_json)],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = json.loads(rows_json.read_text())
    assert [r["layers"] for r in rows] == [1, 2] and [r["nodes"] for r in rows] == [0, 1]
    assert all(r["bram_proved"] for r in rows)
    assert rows[0]["bram_ratio"] == 1.0 and rows[1]["bram_s"] > 0 and rows[1]["bram_ratio"] > 0
    assert "all proved by induction: True" in proc.stdout
