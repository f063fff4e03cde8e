"""Episodes: shortest paths over real edges, scene-level splits, determinism, and instructions that are true.

``test_every_instruction_is_true`` re-derives every claim an instruction makes
(rooms, objects, sides, turns, doorways, the stop) from the scene files with
its own arithmetic, and checks that the text names no room or object beyond
what it claims.
"""

from __future__ import annotations

import json
import math
import re

import networkx as nx
import numpy as np
import pytest

from vlncl.data.episodes import SPLITS, EpisodeConfig, make_episodes
from vlncl.data.instructions import object_name, room_name
from vlncl.scenes import load_graph
from vlncl.scenes.furniture import CATALOGUE
from vlncl.scenes.layout import ROOM_TYPES

from truth import check_episode


def _load(d, sp):
    return json.loads((d / f"R2R_{sp}.json").read_text())


def test_every_split_written_with_r2r_fields(tiny_data):
    for sp in SPLITS:
        eps = _load(tiny_data, sp)
        assert eps, sp
        for e in eps:
            assert {"path_id", "scan", "path", "heading", "distance", "instructions"} <= set(e)
            assert len(e["instructions"]) == 3 and 0 <= e["heading"] < 2 * math.pi
    assert (tiny_data / "vocab.txt").read_text().splitlines()[:4] == ["<pad>", "<unk>", "<cls>", "<sep>"]


def test_paths_are_shortest_over_real_edges(tiny_data, tiny_dir):
    cfg = EpisodeConfig.for_preset("tiny")
    seen = set()
    for sp in SPLITS:
        for e in _load(tiny_data, sp):
            g = load_graph(tiny_dir / e["scan"] / "connectivity.json")
            p = e["path"]
            assert all(g.has_edge(a, b) for a, b in zip(p, p[1:]))
            length = nx.path_weight(g, p, weight="weight")
            assert length == pytest.approx(nx.shortest_path_length(g, p[0], p[-1], weight="weight"), abs=1e-6)
            assert e["distance"] == pytest.approx(length, abs=1e-3)
            assert cfg.min_edges <= len(p) - 1 <= cfg.max_edges and cfg.min_length <= length <= cfg.max_length
            key = tuple(p) if p[0] < p[-1] else tuple(reversed(p))
            assert key not in seen, "duplicate path"
            seen.add(key)


def test_scene_level_splits(tiny_data, tiny_dir):
    info = json.loads((tiny_dir / "scene_set.json").read_text())["splits"]
    scans = {sp: {e["scan"] for e in _load(tiny_data, sp)} for sp in SPLITS}
    assert scans["train"] <= set(info["seen"]) and scans["val_seen"] <= set(info["seen"])
    assert scans["val_unseen"] == set(info["val_unseen"]) and scans["test_unseen"] == set(info["test_unseen"])
    assert not (scans["val_unseen"] | scans["test_unseen"]) & (scans["train"] | scans["val_seen"])
    tr = {tuple(e["path"]) for e in _load(tiny_data, "train")}
    assert not tr & {tuple(e["path"]) for e in _load(tiny_data, "val_seen")}


def test_same_seed_same_files(tiny_data, tiny_dir, tmp_path):
    again = make_episodes(tiny_dir, tmp_path / "again", EpisodeConfig.for_preset("tiny"), progress=False)
    for f in sorted(p.name for p in tiny_data.iterdir() if p.suffix in (".json", ".txt") and p.name != "episodes.json"):
        assert (again / f).read_bytes() == (tiny_data / f).read_bytes(), f
    other = make_episodes(tiny_dir, tmp_path / "other", EpisodeConfig.for_preset("tiny", seed=5), progress=False)
    assert (other / "R2R_train.json").read_bytes() != (tiny_data / "R2R_train.json").read_bytes()


def test_three_different_instructions_of_r2r_length(tiny_data):
    lengths = []
    for sp in SPLITS:
        for e in _load(tiny_data, sp):
            assert len(set(e["instructions"])) == 3
            lengths += [len(t.split()) for t in e["instructions"]]
    # The generator redraws until an instruction has 15-40 words; after 24 draws it keeps the one nearest
    # 28 words, so a long path through many rooms may end a few words over.
    lengths = np.array(lengths)
    assert ((lengths >= 15) & (lengths <= 40)).mean() >= 0.97 and 12 <= lengths.min() and lengths.max() <= 48
    assert 22 <= lengths.mean() <= 32


