"""render-features and the feature store: completeness, round trip, resume after a kill, shards, live path."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from vlncl.errors import VlnclError
from vlncl.features.extract import list_jobs, render_features
from vlncl.features.observations import LiveObservations, StoreObservations
from vlncl.features.store import FeatureStore, merge_stores, read_settings

pytestmark = pytest.mark.render
RES = 32


@pytest.fixture(scope="module")
def full_store(tiny_store):
    return tiny_store


def test_store_is_complete_and_round_trips(full_store, tiny_dir):
    jobs, version = list_jobs(tiny_dir)
    with FeatureStore(full_store) as st:
        assert sorted(st.keys()) == sorted(f"{j.scan}_{j.viewpoint}" for j in jobs)
        f = st.get(jobs[0].scan, jobs[0].viewpoint)
        assert f.shape == (36, 1280) and f.dtype == np.float32
        assert np.abs(f[0] - f[18]).mean() > 1e-2  # views of one panorama differ
    s = read_settings(full_store)
    assert s["complete"] and s["encoder"] == "efficientnet-lite0" and s["resolution"] == RES
    assert s["vfov"] == 60.0 and s["scene_set"] == version and s["renderer"].startswith("mujoco-")
    assert s["encoder_version"] == 2 and s["renderer_version"] == 2
    assert not (full_store.parent / f".{full_store.name}.parts").exists()


def test_same_inputs_same_features_and_resume(full_store, tiny_dir, encoder, tmp_path):
    out = tmp_path / "partial.h5"
    s1 = render_features(tiny_dir, out, encoder, resolution=RES, workers=0, progress=False, max_viewpoints=40)
    assert not s1["complete"] and not out.exists()  # the final name appears only when complete
    s2 = render_features(tiny_dir, out, encoder, resolution=RES, workers=1, progress=False)
    assert s2["complete"] and s2["rendered_viewpoints"] == s2["total_viewpoints"] - 40
    with FeatureStore(out) as a, FeatureStore(full_store) as b:
        for k in b.keys():
            assert np.array_equal(a._f[k][()], b._f[k][()]), k
    s3 = render_features(tiny_dir, out, encoder, resolution=RES, workers=0, progress=False)
    assert s3["rendered_viewpoints"] == 0 and s3["complete"]


def test_killed_run_resumes(full_store, tiny_dir, tmp_path):
    """SIGKILL a real `vlncl render-features` once a part is on disk; the rerun completes it exactly."""
    out = tmp_path / "killed.h5"
    parts = tmp_path / ".killed.h5.parts"
    cmd = [sys.executable, "-m", "vlncl.cli", "render-features", "--scenes", str(tiny_dir), "--out", str(out),
           "--resolution", str(RES), "--workers", "0", "-q"]
    p = subprocess.Popen(cmd, env=os.environ.copy(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not list(parts.glob("part-*.h5")) and p.poll() is None:
        time.sleep(0.02)
    killed = p.poll() is None
    p.send_signal(signal.SIGKILL)
    p.wait()
    if killed:
        assert not out.exists() or read_settings(out).get("complete")
    r = subprocess.run(cmd, env=os.environ.copy(), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with FeatureStore(out) as a, FeatureStore(full_store) as b:
        assert sorted(a.keys()) == sorted(b.keys())
        for k in b.keys():
            assert np.array_equal(a._f[k][()], b._f[k][()]), k


def test_refuses_other_settings(full_store, tiny_dir, encoder):
    with pytest.raises(VlnclError, match="other settings.*resolution"):
        render_features(tiny_dir, full_store, encoder, resolution=RES * 2, workers=0, progress=False)
    with pytest.raises(VlnclError, match="refusing to use it.*vfov"):
        StoreObservations(full_store, expect={"vfov": 90.0})


@pytest.mark.parametrize("attr, why", [("encoder_version", "before the encoder fix.*ReLU6"),
                                       ("renderer_version", "before the renderer fix.*group 3")])
def test_store_from_before_a_fix_is_refused(full_store, tmp_path, attr, why):
    """Same weights hash, same settings otherwise: a store without the current versions is still refused."""
    import shutil

    import h5py

    old = tmp_path / "old.h5"
    shutil.copy(full_store, old)
    with h5py.File(old, "a") as f:
        del f.attrs[attr]
    with pytest.raises(VlnclError, match=f"{attr}: store has None.*{why}"):
        StoreObservations(old, expect={"resolution": RES})
    with h5py.File(old, "a") as f:
        f.attrs[attr] = 1
    with pytest.raises(VlnclError, match=f"{attr}: store has 1, asked for 2"):
        StoreObservations(old, expect={})
    with h5py.File(old, "a") as f:  # a feature file of one's own (no vlncl renderer) is taken as it is
        f.attrs["renderer"] = "matterport-skybox"
        for k in ("encoder", "encoder_version", "renderer_version"):
            if k in f.attrs:
                del f.attrs[k]
    StoreObservations(old, expect={}).close()


def test_a_feature_file_of_ones_own_is_held_to_what_it_records(tmp_path):
    """A HAMT/DUET-layout file (one (36, D) dataset per viewpoint, no attributes), as train-base and run-continual
    ask for it on real R2R: taken as it is; one that records another encoder is refused."""
    import h5py

    asked = {"resolution": 128, "vfov": 60.0, "encoder": "efficientnet-lite0", "condition": "default"}
    own = tmp_path / "hamt.h5"
    feats = np.random.default_rng(0).standard_normal((36, 768)).astype(np.float32)
    with h5py.File(own, "w") as f:
        f["17DRP5sb8fy_10c252c90fa24ef3b698c6f54d984c5c"] = feats
    obs = StoreObservations(own, expect=asked)
    assert obs.dim == 768 and np.array_equal(obs.features("17DRP5sb8fy", "10c252c90fa24ef3b698c6f54d984c5c"), feats)
    obs.close()
    with h5py.File(own, "a") as f:
        f.attrs["encoder"] = "vit-b16"
    with pytest.raises(VlnclError, match="encoder: store has 'vit-b16', asked for 'efficientnet-lite0'"):
        StoreObservations(own, expect=asked)


def test_shards_merge_to_the_full_store(full_store, tiny_dir, encoder, tmp_path):
    a, b = tmp_path / "s0.h5", tmp_path / "s1.h5"
    render_features(tiny_dir, a, encoder, resolution=RES, workers=0, shard="0/2", progress=False)
    render_features(tiny_dir, b, encoder, resolution=RES, workers=0, shard="1/2", progress=False)
    with FeatureStore(a) as sa, FeatureStore(b) as sb:
        assert not set(sa.keys()) & set(sb.keys())
    m = merge_stores(tmp_path / "m.h5", [a, b])
    with FeatureStore(m) as sm, FeatureStore(full_store) as sf:
        assert sorted(sm.keys()) == sorted(sf.keys())
    with pytest.raises(VlnclError, match="--shard"):
        render_features(tiny_dir, tmp_path / "x.h5", encoder, resolution=RES, shard="3/2", progress=False)


def test_live_observations_agree_with_store(full_store, tiny_dir, encoder):
    jobs, _ = list_jobs(tiny_dir)
    live = LiveObservations(tiny_dir, encoder, resolution=RES)
    store = StoreObservations(full_store)
    try:
        for j in jobs[:3] + jobs[-2:]:
            a, b = live.features(j.scan, j.viewpoint), store.features(j.scan, j.viewpoint)
            assert np.allclose(a, b, atol=2e-3 + 1e-3 * np.abs(a).max(), rtol=1e-3)  # float16 rounding
        assert live.features(jobs[0].scan, jobs[0].viewpoint) is live.features(jobs[0].scan, jobs[0].viewpoint)
        with pytest.raises(VlnclError, match="no features for viewpoint nope"):
            store.features(jobs[0].scan, "nope")
    finally:
        live.close()
        store.close()


def _children(pid: int) -> list[int]:
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                fields = open(f"/proc/{d}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(d))
    return out


def _alive(pid: int) -> bool:
    try:
        state = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="needs /proc")
def test_killed_render_features_leaves_no_orphan_workers(tiny_dir, tmp_path):
    """SIGKILL `vlncl render-features --workers 2` while it renders: its render workers exit within seconds."""
    out = tmp_path / "orphans.h5"
    cmd = [sys.executable, "-m", "vlncl.cli", "render-features", "--scenes", str(tiny_dir), "--out", str(out),
           "--resolution", "64", "--workers", "2", "-q"]
    p = subprocess.Popen(cmd, env=os.environ.copy(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    workers: list[int] = []
    while time.time() < deadline and p.poll() is None:
        # the spawn start method adds a resource tracker; the render workers are the other children
        workers = [c for c in _children(p.pid) if "resource_tracker" not in open(f"/proc/{c}/cmdline").read()]
        if len(workers) >= 2 and list((tmp_path / ".orphans.h5.parts").glob("part-*.h5")):
            break
        time.sleep(0.05)
    assert p.poll() is None and len(workers) >= 2, "render-features finished before it could be killed"
    p.send_signal(signal.SIGKILL)
    p.wait()
    deadline = time.time() + 20
    while time.time() < deadline and any(_alive(w) for w in workers):
        time.sleep(0.1)
    left = [w for w in workers if _alive(w)]
    for w in left:
        os.kill(w, signal.SIGKILL)
    assert left == [], f"render workers {left} outlived their parent"
