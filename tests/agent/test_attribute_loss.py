"""The candidate-attribute auxiliary loss: its targets agree with the instructions' claims, it trains, it is off by default."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from vlncl.agent.attributes import ATTRIBUTES, scene_targets, viewpoint_targets
from vlncl.agent.pipeline import train_base
from vlncl.agent.trainer import load_checkpoint
from vlncl.cli import main
from vlncl.data.episodes import SPLITS, EpisodeConfig, make_episodes

AT = {a: i for i, a in enumerate(ATTRIBUTES)}


def _scans(tiny_dir):
    return (tiny_dir / "scenes.txt").read_text().split()


def test_targets_name_what_each_viewpoint_sees(tiny_dir):
    """Room types and object categories from scene.json: a room viewpoint sees its own room, a doorway both."""
    for scan in _scans(tiny_dir):
        scene = json.loads((tiny_dir / scan / "scene.json").read_text())
        types = {r["id"]: r["type"] for r in scene["rooms"]}
        cats = {}
        for o in scene["objects"]:
            cats.setdefault(o["room"], set()).add(f"object:{o['category']}")
        doors = {d["id"]: d["rooms"] for d in scene.get("doors", [])}
        t = scene_targets(tiny_dir / scan)
        assert set(t) == {v["id"] for v in scene["viewpoints"]}
        for v in scene["viewpoints"]:
            rooms = doors[v["door"]] if "door" in v else [v["room"]]
            on = {ATTRIBUTES[i] for i in np.flatnonzero(t[v["id"]])}
            assert {a for a in on if a.startswith("room:")} == {f"room:{types[r]}" for r in rooms}, (scan, v["id"])
            assert {a for a in on if a.startswith("object:")} == set().union(*(cats.get(r, set()) for r in rooms))
            assert len([a for a in on if a.startswith("floor:")]) <= len(rooms)


def test_targets_are_the_rendered_attributes(tiny_dir):
    """Floors, wall paints and object colours: exactly those scene_attributes reads from the compiled scene."""
    from vlncl.data.attributes import scene_attributes

    for scan in _scans(tiny_dir):
        scene = json.loads((tiny_dir / scan / "scene.json").read_text())
        attrs = scene_attributes(tiny_dir / scan, scene)
        t = scene_targets(tiny_dir / scan)
        for v in scene["viewpoints"]:
            if "door" in v:
                continue
            r = v["room"]
            want = {f"floor:{attrs['floors'][r]}", f"walls:{attrs['walls'][r]}"} & set(AT)
            want |= {f"colour:{attrs['objects'][o['id']]}" for o in scene["objects"] if o["room"] == r} & set(AT)
            on = {ATTRIBUTES[i] for i in np.flatnonzero(t[v["id"]])}
            assert {a for a in on if a.split(":")[0] in ("floor", "walls", "colour")} == want, (scan, v["id"])


def _small_attribute_model(cl_inputs, tiny_dir):
    """The tiny set's environment, its attribute targets, a batcher that has them, and a small seeded model with the head."""
    from vlncl.agent.model import ModelConfig, Navigator
    from vlncl.agent.pipeline import build_env
    from vlncl.agent.rollout import Batcher

    env = build_env(cl_inputs)
    targets = viewpoint_targets(tiny_dir, _scans(tiny_dir))
    batcher = Batcher(env, env.obs.dim, attributes=targets)
    torch.manual_seed(0)
    model = Navigator(ModelConfig(vocab_size=50, feat_dim=env.obs.dim, hidden=32, heads=4, text_layers=1,
                                  cross_layers=1, attr_dim=len(ATTRIBUTES))).eval()
    return env, targets, batcher, model


