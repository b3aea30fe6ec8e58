"""A stack as portable C99: the sequential baseline a microcontroller runs.

:func:`c_sources` turns a :class:`~subsume.stack.Stack` into one header and one source file.
The tables are ``const`` arrays of the raw memory words (the same words as the hardware's
ROMs; on AVR they stay in flash through ``PROGMEM``), the registers are a struct the caller
owns (no heap, no globals written), and ``<p>_step`` is the tick of
:class:`subsume.engine.Machine`, written out layer after layer and node after node:

1. the S/I network on the registers as they stand (nodes in ``Stack.node_order()``);
2. the clock edge: every layer's address is formed from the pre-edge messages, then every
   layer latches its word and every node loads ``hold`` or counts down;
3. the network again on the new registers; the actuators' messages are written out.

That is the work a processor does one layer at a time, so its cost grows with the layers,
where the FPGA decides all of them on one edge. The API of a generated stack ``p``::

    typedef struct { ... } p_regs;            /* every register of the stack */
    void p_reset(p_regs *r);                  /* all registers 0, as Machine.reset() */
    void p_step(p_regs *r, const p_data *sensors, p_data *act_data, uint8_t *act_valid);

``sensors`` holds one value per sensor in the stack's declared order, ``act_data`` and
``act_valid`` one entry per actuator, likewise. ``p_data`` is the narrowest unsigned type
that holds every message (``uint8_t`` for the paper's stacks).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from subsume.layer import TableLayer
from subsume.stack import Stack

__all__ = ["CSources", "c_name", "c_sources"]

_C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if inline int long "
    "register restrict return short signed sizeof static struct switch typedef union unsigned void volatile while "
    "main".split()
)


@dataclass(frozen=True)
class CSources:
    """The generated files of one stack: ``header`` is ``<prefix>.h``, ``source`` is ``<prefix>.c``."""

    prefix: str
    header: str
    source: str
    sensors: tuple[str, ...]
    actuators: tuple[str, ...]
    data_bits: int  # the width of ``<prefix>_data``

    @property
    def files(self) -> dict[str, str]:
        return {f"{self.prefix}.h": self.header, f"{self.prefix}.c": self.source}


def c_name(name: str) -> str:
    """A C identifier for a stack name: other characters become ``_``, never a keyword."""
    ident = re.sub(r"[^A-Za-z0-9_]", "_", name) or "stack"
    if ident[0].isdigit() or ident in _C_KEYWORDS:
        ident = "s_" + ident
    return ident


def _uint(bits: int) -> tuple[str, int]:
    for width in (8, 16, 32, 64):
        if bits <= width:
            return f"uint{width}_t", width
    raise ValueError(f"a {bits}-bit word does not fit a C integer type")


def _rom_read(width: int) -> str:
    return {8: "SUBSUME_RD8", 16: "SUBSUME_RD16", 32: "SUBSUME_RD32", 64: "SUBSUME_RD64"}[width]


_PORTABILITY = """\
#if defined(__AVR__)
#include <avr/pgmspace.h>
#include <string.h>
#define SUBSUME_ROM PROGMEM
#define SUBSUME_RD8(a) pgm_read_byte(&(a))
#define SUBSUME_RD16(a) pgm_read_word(&(a))
#define SUBSUME_RD32(a) pgm_read_dword(&(a))
static inline uint64_t subsume_rd64(const uint64_t *p) { uint64_t v; memcpy_P(&v, p, sizeof v); return v; }
#define SUBSUME_RD64(a) subsume_rd64(&(a))
#else
#define SUBSUME_ROM
#define SUBSUME_RD8(a) (a)
#define SUBSUME_RD16(a) (a)
#define SUBSUME_RD32(a) (a)
#define SUBSUME_RD64(a) (a)
#endif
"""


def _table(prefix: str, index: int, layer: TableLayer) -> str:
    ctype, _ = _uint(layer.word_bits)
    per_line = 12
    words = [f"{int(w):#x}u" for w in layer.words]
    lines = [", ".join(words[i : i + per_line]) for i in range(0, len(words), per_line)]
    body = ",\n    ".join(lines)
    return (
        f"/* layer {layer.name}: {layer.n_states} states, {layer.n_input_bits} input bits, "
        f"{layer.n_words} words of {layer.word_bits} bits */\n"
        f"static const {ctype} {prefix}_rom{index}[{layer.n_words}] SUBSUME_ROM = {{\n    {body}\n}};\n"
    )


class _Writer:
    """The C expressions for every part's message, as the network is written out."""

    def __init__(self, stack: Stack, prefix: str):
        self.stack, self.prefix = stack, prefix
        self.layer_index = {n: i for i, n in enumerate(stack.layers)}
        self.sensor_index = {n: i for i, n in enumerate(stack.sensors)}

    def message(self, part: str) -> tuple[str, str]:
        """(data, valid) C expressions of ``part``'s output message."""
        if part in self.sensor_index:
            return f"sensors[{self.sensor_index[part]}]", "1"
        if part in self.layer_index:
            i = self.layer_index[part]
            return f"r->data[{i}]", f"r->valid[{i}]"
        return f"d_{part}", f"v_{part}"

    def network(self, tag: str) -> list[str]:
        """Statements evaluating every S/I node, feeders first (``tag`` names the pass in a comment)."""
        out = [f"    /* the S/I network, {tag} */"]
        node_index = {n: i for i, n in enumerate(self.stack.nodes)}
        for n in self.stack.node_order():
            node = self.stack.nodes[n]
            in_d, in_v = self.message(self.stack.driver(n, "in"))
            by_d, by_v = self.message(self.stack.driver(n, "by"))
            cnt = f"r->count[{node_index[n]}]"
            if node.kind == "suppress":
                out.append(f"    if ({by_v}) {{ d_{n} = {by_d}; v_{n} = 1; }}")
                out.append(f"    else if ({cnt}) {{ d_{n} = 0; v_{n} = 0; }}")
                out.append(f"    else {{ d_{n} = {in_d}; v_{n} = {in_v}; }}")
            else:
                out.append(f"    if ({by_v} || {cnt}) {{ d_{n} = 0; v_{n} = 0; }}")
                out.append(f"    else {{ d_{n} = {in_d}; v_{n} = {in_v}; }}")
        return out


