"""The sequential baseline: a stack's C on an ATmega328P at 16 MHz, cycle for cycle in simavr.

For 1, 2, 4, 8 and 16 layers (the hardware benchmark's chains: paper-sized 8-state,
4-input layers joined by suppressors), over several table seeds, it builds the generated
C (``subsume emit-c``) with avr-gcc -O2, runs a random sensor stream in simavr and reads
each decision's cycles from Timer1. Every tick's actuator messages are checked against
``Machine``. It prints cycles and microseconds per decision (mean over ticks, worst seed),
flash and RAM, and a linear fit of cycles against layers.

    python benchmarks/sequential.py [--quick] [--json FILE]

Floors (exit 1 when one is missed): every run equals the model, and the cycles grow
linearly with the layers (a straight line explains >= 98 % of the variance). The
comparison with the FPGA's nanoseconds is printed by ``benchmarks/hdl_scaling.py``.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from subsume.firmware.avr import CLOCK_HZ, MCU, run_avr  # noqa: E402 - imported after the line that makes it possible
from subsume.hdl.verify.stacks import chain_stack  # noqa: E402 - imported after the line that makes it possible

LAYERS = (1, 2, 4, 8, 16)
LINEAR_R2 = 0.98


@dataclass(frozen=True)
class Row:
    layers: int
    mean_cycles: float  # the worst seed's mean over ticks
    worst_cycles: int  # the worst tick of any seed
    mean_us: float
    worst_us: float
    flash_bytes: int
    ram_bytes: int
    seeds: int
    matches_model: bool


@dataclass(frozen=True)
class Result:
    mcu: str
    clock_hz: int
    rows: tuple[Row, ...]
    slope_cycles_per_layer: float
    intercept_cycles: float
    r2: float

    @property
    def floors_met(self) -> bool:
        return all(r.matches_model for r in self.rows) and self.r2 >= LINEAR_R2


def measure(layers: tuple[int, ...] = LAYERS, seeds: int = 5, ticks: int = 200) -> Result:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in layers:
            reps = [run_avr(chain_stack(n, seed=s), Path(tmp) / f"{n}-{s}", ticks=ticks, seed=s) for s in range(seeds)]
            worst = max(reps, key=lambda r: r.mean_cycles)
            rows.append(
                Row(
                    layers=n,
                    mean_cycles=worst.mean_cycles,
                    worst_cycles=max(r.worst_cycles for r in reps),
                    mean_us=worst.mean_ns / 1000,
                    worst_us=max(r.worst_ns for r in reps) / 1000,
                    flash_bytes=max(r.flash_bytes for r in reps),
                    ram_bytes=max(r.ram_bytes for r in reps),
                    seeds=seeds,
                    matches_model=all(r.matches_model for r in reps),
                )
            )
    x = np.array([r.layers for r in rows], float)
    y = np.array([r.mean_cycles for r in rows])
    slope, intercept = np.polyfit(x, y, 1) if len(rows) > 1 else (float(y[0]), 0.0)
    resid = y - (slope * x + intercept)
    r2 = 1.0 - float(resid @ resid) / float(((y - y.mean()) @ (y - y.mean())) or 1.0)
    return Result(MCU, CLOCK_HZ, tuple(rows), float(slope), float(intercept), r2)


def report(res: Result) -> str:
    lines = [
        f"{res.mcu} at {res.clock_hz / 1e6:g} MHz (simavr, avr-gcc -O2): one decision of an N-layer chain",
        f"{'layers':>6} {'cycles':>8} {'worst':>7} {'us':>8} {'worst us':>9} {'flash B':>8} {'RAM B':>6}  model",
    ]
    for r in res.rows:
        lines.append(
            f"{r.layers:>6} {r.mean_cycles:>8.0f} {r.worst_cycles:>7} {r.mean_us:>8.1f} {r.worst_us:>9.1f} "
            f"{r.flash_bytes:>8} {r.ram_bytes:>6}  {'equal' if r.matches_model else 'DIFFERS'}"
        )
    lines.append(
        f"fit: {res.slope_cycles_per_layer:.0f} cycles per layer + {res.intercept_cycles:.0f}, R^2 {res.r2:.4f} "
        f"(floor {LINEAR_R2}): {'met' if res.r2 >= LINEAR_R2 else 'MISSED'}"
    )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="1, 2 and 4 layers, 2 seeds, 50 ticks (a smoke run)")
    ap.add_argument("--json", type=Path, help="write the rows as JSON here")
    args = ap.parse_args(argv)
    res = measure((1, 2, 4), seeds=2, ticks=50) if args.quick else measure()
    print(report(res))
    if args.json:
        args.json.write_text(json.dumps(asdict(res), indent=1) + "\n")
    return 0 if res.floors_met else 1


if __name__ == "__main__":
    sys.exit(main())
