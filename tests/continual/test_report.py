"""run-continual over several methods and seeds from the command line, and `vlncl report` on the results."""

from __future__ import annotations

import json

from vlncl.cli import main


def test_methods_and_seeds_then_report(cl_inputs, cl_base, tmp_path, capsys):
    root = tmp_path / "cmp"
    args = ["run-continual", "--preset", "tiny", "--methods", "finetune,cumulative,joint", "--seeds", "2", "--iterations", "2",
            "--base", str(cl_base), "--scenes", str(cl_inputs.scenes), "--features", str(cl_inputs.features),
            "--data", str(cl_inputs.data), "--out", str(root), "-q"]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "| finetune | val_unseen |" in out and "| cumulative | val_unseen |" in out and "report and plots" in out
    runs = sorted(p.parent.name for p in root.glob("*/results.json"))
    assert runs == ["cumulative-seed0", "cumulative-seed1", "finetune-seed0", "finetune-seed1", "joint-seed0", "joint-seed1"]
    seeds = {json.loads((root / r / "results.json").read_text())["seed"] for r in runs}
    assert seeds == {0, 1}
    md = (root / "report" / "report.md").read_text()
    assert "Table 3" in md and "Table 4" in md and "Table 2" in md
    assert "±" in md  # two seeds give a std
    assert (root / "report" / "curve_val_unseen.png").stat().st_size > 1000
    assert (root / "report" / "sr_matrix_val_unseen_cumulative.png").is_file()
    # the machine-readable summary holds the same means as the runs
    import csv

    rows = {(r["method"], r["metric"]): r for r in csv.DictReader((root / "report" / "summary.csv").open())}
    st = [json.loads((root / f"finetune-seed{k}" / "results.json").read_text())["metrics"]["st"] for k in (0, 1)]
    assert abs(float(rows[("finetune", "st")]["mean"]) - sum(st) / 2) < 1e-4 and rows[("finetune", "st")]["n"] == "2"
    assert rows[("cumulative", "test_unseen_after_sr")]["seeds"] == "0 1"
    js = json.loads((root / "report" / "summary.json").read_text())
    assert len(js["runs"]) == 6 and len(js["rows"]) == len(rows)
    # LA from the matrix's diagonal below row 0; intransigence against the joint run of the same seed
    fr = [json.loads((root / f"finetune-seed{k}" / "results.json").read_text()) for k in (0, 1)]
    jr = [json.loads((root / f"joint-seed{k}" / "results.json").read_text()) for k in (0, 1)]
    la = [sum(r["sr_matrix"][i + 1][i] for i in range(2)) / 2 for r in fr]
    intr = [sum(j["sr_matrix"][-1][i] - r["sr_matrix"][i + 1][i] for i in range(2)) / 2 for r, j in zip(fr, jr)]
    assert abs(float(rows[("finetune", "la")]["mean"]) - sum(la) / 2) < 1e-4
    assert abs(float(rows[("finetune", "intransigence")]["mean"]) - sum(intr) / 2) < 1e-4
    assert rows[("joint", "la")]["n"] == "0"  # offline: no domain is learned in turn
    assert "| LA | Intransigence |" in md and (root / "report" / "st_vs_la_val_unseen.png").stat().st_size > 1000
    # the std is the sample std, and the interval of the mean is Student's t with one degree of freedom
    import math

    assert abs(float(rows[("finetune", "st")]["std"]) - abs(st[0] - st[1]) / math.sqrt(2)) < 1e-4
    lo, hi = float(rows[("finetune", "st")]["ci95_low"]), float(rows[("finetune", "st")]["ci95_high"])
    assert abs((hi - lo) / 2 - 12.706205 * abs(st[0] - st[1]) / 2) < 1e-4
    # paired differences: cumulative minus finetune, seed by seed
    pair = {p["metric"]: p for p in js["paired"] if p["method"] == "cumulative" and p["against"] == "finetune"}
    jst = [json.loads((root / f"cumulative-seed{k}" / "results.json").read_text())["metrics"]["st"] for k in (0, 1)]
    assert pair["st"]["seeds"] == [0, 1] and abs(pair["st"]["mean"] - (jst[0] - st[0] + jst[1] - st[1]) / 2) < 1e-6
    assert "Paired differences" in md and "| cumulative | finetune | val_unseen | 2 |" in md
    # a control with a changed budget goes into the same sweep folder as its own rows
    ctl = args[:args.index("--methods")] + ["--methods", "finetune", "--set", "budget.lr=0.025"] + args[args.index("--seeds"):]
    assert main(ctl) == 0
    capsys.readouterr()
    r0 = json.loads((root / "finetune-budget.lr0.025-seed0" / "results.json").read_text())
    assert r0["budget"] == {"lr": 0.025} and r0["config"]["lr"] == 0.025 and r0["fingerprint"]["budget"] == {"lr": 0.025}
    assert json.loads((root / "finetune-seed0" / "results.json").read_text())["config"]["lr"] == 0.05
    assert r0["metrics"] != json.loads((root / "finetune-seed0" / "results.json").read_text())["metrics"]
    # report again, elsewhere, from the command
    assert main(["report", str(root), "--out", str(tmp_path / "rep")]) == 0
    md = (tmp_path / "rep" / "report.md").read_text()
    assert "| finetune (budget.lr=0.025) | val_unseen |" in md
    assert "| finetune (budget.lr=0.025) | finetune | val_unseen | 2 |" in md  # paired with finetune over seeds 0, 1
    assert "UT val unseen" in capsys.readouterr().out and (tmp_path / "rep" / "report.md").is_file()
    _check_mixing(root, tmp_path, capsys)


