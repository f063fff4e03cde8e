"""CLI smoke runs and bad input: one clear message, a non-zero exit, no traceback, nothing half-written."""

from __future__ import annotations

import subprocess
import sys

import pytest
import trimesh

from vlncl.cli import main


def run(args, capsys):
    rc = main(args)
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def _commands() -> list[str]:
    import argparse

    from vlncl.cli import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return sorted(sub.choices)


def test_help_for_every_command(capsys):
    cmds = _commands()
    assert {"render-features", "train-base", "run-continual", "report"} <= set(cmds)
    for cmd in cmds:
        with pytest.raises(SystemExit) as e:
            main([cmd, "--help"])
        assert e.value.code == 0
        assert "usage: vlncl " + cmd in capsys.readouterr().out


def test_show_scene_draws_a_map(tmp_path, tiny_dir, capsys):
    import cv2

    out = tmp_path / "map.png"
    rc, _, _ = run(["show-scene", "--scenes", str(tiny_dir), "--scene", "tiny00", "--out", str(out)], capsys)
    assert rc == 0
    img = cv2.imread(str(out))
    assert img is not None and img.shape[0] > 300 and img.shape[1] > 300
    assert img.std() > 30  # rooms, furniture and graph drawn, not a blank canvas
    # The living room colour (#f4d8a8 -> BGR 168,216,244) fills part of the map.
    assert ((abs(img.astype(int) - [168, 216, 244]).sum(-1)) < 12).mean() > 0.02


def test_check_scenes_passes_on_tiny(tiny_dir, capsys):
    rc, out, _ = run(["check-scenes", "--scenes", str(tiny_dir)], capsys)
    assert rc == 0 and "5/5 scenes ok" in out


def _no_partial(d):
    return not d.exists() or not [p for p in d.iterdir() if p.name.startswith(".")]


