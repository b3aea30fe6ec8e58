"""Inputs past the model's limits are clear errors at their line, never an OverflowError."""

from __future__ import annotations

from pathlib import Path

import pytest

from subsume.cli.main import main

WIDE = """layer: wide
states: 2
inputs: [A]
outputs: {a: 16, b: 16, c: 16, d: 16}
table:
  0: {any: {next: 1, a: 1, b: 0, c: 0, d: 0}}
  1: {any: {next: 0, a: 0, b: 0, c: 0, d: 1}}
"""


@pytest.mark.parametrize("command", ["check", "table"])
def test_a_word_wider_than_63_bits_is_refused(command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "wide.yaml"
    f.write_text(WIDE)
    assert main([command, str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:4:" in err and "65 bits" in err and "at most 63" in err
    f.write_text(WIDE.replace("d: 16}", "d: 13}"))  # 62 bits: a layer
    assert main([command, str(f)]) == 0


@pytest.mark.parametrize("name", ["~", "yes", "null"])
def test_a_map_node_named_null_or_bool_is_refused(name: str, tmp_path: Path) -> None:
    from subsume.sim.world_spec import load_world
    from subsume.yamlio import SpecErrors

    f = tmp_path / "world.yaml"
    f.write_text(
        "arena: [2, 1]\nstarts: [[0.3, 0.5, 0]]\ngoal: {at: [1.7, 0.5]}\n"
        f"map:\n  nodes: {{{name}: [0.5, 0.5], b: [1.5, 0.5]}}\n  edges: [[a, b]]\n"
    )
    with pytest.raises(SpecErrors, match="map node's name") as exc:
        load_world(f)
    assert f"{f}:5:" in str(exc.value)
