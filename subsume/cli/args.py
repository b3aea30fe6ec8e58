"""Argument types with ranges, and the help format, shared by every command.

Each function here is an ``argparse`` ``type=``: it turns the text a user typed into a
number, or raises :class:`argparse.ArgumentTypeError`, which argparse reports as
``COMMAND: error: argument --seed: ...`` with exit status 2 (the same status as every
other user mistake, see :mod:`subsume.cli.main`). Ranges are the limits of what the
project can run, not of what is sensible: they stop a typo (``--steps 1000000000``) from
allocating gigabytes or running for hours before anything is said.

The product of two sizes (trials × steps) is checked by :func:`check_budget` once both
are known, before anything is allocated.

Every parser of ``subsume`` is a :class:`Parser`, whose help shows each option's default
(:class:`HelpFormatter`), so a command's help never has to repeat it by hand.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from typing import Any, Protocol

from subsume.errors import UserError

__all__ = [
    "HelpFormatter",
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
    "Parser",
    "Subcommands",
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


class HelpFormatter(argparse.HelpFormatter):
    """argparse's help, with ``(default: X)`` after every option that has a default its text does not name.

    An option whose default is ``None``, ``False`` or empty (not given, a switch) shows none.
    """

    @staticmethod
    def help_text(action: argparse.Action) -> str:
        """The help of ``action`` as shown, before argparse fills in ``%(...)s``."""
        text = action.help or ""
        default = action.default
        if (
            action.option_strings
            and default not in (None, False, argparse.SUPPRESS)
            and default != []
            and "default" not in text.lower()
        ):
            shown = " ".join(map(str, default)) if isinstance(default, (list, tuple)) else "%(default)s"
            text += f" (default: {shown})"
        return text

    def _get_help_string(self, action: argparse.Action) -> str | None:
        # the hook argparse's own ArgumentDefaultsHelpFormatter uses; that one also shows None and False
        return self.help_text(action)


class Subcommands(Protocol):
    """What a command module's ``register(sub)`` gets: the ``subsume`` parser's subcommands."""

    def add_parser(self, name: str, **kwargs: Any) -> Parser: ...


class Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` with the :class:`HelpFormatter`, keeping a list of what it was given.

    Its subcommands' parsers are :class:`Parser` too, so a test can walk every command
    (:attr:`arguments`, :attr:`subcommands`) without argparse's private attributes.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        self.arguments: list[argparse.Action] = []  # every add_argument, in order (-h and --version too)
        self.subcommands: dict[str, Parser] = {}  # name -> parser, of the add_subparsers group
        super().__init__(*args, **kwargs)

    def add_argument(self, *args: Any, **kwargs: Any) -> argparse.Action:
        action = super().add_argument(*args, **kwargs)
        self.arguments.append(action)
        return action

    def add_subparsers(self, **kwargs: Any) -> Any:
        kwargs.setdefault("parser_class", type(self))
        group = super().add_subparsers(**kwargs)
        self.subcommands = group.choices  # the same dict argparse fills in as parsers are added
        return group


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
    assert hi is not None  # a range has at least one bound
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
