"""The simulator's outputs, pinned bit for bit: shipped examples run through every loop.

The digests were computed by the simulator before its loops were merged into one (episodes,
``RobotEnv``, the gym and the baselines each had their own tick loop). A change to any
reading, pose, counter, recorded tick or fitness value changes a digest.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest

from subsume import Machine
from subsume.layer import unpack_fields
from subsume.sim.baselines import run_baseline
from subsume.sim.episodes import Recorder, run_episodes
from subsume.sim.families import generate
from subsume.sim.fitness import Weights, combine
from subsume.sim.metrics import path_similarity_batch
from subsume.sim.planning import reference_path
from subsume.sim.robot import robot_for
from subsume.sim.robot_env import RobotEnv
from subsume.sim.world_spec import load_world
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "examples/paper"
NAV = ROOT / "examples/navigate"

GOLDEN = {
    "paper": "b9222a652f119074",
    "paper_evolved": "7f6e974ff5cfbefc",
    "navigate": "c384aa30e2b73842",
    "potential-fields": "a529b2aa0d4a0e66",
    "potential-fields+map": "76c963a07001561e",
    "robot_env": "74e823cf3c6c80ed",
    "fitness": "725d8125d303b76d",
    "gym_policy": "93cc05585922f7ad",
    "gym_vector": "7bdf6c7d5c56a04b",
}


def digest(*arrays: np.ndarray) -> str:
    """A short sha256 of the arrays' dtypes, shapes and bytes."""
    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(str((a.dtype.str, a.shape)).encode())
        h.update(a.tobytes())
    return h.hexdigest()[:16]


def episodes_digest(ep) -> str:
    parts = [ep.poses, ep.lengths, ep.n_steps, ep.n_stuck, ep.n_back, ep.reached, ep.dist_dest]
    ticks = ep.ticks
    return digest(*parts, *(ticks[k] for k in sorted(ticks)))


def paper_case(stack_file: str, parallel: bool = False):
    world = load_world(PAPER / "world.yaml")
    stack = load_stack(PAPER / stack_file)
    starts = np.array(world.starts, dtype=np.float64)
    seeds = np.arange(len(starts)) + 11
    return run_episodes(
        stack, world, robot_for(stack), starts, seeds, max_steps=120, observers=[Recorder()], parallel=parallel
    )


def navigate_case():
    world = generate("doors", 5)
    stack = load_stack(NAV / "stack_evolved.yaml")
    starts = np.array(world.starts[:4], dtype=np.float64)
    return run_episodes(
        stack, world, robot_for(stack), starts, np.arange(len(starts)) + 3, max_steps=150, observers=[Recorder()]
    )


def baseline_case(name: str):
    world = load_world(PAPER / "world.yaml")
    starts = np.array(world.starts[:4], dtype=np.float64)
    return run_baseline(name, world, "paper", starts, np.arange(4) + 5, max_steps=80, observers=[Recorder()])


@pytest.mark.parametrize("parallel", [False, True])
@pytest.mark.parametrize("case", ["paper", "paper_evolved"])
def test_paper_episodes(case, parallel):
    ep = paper_case("stack.yaml" if case == "paper" else "stack_evolved.yaml", parallel)
    assert episodes_digest(ep) == GOLDEN[case]


def test_navigate_episodes():
    assert episodes_digest(navigate_case()) == GOLDEN["navigate"]


@pytest.mark.parametrize("name", ["potential-fields", "potential-fields+map"])
def test_baselines(name):
    assert episodes_digest(baseline_case(name)) == GOLDEN[name]


def test_robot_env_driven_by_machine():
    world = load_world(PAPER / "world.yaml")
    stack = load_stack(PAPER / "stack.yaml")
    rows = []
    for k, start in enumerate(world.starts[:3]):
        env = RobotEnv(world, "paper", start, seed=k + 7)
        m = Machine(stack)
        for _ in range(100):
            if env.counters["reached"]:
                break
            bits = env.sense()
            rows.append([*bits.values(), *env.rays.tolist()])
            msg = m.step({s: bits[s] for s in stack.sensors})["motors"]
            f = unpack_fields(stack.actuators["motors"], msg.data)
            env.act(int(f["dir"]), int(f["mag"]), msg.valid)
        c = env.counters
        rows.append([c["n_steps"], c["n_stuck"], c["n_back"], float(c["reached"]), env.dist_dest])
        rows.extend(list(p) for p in env.trajectory)
    flat = np.array([v for r in rows for v in r], dtype=np.float64)
    assert digest(flat) == GOLDEN["robot_env"]


def test_fitness_of_the_paper_experiment():
    """The paper config's weights on the paper stack's episodes in the evolve world."""
    world = load_world(PAPER / "world_evolve.yaml")
    stack = load_stack(PAPER / "stack.yaml")
    starts = np.array(world.starts, dtype=np.float64)
    ep = run_episodes(stack, world, "paper", starts, np.arange(len(starts)), max_steps=100)
    path = np.array(
        [
            path_similarity_batch(ep.poses[b : b + 1], ep.lengths[b : b + 1], reference_path(world, s[:2], world.goal))[
                0
            ]
            for b, s in enumerate(starts)
        ]
    )
    terms = dict(dist=ep.dist_dest, steps=ep.n_steps, stuck=ep.n_stuck, back=ep.n_back, path=path, reached=ep.reached)
    fit = combine(Weights(K1=10, K2=200, K3=3, K4=0.5, K5=1), {k: np.asarray(v, np.float64) for k, v in terms.items()})
    assert np.array_equal(fit, combine(Weights(), {k: np.asarray(v, np.float64) for k, v in terms.items()}))
    assert digest(fit) == GOLDEN["fitness"]


def gym_policy_case():
    import gymnasium  # noqa: F401 - the gym extra

    from subsume.gym import NavigateEnv, StackPolicy

    env = NavigateEnv(PAPER / "world.yaml", "paper", max_steps=90)
    pol = StackPolicy(PAPER / "stack.yaml", "paper")
    out = []
    for k in range(3):
        obs, info = env.reset(seed=k)
        pol.reset()
        out.append(obs.astype(np.float64))
        while True:
            obs, r, term, trunc, info = env.step(pol(obs))
            out.append(np.array([*obs, r, term, trunc, info["n_steps"], info["n_stuck"], info["dist_dest"]], float))
            if term or trunc:
                out.append(np.array([info["fitness"]]))
                break
    return np.concatenate(out)


def gym_vector_case():
    import gymnasium  # noqa: F401 - the gym extra

    from subsume.gym import NavigateVectorEnv

    venv = NavigateVectorEnv(4, PAPER / "world.yaml", "paper", obs="ranges", max_steps=40)
    rng = np.random.default_rng(3)
    obs, info = venv.reset(seed=9)
    out = [obs.astype(np.float64).ravel()]
    for _ in range(60):
        a = np.stack([rng.integers(0, 4, 4), rng.integers(0, 16, 4)], axis=1)
        obs, r, term, trunc, info = venv.step(a)
        out += [obs.astype(np.float64).ravel(), r, term, trunc, info["n_stuck"], info["dist_dest"]]
    return np.concatenate([np.asarray(o, np.float64).ravel() for o in out])


def test_gym_stack_policy():
    pytest.importorskip("gymnasium")
    assert digest(gym_policy_case()) == GOLDEN["gym_policy"]


def test_gym_vector_env():
    pytest.importorskip("gymnasium")
    assert digest(gym_vector_case()) == GOLDEN["gym_vector"]
