#!/usr/bin/env python
"""Benchmark: does the pretrained encoder recognise the rendered furniture?

    MUJOCO_GL=osmesa python bench/bench_recognition.py [--set default] [--scenes DIR] [--resolution 224]
                                                       [--out bench/results/recognition-<version>]

For every object of every house, a view is aimed at it from the nearest viewpoint that frames it
(``vlncl.features.recognition``), and the encoder's own ImageNet head names it. Written to ``--out``:
``summary.json`` (top-1 / top-5 per category, the mean over the categories that have an ImageNet
equivalent, the commonest answers, render and classify seconds) and ``contact_sheet.jpg`` (two
examples per category, with its label and the classifier's top-1 answer: green when an ImageNet
equivalent is in the top 5, red when not, grey for categories without one).

The comparison baseline for speed is the same renderer drawing the same views; recognition itself
has no baseline other than chance (5 / 1000 for top-5 of a single class).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np


def contact_sheet(sightings, path: Path, per_category: int = 2, tile: int = 128) -> None:
    import cv2

    from vlncl.io import atomic_write_bytes

    chosen = []
    for cat in sorted({x.category for x in sightings}):
        chosen += [x for x in sightings if x.category == cat and x.image is not None][:per_category]
    tiles = []
    for x in chosen:
        im = cv2.resize(x.image, (tile, tile), interpolation=cv2.INTER_AREA).copy()
        ok = x.hit(5)
        cv2.rectangle(im, (0, 0), (tile - 1, 15), (0, 0, 0), -1)
        cv2.putText(im, x.category[:18], (3, 11), cv2.FONT_HERSHEY_SIMPLEX, 0.36, (255, 255, 255), 1)
        cv2.rectangle(im, (0, tile - 16), (tile - 1, tile - 1), (0, 0, 0), -1)
        colour = (120, 255, 120) if ok else (255, 160, 160) if x.scored else (200, 200, 200)
        cv2.putText(im, (x.top[0] if x.top else "-")[:20], (3, tile - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.36, colour, 1)
        tiles.append(im)
    cols = 8
    while len(tiles) % cols:
        tiles.append(np.zeros((tile, tile, 3), np.uint8))
    grid = np.concatenate([np.concatenate(tiles[i : i + cols], 1) for i in range(0, len(tiles), cols)], 0)
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(grid, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 88])
    atomic_write_bytes(path, buf.tobytes())


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", default="default", help="registered scene set, built under --workdir if missing")
    ap.add_argument("--scenes", help="a built scene-set folder (instead of --set)")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--resolution", type=int, default=224, help="view size in pixels (the network's native 224)")
    ap.add_argument("--vfov", type=float, default=60.0)
    ap.add_argument("--out", help="output folder (default bench/results/recognition-<version>)")
    ap.add_argument("--encoder-v1", action="store_true",
                    help="wire the weights as encoder version 1 did (Swish, ImageNet mean/std), for the comparison")
    a = ap.parse_args()

    from vlncl.features.encoders import Encoder
    from vlncl.features.recognition import IMAGENET_EQUIVALENTS, aimed_views, classify, summarise
    from vlncl.io import atomic_write_json
    from vlncl.scenes.sets import build_set, get_set

    if a.scenes:
        scenes = Path(a.scenes)
    else:
        s = get_set(a.set)
        scenes = Path(a.workdir) / "scenes" / f"{s.version}-seed{s.seed}"
        if not (scenes / "scenes.txt").is_file():
            build_set(a.set, scenes, workers=2, progress=False)
    version = json.loads((scenes / "scene_set.json").read_text()).get("version", scenes.name)
    out = Path(a.out or Path(__file__).parent / "results" / f"recognition-{version}")
    enc = Encoder(backend="auto")
    if a.encoder_v1:  # the network every store before the fix was made with
        from vlncl.features.encoders import IMAGENET_MEAN, IMAGENET_STD, _with_preprocess

        enc = Encoder(backend="torch")
        enc.core.net.set_swish(memory_efficient=False)
        enc.module = _with_preprocess(enc.core, IMAGENET_MEAN, IMAGENET_STD)
        out = out.with_name(out.name + "-encoder-v1")
    t0 = time.perf_counter()
    sightings = []
    for sid in (scenes / "scenes.txt").read_text().split():
        sightings += aimed_views(scenes / sid, a.resolution, a.vfov)
    t_render = time.perf_counter() - t0
    t0 = time.perf_counter()
    classify(sightings, enc)
    t_classify = time.perf_counter() - t0
    summary = summarise(sightings)
    summary.update({
        "scene_set": version, "resolution": a.resolution, "vfov": a.vfov,
        "encoder": {**enc.describe(), **({"encoder_version": 1} if a.encoder_v1 else {})},
        "objects": len(sightings), "objects_seen": sum(x.image is not None for x in sightings),
        "render_s": round(t_render, 1), "classify_s": round(t_classify, 1),
        "imagenet_equivalents": {k: list(v) for k, v in IMAGENET_EQUIVALENTS.items()},
    })
    atomic_write_json(out / "summary.json", summary)
    contact_sheet(sightings, out / "contact_sheet.jpg")
    print(f"{'category':<16} {'objects':>7} {'top-1':>6} {'top-5':>6}  commonest top-1 answers")
    for cat, row in summary["categories"].items():
        t1 = f"{100 * row['top1']:.0f}%" if "top1" in row else "-"
        t5 = f"{100 * row['top5']:.0f}%" if "top5" in row else "-"
        answers = ", ".join(f"{n} ({c})" for n, c in row["top1_answers"])
        print(f"{cat:<16} {row['seen']:>7} {t1:>6} {t5:>6}  {answers}")
    print(f"mean over {len(summary['scored_categories'])} categories with an ImageNet class: "
          f"top-1 {100 * summary['mean_top1']:.1f}%, top-5 {100 * summary['mean_top5']:.1f}%")
    print(f"wrote {out}/summary.json and contact_sheet.jpg")


if __name__ == "__main__":
    main()
