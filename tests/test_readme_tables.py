"""The README's tables of committed measurements are traceable: every cell of a continual table is what `vlncl
report` computes from the committed runs (results/continual/...), and every cell of a table of what each condition
costs the agent is tools/measure_conditions.py's committed summary (results/conditions/...), so a number cannot
drift from its source unnoticed."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from vlncl.report import load_results, summary_rows

ROOT = Path(__file__).resolve().parents[1]

FINAL_HEADER = "| method | seeds | ST | UT | LA | intransigence | forgetting | ACC | test_unseen SR after (28.2 before) |"
FINAL_CONDITIONS = FINAL_HEADER.replace("| method |", "| method (conditions stream) |")
FINAL_COLUMNS = [("seeds", ""), ("st", "{:+.2f}"), ("ut", "{:+.2f}"), ("la", "{:.2f}"), ("intransigence", "{:+.2f}"),
                 ("forgetting", "{:.2f}"), ("acc", "{:.2f}"), ("test_unseen_after_sr", "{:.1f}")]
FINAL_FOLDERS = ["results/continual/default-v5-val_unseen-houses", "results/continual/default-v5-val_unseen-conditions"]
# (the README table's header line, the committed sweep folder, the columns and how each is printed)
TABLES = [
    ("| method | ST | UT | LA | forgetting | ACC | test_unseen SR after (39.8 before) | wall per run (train + eval) |",
     "results/continual/default-v3-val_unseen-conditions",
     [("st", "{:+.2f}"), ("ut", "{:+.2f}"), ("la", "{:.2f}"), ("forgetting", "{:.2f}"), ("acc", "{:.2f}"),
      ("test_unseen_after_sr", "{:.1f}"), ("wall", "{:.0f} s")]),
    ("| method | ST | UT | LA | forgetting | ACC | test_unseen SR after |",
     "results/continual/default-v3-val_unseen-houses",
     [("st", "{:+.2f}"), ("ut", "{:+.2f}"), ("la", "{:.2f}"), ("forgetting", "{:.2f}"), ("acc", "{:.2f}"),
      ("test_unseen_after_sr", "{:.1f}")]),
    # the final runs (tools/final_runs.py), as far as they are made
    (FINAL_HEADER, FINAL_FOLDERS[0], FINAL_COLUMNS),
    (FINAL_CONDITIONS, FINAL_FOLDERS[1], FINAL_COLUMNS),
]


def _table(header: str) -> list[list[str]]:
    lines = (ROOT / "README.md").read_text().splitlines()
    assert header in lines, f"the README lost the table {header!r}"
    i = lines.index(header) + 2
    rows = []
    while i < len(lines) and lines[i].startswith("|"):
        rows.append([c.strip().replace("**", "") for c in lines[i].strip().strip("|").split("|")])
        i += 1
    return rows


@pytest.mark.parametrize("header, folder, columns", TABLES, ids=[t[1].rsplit("/", 1)[1] for t in TABLES])
def test_the_readme_table_is_the_report_of_the_committed_runs(header, folder, columns):
    stats, walls = {}, {}
    results = load_results([ROOT / folder])
    for r in summary_rows(results):
        stats[(r["method"].split(" [")[0], r["metric"])] = r
    for r in results:  # the wall time of a run: its training and its evaluation, from its results.json
        walls.setdefault(r["method"], []).append(r["timing"]["train_s"] + r["timing"]["eval_s"])
    rows = _table(header)
    assert rows, header
    if header in (FINAL_HEADER, FINAL_CONDITIONS):  # the final runs' table shows every method made so far, each once
        made = {m for m, _ in stats}
        assert sorted(c[0] for c in rows) == sorted(made), (folder, made)
    for cells in rows:
        method = cells[0]
        for (metric, form), cell in zip(columns, cells[1:]):
            if metric == "seeds":  # how many seeds the row's means are over
                assert cell == str(stats[(method, "acc")]["n"]), (folder, method, cell)
                continue
            if metric == "wall":  # the mean over the row's runs
                assert cell == form.format(sum(walls[method]) / len(walls[method])), (folder, method, cell)
                continue
            s = stats[(method, metric)]
            if not s["n"]:  # a figure the method does not have (the offline joint run: no ST, UT, LA, forgetting)
                assert cell == "–", (folder, method, metric, cell)
                continue
            want = form.format(s["mean"])
            if float(want) == 0:  # no -0.00 (a mean of -1e-15)
                want = form.format(0.0)
            if s["n"] > 1:  # mean ± sample std, the std printed like the mean but unsigned
                want += " ± " + form.replace("+", "").format(s["std"])
            assert re.sub(r"\s+", " ", cell) == want, (folder, method, metric, cell, want)


@pytest.mark.parametrize("folder", FINAL_FOLDERS, ids=lambda f: f.rsplit("-", 1)[1])
def test_the_readme_paired_differences_are_the_reports(folder):
    """The final runs' paired differences in the README (headline rows against dual-sr): the lines vlncl report
    wrote in the committed report.md, and what the report computes from the committed runs now."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("final_runs", ROOT / "tools" / "final_runs.py")
    fr = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fr)
    folder = ROOT / folder
    table = fr.readme_paired_table(folder)
    assert table.count("\n| ") >= 2 and "| dual-sr | finetune |" in table  # rows beyond the header's rule
    report = (folder / "report" / "report.md").read_text()
    assert all(line in report.splitlines() for line in table.splitlines()), "report.md is stale: rerun the driver"
    assert table in (ROOT / "README.md").read_text(), "the README does not show the paired differences of the runs"


