"""Episode version 2: every claim kind re-derived from the geometry for every episode of the tiny set, and the
check catches a wrong colour, a swapped side, a wrong ordinal, a wrong count and an ambiguous reference."""

from __future__ import annotations

import copy
import hashlib
import json
from collections import Counter
from pathlib import Path

import pytest

from vlncl.data.attributes import scene_attributes
from vlncl.data.episodes import SPLITS, EpisodeConfig, episode_version, make_episodes
from vlncl.data.language import OBJECT_NOUNS, OBJECT_SIZE, ROOM_NOUNS, ROOM_SIZE, claim_kinds, noun_kinds, phrases

from truth import check_episode


@pytest.fixture(scope="module", params=[(2, "tiny"), (3, "tiny"), (4, "tiny"), (4, "tiny-v3"), (5, "tiny-v4")],
                ids=["v2", "v3", "v4", "v4-tiny-v3", "v5-tiny-v4"])
def v2(request, tmp_path_factory, tiny_dir):
    """Episodes of version 2, of version 3 (the same claims in version 3's words) and of version 4 (more claims);
    and version 4 on tiny-v3, whose houses hold generator 3's 17 more kinds of objects."""
    version, scene_set = request.param
    if scene_set != "tiny":
        tiny_dir = request.getfixturevalue({"tiny-v3": "tiny_v3_dir", "tiny-v4": "tiny_v4_dir"}[scene_set])
    # The tiny preset's sizes, with more paths and instructions so that the rarer claims (doors passed,
    # distances, ordinals, openings) occur in it too.
    cfg = EpisodeConfig(train_per_scene=60, val_seen_per_scene=12, unseen_per_scene=40, min_edges=3, min_length=4.0,
                        instructions_per_path=5, version=version)
    out = make_episodes(tiny_dir, tmp_path_factory.mktemp("v2") / "data", cfg, progress=False)
    scenes = {sid: json.loads((tiny_dir / sid / "scene.json").read_text()) for sid in (tiny_dir / "scenes.txt").read_text().split()}
    attrs = {sid: scene_attributes(tiny_dir / sid, s) for sid, s in scenes.items()}
    eps = [e for sp in SPLITS for e in json.loads((out / f"R2R_{sp}.json").read_text())]
    # Plus, per path, the step-by-step style drawn at full detail and any length (the length fit's redraws, and
    # from version 4 its dropped sentences, leave the rarer claims out of long instructions; every instruction
    # it keeps is one of these styles' draws, or such a draw with sentences and their claims left out).
    import numpy as np

    from vlncl.data.describe import SceneIndex, describe_path
    from vlncl.data.language import LEXICONS, step_by_step

    full = []
    for e in eps:
        idx = SceneIndex.from_scene(scenes[e["scan"]])
        ins = step_by_step(idx, describe_path(idx, e["path"], e["heading"]), attrs[e["scan"]],
                           np.random.default_rng(e["path_id"]), lex=LEXICONS[version].extended(words=(0, 999, 25)))
        full.append({**e, "instructions": [ins.text], "grounding": [ins.claims]})
    if version >= 5:  # 'the end of the hallway': no tiny house has a hallway, and their long rooms are too small for
        # a path to end at their far end, so a small house of default-v5 with a long hallway is built (house24: 4 rooms,
        # 11 viewpoints), and of its shortest paths that end there, a few are drawn until a draw says it
        import networkx as nx

        from vlncl.data.language import room_end
        from vlncl.scenes.builder import build_house
        from vlncl.scenes.connectivity import load_graph
        from vlncl.scenes.sets import get_set

        sid = "house24"
        hdir = tmp_path_factory.mktemp("default-v5") / sid
        hdir.mkdir()
        build_house(next(p for p in get_set("default-v5").house_params(0) if p.scene_id == sid), hdir)
        scenes[sid] = json.loads((hdir / "scene.json").read_text())
        attrs[sid] = scene_attributes(hdir, scenes[sid])
        idx, g, found = SceneIndex.from_scene(scenes[sid]), load_graph(hdir / "connectivity.json"), 0
        for goal, start in ((a, b) for a in sorted(g.nodes) for b in sorted(g.nodes) if a != b):
            path = nx.shortest_path(g, start, goal, weight="weight")
            d = describe_path(idx, path, 0.0)
            if found >= 4 or len(path) < 3 or not room_end(idx, d):
                continue
            for seed in range(30):
                ins = step_by_step(idx, d, attrs[sid], np.random.default_rng(seed), lex=LEXICONS[version])
                if any(c["kind"] == "room_end" for c in ins.claims):
                    full.append({"scan": sid, "path": path, "heading": 0.0, "path_id": -1, "instructions": [ins.text],
                                 "grounding": [ins.claims]})
                    found += 1
                    break
        assert found == 4
    return out, eps + full, scenes, attrs


GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "episodes-tiny.sha256"


def test_each_version_is_frozen(v2):
    """A version's episodes are data: the generator of a released version gives the same bytes (a change to what
    it says needs a new version). The fixture's episodes are checked against the sums recorded when the version
    was made; regenerate a line only together with a version bump."""
    out = v2[0]
    version = episode_version(out)
    scene_set = json.loads((out / "episodes.json").read_text()).get("scene_set", "tiny-v2")
    prefix = "" if scene_set == "tiny-v2" else f"{scene_set} "
    sums = {f"{prefix}v{version} R2R_{sp}.json": hashlib.sha256((out / f"R2R_{sp}.json").read_bytes()).hexdigest() for sp in SPLITS}
    recorded = dict(line.rsplit(" ", 1) for line in GOLDEN.read_text().splitlines() if line.strip())
    assert {k: recorded.get(k) for k in sums} == sums, "\n".join(f"{k} {v}" for k, v in sums.items())


def _nouns():
    return noun_kinds()


def _check(e, scenes, attrs):
    return check_episode(e, scenes[e["scan"]], phrases()[0], attrs[e["scan"]], _nouns())


def test_synonyms_name_one_kind_each():
    from vlncl.data.language import LEXICONS, plural

    for v, lex in LEXICONS.items():
        seen = Counter(n for ns in list(lex.objects.values()) + list(lex.rooms.values()) for n in ns)
        assert [n for n, k in seen.items() if k > 1] == [], v
    kinds: dict = {}  # across versions too: a phrase means one thing in every version
    for lex in LEXICONS.values():
        for what, table in (("object", lex.objects), ("room", lex.rooms)):
            for cat, ns in table.items():
                for n in ns + ([plural(n) for n in ns] if what == "object" else []):
                    assert kinds.setdefault(n, cat) == cat, (n, cat, kinds[n])
    assert set(LEXICONS[3].objects) == set(OBJECT_NOUNS) and set(LEXICONS[3].rooms) == set(ROOM_NOUNS)


def test_every_v2_instruction_is_true_and_every_claim_kind_occurs(v2):
    out, eps, scenes, attrs = v2
    version = episode_version(out)
    assert version in (2, 3, 4, 5)
    n = sum(_check(e, scenes, attrs) for e in eps)
    kinds = Counter(c["kind"] for e in eps for claims in e["grounding"] for c in claims)
    assert n > 1000 and set(kinds) <= set(claim_kinds(version))
    missing = [k for k in claim_kinds(version) if not kinds[k]]
    assert missing == [], (missing, kinds)
    claims = [c for e in eps for cs in e["grounding"] for c in cs]
    assert sum("colour" in c for c in claims if c["kind"] == "object") > 50
    # Version 4's new fields of existing kinds: object sizes and distances in feet, each of several values.
    sizes = Counter(c["size"] for c in claims if c["kind"] == "object" and "size" in c)
    feet = Counter(c["value"] for c in claims if c["kind"] == "distance" and c.get("unit") == "feet")
    shapes = Counter(c["shape"] for c in claims if c["kind"] == "room_shape")
    g3 = json.loads((out / "episodes.json").read_text())["scene_set"] in ("tiny-v3", "tiny-v4")
    if version >= 4:  # (a distance in feet is rare: tiny-v3's own paths give one value)
        assert len(sizes) >= 4 and len(feet) >= (1 if g3 else 3) and set(shapes) == {"long", "square"}, (sizes, feet, shapes)
    else:
        assert not sizes and not feet and not shapes
    if g3:  # generator 3's kinds are said, as landmarks, stops and rooms' contents
        from vlncl.scenes.catalogue_v3 import NEW_CATEGORIES

        cat = {(sid, o["id"]): o["category"] for sid, sc in scenes.items() for o in sc["objects"]}
        said = Counter(cat[(e["scan"], c["object"])] for e in eps for cs in e["grounding"] for c in cs if "object" in c)
        said.update(c["category"] for c in claims if c["kind"] == "room_has")
        new = {k: v for k, v in said.items() if k in NEW_CATEGORIES}
        assert len(new) >= 8 and sum(new.values()) > 100, new
    if version >= 5:  # version 5's fields, each said, and generator 4's kinds (windows, ceiling fans...)
        from vlncl.scenes.catalogue_v4 import NEW_CATEGORIES_V4

        fields = Counter(f for c in claims for f in ("degrees", "clock", "sharp", "again", "last", "tone") if c.get(f))
        assert all(fields[f] for f in ("degrees", "clock", "sharp", "again", "tone")), fields
        new = {k: v for k, v in said.items() if k in NEW_CATEGORIES_V4}
        assert len(new) >= 5 and sum(new.values()) > 100, new