def test_each_candidate_gets_its_own_targets_and_padding_counts_for_nothing(cl_inputs, tiny_dir):
    from vlncl.agent.rollout import _Rollout
    from vlncl.data.r2r import load_episodes
    from vlncl.metrics import Geodesic

    env, targets, batcher, model = _small_attribute_model(cl_inputs, tiny_dir)
    eps = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)[:6]
    states = env.reset(eps)
    text = model.encode_text(torch.randint(4, 50, (len(eps), 12)))
    dists = {s.scan: Geodesic(env.graphs[s.scan]) for s in states}
    run = _Rollout(model, batcher, states, text, None, [None] * len(eps), [e["path"][-1] for e in eps], dists, True, None,
                   attributes=True)
    decs = run.decisions(0)
    a = batcher.collate(decs, True)
    C = a["cand_mask"].shape[1]
    assert C > 1 and (~a["cand_mask"]).any()  # some rows are padded
    for i, d in enumerate(decs):
        for k in range(C):
            want = targets[(d.scan, d.cands[k].viewpoint)] if k < len(d.cands) else np.zeros(len(ATTRIBUTES))
            assert np.array_equal(a["cand_attr"][i, k], want)
    out, C, _ = run.forward(decs)
    cells = torch.zeros(len(eps), dtype=torch.long)
    ace = run.losses(out, decs, C, cells)[3]
    assert torch.isfinite(ace).all() and (ace > 0).all()
    pad = ~out["cand_mask"]
    moved = {**out, "attr_logits": out["attr_logits"] + 50.0 * pad[..., None]}  # padded candidates' logits change
    assert torch.allclose(run.losses(moved, decs, C, cells)[3], ace)
    none = {**out, "cand_mask": torch.zeros_like(out["cand_mask"])}  # a decision without candidates adds 0
    assert run.losses(none, decs, C, cells)[3].abs().max() == 0


def test_targets_hold_what_the_instructions_say(tiny_dir, tmp_path):
    """Every colour, floor and wall claim of version-4 episodes is on in the targets of its room's viewpoints.

    The claims come from the episode generator and are truth-tested against the geometry in
    tests/data/test_language.py, so this checks the targets by another path than their own code.
    """
    cfg = EpisodeConfig(train_per_scene=30, val_seen_per_scene=6, unseen_per_scene=20, min_edges=3, min_length=4.0,
                        instructions_per_path=3, version=4)
    data = make_episodes(tiny_dir, tmp_path / "data", cfg, progress=False)
    targets = viewpoint_targets(tiny_dir, _scans(tiny_dir))
    scenes = {s: json.loads((tiny_dir / s / "scene.json").read_text()) for s in _scans(tiny_dir)}
    checked = {"colour": 0, "floor": 0, "walls": 0}
    for sp in SPLITS:
        for e in json.loads((data / f"R2R_{sp}.json").read_text()):
            sc = scenes[e["scan"]]
            room_of = {o["id"]: o["room"] for o in sc["objects"]}
            in_room = lambda r: [v["id"] for v in sc["viewpoints"] if v["room"] == r and "door" not in v]  # noqa: E731
            for claims in e["grounding"]:
                for c in claims:
                    if c["kind"] == "object" and "colour" in c:
                        want, room, kind = f"colour:{c['colour']}", room_of[c["object"]], "colour"
                    elif c["kind"] == "floor":
                        want, room, kind = f"floor:{c['material']}", c["room"], "floor"
                    elif c["kind"] == "walls":
                        want, room, kind = f"walls:{c['colour']}", c["room"], "walls"
                    else:
                        continue
                    for vp in in_room(room):
                        assert targets[(e["scan"], vp)][AT[want]] == 1.0, (e["scan"], vp, c)
                    checked[kind] += 1
    assert min(checked.values()) > 0, checked  # every kind occurred


def test_the_loss_trains_and_is_off_by_default(cl_inputs, tmp_path):
    """With weights.attr the model gets the head, logs the loss and lowers it; without, neither."""
    ck = tmp_path / "attr" / "model.pt"
    quick = {"train.eval_every": 10**9, "train.eval_episodes": 1}  # (the last iteration evaluates anyway)
    train_base(cl_inputs, "tiny", ck, iterations=20, progress=False, sets={"weights.attr": 1.0, "train.lr": 3e-3, **quick})
    st = load_checkpoint(ck)
    assert st["model_config"]["attr_dim"] == len(ATTRIBUTES)
    assert st["model"]["attr_head.weight"].shape == (len(ATTRIBUTES), st["model_config"]["hidden"])
    log = [json.loads(x) for x in ck.with_suffix(".jsonl").read_text().splitlines()]
    a = [r["loss/attr"] for r in log]
    assert len(a) == 20 and np.mean(a[-4:]) < 0.6 * np.mean(a[:4]), (a[:4], a[-4:])
    plain = tmp_path / "plain" / "model.pt"
    train_base(cl_inputs, "tiny", plain, iterations=2, progress=False, sets=quick)
    st = load_checkpoint(plain)
    assert st["model_config"]["attr_dim"] == 0 and not any(k.startswith("attr_head") for k in st["model"])
    assert all("loss/attr" not in json.loads(x) for x in plain.with_suffix(".jsonl").read_text().splitlines())