@pytest.mark.parametrize("folder", FINAL_FOLDERS, ids=lambda f: f.rsplit("-", 1)[1])
def test_dual_sr_at_beta_one_is_its_inner_loop_to_the_last_digit(folder):
    """The README's check of the code: Dual-SR at beta 1.0 takes the inner loop's weights as they are, so each of
    its committed runs has the scores of dual-sr-no-outer's run of the same seed, exactly (on the conditions stream
    too, where every view is rendered live)."""
    import json

    folder = ROOT / folder
    runs = sorted(folder.glob("dual-sr-beta1-seed*/results.json"))
    assert len(runs) >= 3, folder
    for f in runs:
        a = json.loads(f.read_text())
        b = json.loads((folder / f.parent.name.replace("dual-sr-beta1", "dual-sr-no-outer") / "results.json").read_text())
        assert a["fingerprint"]["params"]["beta"] == 1.0 and b["fingerprint"]["params"]["outer"] is False
        for k in ("domains", "metrics", "sr_matrix", "osr_matrix", "test_unseen"):
            assert a[k] == b[k], (f, k)


# The base agent's tables of the current benchmark: what vlncl.report.base_agent_table prints from the committed
# evaluations (bench/base_agent_eval.py), verbatim.
BASE_AGENT = ["results/base-agent/default-v5-e5.json", "results/base-agent/default-v6-e5.json",
              "results/base-agent/default-v7-e5.json", "results/base-agent/default-v5-e5-cosine.json",
              "results/base-agent/default-v5-e5-ema0.995.json", "results/base-agent/default-v5-e5-ema0.995-goal1-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-seeds01-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-seeds01-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-seeds01.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-seeds012-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-seeds012.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-progress1-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-progress1.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-sc0.5-raw.json",
              "results/base-agent/default-v5-e5-ema0.995-goal1-here-sc0.5.json"]


@pytest.mark.parametrize("path", BASE_AGENT)
def test_the_readme_base_agent_table_is_the_committed_evaluation(path):
    import json

    from vlncl.report import base_agent_table

    doc = json.loads((ROOT / path).read_text())
    table = base_agent_table(doc)
    assert table.count("\n|") == 7 and "full over blind" in table  # the header, its rule and six rows, then the ratio
    assert table in (ROOT / "README.md").read_text(), f"the README does not show {path} as base_agent_table prints it"


# How the agents walk, by path length (vlncl.report.walk_table), from the committed evaluations that keep it.
WALKS = ["results/base-agent/default-v5-e5-cosine.json"]


@pytest.mark.parametrize("path", WALKS)
def test_the_readme_walk_table_is_the_committed_evaluation(path):
    import json

    from vlncl.report import walk_table

    doc = json.loads((ROOT / path).read_text())
    for agent in doc["agents"].values():
        for run in agent.values():
            buckets = run["val_unseen"]["sr_by_edges"].values()
            assert sum(b["instructions"] for b in buckets) == run["val_unseen"]["instructions"]
            for b in buckets:  # every episode succeeds or fails in one way
                assert b["sr"] + b["passed_goal"] + b["stopped_short"] + b["elsewhere"] == pytest.approx(100, abs=0.01)
    assert walk_table(doc) in (ROOT / "README.md").read_text(), f"the README does not show {path} as walk_table prints it"


CONDITION_TABLE = "| condition | kind | SR | SR - default [95%] | SPL | NE (m) | OSR | nDTW |"


@pytest.mark.parametrize("summary, first", [("results/conditions/base-default-v5-val_unseen.json", "current benchmark"),
                                            ("results/conditions/base-default-val_unseen.json", "previous benchmark")])
