"""Appearance conditions: what the renderer changes about a scene's look while the task stays the same.

A condition is a deterministic change made at render time: to the scene's MJCF spec before it is
compiled (lights), to the compiled model (materials), to the camera (height, field of view), or to
the rendered pixels (a sensor's noise, blur and compression). The scene folder, its navigation
graph and its episodes are never touched, so one benchmark can be seen under every condition.

Each condition has a version, recorded with the condition's name in every feature store made
under it; a change to what a condition draws bumps its version, so old features are not mixed
with new ones.

=================  ========  =====================================================================
name               kind      what changes
=================  ========  =====================================================================
default            -         nothing: the scene as built
dim                lighting  every light at 35% (dusk with the lights off)
night              lighting  the daylight off; warm lamps at the scene's lamps and room ceilings
warm-sun           lighting  one low directional sun with an orange cast, weak fill
cold-fluorescent   lighting  bright bluish-white ambient light, flat and cold
refinished         material  wall and floor finishes and furniture colours drawn again from a seed
robot-low          camera    the camera 0.6 m above the floor (a small robot), not 1.5 m
wide-fov           camera    90 degree vertical field of view, not 60
noisy              sensor    Gaussian noise, blur and JPEG artefacts of a cheap camera
=================  ========  =====================================================================
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import VlnclError

CONDITIONS: dict[str, "Condition"] = {}

MAX_GL_LIGHTS = 8  # MuJoCo's OpenGL renderer draws the first 8 lights of a scene (measured: a 9th changes nothing)


@dataclass(frozen=True)
class Condition:
    """One appearance condition (see the module docstring). Build with :func:`register`."""

    name: str
    version: int
    kind: str
    description: str
    edit_spec: Callable | None = None  # (spec, scene dict, rng) -> None, before compiling
    edit_model: Callable | None = None  # (model, scene dict, rng) -> None, after compiling
    camera_height: float | None = None  # metres above the floor; None keeps the scene's
    vfov: float | None = None  # degrees; None keeps the caller's
    post: Callable | None = None  # (rgb (H, W, 3) uint8, rng) -> uint8 image, per view
    params: dict = field(default_factory=dict)

    @property
    def changes_geometry(self) -> bool:
        """Whether the compiled model differs from the scene's (so the renderer compiles a spec)."""
        return self.edit_spec is not None or self.edit_model is not None

    def seed(self, scene_id: str) -> int:
        """A seed for this condition in this scene (stable across runs, machines and Python versions)."""
        h = hashlib.sha256(f"{self.name}|{self.version}|{scene_id}".encode()).digest()
        return int.from_bytes(h[:8], "little")

    def describe(self) -> dict:
        """What a feature store records of the condition."""
        return {"condition": self.name, "condition_version": self.version}


def register(c: Condition) -> Condition:
    if c.name in CONDITIONS:
        raise RuntimeError(f"condition {c.name!r} registered twice")
    CONDITIONS[c.name] = c
    return c


def condition_names() -> list[str]:
    return list(CONDITIONS)


def get_condition(name: str | Condition | None) -> Condition:
    """A condition by name (``None`` is ``default``); an unknown name is an error listing the known ones."""
    if isinstance(name, Condition):
        return name
    if name is None:
        name = "default"
    if name not in CONDITIONS:
        raise VlnclError(f"unknown condition {name!r}; known conditions: {', '.join(CONDITIONS)}")
    return CONDITIONS[name]


# --------------------------------------------------------------------------- lighting


def _scale_lights(spec, ambient: float, diffuse: float, light: float) -> None:
    hl = spec.visual.headlight
    hl.ambient = np.asarray(hl.ambient) * ambient
    hl.diffuse = np.asarray(hl.diffuse) * diffuse
    for lt in spec.lights:
        lt.diffuse = np.asarray(lt.diffuse) * light


def _dim(spec, scene, rng) -> None:
    _scale_lights(spec, 0.35, 0.35, 0.35)


