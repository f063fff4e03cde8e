"""Two processes on one output: the second is refused with one error naming the holder, never doubled.

Every command that writes an output takes an ``flock`` on ``.<name>.lock`` beside it for as long as it
writes. The kernel drops the lock when the holder dies (even by SIGKILL), so a killed run never
leaves a folder locked for good.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from vlncl.cli import main
from vlncl.errors import VlnclError
from vlncl.io import lock_path, locked


def _one_error(capsys, rc) -> str:
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and lines[0].startswith("vlncl: error:") and "Traceback" not in err, err
    return lines[0]


def _commands(tmp_path, tiny_dir, tiny_store, tiny_data, cl_base):
    agent = ["--scenes", str(tiny_dir), "--features", str(tiny_store), "--data", str(tiny_data), "--preset", "tiny",
             "--workdir", str(tmp_path / "w"), "-q"]
    return {
        "build-scenes": (tmp_path / "s", ["build-scenes", "--set", "tiny", "--out", str(tmp_path / "s"), "-q"]),
        "render-features": (tmp_path / "f.h5", ["render-features", "--scenes", str(tiny_dir), "--out", str(tmp_path / "f.h5"),
                                                "--resolution", "32", "--workers", "0", "-q"]),
        "merge-features": (tmp_path / "m.h5", ["merge-features", "--out", str(tmp_path / "m.h5"), str(tiny_store)]),
        "make-episodes": (tmp_path / "eps", ["make-episodes", "--scenes", str(tiny_dir), "--out", str(tmp_path / "eps"), "-q"]),
        "train-base": (tmp_path / "b" / "model.pt", ["train-base", "--out", str(tmp_path / "b" / "model.pt"), "--iterations", "1",
                                                     *agent]),
        "run-continual": (tmp_path / "run", ["run-continual", "--base", str(cl_base), "--out", str(tmp_path / "run"),
                                             "--iterations", "1", *agent]),
    }


@pytest.mark.parametrize("command", ["build-scenes", "render-features", "merge-features", "make-episodes", "train-base",
                                     "run-continual"])
def test_a_held_output_is_refused(command, tmp_path, capsys, tiny_dir, tiny_store, tiny_data, cl_base):
    target, args = _commands(tmp_path, tiny_dir, tiny_store, tiny_data, cl_base)[command]
    with locked(target, "the test"):
        before = sorted(p.name for p in tmp_path.rglob("*"))
        msg = _one_error(capsys, main(args))
        assert "in use by pid" in msg and "(the test)" in msg and str(target) in msg
        assert sorted(p.name for p in tmp_path.rglob("*")) == before, "a refused command wrote something"
    assert not lock_path(target).exists()


def test_report_output_is_locked(tmp_path, capsys):
    with locked(tmp_path / "rep", "the test"):
        from vlncl.report import write_report

        with pytest.raises(VlnclError, match="in use by pid"):
            write_report([], tmp_path / "rep")


def test_a_killed_holder_frees_the_output(tmp_path, capsys, tiny_dir):
    """A holder in another process refuses us; once it is SIGKILLed, the same command runs (the kernel freed the lock)."""
    out = tmp_path / "eps"
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time\nfrom vlncl.io import locked\n"
                               f"with locked({str(out)!r}, 'holder'):\n    print('held', flush=True)\n    time.sleep(120)\n"],
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        args = ["make-episodes", "--scenes", str(tiny_dir), "--out", str(out), "-q"]
        msg = _one_error(capsys, main(args))
        assert f"pid {holder.pid} (holder)" in msg
        os.kill(holder.pid, signal.SIGKILL)
        holder.wait(10)
        assert lock_path(out).exists()  # the dead holder's file is left, but nobody holds it
        assert main(args) == 0
        assert (out / "R2R_train.json").is_file() and not lock_path(out).exists()
    finally:
        if holder.poll() is None:
            holder.kill()


def test_the_lock_serialises_a_shared_cache(tmp_path):
    """wait=True: the second taker waits for the first instead of failing (the evaluation cache's merge)."""
    target = tmp_path / "cache.json"
    t0 = time.perf_counter()
    holder = subprocess.Popen([sys.executable, "-c", "import time\nfrom vlncl.io import locked\n"
                               f"with locked({str(target)!r}, 'first'):\n    print('held', flush=True)\n    time.sleep(1.5)\n"],
                              stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "held"
    with locked(target, "second", wait=True):
        waited = time.perf_counter() - t0
    holder.wait(10)
    assert waited >= 1.0, waited


def test_runs_sharing_a_base_merge_their_cached_scores(tmp_path):
    """Two runs from one base checkpoint each add a score to its evaluation cache; neither loses the other's."""
    from vlncl.continual.protocol import EvalCache

    ck = tmp_path / "model.pt"
    ck.write_bytes(b"weights")
    a, b = EvalCache(ck), EvalCache(ck)  # both loaded the (empty) cache before either wrote
    eps = [{"path_id": 1}]
    x = {"sr": 10.0, "osr": 20.0, "spl": 9.0, "ne": 3.0, "ndtw": 40.0, "tl": 8.0}
    y = {**x, "sr": 30.0}
    a.put("domain:x", eps, x)
    b.put("domain:y", eps, y)
    c = EvalCache(ck)
    assert c.get("domain:x", eps) == x and c.get("domain:y", eps) == y
    # a damaged entry is recomputed, not trusted
    c.data[next(k for k in c.data if "domain:x" in k)] = {**x, "sr": 500.0}
    assert c.get("domain:x", eps) is None
