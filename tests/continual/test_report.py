"""run-continual over several methods and seeds from the command line, and `vlncl report` on the results."""

from __future__ import annotations

import json

from vlncl.cli import main


def test_methods_and_seeds_then_report(cl_inputs, cl_base, tmp_path, capsys):
    root = tmp_path / "cmp"
    args = ["run-continual", "--preset", "tiny", "--methods", "finetune,joint", "--seeds", "2", "--iterations", "2",
            "--base", str(cl_base), "--scenes", str(cl_inputs.scenes), "--features", str(cl_inputs.features),
            "--data", str(cl_inputs.data), "--out", str(root), "-q"]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "| finetune | val_unseen |" in out and "| joint | val_unseen |" in out and "report and plots" in out
    runs = sorted(p.parent.name for p in root.glob("*/results.json"))
    assert runs == ["finetune-seed0", "finetune-seed1", "joint-seed0", "joint-seed1"]
    seeds = {json.loads((root / r / "results.json").read_text())["seed"] for r in runs}
    assert seeds == {0, 1}
    md = (root / "report" / "report.md").read_text()
    assert "Table 3" in md and "Table 4" in md and "Table 2" in md
    assert "±" in md  # two seeds give a std
    assert (root / "report" / "curve_val_unseen.png").stat().st_size > 1000
    assert (root / "report" / "sr_matrix_val_unseen_joint.png").is_file()
    # report again, elsewhere, from the command
    assert main(["report", str(root), "--out", str(tmp_path / "rep")]) == 0
    assert "UT val unseen" in capsys.readouterr().out and (tmp_path / "rep" / "report.md").is_file()


def test_report_bad_input(tmp_path, capsys):
    assert main(["report", str(tmp_path / "nothing")]) == 2
    assert "no such run folder" in capsys.readouterr().err
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "results.json").write_text(json.dumps({"method": "x"}))
    assert main(["report", str(tmp_path / "r"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "not a run-continual results file (missing split" in err and "Traceback" not in err
