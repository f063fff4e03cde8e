"""The VLNCL protocol: ``vlncl run-continual``.

From the base checkpoint (row 0), the split's task domains are learned one after
another in a seeded order. After each domain every domain of the split is
evaluated on its held-out episodes, giving the (T + 1) x T matrices of SR, OSR,
SPL, NE, nDTW and TL. After the stream, test_unseen is evaluated before and
after continual learning (the paper's Table 2).

Resuming: the run folder holds ``state.pt`` (weights, strategy state, the rows
so far), written atomically after each domain. Every random draw comes from
generators seeded by (seed, domain, iteration), so a run killed anywhere and
started again with the same command redoes the interrupted domain from its
checkpoint and ends with exactly the results of an uninterrupted run.

The base agent's scores (row 0, and test_unseen before) are the same for every
method and seed, so they are cached beside the base checkpoint, keyed by the
checkpoint's hash and the episodes scored.

Each evaluation's trajectories are kept too (in the state, then ``trajectories.json``:
per row and domain, the instr_ids and the paths walked), so that ``vlncl view`` can
open the episodes behind each cell of the SR matrix.
"""

from __future__ import annotations

import hashlib
import io
import json
import logging
import time
from collections import Counter
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from ..errors import VlnclError
from ..io import atomic_write_bytes, atomic_write_json, atomic_write_text, holds_lock, locked, read_json, read_lines
from .base import LATER_FIELDS, Context, ContinualConfig, get_strategy

log = logging.getLogger(__name__)

SPLITS = {"train_seen": "train", "val_seen": "val_seen", "val_unseen": "val_unseen"}
PART = {"train_seen": "seen", "val_seen": "seen", "val_unseen": "unseen"}
MATRIX_METRICS = ("sr", "osr", "spl", "ne", "ndtw", "tl")
SEQUENTIAL_METRICS = ("st", "ut", "bwt", "fwt", "forgetting")  # undefined for an offline method (joint)
SCHEMA_VERSION = 1


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _ids_key(episodes: list[dict]) -> str:
    return hashlib.md5(json.dumps(sorted(str(e["path_id"]) for e in episodes)).encode()).hexdigest()[:16]


REQUIRED = ("method", "split", "seed", "domains", "sr_matrix", "osr_matrix", "metrics", "test_unseen")


def check_results(r, f) -> dict:
    """A ``results.json`` as this protocol writes it, checked field by field (``vlncl report`` reads it the same way)."""
    from ..io import NUMBER, Map, Opt, Vec, check_id, check_shape

    score = Opt(NUMBER)  # a metric is null where it is undefined (ST of a one-domain stream)
    shape = {
        "method": str, "split": str, "seed": int, "domains": [str], "sr_matrix": [Vec()], "osr_matrix": [Vec()],
        "metrics": {**{k: score for k in ("st", "ut", "bwt", "fwt", "forgetting", "acc")}, "max_min": Map(score)},
        "test_unseen": {"before": Opt(Map(score)), "after": Opt(Map(score))},
        "fingerprint?": Opt(dict), "config?": Opt(dict), "budget?": Opt(Map(NUMBER)), "offline?": bool,
        "stream?": Opt(str), "conditions?": Opt([str]),
    }
    missing = [k for k in REQUIRED if not isinstance(r, dict) or k not in r]
    if missing:
        raise VlnclError(f"{f}: not a run-continual results file (missing {', '.join(missing)})")
    v = r.get("schema_version", 1)
    if isinstance(v, int) and not isinstance(v, bool) and v > SCHEMA_VERSION:
        raise VlnclError(f"{f}: field 'schema_version' is {v}: made by a newer vlncl (this one reads version "
                         f"{SCHEMA_VERSION}); update vlncl")
    check_id(r["split"], "split (field 'split')", str(f))  # it becomes part of plot file names
    check_id(r["method"], "method (field 'method')", str(f))  # and of heatmap names
    check_shape(r, shape, str(f))
    from .streams import STREAMS

    if r["split"] not in SPLITS:  # the report groups by split: a run of another would vanish from its tables
        raise VlnclError(f"{f}: field 'split': expected one of {', '.join(SPLITS)}, got {r['split']!r}")
    if r.get("stream") is not None and r["stream"] not in STREAMS:
        raise VlnclError(f"{f}: field 'stream': expected one of {', '.join(STREAMS)}, got {r['stream']!r}")
    T = len(r["domains"])
    if len(set(r["domains"])) != T:
        raise VlnclError(f"{f}: field 'domains': a domain is listed twice")
    if not 0 <= r["seed"] < 2**63:
        raise VlnclError(f"{f}: field 'seed': expected a seed in [0, 2^63), got {r['seed']}")
    for k in ("sr_matrix", "osr_matrix"):
        bad = [v for row in r[k] for v in row if not 0 <= v <= 100]
        if bad:
            raise VlnclError(f"{f}: field {k!r}: a success rate is a percentage in [0, 100], got {bad[0]:g}")
        if T < 1 or len(r[k]) != T + 1 or any(len(row) != T for row in r[k]):
            raise VlnclError(f"{f}: field {k!r}: expected {T + 1} rows of {T} scores (the base agent, then one row "
                             f"per domain learned, for the {T} domains), got "
                             f"{len(r[k])} row(s) of {sorted({len(row) for row in r[k]})}")
    return r


