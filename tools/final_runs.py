"""The fair comparison's runs (README "Continual learning"): every run of the plan below, made with the real
command, resumable across sessions, and its summary committed under ``results/``.

    python tools/final_runs.py [--workdir vlncl-work] [--stream houses] [--parallel 2] [--stop-after MIN]
        [--only NAME,...] [--dry-run] [--collect-only]

Each run is one ``vlncl run-continual --method M --seed S [--set ...] --threads 1 --out RUN`` command, where
RUN is ``WORKDIR/runs/final-<benchmark>-<split>-<stream>/<method>[-<settings>]-seed<S>`` (the folder name a
sweep gives it), ``--parallel`` of them at a time; a run already committed under ``results/`` is not made again.
Every run starts from the same base agent,
``WORKDIR/runs/base-default-seed0/model.pt``, trained with ``vlncl train-base --procs 1 --threads 1`` (one torch
thread: it rebuilt the same checkpoint in two sessions; on the AVX-512 machine of a later session it gave
another model, and rebuilt the same one only with ``ATEN_CPU_CAPABILITY=avx2 MKL_ENABLE_INSTRUCTIONS=AVX2
ONEDNN_MAX_CPU_ISA=AVX2``, ``ISA_CAPS``, which this script sets for its runs), and the script refuses a base
agent other than the one the committed runs started from (``check_base``). A finished run is skipped and a
killed one resumes, so the script can be stopped (``--stop-after``: start no run after MIN minutes) and started
again in a later session. After each run its ``results.json`` is copied (write, then rename) to
``results/continual/<benchmark>-<split>-<stream>/<run>/results.json``; a committed file that differs from the
run's is an error, not overwritten (it came from another base agent or other inputs). At the end
``vlncl report`` writes that folder's ``report/``.

The plan (issue 19): five seeds of the headline methods and the step-size-matched controls, three of the rest,
in the order seeds 0-2 of everything (headline first), then seeds 3-4 of the headline, so that a session
stopped part-way has whole seeds of many methods rather than many seeds of a few; then the tuned EWC (TUNED).
"""

from __future__ import annotations

import argparse
import filecmp
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# (method, --set pairs): the headline rows, five seeds each.
HEADLINE = [
    ("finetune", ()), ("er", ()), ("ewc", ()), ("lamaml", ()), ("dual-sr", ()), ("dual-sr-no-outer", ()),
    # lr x beta: the step size of Dual-SR's outer step at beta = 0.5, given to the methods without one
    ("er", ("budget.lr=0.025",)), ("dual-sr-no-outer", ("budget.lr=0.025",)),
    ("joint", ()),  # the offline upper bound of each seed: intransigence is measured against it
]
# Three seeds each: the other baselines, the ablations, the beta sweep and the EWC lambda sweep.
REST = [
    ("agem", ()), ("esr", ()), ("perpr", ()), ("cumulative", ()),
    ("dual-sr-fixed-alpha", ()), ("dual-sr-unbalanced", ()),
    ("dual-sr", ("beta=0.25",)), ("dual-sr", ("beta=0.75",)), ("dual-sr", ("beta=1.0",)),
    ("ewc", ("lam=0.1",)), ("ewc", ("lam=10",)), ("ewc", ("lam=100",)),
]
# Added after the 81 runs above were made on the houses stream (a reviewer's point: the five-seed ewc row is lambda
# = 1, fixed before the sweep, and the sweep's pick, 0.1, was its lowest value and scored on the seeds that picked
# it): the sweep's pick at seeds 3 and 4 too, seeds that did not pick it, and a lower lambda at seeds 0-2, so that
# the pick is not at the sweep's edge. Made last, so that the plan above is unchanged and still made first.
TUNED = [(("ewc", ("lam=0.1",)), (3, 4)), (("ewc", ("lam=0.01",)), (0, 1, 2))]
# The conditions stream as its default-v3 table was measured: every condition but the default, each over all the
# split's houses, scored on 40 held-out paths per domain, with --observations live: a viewpoint is rendered under
# its condition when a run first needs it and kept in that condition's store (each run writes its own part files,
# so parallel runs share them safely). That renders the val_unseen houses' viewpoints only: 8 stores of the whole
# set, which render-features would make, cost about 8 times as much.
# torch, MKL and oneDNN at the AVX2 level, as on the machine that made the committed runs: with these caps an
# AVX-512 machine rebuilt their base agent byte for byte and made a committed run again to the last digit.
ISA_CAPS = {"ATEN_CPU_CAPABILITY": "avx2", "MKL_ENABLE_INSTRUCTIONS": "AVX2", "ONEDNN_MAX_CPU_ISA": "AVX2"}
TRAIN_BASE = " ".join(f"{k}={v}" for k, v in ISA_CAPS.items()) + " vlncl train-base --preset default --seed 0 --procs 1 --threads 1"
STREAM_ARGS = {"houses": [], "conditions": ["--stream", "conditions", "--eval-paths", "40", "--observations", "live"]}


