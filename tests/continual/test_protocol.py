"""The protocol: resuming after an interruption or a kill, determinism under a seed, and bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace

import pytest

from vlncl.cli import main
from vlncl.continual.protocol import Run, run_continual
from vlncl.errors import VlnclError


def _strip(res: dict) -> dict:
    return {k: v for k, v in res.items() if k != "timing"}


def test_interrupted_run_resumes_to_the_same_results(cl_inputs, cl_base, cl_cfg, tmp_path):
    full = run_continual(Run("dual-sr", "val_unseen", cl_inputs, cl_base, cl_cfg), tmp_path / "full", progress=False)
    part = tmp_path / "part"
    assert run_continual(Run("dual-sr", "val_unseen", cl_inputs, cl_base, cl_cfg), part, progress=False, stop_after=1) is None
    assert not (part / "results.json").exists() and (part / "state.pt").is_file()
    resumed = run_continual(Run("dual-sr", "val_unseen", cl_inputs, cl_base, cl_cfg), part, progress=False)
    assert _strip(resumed) == _strip(full)
    assert (part / "log.jsonl").read_text() == (tmp_path / "full" / "log.jsonl").read_text()


@pytest.fixture(scope="module")
def one_domain_done(cl_inputs, cl_base, tmp_path_factory):
    """A finetune run stopped after its first domain (its state.pt and log.jsonl)."""
    from vlncl.continual import ContinualConfig

    cfg = ContinualConfig(iterations=2, batch_size=3, replay_size=3, memory_size=6, eval_batch=16)
    part = tmp_path_factory.mktemp("state") / "part"
    assert run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cfg), part, progress=False, stop_after=1) is None
    return part


@pytest.mark.parametrize("field, value, names", [
    ("done", 99, "field 'done' is 99"),
    ("rows", "{}", "field 'rows' holds dict"),
    ("rows", "[[], []]", "expected rows of"),
    ("timing", "[1]", "field 'timing' holds list"),
    ("log_lines", -5, "field 'log_lines' is -5"),
    ("test_before", "null", "test_before"),
])
def test_a_tampered_run_state_is_refused(field, value, names, cl_inputs, cl_base, cl_cfg, one_domain_done, tmp_path):
    """A state whose fingerprint matches but whose progress cannot be this run's is refused, naming the field."""
    import shutil

    import torch

    part = tmp_path / "part"
    shutil.copytree(one_domain_done, part)
    st = torch.load(part / "state.pt", weights_only=True)
    st[field] = value
    torch.save(st, part / "state.pt")
    log = (part / "log.jsonl").read_bytes()
    with pytest.raises(VlnclError, match=names):
        run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg), part, progress=False)
    assert (part / "log.jsonl").read_bytes() == log  # refused before the log was touched


def test_killed_process_resumes_to_the_same_results(cl_inputs, cl_base, cl_cfg, tmp_path):
    """SIGKILL in the middle of the second domain's training; the same command again ends with the same results."""
    from vlncl.continual import PRESET_CONTINUAL

    cfg = replace(PRESET_CONTINUAL["tiny"], iterations=6)
    args = ["run-continual", "--preset", "tiny", "--method", "er", "--base", str(cl_base), "--scenes", str(cl_inputs.scenes),
            "--features", str(cl_inputs.features), "--data", str(cl_inputs.data), "--iterations", "6", "-q"]
    ref = run_continual(Run("er", "val_unseen", cl_inputs, cl_base, cfg), tmp_path / "ref", progress=False)
    out = tmp_path / "killed"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "vlncl.cli", *args, "--out", str(out)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    log = out / "log.jsonl"
    deadline = time.time() + 240
    while time.time() < deadline and proc.poll() is None:
        if log.is_file() and sum(1 for _ in open(log)) >= 8:  # two iterations into the second domain
            break
        time.sleep(0.05)
    assert proc.poll() is None, f"the run ended before it could be killed: {proc.stderr.read().decode()[-2000:]}"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (out / "results.json").exists()
    rc = subprocess.run([sys.executable, "-m", "vlncl.cli", *args, "--out", str(out)], env=env, capture_output=True, text=True)
    assert rc.returncode == 0, rc.stderr[-2000:]
    resumed = json.loads((out / "results.json").read_text())
    assert _strip(resumed) == _strip(ref)


def test_same_seed_same_results_other_seed_other_order(cl_inputs, cl_base, cl_cfg, tmp_path):
    a = run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg, seed=3), tmp_path / "a", progress=False)
    b = run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg, seed=3), tmp_path / "b", progress=False)
    assert _strip(a) == _strip(b)
    orders = {tuple(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg, seed=s).fingerprint()["domains"]) for s in range(6)}
    assert len(orders) == 2  # the two tiny val_unseen domains come in both orders across seeds