def _valid_scores(v) -> bool:
    """Whether ``v`` is an evaluation's summary as ``evaluate`` makes it (finite numbers; rates in [0, 100])."""
    import math

    if not isinstance(v, dict) or not all(k in v for k in MATRIX_METRICS):
        return False
    for k, x in v.items():
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            return False
        if k in ("sr", "osr", "spl", "ndtw", "sdtw", "cls") and not 0 <= x <= 100:
            return False
        if k in ("ne", "tl") and x < 0:
            return False
    return True


class EvalCache:
    """Scores of the base checkpoint, shared by every run that starts from it (a JSON file beside it)."""

    def __init__(self, checkpoint: Path):
        from ..io import check_plain_file

        self.path = check_plain_file(Path(checkpoint).parent / "eval-cache.json", "evaluation cache")
        self.sha = _sha256(Path(checkpoint))
        try:
            self.data = read_json(self.path, "evaluation cache") if self.path.is_file() else {}
        except VlnclError:
            self.data = {}  # a damaged cache is only a cache
        if not isinstance(self.data, dict):
            self.data = {}

    def get(self, what: str, episodes: list[dict]):
        """A cached score, or None: an entry that is not a full set of finite scores is recomputed, not trusted."""
        v = self.data.get(f"{self.sha}|{what}|{_ids_key(episodes)}")
        return v if _valid_scores(v) else None

    def get_paths(self, what: str, episodes: list[dict]) -> dict | None:
        """The cached trajectories that go with a cached score (None: not cached, or not in the right shape)."""
        v = self.data.get(f"{self.sha}|paths:{what}|{_ids_key(episodes)}")
        ok = (isinstance(v, dict) and isinstance(v.get("instr_ids"), list) and isinstance(v.get("paths"), list)
              and len(v["instr_ids"]) == len(v["paths"]) and all(isinstance(p, list) for p in v["paths"]))
        return v if ok else None

    def put(self, what: str, episodes: list[dict], value, paths: dict | None = None) -> None:
        """Add one score (and its trajectories); runs sharing the base checkpoint merge theirs under a lock, so none is lost."""
        self.data[f"{self.sha}|{what}|{_ids_key(episodes)}"] = value
        if paths is not None:
            self.data[f"{self.sha}|paths:{what}|{_ids_key(episodes)}"] = paths
        with locked(self.path, "run-continual (evaluation cache)", wait=True):
            try:
                on_disk = read_json(self.path, "evaluation cache") if self.path.is_file() else {}
            except VlnclError:
                on_disk = {}
            self.data = {**(on_disk if isinstance(on_disk, dict) else {}), **self.data}
            atomic_write_json(self.path, self.data)


