"""numba's kernel cache follows every source of the simulator, not only a kernel's own file."""

from subsume.sim import _kernel_cache as kc


def test_a_changed_source_drops_the_cached_kernels(tmp_path, monkeypatch):
    monkeypatch.setattr(kc, "_cache_dirs", lambda: [tmp_path / "cache"])
    kc.drop_stale_kernels()  # first import: the stamp is written
    assert (tmp_path / "cache" / kc._STAMP).read_text() == kc.sources_digest()
    kernel = tmp_path / "cache" / "laser._sense_rows-181.py311.nbi"
    kernel.write_bytes(b"compiled")
    (tmp_path / "cache" / "notes.pyc").write_bytes(b"python")
    kc.drop_stale_kernels()  # sources unchanged: the kernel stays
    assert kernel.exists()
    monkeypatch.setattr(kc, "sources_digest", lambda: "another cast.py")
    kc.drop_stale_kernels()  # a source changed: kernels go, the rest stays
    assert not kernel.exists() and (tmp_path / "cache" / "notes.pyc").exists()
    assert (tmp_path / "cache" / kc._STAMP).read_text() == "another cast.py"


def test_the_digest_covers_every_source_of_the_package():
    names = {p.name for p in kc._HERE.glob("*.py")}
    assert {"cast.py", "laser.py", "noise.py", "contact.py", "motion.py"} <= names
    assert len(kc.sources_digest()) == 32
