"""Hardware for subsume stacks: every layer its own Amaranth module, clocked side by side.

* :mod:`subsume.hdl.components` — a table layer (ROM + registered word), suppressor/inhibitor
  nodes with hold counters;
* :mod:`subsume.hdl.top` — the top of any valid stack (:class:`~subsume.hdl.top.StackTop`) and the
  synthesis harness with registered outputs;
* :mod:`subsume.hdl.motor` — the optional motor driver and its Python model;
* :mod:`subsume.hdl.emit` — Verilog, RTLIL and ROM images; :mod:`subsume.hdl.synth` — YoWASP synthesis
  reports and board bitstreams; :mod:`subsume.hdl.board` — the iCEBreaker design;
* :mod:`subsume.hdl.vectors`, :mod:`subsume.hdl.check`, :mod:`subsume.hdl.cosim`, :mod:`subsume.hdl.closed_loop` —
  verification against :class:`subsume.engine.Machine` (Amaranth simulator, cocotb on
  Icarus, the robot simulator in the loop).

Heavy tools (Yosys, nextpnr, Icarus) are only started by the functions that need them.
"""
