"""Every validation error names the file, line, column and key, exits 2 and prints no traceback."""

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from subsume.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
AVOIDER = (ROOT / "layers" / "avoider_paper.yaml").as_posix()

GOOD = f"""\
stack: t
sensors: {{LS: 1, RS: 1}}
actuators: {{motors: motor}}
layers:
  avoider: {{file: {AVOIDER}}}
wires:
  - LS -> avoider.LS
  - RS -> avoider.RS
  - avoider -> motors
"""

TINY_LAYER = """\
states: 2
inputs: [a]
table:
  0: {any: {next: 1, dir: forward, mag: 15}}
  1: {any: {next: 0, dir: left, mag: 3}}
"""


def run_check(tmp_path, text, capsys, name="stack.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    rc = main(["check", str(path)])
    err = capsys.readouterr().err
    return rc, err, path


def line_of(text, needle, nth=0):
    hits = [i + 1 for i, line in enumerate(textwrap.dedent(text).splitlines()) if needle in line]
    return hits[nth]


def assert_reported(rc, err, path, line, key, words):
    assert rc == 2, err
    assert "Traceback" not in err
    assert f"{path}:{line}:" in err, err
    assert f"'{key}'" in err, err
    assert words in err, err


def test_good_stack_passes(tmp_path, capsys):
    rc, err, _ = run_check(tmp_path, GOOD, capsys)
    assert rc == 0 and err == ""


def test_yaml_syntax_error(tmp_path, capsys):
    text = GOOD.replace("sensors: {LS: 1, RS: 1}", "sensors: {LS: 1, RS: 1")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert rc == 2 and "YAML syntax error" in err and f"{path}:" in err and "Traceback" not in err


def test_unknown_key(tmp_path, capsys):
    text = GOOD + "layerz: {}\n"
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "layerz"), "layerz", "unknown key")


def test_unknown_layer(tmp_path, capsys):
    text = GOOD.replace("  - avoider -> motors", "  - ghost -> motors")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "ghost"), "ghost", "unknown source")


def test_unknown_port(tmp_path, capsys):
    text = GOOD.replace("RS -> avoider.RS", "RS -> avoider.XS")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "avoider.XS"), "avoider.XS", "unknown port")


def test_width_mismatch(tmp_path, capsys):
    text = GOOD.replace("{LS: 1, RS: 1}", "{LS: 2, RS: 1}")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "LS -> avoider.LS"), "LS -> avoider.LS", "width mismatch")


def test_undriven_input(tmp_path, capsys):
    text = GOOD.replace("  - RS -> avoider.RS\n", "")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "wires:") + 1, "avoider.RS", "undriven input")


def test_input_driven_twice(tmp_path, capsys):
    text = GOOD.replace("  - RS -> avoider.RS\n", "  - RS -> avoider.RS\n  - LS -> avoider.RS\n")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "LS -> avoider.RS"), "avoider.RS", "driven twice")


def test_combinational_cycle(tmp_path, capsys):
    wires = "  - avoider -> a.in\n  - b -> a.by\n  - a -> b.in\n  - avoider -> b.by\n  - a -> motors"
    text = GOOD.replace("  - avoider -> motors", wires).replace(
        "wires:", "nodes:\n  a: {type: suppress, hold: 1}\n  b: {type: inhibit}\nwires:"
    )
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "b -> a.by"), "wires", "combinational cycle")


def test_loop_through_a_registered_layer_is_legal(tmp_path, capsys):
    (tmp_path / "tiny.yaml").write_text(
        TINY_LAYER.replace("[a]", "[a, b, c, d, e, f]").replace("inputs: [a, b, c, d, e, f]", "inputs: [{x: 6}]")
    )
    text = textwrap.dedent("""\
        sensors: {LS: 1}
        actuators: {motors: motor}
        layers:
          echo: {file: tiny.yaml}
        nodes:
          s: {type: suppress, hold: 2}
        wires:
          - echo -> s.in
          - echo -> s.by
          - s -> echo.x
          - echo -> motors
        """)
    rc, err, _ = run_check(tmp_path, text, capsys)
    assert rc == 0, err
    assert "drives nothing" not in err


