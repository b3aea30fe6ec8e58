"""subsume: Brooks-style subsumption stacks of table-driven state machines.

The core: declare a stack in YAML (:func:`load_stack`) or build it from plain data
(:func:`build_stack`), step it for one robot (:class:`Machine`, the reference semantics)
or for a batch (:class:`BatchMachine`). The simulator (:mod:`subsume.sim`), pictures
(:mod:`subsume.viz`), the GA (:mod:`subsume.genetics`) and the hardware
(:mod:`subsume.hdl`) build on it.
"""

from subsume.engine import BatchMachine, BatchMessages, Machine, Message, Registers
from subsume.errors import MissingExtra, UserError
from subsume.layer import MOTOR_FIELDS, Field, TableLayer
from subsume.layer_spec import build_layer, load_layer, parse_layer
from subsume.stack import Node, Stack, Wire
from subsume.stack_spec import build_stack, dump_stack, load_stack, loads_stack, parse_stack, write_stack
from subsume.yamlio import SpecError, SpecErrors

__all__ = [
    "BatchMachine",
    "BatchMessages",
    "Field",
    "MOTOR_FIELDS",
    "Machine",
    "Message",
    "MissingExtra",
    "Node",
    "Registers",
    "SpecError",
    "SpecErrors",
    "Stack",
    "TableLayer",
    "UserError",
    "Wire",
    "build_layer",
    "build_stack",
    "dump_stack",
    "load_layer",
    "load_stack",
    "loads_stack",
    "parse_layer",
    "parse_stack",
    "write_stack",
]


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("subsume-afsm")
    except PackageNotFoundError:  # a plain checkout on sys.path, never installed
        return "0+unknown"


__version__ = _version()
