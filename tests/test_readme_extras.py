"""The README's extras tables are true.

* the packages each extra installs are pyproject.toml's;
* what each command needs is what its parser declares (and every command is in the table);
* ``[sim]`` alone runs ``run``, ``scan``, ``plan``, ``evaluate``, ``evolve`` and
  ``worlds generate`` without pictures, in a fresh interpreter where the ``[viz]`` packages
  cannot be imported; asked for a picture there, each command names the ``viz`` extra
  before it simulates anything.
"""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from subsume.cli.main import build_parser

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def table(header: str) -> list[list[str]]:
    """The rows of the README table whose header row starts with ``header`` (cells stripped)."""
    lines = README.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = []
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows


def names(cell: str) -> list[str]:
    return [n.strip() for n in cell.split(",") if n.strip()]


def requirement_name(req: str) -> str:
    return re.split(r"[<>=!~\[; ]", req, maxsplit=1)[0].lower()


def test_each_extra_installs_what_the_readme_says():
    extras = PYPROJECT["project"]["optional-dependencies"]
    rows = {r[0]: r[1] for r in table("| extra |")}
    core = {requirement_name(r) for r in PYPROJECT["project"]["dependencies"]}
    assert set(names(rows.pop("core"))) == core
    all_row = names(rows.pop("`[all]`"))
    assert {f"subsume-afsm[{','.join(all_row)}]"} == set(extras["all"])
    for cell, packages in rows.items():
        extra = cell.strip("`[]")
        assert extra in extras, cell
        assert set(names(packages)) == {requirement_name(r) for r in extras[extra]}, extra
    assert set(extras) - {"all", "test"} == {c.strip("`[]") for c in rows}


def commands() -> dict[str, tuple[str, ...]]:
    """Every command (nested ones as ``worlds generate``) and the extras its parser declares."""
    out = {}

    def walk(parser, prefix=""):
        for name, sub in parser.subcommands.items():
            if sub.subcommands:
                walk(sub, f"{prefix}{name} ")
            else:
                out[f"{prefix}{name}"] = tuple(sub.get_default("extras") or ())

    walk(build_parser())
    return out


def test_what_each_command_needs_is_what_its_parser_declares():
    declared = commands()
    listed = {}
    for cell, needs in table("| command |"):
        extras = () if needs == "core" else tuple(needs.strip("`[]").split(","))
        for name in re.findall(r"`([^`]+)`", cell):
            listed[name] = extras
    assert {k: set(v) for k, v in listed.items()} == {k: set(v) for k, v in declared.items()}


# the [viz] packages made unimportable, then the real CLI
RUNNER = """
import sys, importlib.abc
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in {block!r}:
            raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
        return None
sys.meta_path.insert(0, Block())
from subsume.cli.main import main
sys.exit(main({argv!r}))
"""
VIZ_MODULES = ["matplotlib", "rerun"]  # what rerun-sdk and matplotlib install


def without_viz(argv: list[str], cwd: Path) -> subprocess.CompletedProcess:
    code = RUNNER.format(block=VIZ_MODULES, argv=argv)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=cwd, timeout=600)


def test_the_blocker_blocks(tmp_path):
    res = subprocess.run(
        [
            sys.executable,
            "-c",
            RUNNER.replace("from subsume.cli.main import main\nsys.exit(main({argv!r}))", "import matplotlib").format(
                block=VIZ_MODULES
            ),
        ],
        capture_output=True,
        text=True,
    )
    assert res.returncode != 0 and "No module named 'matplotlib'" in res.stderr


PAPER = ROOT / "examples" / "paper"
LAYERED = ROOT / "examples" / "layered"
RUN = ["run", str(PAPER / "stack.yaml"), "--world", str(PAPER / "world.yaml"), "--trials", "2", "--steps", "20"]
WITHOUT_PICTURES = {
    "run": RUN,
    "run --json": [*RUN, "--json"],
    "scan": ["scan", str(PAPER / "world.yaml"), "--pose", "0.5", "1.0", "0"],
    "plan": ["plan", str(PAPER / "world.yaml"), "--json"],
    "worlds generate": ["worlds", "generate", "--family", "clutter", "--count", "2", "-o", "{tmp}/worlds"],
    "evaluate": [
        "evaluate",
        str(PAPER / "stack.yaml"),
        "--world",
        str(PAPER / "world.yaml"),
        "--trials",
        "3",
        "--max-steps",
        "20",
    ],
    "evolve": [
        "evolve",
        str(LAYERED / "seek.yaml"),
        "--layer",
        "seek",
        "--config",
        "{tmp}/tiny.yaml",
        "--out",
        "{tmp}/run",
        "--trials",
        "2",
        "--no-pictures",
        "--quiet",
    ],
}
PICTURES = {
    "run --png": [*RUN, "--png", "{tmp}/r.png"],
    "run --rrd": [*RUN, "--rrd", "{tmp}/r.rrd"],
    "scan --png": ["scan", str(PAPER / "world.yaml"), "--pose", "0.5", "1.0", "0", "--png", "{tmp}/s.png"],
    "plan -o": ["plan", str(PAPER / "world.yaml"), "-o", "{tmp}/p.png"],
    "graph -o .png": ["graph", str(ROOT / "examples" / "three_layers.yaml"), "-o", "{tmp}/g.png"],
    "worlds show": ["worlds", "show", str(ROOT / "examples" / "lab"), "-o", "{tmp}/w.png"],
}


def tiny_config(tmp: Path) -> None:
    """examples/layered/evolve_seek.yaml cut to 6 individuals and 2 generations."""
    text = (LAYERED / "evolve_seek.yaml").read_text()
    text = re.sub(r"population: \d+", "population: 6", text)
    text = re.sub(r"generations: \d+", "generations: 2", text)
    text = text.replace("world: open.yaml", f"world: {LAYERED / 'open.yaml'}")
    (tmp / "tiny.yaml").write_text(text)


@pytest.mark.slow  # a fresh interpreter per command, each loading the compiled kernels
@pytest.mark.parametrize("name", list(WITHOUT_PICTURES))
def test_sim_alone_runs_without_pictures(name, tmp_path):
    tiny_config(tmp_path)
    argv = [a.format(tmp=tmp_path) for a in WITHOUT_PICTURES[name]]
    res = without_viz(argv, tmp_path)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "Traceback" not in res.stderr
    assert not list(tmp_path.glob("*.png")) and not list(tmp_path.glob("*.rrd"))


@pytest.mark.parametrize("name", list(PICTURES))
def test_a_picture_without_viz_names_the_extra_first(name, tmp_path):
    argv = [a.format(tmp=tmp_path) for a in PICTURES[name]]
    res = without_viz(argv, tmp_path)
    assert res.returncode == 2, res.stderr[-3000:]
    assert "'viz' extra" in res.stderr and "subsume-afsm[viz]" in res.stderr and "Traceback" not in res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == []
