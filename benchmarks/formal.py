"""Time of the formal proof (k-induction, sby + smtbmc + Yices) against stack depth.

N paper-sized layers (8 states, 4 inputs, random tables) on a suppressor chain, as in
benchmarks/hdl_scaling.py; the whole top proved against the node-by-node spec, in both
ROM styles. Times are wall seconds on this machine and ratios to the 1-layer proof of
the same run (the tools' start-up, about a second, is in every figure).

:func:`run` returns a :class:`FormalTimes` (one :class:`Row` per stack); ``main`` prints
it and exits 1 unless every proof passed by induction (the floor: a proof that does not
close is not a time).

    python benchmarks/formal.py [--layers 1 2 4 8 16] [--quick] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from subsume.hdl.gateware.top import StackTop  # noqa: E402 - imported after the line that makes it possible
from subsume.hdl.verify.formal import prove_stack  # noqa: E402 - imported after the line that makes it possible
from subsume.hdl.verify.stacks import chain_stack  # noqa: E402 - imported after the line that makes it possible

__all__ = ["FormalTimes", "Proof", "Row", "main", "markdown", "run"]


@dataclass(frozen=True)
class Proof:
    """One proof of the whole top in one ROM style."""

    seconds: float
    ratio: float  # to the first (smallest) stack's proof in the same style
    proved: bool  # passed, the induction step included


@dataclass(frozen=True)
class Row:
    layers: int
    nodes: int
    depth: int  # the base case's depth
    proofs: Mapping[str, Proof]  # ROM style -> its proof


@dataclass(frozen=True)
class FormalTimes:
    roms: tuple[str, ...]
    rows: tuple[Row, ...]

    @property
    def passed(self) -> bool:
        """Every proof closed by induction."""
        return all(p.proved for r in self.rows for p in r.proofs.values())


def run(layers: list[int], work: Path, roms: tuple[str, ...] = ("bram", "lut")) -> FormalTimes:
    """Prove a chain stack of each size in ``layers``, in each ROM style, and time it."""
    timed: list[tuple[int, int, int, dict[str, tuple[float, bool]]]] = []
    for n in layers:
        stack = chain_stack(n, seed=n)
        got: dict[str, tuple[float, bool]] = {}
        depth = 0
        for rom in roms:
            t0 = time.perf_counter()
            res = prove_stack(stack, work / f"{rom}{n}", top=StackTop(stack, rom=rom), parts=False)[0]
            got[rom] = (time.perf_counter() - t0, res.passed and res.induction)
            depth = res.depth
        timed.append((n, len(stack.nodes), depth, got))
    ref = {rom: timed[0][3][rom][0] for rom in roms}
    rows = tuple(
        Row(
            layers=n,
            nodes=nodes,
            depth=depth,
            proofs={rom: Proof(seconds=got[rom][0], ratio=got[rom][0] / ref[rom], proved=got[rom][1]) for rom in roms},
        )
        for n, nodes, depth, got in timed
    )
    return FormalTimes(roms=roms, rows=rows)


def markdown(result: FormalTimes) -> str:
    head = "| layers | S nodes | base depth | " + " | ".join(f"{r} proof s (x 1 layer)" for r in result.roms) + " |"
    lines = [head, "|" + "---:|" * (3 + len(result.roms))]
    for r in result.rows:
        cells = [
            f"{r.proofs[rom].seconds:.1f} ({r.proofs[rom].ratio:.1f}x)" + ("" if r.proofs[rom].proved else " FAILED")
            for rom in result.roms
        ]
        lines.append(f"| {r.layers} | {r.nodes} | {r.depth} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layers", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    ap.add_argument("--quick", action="store_true", help="1 and 2 layers, BRAM only (the smoke test)")
    ap.add_argument("--json", help="write the rows here")
    args = ap.parse_args(argv)
    roms = ("bram",) if args.quick else ("bram", "lut")
    layers = [1, 2] if args.quick else args.layers
    with tempfile.TemporaryDirectory() as tmp:
        result = run(layers, Path(tmp), roms)
    print(markdown(result), end="")
    print(f"all proved by induction: {result.passed}")
    if args.json:
        Path(args.json).write_text(json.dumps([asdict(r) for r in result.rows], indent=1) + "\n")
    return 0 if result.passed else 1


if __name__ == "__main__":
    sys.exit(main())
