"""The renderer in the loop: run-continual with live observations gives the store run's results, and fills the store."""

from __future__ import annotations

from dataclasses import replace

import h5py
import numpy as np

from vlncl.continual.protocol import MATRIX_METRICS, Run, run_continual


def _same_science(a: dict, b: dict) -> None:
    for k in ("domains", "held_out_episodes", "adapt_episodes", "metrics", "test_unseen"):
        assert a[k] == b[k], k
    for m in MATRIX_METRICS:
        assert a[f"{m}_matrix"] == b[f"{m}_matrix"], m


def test_live_and_store_runs_agree_and_the_memo_fills(cl_inputs, cl_base, cl_cfg, tmp_path):
    store = run_continual(Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg), tmp_path / "store", progress=False)
    memo = tmp_path / "memo.h5"
    live_inp = replace(cl_inputs, features=memo)
    run = Run("finetune", "val_unseen", live_inp, cl_base, cl_cfg, observations="live")
    assert run.fingerprint()["features"] == Run("finetune", "val_unseen", cl_inputs, cl_base, cl_cfg).fingerprint()["features"]
    try:
        live = run_continual(run, tmp_path / "live", progress=False)
    finally:
        run.env.obs.close()
    _same_science(live, store)
    assert live["config"]["observations"] == "live" and store["config"]["observations"] == "store"
    first = run.env.obs.rendered
    assert first > 0
    # what was rendered went through to the memo store, as the render-features store holds it
    keys = []
    with h5py.File(cl_inputs.features, "r") as ref:
        parts = sorted((tmp_path / ".memo.h5.parts").glob("part-*.h5")) + ([memo] if memo.is_file() else [])
        for p in parts:
            with h5py.File(p, "r") as f:
                for k in f.keys():
                    assert np.array_equal(f[k][()], ref[k][()]), k
                    keys.append(k)
    assert len(keys) == first
    # a later provider looks up what was rendered: a second visit costs a lookup, not a render
    from vlncl.features.observations import LiveObservations

    later = LiveObservations(cl_inputs.scenes, run.env.obs.encoder, resolution=cl_inputs.resolution, memo=memo)
    try:
        for k in keys[:10]:
            scan, vp = k.split("_", 1)
            with h5py.File(cl_inputs.features, "r") as ref:
                assert np.array_equal(later.features(scan, vp), ref[k][()].astype(np.float32))
        assert later.rendered == 0
    finally:
        later.close()