def plan() -> list[tuple[str, tuple, int]]:
    """Every (method, sets, seed), in the order they are made."""
    out = [(m, s, seed) for seed in range(3) for m, s in HEADLINE + REST]
    out += [(m, s, seed) for seed in (3, 4) for m, s in HEADLINE]
    out += [(m, s, seed) for (m, s), seeds in TUNED for seed in seeds]
    return out


def run_folder_name(method: str, sets: tuple, seed: int) -> str:
    """The name ``run-continual`` gives this run inside a sweep folder."""
    from vlncl.cli import _parse_sets
    from vlncl.continual.sweep import run_name

    kv = _parse_sets(list(sets))
    budget = {k[len("budget."):]: v for k, v in kv.items() if k.startswith("budget.")}
    return run_name(method, seed, {k: v for k, v in kv.items() if not k.startswith("budget.")}, budget)


def command(method: str, sets: tuple, seed: int, out: Path, work: Path, base: Path, stream: str) -> list[str]:
    cmd = [sys.executable, "-m", "vlncl.cli", "run-continual", "--domains", "val_unseen", "--method", method,
           "--seed", str(seed), "--base", str(base), "--workdir", str(work), "--threads", "1", "--out", str(out), "-q"]
    for s in sets:
        cmd += ["--set", s]
    return cmd + STREAM_ARGS[stream]


