"""A contact sheet: many worlds on one PNG, a small panel each, titled by name and family."""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path

from subsume.sim.families import family_of
from subsume.sim.world import World
from subsume.viz.plot import draw_world, save_png

__all__ = ["contact_sheet"]


def contact_sheet(
    worlds: Sequence[World], path: str | os.PathLike, columns: int = 6, panel: float = 2.2, limit: int = 60
) -> Path:
    """Draw up to ``limit`` worlds in a grid of ``columns``, ``panel`` inches a side, to a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    worlds = list(worlds)[:limit]
    if not worlds:
        raise ValueError("no worlds to draw")
    cols = max(1, min(columns, len(worlds)))
    rows = math.ceil(len(worlds) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(panel * cols, panel * rows), squeeze=False)
    for ax in axes.ravel():
        ax.set_axis_off()
    for ax, world in zip(axes.ravel(), worlds):
        draw_world(ax, world)
        for x, y, th in world.starts:  # starts: a dot and a heading tick
            ax.plot([x, x + 0.15 * math.cos(th)], [y, y + 0.15 * math.sin(th)], color="#1f77b4", lw=1.0)
            ax.plot([x], [y], marker="o", color="#1f77b4", ms=3)
        ax.set_xlim(-0.05, world.width + 0.05)
        ax.set_ylim(-0.05, world.height + 0.05)
        ax.set_aspect("equal")
        fam = family_of(world)
        ax.set_title(world.name if fam is None or fam in world.name else f"{world.name} ({fam})", fontsize=7)
    fig.tight_layout()
    return save_png(fig, path)
