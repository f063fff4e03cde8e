"""Build the static site of ``vlncl view``.

Layout of a site folder (every file written atomically, the folder marked by :data:`SITE_MARKER`):

* ``index.html``: the episodes (sortable, filterable), and the continual runs when the sources have any;
* ``episode.html?id=ID``: one episode (instruction with its grounded claims, map, panorama per step,
  the action distribution per step where the source recorded it);
* ``run.html?run=K``: one continual run (the SR matrix as a heatmap, its ST/UT and Table 4 figures);
* ``summary.html``: the report's tables and curves over every run given;
* ``data/*.js``: the data, as scripts (a page opened from ``file://`` may load scripts but not fetch JSON);
* ``pano/SCAN-KEY/SETTINGS/VIEWPOINT.jpg``: panoramas rendered by the project's renderer, kept in the
  site as its cache: KEY hashes the scene's files, SETTINGS names the condition (and its version), the
  renderer version, the resolution and the field of view, so a rebuild renders only what changed.

Sources: an ``evaluate`` output (or an R2R submission file: ``[{instr_id, trajectory}]``), a
``run-continual`` run folder, a sweep folder of runs, or ``results.json`` files. A run folder that
recorded its evaluations' trajectories (``trajectories.json``) gives each heatmap cell its episodes.
"""

from __future__ import annotations

import hashlib
import html
import json
import math
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import atomic_write_bytes, atomic_write_text, check_out_dir, check_shape, locked, read_json

SITE_MARKER = "vlncl-site.json"
SITE_VERSION = 1
ASSETS = Path(__file__).with_name("assets")
PAGES = ("index.html", "episode.html", "run.html", "summary.html")
SPLITS = ("train", "val_seen", "val_unseen", "test_unseen")
CROP = math.tan(math.radians(15)) / math.tan(math.radians(30))  # the middle 30 degrees of a 60-degree view
SHOW_MISSING = 5  # ids listed in a missing-ids error


# --------------------------------------------------------------------------- sources


@dataclass
class Evaluation:
    """One evaluation's trajectories (and, from an evaluate output, its decisions and condition)."""

    path: Path
    trajectories: dict[str, list[str]]
    decisions: dict = field(default_factory=dict)
    condition: str | None = None
    split: str | None = None


def _walk_of(steps, where: str) -> list[str]:
    walk = []
    for k, s in enumerate(steps):
        if not isinstance(s, list) or not s or not isinstance(s[0], str):
            raise VlnclError(f"{where}: trajectory[{k}]: expected [viewpoint id, heading, elevation], got {s!r}")
        walk.append(s[0])
    if not walk:
        raise VlnclError(f"{where}: an empty trajectory (expected at least the start viewpoint)")
    return walk


def read_evaluation(path: Path, obj) -> Evaluation:
    """An evaluate output or an R2R submission file, checked."""
    items = obj["trajectories"] if isinstance(obj, dict) else obj
    check_shape(items, [{"instr_id": (str, int), "trajectory": [list]}], str(path), "trajectories" if isinstance(obj, dict) else "")
    traj = {}
    for t in items:
        iid = str(t["instr_id"])
        if iid in traj:
            raise VlnclError(f"{path}: instr_id {iid!r} appears twice")
        traj[iid] = _walk_of(t["trajectory"], f"{path}: instr_id {iid}")
    if not traj:
        raise VlnclError(f"{path}: no trajectories")
    dec = obj.get("decisions") if isinstance(obj, dict) else None
    if dec is not None:
        if not isinstance(dec, dict):
            raise VlnclError(f"{path}: field 'decisions': expected an object (instr_id -> decision steps)")
        for iid, steps in dec.items():
            check_shape(steps, [{"at": str, "actions": [list]}], str(path), f"decisions.{iid}")
    cond = obj.get("condition") if isinstance(obj, dict) else None
    split = obj.get("split") if isinstance(obj, dict) else None
    return Evaluation(path, traj, dec or {}, cond if isinstance(cond, str) else None, split if isinstance(split, str) else None)


