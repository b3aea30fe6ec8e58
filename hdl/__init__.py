"""Hardware for subsume stacks: every layer its own Amaranth module, clocked side by side.

* :mod:`hdl.components` — a table layer (ROM + registered word), suppressor/inhibitor
  nodes with hold counters;
* :mod:`hdl.top` — the top of any valid stack (:class:`~hdl.top.StackTop`) and the
  synthesis harness with registered outputs;
* :mod:`hdl.motor` — the optional motor driver and its Python model;
* :mod:`hdl.emit` — Verilog, RTLIL and ROM images; :mod:`hdl.synth` — YoWASP synthesis
  reports and board bitstreams; :mod:`hdl.board` — the iCEBreaker design;
* :mod:`hdl.vectors`, :mod:`hdl.check`, :mod:`hdl.cosim`, :mod:`hdl.closed_loop` —
  verification against :class:`subsume.engine.Machine` (Amaranth simulator, cocotb on
  Icarus, the robot simulator in the loop).

Heavy tools (Yosys, nextpnr, Icarus) are only started by the functions that need them.
"""