def check_base(base: Path, dest: Path) -> None:
    """Refuse a base agent other than the one the committed runs of this stream started from: its remaining runs
    would not be seeds of one experiment (``vlncl report`` refuses to mix them). A base agent trained again from
    the same inputs and seed can be another model: floating-point sums in another order (on a new machine of a
    later session the same command gave another checkpoint; README, "Results on the current benchmark")."""
    from vlncl.continual.protocol import _sha256

    made = {}
    for f in sorted(dest.glob("*/results.json")):
        try:
            sha = json.loads(f.read_text())["fingerprint"]["base_checkpoint_sha256"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise SystemExit(f"{f}: no fingerprint.base_checkpoint_sha256 ({e}); is it a run-continual results.json?")
        made.setdefault(sha, []).append(f.parent.name)
    if not made:
        return
    have = _sha256(base)
    if set(made) != {have}:
        other = ", ".join(f"{sha[:12]} ({len(runs)} run{'s' * (len(runs) != 1)}, e.g. {runs[0]})"
                          for sha, runs in made.items() if sha != have)
        raise SystemExit(f"{base}: sha256 {have[:12]}, but the committed runs under {dest} started from {other}. "
                         "The rest of the plan must start from that same checkpoint; this one is another model "
                         "(retrained on another machine, the same command can give another checkpoint). Put that "
                         f"checkpoint at {base} (rebuilt by: {TRAIN_BASE}; README), or move {dest} aside to make the "
                         "whole stream again.")


def collect(run: Path, dest: Path) -> str:
    """Copy a finished run's results.json into the committed folder; 'new', 'same', or an error."""
    src, dst = run / "results.json", dest / run.name / "results.json"
    if dst.is_file():
        if filecmp.cmp(src, dst, shallow=False):
            return "same"
        raise SystemExit(f"{dst}: differs from {src} (another base agent or other inputs?); not overwritten")
    from vlncl.io import atomic_write_bytes

    atomic_write_bytes(dst, src.read_bytes())  # makes the folder; a kill leaves no half-written file
    return "new"


# The README's table of the final runs (tests/test_readme_tables.py checks it against the committed results)
TABLE_COLUMNS = [("st", "{:+.2f}"), ("ut", "{:+.2f}"), ("la", "{:.2f}"), ("intransigence", "{:+.2f}"),
                 ("forgetting", "{:.2f}"), ("acc", "{:.2f}"), ("test_unseen_after_sr", "{:.1f}")]
TABLE_HEAD = "| {} | seeds | ST | UT | LA | intransigence | forgetting | ACC | {} |"


def table_cell(s: dict, form: str) -> str:
    """One cell: – where the method has no such figure (the offline joint run has no ST, UT, LA or forgetting,
    and is the reference of intransigence)."""
    from vlncl.report import fmt_stat

    return fmt_stat(s["mean"], s["std"], s["n"], form)


def readme_table(dest: Path) -> str:
    """Every method of the committed runs, in vlncl report's order: seeds, then each column's mean ± sample std.
    The first column is 'method', or 'method (conditions stream)' for a stream's runs other than houses, so
    that the README's two tables have headers of their own."""
    from vlncl.report import common_tag, load_results, shared_stream, summary_rows, untag

    results = load_results([dest])
    tag = common_tag(results)  # the conditions stream's: said once, above the table
    stats = {(untag(r["method"], tag), r["metric"]): r for r in summary_rows(results)}
    before = {f"{s['mean']:.1f}" for (_, metric), s in stats.items() if metric == "test_unseen_before_sr"}
    head = f"test_unseen SR after ({before.pop()} before)" if len(before) == 1 else "test_unseen SR after"
    shared = shared_stream(results)
    first = f"method ({shared[0]} stream)" if shared else "method"
    lines = [TABLE_HEAD.format(first, head), "|" + " --- |" * (len(TABLE_COLUMNS) + 2)]
    for method in dict.fromkeys(m for m, _ in stats):
        cells = [method, str(stats[(method, "acc")]["n"])] + [table_cell(stats[(method, k)], f) for k, f in TABLE_COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def readme_paired_table(dest: Path) -> str:
    """The report's paired differences that the README shows: each headline row and each TUNED row minus dual-sr,
    and dual-sr minus finetune, over their common seeds, each line as ``vlncl report`` writes it in ``report.md``."""
    from vlncl.report import common_tag, load_results, row_name, table_paired, untag

    results = load_results([dest])
    tag = common_tag(results)
    shown = HEADLINE + [row for row, _ in TUNED]
    names = {run_folder_name(m, s, seed) for m, s, seed in plan() if (m, s) in shown}
    labels = {untag(row_name(r), tag) for r in results if Path(r["_path"]).parent.name in names}
    lines = untag(table_paired(results), tag).splitlines()
    keep = []
    for line in lines[2:]:
        method, minus = (c.strip() for c in line.strip().strip("|").split("|")[:2])
        if method in labels and "dual-sr" in (method, minus):
            keep.append(line)
    return "\n".join(lines[:2] + keep)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--stream", default="houses", choices=sorted(STREAM_ARGS))
    ap.add_argument("--parallel", type=int, default=2, help="runs at a time, one torch thread each")
    ap.add_argument("--stop-after", type=float, default=0, help="start no run after this many minutes (0: no limit)")
    ap.add_argument("--only", default="", help="comma-separated run names (e.g. er-seed0): only these")
    ap.add_argument("--dry-run", action="store_true", help="print the commands of the runs still to make")
    ap.add_argument("--collect-only", action="store_true", help="copy finished runs and write the report; start none")
    a = ap.parse_args()

    from vlncl.config import get_preset
    from vlncl.scenes.sets import get_set

    work = Path(a.workdir).resolve()
    version = get_set(get_preset("default").scene_set).version  # the default benchmark's (it names the results)
    tag = f"{version}-val_unseen-{a.stream}"
    sweep, dest = work / "runs" / f"final-{tag}", ROOT / "results" / "continual" / tag
    base = work / "runs" / "base-default-seed0" / "model.pt"
    if not base.is_file() and not a.dry_run:
        raise SystemExit(f"{base}: missing; train it first: {TRAIN_BASE} --workdir {work}")
    if base.is_file():
        check_base(base, dest)
    only = {n.strip() for n in a.only.split(",") if n.strip()}
    todo = [(m, s, seed, sweep / run_folder_name(m, s, seed)) for m, s, seed in plan()]
    if only:
        unknown = only - {r[3].name for r in todo}
        if unknown:
            raise SystemExit(f"--only: not in the plan: {', '.join(sorted(unknown))}")
        todo = [r for r in todo if r[3].name in only]
    for _, _, _, run in todo:  # what earlier sessions finished
        if (run / "results.json").is_file():
            collect(run, dest)
    # a run whose results.json is committed is not made again, even if this machine's work folder never held it
    todo = [r for r in todo if not any((d / "results.json").is_file() for d in (r[3], dest / r[3].name))]
    print(f"{tag}: {len(plan())} runs in the plan, {len(todo)} still to make", flush=True)
    if a.dry_run:
        for m, s, seed, run in todo:
            print(" ".join(command(m, s, seed, run, work, base, a.stream)[2:]))
        return 0
    t0, running, failed = time.perf_counter(), [], []
    # One torch thread and one llvmpipe raster thread a run. OSMesa starts a raster thread per core: a render-features
    # worker beside a 1-thread train-base slowed it from about 2.0 to 3.9 s an iteration here. The pixels do not
    # depend on the count (a night panorama of house00, LP_NUM_THREADS=1 against unset: the same PNG bytes).
    env = {**os.environ, **ISA_CAPS, "OMP_NUM_THREADS": "1", "LP_NUM_THREADS": "1",
           "MUJOCO_GL": os.environ.get("MUJOCO_GL", "osmesa")}
    while (todo and not a.collect_only) or running:
        late = a.stop_after and time.perf_counter() - t0 > a.stop_after * 60
        while todo and not late and not a.collect_only and len(running) < a.parallel:
            m, s, seed, run = todo.pop(0)
            run.parent.mkdir(parents=True, exist_ok=True)
            log = open(run.parent / f".{run.name}.log", "ab")
            running.append((subprocess.Popen(command(m, s, seed, run, work, base, a.stream), stdout=log,
                                             stderr=subprocess.STDOUT, env=env), run, time.perf_counter(), log))
        if late:
            todo = []
        for item in list(running):
            proc, run, t, log = item
            if proc.poll() is None:
                continue
            running.remove(item)
            log.close()
            if proc.returncode:
                failed.append(run.name)
                print(f"FAILED {run.name} (exit {proc.returncode}; log {run.parent / f'.{run.name}.log'})", flush=True)
            else:
                print(f"{run.name}: {time.perf_counter() - t:.0f} s, {collect(run, dest)}", flush=True)
        time.sleep(1)
    if any(dest.glob("*/results.json")):
        rel = dest.relative_to(ROOT)  # the report lists its runs by this path: the repository's, not this machine's
        subprocess.run([sys.executable, "-m", "vlncl.cli", "report", str(rel), "--out", str(rel / "report"), "-q"],
                       check=True, cwd=ROOT)
        print(readme_table(dest))
        print()
        print(readme_paired_table(dest))
    print(f"done in {time.perf_counter() - t0:.0f} s; failed: {', '.join(failed) or 'none'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
