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

import numpy as np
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


NAMES = ["finetune-seed0", "er-seed0"]
SWEEP = ["--methods", "finetune,er", "--iterations", "10"]


@pytest.fixture(scope="module")
def one_after_another(cl_inputs, cl_base, tmp_path_factory):
    """The two runs of SWEEP made one after another in this process, with one torch thread (as each Ray task)."""
    root = tmp_path_factory.mktemp("sequential")
    assert main(_args(cl_inputs, cl_base, root, *SWEEP, "--threads", "1")) == 0
    return _results(root, NAMES)


def test_sweep_on_ray_equals_the_same_runs_one_after_another(cl_inputs, cl_base, tmp_path, capsys, local_ray,
                                                             one_after_another):
    assert main(_args(cl_inputs, cl_base, tmp_path / "ray", *SWEEP, "--executor", "ray")) == 0
    assert _results(tmp_path / "ray", NAMES) == one_after_another
    report = (tmp_path / "ray" / "report" / "report.md").read_text()
    assert "failed" not in report and report.count("seed 0, base agent") == 2
    # A finished sweep again: nothing is rerun (the results files are untouched)
    before = {n: (tmp_path / "ray" / n / "results.json").stat().st_mtime_ns for n in NAMES}
    assert main(_args(cl_inputs, cl_base, tmp_path / "ray", *SWEEP, "--executor", "ray")) == 0
    assert {n: (tmp_path / "ray" / n / "results.json").stat().st_mtime_ns for n in NAMES} == before
    assert "stage timings:" in capsys.readouterr().out
    # One run (its folder is the run's own, locked by the run in its worker)
    assert main(_args(cl_inputs, cl_base, tmp_path / "one", "--method", "finetune", "--iterations", "10",
                      "--executor", "ray")) == 0
    assert _strip(json.loads((tmp_path / "one" / "results.json").read_text())) == one_after_another["finetune-seed0"]


def test_a_failed_run_is_named_in_the_report_and_the_others_finish(cl_inputs, cl_base, tmp_path, capsys, local_ray):
    root = tmp_path / "sweep"
    (root / "er-seed0").mkdir(parents=True)
    (root / "er-seed0" / "notes.txt").write_text("mine")  # not a run's file: that run refuses its folder
    rc = main(_args(cl_inputs, cl_base, root, "--methods", "finetune,er", "--executor", "ray"))
    err = capsys.readouterr().err
    assert rc == 1, err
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


def test_a_worker_killed_mid_run_is_retried_and_the_sweep_ends_with_uninterrupted_results(cl_inputs, cl_base, tmp_path,
                                                                                           one_after_another):
    """The sweep on a 2-CPU local Ray that the command starts; one worker gets SIGKILL in its run's second domain."""
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "vlncl.cli", *_args(cl_inputs, cl_base, out, *SWEEP, "--executor", "ray")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log, lock = out / "er-seed0" / "log.jsonl", out / ".er-seed0.lock"
    deadline, pid = time.time() + 300, None
    while time.time() < deadline and proc.poll() is None:
        if log.is_file() and sum(1 for _ in open(log)) >= 12 and lock.is_file():  # two iterations into domain 2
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
    assert _results(out, NAMES) == one_after_another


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


def test_auto_names_the_cluster_it_found_and_does_not_start_one(cl_inputs, cl_base, tmp_path, capsys, monkeypatch):
    if ray.is_initialized():
        ray.shutdown()
    monkeypatch.setenv("RAY_ADDRESS", "127.0.0.1:1")  # where auto looks first: a cluster that is gone
    rc = main(_args(cl_inputs, cl_base, tmp_path / "r", "--executor", "ray", "--ray-address", "auto"))
    err = capsys.readouterr().err
    assert rc == 2 and "--ray-address auto (127.0.0.1:1): cannot reach a Ray cluster there" in err, err
    assert not ray.is_initialized() and not (tmp_path / "r").exists()


def test_ray_options_need_the_ray_executor(cl_inputs, cl_base, tmp_path, capsys):
    for extra in (["--ray-address", "auto"], ["--cpus-per-run", "2"], ["--gpus-per-run", "0.5"]):
        rc = main(_args(cl_inputs, cl_base, tmp_path / "r", *extra))
        assert rc == 2 and "only with --executor ray" in capsys.readouterr().err
    rc = main(_args(cl_inputs, cl_base, tmp_path / "r", "--executor", "ray", "--threads", "2"))
    assert rc == 2 and "--cpus-per-run" in capsys.readouterr().err


def test_a_missing_condition_store_of_a_sweep_is_rendered_on_ray(cl_inputs, tmp_path, local_ray):
    """run-continual --stream conditions --executor ray renders the conditions' missing stores as Ray tasks."""
    import h5py

    from vlncl.agent.pipeline import condition_inputs
    from vlncl.executor import ray_session

    with ray_session(None) as session:  # joins the module's local Ray
        night = condition_inputs(cl_inputs, "night", tmp_path, session=session, progress=False)
    assert night.condition == "night" and night.features.parent == tmp_path / "features"
    with h5py.File(night.features, "r") as f, h5py.File(cl_inputs.features, "r") as d:
        assert f.attrs["complete"] and f.attrs["condition"] == "night"
        assert sorted(f.keys()) == sorted(d.keys())
        k = sorted(f.keys())[0]
        assert not np.allclose(f[k][()], d[k][()])  # the same viewpoint, seen at night