def test_table_size_does_not_match(tmp_path, capsys):
    bad = TINY_LAYER.replace("  1: {any", "  2: {any")
    (tmp_path / "bad.yaml").write_text(bad)
    rc, err, path = run_check(tmp_path, bad, capsys, name="bad.yaml")
    assert_reported(rc, err, path, line_of(bad, "  2: {any"), "2", "does not match the declared 2 states")


def test_table_pattern_does_not_match_inputs(tmp_path, capsys):
    bad = TINY_LAYER.replace(
        "  0: {any: {next: 1, dir: forward, mag: 15}}", '  0: {"01": {next: 1, dir: forward, mag: 15}}'
    )
    rc, err, path = run_check(tmp_path, bad, capsys, name="bad.yaml")
    assert_reported(rc, err, path, line_of(bad, '"01"'), "01", "does not match the declared inputs")


def test_next_state_out_of_range(tmp_path, capsys):
    bad = TINY_LAYER.replace("{next: 0, dir: left", "{next: 7, dir: left")
    rc, err, path = run_check(tmp_path, bad, capsys, name="bad.yaml")
    assert_reported(rc, err, path, line_of(bad, "next: 7"), "next", "outside 0..1")


def test_errors_inside_a_layer_file_name_that_file(tmp_path, capsys):
    (tmp_path / "bad_layer.yaml").write_text(TINY_LAYER.replace("mag: 15", "mag: 16"))
    text = textwrap.dedent("""\
        sensors: {LS: 1}
        actuators: {motors: motor}
        layers:
          l: {file: bad_layer.yaml}
        wires:
          - LS -> l.a
          - l -> motors
        """)
    rc, err, _ = run_check(tmp_path, text, capsys)
    assert rc == 2 and f"{(tmp_path / 'bad_layer.yaml').resolve()}:4:" in err and "'mag'" in err, err


def test_duplicate_yaml_key(tmp_path, capsys):
    text = GOOD.replace("actuators: {motors: motor}", "actuators: {motors: motor}\nsensors: {X: 1}")
    rc, err, path = run_check(tmp_path, text, capsys)
    assert_reported(rc, err, path, line_of(text, "sensors: {X"), "sensors", "duplicate key")


def test_layer_that_drives_nothing_is_a_warning(tmp_path, capsys):
    (tmp_path / "tiny.yaml").write_text(TINY_LAYER)
    text = GOOD.replace("layers:\n", "layers:\n  idle: {file: tiny.yaml}\n") + "  - LS -> idle.a\n"
    rc, err, _ = run_check(tmp_path, text, capsys)
    assert rc == 0
    assert "warning:" in err and "'idle'" in err and "drives nothing" in err


def test_several_errors_are_reported_together(tmp_path, capsys):
    text = GOOD.replace("RS -> avoider.RS", "RS -> avoider.XS") + "colour: red\n"
    rc, err, _ = run_check(tmp_path, text, capsys)
    assert rc == 2 and "unknown port" in err and "unknown key" in err


def test_real_process_exit_status_and_no_traceback(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(GOOD.replace("  - RS -> avoider.RS\n", ""))
    proc = subprocess.run(
        [sys.executable, "-m", "subsume.cli.main", "check", str(path)], capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "undriven input" in proc.stderr and "Traceback" not in proc.stderr
    missing = subprocess.run(
        [sys.executable, "-m", "subsume.cli.main", "check", str(tmp_path / "nope.yaml")], capture_output=True, text=True
    )
    assert missing.returncode == 2 and "file not found" in missing.stderr and "Traceback" not in missing.stderr


@pytest.mark.parametrize("example", sorted((ROOT / "examples").glob("*.yaml")), ids=lambda p: p.stem)
def test_examples_are_valid(example, capsys):
    assert main(["check", str(example)]) == 0
    out = capsys.readouterr()
    assert "ok" in out.out and "warning" not in out.err


@pytest.mark.parametrize(
    "path, kind", [("examples/paper/world.yaml", "a world file"), ("examples/paper/evolve.yaml", "an evolve config")]
)
def test_the_wrong_kind_of_file_is_named(path, kind, capsys):
    assert main(["graph", str(ROOT / path), "-o", "unused.dot"]) == 2  # DOT: the core alone draws it
    err = capsys.readouterr().err
    assert f"this is {kind}, not a stack file" in err and err.count("error:") == 1
