"""Loading R2R episode files (ours or the genuine ones) against their navigation graphs, and task domains.

A loader never drops an episode silently: malformed JSON, an episode whose
scan has no graph, a path step that is not an edge, or an empty instruction
list is an error that names the file, the episode (``path_id``) and the problem.
Genuine R2R quirks are accepted: a reference path need not be the shortest
path, and ``distance`` is rounded.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import networkx as nx
import numpy as np

from ..errors import VlnclError
from ..io import NUMBER, check_shape, read_json
from ..scenes.connectivity import connectivity_files, load_graph

REQUIRED = ("path_id", "scan", "path", "heading", "instructions")
# The fields every reader uses, and their types (genuine R2R files have these too; others are kept as they are).
EPISODE_SHAPE = {"path_id": (int, str), "scan": str, "path": [str], "heading": NUMBER, "instructions": [str],
                 "distance?": NUMBER}


class Graphs:
    """Navigation graphs of a scene-set or Matterport connectivity folder, loaded on first use."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        self.files = connectivity_files(self.root)
        self._g: dict[str, nx.Graph] = {}

    def __contains__(self, scan: str) -> bool:
        return scan in self.files

    def __getitem__(self, scan: str) -> nx.Graph:
        if scan not in self._g:
            self._g[scan] = load_graph(self.files[scan])
        return self._g[scan]


def load_episodes(path: str | Path, graphs: Graphs, allow_empty: bool = False) -> list[dict]:
    """Read and validate an R2R JSON file; returns the episode records as they are (an empty file is an error
    unless ``allow_empty``)."""
    path = Path(path)
    data = read_json(path, "episode file")
    if not isinstance(data, list):
        raise VlnclError(f"{path}: expected a JSON list of episodes")
    if not data and not allow_empty:
        raise VlnclError(f"{path}: holds no episodes (an empty list)")
    seen: dict = {}
    for k, ep in enumerate(data):
        pid = ep.get("path_id", f"#{k}") if isinstance(ep, dict) else f"#{k}"
        where = f"{path}: episode path_id={pid}"
        if not isinstance(ep, dict):
            raise VlnclError(f"{where}: expected an object")
        for f in REQUIRED:
            if f not in ep:
                raise VlnclError(f"{where}: missing field '{f}'")
        check_shape(ep, EPISODE_SHAPE, where)
        if ep.get("distance", 0) < 0:
            raise VlnclError(f"{where}: field 'distance' is {ep['distance']}, expected metres (at least 0)")
        if str(ep["path_id"]) in seen:  # instr_id = path_id_k must name one instruction
            raise VlnclError(f"{where}: path_id appears twice (also episode {seen[str(ep['path_id'])]})")
        seen[str(ep["path_id"])] = k
        if not isinstance(ep["scan"], str) or ep["scan"] not in graphs:
            raise VlnclError(f"{where}: scan {ep['scan']!r} is not among the scenes in {graphs.root}")
        instr = ep["instructions"]
        if not isinstance(instr, list) or not instr or not all(isinstance(t, str) and t.strip() for t in instr):
            raise VlnclError(f"{where}: 'instructions' must be a non-empty list of non-empty strings")
        p = ep["path"]
        if not isinstance(p, list) or len(p) < 2:
            raise VlnclError(f"{where}: 'path' must list at least 2 viewpoints")
        g = graphs[ep["scan"]]
        for v in p:
            if v not in g:
                raise VlnclError(f"{where}: viewpoint {v} is not in the graph of scan {ep['scan']}")
        for a, b in zip(p, p[1:]):
            if not g.has_edge(a, b):
                raise VlnclError(f"{where}: path step {a} -> {b} is not an edge of the graph of scan {ep['scan']}")
    return data


def expand_instructions(episodes: list[dict]) -> list[dict]:
    """One item per instruction, with R2R's ``instr_id = '{path_id}_{k}'``."""
    out = []
    for ep in episodes:
        for k, text in enumerate(ep["instructions"]):
            out.append({**ep, "instr_id": f"{ep['path_id']}_{k}", "instruction": text, "instr_index": k})
    return out


@dataclass
class Domain:
    """A task domain: one scene, its adaptation stream and its held-out episodes (disjoint)."""

    scan: str
    adapt: list[dict]
    held_out: list[dict]


def domains(episodes: list[dict], seed: int = 0, adapt_ratio: float = 0.5) -> list[Domain]:
    """The task domains of a split in a seeded order; each domain's paths split into adapt / held-out.

    The split is by path, so all instructions of one path fall on the same side.
    """
    if not 0.0 < adapt_ratio < 1.0:
        raise VlnclError(f"adapt_ratio must be in (0, 1), got {adapt_ratio}")
    by_scan: dict[str, list[dict]] = {}
    for ep in episodes:
        by_scan.setdefault(ep["scan"], []).append(ep)
    scans = sorted(by_scan)
    rng = np.random.default_rng([seed, 7])
    order = [scans[i] for i in rng.permutation(len(scans))]
    out = []
    for scan in order:
        eps = sorted(by_scan[scan], key=lambda e: e["path_id"])
        if len(eps) < 2:
            raise VlnclError(f"domain {scan} has {len(eps)} episode(s); it needs at least 2 (adaptation and held-out)")
        perm = np.random.default_rng([seed, 8, scans.index(scan)]).permutation(len(eps))
        n_adapt = min(len(eps) - 1, max(1, int(round(adapt_ratio * len(eps)))))
        out.append(Domain(scan, [eps[i] for i in perm[:n_adapt]], [eps[i] for i in perm[n_adapt:]]))
    return out
