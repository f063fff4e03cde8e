"""R2R-style episodes: sampled shortest paths with generated instructions, written per split.

Splits follow the scene set's recorded assignment:

* ``train`` and ``val_seen``: paths in the ``seen`` scenes, disjoint from each other;
* ``val_unseen``: the ``val_unseen`` scenes, never used in training;
* ``test_unseen``: the ``test_unseen`` scenes, scored only at the end.

A path is the shortest path between two room viewpoints, R2R-like in size
(4-7 edges and 5-20 m by default). Start headings are uniform. A path and its
reverse count as duplicates; only one is kept.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

import networkx as nx
import numpy as np

from ..errors import VlnclError
from ..io import Map, atomic_write_json, holds_lock, read_json, staging_dir
from ..scenes.connectivity import load_graph
from ..scenes.folder import read_scene, read_scene_ids
from .describe import SceneIndex, describe_path
from .instructions import generate
from .tokenizer import Tokenizer

SPLITS = ("train", "val_seen", "val_unseen", "test_unseen")
EPISODE_VERSION = 1  # an EpisodeConfig's own default (the presets name theirs); recorded in episodes.json
# Versions that make-episodes can still write: 1, the first generator (vlncl.data.instructions); 2, the richer
# language with attributes, unique references, relations, ordinals and distances (vlncl.data.language); 3, the
# same claims in a larger vocabulary (vlncl.data.language.LEX3: synonyms, frames, spellings); 4, room shapes, object
# sizes, feet and R2R's length (LEX4); 5, turns in degrees and on the clock, sharp turns and turns 'again', groups of
# objects, the end of a hallway, the last doorway, hallway and entering frames, contractions (LEX5).
EPISODE_VERSIONS = (1, 2, 3, 4, 5)


@dataclass
class EpisodeConfig:
    """Sizes of the generated benchmark (defaults keep the whole benchmark runnable on a 2-core CPU)."""

    train_per_scene: int = 60  # train paths per seen scene
    val_seen_per_scene: int = 12  # val_seen paths per seen scene (disjoint from train)
    unseen_per_scene: int = 40  # paths per val_unseen / test_unseen scene
    min_edges: int = 4
    max_edges: int = 7
    min_length: float = 5.0  # metres
    max_length: float = 20.0
    instructions_per_path: int = 3
    # Instructions per train path (0: instructions_per_path). More is instruction augmentation, as a speaker model
    # gives a follower (Fried et al. 2018), but every one provably true: the same paths, more paraphrases.
    # Each scene draws its val_seen episodes before its train ones, from its own random stream, so every val and
    # test episode is the same whatever this is; only train's headings and instructions change.
    train_instructions_per_path: int = 0
    max_instruction_length: int = 80  # tokenizer max length, ids
    seed: int = 0
    version: int = EPISODE_VERSION  # the instruction generator (EPISODE_VERSIONS)

    @classmethod
    def for_preset(cls, preset: str, seed: int = 0) -> "EpisodeConfig":
        """The preset's sizes and its episode version (:attr:`vlncl.config.Preset.episode_version`)."""
        from ..config import get_preset

        version = get_preset(preset).episode_version
        if preset == "tiny":
            return cls(train_per_scene=30, val_seen_per_scene=8, unseen_per_scene=20, min_edges=3, min_length=4.0,
                       seed=seed, version=version)
        return cls(seed=seed, version=version)


def episode_version(data_dir: str | Path) -> int:
    """The episode version an episode folder records (``episodes.json``); folders from before versions are 1."""
    f = Path(data_dir) / "episodes.json"
    if not f.is_file():
        return 1
    v = read_json(f, "episode config", {"episode_version?": int}).get("episode_version", 1)
    if v < 1:
        raise VlnclError(f"{f}: field 'episode_version' is {v}, expected a positive integer")
    return v


def recorded_episode_version(checkpoint: str | Path, state: dict) -> int:
    """The episode version a checkpoint records (1 for checkpoints from before versions)."""
    rec = state.get("extra", {}).get("episodes", {"version": 1})
    v = rec.get("version") if isinstance(rec, dict) else None
    if not isinstance(v, int) or isinstance(v, bool) or v < 1:
        raise VlnclError(f"{checkpoint}: field 'extra.episodes.version' is {v!r}, expected a positive integer")
    return v


def check_episode_version(checkpoint: str | Path, state: dict, data_dir: str | Path) -> None:
    """Refuse episodes of another generator version than the checkpoint was trained on."""
    had = recorded_episode_version(checkpoint, state)
    now = episode_version(data_dir)
    if had != now:
        raise VlnclError(f"{checkpoint}: trained on episodes of version {had}, but {Path(data_dir) / 'episodes.json'} "
                         f"records version {now} (the instruction generator changed); train a base agent on these "
                         "episodes, or give the episodes it was trained on with --data")


def candidate_paths(graph: nx.Graph, room_vps: set[str], cfg: EpisodeConfig) -> list[list[str]]:
    """Every shortest path between two room viewpoints that is R2R-sized; a path or its reverse, not both."""
    out, seen = [], set()
    for s, paths in sorted(nx.all_pairs_dijkstra_path(graph, weight="weight")):
        if s not in room_vps:
            continue
        for g in sorted(paths):
            p = paths[g]
            if g not in room_vps or g == s or not cfg.min_edges <= len(p) - 1 <= cfg.max_edges:
                continue
            length = nx.path_weight(graph, p, weight="weight")
            if not cfg.min_length <= length <= cfg.max_length:
                continue
            k = tuple(p) if p[0] < p[-1] else tuple(reversed(p))
            if k in seen:
                continue
            seen.add(k)
            out.append(p)
    return out


