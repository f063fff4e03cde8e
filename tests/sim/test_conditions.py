"""Appearance conditions: each one really changes what is drawn, deterministically, and nothing else."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest

from vlncl.cli import main
from vlncl.errors import VlnclError
from vlncl.sim.conditions import CONDITIONS, MAX_GL_LIGHTS, compile_under, condition_names, get_condition
from vlncl.sim.render import PanoramaRenderer

RES = 32


def _vp(tiny_dir, scene="tiny00"):
    s = json.loads((tiny_dir / scene / "scene.json").read_text())
    return next(v for v in s["viewpoints"] if "door" not in v)["position"]


def _pano(tiny_dir, condition, scene="tiny00", depth=False):
    with PanoramaRenderer(tiny_dir / scene / "scene.xml", RES, condition=condition, depth=depth) as r:
        return r.render_panorama(_vp(tiny_dir, scene))


def _folder_hash(d):
    h = hashlib.sha256()
    for p in sorted(d.rglob("*")):
        if p.is_file():
            h.update(p.name.encode() + p.read_bytes())
    return h.hexdigest()


def test_the_registry_holds_the_eight_and_default():
    assert condition_names()[0] == "default" and len(CONDITIONS) >= 9
    kinds = {c.kind for c in CONDITIONS.values()}
    assert {"lighting", "material", "camera", "sensor"} <= kinds
    assert {"dim", "night", "warm-sun", "cold-fluorescent", "refinished", "robot-low", "wide-fov", "noisy"} <= set(CONDITIONS)
    with pytest.raises(VlnclError, match="unknown condition 'fog'; known conditions: default, dim"):
        get_condition("fog")


@pytest.mark.parametrize("name", [n for n in condition_names() if n != "default"])
def test_each_condition_changes_the_views_deterministically(name, tiny_dir):
    base, _ = _pano(tiny_dir, "default")
    a, _ = _pano(tiny_dir, name)
    b, _ = _pano(tiny_dir, name)
    assert np.array_equal(a, b), f"{name} is not deterministic"
    diff = np.abs(a.astype(int) - base.astype(int)).mean()
    assert diff > 3.0, f"{name} barely changes the views (mean |difference| {diff:.2f} of 255)"


def test_conditions_leave_the_scene_files_alone(tiny_dir):
    before = _folder_hash(tiny_dir / "tiny01")
    for name in condition_names():
        _pano(tiny_dir, name, "tiny01")
    assert _folder_hash(tiny_dir / "tiny01") == before


def test_lighting_goes_the_way_it_says(tiny_dir):
    mean = {n: _pano(tiny_dir, n)[0].astype(float).mean(axis=(0, 1, 2)) for n in ("default", "dim", "night", "warm-sun",
                                                                                    "cold-fluorescent")}
    assert mean["dim"].mean() < 0.5 * mean["default"].mean()
    assert mean["night"].mean() < mean["default"].mean() and mean["night"][0] > 1.3 * mean["night"][2]  # warm lamps
    assert mean["warm-sun"][0] > 1.3 * mean["warm-sun"][2]  # an orange cast
    assert mean["cold-fluorescent"][2] > mean["cold-fluorescent"][0]  # bluish


def test_night_stays_within_the_renderers_light_limit(tiny_dir):
    scene = json.loads((tiny_dir / "tiny00" / "scene.json").read_text())
    model = compile_under(tiny_dir / "tiny00" / "scene.xml", get_condition("night"), scene)
    active = int(model.light_active.sum()) + 1  # + the headlight
    assert 2 <= active <= MAX_GL_LIGHTS


def test_camera_conditions_move_the_eye(tiny_dir):
    _, d0 = _pano(tiny_dir, "default", depth=True)
    _, d1 = _pano(tiny_dir, "robot-low", depth=True)
    # Looking down (views 0-11), the floor is nearer to a camera at 0.6 m than to one at 1.5 m.
    assert np.median(d1[:12]) < 0.7 * np.median(d0[:12])
    with PanoramaRenderer(tiny_dir / "tiny00" / "scene.xml", RES, condition="wide-fov") as r:
        assert r.vfov == 90.0


def test_a_store_records_its_condition_and_is_refused_for_another(tiny_dir, tmp_path, capsys, encoder):
    from vlncl.features.extract import render_features
    from vlncl.features.observations import StoreObservations
    from vlncl.features.store import read_settings

    out = tmp_path / "dim.h5"
    render_features(tiny_dir, out, encoder, resolution=RES, workers=0, progress=False, condition="dim", max_viewpoints=None)
    st = read_settings(out)
    assert (st["condition"], st["condition_version"]) == ("dim", 1)
    with pytest.raises(VlnclError, match="condition: store has 'dim', asked for 'default'"):
        StoreObservations(out, expect={"condition": "default"})
    # wide-fov sets the field of view; a different --vfov is refused before anything is rendered
    rc = main(["render-features", "--scenes", str(tiny_dir), "--out", str(tmp_path / "w.h5"), "--condition", "wide-fov",
               "--vfov", "60", "--workers", "0", "-q", "--workdir", str(tmp_path / "wd")])
    assert rc == 2 and "sets the field of view to 90" in capsys.readouterr().err
    assert not (tmp_path / "w.h5").exists()


def test_render_panorama_draws_a_condition(tiny_dir, tmp_path, capsys):
    out = tmp_path / "night.png"
    assert main(["render-panorama", "--scenes", str(tiny_dir), "--scene", "tiny00", "--resolution", "32",
                 "--condition", "night", "--out", str(out)]) == 0
    assert out.stat().st_size > 1000 and "condition night" in capsys.readouterr().out
    assert main(["render-panorama", "--scenes", str(tiny_dir), "--scene", "tiny00", "--condition", "fog",
                 "--out", str(tmp_path / "fog.png")]) == 2
    err = capsys.readouterr().err
    assert "unknown condition 'fog'" in err and "night" in err and not (tmp_path / "fog.png").exists()


def test_the_agent_commands_pick_a_conditions_store(tiny_dir, tiny_store, tiny_data, tmp_path, capsys):
    """--condition names the condition's own default store; a store given with --features must be of it."""
    from vlncl.agent.pipeline import prepare

    inp = prepare("tiny", tmp_path / "w", scenes=str(tiny_dir), data=str(tiny_data), need_features=False, condition="night")
    assert inp.condition == "night" and inp.features.name.endswith("-night-cv1.h5")
    inp = prepare("tiny", tmp_path / "w", scenes=str(tiny_dir), data=str(tiny_data), need_features=False, condition="wide-fov")
    assert inp.vfov == 90.0 and "fov90" in inp.features.name
    assert prepare("tiny", tmp_path / "w", scenes=str(tiny_dir), features=str(tiny_store), data=str(tiny_data)).condition == "default"
    rc = main(["evaluate", "--checkpoint", "random", "--scenes", str(tiny_dir), "--features", str(tiny_store), "--data",
               str(tiny_data), "--preset", "tiny", "--condition", "dim", "--out", str(tmp_path / "e.json"),
               "--workdir", str(tmp_path / "w"), "-q"])
    err = capsys.readouterr().err
    assert rc == 2 and "rendered under condition 'default', not 'dim'" in err and not (tmp_path / "e.json").exists()