def classify(sources: list[str | Path]) -> tuple[list[Evaluation], list[dict]]:
    """(evaluations, continual results) named by the sources; anything else is an error naming the file."""
    from ..report import find_results, load_results

    evals, runs = [], []
    for s in map(Path, sources):
        if s.is_file():
            obj = read_json(s, "view source")
            if isinstance(obj, list) or (isinstance(obj, dict) and "trajectories" in obj):
                evals.append(read_evaluation(s, obj))
            elif isinstance(obj, dict) and "sr_matrix" in obj:
                runs += load_results([s])
            else:
                raise VlnclError(f"{s}: neither an evaluate output (a 'trajectories' list), an R2R submission file "
                                 "([{instr_id, trajectory}]) nor a run-continual results.json (an 'sr_matrix')")
        elif s.is_dir():
            find_results([s])  # a folder with no results.json anywhere is an error naming it
            runs += load_results([s])
        else:
            raise VlnclError(f"{s}: no such file or folder (expected an evaluate output, a run folder or a results.json)")
    return evals, runs


def run_trajectories(r: dict) -> dict | None:
    """A run's recorded evaluations, ``trajectories.json`` beside its results, or None when it has none."""
    p = Path(r["_path"]).with_name("trajectories.json")
    if not p.is_file():
        return None
    obj = read_json(p, "run trajectories", {"rows": [[{"instr_ids": [str], "paths": [[str]]}]]})
    if len(obj["rows"]) != len(r["sr_matrix"]):
        raise VlnclError(f"{p}: {len(obj['rows'])} rows, but its results.json has {len(r['sr_matrix'])}")
    for j, row in enumerate(obj["rows"]):
        if len(row) != len(r["domains"]):
            raise VlnclError(f"{p}: rows[{j}] has {len(row)} domains, expected {len(r['domains'])}")
        for i, cell in enumerate(row):
            if len(cell["instr_ids"]) != len(cell["paths"]):
                raise VlnclError(f"{p}: rows[{j}][{i}]: {len(cell['instr_ids'])} instr_ids but {len(cell['paths'])} paths")
    return obj


# --------------------------------------------------------------------------- episodes and scenes


def load_instructions(data: Path) -> dict[str, dict]:
    """instr_id -> its episode, instruction, style and grounding, over every split of an episode folder.

    Only the fields' shapes are checked here: the episodes a source names are checked against the
    scenes by :func:`check_known`, so an episode folder may hold scans that ``--scenes`` lacks.
    """
    from ..data.r2r import EPISODE_SHAPE

    out = {}
    found = False
    for sp in SPLITS:
        p = data / f"R2R_{sp}.json"
        if not p.is_file():
            continue
        found = True
        for e in read_json(p, "episode file", [EPISODE_SHAPE]):
            styles = e.get("instruction_styles") or []
            ground = e.get("grounding") or []
            for k, text in enumerate(e["instructions"]):
                out[f"{e['path_id']}_{k}"] = {"episode": e, "k": k, "text": text, "split": sp,
                                               "style": styles[k] if k < len(styles) else "",
                                               "claims": ground[k] if k < len(ground) else []}
    if not found:
        raise VlnclError(f"{data}: no R2R_<split>.json files (is it an episode folder made by 'vlncl make-episodes'?)")
    return out


def check_known(evals: list[Evaluation], instr: dict, graphs) -> None:
    """Every instr_id in the data, every scan in the scenes, every viewpoint in its scan's graph."""
    for ev in evals:
        missing = [i for i in ev.trajectories if i not in instr]
        if missing:
            raise VlnclError(f"{ev.path}: {len(missing)} instr_id(s) are not in the episode folder (--data), e.g. "
                             + ", ".join(missing[:SHOW_MISSING]))
        scans = sorted({instr[i]["episode"]["scan"] for i in ev.trajectories})
        absent = [s for s in scans if s not in graphs]
        if absent:
            raise VlnclError(f"{ev.path}: {len(absent)} scan(s) of its episodes are not in the scene folder (--scenes), "
                             "e.g. " + ", ".join(absent[:SHOW_MISSING]))
        for iid, walk in ev.trajectories.items():
            check_walks(ev.path, iid, walk, instr[iid]["episode"], graphs)


