"""The one fitness formula and its defaults: the paper experiment's weights, shared by the GA and the gym."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from subsume.sim.baselines import baseline
from subsume.sim.control import Controller, PolicyController, StackController
from subsume.sim.fitness import TERMS, Weights, best_possible, combine, potential, weights_from
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent
WEIGHTS = ("K1", "K2", "K3", "K4", "K5")


def test_the_defaults_are_the_paper_experiments_weights():
    doc = yaml.safe_load((ROOT / "examples/paper/evolve.yaml").read_text())["fitness"]
    assert Weights() == Weights(**{k: float(doc[k]) for k in WEIGHTS}, K6=float(doc.get("K6", 0.0)))


@pytest.mark.parametrize("config", sorted((ROOT / "examples").glob("*/evolve*.yaml")), ids=lambda p: p.name)
def test_every_shipped_config_names_the_weights_the_defaults_would_change(config):
    doc = yaml.safe_load(config.read_text())
    fitness = doc.get("fitness") or {}
    assert set(WEIGHTS) <= set(fitness), f"{config}: a default would decide its fitness"


def test_the_formula_term_by_term_and_its_bound():
    w = Weights(K1=2, K2=10, K3=3, K4=4, K5=5, K6=7)
    terms = {k: np.array([v], float) for k, v in dict(dist=1, steps=20, stuck=2, back=3, path=0.5, reached=1).items()}
    assert set(terms) == set(TERMS)
    assert combine(w, terms)[0] == pytest.approx(2 / 2 + 10 / 20 + 3 / 3 + 4 / 4 + 5 * 0.5 + 7)
    assert potential(w, terms["dist"], terms["stuck"], terms["back"])[0] == pytest.approx(2 / 2 + 3 / 3 + 4 / 4)
    best = {k: np.array([v], float) for k, v in dict(dist=0, steps=1, stuck=0, back=0, path=1, reached=1).items()}
    assert combine(w, best)[0] == best_possible(w)


def test_weights_from_a_mapping_keeps_the_other_defaults():
    assert weights_from({"K2": 50}) == Weights(K2=50.0)
    assert weights_from(None) == Weights()
    with pytest.raises(ValueError, match="unknown weight 'K7'"):
        weights_from({"K7": 1})


def test_stacks_baselines_and_policies_are_controllers():
    stack = load_stack(ROOT / "examples/paper/stack.yaml")
    for c in (
        StackController(stack),
        baseline("potential-fields"),
        baseline("potential-fields+map"),
        PolicyController(lambda bits: (bits[:, 0], bits[:, 0]), ["LS"]),
    ):
        assert isinstance(c, Controller), c
    assert not isinstance(stack, Controller)  # a stack is wrapped (run_episodes does it), not a controller itself
