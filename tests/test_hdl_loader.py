"""Tables loadable at run time: the UART, the frame loader against its Python model, the host's
``subsume load`` against a socket peer, and the whole path in cocotb (cocotbext-uart): load the
tables into a design built with zeros, then a closed-loop episode equal to Python's."""

from __future__ import annotations

import random
import socket
import threading
from pathlib import Path

import numpy as np
import pytest
from amaranth.hdl import Fragment
from amaranth.sim import Simulator
from support.boardsim import compare_with_model

from subsume.hdl.gateware.components import bram_image, rom_words
from subsume.hdl.gateware.loader import FrameLoader, LoadableTop, divisor_for
from subsume.hdl.gateware.uart import UartRx, UartTx
from subsume.hdl.host.protocol import (
    ACK,
    CHECK,
    COUNT,
    NAK,
    LoaderModel,
    check_frames,
    control_frame,
    crc8,
    frame,
    geometry_of,
    hardware_words,
    stack_frames,
)
from subsume.hdl.verify.stacks import random_stack
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parents[1]
THREE = ROOT / "examples/three_layers.yaml"


def test_crc_and_words():
    assert crc8(b"123456789") == 0xF4  # the CRC-8/SMBUS check value
    f = frame(2, 0x1234, 0x0ABC)
    assert f[:5] == bytes([2, 0x12, 0x34, 0x0A, 0xBC]) and crc8(f) == 0  # a good frame checks to 0
    for stack in (load_stack(THREE), random_stack(3)):
        for lay in stack.layers.values():
            # the words the host sends are the ones the BRAM image holds
            assert hardware_words(lay) == bram_image(lay, rom_words(lay))[: lay.n_words]


def test_model_refuses_and_recovers():
    stack = load_stack(THREE)
    geo = geometry_of(stack)
    model = LoaderModel(geo)
    bad = bytearray(frame(0, 1, 3))
    bad[3] ^= 0x10
    assert model.feed_all(bytes(bad)) == bytes([NAK]) and model.memories[0][1] == 0
    assert (
        model.feed_all(frame(len(geo), 0, 1) + frame(0, geo[0].n_words, 1) + frame(0, 0, 1 << geo[0].word_bits))
        == bytes([NAK]) * 3
    )
    model.feed_all(frame(0, 1, 3)[:4])
    model.gap()  # a pause drops the half frame
    assert model.feed_all(frame(0, 1, 3) + control_frame(True)) == bytes([ACK, ACK])
    assert model.memories[0][1] == 3 and model.halt
    # geometry questions: the right answers are acknowledged, wrong ones refused, nothing written
    before = [list(m) for m in model.memories]
    assert model.feed_all(b"".join(check_frames(stack))) == bytes([ACK]) * (len(geo) + 1)
    assert (
        model.feed_all(
            frame(CHECK, COUNT, len(geo) + 1)
            + frame(CHECK, 1, geo[1].check_word + 1)
            + frame(CHECK, len(geo), geo[0].check_word)
        )
        == bytes([NAK]) * 3
    )
    assert model.memories == before


def _loader_stimulus(stack) -> bytes:
    geo = geometry_of(stack)
    rng = random.Random(7)
    out = list(check_frames(stack)) + [frame(CHECK, COUNT, len(geo) + 1), frame(CHECK, 0, geo[0].check_word ^ 1)]
    for f in stack_frames(stack)[:40]:
        g = bytearray(f)
        if rng.random() < 0.2:
            g[rng.randrange(6)] ^= 1 << rng.randrange(8)  # a bit error: NAK, nothing written
        out.append(bytes(g))
    out += [control_frame(True), frame(len(geo), 0, 0), frame(0, 0xFFFF, 0), control_frame(False)]
    return b"".join(out)


