"""CLI smoke runs of the agent commands on the tiny preset (tiny budgets, as cleanrl runs its scripts)."""

from __future__ import annotations

import json

from vlncl.cli import main


def test_train_evaluate_random_and_trajectory_map(tmp_path, capsys):
    wd = tmp_path / "work"
    assert main(["train-base", "--preset", "tiny", "--workdir", str(wd), "--iterations", "4", "-q",
                 "--set", "train.lr=0.001", "--set", "dropout=0.2", "--set", "weights.rl=0.25"]) == 0
    ck = wd / "runs" / "base-tiny-seed0" / "model.pt"
    cfg = json.loads((wd / "runs" / "base-tiny-seed0" / "config.json").read_text())
    assert (cfg["train"]["lr"], cfg["model"]["dropout"], cfg["train"]["weights"]["rl"]) == (0.001, 0.2, 0.25)
    assert ck.is_file()
    log = (wd / "runs" / "base-tiny-seed0" / "model.jsonl").read_text().splitlines()
    assert len(log) == 4 and "eval/val_unseen/sr" in json.loads(log[-1])
    out = tmp_path / "eval.json"
    assert main(["evaluate", "--checkpoint", str(ck), "--split", "val_seen", "--preset", "tiny", "--workdir", str(wd),
                 "--out", str(out), "-q"]) == 0
    res = json.loads(out.read_text())
    assert set(res["metrics"]) == {"tl", "ne", "sr", "osr", "spl", "ndtw", "sdtw", "cls"}
    t0 = res["trajectories"][0]
    assert t0["instr_id"].count("_") == 1 and all(len(step) == 3 for step in t0["trajectory"])
    # Resuming with another model config is refused before config.json is touched.
    before = (wd / "runs" / "base-tiny-seed0" / "config.json").read_bytes()
    assert main(["train-base", "--preset", "tiny", "--workdir", str(wd), "--iterations", "6", "-q", "--set", "hidden=32"]) == 2
    assert "made with another model config (hidden: checkpoint 64, expected 32" in capsys.readouterr().err
    assert (wd / "runs" / "base-tiny-seed0" / "config.json").read_bytes() == before
    rnd = tmp_path / "random.json"
    assert main(["evaluate", "--checkpoint", "random", "--split", "val_seen", "--preset", "tiny", "--workdir", str(wd),
                 "--out", str(rnd), "-q"]) == 0
    assert 0.0 <= json.loads(rnd.read_text())["metrics"]["sr"] <= 100.0
    data = next((wd / "data").iterdir())
    pid = t0["instr_id"].split("_")[0]
    scan = next(e["scan"] for e in json.loads((data / "R2R_val_seen.json").read_text()) if str(e["path_id"]) == pid)
    from helpers import ASSETS

    png = tmp_path / "traj.png"
    assert main(["show-scene", "--scenes", str(ASSETS / "tiny"), "--scene", scan, "--out", str(png), "--trajectory", str(out),
                 "--instr-id", t0["instr_id"], "--data", str(data)]) == 0
    assert png.stat().st_size > 20_000
    capsys.readouterr()
    assert main(["show-scene", "--scenes", str(ASSETS / "tiny"), "--scene", scan, "--out", str(png), "--trajectory", str(out),
                 "--instr-id", "nope_0"]) == 2
    assert "no trajectory with instr_id 'nope_0'" in capsys.readouterr().err
    # A base checkpoint recorded with other inputs is refused where the default path would pick it up.
    cfg_path = wd / "runs" / "base-tiny-seed0" / "config.json"
    cfg["inputs"]["data"] = str(tmp_path / "other-episodes")
    cfg["identity"]["data"] = "0" * 16  # inputs are compared by content (a moved work folder is the same inputs)
    cfg_path.write_text(json.dumps(cfg))
    for argv in (["train-base"], ["run-continual"]):
        assert main([*argv, "--preset", "tiny", "--workdir", str(wd), "-q"]) == 2
        err = capsys.readouterr().err
        assert "model.pt: trained on other inputs (data: " in err and "other-episodes" in err and "--base" in err


def test_train_base_bad_set(tmp_path, capsys):
    wd = tmp_path / "work"
    assert main(["train-base", "--preset", "tiny", "--workdir", str(wd), "--set", "hiden=64"]) == 2
    err = capsys.readouterr().err
    assert "--set hiden: is not a setting" in err and "model.{" in err and "hidden" in err
    assert main(["train-base", "--preset", "tiny", "--workdir", str(wd), "--set", "model.vocab_size=3"]) == 2
    assert "--set model.vocab_size: is not a setting" in capsys.readouterr().err
    assert not wd.exists()  # nothing was built


def test_a_vocabulary_of_the_same_size_but_other_words_is_refused(tmp_path, capsys):
    """Two words swapped in vocab.txt: the sizes agree, the ids mean other words; evaluate and run-continual refuse,
    from config.json's recorded sha256 or, for a config.json from before it, from the data folder it names."""
    import shutil

    wd = tmp_path / "work"
    assert main(["train-base", "--preset", "tiny", "--workdir", str(wd), "--iterations", "1", "-q"]) == 0
    run = wd / "runs" / "base-tiny-seed0"
    cfg = json.loads((run / "config.json").read_text())
    data = next((wd / "data").iterdir())
    assert len(cfg["vocab"]) == 64
    other = tmp_path / "swapped"
    shutil.copytree(data, other)
    words = (other / "vocab.txt").read_text().splitlines()
    words[-1], words[-2] = words[-2], words[-1]
    (other / "vocab.txt").write_text("\n".join(words) + "\n")
    ev = ["evaluate", "--checkpoint", str(run / "model.pt"), "--split", "val_seen", "--preset", "tiny",
          "--workdir", str(wd), "-q"]
    for recorded in (True, False):
        if not recorded:  # a config.json written before the field: the data folder it names is the reference
            del cfg["vocab"]
            (run / "config.json").write_text(json.dumps(cfg))
        assert main([*ev, "--data", str(other), "--out", str(tmp_path / "e.json")]) == 2
        err = capsys.readouterr().err
        assert f"model.pt: trained with another vocabulary than {other / 'vocab.txt'}" in err, err
        assert ("recorded in" in err) is recorded and "Traceback" not in err
        assert not (tmp_path / "e.json").exists()
    assert main(["run-continual", "--preset", "tiny", "--workdir", str(wd), "--base", str(run / "model.pt"),
                 "--data", str(other), "--out", str(tmp_path / "cl"), "-q"]) == 2
    assert "trained with another vocabulary" in capsys.readouterr().err
    assert main([*ev, "--data", str(data), "--out", str(tmp_path / "ok.json")]) == 0  # its own vocabulary
