"""Layer files: a layer document (YAML or plain data) checked and turned into a :class:`TableLayer`.

Rows are given per state and input pattern (``"01"``, ``"-1"``, ``any``); every problem
in a file is collected and raised together as :class:`~subsume.yamlio.SpecErrors` with
its file position.
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from subsume.layer import MOTOR_FIELDS, VALID_MODES, Field, TableLayer, bit_string, state_bits
from subsume.spec import MAX_ADDRESS_BITS, MAX_STATES, MAX_WORD_BITS, WIDTH_MAX, WIDTH_MIN, as_spec, check_keys, is_name
from subsume.yamlio import SpecError, SpecErrors, Where, YList, YMap, load_file

__all__ = ["LAYER_KEYS", "build_layer", "load_layer", "parse_fields", "parse_layer", "parse_ports"]

LAYER_KEYS = {"layer", "states", "inputs", "outputs", "valid", "notes", "table"}
ENTRY_RESERVED = {"next", "valid"}


def parse_fields(spec: Any, where: Where, errors: list[SpecError]) -> tuple[Field, ...]:
    """``motor`` (the paper's dir+mag) or a mapping of field name to width or {width, values}."""
    if spec is None or spec == "motor":
        return MOTOR_FIELDS
    if not isinstance(spec, YMap) or not spec:
        errors.append(where.error("outputs must be 'motor' or a mapping of field name to width", "outputs"))
        return MOTOR_FIELDS
    fields = []
    for name, value in spec.items():
        at = spec.at(name)
        if name in ENTRY_RESERVED:
            errors.append(spec.key_at(name).error("field name is reserved", str(name)))
            continue
        values: tuple = ()
        if isinstance(value, YMap):
            unknown = set(value) - {"width", "values"}
            for k in unknown:
                errors.append(value.key_at(k).error("unknown key (expected width, values)", str(k)))
            width = value.get("width")
            vals = value.get("values") or {}
            if not isinstance(vals, dict) or not all(isinstance(v, int) for v in vals.values()):
                errors.append(value.at("values").error("values must map names to integers", "values"))
                vals = {}
            values = tuple((str(k), int(v)) for k, v in vals.items())
        else:
            width = value
        if isinstance(width, bool) or not isinstance(width, int) or not WIDTH_MIN <= width <= WIDTH_MAX:
            errors.append(at.error(f"field width must be an integer from {WIDTH_MIN} to {WIDTH_MAX}", str(name)))
            continue
        fields.append(Field(str(name), width, values))
    return tuple(fields) or MOTOR_FIELDS


def parse_ports(spec: Any, where: Where, errors: list[SpecError], what: str) -> tuple[tuple[str, int], ...]:
    """A list of names (1 bit each) or of ``{name: width}``, or a mapping name -> width."""
    ports: list[tuple[str, int]] = []
    items: list[tuple[Any, Any, Where]] = []
    if isinstance(spec, YList):
        for i, item in enumerate(spec):
            if isinstance(item, YMap) and len(item) == 1:
                ((k, v),) = item.items()
                items.append((k, v, spec.at(i)))
            else:
                items.append((item, 1, spec.at(i)))
    elif isinstance(spec, YMap):
        items = [(k, v, spec.at(k)) for k, v in spec.items()]
    elif spec is None:
        items = []
    else:
        errors.append(where.error(f"{what} must be a list of names or a mapping of name to width", what))
        return ()
    seen = set()
    for name, width, at in items:
        if not is_name(name):
            errors.append(at.error(f"{what} name must be an identifier (ASCII letters, digits, _), got {name!r}", what))
            continue
        if isinstance(width, bool) or not isinstance(width, int) or not WIDTH_MIN <= width <= WIDTH_MAX:
            errors.append(at.error(f"width must be an integer from {WIDTH_MIN} to {WIDTH_MAX}", name))
            continue
        if name in seen:
            errors.append(at.error(f"{what} declared twice", name))
            continue
        seen.add(name)
        ports.append((name, width))
    return tuple(ports)


def parse_layer(doc: Any, file: str | None = None, name: str | None = None) -> TableLayer:
    """Build a TableLayer from a parsed layer document; collects every problem before raising."""
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise top.error("a layer file must be a mapping with keys: " + ", ".join(sorted(LAYER_KEYS)))
    errors: list[SpecError] = []
    check_keys(doc, LAYER_KEYS, errors)
    lname = doc.get("layer", name or (Path(file).stem if file else "layer"))
    if not is_name(lname):
        errors.append(doc.at("layer").error("layer name must be an identifier (ASCII letters, digits, _)", "layer"))
        lname = "layer"
    n_states = doc.get("states")
    if isinstance(n_states, bool) or not isinstance(n_states, int) or not 1 <= n_states <= MAX_STATES:
        raise SpecErrors(
            errors + [doc.at("states").error(f"states must be an integer from 1 to {MAX_STATES}", "states")]
        )
    inputs = parse_ports(doc.get("inputs"), doc.at("inputs"), errors, "inputs")
    fields = parse_fields(doc.get("outputs"), doc.at("outputs"), errors)
    valid = doc.get("valid", "always")
    if valid not in VALID_MODES:
        errors.append(doc.at("valid").error(f"valid must be one of {', '.join(VALID_MODES)}", "valid"))
        valid = "always"
    notes = doc.get("notes", "") or ""
    # the size is checked before a table of 2^address_bits words is allocated
    address_bits = state_bits(n_states) + sum(w for _, w in inputs)
    if address_bits > MAX_ADDRESS_BITS:
        errors.append(
            doc.where.error(
                f"{address_bits} address bits (states and inputs) is more memory than a layer "
                f"may have (at most {MAX_ADDRESS_BITS})"
            )
        )
        raise SpecErrors(errors)
    layer = TableLayer(lname, n_states, inputs, fields, valid, notes=str(notes), source=file)
    if layer.word_bits > MAX_WORD_BITS:
        where = doc.at("outputs") if "outputs" in doc else doc.where
        raise SpecErrors(
            [
                where.error(
                    f"a word of {layer.word_bits} bits (state {layer.n_state_bits} + outputs {layer.out_bits}) "
                    f"is wider than a layer's word may be (at most {MAX_WORD_BITS})",
                    "outputs",
                )
            ]
        )
    table = doc.get("table")
    if table is None:
        errors.append(doc.where.error("missing table", "table"))
    elif not isinstance(table, YMap):
        errors.append(doc.at("table").error("table must map each state number to its rows", "table"))
    else:
        layer = replace(layer, words=_fill_table(layer, table, errors))
    if errors:
        raise SpecErrors(errors)
    return layer


def _fill_table(layer: TableLayer, table: YMap, errors: list[SpecError]) -> np.ndarray:
    ni = layer.n_input_bits
    words = np.zeros(layer.n_words, dtype=np.int64)
    for state_key, rows in table.items():
        kw = table.key_at(state_key)
        if isinstance(state_key, bool) or not isinstance(state_key, int):
            errors.append(kw.error("state keys must be integers", str(state_key)))
            continue
        if not 0 <= state_key < layer.n_states:
            errors.append(
                kw.error(
                    f"state {state_key} is outside 0..{layer.n_states - 1}: the table does not "
                    f"match the declared {layer.n_states} states",
                    str(state_key),
                )
            )
            continue
        if not isinstance(rows, YMap):
            errors.append(
                table.at(state_key).error("a state's rows must map input patterns to entries", str(state_key))
            )
            continue
        assigned: dict[int, tuple[int, Where]] = {}
        for pattern, entry in rows.items():
            pw = rows.key_at(pattern)
            matches = _pattern_inputs(pattern, ni, pw, errors)
            if matches is None:
                continue
            word = _parse_entry(layer, entry, rows.at(pattern), errors)
            if word is None:
                continue
            for i in matches:
                if i in assigned and assigned[i][0] != word:
                    other = assigned[i][1].line
                    errors.append(
                        pw.error(
                            f"conflicts with the entry at line {other} for inputs {bit_string(i, ni, '')}", str(pattern)
                        )
                    )
                    break
                assigned[i] = (word, pw)
        missing = [i for i in range(1 << ni) if i not in assigned]
        if missing and not any(e.line == kw.line for e in errors):
            shown = ", ".join(bit_string(i, ni, "") for i in missing[:4]) + (" ..." if len(missing) > 4 else "")
            errors.append(kw.error(f"no entry for inputs {shown} (add them or an 'any' row)", str(state_key)))
        for i, (word, _) in assigned.items():
            words[layer.address(state_key, i)] = word
    listed = {k for k in table if isinstance(k, int) and not isinstance(k, bool)}
    absent = [s for s in range(layer.n_states) if s not in listed]
    if absent:
        errors.append(
            table.where.error(
                f"the table has no rows for state(s) {', '.join(map(str, absent[:8]))}: it does not match the "
                f"declared {layer.n_states} states",
                "table",
            )
        )
    return words


def _pattern_inputs(pattern: Any, ni: int, where: Where, errors: list[SpecError]) -> list[int] | None:
    if pattern == "any":
        return list(range(1 << ni))
    if not isinstance(pattern, str):
        errors.append(
            where.error(
                f"input pattern must be a quoted bit string of {ni} characters "
                f"(0, 1, or - for either) or 'any'; YAML read {pattern!r}",
                str(pattern),
            )
        )
        return None
    p = pattern.replace(" ", "")
    if len(p) != ni or any(c not in "01-x" for c in p):
        errors.append(
            where.error(
                f"input pattern must have {ni} characters of 0, 1 or - (got {pattern!r}); "
                f"the table does not match the declared inputs",
                pattern,
            )
        )
        return None
    out = []
    for i in range(1 << ni):
        bits = format(i, f"0{ni}b") if ni else ""
        if all(c in "-x" or c == b for c, b in zip(p, bits)):
            out.append(i)
    return out


def _parse_entry(layer: TableLayer, entry: Any, where: Where, errors: list[SpecError]) -> int | None:
    if not isinstance(entry, YMap):
        errors.append(where.error("an entry must be a mapping like {next: 0, dir: forward, mag: 15}"))
        return None
    names = {f.name for f in layer.fields}
    ok = True
    for key in entry:
        if key not in names | {"next"} | ({"valid"} if layer.valid == "stored" else set()):
            errors.append(
                entry.key_at(key).error(
                    f"unknown key (expected next, {', '.join(sorted(names))}"
                    + (", valid" if layer.valid == "stored" else "")
                    + ")",
                    str(key),
                )
            )
            ok = False
    nxt = entry.get("next")
    if isinstance(nxt, bool) or not isinstance(nxt, int):
        errors.append(entry.at("next").error("next must be a state number", "next"))
        return None
    if not 0 <= nxt < layer.n_states:
        errors.append(entry.at("next").error(f"next state {nxt} is outside 0..{layer.n_states - 1}", "next"))
        return None
    values = {}
    for f in layer.fields:
        if f.name not in entry:
            errors.append(entry.where.error(f"missing field {f.name!r}", f.name))
            ok = False
            continue
        try:
            values[f.name] = f.encode(entry[f.name])
        except ValueError as exc:
            errors.append(entry.at(f.name).error(str(exc), f.name))
            ok = False
    valid = entry.get("valid", True)
    if not isinstance(valid, bool):
        errors.append(entry.at("valid").error("valid must be true or false", "valid"))
        ok = False
    return layer.make_word(nxt, values, bool(valid)) if ok else None


def build_layer(data: Any, file: str | None = None, name: str | None = None) -> TableLayer:
    """A TableLayer from plain data shaped like a layer file (dicts, lists, numbers, strings).

    Raises :class:`~subsume.yamlio.SpecErrors` listing every problem, as for a file.
    """
    return parse_layer(as_spec(data, file), file, name)


def load_layer(path: str | os.PathLike, name: str | None = None) -> TableLayer:
    """Load and validate a layer file."""
    return parse_layer(load_file(path), str(path), name)
