#!/usr/bin/env python
"""Benchmark: training iterations/s, evaluation episodes/s, and the share of time spent in observation lookup.

    python bench/bench_agent.py [--preset default] [--workdir vlncl-work] [--iterations 20]

Runs on the preset's feature store (built by train-base if missing). Observation
lookup time is measured by timing every call of the provider's ``features``.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path


class Timed:
    """Wraps an observation provider and accumulates the seconds spent in ``features``."""

    def __init__(self, inner):
        self.inner, self.dim, self.seconds, self.calls = inner, inner.dim, 0.0, 0

    def features(self, scan, vp):
        t = time.perf_counter()
        f = self.inner.features(scan, vp)
        self.seconds += time.perf_counter() - t
        self.calls += 1
        return f


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--iterations", type=int, default=20)
    ap.add_argument("--eval-episodes", type=int, default=96)
    a = ap.parse_args()
    from vlncl.agent.model import ModelConfig
    from vlncl.agent.pipeline import PRESET_TRAIN, build_env, prepare
    from vlncl.agent.rollout import Batcher
    from vlncl.agent.trainer import TrainConfig, evaluate, train
    from vlncl.data.r2r import load_episodes
    from vlncl.data.tokenizer import Tokenizer

    inp = prepare(a.preset, a.workdir, progress=False)
    env = build_env(inp)
    env.obs = Timed(env.obs)
    tok = Tokenizer.load(inp.data / "vocab.txt")
    sizes = PRESET_TRAIN[a.preset]
    mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, **sizes["model"])
    tcfg = TrainConfig(**{**sizes["train"], "iterations": a.iterations, "eval_every": 10**9, "ckpt_every": 10**9})
    eps = load_episodes(inp.data / "R2R_train.json", env.graphs)
    with tempfile.TemporaryDirectory() as d:
        t = time.perf_counter()
        r = train(mcfg, tcfg, env, tok, eps, Path(d) / "ck.pt", progress=False)
        train_s = time.perf_counter() - t
    obs_train = env.obs.seconds
    env.obs.seconds = 0.0
    val = load_episodes(inp.data / "R2R_val_unseen.json", env.graphs)
    t = time.perf_counter()
    evaluate(r["model"], env, Batcher(env, mcfg.feat_dim), tok, val, limit=a.eval_episodes)
    eval_s = time.perf_counter() - t
    print(json.dumps({
        "preset": a.preset, "hidden": mcfg.hidden, "batch_size": tcfg.batch_size,
        "train_iterations_per_s": round(a.iterations / train_s, 3),
        "train_obs_lookup_share": round(obs_train / train_s, 3),
        "eval_episodes_per_s": round(a.eval_episodes / eval_s, 2),
        "eval_obs_lookup_share": round(env.obs.seconds / eval_s, 3),
    }, indent=1))


if __name__ == "__main__":
    main()
