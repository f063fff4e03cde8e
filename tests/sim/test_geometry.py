"""Camera conventions: Matterport's heading (clockwise from +y) and view order, checked with coloured cubes."""

from __future__ import annotations

import numpy as np
import pytest

from vlncl.sim.render import PanoramaRenderer, camera_axes, view_angles

pytestmark = pytest.mark.render


def test_view_angles_follow_matterport_order():
    assert view_angles(0) == (0.0, -np.pi / 6)
    assert view_angles(12) == (0.0, 0.0)
    assert view_angles(15) == pytest.approx((np.pi / 2, 0.0))
    assert view_angles(35) == pytest.approx((11 * np.pi / 6, np.pi / 6))
    f, up = camera_axes(np.pi / 2, 0.0)
    assert f == pytest.approx([1, 0, 0]) and up == pytest.approx([0, 0, 1])


def test_cubes_at_plus_y_and_plus_x_land_in_views_12_and_15(tmp_path):
    xml = tmp_path / "cubes.xml"
    xml.write_text(
        '<mujoco><visual><global offwidth="64" offheight="64"/><quality offsamples="0"/>'
        '<headlight ambient="1 1 1" diffuse="0 0 0"/></visual><statistic extent="5" center="0 0 1.5"/><worldbody>'
        '<geom type="box" pos="0 4 1.5" size=".4 .4 .4" rgba="1 0 0 1"/>'
        '<geom type="box" pos="4 0 1.5" size=".4 .4 .4" rgba="0 1 0 1"/></worldbody></mujoco>'
    )
    with PanoramaRenderer(xml, 64) as r:
        views, _ = r.render_panorama((0.0, 0.0, 1.5))
    centre = views[:, 28:36, 28:36].reshape(36, -1, 3).mean(1)
    red = np.nonzero((centre[:, 0] > 150) & (centre[:, 1] < 80))[0]
    green = np.nonzero((centre[:, 1] > 150) & (centre[:, 0] < 80))[0]
    assert list(red) == [12] and list(green) == [15]
