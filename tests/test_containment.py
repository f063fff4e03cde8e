"""Containment: no id read from a file or given on the command line can make a command reach outside its folders.

Every id that becomes part of a path or an HDF5 key goes through one rule (``vlncl.io.check_id``): no
path separator, no '..', no control character, not absolute, not empty. Each case here crafts a file
the way an attacker or a careless script would, and checks the command stops with one line, exit
status 2, and nothing written or read outside.
"""

from __future__ import annotations

import json
import shutil

import pytest

from vlncl.cli import main
from vlncl.errors import VlnclError
from vlncl.io import check_id

BAD_IDS = ["../outside", "/abs/path", "a/b", "a\\b", "..", "", "x\x00y", "~root", "tab\there"]


@pytest.mark.parametrize("bad", BAD_IDS)
def test_the_rule(bad):
    with pytest.raises(VlnclError, match="src line 3: scene id"):
        check_id(bad, "scene id", "src line 3")
    assert check_id("17DRP5sb8fy", "scan id", "x") == "17DRP5sb8fy"  # a real Matterport scan id
    assert check_id("0f37bd0737e349de9d536263a4bdd60d", "viewpoint id", "x")  # and a viewpoint id


def _cli(args, capsys):
    rc = main(args)
    err = capsys.readouterr().err
    return rc, err


def _tiny_copy(tmp_path, tiny_dir):
    d = tmp_path / "set"
    shutil.copytree(tiny_dir, d)
    return d


@pytest.mark.parametrize("bad", ["../outside", "/abs/path"])
def test_scene_ids_in_scenes_txt(tmp_path, tiny_dir, capsys, bad):
    """An entry that points outside the set is refused by every reader of scenes.txt, before any write."""
    d = _tiny_copy(tmp_path, tiny_dir)
    (tmp_path / "outside").mkdir()
    shutil.copytree(tiny_dir / "tiny00", tmp_path / "outside" / "tiny00")
    (d / "scenes.txt").write_text("tiny00\n" + bad + "\n")
    for args in (["make-episodes", "--scenes", str(d), "--out", str(tmp_path / "data")],
                 ["render-features", "--scenes", str(d), "--out", str(tmp_path / "f.h5"), "--resolution", "32", "--workers", "0"],
                 ["check-scenes", "--scenes", str(d)]):
        rc, err = _cli(args + ["-q"] if args[0] != "check-scenes" else args, capsys)
        assert rc == 2, (args[0], err)
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("vlncl: error:") and "scenes.txt line 2" in lines[0], err
        assert "Traceback" not in err
    assert not (tmp_path / "data").exists() and not (tmp_path / "f.h5").exists()
    assert not list(tmp_path.glob(".f.h5*"))


def test_viewpoint_id_in_scene_json(tmp_path, tiny_dir, capsys):
    """A viewpoint id with a slash would become a nested HDF5 key: render-features refuses it."""
    d = _tiny_copy(tmp_path, tiny_dir)
    p = d / "tiny01" / "scene.json"
    s = json.loads(p.read_text())
    s["viewpoints"][3]["id"] = "../../evil"
    p.write_text(json.dumps(s))
    rc, err = _cli(["render-features", "--scenes", str(d), "--out", str(tmp_path / "f.h5"), "--resolution", "32",
                    "--workers", "0", "-q"], capsys)
    assert rc == 2 and "tiny01/scene.json: viewpoints[3]" in err and "'..'" in err, err
    assert not (tmp_path / "f.h5").exists() and not list(tmp_path.glob(".f.h5*"))


def test_viewpoint_id_in_connectivity(tmp_path, tiny_dir):
    from vlncl.data.r2r import Graphs

    d = _tiny_copy(tmp_path, tiny_dir)
    p = d / "tiny00" / "connectivity.json"
    entries = json.loads(p.read_text())
    entries[0]["image_id"] = "a/b"
    p.write_text(json.dumps(entries))
    with pytest.raises(VlnclError, match=r"connectivity.json: entry 0: viewpoint id \(field 'image_id'\) 'a/b'"):
        Graphs(d)["tiny00"]


