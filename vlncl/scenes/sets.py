"""Versioned scene sets: a registry of named, seeded collections of procedural houses.

A set is data, like dm_control's mazes: it is generated deterministically from
its seed, and any change to the generator that alters its scenes must bump the
set's version (``tiny-v1`` -> ``tiny-v2``), so that results stay comparable.

``DIR/`` of a built set holds ``scenes.txt`` (one id a line), ``scene_set.json``
(name, version, seed, split assignment) and one folder per scene. Each scene is
built in a staging folder and renamed into place, so a killed build leaves only
complete scenes; a rerun skips the ones that are done.
"""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import atomic_write_json, atomic_write_text, dumps_json, holds_lock, read_json, refuse_foreign, staging_dir
from .builder import HouseParams, build_house

SPLITS = ("seen", "val_unseen", "test_unseen")
_SPLIT_STREAM = 99  # RNG stream of the split assignment


@dataclass(frozen=True)
class SceneSet:
    """A named, versioned, seeded set of procedural houses."""

    name: str
    version: str  # bumped whenever a change to the generator alters this set's scenes
    n_houses: int
    split_sizes: tuple[int, int, int]  # houses in seen, val_unseen, test_unseen
    rooms: tuple[int, int]  # room count range, inclusive
    area_scale: float  # multiplies the target area of every room
    prefix: str  # scene ids are prefix + index
    seed: int = 0
    # Houses 0..split_pool-1 are dealt to the splits by the seeded permutation; the rest are all "seen".
    # A set that extends an older one with more training houses keeps the older set's houses, split
    # and episodes this way (house i is generated from (seed, i) alone). 0: every house is dealt.
    split_pool: int = 0
    generator: int = 1  # the house generator's behaviour (see vlncl.scenes.builder.HouseParams.generator)
    # Digits of the index in a scene id (0: as many as the largest index needs, at least 2). An extension past
    # 100 houses keeps its older set's ids (house07, not house007) with 2, so its episodes stay the same too.
    id_width: int = 0

    def scene_ids(self) -> list[str]:
        width = self.id_width or max(2, len(str(self.n_houses - 1)))
        return [f"{self.prefix}{i:0{width}d}" for i in range(self.n_houses)]

    def house_params(self, seed: int) -> list[HouseParams]:
        out = []
        for i, sid in enumerate(self.scene_ids()):
            house_seed = int(np.random.default_rng([seed, i]).integers(2**31))
            n_rooms = int(np.random.default_rng([house_seed, 0]).integers(self.rooms[0], self.rooms[1] + 1))
            out.append(HouseParams(sid, house_seed, n_rooms, self.area_scale, self.generator))
        return out

    def splits(self, seed: int) -> dict[str, list[str]]:
        """The recorded assignment of every house to seen / val_unseen / test_unseen."""
        ids = self.scene_ids()
        pool = self.split_pool or len(ids)
        order = np.random.default_rng([seed, _SPLIT_STREAM]).permutation(pool)
        sizes = (self.split_sizes[0] - (len(ids) - pool),) + tuple(self.split_sizes[1:])
        out, k = {}, 0
        for split, size in zip(SPLITS, sizes):
            out[split] = sorted(ids[i] for i in order[k : k + size])
            k += size
        out["seen"] = sorted(out["seen"] + ids[pool:])
        return out


_REGISTRY: dict[str, SceneSet] = {}


def register(s: SceneSet, key: str | None = None) -> SceneSet:
    """Register ``s`` under ``key`` (default: its name; the name is what its scene_set.json records)."""
    key = key or s.name
    if key in _REGISTRY:
        raise ValueError(f"scene set {key!r} is already registered")
    if sum(s.split_sizes) != s.n_houses:
        raise ValueError(f"scene set {s.name!r}: split sizes {s.split_sizes} do not add up to {s.n_houses}")
    if s.split_pool and not (0 < s.n_houses - s.split_pool <= s.split_sizes[0]):
        raise ValueError(f"scene set {s.name!r}: split_pool {s.split_pool} leaves more extra houses than seen ones")
    _REGISTRY[key] = s
    return s


