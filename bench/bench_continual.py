#!/usr/bin/env python
"""Benchmark: iterations/s of every continual strategy against finetune, measured in one run (the overhead ratio).

    python bench/bench_continual.py [--preset default] [--workdir vlncl-work] [--iterations 6] [--methods all]
                                    [--against HEAD~1]

Each strategy starts from the preset's base checkpoint (train-base makes it if
missing), learns the first val_unseen domain for two iterations so that its
memory / Fisher / stored logits exist, then the timed part: ``--iterations``
steps of the second domain and its end-of-domain hook (Fisher estimation,
perplexity scoring, logit storing and outer steps all count). Evaluation is
not timed: it is the same for every strategy. ``--against REV`` measures every
strategy with REV's ``vlncl`` too, in the same run (one method at a time,
alternating), and prints each strategy's speed-up.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--iterations", type=int, default=6)
    ap.add_argument("--methods", default="all")
    ap.add_argument("--against", help="also measure this commit, method by method, and print the speed-ups")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.against and not a.worker:
        return against(a)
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
    if a.worker:
        import vlncl

        print(json.dumps({"vlncl": str(Path(vlncl.__file__).parent.parent), "rows": rows}))
        return
    ft = next((r for r in rows if r["method"] == "finetune"), None)
    print(f"\n{a.preset} preset, {cfg.iterations} iterations per domain, batch {cfg.batch_size} + replay {cfg.replay_size}, "
          f"torch threads {torch.get_num_threads()}")
    print("| Method | s / iteration | end-of-domain s | s / domain | × finetune |")
    print("|---|---|---|---|---|")
    for r in rows:
        ratio = f"{r['domain_s'] / ft['domain_s']:.2f}" if ft else "–"
        print(f"| {r['method']} | {r['s_per_it']:.2f} | {r['after_domain_s']:.1f} | {r['domain_s']:.0f} | {ratio} |")


def against(a) -> None:
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from against import commit_of, run_side, worktree

    from vlncl.continual import available

    methods = available() if a.methods == "all" else a.methods.split(",")
    base = [f"--preset={a.preset}", f"--workdir={Path(a.workdir).resolve()}", f"--iterations={a.iterations}"]
    table = []
    with worktree(a.against) as tree:
        for m in methods:
            old = run_side(__file__, tree, [*base, f"--methods={m}"])["rows"][0]
            new = run_side(__file__, None, [*base, f"--methods={m}"])["rows"][0]
            table.append((m, old, new))
            print(json.dumps({"method": m, a.against: old, "this": new}), flush=True)
    print(f"\n{a.preset} preset, {a.iterations} timed iterations per method; {a.against} = {commit_of(a.against)}, "
          f"this = {commit_of('HEAD')}")
    print(f"| Method | s / iteration, {a.against} | s / iteration, this | speed-up | end-of-domain s, {a.against} | end-of-domain s, this |")
    print("|---|---|---|---|---|---|")
    for m, old, new in table:
        print(f"| {m} | {old['s_per_it']:.2f} | {new['s_per_it']:.2f} | {old['s_per_it'] / new['s_per_it']:.2f}x | "
              f"{old['after_domain_s']:.1f} | {new['after_domain_s']:.1f} |")


if __name__ == "__main__":
    main()