def check_walks(source, iid: str, walk: list[str], episode: dict, graphs) -> None:
    """The agent's walk and the episode's reference path lie in the episode's scan's graph."""
    scan = episode["scan"]
    if scan not in graphs:
        raise VlnclError(f"{source}: instr_id {iid}: scan {scan!r} is not in the scene folder (--scenes)")
    g = graphs[scan]
    for what, path in (("trajectory", walk), ("reference path (--data)", episode["path"])):
        bad = [v for v in path if v not in g]
        if bad:
            raise VlnclError(f"{source}: instr_id {iid}: its {what} has viewpoint(s) that are not in scan {scan}'s "
                             f"graph, e.g. {', '.join(bad[:SHOW_MISSING])}")


def scene_geometry(scene_dir: Path) -> dict:
    """What the map draws: rooms, doors, furniture, viewpoints (x, y) and graph edges."""
    from ..scenes.connectivity import load_graph
    from ..scenes.folder import read_scene

    s = read_scene(scene_dir)
    g = load_graph(scene_dir / "connectivity.json")
    pos = {n: [round(float(g.nodes[n]["position"][0]), 3), round(float(g.nodes[n]["position"][1]), 3)] for n in g.nodes}
    return {
        "rooms": [{"id": r["id"], "type": r["type"], "polygon": r["polygon"]} for r in s.get("rooms", [])],
        "doors": [{"center": d["center"], "width": d["width"], "axis": d["axis"]} for d in s.get("doors", [])
                  if "center" in d and "width" in d and "axis" in d],
        "objects": [{"id": o["id"], "category": o["category"], "min": o["bbox"]["min"][:2], "max": o["bbox"]["max"][:2],
                     "walkable": bool(o.get("walkable", False))} for o in s.get("objects", []) if "bbox" in o],
        "viewpoints": pos,
        "edges": [[a, b] for a, b in g.edges],
    }


def _heading(a, b) -> float:
    """Heading in degrees (clockwise from +y, Matterport's convention) from point a to point b."""
    return math.degrees(math.atan2(b[0] - a[0], b[1] - a[1])) % 360


def _elevation(a, b) -> float:
    d = math.hypot(b[0] - a[0], b[1] - a[1])
    return math.degrees(math.atan2(b[2] - a[2], d)) if d > 1e-9 else 0.0


# --------------------------------------------------------------------------- grounded claims

TURN_WORDS = {"left": ("left",), "right": ("right",), "around": ("around",), "slight_left": ("slightly", "left"),
              "slight_right": ("slightly", "right")}


def claim_nodes(c: dict, ref: list[str], rooms_of: dict, vp_pos: dict, obj_pos: dict) -> list[int]:
    """Where along the reference path (indices) a claim applies."""
    last = len(ref) - 1
    kind = c.get("kind", "")
    if kind == "initial_turn":
        return [0]
    if kind in ("stop_room", "stop_object"):
        return [last]
    for key in ("node",):
        if isinstance(c.get(key), int) and 0 <= c[key] <= last:
            return [c[key]]
    if isinstance(c.get("edge"), int) and 0 <= c["edge"] < last:
        return [c["edge"], c["edge"] + 1]
    if isinstance(c.get("from"), int) and isinstance(c.get("to"), int):
        return [i for i in range(max(0, c["from"]), min(last, c["to"]) + 1)]
    if isinstance(c.get("room"), str):
        on = [i for i, v in enumerate(ref) if rooms_of.get(v) == c["room"]]
        if on:
            return on
    oid = c.get("object")
    if isinstance(oid, str) and oid in obj_pos:
        p = obj_pos[oid]
        d = [math.hypot(vp_pos[v][0] - p[0], vp_pos[v][1] - p[1]) for v in ref]
        return [int(np.argmin(d))]
    return []


def claim_words(c: dict, room_types: dict, obj_cats: dict) -> list[str]:
    """Words that say the claim, to find in the instruction (first the most specific)."""
    kind = c.get("kind", "")
    words = []
    for k in ("colour", "part_colour", "material", "size", "door_kind"):
        if isinstance(c.get(k), str):
            words.append(c[k].replace("_", " "))
    if isinstance(c.get("noun"), str):
        words.append(c["noun"])
    elif kind in ("object", "stop_object", "side") and c.get("object") in obj_cats:
        words.append(obj_cats[c["object"]].replace("_", " "))
    elif kind in ("room", "stop_room") and c.get("room") in room_types:
        words.append(room_types[c["room"]].replace("_", " "))
    if kind in ("turn", "initial_turn") and isinstance(c.get("turn"), str):
        words += list(TURN_WORDS.get(c["turn"], (c["turn"].replace("_", " "),)))
    if kind in ("side", "door_side", "doors_passed") and isinstance(c.get("side"), str):
        words.append(c["side"])
    if kind.startswith("door"):
        words.append("door")
    if kind == "between":
        words.append("between")
    if kind == "walls":
        words.append("walls")
    if kind == "floor":
        words.append("floor")
    if kind in ("stop_room", "stop_object"):
        words.append("stop")
    return [w for w in words if w]


