#!/usr/bin/env python
"""Benchmark: training s/iteration of the base agent under torch thread counts and OpenMP wait policies.

    python bench/bench_threads.py --scenes SCENES --features FEATURES.h5 --data DATA [--preset default]
                                  [--iterations 30] [--out bench/results/speed/threads.json]

Each setting trains a fresh model of the preset (seed 0) in its own process: 3 untimed warm-up
iterations, then ``--iterations`` timed ones, no evaluation. The settings: 1 torch thread; 2 threads
with OpenMP's default wait policy, with ``OMP_WAIT_POLICY=PASSIVE`` (waiting threads sleep at once)
and with ``ACTIVE`` (they spin); 2 DistributedDataParallel ranks of 1 thread each under ``torchrun``
(each takes half of every batch: the code path of ``vlncl train-base --procs 2``), with the default
and the ``ACTIVE`` policy; and two 1-thread trainings side by side (their combined throughput). Every
setting runs iterations of the same model and batch size, so their times compare; the ratios are
against one process of 2 threads with the default policy (torch's default on a 2-core machine). The
timed part excludes start-up: each process's ``train`` reports the seconds of its timed iterations.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SETTINGS = [  # (name, torch threads per process, OMP_WAIT_POLICY, processes under torchrun)
    ("2 threads, default wait policy", 2, None, 1),
    ("1 thread", 1, None, 1),
    ("2 threads, OMP_WAIT_POLICY=PASSIVE", 2, "PASSIVE", 1),
    ("2 threads, OMP_WAIT_POLICY=ACTIVE", 2, "ACTIVE", 1),
    ("torchrun, 2 ranks of 1 thread (each half the batch)", 1, None, 2),
    ("torchrun, 2 ranks of 1 thread, OMP_WAIT_POLICY=ACTIVE", 1, "ACTIVE", 2),
]


def child(a) -> None:
    """Train in this process and print {"seconds": ..., "iterations": ...} of the timed part."""
    import torch

    torch.set_num_threads(a.threads)
    from vlncl.agent.model import ModelConfig
    from vlncl.agent.pipeline import PRESET_TRAIN, build_env, prepare
    from vlncl.agent.trainer import train
    from vlncl.data.r2r import load_episodes
    from vlncl.data.tokenizer import Tokenizer

    inp = prepare(a.preset, a.workdir, a.scenes, a.features, a.data, progress=False)
    env = build_env(inp)
    tok = Tokenizer.load(inp.data / "vocab.txt")
    sizes = PRESET_TRAIN[a.preset]
    mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, **sizes["model"])
    eps = load_episodes(inp.data / "R2R_train.json", env.graphs)
    out = Path(a.scratch) / "model.pt"  # the parent's scratch folder: under torchrun rank 0 writes it and every rank resumes
    from bench_agent import _train_config  # the preset's recipe, its loss weights and word dropout too

    train(mcfg, _train_config(a.preset, sizes, 3), env, tok, eps, out, progress=False)  # warm-up
    if torch.distributed.is_initialized():
        torch.distributed.barrier()  # rank 0's checkpoint is written before any rank resumes from it
    r = train(mcfg, _train_config(a.preset, sizes, 3 + a.iterations), env, tok, eps, out, progress=False)
    if int(os.environ.get("RANK", "0")) == 0:
        print(json.dumps({"seconds": r["seconds"], "iterations": a.iterations}), flush=True)


def run_child(a, threads: int, policy: str | None, ranks: int = 1) -> subprocess.Popen:
    env = {**os.environ, "OMP_NUM_THREADS": str(threads)}
    env.pop("OMP_WAIT_POLICY", None)
    if policy:
        env["OMP_WAIT_POLICY"] = policy
    launch = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc_per_node={ranks}"] if ranks > 1 else [sys.executable]
    scratch = tempfile.mkdtemp(prefix="bench-threads-", dir=a.workdir)
    argv = [*launch, __file__, "--child", "--threads", str(threads), "--scenes", a.scenes, "--features", a.features,
            "--data", a.data, "--preset", a.preset, "--workdir", a.workdir, "--iterations", str(a.iterations),
            "--scratch", scratch]
    p = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, text=True)
    p.scratch = scratch
    return p


def result(p: subprocess.Popen) -> dict:
    out, _ = p.communicate()
    shutil.rmtree(p.scratch, ignore_errors=True)
    if p.returncode != 0:
        raise SystemExit(f"a benchmark process failed (exit {p.returncode})")
    return json.loads(out.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--features", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--iterations", type=int, default=30)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--scratch", help=argparse.SUPPRESS)
    ap.add_argument("--only", help="comma-separated indices of SETTINGS to run (default: all, then the side-by-side pair)")
    ap.add_argument("--out")
    a = ap.parse_args()
    if a.child:
        child(a)
        return 0
    rows = []
    only = set(a.only.split(",")) if a.only else None
    for i, (name, threads, policy, ranks) in enumerate(SETTINGS):
        if only is not None and str(i) not in only:
            continue
        r = result(run_child(a, threads, policy, ranks))
        rows.append({"setting": name, "s_per_iteration": round(r["seconds"] / r["iterations"], 4)})
        print(f"{name:40s} {rows[-1]['s_per_iteration']:.3f} s/iteration", flush=True)
    if only is not None:
        print(json.dumps(rows, indent=1))
        return 0
    t0 = time.perf_counter()
    pair = [run_child(a, 1, None) for _ in range(2)]
    rs = [result(p) for p in pair]
    rows.append({"setting": "two 1-thread trainings side by side (per iteration of either)",
                 "s_per_iteration": round(max(r["seconds"] for r in rs) / (2 * a.iterations), 4),
                 "each_s_per_iteration": [round(r["seconds"] / r["iterations"], 4) for r in rs],
                 "wall_s": round(time.perf_counter() - t0, 1)})
    print(f"{rows[-1]['setting']:40s} {rows[-1]['s_per_iteration']:.3f} s/iteration", flush=True)
    ref = rows[0]["s_per_iteration"]
    for r in rows:
        r["speed_vs_2_threads_default"] = round(ref / r["s_per_iteration"], 3)
    report = {"preset": a.preset, "data": a.data, "iterations": a.iterations, "cpus": os.cpu_count(), "rows": rows}
    print(json.dumps(report, indent=1))
    if a.out:
        from vlncl.io import atomic_write_json

        atomic_write_json(Path(a.out), report)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