def test_readme_conditions_tables_are_the_committed_measurements(summary, first):
    """Both tables of what each condition costs the base agent print tools/measure_conditions.py's committed summary."""
    import json

    text = (ROOT / "README.md").read_text()
    at = text.index(f"**What each condition costs the agent, on the {first}**")
    lines = text[at:].splitlines()
    i = lines.index(CONDITION_TABLE) + 2
    rows = {}
    while lines[i].startswith("|"):
        cells = [c.strip() for c in lines[i].strip("|").split("|")]
        rows[cells[0]] = cells[1:]
        i += 1
    js = json.loads((ROOT / summary).read_text())
    for name, r in js["conditions"].items():
        m = r["metrics"]
        diff = "" if name == "default" else "{:+.1f} [{:+.1f}, {:+.1f}]".format(r["sr_minus_default"], *r["sr_minus_default_95"])
        want = [r["kind"] if name != "default" else "", f"{m['sr']:.1f}", diff, f"{m['spl']:.1f}", f"{m['ne']:.2f}",
                f"{m['osr']:.1f}", f"{m['ndtw']:.1f}"]
        assert rows.pop(f"`{name}`") == want, name
    m = js["random_walk"]
    walk = rows.pop("random walk (5 steps; it does not look)")
    assert [walk[1], walk[3], walk[4], walk[5], walk[6]] == [f"{m['sr']:.1f}", f"{m['spl']:.1f}", f"{m['ne']:.2f}",
                                                           f"{m['osr']:.1f}", f"{m['ndtw']:.1f}"]
    assert not rows, f"rows of no committed measurement: {sorted(rows)}"