def claim_label(c: dict, room_types: dict, obj_cats: dict) -> str:
    """One line naming a claim and its facts (ids resolved to room types and object categories)."""
    parts = []
    for k, v in c.items():
        if k == "kind":
            continue
        if k in ("room",) and v in room_types:
            v = f"{room_types[v].replace('_', ' ')} ({v})"
        if k in ("object", "left", "right") and v in obj_cats:
            v = f"{obj_cats[v].replace('_', ' ')} ({v})"
        parts.append(f"{k}={v}")
    return f"{c.get('kind', '?')}: " + ", ".join(parts)


def highlight(text: str, claims_words: list[list[str]]) -> list[list]:
    """The instruction as segments ``[text, claim index or -1]``: each claim's words marked where found.

    Each of a claim's words is looked for from where the previous claim was found, then from the
    start; a span already marked is not marked again. An approximation for reading: the claims list is exact.
    """
    low = text.lower()
    taken = np.full(len(text), -1, int)
    cursor = 0
    for ci, words in enumerate(claims_words):
        end = cursor
        for w in words:
            for start in (cursor, 0):
                i = _find_word(low, w.lower(), start)
                while i >= 0 and (taken[i : i + len(w)] >= 0).any():
                    i = _find_word(low, w.lower(), i + 1)
                if i >= 0:
                    taken[i : i + len(w)] = ci
                    end = max(end, i + len(w))
                    break
        cursor = end
    segs: list[list] = []
    for ch, t in zip(text, taken.tolist()):
        if segs and segs[-1][1] == t:
            segs[-1][0] += ch
        else:
            segs.append([ch, t])
    return segs


def _find_word(low: str, w: str, start: int) -> int:
    """The first whole-word occurrence of ``w`` in ``low`` from ``start`` (-1: none)."""
    i = low.find(w, start)
    while i >= 0:
        before = i == 0 or not low[i - 1].isalnum()
        after = i + len(w) >= len(low) or not low[i + len(w)].isalnum()
        if before and after:
            return i
        i = low.find(w, i + 1)
    return -1


# --------------------------------------------------------------------------- panoramas


def panorama_image(renderer, position) -> np.ndarray:
    """A 3 x 12 mosaic of the 36 views, each cut to its middle 30 x 30 degrees: heading 0 at the left
    (view 0's centre 15 degrees in), turning right along the image; elevation +30 on top, -30 below."""
    from ..sim.render import N_HEADINGS, view_angles

    rows = []
    for e in (2, 1, 0):
        tiles = []
        for h in range(N_HEADINGS):
            rgb, _ = renderer.render_view(position, *view_angles(e * N_HEADINGS + h))
            n = rgb.shape[0]
            c = max(1, int(round(n * CROP)))
            a = (n - c) // 2
            tiles.append(rgb[a : a + c, a : a + c])
        rows.append(np.concatenate(tiles, axis=1))
    return np.concatenate(rows, axis=0)


def _scene_key(scene_dir: Path) -> str:
    """A scene's files (what the renderer reads), hashed: a rebuilt scene gets fresh panoramas."""
    h = hashlib.sha256()
    for p in sorted(scene_dir.rglob("*")):
        if p.is_file() and p.name != "connectivity.json":
            h.update(str(p.relative_to(scene_dir)).encode())
            h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()[:16]


