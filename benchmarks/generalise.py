"""The navigator on worlds no run saw: examples/navigate evolved for several GA seeds, then
judged on generated test worlds beside potential fields, each layer alone, the two-level
navigator (no follow), the hand-designed follower and avoider and a random follow table,
and under robot perturbations.

Per GA seed the README's steps run in a private copy of ``examples/navigate``: each
``(stack, layer, config)`` of ``STEPS`` is evolved and written into the copy (``--write``:
the layer library file beside the stack's, and ``<stack>_evolved.yaml``), so the next step
evolves over it. The test worlds are generated with
``TEST_SEED`` (every family, none used in training or validation: the configs' generator
seeds differ, and sets of different seeds share no world). Every row runs the same
(world, start, noise seed) trials.

    python benchmarks/generalise.py [--seeds 1,2,3,4,5] [--worlds 200] [--trials 5] [--quick]

Floors: >= 90 % reached, <= 1 hit per trial, every seed >= 85 %, >= 80 % under
each perturbation.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from subsume.sim.evaluation import Case, Row, Table, markdown, parse_perturb, perturb_robot, trial_seeds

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
    from subsume.genetics.evolve import Evolution
    from subsume.genetics.outputs import write_into_stack, write_targets
    from subsume.genetics.prepare import prepare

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
        run = work / "runs" / f"{layer}-seed{seed}"
        res = Evolution(prep, seed, run).run()
        # the README's --write, in a private copy: the layer library file the next step reads, and
        # <stack>_evolved.yaml beside the stack (replacing the copy's own: nothing here is hand-made)
        targets = write_targets(prep, work / stack_name)
        write_into_stack(prep, res.layer, res.stack, run.name, targets)
        info.append(
            {
                "layer": layer,
                "generations": res.generations,
                "validation": res.validation.score if res.validation else None,
                "effective_states": res.effective_states,
            }
        )
    wall = time.perf_counter() - t0
    (work / "done.json").write_text(json.dumps({"wall_s": wall, "steps": info}))
    return evolved_path(work), wall, info


def evolved_path(work: Path) -> Path:
    """The navigator the last step writes: ``<stack>_evolved.yaml`` beside the last step's stack."""
    last = Path(STEPS[-1][0])
    return work / f"{last.stem}_evolved{last.suffix}"


def silenced(stack, *names: str):
    """The stack with the layers ``names`` given an all-zero table (stand still, or not valid)."""
    for name in names:
        layer = stack.layers[name]
        stack = stack.with_layer(name, layer.with_words(np.zeros(layer.n_words, np.int64)))
    return stack


