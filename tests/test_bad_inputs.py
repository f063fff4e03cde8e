"""Every reader, fed bad input: one line ``vlncl: error: ...`` naming the file and the field, exit status 2,
no traceback, and nothing written.

Each case damages one input the way a truncated download, a hand edit, a crafted file or a careless
script would: malformed JSON, invalid UTF-8, JSON of the wrong shape, truncated or foreign HDF5
stores and checkpoints, weights of the wrong shape, MJCF that does not compile, a mesh with no room
to stand in, and outputs that are a file where a folder is wanted (or the other way round). Every
command of the CLI is covered; the numeric options are in ``test_bad_numbers.py``.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from vlncl.cli import main
from vlncl.data.episodes import EPISODE_VERSION

WD = ["--workdir", "w"]  # commands that could build defaults are pointed at an empty work folder


class Ctx:
    """The tiny inputs, and helpers that copy and damage them under the test's folder."""

    def __init__(self, tmp: Path, tiny_dir: Path, store: Path, data: Path, base: Path):
        self.tmp, self.tiny_dir, self.store, self.data, self.base = tmp, tiny_dir, store, data, base

    def set(self) -> Path:
        d = self.tmp / "set"
        if not d.exists():
            shutil.copytree(self.tiny_dir, d)
        return d

    def episodes(self) -> Path:
        d = self.tmp / "data"
        if not d.exists():
            shutil.copytree(self.data, d)
        return d

    def copy(self, src: Path, name: str) -> Path:
        p = self.tmp / name
        shutil.copyfile(src, p)
        return p

    def agent_args(self, **over) -> list[str]:
        """--scenes/--features/--data of the tiny benchmark (so nothing is built), with some replaced."""
        args = {"--scenes": str(self.tiny_dir), "--features": str(self.store), "--data": str(self.data), **over}
        return [x for k, v in args.items() for x in (k, str(v))] + ["--preset", "tiny", *WD]


def garbage(p: Path) -> Path:
    p.write_text('{"viewpoints": [1, 2,,')
    return p


def write(p: Path, text: str) -> Path:
    p.write_text(text)
    return p


def not_utf8(p: Path) -> Path:
    p.write_bytes(b'["caf\xe9", "\xff\xfe"]')
    return p


def truncate(p: Path, keep: float = 0.5) -> Path:
    data = p.read_bytes()
    p.write_bytes(data[: int(len(data) * keep)])
    return p


def edit(p: Path, fn) -> Path:
    obj = json.loads(p.read_text())
    obj = fn(obj) or obj
    p.write_text(json.dumps(obj))
    return p


def _set_field(obj, path: list, value):
    for k in path[:-1]:
        obj = obj[k]
    obj[path[-1]] = value


def h5(p: Path, fill) -> Path:
    import h5py

    with h5py.File(p, "w") as f:
        fill(f)
    return p


def shard(c: Ctx, name: str, i: int, n: int, dim_cut: int | None = None) -> Path:
    """A shard store I/N of the tiny features, written the way render-features --shard writes one."""
    import h5py

    out = c.tmp / name
    with h5py.File(c.store, "r") as src, h5py.File(out, "w") as f:
        for k in sorted(src.keys())[i::n]:
            v = src[k][()]
            f.create_dataset(k, data=v[:, :dim_cut] if dim_cut else v)
        for k, v in src.attrs.items():
            f.attrs[k] = v
        f.attrs["shard"] = f"{i}/{n}"
    return out


def store_with(c: Ctx, change) -> Path:
    """A copy of the tiny store, changed by ``change(h5py.File)``."""
    import h5py

    p = c.copy(c.store, "f.h5")
    with h5py.File(p, "a") as f:
        change(f)
    return p


def _all_nan(f):
    import numpy as np

    for k in f.keys():
        f[k][...] = np.nan


def _one_nan(p: Path) -> Path:
    """The store at ``p`` with one NaN in its first dataset."""
    import h5py

    with h5py.File(p, "a") as f:
        f[sorted(f.keys())[0]][0, 0] = float("nan")
    return p


def _nan_weight(st):
    k = next(k for k, v in st["model"].items() if v.is_floating_point())
    st["model"][k] = st["model"][k] * float("nan")


def torch_save(p: Path, obj) -> Path:
    import torch

    torch.save(obj, p)
    return p


def checkpoint(c: Ctx, name: str, change) -> Path:
    import torch

    st = torch.load(c.base, map_location="cpu", weights_only=True)
    change(st)
    return torch_save(c.tmp / name, st)


def _wrong_shape(st):
    k = next(k for k, v in st["model"].items() if v.ndim == 2)
    st["model"][k] = st["model"][k][:, :3].clone()


def run_dir(c: Ctx, fill) -> Path:
    d = c.tmp / "run"
    d.mkdir()
    fill(d)
    return d


