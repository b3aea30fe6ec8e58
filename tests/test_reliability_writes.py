"""Writes replace nothing but regular files, and reads of hostile YAML end in bounded time.

Every output goes through ``subsume.atomic.atomic_write``: a device, FIFO or directory
named as an output is an error and stays what it was; a symbolic link is written through
(the link stays, its target gets the new text). YAML is parsed by libyaml after a pass
that bounds the nesting depth and the number of values, so a file near the 16 MiB cap is
refused or read in seconds, not minutes (each case runs in a subprocess with a hang guard).
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from subsume.atomic import atomic_write
from subsume.cli.main import main
from subsume.errors import UserError

HANG = 120  # s: a guard against a hang, not a speed check (the cases take seconds)


@pytest.mark.parametrize("device", ["/dev/null", "/dev/full"])
def test_a_device_is_not_replaced(device: str, capsys: pytest.CaptureFixture[str]) -> None:
    before = os.stat(device)
    assert main(["schema", "-o", device]) == 2
    assert "not a regular file" in capsys.readouterr().err
    after = os.stat(device)
    assert stat.S_ISCHR(after.st_mode) and after.st_rdev == before.st_rdev


def test_a_fifo_and_a_directory_are_refused(tmp_path: Path) -> None:
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(UserError, match="not a regular file"):
        atomic_write(fifo, "x")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    with pytest.raises(UserError, match="is a directory"):
        atomic_write(tmp_path, "x")


def test_a_link_is_written_through_and_kept(tmp_path: Path) -> None:
    target = tmp_path / "real.json"
    target.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(target.name)
    assert main(["schema", "-o", str(link)]) == 0
    assert link.is_symlink() and os.readlink(link) == "real.json"
    assert target.read_text().startswith("{")
    dangling = tmp_path / "dangling.json"
    dangling.symlink_to("made-by-the-write.json")
    atomic_write(dangling, "new\n")
    assert dangling.is_symlink() and (tmp_path / "made-by-the-write.json").read_text() == "new\n"


CASES = {
    "a map of 300,000 keys": "'\\n'.join(f'k{i}: {i}' for i in range(300_000))",
    "a 15 MiB scalar": "'a: ' + 'x' * (15 * 2**20)",
    "a 16 MiB comment": "'# ' + 'c' * (16 * 2**20 - 10) + '\\na: 1\\n'",
    "100,000 nested brackets": "'[' * 100_000 + ']' * 100_000",
    "an alias bomb": "'a: &a [1,1,1,1,1,1,1,1,1]\\n' + ''.join("
    "f'{chr(98 + k)}: &{chr(98 + k)} [' + ','.join([f'*{chr(97 + k)}'] * 9) + ']\\n' for k in range(7))",
}


@pytest.mark.parametrize("name", list(CASES))
def test_hostile_yaml_ends_with_a_clear_error_or_a_result(name: str, tmp_path: Path) -> None:
    stack = tmp_path / "stack.yaml"
    code = f"from pathlib import Path; Path({str(stack)!r}).write_text({CASES[name]})"
    subprocess.run([sys.executable, "-c", code], check=True)
    r = subprocess.run(
        [sys.executable, "-m", "subsume.cli", "check", str(stack)], capture_output=True, text=True, timeout=HANG
    )
    assert r.returncode == 2 and r.stderr.startswith("error: ") and "Traceback" not in r.stderr
    assert str(stack) in r.stderr