def _copy(src, dst, **change):
    r = json.loads(src.read_text())
    for k, v in change.items():
        r["fingerprint"][k] = v
        if k in ("method", "seed"):
            r[k] = v
    dst.mkdir(parents=True)
    (dst / "results.json").write_text(json.dumps(r))
    return dst


def _check_mixing(root, tmp_path, capsys):
    """A report averages seeds of one experiment only: other base agents or duplicates are refused, other params are other rows."""
    from vlncl.continual import get_strategy

    ft = root / "finetune-seed0" / "results.json"
    other = _copy(ft, tmp_path / "v2" / "finetune-seed1", base_checkpoint_sha256="0" * 64, seed=1)
    assert main(["report", str(root), str(other), "--out", str(tmp_path / "o1")]) == 2
    err = capsys.readouterr().err
    assert "differ in base_checkpoint_sha256" in err and "not seeds of one experiment" in err and "Traceback" not in err
    dup = _copy(ft, tmp_path / "copy" / "finetune-seed0")
    assert main(["report", str(root), str(dup), "--out", str(tmp_path / "o2")]) == 2
    assert "with the same seed 0 twice" in capsys.readouterr().err
    # another seed learns the domains in another order: still a seed of the same experiment
    fp = json.loads(ft.read_text())["fingerprint"]
    s5 = _copy(ft, tmp_path / "s5" / "finetune-seed5", seed=5, domains=fp["domains"][::-1] + ["extra"])
    assert main(["report", str(root), str(s5), "--out", str(tmp_path / "o0")]) == 2
    assert "differ in domains" in capsys.readouterr().err  # another set of domains is another experiment
    s5 = _copy(ft, tmp_path / "s5b" / "finetune-seed5", seed=5, domains=fp["domains"][::-1])
    assert main(["report", str(root), str(s5), "--out", str(tmp_path / "o0")]) == 0
    assert "| finetune | – | – |" in capsys.readouterr().out
    # the same run named twice (its folder and its file) is one run
    assert main(["report", str(root), str(ft), "--out", str(tmp_path / "o3")]) == 0
    assert "| finetune | – | – |" in capsys.readouterr().out
    # a method run with other parameters is its own row, not another seed
    defaults = dict(get_strategy("dual-sr").defaults)
    a = _copy(ft, tmp_path / "p" / "a", method="dual-sr", params=defaults)
    b = _copy(ft, tmp_path / "p" / "b", method="dual-sr", params={**defaults, "beta": 0.3})
    assert main(["report", str(a), str(b), "--out", str(tmp_path / "o4")]) == 0
    out = capsys.readouterr().out
    assert "| dual-sr | – | – |" in out and "| dual-sr (beta=0.3) | – | – |" in out


