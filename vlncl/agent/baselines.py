"""Baselines for the base agent: a random walk (the instruction-blind model is ``train-base --blind``).

The random walk follows R2R's random baseline in spirit: from the start it
takes as many steps as the average reference path (5 edges), each to a uniformly
chosen neighbour that it has not just come from, and stops.
"""

from __future__ import annotations

import numpy as np

from ..metrics import Geodesic, episode_metrics, summarise
from .trainer import instructions_of


def random_walk(graph, start: str, steps: int, rng: np.random.Generator) -> list[str]:
    path = [start]
    for _ in range(steps):
        nbs = sorted(graph.neighbors(path[-1]))
        if len(path) > 1 and len(nbs) > 1:
            nbs = [n for n in nbs if n != path[-2]]
        path.append(nbs[int(rng.integers(len(nbs)))])
    return path


def evaluate_random(graphs, episodes: list[dict], steps: int = 5, seed: int = 0) -> tuple[dict, list[dict]]:
    rng = np.random.default_rng(seed)
    per, traj = [], []
    dists: dict = {}
    for it in instructions_of(episodes):
        g = graphs[it["scan"]]
        dists.setdefault(it["scan"], Geodesic(g))
        path = random_walk(g, it["path"][0], steps, rng)
        per.append(episode_metrics(g, dists[it["scan"]], path, it["path"]))
        traj.append({"instr_id": it["instr_id"], "trajectory": [[v, 0.0, 0.0] for v in path]})
    return summarise(per), traj
