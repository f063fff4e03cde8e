"""The ``vlncl`` command line: thin sub-commands over the package's modules.

An expected mistake (:class:`~vlncl.errors.VlnclError`) is printed as one line,
``vlncl: error: ...``, with exit status 2 and no traceback.
"""

from __future__ import annotations

import argparse
import logging
import math
import os
import sys
from pathlib import Path

from .errors import VlnclError
from .io import check_out_dir, check_out_file, check_own_file, is_png
from .values import count, real

DEFAULT_WORKDIR = "vlncl-work"


def _add_common(p: argparse.ArgumentParser, preset: bool = False) -> None:
    p.add_argument("--workdir", default=DEFAULT_WORKDIR, help="where caches and outputs go (default: ./vlncl-work)")
    if preset:
        p.add_argument("--preset", default="default", choices=["tiny", "default", "paper"],
                       help="sizes and budgets: tiny (tests, minutes on a CPU), default (CPU benchmark), paper (GPU)")
    _add_verbosity(p)


def _add_verbosity(p: argparse.ArgumentParser) -> None:
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bars or info logs")
    p.add_argument("-v", "--verbose", action="store_true",
                   help="on an error, also print what the library underneath said (torch, h5py, MuJoCo, json)")


def _add_compute(p: argparse.ArgumentParser, what: str = "the model") -> None:
    """--device and --threads, for the long commands."""
    p.add_argument("--device", default="auto", help=f"torch device for {what}: cpu, cuda, cuda:N, or auto "
                   "(cuda when torch sees one, else cpu; the default)")
    p.add_argument("--threads", type=count(0), default=0, help="torch threads in this process (default 0: torch's "
                   "default, one per core; on 2 cores, 2 threads train 1.21x faster than 1)")


def _compute(a: argparse.Namespace) -> str:
    """Apply --threads and resolve --device (an unusable device is an error naming what torch sees)."""
    import torch

    if a.threads:
        torch.set_num_threads(a.threads)
    dev = a.device
    if dev == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    try:
        d = torch.device(dev)
    except RuntimeError:
        raise VlnclError(f"--device {dev!r}: expected cpu, cuda, cuda:N or auto") from None
    if d.type not in ("cpu", "cuda"):
        raise VlnclError(f"--device {dev!r}: expected cpu, cuda, cuda:N or auto")
    if d.type == "cuda" and getattr(a, "executor", "local") == "ray":
        return str(d)  # the GPUs are the Ray workers': the cluster's resources are checked when tasks are sent
    if d.type == "cuda":
        n = torch.cuda.device_count() if torch.cuda.is_available() else 0
        if n == 0:
            raise VlnclError(f"--device {dev}: torch {torch.__version__} sees no CUDA device; use --device cpu")
        if d.index is not None and d.index >= n:
            raise VlnclError(f"--device {dev}: torch sees {n} CUDA device(s) (cuda:0..cuda:{n - 1})")
    return str(d)


def _add_executor(p: argparse.ArgumentParser, what: str) -> None:
    """--executor and the Ray options (README 'Running on Ray')."""
    g = p.add_argument_group("where the work runs (README 'Running on Ray')")
    from .executor import EXECUTORS

    g.add_argument("--executor", default="local", choices=EXECUTORS,
                   help=f"local: in this process, as always (the default); ray: {what} (pip install 'vlncl[ray]')")
    g.add_argument("--ray-address", metavar="ADDR", help="join a running Ray cluster: auto, HOST:PORT of its head, or "
                   "ray://HOST:PORT (default: start a local Ray with this machine's CPUs, stopped at the end)")
    g.add_argument("--ray-timeout", type=real(0.0, 3600.0, low_open=True), default=30.0,
                   help="seconds --ray-address may take to answer before it is an error (default 30)")
    g.add_argument("--retries", type=count(0, 100), default=3,
                   help="how often Ray reruns a task whose worker died; it resumes from what it wrote (default 3)")


def _check_executor(a: argparse.Namespace, ray_only: tuple[str, ...] = ()) -> None:
    """Ray options need --executor ray; with it, Ray must be importable (else: how to install it)."""
    if a.executor != "ray":
        given = [f"--{k.replace('_', '-')}" for k in ("ray_address", *ray_only) if getattr(a, k, None) is not None]
        if given:
            raise VlnclError(f"{', '.join(given)}: only with --executor ray")
        return
    from .executor import check_reachable, require_ray, resolve_address

    require_ray()
    if a.ray_address:  # an address that does not answer fails now, before anything is built
        check_reachable(resolve_address(a.ray_address), a.ray_timeout, a.ray_address)


def _add_condition(p: argparse.ArgumentParser, default: str | None = "default") -> None:
    from .sim.conditions import CONDITIONS

    p.add_argument("--condition", default=default, metavar="NAME",
                   help="appearance condition the renderer applies: " + ", ".join(CONDITIONS) + (
                       " (default: default, the scene as built" if default else
                       " (default: the --features store's, else default, the scene as built") +
                   "; see README 'Appearance conditions')")


def _check_condition(a: argparse.Namespace) -> None:
    """An unknown --condition is an error listing the known ones, before anything is built."""
    if getattr(a, "condition", None) is not None:
        from .sim.conditions import get_condition

        get_condition(a.condition)


def _add_input_paths(p: argparse.ArgumentParser) -> None:
    """Scenes, features and episodes; each defaults to the preset's, built if missing."""
    p.add_argument("--scenes", help="scene-set folder (default: the preset's)")
    p.add_argument("--features", help="feature store (default: WORKDIR/features/..., rendered if missing)")
    p.add_argument("--data", help="episode folder (default: WORKDIR/data/..., made if missing)")
    _add_condition(p, default=None)


def _add_agent_inputs(p: argparse.ArgumentParser) -> None:
    """The inputs train-base and evaluate share."""
    _add_input_paths(p)
    p.add_argument("--seed", type=count(0), default=0, help="seed (training; and the default episode folder's)")
    p.add_argument("--observations", default="store", choices=["store", "live"], help="features from the store or rendered live")


def default_scene_dir(workdir: str | Path, set_name: str, seed: int | None) -> Path:
    """Where a scene set builds when no --out is given: keyed by the set's version and seed."""
    from .scenes import get_set

    s = get_set(set_name)
    return Path(workdir) / "scenes" / f"{s.version}-seed{s.seed if seed is None else seed}"


