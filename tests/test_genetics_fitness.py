"""The paper's fitness on real episodes, and the evaluate command."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from support.genetics_helpers import EVOLVE_WORLD, PAPER_STACK, cli

from subsume.genetics.encoding import Encoding
from subsume.genetics.fitness import combine, make_scenarios
from subsume.genetics.model import Weights
from subsume.genetics.prepare import wire_layer
from subsume.genetics.scoring import EvalContext, evaluate_words
from subsume.layer import TableLayer
from subsume.sim.evaluation import wilson
from subsume.sim.robot import load_robot
from subsume.sim.world_spec import load_world
from subsume.stack_spec import load_stack


def test_formula_term_by_term():
    w = Weights(K1=2, K2=10, K3=3, K4=4, K5=5, K6=7)
    terms = {k: np.array([v]) for k, v in dict(dist=1.0, steps=20, stuck=2, back=3, path=0.5, reached=1).items()}
    assert combine(w, terms)[0] == pytest.approx(2 / 2 + 10 / 20 + 3 / 3 + 4 / 4 + 5 * 0.5 + 7)


def _tables() -> tuple:
    """An 8-state FL/FR/L/R layer: one table that always drives ahead, one that stands still."""
    geom = TableLayer("avoider", 8, (("FL", 1), ("FR", 1), ("L", 1), ("R", 1)))
    fwd = np.array([geom.make_word(0, {"dir": 0, "mag": 15}) for _ in range(geom.n_words)])
    still = np.array([geom.make_word(0, {"dir": 0, "mag": 0}) for _ in range(geom.n_words)])
    return geom, fwd, still


def _context(starts, draws=2) -> EvalContext:
    geom, _, _ = _tables()
    world = load_world(EVOLVE_WORLD)
    stack = wire_layer(load_stack(PAPER_STACK), "avoider", geom)
    sc = make_scenarios(world, np.array(starts), draws, [1, 2], max_steps=60, noise=True)
    return EvalContext(stack, "avoider", world, load_robot("paper"), sc, Weights(K1=10, K2=200, K3=3, K4=0.5, K5=1))


def test_fitness_prefers_reaching_the_goal_on_real_episodes():
    _, fwd, still = _tables()
    ctx = _context([[0.4, 1.75, 0.0]])  # the empty upper passage: driving ahead reaches the goal
    res = evaluate_words(ctx, np.stack([fwd, still]))
    assert res.terms["reached"].tolist() == [1.0, 0.0]
    assert res.terms["path"][0] > 0.8 > 0.3 > res.terms["path"][1]  # standing still covers no reference
    assert res.fitness[0] > res.fitness[1]
    assert res.robot_steps > 0 and res.sim_seconds > 0


def test_fitness_of_a_table_does_not_depend_on_its_batch():
    enc = Encoding(_tables()[0])
    words = enc.decode(enc.random(np.random.default_rng(4), 6))
    ctx = _context([[0.4, 1.0, 0.0], [0.4, 1.4, 0.0]])
    together = evaluate_words(ctx, words).fitness
    alone = np.concatenate([evaluate_words(ctx, words[i : i + 1]).fitness for i in range(6)])
    assert np.array_equal(together, alone)


def test_scenarios_are_starts_times_noise_draws():
    world = load_world(EVOLVE_WORLD)
    sc = make_scenarios(world, np.array(world.starts), 3, [7, 1], 50, True)
    assert sc.size == 3 * len(world.starts) and len(sc.references) == len(world.starts)
    assert len(set(sc.seeds.tolist())) == sc.size
    assert np.array_equal(sc.seeds, make_scenarios(world, np.array(world.starts), 3, [7, 1], 50, True).seeds)
    for ref, start in zip(sc.references, world.starts):
        assert np.allclose(ref[0], start[:2]) and np.allclose(ref[-1], world.goal, atol=0.05)


def test_evaluate_command_prints_rates_with_intervals():
    out = cli(
        "evaluate",
        str(PAPER_STACK),
        "--world",
        str(EVOLVE_WORLD),
        "--trials",
        "10",
        "--random",
        "avoider",
        "--max-steps",
        "60",
        "--json",
    ).stdout
    rows = json.loads(out)["rows"]
    assert len(rows) == 2 and rows[1]["name"] == "random avoider table"
    for r in rows:
        assert r["trials"] == 10 and 0 <= r["ci95"][0] <= r["rate"] <= r["ci95"][1] <= 1
        assert r["ci95"] == pytest.approx(list(wilson(r["successes"], 10)))
        assert not math.isnan(r["hits_per_trial"])
    text = cli(
        "evaluate",
        str(PAPER_STACK),
        "--world",
        str(EVOLVE_WORLD),
        "--trials",
        "5",
        "--max-steps",
        "30",
        "--noise",
        "off",
    ).stdout
    assert "rate [95% CI]" in text and "hits/trial" in text and "backward/trial" in text
