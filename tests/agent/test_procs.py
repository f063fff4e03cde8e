"""train-base --procs N: the command starts its own DDP ranks, trains what torchrun trains, and owns them."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import torch

from vlncl.agent.launch import default_procs
from vlncl.agent.trainer import load_checkpoint, read_log

SMALL = ["--set", "hidden=32", "--set", "cross_layers=1", "-q"]


def _args(tiny_dir, tiny_store, tiny_data, wd: Path, out: Path, iterations: int) -> list[str]:
    return ["train-base", "--preset", "tiny", "--scenes", str(tiny_dir), "--features", str(tiny_store), "--data",
            str(tiny_data), "--workdir", str(wd), "--out", str(out), "--iterations", str(iterations), *SMALL]


def _env() -> dict:
    return {**os.environ, "OMP_NUM_THREADS": "1"}


def test_two_procs_train_the_model_torchrun_trains(tiny_dir, tiny_store, tiny_data, tmp_path):
    """Same seed, same inputs: --procs 2 and the README's torchrun command give the same weights, and the
    command says its result once, with no traceback."""
    a, b = tmp_path / "a" / "model.pt", tmp_path / "b" / "model.pt"
    r = subprocess.run([sys.executable, "-m", "vlncl.cli", *_args(tiny_dir, tiny_store, tiny_data, tmp_path / "w", a, 3),
                        "--procs", "2"], env=_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Traceback" not in r.stderr and "find_unused_parameters" not in r.stderr, r.stderr[-2000:]
    assert json.loads(r.stdout)["iterations"] == 3  # one JSON document: rank 0's
    t = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node=2", "--master_port=29541",
                        "-m", "vlncl.cli", *_args(tiny_dir, tiny_store, tiny_data, tmp_path / "w", b, 3)],
                       env=_env(), capture_output=True, text=True, timeout=300)
    assert t.returncode == 0, t.stderr[-3000:]
    sa, sb = load_checkpoint(a), load_checkpoint(b)
    assert sa["step"] == sb["step"] == 3
    assert all(torch.equal(sa["model"][k], sb["model"][k]) for k in sa["model"])
    assert not list(a.parent.glob(".*")), "no lock or temporary file left"


def test_a_killed_command_takes_its_ranks_along_and_resumes(tiny_dir, tiny_store, tiny_data, tmp_path):
    """kill -9 of the command: its ranks go too (none keeps training or holding the lock), and the same
    command then finishes the run from the last checkpoint, logging no iteration twice."""
    out = tmp_path / "run" / "model.pt"
    args = [*_args(tiny_dir, tiny_store, tiny_data, tmp_path / "w", out, 40), "--set", "train.ckpt_every=5", "--procs", "2"]
    p = subprocess.Popen([sys.executable, "-m", "vlncl.cli", *args], env=_env(), stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 240
    while not out.is_file() and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.2)
    assert out.is_file() and p.poll() is None, "no checkpoint before the kill"
    p.send_signal(signal.SIGKILL)
    p.wait()
    deadline = time.monotonic() + 60
    while _ranks_of(out) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not _ranks_of(out), "a rank outlived the killed command"
    killed_at = load_checkpoint(out)["step"]
    assert 0 < killed_at < 40
    r = subprocess.run([sys.executable, "-m", "vlncl.cli", *args], env=_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert load_checkpoint(out)["step"] == 40
    steps = [row["iter"] for row in read_log(out.with_suffix(".jsonl"))]
    assert len(steps) == len(set(steps)) and max(steps) == 40


def _ranks_of(out: Path) -> list[int]:
    """Processes whose command line names this run's checkpoint."""
    found = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                cmd = (d / "cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            if str(out).encode() in cmd and b"--procs" in cmd:
                found.append(int(d.name))
    return found


def test_the_default_is_two_procs_only_where_it_pays(monkeypatch):
    assert default_procs("cpu", "tiny", 0) == 1  # seconds of work: a second process costs more than it saves
    assert default_procs("cuda", "default", 0) == 1
    assert default_procs("cpu", "default", 1) == 1  # --threads given: one process, as asked
    expect = 2 if len(os.sched_getaffinity(0)) >= 2 else 1
    assert default_procs("cpu", "default", 0) == default_procs("cpu", "paper", 0) == expect
    monkeypatch.setenv("WORLD_SIZE", "2")
    assert default_procs("cpu", "default", 0) == 1  # under torchrun the ranks are there already