def cmd_build_scenes(a: argparse.Namespace) -> int:
    from .scenes import build_from_mesh, build_set, get_set

    if a.from_mesh:
        if a.set:
            raise VlnclError("give either --set or --from-mesh, not both")
        if not a.scene_id:
            raise VlnclError("--from-mesh needs --scene-id ID")
        out = check_out_dir(a.out or Path(a.workdir) / "scenes" / "custom")
        d = build_from_mesh(a.from_mesh, a.scene_id, out, up=a.up, scale=a.scale, seed=a.seed or 0)
        print(f"wrote {d}")
        return 0
    given = [f for f, v, default in (("--scene-id", a.scene_id, None), ("--up", a.up, "z"), ("--scale", a.scale, 1.0))
             if v != default]
    if given:  # they shape a mesh's scene; a procedural set would silently ignore them
        raise VlnclError(f"{', '.join(given)}: only with --from-mesh (a procedural set is built as its version says)")
    name = a.set or "default"
    get_set(name)  # fail early on an unknown name
    out = check_out_dir(a.out) if a.out else default_scene_dir(a.workdir, name, a.seed)
    workers = a.workers if a.workers else 1
    build_set(name, out, seed=a.seed, workers=workers, progress=not a.quiet)
    n = len((out / "scenes.txt").read_text().split())
    print(f"wrote {n} scenes to {out}")
    return 0


def _trajectory_and_reference(traj_file: str, instr_id: str, data_dir: str | None):
    """(agent path, reference path or None, instruction text or None) of one instruction id."""
    from .io import check_shape, read_json

    obj = read_json(traj_file, "trajectory file")
    # An evaluate output ({"trajectories": [...]}) or an R2R submission file ([...]): [{instr_id, trajectory}]
    # with each step [viewpoint, heading, elevation].
    items = check_shape(obj["trajectories"] if isinstance(obj, dict) and "trajectories" in obj else obj,
                        [{"instr_id": (str, int), "trajectory": [list]}], traj_file,
                        "trajectories" if isinstance(obj, dict) else "")
    match = [t for t in items if str(t["instr_id"]) == instr_id]
    if not match:
        raise VlnclError(f"{traj_file}: no trajectory with instr_id {instr_id!r}")
    steps = match[0]["trajectory"]
    for k, step in enumerate(steps):
        if not step or not isinstance(step[0], str):
            raise VlnclError(f"{traj_file}: instr_id {instr_id}: trajectory[{k}]: expected [viewpoint id, heading, "
                             f"elevation], got {step!r}")
    path = [step[0] for step in steps]
    ref, text = None, None
    if data_dir:
        pid, _, k = instr_id.rpartition("_")
        for sp in ("train", "val_seen", "val_unseen", "test_unseen"):
            p = Path(data_dir) / f"R2R_{sp}.json"
            if p.is_file():
                from .data.r2r import EPISODE_SHAPE

                for e in read_json(p, "episode file", [EPISODE_SHAPE]):
                    if str(e["path_id"]) == pid:
                        ref, text = e["path"], e["instructions"][int(k)]
    return path, ref, text


def cmd_show_scene(a: argparse.Namespace) -> int:
    from .scenes import draw_map, scene_dir

    check_own_file(a.out, "show-scene", is_png)
    d = scene_dir(a.scenes, a.scene)
    traj = None
    if a.trajectory:
        if not a.instr_id:
            raise VlnclError("--trajectory needs --instr-id ID (an R2R instruction id such as 12_0)")
        traj = _trajectory_and_reference(a.trajectory, a.instr_id, a.data)
    draw_map(d, a.out, trajectory=traj)
    print(f"wrote {a.out}")
    return 0


def cmd_render_panorama(a: argparse.Namespace) -> int:
    import cv2
    import numpy as np

    from .io import atomic_write_bytes
    from .scenes import read_scene, scene_dir
    from .sim.panorama import depth_to_rgb, labelled_grid
    from .sim.render import PanoramaRenderer

    check_own_file(a.out, "render-panorama", is_png)
    d = scene_dir(a.scenes, a.scene)
    vps = read_scene(d)["viewpoints"]
    if a.viewpoint:
        match = [v for v in vps if v["id"] == a.viewpoint]
        if not match:
            raise VlnclError(f"unknown viewpoint {a.viewpoint!r} in scene {a.scene}; e.g. {', '.join(v['id'] for v in vps[:3])}")
        vp = match[0]
    else:
        vp = next((v for v in vps if "door" not in v), vps[0])
    with PanoramaRenderer(d / "scene.xml", a.resolution, a.vfov, depth=a.depth, condition=a.condition) as r:
        rgb, depth = r.render_panorama(vp["position"])
    img = labelled_grid(rgb)
    if depth is not None:
        img = np.concatenate([img, labelled_grid(depth_to_rgb(depth))], axis=0)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    atomic_write_bytes(a.out, buf.tobytes())
    print(f"wrote {a.out} (viewpoint {vp['id']} in {vp.get('room')}, condition {a.condition})")
    return 0


def cmd_render_features(a: argparse.Namespace) -> int:
    _check_executor(a, ("task_viewpoints",))
    if a.executor == "ray" and a.shard:
        raise VlnclError("--shard: with --executor ray the viewpoints are sharded into Ray tasks for you "
                         "(--task-viewpoints sets their size)")
    device = _compute(a)  # a bad --device fails before anything is built
    from .features.extract import parse_shard
    from .sim.conditions import get_condition

    parse_shard(a.shard)  # so does a bad --shard
    cond = get_condition(a.condition)  # and an unknown --condition
    if cond.vfov is not None and a.vfov is not None and a.vfov != cond.vfov:
        raise VlnclError(f"--vfov {a.vfov:g}: condition {cond.name} sets the field of view to {cond.vfov:g} degrees; "
                         "leave --vfov out")
    if a.out:
        check_out_file(a.out)
    with _executor_session(a) as session:  # joined (or started) before anything is built
        return _render_features(a, cond, device, session)