def test_frame_loader_equals_its_model():
    stack = random_stack(4)
    geo = geometry_of(stack)
    dut = FrameLoader(geo, gap_cycles=20)
    data = _loader_stimulus(stack)
    model = LoaderModel(geo)
    expected = model.feed_all(data)
    got, mem, halts = [], [{} for _ in geo], []

    async def bench(ctx):
        for i, b in enumerate(data):
            if i == 30:
                # a lost byte in the middle of a frame: after the gap the frame starts again
                ctx.set(dut.in_data, 0xAA)
                ctx.set(dut.in_valid, 1)
                await ctx.tick()
                ctx.set(dut.in_valid, 0)
                await ctx.tick().repeat(25)
            ctx.set(dut.in_data, b)
            ctx.set(dut.in_valid, 1)
            await ctx.tick()
            ctx.set(dut.in_valid, 0)
            for _ in range(2):
                if ctx.get(dut.ack_valid):
                    got.append(ctx.get(dut.ack_data))
                en = ctx.get(dut.wr_en)
                for k in range(len(geo)):
                    if en >> k & 1:
                        mem[k][ctx.get(dut.wr_addr)] = ctx.get(dut.wr_data)
                await ctx.tick()
        halts.append(ctx.get(dut.halt))

    sim = Simulator(dut)
    sim.add_clock(1e-8)
    sim.add_testbench(bench)
    sim.run()
    assert bytes(got) == expected and expected.count(bytes([NAK])) >= 3
    assert [[mem[k].get(a, 0) for a in range(g.n_words)] for k, g in enumerate(geo)] == model.memories
    assert halts == [int(model.halt)]


@pytest.mark.parametrize("divisor", [4, 7])
def test_uart_loopback(divisor):
    from amaranth import Module

    m = Module()
    m.submodules.tx = tx = UartTx(divisor)
    m.submodules.rx = rx = UartRx(divisor)
    m.d.comb += rx.rx.eq(tx.tx)
    sent = [0x00, 0xFF, 0x55, 0xA5, 0x3C] + [random.Random(divisor).randrange(256) for _ in range(5)]
    got = []

    async def bench(ctx):
        for b in sent:
            while ctx.get(tx.busy):
                await ctx.tick()
            ctx.set(tx.data, b)
            ctx.set(tx.start, 1)
            await ctx.tick()
            ctx.set(tx.start, 0)
            for _ in range(10 * divisor + 4):
                if ctx.get(rx.valid):
                    got.append(ctx.get(rx.data))
                await ctx.tick()
        for _ in range(12 * divisor):
            if ctx.get(rx.valid):
                got.append(ctx.get(rx.data))
            await ctx.tick()

    sim = Simulator(m)
    sim.add_clock(1e-8)
    sim.add_testbench(bench)
    sim.run()
    assert got == sent


def test_divisor_and_port_names():
    assert divisor_for(12e6, 115200) == 104
    with pytest.raises(ValueError):
        divisor_for(12e6, 5e6)
    top = LoadableTop(load_stack(THREE), divisor=8)
    names = set(top.signature.members)
    assert {"uart_rx", "uart_tx", "loader_halt"} <= names and any(n.startswith("motors") for n in names), names
    Fragment.get(top, None)  # it elaborates


# the host side ------------------------------------------------------------------------------


class _Peer:
    """A TCP peer on 127.0.0.1 that is the loader (its Python model); ``corrupt`` flips a bit of
    those received frames (by frame number), so the host sees a NAK and must send again."""

    def __init__(self, stack, corrupt=(), silent=False):
        self.model = LoaderModel(geometry_of(stack))
        self.corrupt, self.silent = set(corrupt), silent
        self.server = socket.create_server(("127.0.0.1", 0))
        self.port = self.server.getsockname()[1]
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        conn, _ = self.server.accept()
        n = 0
        with conn:
            while True:
                data = conn.recv(6)
                if not data:
                    return
                for b in data:
                    if self.silent:
                        continue
                    if n // 6 in self.corrupt and n % 6 == 2:
                        b ^= 0x01
                    n += 1
                    answer = self.model.feed(b)
                    if answer:
                        conn.sendall(answer)

    def close(self):
        self.server.close()


