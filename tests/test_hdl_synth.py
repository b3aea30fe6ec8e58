"""Synthesis with the YoWASP tools: the paper's layer in one BRAM, reports, a bitstream."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from subsume.cli.main import main
from subsume.hdl.build.synth import synthesize
from subsume.hdl.gateware.components import TableLayerHW
from subsume.hdl.verify.stacks import PAPER_SENSORS, random_layer

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent


def _paper_layer():
    # the paper's experiment: 8 states, 4 inputs (2 front, left, right), 6 output bits:
    # 128 words x 9 bits
    lay = random_layer("evolved", 8, list(PAPER_SENSORS.items()), "always", np.random.default_rng(0))
    assert (lay.n_words, lay.word_bits) == (128, 9)
    return lay


def test_paper_layer_fits_one_ice40_bram(tmp_path: Path) -> None:
    lay = _paper_layer()
    bram = synthesize(TableLayerHW(lay, rom="bram"), "paper_layer", "ice40-up5k", tmp_path / "bram")
    assert bram.ok, bram.error
    assert bram.bram == 1 and bram.cells.get("SB_RAM40_4K") == 1
    assert bram.lcs is not None and bram.lcs < 20  # the table is the BRAM, not logic
    # the read register (with an initial value for simulators) is the BRAM's own output
    # register, not a flip-flop emulating that initial value
    assert not [c for c in bram.cells if c.startswith("SB_DFF")]
    assert bram.fmax_mhz and bram.fmax_mhz > 50
    lut = synthesize(TableLayerHW(lay, rom="lut"), "paper_layer", "ice40-up5k", tmp_path / "lut")
    assert lut.ok and lut.bram == 0 and lut.lcs > bram.lcs  # the asynchronous ROM becomes LUTs


def test_cli_synth_report(tmp_path: Path, capsys) -> None:
    out = tmp_path / "syn"
    assert (
        main(["synth", str(ROOT / "examples" / "avoid_over_wander.yaml"), "--target", "ice40-up5k", "-o", str(out)])
        == 0
    )
    report = json.loads((out / "report.json").read_text())
    assert report["target"] == "ice40-up5k" and set(report["layers"]) == {"wander", "avoid"}
    total = report["total"]
    assert total["error"] is None and total["lcs"] > 0 and total["ffs"] > 0 and total["fmax_mhz"] > 0
    assert report["layers"]["avoid"]["bram"] == 1
    md = (out / "report.md").read_text()
    assert "| **total (top)** |" in md and "layer `avoid`" in md
    assert "Fmax" in capsys.readouterr().out


def test_cli_synth_ecp5(tmp_path: Path) -> None:
    out = tmp_path / "ecp5"
    assert (
        main(["synth", str(ROOT / "examples" / "avoid.yaml"), "--target", "ecp5-25k", "--no-layers", "-o", str(out)])
        == 0
    )
    total = json.loads((out / "report.json").read_text())["total"]
    # Yosys maps this small (64 x 11) ROM to ECP5 logic rather than an 18 kbit EBR
    assert total["error"] is None and total["lcs"] > 0 and total["fmax_mhz"] > 0
    assert total["cells"].get("TRELLIS_FF", 0) > 0


def test_cli_board_bitstream(tmp_path: Path) -> None:
    out = tmp_path / "icebreaker"
    # the board's own device may be named; it is what gets built
    assert (
        main(
            [
                "synth",
                str(ROOT / "examples" / "avoid.yaml"),
                "--board",
                "icebreaker",
                "--target",
                "ice40-up5k",
                "-o",
                str(out),
            ]
        )
        == 0
    )
    bitstream = out / "paper_avoider.bin"
    assert bitstream.exists() and bitstream.stat().st_size > 100_000  # a full UP5K image
    summary = json.loads((out / "board.json").read_text())
    assert summary["motor_driver"] and summary["pins"]["left_pwm"] == "PMOD1B.1"
    assert summary["pins"]["LS"] == "PMOD1A.1" and summary["target"] == "ice40-up5k"


def test_cli_board_with_another_target_is_refused(tmp_path: Path, capsys) -> None:
    out = tmp_path / "icebreaker"
    assert (
        main(
            [
                "synth",
                str(ROOT / "examples" / "avoid.yaml"),
                "--board",
                "icebreaker",
                "--target",
                "ecp5-25k",
                "-o",
                str(out),
            ]
        )
        == 2
    )
    err = capsys.readouterr().err
    assert err.startswith("error:") and "ice40-up5k" in err and "ecp5-25k" in err and "Traceback" not in err
    assert not out.exists()
