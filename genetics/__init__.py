"""genetics: find a layer's table with a genetic algorithm while the other layers stay frozen.

:mod:`subsume.genetics.encoding` maps tables to bit chromosomes, :mod:`subsume.genetics.ga` is the GA
(Vasconcelos, roulette, tournament), :mod:`subsume.genetics.fitness` the paper's fitness,
:mod:`subsume.genetics.evolve` the layered, curriculum-driven, checkpointed driver,
:mod:`subsume.genetics.evaluate` success rates with confidence intervals, and
:mod:`subsume.genetics.parallel` where the simulations run (in-process, processes, Dask).
"""

from subsume.genetics.encoding import Constraints, Encoding, Gene
from subsume.genetics.ga import GA, GAParams, GAState, diversity, rank, vasconcelos_pairs

__all__ = ["Constraints", "Encoding", "GA", "GAParams", "GAState", "Gene", "diversity", "rank", "vasconcelos_pairs"]