def run_groups(groups: list[dict], cases: list[Case], trials: int, seed: int, max_steps: int) -> dict[str, Row]:
    """Rows, run group by group: a group's rows share a stack geometry, robot and perturbation and differ
    only in their tables, so they run as one simulator batch (rows x trials robots) per world."""
    from subsume.sim.baselines import baseline
    from subsume.sim.control import StackController
    from subsume.sim.episodes import run_episodes

    out = {name: Row(name) for g in groups for name in g["names"]}
    for w, case in enumerate(cases):
        poses = case.starts[np.arange(trials) % len(case.starts)]
        seeds = trial_seeds(seed, trials, w)
        for g in groups:
            k = len(g["names"])
            rb = perturb_robot(g["robot"], parse_perturb(g["perturb"])) if g.get("perturb") else g["robot"]
            tables = None
            if g.get("tables"):
                tables = {
                    layer: np.repeat(np.stack([t[layer] for t in g["tables"]]), trials, axis=0)
                    for layer in g["tables"][0]
                }
            eps = run_episodes(
                baseline(g["ctrl"]) if g.get("ctrl") else StackController(g["stack"], tables),
                case.world,
                rb,
                np.tile(poses, (k, 1)),
                np.tile(seeds, k),
                max_steps=max_steps,
                noise=True,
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


def pooled(rows: list[Row], name: str) -> Row:
    """One row of several rows' trials, world by world (so the per-family breakdown still holds)."""
    p = Row(name)
    for k in ("reached", "hits", "steps", "dist", "backs"):
        per_world = zip(*(getattr(r, k) for r in rows))
        getattr(p, k).extend(np.concatenate(parts) for parts in per_world)
    return p


@dataclass(frozen=True)
class Verdict:
    """One floor: the figure, the floor and which way it holds."""

    what: str
    value: float
    floor: float
    at_least: bool  # value >= floor holds (else value <= floor)

    @property
    def met(self) -> bool:
        return self.value >= self.floor if self.at_least else self.value <= self.floor


@dataclass(frozen=True)
class GeneraliseFigures:
    """The benchmark's results: the rows on the test worlds, perturbed rows, per-seed rates, verdicts."""

    seeds: tuple[int, ...]
    table: Table  # pooled navigator first, then every other row
    perturbed: Table  # the pooled navigator under each perturbation
    per_seed: dict[int, float]
    potential_fields: float
    verdicts: tuple[Verdict, ...]
    evolution_s: dict[int, float]
    evaluation_s: float
    steps: dict[int, list[dict]]
    rows: int  # rows evaluated (each seed's and each perturbation's apart)


def measure(
    seeds: list[int],
    worlds: int = 200,
    trials: int = 5,
    max_steps: int = 400,
    out: Path | None = None,
    quick: bool = False,
    example: Path = NAV,
    reuse: bool = False,
    evolve_only: bool = False,
) -> GeneraliseFigures | None:
    """Evolve the navigator for every seed (in ``out``), then judge every row on the test worlds."""
    from subsume.genetics.encoding import RANDOM_STREAM, Encoding
    from subsume.layer_spec import load_layer
    from subsume.sim.families import generate_set
    from subsume.sim.robot import resolve_robot
    from subsume.stack_spec import load_stack, replace_layer

    out = out if out is not None else Path(tempfile.mkdtemp(prefix="bench-generalise-"))
    out.mkdir(parents=True, exist_ok=True)
    evolved, timings, infos = {}, {}, {}
    for s in seeds:
        work = out / f"seed{s}"
        if reuse and (work / "done.json").exists():
            done = json.loads((work / "done.json").read_text())
            path, wall, info = evolved_path(work), done["wall_s"], done["steps"]
        else:
            if work.exists():
                shutil.rmtree(work)
            path, wall, info = evolve_navigator(s, work, quick, example)
        evolved[s], timings[s], infos[s] = load_stack(path), wall, info
        print(
            f"seed {s}: evolved in {wall:.0f} s: "
            + ", ".join(
                f"{i['layer']} (validation {i['validation'] or 0:.3f}, {i['effective_states']} effective states)"
                for i in info
            ),
            flush=True,
        )
    if evolve_only:
        return None

    cases = [Case.of(w, w.name) for w in generate_set("all", worlds, TEST_SEED)]
    first = evolved[seeds[0]]
    robot = resolve_robot(stack=first)[0]
    hand_avoid = replace(load_layer(example / "layers/avoid_hand.yaml"), name="avoid")
    hand_follow = replace(load_layer(example / "layers/follow.yaml"), name="follow")
    enc = Encoding(first.layers["follow"])
    rnd_words = enc.decode(enc.random(np.random.default_rng([TEST_SEED, RANDOM_STREAM]), 1))[0]
    # the seeds' navigators share the geometry: one batch of every seed's tables
    nav_tables = [{n: np.asarray(evolved[s].layers[n].words) for n in first.layers} for s in seeds]
    nav_names = [f"navigator seed {s}" for s in seeds]
    groups: list[dict] = [{"names": nav_names, "stack": first, "robot": robot, "tables": nav_tables}]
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
                "perturb": p,
            }
        )
    rows = [n for g in groups for n in g["names"]]
    t0 = time.perf_counter()
    res = run_groups(groups, cases, trials, 0, max_steps)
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
    perturbed = [pooled([res[f"navigator seed {s} | {p}"] for s in seeds], f"navigator, {p}") for p in PERTURBATIONS]

    def table_of(rs: list[Row]) -> Table:
        return Table(cases=tuple(cases), rows=tuple(rs), trials=trials, seed=0, noise=True, max_steps=max_steps)

    d = nav.summary()
    per_seed = {s: res[f"navigator seed {s}"].summary().rate for s in seeds}
    worst_p = min(p.summary().rate for p in perturbed)
    figures = GeneraliseFigures(
        seeds=tuple(seeds),
        table=table_of([nav] + [res[k] for k in rows if "|" not in k]),
        perturbed=table_of(perturbed),
        per_seed=per_seed,
        potential_fields=res["potential-fields"].summary().rate,
        verdicts=(
            Verdict("navigator reached", d.rate, FLOORS["reached"], True),
            Verdict("navigator hits/trial", d.hits_per_trial, FLOORS["hits"], False),
            Verdict("worst seed reached", min(per_seed.values()), FLOORS["seed"], True),
            Verdict("worst perturbation", worst_p, FLOORS["perturbed"], True),
        ),
        evolution_s=timings,
        evaluation_s=t_eval,
        steps=infos,
        rows=len(rows),
    )
    (out / "results.json").write_text(json.dumps(as_json(figures), indent=2))
    return figures


