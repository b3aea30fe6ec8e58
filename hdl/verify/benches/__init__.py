"""cocotb test modules, run on Icarus through :mod:`subsume.hdl.cosim` (cocotb's runner).

Each bench reads its inputs from files named in environment variables, so it needs no
knowledge of how pytest or the CLI built the design.
"""
