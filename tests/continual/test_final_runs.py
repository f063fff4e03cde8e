"""tools/final_runs.py: the fair comparison's plan holds what the issue asks, and a committed result is never overwritten."""

from __future__ import annotations

import importlib.util
import json
from collections import Counter
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def fr():
    spec = importlib.util.spec_from_file_location("final_runs", ROOT / "tools" / "final_runs.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_plan_seeds_and_controls(fr):
    rows = Counter((m, s) for m, s, _ in fr.plan())
    headline = {"finetune", "er", "ewc", "lamaml", "dual-sr", "dual-sr-no-outer", "joint"}
    assert {m for (m, s), n in rows.items() if n == 5 and not s} == headline
    assert rows[("er", ("budget.lr=0.025",))] == rows[("dual-sr-no-outer", ("budget.lr=0.025",))] == 5
    assert {s for (m, s) in rows if m == "dual-sr"} == {(), ("beta=0.25",), ("beta=0.75",), ("beta=1.0",)}
    from vlncl.continual import available

    assert {m for m, _ in rows} == set(available()), "every registered method is in the comparison"
    assert min(rows.values()) == 3
    # seeds 0-2 of every row of the first part come before any seed 3; the tuned EWC (a part added later) last
    seeds = [seed for _, _, seed in fr.plan()]
    assert seeds.index(3) == 3 * len(fr.HEADLINE + fr.REST) == 63
    assert rows[("ewc", ("lam=0.1",))] == 5 and rows[("ewc", ("lam=0.01",))] == 3
    names = [fr.run_folder_name(m, s, seed) for m, s, seed in fr.plan()]
    assert len(set(names)) == len(names)
    assert "er-budget.lr0.025-seed4" in names and "dual-sr-beta0.25-seed0" in names and "ewc-lam10-seed2" in names


def test_collect_copies_once_and_refuses_a_different_result(fr, tmp_path):
    run = tmp_path / "runs" / "er-seed0"
    run.mkdir(parents=True)
    (run / "results.json").write_text(json.dumps({"st": 1.0}))
    dest = tmp_path / "results"
    assert fr.collect(run, dest) == "new"
    assert (dest / "er-seed0" / "results.json").read_text() == json.dumps({"st": 1.0})
    assert fr.collect(run, dest) == "same"
    (run / "results.json").write_text(json.dumps({"st": 2.0}))
    with pytest.raises(SystemExit, match="differs"):
        fr.collect(run, dest)
    assert (dest / "er-seed0" / "results.json").read_text() == json.dumps({"st": 1.0})
    assert [p.name for p in (dest / "er-seed0").iterdir()] == ["results.json"]  # no temporary file left


@pytest.mark.parametrize("stream", ["houses", "conditions"])
def test_commands_parse_as_run_continual(fr, tmp_path, stream):
    """Every command of the plan is one that ``vlncl run-continual`` accepts, with the stream's settings."""
    from vlncl.cli import build_parser

    parser = build_parser()
    for m, s, seed in fr.plan():
        cmd = fr.command(m, s, seed, tmp_path / "run", tmp_path, tmp_path / "model.pt", stream)
        assert cmd[1:4] == ["-m", "vlncl.cli", "run-continual"]
        a = parser.parse_args(cmd[3:])  # argparse exits on an option run-continual does not know
        assert a.method == m and a.seed == seed and a.threads == 1 and a.stream == stream
        assert list(a.set or []) == list(s)
        if stream == "conditions":  # rendered in the loop, scored on 40 held-out paths per domain
            assert a.observations == "live" and a.eval_paths == 40


def test_the_driver_refuses_a_base_agent_other_than_the_committed_runs(fr, tmp_path):
    """The rest of a stream's plan starts from the checkpoint its committed runs started from, or not at all."""
    from vlncl.continual.protocol import _sha256

    base, dest = tmp_path / "model.pt", tmp_path / "results"
    base.write_bytes(b"a checkpoint")
    fr.check_base(base, dest)  # nothing committed yet: any base agent starts the stream
    (dest / "er-seed0").mkdir(parents=True)
    (dest / "er-seed0" / "results.json").write_text(json.dumps({"fingerprint": {"base_checkpoint_sha256": _sha256(base)}}))
    fr.check_base(base, dest)
    base.write_bytes(b"the same command, trained again elsewhere")
    with pytest.raises(SystemExit) as e:
        fr.check_base(base, dest)
    msg = str(e.value)
    assert str(base) in msg and _sha256(base)[:12] in msg and "er-seed0" in msg and "(1 run, e.g. er-seed0)" in msg
    (dest / "bad-seed0").mkdir()
    (dest / "bad-seed0" / "results.json").write_text("{}")
    with pytest.raises(SystemExit, match="bad-seed0.*base_checkpoint_sha256"):
        fr.check_base(base, dest)