def _first(eps, pred):
    for e in eps:
        for i, claims in enumerate(e["grounding"]):
            for j, c in enumerate(claims):
                if pred(e, c):
                    return e, i, j
    raise AssertionError("no such claim in the tiny set")


def test_the_check_catches_each_kind_of_lie(v2):
    _, eps, scenes, attrs = v2
    other = {"white": "black", "black": "white", "brown": "green", "beige": "blue", "grey": "red", "green": "pink",
             "yellow": "purple", "red": "grey", "blue": "brown", "purple": "yellow", "pink": "orange", "orange": "white"}

    def lie(pred, change):
        e, i, j = _first(eps, pred)
        _check(e, scenes, attrs)  # true as generated
        bad = copy.deepcopy(e)
        change(bad["grounding"][i][j])
        with pytest.raises(AssertionError):
            _check(bad, scenes, attrs)

    lie(lambda e, c: c["kind"] == "object" and "colour" in c, lambda c: c.update(colour=other[c["colour"]]))
    lie(lambda e, c: c["kind"] == "side", lambda c: c.update(side={"left": "right", "right": "left"}[c["side"]]))
    lie(lambda e, c: c["kind"] == "between", lambda c: c.update(left=c["right"], right=c["left"]))
    lie(lambda e, c: c["kind"] == "door_ordinal", lambda c: c.update(ordinal=c["ordinal"] + 1))
    lie(lambda e, c: c["kind"] == "doors_passed", lambda c: c.update(count=c["count"] + 1))
    lie(lambda e, c: c["kind"] == "distance", lambda c: c.update(metres=c["metres"] + 2))
    lie(lambda e, c: c["kind"] == "floor", lambda c: c.update(material="stone" if c["material"] != "stone" else "wooden"))
    lie(lambda e, c: c["kind"] == "room_has", lambda c: c.update(count=c["count"] + 1))
    lie(lambda e, c: c["kind"] == "room_size", lambda c: c.update(size={"small": "large", "large": "small"}[c["size"]]))
    lie(lambda e, c: c["kind"] == "object" and "part" in c, lambda c: c.update(part_colour=other[c["part_colour"]]))
    lie(lambda e, c: c["kind"] == "object" and c.get("placement") == "corner", lambda c: c.update(placement="middle"))
    lie(lambda e, c: c["kind"] == "object" and c.get("placement") == "middle", lambda c: c.update(placement="wall"))
    if episode_version(v2[0]) >= 4:  # a wrong size, shape or number of feet
        cats = {(sid, o["id"]): o["category"] for sid, sc in scenes.items() for o in sc["objects"]}
        e, i, j = _first(eps, lambda e, c: c["kind"] == "object" and "size" in c)
        _, (small, _), (large, _) = OBJECT_SIZE[cats[e["scan"], e["grounding"][i][j]["object"]]]
        _check(e, scenes, attrs)
        bad = copy.deepcopy(e)
        bad["grounding"][i][j]["size"] = small if bad["grounding"][i][j]["size"] == large else large
        with pytest.raises(AssertionError):
            _check(bad, scenes, attrs)
        lie(lambda e, c: c["kind"] == "room_shape", lambda c: c.update(shape={"long": "square", "square": "long"}[c["shape"]]))
        lie(lambda e, c: c["kind"] == "distance" and c.get("unit") == "feet", lambda c: c.update(value=c["value"] + 5))
    if episode_version(v2[0]) >= 5:  # version 5: turns in degrees, on the clock, sharp, again; groups, tones, the hall's end
        import numpy as np

        from truth import room_end_ok, heading, turn_ok, wrap

        def positions(e):
            vps = {v["id"]: v for v in scenes[e["scan"]]["viewpoints"]}
            return [np.array(vps[v]["position"]) for v in e["path"]]

        def delta(e, j):
            pos = positions(e)
            return wrap(heading(pos[j], pos[j + 1]) - heading(pos[j - 1], pos[j]))

        def previous(e, k):
            for j in range(k - 1, 0, -1):
                cls = next((t for t in ("left", "right", "around") if turn_ok(t, delta(e, j))), None)
                if cls:
                    return cls
            return None

        def at_room_end(e, c):
            try:
                room_end_ok({"room": c["room"]}, scenes[e["scan"]], positions(e))
            except (AssertionError, StopIteration, ZeroDivisionError):
                return False
            return True

        lie(lambda e, c: "degrees" in c, lambda c: c.update(degrees=c["degrees"] + 45))
        lie(lambda e, c: "clock" in c, lambda c: c.update(clock=c["clock"] % 12 + 2))
        lie(lambda e, c: c["kind"] == "turn" and c["turn"] in ("left", "right") and previous(e, c["node"]) != c["turn"],
            lambda c: c.update(again=True))
        lie(lambda e, c: c["kind"] == "turn" and c["turn"] in ("left", "right") and abs(delta(e, c["node"])) < 100,
            lambda c: c.update(sharp=True))
        lie(lambda e, c: c["kind"] == "side_group", lambda c: c.update(count=c["count"] + 1))
        lie(lambda e, c: c["kind"] == "side_group", lambda c: c.update(side={"left": "right", "right": "left"}[c["side"]]))
        lie(lambda e, c: "tone" in c, lambda c: c.update(tone={"dark": "light", "light": "dark"}[c["tone"]]))
        lie(lambda e, c: c["kind"] == "stop_room" and not at_room_end(e, c), lambda c: c.update(kind="room_end"))
        lie(lambda e, c: c.get("kind") == "door_ordinal" and c["ordinal"] == 1, lambda c: c.update(last=True))

    # an ambiguous reference: a second object of the same category and colour in the room of a named one
    e, i, j = _first(eps, lambda e, c: c["kind"] == "object")
    c = e["grounding"][i][j]
    s = copy.deepcopy(scenes[e["scan"]])
    twin = {**next(x for x in s["objects"] if x["id"] == c["object"]), "id": "twin"}
    s["objects"].append(twin)
    a = copy.deepcopy(attrs[e["scan"]])
    a["objects"]["twin"] = a["objects"][c["object"]]
    check_episode(e, scenes[e["scan"]], phrases()[0], attrs[e["scan"]], _nouns())
    with pytest.raises(AssertionError, match="ambiguous"):
        check_episode(e, s, phrases()[0], a, _nouns())
    # and a word in the text with no claim behind it
    e = eps[0]
    bad = copy.deepcopy(e)
    bad["instructions"][0] += " Then pass the purple couch."
    with pytest.raises(AssertionError):
        _check(bad, scenes, attrs)
    for unclaimed in (" Walk on through the square space.", " Go on for about thirty feet.", " It is tall."):
        bad = copy.deepcopy(e)
        bad["instructions"][0] += unclaimed
        with pytest.raises(AssertionError):
            _check(bad, scenes, attrs)