def test_the_final_runs_plan_is_the_readmes():
    """The plan of tools/final_runs.py: the README's 86 runs a stream, the first 81 (made before the tuned EWC was
    added) unchanged and first, then the tuned EWC; every run with a folder of its own."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("final_runs", ROOT / "tools" / "final_runs.py")
    fr = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fr)
    plan = fr.plan()
    first = [(m, s, seed) for seed in range(3) for m, s in fr.HEADLINE + fr.REST]
    first += [(m, s, seed) for seed in (3, 4) for m, s in fr.HEADLINE]
    assert len(first) == 81 and plan[:81] == first
    assert plan[81:] == [("ewc", ("lam=0.1",), 3), ("ewc", ("lam=0.1",), 4)] + [("ewc", ("lam=0.01",), k) for k in range(3)]
    names = [fr.run_folder_name(*r) for r in plan]
    assert len(set(names)) == len(plan) == 86 and "ewc-lam0.01-seed0" in names
    text = (ROOT / "README.md").read_text()
    assert f"{len(plan)} runs a stream" in text and f"({len(plan)} runs in all" not in text


# The README's raw-against-average table (train.ema): each cell is val_unseen SR (val_seen SR) of one committed evaluation.
AVERAGE_TABLE = "| val_unseen SR (val_seen), seed 0 | 900 iterations, raw | 900, average | 1800, raw | **1800, average** |"
AVERAGE_FILES = ["default-v5-e5-ema0.995-it900-raw", "default-v5-e5-ema0.995-it900", "default-v5-e5-ema0.995-raw",
                 "default-v5-e5-ema0.995"]


GOAL_TABLE = "| val_unseen SR (val_seen), seed 0, 1800 iterations | raw | average | goal loss, raw | goal loss, average |"
GOAL_FILES = ["default-v5-e5-ema0.995-raw", "default-v5-e5-ema0.995", "default-v5-e5-ema0.995-goal1-raw",
              "default-v5-e5-ema0.995-goal1"]


PROGRESS_TABLE = ("| val_unseen SR (val_seen), seed 0, 1800 iterations | goal + stop_here, raw | goal + stop_here, average "
                  "| + progress, raw | + progress, average |")
PROGRESS_FILES = ["default-v5-e5-ema0.995-goal1-here-raw", "default-v5-e5-ema0.995-goal1-here",
                  "default-v5-e5-ema0.995-goal1-here-progress1-raw", "default-v5-e5-ema0.995-goal1-here-progress1"]


STOP_CONTRAST_TABLE = ("| val_unseen SR (val_seen), seed 0, 1800 iterations | goal + stop_here, raw | goal + stop_here, "
                       "average | + counterfactual stop, raw | + counterfactual stop, average |")
STOP_CONTRAST_FILES = ["default-v5-e5-ema0.995-goal1-here-raw", "default-v5-e5-ema0.995-goal1-here",
                       "default-v5-e5-ema0.995-goal1-here-sc0.5-raw", "default-v5-e5-ema0.995-goal1-here-sc0.5"]


@pytest.mark.parametrize("header, files, iterations", [(AVERAGE_TABLE, AVERAGE_FILES, [900, 900, 1800, 1800]),
                                                        (GOAL_TABLE, GOAL_FILES, [1800] * 4),
                                                        (PROGRESS_TABLE, PROGRESS_FILES, [1800] * 4),
                                                        (STOP_CONTRAST_TABLE, STOP_CONTRAST_FILES, [1800] * 4)])
def test_the_readme_weight_average_tables_are_the_committed_evaluations(header, files, iterations):
    import json

    rows = {r[0]: r[1:] for r in _table(header)}
    docs = [json.loads((ROOT / f"results/base-agent/{f}.json").read_text()) for f in files]
    assert [d["weights"] for d in docs] == ["train_model", "model", "train_model", "model"]
    assert [d["agents"]["full"]["0"]["iterations"] for d in docs] == iterations
    for agent, row in (("full", "full agent"), ("blind", "instruction-blind agent")):
        want = [f"{d['agents'][agent]['0']['val_unseen']['metrics']['sr']:.1f} "
                f"({d['agents'][agent]['0']['val_seen']['metrics']['sr']:.1f})" for d in docs]
        assert rows[row] == want, (row, rows[row], want)
    ratios = [f"{d['full_over_blind_val_unseen']['0']:.2f}x" for d in docs]
    assert rows["full over blind"] == ratios


# The README's seed-by-seed table of stop_here against the goal loss alone: each cell is val_unseen SR (val_seen SR)
# of one seed in one committed evaluation, and the last row the ratio of the seeds' mean SRs.
PAIRED_TABLE = ("| val_unseen SR (val_seen), 1800 iterations | goal loss, raw | goal loss + stop_here, raw | goal loss, average "
                "| goal loss + stop_here, average |")
PAIRED_FILES = ["default-v5-e5-ema0.995-goal1-seeds01-raw", "default-v5-e5-ema0.995-goal1-here-seeds01-raw",
                "default-v5-e5-ema0.995-goal1-seeds01", "default-v5-e5-ema0.995-goal1-here-seeds01"]


def test_the_readme_stop_here_table_is_the_committed_evaluations():
    import json

    rows = {r[0]: r[1:] for r in _table(PAIRED_TABLE)}
    docs = [json.loads((ROOT / f"results/base-agent/{f}.json").read_text()) for f in PAIRED_FILES]
    assert [d["weights"] for d in docs] == ["train_model", "train_model", "model", "model"]
    seeds = sorted(docs[0]["agents"]["full"])
    assert seeds == ["0", "1"] and all(sorted(d["agents"]["full"]) == seeds for d in docs)
    for d in docs:  # paired: each seed of each file on that seed's own episodes
        for s in seeds:
            assert d["agents"]["full"][s]["data"].endswith(f"-seed{s}-e5") and d["agents"]["full"][s]["iterations"] == 1800

    def sr(d, agent, s, split="val_unseen"):
        return d["agents"][agent][s][split]["metrics"]["sr"]

    want = {}
    for agent, name in (("full", "full agent"), ("blind", "instruction-blind agent")):
        for s in seeds:
            want[f"{name}, seed {s}"] = [f"{sr(d, agent, s):.1f} ({sr(d, agent, s, 'val_seen'):.1f})" for d in docs]
    for s in seeds:
        want[f"full over blind, seed {s}"] = [f"{d['full_over_blind_val_unseen'][s]:.2f}x" for d in docs]
    want["full over blind, mean SR of the seeds"] = [
        f"{sum(sr(d, 'full', s) for s in seeds) / sum(sr(d, 'blind', s) for s in seeds):.2f}x" for d in docs]
    assert rows == want


def test_the_counterfactual_stops_blind_baseline_is_the_goal_and_stop_here_blind_agent_retrained():
    """The README's claim: the counterfactual stop's blind baseline is the recipe without the term (recorded as
    blind_train), the seed-0 blind agent of goal + stop_here trained again, whose val metrics are the committed ones."""
    import json

    for suffix in ("", "-raw"):
        sc = json.loads((ROOT / f"results/base-agent/default-v5-e5-ema0.995-goal1-here-sc0.5{suffix}.json").read_text())
        here = json.loads((ROOT / f"results/base-agent/default-v5-e5-ema0.995-goal1-here{suffix}.json").read_text())
        assert sc["train"]["weights"]["stop_contrast"] == 0.5 and "stop_contrast" not in sc["blind_train"]["weights"]
        assert sc["blind_train"] == here["train"]
        for split in ("val_seen", "val_unseen"):
            assert sc["agents"]["blind"]["0"][split]["metrics"] == here["agents"]["blind"]["0"][split]["metrics"]
