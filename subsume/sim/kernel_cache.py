"""Keep numba's on-disk kernel cache in step with this package's sources.

numba keys a cached kernel on the text of the file it is defined in, and nothing else. The
laser's kernel (in ``laser.py``) compiles in the ray caster of ``cast.py`` and the noise of
``noise.py``; the motion's, the contact code of ``contact.py``. After an edit or an upgrade
that changes only ``cast.py``, numba would load the laser kernel with the old caster in it.
So one stamp covers every source file here: when it changes, this package's cached kernels
are dropped and compile again (about 25 s, once).

The check runs once per process, when the first kernel is about to be needed
(:func:`ensure_current`, called where the simulator builds what its kernels read: the
segment grids, the laser, the motion, the roadmap), not on ``import subsume.sim``.
"""

from __future__ import annotations

import os
from hashlib import blake2b
from pathlib import Path

from subsume.atomic import atomic_write
from subsume.errors import UserError

__all__ = ["SOURCE_DIR", "STAMP", "cache_dirs", "drop_stale_kernels", "ensure_current", "sources_digest"]

SOURCE_DIR = Path(__file__).resolve().parent
STAMP = "subsume-kernels.stamp"  # the file, beside the cached kernels, holding the digest they were compiled from
_checked = False


def cache_dirs() -> list[Path]:
    """Where numba keeps this package's kernels: beside the sources, or under NUMBA_CACHE_DIR."""
    dirs = [SOURCE_DIR / "__pycache__"]
    user = os.environ.get("NUMBA_CACHE_DIR")
    if user:
        dirs.append(Path(user) / os.path.splitdrive(str(SOURCE_DIR))[1].lstrip(os.sep))
    return dirs


def sources_digest() -> str:
    """One digest of every source file of the package."""
    h = blake2b(digest_size=16)
    for p in sorted(SOURCE_DIR.glob("*.py")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()


def drop_stale_kernels() -> None:
    """Remove the package's cached kernels if any source changed since they were compiled."""
    digest = sources_digest()
    for d in cache_dirs():
        stamp = d / STAMP
        try:
            if stamp.read_text() == digest:
                continue
        except OSError:
            pass
        try:
            d.mkdir(parents=True, exist_ok=True)
            for f in list(d.glob("*.nbi")) + list(d.glob("*.nbc")):
                f.unlink(missing_ok=True)
            atomic_write(stamp, digest)
        except (OSError, UserError):
            pass  # a read-only install: numba then keeps its kernels elsewhere, per file as before


def ensure_current() -> None:
    """:func:`drop_stale_kernels`, the first time it is called in this process."""
    global _checked
    if not _checked:
        _checked = True
        drop_stale_kernels()
