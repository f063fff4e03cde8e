"""A work folder moved elsewhere is still recognised: runs are matched by what their inputs hold, not where they lie."""

from __future__ import annotations

import json
import shutil

from vlncl.cli import main


def _inputs(root):
    return ["--scenes", str(root / "scenes"), "--features", str(root / "f.h5"), "--data", str(root / "data"),
            "--preset", "tiny", "--workdir", str(root / "w"), "-q"]


def test_a_moved_work_folder_resumes_and_reuses(tmp_path, capsys, tiny_dir, tiny_store, tiny_data):
    a = tmp_path / "A"
    a.mkdir()
    shutil.copytree(tiny_dir, a / "scenes")
    shutil.copyfile(tiny_store, a / "f.h5")
    shutil.copytree(tiny_data, a / "data")
    small = ["--set", "hidden=32", "--set", "cross_layers=1"]
    assert main(["train-base", "--out", str(a / "runs" / "base" / "model.pt"), "--iterations", "2", *small, *_inputs(a)]) == 0
    cl = ["run-continual", "--method", "finetune", "--iterations", "1"]
    assert main([*cl, "--base", str(a / "runs" / "base" / "model.pt"), "--out", str(a / "runs" / "cl"), *_inputs(a)]) == 0
    res = json.loads((a / "runs" / "cl" / "results.json").read_text())
    assert str(a) not in json.dumps(res["fingerprint"])  # the fingerprint holds no path

    b = tmp_path / "B"
    a.rename(b)  # the whole work folder moves
    stamp = (b / "runs" / "cl" / "results.json").stat().st_mtime_ns
    capsys.readouterr()
    assert main([*cl, "--base", str(b / "runs" / "base" / "model.pt"), "--out", str(b / "runs" / "cl"), *_inputs(b)]) == 0
    assert (b / "runs" / "cl" / "results.json").stat().st_mtime_ns == stamp  # recognised as done, not redone or refused
    assert main(["train-base", "--out", str(b / "runs" / "base" / "model.pt"), "--iterations", "3", *small, *_inputs(b)]) == 0
    import torch

    assert torch.load(b / "runs" / "base" / "model.pt", weights_only=True)["step"] == 3  # resumed, not refused

    # Control: other episodes under the same path are other inputs, and the checkpoint is refused.
    (b / "data" / "R2R_train.json").write_text(json.dumps(json.loads((b / "data" / "R2R_train.json").read_text())[:-1]))
    assert main(["train-base", "--out", str(b / "runs" / "base" / "model.pt"), "--iterations", "4", *small, *_inputs(b)]) == 2
    assert "trained on other inputs" in capsys.readouterr().err
