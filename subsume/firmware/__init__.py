"""A stack as a sequential program: portable C99 (:mod:`subsume.firmware.emit`), built and
called on this machine (:mod:`subsume.firmware.native`) or on an ATmega328P under simavr,
cycle for cycle (:mod:`subsume.firmware.avr`). It needs the core only."""

from subsume.firmware.emit import CSources, c_name, c_sources

__all__ = ["CSources", "c_name", "c_sources"]
