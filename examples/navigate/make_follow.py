"""Write layers/follow.yaml: the hand-designed wall follower that step 3 starts the GA from.

    python examples/navigate/make_follow.py

A table of 5 states x 64 words is easier to read as the rule that made it, so the rule
lives here and the YAML is its output. States: 0 free (silent: the layers below drive),
1/2 following a wall on the right (2: just turned toward it, step forward next), 3/4 the
same on the left. Inputs: F (something ahead), FC (something close ahead or half to the
side), RS/LS (a wall square to the side), P (goal_closer: nearer the goal than ever
before), GL/GR (goal bearing), LB/RB (the half-left/half-right view is blocked).

* free, something ahead: keep the blocked side as the wall to follow; if neither side is
  blocked, turn to the side where the wall ahead ends sooner (LB/RB: the mean range half to
  that side), else toward the goal's side (left when it is ahead or behind);
* following: leave (go silent) as soon as P says this is progress and the way ahead is
  clear: the DistBug rule, so every leave is nearer the goal than the one before and the
  loops of a memoryless Bug 0 cannot happen;
* wall ahead: turn away; wall beside: forward at full speed; wall lost (a door, or the end
  of a wall): turn toward it, then step forward (a wall ahead then makes it turn back a
  little at a time, which finds the way through a door).
"""

from __future__ import annotations

import itertools
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))

INPUTS = ["F", "FC", "RS", "LS", "P", "GL", "GR", "LB", "RB"]
TURN_AWAY, TURN_TOWARD, PROBE, FORWARD = 8, 12, 5, 15  # magnitudes: 48, 72, 30 deg; 0.1 m


def rule(state: int, v: dict[str, int]) -> tuple[int, str, int, bool]:
    """(next state, direction, magnitude, valid) for one state and input word."""
    v = {**v, "F": v["F"] | v["FC"]}  # something ahead, or close by ahead and to the side
    if state == 0:
        if not v["F"]:
            return 0, "forward", 2, False
        if v["RS"] and not v["LS"]:
            return 1, "left", TURN_AWAY, True
        if v["LS"] and not v["RS"]:
            return 3, "right", TURN_AWAY, True
        if v["LB"] and not v["RB"]:  # the wall runs on further to the left: go right
            return 3, "right", TURN_AWAY, True
        if v["RB"] and not v["LB"]:
            return 1, "left", TURN_AWAY, True
        if v["GR"] and not v["GL"]:
            return 3, "right", TURN_AWAY, True
        return 1, "left", TURN_AWAY, True
    right = state in (1, 2)
    base = 1 if right else 3
    wall = v["RS"] if right else v["LS"]
    away, toward = ("left", "right") if right else ("right", "left")
    if v["P"] and not v["F"]:
        return 0, "forward", 2, False
    if v["F"]:
        # just turned toward a lost wall and something is ahead: probe back a little
        return (state, away, PROBE, True) if state in (2, 4) else (base, away, TURN_AWAY, True)
    if state in (2, 4):
        return base, "forward", FORWARD, True
    if wall:
        return base, "forward", FORWARD, True
    return base + 1, toward, TURN_TOWARD, True


def layer_doc() -> dict:
    table = {}
    for s in range(5):
        row = {}
        for bits in itertools.product((0, 1), repeat=len(INPUTS)):
            nxt, d, m, valid = rule(s, dict(zip(INPUTS, bits)))
            e = {"next": nxt, "dir": d, "mag": m}
            if not valid:
                e["valid"] = False
            row["".join(map(str, bits))] = e
        table[s] = row
    return {
        "layer": "follow",
        "states": 5,
        "inputs": INPUTS,
        "valid": "stored",
        "notes": "Hand-designed wall follower with the DistBug leaving rule, written by make_follow.py: "
        "the GA's starting point (evolve_follow.yaml, init: stack).",
        "table": table,
    }


if __name__ == "__main__":
    import yaml

    from subsume.atomic import atomic_write
    from subsume.layer_spec import load_layer

    doc = layer_doc()
    table = doc.pop("table")
    text = (
        yaml.safe_dump(doc, sort_keys=False, width=100)
        + "table:\n"
        + "".join(
            f"  {s}:\n"
            + "".join(
                f'    "{a}": {yaml.safe_dump(e, default_flow_style=True, sort_keys=False).strip()}\n'
                for a, e in rows.items()
            )
            for s, rows in table.items()
        )
    )
    out = HERE / "layers/follow.yaml"
    atomic_write(out, "# Written by make_follow.py (the rule is there); edit the rule, not this file.\n" + text)
    load_layer(out)  # the file must load as a layer
    print(f"wrote {out}")
