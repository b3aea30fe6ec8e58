"""genetics: find a layer's table with a genetic algorithm while the other layers stay frozen.

:mod:`genetics.encoding` maps tables to bit chromosomes, :mod:`genetics.ga` is the GA
(Vasconcelos, roulette, tournament), :mod:`genetics.fitness` the paper's fitness,
:mod:`genetics.evolve` the layered, curriculum-driven, checkpointed driver,
:mod:`genetics.evaluate` success rates with confidence intervals, and
:mod:`genetics.parallel` where the simulations run (in-process, processes, Dask).
"""

from genetics.encoding import Constraints, Encoding, Gene
from genetics.ga import GA, GAParams, GAState, diversity, rank, vasconcelos_pairs

__all__ = ["Constraints", "Encoding", "GA", "GAParams", "GAState", "Gene", "diversity", "rank", "vasconcelos_pairs"]