class Run:
    """Everything one protocol run needs, loaded and checked up front (bad input fails before any training)."""

    def __init__(self, method: str, split: str, inp, base_checkpoint: str | Path, cfg: ContinualConfig,
                 seed: int = 0, params: dict | None = None, device: str = "cpu", observations: str = "store",
                 stream: str = "houses", stream_inputs: dict | None = None, budget: dict | None = None):
        from ..agent.pipeline import build_env, input_identity
        from ..agent.rollout import Batcher, LossWeights
        from ..agent.trainer import check_features, load_checkpoint, load_navigator
        from ..data.r2r import expand_instructions, load_episodes
        from ..data.tokenizer import Tokenizer
        from ..metrics import Geodesic

        self.strategy_cls = get_strategy(method)
        if split not in SPLITS:
            raise VlnclError(f"unknown domain split {split!r}; known: {', '.join(SPLITS)}")
        self.method, self.split, self.seed, self.cfg, self.inp = method, split, seed, cfg, inp
        self.params = dict(params or {})
        self.budget = dict(budget or {})  # the budget fields this run (a control) changes; cfg holds their values
        self.base = Path(base_checkpoint)
        state = load_checkpoint(self.base)
        self.model = load_navigator(self.base, state, device)
        self.mcfg = self.model.cfg
        self.max_actions = int(state.get("train_config", {}).get("max_actions", 15))
        self.observations = observations
        from .streams import ConditionedGraphs, ConditionedObservations, check_stream, stream_domains

        self.stream = stream
        self.conditions = check_stream(stream, sorted(stream_inputs or {}, key=list(stream_inputs or {}).index))
        self.env = build_env(inp, observations, self.max_actions)
        check_features(self.base, state, self.env.obs)
        if stream != "houses":  # every condition's features, each checked against the checkpoint's record
            from ..agent.env import NavEnv

            providers = {"default": self.env.obs}
            for c in self.conditions:
                providers[c] = build_env(stream_inputs[c], observations, self.max_actions).obs
                check_features(self.base, state, providers[c])
            self.env = NavEnv(ConditionedGraphs(self.env.graphs), ConditionedObservations(providers), self.max_actions)
        from ..data.episodes import check_episode_version

        check_episode_version(self.base, state, inp.data)
        self.tok = Tokenizer.load(inp.data / "vocab.txt", max_length=self.mcfg.max_text)
        if len(self.tok) != self.mcfg.vocab_size:
            raise VlnclError(f"{self.base}: made for a vocabulary of {self.mcfg.vocab_size} words, "
                             f"but {inp.data / 'vocab.txt'} has {len(self.tok)}; use the episodes it was trained with")
        from ..agent.pipeline import check_vocabulary

        check_vocabulary(self.base, inp.data)
        if self.env.obs.dim and self.env.obs.dim != self.mcfg.feat_dim:
            raise VlnclError(f"{self.base}: made for {self.mcfg.feat_dim}-d image features, "
                             f"but {inp.features} holds {self.env.obs.dim}-d ones")
        path = inp.data / f"R2R_{SPLITS[split]}.json"
        eps = load_episodes(path, self.env.graphs)
        if not eps:
            raise VlnclError(f"{path}: no episodes, so split {split} has no task domains")
        # A scene with a single path cannot be split into an adaptation stream and held-out episodes; such
        # domains are left out of the stream with a warning and listed in results.json (skipped_domains).
        per_scan = Counter(e["scan"] for e in eps)
        self.skipped = sorted(sc for sc, n in per_scan.items() if n < 2)
        if self.skipped:
            log.warning("%s: leaving out domain(s) %s: a domain needs at least 2 episodes (adaptation and held-out)",
                        path, ", ".join(self.skipped))
            eps = [e for e in eps if e["scan"] not in self.skipped]
            if not eps:
                raise VlnclError(f"{path}: every domain has a single episode; a domain needs at least 2 (adaptation and held-out)")
        doms = stream_domains(stream, eps, self.conditions, cfg.data_seed, cfg.adapt_ratio)
        order = np.random.default_rng([seed, 11]).permutation(len(doms))
        self.domains = [doms[i] for i in order]
        for d in self.domains:
            if not d.adapt or not d.held_out:
                raise VlnclError(f"{path}: domain {d.scan} has an empty adaptation stream or held-out part")
        test_file = inp.data / "R2R_test_unseen.json"
        # Genuine R2R ships test_unseen without paths, so a data folder may lack it: then Table 2 is skipped.
        self.test = load_episodes(test_file, self.env.graphs, allow_empty=True) if test_file.is_file() else []
        items = [t for d in self.domains for t in expand_instructions(d.adapt)]
        scans = sorted({e["scan"] for d in self.domains for e in d.adapt + d.held_out} | {e["scan"] for e in self.test})
        self.dists = {s: Geodesic(self.env.graphs[s]) for s in scans}
        self.batcher = Batcher(self.env, self.mcfg.feat_dim, device)
        self.ctx = Context(self.model, self.env, self.batcher, self.tok, self.dists, LossWeights(), cfg,
                           self.domains, {t["instr_id"]: t for t in items})
        self.strategy = self.strategy_cls(self.ctx, self.params)
        self.cache = EvalCache(self.base)
        # The data and features by content, not path: a moved work folder resumes and reuses its runs.
        self.identity = input_identity(inp, (f"R2R_{SPLITS[split]}.json", "R2R_test_unseen.json"),
                                       obs=self.env.obs.providers["default"] if stream != "houses" else self.env.obs)

    def fingerprint(self) -> dict:
        """What makes two runs the same run (a resumed run must match it)."""
        cfg = {k: v for k, v in asdict(self.cfg).items()
               if not (k in LATER_FIELDS and v == getattr(ContinualConfig, k))}
        return {"method": self.method, "split": self.split, "seed": self.seed, "config": cfg,
                "params": self.strategy.resolved_params(), "base_checkpoint_sha256": self.cache.sha,
                "data": self.identity["data"], "features": self.identity["features"],
                "domains": [d.scan for d in self.domains],
                **({"budget": self.budget} if self.budget else {}),
                **({"strategy_version": self.strategy_cls.version} if self.strategy_cls.version > 1 else {}),
                **({"stream": self.stream, "conditions": self._condition_versions()} if self.stream != "houses" else {})}

    def _condition_versions(self) -> dict:
        from ..sim.conditions import get_condition

        return {c: get_condition(c).version for c in self.conditions}

    def same_run(self, saved: dict) -> bool:
        """Whether a saved fingerprint is this run's (one from before content identities matches by paths)."""
        fp = self.fingerprint()
        if saved == fp:
            return True
        if isinstance(saved, dict) and isinstance(saved.get("data"), str) and isinstance(saved.get("features"), str):
            legacy = {**fp, "data": str(self.inp.data), "features": str(self.inp.features)}
            return {**saved, "data": Path(saved["data"]).resolve(), "features": Path(saved["features"]).resolve()} == {
                **legacy, "data": Path(legacy["data"]).resolve(), "features": Path(legacy["features"]).resolve()}
        return False

    # ------------------------------------------------------------------ evaluation
    def _evaluate(self, episodes: list[dict]) -> dict:
        """Greedy evaluation (summary metrics) of the current weights on some episodes."""
        return self._evaluate_paths(episodes)[0]

    def _evaluate_paths(self, episodes: list[dict]) -> tuple[dict, dict]:
        """Greedy evaluation: (summary metrics, the trajectories: ``{"instr_ids": [...], "paths": [[vp, ...], ...]}``)."""
        from ..agent.trainer import evaluate

        m, traj = evaluate(self.model, self.env, self.batcher, self.tok, episodes, batch_size=self.cfg.eval_batch)
        return m, {"instr_ids": [str(t["instr_id"]) for t in traj], "paths": [[s[0] for s in t["trajectory"]] for t in traj]}

    def scored(self, d) -> list[dict]:
        """The held-out paths of domain ``d`` that are scored (all, or the first ``eval_paths``)."""
        return d.held_out[: self.cfg.eval_paths] if self.cfg.eval_paths > 0 else d.held_out

    def evaluate_row(self, base: bool = False) -> tuple[list[dict], list[dict]]:
        """Every domain's scores, and its trajectories (what ``trajectories.json`` keeps for ``vlncl view``)."""
        row, paths = [], []
        for d in self.domains:
            eps = self.scored(d)
            m = self.cache.get(f"domain:{d.scan}", eps) if base else None
            walks = self.cache.get_paths(f"domain:{d.scan}", eps) if m is not None else None
            if m is None or walks is None:
                m, walks = self._evaluate_paths(eps)
                if base:
                    self.cache.put(f"domain:{d.scan}", eps, m, walks)
            row.append(m)
            paths.append(walks)
        return row, paths

    def evaluate_test(self, base: bool) -> dict | None:
        if not self.test:
            return None
        m = self.cache.get("test_unseen", self.test) if base else None
        if m is None:
            m = self._evaluate(self.test)
            if base:
                self.cache.put("test_unseen", self.test, m)
        return m


