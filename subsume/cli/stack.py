"""Subcommands about the stack itself: check, graph, table, schema."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace

from subsume.atomic import atomic_write
from subsume.cli.args import Subcommands
from subsume.errors import UserError
from subsume.yamlio import SpecError, load_file


def register(sub: Subcommands) -> None:
    p = sub.add_parser("check", help="validate a stack (or layer) file and print its parts")
    p.add_argument("file", help="a stack file, or a layer file")
    p.set_defaults(func=check)

    p = sub.add_parser(
        "graph",
        help="draw a stack's wiring graph",
        description="Print a stack's wiring graph as Graphviz DOT, or draw it into a file with -o.",
    )
    p.add_argument("stack", help="a stack file")
    p.add_argument(
        "-o",
        "--output",
        metavar="FILE",
        help="write the graph to a file: .png/.svg/.pdf (drawn with matplotlib, needs [viz]) or .dot/.gv "
        "(default: DOT on standard output)",
    )
    p.set_defaults(func=graph)

    p = sub.add_parser("table", help="print a layer's memory image (the paper's Table I layout)")
    p.add_argument("file", help="a layer file, or a stack file with --layer")
    p.add_argument("--layer", help="the layer to print when FILE is a stack")
    p.add_argument("--states", help="with --format text: comma-separated states to print (default: all)")
    p.add_argument(
        "--format",
        choices=["text", "hex", "bin"],
        default="text",
        help="text: Table I layout; hex/bin: one word per address (all addresses)",
    )
    p.add_argument(
        "--minimise",
        "--minimize",
        action="store_true",
        help="remove unreachable states, merge equivalent ones; print the effective number of states "
        "and the minimal table",
    )
    p.add_argument(
        "-o", "--output", metavar="FILE", help="with --minimise: write the minimal layer (same behaviour) to this file"
    )
    p.set_defaults(func=table)

    p = sub.add_parser("schema", help="print the JSON Schema of the stack (or layer) format")
    p.add_argument("--layer", action="store_true", help="the layer file format instead")
    p.add_argument("-o", "--output", metavar="FILE", help="write to a file (default: standard output)")
    p.set_defaults(func=schema)


def _is_layer_file(path: str) -> bool:
    doc = load_file(path)
    return isinstance(doc, dict) and "table" in doc and "wires" not in doc


def check(args: argparse.Namespace) -> int:
    from subsume.layer_spec import load_layer
    from subsume.stack_spec import load_stack

    if _is_layer_file(args.file):
        layer = load_layer(args.file)
        print(f"layer file {args.file}: ok")
        print(layer.describe())
        return 0
    stack = load_stack(args.file)
    print(stack.describe())
    for w in stack.warnings:
        print(f"warning: {w.render()}", file=sys.stderr)
    print(
        f"{args.file}: ok ({len(stack.layers)} layers, {len(stack.nodes)} nodes, {len(stack.wires)} wires"
        + (f", {len(stack.warnings)} warnings)" if stack.warnings else ")")
    )
    return 0


GRAPH_FORMATS = (".dot", ".gv", ".png", ".svg", ".pdf")


def graph(args: argparse.Namespace) -> int:
    from subsume.cli.outputs import output_file, require_viz
    from subsume.dot import to_dot
    from subsume.stack_spec import load_stack

    if args.output is None:
        sys.stdout.write(to_dot(load_stack(args.stack)))
        return 0
    out = output_file(args.output)
    if out.suffix.lower() not in GRAPH_FORMATS:
        raise UserError(
            f"{out}: unknown picture format {out.suffix or '(none)'!r}; use one of " + ", ".join(GRAPH_FORMATS)
        )
    if out.suffix.lower() not in (".dot", ".gv"):
        require_viz("-o " + out.suffix.lower())
    stack = load_stack(args.stack)
    if out.suffix.lower() in (".dot", ".gv"):
        atomic_write(out, to_dot(stack))  # DOT is in the core: no [viz] needed
    else:
        from subsume.viz.render import draw_png

        draw_png(stack, out)
    print(f"wrote {out}")
    return 0


def table(args: argparse.Namespace) -> int:
    from subsume.layer_spec import load_layer
    from subsume.stack_spec import load_stack

    if args.layer:
        stack = load_stack(args.file)
        if args.layer not in stack.layers:
            raise SpecError(f"no layer named {args.layer!r} (layers: {', '.join(stack.layers)})", args.file)
        layer = stack.layers[args.layer]
    else:
        if not _is_layer_file(args.file):
            raise SpecError("this is a stack file: name the layer with --layer", args.file)
        layer = load_layer(args.file)
    if args.output and not args.minimise:
        raise UserError("-o writes the minimal layer: give --minimise too")
    if args.states and args.format != "text":
        raise UserError(f"--states picks the states of the text layout; --format {args.format} prints every address")
    if args.minimise:
        from subsume.minimise import minimise

        result = minimise(layer)
        print(result.summary())
        if result.states < result.reachable or result.reachable < layer.n_states:
            print(
                "new state <- original states: "
                + ", ".join(f"{k} <- {'+'.join(map(str, g))}" for k, g in enumerate(result.classes))
            )
        layer = result.layer
        if args.output:
            note = f"minimised from {args.file}: {result.original_states} -> {result.states} states, same behaviour"
            layer = replace(layer, notes=(layer.notes + "\n" if layer.notes else "") + note)
            from subsume.cli.outputs import output_file

            layer.save(output_file(args.output))
            print(f"wrote {args.output}")
    if args.format != "text":
        digits = -(-layer.word_bits // 4)
        for word in layer.words:
            print(
                format(int(word), f"0{digits}x") if args.format == "hex" else format(int(word), f"0{layer.word_bits}b")
            )
        return 0
    states = None
    if args.states:
        try:
            states = [int(s) for s in args.states.split(",")]
        except ValueError:
            raise SpecError(f"--states takes comma-separated numbers, got {args.states!r}") from None
        bad = [s for s in states if not 0 <= s < layer.n_states]
        if bad:
            raise SpecError(f"--states: {bad[0]} is outside 0..{layer.n_states - 1}")
    print(layer.describe())
    print(layer.memory_image(states))
    return 0


def schema(args: argparse.Namespace) -> int:
    from subsume.schema import layer_schema, stack_schema

    text = json.dumps(layer_schema() if args.layer else stack_schema(), indent=2) + "\n"
    if args.output:
        from subsume.cli.outputs import output_file

        atomic_write(output_file(args.output), text)
        print(f"wrote {args.output}")
    else:
        sys.stdout.write(text)
    return 0
