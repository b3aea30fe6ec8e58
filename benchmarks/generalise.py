"""The navigator on worlds no run saw: examples/navigate evolved for several GA seeds, then
judged on generated test worlds beside potential fields, each layer alone, the two-level
navigator (no follow), the hand-designed follower and avoider and a random follow table,
and under robot perturbations (issue 8 item 6).

Per GA seed the README's steps run in a private copy of ``examples/navigate``: each
``(stack, layer, config)`` of ``STEPS`` is evolved and written into the copy (``--write``
in place), so the next step evolves over it. The test worlds are generated with
``TEST_SEED`` (every family, none used in training or validation: the configs' generator
seeds differ, and sets of different seeds share no world). Every row runs the same
(world, start, noise seed) trials.

    python benchmarks/generalise.py [--seeds 1,2,3,4,5] [--worlds 200] [--trials 5] [--quick]

Floors (issue 8): >= 90 % reached, <= 1 hit per trial, every seed >= 85 %, >= 80 % under
each perturbation.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

NAV = ROOT / "examples/navigate"
STEPS = (
    ("seek.yaml", "seek", "evolve_seek.yaml"),
    ("avoid.yaml", "avoid", "evolve_avoid.yaml"),
    ("stack.yaml", "follow", "evolve_follow.yaml"),
)
TEST_SEED = 90001
PERTURBATIONS = ("noise=2x", "advance=+10%", "turn=-10%", "max_range=2.0", "threshold=+20%")
FLOORS = {"reached": 0.90, "hits": 1.0, "seed": 0.85, "perturbed": 0.80}


def evolve_navigator(seed: int, work: Path, quick: bool, nav: Path = NAV) -> tuple[Path, float, list[dict]]:
    """The README's steps for one GA seed, in ``work`` (a copy of examples/navigate)."""
    from subsume.genetics.config import load_config
    from subsume.genetics.evolve import Evolution, prepare
    from subsume.genetics.outputs import write_into_stack

    shutil.copytree(nav, work, ignore=shutil.ignore_patterns("runs", "*.png"))
    t0 = time.perf_counter()
    info = []
    for stack_name, layer, cfg_name in STEPS:
        cfg = load_config(work / cfg_name)
        if quick:
            cfg = replace(
                cfg, ga=replace(cfg.ga, population=6), stages=tuple(replace(s, generations=1) for s in cfg.stages)
            )
        prep = prepare(work / stack_name, layer, cfg)
        res = Evolution(prep, seed, work / "runs" / f"{layer}-seed{seed}").run()
        write_into_stack(prep, res, work / stack_name)
        info.append(
            {
                "layer": layer,
                "generations": res.generations,
                "validation": res.validation and res.validation["score"],
                "effective_states": res.effective_states,
            }
        )
    wall = time.perf_counter() - t0
    (work / "done.json").write_text(json.dumps({"wall_s": wall, "steps": info}))
    return work / STEPS[-1][0], wall, info


def silenced(stack, *names: str):
    """The stack with the layers ``names`` given an all-zero table (stand still, or not valid)."""
    for name in names:
        layer = stack.layers[name]
        stack = stack.with_layer(name, layer.with_words(np.zeros(layer.n_words, np.int64)))
    return stack


def run_groups(groups: list[dict], cases, trials: int, seed: int, max_steps: int) -> dict:
    """Rows, run group by group: a group's rows share a stack geometry, robot and perturbation and differ
    only in their tables, so they run as one simulator batch (rows x trials robots) per world."""
    from subsume.genetics.worldeval import Row, perturb_robot
    from subsume.sim.baselines import baseline
    from subsume.sim.episodes import run_episodes

    out = {name: Row(name) for g in groups for name in g["names"]}
    for w, case in enumerate(cases):
        poses = case.starts[np.arange(trials) % len(case.starts)]
        seeds = np.random.SeedSequence([seed, 0x4556, w]).generate_state(trials, dtype=np.uint32).astype(np.int64)
        for g in groups:
            k = len(g["names"])
            rb = perturb_robot(g["robot"], g["perturb"]) if g.get("perturb") else g["robot"]
            tables = None
            if g.get("tables"):
                tables = {
                    layer: np.repeat(np.stack([t[layer] for t in g["tables"]]), trials, axis=0)
                    for layer in g["tables"][0]
                }
            eps = run_episodes(
                g["stack"],
                case.world,
                rb,
                np.tile(poses, (k, 1)),
                np.tile(seeds, k),
                max_steps=max_steps,
                noise=True,
                tables=tables,
                controller=baseline(g["ctrl"]) if g.get("ctrl") else None,
            )
            for j, name in enumerate(g["names"]):
                sl = slice(j * trials, (j + 1) * trials)
                r = out[name]
                r.reached.append(np.asarray(eps.reached, bool)[sl])
                r.hits.append(np.asarray(eps.n_stuck, float)[sl])
                r.steps.append(np.asarray(eps.n_steps, float)[sl])
                r.dist.append(np.asarray(eps.dist_dest, float)[sl])
                r.backs.append(np.asarray(eps.n_back, float)[sl])
        if (w + 1) % 20 == 0:
            print(f"  evaluated {w + 1}/{len(cases)} worlds", flush=True)
    return out


