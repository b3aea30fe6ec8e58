"""Counter-based noise: every random number is a pure function of (seed, tick, stream, index).

A robot's noise must be the same whether it runs alone (:class:`subsume.sim.robot_env.RobotEnv`)
or as one of 2,000 in a batch, and must cost a few nanoseconds per laser reading. A
stateful generator per robot gives neither cheaply, so each number is a splitmix64
hash of its coordinates instead: ``key = mix(mix(seed) ^ tick)`` once per robot and
tick, then ``mix(key ^ (stream << 32 | index // 2))`` gives the 64 bits of draws
``index`` and ``index + 1`` (32 bits each). The loops are simple enough for LLVM to
vectorize (64-bit multiplies and table gathers on AVX-512).

Gaussian numbers come from a piecewise-linear inverse normal CDF on 4,096
equal-probability cells (top 12 bits pick the cell, the other 20 interpolate): exact
quantiles at the knots, tails bounded at ±4.0 σ with their conditional mean kept.
Uniform noise of scale ``s`` is uniform on ``[-s, s]``.
"""

from __future__ import annotations

from collections.abc import Sequence
from statistics import NormalDist

import numpy as np
from numba import njit

NOISE_KINDS = ("none", "gaussian", "uniform")
NONE, GAUSSIAN, UNIFORM = 0, 1, 2

# streams: which kind of draw a number is for, so the streams never overlap
STREAM_RANGE, STREAM_ADVANCE, STREAM_TURN = 0, 1, 2

_GAMMA = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30, _S27, _S31, _S32 = np.uint64(30), np.uint64(27), np.uint64(31), np.uint64(32)
_LO32 = np.uint64(0xFFFFFFFF)
_INV32 = 1.0 / 4294967296.0

GAUSS_CELLS = 4096


def _gauss_knots(cells: int) -> np.ndarray:
    """Knots of a piecewise-linear inverse normal CDF on ``cells`` equal-probability cells.

    Inner knots are the exact quantiles k/cells; the two outer knots are set so that each
    tail cell keeps the tail's true conditional mean, so the variance stays close to 1.
    """
    nd = NormalDist()
    k = np.array([nd.inv_cdf(i / cells) for i in range(1, cells)])
    mass = 1.0 / cells
    tail_mean = -nd.pdf(k[0]) / mass  # E[Z | Z < k_1]
    k0 = 2 * tail_mean - k[0]
    return np.concatenate([[k0], k, [-k0]])


GAUSS_KNOTS = _gauss_knots(GAUSS_CELLS)  # (4097,): the draws read knots k and k + 1 (32 KB, one cache line a draw)
_CELL_SHIFT = np.uint64(32 - 12)
_FRAC_MASK = np.uint64((1 << 20) - 1)
_INV20 = 1.0 / (1 << 20)


@njit(inline="always", cache=True)
def splitmix64(x: np.uint64) -> np.uint64:
    z = x + _GAMMA
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


@njit(inline="always", cache=True)
def tick_key(seed: np.uint64, tick: np.uint64) -> np.uint64:
    """The per-robot, per-tick key every draw of that tick starts from."""
    return splitmix64(splitmix64(seed) ^ tick)


@njit(inline="always", cache=True)
def word32(key: np.uint64, stream: np.uint64, index: np.uint64) -> np.uint64:
    """32 random bits for draw ``index`` of ``stream``: half ``index % 2`` of hash ``index // 2``."""
    h = splitmix64(key ^ ((stream << _S32) | (index >> np.uint64(1))))
    return (h >> ((index & np.uint64(1)) * _S32)) & _LO32


@njit(inline="always", cache=True)
def uniform32(v: np.uint64) -> float:
    """32 random bits as a uniform number in (0, 1)."""
    return (float(v) + 0.5) * _INV32


@njit(inline="always", cache=True)
def gauss32(v: np.uint64, knots: np.ndarray) -> float:
    """32 random bits as a standard normal number: the top 12 bits pick the cell, 20 interpolate."""
    k = v >> _CELL_SHIFT
    lo = knots[k]
    return lo + float(v & _FRAC_MASK) * _INV20 * (knots[k + np.uint64(1)] - lo)


@njit(inline="always", cache=True)
def draw(kind: int, scale: float, v: np.uint64, knots: np.ndarray) -> float:
    """A noise value of ``kind`` and ``scale`` from 32 random bits."""
    if kind == GAUSSIAN:
        return scale * gauss32(v, knots)
    if kind == UNIFORM:
        return scale * (2.0 * uniform32(v) - 1.0)
    return 0.0


@njit(cache=True)
def _sample(
    kind: int, scale: float, seeds: np.ndarray, tick: int, stream: int, n: int, knots: np.ndarray
) -> np.ndarray:
    out = np.empty((seeds.shape[0], n))
    for b in range(seeds.shape[0]):
        key = tick_key(seeds[b], np.uint64(tick))
        for i in range(n):
            out[b, i] = draw(kind, scale, word32(key, np.uint64(stream), np.uint64(i)), knots)
    return out


def sample(kind: str, scale: float, seeds: np.ndarray | int, tick: int, stream: int, n: int) -> np.ndarray:
    """(B, n) draws exactly as the simulator makes them (index i of a stream uses half i%2 of hash i//2).

    For tests and for anyone who wants to see the noise a robot will get.
    """
    seeds = np.atleast_1d(np.asarray(seeds)).astype(np.int64).view(np.uint64)
    return _sample(NOISE_KINDS.index(kind), float(scale), seeds, int(tick), int(stream), int(n), GAUSS_KNOTS)


def as_seeds(seeds: np.ndarray | Sequence[int] | int) -> np.ndarray:
    """Seeds as the uint64 array the kernels take (negative ints wrap, as in two's complement)."""
    return np.atleast_1d(np.asarray(seeds, dtype=np.int64)).view(np.uint64).copy()
