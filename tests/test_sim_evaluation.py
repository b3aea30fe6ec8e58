"""The one evaluator (subsume.sim.evaluation): the Wilson interval, the same trials for every
entry, one world as a list of one, the trials' seeds as documented."""

from __future__ import annotations

import numpy as np
import pytest
from support.genetics_helpers import EVOLVE_WORLD, PAPER_STACK

from subsume.sim.episodes import run_episodes
from subsume.sim.evaluation import Case, Entry, evaluate, markdown, trial_seeds, wilson
from subsume.sim.robot import load_robot
from subsume.sim.world_spec import load_world
from subsume.stack_spec import load_stack


def test_wilson_interval_solves_its_defining_equation():
    z = 1.959963984540054
    for k, n in [(95, 100), (50, 100), (3, 20), (1, 7)]:
        lo, hi = wilson(k, n)
        p = k / n
        for bound in (lo, hi):  # the score interval's ends satisfy (p - b)^2 = z^2 b (1 - b) / n
            assert (p - bound) ** 2 == pytest.approx(z * z * bound * (1 - bound) / n, rel=1e-9)
        assert lo < p < hi
    assert wilson(95, 100) == pytest.approx((0.8882, 0.9785), abs=1e-4)
    assert wilson(0, 50)[0] == 0.0 and wilson(50, 50)[1] == 1.0
    assert wilson(0, 0) == (0.0, 1.0)


def test_wilson_interval_covers_95_percent():
    rng = np.random.default_rng(0)
    n, reps = 100, 4000
    for p in (0.5, 0.9, 0.97):
        ks = rng.binomial(n, p, size=reps)
        cover = np.mean([lo <= p <= hi for lo, hi in (wilson(int(k), n) for k in ks)])
        assert 0.93 < cover < 0.975, (p, cover)


def test_trial_seeds_are_the_documented_streams():
    one = trial_seeds(3, 12)
    assert np.array_equal(one, np.random.SeedSequence([3, 0x4556]).generate_state(12, dtype=np.uint32))
    w2 = trial_seeds(3, 12, 2)
    assert np.array_equal(w2, np.random.SeedSequence([3, 0x4556, 2]).generate_state(12, dtype=np.uint32))
    assert not np.array_equal(one, w2) and len(set(one.tolist())) == 12


def test_one_world_is_a_list_of_one_and_every_entry_gets_the_same_trials():
    world = load_world(EVOLVE_WORLD)
    stack, robot = load_stack(PAPER_STACK), load_robot("paper")
    entries = [Entry(name="a", robot=robot, stack=stack), Entry(name="b", robot=robot, stack=stack)]
    table = evaluate([Case.of(world)], entries, 10, seed=3, max_steps=60)
    a, b = (table.row_dict(r) for r in table.rows)
    assert a | {"name": "b"} == b
    # the very episodes of one run_episodes call on the documented trials
    starts = np.asarray(world.starts, dtype=np.float64)
    eps = run_episodes(stack, world, robot, starts[np.arange(10) % len(starts)], trial_seeds(3, 10), max_steps=60)
    s = table.rows[0].summary()
    assert s.successes == int(np.sum(eps.reached)) and s.trials == 10
    assert s.hits_per_trial == float(np.mean(eps.n_stuck)) and s.final_dist_m == float(np.mean(eps.dist_dest))
    assert s.mean_steps == float(np.mean(eps.n_steps))
    assert table.as_dict()["worlds"] == 1 and table.families == {"other": 1}
    md = markdown(table)
    assert md.splitlines()[0].startswith("| controller | reached | rate [95% CI]") and md.count("\n| ") == 2


def test_baselines_run_on_the_same_trials_in_every_world():
    world = load_world(EVOLVE_WORLD)
    robot = load_robot("paper")
    cases = [Case.of(world), Case.of(world)]
    entries = [Entry(name="pf", robot=robot, baseline="potential-fields")]
    table = evaluate(cases, entries, 4, seed=1, max_steps=40)
    row = table.rows[0]
    assert row.summary().trials == 8 and len(row.reached) == 2
    # two worlds: each draws its own seeds, so the same world gives other trials
    first, second = table.rows[0].steps
    assert first.shape == second.shape == (4,)
