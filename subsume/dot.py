"""A stack as Graphviz DOT text, and the labels every drawing of a stack shares.

Part of the core: ``subsume graph -o stack.dot`` needs neither Graphviz nor matplotlib.
Pictures (PNG, SVG, PDF) are drawn by :mod:`subsume.viz.render`.
"""

from __future__ import annotations

from subsume.stack import Stack

__all__ = ["STYLE", "edge_label", "label", "to_dot"]

STYLE = {
    "sensor": {"shape": "ellipse", "color": "#4c72b0"},
    "layer": {"shape": "box", "color": "#55a868"},
    "suppress": {"shape": "circle", "color": "#c44e52"},
    "inhibit": {"shape": "circle", "color": "#8172b2"},
    "actuator": {"shape": "doubleoctagon", "color": "#dd8452"},
}


def label(stack: Stack, part: str) -> str:
    kind = stack.kind(part)
    if kind == "layer":
        layer = stack.layers[part]
        states = f"{layer.n_states} state" + ("s" if layer.n_states != 1 else "")
        return f"{part}\n{states}\n{layer.n_words}x{layer.word_bits} bits"
    if kind in ("suppress", "inhibit"):
        return f"{'S' if kind == 'suppress' else 'I'} {stack.nodes[part].hold}\n{part}"
    if kind == "sensor":
        return part if stack.sensors[part] == 1 else f"{part}[{stack.sensors[part]}]"
    return part


def edge_label(stack: Stack, source: str, ports: list[str]) -> str:
    width = stack.width(source)
    named = [p for p in ports if p]
    return f"{width}" + (f" → {','.join(named)}" if named else "")


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def to_dot(stack: Stack) -> str:
    """The stack as a DOT digraph: one node per part, one edge per wire (dashed: dominant or inhibiting)."""
    font = 'fontname="Helvetica"'
    lines = [f"digraph {_quote(stack.name)} {{", f"  rankdir=LR; label={_quote(stack.name)}; {font};"]
    for part, data in stack.graph.nodes(data=True):
        st = STYLE[data["kind"]]
        lines.append(
            f"  {_quote(part)} [label={_quote(label(stack, part))}, shape={st['shape']}, "
            f'color="{st["color"]}", {font}];'
        )
    for u, v, data in stack.graph.edges(data=True):
        style = "dashed" if "by" in data["ports"] else "solid"
        lines.append(
            f"  {_quote(u)} -> {_quote(v)} [label={_quote(edge_label(stack, u, data['ports']))}, "
            f"style={style}, {font}];"
        )
    lines.append("}")
    return "\n".join(lines) + "\n"
