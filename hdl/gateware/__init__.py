"""Amaranth components: table layers, suppress/inhibit nodes, the stack top, the motor
driver and the board design. Each has its Python reference in :mod:`subsume.engine` or
beside it."""
