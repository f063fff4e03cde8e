#!/usr/bin/env python
"""Does the base agent read the language? Full against instruction-blind, and a counterfactual attribute probe.

    python bench/language_probe.py --checkpoint RUN/model.pt [--blind-checkpoint RUN_BLIND/model.pt]
                                   --data DATA [--preset default] [--workdir vlncl-work] [--split val_unseen]
                                   [--out bench/results/language/probe.json]

For the split's instructions that say a colour or a material word (episode versions 2 to 4), each such word is
swapped for another word of its kind (colours for colours, floor materials for floor materials; seeded),
and the agent is scored on the original and on the swapped instructions (the paths and everything else
unchanged). The SR drop is what the attribute words were worth to it. With ``--blind-checkpoint`` the
instruction-blind agent's SR on the whole split is reported beside the full agent's, and their ratio.
"""

from __future__ import annotations

import argparse
import copy
import json
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

COLOURS = ("white", "black", "grey", "brown", "beige", "red", "orange", "yellow", "green", "blue", "purple", "pink")
MATERIALS = ("wooden", "carpeted", "tiled", "stone")
SPELLINGS = {"gray": "grey", "hardwood": "wooden", "wood": "wooden", "tile": "tiled"}  # episode version 3's other words


TONES = {"dark": "light", "deep": "light", "light": "dark", "pale": "dark"}  # episode version 5: 'the dark blue sofa'


def swap_attributes(text: str, rng) -> tuple[str, int]:
    """``text`` with every colour and material word replaced by another of its kind, and every tone before a colour
    (version 5) by the opposite one; and how many were replaced."""
    n = 0

    def repl(m):
        nonlocal n
        w = m.group(0)
        n += 1
        if w in TONES:
            return TONES[w]
        canon = SPELLINGS.get(w, w)
        pool = COLOURS if canon in COLOURS else MATERIALS
        return str(rng.choice([x for x in pool if x != canon]))  # another attribute, not a synonym of this one

    colours = "|".join(COLOURS + ("gray",))
    words = "|".join(COLOURS + MATERIALS + tuple(SPELLINGS))
    # a tone only where it qualifies a colour ('light' also names fixtures: 'the ceiling light')
    return re.sub(rf"\b(?:(?:{'|'.join(TONES)})(?= (?:{colours})\b)|{words})\b", repl, text), n


def main() -> int:
    import numpy as np

    from vlncl.agent.pipeline import build_env, prepare
    from vlncl.agent.rollout import Batcher
    from vlncl.agent.trainer import evaluate, load_checkpoint, load_navigator
    from vlncl.data.r2r import load_episodes
    from vlncl.data.tokenizer import Tokenizer
    from vlncl.io import atomic_write_json

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--blind-checkpoint")
    ap.add_argument("--data", required=True)
    ap.add_argument("--scenes", help="scene-set folder (default: the preset's set)")
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--split", default="val_unseen")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out")
    a = ap.parse_args()
    if a.out:  # a file there that this probe did not write is refused before any work
        from vlncl.io import check_own_file, read_json

        from vlncl.errors import VlnclError

        try:
            check_own_file(a.out, "language_probe", lambda p: {"full_sr", "probed_instructions"} <= set(read_json(p, "probe")))
        except VlnclError as e:
            raise SystemExit(f"language_probe: error: {e}") from None
    inp = prepare(a.preset, a.workdir, a.scenes, data=a.data, progress=False)
    env = build_env(inp)
    tok = Tokenizer.load(Path(a.data) / "vocab.txt")
    eps = load_episodes(Path(a.data) / f"R2R_{a.split}.json", env.graphs)

    def score(ckpt, episodes, blind=False):
        st = load_checkpoint(ckpt)
        model = load_navigator(ckpt, st, "cpu")
        return evaluate(model, env, Batcher(env, model.cfg.feat_dim), tok, episodes, blind=blind)[0]

    # One instruction per episode copy, so that only instructions with attribute words are probed.
    rng = np.random.default_rng(a.seed)
    orig, swapped, words = [], [], 0
    for e in eps:
        for k, t in enumerate(e["instructions"]):
            s, n = swap_attributes(t, rng)
            if n:
                words += n
                one = {**copy.deepcopy(e), "instructions": [t], "path_id": f"{e['path_id']}_{k}"}
                orig.append(one)
                swapped.append({**one, "instructions": [s]})
    full_all = score(a.checkpoint, eps)
    res = {"checkpoint": a.checkpoint, "data": a.data, "split": a.split, "instructions": sum(len(e["instructions"]) for e in eps),
           "full_sr": full_all["sr"], "probed_instructions": len(orig), "swapped_words": words}
    if orig:
        so, ss = score(a.checkpoint, orig), score(a.checkpoint, swapped)
        res.update(probe_sr_original=so["sr"], probe_sr_swapped=ss["sr"], probe_sr_drop=so["sr"] - ss["sr"])
    if a.blind_checkpoint:
        b = score(a.blind_checkpoint, eps, blind=True)
        res.update(blind_checkpoint=a.blind_checkpoint, blind_sr=b["sr"],
                   full_over_blind=res["full_sr"] / b["sr"] if b["sr"] else None)
    print(json.dumps(res, indent=1))
    if a.out:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_json(a.out, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