def _render_features(a, cond, device, session) -> int:
    import json

    from .config import features_path, get_preset, scenes_for
    from .features.encoders import Encoder
    from .features.extract import render_features

    preset = get_preset(a.preset)
    scenes = Path(a.scenes) if a.scenes else scenes_for(preset, a.workdir, progress=not a.quiet)
    res = a.resolution or preset.resolution
    vfov = cond.vfov or a.vfov or preset.vfov
    if a.out:
        out = Path(a.out)
    else:
        from .features.extract import list_jobs

        out = features_path(a.workdir, list_jobs(scenes)[1], a.encoder, res, vfov, cond.name)
    enc = Encoder(a.encoder, backend=a.encoder_backend, device=device)
    if session is not None:
        from .features.distributed import TASK_VIEWPOINTS, render_features_ray

        summary = render_features_ray(session, scenes, out, enc, resolution=res, vfov=vfov, condition=cond.name,
                                      task_viewpoints=a.task_viewpoints or TASK_VIEWPOINTS, retries=a.retries, progress=not a.quiet)
    else:
        summary = render_features(scenes, out, enc, resolution=res, vfov=vfov, workers=a.workers, shard=a.shard,
                                  progress=not a.quiet, condition=cond.name)
    print(json.dumps(summary))
    return 0


def cmd_merge_features(a: argparse.Namespace) -> int:
    from .features.store import merge_stores

    check_out_file(a.out)
    print(f"wrote {merge_stores(a.out, a.inputs)}")
    return 0


def cmd_make_episodes(a: argparse.Namespace) -> int:
    from .config import SIZE_TAGS, data_path, get_preset, scenes_for
    from .data.episodes import EpisodeConfig, make_episodes

    preset = get_preset(a.preset)
    if a.out:
        check_out_dir(a.out)
    scenes = Path(a.scenes) if a.scenes else scenes_for(preset, a.workdir, progress=not a.quiet)
    cfg = EpisodeConfig.for_preset(a.preset, seed=a.seed)
    sizes = {}  # the path counts that are not the preset's: they name the default folder
    for name in SIZE_TAGS:
        if getattr(a, name) is not None:
            if getattr(a, name) != getattr(cfg, name):
                sizes[name] = getattr(a, name)
            setattr(cfg, name, getattr(a, name))
    if a.episode_version is not None:
        cfg.version = a.episode_version
    if a.train_instructions is not None:
        cfg.train_instructions_per_path = a.train_instructions
    out = Path(a.out) if a.out else data_path(a.workdir, Path(scenes).name, a.preset, a.seed, cfg.version,
                                              cfg.train_instructions_per_path, sizes)
    make_episodes(scenes, out, cfg, progress=not a.quiet)
    print(f"wrote {out}")
    return 0


def cmd_dataset_stats(a: argparse.Namespace) -> int:
    from .data.stats import compare_language, dataset_stats, draw_histograms, format_compare, format_stats

    out = check_own_file(a.out if a.out else Path(a.data) / "stats.png", "dataset-stats", is_png)
    st = dataset_stats(a.data)
    cmp = compare_language(a.data, a.compare) if a.compare else None
    print(format_stats(st))
    if cmp is not None:
        print()
        print(format_compare(cmp))
    draw_histograms(st, out, cmp)
    print(f"histograms: {out}")
    return 0