def test_scans_txt_of_a_matterport_folder(tmp_path):
    from vlncl.data.r2r import Graphs

    (tmp_path / "scans.txt").write_text("17DRP5sb8fy\n../../etc\n")
    with pytest.raises(VlnclError, match="scans.txt line 2: scan id '../../etc'"):
        Graphs(tmp_path)


def test_report_split_field_cannot_write_outside(tmp_path, capsys):
    """The split of a results.json becomes part of a PNG's name: a crafted one is refused, nothing is drawn."""
    run = tmp_path / "run"
    run.mkdir()
    r = {"method": "finetune", "split": "../../escaped", "seed": 0, "domains": ["a", "b"], "sr_matrix": [[0, 0], [0, 0], [0, 0]],
         "osr_matrix": [[0, 0], [0, 0], [0, 0]], "metrics": {}, "test_unseen": {}}
    (run / "results.json").write_text(json.dumps(r))
    out = tmp_path / "deep" / "er" / "report"
    rc, err = _cli(["report", str(run), "--out", str(out)], capsys)
    assert rc == 2 and "split (field 'split') '../../escaped'" in err, err
    assert not list(tmp_path.rglob("*.png")) and not out.exists()


# --------------------------------------------------------------------------- outputs that are not the command's own


def test_make_episodes_keeps_what_it_did_not_write(tmp_path, tiny_dir, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("my notes")
    rc, err = _cli(["make-episodes", "--scenes", str(tiny_dir), "--out", str(out), "-q"], capsys)
    assert rc == 2 and "holds 1 entry that make-episodes did not write (e.g. 'notes.txt')" in err, err
    assert (out / "notes.txt").read_text() == "my notes" and sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    f = tmp_path / "a-file"
    f.write_text("keep")
    rc, err = _cli(["make-episodes", "--scenes", str(tiny_dir), "--out", str(f), "-q"], capsys)
    assert rc == 2 and "is a file" in err and f.read_text() == "keep"
    # its own folder is rewritten in place
    ok = tmp_path / "episodes"
    assert _cli(["make-episodes", "--scenes", str(tiny_dir), "--out", str(ok), "-q"], capsys)[0] == 0
    assert _cli(["make-episodes", "--scenes", str(tiny_dir), "--out", str(ok), "--seed", "3", "-q"], capsys)[0] == 0


def test_build_scenes_keeps_what_it_did_not_write(tmp_path, capsys):
    out = tmp_path / "photos"
    out.mkdir()
    (out / "tiny00").mkdir()
    (out / "tiny00" / "holiday.jpg").write_bytes(b"\xff\xd8")
    (out / "readme.md").write_text("mine")
    rc, err = _cli(["build-scenes", "--set", "tiny", "--out", str(out), "-q"], capsys)
    assert rc == 2 and "build-scenes did not write (e.g. 'readme.md')" in err, err
    assert (out / "tiny00" / "holiday.jpg").read_bytes() == b"\xff\xd8" and not (out / "scenes.txt").exists()
    (out / "readme.md").unlink()  # a folder named like a scene that is not one is not replaced either
    rc, err = _cli(["build-scenes", "--set", "tiny", "--out", str(out), "-q"], capsys)
    assert rc == 2 and "(e.g. 'tiny00')" in err and (out / "tiny00" / "holiday.jpg").is_file()


def test_render_features_refuses_a_folder_or_a_foreign_file_before_rendering(tmp_path, tiny_dir, capsys):
    d = tmp_path / "a-folder"
    d.mkdir()
    args = ["render-features", "--scenes", str(tiny_dir), "--resolution", "32", "--workers", "0", "-q", "--out"]
    rc, err = _cli(args + [str(d)], capsys)
    assert rc == 2 and "is a folder" in err, err
    f = tmp_path / "notes.h5"
    f.write_text("not HDF5")
    rc, err = _cli(args + [str(f)], capsys)
    assert rc == 2 and "not an HDF5 feature store" in err and f.read_text() == "not HDF5"
    import h5py

    g = tmp_path / "other.h5"
    with h5py.File(g, "w") as h:
        h["x"] = [1, 2, 3]
    rc, err = _cli(args + [str(g)], capsys)
    assert rc == 2 and "did not write" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-folder", "notes.h5", "other.h5"]  # no parts left behind