def results(c: Ctx, change=None, raw: bytes | None = None) -> Path:
    """A run folder with a results.json (a real one's fields, then damaged)."""
    d = c.tmp / "runs" / "r0"
    d.mkdir(parents=True)
    if raw is not None:
        (d / "results.json").write_bytes(raw)
        return d
    T = 2
    r = {"schema_version": 1, "method": "dual-sr", "split": "val_unseen", "part": "unseen", "seed": 0,
         "domains": ["tiny01", "tiny02"], "sr_matrix": [[10.0, 20.0]] * (T + 1), "osr_matrix": [[15.0, 25.0]] * (T + 1),
         "metrics": {"st": None, "ut": 5.0, "bwt": 0.0, "fwt": 1.0, "forgetting": 0.0, "acc": 20.0,
                     "max_min": {"init_sr": 15.0, "max_sr": 20.0, "min_sr": 10.0, "init_osr": 20.0, "max_osr": 25.0,
                                 "min_osr": 15.0}},
         "test_unseen": {"before": None, "after": None}, "config": {}}
    if change:
        change(r)
    (d / "results.json").write_text(json.dumps(r))
    return d


def mesh(c: Ctx, text: str) -> Path:
    p = c.tmp / "m.obj"
    p.write_text(text)
    return p


def _box(x0, y0, z0, x1, y1, z1, base: int) -> str:
    """An OBJ box (8 vertices, 12 outward triangles), vertex numbers from ``base`` + 1."""
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    lines = [f"v {x} {y} {z}" for x, y, z in v]
    for a, b, cc, d in quads:
        lines += [f"f {base + a + 1} {base + b + 1} {base + cc + 1}", f"f {base + a + 1} {base + cc + 1} {base + d + 1}"]
    return "\n".join(lines) + "\n"


# A 4 x 4 m floor whose whole area is covered by a slab 0.6 m above it: a floor, but no room to stand in.
NO_ROOM = _box(0, 0, -0.1, 4, 4, 0, 0) + _box(0, 0, 0.6, 4, 4, 0.7, 8)

