"""Presets and work-folder paths shared by the long commands.

``--preset`` picks sizes and budgets: ``tiny`` runs on the committed tiny scene
set with small images in a minute or two on a CPU (tests and smoke runs);
``default`` is the CPU benchmark; ``paper`` is GPU-sized. Everything a command
makes goes under ``--workdir`` in a path keyed by what affects it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .errors import VlnclError

REPO_ASSETS = Path(__file__).resolve().parents[1] / "assets" / "scenes"


@dataclass(frozen=True)
class Preset:
    """Sizes of one preset."""

    name: str
    scene_set: str  # registered scene set
    resolution: int  # rendered view size, pixels
    vfov: float = 60.0  # degrees
    episode_version: int = 1  # the instruction generator its episodes are made with (vlncl.data.episodes)


# default and paper: generator 4's houses (default-v5) with episode version 5, the language that needs looking;
# tiny stays on the committed tiny-v2 set and version 1, which the tests' golden files pin.
PRESETS = {
    "tiny": Preset("tiny", "tiny", 64),
    "default": Preset("default", "default", 128, episode_version=5),
    "paper": Preset("paper", "default", 224, episode_version=5),
}


def get_preset(name: str) -> Preset:
    try:
        return PRESETS[name]
    except KeyError:
        raise VlnclError(f"unknown preset {name!r}; known presets: {', '.join(PRESETS)}") from None


def scenes_for(preset: Preset, workdir: str | Path, progress: bool = True, built: dict | None = None) -> Path:
    """The scene-set folder of a preset, built into the work folder if it is missing (then ``built["scenes"]`` is set).

    The committed tiny set is used as it is when this is a source checkout.
    """
    from .scenes.sets import build_set, get_set

    s = get_set(preset.scene_set)
    committed = REPO_ASSETS / preset.scene_set
    if (committed / "scene_set.json").is_file() and s.version in (committed / "scene_set.json").read_text():
        return committed
    out = Path(workdir) / "scenes" / f"{s.version}-seed{s.seed}"
    if not (out / "scenes.txt").is_file():
        build_set(preset.scene_set, out, progress=progress, workers=2)
        if built is not None:
            built["scenes"] = out
    return out


# The short names of the path counts in a default episode folder's name, where they are not the preset's.
SIZE_TAGS = {"train_per_scene": "tr", "val_seen_per_scene": "vs", "unseen_per_scene": "un"}


def data_path(workdir: str | Path, scenes_name: str, preset: str, seed: int, version: int | None = None,
              train_instructions: int = 0, sizes: dict[str, int] | None = None) -> Path:
    """Default episode folder, keyed by the scene set, the preset, the seed and the episode version (default: the
    preset's); then ``-tr<N>``, ``-vs<N>`` and ``-un<N>`` for path counts per scene that are not the preset's
    (``sizes``: the ``EpisodeConfig`` fields of ``SIZE_TAGS`` that differ), and ``-ti<N>`` for N instructions per
    train path where that is set. So episodes made with other counts never replace the preset's folder.

    Version 1 episodes keep the unversioned name they had before episodes were versioned.
    """
    version = get_preset(preset).episode_version if version is None else version
    tag = ("" if version == 1 else f"-e{version}") + "".join(f"-{t}{sizes[k]}" for k, t in SIZE_TAGS.items() if k in (sizes or {}))
    tag += f"-ti{train_instructions}" if train_instructions else ""
    return Path(workdir) / "data" / f"{scenes_name}-{preset}-seed{seed}{tag}"


def features_path(workdir: str | Path, scene_set: str, encoder: str, resolution: int, vfov: float,
                  condition: str | None = None) -> Path:
    """Default feature-store path, keyed by everything that changes the features.

    The encoder's and the renderer's versions are part of the name, so features made by an
    earlier network or renderer are never picked up as this one's (they are kept, not overwritten);
    so are an appearance condition's name and version (none for ``default``).
    """
    from .features.encoders import get_encoder_spec
    from .sim.conditions import get_condition
    from .sim.render import RENDERER_VERSION

    ev = get_encoder_spec(encoder).version
    cond = get_condition(condition)
    tail = "" if cond.name == "default" else f"-{cond.name}-cv{cond.version}"  # the default keeps its old name
    return Path(workdir) / "features" / f"{scene_set}-{encoder}-v{ev}-rv{RENDERER_VERSION}-r{resolution}-fov{vfov:g}{tail}.h5"