def render_panoramas(scenes: Path, wanted: dict[tuple[str, str], set[str]], cache: Path, resolution: int, vfov: float,
                     progress: bool) -> dict:
    """Render (or find in ``cache``) the panorama of every (scan, condition) -> viewpoints.

    Returns the files ((scan, condition, viewpoint) -> path), counts and seconds. Folders of ``cache``
    that this build does not use (an older scene, other settings) are removed: they are the site's own.
    """
    import cv2

    from ..scenes.folder import read_scene, scene_dir
    from ..sim.conditions import get_condition
    from ..sim.render import RENDERER_VERSION, PanoramaRenderer

    from tqdm import tqdm

    total = sum(len(v) for v in wanted.values())
    bar = tqdm(total=total, desc="view: panoramas", disable=not progress)
    rendered = cached = 0
    keys: dict[str, str] = {}
    files: dict[tuple[str, str, str], Path] = {}
    t0 = time.perf_counter()
    for (scan, cond), vps in sorted(wanted.items()):
        d = scene_dir(scenes, scan)
        key = keys.setdefault(scan, _scene_key(d))
        c = get_condition(cond)
        folder = cache / _safe(f"{scan}-{key}") / f"{c.name}-v{c.version}-rv{RENDERER_VERSION}-r{resolution}-fov{vfov:g}"
        todo = [v for v in sorted(vps) if not (folder / f"{_safe(v)}.jpg").is_file()]
        for v in sorted(vps):
            files[(scan, cond, v)] = folder / f"{_safe(v)}.jpg"
        cached += len(vps) - len(todo)
        bar.update(len(vps) - len(todo))
        if not todo:
            continue
        pos = {v["id"]: v["position"] for v in read_scene(d)["viewpoints"]}
        folder.mkdir(parents=True, exist_ok=True)
        with PanoramaRenderer(d / "scene.xml", resolution, vfov, condition=c.name) as r:
            for v in todo:
                img = panorama_image(r, pos[v])
                _, buf = cv2.imencode(".jpg", cv2.cvtColor(img, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 85])
                atomic_write_bytes(folder / f"{_safe(v)}.jpg", buf.tobytes())
                rendered += 1
                bar.update()
    bar.close()
    used = {p.parent for p in files.values()}
    if cache.is_dir():
        for scan_dir in cache.iterdir():
            for sub in list(scan_dir.iterdir()) if scan_dir.is_dir() else []:
                if sub not in used:
                    shutil.rmtree(sub, ignore_errors=True)
            if scan_dir.is_dir() and not any(scan_dir.iterdir()):
                scan_dir.rmdir()
    return {"files": files, "rendered": rendered, "cached": cached, "seconds": time.perf_counter() - t0}


# --------------------------------------------------------------------------- the site


def is_site_entry(p: Path) -> bool:
    return p.name in (SITE_MARKER, *PAGES, "assets", "data", "pano", "img") or (
        p.name.startswith(".") and p.name.endswith((".tmp", ".lock", ".partial", ".old")))


def check_site_out(out: str | Path) -> Path:
    """A new folder, an empty one, or a site this command built (its marker file says so)."""
    out = check_out_dir(out)
    if out.is_dir() and any(out.iterdir()):
        marker = out / SITE_MARKER
        ok = False
        if marker.is_file():
            try:
                ok = read_json(marker, "site marker").get("generator") == "vlncl view"
            except (VlnclError, AttributeError):
                ok = False
        foreign = [p.name for p in sorted(out.iterdir()) if not is_site_entry(p)]
        if not ok or foreign:
            what = f"e.g. {foreign[0]!r}" if foreign else f"no {SITE_MARKER} of 'vlncl view'"
            raise VlnclError(f"{out}: not a site that 'vlncl view' built ({what}); refusing to replace it: "
                             "choose another --out")
    return out


