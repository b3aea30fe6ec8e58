"""The Gymnasium interface: registration, check_env, the vector env against
single envs, a stack as a policy reproducing run_episodes, rewards that sum to the fitness."""

from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402 - imported after the line that makes it possible

from subsume.gym import NavigateEnv, NavigateVectorEnv, StackPolicy  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.episodes import run_episodes  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.fitness import Weights, combine  # noqa: E402 - imported after the line that makes it possible
from subsume.sim.world_spec import load_world  # noqa: E402 - imported after the line that makes it possible
from subsume.stack_spec import load_stack  # noqa: E402 - imported after the line that makes it possible

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "examples" / "paper"


@pytest.mark.parametrize("obs,action", [("bits", "multidiscrete"), ("ranges", "discrete")])
def test_make_and_check_env(obs, action):
    env = gymnasium.make(
        "subsume/Navigate-v0",
        world=str(PAPER / "world.yaml"),
        robot="paper",
        obs=obs,
        action=action,
        render_mode="rgb_array",
    )
    check_env(env.unwrapped)
    o, info = env.reset(seed=4)
    assert env.observation_space.contains(o) and info["n_steps"] == 0
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    o2, r, term, trunc, info = env.step(15 if action == "discrete" else np.array([0, 15]))  # forward, full
    assert env.observation_space.contains(o2) and np.isfinite(r) and info["tick"] == 1 and not info["hit"]
    assert not np.array_equal(env.render(), frame)  # the robot moved on the picture


def test_check_env_through_the_vector_api():
    vec = gymnasium.make_vec("subsume/Navigate-v0", num_envs=2, vectorization_mode="sync", max_steps=20)
    for e in vec.envs:
        check_env(e.unwrapped)
    native = gymnasium.make_vec(
        "subsume/Navigate-v0", num_envs=3, vectorization_mode="vector_entry_point", max_steps=20
    )
    assert isinstance(native.unwrapped, NavigateVectorEnv)
    assert native.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    obs, _ = native.reset(seed=5)
    assert native.observation_space.contains(obs)
    obs2, _ = native.reset(seed=5)
    assert np.array_equal(obs, obs2)  # seeded resets repeat
    o, r, te, tr, info = native.step(native.action_space.sample())
    assert native.observation_space.contains(o) and r.shape == te.shape == tr.shape == (3,)
    assert info["n_steps"].tolist() == [1, 1, 1]


def _run_single(seed, actions, max_steps):
    env = NavigateEnv(max_steps=max_steps)
    out = []
    obs, _ = env.reset(seed=seed)
    done = False
    for a in actions:
        if done:  # NEXT_STEP: the action is ignored
            obs, _ = env.reset()
            out.append((obs, 0.0, False, False))
            done = False
            continue
        obs, r, te, tr, _ = env.step(a)
        out.append((obs, r, te, tr))
        done = te or tr
    return out


def test_vector_env_is_single_envs_bit_for_bit_with_autoreset():
    n, steps, seed = 3, 16, 11
    rng = np.random.default_rng(0)
    actions = np.stack([rng.integers(0, 4, (steps, n)), rng.integers(0, 16, (steps, n))], axis=2)
    venv = NavigateVectorEnv(n, max_steps=5)
    venv.reset(seed=seed)
    got = [venv.step(actions[t]) for t in range(steps)]
    for i in range(n):
        want = _run_single(seed + i, actions[:, i], 5)
        for t, (o, r, te, tr) in enumerate(want):
            assert np.array_equal(got[t][0][i], o), (i, t)
            assert got[t][1][i] == r and got[t][2][i] == te and got[t][3][i] == tr, (i, t)
        # episodes ended (truncated at 5 steps) and the next step restarted them
        ends = [t for t in range(steps - 1) if got[t][3][i]]
        assert ends and all(got[t + 1][4]["n_steps"][i] == 0 and got[t + 1][1][i] == 0.0 for t in ends)


def test_stack_policy_reproduces_run_episodes_and_the_return_is_the_fitness():
    world = load_world(PAPER / "world.yaml")
    stack = load_stack(PAPER / "stack.yaml")
    start, noise_seed, k = world.starts[0], 7, 80
    ep = run_episodes(stack, world, "paper", [start], [noise_seed], max_steps=k)
    env = NavigateEnv(world, "paper", max_steps=k)
    policy = StackPolicy(stack, "paper")
    obs, info = env.reset(seed=0, options={"start": start, "noise_seed": noise_seed})
    phi0 = env.sim.fitness(0) - env.sim.weights.K2  # phi at the start (n_steps counted as 1)
    total, path, done = 0.0, [info["pose"]], False
    while not done:
        obs, r, term, trunc, info = env.step(policy(obs))
        total += r
        path.append(info["pose"])
        done = term or trunc
    n = int(ep.n_steps[0])
    assert info["n_steps"] == n and info["n_stuck"] == int(ep.n_stuck[0]) and info["n_back"] == int(ep.n_back[0])
    assert np.array_equal(np.array(path), ep.poses[0, : n + 1])
    assert total == pytest.approx(info["fitness"] - phi0, rel=1e-12, abs=1e-9)
    # the GA's formula on the episode (without the path term the env cannot compute)
    terms = dict(dist=ep.dist_dest, steps=ep.n_steps, stuck=ep.n_stuck, back=ep.n_back, reached=ep.reached)
    terms = {k: np.asarray(v, np.float64) for k, v in terms.items()} | {"path": np.zeros(1)}
    assert info["fitness"] == combine(env.sim.weights, terms)[0]
    assert env.sim.weights == Weights()  # the one set of defaults


def test_env_weights_are_the_fitness_weights():
    env = NavigateEnv(PAPER / "world.yaml", "paper", weights={"K2": 50, "K6": 5})
    assert env.sim.weights == Weights(K2=50.0, K6=5.0)
    with pytest.raises(ValueError, match="unknown weight 'K9'"):
        NavigateEnv(PAPER / "world.yaml", "paper", weights={"K9": 1})
    with pytest.raises(ValueError, match="K5 weighs the path"):
        NavigateEnv(PAPER / "world.yaml", "paper", weights={"K5": 1})


def test_stack_policy_in_the_vector_env_beside_a_random_policy():
    n = 4
    venv = NavigateVectorEnv(n, max_steps=40)
    policy = StackPolicy(load_stack(PAPER / "stack.yaml"), n=n)
    obs, _ = venv.reset(seed=2)
    stack_return = np.zeros(n)
    for _ in range(40):
        obs, r, te, tr, _ = venv.step(policy(obs))
        stack_return += r
        if (te | tr).any():
            break
    assert np.isfinite(stack_return).all() and (te | tr).all()  # all truncate together at max_steps


def test_bad_arguments_are_errors():
    with pytest.raises(ValueError, match="obs"):
        NavigateEnv(obs="pixels")
    with pytest.raises(ValueError, match="action"):
        NavigateEnv(action="box")
    env = NavigateEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="out of range"):
        env.step(np.array([4, 0]))
