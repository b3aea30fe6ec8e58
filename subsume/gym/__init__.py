"""Gymnasium environments over the batched simulator (extra ``[gym]``: ``gymnasium``).

Importing this package registers ``subsume/Navigate-v0``::

    import gymnasium, subsume.gym
    env = gymnasium.make("subsume/Navigate-v0", world="examples/paper/world.yaml", robot="paper")
    venv = gymnasium.make_vec("subsume/Navigate-v0", num_envs=64, vectorization_mode="vector_entry_point",
                              world="examples/paper/world.yaml")

:class:`NavigateEnv` is one robot, :class:`NavigateVectorEnv` many robots in one batched
simulator (the same kernels as ``run_episodes``; env ``i`` of a vector reset with seed ``s``
runs exactly as a single env reset with seed ``s + i``), and :class:`StackPolicy` drives
either with a behaviour stack, so a stack is a baseline beside any learned policy.
"""

from __future__ import annotations

try:
    import gymnasium  # noqa: F401 - imported only to learn whether the extra is there
except ImportError as e:  # pragma: no cover - the extra is missing
    from subsume.errors import MissingExtra

    raise MissingExtra("gym", e.name or "gymnasium") from e

from gymnasium.envs.registration import register, registry

from subsume.gym.env import ENV_ID, NavigateEnv
from subsume.gym.policy import StackPolicy
from subsume.gym.vector import NavigateVectorEnv

__all__ = ["ENV_ID", "NavigateEnv", "NavigateVectorEnv", "StackPolicy"]

if ENV_ID not in registry:
    register(
        id=ENV_ID, entry_point="subsume.gym.env:NavigateEnv", vector_entry_point="subsume.gym.vector:NavigateVectorEnv"
    )