def _lamp_spots(scene: dict, n: int) -> list[np.ndarray]:
    """Where the lamps of a night scene hang: at each lamp, then the centres of the largest rooms without one."""
    spots = []
    lit_rooms = set()
    for o in scene.get("objects", []):
        if o["category"] == "lamp":
            top = o["bbox"]["max"][2] if "bbox" in o else o["position"][2] + 0.5
            spots.append(np.array([o["position"][0], o["position"][1], top + 0.05]))
            lit_rooms.add(o.get("room"))
    rooms = sorted((r for r in scene.get("rooms", []) if r["id"] not in lit_rooms),
                   key=lambda r: -_area(r["polygon"]))
    floor = float(scene.get("floor_z", 0.0))
    for r in rooms:
        c = np.mean(np.asarray(r["polygon"], float), axis=0)
        spots.append(np.array([c[0], c[1], floor + 2.3]))
    return spots[:n]


def _area(poly) -> float:
    p = np.asarray(poly, float)
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1))))


WARM = np.array([1.0, 0.72, 0.42])


def _replace_lights(spec, ambient, diffuse) -> None:
    """Turn the scene's own lights off and set the headlight (a condition then adds the lights it brings)."""
    hl = spec.visual.headlight
    hl.ambient = np.array(ambient)
    hl.diffuse = np.array(diffuse)
    for lt in spec.lights:
        lt.active = False


def _night(spec, scene, rng) -> None:
    import mujoco

    _replace_lights(spec, [0.10, 0.085, 0.07], [0.05, 0.045, 0.04])
    for pos in _lamp_spots(scene, MAX_GL_LIGHTS - 1):  # the headlight is one of the 8
        # A spot lighting the hemisphere below it: MuJoCo's OpenGL renderer draws spot and directional
        # lights only (a light of type 'point' changed no pixel when measured).
        lt = spec.worldbody.add_light()
        lt.type = mujoco.mjtLightType.mjLIGHT_SPOT
        lt.pos = pos
        lt.dir = np.array([0.0, 0.0, -1.0])
        lt.cutoff = 90.0
        lt.exponent = 0.0
        lt.diffuse = WARM * 0.9
        lt.specular = np.zeros(3)
        lt.attenuation = np.array([1.0, 0.0, 0.06])  # half the light at 4 m
        lt.castshadow = False


def _warm_sun(spec, scene, rng) -> None:
    import mujoco

    _replace_lights(spec, [0.36, 0.30, 0.22], [0.16, 0.12, 0.08])
    sun = spec.worldbody.add_light()
    sun.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    d = np.array([-0.85, -0.35, -0.26])  # 15 degrees above the horizon
    sun.dir = d / np.linalg.norm(d)
    sun.diffuse = np.array([0.95, 0.62, 0.30])
    sun.specular = np.array([0.1, 0.06, 0.03])
    sun.castshadow = False


def _cold_fluorescent(spec, scene, rng) -> None:
    hl = spec.visual.headlight
    hl.ambient = np.array([0.52, 0.58, 0.66])
    hl.diffuse = np.array([0.22, 0.25, 0.30])
    hl.specular = np.array([0.15, 0.16, 0.18])
    for lt in spec.lights:
        lt.diffuse = np.asarray(lt.diffuse) * np.array([0.55, 0.62, 0.75])


# --------------------------------------------------------------------------- materials