def test_v1_is_still_the_default_and_v2_is_longer_and_richer(v2, tiny_data):
    out = v2[0]
    eps = [e for sp in SPLITS for e in json.loads((out / f"R2R_{sp}.json").read_text())]
    assert episode_version(tiny_data) == 1
    words = lambda es: [len(t.split()) for e in es for t in e["instructions"]]  # noqa: E731
    types = lambda es: {w.strip(".,;").lower() for e in es for t in e["instructions"] for w in t.split()}  # noqa: E731
    v1 = [e for sp in SPLITS for e in json.loads((tiny_data / f"R2R_{sp}.json").read_text())]
    assert len(types(eps)) > 1.3 * len(types(v1))
    w = words(eps)
    assert 22 <= sum(w) / len(w) <= 32


def test_make_episodes_writes_version_2_into_its_own_folder(tiny_dir, tmp_path, capsys):
    from vlncl.cli import main

    assert main(["make-episodes", "--preset", "tiny", "--scenes", str(tiny_dir), "--episode-version", "2",
                 "--workdir", str(tmp_path), "-q"]) == 0
    out = tmp_path / "data" / f"{tiny_dir.name}-tiny-seed0-e2"
    assert episode_version(out) == 2 and (out / "R2R_train.json").is_file()
    assert json.loads((out / "episodes.json").read_text())["episode_version"] == 2
