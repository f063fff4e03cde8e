#!/usr/bin/env python
"""Compare two train-base loss curves (the JSONL logs beside their checkpoints), bin by bin.

    python bench/loss_curve.py BEFORE.jsonl AFTER.jsonl [--bin 100] [--png curves.png] [--json out.json]

Per bin of ``--bin`` iterations: each run's mean loss, the difference, and the
noise scale, i.e. the standard error of a bin's mean from the iteration-to-iteration
spread (sample std / sqrt(n), of the two runs pooled). "Equal within noise" means
every difference is within about 2 such standard errors of the difference.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path


def read(path: str) -> list[dict]:
    return [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]


def bins(rows: list[dict], width: int, key: str) -> dict[int, list[float]]:
    out: dict[int, list[float]] = {}
    for r in rows:
        if key in r:
            out.setdefault((int(r["iter"]) - 1) // width, []).append(float(r[key]))
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--bin", type=int, default=100)
    ap.add_argument("--key", default="loss")
    ap.add_argument("--png")
    ap.add_argument("--json")
    a = ap.parse_args()
    b0, b1 = bins(read(a.before), a.bin, a.key), bins(read(a.after), a.bin, a.key)
    rows = []
    for k in sorted(set(b0) & set(b1)):
        x, y = b0[k], b1[k]
        mx, my = sum(x) / len(x), sum(y) / len(y)
        var = (sum((v - mx) ** 2 for v in x) + sum((v - my) ** 2 for v in y)) / max(1, len(x) + len(y) - 2)
        se = math.sqrt(var / len(x) + var / len(y))
        rows.append({"iterations": f"{k * a.bin + 1}-{k * a.bin + len(x)}", "before": round(mx, 4), "after": round(my, 4),
                     "diff": round(my - mx, 4), "se_diff": round(se, 4), "z": round((my - mx) / se, 2) if se else 0.0})
    print(f"| iterations | {a.key}, before | {a.key}, after | after - before | s.e. of the difference | z |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['iterations']} | {r['before']:.3f} | {r['after']:.3f} | {r['diff']:+.3f} | {r['se_diff']:.3f} | {r['z']:+.2f} |")
    if a.json:
        Path(a.json).write_text(json.dumps({"before": a.before, "after": a.after, "bin": a.bin, "key": a.key, "bins": rows}, indent=1) + "\n")
    if a.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 3.5))
        for path, label in ((a.before, "before"), (a.after, "after")):
            r = [x for x in read(path) if a.key in x]
            w = 25
            xs = [x["iter"] for x in r][w - 1 :]
            v = [x[a.key] for x in r]
            ys = [sum(v[i - w + 1 : i + 1]) / w for i in range(w - 1, len(v))]
            ax.plot(xs, ys, label=f"{label} (running mean of {w})")
        ax.set_xlabel("iteration")
        ax.set_ylabel(a.key)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
