"""benchmarks/hdl_scaling.py at a tiny size (1 and 2 layers): its figures, not its printout."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

from support.benchmarks import load_benchmark


def test_hdl_scaling_quick(tmp_path: Path) -> None:
    bench = load_benchmark("hdl_scaling")
    result = bench.run([1, 2], tmp_path / "work", quick=True)
    assert [r.layers for r in result.rows] == [1, 2]
    for r in result.rows:
        assert r.bram == r.layers  # one BRAM per paper-sized layer
        assert r.latency_bare == 1 and r.latency_registered == 2
        assert r.fmax_mhz > 0 and r.machine_per_s > 0 and r.batch_per_s > 0
        assert 0 < r.fmax_min_mhz <= r.fmax_mhz and r.fpga_per_s == r.fmax_mhz * 1e6
        # the pipelined mode: 4 stages, latency 1 + 4 edges whatever the depth
        assert r.pipeline == 4 and r.latency_pipeline == 5 and 0 < r.pipe_fmax_min_mhz <= r.pipe_fmax_mhz
    # at these sizes only the latency floors apply, and they hold
    assert [f.what for f in result.floors] == ["decision latency", "pipeline 4 latency"]
    assert result.passed
    # a floor is held to what was measured: a latency that grew with N fails it
    grown = [result.rows[0], replace(result.rows[1], latency_bare=2, latency_pipeline=6)]
    assert not any(f.met for f in bench.floors(grown))
    assert not bench.Scaling(rows=tuple(grown), batch=result.batch, floors=tuple(bench.floors(grown))).passed
    # an Fmax floor applies to its size: 4 layers at 100 MHz worst seed is under 110
    four = replace(result.rows[0], layers=4, fmax_min_mhz=100.0, fmax_mhz=130.0)
    assert [f.met for f in bench.floors([four]) if "default mode" in f.what] == [False]
    table = bench.markdown(result.rows, result.batch)
    assert table.count("\n") == 2 + len(result.rows)
    png = tmp_path / "scaling.png"
    bench.plot(result.rows, png, result.batch)
    assert png.stat().st_size > 10_000


def test_hdl_scaling_main_exits_on_its_floors(tmp_path: Path) -> None:
    bench = load_benchmark("hdl_scaling")
    rows = tmp_path / "rows.json"
    argv = ["--quick", "--layers", "1", "--pipeline", "0", "--plot", "", "--json", str(rows)]
    assert bench.main(argv) == 0
    assert [r["layers"] for r in json.loads(rows.read_text())] == [1]
