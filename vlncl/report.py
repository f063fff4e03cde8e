"""``vlncl report``: Markdown tables and PNG plots from ``run-continual`` results.

Tables (mean +- sample std over seeds where a method has several, with a 95% t-interval of the mean in
``summary.csv``):

* the paper's Table 3: methods x (ST train seen, ST val seen, UT val unseen);
* every continual metric per split: ST, UT, BWT, FWT, forgetting, ACC;
* the paper's Table 4: Init, Max and Min of SR and OSR per split;
* the paper's Table 2: test_unseen before and after continual learning;
* paired differences over common seeds of every method against ``finetune`` and against ``dual-sr`` (the
  same stream and budgets; for a given seed every method sees the same domain order and batches), each
  with its 95% t-interval, marked where the interval excludes zero.

The same numbers, machine-readable: ``summary.csv`` and ``summary.json`` (one row per method, split
and metric: mean, std, n, seeds).

Plots: the paper's Figure 2 (SR on the seen / unseen part of each split as
domains are learned, one line per method) and a heatmap of each run's SR matrix.
"""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path

import numpy as np

from .errors import VlnclError
from .continual.protocol import check_results
from .io import atomic_write_json, atomic_write_text, check_out_dir, holds_lock, read_json

SPLIT_ORDER = ("train_seen", "val_seen", "val_unseen")


def find_results(paths: list[str | Path]) -> list[Path]:
    """``results.json`` files: given directly, in a run folder, or anywhere below a folder."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_file():
            out.append(p)
        elif (p / "results.json").is_file():
            out.append(p / "results.json")
        elif p.is_dir():
            out += sorted(p.rglob("results.json"))
        else:
            raise VlnclError(f"{p}: no such run folder or results file")
    unique = {f.resolve(): f for f in reversed(out)}  # a run named twice (folder and file) counts once
    out = [f for f in out if unique.get(f.resolve()) is f]
    if not out:
        raise VlnclError(f"no results.json under {', '.join(map(str, paths))} (runs write it when they finish)")
    return out


def load_results(paths: list[str | Path]) -> list[dict]:
    res = []
    for f in find_results(paths):
        r = read_json(f, "results file")
        check_results(r, f)
        r["_path"] = str(f)
        res.append(r)
    return res


def row_name(r: dict) -> str:
    """The method's row name: its registered name, plus any parameter that differs from its defaults.

    Two runs of ``dual-sr``, one with ``--set beta=0.3``, are two methods, not two seeds of one; so are
    two runs of ``er``, one with ``--set budget.lr=0.025`` (a control at another learning rate).
    """
    from .continual import available
    from .continual.base import STRATEGIES

    available()
    tag = _stream_tag(r)
    params = (r.get("fingerprint") or {}).get("params") or (r.get("config") or {}).get("params") or {}
    cls = STRATEGIES.get(r["method"])
    changed = {} if cls is None else {k: v for k, v in params.items() if k in cls.defaults and v != cls.defaults[k]}
    changed = [f"{k}={v}" for k, v in sorted(changed.items())]
    changed += [f"budget.{k}={v}" for k, v in sorted((r.get("budget") or {}).items())]  # a control's budget
    if not changed:
        return r["method"] + tag
    return r["method"] + " (" + ", ".join(changed) + ")" + tag


def _stream_tag(r: dict) -> str:
    """What a row name carries after the method for a run of another stream than houses: ' [conditions: dim, ...]'."""
    return _tag(r.get("stream") or "houses", r.get("conditions") or [])


def _tag(stream: str, conditions: list[str]) -> str:
    return "" if stream == "houses" else f" [{stream}: {', '.join(conditions)}]"


def shared_stream(results: list[dict]) -> tuple[str, list[str]] | None:
    """The (stream, conditions) every run shares; None where they differ or all are of the houses stream."""
    keys = {(r.get("stream") or "houses", tuple(r.get("conditions") or [])) for r in results}
    if len(keys) != 1:
        return None
    stream, conditions = keys.pop()
    return None if stream == "houses" else (stream, list(conditions))


def common_tag(results: list[dict]) -> str:
    """The stream tag every run shares ('' where they differ or are all of the houses stream). The report states
    it once above its tables and leaves it off their row names, which it would otherwise make three times longer."""
    shared = shared_stream(results)
    return "" if shared is None else _tag(*shared)


def untag(text: str, tag: str) -> str:
    """``text`` with the shared stream ``tag`` taken off every row name (nothing where ``tag`` is '')."""
    return text.replace(tag, "") if tag else text


def _setting(r: dict) -> dict:
    """What every seed of one method must share: base checkpoint, scenes' data and features, budgets."""
    fp = r.get("fingerprint")
    if not isinstance(fp, dict):  # older results: only the config is there
        return {"config": {k: v for k, v in (r.get("config") or {}).items() if k != "params"}}
    out = {k: v for k, v in fp.items() if k not in ("method", "params", "seed", "domains")}
    out["domains"] = sorted(fp.get("domains") or [])  # the order is the seed's; the set must match
    return out


