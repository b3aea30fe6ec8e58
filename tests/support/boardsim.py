"""Driving a clocked design and its Python model side by side in Amaranth's simulator."""

from __future__ import annotations

from typing import Any

import numpy as np


async def compare_with_model(
    ctx: Any, dut: Any, model: Any, sensors: dict[str, int], rng: np.random.Generator, cycles: int, bad: list
) -> list[str]:
    """Toggle a random sensor now and then (3 % of cycles), step the design and ``model`` one cycle
    each, and append ``(cycle, want, got)`` to ``bad`` where their ports differ. Returns the port names."""
    ports: list[str] = []
    for cycle in range(cycles):
        if rng.random() < 0.03:
            sensors[str(rng.choice(list(sensors)))] ^= 1
        for s, v in sensors.items():
            ctx.set(getattr(dut, s), v)
        await ctx.tick()
        want = model.step(sensors)
        ports = list(want)
        got = {k: ctx.get(getattr(dut, k)) for k in want}
        if got != want:
            bad.append((cycle, want, got))
    return ports
