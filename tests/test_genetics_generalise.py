"""benchmarks/generalise.py at smoke size: it evolves, evaluates every row, and its figures agree
with each other and with the simulator run one row at a time."""

from __future__ import annotations

import json

import numpy as np
import pytest
from support.benchmarks import load_benchmark

from subsume.sim.episodes import run_episodes
from subsume.sim.evaluation import trial_seeds
from subsume.sim.robot import resolve_robot
from subsume.stack_spec import load_stack

bench = load_benchmark("generalise")


@pytest.mark.slow
def test_generalise_quick_figures_agree(tmp_path):
    f = bench.measure([1, 2], worlds=5, trials=1, max_steps=200, out=tmp_path, quick=True)
    assert f is not None
    names = [r.name for r in f.table.rows]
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
    assert len(f.perturbed.rows) == 5 and len(f.table.cases) == 5
    by_name = {r.name: r for r in f.table.rows}
    pooled = by_name["navigator (2 seeds)"].summary()
    seeds = [by_name[f"navigator seed {s}"].summary() for s in (1, 2)]
    # the pooled row holds every seed's trials, and its rate is theirs together
    assert pooled.trials == 10 and pooled.successes == sum(s.successes for s in seeds)
    assert f.per_seed == {1: seeds[0].rate, 2: seeds[1].rate}
    assert [v.value for v in f.verdicts[:1]] == [pooled.rate] and f.verdicts[2].value == min(f.per_seed.values())
    for table in (f.table, f.perturbed):
        for r in table.rows:
            d = table.row_dict(r)
            assert sum(fam["trials"] for fam in d["families"].values()) == d["trials"] and len(d["families"]) == 5
    # the seeds' navigators ran in one batch: seed 2's trial in world 0 is the one it runs alone
    stack = load_stack(tmp_path / "seed2" / "stack_evolved.yaml")
    case = f.table.cases[0]
    eps = run_episodes(
        stack, case.world, resolve_robot(stack=stack)[0], case.starts[:1], trial_seeds(0, 1, 0), max_steps=200
    )
    row = by_name["navigator seed 2"]
    assert bool(row.reached[0][0]) == bool(eps.reached[0]) and row.steps[0][0] == float(eps.n_steps[0])
    doc = json.loads((tmp_path / "results.json").read_text())
    assert [r["name"] for r in doc["rows"]] == names and doc["per_seed"] == {"1": seeds[0].rate, "2": seeds[1].rate}
    assert np.isclose(doc["rows"][0]["rate"], pooled.rate)
