"""What every ``subsume`` command has in common: help for each argument with its default,
``-o`` naming the main output (a file or a directory, said in the help), plain-text help,
and exit status 2 for a bare ``subsume``.

The parsers are walked as built, so a command added later is held to the same rules.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from collections.abc import Iterator

import pytest

from subsume.cli.args import HelpFormatter, Parser
from subsume.cli.main import build_parser, main


def commands(parser: Parser, prefix: str = "") -> Iterator[tuple[str, Parser]]:
    """Every (name, parser) under ``parser``, nested subcommands included (``worlds generate``)."""
    for name, sub in parser.subcommands.items():
        yield from commands(sub, f"{prefix}{name} ")
    if prefix:
        yield prefix.strip(), parser


ALL = dict(commands(build_parser()))


def arguments(parser: Parser) -> list[argparse.Action]:
    return [a for a in parser.arguments if a.dest != "help"]


def test_the_walk_finds_the_commands():
    assert {"run", "scan", "plan", "check", "graph", "worlds generate", "worlds show", "demo"} <= set(ALL)


@pytest.mark.parametrize("name", sorted(ALL))
def test_every_argument_has_help(name):
    missing = [a.option_strings[0] if a.option_strings else a.dest for a in arguments(ALL[name]) if not a.help]
    assert missing == [], f"subsume {name}: no help for {missing}"


@pytest.mark.parametrize("name", sorted(ALL))
def test_help_shows_every_default(name):
    parser = ALL[name]
    text = " ".join(parser.format_help().split())
    for a in arguments(parser):
        if not a.option_strings or a.default in (None, False, [], argparse.SUPPRESS):
            continue
        said = HelpFormatter.help_text(a)
        assert "default" in said.lower(), f"subsume {name} {a.option_strings[0]}: {said!r}"
        shown = str(a.default) if not isinstance(a.default, (list, tuple)) else " ".join(map(str, a.default))
        assert shown in text or "default:" in said.lower(), f"subsume {name} {a.option_strings[0]}"


@pytest.mark.parametrize("name", sorted(ALL))
def test_o_names_a_file_or_a_directory(name):
    for a in arguments(ALL[name]):
        if "-o" in a.option_strings:
            assert a.option_strings[-1] in ("--output", "--out"), (name, a.option_strings)
            said = f"{a.metavar or ''} {a.help or ''}".lower()
            assert any(w in said for w in ("file", "dir", "folder")), f"subsume {name} -o: say file or directory"


def test_help_is_plain_text():
    for name in ("demo", "run", "evolve", "hdl"):
        if name in ALL:
            text = ALL[name].format_help()
            assert "``" not in text and ":mod:" not in text and ":func:" not in text, (name, text)


def test_a_bare_subsume_exits_2(capsys):
    assert main([]) == 2
    assert "COMMAND" in capsys.readouterr().err
    proc = subprocess.run([sys.executable, "-m", "subsume.cli"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "usage:" in proc.stderr