def check_comparable(results: list[dict]) -> None:
    """Refuse to average runs that are not seeds of one experiment.

    Within a (method, split) row, every run must come from the same base checkpoint, data, features and
    budgets, and each seed may appear once. Otherwise mean +- std would silently mix two benchmarks (or count
    one run twice): say which files clash and why.
    """
    first: dict[tuple[str, str], dict] = {}
    seeds: dict[tuple[str, str, int], str] = {}
    for r in results:
        key = (row_name(r), r["split"])
        a, b = _setting(first.setdefault(key, r)), _setting(r)
        if a != b:
            diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
            raise VlnclError(f"{first[key]['_path']} and {r['_path']}: both are {key[0]} on {key[1]}, but they differ in "
                             f"{', '.join(diff)}, so they are not seeds of one experiment; report them separately")
        sk = key + (r["seed"],)
        if sk in seeds:
            raise VlnclError(f"{seeds[sk]} and {r['_path']}: the same experiment ({key[0]} on {key[1]}) with the same "
                             f"seed {r['seed']} twice; a report averages over seeds, so give each run once")
        seeds[sk] = r["_path"]


# Two-sided 95% quantiles of Student's t, by degrees of freedom (from 31 on, the normal's 1.96 is within 2.5%).
# Student's t 0.975 quantiles, to six decimals (checked against a numerical integration of the t density); past
# 30 degrees of freedom, the Cornish-Fisher expansion about the normal quantile, within 1e-5 there.
T975 = {1: 12.706205, 2: 4.302653, 3: 3.182446, 4: 2.776445, 5: 2.570582, 6: 2.446912, 7: 2.364624, 8: 2.306004,
        9: 2.262157, 10: 2.228139, 11: 2.200985, 12: 2.178813, 13: 2.160369, 14: 2.144787, 15: 2.131450,
        16: 2.119905, 17: 2.109816, 18: 2.100922, 19: 2.093024, 20: 2.085963, 21: 2.079614, 22: 2.073873,
        23: 2.068658, 24: 2.063899, 25: 2.059539, 26: 2.055529, 27: 2.051831, 28: 2.048407, 29: 2.045230,
        30: 2.042272}


def t975(df: int) -> float:
    if df in T975:
        return T975[df]
    z = 1.959964
    return (z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df ** 2)
            + (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / (384 * df ** 3))


def _betainc(a: float, b: float, x: float) -> float:
    """The regularised incomplete beta function I_x(a, b), by its continued fraction (modified Lentz)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    if x > (a + 1.0) / (a + b + 2.0):  # the fraction converges fast below this point: use the symmetry
        return 1.0 - _betainc(b, a, 1.0 - x)
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)) / a
    tiny = 1e-300
    f, c, d = tiny, tiny, 0.0
    for i in range(400):
        m = i // 2
        if i == 0:
            num = 1.0
        elif i % 2 == 0:
            num = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
        else:
            num = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))
        d = 1.0 + num * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + num / c
        c = c if abs(c) > tiny else tiny
        f *= c * d
        if abs(c * d - 1.0) < 1e-15:
            break
    return front * f


def t_p_value(t: float, df: int) -> float:
    """Two-sided p-value of Student's t with ``df`` degrees of freedom: P(|T| >= |t|) = I_{df/(df+t^2)}(df/2, 1/2)."""
    return _betainc(df / 2.0, 0.5, df / (df + t * t))


def paired_p(values: list) -> float | None:
    """The paired t-test's two-sided p-value that the mean of ``values`` is zero; None for fewer than two values,
    and where every value is the same (up to float rounding): with no spread the test is undefined. The success
    rates are counts over a few dozen episodes, so two seeds can give the same difference to the last bit but
    one (perpr minus dual-sr's ST, seeds 0 and 1 of the conditions stream: -1.0714285714285734 and -...716),
    and a t of 1e15 is no evidence."""
    m, sd, n = _stat(values)
    if n < 2 or sd <= 1e-9 * max(1.0, abs(m)):
        return None
    return t_p_value(m / (sd / math.sqrt(n)), n - 1)


def holm(ps: list[float]) -> list[float]:
    """Holm's step-down adjustment of a family's p-values (each multiplied by the number not yet passed, kept
    monotone, capped at 1), in the order given."""
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    out, run = [0.0] * len(ps), 0.0
    for rank, i in enumerate(order):
        run = max(run, min(1.0, (len(ps) - rank) * ps[i]))
        out[i] = run
    return out


def _clean(values: list) -> list[float]:
    return [float(x) for x in values if x is not None and not (isinstance(x, float) and math.isnan(x))]


def _stat(values: list) -> tuple[float, float, int]:
    """Mean, sample standard deviation (ddof 1; 0 for one value) and count."""
    v = _clean(values)
    if not v:
        return float("nan"), float("nan"), 0
    return float(np.mean(v)), float(np.std(v, ddof=1)) if len(v) > 1 else 0.0, len(v)


