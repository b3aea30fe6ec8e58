"""Inputs past the model's limits are clear errors at their line, never an OverflowError."""

from __future__ import annotations

from pathlib import Path

import pytest

from subsume.cli.main import main

WIDE = """layer: wide
states: 2
inputs: [A]
outputs: {a: 16, b: 16, c: 16, d: 16}
table:
  0: {any: {next: 1, a: 1, b: 0, c: 0, d: 0}}
  1: {any: {next: 0, a: 0, b: 0, c: 0, d: 1}}
"""


@pytest.mark.parametrize("command", ["check", "table"])
def test_a_word_wider_than_63_bits_is_refused(command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "wide.yaml"
    f.write_text(WIDE)
    assert main([command, str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:4:" in err and "65 bits" in err and "at most 63" in err
    f.write_text(WIDE.replace("d: 16}", "d: 13}"))  # 62 bits: a layer
    assert main([command, str(f)]) == 0


@pytest.mark.parametrize("name", ["~", "yes", "null"])
def test_a_map_node_named_null_or_bool_is_refused(name: str, tmp_path: Path) -> None:
    from subsume.sim.world_spec import load_world
    from subsume.yamlio import SpecErrors

    f = tmp_path / "world.yaml"
    f.write_text(
        "arena: [2, 1]\nstarts: [[0.3, 0.5, 0]]\ngoal: {at: [1.7, 0.5]}\n"
        f"map:\n  nodes: {{{name}: [0.5, 0.5], b: [1.5, 0.5]}}\n  edges: [[a, b]]\n"
    )
    with pytest.raises(SpecErrors, match="map node's name") as exc:
        load_world(f)
    assert f"{f}:5:" in str(exc.value)


def _brute_self_intersection(poly):
    """The definition: every pair of non-adjacent edges, in order."""
    from subsume.sim.world import segments_intersect

    n = len(poly)
    for i in range(n):
        for j in range(i + 1, n):
            if j == i or (j + 1) % n == i or j == (i + 1) % n:
                continue
            if segments_intersect(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]):
                return i, j
    return None


def test_the_fast_self_intersection_test_is_the_definition() -> None:
    import numpy as np

    from subsume.sim.world import self_intersection

    rng = np.random.default_rng(0)
    found = 0
    for k in range(300):
        n = int(rng.integers(3, 12))
        # random polygons, some on a coarse grid so that collinear and touching edges occur
        poly = rng.integers(0, 4, size=(n, 2)).astype(float) if k % 2 else rng.uniform(0, 1, size=(n, 2))
        want = _brute_self_intersection(poly)
        assert self_intersection(poly) == want
        found += want is not None
    assert 50 < found < 300
    star = np.array(
        [
            [np.cos(t) * (1 + (i % 2)), np.sin(t) * (1 + (i % 2))]
            for i, t in enumerate(np.linspace(0, 6.28, 12, endpoint=False))
        ]
    )
    assert self_intersection(star) is None


def test_a_polygon_of_3000_vertices_is_checked_and_one_of_20000_is_refused(tmp_path: Path) -> None:
    import subprocess
    import sys

    import numpy as np

    t = np.linspace(0, 2 * np.pi, 3000, endpoint=False)
    ring = [[round(float(1.0 + 0.5 * np.cos(a)), 6), round(float(1.0 + 0.5 * np.sin(a)), 6)] for a in t]
    f = tmp_path / "world.yaml"
    head = "arena: [2, 2]\nstarts: [[0.2, 0.2, 0]]\ngoal: {at: [1.8, 1.8]}\nobstacles:\n"
    f.write_text(head + f"  - {{name: ring, polygon: {ring}}}\n")
    code = "import sys; from subsume.sim.world_spec import load_world; load_world(sys.argv[1])"
    r = subprocess.run([sys.executable, "-c", code, str(f)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-500:]
    t = np.linspace(0, 2 * np.pi, 20_000, endpoint=False)
    big = [[round(float(1.0 + 0.5 * np.cos(a)), 6), round(float(1.0 + 0.5 * np.sin(a)), 6)] for a in t]
    f.write_text(f.read_text().replace(str(ring), str(big)))
    from subsume.sim.world_spec import load_world
    from subsume.yamlio import SpecErrors

    with pytest.raises(SpecErrors, match="at most 10000 a polygon"):
        load_world(f)