def test_a_finished_run_is_not_redone_and_other_settings_are_refused(cl_inputs, cl_base, cl_cfg, tmp_path):
    out = tmp_path / "run"
    first = run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg), out, progress=False)
    again = run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg), out, progress=False)
    assert again == first
    with pytest.raises(VlnclError, match="other settings.*iterations|other settings.*config"):
        run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, replace(cl_cfg, iterations=3)), out, progress=False)


def _cli(args, capsys):
    rc = main(args)
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_unknown_method_lists_the_known_ones(capsys, tmp_path):
    rc, _, err = _cli(["run-continual", "--preset", "tiny", "--workdir", str(tmp_path), "--method", "magic"], capsys)
    assert rc == 2 and "unknown method 'magic'" in err and "dual-sr" in err and "finetune" in err and "Traceback" not in err
    assert not any(tmp_path.iterdir())  # nothing was built for a bad name


def test_checkpoint_that_does_not_fit(cl_inputs, cl_base, cl_cfg, tmp_path, capsys):
    import torch

    st = torch.load(cl_base, weights_only=True)
    st["model_config"]["vocab_size"] += 5
    bad = tmp_path / "bad.pt"
    torch.save(st, bad)
    with pytest.raises(VlnclError, match="weights do not fit the model its model_config describes"):
        Run("finetune", "val_unseen", cl_inputs, bad, cl_cfg)  # the config says 5 more words than the weights hold
    w = st["model"]["word.weight"]
    st["model"]["word.weight"] = torch.cat([w, torch.zeros(5, w.shape[1])])
    torch.save(st, bad)
    with pytest.raises(VlnclError, match="vocabulary of .* words"):
        Run("finetune", "val_unseen", cl_inputs, bad, cl_cfg)  # a consistent checkpoint of another vocabulary
    st = torch.load(cl_base, weights_only=True)
    st["model"] = {k: v for k, v in st["model"].items() if not k.startswith("layers.0.")}
    torch.save(st, bad)
    with pytest.raises(VlnclError, match="weights do not fit"):
        Run("finetune", "val_unseen", cl_inputs, bad, cl_cfg)
    rc, _, err = _cli(["run-continual", "--preset", "tiny", "--base", str(tmp_path / "nope.pt"), "--scenes", str(cl_inputs.scenes),
                       "--features", str(cl_inputs.features), "--data", str(cl_inputs.data)], capsys)
    assert rc == 2 and "nope.pt: checkpoint not found" in err


def test_domains_too_small_to_split(cl_inputs, cl_base, cl_cfg, tmp_path):
    import shutil

    data = tmp_path / "data"
    shutil.copytree(cl_inputs.data, data)
    eps = json.loads((data / "R2R_val_unseen.json").read_text())
    scan = eps[0]["scan"]
    keep = [e for e in eps if e["scan"] != scan] + [next(e for e in eps if e["scan"] == scan)]  # one episode left
    (data / "R2R_val_unseen.json").write_text(json.dumps(keep))
    inp = replace(cl_inputs, data=data)
    run = Run("finetune", "val_unseen", inp, cl_base, cl_cfg)  # the one-episode domain is left out, and said so
    assert run.skipped == [scan] and scan not in [d.scan for d in run.domains] and run.domains
    (data / "R2R_val_unseen.json").write_text(json.dumps([next(e for e in eps if e["scan"] == scan)]))
    with pytest.raises(VlnclError, match="every domain has a single episode"):
        Run("finetune", "val_unseen", inp, cl_base, cl_cfg)
    (data / "R2R_val_unseen.json").write_text("[]")
    with pytest.raises(VlnclError, match="no episodes"):
        Run("finetune", "val_unseen", inp, cl_base, cl_cfg)


def test_eval_paths_caps_the_scored_episodes_and_keeps_old_fingerprints(cl_inputs, cl_base, cl_cfg, tmp_path):
    full = Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg)
    capped = Run("finetune", "val_unseen", cl_inputs, cl_base, replace(cl_cfg, eval_paths=1))
    assert "eval_paths" not in full.fingerprint()["config"]  # at its default: runs made before the field still match
    assert capped.fingerprint()["config"]["eval_paths"] == 1
    assert all(len(d.held_out) > 1 for d in full.domains)
    assert [capped.scored(d) for d in capped.domains] == [d.held_out[:1] for d in full.domains]
    res = run_continual(capped, tmp_path / "capped", progress=False)
    assert res["held_out_episodes"] == [1] * len(full.domains)
    # The base row is a real evaluation of exactly the first held-out path of each domain.
    from vlncl.agent.trainer import evaluate

    first = [evaluate(full.model, full.env, full.batcher, full.tok, d.held_out[:1])[0]["sr"] for d in full.domains]
    assert res["sr_matrix"][0] == pytest.approx(first)
