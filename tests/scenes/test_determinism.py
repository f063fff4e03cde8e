"""Scene sets are versioned data: the same seed gives the same bytes, and the committed set matches the generator.

If ``test_committed_tiny_matches_generator`` fails after a change to the
generator, the change alters the tiny set: bump its version in
``vlncl/scenes/sets.py`` (``tiny-v1`` -> ``tiny-v2``) and regenerate it with
``vlncl build-scenes --set tiny --out assets/scenes/tiny``.
"""

from __future__ import annotations

from pathlib import Path

from vlncl.scenes import build_set


def _tree(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_same_seed_same_bytes(tmp_path):
    a = _tree(build_set("tiny", tmp_path / "a", progress=False))
    b = _tree(build_set("tiny", tmp_path / "b", progress=False))
    assert a.keys() == b.keys() and len(a) > 50
    assert [k for k in a if a[k] != b[k]] == []


def test_committed_tiny_matches_generator(tmp_path, tiny_dir):
    built = _tree(build_set("tiny", tmp_path / "t", progress=False))
    committed = _tree(tiny_dir)
    assert built.keys() == committed.keys()
    assert [k for k in built if built[k] != committed[k]] == []


def test_other_seed_other_houses(tmp_path):
    a = build_set("tiny", tmp_path / "a", progress=False)
    b = build_set("tiny", tmp_path / "b", seed=7, progress=False)
    assert (a / "tiny00" / "scene.json").read_bytes() != (b / "tiny00" / "scene.json").read_bytes()


def test_rebuild_skips_done_scenes_and_refuses_other_seed(tmp_path):
    import pytest

    from vlncl.errors import VlnclError

    d = build_set("tiny", tmp_path / "s", progress=False)
    before = {p: p.stat().st_mtime_ns for p in d.rglob("scene.json")}
    build_set("tiny", d, progress=False)
    assert {p: p.stat().st_mtime_ns for p in d.rglob("scene.json")} == before
    with pytest.raises(VlnclError, match="seed"):
        build_set("tiny", d, seed=3, progress=False)