def _rows_to_matrices(rows: list[list[dict]]) -> dict[str, list[list[float]]]:
    return {k: [[float(m[k]) for m in row] for row in rows] for k in MATRIX_METRICS}


def _save_state(path: Path, run: Run, rows, done: int, log_lines: int, timing: dict, test_before, paths=None) -> None:
    state = {"fingerprint": json.dumps(run.fingerprint(), sort_keys=True), "done": done, "rows": json.dumps(rows),
             **({"paths": json.dumps(paths)} if paths is not None else {}),
             "log_lines": log_lines, "timing": json.dumps(timing), "test_before": json.dumps(test_before),
             "model": {k: v.detach().clone() for k, v in run.model.state_dict().items()},
             "strategy": _split_state(run.strategy.state_dict())}
    buf = io.BytesIO()
    torch.save(state, buf)
    atomic_write_bytes(path, buf.getvalue())


# What a run state holds (written by _save_state), and the type of each field.
STATE_FIELDS = {"fingerprint": str, "done": int, "rows": str, "log_lines": int, "timing": str, "test_before": str,
                "model": dict, "strategy": dict}


def _state_paths(st: dict, done: int, T: int) -> list | None:
    """A state's recorded trajectories (rows of T cells), or None: a state from before they were kept, or damaged
    ones (they only feed ``vlncl view``, so a run goes on without them rather than failing)."""
    try:
        p = json.loads(st["paths"]) if isinstance(st.get("paths"), str) else None
    except json.JSONDecodeError:
        return None
    ok = isinstance(p, list) and len(p) == done + 1 and all(isinstance(r, list) and len(r) == T for r in p)
    return p if ok else None


