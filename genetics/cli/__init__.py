"""``subsume evolve`` and ``subsume evaluate``: arguments in, a service called, its result printed."""

from __future__ import annotations

from subsume.cli.args import Subcommands
from subsume.genetics.cli.evaluate import register_evaluate
from subsume.genetics.cli.evolve import register_evolve

__all__ = ["register"]


def register(sub: Subcommands) -> None:
    """Add ``evolve`` and ``evaluate`` to the ``subsume`` parser."""
    register_evolve(sub)
    register_evaluate(sub)