def as_json(f: GeneraliseFigures) -> dict:
    """results.json: every row's summary and per-family breakdown."""
    t = f.table
    return {
        "test_seed": TEST_SEED,
        "worlds": len(t.cases),
        "trials": t.trials,
        "max_steps": t.max_steps,
        "seeds": list(f.seeds),
        "evolution_s": f.evolution_s,
        "steps": f.steps,
        "rows": [t.row_dict(r) for r in t.rows],
        "perturbed": [f.perturbed.row_dict(r) for r in f.perturbed.rows],
        "per_seed": f.per_seed,
    }


def report(f: GeneraliseFigures) -> None:
    """The figures as the benchmark prints them."""
    t = f.table
    fams = t.families
    print(
        f"generalisation: {len(t.cases)} test worlds (seed {TEST_SEED}: "
        + ", ".join(f"{k} {n}" for k, n in fams.items())
        + f") x {t.trials} trials, at most {t.max_steps} steps, noise on; GA seeds {', '.join(map(str, f.seeds))}"
    )
    print(markdown(t))
    print()
    print(markdown(f.perturbed))
    print()
    for v in f.verdicts:
        print(
            f"{v.what:<22} {v.value:.3f}   floor {'>=' if v.at_least else '<='} {v.floor:.2f}: "
            f"{'OK' if v.met else 'MISSED'}"
            + (
                "  (" + ", ".join(f"seed {s} {r:.3f}" for s, r in f.per_seed.items()) + ")"
                if v.what == "worst seed reached"
                else ""
            )
        )
    nav = f.verdicts[0].value
    pf = f.potential_fields
    print(f"potential fields       {pf:.3f}   navigator / potential fields = {nav / pf if pf else float('inf'):.2f}x")
    print(
        "evolution wall time per seed (all steps): "
        + ", ".join(f"seed {s} {w:.0f} s" for s, w in f.evolution_s.items())
        + f"; evaluation {f.evaluation_s:.0f} s for {f.rows} rows"
    )


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3,4,5")
    ap.add_argument("--worlds", type=int, default=200)
    ap.add_argument("--trials", type=int, default=5)
    ap.add_argument("--max-steps", type=int, default=400)
    ap.add_argument("--out", help="keep the runs and write results.json here (default: a temporary folder)")
    ap.add_argument("--quick", action="store_true", help="smoke size: 2 seeds, 5 worlds, 1 trial, a 1-generation GA")
    ap.add_argument("--example", default=str(NAV), help="the navigator's folder (default: examples/navigate)")
    ap.add_argument("--reuse", action="store_true", help="keep a seed's finished evolution found in --out")
    ap.add_argument("--evolve-only", action="store_true", help="evolve the seeds' navigators, evaluate nothing")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.worlds, args.trials, args.max_steps = "1,2", 5, 1, 200
    figures = measure(
        [int(s) for s in args.seeds.split(",")],
        args.worlds,
        args.trials,
        args.max_steps,
        Path(args.out) if args.out else None,
        args.quick,
        Path(args.example),
        args.reuse,
        args.evolve_only,
    )
    if figures is not None:
        report(figures)
        print(f"results: {(Path(args.out) if args.out else Path('.')) / 'results.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
