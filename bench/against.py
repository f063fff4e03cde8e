"""Run a benchmark against another commit in the same run: ``--against REV``.

The other commit is checked out into a temporary git worktree, and the same
measuring function of *this* bench script runs in a subprocess whose
``PYTHONPATH`` puts that worktree's ``vlncl`` first. The two sides alternate
(``rounds`` times each), so drift of a shared machine falls on both.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def commit_of(rev: str) -> str:
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", rev], check=True, capture_output=True,
                          text=True).stdout.strip()


@contextlib.contextmanager
def worktree(rev: str):
    """A detached worktree of ``rev``, removed afterwards."""
    d = Path(tempfile.mkdtemp(prefix="vlncl-against-"))
    tree = d / "tree"
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "-q", "--detach", str(tree), rev], check=True)
    try:
        yield tree
    finally:
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=False)
        with contextlib.suppress(OSError):
            d.rmdir()


def run_side(script: str, tree: Path | None, args: list[str], procs: int = 1) -> dict:
    """Run ``script --worker ARGS`` with ``tree``'s vlncl (None: this checkout's); its last stdout line is JSON.

    ``procs`` > 1 runs it as that many DDP ranks of one torch thread each (``torchrun --standalone``; the
    script's rank 0 prints the JSON), as ``vlncl train-base --procs`` trains."""
    env = dict(os.environ)
    launch = []
    if procs > 1:
        launch = ["-m", "torch.distributed.run", "--standalone", f"--nproc_per_node={procs}"]
        env["OMP_NUM_THREADS"], env["TORCH_CPP_LOG_LEVEL"] = "1", "ERROR"
    path = str(tree if tree is not None else ROOT)
    env["PYTHONPATH"] = path + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    p = subprocess.run([sys.executable, *launch, script, "--worker", *args], env=env, capture_output=True, text=True)
    if p.returncode:
        sys.stderr.write(p.stderr[-4000:])
        raise SystemExit(f"{script} ({'this checkout' if tree is None else tree}) failed with {p.returncode}")
    out = json.loads(p.stdout.strip().splitlines()[-1])
    with contextlib.suppress(KeyError):
        assert Path(out.pop("vlncl")).resolve().is_relative_to(Path(path).resolve()), "ran the wrong vlncl"
    return out


def compare(script: str, rev: str, args: list[str], rounds: int = 2, mine_args: list[str] | None = None,
            mine_procs: int = 1) -> tuple[list[dict], list[dict]]:
    """Alternate this checkout and ``rev`` ``rounds`` times; returns (this checkout's runs, rev's runs).

    ``mine_args`` (default ``args``) and ``mine_procs`` are this checkout's, where it runs in another way."""
    mine, theirs = [], []
    with worktree(rev) as tree:
        for _ in range(rounds):
            theirs.append(run_side(script, tree, args))
            mine.append(run_side(script, None, args if mine_args is None else mine_args, mine_procs))
    return mine, theirs