def test_subsume_load_over_a_socket(capsys):
    from subsume.cli.main import main

    stack = load_stack(THREE)
    peer = _Peer(stack, corrupt={5, 6})
    try:
        code = main(["load", str(THREE), "--port", f"socket://127.0.0.1:{peer.port}", "--timeout", "1"])
    finally:
        peer.thread.join(timeout=5)
        peer.close()
    assert code == 0, capsys.readouterr()
    assert peer.model.memories == [hardware_words(lay) for lay in stack.layers.values()]
    assert not peer.model.halt and peer.model.naks == 2
    out = capsys.readouterr().out
    assert f"{sum(lay.n_words for lay in stack.layers.values())} words" in out and "2 sent again" in out


def test_subsume_load_no_answer_is_a_user_error(capsys):
    from subsume.cli.main import main

    stack = load_stack(THREE)
    peer = _Peer(stack, silent=True)
    try:
        code = main(
            ["load", str(THREE), "--port", f"socket://127.0.0.1:{peer.port}", "--timeout", "0.1", "--retries", "1"]
        )
    finally:
        peer.close()
    assert code == 2
    err = capsys.readouterr().err
    assert err.startswith("error: layer count: no answer") and "Traceback" not in err


def test_subsume_load_refuses_a_design_of_another_geometry(capsys):
    from subsume.cli.main import main

    peer = _Peer(load_stack(ROOT / "examples/paper/stack.yaml"))  # one 12-state layer
    try:
        code = main(["load", str(THREE), "--port", f"socket://127.0.0.1:{peer.port}", "--retries", "0"])
    finally:
        peer.thread.join(timeout=5)
        peer.close()
    assert code == 2
    assert "the design does not have 3 layers" in capsys.readouterr().err
    assert peer.model.frames == 1 and not peer.model.halt  # asked, nothing halted or written


# end to end in cocotb ------------------------------------------------------------------------


@pytest.mark.slow
def test_load_then_closed_loop_equals_python(tmp_path):
    from subsume.hdl.verify.loader import run_load_loop
    from subsume.sim.world_spec import load_world

    world = load_world(ROOT / "examples/paper/world.yaml")
    stack = load_stack(THREE)
    zeros = {n: np.zeros(lay.n_words, dtype=np.int64) for n, lay in stack.layers.items()}
    res = run_load_loop(
        THREE,
        ROOT / "examples/paper/world.yaml",
        tmp_path,
        start=world.starts[0],
        seed=1,
        max_steps=120,
        initial=zeros,
        divisor=4,
    )
    rep = res.report
    assert res.passed, (rep.get("answer_mismatches"), rep.get("first_difference"))
    assert rep["answers"][:2] == ["15", "15"] and set(rep["answers"][2:]) == {"06"}
    assert rep["memories_equal_stack"] and rep["halted_while_loading"]
    hw = np.array(rep["hw_trajectory"])
    assert np.array_equal(hw, np.array(rep["ref_trajectory"])) and rep["steps"] > 50
    # the design was built with empty tables: only the loaded ones make it move and back off
    assert np.hypot(*(hw[-1, :2] - hw[0, :2])) > 0.2 and rep["hw_counters"]["n_back"] > 0


# the CLI and the board ------------------------------------------------------------------------


def test_cli_hdl_rom_ram(tmp_path):
    import json
    import subprocess

    from subsume.cli.main import main

    out = tmp_path / "out"
    assert main(["hdl", str(THREE), "--rom", "ram", "--clock-hz", "12e6", "--baud", "115200", "-o", str(out)]) == 0
    ports = json.loads((out / "arrive_avoid_seek.ports.json").read_text())
    names = {p["name"]: p["dir"] for p in ports["ports"]}
    assert names["uart_rx"] == "in" and names["uart_tx"] == "out" and "104 cycles per bit" in ports["loader"]["uart"]
    assert [g["name"] for g in ports["loader"]["layers"]] == ["seek", "avoid", "arrive"]
    for g in ("-g2005", "-g2012"):  # plain Icarus takes the Verilog in both modes
        subprocess.run(["iverilog", g, "-o", str(tmp_path / "a.out"), str(out / "arrive_avoid_seek.v")], check=True)


