#!/usr/bin/env python
"""Benchmark: iterations/s of every continual strategy against finetune, measured in one run (the overhead ratio).

    python bench/bench_continual.py [--preset default] [--workdir vlncl-work] [--iterations 6] [--methods all]

Each strategy starts from the preset's base checkpoint (train-base makes it if
missing), learns the first val_unseen domain for two iterations so that its
memory / Fisher / stored logits exist, then the timed part: ``--iterations``
steps of the second domain and its end-of-domain hook (Fisher estimation,
perplexity scoring, logit storing and outer steps all count). Evaluation is
not timed: it is the same for every strategy.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--iterations", type=int, default=6)
    ap.add_argument("--methods", default="all")
    a = ap.parse_args()
    from vlncl.agent.pipeline import base_checkpoint_path, base_is_complete, prepare, train_base
    from vlncl.continual import PRESET_CONTINUAL, available
    from vlncl.continual.protocol import Run

    inp = prepare(a.preset, a.workdir, progress=False)
    base = base_checkpoint_path(a.workdir, a.preset)
    if not base_is_complete(base, a.preset):
        train_base(inp, a.preset, base, progress=True)
    cfg = PRESET_CONTINUAL[a.preset]
    methods = available() if a.methods == "all" else a.methods.split(",")
    if "finetune" in methods:
        methods = ["finetune"] + [m for m in methods if m != "finetune"]
    rows = []
    for m in methods:
        run = Run(m, "val_unseen", inp, base, cfg)
        s = run.strategy

        def steps(j, n, seed):
            for it in range(n):
                rng = np.random.default_rng([seed, j, it])
                torch.manual_seed(it)
                s.step(j, s.draw(j, rng), rng, torch.Generator().manual_seed(it))

        s.before_domain(0, np.random.default_rng(0))
        steps(0, 2, 0)
        s.after_domain(0, np.random.default_rng(0))
        s.before_domain(1, np.random.default_rng(1))
        t = time.perf_counter()
        steps(1, a.iterations, 1)
        t_steps = time.perf_counter() - t
        t = time.perf_counter()
        s.after_domain(1, np.random.default_rng(1))
        t_after = time.perf_counter() - t
        per_domain = t_steps / a.iterations * cfg.iterations + t_after
        rows.append({"method": m, "s_per_it": round(t_steps / a.iterations, 3), "it_per_s": round(a.iterations / t_steps, 3),
                     "after_domain_s": round(t_after, 2), "domain_s": round(per_domain, 1)})
        print(json.dumps(rows[-1]), flush=True)
    ft = next((r for r in rows if r["method"] == "finetune"), None)
    print(f"\n{a.preset} preset, {cfg.iterations} iterations per domain, batch {cfg.batch_size} + replay {cfg.replay_size}, "
          f"torch threads {torch.get_num_threads()}")
    print("| Method | s / iteration | end-of-domain s | s / domain | × finetune |")
    print("|---|---|---|---|---|")
    for r in rows:
        ratio = f"{r['domain_s'] / ft['domain_s']:.2f}" if ft else "–"
        print(f"| {r['method']} | {r['s_per_it']:.2f} | {r['after_domain_s']:.1f} | {r['domain_s']:.0f} | {ratio} |")


if __name__ == "__main__":
    main()
