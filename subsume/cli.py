"""The ``subsume`` command. Each part of the project registers its subcommands from its own module.

A command module has ``register(subparsers)``, adding parsers whose ``func`` takes the
parsed arguments and returns an exit status. Heavy imports (Amaranth, pymunk, Dask) stay
inside those functions so ``subsume check`` starts fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .yamlio import SpecError, SpecErrors

# The order here is the order of ``subsume --help``.
COMMAND_MODULES = [
    "subsume.commands.stack",     # check, graph, table, schema
    "subsume.commands.sim",       # run, scan, plan
    "genetics.commands",          # evolve, evaluate
    "hdl.commands",               # hdl, synth
    "subsume.commands.demo",      # demo (the README's main job)
]

EXIT_SPEC = 2


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="subsume", description="Subsumption stacks of table-driven state machines: declare them in YAML, "
                                    "simulate them, evolve their layers, synthesize them to an FPGA.",
        epilog="Each command has its own --help. The main job: subsume demo.")
    parser.add_argument("--version", action="version", version="subsume " + _version())
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def _version() -> str:
    from . import __version__
    return __version__


def report(exc: SpecError | SpecErrors) -> None:
    errors = exc.errors if isinstance(exc, SpecErrors) else [exc]
    for e in errors:
        print(f"error: {e.render()}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except (SpecError, SpecErrors) as exc:
        report(exc)
        return EXIT_SPEC
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
