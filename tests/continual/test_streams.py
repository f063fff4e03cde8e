"""Continual streams of rendered appearance shift: conditions as task domains, and houses under conditions."""

from __future__ import annotations

import json

import pytest

from vlncl.cli import main
from vlncl.continual.streams import split_virtual, stream_domains
from vlncl.data.r2r import Graphs, domains, load_episodes


@pytest.fixture(scope="module")
def val_unseen(tiny_dir, tiny_data):
    return load_episodes(tiny_data / "R2R_val_unseen.json", Graphs(tiny_dir))


def test_the_conditions_stream_shares_one_path_split(val_unseen):
    doms = stream_domains("conditions", val_unseen, ["dim", "night", "noisy"], 0, 0.5)
    assert [d.scan for d in doms] == ["dim", "night", "noisy"]
    held = [sorted(str(e["path_id"]).split("@")[0] for e in d.held_out) for d in doms]
    assert held[0] == held[1] == held[2]  # a held-out path is held out under every look
    adapt = {str(e["path_id"]).split("@")[0] for e in doms[0].adapt}
    assert adapt and not adapt & set(held[0])
    for d in doms:
        assert all(split_virtual(e["scan"])[1] == d.scan for e in d.adapt + d.held_out)
    ids = [e["path_id"] for d in doms for e in d.adapt + d.held_out]
    assert len(ids) == len(set(ids))  # instruction ids stay unique across domains


def test_the_mixed_stream_puts_each_house_under_a_condition(val_unseen):
    houses = domains(val_unseen, seed=0, adapt_ratio=0.5)
    mixed = stream_domains("mixed", val_unseen, ["dim", "night"], 0, 0.5)
    assert [split_virtual(d.scan)[0] for d in mixed] == [d.scan for d in houses]
    assert all(split_virtual(d.scan)[1] in ("dim", "night") for d in mixed)
    assert stream_domains("mixed", val_unseen, ["dim", "night"], 0, 0.5)[0].scan == mixed[0].scan  # seeded
    assert [d.scan for d in stream_domains("houses", val_unseen, [], 0, 0.5)] == [d.scan for d in houses]


@pytest.mark.render
def test_run_continual_live_over_a_conditions_stream(tiny_dir, tiny_store, tiny_data, cl_base, tmp_path, capsys):
    """The issue's headless check: two condition domains, rendered live, in the continual loop (OSMesa and EGL in CI)."""
    wd, out = tmp_path / "w", tmp_path / "run"
    args = ["run-continual", "--preset", "tiny", "--method", "finetune", "--iterations", "1", "--base", str(cl_base),
            "--scenes", str(tiny_dir), "--features", str(tiny_store), "--data", str(tiny_data), "--workdir", str(wd),
            "--observations", "live", "--stream", "conditions", "--conditions", "dim,night", "--out", str(out), "-q"]
    assert main(args) == 0, capsys.readouterr().err
    r = json.loads((out / "results.json").read_text())
    assert sorted(r["domains"]) == ["dim", "night"] and r["stream"] == "conditions" and r["conditions"] == ["dim", "night"]
    assert len(r["sr_matrix"]) == 3 and all(len(row) == 2 for row in r["sr_matrix"])
    assert r["fingerprint"]["stream"] == "conditions" and r["config"]["observations"] == "live"
    made = sorted(p.name for p in (wd / "features").iterdir())
    assert any("-dim-cv1" in n for n in made) and any("-night-cv1" in n for n in made), made
    assert "[conditions: dim, night]" in capsys.readouterr().out  # the report keeps the stream in the row
