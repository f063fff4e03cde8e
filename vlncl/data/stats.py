"""``dataset-stats``: per-split figures of an episode folder, and a histogram PNG."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import NUMBER, atomic_write_bytes, read_json
from .episodes import SPLITS
from .r2r import EPISODE_SHAPE
from .tokenizer import Tokenizer, split_words


def dataset_stats(data_dir: str | Path) -> dict:
    data_dir = Path(data_dir)
    tok = Tokenizer.load(data_dir / "vocab.txt")
    out = {"vocab_size": len(tok), "splits": {}}
    for sp in SPLITS:
        p = data_dir / f"R2R_{sp}.json"
        if not p.is_file():
            raise VlnclError(f"{p}: missing (is {data_dir} made by 'vlncl make-episodes'?)")
        eps = read_json(p, "episode file", [{**EPISODE_SHAPE, "distance": NUMBER}])
        for k, e in enumerate(eps):
            if e["distance"] < 0:
                raise VlnclError(f"{p}: episode path_id={e['path_id']}: field 'distance' is {e['distance']}, "
                                 "expected metres (at least 0)")
        words = [split_words(t) for e in eps for t in e["instructions"]]
        n_words = [len(t.split()) for e in eps for t in e["instructions"]]
        unk = sum(w not in tok.index for ws in words for w in ws)
        total = sum(len(ws) for ws in words)
        out["splits"][sp] = {
            "episodes": len(eps),
            "instructions": len(n_words),
            "scenes": len({e["scan"] for e in eps}),
            "mean_edges": float(np.mean([len(e["path"]) - 1 for e in eps])) if eps else 0.0,
            "mean_metres": float(np.mean([e["distance"] for e in eps])) if eps else 0.0,
            "mean_words": float(np.mean(n_words)) if n_words else 0.0,
            "unk_share": unk / total if total else 0.0,
            "_lengths": n_words,
            "_edges": [len(e["path"]) - 1 for e in eps],
            "_metres": [e["distance"] for e in eps],
        }
    return out


def format_stats(stats: dict) -> str:
    head = f"{'split':<12} {'episodes':>8} {'scenes':>6} {'edges':>6} {'metres':>7} {'words':>6} {'<unk>':>7}"
    rows = [head, "-" * len(head)]
    for sp, s in stats["splits"].items():
        rows.append(f"{sp:<12} {s['episodes']:>8} {s['scenes']:>6} {s['mean_edges']:>6.2f} {s['mean_metres']:>7.2f} "
                    f"{s['mean_words']:>6.1f} {100 * s['unk_share']:>6.2f}%")
    rows.append(f"vocabulary: {stats['vocab_size']} tokens (from train)")
    return "\n".join(rows)


def draw_histograms(stats: dict, out: str | Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for sp, s in stats["splits"].items():
        axes[0].hist(s["_lengths"], bins=range(0, 50, 2), histtype="step", label=sp, density=True)
        axes[1].hist(s["_edges"], bins=np.arange(0.5, 9.5), histtype="step", label=sp, density=True)
        axes[2].hist(s["_metres"], bins=range(0, 24), histtype="step", label=sp, density=True)
    for ax, t in zip(axes, ["instruction length (words)", "path length (edges)", "path length (m)"]):
        ax.set_xlabel(t)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    atomic_write_bytes(out, buf.getvalue())
    return Path(out)
