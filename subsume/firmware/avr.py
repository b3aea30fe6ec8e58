"""The generated C on an ATmega328P at 16 MHz (the Arduino Uno), cycle for cycle in simavr.

:func:`run_avr` builds the stack's C with avr-gcc into a firmware that steps it over a
sensor stream kept in flash, timing every ``<p>_step`` call with Timer1 at the CPU clock
(prescaler 1, so one count is one cycle; the cost of reading the timer is measured on the
chip and taken off). It prints each tick's cycles and actuator messages on the UART, which
simavr shows on its standard output; the report holds the cycle counts, the memory the
firmware takes, and whether every actuator message equalled :class:`subsume.engine.Machine`'s.
Debian's ``gcc-avr``, ``avr-libc`` and ``simavr`` packages provide the tools.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from subsume.engine import Machine
from subsume.errors import UserError
from subsume.firmware.emit import CSources, c_sources
from subsume.stack import Stack

__all__ = ["AVR_CFLAGS", "AvrReport", "MCU", "CLOCK_HZ", "run_avr"]

MCU, CLOCK_HZ = "atmega328p", 16_000_000
AVR_CFLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", f"-mmcu={MCU}", f"-DF_CPU={CLOCK_HZ}UL")
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


@dataclass(frozen=True)
class AvrReport:
    """What one run of a stack's firmware on the simulated ATmega328P showed."""

    stack: str
    layers: int
    ticks: int
    cycles: tuple[int, ...]  # each tick's step, in CPU cycles
    flash_bytes: int  # .text + .data
    ram_bytes: int  # .data + .bss
    matches_model: bool  # every tick's actuator messages equal Machine's

    @property
    def mean_cycles(self) -> float:
        return float(np.mean(self.cycles))

    @property
    def worst_cycles(self) -> int:
        return max(self.cycles)

    @property
    def mean_ns(self) -> float:
        return self.mean_cycles * 1e9 / CLOCK_HZ

    @property
    def worst_ns(self) -> float:
        return self.worst_cycles * 1e9 / CLOCK_HZ


def _tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        raise UserError(f"{name} not found: install Debian's gcc-avr, avr-libc and simavr packages")
    return path


def _harness(src: CSources, stream: list[list[int]]) -> str:
    n_sens = max(len(src.sensors), 1)
    flat = [v for row in stream for v in (row or [0])]
    values = ", ".join(f"{v}u" for v in flat)
    p = src.prefix
    return f"""\
#include <avr/io.h>
#include <avr/interrupt.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>
#include <stdint.h>
#include "{p}.h"

#define TICKS {len(stream)}
static const {p}_data stream[TICKS * {n_sens}] PROGMEM = {{ {values} }};

static void put(char c) {{ while (!(UCSR0A & (1 << UDRE0))) {{}} UDR0 = c; }}
static void put_u(uint32_t v) {{
    char t[10]; int i = 0;
    do {{ t[i++] = (char)('0' + v % 10u); v /= 10u; }} while (v);
    while (i) put(t[--i]);
}}

int main(void)
{{
    static {p}_regs regs;
    {p}_data sensors[{n_sens}], act_data[{p.upper()}_N_ACTUATORS];
    uint8_t act_valid[{p.upper()}_N_ACTUATORS];
    uint16_t t0, t1, overhead;
    int t, k;
    UCSR0B = (1 << TXEN0);
    TCCR1A = 0; TCCR1B = (1 << CS10);      /* Timer1 counts CPU cycles */
    t0 = TCNT1; t1 = TCNT1; overhead = (uint16_t)(t1 - t0);
    {p}_reset(&regs);
    for (t = 0; t < TICKS; t++) {{
        for (k = 0; k < {n_sens}; k++) sensors[k] = ({p}_data)pgm_read_byte(&stream[t * {n_sens} + k]);
        TCNT1 = 0; TIFR1 = (1 << TOV1);     /* from 0, an overflow means >= 65536 cycles */
        t0 = TCNT1;
        {p}_step(&regs, sensors, act_data, act_valid);
        t1 = TCNT1;
        put('T'); put(' ');
        put_u((TIFR1 & (1 << TOV1)) ? 0xFFFFFFFFu : (uint32_t)(uint16_t)(t1 - t0 - overhead));
        for (k = 0; k < {p.upper()}_N_ACTUATORS; k++) {{ put(' '); put_u(act_data[k]); put(' '); put_u(act_valid[k]); }}
        put('\\n');
    }}
    put('E'); put('\\n');
    cli(); sleep_enable(); sleep_cpu();   /* simavr ends the run here */
    return 0;
}}
"""


def run_avr(stack: Stack, work: Path, ticks: int = 200, seed: int = 0, reference: Stack | None = None) -> AvrReport:
    """Build ``stack``'s firmware, run ``ticks`` random sensor ticks in simavr; see the module docstring.

    The actuator messages are compared with ``Machine(reference)`` (default: ``stack`` itself).
    """
    if any(w > 8 for w in stack.sensors.values()):
        raise UserError("the AVR harness streams sensor values of up to 8 bits")
    gcc, size, sim = _tool("avr-gcc"), _tool("avr-size"), _tool("simavr")
    src = c_sources(stack)
    rng = np.random.default_rng(seed)
    stream = [[int(rng.integers(0, 1 << w)) for w in stack.sensors.values()] for _ in range(ticks)]
    work.mkdir(parents=True, exist_ok=True)
    for name, text in src.files.items():
        (work / name).write_text(text)
    (work / "main.c").write_text(_harness(src, stream))
    elf = work / "firmware.elf"
    cmd = [gcc, *AVR_CFLAGS, "-o", str(elf), str(work / "main.c"), str(work / f"{src.prefix}.c")]
    built = subprocess.run(cmd, capture_output=True, text=True)
    if built.returncode != 0:
        raise RuntimeError(f"avr-gcc failed:\n{built.stderr}")
    sizes = subprocess.run([size, "-A", str(elf)], capture_output=True, text=True, check=True).stdout
    sec = {m.group(1): int(m.group(2)) for m in re.finditer(r"^\.(\w+)\s+(\d+)", sizes, re.M)}
    ran = subprocess.run([sim, "-m", MCU, "-f", str(CLOCK_HZ), str(elf)], capture_output=True, text=True, timeout=600)
    # simavr shows the UART's lines (each ended by ".") on its standard error
    lines = [_ANSI.sub("", line).strip().rstrip(".") for line in (ran.stdout + ran.stderr).splitlines()]
    rows = [line.split()[1:] for line in lines if line.startswith("T ")]
    if len(rows) != ticks or "E" not in lines:
        raise RuntimeError(f"simavr showed {len(rows)} of {ticks} ticks:\n{ran.stderr[-2000:]}")
    cycles = tuple(int(r[0]) for r in rows)
    if max(cycles) >= 0xFFFF:
        raise RuntimeError("a step took more than 65535 cycles (Timer1 overflowed)")
    model = Machine(stack if reference is None else reference)
    matches = True
    for row, values in zip(rows, stream):
        out = model.step(dict(zip(stack.sensors, values)))
        got = [int(v) for v in row[1:]]
        want = [x for a in stack.actuators for x in (out[a].data, int(out[a].valid))]
        matches &= got == want
    return AvrReport(
        stack=stack.name,
        layers=len(stack.layers),
        ticks=ticks,
        cycles=cycles,
        flash_bytes=sec.get("text", 0) + sec.get("data", 0),
        ram_bytes=sec.get("data", 0) + sec.get("bss", 0),
        matches_model=matches,
    )