def interval(values: list) -> tuple[float, float] | None:
    """The 95% t-interval of the mean (None for fewer than two values)."""
    m, sd, n = _stat(values)
    if n < 2:
        return None
    h = t975(n - 1) * sd / math.sqrt(n)
    return m - h, m + h


def fmt_stat(mean: float, std: float, n: int, form: str = "{:.2f}") -> str:
    """Mean (± sample std where there are several values) as ``form`` prints it; – where there is none."""
    if n == 0:
        return "–"
    return signed_zero(form, mean) + (" ± " + form.replace("+", "").format(std) if n > 1 else "")


def signed_zero(form: str, x: float) -> str:
    """``form.format(x)``, but a value that prints as zero prints as +0.00 (or 0.00), never -0.00: er's ST of
    -1e-15 (a float sum of differences that cancel) is no forgetting, not a sign."""
    text = form.format(x)
    return form.format(0.0) if float(text) == 0 else text


def fmt(values: list, signed: bool = False) -> str:
    return fmt_stat(*_stat(values), "{:+.2f}" if signed else "{:.2f}")


def _methods(results: list[dict]) -> list[str]:
    from .continual import available

    order = {m: i for i, m in enumerate(available())}
    names = {row_name(r): r["method"] for r in results}
    return sorted(names, key=lambda lab: (order.get(names[lab], len(order)), names[lab], lab))


def group(results: list[dict]) -> dict[tuple[str, str], list[dict]]:
    g: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in results:
        g[(row_name(r), r["split"])].append(r)
    return g


def _test(r: dict, when: str, key: str):
    """A test_unseen figure, or None when the run had no test_unseen episodes."""
    t = (r.get("test_unseen") or {}).get(when)
    return None if t is None else t.get(key)


def table_transfer(results: list[dict]) -> str:
    """The paper's Table 3."""
    g = group(results)
    lines = ["| Method | ST train seen | ST val seen | UT val unseen | seeds |", "|---|---|---|---|---|"]
    for m in _methods(results):
        cells = [fmt([r["metrics"]["st"] for r in g.get((m, "train_seen"), [])], True),
                 fmt([r["metrics"]["st"] for r in g.get((m, "val_seen"), [])], True),
                 fmt([r["metrics"]["ut"] for r in g.get((m, "val_unseen"), [])], True)]
        seeds = max((len(g.get((m, s), [])) for s in SPLIT_ORDER), default=0)
        lines.append(f"| {m} | " + " | ".join(cells) + f" | {seeds} |")
    return "\n".join(lines)


def learning_accuracy(r: dict) -> float | None:
    """LA of one run, from its SR matrix (None for an offline run, whose rows are not domains learned in turn)."""
    from .metrics import learning_accuracy as la

    return None if r.get("offline") else la(r["sr_matrix"])


def _joint_of(r: dict, results: list[dict]) -> dict | None:
    """The offline ``joint`` run of the same split, stream, domains and seed (the intransigence reference)."""
    for j in results:
        if j["method"] == "joint" and j.get("offline") and j["split"] == r["split"] and j["seed"] == r["seed"] \
                and _stream_key(j) == _stream_key(r) and list(j["domains"]) == list(r["domains"]) and not j.get("budget"):
            return j
    return None


def intransigence_of(r: dict, results: list[dict]) -> float | None:
    """Intransigence of one run against the joint run of its seed (None when there is none among ``results``)."""
    from .metrics import intransigence

    j = _joint_of(r, results)
    if j is None or r.get("offline"):
        return None
    return intransigence(r["sr_matrix"], j["sr_matrix"][-1])


def run_metric(r: dict, k: str, results: list[dict]):
    """A run's scalar ``k``: from its metrics, or LA / intransigence computed from its matrices."""
    if k == "la":
        return learning_accuracy(r)
    if k == "intransigence":
        return intransigence_of(r, results)
    if k == "test_unseen_after_sr":  # the unseen houses as built, after the stream (None without test_unseen)
        return _test(r, "after", "sr")
    return r["metrics"][k]


def table_all_metrics(results: list[dict]) -> str:
    g = group(results)
    lines = ["| Method | Split | ST (=BWT) | UT (=FWT) | LA | Intransigence | Forgetting | ACC | "
             "SR before → after (test unseen) |", "|---|---|---|---|---|---|---|---|---|"]
    for s in SPLIT_ORDER:
        for m in _methods(results):
            rs = g.get((m, s))
            if not rs:
                continue
            met = [r["metrics"] for r in rs]
            tb = fmt([_test(r, "before", "sr") for r in rs])
            ta = fmt([_test(r, "after", "sr") for r in rs])
            la = fmt([learning_accuracy(r) for r in rs])
            intr = fmt([intransigence_of(r, results) for r in rs], True)
            lines.append(f"| {m} | {s} | {fmt([x['st'] for x in met], True)} | {fmt([x['ut'] for x in met], True)} | "
                         f"{la} | {intr} | {fmt([x['forgetting'] for x in met])} | {fmt([x['acc'] for x in met])} | "
                         f"{tb} → {ta} |")
    return "\n".join(lines)


