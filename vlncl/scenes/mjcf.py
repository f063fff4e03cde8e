"""Writing a scene's MJCF and compiling it with MuJoCo, warnings captured.

A scene is static and purely visual: every geom is a mesh in the world body,
with collisions off. Geom *groups* carry the semantics that ray casts need:

* group 0 (``GROUP_FLOOR``): floors and door thresholds;
* group 1 (``GROUP_STRUCTURE``): walls, ceilings and door frames;
* group 2 (``GROUP_FURNITURE``): furniture, which blocks walking and sight;
* group 3 (``GROUP_WALKABLE``): things one may stand on, such as rugs.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

GROUP_FLOOR, GROUP_STRUCTURE, GROUP_FURNITURE, GROUP_WALKABLE = 0, 1, 2, 3
MAX_RESOLUTION = 1024  # offscreen buffer size; renders up to this many pixels a side


@dataclass
class MjMaterial:
    name: str
    rgba: tuple[float, float, float, float]
    texture: str | None = None  # file name under textures/
    specular: float = 0.1
    shininess: float = 0.2
    emission: float = 0.0  # written only when > 0, so scenes without emissive parts keep their bytes


@dataclass
class MjGeom:
    name: str
    mesh: str  # file name under meshes/
    material: str
    group: int


def _f(v: float) -> str:
    return f"{float(v):.4g}"


def write_mjcf(
    model_name: str,
    materials: list[MjMaterial],
    geoms: list[MjGeom],
    center: tuple[float, float, float],
    extent: float,
    lights: list[tuple[tuple[float, float, float], float]],
) -> str:
    """MJCF text for a static scene.

    Args:
        model_name: the model's name (the scene id).
        materials, geoms: what the scene is made of.
        center, extent: ``<statistic>`` values, fixed so that clip planes do not depend on MuJoCo's estimate.
        lights: directional lights as (direction, diffuse intensity); they cast no shadow,
            so they light every room through walls and ceilings and shade faces by orientation.
    """
    L = [f"<mujoco model={quoteattr(model_name)}>"]
    L.append('  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>')
    L.append("  <visual>")
    L.append(f'    <global offwidth="{MAX_RESOLUTION}" offheight="{MAX_RESOLUTION}" fovy="60"/>')
    L.append('    <quality offsamples="0"/>')
    L.append('    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>')
    # znear/zfar are fractions of the extent: 0.002 * ~10 m = 2 cm near plane.
    L.append('    <map znear="0.002" zfar="10"/>')
    L.append("  </visual>")
    L.append(f'  <statistic center="{" ".join(_f(c) for c in center)}" extent="{_f(extent)}"/>')
    L.append("  <default>")
    L.append('    <geom type="mesh" contype="0" conaffinity="0"/>')
    L.append('    <mesh inertia="shell"/>')
    L.append("  </default>")
    L.append("  <asset>")
    for tex in sorted({m.texture for m in materials if m.texture}):
        L.append(f'    <texture name={quoteattr("tex_" + Path(tex).stem)} type="2d" file={quoteattr(tex)}/>')
    for m in materials:
        tex = f' texture={quoteattr("tex_" + Path(m.texture).stem)}' if m.texture else ""
        L.append(
            f"    <material name={quoteattr(m.name)}{tex} rgba=\"{' '.join(_f(c) for c in m.rgba)}\""
            f' specular="{_f(m.specular)}" shininess="{_f(m.shininess)}"'
            + (f' emission="{_f(m.emission)}"' if m.emission > 0 else "") + "/>"
        )
    for g in geoms:
        L.append(f"    <mesh name={quoteattr(g.name)} file={quoteattr(g.mesh)}/>")
    L.append("  </asset>")
    L.append("  <worldbody>")
    for (dx, dy, dz), diffuse in lights:
        L.append(
            f'    <light type="directional" dir="{_f(dx)} {_f(dy)} {_f(dz)}" castshadow="false"'
            f' diffuse="{_f(diffuse)} {_f(diffuse)} {_f(diffuse)}" specular="0 0 0"/>'
        )
    for g in geoms:
        L.append(f"    <geom name={quoteattr(g.name)} mesh={quoteattr(g.name)} material={quoteattr(g.material)} group=\"{g.group}\"/>")
    L.append("  </worldbody>")
    L.append("</mujoco>")
    return "\n".join(L) + "\n"


def compile_with_warnings(xml_path: str | Path):
    """Compile an MJCF file and return ``(model, warnings)``.

    MuJoCo reports compiler warnings as Python ``UserWarning``s and through its
    ``mju_user_warning`` callback; both are collected here, so a caller (and the
    tests) can insist on zero warnings.
    """
    import mujoco

    # MuJoCo (>= 3.2) caches decoded mesh and texture files process-wide; a house rebuilt after a failed
    # furniture attempt rewrites files under the same names within milliseconds, and a later house in the
    # same process could be compiled against stale assets, so a scene's geometry depended on what the
    # process had built before (found when two builds of default-v2 differed in 2 of 64 houses).
    mujoco.mj_clearCache(mujoco.mj_getCache())
    messages: list[str] = []
    old_cb = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(messages.append)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            spec = mujoco.MjSpec.from_file(str(xml_path))
            model = spec.compile()
    finally:
        mujoco.set_mju_user_warning(old_cb)
    messages += [str(w.message) for w in caught]
    return model, messages
