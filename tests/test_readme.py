"""The README works when followed in order.

Every shell block (```sh) of README.md and of examples/*/README.md runs, in that order, in a
fresh copy of the repository (its tracked files, as they are in the working tree), with the
project's environment on PATH. A block right after ``<!-- skip: REASON -->`` is left out for
that reason; ``<!-- writes: PATHS -->`` names the tracked files a block may change. Afterwards
every other tracked file of the copy is byte for byte what it was. The README's Python
example prints what the README says it prints, twice.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
READMES = [ROOT / "README.md", *sorted((ROOT / "examples").glob("*/README.md"))]
SHELL = {"sh", "bash", "shell", "console"}
FENCE = re.compile(r"^```(\w*)\s*$")
MARK = re.compile(r"^<!--\s*(skip|writes):\s*(.*?)\s*-->\s*$")


@dataclass(frozen=True)
class Block:
    file: Path
    line: int  # of the opening fence, 1-based
    lang: str
    text: str
    skip: str | None  # the reason, when the block is left out
    writes: tuple[str, ...]  # tracked paths the block may change


def blocks(path: Path) -> list[Block]:
    """The fenced blocks of a Markdown file, each with the mark on the line before it."""
    lines = path.read_text(encoding="utf-8").splitlines()
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, body = i, []
        i += 1
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        mark = MARK.match(lines[start - 1]) if start else None
        skip = mark.group(2) if mark and mark.group(1) == "skip" else None
        writes = tuple(mark.group(2).split()) if mark and mark.group(1) == "writes" else ()
        out.append(Block(path, start + 1, m.group(1), "\n".join(body) + "\n", skip, writes))
        i += 1
    return out


SHELL_BLOCKS = [b for f in READMES for b in blocks(f) if b.lang in SHELL]


def tracked() -> list[str]:
    res = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True)
    return [p for p in res.stdout.decode().split("\0") if p]


def fresh_copy(dest: Path) -> list[str]:
    """The tracked files of the working tree copied to ``dest`` (links stay links); their paths."""
    files = []
    for rel in tracked():
        src = ROOT / rel
        if not src.exists() and not src.is_symlink():
            continue  # deleted in the working tree, not yet in git
        target = dest / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        if src.is_symlink():
            os.symlink(os.readlink(src), target)
        else:
            shutil.copy2(src, target)
            files.append(rel)
    return files


def digests(base: Path, files: list[str]) -> dict[str, str | None]:
    return {
        rel: hashlib.sha256((base / rel).read_bytes()).hexdigest() if (base / rel).is_file() else None for rel in files
    }


def test_the_readme_is_short_and_its_marks_say_why():
    assert len((ROOT / "README.md").read_text(encoding="utf-8").splitlines()) <= 300
    assert SHELL_BLOCKS, "no shell blocks found"
    for b in SHELL_BLOCKS:
        where = f"{b.file.relative_to(ROOT)}:{b.line}"
        assert b.skip is None or len(b.skip) > 10, f"{where}: say why the block is skipped"
    # a block that is run uses the project's commands, never ./run (which would install or recurse)
    for b in SHELL_BLOCKS:
        if b.skip is None:
            assert "./run" not in b.text, f"{b.file.name}:{b.line}"


def test_the_parser_finds_marks(tmp_path):
    md = tmp_path / "x.md"
    md.write_text("<!-- skip: needs a board on USB -->\n```sh\na\n```\n\n<!-- writes: f g -->\n```sh\nb\n```\n")
    (one, two) = blocks(md)
    assert one.skip == "needs a board on USB" and one.text == "a\n"
    assert two.skip is None and two.writes == ("f", "g") and two.line == 7


@pytest.mark.slow
def test_the_readmes_shell_blocks_run_in_order_in_a_fresh_copy(tmp_path):
    copy = tmp_path / "repo"
    files = fresh_copy(copy)
    before = digests(copy, files)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    env.pop("COLUMNS", None)
    allowed: set[str] = set()
    for b in SHELL_BLOCKS:
        if b.skip is not None:
            continue
        allowed.update(b.writes)
        res = subprocess.run(
            ["bash", "-euo", "pipefail", "-c", b.text],
            cwd=copy,
            env=env,
            capture_output=True,
            text=True,
            timeout=900,
        )
        where = f"{b.file.relative_to(ROOT)}:{b.line}"
        assert res.returncode == 0, (
            f"{where} failed ({res.returncode}):\n{b.text}\n{res.stdout[-3000:]}\n{res.stderr[-3000:]}"
        )
        assert "Traceback" not in res.stderr, f"{where}:\n{res.stderr[-3000:]}"
    after = digests(copy, files)
    changed = sorted(rel for rel in files if before[rel] != after[rel])
    assert [rel for rel in changed if rel not in allowed] == [], "tracked files changed without a writes: mark"


def python_examples() -> list[tuple[Block, str]]:
    """README Python blocks followed by a ```text block: (the code, what it prints)."""
    found = []
    bs = blocks(ROOT / "README.md")
    for code, shown in zip(bs, bs[1:]):
        if code.lang == "python" and shown.lang == "text" and shown.line - code.line < len(code.text.splitlines()) + 8:
            found.append((code, shown.text))
    return found


def test_the_readme_has_its_python_example():
    assert len(python_examples()) == 1


@pytest.mark.slow
@pytest.mark.parametrize("example", python_examples(), ids=lambda e: f"line {e[0].line}")
def test_the_readmes_python_prints_what_it_says_every_run(example):
    code, shown = example
    outputs = [
        subprocess.run([sys.executable, "-c", code.text], cwd=ROOT, capture_output=True, text=True, timeout=600)
        for _ in range(2)
    ]
    for res in outputs:
        assert res.returncode == 0, res.stderr[-3000:]
    assert outputs[0].stdout == outputs[1].stdout == shown
