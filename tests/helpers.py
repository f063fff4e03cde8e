"""Helpers shared by test modules (import as ``from helpers import ...``)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ASSETS = ROOT / "assets" / "scenes"


def committed_scene_dirs() -> list[Path]:
    """Every scene of every committed set (assets/scenes/<set>/scenes.txt)."""
    out = []
    for listing in sorted(ASSETS.glob("*/scenes.txt")):
        out += [listing.parent / sid for sid in listing.read_text().split()]
    return out


TINY_RES = 32  # view size of the test feature store (tests/conftest.py tiny_store)


def two_rooms_mesh(up: str = "z"):
    """A two-room mesh (trimesh): an 8 x 4 m floor, 2.6 m walls, and a middle wall at x = 4 with a 1 m door at y in [1.5, 2.5]."""
    import numpy as np
    import trimesh

    B = trimesh.creation.box
    parts = [B([8, 4, 0.1], trimesh.transformations.translation_matrix([4, 2, -0.05]))]
    for center, size in [([4, -0.05, 1.3], [8.2, 0.1, 2.6]), ([4, 4.05, 1.3], [8.2, 0.1, 2.6]),
                         ([-0.05, 2, 1.3], [0.1, 4, 2.6]), ([8.05, 2, 1.3], [0.1, 4, 2.6]),
                         ([4, 0.75, 1.3], [0.1, 1.5, 2.6]), ([4, 3.25, 1.3], [0.1, 1.5, 2.6]),
                         ([4, 2, 2.35], [0.1, 1.0, 0.5]),   # lintel over the door
                         ([2, 2, 0.4], [0.8, 0.8, 0.8])]:  # a box of furniture in the first room
        parts.append(B(size, trimesh.transformations.translation_matrix(center)))
    m = trimesh.util.concatenate(parts)
    if up == "y":
        m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    return m


def tiny_rollout_setup(cl_inputs, n: int, **heads):
    """The env, a batcher, the first ``n`` train episodes with their geodesics, and a small navigator in eval mode
    (seeded; ``heads``: ModelConfig switches such as ``progress_monitor=True``) for rollout-level tests."""
    import torch

    from vlncl.agent.model import ModelConfig, Navigator
    from vlncl.agent.pipeline import build_env
    from vlncl.agent.rollout import Batcher
    from vlncl.data.r2r import load_episodes
    from vlncl.metrics import Geodesic

    env = build_env(cl_inputs)
    eps = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)[:n]
    dists = {e["scan"]: Geodesic(env.graphs[e["scan"]]) for e in eps}
    torch.manual_seed(0)
    model = Navigator(ModelConfig(vocab_size=50, feat_dim=env.obs.dim, hidden=32, heads=4, text_layers=1,
                                  cross_layers=1, **heads)).eval()
    return env, Batcher(env, env.obs.dim), eps, dists, model
