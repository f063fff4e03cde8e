#!/usr/bin/env python
"""Benchmark: the agent's evaluation with live observations (the renderer in the loop) against the store, in one run.

    MUJOCO_GL=egl python bench/bench_live.py [--scenes DIR] [--resolution 64] [--rounds 3]
    MUJOCO_GL=egl python bench/bench_live.py --checkpoint CKPT --features STORE --data DIR --scenes DIR

A small navigator is trained for a few iterations on the set's train split (store features), or a
trained checkpoint is loaded (``--checkpoint``, with the store and episodes it was trained on; the
resolution and field of view are the store's), then val_unseen is evaluated greedily three ways:

* cold: live observations with an empty memo store: every viewpoint seen is rendered, encoded and
  written through (reported per viewpoint rendered);
* warm: live observations over the memo the cold pass filled (a new provider: lookups only);
* store: the render-features store of the same settings.

Warm and store alternate ``--rounds`` times; the ratio of their episodes/s is the figure.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from vlncl.agent.env import NavEnv
    from vlncl.agent.model import ModelConfig
    from vlncl.agent.rollout import Batcher
    from vlncl.agent.trainer import TrainConfig, evaluate, train
    from vlncl.data.episodes import EpisodeConfig, make_episodes
    from vlncl.data.r2r import Graphs, load_episodes
    from vlncl.data.tokenizer import Tokenizer
    from vlncl.features.encoders import Encoder
    from vlncl.features.extract import render_features
    from vlncl.features.observations import LiveObservations, StoreObservations

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenes", default=str(ROOT / "assets" / "scenes" / "tiny"))
    p.add_argument("--resolution", type=int, default=64)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--json", help="write the figures here")
    p.add_argument("--checkpoint", help="a trained checkpoint (then --features and --data are its store and episodes)")
    p.add_argument("--features", help="the store the checkpoint was trained on (its settings are the live pass's)")
    p.add_argument("--data", help="the episode folder the checkpoint was trained on")
    a = p.parse_args()
    from vlncl.io import is_json_with

    if a.json and Path(a.json).exists() and not is_json_with(a.json, "warm_vs_store"):  # only its own figures are replaced
        p.error(f"--json {a.json}: exists and is not this benchmark's output; name another file")
    tmp = Path(tempfile.mkdtemp(prefix="vlncl-bench-live-"))
    enc = Encoder("efficientnet-lite0")
    graphs = Graphs(a.scenes)
    store_s = None
    if a.checkpoint:
        if not (a.features and a.data):
            p.error("--checkpoint needs --features and --data")
        from vlncl.agent.trainer import load_checkpoint, load_navigator
        from vlncl.features.store import read_settings

        st = read_settings(a.features)
        a.resolution, vfov = int(st["resolution"]), float(st["vfov"])
        store, data = Path(a.features), Path(a.data)
        state = load_checkpoint(a.checkpoint)
        model = load_navigator(a.checkpoint, state, "cpu")
        mcfg = model.cfg
        max_actions = int(state.get("train_config", {}).get("max_actions", 15))
        tok = Tokenizer.load(data / "vocab.txt", max_length=mcfg.max_text)
    else:
        vfov, max_actions = 60.0, 10
        store = tmp / "store.h5"
        t = time.perf_counter()
        render_features(a.scenes, store, enc, resolution=a.resolution, workers=0, progress=False)
        store_s = time.perf_counter() - t
        data = tmp / "data"
        make_episodes(a.scenes, data, EpisodeConfig.for_preset("tiny"), progress=False)
        tok = Tokenizer.load(data / "vocab.txt")
        env = NavEnv(graphs, StoreObservations(store), max_actions=max_actions)
        mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, hidden=64, heads=4, text_layers=1, cross_layers=2)
        model = train(mcfg, TrainConfig(iterations=10, batch_size=8, eval_every=10**9, ckpt_every=10**9), env, tok,
                      load_episodes(data / "R2R_train.json", graphs), tmp / "m.pt", progress=False)["model"]
    eps = load_episodes(data / "R2R_val_unseen.json", graphs)
    n = sum(len(e["instructions"]) for e in eps)

    def timed(obs) -> tuple[float, dict]:
        e = NavEnv(graphs, obs, max_actions=max_actions)
        t0 = time.perf_counter()
        m, _ = evaluate(model, e, Batcher(e, mcfg.feat_dim), tok, eps)
        return time.perf_counter() - t0, m

    memo = tmp / "memo.h5"
    live = LiveObservations(a.scenes, enc, resolution=a.resolution, vfov=vfov, memo=memo)
    cold_s, m_cold = timed(live)
    rendered = live.rendered
    live.close()
    warm, base = [], []
    for _ in range(a.rounds):
        w = LiveObservations(a.scenes, enc, resolution=a.resolution, vfov=vfov, memo=memo)
        s, m_warm = timed(w)
        assert w.rendered == 0, "the warm pass rendered"
        w.close()
        warm.append(s)
        so = StoreObservations(store)
        s, m_store = timed(so)
        so.close()
        base.append(s)
    assert m_warm == m_store == m_cold, "live and store evaluations differ"
    w, b = float(np.median(warm)), float(np.median(base))
    out = {"scenes": a.scenes, "resolution": a.resolution, "vfov": vfov, "checkpoint": a.checkpoint,
           "features": a.features, "instructions": n, "rounds": a.rounds,
           "store_episodes_per_s": round(n / b, 2), "warm_live_episodes_per_s": round(n / w, 2),
           "warm_vs_store": round(b / w, 3), "cold_s": round(cold_s, 2), "cold_viewpoints_rendered": rendered,
           "cold_s_per_rendered_viewpoint": round(cold_s / max(rendered, 1), 3),
           "render_features_s": None if store_s is None else round(store_s, 2)}
    print(f"val_unseen of {a.scenes}: {n} instructions, {a.resolution} px, medians of {a.rounds} rounds")
    print(f"store: {n / b:.2f} episodes/s; live after warm-up: {n / w:.2f} episodes/s ({b / w:.2f}x the store)")
    print(f"cold live pass: {cold_s:.1f} s, {rendered} viewpoints rendered ({cold_s / max(rendered, 1):.3f} s each, "
          "render + encode + write-through); the same metrics all three ways")
    if a.json:
        from vlncl.io import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
