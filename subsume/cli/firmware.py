"""``subsume emit-c``: a stack as portable C99, optionally run on a simulated ATmega328P."""

from __future__ import annotations

import argparse
from typing import Any

from subsume.cli.args import int_range

# the sensor stream lives in the chip's 32 KB of flash beside the program
MAX_AVR_TICKS = 5000

__all__ = ["register"]


def register(sub: Any) -> None:
    p = sub.add_parser(
        "emit-c",
        help="write a stack as portable C99 (tables in const arrays, no heap): the sequential baseline",
        description="Write STACK as <name>.h and <name>.c into DIR: the same tick as the Python model, one "
        "layer after another, as a microcontroller runs it. With --avr, also build it for an ATmega328P at "
        "16 MHz and run it in simavr, counting each decision's cycles and checking it against the model.",
    )
    p.add_argument("stack", help="the stack file (YAML)")
    p.add_argument("-o", "--out", required=True, metavar="DIR", help="the directory to write the C files into")
    p.add_argument(
        "--force",
        action="store_true",
        help="write into a directory that holds files emit-c did not write (default: refuse)",
    )
    p.add_argument(
        "--avr",
        type=int_range(1, MAX_AVR_TICKS),
        metavar="TICKS",
        default=None,
        help="also run TICKS random sensor ticks on a simulated ATmega328P (needs avr-gcc and simavr; default: off)",
    )
    p.set_defaults(func=emit_c, extras=())


def emit_c(args: argparse.Namespace) -> int:
    from subsume.cli.outputs import OwnedDir
    from subsume.firmware import c_sources
    from subsume.stack_spec import load_stack

    stack = load_stack(args.stack)
    src = c_sources(stack)
    out = OwnedDir(args.out, "subsume emit-c")
    out.claim(args.force)
    with out.staging() as stage:
        for name, text in src.files.items():
            (stage / name).write_text(text, encoding="utf-8")
        written = out.publish(stage)
    print(f"{stack.name}: {len(stack.layers)} layers, {len(stack.nodes)} S/I nodes -> {src.prefix}_step()")
    for path in written:
        print(f"  {path}")
    if args.avr is not None:
        import tempfile
        from pathlib import Path

        from subsume.firmware.avr import CLOCK_HZ, MCU, run_avr

        with tempfile.TemporaryDirectory() as work:
            rep = run_avr(stack, Path(work), ticks=args.avr)
        print(
            f"{MCU} at {CLOCK_HZ / 1e6:g} MHz: {rep.mean_cycles:.0f} cycles per decision on average "
            f"({rep.mean_ns / 1000:.1f} us), worst {rep.worst_cycles} ({rep.worst_ns / 1000:.1f} us); "
            f"flash {rep.flash_bytes} B, RAM {rep.ram_bytes} B; "
            + ("every tick equals the model" if rep.matches_model else "DIFFERS from the model")
        )
        return 0 if rep.matches_model else 1
    return 0
