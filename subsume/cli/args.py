"""Argument types with ranges, shared by every command.

Each function here is an ``argparse`` ``type=``: it turns the text a user typed into a
number, or raises :class:`argparse.ArgumentTypeError`, which argparse reports as
``COMMAND: error: argument --seed: ...`` with exit status 2 (the same status as every
other user mistake, see :mod:`subsume.cli.main`). Ranges are the limits of what the
project can run, not of what is sensible: they stop a typo (``--steps 1000000000``) from
allocating gigabytes or running for hours before anything is said.

The product of two sizes (trials × steps) is checked by :func:`check_budget` once both
are known, before anything is allocated.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

from subsume.errors import UserError

__all__ = [
    "MAX_BUDGET",
    "MAX_SEED",
    "MAX_STEPS",
    "MAX_TICKS",
    "MAX_TRIALS",
    "MAX_WORKERS",
    "check_budget",
    "finite_float",
    "float_range",
    "int_range",
    "nonneg_int",
    "positive_float",
    "positive_int",
    "seed",
    "steps",
    "ticks",
    "trials",
    "trials_or_zero",
    "workers",
]

# seeds go into int64 counters as seed + trial index, so both must leave room
MAX_SEED = 2**32 - 1
MAX_STEPS = 100_000
MAX_TRIALS = 1_000_000
MAX_TICKS = 10_000_000
MAX_WORKERS = 256
# robot-steps one command may simulate: 10^8 robot-steps of poses is ~2.4 GB of float64
MAX_BUDGET = 20_000_000


def _parse_int(text: str) -> int:
    text = text.strip()
    # int() accepts thousands of digits; a number that long is a mistake, not a size
    if len(text) > 30:
        raise argparse.ArgumentTypeError(f"{text[:20]}...: not a number of a usable size")
    try:
        return int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None


def int_range(lo: int | None = None, hi: int | None = None) -> Callable[[str], int]:
    """An ``int`` type accepting ``lo <= value <= hi`` (either bound may be None)."""

    def parse(text: str) -> int:
        value = _parse_int(text)
        if lo is not None and value < lo or hi is not None and value > hi:
            raise argparse.ArgumentTypeError(f"{value} is outside {_span(lo, hi)}")
        return value

    parse.__name__ = "int"  # argparse names the type in its messages
    return parse


def float_range(lo: float | None = None, hi: float | None = None, *, lo_open: bool = False) -> Callable[[str], float]:
    """A finite ``float`` type accepting ``lo <= value <= hi`` (``lo < value`` with ``lo_open``)."""

    def parse(text: str) -> float:
        if len(text) > 60:
            raise argparse.ArgumentTypeError(f"{text[:20]}...: not a number of a usable size")
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
        if lo is not None and (value <= lo if lo_open else value < lo) or hi is not None and value > hi:
            span = (
                (f"more than {lo:g}" + (f" and at most {hi:g}" if hi is not None else "")) if lo_open else _span(lo, hi)
            )
            raise argparse.ArgumentTypeError(
                f"{value:g} is outside {span}" if not lo_open else f"{value:g}: must be {span}"
            )
        return value

    parse.__name__ = "float"
    return parse


def _span(lo: float | None, hi: float | None) -> str:
    def show(v: float) -> str:
        return str(v) if isinstance(v, int) else f"{v:g}"

    if lo is not None and hi is not None:
        return f"{show(lo)}..{show(hi)}"
    if lo is not None:
        return f"the range >= {show(lo)}"
    return f"the range <= {show(hi)}"


finite_float = float_range()
positive_float = float_range(0.0, lo_open=True)
positive_int = int_range(1)
nonneg_int = int_range(0)
seed = int_range(0, MAX_SEED)
steps = int_range(1, MAX_STEPS)
ticks = int_range(0, MAX_TICKS)
trials = int_range(1, MAX_TRIALS)
trials_or_zero = int_range(0, MAX_TRIALS)
workers = int_range(1, MAX_WORKERS)


def check_budget(trials: int, steps: int, what: str = "--trials x --steps") -> None:
    """Refuse a run of ``trials`` episodes of ``steps`` steps before anything is allocated."""
    if trials * steps > MAX_BUDGET:
        raise UserError(
            f"{what} = {trials} x {steps} = {trials * steps:,} robot-steps is more than one "
            f"command runs ({MAX_BUDGET:,}); use fewer trials or steps"
        )
