"""Headless rendering of committed scenes. CI runs this file under MUJOCO_GL=osmesa and MUJOCO_GL=egl."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

from helpers import committed_scene_dirs
from golden import GOLDEN, render_golden
from vlncl.sim.render import PanoramaRenderer, view_angles

pytestmark = pytest.mark.render
SCENES = committed_scene_dirs()


def test_backend_is_the_one_asked_for():
    assert os.environ.get("MUJOCO_GL") in ("egl", "osmesa"), "run the render tests with MUJOCO_GL=egl or osmesa"


@pytest.mark.parametrize("scene", SCENES, ids=[f"{d.parent.name}/{d.name}" for d in SCENES])
def test_panorama_is_a_lit_interior(scene):
    s = json.loads((scene / "scene.json").read_text())
    vp = next(v for v in s["viewpoints"] if "door" not in v)
    with PanoramaRenderer(scene / "scene.xml", 64) as r:
        views, _ = r.render_panorama(vp["position"])
    assert views.shape == (36, 64, 64, 3) and views.dtype == np.uint8
    gray = views.mean(-1)
    assert 60 < gray.mean() < 200, f"mean brightness {gray.mean():.0f}"
    assert (gray < 15).mean() < 0.05, "too dark: more than 5% near-black pixels"
    assert (gray > 250).mean() < 0.05, "washed out: more than 5% saturated pixels"
    assert views.std() > 15
    level = views[12:24].astype(float)
    diffs = [np.abs(level[i] - level[(i + 6) % 12]).mean() for i in range(12)]
    assert min(diffs) > 3, "opposite headings look the same"


def test_room_types_look_different():
    """Floor views (elevation -30) from rooms of different types differ in colour."""
    scene = SCENES[0]
    s = json.loads((scene / "scene.json").read_text())
    by_room = {}
    for v in s["viewpoints"]:
        if "door" not in v:
            by_room.setdefault(v["room"], v)
    types = {r["id"]: r["type"] for r in s["rooms"]}
    means = {}
    with PanoramaRenderer(scene / "scene.xml", 32) as r:
        for room, v in by_room.items():
            means[types[room]] = np.mean([r.render_view(v["position"], *view_angles(i))[0].reshape(-1, 3).mean(0) for i in range(12)], 0)
    keys = sorted(means)
    assert len(keys) >= 3
    assert min(np.abs(means[a] - means[b]).sum() for i, a in enumerate(keys) for b in keys[i + 1 :]) > 4


def test_golden_panorama():
    """Regenerate with: ``MUJOCO_GL=osmesa python tools/make_golden.py``."""
    import cv2

    golden = cv2.cvtColor(cv2.imread(str(GOLDEN)), cv2.COLOR_BGR2RGB).astype(int)
    grid = render_golden().astype(int)
    assert grid.shape == golden.shape
    diff = np.abs(grid - golden)
    assert diff.mean() < 3.0, f"mean abs difference {diff.mean():.2f}"
    assert (diff.max(-1) > 40).mean() < 0.02


def test_depth_matches_box_room(tmp_path):
    """In a 6 x 4 m box room, level depth towards a wall equals the analytic distance (within 2%)."""
    xml = tmp_path / "box.xml"
    walls = "".join(
        f'<geom type="box" pos="{x} {y} 1.5" size="{sx} {sy} 1.5" rgba=".8 .8 .8 1"/>'
        for x, y, sx, sy in [(0, 2.05, 3, 0.05), (0, -2.05, 3, 0.05), (3.05, 0, 0.05, 2), (-3.05, 0, 0.05, 2)]
    )
    xml.write_text(
        '<mujoco><visual><global offwidth="64" offheight="64"/><quality offsamples="0"/><map znear="0.01"/></visual>'
        f'<statistic extent="4" center="0 0 1.5"/><worldbody><light type="directional" dir="0 0 -1"/>{walls}</worldbody></mujoco>'
    )
    with PanoramaRenderer(xml, 64, depth=True) as r:
        cam = (1.0, 0.5, 1.5)
        _, d_north = r.render_view(cam, 0.0, 0.0)  # heading 0 looks along +y: wall at y = 2
        _, d_east = r.render_view(cam, np.pi / 2, 0.0)  # heading 90 looks along +x: wall at x = 3
    assert d_north[32, 32] == pytest.approx(2.0 - 0.5, rel=0.02)
    assert d_east[32, 32] == pytest.approx(3.0 - 1.0, rel=0.02)