def test_cli_rom_ram_needs_a_board(capsys, tmp_path):
    from subsume.cli.main import main

    assert main(["synth", str(THREE), "--rom", "ram", "--no-layers", "-o", str(tmp_path / "out")]) == 2
    assert "--rom ram needs --board" in capsys.readouterr().err


@pytest.mark.slow
def test_cli_board_bitstream_with_the_loader(tmp_path):
    import json

    from subsume.cli.main import main

    out = tmp_path / "icebreaker"
    assert (
        main(["synth", str(ROOT / "examples/avoid.yaml"), "--board", "icebreaker", "--rom", "ram", "-o", str(out)]) == 0
    )
    assert (out / "paper_avoider.bin").stat().st_size > 100_000
    summary = json.loads((out / "board.json").read_text())
    assert "table loader" in summary["pins"]["uart"]
    used, _ = summary["utilization"]["ICESTORM_RAM"].split("/")
    assert int(used) >= 1  # the writable table is still a block RAM
    assert summary["fmax_mhz"] > 12


@pytest.mark.slow
def test_board_logic_loaded_over_the_uart_equals_the_model():
    """The board's paced stack (motor driver included) behind the loader: built with empty
    tables, loaded bit by bit through uart_rx, then cycle for cycle equal to PacedStackModel
    of the loaded stack. The decision pace's clock enable must not gate the loader's writes."""
    from amaranth import ClockDomain, Module

    from subsume.hdl.gateware.board import PacedStack, PacedStackModel
    from subsume.hdl.gateware.loader import Loadable
    from subsume.hdl.gateware.motor import MotorParams, linear_durations

    stack = load_stack(THREE)
    empty = stack
    for n, lay in stack.layers.items():
        empty = empty.with_layer(n, lay.with_words(np.zeros(lay.n_words, dtype=np.int64)))
    params = MotorParams(linear_durations(3), linear_durations(2), period=4, duty=3)
    paced = PacedStack(empty, period=7, params=params)
    div = 4
    dut = Loadable(paced, list(paced.top.layer_hw.values()), geometry_of(stack), divisor=div)
    wrapper = Module()
    wrapper.domains.sync = sync = ClockDomain()
    wrapper.submodules.dut = dut
    model = PacedStackModel(stack, period=7, params=params)
    data = control_frame(True) + b"".join(stack_frames(stack)) + control_frame(False)
    rng = np.random.default_rng(5)
    bad, answers, halted = [], [], []
    ram: dict[str, list[int]] = {}

    async def bench(ctx):
        ctx.set(dut.uart_rx, 1)
        for b in data:
            for bit in [0] + [(b >> i) & 1 for i in range(8)] + [1]:
                ctx.set(dut.uart_rx, bit)
                await ctx.tick().repeat(div)
            halted.append(ctx.get(dut.loader_halt))
        await ctx.tick().repeat(12 * div)
        halted.append(ctx.get(dut.loader_halt))
        for hw in paced.top.layer_hw.values():
            ram[hw.layer.name] = [ctx.get(hw.rom.data[a]) for a in range(hw.rom.depth)]
        ctx.set(sync.rst, 1)  # the board's reset: the loader's tables stay
        await ctx.tick()
        ctx.set(sync.rst, 0)
        await compare_with_model(ctx, dut, model, {s: 0 for s in stack.sensors}, rng, 3000, bad)

    async def listen(ctx):
        # the answers on uart_tx, decoded at the bit middles
        while True:
            await ctx.negedge(dut.uart_tx)
            await ctx.tick().repeat(div // 2)
            byte = 0
            for i in range(8):
                await ctx.tick().repeat(div)
                byte |= ctx.get(dut.uart_tx) << i
            await ctx.tick().repeat(div)
            answers.append(byte)

    sim = Simulator(wrapper)
    sim.add_clock(1e-6)
    sim.add_testbench(bench)
    sim.add_testbench(listen, background=True)
    sim.run()
    assert answers == [ACK] * (len(data) // 6)
    assert halted[10] == 1 and halted[-1] == 0
    # the block RAMs themselves, read back: the table half holds the stack's hardware words
    for hw, lay in zip(paced.top.layer_hw.values(), stack.layers.values()):
        assert ram[hw.layer.name][: lay.n_words] == hardware_words(lay)
    assert not bad, bad[:3]
    assert model.decisions > 100


def _run_frame_loader(geo, data: bytes, gap_after: set[int] = frozenset(), gap_cycles: int = 20) -> bytes:
    """The FrameLoader gateware fed ``data`` a byte every other cycle, with a pause after the bytes in ``gap_after``."""
    dut = FrameLoader(geo, gap_cycles=gap_cycles)
    got: list[int] = []

    async def bench(ctx):
        for i, b in enumerate(data):
            ctx.set(dut.in_data, b)
            ctx.set(dut.in_valid, 1)
            await ctx.tick()
            ctx.set(dut.in_valid, 0)
            for _ in range(2 + (gap_cycles + 5 if i in gap_after else 0)):
                if ctx.get(dut.ack_valid):
                    got.append(ctx.get(dut.ack_data))
                await ctx.tick()

    sim = Simulator(dut)
    sim.add_clock(1e-8)
    sim.add_testbench(bench)
    sim.run()
    return bytes(got)


def test_words_the_model_cannot_hold_are_refused_on_both_sides():
    from subsume.hdl.verify.stacks import chain_stack

    stack = chain_stack(2, seed=3)  # l0 valid: always, l1 valid: stored
    geo = geometry_of(stack)
    always, stored = geo
    assert always.always_valid and not stored.always_valid
    data_one = 1 << 1  # the lowest data bit, valid bit 0
    frames = [
        frame(1, 3, data_one),  # stored layer: invalid but with data -> NAK
        frame(0, 3, 0),  # always layer: an invalid word -> NAK
        frame(0, 3, data_one),  # always layer: invalid with data -> NAK
        frame(1, 4, 0),  # stored layer: the canonical silent word -> ACK
        frame(1, 5, data_one | 1),  # stored layer: valid with data -> ACK
        frame(0, 6, 1),  # always layer: valid, zero data -> ACK
    ]
    old = [hardware_words(lay) for lay in stack.layers.values()]
    model = LoaderModel(geo, old)
    want = bytes([NAK, NAK, NAK, ACK, ACK, ACK])
    assert model.feed_all(b"".join(frames)) == want
    assert model.memories[1][3] == old[1][3] and model.memories[0][3] == old[0][3]  # the old words stay
    assert (model.memories[1][4], model.memories[1][5], model.memories[0][6]) == (0, data_one | 1, 1)
    assert _run_frame_loader(geo, b"".join(frames)) == want
    # every word stack_frames sends is one the loader takes
    assert set(LoaderModel(geo).feed_all(b"".join(stack_frames(stack)))) == {ACK}


def test_a_lost_byte_costs_frames_until_a_pause():
    stack = random_stack(4)
    geo = geometry_of(stack)
    frames = stack_frames(stack)[:6]
    lossy = frames[0][:3] + frames[0][4:] + b"".join(frames[1:])  # one byte of the first frame lost
    # without a pause the boundary stays shifted: every frame after the loss is refused
    assert set(LoaderModel(geo).feed_all(lossy)) == {NAK}
    assert set(_run_frame_loader(geo, lossy)) == {NAK}
    # the host's rule: after a NAK, a pause of GAP_BITS, then the frame again
    model = LoaderModel(geo)
    answers = model.feed_all(lossy[:11])  # the short frame and the first byte of the next: a NAK
    assert answers == bytes([NAK])
    model.gap()
    assert model.feed_all(b"".join(frames[1:])) == bytes([ACK]) * 5
    gated = lossy[:11] + b"".join(frames[1:])
    assert _run_frame_loader(geo, gated, gap_after={10}) == bytes([NAK]) + bytes([ACK]) * 5
