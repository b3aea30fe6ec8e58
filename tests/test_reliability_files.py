"""Bounded reads (subsume.yamlio) and all-or-nothing writes (subsume.atomic), on real files."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from subsume.atomic import atomic_write, atomic_write_many
from subsume.errors import UserError
from subsume.yamlio import MAX_DEPTH, SpecError, load_text, read_bytes


def test_read_bytes_refuses_more_than_the_cap(tmp_path):
    p = tmp_path / "f.yaml"
    p.write_bytes(b"x" * 101)
    assert read_bytes(p, limit=101) == b"x" * 101
    with pytest.raises(SpecError, match="too big"):
        read_bytes(p, limit=100)


def test_nesting_is_bounded_at_the_limit():
    assert load_text("[" * MAX_DEPTH + "]" * MAX_DEPTH) is not None
    with pytest.raises(SpecError, match="nested more than") as exc:
        load_text("[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1), "f.yaml")
    assert exc.value.line == 1 and exc.value.col == MAX_DEPTH + 1


def test_aliases_are_fine_until_they_explode():
    doc = load_text("a: &a {x: 1}\nb: *a\nc: [*a, *a]\n")
    assert doc["b"] == {"x": 1} and doc["c"][1] == {"x": 1}
    with pytest.raises(SpecError, match="contains it"):
        load_text("a: &a [1, *a]\n")


def test_a_failed_multi_file_write_replaces_nothing_and_leaves_no_temp(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "a.md"
    a.write_text("old a")
    b.write_text("old b")
    with pytest.raises(TypeError):
        atomic_write_many({a: "new a", b: 12345})  # the second cannot be written
    assert a.read_text() == "old a" and b.read_text() == "old b"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "a.md"]
    with pytest.raises(UserError, match="two outputs"):
        atomic_write_many({a: "1", f"{tmp_path}/../{tmp_path.name}/a.json": "2"})
    assert a.read_text() == "old a"


def test_a_killed_writers_temp_file_is_removed_by_the_next_write(tmp_path):
    target = tmp_path / "out.txt"
    # a real process that dies (SIGKILL) in the middle of atomic_write, after its temp file exists
    code = (
        "import os, signal, subsume.atomic as y\n"
        "real = y._write_temp\n"
        "def die(path, data):\n    real(path, data)\n    os.kill(os.getpid(), signal.SIGKILL)\n"
        "y._write_temp = die\n"
        f"y.atomic_write({str(target)!r}, 'half')\n"
    )
    r = subprocess.run([sys.executable, "-c", code], check=False)
    assert r.returncode == -9
    left = list(tmp_path.glob(".out.txt.*.tmp"))
    assert len(left) == 1 and not target.exists()
    live = tmp_path / f".out.txt.{os.getpid()}.keep.tmp"  # a temp of a running writer stays
    live.write_text("busy")
    atomic_write(target, "whole")
    assert target.read_text() == "whole"
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([live.name, "out.txt"])


def test_atomic_write_names_the_path_a_user_gave(tmp_path):
    with pytest.raises(UserError, match="is a directory"):
        atomic_write(tmp_path, "x")
    with pytest.raises(UserError, match="does not exist"):
        atomic_write(tmp_path / "no" / "f.txt", "x", make_parents=False)
    assert not (tmp_path / "no").exists()
    with pytest.raises(UserError, match="/proc"):
        atomic_write("/proc/subsume-probe.txt", "x")
