"""The stack commands from a user's side: check, graph, table, schema, and the tick benchmark."""

import json
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest

from subsume.cli.main import main
from subsume.yamlio import load_file

ROOT = Path(__file__).resolve().parent.parent


def test_check_prints_parts_and_memory(capsys):
    assert main(["check", str(ROOT / "examples" / "three_layers.yaml")]) == 0
    out = capsys.readouterr().out
    assert "avoid: 12 states (N_b=4)" in out and "64 words x 11 bits" in out
    assert "s_avoid: suppress hold 2: avoid over seek" in out
    assert "s_arrive -> motors  [6 bits]" in out


def test_check_a_layer_file(capsys):
    assert main(["check", str(ROOT / "layers" / "avoider_paper.yaml")]) == 0
    assert "64 words x 10 bits" in capsys.readouterr().out


def test_graph_png_and_dot(tmp_path):
    png, dot = tmp_path / "stack.png", tmp_path / "stack.dot"
    assert main(["graph", str(ROOT / "examples" / "three_layers.yaml"), "-o", str(png)]) == 0
    assert main(["graph", str(ROOT / "examples" / "three_layers.yaml"), "-o", str(dot)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    import pydot

    (graph,) = pydot.graph_from_dot_data(dot.read_text())
    names = {n.get_name().strip('"') for n in graph.get_nodes()}
    assert {"seek", "avoid", "arrive", "s_avoid", "s_arrive", "motors", "LS"} <= names
    edges = {(e.get_source().strip('"'), e.get_destination().strip('"')) for e in graph.get_edges()}
    assert ("avoid", "s_avoid") in edges and ("s_arrive", "motors") in edges
    dominant = [e for e in graph.get_edges() if e.get_source().strip('"') == "avoid"]
    assert dominant[0].get_style() == "dashed"


def test_graph_without_o_prints_dot_and_writes_nothing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["graph", str(ROOT / "examples" / "three_layers.yaml")]) == 0
    assert capsys.readouterr().out.startswith('digraph "arrive-avoid-seek"')
    assert list(tmp_path.iterdir()) == []
    assert main(["graph", str(ROOT / "examples" / "three_layers.yaml"), "-o", "x.jpg"]) == 2
    assert "unknown picture format '.jpg'" in capsys.readouterr().err and list(tmp_path.iterdir()) == []


def test_table_prints_table_i(capsys):
    assert main(["table", str(ROOT / "layers" / "avoider_paper.yaml"), "--states", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1].replace(" ", "") == "001011|0000100011"
    assert main(["table", str(ROOT / "examples" / "avoid.yaml"), "--layer", "avoider", "--format", "bin"]) == 0
    words = capsys.readouterr().out.split()
    assert len(words) == 64 and words[0] == "0000001111"


def test_table_needs_layer_for_a_stack(capsys):
    assert main(["table", str(ROOT / "examples" / "avoid.yaml")]) == 2
    assert "--layer" in capsys.readouterr().err


def test_table_refuses_flags_that_would_do_nothing(capsys):
    layer = str(ROOT / "layers" / "avoider_paper.yaml")
    assert main(["table", layer, "--states", "2", "--format", "hex"]) == 2
    assert "--format hex prints every address" in capsys.readouterr().err
    assert main(["table", layer, "-o", "x.yaml"]) == 2
    assert "give --minimise too" in capsys.readouterr().err


def test_schema_accepts_every_example_and_rejects_a_bad_key(tmp_path, capsys):
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    for path in sorted((ROOT / "examples").glob("*.yaml")):
        doc = json.loads(json.dumps(load_file(path)))
        assert not list(validator.iter_errors(doc)), path
    doc["colour"] = "red"
    assert list(validator.iter_errors(doc))
    assert main(["schema", "--layer", "-o", str(tmp_path / "layer.json")]) == 0
    layer_validator = jsonschema.Draft202012Validator(json.loads((tmp_path / "layer.json").read_text()))
    for path in sorted((ROOT / "layers").glob("*.yaml")):
        doc = json.loads(json.dumps(load_file(path), default=str))
        doc["table"] = {str(k): v for k, v in doc["table"].items()}
        assert not list(layer_validator.iter_errors(doc)), path


def test_console_script_is_installed():
    exe = Path(sys.executable).parent / "subsume"  # the environment running the tests
    proc = subprocess.run([str(exe), "--help"], capture_output=True, text=True)
    assert proc.returncode == 0 and "check" in proc.stdout and "graph" in proc.stdout


def test_tick_benchmark_smoke():
    from support.benchmarks import load_benchmark

    r = load_benchmark("tick").run(1000, 20, 5)  # big enough a batch for the floor to hold
    assert r.batch == 1000 and r.ticks == 20 and r.batched > 0 and r.loop > 0
    assert r.ratio == pytest.approx(r.batched / r.loop) and r.floor_met
