"""Worlds: YAML and lab .wrl/.top loading, and clear errors for bad geometry."""

from pathlib import Path

import numpy as np
import pytest

from subsume.sim.lab import load_top
from subsume.sim.world import segments_intersect, self_intersection
from subsume.sim.world_spec import load_world
from subsume.yamlio import SpecErrors

ROOT = Path(__file__).resolve().parent.parent
LAB = ROOT / "examples" / "lab"  # the lab's own world files


def write(tmp_path: Path, text: str, name: str = "w.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_paper_world_geometry():
    w = load_world(ROOT / "examples/paper/world.yaml")
    assert w.size == (3.0, 2.0)
    assert len(w.segments) == 8  # the box's 4 edges and the 4 arena walls
    box = [o for o in w.obstacles if o.kind == "obstacle"]
    assert len(box) == 1
    xs, ys = box[0].points[:, 0], box[0].points[:, 1]
    assert (xs.max() - xs.min(), ys.max() - ys.min()) == (0.5, 1.0)  # the paper's 1.0 x 0.5 m obstacle
    assert w.goal == (2.6, 1.0) and w.goal_tolerance == 0.15
    assert len(w.starts) >= 5 and all(s[0] < 1.25 for s in w.starts)  # starts in front of it
    assert w.topo is None


@pytest.mark.parametrize(
    "name, n_obstacles, n_nodes",
    [("bug", 1, 8), ("obstacle", 1, 4), ("obstacles", 9, 61), ("room", 1, None), ("empty", 0, None)],
)
def test_lab_worlds_load(name, n_obstacles, n_nodes):
    w = load_world(LAB / f"{name}.wrl")
    assert w.size == (1.0, 1.0)
    assert sum(o.kind == "obstacle" for o in w.obstacles) == n_obstacles
    assert sum(o.kind == "wall" for o in w.obstacles) == 4
    assert not w.walls  # the lab draws its walls as polygons
    if n_nodes is None:
        assert w.topo is None  # empty .top beside it
    else:
        assert w.topo.number_of_nodes() == n_nodes
        assert all("pos" in d for _, d in w.topo.nodes(data=True))


def test_top_file_given_explicitly(tmp_path):
    (tmp_path / "x.wrl").write_text((LAB / "obstacle.wrl").read_text())
    w = load_world(tmp_path / "x.wrl")
    assert w.topo is None
    w = load_world(tmp_path / "x.wrl", top=LAB / "obstacle.top")
    assert w.topo.number_of_nodes() == 4
    g = load_top(LAB / "obstacle.top")
    assert g.edges[0, 1]["weight"] == pytest.approx(0.4)


def test_yaml_world_with_wrl_geometry_and_map(tmp_path):
    p = write(
        tmp_path,
        f"""
world: lab-room
wrl: {LAB / "room.wrl"}
starts: [[0.2, 0.45, 0.0]]
goal: {{at: [0.8, 0.45], tolerance: 0.05}}
map:
  nodes: {{a: [0.3, 0.2], b: [0.7, 0.2]}}
  edges: [[a, b]]
""",
    )
    w = load_world(p)
    assert w.goal == (0.8, 0.45) and w.starts == ((0.2, 0.45, 0.0),)
    assert w.topo.edges["a", "b"]["weight"] == pytest.approx(0.4)
    assert len(w.segments) == 20


def test_yaml_shapes(tmp_path):
    p = write(
        tmp_path,
        """
arena: {width: 2, height: 1}
walls: false
obstacles:
  - {name: tri, polygon: [[0.2, 0.2], [0.4, 0.2], [0.3, 0.4]]}
  - {name: fence, segment: [1.0, 0.0, 1.0, 0.5]}
starts: [{x: 0.1, y: 0.8, theta_deg: 90}]
goal: [1.5, 0.5]
""",
    )
    w = load_world(p)
    assert len(w.segments) == 4
    assert w.starts[0][2] == pytest.approx(np.pi / 2)
    assert w.goal_tolerance == 0.10


BAD = [
    ("obstacles: [{name: box, rect: [0.5, .nan, 1.0, 1.0]}]", "box", "NaN"),
    ("obstacles: [{name: sliver, polygon: [[0.5, 0.5], [1.0, 0.5]]}]", "sliver", "at least 3 vertices"),
    (
        "obstacles: [{name: bowtie, polygon: [[0.2, 0.2], [0.6, 0.6], [0.6, 0.2], [0.2, 0.6]]}]",
        "bowtie",
        "self-intersecting",
    ),
    (
        "obstacles: [{name: box, rect: [0.5, 0.5, 1.0, 1.0]}]\nstarts: [[0.7, 0.7, 0]]",
        "starts[0]",
        "inside obstacle box",
    ),
    ("goal: {at: [5.0, 0.5]}", "goal", "outside the arena"),
    ("starts: [[-1, 0.5, 0]]", "starts[0]", "outside the arena"),
    ("obstacles: [{name: box, rect: [0.5, 0.5, 0.4, 1.0]}]", "box", "x1 > x0"),
    ("obstacles: [{name: q, circle: 3}]", "circle", "unknown key"),
]


@pytest.mark.parametrize("extra, key, message", BAD)
def test_bad_geometry_is_reported_with_file_line_and_element(tmp_path, extra, key, message):
    p = write(tmp_path, "world: bad\narena: [2.0, 1.5]\n" + extra + "\n")
    with pytest.raises(SpecErrors) as exc:
        load_world(p)
    text = str(exc.value)
    assert str(p) in text and f"'{key}'" in text and message in text
    err = next(e for e in exc.value.errors if message in e.message)
    assert err.line is not None and err.line >= 3


def test_bad_wrl_polygon_names_file_and_polygon(tmp_path):
    p = tmp_path / "bad.wrl"
    p.write_text("( dimensions x 1 1 )\n; comment\n( polygon obstacle twist 0.2 0.2 0.6 0.6 0.6 0.2 0.2 0.6 )\n")
    with pytest.raises(SpecErrors) as exc:
        load_world(p)
    e = exc.value.errors[0]
    assert e.file == str(p) and e.line == 3 and e.key == "twist" and "self-intersecting" in e.message


def test_missing_arena(tmp_path):
    with pytest.raises(SpecErrors, match="missing key: arena"):
        load_world(write(tmp_path, "world: x\n"))


def test_intersection_helpers():
    a, b = np.array([0.0, 0.0]), np.array([1.0, 1.0])
    assert segments_intersect(a, b, np.array([0.0, 1.0]), np.array([1.0, 0.0]))
    assert segments_intersect(a, b, np.array([1.0, 1.0]), np.array([2.0, 0.0]))  # touching at an end
    assert not segments_intersect(a, b, np.array([0.0, 0.5]), np.array([0.4, 0.9]))
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    assert self_intersection(square) is None
    assert self_intersection(square[[0, 2, 1, 3]]) is not None


def test_clearances_of_many_points_equal_one_at_a_time():
    w = load_world(LAB / "obstacles.wrl")
    pts = np.random.default_rng(4).uniform(0, 3, (300, 2))
    assert np.allclose(w.clearances(pts), [w.clearance(p) for p in pts], rtol=0, atol=1e-12)
