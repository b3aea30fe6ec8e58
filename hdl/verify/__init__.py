"""Checks of the hardware against :class:`subsume.engine.Machine`: test vectors, the
Amaranth simulator, cocotb on Icarus, and the robot simulator in the loop."""
