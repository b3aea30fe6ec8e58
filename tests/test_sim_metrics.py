"""Path similarity: symmetric mean closest-point distance, as a similarity."""

import numpy as np
import pytest

from subsume.sim.metrics import path_similarity, path_similarity_batch, resample


def line(x0, x1, y, n=50):
    return np.column_stack([np.linspace(x0, x1, n), np.full(n, y)])


def test_identical_paths_score_one():
    ref = np.array([[0, 0], [1, 0], [1, 1], [2, 1]], float)
    assert path_similarity(ref, ref) == pytest.approx(1.0)
    assert path_similarity(resample(ref, 0.013), ref) == pytest.approx(1.0)


@pytest.mark.parametrize("d", [0.02, 0.1, 0.3])
def test_parallel_offset_gives_one_over_one_plus_d_over_scale(d):
    ref = line(0, 2, 0)
    assert path_similarity(line(0, 2, d), ref, scale=0.1) == pytest.approx(1 / (1 + d / 0.1), rel=1e-9)


def test_similarity_falls_with_distance_and_needs_coverage():
    ref = line(0, 2, 0)
    vals = [path_similarity(line(0, 2, d), ref) for d in (0.0, 0.05, 0.2, 0.8)]
    assert vals == sorted(vals, reverse=True) and 0 < vals[-1] < 0.2
    # a robot that stays on the first 10 cm of the reference is close to it, but covers little of it
    assert path_similarity(line(0, 0.1, 0), ref) < 0.2
    # standing still or turning in place (repeated points) changes nothing
    t = line(0, 2, 0.05, 30)
    assert path_similarity(np.repeat(t, 3, axis=0), ref) == pytest.approx(path_similarity(t, ref))
    # a single point
    assert path_similarity(np.array([[1.0, 0.1]]), ref) < path_similarity(line(0, 2, 0.1), ref)


def test_batch_equals_single():
    rng = np.random.default_rng(0)
    ref = np.cumsum(rng.normal(0, 0.05, (80, 2)), axis=0)
    poses = np.cumsum(rng.normal(0, 0.05, (5, 40, 3)), axis=1)
    lengths = np.array([40, 10, 1, 25, 2])
    got = path_similarity_batch(poses, lengths, ref, spacing=None)
    want = [path_similarity(poses[b, : lengths[b]], ref) for b in range(5)]
    assert np.allclose(got, want, rtol=1e-12)
    approx = path_similarity_batch(poses, lengths, ref)  # reference resampled at 5 cm
    assert np.allclose(approx, want, atol=0.02)


def test_batch_with_one_reference_per_robot():
    refs = [line(0, 2, 0), line(0, 2, 1), np.array([[0.0, 0.0], [1.0, 1.0]])]
    poses = np.stack([np.column_stack([line(0, 2, y, 20), np.zeros(20)]) for y in (0.1, 0.9, 0.5)])
    got = path_similarity_batch(poses, np.array([20, 20, 20]), refs, spacing=None, ref_index=np.array([0, 1, 2]))
    want = [path_similarity(poses[b], refs[b]) for b in range(3)]
    assert np.allclose(got, want, rtol=1e-12) and got[0] == pytest.approx(got[1])
