"""Loaders: our files and genuine R2R + Matterport files; tokenizer; task domains; bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from vlncl.cli import main
from vlncl.data.r2r import Graphs, domains, expand_instructions, load_episodes
from vlncl.data.tokenizer import Tokenizer, split_words
from vlncl.errors import VlnclError
from vlncl.metrics import Geodesic, episode_metrics, summarise

R2R_SAMPLE = Path(__file__).resolve().parents[2].parent / "shared" / "r2r-sample"


def test_tokenizer_round_trip(tiny_data):
    tok = Tokenizer.load(tiny_data / "vocab.txt")
    text = "Walk past the sofa, then stop next to the fridge."
    ids = tok.encode(text)
    assert ids[0] == tok.cls_id and ids[-1] == tok.sep_id
    assert tok.decode(ids) == " ".join(split_words(text))
    assert tok.encode("xylophone")[1] == tok.unk_id
    short = Tokenizer(tok.vocab, max_length=5)
    assert len(short.encode(text)) == 5 and short.encode(text)[-1] == tok.sep_id
    assert split_words("Walk, don't run!") == ["walk", ",", "don't", "run", "!"]
    assert Tokenizer.build(["b a b"]).vocab[4:] == ["b", "a"]


def test_vocab_from_train_only(tiny_data):
    tok = Tokenizer.load(tiny_data / "vocab.txt")
    train_words = {w for e in json.loads((tiny_data / "R2R_train.json").read_text()) for t in e["instructions"] for w in split_words(t)}
    assert set(tok.vocab[4:]) == train_words


def test_domains_are_seeded_and_disjoint(tiny_data, tiny_dir):
    eps = load_episodes(tiny_data / "R2R_val_unseen.json", Graphs(tiny_dir))
    a, b = domains(eps, seed=0), domains(eps, seed=0)
    assert [d.scan for d in a] == [d.scan for d in b]
    assert len({d.scan for d in a}) == len(a) == 2
    orders = {tuple(d.scan for d in domains(eps, seed=s)) for s in range(8)}
    assert len(orders) == 2  # both orders of two domains occur
    for d in a:
        ad, ho = {e["path_id"] for e in d.adapt}, {e["path_id"] for e in d.held_out}
        assert ad and ho and not ad & ho
        assert len(ad) == pytest.approx(0.5 * (len(ad) + len(ho)), abs=1)
    d3 = domains(eps, seed=0, adapt_ratio=0.75)[0]
    assert len(d3.adapt) > len(d3.held_out)


def test_real_r2r_format_loads_and_oracle_scores_100():
    if not R2R_SAMPLE.is_dir():
        pytest.skip(f"{R2R_SAMPLE} is absent: the real-R2R sample lives in ../shared (not shipped with the repo)")
    graphs = Graphs(R2R_SAMPLE / "connectivity")
    per = []
    for f in ("R2R_train.json", "R2R_val_seen.json"):
        eps = load_episodes(R2R_SAMPLE / f, graphs)
        assert eps
        for e in eps:
            g = graphs[e["scan"]]
            dist = Geodesic(g)
            # The rounded 'distance' field matches the geodesic length of the path (within 5 mm).
            length = sum(g[a][b]["weight"] for a, b in zip(e["path"], e["path"][1:]))
            assert abs(length - e["distance"]) < 0.01
            per.append(episode_metrics(g, dist, e["path"], e["path"]))
        assert len(expand_instructions(eps)) == sum(len(e["instructions"]) for e in eps)
    s = summarise(per)
    assert s["sr"] == 100.0 and s["spl"] == pytest.approx(100.0) and s["ndtw"] == pytest.approx(100.0)


def _write(tmp_path, data, name="R2R_bad.json"):
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else json.dumps(data))
    return p


def test_bad_episode_files(tiny_data, tiny_dir, tmp_path):
    graphs = Graphs(tiny_dir)
    good = json.loads((tiny_data / "R2R_train.json").read_text())[0]
    with pytest.raises(VlnclError, match="R2R_bad.json: malformed JSON"):
        load_episodes(_write(tmp_path, "[{"), graphs)
    with pytest.raises(VlnclError, match=f"path_id={good['path_id']}: scan 'nowhere' is not among the scenes"):
        load_episodes(_write(tmp_path, [{**good, "scan": "nowhere"}]), graphs)
    p = list(good["path"])
    p[1], p[2] = p[2], p[1]
    g = graphs[good["scan"]]
    if g.has_edge(p[0], p[1]) and g.has_edge(p[1], p[2]):
        p = [good["path"][0], good["path"][-1]]
    with pytest.raises(VlnclError, match=f"path_id={good['path_id']}: path step .* is not an edge"):
        load_episodes(_write(tmp_path, [{**good, "path": p}]), graphs)
    with pytest.raises(VlnclError, match=f"path_id={good['path_id']}: 'instructions' must be a non-empty list"):
        load_episodes(_write(tmp_path, [{**good, "instructions": []}]), graphs)
    with pytest.raises(VlnclError, match="missing field 'heading'"):
        load_episodes(_write(tmp_path, [{k: v for k, v in good.items() if k != "heading"}]), graphs)


def test_cli_make_episodes_and_stats(tmp_path, tiny_dir, capsys):
    out = tmp_path / "data"
    assert main(["make-episodes", "--scenes", str(tiny_dir), "--out", str(out), "--preset", "tiny", "-q"]) == 0
    assert main(["dataset-stats", str(out)]) == 0
    text = capsys.readouterr().out
    for sp in ("train", "val_seen", "val_unseen", "test_unseen"):
        assert sp in text
    assert "vocabulary:" in text and (out / "stats.png").stat().st_size > 10_000
    rc = main(["dataset-stats", str(tmp_path / "nope")])
    assert rc == 2


def test_train_and_continual_on_real_r2r_with_a_feature_file_of_ones_own(tmp_path, capsys):
    """The README's real-data path: genuine R2R episodes and Matterport graphs, with a HAMT/DUET-layout feature file
    (random (36, 64) features here: the sample has no images, and this checks the data path, not the vision), a
    vocabulary from the train instructions, then train-base, evaluate and run-continual. The sample has no
    val_unseen split, so its val_seen file stands in for it."""
    if not R2R_SAMPLE.is_dir():
        pytest.skip(f"{R2R_SAMPLE} is absent: the real-R2R sample lives in ../shared (not shipped with the repo)")
    import shutil

    import h5py
    import numpy as np

    data = tmp_path / "r2r"
    data.mkdir()
    for f, to in (("R2R_train.json", "R2R_train.json"), ("R2R_val_seen.json", "R2R_val_seen.json"),
                  ("R2R_val_seen.json", "R2R_val_unseen.json")):
        shutil.copy(R2R_SAMPLE / f, data / to)
    conn = R2R_SAMPLE / "connectivity"
    graphs = Graphs(conn)
    train = load_episodes(data / "R2R_train.json", graphs)
    Tokenizer.build([t for e in train for t in e["instructions"]], min_count=1).save(data / "vocab.txt")
    rng = np.random.default_rng(0)
    scans = {e["scan"] for e in train} | {e["scan"] for e in load_episodes(data / "R2R_val_seen.json", graphs)}
    with h5py.File(tmp_path / "feats.h5", "w") as h:
        for scan in sorted(scans):
            for vp in graphs[scan].nodes:
                h[f"{scan}_{vp}"] = rng.standard_normal((36, 64)).astype(np.float32)
    common = ["--scenes", str(conn), "--features", str(tmp_path / "feats.h5"), "--data", str(data)]
    ck = tmp_path / "base" / "model.pt"
    # the default recipe's candidate-attribute loss needs a procedural house's scene.json: refused, with the way out
    assert main(["train-base", "--preset", "default", "--procs", "1", "--iterations", "1", *common,
                 "--out", str(tmp_path / "no" / "model.pt")]) == 2
    err = capsys.readouterr().err
    assert "scene.json: not found" in err and "--set weights.attr=0" in err and "Traceback" not in err
    assert main(["train-base", "--preset", "tiny", "--iterations", "2", *common, "--out", str(ck)]) == 0
    assert main(["evaluate", "--checkpoint", str(ck), "--split", "val_seen", *common, "--out", str(tmp_path / "ev.json")]) == 0
    ev = json.loads((tmp_path / "ev.json").read_text())
    n = sum(len(e["instructions"]) for e in load_episodes(data / "R2R_val_seen.json", graphs))
    assert ev["split"] == "val_seen" and len(ev["trajectories"]) == n and 0 <= ev["metrics"]["sr"] <= 100
    out = tmp_path / "cl"
    assert main(["run-continual", "--preset", "tiny", "--domains", "val_unseen", "--iterations", "1", "--base", str(ck),
                 *common, "--out", str(out), "-q"]) == 0
    r = json.loads((out / "results.json").read_text())
    assert sorted(r["domains"]) == sorted({e["scan"] for e in load_episodes(data / "R2R_val_unseen.json", graphs)})
    assert len(r["sr_matrix"]) == len(r["domains"]) + 1
    capsys.readouterr()
