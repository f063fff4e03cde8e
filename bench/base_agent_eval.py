"""The base agent's table: full, instruction-blind and random-walk agents on the full val splits, over seeds.

Each checkpoint is evaluated with ``vlncl evaluate`` (greedy, every instruction of val_seen and val_unseen);
the random walk once per seed. The output JSON keeps every run's metrics, the per-seed ratio of the full
agent's val_unseen SR over the blind agent's (full and blind paired by seed), and the training recipe;
``vlncl.report.base_agent_table`` prints the README's table from it, and ``vlncl.report.walk_table`` how each
agent walked on val_unseen by path length (``tests/test_readme_tables.py`` checks that the README shows what
they print).

    python bench/base_agent_eval.py --full runs/base-seed0/model.pt --blind runs/blind-seed0/model.pt \
        [--full ... --blind ...] --data DATA [--data ...] --scenes SCENES --workdir W --out results/base-agent/NAME.json

``--data`` once evaluates every seed on those episodes; once per ``--full`` (in the same order), each seed on its
own: ``train-base --seed N`` makes and trains on episodes of seed N (``DATA`` ends in ``-seedN-e5``), whose
vocabulary is not seed 0's.

``train`` records the full agents' recipe; ``blind_train`` the blind agents' where it differs (a loss that only an
instruction can satisfy, such as ``weights.stop_contrast``, is left out of the blind agent's recipe).

``--weights train_model`` evaluates the raw weights of checkpoints trained with a weight average (``train.ema``):
their ``model`` is the average, their ``train_model`` the last iterate. Both come from one training run, so the
two evaluations are a paired comparison of the average against the weights it was made from.
"""

from __future__ import annotations

import argparse
import functools
import json
import subprocess
import sys
import tempfile
from pathlib import Path

SPLITS = ("val_seen", "val_unseen")


