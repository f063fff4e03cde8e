"""Measure one base agent under every appearance condition (the README's table of conditions).

    MUJOCO_GL=egl python tools/measure_conditions.py [--workdir vlncl-work] [--split val_unseen] \
        [--checkpoint WORKDIR/runs/base-default-seed0/model.pt] [--out results/conditions/...json]

For every registered condition it runs ``vlncl evaluate --observations live --condition NAME`` (each
viewpoint the agent reaches is rendered under the condition when first needed and written through to
that condition's store, which later runs reuse), then the random walk once (it does not look), and
writes one summary: per condition its version, the store, the metrics, the number of instructions, the
wall time, and SR minus the default's. Each evaluation's own output stays in
``WORKDIR/eval/conditions/``; one that exists is reused, so an interrupted measurement resumes.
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
        rows[name] = {"version": c.version, "kind": c.kind, "metrics": m, "wall_s": wall,
                      "instructions": len(ev["trajectories"])}
        print(f"{name:18s} SR {m['sr']:.1f}  SPL {m['spl']:.1f}  NE {m['ne']:.2f}", flush=True)
    rnd, _ = run("random", ["--checkpoint", "random"])
    if "default" in rows:
        for r in rows.values():
            r["sr_minus_default"] = round(r["metrics"]["sr"] - rows["default"]["metrics"]["sr"], 2)
    atomic_write_json(out, {
        "preset": a.preset, "split": a.split, "checkpoint": str(ckpt), "conditions": rows,
        "random_walk": rnd["metrics"],
        "how": "MUJOCO_GL=egl python tools/measure_conditions.py: vlncl evaluate --observations live --condition NAME "
               "for every condition, and --checkpoint random",
    })
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