# (id, builder(ctx) -> (args, text the message must contain))
CASES = [
    # ------------------------------------------------------------------ scene sets: scene.json, scene_set.json, connectivity, MJCF
    ("check-scenes/scene.json malformed",
     lambda c: (["check-scenes", "--scenes", str(c.set())], garbage(c.set() / "tiny00" / "scene.json").name)),
    ("check-scenes/scene.json not UTF-8",
     lambda c: (["check-scenes", "--scenes", str(c.set())], not_utf8(c.set() / "tiny00" / "scene.json") and "not UTF-8")),
    ("check-scenes/viewpoint position a string",
     lambda c: (["check-scenes", "--scenes", str(c.set())],
                edit(c.set() / "tiny01" / "scene.json", lambda s: _set_field(s, ["viewpoints", 0, "position"], "here"))
                and "viewpoints[0].position")),
    ("check-scenes/--scenes is a file",
     lambda c: (["check-scenes", "--scenes", str(c.set() / "scenes.txt")], "scenes.txt")),
    ("make-episodes/scene.json without viewpoints",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny02" / "scene.json", lambda s: s.pop("viewpoints") and None) and "missing field 'viewpoints'")),
    ("make-episodes/viewpoint id twice",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny02" / "scene.json", lambda s: s["viewpoints"].append(s["viewpoints"][0])) and "appears twice")),
    ("make-episodes/connectivity not a list",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: {"entries": e}) and "connectivity.json")),
    ("make-episodes/connectivity pose too short",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: _set_field(e, [1, "pose"], [0, 0])) and "'pose'")),
    ("make-episodes/scene_set.json malformed",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"], garbage(c.set() / "scene_set.json").name)),
    ("make-episodes/scene_set.json splits of the wrong type",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "scene_set.json", lambda s: _set_field(s, ["splits", "seen"], "tiny00")) and "splits.seen")),
    ("build-scenes/scene_set.json of the wrong shape",
     lambda c: (["build-scenes", "--set", "tiny", "--out", str(c.set()), "-q"],
                edit(c.set() / "scene_set.json", lambda s: [s]) and "scene_set.json")),
    ("render-features/scene.xml does not compile",
     lambda c: (["render-features", "--scenes", str(c.set()), "--out", "f.h5", "--resolution", "32", "--workers", "0", "-q", *WD],
                (c.set() / "tiny00" / "scene.xml").write_text("<mujoco><worldbody><geom type='nosuch'/></worldbody></mujoco>")
                and "scene.xml")),
    ("render-features/scenes.txt not UTF-8",
     lambda c: (["render-features", "--scenes", str(c.set()), "--out", "f.h5", "--workers", "0", "-q", *WD],
                not_utf8(c.set() / "scenes.txt") and "scenes.txt")),
    ("render-panorama/scene.xml not XML",
     lambda c: (["render-panorama", "--scenes", str(c.set()), "--scene", "tiny01", "--out", "p.png", "--resolution", "16"],
                (c.set() / "tiny01" / "scene.xml").write_text("<mujoco><worldbody>") and "scene.xml")),
    ("render-panorama/unknown viewpoint",
     lambda c: (["render-panorama", "--scenes", str(c.tiny_dir), "--scene", "tiny01", "--viewpoint", "nosuch",
                 "--out", "p.png"], "nosuch")),
    ("show-scene/room polygon of the wrong shape",
     lambda c: (["show-scene", "--scenes", str(c.set()), "--scene", "tiny03", "--out", "m.png"],
                edit(c.set() / "tiny03" / "scene.json", lambda s: _set_field(s, ["rooms", 0, "polygon"], [[1, 2, 3]]))
                and "rooms[0].polygon[0]")),
    ("show-scene/trajectory file malformed",
     lambda c: (["show-scene", "--scenes", str(c.tiny_dir), "--scene", "tiny00", "--out", "m.png",
                 "--trajectory", str(garbage(c.tmp / "t.json")), "--instr-id", "0_0"], "t.json")),
    ("show-scene/trajectory of the wrong shape",
     lambda c: (["show-scene", "--scenes", str(c.tiny_dir), "--scene", "tiny00", "--out", "m.png", "--instr-id", "0_0",
                 "--trajectory", str(write(c.tmp / "t.json", '[{"instr_id": "0_0", "trajectory": "north"}]'))], "trajectory")),
    ("make-episodes/scene without rooms",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "scene.json", lambda s: _set_field(s, ["rooms"], [])) and "is not among the scene's rooms")),
    ("make-episodes/door between unknown rooms",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "scene.json", lambda s: _set_field(s, ["doors", 0, "rooms"], ["zz", "yy"]))
                and "doors[0].rooms[0]")),
    ("make-episodes/two rooms with one id",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "scene.json", lambda s: _set_field(s, ["rooms", 1, "id"], s["rooms"][0]["id"]))
                and "appears twice")),
    ("make-episodes/camera height negative",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "scene.json", lambda s: _set_field(s, ["camera_height"], -5)) and "camera_height")),
    ("make-episodes/position far away",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "scene.json", lambda s: _set_field(s, ["viewpoints", 2, "position"], [1e300, 0, 1.5]))
                and "viewpoints[2]")),
    ("make-episodes/bbox inside out",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "scene.json",
                     lambda s: _set_field(s, ["objects", 0, "bbox"], {"min": [1, 1, 1], "max": [0, 0, 0]})) and "objects[0].bbox")),
    ("make-episodes/connectivity and scene.json disagree",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: _set_field(e, [0, "image_id"], "abc"))
                and "is not in")),
    ("make-episodes/connectivity pose NaN",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                write(c.set() / "tiny00" / "connectivity.json",
                      (c.set() / "tiny00" / "connectivity.json").read_text().replace("0.8,", "NaN,", 1)) and "'pose'")),
    ("make-episodes/connectivity viewpoint twice",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: _set_field(e, [1, "image_id"], e[0]["image_id"]))
                and "appears twice")),
    ("make-episodes/connectivity height a word",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: _set_field(e, [0, "height"], "tall")) and "'height'")),
    ("make-episodes/connectivity included a word",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: _set_field(e, [0, "included"], "yes")) and "'included'")),
    ("make-episodes/no viewpoint included",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: [x.update(included=False) for x in e] and None)
                and "no viewpoint is included")),
    ("check-scenes/scenes.txt empty",
     lambda c: (["check-scenes", "--scenes", str(c.set())], write(c.set() / "scenes.txt", "# nothing\n") and "lists no")),
    ("check-scenes/scenes.txt lists a scene twice",
     lambda c: (["check-scenes", "--scenes", str(c.set())], write(c.set() / "scenes.txt", "tiny00\ntiny01\ntiny00\n")
                and "line 3")),
    ("check-scenes/scenes.txt id with an underscore",
     lambda c: (["check-scenes", "--scenes", str(c.set())], write(c.set() / "scenes.txt", "tiny00\nbad_id\n")
                and "scenes.txt line 2")),
    ("show-scene/room polygon empty",
     lambda c: (["show-scene", "--scenes", str(c.set()), "--scene", "tiny03", "--out", "m.png"],
                edit(c.set() / "tiny03" / "scene.json", lambda s: _set_field(s, ["rooms", 0, "polygon"], []))
                and "rooms[0].polygon")),
    # ------------------------------------------------------------------ a mesh of one's own
    ("build-scenes/mesh into a procedural set",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, NO_ROOM)), "--scene-id", "m", "--out", str(c.set())],
                "procedural scene set")),
    ("build-scenes/mesh over a scene made from another mesh",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, NO_ROOM)), "--scene-id", "m", "--out", "custom"],
                write(c.tmp / "custom" / "m" / "scene.json" if (c.tmp / "custom" / "m").mkdir(parents=True) is None else "",
                      json.dumps({"scene_set": "custom", "source_mesh": "other.obj", "transform": {"up": "z", "scale": 1.0}}))
                and "made from 'other.obj'")),
    ("build-scenes/mesh in millimetres",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, _box(0, 0, -100, 6000, 4000, 0, 0))), "--scene-id", "m",
                 "--out", "s"], "m across")),
    ("build-scenes/mesh with NaN vertices",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, NO_ROOM.replace("v 0 0 -0.1", "v nan 0 -0.1", 1))),
                 "--scene-id", "m", "--out", "s"], "m.obj")),
    ("build-scenes/mesh a closed solid",  # a box's outward normals: its lid faces up, its floor down
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, _box(0, 0, 0, 6, 5, 2.5, 0))), "--scene-id", "m",
                 "--out", "s"], "upper half")),
    ("build-scenes/mesh not found",
     lambda c: (["build-scenes", "--from-mesh", "nosuch.obj", "--scene-id", "m", "--out", "s"], "nosuch.obj")),
    ("build-scenes/mesh not a mesh",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, "this is not a mesh\n")), "--scene-id", "m", "--out", "s"],
                "m.obj")),
    ("build-scenes/mesh binary garbage",
     lambda c: (["build-scenes", "--from-mesh", str(not_utf8(c.tmp / "m.obj")), "--scene-id", "m", "--out", "s"], "m.obj")),
    ("build-scenes/mesh with a floor but no room to stand",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, NO_ROOM)), "--scene-id", "m", "--out", "s"], "m.obj")),
    # ------------------------------------------------------------------ episodes and vocabularies
    ("dataset-stats/episodes malformed",
     lambda c: (["dataset-stats", str(c.episodes())], garbage(c.episodes() / "R2R_train.json").name)),
    ("dataset-stats/episodes not a list",
     lambda c: (["dataset-stats", str(c.episodes())],
                edit(c.episodes() / "R2R_val_seen.json", lambda e: {"episodes": e}) and "R2R_val_seen.json")),
    ("dataset-stats/instructions a string",
     lambda c: (["dataset-stats", str(c.episodes())],
                edit(c.episodes() / "R2R_train.json", lambda e: _set_field(e, [0, "instructions"], "go")) and "instructions")),
    ("dataset-stats/vocab not UTF-8",
     lambda c: (["dataset-stats", str(c.episodes())], not_utf8(c.episodes() / "vocab.txt") and "vocab.txt")),
    ("dataset-stats/no such folder", lambda c: (["dataset-stats", "nosuch"], "nosuch: not found")),
    ("dataset-stats/path_id twice",
     lambda c: (["dataset-stats", str(c.episodes())],
                edit(c.episodes() / "R2R_train.json", lambda e: _set_field(e, [1, "path_id"], e[0]["path_id"]))
                and "path_id appears twice")),
    ("train-base/path of numbers",
     lambda c: (["train-base", *c.agent_args(**{"--data": c.episodes()})],
                edit(c.episodes() / "R2R_val_seen.json", lambda e: _set_field(e, [0, "path"], [1, 2])) and "path[0]")),
    ("train-base/heading NaN",
     lambda c: (["train-base", *c.agent_args(**{"--data": c.episodes()})],
                (c.episodes() / "R2R_train.json").write_text(
                    (c.episodes() / "R2R_train.json").read_text().replace('"heading": ', '"heading": NaN, "x": ', 1))
                and "heading")),
    ("evaluate/episodes not UTF-8",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                not_utf8(c.episodes() / "R2R_val_unseen.json") and "R2R_val_unseen.json")),
    ("evaluate/split empty",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                write(c.episodes() / "R2R_val_unseen.json", "[]") and "no episodes")),
    ("evaluate/path_id twice",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                edit(c.episodes() / "R2R_val_unseen.json", lambda e: e.append(e[0])) and "appears twice")),
    ("evaluate/vocab with a word twice",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                write(c.episodes() / "vocab.txt", (c.episodes() / "vocab.txt").read_text() + "the\n") and "listed twice")),
    ("train-base/train split empty",
     lambda c: (["train-base", "--out", "b/model.pt", *c.agent_args(**{"--data": c.episodes()})],
                write(c.episodes() / "R2R_train.json", "[]") and "R2R_train.json")),
    ("evaluate/episodes of another generator version",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                edit(c.episodes() / "episodes.json", lambda e: e.update(episode_version=EPISODE_VERSION + 1))
                and f"version {EPISODE_VERSION + 1}")),
    ("evaluate/episode version not a number",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                edit(c.episodes() / "episodes.json", lambda e: e.update(episode_version="two")) and "episode_version")),
    ("evaluate/vocab missing",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--data": c.episodes()})],
                (c.episodes() / "vocab.txt").unlink() or "vocab.txt")),
    # ------------------------------------------------------------------ feature stores (HDF5)
    ("train-base/store truncated",
     lambda c: (["train-base", *c.agent_args(**{"--features": truncate(c.copy(c.store, "f.h5"))})], "f.h5")),
    ("train-base/store not HDF5",
     lambda c: (["train-base", *c.agent_args(**{"--features": mesh(c, "v 0 0 0\n").rename(c.tmp / "f.h5")})], "f.h5")),
    ("evaluate/store a folder",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": (c.tmp / "f.h5").mkdir() or c.tmp / "f.h5"})], "f.h5")),
    ("evaluate/store of groups",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": h5(c.tmp / "f.h5", lambda f: f.create_group("tiny00").create_dataset("v", (36, 4), "f4"))})],
                "group")),
    ("evaluate/store of the wrong shape",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": h5(c.tmp / "f.h5", lambda f: f.create_dataset("tiny00_x", (12, 5), "f4"))})],
                "(12, 5)")),
    ("evaluate/store empty",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": h5(c.tmp / "f.h5", lambda f: None)})], "no datasets")),
    ("evaluate/store attribute of the wrong type",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": store_with(c, lambda f: f.attrs.__setitem__("encoder_dim", "big"))})],
                "'encoder_dim'")),
    ("evaluate/store attribute an array",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": store_with(c, lambda f: f.attrs.__setitem__("vfov", [60.0, 60.0]))})],
                "'vfov'")),
    ("evaluate/store complete a word",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": store_with(c, lambda f: f.attrs.__setitem__("complete", "yes"))})],
                "'complete'")),
    ("evaluate/store dtype attribute wrong",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": store_with(c, lambda f: f.attrs.__setitem__("dtype", "float64"))})],
                "'dtype'")),
    ("evaluate/store of another scene set",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json",
                 *c.agent_args(**{"--features": store_with(c, lambda f: f.attrs.__setitem__("scene_set", "other-v9"))})],
                "scene_set")),
    ("evaluate/store features NaN",
     lambda c: (["evaluate", "--checkpoint", str(c.base), "--out", "e.json", *c.agent_args(**{"--features": store_with(c, _all_nan)})],
                "NaN")),
    ("merge-features/input missing",
     lambda c: (["merge-features", "--out", "m.h5", str(shard(c, "a.h5", 0, 2)), "nosuch.h5"], "nosuch.h5")),
    ("merge-features/input truncated",
     lambda c: (["merge-features", "--out", "m.h5", str(shard(c, "a.h5", 0, 2)), str(truncate(shard(c, "b.h5", 1, 2)))],
                "b.h5")),
    ("merge-features/incomplete coverage",
     lambda c: (["merge-features", "--out", "m.h5", str(shard(c, "a.h5", 0, 3)), str(shard(c, "b.h5", 2, 3))],
                "1/3")),
    ("merge-features/shapes differ",
     lambda c: (["merge-features", "--out", "m.h5", str(shard(c, "a.h5", 0, 2)), str(shard(c, "b.h5", 1, 2, dim_cut=100))],
                "b.h5")),
    ("merge-features/inputs overlap",  # two whole stores, not shards of one
     lambda c: (["merge-features", "--out", "m.h5", str(c.copy(c.store, "a.h5")), str(c.copy(c.store, "b.h5"))],
                "is also in")),
    ("merge-features/input NaN",
     lambda c: (["merge-features", "--out", "m.h5", str(shard(c, "a.h5", 0, 2)), str(_one_nan(shard(c, "b.h5", 1, 2)))],
                "b.h5: dataset")),
    ("merge-features/not a store",
     lambda c: (["merge-features", "--out", "m.h5", str(h5(c.tmp / "a.h5", lambda f: f.create_dataset("x_y", (36, 4), "f4")))],
                "a.h5")),
    ("merge-features/--out a folder",
     lambda c: (["merge-features", "--out", str((c.tmp / "m.h5").mkdir() or c.tmp / "m.h5"),
                 str(shard(c, "a.h5", 0, 2)), str(shard(c, "b.h5", 1, 2))], "m.h5")),
    ("render-features/--out a foreign file",
     lambda c: (["render-features", "--scenes", str(c.tiny_dir), "--out", str(garbage(c.tmp / "f.h5")), "--workers", "0",
                 "-q", *WD], "f.h5")),
    # ------------------------------------------------------------------ checkpoints and run states
    ("evaluate/checkpoint truncated",
     lambda c: (["evaluate", "--checkpoint", str(truncate(c.copy(c.base, "m.pt"))), "--out", "e.json", *c.agent_args()], "m.pt")),
    ("evaluate/checkpoint foreign",
     lambda c: (["evaluate", "--checkpoint", str(torch_save(c.tmp / "m.pt", [1, 2, 3])), "--out", "e.json", *c.agent_args()],
                "m.pt")),
    ("evaluate/checkpoint text",
     lambda c: (["evaluate", "--checkpoint", str(garbage(c.tmp / "m.pt")), "--out", "e.json", *c.agent_args()], "m.pt")),
    ("evaluate/checkpoint unknown config field",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["model_config"].update(bogus=1))),
                 "--out", "e.json", *c.agent_args()], "bogus")),
    ("evaluate/checkpoint config of the wrong type",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["model_config"].update(hidden="big"))),
                 "--out", "e.json", *c.agent_args()], "hidden")),
    ("evaluate/checkpoint weights of the wrong shape",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", _wrong_shape)), "--out", "e.json", *c.agent_args()],
                "m.pt")),
    ("evaluate/checkpoint a weight missing",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["model"].pop("word.weight"))),
                 "--out", "e.json", *c.agent_args()], "missing word.weight")),
    ("evaluate/checkpoint features record not an object",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s.setdefault("extra", {}).update(features=5))),
                 "--out", "e.json", *c.agent_args()], "extra.features")),
    ("evaluate/checkpoint without weights",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s.pop("model"))), "--out", "e.json",
                 *c.agent_args()], "m.pt")),
    ("evaluate/checkpoint weights NaN",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", _nan_weight)), "--out", "e.json", *c.agent_args()],
                "NaN")),
    ("evaluate/checkpoint heads that do not divide",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["model_config"].update(heads=5))),
                 "--out", "e.json", *c.agent_args()], "heads=5")),
    ("evaluate/checkpoint frame unknown",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["model_config"].update(frame="moon"))),
                 "--out", "e.json", *c.agent_args()], "frame")),
    ("evaluate/checkpoint max_actions a word",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["train_config"].update(max_actions="many"))),
                 "--out", "e.json", *c.agent_args()], "max_actions")),
    ("evaluate/checkpoint max_actions negative",
     lambda c: (["evaluate", "--checkpoint", str(checkpoint(c, "m.pt", lambda s: s["train_config"].update(max_actions=-1))),
                 "--out", "e.json", *c.agent_args()], "max_actions")),
    ("train-base/resumed checkpoint truncated",
     lambda c: (["train-base", "--out", str(truncate(c.copy(c.base, "m.pt"))), *c.agent_args()], "m.pt")),
    ("train-base/--out a file of text",
     lambda c: (["train-base", "--out", str(garbage(c.tmp / "m.pt")), *c.agent_args()], "torch.save")),
    ("train-base/config.json beside it malformed",
     lambda c: (["train-base", "--out", str(c.copy(c.base, "model.pt")), *c.agent_args()],
                garbage(c.tmp / "config.json").name)),
    ("run-continual/base truncated",
     lambda c: (["run-continual", "--base", str(truncate(c.copy(c.base, "m.pt"))), "--out", "run", "--iterations", "1",
                 *c.agent_args()], "m.pt")),
    ("run-continual/state truncated",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: truncate(torch_save(d / "state.pt", {"x": [1.0] * 100}))))], "state.pt")),
    ("run-continual/state foreign",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: torch_save(d / "state.pt", {"x": 1})))], "state.pt")),
    ("run-continual/results malformed",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: garbage(d / "results.json")))], "results.json")),
    ("run-continual/results not an object",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: (d / "results.json").write_text("[1, 2]")))], "results.json")),
    # ------------------------------------------------------------------ results for report
    ("report/results malformed", lambda c: (["report", str(results(c, raw=b'{"method": ')), "--out", "rep"], "results.json")),
    ("report/results not UTF-8", lambda c: (["report", str(results(c, raw=b'{"method": "\xff"}')), "--out", "rep"], "not UTF-8")),
    ("report/matrix of strings",
     lambda c: (["report", str(results(c, lambda r: r.update(sr_matrix=[["a", "b"]] * 3))), "--out", "rep"], "sr_matrix[0]")),
    ("report/matrix of the wrong size",
     lambda c: (["report", str(results(c, lambda r: r.update(sr_matrix=[[1.0, 2.0]]))), "--out", "rep"], "sr_matrix")),
    ("report/domains not a list",
     lambda c: (["report", str(results(c, lambda r: r.update(domains="tiny01"))), "--out", "rep"], "domains")),
    ("report/method name too long",
     lambda c: (["report", str(results(c, lambda r: r.update(method="m" * 300))), "--out", "rep"], "characters long")),
    ("report/success rate out of range",
     lambda c: (["report", str(results(c, lambda r: r.update(sr_matrix=[[-50.0, 20.0]] * 3))), "--out", "rep"], "[0, 100]")),
    ("report/a domain twice",
     lambda c: (["report", str(results(c, lambda r: r.update(domains=["tiny01", "tiny01"]))), "--out", "rep"], "twice")),
    ("report/seed negative",
     lambda c: (["report", str(results(c, lambda r: r.update(seed=-3))), "--out", "rep"], "'seed'")),
    ("report/from a newer vlncl",
     lambda c: (["report", str(results(c, lambda r: r.update(schema_version=99))), "--out", "rep"], "newer vlncl")),
    ("report/split unknown",  # a run of a split the report does not group by would vanish from its tables
     lambda c: (["report", str(results(c, lambda r: r.update(split="nonsense"))), "--out", "rep"], "field 'split'")),
    ("report/stream unknown",
     lambda c: (["report", str(results(c, lambda r: r.update(stream="bogus"))), "--out", "rep"], "field 'stream'")),
    ("report/conditions not names",
     lambda c: (["report", str(results(c, lambda r: r.update(stream="conditions", conditions=[1, 2]))), "--out", "rep"],
                "conditions[0]")),
    ("report/no results", lambda c: (["report", str((c.tmp / "empty").mkdir() or c.tmp / "empty"), "--out", "rep"], "results.json")),
    ("report/--out a file", lambda c: (["report", str(results(c)), "--out", str(garbage(c.tmp / "rep"))], "rep")),
    # ------------------------------------------------------------------ sources of view
    ("view/results malformed", lambda c: (["view", str(results(c, raw=b'{"method": ')), "--out", "site"], "results.json")),
    ("view/trajectory file malformed", lambda c: (["view", str(garbage(c.tmp / "t.json")), "--out", "site"], "t.json")),
    ("view/trajectory step not a list",
     lambda c: (["view", str(write(c.tmp / "t.json", '[{"instr_id": "0_0", "trajectory": ["abc"]}]')), "--out", "site",
                 "--scenes", str(c.tiny_dir), "--data", str(c.data)], "trajectory[0]")),
    ("view/run trajectories of the wrong shape",
     lambda c: (["view", str(write(results(c) / "trajectories.json", '{"rows": "x"}').parent), "--out", "site",
                 "--scenes", str(c.tiny_dir), "--data", str(c.data)], "trajectories.json")),
    ("view/run trajectories of the wrong size",
     lambda c: (["view", str(write(results(c) / "trajectories.json", '{"rows": [[{"instr_ids": [], "paths": []}]]}').parent),
                 "--out", "site", "--scenes", str(c.tiny_dir), "--data", str(c.data)], "1 rows, but its results.json has 3")),
    ("view/--out a file", lambda c: (["view", str(results(c)), "--out", str(garbage(c.tmp / "site"))], "site")),
    # ------------------------------------------------------------------ outputs of the wrong kind
    ("evaluate/--out a folder",
     lambda c: (["evaluate", "--checkpoint", "random", "--out", str((c.tmp / "e").mkdir() or c.tmp / "e"), *c.agent_args()],
                "e")),
    ("evaluate/--out a dangling symlink",
     lambda c: (["evaluate", "--checkpoint", "random", "--out", str((c.tmp / "e.json").symlink_to("/nonexistent/zz") or
                                                                    c.tmp / "e.json"), *c.agent_args()], "symbolic link")),
    ("render-features/--out a device",
     lambda c: (["render-features", "--scenes", str(c.tiny_dir), "--out", "/dev/null", "--workers", "0", "-q", *WD],
                "not a regular file")),
    ("render-panorama/--out a folder",
     lambda c: (["render-panorama", "--scenes", str(c.tiny_dir), "--scene", "tiny00", "--resolution", "16",
                 "--out", str((c.tmp / "p.png").mkdir() or c.tmp / "p.png")], "p.png")),
    ("show-scene/--out a folder",
     lambda c: (["show-scene", "--scenes", str(c.tiny_dir), "--scene", "tiny00",
                 "--out", str((c.tmp / "m.png").mkdir() or c.tmp / "m.png")], "m.png")),
    ("dataset-stats/--out a folder",
     lambda c: (["dataset-stats", str(c.data), "--out", str((c.tmp / "s.png").mkdir() or c.tmp / "s.png")], "s.png")),
    ("make-episodes/--out a file",
     lambda c: (["make-episodes", "--scenes", str(c.tiny_dir), "--out", str(garbage(c.tmp / "eps")), "-q"], "eps")),
    ("build-scenes/--out a file", lambda c: (["build-scenes", "--set", "tiny", "--out", str(garbage(c.tmp / "s"))], "s")),
    ("build-scenes/mesh --out a file",
     lambda c: (["build-scenes", "--from-mesh", str(mesh(c, NO_ROOM)), "--scene-id", "m", "--out", str(garbage(c.tmp / "s"))],
                "s")),
    ("train-base/--out a folder",
     lambda c: (["train-base", "--out", str((c.tmp / "m.pt").mkdir() or c.tmp / "m.pt"), *c.agent_args()], "m.pt")),
    ("run-continual/--out holds what it did not write",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: write(d / "notes.txt", "mine")))], "did not write")),
    ("run-continual/several runs, --out holds what it did not write",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", "--seeds", "2", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: (d / "photos").mkdir()))], "did not write")),
    ("report/--out holds what it did not write",
     lambda c: (["report", str(results(c)), "--out", str(run_dir(c, lambda d: write(d / "notes.txt", "mine")))],
                "did not write")),
    ("evaluate/--out a file it did not write",
     lambda c: (["evaluate", "--checkpoint", "random", "--out", str(write(c.tmp / "notes.json", '{"mine": 1}')),
                 *c.agent_args()], "not an output of evaluate")),
    ("render-panorama/--out a file it did not write",
     lambda c: (["render-panorama", "--scenes", str(c.tiny_dir), "--scene", "tiny00", "--resolution", "16",
                 "--out", str(write(c.tmp / "p.png", "not a picture"))], "not an output of render-panorama")),
    ("show-scene/--out a file it did not write",
     lambda c: (["show-scene", "--scenes", str(c.tiny_dir), "--scene", "tiny00", "--out", str(write(c.tmp / "README.md", "#"))],
                "not an output of show-scene")),
    ("dataset-stats/--out a file it did not write",
     lambda c: (["dataset-stats", str(c.data), "--out", str(write(c.tmp / "s.txt", "mine"))], "not an output of dataset-stats")),
    ("run-continual/log a symbolic link",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: (d / "log.jsonl").symlink_to(write(c.tmp / "mine.txt", "l1\nl2\n"))))],
                "symbolic link")),
    ("run-continual/log a folder",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", *c.agent_args(),
                 "--out", str(run_dir(c, lambda d: (d / "log.jsonl").mkdir()))], "not a regular file")),
    ("train-base/a foreign log beside the checkpoint",
     lambda c: (["train-base", "--out", str(c.tmp / "b" / "model.pt"), *c.agent_args()],
                write(c.tmp / "b" / "model.jsonl" if (c.tmp / "b").mkdir() is None else "", "my notes\n") and "line 1")),
    ("train-base/log a folder",
     lambda c: (["train-base", "--out", str(c.tmp / "b" / "model.pt"), *c.agent_args()],
                (c.tmp / "b" / "model.jsonl").mkdir(parents=True) or "not a regular file")),
    ("evaluate/--out ends with a slash",
     lambda c: (["evaluate", "--checkpoint", "random", "--out", "e.json/", *c.agent_args()], "ends with '/'")),
    ("make-episodes/--out name too long",
     lambda c: (["make-episodes", "--scenes", str(c.tiny_dir), "--out", "a" * 250, "-q"], "bytes long")),
    ("dataset-stats/negative distance",
     lambda c: (["dataset-stats", str(c.episodes())],
                edit(c.episodes() / "R2R_train.json", lambda e: _set_field(e, [0, "distance"], -5)) and "'distance'")),
    ("make-episodes/connectivity pose beyond 10 km",
     lambda c: (["make-episodes", "--scenes", str(c.set()), "--out", "eps", "-q"],
                edit(c.set() / "tiny00" / "connectivity.json", lambda e: _set_field(e, [0, "pose", 3], 1e12)) and "10 km")),
    ("run-continual/--out a file",
     lambda c: (["run-continual", "--base", str(c.base), "--iterations", "1", "--out", str(garbage(c.tmp / "run")),
                 *c.agent_args()], "run")),
]


