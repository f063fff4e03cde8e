"""Scene sets are versioned data: the same seed gives the same bytes, and the committed set matches the generator.

If ``test_committed_tiny_matches_generator`` fails after a change to the
generator, the change alters the tiny set: bump its version in
``vlncl/scenes/sets.py`` (``tiny-v2`` -> ``tiny-v3``) and regenerate it with
``vlncl build-scenes --set tiny --out assets/scenes/tiny``.

Older versions stay buildable: ``tiny-v1`` is rebuilt and checked file by file against the
SHA-256 sums of the set as it was committed (``tests/golden/tiny-v1.sha256``).
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from vlncl.scenes import build_set

GOLDEN = Path(__file__).resolve().parents[1] / "golden"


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



def test_a_rewritten_mesh_is_compiled_fresh(tmp_path):
    # A house rebuilt after a failed furniture attempt rewrites its meshes under the same names within
    # milliseconds; MuJoCo's process-wide asset cache used to hand back the old ones, so a house's
    # viewpoints depended on what the process had built before. compile_with_warnings clears it.
    from vlncl.scenes.mjcf import compile_with_warnings

    (tmp_path / "meshes").mkdir()
    (tmp_path / "scene.xml").write_text('<mujoco><compiler meshdir="meshes"/><asset><mesh name="m" file="m.obj"/>'
                                        '</asset><worldbody><geom type="mesh" mesh="m"/></worldbody></mujoco>')
    faces = "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n"
    sizes = []
    for s in (1.0, 2.0, 3.0):
        verts = "".join(f"v {x} {y} {z}\n" for x in (0, s) for y in (0, s) for z in (0, s))
        (tmp_path / "meshes" / "m.obj").write_text(verts + faces)
        model, warns = compile_with_warnings(tmp_path / "scene.xml")
        assert warns == []
        sizes.append(round(float(model.mesh_vert.max() - model.mesh_vert.min()), 3))
    assert sizes == [1.0, 2.0, 3.0]


def test_tiny_v1_still_builds_byte_identical(tmp_path):
    """Generator 1 is kept: tiny-v1 rebuilds to the bytes it had when it was the committed tiny set."""
    d = build_set("tiny-v1", tmp_path / "v1", progress=False)
    want = dict(reversed(line.split("  ", 1)) for line in (GOLDEN / "tiny-v1.sha256").read_text().splitlines())
    got = {str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest()
           for p in sorted(d.rglob("*")) if p.is_file() and p.name != "scene_set.json"}
    assert got.keys() == want.keys()
    assert [k for k in got if got[k] != want[k]] == []