@pytest.mark.parametrize("setting,message", [("weights.attr=-1", "--set weights.attr=-1: expected a number of at least 0"),
                                             ("model.attr_dim=5", "--set model.attr_dim: is not a setting")])
def test_bad_attribute_settings(tmp_path, capsys, cl_inputs, setting, message):
    inp = cl_inputs
    argv = ["train-base", "--preset", "tiny", "--scenes", str(inp.scenes), "--features", str(inp.features),
            "--data", str(inp.data), "--out", str(tmp_path / "run" / "model.pt"), "--iterations", "1", "-q", "--set", setting]
    assert main(argv) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "run" / "model.pt").exists()


def test_a_scene_without_its_files_is_named(tmp_path):
    (tmp_path / "s0").mkdir()
    from vlncl.errors import VlnclError

    with pytest.raises(VlnclError, match=r"s0/scene.json: not found; the candidate-attribute loss"):
        scene_targets(tmp_path / "s0")


def test_a_scene_from_a_users_mesh_is_refused(tmp_path):
    """A mesh scene has no room types, paints or objects: the loss would only learn zeros there, so it is refused."""
    from helpers import two_rooms_mesh
    from vlncl.errors import VlnclError
    from vlncl.scenes import build_from_mesh

    f = tmp_path / "rooms.obj"
    two_rooms_mesh().export(f)
    d = build_from_mesh(f, "myscan", tmp_path / "out")
    with pytest.raises(VlnclError, match="has nothing to predict there"):
        scene_targets(d)


def test_goal_loss_is_the_global_tokens_prediction_of_the_goal(cl_inputs, tiny_dir):
    """weights.goal: at every teacher-forced step the shared attribute head reads the global token, and the loss is
    the per-step mean of its binary cross-entropy against the goal viewpoint's attributes; the other losses are
    untouched, and the total gains exactly goal * G."""
    from vlncl.agent.rollout import LossWeights, rollout
    from vlncl.data.r2r import load_episodes
    from vlncl.metrics import Geodesic

    env, targets, batcher, model = _small_attribute_model(cl_inputs, tiny_dir)
    ep = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)[:1]  # one agent: every row is its step
    dists = {ep[0]["scan"]: Geodesic(env.graphs[ep[0]["scan"]])}
    tokens = torch.randint(4, 50, (1, 12))
    seen = []
    hook = model.attr_head.register_forward_hook(lambda m, i, o: seen.append(o.detach()) if o.dim() == 2 else None)
    with torch.no_grad():
        on = rollout(model, env, batcher, ep, tokens, dists, "teacher", LossWeights(attr=1.0, goal=0.5))
    hook.remove()
    with torch.no_grad():
        off = rollout(model, env, batcher, ep, tokens, dists, "teacher", LossWeights(attr=1.0))
    logits = torch.cat(seen)
    assert logits.shape == (len(ep[0]["path"]), len(ATTRIBUTES))  # one decision per viewpoint of the path, stop included
    want = torch.from_numpy(targets[(ep[0]["scan"], ep[0]["path"][-1])]).expand_as(logits)
    G = torch.nn.functional.binary_cross_entropy_with_logits(logits, want, reduction="none").mean(-1).mean()
    assert torch.allclose(on["losses"]["goal"], G)
    assert "goal" not in off["losses"]
    assert all(torch.equal(on["losses"][k], off["losses"][k]) for k in off["losses"])
    assert torch.allclose(on["loss"], off["loss"] + 0.5 * G)


def test_goal_loss_trains_and_gets_the_head_without_the_candidate_loss(cl_inputs, tmp_path):
    ck = tmp_path / "goal" / "model.pt"
    quick = {"train.eval_every": 10**9, "train.eval_episodes": 1}
    train_base(cl_inputs, "tiny", ck, iterations=20, progress=False, sets={"weights.goal": 1.0, "train.lr": 3e-3, **quick})
    st = load_checkpoint(ck)
    assert st["model_config"]["attr_dim"] == len(ATTRIBUTES) and st["train_config"]["weights"]["goal"] == 1.0
    log = [json.loads(x) for x in ck.with_suffix(".jsonl").read_text().splitlines()]
    g = [r["loss/goal"] for r in log]
    assert all("loss/attr" not in r for r in log)
    assert len(g) == 20 and np.mean(g[-4:]) < 0.6 * np.mean(g[:4]), (g[:4], g[-4:])
