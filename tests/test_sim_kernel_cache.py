"""numba's kernel cache follows every source of the simulator, not only a kernel's own file."""

import subprocess
import sys

from subsume.sim import kernel_cache as kc


def test_a_changed_source_drops_the_cached_kernels(tmp_path, monkeypatch):
    monkeypatch.setattr(kc, "cache_dirs", lambda: [tmp_path / "cache"])
    kc.drop_stale_kernels()  # first check: the stamp is written
    assert (tmp_path / "cache" / kc.STAMP).read_text() == kc.sources_digest()
    kernel = tmp_path / "cache" / "sensing.sense_rows-181.py311.nbi"
    kernel.write_bytes(b"compiled")
    (tmp_path / "cache" / "notes.pyc").write_bytes(b"python")
    kc.drop_stale_kernels()  # sources unchanged: the kernel stays
    assert kernel.exists()
    monkeypatch.setattr(kc, "sources_digest", lambda: "another cast.py")
    kc.drop_stale_kernels()  # a source changed: kernels go, the rest stays
    assert not kernel.exists() and (tmp_path / "cache" / "notes.pyc").exists()
    assert (tmp_path / "cache" / kc.STAMP).read_text() == "another cast.py"


def test_the_digest_covers_every_source_of_the_package():
    names = {p.name for p in kc.SOURCE_DIR.glob("*.py")}
    assert {"cast.py", "laser.py", "noise.py", "contact.py", "motion.py"} <= names
    assert len(kc.sources_digest()) == 32


def test_the_check_runs_once_when_a_kernel_is_first_needed_not_on_import():
    code = """
import subsume.sim.kernel_cache as kc
calls = []
kc.drop_stale_kernels = lambda: calls.append(1)
import subsume.sim.episodes, subsume.sim.planning, subsume.sim.baselines
assert calls == [], "checked on import"
import numpy as np
from subsume.sim.geometry import segment_grid
segment_grid(np.array([[0.0, 0.0, 1.0, 1.0]]))
segment_grid(np.array([[0.0, 0.0, 2.0, 1.0]]))
kc.ensure_current()
assert calls == [1], calls
"""
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