def make_episode(scan: str, path: list[str], graph: nx.Graph, idx: SceneIndex, rng: np.random.Generator,
                 path_id: int, n_instr: int, attrs: dict | None = None, version: int = 2) -> dict:
    """One episode; ``attrs`` (the scene's :func:`vlncl.data.attributes.scene_attributes`) selects the generator of
    :mod:`vlncl.data.language`, in episode ``version``'s words (2 to 5)."""
    heading = float(rng.uniform(0, 2 * math.pi))
    d = describe_path(idx, path, heading)
    if attrs is None:
        instrs = generate(idx, d, rng, n_instr)
    else:
        from . import language

        instrs = language.generate(idx, d, attrs, rng, n_instr, version=version)
    return {
        "path_id": path_id,
        "scan": scan,
        "path": list(path),
        "heading": round(heading, 4),
        "distance": round(float(nx.path_weight(graph, path, weight="weight")), 3),
        "instructions": [i.text for i in instrs],
        # Extra fields (allowed by the R2R format): the semantics each instruction was generated from.
        "instruction_styles": [i.style for i in instrs],
        "grounding": [i.claims for i in instrs],
        "rooms": [r for r, _, _ in d.segments],
    }


@holds_lock("out", "make-episodes")
def make_episodes(scenes_dir: str | Path, out: str | Path, cfg: EpisodeConfig | None = None, progress: bool = True) -> Path:
    """Write ``out/R2R_{split}.json``, ``out/vocab.txt`` and ``out/episodes.json`` (the config) for a scene set."""
    from ..io import refuse_foreign

    cfg = cfg or EpisodeConfig()
    if cfg.version not in EPISODE_VERSIONS:
        raise VlnclError(f"episode version {cfg.version}: expected one of {', '.join(map(str, EPISODE_VERSIONS))}")
    scenes_dir, out = Path(scenes_dir), Path(out)
    own = {*(f"R2R_{sp}.json" for sp in SPLITS), "vocab.txt", "episodes.json", "stats.png"}
    refuse_foreign(out, "make-episodes", lambda p: p.name in own)
    manifest = scenes_dir / "scene_set.json"
    if not manifest.is_file():
        raise VlnclError(f"{manifest}: not found; make-episodes needs a scene set built by 'vlncl build-scenes --set'")
    info = read_json(manifest, "scene-set manifest", {"version": str, "splits": Map([str])})
    ids = read_scene_ids(scenes_dir)
    split_of = {sid: sp for sp, lst in info["splits"].items() for sid in lst}
    data: dict[str, list[dict]] = {s: [] for s in SPLITS}
    path_id = 0
    from tqdm import tqdm

    for scan in tqdm(ids, desc="make-episodes", unit="scene", disable=not progress):
        scene = read_scene(scenes_dir / scan)
        graph = load_graph(scenes_dir / scan / "connectivity.json")
        extra = sorted(set(graph.nodes) - {v["id"] for v in scene["viewpoints"]})
        if extra:
            raise VlnclError(f"{scenes_dir / scan / 'connectivity.json'}: viewpoint {extra[0]!r} is not in "
                             f"{scenes_dir / scan / 'scene.json'} ({len(extra)} such); the two files must list the same viewpoints")
        idx = SceneIndex.from_scene(scene)
        attrs = None
        if cfg.version >= 2:
            from .attributes import scene_attributes

            attrs = scene_attributes(scenes_dir / scan, scene)
        rooms = {v["id"] for v in scene["viewpoints"] if "door" not in v}
        rng = np.random.default_rng([cfg.seed, ids.index(scan)])
        cands = candidate_paths(graph, rooms, cfg)
        order = rng.permutation(len(cands))
        split = split_of.get(scan)
        if split == "seen":
            n_tr, n_vs = cfg.train_per_scene, cfg.val_seen_per_scene
            chosen = [cands[i] for i in order[: n_tr + n_vs]]
            # val_seen takes its own paths; with few candidates, train shrinks first.
            n_vs = min(n_vs, max(1, len(chosen) // 5))
            parts = {"val_seen": chosen[:n_vs], "train": chosen[n_vs:]}
        elif split in ("val_unseen", "test_unseen"):
            parts = {split: [cands[i] for i in order[: cfg.unseen_per_scene]]}
        else:
            raise VlnclError(f"{manifest}: scene {scan} has no split assignment")
        for sp, paths in parts.items():
            for p in paths:
                n = cfg.train_instructions_per_path if sp == "train" and cfg.train_instructions_per_path else cfg.instructions_per_path
                data[sp].append(make_episode(scan, p, graph, idx, rng, path_id, n, attrs, version=cfg.version))
                path_id += 1
    tok = Tokenizer.build([t for e in data["train"] for t in e["instructions"]], max_length=cfg.max_instruction_length)
    with staging_dir(out) as tmp:
        for sp in SPLITS:
            atomic_write_json(tmp / f"R2R_{sp}.json", data[sp])
        tok.save(tmp / "vocab.txt")
        # train_instructions_per_path is recorded only when set, so a folder of the default config keeps its bytes.
        conf = {k: v for k, v in asdict(cfg).items() if k != "version" and not (k == "train_instructions_per_path" and not v)}
        atomic_write_json(tmp / "episodes.json", {"config": conf, "scene_set": info["version"], "scenes": str(scenes_dir),
                                                  "episode_version": cfg.version})
    return out
