"""benchmarks/hdl_scaling.py at a tiny size (1 and 2 layers): its figures, not its printout."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest
from support.benchmarks import load_benchmark

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow


def test_hdl_scaling_quick(tmp_path: Path) -> None:
    bench = load_benchmark("hdl_scaling")
    result = bench.run([1, 2], tmp_path / "work", quick=True)
    assert [r.layers for r in result.rows] == [1, 2]
    for r in result.rows:
        assert r.bram == r.layers  # one BRAM per paper-sized layer
        assert r.latency_bare == 1 and r.latency_registered == 2
        assert r.fmax_mhz > 0 and r.machine_per_s > 0 and r.batch_per_s > 0
        assert 0 < r.fmax_min_mhz <= r.fmax_mhz and r.fpga_per_s == r.fmax_min_mhz * 1e6  # the worst seed
        # the pipelined mode: 4 stages, latency 1 + 4 edges whatever the depth (one more at registered pins)
        assert r.pipeline == 4 and r.latency_pipeline == 5 and 0 < r.pipe_fmax_min_mhz <= r.pipe_fmax_mhz
        assert r.latency_pipeline_registered == 6
        # latency in ns at the registered pins and the worst seed's clock
        assert r.latency_ns == 2 * 1000 / r.fmax_min_mhz and r.pipe_latency_ns == 6 * 1000 / r.pipe_fmax_min_mhz
        # the microcontroller ran the same stack's C and agreed with the model on every tick
        assert r.mcu_matches_model and r.mcu_cycles > 100 and r.mcu_ns == r.mcu_cycles * 62.5
    assert result.rows[1].mcu_cycles > result.rows[0].mcu_cycles  # one more layer, more cycles
    whats = [f.what for f in result.floors]
    assert whats[:2] == ["decision latency", "pipeline 4 latency"] and any("per decision" in w for w in whats)
    assert result.passed
    # a floor is held to what was measured: a latency that grew with N fails it
    grown = [result.rows[0], replace(result.rows[1], latency_bare=2, latency_pipeline=6)]
    assert [f.met for f in bench.floors(grown)][:2] == [False, False]
    assert not bench.Scaling(rows=tuple(grown), batch=result.batch, floors=tuple(bench.floors(grown))).passed
    # the pipelined latency must stay flat in ns, and the FPGA must be 100x the microcontroller
    slow = [result.rows[0], replace(result.rows[1], pipe_fmax_min_mhz=result.rows[0].pipe_fmax_min_mhz / 2)]
    assert [f.met for f in bench.floors(slow) if "in ns" in f.what] == [False]
    close = [replace(result.rows[1], mcu_cycles=1.0)]
    assert [f.met for f in bench.floors(close) if "per decision" in f.what] == [False]
    # an Fmax floor applies to its size: the pipelined 16 layers at 140 MHz worst seed is under 150
    sixteen = replace(result.rows[0], layers=16, pipe_fmax_min_mhz=140.0, pipe_fmax_mhz=160.0)
    assert [f.met for f in bench.floors([sixteen]) if "pipeline 4, worst seed" in f.what] == [False]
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