def pooled(rows: list, name: str):
    """One row of several rows' trials, world by world (so the per-family breakdown still holds)."""
    from subsume.genetics.worldeval import Row

    p = Row(name)
    for k in ("reached", "hits", "steps", "dist", "backs"):
        per_world = zip(*(getattr(r, k) for r in rows))
        getattr(p, k).extend(np.concatenate(parts) for parts in per_world)
    return p


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3,4,5")
    ap.add_argument("--worlds", type=int, default=200)
    ap.add_argument("--trials", type=int, default=5)
    ap.add_argument("--max-steps", type=int, default=400)
    ap.add_argument("--out", help="keep the runs and write results.json here (default: a temporary folder)")
    ap.add_argument("--quick", action="store_true", help="smoke size: 1 seed, 5 worlds, 1 trial, a 1-generation GA")
    ap.add_argument("--example", default=str(NAV), help="the navigator's folder (default: examples/navigate)")
    ap.add_argument("--reuse", action="store_true", help="keep a seed's finished evolution found in --out")
    ap.add_argument("--evolve-only", action="store_true", help="evolve the seeds' navigators, evaluate nothing")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.worlds, args.trials, args.max_steps = "1,2", 5, 1, 200
    seeds = [int(s) for s in args.seeds.split(",")]

    from subsume.genetics.encoding import Encoding
    from subsume.genetics.worldeval import (  # noqa: F401
        WorldCase,
        family_name,
        markdown_rows,
        parse_perturb,
        perturb_robot,
    )
    from subsume.layer_spec import load_layer
    from subsume.sim.families import generate_set
    from subsume.stack_spec import load_stack, replace_layer

    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="bench-generalise-"))
    out.mkdir(parents=True, exist_ok=True)
    evolved, timings, infos = {}, {}, {}
    for s in seeds:
        work = out / f"seed{s}"
        if args.reuse and (work / "done.json").exists():
            done = json.loads((work / "done.json").read_text())
            path, wall, info = work / STEPS[-1][0], done["wall_s"], done["steps"]
        else:
            if work.exists():
                shutil.rmtree(work)
            path, wall, info = evolve_navigator(s, work, args.quick, Path(args.example))
        evolved[s], timings[s], infos[s] = load_stack(path), wall, info
        print(
            f"seed {s}: evolved in {wall:.0f} s: "
            + ", ".join(
                f"{i['layer']} (validation {i['validation'] or 0:.3f}, {i['effective_states']} effective states)"
                for i in info
            ),
            flush=True,
        )
    if args.evolve_only:
        return 0

    worlds = generate_set("all", args.worlds, TEST_SEED)
    cases = [WorldCase(w, w.name, family_name(w), np.asarray(w.starts, float).reshape(-1, 3)) for w in worlds]
    first = evolved[seeds[0]]
    from subsume.sim.robot import resolve_robot

    robot = resolve_robot(stack=first)[0]
    example = Path(args.example)
    hand_avoid = replace(load_layer(example / "layers/avoid_hand.yaml"), name="avoid")
    hand_follow = replace(load_layer(example / "layers/follow.yaml"), name="follow")
    enc = Encoding(first.layers["follow"])
    rnd_words = enc.decode(enc.random(np.random.default_rng([TEST_SEED, 0x524E]), 1))[0]
    # the seeds' navigators share the geometry: one batch of every seed's tables
    nav_tables = [{n: np.asarray(evolved[s].layers[n].words) for n in first.layers} for s in seeds]
    nav_names = [f"navigator seed {s}" for s in seeds]
    groups = [{"names": nav_names, "stack": first, "robot": robot, "tables": nav_tables}]
    for layer in first.layers:
        others = [n for n in first.layers if n != layer]
        groups.append(
            {"names": [f"{layer} alone (seed {seeds[0]})"], "stack": silenced(first, *others), "robot": robot}
        )
    groups.append(
        {
            "names": [f"avoid over seek, no follow (seed {seeds[0]}: the two-level navigator)"],
            "stack": silenced(first, "follow"),
            "robot": robot,
        }
    )
    for b in ("potential-fields", "potential-fields+map"):
        groups.append({"names": [b], "stack": None, "robot": robot, "ctrl": b})
    groups.append(
        {
            "names": [f"hand follower over avoid and seek (seed {seeds[0]})"],
            "stack": replace_layer(first, "follow", hand_follow),
            "robot": robot,
        }
    )
    groups.append(
        {
            "names": ["hand avoider over seek"],
            "robot": robot,
            "stack": silenced(replace_layer(first, "avoid", hand_avoid), "follow"),
        }
    )
    groups.append(
        {
            "names": ["random follow table"],
            "robot": robot,
            "stack": first.with_layer("follow", first.layers["follow"].with_words(rnd_words)),
        }
    )
    for p in PERTURBATIONS:
        groups.append(
            {
                "names": [f"{n} | {p}" for n in nav_names],
                "stack": first,
                "robot": robot,
                "tables": nav_tables,
                "perturb": parse_perturb(p),
            }
        )
    rows = [n for g in groups for n in g["names"]]
    t0 = time.perf_counter()
    res = run_groups(groups, cases, args.trials, 0, args.max_steps)
    t_eval = time.perf_counter() - t0
    # the raw per-trial results first: a table is made from them, never the other way round
    np.savez_compressed(
        out / "trials.npz",
        **{
            f"{name}::{k}": np.stack(getattr(r, k))
            for name, r in res.items()
            for k in ("reached", "hits", "steps", "dist", "backs")
        },
    )

    nav = pooled([res[f"navigator seed {s}"] for s in seeds], f"navigator ({len(seeds)} seeds)")
    table = [nav] + [res[k] for k in rows if "|" not in k]
    perturbed = [pooled([res[f"navigator seed {s} | {p}"] for s in seeds], f"navigator, {p}") for p in PERTURBATIONS]
    fams = sorted({c.family for c in cases})
    print(
        f"generalisation: {len(cases)} test worlds (seed {TEST_SEED}: "
        + ", ".join(f"{f} {sum(c.family == f for c in cases)}" for f in fams)
        + f") x {args.trials} trials, "
        f"at most {args.max_steps} steps, noise on; GA seeds {', '.join(map(str, seeds))}"
    )
    print(markdown_rows(table, cases))
    print()
    print(markdown_rows(perturbed, cases))
    d = nav.summary()
    per_seed = {s: res[f"navigator seed {s}"].summary()["rate"] for s in seeds}
    worst_p = min(p.summary()["rate"] for p in perturbed)
    pf = res["potential-fields"].summary()["rate"]
    print()
    print(
        f"navigator reached      {d['rate']:.3f}   floor >= {FLOORS['reached']:.2f}: "
        f"{'OK' if d['rate'] >= FLOORS['reached'] else 'MISSED'}"
    )
    print(
        f"navigator hits/trial   {d['hits_per_trial']:.3f}   floor <= {FLOORS['hits']:.2f}: "
        f"{'OK' if d['hits_per_trial'] <= FLOORS['hits'] else 'MISSED'}"
    )
    print(
        f"worst seed reached     {min(per_seed.values()):.3f}   floor >= {FLOORS['seed']:.2f}: "
        f"{'OK' if min(per_seed.values()) >= FLOORS['seed'] else 'MISSED'}  ("
        + ", ".join(f"seed {s} {v:.3f}" for s, v in per_seed.items())
        + ")"
    )
    print(
        f"worst perturbation     {worst_p:.3f}   floor >= {FLOORS['perturbed']:.2f}: "
        f"{'OK' if worst_p >= FLOORS['perturbed'] else 'MISSED'}"
    )
    print(
        f"potential fields       {pf:.3f}   navigator / potential fields = "
        f"{d['rate'] / pf if pf else float('inf'):.2f}x"
    )
    print(
        "evolution wall time per seed (all steps): "
        + ", ".join(f"seed {s} {t:.0f} s" for s, t in timings.items())
        + f"; evaluation {t_eval:.0f} s for {len(rows)} rows"
    )
    doc = {
        "test_seed": TEST_SEED,
        "worlds": len(cases),
        "trials": args.trials,
        "max_steps": args.max_steps,
        "seeds": seeds,
        "evolution_s": timings,
        "steps": infos,
        "rows": [r.as_dict(cases) for r in table],
        "perturbed": [r.as_dict(cases) for r in perturbed],
        "per_seed": per_seed,
    }
    (out / "results.json").write_text(json.dumps(doc, indent=2))
    print(f"results: {out / 'results.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
