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
    if not data_dir.is_dir():
        raise VlnclError(f"{data_dir}: {'not a folder' if data_dir.exists() else 'not found'}; expected a data folder "
                         "made by 'vlncl make-episodes' (R2R_<split>.json and vocab.txt)")
    tok = Tokenizer.load(data_dir / "vocab.txt")
    out = {"vocab_size": len(tok), "splits": {}}
    for sp in SPLITS:
        p = data_dir / f"R2R_{sp}.json"
        if not p.is_file():
            raise VlnclError(f"{p}: missing (is {data_dir} made by 'vlncl make-episodes'?)")
        eps = read_json(p, "episode file", [{**EPISODE_SHAPE, "distance": NUMBER}])
        seen: dict = {}
        for k, e in enumerate(eps):
            if e["distance"] < 0:
                raise VlnclError(f"{p}: episode path_id={e['path_id']}: field 'distance' is {e['distance']}, "
                                 "expected metres (at least 0)")
            if str(e["path_id"]) in seen:  # as load_episodes refuses it: instr_id = path_id_k names one instruction
                raise VlnclError(f"{p}: episode path_id={e['path_id']}: path_id appears twice (also episode "
                                 f"{seen[str(e['path_id'])]})")
            seen[str(e["path_id"])] = k
        words = [split_words(t) for e in eps for t in e["instructions"]]
        n_words = [len(t.split()) for e in eps for t in e["instructions"]]
        unk = sum(w not in tok.index for ws in words for w in ws)
        total = sum(len(ws) for ws in words)
        out["splits"][sp] = {
            "word_types": len({w for ws in words for w in ws if w[0].isalnum()}),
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
    head = (f"{'split':<12} {'episodes':>8} {'scenes':>6} {'edges':>6} {'metres':>7} {'words':>6} {'types':>6} "
            f"{'<unk>':>7}")
    rows = [head, "-" * len(head)]
    for sp, s in stats["splits"].items():
        rows.append(f"{sp:<12} {s['episodes']:>8} {s['scenes']:>6} {s['mean_edges']:>6.2f} {s['mean_metres']:>7.2f} "
                    f"{s['mean_words']:>6.1f} {s['word_types']:>6} {100 * s['unk_share']:>6.2f}%")
    rows.append(f"vocabulary: {stats['vocab_size']} tokens (from train); words: mean whitespace-separated words per "
                "instruction; types: distinct words (punctuation left out)")
    return "\n".join(rows)


REF_SHAPE = [{"instructions": [str]}]  # an R2R file: a list of episodes, each with its instructions


def language_profile(texts: list[str]) -> dict:
    """Length distribution, word types and the most frequent bigrams of a set of instructions."""
    from collections import Counter

    words = [[w for w in split_words(t) if w[0].isalnum()] for t in texts]
    lengths = np.array([len(t.split()) for t in texts], float)
    bigrams = Counter((a, b) for ws in words for a, b in zip(ws, ws[1:]))
    total = max(sum(bigrams.values()), 1)
    return {"instructions": len(texts), "word_types": len({w for ws in words for w in ws}),
            "mean_words": float(lengths.mean()) if len(texts) else 0.0,
            "length_quantiles": {q: float(np.percentile(lengths, q)) for q in (5, 25, 50, 75, 95)} if len(texts) else {},
            "top_bigrams": [(f"{a} {b}", round(100.0 * n / total, 2)) for (a, b), n in bigrams.most_common(20)],
            "_lengths": lengths.tolist()}


def compare_language(data_dir: str | Path, reference: str | Path) -> dict:
    """Our train instructions beside a real R2R file's (``--compare R2R_train.json``)."""
    ref = Path(reference)
    eps = read_json(ref, "R2R file to compare with", REF_SHAPE)
    if not eps:
        raise VlnclError(f"{ref}: holds no episodes (an empty list)")
    ours = read_json(Path(data_dir) / "R2R_train.json", "episode file", REF_SHAPE)
    return {"ours": language_profile([t for e in ours for t in e["instructions"]]),
            "reference": language_profile([t for e in eps for t in e["instructions"]]), "reference_path": str(ref)}


def format_compare(cmp: dict) -> str:
    o, r = cmp["ours"], cmp["reference"]
    rows = [f"{'':<22} {'train (ours)':>14} {Path(cmp['reference_path']).name:>20}",
            f"{'instructions':<22} {o['instructions']:>14} {r['instructions']:>20}",
            f"{'word types':<22} {o['word_types']:>14} {r['word_types']:>20}",
            f"{'mean words':<22} {o['mean_words']:>14.1f} {r['mean_words']:>20.1f}"]
    for q in (5, 25, 50, 75, 95):
        rows.append(f"{f'length, {q}th percentile':<22} {o['length_quantiles'][q]:>14.0f} {r['length_quantiles'][q]:>20.0f}")
    rows.append("")
    rows.append(f"{'top bigrams (ours)':<30} {'%':>6}   {'top bigrams (' + Path(cmp['reference_path']).name + ')':<34} {'%':>6}")
    for (a, pa), (b, pb) in zip(o["top_bigrams"], r["top_bigrams"]):
        rows.append(f"{a:<30} {pa:>6.2f}   {b:<34} {pb:>6.2f}")
    shared = {a for a, _ in o["top_bigrams"]} & {b for b, _ in r["top_bigrams"]}
    rows.append(f"{len(shared)} of the top 20 bigrams are shared")
    return "\n".join(rows)


def draw_histograms(stats: dict, out: str | Path, compare: dict | None = None) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for sp, s in stats["splits"].items():
        if not s["episodes"]:  # an empty split has no distribution to draw (its row of the table says 0)
            continue
        axes[0].hist(s["_lengths"], bins=range(0, 50, 2), histtype="step", label=sp, density=True)
        axes[1].hist(s["_edges"], bins=np.arange(0.5, 9.5), histtype="step", label=sp, density=True)
        axes[2].hist(s["_metres"], bins=range(0, 24), histtype="step", label=sp, density=True)
    if compare is not None:
        axes[0].hist(compare["reference"]["_lengths"], bins=range(0, 50, 2), histtype="stepfilled", alpha=0.25,
                     color="k", label=Path(compare["reference_path"]).name, density=True)
    for ax, t in zip(axes, ["instruction length (words)", "path length (edges)", "path length (m)"]):
        ax.set_xlabel(t)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    atomic_write_bytes(out, buf.getvalue())
    return Path(out)
