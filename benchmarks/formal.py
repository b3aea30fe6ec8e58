"""Time of the formal proof (k-induction, sby + smtbmc + Yices) against stack depth.

N paper-sized layers (8 states, 4 inputs, random tables) on a suppressor chain, as in
benchmarks/hdl_scaling.py; the whole top proved against the node-by-node spec, in both
ROM styles. Times are wall seconds on this machine and ratios to the 1-layer proof of
the same run (the tools' start-up, about a second, is in every figure).

    python benchmarks/formal.py [--layers 1 2 4 8 16] [--quick] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from subsume.hdl.gateware.top import StackTop  # noqa: E402 - imported after the line that makes it possible
from subsume.hdl.verify.formal import prove_stack  # noqa: E402 - imported after the line that makes it possible
from subsume.hdl.verify.stacks import chain_stack  # noqa: E402 - imported after the line that makes it possible


def measure(layers: list[int], work: Path, roms: tuple[str, ...] = ("bram", "lut")) -> list[dict]:
    rows = []
    for n in layers:
        stack = chain_stack(n, seed=n)
        row = {"layers": n, "nodes": len(stack.nodes)}
        for rom in roms:
            t0 = time.perf_counter()
            res = prove_stack(stack, work / f"{rom}{n}", top=StackTop(stack, rom=rom), parts=False)[0]
            row[f"{rom}_s"] = time.perf_counter() - t0
            row[f"{rom}_proved"] = res.passed and res.induction
            row["depth"] = res.depth
        rows.append(row)
    for rom in roms:
        ref = rows[0][f"{rom}_s"]
        for row in rows:
            row[f"{rom}_ratio"] = row[f"{rom}_s"] / ref
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layers", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    ap.add_argument("--quick", action="store_true", help="1 and 2 layers, BRAM only (the smoke test)")
    ap.add_argument("--json", help="write the rows here")
    args = ap.parse_args()
    roms = ("bram",) if args.quick else ("bram", "lut")
    layers = [1, 2] if args.quick else args.layers
    with tempfile.TemporaryDirectory() as tmp:
        rows = measure(layers, Path(tmp), roms)
    head = "| layers | S nodes | base depth | " + " | ".join(f"{r} proof s (x 1 layer)" for r in roms) + " |"
    print(head)
    print("|" + "---:|" * (3 + len(roms)))
    for r in rows:
        cells = [
            f"{r[f'{rom}_s']:.1f} ({r[f'{rom}_ratio']:.1f}x)" + ("" if r[f"{rom}_proved"] else " FAILED")
            for rom in roms
        ]
        print(f"| {r['layers']} | {r['nodes']} | {r['depth']} | " + " | ".join(cells) + " |")
    print(f"all proved by induction: {all(r[f'{rom}_proved'] for r in rows for rom in roms)}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
