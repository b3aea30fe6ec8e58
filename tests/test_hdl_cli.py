"""The hardware commands as services with typed results, and the options they refuse."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from subsume.cli.main import main
from subsume.hdl.build.hardware import Port, write_hardware
from subsume.hdl.cli import SYNTH_OUT
from subsume.hdl.verify.check import check_hardware
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent
STACK = str(ROOT / "examples" / "avoid.yaml")


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["hdl", STACK, "--cocotb"], "--cocotb does nothing without --check"),
        (["hdl", STACK, "--baud", "9600"], "--baud does nothing without --rom ram"),
        (["hdl", STACK, "--clock-hz", "25e6", "--rom", "lut"], "--clock-hz does nothing without --rom ram"),
        (["synth", STACK, "--no-motor"], "--no-motor does nothing without --board"),
        (["synth", STACK, "--decision-hz", "5"], "--decision-hz does nothing without --board"),
        (["synth", STACK, "--board", "icebreaker", "--seeds", "3"], "--seeds does nothing with --board"),
        (["synth", STACK, "--board", "icebreaker", "--pipeline", "0"], "--pipeline does nothing with --board"),
        (["synth", STACK, "--board", "icebreaker", "--bare", "--md", "r.md"], "--bare, --md do nothing with --board"),
    ],
)
def test_an_option_that_does_nothing_is_refused(argv, named, tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert main([*argv, "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and named in err and err.count("\n") == 1
    assert not (tmp_path / "out").exists() and not list(tmp_path.iterdir())


@pytest.mark.parametrize("command", ["hdl", "synth"])
def test_nothing_is_written_where_it_was_not_asked_for(command: str, tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exc:
        main([command, STACK])
    assert exc.value.code == 2 and "-o" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_the_documented_folders_do_not_nest(tmp_path: Path, capsys, monkeypatch) -> None:
    # what synth leaves in the docs' synth/<target> must not make hdl -o build/ refuse its own folder
    monkeypatch.chdir(tmp_path)
    report = Path(SYNTH_OUT) / "ice40-up5k" / "report.json"
    report.parent.mkdir(parents=True)
    report.write_text("{}\n")
    assert main(["hdl", STACK, "-o", "build"]) == 0
    assert (tmp_path / "build" / "paper_avoider.v").exists() and report.read_text() == "{}\n"


def test_check_hardware_reports_what_it_compared() -> None:
    stack = load_stack(ROOT / "examples" / "avoid_over_wander.yaml")
    rep = check_hardware(stack, rom="ram", ticks=150, pipeline=2)
    assert rep.passed and rep.rom == "bram" and rep.cocotb is None
    assert rep.mismatches == () and rep.pipeline_mismatches == ()
    # one tick per ROM address of each layer (every word, used or not), then the random ticks
    assert rep.address_ticks == sum(layer.n_words for layer in stack.layers.values()) == 68
    assert rep.ticks >= rep.address_ticks + 150 and rep.unreached == 0
    assert rep.pipeline == 2 and rep.pipeline_ticks >= 150
    with pytest.raises(ValueError, match="1-edge"):
        check_hardware(stack, pipeline=1, cocotb_dir=".")


def test_write_hardware_lists_its_files_and_ports(tmp_path: Path) -> None:
    stack = load_stack(STACK)
    hw = write_hardware(stack, tmp_path / "a", rom="lut")
    assert hw.module == "paper_avoider" and hw.rom == "lut" and hw.pipeline == 0
    listed = json.loads(hw.files["ports"].read_text())["ports"]
    assert hw.ports == tuple(Port(p["name"], p["dir"], p["width"]) for p in listed)
    assert Port("motors_mag", "out", 4) in hw.ports and all(p.exists() for p in hw.files.values())
    (tmp_path / "a").rename(tmp_path / "b")
    assert all(p.exists() for p in hw.moved(tmp_path / "a", tmp_path / "b").files.values())
    loadable = write_hardware(stack, tmp_path / "ram", rom="ram", clk_hz=25e6, baud=9600)
    assert {"uart_rx", "uart_tx"} <= {p.name for p in loadable.ports} and "regmap" not in loadable.files