def _snapshot(root: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(root)): (p.lstat().st_size, p.lstat().st_mtime_ns) for p in root.rglob("*")}


@pytest.mark.parametrize("build", [b for _, b in CASES], ids=[i for i, _ in CASES])
def test_bad_input(build, tmp_path, monkeypatch, capsys, tiny_dir, tiny_store, tiny_data, cl_base):
    monkeypatch.chdir(tmp_path)
    c = Ctx(tmp_path, tiny_dir, tiny_store, tiny_data, cl_base)
    args, names = build(c)
    assert isinstance(names, str) and names, "a case must say what the message names"
    before = _snapshot(tmp_path)
    capsys.readouterr()
    try:
        rc = main(args)
    except SystemExit as e:
        rc = e.code
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert "Traceback" not in err, err
    assert rc == 2, (rc, err)
    assert len(lines) == 1 and lines[0].startswith("vlncl: error:"), err
    assert names in lines[0], (names, err)
    assert _snapshot(tmp_path) == before, "a refused command wrote, changed or left something"


def test_verbose_adds_the_library_text(tmp_path, capsys, tiny_dir, tiny_store, tiny_data, cl_base):
    """--verbose keeps the one error line and adds what torch said underneath."""
    bad = tmp_path / "m.pt"
    bad.write_bytes(cl_base.read_bytes()[:1000])
    args = ["evaluate", "--checkpoint", str(bad), "--out", str(tmp_path / "e.json"), "--scenes", str(tiny_dir),
            "--features", str(tiny_store), "--data", str(tiny_data), "--preset", "tiny", "--workdir", str(tmp_path / "w")]
    assert main(args) == 2
    quiet = capsys.readouterr().err.strip().splitlines()
    assert main(args + ["--verbose"]) == 2
    loud = capsys.readouterr().err.strip().splitlines()
    assert len(quiet) == 1 and loud[0] == quiet[0]
    assert len(loud) >= 2 and loud[1].startswith("vlncl: caused by "), loud
    assert "Traceback" not in "\n".join(loud)