def test_missing_mesh_file(tmp_path, capsys):
    rc, _, err = run(["build-scenes", "--from-mesh", str(tmp_path / "nope.obj"), "--scene-id", "x", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2 and "nope.obj: mesh file not found" in err


def test_unreadable_mesh(tmp_path, capsys):
    f = tmp_path / "broken.glb"
    f.write_bytes(b"this is not a glb file at all")
    rc, _, err = run(["build-scenes", "--from-mesh", str(f), "--scene-id", "x", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2 and "broken.glb" in err and "cannot read" in err
    assert _no_partial(tmp_path / "o")


def test_mesh_without_floor(tmp_path, capsys):
    f = tmp_path / "ball.obj"
    trimesh.creation.icosphere(radius=0.3).export(f)
    rc, _, err = run(["build-scenes", "--from-mesh", str(f), "--scene-id", "x", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2 and "no walkable floor" in err
    assert _no_partial(tmp_path / "o") and not (tmp_path / "o" / "x").exists()


def test_mesh_with_one_viewpoint(tmp_path, capsys):
    # A 1.3 x 1.3 m closet: floor enough for one standing place, not two 1.7 m apart.
    B = trimesh.creation.box
    T = trimesh.transformations.translation_matrix
    parts = [B([1.3, 1.3, 0.1], T([0, 0, -0.05]))]
    for c, s in [([0, 0.7, 1.3], [1.5, 0.1, 2.6]), ([0, -0.7, 1.3], [1.5, 0.1, 2.6]),
                 ([0.7, 0, 1.3], [0.1, 1.3, 2.6]), ([-0.7, 0, 1.3], [0.1, 1.3, 2.6])]:
        parts.append(B(s, T(c)))
    f = tmp_path / "closet.obj"
    trimesh.util.concatenate(parts).export(f)
    rc, _, err = run(["build-scenes", "--from-mesh", str(f), "--scene-id", "x", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2 and "viewpoint" in err and "at least 2" in err
    assert not (tmp_path / "o" / "x").exists() and _no_partial(tmp_path / "o")


def test_unknown_set(tmp_path, capsys):
    rc, _, err = run(["build-scenes", "--set", "huge", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2 and "unknown scene set 'huge'" in err and "known sets: default, default-v1, default-v2, default-v3, default-v4, default-v5, default-v6, default-v7, tiny, tiny-v1, tiny-v3, tiny-v4" in err
    assert not (tmp_path / "o").exists()


def test_unknown_scene_id(tiny_dir, tmp_path, capsys):
    rc, _, err = run(["show-scene", "--scenes", str(tiny_dir), "--scene", "nosuch", "--out", str(tmp_path / "m.png")], capsys)
    assert rc == 2 and "unknown scene id 'nosuch'" in err and "tiny00" in err


def test_escaping_scene_id(tmp_path, capsys):
    f = tmp_path / "m.obj"
    trimesh.creation.box([4, 4, 0.1]).export(f)
    rc, _, err = run(["build-scenes", "--from-mesh", str(f), "--scene-id", "../x", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2 and "invalid scene id '../x'" in err
    assert not (tmp_path / "x").exists()


def test_no_traceback_from_the_console_script(tmp_path):
    """The installed entry point prints one line and exits 2 on an expected mistake."""
    r = subprocess.run([sys.executable, "-m", "vlncl.cli", "build-scenes", "--set", "nope", "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0
    assert r.stderr.startswith("vlncl: error: unknown scene set 'nope'")


def test_a_closed_pipe_is_no_traceback(tiny_data):
    """'vlncl dataset-stats DATA | head -0': the reader of its output has gone; the command ends quietly (141,
    as a shell reports SIGPIPE), with no traceback."""
    proc = subprocess.Popen([sys.executable, "-m", "vlncl.cli", "dataset-stats", str(tiny_data)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    proc.stdout.close()  # before the command (still importing) writes its first line
    err = proc.stderr.read()
    assert proc.wait(timeout=120) == 141 and "Traceback" not in err, err


def test_render_panorama_cli(tiny_dir, tmp_path, capsys):
    import cv2

    out = tmp_path / "pano.png"
    rc, o, _ = run(["render-panorama", "--scenes", str(tiny_dir), "--scene", "tiny00", "--out", str(out),
                    "--resolution", "48", "--depth", "-q"], capsys)
    assert rc == 0 and "wrote" in o
    img = cv2.imread(str(out))
    assert img.shape == (2 * 3 * 48, 12 * 48, 3) and img.std() > 20


def test_render_bad_input(tiny_dir, tmp_path, capsys):
    rc, _, err = run(["render-panorama", "--scenes", str(tiny_dir), "--scene", "tiny00", "--viewpoint", "nope",
                      "--out", str(tmp_path / "p.png")], capsys)
    assert rc == 2 and "unknown viewpoint 'nope' in scene tiny00" in err
    rc, _, err = run(["render-features", "--scenes", str(tiny_dir), "--out", str(tmp_path / "f.h5"), "--encoder", "vit"], capsys)
    assert rc == 2 and "unknown encoder 'vit'" in err and "efficientnet-lite0" in err


def test_no_gl_backend_message(monkeypatch):
    from vlncl.errors import DependencyNotInstalled
    from vlncl.sim import render

    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.setattr(render, "_try_backend", lambda name: False)
    with pytest.raises(DependencyNotInstalled, match="apt-get install libosmesa6"):
        render.select_backend()


def test_make_demo_reads_the_folder_build_scenes_writes():
    """`make demo` builds the default set, then draws from its folder: the two must agree.

    The folder name carries the set's version, so a version bump (default-v1 -> default-v2)
    used to leave the Makefile pointing at a folder a fresh clone never builds.
    """
    import re
    from pathlib import Path

    from vlncl.cli import default_scene_dir

    make = (Path(__file__).resolve().parents[1] / "Makefile").read_text()
    demo = make.split("\ndemo:", 1)[1].split("\n\n", 1)[0]
    assert "build-scenes --set default " in demo
    folders = dict(re.findall(r"^(\w+) := \$\(WORKDIR\)/scenes/(\S+)$", make, re.M))
    read = {folders.get(v, v) for v in re.findall(r"--scenes \$\((\w+)\)", demo)}
    assert read == {default_scene_dir("W", "default", None).name}


def test_make_episodes_other_path_counts_name_their_folder_and_leave_the_default_one(tiny_dir, tmp_path, capsys):
    import json

    base = ["make-episodes", "--scenes", str(tiny_dir), "--preset", "tiny", "--workdir", str(tmp_path), "-q"]
    default = tmp_path / "data" / f"{tiny_dir.name}-tiny-seed0"
    assert main(base) == 0
    before = {p.name: p.read_bytes() for p in default.iterdir()}
    # the preset's own count (tiny: 30 train paths per seen scene) is the default folder; others get their tags
    assert main(base + ["--train-per-scene", "30"]) == 0 and f"wrote {default}\n" in capsys.readouterr().out
    assert main(base + ["--train-per-scene", "5", "--unseen-per-scene", "4"]) == 0
    other = tmp_path / "data" / f"{tiny_dir.name}-tiny-seed0-tr5-un4"
    assert f"wrote {other}\n" in capsys.readouterr().out
    assert {p.name: p.read_bytes() for p in default.iterdir()} == before
    assert json.loads((other / "episodes.json").read_text())["config"]["train_per_scene"] == 5
    assert len(json.loads((other / "R2R_train.json").read_text())) < len(json.loads((default / "R2R_train.json").read_text()))


def test_make_episodes_train_instructions_names_its_folder_and_checks_its_number(tiny_dir, tmp_path, capsys):
    import json

    rc = main(["make-episodes", "--scenes", str(tiny_dir), "--preset", "tiny", "--workdir", str(tmp_path),
               "--train-instructions", "4", "-q"])
    out = tmp_path / "data" / f"{tiny_dir.name}-tiny-seed0-ti4"
    assert rc == 0 and f"wrote {out}" in capsys.readouterr().out
    assert {len(e["instructions"]) for e in json.loads((out / "R2R_train.json").read_text())} <= {3, 4}
    for bad in ("0", "21", "four"):
        with pytest.raises(SystemExit) as e:
            main(["make-episodes", "--scenes", str(tiny_dir), "--train-instructions", bad])
        assert e.value.code == 2
        assert "--train-instructions: expected a whole number" in capsys.readouterr().err
