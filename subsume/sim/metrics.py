"""Episode metrics beyond the counters: how close a trajectory keeps to a reference path.

**Path similarity** (the fitness's ``Path`` term; the lab does not publish theirs) is a
*symmetric mean closest-point distance* turned into a similarity:

    d = ( mean over the trajectory of the distance to the reference polyline
        + mean over the reference of the distance to the trajectory polyline ) / 2
    Path = 1 / (1 + d / scale)

Each mean is weighted by arc length (every polyline segment counts with its length,
measured at its midpoint), so standing still or turning in place adds nothing and a
densely sampled reference weighs no more than a sparse one. The second term makes a
robot that stays on the first metre of the reference score low: the reference must be
covered, not only kept close to. ``Path`` is 1 for identical paths and falls to 1/2 at
a mean offset of ``scale`` (default 0.10 m, one robot diameter); the ``1/(1 + x)`` form
matches the paper's other fitness terms.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from subsume.sim.geometry import pt_seg_d2
from subsume.sim.kernel_cache import ensure_current

SCALE = 0.10


@njit(cache=True)
def _pt_poly_d(px: float, py: float, poly: np.ndarray, n: int) -> float:
    best = np.inf
    if n == 1:
        return np.hypot(px - poly[0, 0], py - poly[0, 1])
    for k in range(n - 1):
        d = pt_seg_d2(px, py, poly[k, 0], poly[k, 1], poly[k + 1, 0], poly[k + 1, 1])
        if d < best:
            best = d
    return np.sqrt(best)


@njit(cache=True)
def _mean_dist(a: np.ndarray, na: int, b: np.ndarray, nb: int) -> float:
    """Arc-length weighted mean distance from polyline a to polyline b (midpoint rule)."""
    total, wsum = 0.0, 0.0
    for k in range(na - 1):
        seg = np.hypot(a[k + 1, 0] - a[k, 0], a[k + 1, 1] - a[k, 1])
        if seg == 0.0:
            continue
        mx, my = 0.5 * (a[k, 0] + a[k + 1, 0]), 0.5 * (a[k, 1] + a[k + 1, 1])
        total += seg * _pt_poly_d(mx, my, b, nb)
        wsum += seg
    if wsum == 0.0:
        return _pt_poly_d(a[0, 0], a[0, 1], b, nb)
    return total / wsum


@njit(cache=True)
def _similarity(traj: np.ndarray, nt: int, ref: np.ndarray, nr: int, scale: float) -> float:
    d = 0.5 * (_mean_dist(traj, nt, ref, nr) + _mean_dist(ref, nr, traj, nt))
    return 1.0 / (1.0 + d / scale)


@njit(cache=True)
def _similarity_batch(
    poses: np.ndarray, lengths: np.ndarray, refs: np.ndarray, offsets: np.ndarray, which: np.ndarray, scale: float
) -> np.ndarray:
    out = np.empty(poses.shape[0])
    for b in range(poses.shape[0]):
        k = which[b]
        r = refs[offsets[k] : offsets[k + 1]]
        out[b] = _similarity(poses[b], lengths[b], r, r.shape[0], scale)
    return out


def resample(path: np.ndarray, spacing: float) -> np.ndarray:
    """A polyline resampled at equal arc-length ``spacing`` (end points kept)."""
    path = np.asarray(path, float)[:, :2]
    seg = np.hypot(*np.diff(path, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] == 0:
        return path[:1].copy()
    n = max(int(np.ceil(s[-1] / spacing)), 1)
    u = np.linspace(0.0, s[-1], n + 1)
    return np.column_stack([np.interp(u, s, path[:, 0]), np.interp(u, s, path[:, 1])])


def path_similarity(traj: np.ndarray, ref: np.ndarray, scale: float = SCALE) -> float:
    """Path similarity in [0, 1] of a trajectory (n, 2+) to a reference polyline (m, 2+)."""
    ensure_current()
    t = np.ascontiguousarray(np.asarray(traj, float)[:, :2])
    r = np.ascontiguousarray(np.asarray(ref, float)[:, :2])
    if len(t) == 0 or len(r) == 0:
        raise ValueError("path_similarity needs non-empty paths")
    return float(_similarity(t, len(t), r, len(r), float(scale)))


def path_similarity_batch(
    poses: np.ndarray,
    lengths: np.ndarray,
    ref: np.ndarray | list[np.ndarray],
    scale: float = SCALE,
    spacing: float | None = 0.05,
    ref_index: np.ndarray | None = None,
) -> np.ndarray:
    """``path_similarity`` of each row ``poses[b, :lengths[b]]`` (as in Episodes), compiled.

    ``ref`` is one reference (m, 2), or a list of them with ``ref_index[b]`` naming robot
    b's. ``spacing`` resamples the references first (default 5 cm: within 0.02 of the
    exact value, at half the cost); None uses them as given.
    """
    ensure_current()
    refs = [ref] if ref_index is None else list(ref)
    refs = [np.asarray(r, float)[:, :2] for r in refs]
    if spacing is not None:
        refs = [resample(r, spacing) for r in refs]
    offsets = np.concatenate([[0], np.cumsum([len(r) for r in refs])]).astype(np.int64)
    which = np.zeros(len(poses), np.int64) if ref_index is None else np.asarray(ref_index, np.int64)
    p = np.ascontiguousarray(np.asarray(poses, float)[:, :, :2])
    return _similarity_batch(
        p, np.asarray(lengths, np.int64), np.ascontiguousarray(np.vstack(refs)), offsets, which, float(scale)
    )