def test_report_bad_input(tmp_path, capsys):
    assert main(["report", str(tmp_path / "nothing")]) == 2
    assert "no such run folder" in capsys.readouterr().err
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "results.json").write_text(json.dumps({"method": "x"}))
    assert main(["report", str(tmp_path / "r"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "not a run-continual results file (missing split" in err and "Traceback" not in err


def test_a_run_killed_after_its_results_gets_its_plots(cl_inputs, cl_base, tmp_path, capsys):
    """results.json is the protocol's last write; the plots come from it, so a rerun draws what a kill left out."""
    run = tmp_path / "run"
    args = ["run-continual", "--preset", "tiny", "--method", "finetune", "--iterations", "1", "--base", str(cl_base),
            "--scenes", str(cl_inputs.scenes), "--features", str(cl_inputs.features), "--data", str(cl_inputs.data),
            "--out", str(run), "-q"]
    assert main(args) == 0
    plots = sorted(p.name for p in (run / "plots").iterdir())
    assert plots == ["curve_val_unseen.png", "sr_matrix.png"]
    import shutil

    shutil.rmtree(run / "plots")  # as if killed between results.json and the plots
    stamp = (run / "results.json").stat().st_mtime_ns
    assert main(args) == 0
    assert sorted(p.name for p in (run / "plots").iterdir()) == plots
    assert (run / "results.json").stat().st_mtime_ns == stamp  # the finished run was not redone
    capsys.readouterr()


def test_the_protocol_does_not_import_the_report():
    """The package's layers run one way: the protocol writes results, the report reads them."""
    import ast
    import inspect

    from vlncl.continual import protocol

    tree = ast.parse(inspect.getsource(protocol))
    names = [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
    names += [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
    assert not [n for n in names if n.split(".")[-1] == "report"], names


def test_a_report_of_one_stream_says_its_tag_once(tmp_path, capsys):
    """The committed conditions-stream runs: every row would carry ' [conditions: dim, night, ...]'; the report
    says it once above the tables. Beside houses-stream runs, each row keeps its own stream."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[2] / "results" / "continual"
    cond = [root / "default-v5-val_unseen-conditions" / f"{m}-seed0" for m in ("finetune", "er", "dual-sr")]
    houses = root / "default-v5-val_unseen-houses" / "finetune-seed0"
    tag = " [conditions: dim, night, warm-sun, cold-fluorescent, refinished, robot-low, wide-fov, noisy]"
    capsys.readouterr()
    assert main(["report", *map(str, cond), "--out", str(tmp_path / "one"), "-q"]) == 0
    printed = capsys.readouterr().out  # the console table too: the tag once, above it
    assert printed.startswith(f"every run: {tag.strip()}\n") and printed.count("[conditions") == 1
    assert "\n| finetune | – | – | +6.31 | 1 |" in printed
    md = (tmp_path / "one" / "report.md").read_text()
    assert md.count("[conditions") == 1 and "Every run is of the conditions stream (dim, night, warm-sun," in md
    assert "\n| finetune | val_unseen | -2.50 | +6.31 |" in md and "\n| dual-sr | finetune | val_unseen | 1 |" in md
    assert "\n| er | val_unseen | +0.00 | +9.17 |" in md and "-0.00" not in md  # er's ST: -1e-15, no sign
    assert {p.name for p in (tmp_path / "one").glob("sr_matrix_*")} == {
        "sr_matrix_val_unseen_finetune.png", "sr_matrix_val_unseen_er.png", "sr_matrix_val_unseen_dual-sr.png"}
    assert main(["report", *map(str, cond), str(houses), "--out", str(tmp_path / "two"), "-q"]) == 0
    assert f"\n| finetune{tag} | – | – | +6.31 | 1 |" in capsys.readouterr().out  # two streams: each row its own
    md = (tmp_path / "two" / "report.md").read_text()
    assert "Every run is of the" not in md and f"\n| finetune{tag} | val_unseen | -2.50 |" in md
    assert "\n| finetune | val_unseen | " in md  # the houses run: no tag
    capsys.readouterr()


def test_paired_test_unseen_over_the_committed_seeds(tmp_path, capsys):
    """The paired difference of test_unseen SR after the stream, dual-sr minus finetune over the five committed
    houses seeds: the mean of the seed-by-seed differences, with Student's t interval (4 degrees of freedom)."""
    import math
    from pathlib import Path

    root = Path(__file__).resolve().parents[2] / "results" / "continual" / "default-v5-val_unseen-houses"
    runs = [root / f"{m}-seed{k}" for m in ("finetune", "dual-sr") for k in range(5)]
    assert main(["report", *map(str, runs), "--out", str(tmp_path / "rep"), "-q"]) == 0
    capsys.readouterr()
    after = {p.name: json.loads((p / "results.json").read_text())["test_unseen"]["after"]["sr"] for p in runs}
    d = [after[f"dual-sr-seed{k}"] - after[f"finetune-seed{k}"] for k in range(5)]
    mean = sum(d) / 5
    half = 2.776445 * math.sqrt(sum((x - mean) ** 2 for x in d) / 4) / math.sqrt(5)
    js = json.loads((tmp_path / "rep" / "summary.json").read_text())
    row = next(p for p in js["paired"] if (p["method"], p["against"], p["metric"]) == ("dual-sr", "finetune", "test_unseen_after_sr"))
    assert row["seeds"] == [0, 1, 2, 3, 4] and abs(row["mean"] - mean) < 1e-9
    assert abs(row["ci95"][0] - (mean - half)) < 1e-4 and abs(row["ci95"][1] - (mean + half)) < 1e-4
    md = (tmp_path / "rep" / "report.md").read_text()
    assert "| ACC | test_unseen SR after |" in md
    line = next(x for x in md.splitlines() if x.startswith("| dual-sr | finetune | val_unseen | 5 |"))
    assert line.rstrip(" |").endswith(f"{mean:+.2f} [{mean - half:+.2f}, {mean + half:+.2f}]")


def test_t_quantiles_are_students():
    """The 0.975 quantiles behind every interval: Student's t (R's qt(0.975, df)), in the table and past it."""
    from vlncl.report import t975

    known = {1: 12.706205, 2: 4.302653, 4: 2.776445, 9: 2.262157, 30: 2.042272, 31: 2.039513, 40: 2.021075,
             60: 2.000298, 120: 1.979930}
    for df, q in known.items():
        assert abs(t975(df) - q) < 5e-6, (df, t975(df), q)


def test_a_report_written_again_removes_only_its_own_stale_plots(tmp_path, capsys):
    """A row gone from the runs takes its SR-matrix plot with it; a PNG of one's own in the folder stays, and so
    does every plot of a report that did not list what it wrote (an older one)."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[2] / "results" / "continual" / "default-v5-val_unseen-houses"
    runs = [str(root / f"{m}-seed0") for m in ("finetune", "er", "dual-sr")]
    out = tmp_path / "rep"
    assert main(["report", *runs, "--out", str(out), "-q"]) == 0
    assert (out / "sr_matrix_val_unseen_er.png").is_file()
    assert "sr_matrix_val_unseen_er.png" in json.loads((out / "summary.json").read_text())["files"]
    (out / "mine.png").write_bytes((out / "sr_matrix_val_unseen_er.png").read_bytes())  # one's own plot
    assert main(["report", runs[0], runs[2], "--out", str(out), "-q"]) == 0
    assert not (out / "sr_matrix_val_unseen_er.png").exists() and (out / "mine.png").is_file()
    assert {p.name for p in out.glob("sr_matrix_*")} == {"sr_matrix_val_unseen_finetune.png",
                                                       "sr_matrix_val_unseen_dual-sr.png"}
    js = json.loads((out / "summary.json").read_text())
    del js["files"]  # as an older report wrote it
    (out / "summary.json").write_text(json.dumps(js))
    (out / "sr_matrix_val_unseen_old.png").write_bytes(b"\x89PNG")
    assert main(["report", runs[0], "--out", str(out), "-q"]) == 0
    assert (out / "sr_matrix_val_unseen_old.png").is_file() and (out / "sr_matrix_val_unseen_dual-sr.png").is_file()
    capsys.readouterr()


def test_p_values_are_students_and_holm_steps_down(tmp_path, capsys):
    """The paired t-test's p-values (the regularised incomplete beta), Holm's adjustment, and how the report
    uses them: one family per metric and split, each pair of rows once."""
    import math
    from pathlib import Path

    from vlncl.report import holm, paired_p, t975, t_p_value

    for df in [*range(1, 31), 40, 120]:
        assert abs(t_p_value(t975(df), df) - 0.05) < 1e-6, df  # the quantiles behind the intervals
    for t in (0.0, 0.4, 2.0, 9.0, 300.0):  # closed forms for 1 and 2 degrees of freedom
        assert abs(t_p_value(t, 1) - (1 - 2 / math.pi * math.atan(t))) < 1e-12
        assert abs(t_p_value(t, 2) - (1 - t / math.sqrt(2 + t * t))) < 1e-12
    assert abs(paired_p([1.0, 2.0, 3.0]) - (1 - 2 * math.sqrt(3) / math.sqrt(14))) < 1e-12  # t = 2 sqrt(3), df 2
    assert paired_p([-1.0714285714285734, -1.0714285714285716]) is None  # no spread but rounding: untested
    assert paired_p([0.0, 0.0, 0.0]) is None and paired_p([2.0]) is None
    assert holm([0.01, 0.04, 0.03, 0.5]) == [0.04, 0.09, 0.09, 0.5]  # 4p, then max(3p, before), 2p kept monotone
    root = Path(__file__).resolve().parents[2] / "results" / "continual" / "default-v5-val_unseen-houses"
    runs = [str(root / f"{m}-seed{k}") for m in ("finetune", "ewc", "dual-sr") for k in range(5)]
    assert main(["report", *runs, "--out", str(tmp_path / "rep"), "-q"]) == 0
    capsys.readouterr()
    rows = json.loads((tmp_path / "rep" / "summary.json").read_text())["paired"]
    la = {(r["method"], r["against"]): r for r in rows if r["metric"] == "la"}
    # three rows, three pairs: ewc-finetune, dual-sr-finetune (= finetune-dual-sr) and ewc-dual-sr
    assert {r["family_size"] for r in la.values()} == {3}
    assert la[("dual-sr", "finetune")]["p_holm"] == la[("finetune", "dual-sr")]["p_holm"]
    ps = sorted({(r["p"], r["p_holm"]) for r in la.values()})
    assert [q for _, q in ps] == sorted(q for _, q in ps) and all(q >= p for p, q in ps)
    assert ps[0][1] == min(1.0, 3 * ps[0][0])  # the smallest is multiplied by the family's size
    assert ps[0][1] < 0.05 and la[("ewc", "finetune")]["p"] == ps[0][0]  # EWC learns each house less: p 0.0001
    md = (tmp_path / "rep" / "report.md").read_text()
    assert next(x for x in md.splitlines() if x.startswith("| ewc | finetune | val_unseen | 5 |")).count("* †") >= 1
