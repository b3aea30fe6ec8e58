"""Output paths a command may write, and directories a command owns.

The rules (nothing a user has is overwritten without their say, and nothing is written
that was not asked for):

* a command may replace a file it was explicitly told to write;
* it never writes two outputs to one path (:func:`check_outputs`);
* a directory it writes many files into (``hdl -o DIR``) holds a manifest of what it
  wrote: the next run replaces and removes only those files, and refuses a directory
  holding files it did not write unless told ``--force`` (:class:`OwnedDir`);
* a set of files is staged next to its place and moved in only when all are written,
  so a failure leaves the old set (:meth:`OwnedDir.publish`).
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from subsume.atomic import atomic_write
from subsume.errors import UserError, missing_extras

__all__ = ["MANIFEST", "OwnedDir", "check_outputs", "output_file", "require_viz"]

MANIFEST = ".subsume-manifest.json"
_STAGING = ".subsume-staging-"


def check_outputs(**paths: str | os.PathLike | None) -> None:
    """Refuse two options naming one file, or an output that is a directory; ``None`` entries are skipped."""
    seen: dict[str, str] = {}
    for option, path in paths.items():
        if path is None:
            continue
        p = Path(path)
        flag = "--" + option.replace("_", "-")
        if p.is_dir():
            raise UserError(f"{flag} {p}: is a directory; give a file name")
        key = os.path.realpath(p)
        if key in seen:
            raise UserError(f"{flag} and {seen[key]} name one file ({p}): give each output its own path")
        seen[key] = flag


def require_viz(option: str) -> None:
    """Refuse a picture or a recording (named by ``option``) before any work when ``[viz]`` is not installed."""
    if missing_extras(["viz"]):
        raise UserError(f"{option} needs the 'viz' extra (matplotlib, rerun-sdk): pip install 'subsume-afsm[viz]'")


def output_file(path: str | os.PathLike, option: str = "-o") -> Path:
    """A file path a user typed for a command to write: not a directory, in a directory that exists.

    Refused before any work is done; a missing directory is not created (a typo such as
    ``/nonexistent/dir/x.png`` must not make folders at the filesystem root).
    """
    p = Path(path)
    if p.is_dir():
        raise UserError(f"{option} {p}: is a directory; give a file name")
    parent = p.parent
    if not parent.is_dir():
        raise UserError(
            f"{option} {p}: the directory {parent} does not exist"
            if not parent.exists()
            else f"{option} {p}: {parent} is not a directory"
        )
    return p


class OwnedDir:
    """A directory of files one command writes as a set, with a manifest of them.

    ``command`` names the writer in the manifest and in messages. Paths inside are
    relative POSIX paths; ``dirs`` are whole subdirectories the command owns (such as a
    simulator's work folder).
    """

    def __init__(self, path: str | os.PathLike, command: str):
        self.path = Path(path)
        self.command = command

    @property
    def manifest_path(self) -> Path:
        return self.path / MANIFEST

    def owned(self) -> tuple[set[str], set[str]]:
        """(files, dirs) the last run recorded; empty when there is no manifest."""
        try:
            data = json.loads(self.manifest_path.read_text(encoding="utf-8"))
            return set(data.get("files", [])), set(data.get("dirs", []))
        except (OSError, ValueError, AttributeError):
            return set(), set()

    def foreign(self) -> list[str]:
        """Files in the directory that no earlier run of this command wrote."""
        if not self.path.exists():
            return []
        files, dirs = self.owned()
        out = []
        for root, subdirs, names in os.walk(self.path):
            rel_root = Path(root).relative_to(self.path)
            subdirs[:] = [
                d
                for d in subdirs
                if (rel_root / d).as_posix() not in dirs and not (rel_root == Path(".") and d.startswith(_STAGING))
            ]
            for name in names:
                rel = (rel_root / name).as_posix()
                if rel not in files and rel != MANIFEST:
                    out.append(rel)
        return sorted(out)

    def claim(self, force: bool = False, option: str = "-o") -> None:
        """Check the directory may be written; ``force`` writes beside files of others (they stay)."""
        if self.path.exists() and not self.path.is_dir():
            raise UserError(f"{option} {self.path}: is a file; {self.command} writes a directory of files there")
        others = self.foreign()
        if others and not force:
            shown = ", ".join(others[:3]) + (f" and {len(others) - 3} more" if len(others) > 3 else "")
            raise UserError(
                f"{option} {self.path}: the directory holds files {self.command} did not write ({shown}); "
                "give an empty or new directory, or pass --force to write beside them"
            )
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UserError(f"{option} {self.path}: cannot create the directory: {exc.strerror or exc}") from None
        for stale in self.path.glob(_STAGING + "*"):
            shutil.rmtree(stale, ignore_errors=True)  # left by a killed run: never published

    @contextmanager
    def staging(self) -> Iterator[Path]:
        """A fresh folder inside the directory to write the new set into; removed on exit."""
        stage = Path(tempfile.mkdtemp(dir=self.path, prefix=_STAGING))
        try:
            yield stage
        finally:
            shutil.rmtree(stage, ignore_errors=True)

    def publish(self, stage: Path, keep_dirs: set[str] | None = None) -> list[Path]:
        """Move every file of ``stage`` into place, remove the last run's files not in the new set,
        and write the manifest. Returns the published paths."""
        old_files, old_dirs = self.owned()
        new = sorted(p.relative_to(stage).as_posix() for p in stage.rglob("*") if p.is_file())
        for rel in new:
            target = self.path / rel
            if target.is_dir():
                raise UserError(f"{target}: is a directory; {self.command} needs to write a file there")
        out = []
        for rel in new:
            target = self.path / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            os.replace(stage / rel, target)
            out.append(target)
        for rel in sorted(old_files - set(new)):
            (self.path / rel).unlink(missing_ok=True)
            _prune_empty(self.path / rel, self.path)
        dirs = {d for d in (old_dirs | (keep_dirs or set())) if (self.path / d).is_dir()}
        atomic_write(
            self.manifest_path,
            json.dumps({"command": self.command, "files": new, "dirs": sorted(dirs)}, indent=1) + "\n",
        )
        return out


def _prune_empty(path: Path, top: Path) -> None:
    parent = path.parent
    while parent != top and top in parent.parents:
        try:
            parent.rmdir()
        except OSError:
            return
        parent = parent.parent