def get_set(name: str) -> SceneSet:
    """The registered set ``name``; an unknown name lists the known ones."""
    try:
        return _REGISTRY[name]
    except KeyError:
        raise VlnclError(f"unknown scene set {name!r}; known sets: {', '.join(sorted(_REGISTRY))}") from None


def registered_sets() -> list[str]:
    return sorted(_REGISTRY)


# tiny: 5 small houses that build in seconds, for tests (2 seen, 2 val_unseen, 1 test_unseen).
# v2 = generator 2: floors closed under the walls, complete rooms, hallway furniture and wall decor.
register(SceneSet("tiny", "tiny-v2", 5, (2, 2, 1), rooms=(4, 5), area_scale=0.85, prefix="tiny", generator=2))
# default-v3: the CPU benchmark until generator 4, 64 houses of 4-10 rooms: v2's seeds, sizes and split with
# generator 2 (a house whose required furniture does not fit its first floor plan gets another plan, so it may differ).
# It keeps the name "default" that its folders' scene_set.json records, so runs made on them still match.
register(SceneSet("default", "default-v3", 64, (48, 8, 8), rooms=(4, 10), area_scale=1.0, prefix="house",
                  split_pool=40, generator=2), key="default-v3")
# Generator 3: the same seeds, sizes and splits with 17 more kinds of furniture and decor (mirrors, dressers,
# fireplaces, clocks, radiators...; vlncl.scenes.catalogue_v3), for a richer language.
register(SceneSet("tiny-v3", "tiny-v3", 5, (2, 2, 1), rooms=(4, 5), area_scale=0.85, prefix="tiny", generator=3))
register(SceneSet("default-v4", "default-v4", 64, (48, 8, 8), rooms=(4, 10), area_scale=1.0, prefix="house",
                  split_pool=40, generator=3))
# Generator 4: the same seeds, sizes and splits with windows on the walls that face outside, staircases, ceiling
# fans, chandeliers, kitchen islands and 17 more kinds (vlncl.scenes.catalogue_v4).
register(SceneSet("tiny-v4", "tiny-v4", 5, (2, 2, 1), rooms=(4, 5), area_scale=0.85, prefix="tiny", generator=4))
# default (= default-v5): the CPU benchmark, 64 houses of 4-10 rooms (48 seen, 8 val_unseen, 8 test_unseen).
register(SceneSet("default-v5", "default-v5", 64, (48, 8, 8), rooms=(4, 10), area_scale=1.0, prefix="house",
                  split_pool=40, generator=4))
register(get_set("default-v5"), key="default")
# default-v6: default-v5's 64 houses (the same houses, ids, val/test split and episodes) plus 48 more training
# houses, 112 in all (96 seen): the lever that raised val_unseen SR from default-v1 to default-v2. Here it did not
# raise the full agent's SR over the blind one's (README "Episodes").
register(SceneSet("default-v6", "default-v6", 112, (96, 8, 8), rooms=(4, 10), area_scale=1.0, prefix="house",
                  split_pool=40, generator=4, id_width=2))
# default-v7: 64 houses of 8-14 rooms (48 / 8 / 8), generator 4: houses nearer a Matterport scan's size (about 37
# viewpoints a house against default-v5's 23), where a walk of 4-7 edges ends near the goal less often by chance.
# Measured in README "Episodes" (seed 0, one thread): the full agent's SR is 1.28x the blind one's there,
# against 1.42x on default-v5, as both score lower, the full agent most.
register(SceneSet("default-v7", "default-v7", 64, (48, 8, 8), rooms=(8, 14), area_scale=1.0, prefix="house",
                  generator=4))
