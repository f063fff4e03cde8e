"""Measure one base agent under every appearance condition (the README's table of conditions).

    MUJOCO_GL=egl python tools/measure_conditions.py [--workdir vlncl-work] [--split val_unseen] \
        [--checkpoint WORKDIR/runs/base-default-seed0/model.pt] [--out results/conditions/...json]

For every registered condition it runs ``vlncl evaluate --observations live --condition NAME`` (each
viewpoint the agent reaches is rendered under the condition when first needed and written through to
that condition's store, which later runs reuse), then the random walk once (it does not look), and
writes one summary: per condition its version, the metrics, the number of instructions, the wall time,
and SR minus the default's with a paired 95% interval (the same instructions under both looks; a
bootstrap over paths, each path's instructions resampled together, 2,000 draws, seed 0). Each
evaluation's own output stays in ``WORKDIR/eval/conditions/``; one that exists is reused, so an
interrupted measurement resumes.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def successes(work: Path, preset: str, split: str, files: dict) -> dict:
    """Per condition: {path_id: [success of each of its instructions]} from the evaluations' trajectories."""
    from vlncl.config import data_path, get_preset, scenes_for
    from vlncl.data.r2r import Graphs
    from vlncl.metrics import Geodesic, success

    scenes = scenes_for(get_preset(preset), work, progress=False)
    eps = json.loads((data_path(work, scenes.name, preset, 0) / f"R2R_{split}.json").read_text())
    goal = {f"{e['path_id']}_{i}": (e["scan"], e["path"][-1], e["path_id"]) for e in eps for i in range(len(e["instructions"]))}
    graphs, geo = Graphs(scenes), {}
    out = {}
    for name, f in files.items():
        by: dict = {}
        for t in json.loads(Path(f).read_text())["trajectories"]:
            scan, g, pid = goal[t["instr_id"]]
            if scan not in geo:
                geo[scan] = Geodesic(graphs[scan])
            by.setdefault(pid, []).append(success(geo[scan], [v[0] for v in t["trajectory"]], g))
        out[name] = by
    return out


def paired_interval(a: dict, b: dict, draws: int = 2000) -> tuple[float, float]:
    """95% interval of SR(a) - SR(b), in points, resampling paths (with all their instructions) with replacement."""
    import numpy as np

    pids = sorted(set(a) & set(b))
    diff = np.array([sum(a[p]) - sum(b[p]) for p in pids], float)
    n = np.array([len(a[p]) for p in pids], float)
    rng = np.random.default_rng(0)
    idx = rng.integers(len(pids), size=(draws, len(pids)))
    est = 100.0 * diff[idx].sum(1) / n[idx].sum(1)
    return float(np.percentile(est, 2.5)), float(np.percentile(est, 97.5))


def main() -> None:
    from vlncl.io import atomic_write_json
    from vlncl.sim.conditions import CONDITIONS

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--workdir", default="vlncl-work")
    p.add_argument("--preset", default="default")
    p.add_argument("--split", default="val_unseen")
    p.add_argument("--checkpoint", help="default: WORKDIR/runs/base-<preset>-seed0/model.pt")
    p.add_argument("--conditions", help="comma-separated (default: every registered condition)")
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--out", help="summary JSON (default: results/conditions/base-<preset>-<split>.json)")
    a = p.parse_args()
    work = Path(a.workdir)
    ckpt = Path(a.checkpoint or work / "runs" / f"base-{a.preset}-seed0" / "model.pt")
    out = Path(a.out or ROOT / "results" / "conditions" / f"base-{a.preset}-{a.split}.json")
    names = a.conditions.split(",") if a.conditions else list(CONDITIONS)
    before = {}  # wall times of reused evaluations, from this tool's own earlier summary
    if out.exists():
        try:
            prev = json.loads(out.read_text())
        except (OSError, UnicodeDecodeError, ValueError):
            prev = None
        if not (isinstance(prev, dict) and isinstance(prev.get("conditions"), dict) and "random_walk" in prev):
            p.error(f"--out {out}: exists and is not a summary this tool wrote; name another file")
        before = prev["conditions"]
    evals = work / "eval" / "conditions"
    evals.mkdir(parents=True, exist_ok=True)
    vlncl = [sys.executable, "-m", "vlncl.cli"]
    common = ["--split", a.split, "--preset", a.preset, "--workdir", str(work), "-q"]

    def run(tag: str, extra: list[str]) -> tuple[dict, float | None]:
        f = evals / f"{ckpt.parent.name}-{a.split}-{tag}.json"
        wall = None
        if not f.is_file():
            t = time.perf_counter()
            subprocess.run(vlncl + ["evaluate", "--out", str(f)] + common + extra, check=True,
                           env={**os.environ}, stdout=subprocess.DEVNULL)
            wall = round(time.perf_counter() - t, 1)
            print(f"{tag}: {wall} s", flush=True)
        return json.loads(f.read_text()), wall

    rows = {}
    for name in names:
        ev, wall = run(name, ["--checkpoint", str(ckpt), "--condition", name, "--observations", "live",
                              "--threads", str(a.threads)])
        c = CONDITIONS[name]
        m = ev["metrics"]
        rows[name] = {"version": c.version, "kind": c.kind, "metrics": m,
                      "wall_s": wall if wall is not None else before.get(name, {}).get("wall_s"),
                      "instructions": len(ev["trajectories"])}
        print(f"{name:18s} SR {m['sr']:.1f}  SPL {m['spl']:.1f}  NE {m['ne']:.2f}", flush=True)
    rnd, _ = run("random", ["--checkpoint", "random"])
    if "default" in rows:
        wins = successes(work, a.preset, a.split, {n: evals / f"{ckpt.parent.name}-{a.split}-{n}.json" for n in rows})
        for name, r in rows.items():
            r["sr_minus_default"] = round(r["metrics"]["sr"] - rows["default"]["metrics"]["sr"], 2)
            lo, hi = paired_interval(wins[name], wins["default"])
            r["sr_minus_default_95"] = [round(lo, 2), round(hi, 2)]
    atomic_write_json(out, {
        "preset": a.preset, "split": a.split, "checkpoint": str(ckpt), "conditions": rows,
        "random_walk": rnd["metrics"],
        "how": "MUJOCO_GL=egl python tools/measure_conditions.py: vlncl evaluate --observations live --condition NAME "
               "for every condition, and --checkpoint random",
    })
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