def _refinished(model, scene, rng) -> None:
    """New finishes: walls and floors get other tints and swap floor textures; furniture gets other colours."""
    import colorsys

    import mujoco

    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_MATERIAL, i) or "" for i in range(model.nmat)]
    floors = [i for i, n in enumerate(names) if n.startswith("mat_floor")]
    textured = [i for i in floors if model.mat_texid[i].max() >= 0]
    if len(textured) > 1:  # the floors trade textures among themselves
        perm = rng.permutation(len(textured))
        old = model.mat_texid[textured].copy()
        model.mat_texid[textured] = old[perm]
    for i, n in enumerate(names):
        rgba = model.mat_rgba[i]
        if n.startswith(("mat_wall", "mat_floor")):
            if model.mat_texid[i].max() >= 0:  # a textured finish: tint it
                tint = np.array(colorsys.hsv_to_rgb(rng.uniform(0, 1), rng.uniform(0.15, 0.4), rng.uniform(0.75, 1.0)))
            else:  # a painted one: a new paint
                tint = np.array(colorsys.hsv_to_rgb(rng.uniform(0, 1), rng.uniform(0.1, 0.45), rng.uniform(0.55, 0.92)))
            rgba[:3] = tint
        elif n.startswith("mat_o") and model.mat_emission[i] == 0:  # furniture (not screens or shades that glow):
            # turn its hue, keep how light or dark it is
            h, s, v = colorsys.rgb_to_hsv(*np.clip(rgba[:3], 0, 1))
            h = (h + rng.uniform(0.2, 0.8)) % 1.0
            s = float(np.clip(s + rng.uniform(-0.15, 0.25), 0, 1))
            rgba[:3] = colorsys.hsv_to_rgb(h, s, v)


# --------------------------------------------------------------------------- sensor


def _noisy(rgb: np.ndarray, rng) -> np.ndarray:
    """A cheap camera: blur (sigma 0.8 px at 128 px, scaled), Gaussian noise (sigma 7 of 255), JPEG quality 30."""
    import cv2

    scale = rgb.shape[0] / 128.0
    img = cv2.GaussianBlur(rgb, (0, 0), sigmaX=0.8 * scale)
    img = np.clip(img.astype(np.float32) + rng.normal(0.0, 7.0, img.shape), 0, 255).astype(np.uint8)
    ok, buf = cv2.imencode(".jpg", img[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 30])
    return cv2.imdecode(buf, cv2.IMREAD_COLOR)[..., ::-1].copy()


# --------------------------------------------------------------------------- the registry

register(Condition("default", 1, "-", "the scene as built"))
register(Condition("dim", 1, "lighting", "every light at 35% (dusk, lights off)", edit_spec=_dim))
register(Condition("night", 1, "lighting", "daylight off; warm lamps at the scene's lamps and room ceilings",
                   edit_spec=_night))
register(Condition("warm-sun", 1, "lighting", "a low directional sun with an orange cast, weak fill", edit_spec=_warm_sun))
register(Condition("cold-fluorescent", 1, "lighting", "bright bluish-white ambient light, flat and cold",
                   edit_spec=_cold_fluorescent))
register(Condition("refinished", 1, "material", "wall and floor finishes and furniture colours drawn again",
                   edit_model=_refinished))
register(Condition("robot-low", 1, "camera", "the camera 0.6 m above the floor", camera_height=0.6))
register(Condition("wide-fov", 1, "camera", "a 90 degree vertical field of view", vfov=90.0))
register(Condition("noisy", 1, "sensor", "noise, blur and JPEG artefacts of a cheap camera", post=_noisy))


def compile_under(scene_xml: str | Path, cond: Condition, scene: dict):
    """The scene's model as the condition sees it (spec edits, compile, model edits)."""
    import mujoco

    sid = str(scene.get("scene_id", Path(scene_xml).parent.name))
    rng = np.random.default_rng(cond.seed(sid))
    try:
        spec = mujoco.MjSpec.from_file(str(scene_xml))
        if cond.edit_spec is not None:
            cond.edit_spec(spec, scene, rng)
        model = spec.compile()
    except ValueError as e:
        raise VlnclError(f"{scene_xml}: MuJoCo cannot compile this scene ({str(e).splitlines()[0]})") from e
    if cond.edit_model is not None:
        cond.edit_model(model, scene, rng)
    return model


def view_rng(cond: Condition, position, view: int) -> np.random.Generator:
    """The per-view random stream of a sensor condition: fixed by the position and the view index."""
    pos = np.round(np.asarray(position, np.float64), 4)
    h = hashlib.sha256(f"{cond.name}|{cond.version}|{pos.tolist()}|{view}".encode()).digest()
    return np.random.default_rng(int.from_bytes(h[:8], "little"))