def c_sources(stack: Stack, prefix: str | None = None) -> CSources:
    """The C99 header and source of ``stack``; see the module docstring."""
    p = c_name(prefix or stack.name)
    widths = [stack.width(s) for s in stack.sensors] + [lay.data_bits for lay in stack.layers.values()] + [1]
    data_type, data_bits = _uint(max(widths))
    n_layers, n_nodes = len(stack.layers), len(stack.nodes)
    max_state = max((lay.n_state_bits for lay in stack.layers.values()), default=1)
    state_type, _ = _uint(max_state)
    max_hold = max((node.hold for node in stack.nodes.values()), default=0)
    count_type, _ = _uint(max(max_hold.bit_length(), 1))
    guard = f"SUBSUME_{p.upper()}_H"
    # C has no zero-length arrays: an empty register file keeps one unused slot
    header = f"""\
/* {p}.h: the stack "{stack.name}" as a sequential program (generated by subsume emit-c; do not edit). */
#ifndef {guard}
#define {guard}
#include <stdint.h>

#define {p.upper()}_N_SENSORS {len(stack.sensors)}
#define {p.upper()}_N_ACTUATORS {len(stack.actuators)}
#define {p.upper()}_N_LAYERS {n_layers}
#define {p.upper()}_N_NODES {n_nodes}

typedef {data_type} {p}_data;

/* every register of the stack: each layer's state and output message, each node's hold counter */
typedef struct {{
    {state_type} state[{max(n_layers, 1)}];
    {p}_data data[{max(n_layers, 1)}];
    uint8_t valid[{max(n_layers, 1)}];
    {count_type} count[{max(n_nodes, 1)}];
}} {p}_regs;

/* sensors: {", ".join(stack.sensors) or "none"} (in this order) */
/* actuators: {", ".join(stack.actuators)} (in this order) */
unsigned {p}_regs_size(void); /* sizeof({p}_regs), for callers that cannot see the struct */
void {p}_reset({p}_regs *r);
void {p}_step({p}_regs *r, const {p}_data *sensors, {p}_data *act_data, uint8_t *act_valid);

#endif
"""
    w = _Writer(stack, p)
    tables = "\n".join(_table(p, i, lay) for i, lay in enumerate(stack.layers.values()))
    body: list[str] = []
    if n_nodes:
        body.append("    " + " ".join(f"{p}_data d_{n}; uint8_t v_{n};" for n in stack.nodes))
        # a node whose message nobody reads is legal (a warning in the stack, not an error)
        body.append("    " + " ".join(f"(void)d_{n}; (void)v_{n};" for n in stack.nodes))
    body += w.network("on the registers as they stand")
    body.append("    /* the clock edge: every address from the pre-edge messages, then every register */")
    for i, (n, lay) in enumerate(stack.layers.items()):
        terms = [f"((uint32_t)r->state[{i}] << {lay.n_input_bits})"]
        shift = lay.n_input_bits
        for port, width in lay.inputs:
            shift -= width
            d, _ = w.message(stack.driver(n, port))
            terms.append(f"((uint32_t)({d} & {(1 << width) - 1}u) << {shift})")
        body.append(f"    const uint32_t a{i} = {' | '.join(terms)};")
    for i, lay in enumerate(stack.layers.values()):
        word_t, width = _uint(lay.word_bits)
        body.append(f"    {word_t} w{i} = {_rom_read(width)}({p}_rom{i}[a{i}]);")
    for n, node in stack.nodes.items():
        _, by_v = w.message(stack.driver(n, "by"))
        k = list(stack.nodes).index(n)
        body.append(f"    r->count[{k}] = {by_v} ? {node.hold}u : (r->count[{k}] ? r->count[{k}] - 1u : 0u);")
    for i, lay in enumerate(stack.layers.values()):
        mask = (1 << lay.data_bits) - 1
        if lay.valid == "stored":
            body.append(f"    r->valid[{i}] = (uint8_t)(w{i} & 1u); w{i} >>= 1;")
            body.append(f"    r->data[{i}] = r->valid[{i}] ? ({p}_data)(w{i} & {mask}u) : 0u;")
        else:
            body.append(f"    r->valid[{i}] = 1; r->data[{i}] = ({p}_data)(w{i} & {mask}u);")
        body.append(f"    r->state[{i}] = ({state_type})(w{i} >> {lay.data_bits});")
    body += w.network("on the new registers")
    for k, a in enumerate(stack.actuators):
        d, v = w.message(stack.driver(a, ""))
        body.append(f"    act_data[{k}] = {d}; act_valid[{k}] = {v};")
    unused = ["    (void)sensors; /* a stack may read no sensor at all */"]
    source = f"""\
/* {p}.c: the stack "{stack.name}" as a sequential program (generated by subsume emit-c; do not edit).
   One {p}_step is one tick of subsume.engine.Machine. */
#include "{p}.h"

{_PORTABILITY}
{tables}
unsigned {p}_regs_size(void) {{ return (unsigned)sizeof({p}_regs); }}

void {p}_reset({p}_regs *r)
{{
    int i;
    for (i = 0; i < {max(n_layers, 1)}; i++) {{ r->state[i] = 0; r->data[i] = 0; r->valid[i] = 0; }}
    for (i = 0; i < {max(n_nodes, 1)}; i++) r->count[i] = 0;
}}

void {p}_step({p}_regs *r, const {p}_data *sensors, {p}_data *act_data, uint8_t *act_valid)
{{
{chr(10).join(unused + body)}
}}
"""
    return CSources(p, header, source, tuple(stack.sensors), tuple(stack.actuators), data_bits)
