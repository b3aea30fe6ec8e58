"""Pictures of a stack drawn with matplotlib (PNG, SVG, PDF); no Graphviz install needed.

Parts are placed in columns (sensors, layers, S/I nodes in evaluation order, actuators)
so signal flow reads left to right. DOT text is in the core (:mod:`subsume.dot`).
"""

from __future__ import annotations

import os
from pathlib import Path

import networkx as nx

from subsume.dot import STYLE, edge_label, label
from subsume.stack import Stack


def columns(stack: Stack) -> dict[str, int]:
    """Column of each part: sensors, then layers by depth through layer-to-layer wires, then nodes, actuators."""
    col: dict[str, int] = {s: 0 for s in stack.sensors}
    layer_graph = nx.DiGraph()
    layer_graph.add_nodes_from(stack.layers)
    for w in stack.wires:
        if w.source in stack.layers and w.sink in stack.layers and w.source != w.sink:
            layer_graph.add_edge(w.source, w.sink)
    cond = nx.condensation(layer_graph)  # loops through layers are legal: collapse them
    depth: dict[int, int] = {}
    for c in nx.topological_sort(cond):
        preds = [depth[p] for p in cond.predecessors(c)]
        depth[c] = (max(preds) + 1) if preds else 0
    for c, members in cond.nodes(data="members"):
        for m in members:
            col[m] = 1 + depth[c]
    base = max(col.values(), default=0) + 1
    for n in stack.node_order():
        feeders = [col.get(p, 0) for p in stack.graph.predecessors(n)]
        col[n] = max(base, max(feeders, default=0) + 1)
    last = max(col.values(), default=0) + 1
    for a in stack.actuators:
        col[a] = last
    return col


def draw_png(stack: Stack, path: str | os.PathLike) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch

    col = columns(stack)
    g = stack.graph
    per_col: dict[int, list[str]] = {}
    for part in g.nodes:
        per_col.setdefault(col[part], []).append(part)
    pos: dict[str, tuple[float, float]] = {}

    def place(c: int, parts: list[str]) -> None:
        for i, p in enumerate(parts):
            pos[p] = (c * 2.6, -(i - (len(parts) - 1) / 2) * 1.4)

    for c in sorted(per_col):
        if c > 0:
            place(c, per_col[c])
    # sensors sit level with the layers they feed, so wires cross as little as possible
    sensors = per_col.get(0, [])
    place(0, sorted(sensors, key=lambda p: -sum(pos[v][1] for v in g.successors(p)) / max(1, g.out_degree(p))))
    width = max(6.0, 2.2 * (max(per_col) + 1))
    height = max(3.5, 1.2 * max(len(v) for v in per_col.values()) + 1.0)
    fig, ax = plt.subplots(figsize=(width, height))
    for u, v, data in g.edges(data=True):
        (x0, y0), (x1, y1) = pos[u], pos[v]
        dashed = "by" in data["ports"]
        rad = 0.25 if col[v] <= col[u] else 0.0  # feedback wires bend so they stay visible
        ax.annotate(
            "",
            xy=(x1 - 0.75, y1),
            xytext=(x0 + 0.75, y0),
            arrowprops=dict(
                arrowstyle="-|>",
                color="#555",
                lw=1.3,
                linestyle="--" if dashed else "-",
                connectionstyle=f"arc3,rad={rad}",
                shrinkA=0,
                shrinkB=0,
            ),
        )
        ax.text(
            x0 + 0.6 * (x1 - x0),
            y0 + 0.6 * (y1 - y0) + 0.12,
            edge_label(stack, u, data["ports"]),
            fontsize=7,
            ha="center",
            color="#333",
        )
    for part, (x, y) in pos.items():
        kind = g.nodes[part]["kind"]
        color = STYLE[kind]["color"]
        box = FancyBboxPatch(
            (x - 0.75, y - 0.42),
            1.5,
            0.84,
            boxstyle="round,pad=0.02,rounding_size=0.4"
            if kind in ("suppress", "inhibit", "sensor")
            else "round,pad=0.02,rounding_size=0.08",
            fc=color + "33",
            ec=color,
            lw=1.6,
        )
        ax.add_patch(box)
        ax.text(x, y, label(stack, part), ha="center", va="center", fontsize=8)
    xs = [p[0] for p in pos.values()]
    ys = [p[1] for p in pos.values()]
    ax.set_xlim(min(xs) - 1.0, max(xs) + 1.0)
    ax.set_ylim(min(ys) - 0.9, max(ys) + 0.9)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(f"{stack.name}   (dashed: dominant / inhibiting wire; numbers: bits)", fontsize=9)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, path)
    return path
