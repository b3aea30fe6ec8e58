"""The batched 2D robot simulator (extra ``[sim]``): worlds, the lab's files, robots, noise,
the laser, motion, episodes, planning and metrics.

Everything here uses :mod:`subsume` (stacks and the engine); the core never imports it.
Importing it does no work: numba's kernel cache is checked against the sources
(:mod:`subsume.sim.kernel_cache`) when the first kernel is about to be needed.
"""
