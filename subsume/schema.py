"""JSON Schema of the stack and layer formats, for editors (YAML language servers read it).

Kept next to the parser's key lists so a key added to the parser and not here fails a test;
names, widths and limits are the parser's own constants (:mod:`subsume.spec`).
"""

from __future__ import annotations

from typing import Any

from subsume import spec
from subsume.layer import VALID_MODES
from subsume.layer_spec import LAYER_KEYS
from subsume.stack import NODE_KINDS
from subsume.stack_parts import LAYER_ENTRY_KEYS, NODE_KEYS
from subsume.stack_spec import STACK_KEYS

IDENT = f"^{spec.IDENT}$"
WIDTH = {"type": "integer", "minimum": spec.WIDTH_MIN, "maximum": spec.WIDTH_MAX}


def _ports(what: str) -> dict:
    return {
        "description": f"{what}: a list of names (1 bit each) or of {{name: width}}, or a mapping name -> width",
        "oneOf": [
            {
                "type": "array",
                "items": {
                    "oneOf": [
                        {"type": "string", "pattern": IDENT},
                        {
                            "type": "object",
                            "minProperties": 1,
                            "maxProperties": 1,
                            "patternProperties": {IDENT: WIDTH},
                            "additionalProperties": False,
                        },
                    ]
                },
            },
            {"type": "object", "patternProperties": {IDENT: WIDTH}, "additionalProperties": False},
            {"type": "null"},
        ],
    }


FIELDS = {
    "description": (
        "'motor' (dir[2] with forward/left/right/backward + mag[4]) or field name -> width | {width, values}"
    ),
    "oneOf": [
        {"const": "motor"},
        {"type": "null"},
        {
            "type": "object",
            "minProperties": 1,
            "additionalProperties": False,
            "patternProperties": {
                IDENT: {
                    "oneOf": [
                        WIDTH,
                        {
                            "type": "object",
                            "additionalProperties": False,
                            "required": ["width"],
                            "properties": {
                                "width": WIDTH,
                                "values": {"type": "object", "additionalProperties": {"type": "integer"}},
                            },
                        },
                    ]
                }
            },
        },
    ],
}

ENTRY = {
    "type": "object",
    "required": ["next"],
    "properties": {"next": {"type": "integer", "minimum": 0}, "valid": {"type": "boolean"}},
    "additionalProperties": {"type": ["integer", "string"]},
    "description": "one memory word: next state, a value per output field (number or value name), valid if stored",
}


def layer_schema() -> dict[str, Any]:
    props = {
        "layer": {"type": "string", "pattern": IDENT},
        "states": {"type": "integer", "minimum": 1, "maximum": spec.MAX_STATES},
        "inputs": _ports("inputs"),
        "outputs": FIELDS,
        "valid": {
            "enum": list(VALID_MODES),
            "description": "always: every output is a message; stored: a valid bit in each word",
        },
        "notes": {"type": "string"},
        "table": {
            "type": "object",
            "description": "state number -> {input pattern ('01', '1-', 'any') -> entry}",
            "patternProperties": {
                "^[0-9]+$": {
                    "type": "object",
                    "patternProperties": {"^(any|[01x -]*)$": ENTRY},
                    "additionalProperties": False,
                }
            },
            "additionalProperties": False,
        },
    }
    assert set(props) == LAYER_KEYS
    return {"type": "object", "required": ["states", "table"], "properties": props, "additionalProperties": False}


def stack_schema() -> dict[str, Any]:
    layer = layer_schema()
    entry_props = {"file": {"type": "string"}, "frozen": {"type": "boolean"}}
    assert set(entry_props) == LAYER_ENTRY_KEYS
    node_props = {
        "type": {"enum": list(NODE_KINDS)},
        "hold": {"type": "integer", "minimum": 0, "maximum": spec.MAX_HOLD},
    }
    assert set(node_props) == NODE_KEYS
    props = {
        "stack": {"type": "string", "description": "the stack's name"},
        "notes": {"type": "string"},
        "robot": {"type": "string", "description": "robot description file (relative to this file) or preset"},
        "sensors": _ports("sensors"),
        "actuators": {"type": "object", "patternProperties": {IDENT: FIELDS}, "additionalProperties": False},
        "layers": {
            "type": "object",
            "minProperties": 1,
            "patternProperties": {
                IDENT: {
                    "oneOf": [
                        {"type": "string", "description": "path of a layer file"},
                        {
                            "type": "object",
                            "required": ["file"],
                            "properties": entry_props,
                            "additionalProperties": False,
                        },
                        {**layer, "properties": {**layer["properties"], "frozen": {"type": "boolean"}}},
                    ]
                }
            },
            "additionalProperties": False,
        },
        "nodes": {
            "type": "object",
            "patternProperties": {
                IDENT: {"type": "object", "required": ["type"], "properties": node_props, "additionalProperties": False}
            },
            "additionalProperties": False,
        },
        "wires": {
            "type": "array",
            "items": {
                "type": "string",
                "pattern": spec.WIRE_RE.pattern,
                "description": "'SOURCE -> SINK': sources are sensors, layers (or L.out), nodes; sinks are L.INPUT, "
                "N.in, N.by, actuators",
            },
        },
    }
    assert set(props) == STACK_KEYS
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "subsume stack",
        "type": "object",
        "required": ["sensors", "actuators", "layers", "wires"],
        "properties": props,
        "additionalProperties": False,
        "$defs": {"layer": layer},
    }
