"""Names are names, not paths: a stack or world name with '/', '..', a NUL or a leading '-'
is refused by check, at its line, and nothing derived from it can leave the chosen folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from subsume.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
BAD = ["../../escaped", "a/b", "back\\\\slash", "-rf", ".hidden", "nul\\0byte", "tab\\there"]


@pytest.mark.parametrize("name", BAD)
def test_a_stack_name_that_is_a_path_is_refused(name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = (ROOT / "examples" / "avoid_over_wander.yaml").read_text()
    f = tmp_path / "stack.yaml"
    f.write_text(
        f'stack: "{name}"\n' + "".join(line + "\n" for line in text.splitlines() if not line.startswith("stack:"))
    )
    # the layer files are found beside the example
    f.write_text(f.read_text().replace("../layers/", str(ROOT / "layers") + "/"))
    assert main(["check", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:1:" in err and "stack name" in err


@pytest.mark.parametrize("name", BAD[:4])
def test_a_world_name_that_is_a_path_is_refused(name: str, tmp_path: Path) -> None:
    from subsume.errors import UserError
    from subsume.sim.world_spec import load_world
    from subsume.yamlio import SpecErrors

    f = tmp_path / "world.yaml"
    f.write_text(f'world: "{name}"\narena: [2, 1]\nstarts: [[0.3, 0.5, 0]]\ngoal: {{at: [1.7, 0.5]}}\n')
    with pytest.raises((SpecErrors, UserError), match="world name"):
        load_world(f)


def test_ordinary_names_still_pass(tmp_path: Path) -> None:
    assert main(["check", str(ROOT / "examples" / "avoid_over_wander.yaml")]) == 0
    from subsume.sim.families import generate

    assert generate("doors", 3).name == "doors-3"
