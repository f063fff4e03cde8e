#!/usr/bin/env python
"""Benchmark: seconds to build one default house, and the whole default set.

    python bench/bench_scenes.py [--workdir vlncl-work] [--workers 2]

Times (wall clock, this machine) go to stdout as JSON. The comparison baseline
is the bare MuJoCo compile of the same scene (``MjSpec.from_file().compile()``),
measured in the same run, to show what share of a build is geometry + ray casts
rather than MuJoCo itself.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path

from vlncl.scenes.builder import build_house
from vlncl.scenes.sets import build_set, get_set


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--houses", type=int, default=5, help="single houses timed (median reported)")
    a = ap.parse_args()

    import mujoco

    s = get_set("default")
    params = s.house_params(s.seed)[: a.houses]
    single, compile_only = [], []
    for p in params:
        out = Path(tempfile.mkdtemp())
        t = time.perf_counter()
        build_house(p, out)
        single.append(time.perf_counter() - t)
        t = time.perf_counter()
        mujoco.MjSpec.from_file(str(out / "scene.xml")).compile()
        compile_only.append(time.perf_counter() - t)
        shutil.rmtree(out)
    single.sort()
    compile_only.sort()

    out = Path(tempfile.mkdtemp()) / "default"
    t = time.perf_counter()
    build_set("default", out, workers=1, progress=False)
    whole_1 = time.perf_counter() - t
    shutil.rmtree(out)
    t = time.perf_counter()
    build_set("default", out, workers=a.workers, progress=False)
    whole_n = time.perf_counter() - t
    size_mb = sum(f.stat().st_size for f in out.rglob("*") if f.is_file()) / 1e6
    shutil.rmtree(out.parent)
    print(json.dumps({
        "one_house_s_median": round(single[len(single) // 2], 3),
        "bare_mujoco_compile_s_median": round(compile_only[len(compile_only) // 2], 4),
        "compile_share_of_build": round(compile_only[len(compile_only) // 2] / single[len(single) // 2], 3),
        "default_set_s_1_worker": round(whole_1, 1),
        f"default_set_s_{a.workers}_workers": round(whole_n, 1),
        "default_set_size_mb": round(size_mb, 1),
        "houses": s.n_houses,
    }, indent=1))


if __name__ == "__main__":
    main()
