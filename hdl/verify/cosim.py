"""Run the emitted Verilog under cocotb 2 on Icarus through cocotb's own runner.

Two Icarus settings matter: cocotb's runner passes ``-g2012``,
with which Amaranth's Verilog leaves combinational outputs X at time 0, so
``build_args=["-g2005"]`` is given (the last ``-g`` wins); and an explicit timescale.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from cocotb_tools.check_results import get_results
from cocotb_tools.runner import get_runner

from subsume.hdl.build.emit import emit, top_name
from subsume.hdl.verify.vectors import Vectors
from subsume.stack import Stack

TIMESCALE = ("1ns", "1ps")


@dataclass
class CocotbResult:
    tests: int
    failed: int
    results_xml: Path
    report: dict  # what the bench wrote (e.g. its mismatch list), {} if nothing

    @property
    def passed(self) -> bool:
        return self.tests > 0 and self.failed == 0


def build(sources: Sequence[str | os.PathLike], toplevel: str, build_dir: str | os.PathLike):
    """Compile Verilog sources with Icarus; returns the runner for :func:`run_test`."""
    runner = get_runner("icarus")
    runner.build(
        sources=[str(s) for s in sources],
        hdl_toplevel=toplevel,
        build_dir=str(build_dir),
        build_args=["-g2005"],
        timescale=TIMESCALE,
        always=True,
        log_file=str(Path(build_dir) / "build.log"),
    )
    return runner


def run_test(
    runner,
    toplevel: str,
    test_module: str,
    build_dir: str | os.PathLike,
    env: Mapping[str, str],
    report: str | os.PathLike | None = None,
    name: str = "results",
) -> CocotbResult:
    """Run one cocotb test module; a failing test is returned as a result, not raised.

    Under pytest the runner exits the process (SystemExit) when a test fails; that is
    caught here so callers can assert on failures (the mutation test expects some).
    """
    build_dir = Path(build_dir)
    xml = (build_dir / f"{name}.xml").resolve()
    try:
        runner.test(
            test_module=test_module,
            hdl_toplevel=toplevel,
            build_dir=str(build_dir),
            test_dir=str(build_dir),
            extra_env=dict(env),
            results_xml=str(xml),
            timescale=TIMESCALE,
            log_file=str(build_dir / f"{name}.log"),
        )
    except SystemExit:
        pass
    try:
        tests, failed = get_results(xml)
    except RuntimeError:
        tests, failed = 0, 1
    data = {}
    if report is not None and Path(report).exists():
        data = json.loads(Path(report).read_text())
    return CocotbResult(tests=tests, failed=failed, results_xml=xml, report=data)


def replay_verilog(
    stack: Stack, vectors: Vectors, work_dir: str | os.PathLike, *, rom: str = "bram", tables=None
) -> CocotbResult:
    """Emit ``stack`` (optionally with hardware-only ``tables``), replay ``vectors`` on Icarus."""
    work = Path(work_dir)
    files = emit(stack, work / "hdl", rom=rom, tables=tables)
    vec_path = vectors.save(work / "vectors.json")
    report = work / "replay.json"
    name = top_name(stack)
    runner = build([files["verilog"]], name, work / "sim")
    return run_test(
        runner,
        name,
        "subsume.hdl.verify.benches.replay",
        work / "sim",
        {
            "SUBSUME_VECTORS": str(vec_path.resolve()),
            "SUBSUME_REGMAP": str(files["regmap"].resolve()),
            "SUBSUME_RESULT": str(report.resolve()),
        },
        report,
    )