def _finite(obj):
    """``obj`` with every NaN or infinity as None (JSON has neither; the pages show None as a dash)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    return obj


def _js(name: str, obj) -> str:
    body = json.dumps(_finite(obj), separators=(",", ":"), allow_nan=False)
    return f"window.{name} = {body};\n"


def _safe(s: str) -> str:
    """A file-name-safe form of an id (the pages' ``safe()`` makes the same one)."""
    return "".join(ch if (ch.isascii() and ch.isalnum()) or ch in "-_." else "_" for ch in s)


def _mark(out: Path, complete: bool, sources, **extra) -> None:
    """The marker that says a folder is a site of ours; written first (complete false), so that a build cut short
    is still ours to finish, and again when the site is whole."""
    atomic_write_text(out / SITE_MARKER, json.dumps({"generator": "vlncl view", "site_version": SITE_VERSION,
                                                     "complete": complete, "sources": [str(s) for s in sources],
                                                     **extra}, indent=1) + "\n")


def _episode_metrics(graph, dist, walk, ref) -> dict:
    from ..metrics import episode_metrics

    m = episode_metrics(graph, dist, walk, ref)
    return {k: round(float(v) * (100 if k in ("sr", "osr", "spl", "ndtw", "sdtw", "cls") else 1), 3) for k, v in m.items()}


def _md_table_html(md: str) -> str:
    """A Markdown pipe table (as vlncl.report writes them) as an HTML table."""
    rows = [ln.strip().strip("|").split("|") for ln in md.strip().splitlines() if ln.strip().startswith("|")]
    rows = [r for r in rows if not all(set(c.strip()) <= set("-: ") for c in r)]
    if not rows:
        return ""
    head = "".join(f"<th>{html.escape(c.strip())}</th>" for c in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{html.escape(c.strip())}</td>" for c in r) + "</tr>" for r in rows[1:])
    return f'<table class="report"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'


class _Episodes:
    """Collects episode records (and the scans, panoramas and geometry they need) for the site."""

    def __init__(self, scenes: Path, instr: dict, graphs):
        from ..metrics import Geodesic
        from ..scenes.folder import read_scene, scene_dir

        self.scenes, self.instr, self.graphs = scenes, instr, graphs
        self._geo: dict[str, Geodesic] = {}
        self._scene: dict[str, dict] = {}
        self._read, self._dir, self._Geo = read_scene, scene_dir, Geodesic
        self.records: list[dict] = []
        self.wanted: dict[tuple[str, str], set[str]] = {}

    def scene(self, scan: str) -> dict:
        if scan not in self._scene:
            s = self._read(self._dir(self.scenes, scan))
            self._scene[scan] = {
                "rooms_of": {v["id"]: v.get("room") for v in s["viewpoints"]},
                "pos": {v["id"]: v["position"] for v in s["viewpoints"]},
                "room_types": {r["id"]: r["type"] for r in s.get("rooms", [])},
                "obj_cats": {o["id"]: o["category"] for o in s.get("objects", [])},
                "obj_pos": {o["id"]: o["position"] for o in s.get("objects", []) if "position" in o},
            }
        return self._scene[scan]

    def add(self, site_id: str, iid: str, walk: list[str], cond: str, source: str, decisions=None, extra=None) -> dict:
        info = self.instr[iid]
        e = info["episode"]
        scan, ref = e["scan"], e["path"]
        g = self.graphs[scan]
        if scan not in self._geo:
            self._geo[scan] = self._Geo(g)
        sc = self.scene(scan)
        claims, words = [], []
        for c in info["claims"] if isinstance(info["claims"], list) else []:
            if not isinstance(c, dict):
                continue
            claims.append({"label": claim_label(c, sc["room_types"], sc["obj_cats"]), "kind": c.get("kind", ""),
                           "nodes": claim_nodes(c, ref, sc["rooms_of"], sc["pos"], sc["obj_pos"])})
            words.append(claim_words(c, sc["room_types"], sc["obj_cats"]))
        steps = []
        for k, v in enumerate(walk):
            here = sc["pos"][v]
            nbrs = [[n, round(_heading(here, sc["pos"][n]), 2), round(_elevation(here, sc["pos"][n]), 2)]
                    for n in sorted(g.adj[v]) if n in sc["pos"]]
            nxt = walk[k + 1] if k + 1 < len(walk) else None
            room = sc["rooms_of"].get(v)
            steps.append({"vp": v, "room": sc["room_types"].get(room, room or "").replace("_", " "), "neighbours": nbrs, "next": nxt,
                          "next_heading": round(_heading(here, sc["pos"][nxt]), 2) if nxt else None,
                          "next_elevation": round(_elevation(here, sc["pos"][nxt]), 2) if nxt else None,
                          "on_ref": [i for i, r in enumerate(ref) if r == v]})
        dec = {}
        for d in decisions or []:  # per trajectory node the model decided at: its action distribution
            k = d.get("node")
            if not (isinstance(k, int) and 0 <= k < len(walk) and walk[k] == d["at"]):
                k = walk.index(d["at"]) if d["at"] in walk else None  # a file without "node": the first visit
            if k is not None:
                dec.setdefault(str(k), [[str(a[0]), float(a[1]), str(a[2]) if len(a) > 2 else ""] for a in d["actions"]
                                        if len(a) >= 2 and isinstance(a[1], (int, float))])
        self.wanted.setdefault((scan, cond), set()).update(walk)
        m = _episode_metrics(g, self._geo[scan], walk, ref)
        rec = {"id": site_id, "instr_id": iid, "scan": scan, "split": info["split"], "style": info["style"],
               "condition": cond, "source": source, "instruction": info["text"],
               "segments": highlight(info["text"], words), "claims": claims, "reference": ref, "path": walk,
               "steps": steps, "decisions": dec, "metrics": m, **(extra or {})}
        self.records.append(rec)
        return rec


def build_site(sources: list[str | Path], out: str | Path, scenes: str | Path | None = None,
               data: str | Path | None = None, condition: str | None = None,
               resolution: int = 160, vfov: float = 60.0, limit: int = 0, progress: bool = True) -> dict:
    """Build the site into ``out`` from ``sources``; returns a summary (counts and timings).

    Args:
        scenes, data: the scene-set and episode folders the sources were made on (needed for episodes).
        condition: the appearance condition to render panoramas under (default: the source's, else default).
        limit: at most this many episodes per evaluation, and per heatmap cell of a run (0: all).
    """
    from ..sim.conditions import get_condition

    t0 = time.perf_counter()
    out = check_site_out(out)
    if condition is not None:
        get_condition(condition)  # an unknown name is an error before anything is read
    evals, runs = classify(sources)
    traj_of = {r["_path"]: run_trajectories(r) for r in runs}
    need_episodes = bool(evals) or any(v is not None for v in traj_of.values())
    if need_episodes and (scenes is None or data is None):
        raise VlnclError("episodes to show: give --scenes DIR and --data DIR (the scene set and the episode folder "
                         "the source was made on)")
    eps = None
    if need_episodes:
        from ..data.r2r import Graphs

        scenes, data = Path(scenes), Path(data)
        if not (scenes / "scenes.txt").is_file():
            raise VlnclError(f"--scenes {scenes}: no scenes.txt (expected a scene-set folder made by 'vlncl build-scenes')")
        graphs = Graphs(scenes)
        if not data.is_dir():
            raise VlnclError(f"--data {data}: no such folder (expected an episode folder made by 'vlncl make-episodes')")
        instr = load_instructions(data)
        if limit:
            for ev in evals:
                ev.trajectories = dict(list(ev.trajectories.items())[:limit])
        check_known(evals, instr, graphs)
        eps = _Episodes(scenes, instr, graphs)
        for n, ev in enumerate(evals):
            cond = get_condition(condition or ev.condition or "default").name
            for iid, walk in ev.trajectories.items():
                eps.add(f"e{n}-{iid}", iid, walk, cond, ev.path.name, ev.decisions.get(iid))
    run_pages = []
    for k, r in enumerate(runs):
        run_pages.append(_run_record(k, r, traj_of[r["_path"]], eps, condition, limit))
    with locked(out, "view"):
        out.mkdir(parents=True, exist_ok=True)
        _mark(out, False, sources)
        pano = {"rendered": 0, "cached": 0, "seconds": 0.0, "files": {}}
        if eps is not None and eps.records:
            pano = render_panoramas(Path(scenes), eps.wanted, out / "pano", resolution, vfov, progress)
        summary = _write_site(out, eps, runs, run_pages, pano, sources)
    summary.update({"rendered_panoramas": pano["rendered"], "cached_panoramas": pano["cached"],
                    "render_s": round(pano["seconds"], 2), "seconds": round(time.perf_counter() - t0, 2)})
    return summary


def _run_record(k: int, r: dict, traj: dict | None, eps: _Episodes | None, condition: str | None, limit: int) -> dict:
    """One run's page data; with recorded trajectories, each cell's episodes are added to ``eps``."""
    from ..continual.protocol import PART
    from ..report import max_min, row_name

    name = row_name(r)
    rec = {"key": k, "name": name, "method": r["method"], "seed": r["seed"], "split": r["split"],
           "stream": r.get("stream") or "houses", "domains": r["domains"], "path": r["_path"],
           "part": r.get("part") or PART.get(r["split"], "seen"),
           "matrices": {m: r[f"{m}_matrix"] for m in ("sr", "osr", "spl", "ne") if f"{m}_matrix" in r},
           "metrics": {m: r["metrics"].get(m) for m in ("st", "ut", "bwt", "fwt", "forgetting", "acc")},
           "max_min": max_min(r), "cells": None}
    if traj is None or eps is None:
        return rec
    stream = rec["stream"]
    cells = []
    for j, row in enumerate(traj["rows"]):
        crow = []
        for i, cell in enumerate(row):
            dom = r["domains"][i]
            cond = condition or (dom if stream == "conditions" else "default")
            ids = []
            pairs = list(zip(cell["instr_ids"], cell["paths"]))
            for iid, walk in pairs[:limit] if limit else pairs:
                if iid not in eps.instr:
                    raise VlnclError(f"{Path(r['_path']).with_name('trajectories.json')}: rows[{j}][{i}]: instr_id {iid!r} "
                                     "is not in the episode folder (--data)")
                check_walks(Path(r["_path"]).with_name("trajectories.json"), iid, walk, eps.instr[iid]["episode"], eps.graphs)
                sid = f"r{k}-{j}-{i}-{iid}"
                eps.add(sid, iid, walk, cond, Path(r["_path"]).parent.name, extra={"run": k, "row": j, "domain": i,
                                                                                 "domain_name": dom})
                ids.append(sid)
            crow.append(ids)
        cells.append(crow)
    rec["cells"] = cells
    return rec


def _write_site(out: Path, eps: _Episodes | None, runs: list[dict], run_pages: list[dict], pano: dict,
                sources) -> dict:
    from ..report import plot_curves, table_max_min, table_transfer

    # Assets and pages (fixed files), then the data, the index last; then the marker says the site is complete.
    (out / "assets").mkdir(exist_ok=True)
    for a in sorted(ASSETS.iterdir()):
        if a.is_file() and a.suffix in (".js", ".css", ".html"):
            if a.suffix == ".html":
                atomic_write_text(out / a.name, a.read_text())
            else:
                atomic_write_text(out / "assets" / a.name, a.read_text())
    (out / "data").mkdir(exist_ok=True)
    index = []
    scans = set()
    if eps is not None:
        for rec in eps.records:
            rec["panoramas"] = {st["vp"]: pano["files"][(rec["scan"], rec["condition"], st["vp"])].relative_to(out).as_posix()
                                for st in rec["steps"]}
            atomic_write_text(out / "data" / f"ep-{_safe(rec['id'])}.js", _js("VLNCL_EPISODE", rec))
            scans.add(rec["scan"])
            index.append({k: rec.get(k) for k in ("id", "instr_id", "scan", "split", "style", "condition", "source",
                                                   "run", "row", "domain", "domain_name")}
                         | {"metrics": rec["metrics"], "steps": len(rec["path"]), "instruction": rec["instruction"]})
        for scan in sorted(scans):
            from ..scenes.folder import scene_dir

            atomic_write_text(out / "data" / f"scene-{_safe(scan)}.js",
                              _js("VLNCL_SCENE", scene_geometry(scene_dir(eps.scenes, scan))))
    run_index = [{k: p[k] for k in ("key", "name", "method", "seed", "split", "stream")} | {"metrics": p["metrics"],
                 "episodes": p["cells"] is not None} for p in run_pages]
    for p in run_pages:
        atomic_write_text(out / "data" / f"run-{p['key']}.js", _js("VLNCL_RUN", p))
    figures = {}
    if runs:
        (out / "img").mkdir(exist_ok=True)
        from ..report import check_comparable

        try:
            check_comparable(runs)
            comparable = True
        except VlnclError as e:
            comparable, figures["note"] = False, str(e)
        if comparable:
            from ..report import plot_st_la

            curves = plot_curves(runs, out / "img") + plot_st_la(runs, out / "img")
            figures.update({"transfer": _md_table_html(table_transfer(runs)), "max_min": _md_table_html(table_max_min(runs)),
                            "curves": [f"img/{c.name}" for c in curves]})
    atomic_write_text(out / "data" / "index.js", _js("VLNCL_INDEX", {"episodes": index, "runs": run_index,
                                                                      "figures": figures}))
    _mark(out, True, sources, episodes=len(index), runs=len(run_pages))
    return {"out": str(out), "episodes": len(index), "runs": len(run_pages), "scans": len(scans)}