def cmd_train_base(a: argparse.Namespace) -> int:
    import json

    from .agent.pipeline import base_checkpoint_path, check_settings, prepare, train_base
    from .agent.trainer import rank0_first

    sets = _parse_sets(a.set)
    check_settings(a.preset, sets, a.frame)  # a bad --set fails before anything is built
    device = _compute(a)
    _check_condition(a)
    out = check_out_file(a.out) if a.out else base_checkpoint_path(a.workdir, a.preset, a.seed, a.blind)
    from .agent.trainer import read_log

    read_log(out.with_suffix(".jsonl"))  # a foreign log beside the checkpoint is refused before anything is written
    if out.is_file():  # a checkpoint to resume: one that is not (a foreign file) fails before anything is built
        from .agent.trainer import load_checkpoint

        load_checkpoint(out)
    from .agent.launch import cpu_count, default_procs, run_ranks

    procs = a.procs or default_procs(device, a.preset, a.threads)
    if procs > 1 and (os.environ.get("WORLD_SIZE") or device != "cpu"):
        raise VlnclError(f"--procs {procs}: CPU training only, and not under torchrun (which starts the ranks itself)")
    inp = rank0_first(lambda: prepare(a.preset, a.workdir, a.scenes, a.features, a.data, seed=a.seed,
                                      progress=not a.quiet, need_features=a.observations == "store",
                                      condition=a.condition), device)
    if procs > 1:  # the inputs are built: the ranks find them and train
        return run_ranks(a.argv, procs, a.threads or max(1, cpu_count() // procs))
    r = train_base(inp, a.preset, out, seed=a.seed, blind=a.blind, iterations=a.iterations,
                   observations=a.observations, progress=not a.quiet, frame=a.frame, sets=sets, device=device)
    if os.environ.get("RANK", "0") == "0":  # under torchrun or --procs, rank 0 speaks for the run
        print(json.dumps({"checkpoint": str(out), "iterations": r["iterations"], "seconds": r["seconds"], "eval": r["eval"]}, indent=1))
    return 0


def cmd_evaluate(a: argparse.Namespace) -> int:
    import json

    from .agent.pipeline import build_env, check_vocabulary, prepare, write_json
    from .agent.rollout import Batcher
    from .agent.trainer import check_features, evaluate, load_checkpoint, load_navigator
    from .data.r2r import load_episodes
    from .data.tokenizer import Tokenizer

    device = _compute(a)
    _check_condition(a)
    check_own_file(a.out, "evaluate", _is_evaluation)
    state = load_checkpoint(a.checkpoint) if a.checkpoint != "random" else None  # fails before anything is built
    inp = prepare(a.preset, a.workdir, a.scenes, a.features, a.data, seed=a.seed, progress=not a.quiet,
                  need_features=a.observations == "store", condition=a.condition)
    if a.checkpoint == "random":
        from .agent.baselines import evaluate_random
        from .data.r2r import Graphs

        graphs = Graphs(inp.scenes)
        metrics, traj = evaluate_random(graphs, load_episodes(inp.data / f"R2R_{a.split}.json", graphs), seed=a.seed)
        write_json(Path(a.out), {"split": a.split, "checkpoint": "random", "metrics": metrics, "trajectories": traj})
        print(json.dumps(metrics, indent=1))
        return 0
    model = load_navigator(a.checkpoint, state, device)
    mcfg = model.cfg
    env = build_env(inp, a.observations, state.get("train_config", {}).get("max_actions", 15))
    check_features(a.checkpoint, state, env.obs)
    from .data.episodes import check_episode_version

    check_episode_version(a.checkpoint, state, inp.data)
    tok = Tokenizer.load(inp.data / "vocab.txt", max_length=mcfg.max_text)
    if len(tok) != mcfg.vocab_size:
        raise VlnclError(f"{a.checkpoint}: vocabulary of {mcfg.vocab_size} words, but {inp.data}/vocab.txt has {len(tok)}")
    check_vocabulary(a.checkpoint, inp.data)
    eps = load_episodes(inp.data / f"R2R_{a.split}.json", env.graphs)
    decisions: dict = {}
    try:
        metrics, traj = evaluate(model, env, Batcher(env, mcfg.feat_dim, device), tok, eps,
                                 blind=state.get("train_config", {}).get("blind", False), decisions=decisions)
    finally:
        env.obs.close()  # live observations write what they rendered through to the store
    out = Path(a.out)
    write_json(out, {"split": a.split, "checkpoint": str(a.checkpoint), "observations": a.observations,
                     "condition": inp.condition,
                     "metrics": metrics, "trajectories": traj, "decisions": decisions})
    print(json.dumps(metrics, indent=1))
    return 0


def _is_evaluation(p: Path) -> bool:
    """Whether a file is an evaluate output (which a rerun may replace)."""
    from .io import read_json

    obj = read_json(p, "evaluation file")
    return isinstance(obj, dict) and {"split", "checkpoint", "metrics", "trajectories"} <= set(obj)


def _parse_sets(pairs: list[str]) -> dict:
    """``--set key=value`` pairs (strategy parameters, train-base settings); values are JSON (numbers, true/false, strings)."""
    import json

    out = {}
    for p in pairs or []:
        if "=" not in p:
            raise VlnclError(f"--set {p!r}: expected key=value, e.g. --set beta=0.3")
        k, v = p.split("=", 1)
        if not k.strip():
            raise VlnclError(f"--set {p!r}: expected key=value with a key, e.g. --set beta=0.3")
        if k.strip() in out:  # two values for one key: neither silently wins
            raise VlnclError(f"--set {k.strip()}: given twice; give each setting once")
        try:
            val = json.loads(v, parse_constant=lambda c: float(c))  # NaN and Infinity parse, to be refused below
        except json.JSONDecodeError:
            val = v
        if isinstance(val, float) and not math.isfinite(val):
            raise VlnclError(f"--set {p!r}: expected a finite number")
        if isinstance(val, (list, dict)) or val is None:
            raise VlnclError(f"--set {p!r}: expected a number, true/false or a word")
        out[k.strip()] = val
    return out


def _params_by_method(methods: list[str], params: dict) -> dict[str, dict]:
    """The --set parameters each method gets.

    With one method all of them go to it (an unknown key is its error, naming its parameters); with
    several, each method gets the keys it has, and a key no chosen method has is an error.
    """
    from .continual import get_strategy
    from .continual.base import check_choice
    from .values import check_setting

    classes = {m: get_strategy(m) for m in methods}
    for k, v in params.items():  # type, range and finiteness, before anything is built
        for m, c in classes.items():
            if k in c.defaults:
                check_setting(k, v, c.defaults[k], f"--set (method {m})")
                check_choice(c, k, v, f"--set (method {m})")
    if len(methods) == 1:
        c = classes[methods[0]]
        unknown = sorted(set(params) - set(c.defaults))
        if unknown:
            raise VlnclError(f"strategy {methods[0]!r} has no parameter {', '.join(unknown)} "
                             f"(its parameters: {', '.join(sorted(c.defaults)) or 'none'})")
        return {methods[0]: params}
    orphan = [k for k in params if not any(k in c.defaults for c in classes.values())]
    if orphan:
        raise VlnclError(f"--set {', '.join(orphan)}: no chosen method has such a parameter")
    return {m: {k: v for k, v in params.items() if k in c.defaults and k not in c.fixed} for m, c in classes.items()}


def cmd_run_continual(a: argparse.Namespace) -> int:
    from dataclasses import replace

    from .continual import PRESET_CONTINUAL, available, get_strategy

    methods = available() if a.methods == "all" else [m.strip() for m in (a.methods or a.method).split(",") if m.strip()]
    if not methods:
        raise VlnclError(f"--methods {a.methods!r}: name at least one method (or 'all'); known: {', '.join(available())}")
    twice = sorted({m for m in methods if methods.count(m) > 1})
    if twice:
        raise VlnclError(f"--methods: {', '.join(twice)} named twice; each method runs once per seed")
    for m in methods:
        get_strategy(m)  # an unknown name fails before anything is built
    sets = _parse_sets(a.set)
    budget_sets = {k[len("budget."):]: v for k, v in sets.items() if k.startswith("budget.")}
    params = _params_by_method(methods, {k: v for k, v in sets.items() if not k.startswith("budget.")})
    seeds = list(range(a.seed, a.seed + a.seeds))
    if a.seeds < 1:
        raise VlnclError(f"--seeds must be >= 1, got {a.seeds}")
    cfg = PRESET_CONTINUAL[a.preset]
    if a.iterations:
        if "iterations" in budget_sets:
            raise VlnclError("give either --iterations (every row's budget) or --set budget.iterations (a control's), not both")
        cfg = replace(cfg, iterations=a.iterations)
    from .continual.base import apply_budget

    cfg, budget = apply_budget(cfg, budget_sets)
    if a.eval_paths is not None:
        if a.eval_paths < 0:
            raise VlnclError(f"--eval-paths must be >= 0 (0 = all), got {a.eval_paths}")
        cfg = replace(cfg, eval_paths=a.eval_paths)
    _check_executor(a, ("cpus_per_run", "gpus_per_run"))
    if a.executor == "ray" and a.threads:
        raise VlnclError("--threads: with --executor ray each run's torch threads are --cpus-per-run")
    device = _compute(a)
    _check_condition(a)
    from .continual.streams import check_stream

    conditions = check_stream(a.stream, [c.strip() for c in a.conditions.split(",") if c.strip()] if a.conditions else None)
    single = len(methods) == 1 and len(seeds) == 1
    stream_tag = "" if a.stream == "houses" else f"-{a.stream}"
    from .continual.sweep import run_name

    root = check_out_dir(a.out) if a.out else Path(a.workdir) / "runs" / (
        f"cl-{a.preset}-{a.domains}{stream_tag}-{run_name(methods[0], seeds[0], params[methods[0]], budget)}"
        if single else f"cl-{a.preset}-{a.domains}{stream_tag}")
    from contextlib import nullcontext

    from .continual.protocol import is_run_entry
    from .io import locked, refuse_foreign

    # Checked before anything is built: a run folder holds only runs (one, or <method>-seed<N>/ and report/).
    refuse_foreign(root, "run-continual", is_run_entry if single else lambda p: is_run_entry(p) or (
        p.is_dir() and any(p.name.startswith(f"{m}-") and "-seed" in p.name for m in available())))
    # A folder of several runs is the sweep's while it runs: a second sweep into it is refused at once (one
    # run's folder is locked by the run itself, wherever it runs).
    with nullcontext() if single else locked(root, "run-continual (a sweep)"), _executor_session(a) as session:
        return _run_continual_sweep(a, methods, seeds, params, cfg, device, conditions, single, root, session, budget)


def _executor_session(a: argparse.Namespace):
    """The Ray session of --executor ray (joined or started before anything is built), else nothing."""
    from contextlib import nullcontext

    if a.executor != "ray":
        return nullcontext()
    from .executor import ray_session

    return ray_session(a.ray_address, a.ray_timeout, quiet=a.quiet)


def _run_continual_sweep(a, methods, seeds, params, cfg, device, conditions, single, root, session, budget) -> int:
    import time

    from .agent.pipeline import base_checkpoint_path, base_is_complete, check_same_inputs, prepare, train_base
    from .agent.trainer import load_checkpoint
    from .continual.sweep import RunSpec, run_local, run_ray
    from .report import table_all_metrics, write_report

    if a.base:
        load_checkpoint(a.base)  # a bad base checkpoint fails before anything is built
    t0 = time.perf_counter()
    timings: dict[str, str] = {}
    # Missing feature stores (the default one, the stream's conditions') are rendered on Ray too.
    inp = prepare(a.preset, a.workdir, a.scenes, a.features, a.data, seed=0, progress=not a.quiet, timings=timings,
                  need_features=a.observations == "store", condition=a.condition, session=session)
    base = Path(a.base) if a.base else base_checkpoint_path(a.workdir, a.preset)
    if not a.base:
        check_same_inputs(base, inp)
    t = time.perf_counter()
    if not a.base and not base_is_complete(base, a.preset):
        print(f"no finished base checkpoint at {base}; training it first (vlncl train-base)", file=sys.stderr)
        from .agent.launch import default_procs, run_ranks

        procs = default_procs(device, a.preset, a.threads) if a.observations == "store" else 1
        if procs > 1:  # as train-base would: one process of one thread per core (README 'Speed of the agent')
            argv = ["train-base", "--preset", a.preset, "--workdir", str(a.workdir), "--scenes", str(inp.scenes),
                    "--features", str(inp.features), "--data", str(inp.data), "--out", str(base),
                    *(["-q"] if a.quiet else [])]
            rc = run_ranks(argv, procs, stdout_to_stderr=True)
            if rc != 0:
                err = VlnclError(f"training the base agent {base} failed (exit {rc}; its error is above)")
                err.exit_code = rc
                raise err
        else:
            train_base(inp, a.preset, base, progress=not a.quiet, device=device)
        timings["base agent"] = _took(t)
    else:
        timings["base agent"] = "cached"
    from .agent.pipeline import condition_inputs

    t = time.perf_counter()
    stream_inputs = {c: condition_inputs(inp, c, a.workdir, a.observations, progress=not a.quiet, session=session)
                     for c in conditions}
    if conditions:
        timings["condition features"] = _took(t) if a.observations == "store" else "live"
    from .executor import worker_env

    ray_run = a.executor == "ray"
    specs = [RunSpec(m, sd, a.domains, inp, str(base), cfg, "", params=params[m], device=device,
                     observations=a.observations, stream=a.stream, stream_inputs=stream_inputs,
                     threads=(a.cpus_per_run or 1) if ray_run else 0, env=worker_env(), budget=budget)
             for m in methods for sd in seeds]
    for s in specs:
        s.out = str(root if single else root / s.name)
    t = time.perf_counter()
    if ray_run:
        timings["ray start"] = f"{session.start_s:.1f} s"
        gpus = a.gpus_per_run if a.gpus_per_run is not None else (1.0 if device.startswith("cuda") else 0.0)
        results, failed = run_ray(session, specs, cpus=a.cpus_per_run or 1, gpus=gpus, retries=a.retries,
                                  progress=not a.quiet)
    else:
        results, failed = run_local(specs, progress=not a.quiet)
    timings["continual"] = _took(t)
    report = write_report(results, root / "report", failed=failed) if results else None
    if results:
        print(table_all_metrics(results))
    print(f"\n{len(results)} run(s) in {time.perf_counter() - t0:.0f} s; results: {root}"
          f"{'/results.json' if single else '/<method>-seed<N>/results.json'}")
    if report:
        print(f"report and plots: {report} ({report.parent})")
    print("stage timings: " + ", ".join(f"{k} {v}" for k, v in timings.items()))
    if failed:
        for f in failed:
            print(f"vlncl: error: run {f['run']} ({f['out']}) failed: {_one_line(f['error'])}", file=sys.stderr)
        print(f"vlncl: error: {len(failed)} of {len(specs)} run(s) failed" + (
            "; the report names them" if report else "") + "; the same command again reruns them "
            "(finished runs are kept)", file=sys.stderr)
        return 1
    return 0


def _took(t: float) -> str:
    import time

    from .agent.pipeline import wall_time

    return wall_time(time.perf_counter() - t)


def cmd_report(a: argparse.Namespace) -> int:
    from .report import check_report_out, common_tag, load_results, table_transfer, untag, write_report

    check_report_out(a.out)
    results = load_results(a.runs)
    path = write_report(results, a.out)
    tag = common_tag(results)
    if tag:  # as the report does: the stream said once, not on every row
        print(f"every run: {tag.strip()}")
    print(untag(table_transfer(results), tag))
    print(f"\nreport: {path}")
    return 0


def cmd_view(a: argparse.Namespace) -> int:
    import json

    from .view import build_site

    _check_condition(a)
    summary = build_site(a.sources, a.out, scenes=a.scenes, data=a.data, condition=a.condition,
                         resolution=a.resolution, vfov=a.vfov, limit=a.limit, progress=not a.quiet)
    print(json.dumps(summary))
    if not a.quiet:
        print(f"open {Path(a.out) / 'index.html'} (or: python -m http.server -d {a.out})", file=sys.stderr)
    return 0


def cmd_check_scenes(a: argparse.Namespace) -> int:
    from .scenes import read_scene_ids, scene_dir
    from .scenes.validate import check_scene

    ids = [a.scene] if a.scene else read_scene_ids(a.scenes)
    bad = 0
    for sid in ids:
        problems = check_scene(scene_dir(a.scenes, sid))
        bad += bool(problems)
        print(f"{sid}: {'ok' if not problems else f'{len(problems)} problem(s)'}")
        for p in problems:
            print(f"  - {p}")
    print(f"{len(ids) - bad}/{len(ids)} scenes ok")
    return 1 if bad else 0


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors: ``vlncl: error: ...`` and exit status 2, like every other expected mistake."""

    def error(self, message: str):
        self.exit(2, f"vlncl: error: {self.prog}: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="vlncl", description="Vision-Language Navigation with Continual Learning on rendered scenes.")
    from . import __version__

    p.add_argument("--version", action="version", version=f"vlncl {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    b = sub.add_parser("build-scenes", help="build a procedural scene set, or a scene from your own mesh",
                       description="Build a versioned procedural scene set (--set) or turn a mesh into a scene (--from-mesh).")
    b.add_argument("--set", help="scene set name: tiny (tiny-v2), default (default-v5), tiny-v3, tiny-v4, default-v6 (default-v5 with "
                   "48 more training houses), default-v7 (houses of 8-14 rooms), or an earlier version "
                   "kept buildable: default-v4, default-v3, tiny-v1, default-v2, default-v1 (default: default)")
    b.add_argument("--out", help="output folder (default: WORKDIR/scenes/<version>-seed<N>)")
    b.add_argument("--seed", type=count(0), help="set seed (default: the set's own, 0)")
    b.add_argument("--workers", type=count(0, 64), default=0, help="parallel build processes (default: 1)")
    b.add_argument("--from-mesh", metavar="FILE", help="a mesh trimesh loads (OBJ, GLB, PLY)")
    b.add_argument("--scene-id", help="id of the scene made from --from-mesh")
    b.add_argument("--up", default="z", choices=["z", "y"], help="the mesh's up axis (default: z)")
    b.add_argument("--scale", type=real(0.0, 1000.0, low_open=True), default=1.0, help="multiply mesh coordinates by this to get metres")
    _add_common(b)
    b.set_defaults(func=cmd_build_scenes)

    s = sub.add_parser("show-scene", help="draw a top-down map of a scene",
                       description="Draw rooms, furniture, viewpoints and graph edges of one scene to a PNG.")
    s.add_argument("--scenes", required=True, help="scene-set folder (holds scenes.txt)")
    s.add_argument("--scene", required=True, help="scene id")
    s.add_argument("--out", required=True, help="output PNG")
    s.add_argument("--trajectory", help="an evaluate output (or R2R submission file) to draw an agent's path from")
    s.add_argument("--instr-id", help="which instruction's trajectory to draw (e.g. 12_0)")
    s.add_argument("--data", help="episode folder, to draw the reference path and print the instruction")
    _add_common(s)
    s.set_defaults(func=cmd_show_scene)

    r = sub.add_parser("render-panorama", help="render the 36 views of a viewpoint as a labelled 12 x 3 grid",
                       description="Render the 36 discretized views (12 headings x 3 elevations) of one viewpoint.")
    r.add_argument("--scenes", required=True, help="scene-set folder (holds scenes.txt)")
    r.add_argument("--scene", required=True, help="scene id")
    r.add_argument("--viewpoint", help="viewpoint id (default: the scene's first room viewpoint)")
    r.add_argument("--out", required=True, help="output PNG")
    r.add_argument("--resolution", type=count(8, 1024), default=256, help="pixels per view side (default 256)")
    r.add_argument("--vfov", type=real(1.0, 170.0), default=60.0, help="vertical field of view, degrees (default 60)")
    r.add_argument("--depth", action="store_true", help="add a depth grid below the RGB grid")
    _add_condition(r)
    _add_common(r)
    r.set_defaults(func=cmd_render_panorama)

    f = sub.add_parser("render-features", help="render every viewpoint's 36 views and encode them into an HDF5 store",
                       description="Render the 36 views of every viewpoint and store CNN features, "
                                   "one dataset {scan}_{viewpoint} of shape (36, D) per viewpoint (HAMT/DUET layout). "
                                   "Resumable and crash-safe; --shard splits the work across machines.")
    f.add_argument("--scenes", help="scene-set folder (default: the preset's set, built if missing)")
    f.add_argument("--out", help="output .h5 (default: WORKDIR/features/<set>-<encoder>-v<EV>-rv<RV>-r<R>-fov<V>[-<condition>-cv<CV>].h5, "
                   "EV, RV and CV the encoder, renderer and condition versions)")
    f.add_argument("--resolution", type=count(32, 1024), help="pixels per view side, 32 to 1024 (the CNN downsamples "
                   "32 times; default: the preset's: tiny 64, default 128, paper 224)")
    f.add_argument("--vfov", type=real(1.0, 170.0), help="vertical field of view in degrees (default 60)")
    f.add_argument("--encoder", default="efficientnet-lite0", help="encoder name (default efficientnet-lite0)")
    f.add_argument("--encoder-backend", default="auto", choices=["auto", "torch", "onnxruntime"],
                   help="auto: ONNX Runtime on a CPU, torch on a GPU")
    f.add_argument("--workers", type=count(0, 64), default=2, help="render processes, each with its own GL context (0: render in-process; default 2)")
    f.add_argument("--shard", help="I/N: take every N-th viewpoint starting at I")
    _add_condition(f)
    _add_compute(f, "the encoder")
    _add_executor(f, "shards of viewpoints are Ray tasks; scene files reach workers through Ray's object store")
    f._action_groups[-1].add_argument("--task-viewpoints", type=count(1, 100000),
                                      help="viewpoints of one scene per Ray task (default 32)")
    _add_common(f, preset=True)
    f.set_defaults(func=cmd_render_features)

    m = sub.add_parser("merge-features", help="merge shard stores made with the same settings",
                       description="Merge feature stores made with --shard into one store.")
    m.add_argument("--out", required=True, help="output .h5")
    m.add_argument("inputs", nargs="+", help="shard stores")
    _add_common(m)
    m.set_defaults(func=cmd_merge_features)

    e = sub.add_parser("make-episodes", help="sample R2R-style episodes with generated instructions, per split",
                       description="Sample shortest-path episodes on every scene, generate three grounded instructions "
                                   "per path, and write DATA/R2R_<split>.json plus the train vocabulary.")
    e.add_argument("--scenes", help="scene-set folder (default: the preset's set, built if missing)")
    e.add_argument("--out", help="output folder DATA (default: WORKDIR/data/<scenes>-<preset>-seed<N>, then "
                   "-e<version> from version 2 on and the tags of the options below)")
    e.add_argument("--seed", type=count(0), default=0, help="episode seed (default 0)")
    e.add_argument("--train-per-scene", type=count(1), help="train paths per seen scene (default 60; tiny 30; "
                   "another number adds -tr<N> to the default folder's name)")
    e.add_argument("--val-seen-per-scene", type=count(1), help="val_seen paths per seen scene "
                   "(default 12; tiny 8; another adds -vs<N>)")
    e.add_argument("--unseen-per-scene", type=count(1), help="paths per val_unseen / "
                   "test_unseen scene (default 40; tiny 20; another adds -un<N>)")
    e.add_argument("--train-instructions", type=count(1, 20), help="instructions per train path (default 3, as for "
                   "val and test): more is instruction augmentation, more true paraphrases of the same train paths; "
                   "every val and test episode stays the same; the default folder ends in -ti<N>")
    e.add_argument("--episode-version", type=int, choices=(1, 2, 3, 4, 5), help="the instruction generator (default: the "
                   "preset's: 5 for default and paper, 1 for tiny): 1 (the first), 2 (colours and materials, unique references, relations, ordinals, distances; see "
                   "README 'Episodes'), 3 (version 2's claims in a larger vocabulary), 4 (version 3 with room shapes, "
                   "object sizes, distances in feet, more frames, R2R's length) or 5 (version 4 with turns in degrees "
                   "and on the clock, groups of objects, the end of a hallway, the last doorway, more frames); the "
                   "default folder of version N >= 2 ends in -eN")
    _add_common(e, preset=True)
    e.set_defaults(func=cmd_make_episodes)

    d = sub.add_parser("dataset-stats", help="per-split statistics of an episode folder, and a histogram PNG",
                       description="Episodes, scenes, mean path length (edges, metres), mean instruction length, "
                                   "vocabulary size and the share of <unk> words, per split.")
    d.add_argument("data", help="episode folder made by make-episodes")
    d.add_argument("--out", help="histogram PNG (default: DATA/stats.png)")
    d.add_argument("--compare", metavar="R2R_JSON", help="a real R2R file (e.g. R2R_train.json): its length "
                   "distribution, word types and top bigrams beside train's")
    _add_common(d)
    d.set_defaults(func=cmd_dataset_stats)

    t = sub.add_parser("train-base", help="train the structured-transformer base agent",
                       description="Train the base agent (IL + RL + HT + T). With no arguments it builds whatever is "
                                   "missing for the preset (scenes, features, episodes) under --workdir first. "
                                   "One process of one thread (--procs 1 --threads 1) gives the same checkpoint, byte "
                                   "for byte, each time on one machine; on another CPU it can differ (another order of "
                                   "floating-point sums). To rebuild a checkpoint across CPUs, cap torch, MKL and oneDNN "
                                   "at one instruction set: ATEN_CPU_CAPABILITY=avx2 MKL_ENABLE_INSTRUCTIONS=AVX2 "
                                   "ONEDNN_MAX_CPU_ISA=AVX2 (how the final runs' base agent was rebuilt; README).")
    _add_agent_inputs(t)
    t.add_argument("--out", help="checkpoint (default: WORKDIR/runs/base-<preset>-seed<N>/model.pt); resumes if it exists")
    t.add_argument("--iterations", type=count(1), help="optimiser steps (default: the preset's)")
    t.add_argument("--frame", choices=["world", "start"], help="frame of history positions and the target grid "
                   "(default: the preset's, world; see ModelConfig.frame)")
    t.add_argument("--blind", action="store_true", help="blank the instruction (the instruction-blind baseline)")
    t.add_argument("--procs", type=count(1, 64), help="training processes on this machine, each taking its slice of "
                   "every batch (DDP over gloo; default: 2 on a CPU with 2 or more cores for the default and paper "
                   "presets, 1 for tiny, on a GPU, under torchrun or with --threads; on 2 cores 2 processes of one "
                   "thread train 1.44x faster than one process of 2 threads)")
    t.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a preset field: model.hidden=256, train.lr=1e-3, weights.rl=0.5 (repeatable)")
    _add_compute(t)
    _add_common(t, preset=True)
    t.set_defaults(func=cmd_train_base)

    v = sub.add_parser("evaluate", help="evaluate a checkpoint on a split: metrics and R2R-format trajectories",
                       description="Greedy evaluation: TL, NE, SR, OSR, SPL, nDTW, SDTW, CLS and the trajectories.")
    v.add_argument("--checkpoint", required=True, help="a train-base checkpoint, or 'random' for the random-walk baseline")
    v.add_argument("--split", default="val_unseen", choices=["train", "val_seen", "val_unseen", "test_unseen"])
    v.add_argument("--out", required=True, help="output JSON")
    _add_agent_inputs(v)
    _add_compute(v)
    _add_common(v, preset=True)
    v.set_defaults(func=cmd_evaluate)

    rc = sub.add_parser("run-continual", help="continual learning over a split's task domains (Dual-SR and baselines)",
                        description="Learn the split's task domains one after another from the base checkpoint, "
                                    "evaluating every domain after each; writes RUN/results.json, plots and a report. "
                                    "With no arguments: Dual-SR on val_unseen of the default benchmark, building "
                                    "whatever is missing first.")
    rc.add_argument("--domains", default="val_unseen", choices=["train_seen", "val_seen", "val_unseen"],
                    help="which split's scenes are the task domains (default: val_unseen)")
    rc.add_argument("--method", default="dual-sr", help="strategy name (default: dual-sr)")
    rc.add_argument("--methods", help="comma-separated strategies, or 'all' (overrides --method)")
    rc.add_argument("--seeds", type=count(1, 1000), default=1, help="how many seeds, from --seed up (default: 1)")
    rc.add_argument("--seed", type=count(0), default=0, help="first seed: domain order, batches, memories")
    rc.add_argument("--out", help="run folder (default: WORKDIR/runs/cl-<preset>-<split>[-<stream>]-<method>[-<changed "
                    "--set values>]-seed<N> for one run; cl-<preset>-<split>[-<stream>] for a sweep of several)")
    rc.add_argument("--base", help="base checkpoint (default: WORKDIR/runs/base-<preset>-seed0/model.pt, trained if missing)")
    rc.add_argument("--iterations", type=count(1), help="iterations per domain (default: the preset's)")
    rc.add_argument("--eval-paths", type=count(0), help="held-out paths scored per domain after each domain "
                    "(default 0 = all; a cap keeps the 46-48-domain seen splits affordable on a CPU)")
    rc.add_argument("--set", action="append", metavar="KEY=VALUE",
                    help="a strategy parameter, e.g. --set beta=0.3, or a field of the shared budget, e.g. --set "
                         "budget.lr=0.025 (iterations, batch_size, replay_size, memory_size, lr, grad_clip); a run "
                         "with changed settings is its own row of the report, in its own folder (repeatable)")
    rc.add_argument("--stream", default="houses", metavar="{houses,conditions,mixed}",
                    help="what a task domain is: a house as built (houses, the default), one appearance condition over "
                    "all the split's houses (conditions), or a house under a seeded condition (mixed)")
    rc.add_argument("--conditions", metavar="A,B,...", help="the conditions of --stream conditions or mixed "
                    "(default: all but default)")
    rc.add_argument("--observations", default="store", choices=["store", "live"],
                    help="features from the store, or rendered when first needed and written through to it (live)")
    _add_input_paths(rc)
    _add_compute(rc)
    _add_executor(rc, "each (method, seed) run is one Ray task")
    g = rc._action_groups[-1]
    g.add_argument("--cpus-per-run", type=count(1, 1024), help="CPUs each Ray task asks for, and its torch threads (default 1)")
    g.add_argument("--gpus-per-run", type=real(0.0, 64.0), help="GPUs each Ray task asks for, a fraction to share one "
                   "(default: 1 with --device cuda, else 0)")
    _add_common(rc, preset=True)
    rc.set_defaults(func=cmd_run_continual)

    rp = sub.add_parser("report", help="Markdown tables and PNG plots comparing run-continual runs",
                        description="Read results.json of the given runs (folders are searched) and write report.md "
                                    "with the transfer, max/min and test_unseen tables, and the plots.")
    rp.add_argument("runs", nargs="+", help="run folders or results.json files")
    rp.add_argument("--out", default="vlncl-report", help="output folder (default: ./vlncl-report)")
    _add_verbosity(rp)
    rp.set_defaults(func=cmd_report)

    w = sub.add_parser("view", help="a static site for browsing an evaluation's episodes or continual runs",
                       description="Build a static site (plain HTML, opens from disk or behind python -m http.server): "
                                   "an episode index, a page per episode (instruction with its grounded claims, map, "
                                   "the rendered panorama at each step, the action distribution), and for continual "
                                   "runs the SR matrix as a heatmap with the ST/UT and Table 4 figures.")
    w.add_argument("sources", nargs="+", metavar="SOURCE",
                   help="an evaluate output or R2R submission file, a run-continual run or sweep folder, or results.json files")
    w.add_argument("--scenes", help="the scene-set folder the source was made on (needed for episodes)")
    w.add_argument("--data", help="the episode folder the source was made on (needed for episodes)")
    w.add_argument("--out", required=True, help="site folder (new, empty, or a site that vlncl view built)")
    w.add_argument("--condition", help="appearance condition for the panoramas (default: the source's; a conditions "
                   "stream's cells: their domain's; else default)")
    w.add_argument("--resolution", type=count(32, 512), default=160, help="pixels per rendered view (default 160)")
    w.add_argument("--vfov", type=real(1.0, 170.0), default=60.0, help="field of view of each view, degrees (default 60)")
    w.add_argument("--limit", type=count(0), default=0, help="at most this many episodes per evaluation and per heatmap "
                   "cell (default 0: all)")
    _add_verbosity(w)
    w.set_defaults(func=cmd_view)

    c = sub.add_parser("check-scenes", help="check scenes: compile, graph, viewpoints on floor, free edges",
                       description="Re-check every scene of a folder from its files; exit 1 if any check fails.")
    c.add_argument("--scenes", required=True, help="scene-set folder (holds scenes.txt)")
    c.add_argument("--scene", help="check only this scene id")
    _add_common(c)
    c.set_defaults(func=cmd_check_scenes)
    return p


def _one_line(msg: str) -> str:
    """An error message on one line (a library's multi-line text is joined)."""
    return "; ".join(line.strip() for line in msg.splitlines() if line.strip())


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    a = parser.parse_args(argv)
    a.argv = list(sys.argv[1:] if argv is None else argv)  # what train-base --procs hands its ranks
    if not getattr(a, "command", None):
        parser.print_help()
        return 2
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("vlncl").setLevel(logging.WARNING if a.quiet else logging.INFO)  # not other libraries' info
    try:
        return int(a.func(a) or 0)
    except VlnclError as e:
        print(f"vlncl: error: {_one_line(str(e))}", file=sys.stderr)
        if a.verbose:
            cause, seen = e.__cause__ or e.__context__, set()
            while cause is not None and id(cause) not in seen:
                seen.add(id(cause))
                print(f"vlncl: caused by {type(cause).__name__}: {cause}", file=sys.stderr)
                cause = cause.__cause__ or cause.__context__
        return e.exit_code
    except KeyboardInterrupt:
        print("vlncl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader of stdout went away ('vlncl dataset-stats ... | head'): not an error of ours

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so Python's exit flush does not fail again
        return 141


if __name__ == "__main__":
    sys.exit(main())
