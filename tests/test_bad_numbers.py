"""Every number a user can give is checked: one line ``vlncl: error: ...``, exit status 2, no traceback, nothing written.

The table covers every numeric option of every command and the ``--set`` values of train-base and
run-continual (type, range, finiteness). All of these fail before any input is read or built.
"""

from __future__ import annotations

import pytest

from vlncl.cli import main

BAD = [
    # (arguments, what the message must name)
    (["build-scenes", "--set", "tiny", "--workers", "-1"], "--workers"),
    (["build-scenes", "--set", "tiny", "--workers", "two"], "--workers"),
    (["build-scenes", "--set", "tiny", "--seed", "-3"], "--seed"),
    (["make-episodes", "--episode-version", "0"], "--episode-version"),  # 0: never a version
    (["build-scenes", "--from-mesh", "m.obj", "--scene-id", "m", "--scale", "0"], "--scale"),
    (["build-scenes", "--from-mesh", "m.obj", "--scene-id", "m", "--scale", "nan"], "--scale"),
    (["build-scenes", "--from-mesh", "m.obj", "--scene-id", "m", "--scale", "inf"], "--scale"),
    (["render-panorama", "--scenes", "S", "--scene", "x", "--out", "p.png", "--resolution", "0"], "--resolution"),
    (["render-panorama", "--scenes", "S", "--scene", "x", "--out", "p.png", "--resolution", "100000"], "--resolution"),
    (["render-panorama", "--scenes", "S", "--scene", "x", "--out", "p.png", "--vfov", "-inf"], "--vfov"),
    (["render-features", "--resolution", "-64"], "--resolution"),
    (["render-features", "--resolution", "12.5"], "--resolution"),
    (["render-features", "--vfov", "200"], "--vfov"),
    (["render-features", "--vfov", "NaN"], "--vfov"),
    (["render-features", "--workers", "-2"], "--workers"),
    (["make-episodes", "--seed", "-1"], "--seed"),
    (["make-episodes", "--train-per-scene", "0"], "--train-per-scene"),
    (["make-episodes", "--val-seen-per-scene", "-5"], "--val-seen-per-scene"),
    (["make-episodes", "--unseen-per-scene", "x"], "--unseen-per-scene"),
    (["train-base", "--iterations", "0"], "--iterations"),
    (["train-base", "--iterations", "1e9x"], "--iterations"),
    (["train-base", "--seed", "-1"], "--seed"),
    (["train-base", "--set", "train.lr=NaN"], "train.lr"),
    (["train-base", "--set", "train.lr=Infinity"], "train.lr"),
    (["train-base", "--set", "train.lr=-0.001"], "train.lr"),
    (["train-base", "--set", "lr=0"], "lr"),
    (["train-base", "--set", "hidden=12.5"], "hidden"),
    (["train-base", "--set", "heads=0"], "heads"),
    (["train-base", "--set", "dropout=1.5"], "dropout"),
    (["train-base", "--set", "dropout=true"], "dropout"),
    (["train-base", "--set", "batch_size=[1,2]"], "batch_size"),
    (["train-base", "--set", "frame=sideways"], "frame"),
    (["train-base", "--set", "weights.rl=null"], "weights.rl"),
    (["evaluate", "--checkpoint", "random", "--out", "e.json", "--seed", "-4"], "--seed"),
    (["run-continual", "--seeds", "0"], "--seeds"),
    (["run-continual", "--seeds", "-2"], "--seeds"),
    (["run-continual", "--seed", "-1"], "--seed"),
    (["run-continual", "--iterations", "0"], "--iterations"),
    (["run-continual", "--eval-paths", "-1"], "--eval-paths"),
    (["run-continual", "--method", "dual-sr", "--set", "beta=nan"], "beta"),
    (["run-continual", "--method", "dual-sr", "--set", "beta=-0.5"], "beta"),
    (["run-continual", "--method", "dual-sr", "--set", "beta=true"], "beta"),
    (["run-continual", "--method", "ewc", "--set", "fisher_batches=2.5"], "fisher_batches"),
    (["run-continual", "--method", "dual-sr", "--set", "buffer=bogus"], "buffer must be one of 'balanced', 'reservoir'"),
    (["run-continual", "--method", "dual-sr", "--set", "beta=0.1", "--set", "beta=0.2"], "--set beta: given twice"),
    (["run-continual", "--method", "dual-sr", "--set", "=3"], "with a key"),
    (["build-scenes", "--set", "tiny", "--scale", "2"], "--scale: only with --from-mesh"),
    (["run-continual", "--method", "er", "--set", "budget.lr=0"], "budget.lr=0: expected a number above 0"),
    (["run-continual", "--method", "er", "--set", "budget.lr=-0.1"], "budget.lr"),
    (["run-continual", "--method", "er", "--set", "budget.lr=fast"], "budget.lr"),
    (["run-continual", "--method", "er", "--set", "budget.iterations=2.5"], "budget.iterations"),
    (["run-continual", "--method", "er", "--set", "budget.memory_size=0"], "budget.memory_size=0"),
    (["run-continual", "--method", "er", "--set", "budget.momentum=0.9"], "budget.momentum: not a budget setting"),
    (["run-continual", "--method", "er", "--set", "budget.data_seed=3"], "budget.data_seed: not a budget setting"),
    (["run-continual", "--iterations", "5", "--set", "budget.iterations=3"], "not both"),
    (["run-continual", "--executor", "ray", "--cpus-per-run", "0"], "--cpus-per-run"),
    (["run-continual", "--executor", "ray", "--cpus-per-run", "1.5"], "--cpus-per-run"),
    (["run-continual", "--executor", "ray", "--gpus-per-run", "-0.5"], "--gpus-per-run"),
    (["run-continual", "--executor", "ray", "--gpus-per-run", "nan"], "--gpus-per-run"),
    (["run-continual", "--executor", "ray", "--ray-timeout", "0"], "--ray-timeout"),
    (["run-continual", "--executor", "ray", "--ray-timeout", "inf"], "--ray-timeout"),
    (["run-continual", "--executor", "ray", "--retries", "-1"], "--retries"),
    (["render-features", "--executor", "ray", "--task-viewpoints", "0"], "--task-viewpoints"),
    (["render-features", "--executor", "ray", "--retries", "many"], "--retries"),
    (["render-features", "--executor", "dask"], "--executor"),
    (["train-base", "--threads", "-1"], "--threads"),
    (["evaluate", "--checkpoint", "random", "--out", "e.json", "--threads", "2.5"], "--threads"),
    (["train-base", "--device", "tpu"], "--device"),
    (["render-features", "--device", "cuda:x"], "--device"),
    (["run-continual", "--device", "cuda:7"], "--device"),  # no CUDA on the test machines; with one, no cuda:7
    (["train-base", "--set", "hidden=32", "--set", "heads=5"], "not divisible by heads=5"),
    (["train-base", "--set", "max_text=2"], "max_text=2"),
    (["train-base", "--set", "max_steps=4"], "max_steps=4"),
    (["render-features", "--resolution", "16"], "--resolution"),
    (["render-features", "--shard", " 0/2"], "--shard"),
    (["run-continual", "--methods", "finetune,finetune"], "named twice"),
    (["run-continual", "--methods", ","], "--methods"),
    (["train-base", "--condition", "fog"], "unknown condition 'fog'"),
    (["evaluate", "--checkpoint", "random", "--out", "e.json", "--condition", "fog"], "unknown condition 'fog'"),
    (["run-continual", "--condition", "fog"], "unknown condition 'fog'"),
    (["run-continual", "--stream", "seasons"], "unknown stream 'seasons'; known streams: houses, conditions, mixed"),
    (["run-continual", "--conditions", "dim,night"], "--conditions goes with --stream conditions or mixed"),
    (["run-continual", "--stream", "conditions", "--conditions", "dim,fog"], "unknown condition 'fog'"),
    (["run-continual", "--stream", "conditions", "--conditions", "dim"], "at least 2 conditions"),
    (["run-continual", "--stream", "mixed", "--conditions", "dim,dim"], "named twice"),
    (["nosuch-command"], "invalid choice"),
]


@pytest.mark.parametrize("args, names", BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_number(args, names, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    args = args + (["--workdir", str(tmp_path / "w")] if args[0] in ("render-features", "train-base", "evaluate", "run-continual") else [])
    try:
        rc = main(args)
    except SystemExit as e:  # argparse refuses at parse time
        rc = e.code
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert rc == 2, err
    assert len(lines) == 1 and lines[0].startswith("vlncl: error:") and names in lines[0], err
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == [], "a refused command wrote something"
