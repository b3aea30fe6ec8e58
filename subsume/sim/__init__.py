"""The batched 2D robot simulator (extra ``[sim]``): worlds, the lab's files, robots, noise,
the laser, motion, episodes, planning and metrics.

Everything here uses :mod:`subsume` (stacks and the engine); the core never imports it.
"""

from subsume.sim._kernel_cache import drop_stale_kernels

drop_stale_kernels()