def test_the_table_covers_every_command():
    from vlncl.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    covered = {i.split("/")[0] for i, _ in CASES}
    assert covered == set(sub.choices), set(sub.choices) ^ covered



def test_the_undamaged_inputs_pass(tmp_path, monkeypatch, capsys, tiny_dir, tiny_store, tiny_data, cl_base):
    """Controls: the cases' inputs before damage are accepted, so each case fails for its damage alone."""
    import h5py

    monkeypatch.chdir(tmp_path)
    c = Ctx(tmp_path, tiny_dir, tiny_store, tiny_data, cl_base)
    assert main(["report", str(results(c)), "--out", "rep", "-q"]) == 0
    assert (tmp_path / "rep" / "report.md").is_file()
    assert main(["merge-features", "--out", "m.h5", str(shard(c, "a.h5", 0, 3)), str(shard(c, "b.h5", 1, 3)),
                 str(shard(c, "c.h5", 2, 3))]) == 0
    with h5py.File(tmp_path / "m.h5") as m, h5py.File(tiny_store) as full:
        assert sorted(m.keys()) == sorted(full.keys())
    assert main(["check-scenes", "--scenes", str(c.set())]) == 0
    assert main(["dataset-stats", str(c.episodes()), "--out", "s.png"]) == 0
    capsys.readouterr()


