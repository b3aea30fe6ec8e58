"""The ``subsume`` command and its error boundary.

Each command module has ``register(subparsers)``, adding parsers whose ``func`` takes the
parsed arguments and returns an exit status. The built-in modules (:data:`BUILTIN`) are
registered here by name, so a plain checkout has every command; add-ons reach the parser
through the ``subsume.commands`` entry-point group. Heavy imports (Amaranth, pymunk,
Dask) stay inside the command functions, so ``subsume check`` starts fast and works with
the core install alone.

A command module declares the extras its commands need with ``set_defaults(extras=(...))``;
a missing one is named before the command starts. Every user mistake ends here as
``error: ...`` on standard error and exit status 2:
:class:`~subsume.yamlio.SpecError` (a file position), :class:`~subsume.errors.UserError`,
a missing optional extra, and I/O errors on the paths a user named. A closed pipe
(``subsume table ... | head -1``) ends quietly.
"""

from __future__ import annotations

import argparse
import os
import sys
from importlib import import_module
from importlib.metadata import entry_points

from subsume.cli.args import Parser
from subsume.errors import MissingExtra, UserError, missing_extras, require
from subsume.yamlio import SpecError, SpecErrors

GROUP = "subsume.commands"
# in the order of ``subsume --help``; add-ons' commands follow, by entry-point name
BUILTIN = (
    "subsume.cli.stack",
    "subsume.cli.sim",
    "subsume.cli.worlds",
    "subsume.genetics.cli",
    "subsume.hdl.cli",
    "subsume.cli.firmware",
    "subsume.cli.demo",
)
EXIT_USER = 2


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="subsume",
        description="Subsumption stacks of table-driven state machines: declare them in YAML, "
        "simulate them, evolve their layers, synthesize them to an FPGA.",
        epilog="Each command has its own --help. The main job: subsume demo.",
    )
    parser.add_argument("--version", action="version", version="subsume " + _version())
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    for name in BUILTIN:
        import_module(name).register(sub)
    for ep in sorted(entry_points(group=GROUP), key=lambda e: e.name):
        # an add-on is another distribution (an older install of this one still lists the built-ins)
        if ep.dist is None or ep.dist.name != "subsume-afsm":
            ep.load()(sub)
    return parser


def _version() -> str:
    from subsume import __version__

    return __version__


def report(exc: BaseException) -> None:
    if isinstance(exc, SpecErrors):
        lines = [e.render() for e in exc.errors]
    elif isinstance(exc, (SpecError, UserError)):
        lines = [exc.render()]
    else:
        lines = [str(exc)]
    for line in lines:
        print(f"error: {line}", file=sys.stderr)


def _os_message(exc: OSError) -> str:
    what = exc.strerror or str(exc) or type(exc).__name__
    if exc.filename is not None:
        name = exc.filename2 if exc.filename2 is not None else exc.filename
        return f"{name}: {what}"
    return what


def main(argv: list[str] | None = None) -> int:
    """Run one ``subsume`` command; returns its exit status (2 for any user mistake)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return EXIT_USER
    try:
        # a command names the extras it needs (``set_defaults(extras=...)``): say all of them up front
        missing = missing_extras(getattr(args, "extras", ()))
        if missing:
            raise MissingExtra(missing)
        return int(args.func(args) or 0)
    except (SpecError, SpecErrors, UserError) as exc:
        report(exc)
        return EXIT_USER
    except ModuleNotFoundError as exc:
        extra = require(exc)
        if extra is None:
            raise
        report(extra)
        return EXIT_USER
    except BrokenPipeError:
        # the reader went away (``| head``); say nothing, and keep Python from complaining at exit
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except OSError as exc:
        # a path the user named, a full disk, an unreachable --dask address: never a traceback
        report(UserError(_os_message(exc)))
        return EXIT_USER
    except MemoryError:
        report(UserError("out of memory: the input or the sizes asked for are too big for this machine"))
        return EXIT_USER
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
