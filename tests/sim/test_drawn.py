"""Every mesh is drawn: renders agree with ray casts against every geom group (run under OSMesa and EGL)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from helpers import committed_scene_dirs
from vlncl.sim.render import PanoramaRenderer, camera_axes, view_angles

pytestmark = pytest.mark.render
SCENES = committed_scene_dirs()
RES, STRIDE = 32, 4  # ray-cast every 4th pixel of 32 px views: 64 rays a view


def _pixel_rays(forward, up, vfov):
    """Unnormalised ray directions through pixel centres (rows top to bottom), with forward component 1."""
    t = np.tan(np.radians(vfov) / 2)
    c = ((np.arange(RES) + 0.5) / RES * 2 - 1) * t
    right = np.cross(forward, up)
    return {(i, j): forward + c[j] * right - c[i] * up for i in range(0, RES, STRIDE) for j in range(0, RES, STRIDE)}


def _compare(scene):
    """Render depth and segmentation of every view, ray-cast sampled pixels; return what disagrees."""
    import mujoco

    s = json.loads((scene / "scene.json").read_text())
    gid = np.zeros(1, np.int32)
    n = same_geom = depth_ok = n_opaque = 0
    hit, drawn = set(), set()
    with PanoramaRenderer(scene / "scene.xml", RES, depth=True) as r:
        m, d = r.model, r.data
        # Translucent geoms (shower glass, bath water) are drawn without writing depth: skip them in the depth check.
        opaque = m.mat_rgba[m.geom_matid, 3] >= 1.0
        for v in s["viewpoints"]:
            p = np.asarray(v["position"], float)
            for k in range(36):
                h, e = view_angles(k)
                f, u = camera_axes(h, e)
                _, depth = r.render_view(p, h, e)
                seg = r.render_segmentation(p, h, e)
                drawn |= set(np.unique(seg[seg >= 0]).tolist())
                for (i, j), vec in _pixel_rays(f, u, r.vfov).items():
                    x = mujoco.mj_ray(m, d, p, vec, None, 1, -1, gid)  # x in units of vec = z-depth
                    assert x >= 0, f"{scene.name}: a ray from {v['id']} escapes the house"
                    n += 1
                    hit.add(int(gid[0]))
                    same_geom += int(seg[i, j] == gid[0])
                    if opaque[gid[0]]:
                        n_opaque += 1
                        depth_ok += int(abs(depth[i, j] - x) <= 0.01 + 0.01 * x)
        groups = {int(m.geom_group[g]) for g in range(m.ngeom)}
        hit_groups = {int(m.geom_group[g]) for g in hit}
        missing = sorted(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in hit - drawn)
    return missing, same_geom / n, depth_ok / n_opaque, groups, hit_groups


@pytest.mark.parametrize("scene", SCENES, ids=[d.name for d in SCENES])
def test_renders_match_ray_casts(scene):
    """At sampled pixels of every view of every viewpoint, the rendered depth and geom equal mj_ray's hit.

    The ray cast considers every geom group, so a mesh the renderer leaves out (say, a group that
    MjvOption hides by default) shows up as ray hits that no render contains.
    """
    missing, same_geom, depth_ok, groups, hit_groups = _compare(scene)
    assert not missing, f"{scene.name}: hit by rays but never rendered: {missing[:5]}"
    assert same_geom > 0.995, f"{scene.name}: rendered geom = ray-cast geom at {same_geom:.3f} of pixels"
    assert depth_ok > 0.99, f"{scene.name}: rendered depth = ray-cast depth at {depth_ok:.3f} of pixels"
    assert hit_groups == groups, f"{scene.name}: the sample hit groups {hit_groups}, the scene has {groups}"


def test_the_check_finds_a_hidden_group(monkeypatch):
    """The check above can fail: a renderer with MuJoCo's default options (groups 0-2) leaves the rugs out."""
    import mujoco

    import vlncl.sim.render as render

    scene = next(d for d in SCENES if any(o["category"] == "rug" for o in json.loads((d / "scene.json").read_text())["objects"]))
    monkeypatch.setattr(render, "visual_options", mujoco.MjvOption)
    missing, *_ = _compare(scene)
    assert missing and all("_rug_" in g for g in missing), missing


@pytest.mark.parametrize("scene", SCENES, ids=[d.name for d in SCENES])
def test_no_pixel_sees_out_of_the_house(scene):
    """Floors reach under the walls: at 128 px no pixel of any view shows the empty background.

    Floors that stopped at the walls' inner face left about 60 such pinholes in the 40 M pixels of
    the tiny-v1 set, at floor/wall seams.
    """
    s = json.loads((scene / "scene.json").read_text())
    holes = 0
    with PanoramaRenderer(scene / "scene.xml", 128) as r:
        for v in s["viewpoints"]:
            for k in range(36):
                holes += int((r.render_segmentation(v["position"], *view_angles(k)) < 0).sum())
    assert holes == 0, f"{scene.name}: {holes} background pixels"