def test_check_scenes_reports_a_damaged_connectivity_file(tmp_path, capsys, tiny_dir):
    """check-scenes is a checker: a connectivity file it cannot use is a failed check (exit 1, named), not a crash."""
    d = tmp_path / "set"
    shutil.copytree(tiny_dir, d)
    edit(d / "tiny00" / "connectivity.json", lambda e: [x.update(included=False) for x in e] and None)
    edit(d / "tiny01" / "connectivity.json", lambda e: _set_field(e, [0, "height"], "tall"))
    assert main(["check-scenes", "--scenes", str(d)]) == 1
    cap = capsys.readouterr()
    assert "Traceback" not in cap.err
    assert "no viewpoint is included" in cap.out and "'height'" in cap.out and "3/5" in cap.out, cap.out


def test_an_unknown_gl_backend_is_one_error(tmp_path, capsys, monkeypatch, tiny_dir):
    monkeypatch.setenv("MUJOCO_GL", "nosuch")
    rc = main(["render-panorama", "--scenes", str(tiny_dir), "--scene", "tiny00", "--out", str(tmp_path / "p.png")])
    err = capsys.readouterr().err
    assert rc == 2 and "MUJOCO_GL='nosuch': expected egl, osmesa" in err and "Traceback" not in err
    assert not (tmp_path / "p.png").exists()


def test_a_scans_listing_with_a_byte_order_mark(tmp_path):
    from vlncl.scenes.folder import read_id_list

    p = tmp_path / "scans.txt"
    p.write_bytes("\ufeff17DRP5sb8fy\nPm6F8kyY3z2\n".encode("utf-8"))
    assert read_id_list(p, "scan id") == ["17DRP5sb8fy", "Pm6F8kyY3z2"]


def test_the_readme_counts_these_cases():
    """The README's count of the bad inputs above, and of the fewest and most per command, is this table's."""
    from collections import Counter

    per = Counter(i.split("/")[0] for i, _ in CASES)
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    assert f"a table of {len(CASES)} such inputs ({min(per.values())} to {max(per.values())} per command)" in readme
