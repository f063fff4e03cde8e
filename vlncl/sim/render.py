"""Off-screen rendering of Matterport-style discretized views with MuJoCo.

The 36 views of a viewpoint are 12 headings x 3 elevations, 30 degrees apart:
view ``i`` has heading ``(i % 12) * 30`` degrees and elevation
``(i // 12 - 1) * 30`` degrees, so views 0-11 look down, 12-23 level and 24-35
up, and view 0 looks at heading 0, elevation -30 degrees. Heading is measured
clockwise from +y with z up (Matterport3DSimulator's convention): heading 0
looks along +y and heading 90 along +x.

Backends: ``MUJOCO_GL`` is honoured when set. Otherwise EGL is tried first and
OSMesa second, and the choice is logged. A GL context is current on one thread
only, so use one renderer per process for parallel work, and close it.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np

from ..errors import DependencyNotInstalled, VlnclError

log = logging.getLogger(__name__)

N_HEADINGS, N_ELEVATIONS, N_VIEWS = 12, 3, 36
ANGLE_STEP = np.pi / 6

_GL_HELP = {
    "egl": "Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri (or an NVIDIA driver on a GPU)",
    "osmesa": "Debian/Ubuntu: apt-get install libosmesa6",
}


def view_angles(index: int) -> tuple[float, float]:
    """(heading, elevation) in radians of discretized view ``index`` (0-35)."""
    if not 0 <= index < N_VIEWS:
        raise ValueError(f"view index must be in [0, {N_VIEWS}), got {index}")
    return (index % N_HEADINGS) * ANGLE_STEP, (index // N_HEADINGS - 1) * ANGLE_STEP


def camera_axes(heading: float, elevation: float) -> tuple[np.ndarray, np.ndarray]:
    """Forward and up unit vectors for a heading (clockwise from +y) and an elevation (up positive)."""
    ch, sh, ce, se = np.cos(heading), np.sin(heading), np.cos(elevation), np.sin(elevation)
    forward = np.array([sh * ce, ch * ce, se])
    up = np.array([-sh * se, -ch * se, ce])
    return forward, up


def _try_backend(name: str) -> bool:
    """Whether a GL context can be created with backend ``name`` (checked in a subprocess)."""
    import subprocess
    import sys

    code = (
        "import mujoco\n"
        "m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size=\".1\"/></worldbody></mujoco>')\n"
        "r = mujoco.Renderer(m, 8, 8); r.render(); r.close()\n"
    )
    env = {**os.environ, "MUJOCO_GL": name, "PYOPENGL_PLATFORM": name}
    try:
        return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, timeout=60).returncode == 0
    except (subprocess.TimeoutExpired, OSError):
        return False


def select_backend() -> str:
    """Pick the GL backend: ``MUJOCO_GL`` as given, else EGL where it works, else OSMesa.

    Must run before ``mujoco`` creates its first context. Raises
    :class:`DependencyNotInstalled` with the packages to install when neither works.
    """
    chosen = os.environ.get("MUJOCO_GL")
    if chosen:
        log.info("rendering with MUJOCO_GL=%s (from the environment)", chosen)
        return chosen
    for name in ("egl", "osmesa"):
        if _try_backend(name):
            os.environ["MUJOCO_GL"] = name
            os.environ.setdefault("PYOPENGL_PLATFORM", name)
            log.info("rendering with MUJOCO_GL=%s (auto-selected)", name)
            return name
    raise DependencyNotInstalled(
        "no headless GL backend works: install one of them, then set MUJOCO_GL=egl or MUJOCO_GL=osmesa. "
        + "; ".join(f"{k}: {v}" for k, v in _GL_HELP.items())
    )


class PanoramaRenderer:
    """Renders the 36 discretized views (RGB uint8 and depth float32 metres) of points in one scene."""

    def __init__(self, scene_xml: str | Path, resolution: int = 128, vfov: float = 60.0, depth: bool = False):
        backend = select_backend()
        import mujoco

        self._mj = mujoco
        scene_xml = Path(scene_xml)
        if not scene_xml.is_file():
            raise VlnclError(f"{scene_xml}: scene.xml not found")
        self.model = mujoco.MjModel.from_xml_path(str(scene_xml))
        gl = self.model.vis.global_
        if resolution > min(gl.offwidth, gl.offheight):
            raise VlnclError(f"resolution {resolution} exceeds the scene's offscreen buffer ({gl.offwidth} px)")
        gl.fovy = float(vfov)
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)
        self.resolution, self.vfov, self.want_depth = resolution, vfov, depth
        try:
            self._rgb = mujoco.Renderer(self.model, resolution, resolution)
            self._depth = None
            if depth:
                self._depth = mujoco.Renderer(self.model, resolution, resolution)
                self._depth.enable_depth_rendering()
        except Exception as e:  # context creation failures come as several exception types
            raise DependencyNotInstalled(
                f"could not create a MUJOCO_GL={backend} context ({e}). {_GL_HELP.get(backend, '')}"
            ) from None
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FREE

    def _aim(self, r, pos, forward, up) -> None:
        r.update_scene(self.data, camera=self._cam)
        for c in r.scene.camera:
            c.pos[:] = pos
            c.forward[:] = forward
            c.up[:] = up

    def render_view(self, position, heading: float, elevation: float):
        """One view from ``position`` (camera x, y, z): (H, W, 3) uint8 RGB and, if enabled, (H, W) float32 depth."""
        fwd, up = camera_axes(heading, elevation)
        pos = np.asarray(position, float)
        self._aim(self._rgb, pos, fwd, up)
        rgb = self._rgb.render().copy()
        depth = None
        if self._depth is not None:
            self._aim(self._depth, pos, fwd, up)
            depth = self._depth.render().astype(np.float32)
        return rgb, depth

    def render_panorama(self, position):
        """All 36 views: (36, H, W, 3) uint8 RGB, and (36, H, W) float32 depth or None."""
        rgbs, depths = [], []
        for i in range(N_VIEWS):
            rgb, depth = self.render_view(position, *view_angles(i))
            rgbs.append(rgb)
            depths.append(depth)
        return np.stack(rgbs), (np.stack(depths) if self._depth is not None else None)

    def close(self) -> None:
        for r in (getattr(self, "_rgb", None), getattr(self, "_depth", None)):
            if r is not None:
                r.close()
        self._rgb = self._depth = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
