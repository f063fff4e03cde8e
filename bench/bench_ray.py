#!/usr/bin/env python
"""Benchmark: a run-continual sweep on Ray against the same runs one after another, in one run of this script.

    python bench/bench_ray.py [--workdir vlncl-work] [--runs 4] [--method dual-sr] [--domains 1] [--json FILE]

The default benchmark's base agent and inputs (``vlncl train-base`` makes them if missing) and a copy of its
episode folder whose val_unseen keeps the first ``--domains`` house(s), so each run is a default-preset run
(30 iterations of batch 8 per domain, then the held-out and test_unseen evaluations) of that many domains.
``--runs`` seeds of ``--method`` are then made three ways, each with the real command
(``vlncl run-continual --seeds N``) in a fresh run folder:

* ``local``: one after another in one process, torch's default threads (2 on 2 cores): how it runs today;
* ``local-1-thread``: the same with ``--threads 1`` (what each Ray task uses);
* ``ray``: ``--executor ray``, a local Ray started by the command with the machine's CPUs, 1 CPU per run;
* ``processes-by-hand``: the bare alternative, one single-run command per seed (``--threads 1``), started as
  processes by this script, as many at a time as there are CPUs.

A warm-up run first fills the base agent's score cache, so that every arm meets it warm. The figures are
wall times of the whole command, the throughput ratios (runs per second, ray over each local arm), each
arm's mean training-plus-evaluation seconds a run (from the runs' own ``timing``: what the runs cost inside
the arm, apart from starting, preparing, Ray's start and stop and the report), and
Ray's start-up overhead: ``ray.init`` of a local instance, the first trivial task, and the first task that
imports vlncl and torch (what each new worker pays once), measured apart from the sweep.

``--render-houses N`` measures render-features instead: the default set's first N houses rendered and
encoded with ``--workers 2`` and with ``--executor ray``, in the same run, and the two stores compared.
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


def _vlncl(*args: str) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "vlncl.cli", *args], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def _by_hand(commands: list[list[str]]) -> float:
    """The commands as processes, os.cpu_count() at a time (what one would do without an executor)."""
    t, pending, running = time.perf_counter(), list(commands), []
    while pending or running:
        while pending and len(running) < (os.cpu_count() or 1):
            running.append(subprocess.Popen([sys.executable, "-m", "vlncl.cli", *pending.pop(0)], stdout=subprocess.DEVNULL))
        for proc in list(running):
            if proc.poll() is not None:
                if proc.returncode:
                    raise SystemExit(f"a run failed (exit {proc.returncode})")
                running.remove(proc)
        time.sleep(0.2)
    return time.perf_counter() - t


def _one_domain_data(src: Path, dst: Path, n: int) -> list[str]:
    """The episode folder with val_unseen cut to its first n houses (the other splits as they are)."""
    shutil.copytree(src, dst)
    eps = json.loads((src / "R2R_val_unseen.json").read_text())
    scans = sorted({e["scan"] for e in eps})[:n]
    (dst / "R2R_val_unseen.json").write_text(json.dumps([e for e in eps if e["scan"] in scans]))
    return scans


def ray_overhead() -> dict:
    from vlncl.executor import ray_session

    with ray_session(None, quiet=True) as s:
        ray = s.ray

        @ray.remote(num_cpus=1)
        def nothing():
            return os.getpid()

        @ray.remote(num_cpus=1)
        def imports():
            import torch  # noqa: F401

            import vlncl.continual.protocol  # noqa: F401
            return os.getpid()

        t = time.perf_counter()
        ray.get(nothing.remote())
        first = time.perf_counter() - t
        t = time.perf_counter()
        ray.get(imports.remote())
        imp = time.perf_counter() - t
        start = s.start_s
        t = time.perf_counter()
    stop = time.perf_counter() - t
    return {"ray_init_s": round(start, 2), "first_trivial_task_s": round(first, 2),
            "first_task_importing_vlncl_and_torch_s": round(imp, 2), "shutdown_s": round(stop, 2)}


def render_part(workdir: str, houses: int) -> dict:
    """render-features of the default set's first ``houses`` houses: --workers 2 against --executor ray, same run."""
    import h5py
    import numpy as np

    from vlncl.agent.pipeline import prepare

    inp = prepare("default", workdir, progress=False)
    tmp = Path(tempfile.mkdtemp(prefix="vlncl-bench-ray-render-"))
    try:
        sub = tmp / "scenes"
        sub.mkdir()
        ids = (inp.scenes / "scenes.txt").read_text().split()[:houses]
        for sid in ids:
            shutil.copytree(inp.scenes / sid, sub / sid)
        shutil.copy(inp.scenes / "scene_set.json", sub / "scene_set.json")
        (sub / "scenes.txt").write_text("\n".join(ids) + "\n")
        common = ["render-features", "--scenes", str(sub), "--resolution", str(inp.resolution), "-q"]
        walls = {"local --workers 2": _vlncl(*common, "--out", str(tmp / "local.h5"), "--workers", "2"),
                 "ray": _vlncl(*common, "--out", str(tmp / "ray.h5"), "--executor", "ray")}
        with h5py.File(tmp / "local.h5", "r") as a, h5py.File(tmp / "ray.h5", "r") as b:
            keys = sorted(a.keys())
            same_keys = keys == sorted(b.keys())
            diff = max(float(np.abs(a[k][()].astype(np.float32) - b[k][()].astype(np.float32)).max()) for k in keys)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return {"houses": houses, "viewpoints": len(keys), "wall_s": {k: round(v, 1) for k, v in walls.items()},
            "views_per_s": {k: round(36 * len(keys) / v, 1) for k, v in walls.items()},
            "ray_over_local": round(walls["local --workers 2"] / walls["ray"], 2),
            "same_viewpoints": same_keys, "max_abs_feature_difference": diff}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--workdir", default="vlncl-work")
    p.add_argument("--runs", type=int, default=4)
    p.add_argument("--method", default="dual-sr")
    p.add_argument("--domains", type=int, default=1, help="val_unseen houses per run (default 1)")
    p.add_argument("--render-houses", type=int, default=0,
                   help="only the render-features part: this many default houses, --workers 2 against Ray")
    p.add_argument("--json", help="write the figures here")
    a = p.parse_args()
    from vlncl.io import is_json_with

    if a.json and Path(a.json).exists() and not is_json_with(a.json, "ray_over_local"):  # only its own figures are replaced
        p.error(f"--json {a.json}: exists and is not this benchmark's output; name another file")
    if a.render_houses:
        out = render_part(a.workdir, a.render_houses)
        print(json.dumps(out, indent=1))
        if a.json:
            from vlncl.io import atomic_write_json

            atomic_write_json(a.json, out)
        return
    from vlncl.agent.pipeline import base_checkpoint_path, base_is_complete, prepare, train_base

    inp = prepare("default", a.workdir, progress=False)
    base = base_checkpoint_path(a.workdir, "default")
    if not base_is_complete(base, "default"):
        train_base(inp, "default", base, progress=True)
    tmp = Path(tempfile.mkdtemp(prefix="vlncl-bench-ray-"))
    try:
        # The base checkpoint is copied so the score cache beside it is this benchmark's own.
        shutil.copy(base, tmp / "model.pt")
        data = tmp / "data"
        scans = _one_domain_data(inp.data, data, a.domains)
        common = ["run-continual", "--preset", "default", "--base", str(tmp / "model.pt"), "--scenes", str(inp.scenes),
                  "--features", str(inp.features), "--data", str(data), "--method", a.method, "-q"]
        warm = _vlncl(*common, "--seed", "1000", "--out", str(tmp / "warm-up"))
        print(f"warm-up run (fills the base agent's score cache): {warm:.1f} s", flush=True)
        arms = {"local": ["--executor", "local"], "local-1-thread": ["--executor", "local", "--threads", "1"],
                "ray": ["--executor", "ray", "--cpus-per-run", "1"]}
        walls = {}
        for name, extra in arms.items():
            walls[name] = _vlncl(*common, "--seeds", str(a.runs), "--out", str(tmp / name), *extra)
            print(f"{name}: {a.runs} runs in {walls[name]:.1f} s", flush=True)
        # The bare alternative: one single-run command per seed, started by hand as processes, CPU-count at a time.
        walls["processes-by-hand"] = _by_hand([[*common, "--threads", "1", "--seed", str(s), "--out",
                                                 str(tmp / "by-hand" / f"{a.method}-seed{s}")] for s in range(a.runs)])
        print(f"processes-by-hand: {a.runs} runs in {walls['processes-by-hand']:.1f} s", flush=True)

        def results(arm: str, seed: int) -> dict:
            if arm == "processes-by-hand":
                run = tmp / "by-hand" / f"{a.method}-seed{seed}"
            else:
                run = tmp / arm / f"{a.method}-seed{seed}" if a.runs > 1 else tmp / arm  # --seeds 1 is one run folder
            return json.loads((run / "results.json").read_text())

        def summary(arm: str, seed: int) -> dict:
            return {k: v for k, v in results(arm, seed).items() if k != "timing"}

        same = all(summary("ray", s) == summary("local-1-thread", s) for s in range(a.runs))
        # Each run's own training and evaluation seconds (its results.json timing): what the runs cost inside
        # each arm, apart from the command's start, its preparation, Ray's start and stop, and the report.
        run_s = {arm: round(sum(results(arm, s)["timing"]["train_s"] + results(arm, s)["timing"]["eval_s"]
                                for s in range(a.runs)) / a.runs, 1) for arm in walls}
        overhead = ray_overhead()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    out = {
        "what": f"{a.runs} default-preset run-continual runs ({a.method}, seeds 0-{a.runs - 1}) of {a.domains} val_unseen "
                f"domain(s) ({', '.join(scans)}), the whole command timed",
        "cpus": os.cpu_count(),
        "wall_s": {k: round(v, 1) for k, v in walls.items()},
        "ray_over_local": round(walls["local"] / walls["ray"], 2),
        "ray_over_local_1_thread": round(walls["local-1-thread"] / walls["ray"], 2),
        "processes_by_hand_over_local_1_thread": round(walls["local-1-thread"] / walls["processes-by-hand"], 2),
        "ray_over_processes_by_hand": round(walls["processes-by-hand"] / walls["ray"], 2),
        "ray_results_equal_local_1_thread": same,
        "mean_run_train_plus_eval_s": run_s,
        "ray_overhead": overhead,
    }
    print(json.dumps(out, indent=1))
    if a.json:
        from vlncl.io import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
