"""benchmarks/evolve.py at a tiny size: its figures agree with each other and with the simulator."""

from __future__ import annotations

import numpy as np
import pytest
from support.benchmarks import load_benchmark

bench = load_benchmark("evolve")


@pytest.mark.slow
def test_benchmark_quick_figures_agree():
    f = bench.measure(quick=True, sample=6, process_sample=1, dask="local")
    # the split adds up to the wall time (the GA's share is what the other two leave)
    assert f.sim_s > 0 and f.fitness_s > 0 and f.sim_s + f.fitness_s + f.ga_s == pytest.approx(f.wall_s)
    assert f.generations == 3 and f.episodes > 0 and f.robot_steps >= f.episodes
    # one generation scored afresh in a batch gives the GA's own fitness of the final population
    assert f.generation_tables == f.population == 12
    assert np.array_equal(f.batched_fitness, f.final_fitness)
    # each sampled episode run alone, in one batch and in a separate process: the very same episode
    assert f.sample_steps_alone == f.sample_steps_batched and len(f.sample_steps_alone) == 6
    assert f.process_steps == f.sample_steps_alone[:1]
    assert f.per_episode_s > 0 and f.per_process_s > 0 and f.batched_s > 0
    # Dask: the same fitness, table by table
    assert f.dask is not None and f.dask.workers == 2 and np.array_equal(f.dask.fitness, f.batched_fitness)
    assert f.dask.robot_steps == f.batched_robot_steps