def evaluate(checkpoint: str, split: str, a, seed: int, tmp: Path, data: str) -> dict:
    out = tmp / f"{Path(checkpoint).parent.name}-{Path(checkpoint).stem}-{split}-{seed}.json"
    cmd = [sys.executable, "-m", "vlncl.cli", "evaluate", "--checkpoint", checkpoint, "--split", split, "--out", str(out),
           "--data", data, "--scenes", a.scenes, "--workdir", a.workdir, "--preset", a.preset, "--seed", str(seed),
           "-q"] + (["--features", a.features] if a.features else []) + (["--threads", str(a.threads)] if a.threads else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    doc = json.loads(out.read_text())
    return {"instructions": len(doc["trajectories"]), "metrics": {k: round(v, 3) for k, v in sorted(doc["metrics"].items())},
            "sr_by_edges": by_edges(doc["trajectories"], split, a, data)}


@functools.lru_cache(maxsize=None)
def _geodesic(scenes: str, scan: str):
    from vlncl.data.r2r import Graphs
    from vlncl.metrics import Geodesic

    return Geodesic(Graphs(scenes)[scan])


@functools.lru_cache(maxsize=None)
def _episodes(data: str, split: str) -> dict:
    return {str(e["path_id"]): e for e in json.loads((Path(data) / f"R2R_{split}.json").read_text())}


def by_edges(trajectories: list[dict], split: str, a, data: str) -> dict:
    """By the reference path's number of edges: the instruction count, SR, and how the agent walked.

    ``moves``: the mean number of edges walked. ``first_move_closer``: the share of episodes whose first move
    lowers the geodesic distance to the goal. The failures, as shares of all the bucket's episodes:
    ``passed_goal`` (came within the success radius and left it: OSR - SR), ``stopped_short`` (never came
    within it, in fewer moves than the reference path has edges) and ``elsewhere`` (never came within it, in
    as many moves or more).
    """
    from vlncl.metrics import oracle_success, success

    eps, acc = _episodes(data, split), {}
    for t in trajectories:
        e = eps[t["instr_id"].rsplit("_", 1)[0]]
        dist = _geodesic(a.scenes, e["scan"])
        path = [v[0] if isinstance(v, list) else v for v in t["trajectory"]]
        walk = [v for i, v in enumerate(path) if i == 0 or v != path[i - 1]]  # the viewpoints, without stays
        goal, edges = e["path"][-1], len(e["path"]) - 1
        c = acc.setdefault(str(edges), dict.fromkeys(("n", "hits", "moves", "first", "passed", "short", "elsewhere"), 0))
        hit = success(dist, walk, goal)
        near = oracle_success(dist, walk, goal)
        c["n"] += 1
        c["hits"] += hit
        c["moves"] += len(walk) - 1
        c["first"] += len(walk) > 1 and dist(walk[1], goal) < dist(walk[0], goal)
        if not hit:
            c["passed" if near else "short" if len(walk) - 1 < edges else "elsewhere"] += 1
    pct = lambda k, c: round(100 * c[k] / c["n"], 3)  # noqa: E731
    return {k: {"instructions": c["n"], "sr": pct("hits", c), "moves": round(c["moves"] / c["n"], 3),
                "first_move_closer": pct("first", c), "passed_goal": pct("passed", c),
                "stopped_short": pct("short", c), "elsewhere": pct("elsewhere", c)}
            for k, c in sorted(acc.items(), key=lambda x: int(x[0]))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--full", action="append", required=True, help="a full agent's checkpoint, one per seed")
    ap.add_argument("--blind", action="append", required=True, help="the blind agent of the same seed, in the same order")
    ap.add_argument("--data", action="append", required=True,
                    help="the episodes: once for every seed, or once per --full in the same order")
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--features")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--preset", default="default")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--weights", choices=("model", "train_model"), default="model",
                    help="which weights to evaluate: model (what evaluate loads: the average, when there is one) or "
                         "train_model (the raw weights of a run with train.ema)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if len(a.full) != len(a.blind):
        ap.error("give one --blind per --full")
    if len(a.data) not in (1, len(a.full)):
        ap.error("give --data once, or once per --full")
    datas = a.data * len(a.full) if len(a.data) == 1 else a.data
    from vlncl.errors import VlnclError
    from vlncl.io import check_own_file, read_json

    try:  # a file there that this script did not write is refused before any work
        check_own_file(a.out, "base_agent_eval", lambda p: {"agents", "full_over_blind_val_unseen"} <= set(read_json(p, "table")))
    except VlnclError as e:
        raise SystemExit(f"base_agent_eval: error: {e}") from None
    import torch

    from vlncl.data.episodes import episode_version
    from vlncl.io import atomic_write_json

    agents: dict = {"full": {}, "blind": {}, "random": {}}
    recipe = {}
    with tempfile.TemporaryDirectory() as d:
        for full, blind, data in zip(a.full, a.blind, datas):
            st = {k: torch.load(p, map_location="cpu", weights_only=True) for k, p in (("full", full), ("blind", blind))}
            seeds = {k: s["train_config"]["seed"] for k, s in st.items()}
            if seeds["full"] != seeds["blind"] or st["blind"]["train_config"].get("blind") is not True:
                raise SystemExit(f"{blind}: not the blind agent of {full}'s seed ({seeds})")
            seed = seeds["full"]
            if a.weights == "train_model":
                for k, p in (("full", full), ("blind", blind)):
                    if "train_model" not in st[k]:
                        raise SystemExit(f"{p}: has no train_model (it was trained without train.ema)")
                    raw = {**st[k], "model": st[k]["train_model"]}
                    del raw["train_model"]
                    raw["train_config"] = {key: v for key, v in raw["train_config"].items() if key != "ema"}
                    torch.save(raw, Path(d) / f"{k}-{seed}-raw.pt")
            for k, p in (("full", full), ("blind", blind)):
                what = p if a.weights == "model" else str(Path(d) / f"{k}-{seed}-raw.pt")
                agents[k][str(seed)] = {"checkpoint": str(p), "iterations": st[k]["step"],
                                        **({"data": data} if len(a.data) > 1 else {}),
                                        **{sp: evaluate(what, sp, a, seed, Path(d), data) for sp in SPLITS}}
            agents["random"][str(seed)] = {sp: evaluate("random", sp, a, seed, Path(d), data) for sp in SPLITS}
            recipe = {k: v for k, v in st["full"]["train_config"].items() if k not in ("seed", "blind")}
            blind_recipe = {k: v for k, v in st["blind"]["train_config"].items() if k not in ("seed", "blind")}
            print(f"seed {seed}: full {agents['full'][str(seed)]['val_unseen']['metrics']['sr']:.1f}, blind "
                  f"{agents['blind'][str(seed)]['val_unseen']['metrics']['sr']:.1f} SR on val_unseen", flush=True)
    sets = json.loads((Path(a.scenes) / "scene_set.json").read_text())
    ratios = {s: agents["full"][s]["val_unseen"]["metrics"]["sr"] / agents["blind"][s]["val_unseen"]["metrics"]["sr"]
              for s in agents["full"]}
    versions = {episode_version(x) for x in datas}
    if len(versions) > 1:
        raise SystemExit(f"base_agent_eval: the --data folders hold episodes of versions {sorted(versions)}")
    doc = {"benchmark": sets["version"], "episode_version": versions.pop(), "preset": a.preset,
           "how": "python bench/base_agent_eval.py (vlncl evaluate --checkpoint {full|blind|random} --split "
                  "{val_seen,val_unseen}, every instruction)",
           "train": recipe, **({"blind_train": blind_recipe} if blind_recipe != recipe else {}), "weights": a.weights, "agents": agents, "full_over_blind_val_unseen": {s: round(r, 4) for s, r in ratios.items()}}
    atomic_write_json(Path(a.out), doc)
    from vlncl.report import base_agent_table, walk_table

    print(base_agent_table(doc))
    print(walk_table(doc))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
