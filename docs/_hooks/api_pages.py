"""MkDocs hook: the API reference pages, one per part of the package, generated at build time.

Each page lists every public module of its part (found on disk, so a module added or moved
is documented without editing the site) as a mkdocstrings ``::: module`` block.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parents[2]
# page -> (title, packages whose modules it lists, modules it leaves to another page)
PAGES = {
    "api/core.md": (
        "The core",
        ["subsume"],
        [
            "subsume.sim",
            "subsume.gym",
            "subsume.viz",
            "subsume.cli",
            "subsume.genetics",
            "subsume.hdl",
            "subsume.firmware",
            "subsume.data",
        ],
    ),
    "api/sim.md": ("The simulator", ["subsume.sim"], []),
    "api/genetics.md": ("Evolution", ["subsume.genetics"], []),
    "api/hdl.md": ("Hardware and the sequential baseline", ["subsume.hdl", "subsume.firmware"], []),
    "api/gym.md": ("Gymnasium environments", ["subsume.gym"], []),
    "api/viz.md": ("Pictures and recordings", ["subsume.viz"], []),
    "api/cli.md": ("The command line", ["subsume.cli"], []),
}


def modules(package: str, skip: list[str]) -> list[str]:
    """The public modules of ``package`` (its own ``__init__`` first), without those under ``skip``."""
    base = ROOT.joinpath(*package.split("."))
    found = [package]
    for path in sorted(base.rglob("*.py")):
        rel = path.relative_to(ROOT).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        name = ".".join(parts)
        if name == package or any(p.startswith("_") for p in parts) or "__pycache__" in parts:
            continue
        if any(name == s or name.startswith(s + ".") for s in skip):
            continue
        found.append(name)
    return found


def on_files(files: Files, config: Any) -> Files:
    for page, (title, packages, skip) in PAGES.items():
        text = [f"# {title}", ""]
        for package in packages:
            for name in modules(package, skip):
                text += [f"::: {name}", ""]
        files.append(File.generated(config, page, content="\n".join(text)))
    return files
