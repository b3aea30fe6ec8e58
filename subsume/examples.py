"""The shipped examples and layer library, found as package data (so they work from a wheel).

In a checkout ``subsume/data/examples`` and ``subsume/data/layers`` link the top-level
``examples/`` and ``layers/`` folders; a wheel carries copies at the same places, so the
relative paths inside the example files (``../../layers/...``) hold in both.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["example"]


def example(*parts: str) -> Path:
    """The path of a shipped example file or folder, e.g. ``example("paper", "world.yaml")``."""
    return Path(str(files("subsume") / "data" / "examples")).joinpath(*parts)