# --------------------------------------------------------------------------- truth


def _phrases():
    cats = {object_name(CATALOGUE[n](np.random.default_rng(0)).category) for n in CATALOGUE}
    rooms = {room_name(t) for t in ROOM_TYPES}
    return sorted(cats | rooms, key=len, reverse=True), cats, rooms


def _check_episode(e, scene, phrases, cats, room_words) -> int:
    """Assert every claim of every instruction of episode ``e`` (tests/truth.py); returns the number of claims."""
    return check_episode(e, scene, phrases)


def test_every_instruction_is_true(tiny_data, tiny_dir):
    ph = _phrases()
    n = 0
    for sp in SPLITS:
        for e in _load(tiny_data, sp):
            n += _check_episode(e, json.loads((tiny_dir / e["scan"] / "scene.json").read_text()), *ph)
    assert n > 500


def test_truth_check_catches_false_claims(tiny_data, tiny_dir):
    """Flip a turn, a side and a room: the checker must object to each."""
    import copy

    ph = _phrases()
    eps = _load(tiny_data, "train")
    scene_of = lambda e: json.loads((tiny_dir / e["scan"] / "scene.json").read_text())  # noqa: E731
    flips = {"left": "right", "right": "left", "straight": "around", "around": "straight",
             "slight left": "right", "slight right": "left"}
    caught = {"turn": 0, "side": 0, "text": 0}
    for e in eps:
        for i, claims in enumerate(e["grounding"]):
            for j, c in enumerate(claims):
                if c["kind"] in ("turn", "side") and not caught[c["kind"]]:
                    bad = copy.deepcopy(e)
                    key = "turn" if c["kind"] == "turn" else "side"
                    bad["grounding"][i][j][key] = flips[c[key]]
                    with pytest.raises(AssertionError):
                        _check_episode(bad, scene_of(e), *ph)
                    caught[c["kind"]] += 1
        if not caught["text"]:
            bad = copy.deepcopy(e)
            bad["instructions"][0] += " Then walk to the washing machine."
            with pytest.raises(AssertionError):
                _check_episode(bad, scene_of(e), *ph)
            caught["text"] += 1
    assert all(caught.values()), caught


def test_more_train_instructions_change_train_only_and_stay_true(tiny_data, tiny_dir, tmp_path):
    """--train-instructions N (instruction augmentation): every val and test episode is byte for byte the default
    folder's, train keeps its paths and ids with N different instructions each, and every one of them is true."""
    cfg = EpisodeConfig.for_preset("tiny")
    cfg.train_instructions_per_path = 6
    aug = make_episodes(tiny_dir, tmp_path / "aug", cfg, progress=False)
    for sp in SPLITS:
        if sp != "train":
            assert (aug / f"R2R_{sp}.json").read_bytes() == (tiny_data / f"R2R_{sp}.json").read_bytes(), sp
    old, new = _load(tiny_data, "train"), _load(aug, "train")
    assert [(e["path_id"], e["scan"], e["path"]) for e in new] == [(e["path_id"], e["scan"], e["path"]) for e in old]
    counts = [len(set(e["instructions"])) for e in new]
    assert all(len(e["instructions"]) == n for e, n in zip(new, counts))  # different from each other
    assert min(counts) >= 3 and np.mean(counts) > 5.5, np.bincount(counts)
    ph = _phrases()
    n = sum(_check_episode(e, json.loads((tiny_dir / e["scan"] / "scene.json").read_text()), *ph) for e in new)
    assert n > 2 * sum(_check_episode(e, json.loads((tiny_dir / e["scan"] / "scene.json").read_text()), *ph) for e in old)
    rec = json.loads((aug / "episodes.json").read_text())["config"]
    assert rec["train_instructions_per_path"] == 6
    assert "train_instructions_per_path" not in json.loads((tiny_data / "episodes.json").read_text())["config"]
