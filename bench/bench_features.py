#!/usr/bin/env python
"""Benchmark: render-features over the default set, end to end, against its ceiling.

    MUJOCO_GL=egl python bench/bench_features.py [--scenes DIR] [--resolution 128] [--workers 1 2]

Rendering and encoding each already use every core, so running them together
can at best reach 1 / (1/R + 1/E) views/s, where R is the render throughput
alone (same number of worker processes) and E the encoder throughput alone.
All three are measured in this run.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_render import _positions, workers  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default="vlncl-work/scenes/default-v1-seed0")
    ap.add_argument("--resolution", type=int, default=128)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    a = ap.parse_args()
    from vlncl.features.encoders import Encoder
    from vlncl.features.extract import render_features
    from vlncl.sim.render import select_backend

    backend = select_backend()
    scenes = Path(a.scenes)
    enc = Encoder(backend="auto")
    imgs = np.random.default_rng(0).integers(0, 255, (72 * 4, a.resolution, a.resolution, 3), dtype=np.uint8)
    enc.encode(imgs[:72])
    t = time.perf_counter()
    enc.encode(imgs)
    E = len(imgs) / (time.perf_counter() - t)
    sample = scenes / "house00"
    pos = _positions(sample, 16)
    out = {"backend": backend, "resolution": a.resolution, "encoder_backend": enc.backend, "encoder_views_per_s": round(E, 1)}
    for w in a.workers:
        R = 36 * workers(sample / "scene.xml", pos, a.resolution, w)
        ceiling = 1 / (1 / R + 1 / E)
        tmp = Path(tempfile.mkdtemp())
        s = render_features(scenes, tmp / "f.h5", enc, resolution=a.resolution, workers=w, progress=False)
        shutil.rmtree(tmp)
        out[f"workers{w}"] = {
            "render_views_per_s": round(R, 1), "ceiling_views_per_s": round(ceiling, 1),
            "end_to_end_views_per_s": s["views_per_s"], "ratio_vs_ceiling": round(s["views_per_s"] / ceiling, 2),
            "seconds": s["seconds"], "viewpoints": s["rendered_viewpoints"],
        }
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