def max_min(r: dict) -> dict:
    """Table 4's figures of one run, from its matrices (so results written before the 3-domain rule get it too)."""
    from .metrics import max_min_table

    from .continual.protocol import PART

    t = max_min_table(r["sr_matrix"], r["osr_matrix"], r.get("part") or PART.get(r["split"], "seen"))
    if r.get("offline"):  # joint: its rows are stages of one run over every domain, not a curve
        t = {k: (v if k.startswith("init") else None) for k, v in t.items()}
    return t


def table_max_min(results: list[dict]) -> str:
    """The paper's Table 4: Init / Max / Min of SR and OSR per split."""
    g = group(results)
    splits = [s for s in SPLIT_ORDER if any(k[1] == s for k in g)]
    head = "| Method | Type | " + " | ".join(f"{s} SR | {s} OSR" for s in splits) + " |"
    lines = [head, "|---|---|" + "---|---|" * len(splits)]
    for m in _methods(results):
        if not any((m, s) in g for s in splits):
            continue
        for kind in ("init", "max", "min"):
            cells = []
            for s in splits:
                rs = g.get((m, s), [])
                cells += [fmt([max_min(r)[f"{kind}_sr"] for r in rs]), fmt([max_min(r)[f"{kind}_osr"] for r in rs])]
            lines.append(f"| {m} | {kind.capitalize()} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def table_test_unseen(results: list[dict]) -> str:
    """The paper's Table 2: test_unseen before and after continual learning (per method and split)."""
    g = group(results)
    keys = ("tl", "ne", "osr", "sr", "spl")
    lines = ["| Method | Split | When | TL | NE | OSR | SR | SPL |", "|---|---|---|---|---|---|---|---|"]
    for s in SPLIT_ORDER:
        for m in _methods(results):
            rs = g.get((m, s))
            if not rs:
                continue
            for when in ("before", "after"):
                cells = [fmt([_test(r, when, k) for r in rs]) for k in keys]
                lines.append(f"| {m} | {s} | {when} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


PAIRED_AGAINST = ("finetune", "dual-sr")
PAIRED_METRICS = ("st", "ut", "la", "forgetting", "acc", "test_unseen_after_sr")
PAIRED_HEADS = {"st": "ST", "ut": "UT", "la": "LA", "forgetting": "Forgetting", "acc": "ACC",
                "test_unseen_after_sr": "test_unseen SR after"}


def _stream_key(r: dict) -> tuple:
    return (r["split"], r.get("stream", "houses"), tuple(r.get("conditions") or ()))


def paired_rows(results: list[dict]) -> list[dict]:
    """Each row against each reference (finetune, dual-sr) of the same split and stream, over their common seeds:
    the mean paired difference (row minus reference) of ST, UT, LA, forgetting, ACC and test_unseen SR after
    the stream, and its 95% t-interval."""
    g = group(results)
    out = []
    for (label, split), rs in g.items():
        key = _stream_key(rs[0])
        for (ref_label, ref_split), refs in g.items():
            plain = ref_label.split(" [")[0] == refs[0]["method"]  # the reference at its default parameters
            if ref_label == label or refs[0]["method"] not in PAIRED_AGAINST or not plain or \
                    _stream_key(refs[0]) != key or ref_split != split:
                continue
            mine, theirs = {r["seed"]: r for r in rs}, {r["seed"]: r for r in refs}
            seeds = sorted(set(mine) & set(theirs))
            if not seeds:
                continue
            for k in PAIRED_METRICS:
                pairs = [(run_metric(mine[sd], k, results), run_metric(theirs[sd], k, results)) for sd in seeds]
                if any(x is None or y is None for x, y in pairs):  # undefined (an offline method's ST)
                    continue
                d = [x - y for x, y in pairs]
                ci, p = interval(d), paired_p(d)
                out.append({"method": label, "against": ref_label, "split": split, "metric": k,
                            "mean": float(np.mean(d)), "ci95": None if ci is None else [ci[0], ci[1]],
                            "significant": p is not None and (ci[0] > 0 or ci[1] < 0), "seeds": seeds, "p": p})
    # Holm's family: every comparison the report makes on one metric, split and stream, each pair of rows once
    # (dual-sr minus finetune and finetune minus dual-sr are one test, so both get the same adjusted p)
    families: dict = defaultdict(dict)
    for r in out:
        if r["p"] is not None:
            families[(r["split"], _stream_key(g[(r["method"], r["split"])][0]), r["metric"])].setdefault(
                frozenset((r["method"], r["against"])), []).append(r)
    for pairs in families.values():
        tests = list(pairs.values())
        for rows, q in zip(tests, holm([rows[0]["p"] for rows in tests])):
            for r in rows:
                r["p_holm"], r["family_size"], r["significant_holm"] = q, len(tests), q < 0.05
    return out


def table_paired(results: list[dict], rows: list[dict] | None = None) -> str:
    """The paired-difference table; ``rows`` are ``paired_rows(results)`` where the caller has them already."""
    rows = paired_rows(results) if rows is None else rows
    if not rows:
        return "No method shares seeds with finetune or dual-sr here."
    lines = ["| Method | minus | Split | seeds | " + " | ".join(PAIRED_HEADS[k] for k in PAIRED_METRICS) + " |",
             "|---|---|---|---|" + "---|" * len(PAIRED_METRICS)]
    by: dict = defaultdict(dict)
    for r in rows:
        by[(r["method"], r["against"], r["split"])][r["metric"]] = r
    order = {m: i for i, m in enumerate(_methods(results))}
    for (m, ref, split), cells in sorted(by.items(), key=lambda kv: (kv[0][2], kv[0][1], order.get(kv[0][0], 0))):
        txt = []
        for k in PAIRED_METRICS:
            c = cells.get(k)
            if c is None:  # undefined for this method (joint's sequential metrics)
                txt.append("–")
                continue
            t = signed_zero("{:+.2f}", c["mean"])
            if c["ci95"] is not None:
                t += f" [{signed_zero('{:+.2f}', c['ci95'][0])}, {signed_zero('{:+.2f}', c['ci95'][1])}]" + (" *" if c["significant"] else "")
                t += " †" if c.get("significant_holm") else ""
            txt.append(t)
        lines.append(f"| {m} | {ref} | {split} | {len(next(iter(cells.values()))['seeds'])} | " + " | ".join(txt) + " |")
    return "\n".join(lines)


BASE_AGENTS = (("full", "full"), ("blind", "instruction-blind"), ("random", "random walk (5 steps)"))
BASE_COLUMNS = ("tl", "ne", "osr", "sr", "spl", "ndtw")


def base_agent_table(doc: dict) -> str:
    """The README's base-agent table from a ``bench/base_agent_eval.py`` file: each agent and val split, the metric's
    mean over seeds (± sample std with several), then the full agent's val_unseen SR over the blind agent's
    per seed and the full-minus-blind paired difference with its 95% t-interval."""
    seeds = sorted(doc["agents"]["full"], key=int)
    lines = ["| agent | split | TL | NE | OSR | SR | SPL | nDTW |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for key, label in BASE_AGENTS:
        for split in ("val_seen", "val_unseen"):
            cells = []
            for col in BASE_COLUMNS:
                m, sd, n = _stat([doc["agents"][key][s][split]["metrics"][col] for s in seeds])
                cell = f"{m:.1f}" + (f" ± {sd:.1f}" if n > 1 else "")
                cells.append(f"**{cell}**" if col == "sr" and key == "full" else cell)
            lines.append(f"| {label} | {split} | " + " | ".join(cells) + " |")
    sr = {k: [doc["agents"][k][s]["val_unseen"]["metrics"]["sr"] for s in seeds] for k in ("full", "blind")}
    ratios = ", ".join(f"seed {s}: {f / b:.2f}x" for s, f, b in zip(seeds, sr["full"], sr["blind"]))
    diff = [f - b for f, b in zip(sr["full"], sr["blind"])]
    m, sd, n = _stat(diff)
    ci = interval(diff)
    lines += ["", f"full over blind, val_unseen SR: {ratios}; mean of the seeds {np.mean(sr['full']) / np.mean(sr['blind']):.2f}x"
              f" ({np.mean(sr['full']):.1f} against {np.mean(sr['blind']):.1f}); full minus blind {m:+.1f}"
              + (f" ± {sd:.1f}, 95% interval [{ci[0]:+.1f}, {ci[1]:+.1f}]" if ci else "") + f" (n = {n})"]
    return "\n".join(lines)


WALK_COLUMNS = (("sr", "SR"), ("moves", "edges walked"), ("first_move_closer", "first move closer"),
                ("passed_goal", "passed the goal"), ("stopped_short", "stopped short"), ("elsewhere", "ended elsewhere"))


def walk_table(doc: dict, split: str = "val_unseen") -> str:
    """How each agent of a ``bench/base_agent_eval.py`` file walked, by the reference path's edges (its
    ``sr_by_edges``): SR, edges walked, the share whose first move brought it closer to the goal, and the
    failures as shares of the bucket (passed the goal, stopped short of it, ended elsewhere); means over seeds."""
    seeds = sorted(doc["agents"]["full"], key=int)
    lines = ["| agent | edges | instructions | " + " | ".join(label for _, label in WALK_COLUMNS) + " |",
             "| --- | --- | --- | " + " | ".join("---" for _ in WALK_COLUMNS) + " |"]
    for key, label in BASE_AGENTS:
        runs = [doc["agents"][key][s][split]["sr_by_edges"] for s in seeds]
        if any("moves" not in b for r in runs for b in r.values()):
            raise VlnclError(f"{key}: sr_by_edges has no walk statistics (made before bench/base_agent_eval.py kept them)")
        for edges in sorted(runs[0], key=int):
            cells = [f"{np.mean([r[edges][k] for r in runs]):.{2 if k == 'moves' else 1}f}" for k, _ in WALK_COLUMNS]
            lines.append(f"| {label} | {edges} | {runs[0][edges]['instructions']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def summary_rows(results: list[dict]) -> list[dict]:
    """One row per (method, split): mean, std and n over seeds of every scalar the tables show.

    The machine-readable twin of the Markdown tables (``summary.csv`` / ``summary.json``).
    """
    g = group(results)
    rows = []
    for s in SPLIT_ORDER:
        for m in _methods(results):
            rs = g.get((m, s))
            if not rs:
                continue
            values = {k: [run_metric(r, k, results) for r in rs]
                      for k in ("st", "ut", "bwt", "fwt", "la", "intransigence", "forgetting", "acc")}
            for k in ("init_sr", "max_sr", "min_sr", "init_osr", "max_osr", "min_osr"):
                values[k] = [max_min(r)[k] for r in rs]
            for when in ("before", "after"):
                for k in ("sr", "spl", "osr", "ne"):
                    values[f"test_unseen_{when}_{k}"] = [_test(r, when, k) for r in rs]
            for k, v in values.items():
                mean, std, n = _stat(v)
                ci = interval(v)
                rows.append({"method": m, "split": s, "metric": k, "mean": None if n == 0 else mean,
                             "std": None if n == 0 else std, "n": n, "seeds": sorted(r["seed"] for r in rs),
                             "ci95": None if ci is None else [ci[0], ci[1]]})
    return rows


def _csv(rows: list[dict]) -> str:
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["method", "split", "metric", "mean", "std", "n", "seeds", "ci95_low", "ci95_high"])
    for r in rows:
        w.writerow([r["method"], r["split"], r["metric"], "" if r["mean"] is None else f"{r['mean']:.6g}",
                    "" if r["std"] is None else f"{r['std']:.6g}", r["n"], " ".join(map(str, r["seeds"])),
                    *(["", ""] if r["ci95"] is None else [f"{r['ci95'][0]:.6g}", f"{r['ci95'][1]:.6g}"])])
    return buf.getvalue()


# --------------------------------------------------------------------------- plots


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _curve(r: dict) -> tuple[list[int], list[float]]:
    from .metrics import seen_curve, unseen_curve

    R = r["sr_matrix"]
    if r["split"] == "val_unseen":
        c = unseen_curve(R)
        return list(range(len(c))), c
    c = seen_curve(R)
    return list(range(1, len(c) + 1)), c


def _base_curve(r: dict) -> list[float]:
    """The base agent (row 0) on the same part of the split at each point of :func:`_curve`, for reference.

    The part changes as domains are learned, so a curve can move only because
    easier or harder domains enter or leave it; the base line shows that.
    """
    R = np.asarray(r["sr_matrix"], dtype=float)
    T = R.shape[1]
    if r["split"] == "val_unseen":
        return [float(R[0, j:].mean()) for j in range(T)]
    return [float(R[0, :j].mean()) for j in range(1, T + 1)]


def _save(fig, path: Path) -> None:
    """A figure as PNG, written atomically (a killed run leaves no half-written plot)."""
    import io

    from .io import atomic_write_bytes

    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    _plt().close(fig)
    atomic_write_bytes(path, buf.getvalue())


def _labels(names: list[str], runs: list[dict]) -> tuple[dict[str, str], str]:
    """Plot labels: the stream tag (' [conditions: ...]') that every run shares moves to the title, so a legend of
    long condition lists does not squeeze the axes away."""
    tag = common_tag(runs)
    return {n: untag(n, tag) for n in names}, tag.strip()


def _style(i: int) -> dict:
    """The i-th method's colour and marker: ten colours, then the next marker, so that 21 rows stay apart."""
    return {"color": f"C{i % 10}", "marker": "osD^v"[i // 10 % 5]}


def plot_curves(results: list[dict], out: Path) -> list[Path]:
    """Figure 2: per split, SR on its seen (train/val seen) or unseen (val unseen) part as domains are learned."""
    plt = _plt()
    g = group(results)
    files = []
    for s in SPLIT_ORDER:
        ms = [m for m in _methods(results) if (m, s) in g]
        if not ms:
            continue
        fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=120)
        label, tag = _labels(ms, [r for m in ms for r in g[(m, s)]])
        for i, m in enumerate(ms):
            curves = [_curve(r) for r in g[(m, s)]]
            n = min(len(c[1]) for c in curves)
            x = curves[0][0][:n]
            y = np.mean([c[1][:n] for c in curves], axis=0)
            ax.plot(x, y, ms=3, label=label[m], **_style(i))
        base = [_base_curve(r) for m in ms for r in g[(m, s)]]
        n = min(len(b) for b in base)
        ax.plot(x[:n], np.mean([b[:n] for b in base], axis=0), ls="--", color="0.5", label="base agent, same domains")
        part = "unseen" if s == "val_unseen" else "seen"
        ax.set_xlabel("domains learned")
        ax.set_ylabel(f"SR on the {part} domains (%)")
        ax.set_title(f"{s}: SR on the {part} part as domains are learned" + (f"\n{tag}" if tag else ""), fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        f = out / f"curve_{s}.png"
        _save(fig, f)
        files.append(f)
    return files


def plot_st_la(results: list[dict], out: Path) -> list[Path]:
    """Per split: ST against LA, one point per method (mean over seeds, bars of sample std).

    A method can gain ST by learning each domain less (ACC - LA = (T - 1) / T * ST), so ST alone does not
    rank methods: the points show which of them keep what they learn and which only learn less.
    """
    plt = _plt()
    g = group(results)
    files = []
    for s in SPLIT_ORDER:
        ms = [m for m in _methods(results) if (m, s) in g and any(learning_accuracy(r) is not None for r in g[(m, s)])]
        if not ms:
            continue
        fig, ax = plt.subplots(figsize=(7.2, 5.4), dpi=120)
        label, tag = _labels(ms, [r for m in ms for r in g[(m, s)]])
        for i, m in enumerate(ms):
            la = _stat([learning_accuracy(r) for r in g[(m, s)]])
            st = _stat([r["metrics"]["st"] for r in g[(m, s)]])
            if la[2] == 0 or st[2] == 0:
                continue
            ax.errorbar(la[0], st[0], xerr=la[1] if la[2] > 1 else None, yerr=st[1] if st[2] > 1 else None,
                        ls="none", ms=5, capsize=2, label=label[m], **_style(i))
            ax.annotate(label[m], (la[0], st[0]), textcoords="offset points", xytext=(4, 4), fontsize=6)
        ax.axhline(0, color="0.6", lw=0.8)
        ax.set_xlabel("LA: SR on each domain right after learning it (%)")
        ax.set_ylabel("ST (percentage points)")
        ax.set_title(f"{s}: seen transfer against learning accuracy" + (f"\n{tag}" if tag else ""), fontsize=9)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:  # no method with both LA and ST (e.g. one domain): no legend
            ax.legend(fontsize=6, ncol=2)
        fig.tight_layout()
        f = out / f"st_vs_la_{s}.png"
        _save(fig, f)
        files.append(f)
    return files


def plot_heatmap(r: dict, path: Path) -> Path:
    plt = _plt()
    R = np.asarray(r["sr_matrix"], dtype=float)
    fig, ax = plt.subplots(figsize=(max(4.0, 0.45 * R.shape[1] + 2), max(3.0, 0.35 * R.shape[0] + 1.5)), dpi=120)
    im = ax.imshow(R, vmin=0, vmax=100, cmap="viridis", aspect="auto")
    ax.set_xlabel("domain (in the order learned)")
    ax.set_ylabel("domains learned (0 = base agent)")
    ax.set_title(f"SR matrix: {r['method']}, {r['split']}, seed {r['seed']}", fontsize=9)
    if R.shape[1] <= 12:
        for j in range(R.shape[0]):
            for i in range(R.shape[1]):
                ax.text(i, j, f"{R[j, i]:.0f}", ha="center", va="center", fontsize=7, color="w" if R[j, i] < 60 else "k")
    fig.colorbar(im, ax=ax, label="SR (%)")
    fig.tight_layout()
    _save(fig, path)
    return path


def plot_run(r: dict, out: Path) -> list[Path]:
    """One run's plots: its curve and its SR heatmap (run-continual writes them into RUN/plots/)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    return plot_curves([r], out) + [plot_heatmap(r, out / "sr_matrix.png")]


def run_plot_files(r: dict, out: Path) -> list[Path]:
    """The files :func:`plot_run` writes for run ``r`` into ``out``."""
    return [Path(out) / f"curve_{r['split']}.png", Path(out) / "sr_matrix.png"]


def ensure_run_plots(r: dict, run_dir: str | Path) -> list[Path]:
    """Draw a finished run's plots into ``RUN/plots/`` unless they are all there.

    The protocol writes ``results.json`` and nothing after it; the command draws the plots from it.
    So a run killed between the two gets its plots on the next run (which finds the results and
    returns at once), and ``vlncl report`` never depends on a run having drawn anything.
    """
    out = Path(run_dir) / "plots"
    files = run_plot_files(r, out)
    if all(f.is_file() for f in files):
        return files
    return plot_run(r, out)


def check_report_out(out: str | Path) -> Path:
    """A report folder: new, or one that holds only what a report writes (report.md, summaries, PNGs)."""
    from .io import refuse_foreign

    out = check_out_dir(out)
    refuse_foreign(out, "report", lambda p: p.is_file() and (p.name in ("report.md", "summary.csv", "summary.json")
                                                            or p.suffix == ".png"))
    return out


def _report_files(out: Path) -> set[str]:
    """The files the report last written in ``out`` says it wrote (its summary.json's ``files``): only these are
    ever removed, so a PNG of one's own put in a report folder stays."""
    try:
        files = read_json(out / "summary.json").get("files")
    except (OSError, VlnclError, AttributeError):  # no report yet, or an older one that did not list its files
        return set()
    return {f for f in files if isinstance(f, str) and "/" not in f} if isinstance(files, list) else set()


@holds_lock("out", "report")
def write_report(results: list[dict], out: str | Path, failed: list[dict] | None = None) -> Path:
    """Writes ``out/report.md`` and its PNGs for results from :func:`load_results`; returns the Markdown path.

    ``failed``: runs of the sweep that did not finish (``run``, ``out``, ``error``), listed first, so that a
    table over fewer seeds than asked for says so.
    """
    failed = list(failed or [])
    check_comparable(results)
    out = check_report_out(out)
    out.mkdir(parents=True, exist_ok=True)
    before = _report_files(out)
    curves = plot_curves(results, out) + plot_st_la(results, out)
    heat = []
    seen = set()
    tag = common_tag(results)
    for r in sorted(results, key=lambda r: (r["split"], row_name(r), r["seed"])):
        k = (row_name(r), r["split"])
        if k in seen:
            continue
        seen.add(k)
        label = untag(k[0], tag)
        name = "".join(c if c.isalnum() or c in "-_." else "_" for c in label.replace(" (", "_").rstrip(")"))
        heat.append(plot_heatmap(r, out / f"sr_matrix_{r['split']}_{name}.png"))
    n_seeds = sorted({len(v) for v in group(results).values()})
    paired = paired_rows(results)  # once: the table and summary.json show the same tests
    md = [
        "# VLNCL report", "",
        *([f"**{len(failed)} run(s) of this sweep failed and are not in the tables:**", "",
           *[f"- `{f['run']}` (`{f['out']}`): {' '.join(str(f['error']).split())}" for f in failed], ""] if failed else []),
        f"{len(results)} run(s); seeds per method and split: {', '.join(map(str, n_seeds))}. "
        "Values are mean ± sample std over seeds (std only where there are several). "
        "ST and UT are on SR, in percentage points (the paper's definitions; see vlncl/metrics.py).", "",
        "## Seen and unseen transfer (the paper's Table 3)", "", table_transfer(results), "",
        "## Every continual metric", "",
        "LA: each domain's SR right after it was learned (ACC − LA = (T − 1)/T · ST, so ST can grow by learning "
        "less). Intransigence: the offline joint run's final SR on each domain minus LA, against the joint run of "
        "the same seed (– where the runs include none).", "", table_all_metrics(results), "",
        "## Max / min tracking (the paper's Table 4)", "",
        "Init: the base agent over every domain of the split. Max / Min: over the curve of the split's part "
        "(seen domains for train/val seen, unseen domains for val unseen) as domains are learned, over the "
        "curve's points that average at least 3 domains (the last unseen point is one domain alone; – where "
        "the stream is too short).", "",
        table_max_min(results), "",
        "## test_unseen before and after continual learning (the paper's Table 2)", "", table_test_unseen(results), "",
        "## Paired differences over common seeds", "",
        "Each method minus finetune and minus dual-sr, seed by seed (for a seed, every method meets the same domain "
        "order and batches), then the mean and its 95% t-interval; * marks an interval that excludes zero (paired t-test, "
        "p < 0.05, each comparison alone). † marks a difference that stays significant after Holm's correction over "
        "its family: every comparison of this table on the same metric and split, each pair of rows once (summary.json: "
        "`p`, `p_holm`, `family_size`). Where no method differed, about one * in twenty would appear by chance alone. "
        "A difference that is the same for every seed has no spread to test, and is marked neither way. Intransigence "
        "has no column: against the same seed's joint run, a difference of intransigence is minus the difference of "
        "LA.", "",
        table_paired(results, paired), "",
        "## Plots", "",
        *[f"![{f.stem}]({f.name})" for f in curves + heat], "",
        "Machine-readable: `summary.csv`, `summary.json` (mean, std, n per method, split and metric).", "",
        "## Runs", "", *[f"- `{r['_path']}`: {row_name(r)}, {r['split']}, seed {r['seed']}, base agent "
          f"{str((r.get('fingerprint') or {}).get('base_checkpoint_sha256', '?'))[:12]}" for r in results], "",
    ]
    rows = summary_rows(results)
    atomic_write_text(out / "summary.csv", _csv(rows))
    files = sorted({f.name for f in curves + heat} | {"report.md", "summary.csv", "summary.json"})
    atomic_write_json(out / "summary.json", {"rows": rows, "paired": paired,
                                              "runs": [r["_path"] for r in results], "failed": failed,
                                              "files": files})
    for name in before - set(files):  # a plot of the last report that this one has not (a row gone): not kept stale
        if name.endswith(".png"):
            (out / name).unlink(missing_ok=True)
    path = out / "report.md"
    md = [untag(line, tag) for line in md]
    if tag:  # said once, not on every row
        stream, conditions = shared_stream(results)
        md[2:2] = [f"Every run is of the {stream} stream ({', '.join(conditions)}): the tables leave `{tag.strip()}` "
                   "off the method names.", ""]
    atomic_write_text(path, "\n".join(md))
    return path
