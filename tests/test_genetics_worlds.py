"""Evolution over many generated worlds: resampled training sets, a validation champion, exact resume."""

from __future__ import annotations

import csv

import numpy as np
import pytest
from support.genetics_helpers import PAPER_STACK

from subsume.genetics.checkpoint import DETERMINISTIC_FIELDS
from subsume.genetics.config import load_config
from subsume.genetics.evolve import Evolution
from subsume.genetics.prepare import prepare
from subsume.yamlio import SpecError, SpecErrors

MANY = """evolve: many
robot: paper
layer: {{states: 4, inputs: [FL, FR, L, R], directions: [forward, left, right], fixed: {{mag: 15}}}}
ga: {{population: 8, crossover: 0.8, mutation: 0.02, generations: {generations}}}
fitness: {{K1: 10, K2: 200, K3: 3, K4: 0.5, K5: 0, K6: 5, max_steps: 40}}
train: {{generate: {{family: [clutter, u-trap], count: 2, seed: 7, params: {{starts: 2}}}}, resample: {resample}}}
validation: {{generate: {{family: [clutter, u-trap], count: 2, seed: {vseed}, params: {{starts: 2}}}}}}
"""


def _config(tmp_path, generations=4, resample=1, vseed=8, name="many.yaml"):
    p = tmp_path / name
    p.write_text(MANY.format(generations=generations, resample=resample, vseed=vseed))
    return p


class Stop(Exception):
    pass


def _rows(run):
    with open(run / "history.csv") as fh:
        return [tuple(r[k] for k in DETERMINISTIC_FIELDS) for r in csv.DictReader(fh)]


def test_resampled_training_set_resumes_exactly_and_validation_picks_the_champion(tmp_path):
    prep = prepare(PAPER_STACK, "avoider", _config(tmp_path))
    full = Evolution(prep, 4, tmp_path / "full").run()

    def interrupt(row):
        if row.generation == 2:
            raise Stop  # as a kill right after generation 2's checkpoint

    with pytest.raises(Stop):
        Evolution(prep, 4, tmp_path / "cut", progress=interrupt).run()
    resumed = Evolution(prep, 4, tmp_path / "cut").run(resume=True)
    assert _rows(tmp_path / "cut") == _rows(tmp_path / "full")
    assert np.array_equal(resumed.best, full.best)

    rows = full.history
    # a new sample every generation: the parents were re-scored, so 'new' counts them too
    assert all(r.new_evaluations >= 8 for r in rows[1:])
    assert all(r.validation is not None for r in rows)
    best_val = max(r.validation for r in rows if r.validation is not None)
    assert full.validation is not None and full.validation.score == best_val == rows[-1].champion_validation
    # the champion is the first generation that reached the best validation score
    first = next(r for r in rows if r.validation == best_val)
    assert full.validation.total_generation == first.total_generation
    # other GA seeds train on other worlds: the first generation's training scores differ
    other = Evolution(prep, 5, tmp_path / "other").run()
    assert other.history[0].best != rows[0].best


def test_world_set_config_errors(tmp_path):
    with pytest.raises(SpecError, match="validation generator uses the training generator's seed"):
        prepare(PAPER_STACK, "avoider", _config(tmp_path, resample=0, vseed=7))
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        MANY.format(generations=1, resample=1, vseed=8).replace(
            "train: {generate:", "train: {worlds: nowhere/, x: 1, generate:"
        )
    )
    with pytest.raises(SpecErrors) as e:
        load_config(bad)
    text = str(e.value)
    assert "exactly one of worlds: or generate:" in text or "unknown key" in text


def test_training_folder_sampled_and_validation_kept_apart(tmp_path):
    from subsume.sim.families import write_set

    files = write_set(["clutter", "doors"], 4, 11, tmp_path / "train")
    cfg = tmp_path / "folder.yaml"
    cfg.write_text(
        MANY.format(generations=1, resample=1, vseed=8).replace(
            "train: {generate: {family: [clutter, u-trap], count: 2, seed: 7, params: {starts: 2}}, resample: 1}",
            "train: {worlds: train/, sample: 2, resample: 1, starts: 1}",
        )
    )
    prep = prepare(PAPER_STACK, "avoider", cfg)
    assert prep.training is not None
    a = prep.training.train_worlds(0, 0, 1)
    b = prep.training.train_worlds(0, 1, 1)
    assert len(a) == 2 and {w.source for w in a} <= {str(f.resolve()) for f in files}
    assert [w.source for w in a] == [w.source for w in prep.training.train_worlds(0, 0, 1)]
    assert [w.source for w in a] != [w.source for w in b] or len(files) == 2
    res = Evolution(prep, 1, tmp_path / "run").run()
    assert res.validation is not None and "validation champion" in res.layer.notes
    cfg.write_text(
        cfg.read_text().replace(
            "validation: {generate: {family: [clutter, u-trap], count: 2, seed: 8, params: {starts: 2}}}",
            "validation: {worlds: train/000-*.yaml}",
        )
    )
    with pytest.raises(SpecError, match="shares 1 world file"):
        prepare(PAPER_STACK, "avoider", cfg)


def test_many_worlds_on_worker_processes_equal_in_process(tmp_path):
    from subsume.genetics.parallel import Processes

    prep = prepare(PAPER_STACK, "avoider", _config(tmp_path, generations=2))
    ref = Evolution(prep, 6, tmp_path / "a").run()
    backend = Processes(2)
    try:
        res = Evolution(prep, 6, tmp_path / "b", backend).run()
    finally:
        backend.close()
    assert _rows(tmp_path / "a") == _rows(tmp_path / "b") and np.array_equal(ref.best, res.best)