def _load_state(path: Path) -> dict:
    """A run's ``state.pt``, checked; anything else is one error naming the file (and the field)."""
    try:
        st = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # unpickling errors come in many types
        first = (str(e).strip().splitlines() or [""])[0]
        raise VlnclError(f"{path}: not a readable run state ({type(e).__name__}: {first}); delete it to start over") from e
    if not isinstance(st, dict):
        raise VlnclError(f"{path}: not a run-continual state (got {type(st).__name__}); delete it to start over")
    for k, want in STATE_FIELDS.items():
        if not isinstance(st.get(k), want) or isinstance(st.get(k), bool):
            got = "missing" if k not in st else type(st[k]).__name__
            raise VlnclError(f"{path}: field {k!r} is {got}, expected {want.__name__} (not a run-continual state, or "
                             "a damaged one); delete it to start over")
    for k, want in (("fingerprint", dict), ("rows", list), ("timing", dict), ("test_before", (dict, type(None)))):
        try:
            v = json.loads(st[k])
        except json.JSONDecodeError:
            raise VlnclError(f"{path}: field {k!r} is not valid JSON (a damaged run state); delete it to start over") from None
        if not isinstance(v, want):
            raise VlnclError(f"{path}: field {k!r} holds {type(v).__name__} (a damaged run state); delete it to start over")
    return st


def _check_progress(path: Path, run: Run, rows, done: int, timing, test_before, log_lines: int) -> None:
    """A state's progress must fit the run it belongs to (its fingerprint matched; these are what it carries)."""
    T = len(run.domains)

    def bad(what: str):
        raise VlnclError(f"{path}: {what} (a damaged run state); delete it to start over")

    if not 0 <= done < T:
        bad(f"field 'done' is {done}, expected 0 to {T - 1} domains learned")
    if not isinstance(rows, list) or len(rows) != done + 1:
        bad(f"field 'rows' holds {len(rows) if isinstance(rows, list) else type(rows).__name__} rows, expected {done + 1}")
    if not all(isinstance(row, list) and len(row) == T and all(_valid_scores(m) for m in row) for row in rows):
        bad(f"field 'rows': expected rows of {T} evaluations of finite scores")
    if not (isinstance(timing, dict) and all(isinstance(v, (int, float)) and v >= 0 for v in timing.values())):
        bad("field 'timing': expected an object of seconds")
    if not (test_before is None and not run.test) and not _valid_scores(test_before):
        bad("field 'test_before': expected the base agent's test_unseen scores")
    if not 0 <= log_lines <= done * run.cfg.iterations:
        bad(f"field 'log_lines' is {log_lines}, expected 0 to {done * run.cfg.iterations}")


