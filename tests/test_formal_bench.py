"""benchmarks/formal.py at a tiny size (1 and 2 layers, BRAM ROMs): its figures, not its printout."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest
from support.benchmarks import load_benchmark

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow


def test_formal_benchmark_quick(tmp_path: Path) -> None:
    bench = load_benchmark("formal")
    result = bench.run([1, 2], tmp_path, ("bram",))
    assert [r.layers for r in result.rows] == [1, 2] and [r.nodes for r in result.rows] == [0, 1]
    assert result.passed and all(r.proofs["bram"].proved for r in result.rows)
    first, second = (r.proofs["bram"] for r in result.rows)
    assert first.ratio == 1.0 and second.seconds > 0 and second.ratio == second.seconds / first.seconds
    assert all(r.depth >= 3 for r in result.rows)
    # one proof that does not close fails the run
    failed = replace(result.rows[1], proofs={"bram": replace(second, proved=False)})
    assert not bench.FormalTimes(roms=("bram",), rows=(result.rows[0], failed)).passed
    assert "FAILED" in bench.markdown(bench.FormalTimes(roms=("bram",), rows=(failed,)))


def test_formal_benchmark_main_exits_on_its_floor(tmp_path: Path) -> None:
    rows = tmp_path / "rows.json"
    assert load_benchmark("formal").main(["--quick", "--json", str(rows)]) == 0
    assert [r["proofs"]["bram"]["proved"] for r in json.loads(rows.read_text())] == [True, True]
