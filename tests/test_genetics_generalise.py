"""benchmarks/generalise.py at smoke size: it evolves, evaluates every row, and its verdicts match its figures."""

from __future__ import annotations

import json
import re
import subprocess
import sys

from support.genetics_helpers import ROOT


def test_generalise_quick_figures_and_verdicts(tmp_path):
    r = subprocess.run(
        [sys.executable, "benchmarks/generalise.py", "--quick", "--out", str(tmp_path)],
        check=False,
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=600,
    )
    assert r.returncode == 0, r.stderr
    out = r.stdout
    verdicts = re.findall(
        r"^(navigator reached|navigator hits/trial|worst seed reached|worst perturbation)\s+"
        r"([0-9.]+)\s+floor (>=|<=) ([0-9.]+): (OK|MISSED)",
        out,
        re.MULTILINE,
    )
    assert len(verdicts) == 4
    for _, value, op, floor, verdict in verdicts:
        met = float(value) >= float(floor) if op == ">=" else float(value) <= float(floor)
        assert verdict == ("OK" if met else "MISSED")
    doc = json.loads((tmp_path / "results.json").read_text())
    names = [row["name"] for row in doc["rows"]]
    for needle in (
        "navigator (2 seeds)",
        "navigator seed 2",
        "seek alone",
        "avoid alone",
        "follow alone",
        "no follow",
        "potential-fields",
        "potential-fields+map",
        "hand follower",
        "hand avoider over seek",
        "random follow table",
    ):
        assert any(needle in n for n in names), needle
    assert len(doc["perturbed"]) == 5
    for row in doc["rows"] + doc["perturbed"]:
        # pooled rows hold every seed's trials
        n = 5 * (2 if row["name"].startswith("navigator (") or row["name"].startswith("navigator, ") else 1)
        assert row["trials"] == n and doc["worlds"] * doc["trials"] == 5
        assert sum(f["trials"] for f in row["families"].values()) == n and len(row["families"]) == 5
        assert 0.0 <= row["rate"] <= 1.0 and row["hits_per_trial"] >= 0
    nav = doc["rows"][0]
    assert f"navigator reached      {nav['rate']:.3f}" in out
