"""evaluate across worlds: per-family rates, baselines on the same trials, perturbations, clean errors."""

from __future__ import annotations

import json

import pytest
from support.genetics_helpers import PAPER_STACK, ROOT, cli

from subsume.errors import UserError
from subsume.sim.evaluation import parse_perturb, perturb_robot
from subsume.sim.robot import load_robot


@pytest.fixture(scope="module")
def worlds(tmp_path_factory):
    out = tmp_path_factory.mktemp("worlds")
    cli("worlds", "generate", "--family", "clutter,u-trap", "--count", "4", "--seed", "5", "-o", str(out))
    return out


def test_across_worlds_json_rows_and_families(worlds, tmp_path):
    save = tmp_path / "e.json"
    cli(
        "evaluate",
        str(PAPER_STACK),
        str(PAPER_STACK),
        "--random",
        "avoider",
        "--worlds",
        str(worlds),
        "--trials",
        "3",
        "--max-steps",
        "120",
        "--baseline",
        "potential-fields",
        "--save",
        str(save),
    )
    doc = json.loads(save.read_text())
    assert doc["worlds"] == 4 and doc["families"] == {"clutter": 2, "u-trap": 2}
    names = [r["name"] for r in doc["rows"]]
    assert names[-2:] == ["random avoider table", "potential-fields"] and len(names) == 4
    for r in doc["rows"]:
        assert r["trials"] == 12 and 0 <= r["successes"] <= 12 and r["ci95"][0] <= r["rate"] <= r["ci95"][1]
        assert set(r["families"]) == {"clutter", "u-trap"}
        assert sum(f["trials"] for f in r["families"].values()) == 12
        assert r["hits_per_trial"] >= 0 and r["final_dist_m"] >= 0
    # the same stack twice: the same trials give the very same numbers
    a, b = doc["rows"][0], doc["rows"][1]
    assert {k: v for k, v in a.items() if k != "name"} == {k: v for k, v in b.items() if k != "name"}
    assert save.with_suffix(".md").read_text().count("\n| ") >= 4


def test_clean_errors_for_goals_and_starts(worlds):
    wrl = ROOT / "examples/lab/bug.wrl"
    r = cli("evaluate", str(PAPER_STACK), "--world", str(wrl), "--trials", "2", check=False)
    assert r.returncode == 2 and "no goal" in r.stderr and "--goal" in r.stderr and "Traceback" not in r.stderr
    r = cli(
        "evaluate",
        str(PAPER_STACK),
        "--world",
        str(ROOT / "examples/paper/world.yaml"),
        "--starts",
        "1.5,1.0,0",
        "--trials",
        "2",
        check=False,
    )
    assert r.returncode == 2 and "inside obstacle box" in r.stderr and "Traceback" not in r.stderr
    r = cli(
        "evaluate",
        str(PAPER_STACK),
        "--world",
        str(wrl),
        "--goal",
        "0.9",
        "0.9",
        "--starts",
        "0.1,0.1,0.5",
        "--trials",
        "2",
        "--max-steps",
        "30",
        "--json",
    )
    assert json.loads(r.stdout)["rows"][0]["trials"] == 2
    r = cli("evaluate", str(PAPER_STACK), "--worlds", str(worlds), "--perturb", "noise=2", check=False)
    assert r.returncode == 2 and "Nx or" in r.stderr


def test_perturbations_change_the_robot_model():
    p = parse_perturb("noise=2x,advance=+10%,turn=-10%,max_range=2.0,threshold=+20%")
    assert p == {
        "noise": ("x", 2.0),
        "advance": ("x", 1.1),
        "turn": ("x", 0.9),
        "max_range": ("=", 2.0),
        "threshold": ("x", 1.2),
    }
    base = load_robot("paper")
    r = perturb_robot(base, p)
    assert r.turn_noise.scale == 2 * base.turn_noise.scale and r.range_noise.scale == 2 * base.range_noise.scale
    assert r.advance[15] == pytest.approx(1.1 * base.advance[15]) and r.turn[15] == pytest.approx(0.9 * base.turn[15])
    assert r.max_range == 2.0
    regions = [(a, b) for a, b in zip(base.inputs, r.inputs) if a.kind == "region"]
    assert regions and all(b.threshold == pytest.approx(1.2 * a.threshold) for a, b in regions)
    with pytest.raises(UserError, match="unknown key"):
        parse_perturb("speed=2x")