def _split_state(sd: dict) -> dict:
    """Tensors stay tensors; everything else goes through JSON (weights_only loading accepts both)."""
    out = {}
    for k, v in sd.items():
        if isinstance(v, torch.Tensor) or (isinstance(v, dict) and v and all(isinstance(x, torch.Tensor) for x in v.values())):
            out[k] = v
        else:
            out[k] = {"__json__": json.dumps(v)}
    return out


def _join_state(sd: dict) -> dict:
    return {k: json.loads(v["__json__"]) if isinstance(v, dict) and "__json__" in v else v for k, v in sd.items()}


def is_run_entry(p: Path) -> bool:
    """What a run folder holds: results, state, log, plots, report, and the temporary files of atomic writes."""
    return p.name in ("results.json", "state.pt", "log.jsonl", "trajectories.json", "plots", "report") or (
        p.name.startswith(".") and p.name.endswith((".tmp", ".lock")))


@holds_lock("out", "run-continual")
def run_continual(run: Run, out: str | Path, progress: bool = True, stop_after: int | None = None) -> dict | None:
    """Run (or resume, or just return) the protocol into folder ``out``; returns the results dict.

    Args:
        stop_after: stop after this many domains of this call (to test resuming); returns None then.
    """
    from ..io import refuse_foreign

    from ..io import check_plain_file

    out = Path(out)
    refuse_foreign(out, "run-continual", is_run_entry)
    res_path, state_path, log_path = out / "results.json", out / "state.pt", out / "log.jsonl"
    for p, what in ((res_path, "results file"), (state_path, "run state"), (log_path, "run log")):
        check_plain_file(p, what)
    out.mkdir(parents=True, exist_ok=True)
    fp = run.fingerprint()
    if res_path.is_file() or res_path.is_dir():
        old = read_json(res_path, "results file", {"fingerprint": dict})
        if run.same_run(old["fingerprint"]):
            return check_results(old, res_path)
        raise VlnclError(f"{res_path}: a finished run with other settings ({_fp_diff(old.get('fingerprint', {}), fp)}); "
                         f"choose another --out")
    T = len(run.domains)
    timing = {"train_s": 0.0, "eval_s": 0.0}
    if state_path.is_file():
        st = _load_state(state_path)
        saved = json.loads(st["fingerprint"])
        if not run.same_run(saved):
            raise VlnclError(f"{state_path}: a run with other settings ({_fp_diff(saved, fp)}); choose another --out")
        try:
            run.model.load_state_dict(st["model"])
        except RuntimeError as e:
            raise VlnclError(f"{state_path}: its weights do not fit the base model (a damaged run state); "
                             "delete it to start over") from e
        run.strategy.load_state_dict(_join_state(st["strategy"]))
        rows, done, timing = json.loads(st["rows"]), int(st["done"]), json.loads(st["timing"])
        paths = _state_paths(st, done, len(run.domains))
        test_before = json.loads(st["test_before"])
        _check_progress(state_path, run, rows, done, timing, test_before, st["log_lines"])
        lines = read_lines(log_path, "run log")[: st["log_lines"]]
        atomic_write_text(log_path, "".join(line + "\n" for line in lines))
        log_lines = len(lines)
    else:
        t = time.perf_counter()
        # The base agent's scores: row 0 and test_unseen before, both taken before any training.
        row, walks = run.evaluate_row(base=True)
        rows, paths, done, log_lines = [row], [walks], 0, 0
        test_before = run.evaluate_test(base=True)
        timing["eval_s"] += time.perf_counter() - t
        log_path.write_text("")
        _save_state(state_path, run, rows, 0, 0, timing, test_before, paths)
    from tqdm import tqdm

    bar = tqdm(total=T * run.cfg.iterations, initial=done * run.cfg.iterations, desc=f"{run.method} {run.split}",
               disable=not progress)
    ran = 0
    for j in range(done, T):
        t0 = time.perf_counter()
        torch.manual_seed(int(np.random.default_rng([run.seed, 100, j]).integers(2**31)))
        run.strategy.before_domain(j, np.random.default_rng([run.seed, 100, j]))
        with open(log_path, "a") as logf:
            for it in range(run.cfg.iterations):
                rng = np.random.default_rng([run.seed, 101, j, it])
                gen = torch.Generator().manual_seed(int(rng.integers(2**31)))
                torch.manual_seed(int(rng.integers(2**31)))  # dropout draws from the global RNG
                new = run.strategy.draw(j, rng)
                logs = run.strategy.step(j, new, rng, gen)
                logf.write(json.dumps({"domain": j, "scan": run.domains[j].scan, "iter": it,
                                       **{k: round(float(v), 6) for k, v in logs.items()}}) + "\n")
                log_lines += 1
                bar.set_postfix(domain=f"{j + 1}/{T}", loss=f"{logs.get('il', logs.get('rl', 0.0)):.3f}")
                bar.update()
            torch.manual_seed(int(np.random.default_rng([run.seed, 102, j]).integers(2**31)))
            run.strategy.after_domain(j, np.random.default_rng([run.seed, 102, j]))
        t1 = time.perf_counter()
        row, walks = run.evaluate_row()
        rows.append(row)
        if paths is not None:
            paths.append(walks)
        timing["train_s"] += t1 - t0
        timing["eval_s"] += time.perf_counter() - t1
        _save_state(state_path, run, rows, j + 1, log_lines, timing, test_before, paths)
        ran += 1
        if stop_after is not None and ran >= stop_after and j + 1 < T:
            bar.close()
            return None
    bar.close()
    t = time.perf_counter()
    test_after = run.evaluate_test(base=False)
    timing["eval_s"] += time.perf_counter() - t
    results = build_results(run, rows, test_before, test_after, timing)
    if paths is not None:  # before results.json, which says the run is finished
        atomic_write_json(out / "trajectories.json", {"domains": [d.scan for d in run.domains], "rows": paths})
    atomic_write_json(res_path, results)  # the command draws the plots from it (vlncl.report.ensure_run_plots)
    return results


