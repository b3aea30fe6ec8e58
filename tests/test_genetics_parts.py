"""The evolution's parts, each alone: fitness cache, run directory, stage schedule, stop rule."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from support.genetics_helpers import PAPER_STACK, tiny_config

from subsume.genetics.cache import FitnessCache
from subsume.genetics.checkpoint import (
    HISTORY_FIELDS,
    Champion,
    HistoryRow,
    RunState,
    StageBest,
    bits_to_hex,
    hex_to_bits,
)
from subsume.genetics.ga import GA, GAParams, GAState
from subsume.genetics.parallel import InProcess
from subsume.genetics.prepare import prepare
from subsume.genetics.rundir import RunDir
from subsume.genetics.schedule import StageSchedule
from subsume.genetics.scoring import Timing
from subsume.yamlio import SpecError


@pytest.fixture(scope="module")
def prep(tmp_path_factory):
    return prepare(PAPER_STACK, "avoider", tiny_config(tmp_path_factory.mktemp("cfg"), generations=2, max_steps=20))


def test_cache_simulates_each_table_once_per_context(prep):
    sched = StageSchedule(prep, 3)
    timing = Timing()
    cache = FitnessCache(prep.encoding, InProcess(), timing)
    rng = np.random.default_rng(0)
    pop = prep.encoding.random(rng, 4)
    pop = np.concatenate([pop, pop[:2]])  # two repeats
    cache.use(sched.key(0, 0), sched.context(0, 0))
    f = cache.evaluate(pop)
    assert cache.reset_counter() == 4 and len(cache) == 4
    assert f[4] == f[0] and f[5] == f[1]
    episodes = timing.episodes
    again = cache.evaluate(pop)
    assert np.array_equal(again, f) and cache.reset_counter() == 0 and timing.episodes == episodes
    cache.use(sched.key(0, 0), sched.context(0, 0))  # the same key keeps the memory
    assert len(cache) == 4
    cache.use(sched.key(1, 0), sched.context(1, 0))  # another stage: other scenarios, fresh memory
    assert len(cache) == 0
    other = cache.evaluate(pop[:4])
    assert cache.reset_counter() == 4 and not np.array_equal(other, f[:4])
    assert set(cache.terms_of(pop[0])) >= {"reached", "path", "stuck"}


def test_schedule_contexts_are_seeded_per_stage(prep):
    a, b, c = StageSchedule(prep, 3), StageSchedule(prep, 3), StageSchedule(prep, 4)
    assert [a.key(s, g) for s, g in ((0, 0), (0, 5), (1, 2))] == [(0, 0), (0, 0), (1, 0)]
    assert a.total_generation(1, 3) == prep.config.stages[0].generations + 3
    ca, cb, cc = a.context(1), b.context(1), c.context(1)
    assert np.array_equal(ca.scenarios.seeds, cb.scenarios.seeds)
    assert not np.array_equal(ca.scenarios.seeds, cc.scenarios.seeds)
    assert ca.token != cc.token and len(ca.scenarios.starts) == 3 * 2  # 3 starts x 2 noise draws
    assert a.context(0).scenarios.size == 1


def test_run_directory_round_trip_and_resume_check(tmp_path):
    d = RunDir(tmp_path / "run")
    d.create()
    pop = np.random.default_rng(1).integers(0, 2, size=(5, 37)).astype(np.uint8)
    rng = np.random.default_rng(2)
    ga = GAState(3, pop, np.linspace(1, 0, 5), rng.bit_generator.state, [0.1, 0.5, 0.9], 40)
    champ = Champion(
        bits=bits_to_hex(pop[2]), score=0.7, terms={"reached": 0.5}, stage=0, generation=2, total_generation=4
    )
    row = HistoryRow(
        stage=1,
        stage_name="a",
        generation=3,
        total_generation=5,
        best=1.0,
        mean=0.5,
        worst=0.0,
        diversity=0.25,
        best_reached=1.0,
        best_path=0.5,
        validation=0.7,
        validation_reached=0.5,
        champion_validation=0.7,
    )
    plain = replace(row, validation=None, validation_reached=None, champion_validation=None)
    rs = RunState(
        stage=1,
        ga=ga,
        history=[plain, row],
        stage_bests=[StageBest(stage="a", generations=3, best=1.0, stopped_early=True, terms={"reached": 1.0})],
        elapsed=12.5,
        champion=champ,
    )
    meta = {"seed": 1, "layer": "x", "stack_digest": "s", "config_digest": "c", "env_digest": "e", "length": 37}
    d.save_generation(rs, meta)
    header = (d / "history.csv").read_text().splitlines()[0].split(",")
    assert tuple(header) == HISTORY_FIELDS
    lines = (d / "history.csv").read_text().splitlines()
    assert lines[1].split(",")[10:13] == ["", "", ""] and lines[2].split(",")[10:13] == ["0.7", "0.5", "0.7"]
    back = d.resume(meta)
    assert back.history == [plain, row]  # typed rows, validation columns absent where there is no set
    assert np.array_equal(back.ga.population, pop) and np.array_equal(back.ga.fitness, ga.fitness)
    assert back.ga.rng_state == ga.rng_state and back.elapsed == 12.5 and back.stage == 1
    assert back.champion == champ and back.stage_bests == rs.stage_bests
    assert np.array_equal(hex_to_bits(back.champion.bits, 37), pop[2])
    with pytest.raises(SpecError, match="config_digest differs"):
        d.resume({**meta, "config_digest": "other"})
    d.clear()
    assert not d.has_checkpoint() and not (d / "history.csv").exists()
    with pytest.raises(SpecError, match="not a run directory"):
        d.read_info()


def test_one_stop_rule_with_stage_settings():
    ga = GA(GAParams(population=4, epsilon=None, patience=2), 8)
    s = GAState(3, np.zeros((4, 8), np.uint8), np.zeros(4), {}, [0.0, 0.5, 0.52, 0.53])
    assert not ga.should_stop(s, generations=10)  # the GA's own: no epsilon
    assert ga.should_stop(s, generations=10, epsilon=0.1, patience=2)  # a stage's: gained 0.03 over 2
    assert not ga.should_stop(s, generations=10, epsilon=0.01, patience=2)
    assert ga.should_stop(s, generations=3)


def test_rescore_keeps_generation_and_rng():
    ga = GA(GAParams(population=4), 6)
    rng = np.random.default_rng(0)
    pop = rng.integers(0, 2, size=(4, 6)).astype(np.uint8)
    s = ga.start(rng, pop, lambda p: p.sum(axis=1).astype(float))
    s = ga.step(s, lambda p: p.sum(axis=1).astype(float))
    r = ga.rescore(s, lambda p: -p.sum(axis=1).astype(float))
    assert r.generation == s.generation and r.rng_state == s.rng_state
    assert list(r.fitness) == sorted(r.fitness, reverse=True) and r.fitness[0] == -float(
        s.population.sum(axis=1, dtype=np.int64).min()
    )
    assert len(r.best_history) == len(s.best_history) and r.evaluations == s.evaluations + 4
