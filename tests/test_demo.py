"""The README's main job, end to end, as a user runs it."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_demo_evolves_evaluates_and_synthesizes(tmp_path):
    out = tmp_path / "demo"
    proc = subprocess.run(
        [sys.executable, "-m", "subsume.cli.main", "demo", "-o", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    hand, evolved, random_table = json.loads((out / "evaluation.json").read_text())["rows"]
    assert evolved["trials"] == 100 and evolved["successes"] >= 95  # the paper's 95 of 100
    assert hand["trials"] == evolved["trials"] == random_table["trials"]
    assert random_table["successes"] < evolved["successes"]
    synth = json.loads((out / "synth" / "report.json").read_text())
    assert synth["total"]["bram"] == 1 and synth["total"]["fmax_mhz"] > 12  # one BRAM, faster than a board clock
    for picture in ("stack.png", "hand.png", "evolve/fitness.png", "evolve/paths.png"):
        assert (out / picture).read_bytes()[:4] == b"\x89PNG"
    for recording in ("hand.rrd", "evolve/best.rrd"):
        assert (out / recording).stat().st_size > 10_000
    report = (out / "report.txt").read_text()
    assert "evolved avoider: reached" in report and "synthesis (ice40-up5k)" in report
    assert "cocotb + Icarus vs Machine" in proc.stdout and "equal" in proc.stdout