def build_results(run: Run, rows, test_before: dict, test_after: dict, timing: dict) -> dict:
    from ..metrics import continual_metrics, seen_transfer, unseen_transfer

    mats = _rows_to_matrices(rows)
    metrics = continual_metrics(mats, PART[run.split])
    metrics["by_metric"] = {k: {"st": seen_transfer(mats[k]), "ut": unseen_transfer(mats[k])} for k in ("sr", "osr", "spl", "ne")}
    offline = run.strategy_cls.offline
    if offline:  # one i.i.d. run over every domain: its rows are stages of it, not domains learned in turn
        for k in SEQUENTIAL_METRICS:
            metrics[k] = None
        metrics["by_metric"] = {k: {"st": None, "ut": None} for k in metrics["by_metric"]}
        metrics["max_min"] = {k: (v if k.startswith("init") else None) for k, v in metrics["max_min"].items()}
    res = {
        "schema_version": SCHEMA_VERSION,
        "method": run.method,
        "split": run.split,
        "part": PART[run.split],
        "seed": run.seed,
        "domains": [d.scan for d in run.domains],
        "held_out_episodes": [len(run.scored(d)) for d in run.domains],
        "adapt_episodes": [len(d.adapt) for d in run.domains],
        "skipped_domains": run.skipped,
        "stream": run.stream,
        "conditions": run.conditions,
        **({"offline": True} if offline else {}),
        **({"budget": run.budget} if run.budget else {}),
        **{f"{k}_matrix": v for k, v in mats.items()},
        "metrics": metrics,
        "test_unseen": {"before": test_before, "after": test_after},
        "config": {**asdict(run.cfg), "params": run.strategy.resolved_params(), "base_checkpoint": str(run.base),
                   "max_actions": run.max_actions, "observations": run.observations,
                   "optimizer": "SGD (per-element learned alpha for lamaml / dual-sr)"},
        "fingerprint": run.fingerprint(),
        "timing": {k: round(v, 2) for k, v in timing.items()},
    }
    return _finite(json.loads(json.dumps(res)))


def _finite(x):
    """NaN (e.g. ST of a one-domain stream) becomes null, so results.json is strict JSON."""
    if isinstance(x, float):
        return None if x != x else x
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_finite(v) for v in x]
    return x


def _fp_diff(a: dict, b: dict) -> str:
    keys = sorted(set(a) | set(b))
    diff = [k for k in keys if a.get(k) != b.get(k)]
    return "differs in " + ", ".join(diff) if diff else "unreadable"
