"""The generated C built with this machine's C compiler and stepped through ctypes.

:class:`NativeStack` has the shape of :class:`subsume.engine.Machine` (``reset``,
``step(sensors) -> {actuator: Message}``), so the C and the reference can be driven by the
same sensor stream and compared tick for tick.
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from subsume.engine import Message
from subsume.errors import UserError
from subsume.firmware.emit import CSources, c_sources
from subsume.stack import Stack

__all__ = ["CFLAGS", "NativeStack", "build_native", "find_cc"]

# what the generated code must pass: strict C99, every warning an error
CFLAGS = ("-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2")


def find_cc() -> str:
    """The system C compiler (``$CC``, else cc, gcc or clang)."""
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and (path := shutil.which(name)):
            return path
    raise UserError("no C compiler found (set CC, or install gcc)")


def build_native(src: CSources, work: Path) -> Path:
    """Write ``src`` into ``work`` and build it as a shared library; returns its path."""
    work.mkdir(parents=True, exist_ok=True)
    for name, text in src.files.items():
        (work / name).write_text(text)
    lib = work / f"lib{src.prefix}.so"
    cmd = [find_cc(), *CFLAGS, "-shared", "-fPIC", "-o", str(lib), str(work / f"{src.prefix}.c")]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"the generated C did not compile:\n{r.stderr}")
    return lib


def _ctype(bits: int) -> Any:  # a ctypes integer type (their base class is private)
    return {8: ctypes.c_uint8, 16: ctypes.c_uint16, 32: ctypes.c_uint32, 64: ctypes.c_uint64}[bits]


class NativeStack:
    """``stack`` compiled to C and loaded: step it like a :class:`~subsume.engine.Machine`."""

    def __init__(self, stack: Stack, work: Path):
        self.stack = stack
        self.src = c_sources(stack)
        self._lib = ctypes.CDLL(str(build_native(self.src, work)))
        data = _ctype(self.src.data_bits)
        size = getattr(self._lib, f"{self.src.prefix}_regs_size")
        size.restype = ctypes.c_uint
        self._regs = ctypes.create_string_buffer(size())
        self._sensors = (data * max(len(stack.sensors), 1))()
        self._act_data = (data * len(stack.actuators))()
        self._act_valid = (ctypes.c_uint8 * len(stack.actuators))()
        self._step = getattr(self._lib, f"{self.src.prefix}_step")
        self._reset = getattr(self._lib, f"{self.src.prefix}_reset")
        self._step.restype = self._reset.restype = None
        self.reset()

    def reset(self) -> None:
        self._reset(self._regs)

    def step(self, sensors: Mapping[str, int]) -> dict[str, Message]:
        for i, name in enumerate(self.src.sensors):
            self._sensors[i] = int(sensors[name])
        self._step(self._regs, self._sensors, self._act_data, self._act_valid)
        return {a: Message(int(self._act_data[k]), bool(self._act_valid[k])) for k, a in enumerate(self.src.actuators)}
