"""Names in the emitted Verilog: reserved words of Verilog-2005 and SystemVerilog-2017.

A user may call a sensor ``logic`` or a stack ``const``. Module names are ours to choose,
so a reserved one gets a trailing underscore (:func:`safe_module_name`); port and
instance names keep the user's spelling and appear as escaped identifiers (``\\logic ``),
which is how Yosys writes them and what :func:`verilog_name` gives for a testbench.
"""

from __future__ import annotations

import re

__all__ = ["RESERVED", "SYSTEMVERILOG_2017", "VERILOG_2005", "safe_module_name", "verilog_name"]

# IEEE 1364-2005, Annex B
VERILOG_2005 = frozenset(
    """
always and assign automatic begin buf bufif0 bufif1 case casex casez cell cmos config deassign
default defparam design disable edge else end endcase endconfig endfunction endgenerate endmodule
endprimitive endspecify endtable endtask event for force forever fork function generate genvar
highz0 highz1 if ifnone incdir include initial inout input instance integer join large liblist
library localparam macromodule medium module nand negedge nmos nor noshowcancelled not notif0
notif1 or output parameter pmos posedge primitive pull0 pull1 pulldown pullup pulsestyle_ondetect
pulsestyle_onevent rcmos real realtime reg release repeat rnmos rpmos rtran rtranif0 rtranif1
scalared showcancelled signed small specify specparam strong0 strong1 supply0 supply1 table task
time tran tranif0 tranif1 tri tri0 tri1 triand trior trireg unsigned use uwire vectored wait wand
weak0 weak1 while wire wor xnor xor
""".split()
)

# IEEE 1800-2017, Annex B: the words SystemVerilog adds
SYSTEMVERILOG_2017 = frozenset(
    """
accept_on alias always_comb always_ff always_latch assert assume before bind bins binsof bit break
byte chandle checker class clocking const constraint context continue cover covergroup coverpoint
cross dist do endchecker endclass endclocking endgroup endinterface endpackage endprogram
endproperty endsequence enum eventually expect export extends extern final first_match foreach
forkjoin global iff ignore_bins illegal_bins implements implies import inside int interconnect
interface intersect join_any join_none let local logic longint matches modport nettype new nexttime
null package packed priority program property protected pure rand randc randcase randsequence ref
reject_on restrict return s_always s_eventually s_nexttime s_until s_until_with sequence shortint
shortreal soft solve static string strong struct super sync_accept_on sync_reject_on tagged this
throughout timeprecision timeunit type typedef union unique unique0 until until_with untyped var
virtual void wait_order weak wildcard with within
""".split()
)

RESERVED = VERILOG_2005 | SYSTEMVERILOG_2017

_SIMPLE = re.compile(r"[A-Za-z_][A-Za-z0-9_$]*\Z")


def safe_module_name(name: str) -> str:
    """A plain Verilog identifier for a module we name ("paper-avoider" -> "paper_avoider",
    "const" -> "const_")."""
    out = re.sub(r"\W", "_", name)
    if not out or out[0].isdigit():
        out = "m_" + out
    return out + "_" if out in RESERVED else out


def verilog_name(name: str) -> str:
    """``name`` as an identifier in Verilog source: escaped (``\\name `` with its closing
    space) when it is a reserved word or not a simple identifier."""
    if _SIMPLE.match(name) and name not in RESERVED:
        return name
    return "\\" + name + " "
