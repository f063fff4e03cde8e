"""run-continual --executor ray: a local 2-CPU Ray gives the results of the same runs made one after another,
survives a worker killed with SIGKILL, names a failed run in the report, and refuses bad addresses and
a folder another sweep holds."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time

import pytest

from vlncl.cli import main

ray = pytest.importorskip("ray")


def _args(cl_inputs, cl_base, out, *extra):
    return ["run-continual", "--preset", "tiny", "--base", str(cl_base), "--scenes", str(cl_inputs.scenes),
            "--features", str(cl_inputs.features), "--data", str(cl_inputs.data), "--out", str(out), "-q", *extra]


def _strip(r: dict) -> dict:
    """A run's results without its wall times and where it was written."""
    return {k: v for k, v in r.items() if k not in ("timing", "_path")}


def _results(root, names):
    return {n: _strip(json.loads((root / n / "results.json").read_text())) for n in names}


@pytest.fixture(scope="module")
def local_ray():
    """One local Ray instance with 2 CPUs for this module's in-process sweeps (the CLI joins it)."""
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_sweep_on_ray_equals_the_same_runs_one_after_another(cl_inputs, cl_base, tmp_path, capsys, local_ray):
    names = ["finetune-seed0", "er-seed0"]
    assert main(_args(cl_inputs, cl_base, tmp_path / "seq", "--methods", "finetune,er", "--threads", "1")) == 0
    assert main(_args(cl_inputs, cl_base, tmp_path / "ray", "--methods", "finetune,er", "--executor", "ray")) == 0
    assert _results(tmp_path / "ray", names) == _results(tmp_path / "seq", names)
    report = (tmp_path / "ray" / "report" / "report.md").read_text()
    assert "failed" not in report and report.count("seed 0, base agent") == 2
    # A finished sweep again: nothing is rerun (the results files are untouched)
    before = {n: (tmp_path / "ray" / n / "results.json").stat().st_mtime_ns for n in names}
    assert main(_args(cl_inputs, cl_base, tmp_path / "ray", "--methods", "finetune,er", "--executor", "ray")) == 0
    assert {n: (tmp_path / "ray" / n / "results.json").stat().st_mtime_ns for n in names} == before
    assert "stage timings:" in capsys.readouterr().out


def test_a_failed_run_is_named_in_the_report_and_the_others_finish(cl_inputs, cl_base, tmp_path, capsys, local_ray):
    root = tmp_path / "sweep"
    (root / "er-seed0").mkdir(parents=True)
    (root / "er-seed0" / "notes.txt").write_text("mine")  # not a run's file: that run refuses its folder
    rc = main(_args(cl_inputs, cl_base, root, "--methods", "finetune,er", "--executor", "ray"))
    err = capsys.readouterr().err
    assert rc == 1
    assert "run er-seed0" in err and "notes.txt" in err and "1 of 2 run(s) failed" in err
    assert (root / "finetune-seed0" / "results.json").is_file() and not (root / "er-seed0" / "results.json").exists()
    report = (root / "report" / "report.md").read_text()
    assert "1 run(s) of this sweep failed" in report and "`er-seed0`" in report and "notes.txt" in report
    summary = json.loads((root / "report" / "summary.json").read_text())
    assert [f["run"] for f in summary["failed"]] == ["er-seed0"]
    assert (root / "er-seed0" / "notes.txt").read_text() == "mine"  # and the user's file is left alone


def test_a_folder_another_sweep_holds_is_refused(cl_inputs, cl_base, tmp_path, capsys, local_ray):
    from vlncl.io import locked

    root = tmp_path / "sweep"
    with locked(root, "run-continual (a sweep)"):  # what a running sweep holds
        rc = main(_args(cl_inputs, cl_base, root, "--methods", "finetune,er", "--executor", "ray"))
    err = capsys.readouterr().err
    assert rc == 2 and "in use by pid" in err and "(a sweep)" in err
    assert not root.exists() or not any(root.iterdir())


def test_a_worker_killed_mid_run_is_retried_and_the_sweep_ends_with_uninterrupted_results(cl_inputs, cl_base, tmp_path):
    """Two runs on a 2-CPU local Ray started by the command; one worker gets SIGKILL in its second domain."""
    names = ["finetune-seed0", "er-seed0"]
    common = ["--methods", "finetune,er", "--iterations", "6"]
    assert main(_args(cl_inputs, cl_base, tmp_path / "ref", *common, "--threads", "1")) == 0
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "vlncl.cli", *_args(cl_inputs, cl_base, out, *common, "--executor", "ray")],
                            env={**os.environ, "RAY_ADDRESS": ""}, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log, lock = out / "er-seed0" / "log.jsonl", out / ".er-seed0.lock"
    deadline, pid = time.time() + 300, None
    while time.time() < deadline and proc.poll() is None:
        if log.is_file() and sum(1 for _ in open(log)) >= 8 and lock.is_file():  # two iterations into domain 2
            m = re.search(r"pid (\d+)", lock.read_text())
            if m:
                pid = int(m[1])
                break
        time.sleep(0.05)
    assert pid is not None, f"the run ended before it could be killed: {proc.communicate()[1][-2000:]}"
    assert pid != proc.pid  # a Ray worker, not the command
    os.kill(pid, signal.SIGKILL)
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err[-3000:]
    assert _results(out, names) == _results(tmp_path / "ref", names)


def test_without_ray_the_error_says_how_to_install_it(cl_inputs, cl_base, tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray now fails, as where it is not installed
    rc = main(_args(cl_inputs, cl_base, tmp_path / "r", "--executor", "ray"))
    err = capsys.readouterr().err
    assert rc == 2 and "pip install 'vlncl[ray]'" in err
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("extra, says", [
    (["--ray-address", "127.0.0.1:1"], "cannot reach a Ray cluster there"),  # nothing listens on port 1
    (["--ray-address", "ray://127.0.0.1:1"], "cannot reach a Ray cluster there"),
    (["--ray-address", "10.255.255.1:6379", "--ray-timeout", "1.5"], r"within 1.5 s|timeout 1.5 s"),
    (["--ray-address", "nowhere"], "expected auto, HOST:PORT or ray://HOST:PORT"),
    (["--ray-address", "http://h:1"], "expected auto, HOST:PORT or ray://HOST:PORT"),
])
def test_an_unreachable_or_malformed_address_fails_fast_without_starting_ray(cl_inputs, cl_base, tmp_path, capsys,
                                                                              extra, says):
    if ray.is_initialized():
        ray.shutdown()
    t = time.perf_counter()
    rc = main(_args(cl_inputs, cl_base, tmp_path / "r", "--executor", "ray", *extra))
    took = time.perf_counter() - t
    err = capsys.readouterr().err
    assert rc == 2 and re.search(says, err), err
    assert took < 30
    assert not ray.is_initialized()  # no local instance was started instead


def test_ray_options_need_the_ray_executor(cl_inputs, cl_base, tmp_path, capsys):
    for extra in (["--ray-address", "auto"], ["--cpus-per-run", "2"], ["--gpus-per-run", "0.5"]):
        rc = main(_args(cl_inputs, cl_base, tmp_path / "r", *extra))
        assert rc == 2 and "only with --executor ray" in capsys.readouterr().err
    rc = main(_args(cl_inputs, cl_base, tmp_path / "r", "--executor", "ray", "--threads", "2"))
    assert rc == 2 and "--cpus-per-run" in capsys.readouterr().err
