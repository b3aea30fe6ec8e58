"""One set of validation helpers for every file format (stacks, layers, worlds, robots, configs).

Each helper appends a :class:`~subsume.yamlio.SpecError` with the file position of the
offending key or value to ``errors`` and returns a usable default, so a parser reports
every problem of a file in one pass. The limits here are the ones the JSON Schema
(:mod:`subsume.schema`) publishes, so the two cannot drift apart.

Plain data (dicts and lists built in Python) goes through the same parsers: :func:`as_spec`
wraps it in position-less containers, so errors name the file (if any) without a line.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from typing import Any

from subsume.yamlio import SpecError, Where, YList, YMap

__all__ = [
    "IDENT",
    "MAX_ADDRESS_BITS",
    "MAX_HOLD",
    "MAX_STATES",
    "MAX_WORD_BITS",
    "WIDTH_MAX",
    "WIDTH_MIN",
    "WIRE_RE",
    "as_spec",
    "check_keys",
    "finite",
    "is_name",
    "name_problem",
    "number",
    "numbers",
    "real",
]

# names are ASCII identifiers everywhere (parts, ports, fields), so a name accepted in a
# layer is accepted in a wire, and every name maps to an HDL identifier
IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
IDENT_RE = re.compile(rf"^{IDENT}$")
WIRE_RE = re.compile(rf"^\s*({IDENT}(?:\.{IDENT})?)\s*->\s*({IDENT}(?:\.{IDENT})?)\s*$")
WIDTH_MIN, WIDTH_MAX = 1, 16  # bits of a port or an output field
MAX_STATES = 4096  # states of one layer
MAX_HOLD = 65535  # ticks of a suppressor/inhibitor hold
MAX_ADDRESS_BITS = 20  # state bits + input bits: at most 1 Mi words per layer table
MAX_WORD_BITS = 63  # next state + outputs (+ valid): one signed 64-bit integer a word


def is_name(value: Any) -> bool:
    """True for a string that is an ASCII identifier."""
    return isinstance(value, str) and IDENT_RE.match(value) is not None


def name_problem(value: Any, what: str = "name") -> str | None:
    """What is wrong with a stack's or a world's name, or None.

    Such a name is shown in reports and becomes part of file names (``<name>-plan.png``), so
    it is a name, not a path: no ``/`` or ``\\``, no ``..``, no NUL or other control
    character, no leading ``-`` (an option to a later command) or ``.`` (a hidden file).
    """
    if not isinstance(value, str) or not value.strip():
        return f"the {what} must be a non-empty string"
    if len(value) > 200:
        return f"the {what} is longer than 200 characters"
    if any(c in value for c in "/\\") or ".." in value:
        return f"the {what} {value!r} looks like a path: no '/', '\\' or '..'"
    if any(ord(c) < 32 or ord(c) == 127 for c in value):
        return f"the {what} {value!r} holds a control character"
    if value[0] in "-.":
        return f"the {what} {value!r} may not start with '{value[0]}'"
    return None


def check_keys(doc: YMap, allowed: Iterable[str], errors: list[SpecError], what: str = "") -> None:
    """One error per key of ``doc`` not in ``allowed``, at the key's position."""
    allowed = set(allowed)
    for k in doc:
        if k not in allowed:
            errors.append(
                doc.key_at(k).error(
                    f"unknown key{(' in ' + what) if what else ''} (expected one of {', '.join(sorted(allowed))})",
                    str(k),
                )
            )


def finite(value: Any) -> float | None:
    """``value`` as a float if it is a finite real number (not a bool), else None."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        x = float(value)
    except OverflowError:  # a 400-digit integer
        return None
    return x if math.isfinite(x) else None


def real(value: Any) -> float | None:
    """``value`` as a float if it is a real number (not a bool), NaN and infinities included."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        return float(value)
    except OverflowError:
        return None


def numbers(value: Any, n: int | None = None, *, finite_only: bool = True) -> list[float] | None:
    """A list of ``n`` (any number if None) numbers, else None.

    With ``finite_only=False`` NaN and infinities pass, for a caller that names them itself.
    """
    if not isinstance(value, (list, tuple)) or (n is not None and len(value) != n):
        return None
    out = [(finite if finite_only else real)(x) for x in value]
    return None if any(x is None for x in out) else out  # type: ignore[return-value]  # no None left here


def _range_text(integer: bool, lo: float | None, hi: float | None, lo_open: bool) -> str:
    kind = "an integer" if integer else "a number"
    if lo is not None and hi is not None:
        return f"{kind} from {lo:g} to {hi:g}" + (" (above the lower end)" if lo_open else "")
    if lo is not None:
        return f"{kind} {'>' if lo_open else '>='} {lo:g}"
    if hi is not None:
        return f"{kind} <= {hi:g}"
    return f"a finite {kind[2:] if integer else 'number'}" if not integer else kind


def number(
    doc: YMap,
    key: str,
    errors: list[SpecError],
    default: Any,
    *,
    integer: bool = False,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    allow_none: bool = False,
) -> Any:
    """``doc[key]`` checked as a finite number (an int if ``integer``) within [lo, hi].

    ``lo_open`` excludes ``lo`` itself (a positive length: ``lo=0, lo_open=True``).
    Missing key: ``default``. A bad value: an error at its position, and ``default``.
    """
    if key not in doc:
        return default
    v = doc[key]
    if v is None and allow_none:
        return None
    x = finite(v)
    ok = x is not None and (not integer or isinstance(v, int))
    if x is not None and ok and lo is not None and (x < lo or (lo_open and x == lo)):
        ok = False
    if x is not None and ok and hi is not None and x > hi:
        ok = False
    if not ok:
        errors.append(doc.at(key).error(f"{key} must be {_range_text(integer, lo, hi, lo_open)}", key))
        return default
    return int(v) if integer else x


def as_spec(data: Any, file: str | None = None) -> Any:
    """Plain data as the position-keeping containers the parsers read (YMap/YList keep theirs)."""
    if isinstance(data, (YMap, YList)):
        return data
    where = Where(file, None, None)
    if isinstance(data, dict):
        out = YMap({k: as_spec(v, file) for k, v in data.items()})
        out.where, out.key_where, out.value_where = where, {}, {}
        return out
    if isinstance(data, (list, tuple)):
        seq = YList(as_spec(v, file) for v in data)
        seq.where, seq.item_where = where, []
        return seq
    return data