# The earlier versions, kept buildable (generator 1, byte-identical) to reproduce their published results.
# tiny-v1: the first test set. default-v2 = v1's 40 houses (same houses, val/test split and episodes) plus 24
# more training houses: trained on v1's 24, the base agent reached 29.9 SR on val_unseen; on v2's 48, 35.9
# (same model and budget), so more training houses is what unseen houses need. default-v1: the first CPU
# benchmark (40 houses, 24 / 8 / 8).
register(SceneSet("tiny-v1", "tiny-v1", 5, (2, 2, 1), rooms=(4, 5), area_scale=0.85, prefix="tiny"))
register(SceneSet("default-v2", "default-v2", 64, (48, 8, 8), rooms=(4, 10), area_scale=1.0, prefix="house", split_pool=40))
register(SceneSet("default-v1", "default-v1", 40, (24, 8, 8), rooms=(4, 10), area_scale=1.0, prefix="house"))


def _build_one(args) -> str:
    params, out_dir, meta = args
    final = Path(out_dir) / params.scene_id
    with staging_dir(final) as tmp:
        build_house(params, tmp, meta)
    return params.scene_id


def _scene_done(scene_dir: Path, meta: dict) -> bool:
    """A scene folder is complete (and from this set and seed) if its scene.json says so."""
    p = scene_dir / "scene.json"
    if not (p.is_file() and (scene_dir / "scene.xml").is_file() and (scene_dir / "connectivity.json").is_file()):
        return False
    try:
        s = read_json(p, "scene file")
    except VlnclError:
        return False  # a damaged scene of this set is rebuilt
    return isinstance(s, dict) and all(s.get(k) == v for k, v in meta.items())


@holds_lock("out", "build-scenes")
def build_set(name: str, out: str | Path, seed: int | None = None, workers: int = 1, progress: bool = True) -> Path:
    """Build scene set ``name`` into ``out``; scenes already built with the same set, seed and split are kept.

    Args:
        name: a registered set name (``tiny``, ``default``).
        out: the output folder (``DIR``).
        seed: overrides the set's default seed.
        workers: parallel build processes.
        progress: show a progress bar.

    Returns:
        The output folder.
    """
    s = get_set(name)
    seed = s.seed if seed is None else int(seed)
    out = Path(out)
    manifest = out / "scene_set.json"
    ids = set(s.scene_ids())

    def own(p: Path) -> bool:  # the set's files, its scene folders, and staging folders a killed build left
        scene = p.is_dir() and p.name in ids and ((p / "scene.xml").is_file() or not any(p.iterdir()))
        return p.name in ("scenes.txt", "scene_set.json") or scene or (
            p.name.startswith(".") and p.name.endswith((".partial", ".old")))

    refuse_foreign(out, "build-scenes", own)
    splits = s.splits(seed)
    info = {"name": s.name, "version": s.version, "seed": seed, "splits": splits, "scenes": s.scene_ids()}
    if manifest.is_file():
        old = read_json(manifest, "scene-set manifest", {"version": str, "seed": int})
        if (old.get("version"), old.get("seed")) != (s.version, seed):
            raise VlnclError(
                f"{manifest}: this folder holds scene set {old.get('version')!r} seed {old.get('seed')!r}, "
                f"not {s.version!r} seed {seed}; choose another --out or delete the folder"
            )
    split_of = {sid: sp for sp, ids in splits.items() for sid in ids}
    jobs = []
    for p in s.house_params(seed):
        meta = {"scene_set": s.version, "split": split_of[p.scene_id], "set_seed": seed}
        if not _scene_done(out / p.scene_id, meta):
            jobs.append((p, str(out), meta))
    out.mkdir(parents=True, exist_ok=True)
    if jobs:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc=f"build {s.version}", unit="scene", disable=not progress)
        if workers > 1 and len(jobs) > 1:
            import multiprocessing as mp

            # spawn, not fork: a process that has run torch, ONNX Runtime or a GL context holds thread-pool
            # locks that a forked child inherits locked (seen: build workers hung in numpy after the live tests)
            with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as ex:
                for _ in ex.map(_build_one, jobs):
                    bar.update()
        else:
            for j in jobs:
                _build_one(j)
                bar.update()
        bar.close()
    atomic_write_text(out / "scenes.txt", "".join(f"{sid}\n" for sid in s.scene_ids()))
    if not manifest.is_file() or manifest.read_text() != dumps_json(info):
        atomic_write_json(manifest, info)
    return out


def default_workers() -> int:
    return max(1, min(4, os.cpu_count() or 1))
