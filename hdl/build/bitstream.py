"""A board's bitstream: the stack, its sensor pins and the motor driver, through amaranth-boards.

:func:`build_board` points Amaranth's IceStorm flow at the YoWASP executables (see
:func:`yowasp_env`), writes the bitstream and ``board.json`` (the summary) into the work
directory and returns a :class:`BoardBuild`.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from subsume.atomic import atomic_write
from subsume.errors import MissingExtra, UserError
from subsume.hdl.build.emit import top_name
from subsume.hdl.build.synth import DROP_SIM_INIT, tool
from subsume.stack import Stack

__all__ = ["BOARDS", "BOARD_TARGETS", "BoardBuild", "build_board", "yowasp_env"]

BOARDS = ("icebreaker",)
BOARD_TARGETS = {"icebreaker": "ice40-up5k"}  # the device on each board


@dataclass(frozen=True)
class BoardBuild:
    """A built bitstream and what nextpnr said of it (``fmax_mhz`` None: no timing report)."""

    board: str
    target: str
    bitstream: Path
    pins: Mapping[str, Any]
    motor_driver: bool
    fmax_mhz: float | None = None
    utilization: Mapping[str, str] | None = None  # cell kind -> "used/available"; None: no timing report

    def to_dict(self) -> dict[str, Any]:
        """The summary as ``board.json`` holds it."""
        out: dict[str, Any] = {
            "board": self.board,
            "target": self.target,
            "bitstream": str(self.bitstream),
            "pins": dict(self.pins),
            "motor_driver": self.motor_driver,
        }
        if self.fmax_mhz is not None:
            out["fmax_mhz"] = self.fmax_mhz
        if self.utilization is not None:
            out["utilization"] = dict(self.utilization)
        return out


def yowasp_env() -> dict[str, str]:
    """Environment that makes Amaranth's IceStorm/Trellis flows call the YoWASP tools."""
    env = dict(os.environ)
    for name in ("yosys", "nextpnr-ice40", "icepack", "nextpnr-ecp5", "ecppack"):
        try:
            env[name.upper().replace("-", "_")] = tool(name)
        except MissingExtra:
            pass  # the flow names a tool it does not find itself
    return env


def build_board(
    stack: Stack,
    board: str,
    work_dir: str | os.PathLike,
    *,
    motor: bool = True,
    rom: str = "bram",
    decision_hz: float = 10.0,
    target: str | None = None,
) -> BoardBuild:
    """Bitstream for ``board``: the stack, sensor pins, optional motor driver; ``board.json`` beside it.

    ``target`` may name the board's own device (then it is what is built); any other
    device is refused, since a board fixes its device."""
    if board not in BOARDS:
        raise ValueError(f"unknown board {board!r} (known: {', '.join(BOARDS)})")
    if target is not None and target != BOARD_TARGETS[board]:
        raise UserError(
            f"--board {board} carries an {BOARD_TARGETS[board]}: it cannot be built for --target "
            f"{target} (drop --target, or drop --board for a {target} report)"
        )
    from amaranth_boards.icebreaker import ICEBreakerPlatform  # amaranth-boards only for a board build

    from subsume.hdl.gateware.board import BoardTop

    platform = ICEBreakerPlatform()
    design = BoardTop(stack, platform_clk_hz=12e6, motor=motor, rom=rom, decision_hz=decision_hz)
    name = top_name(stack)
    work = Path(work_dir)
    plan = platform.build(design, name=name, do_build=False, script_after_read=DROP_SIM_INIT)
    plan.execute_local(str(work), env=yowasp_env())
    fmax = None
    util = None
    tim = work / f"{name}.tim"
    if tim.exists():
        text = tim.read_text()
        m = re.findall(r"Max frequency for clock\s+'([^']+)':\s+([\d.]+) MHz", text)
        if m:
            fmax = float(m[-1][1])
        found = re.findall(r"^Info:\s+(ICESTORM_LC|ICESTORM_RAM|SB_IO):\s+(\d+)/\s*(\d+)", text, re.M)
        util = {k: f"{u}/{a}" for k, u, a in found}
    built = BoardBuild(
        board=board,
        target=BOARD_TARGETS[board],
        bitstream=work / f"{name}.bin",
        pins=design.pin_map,
        motor_driver=motor,
        fmax_mhz=fmax,
        utilization=util,
    )
    atomic_write(work / "board.json", json.dumps(built.to_dict(), indent=2) + "\n")
    return built
