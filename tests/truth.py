"""The truth check of generated instructions: every claim re-derived from the scene files with its own arithmetic.

Used by tests/data/test_episodes.py (episode version 1) and tests/data/test_language.py (version 2). A
claim carries its ``kind``; :func:`check_episode` raises AssertionError at the first claim that the
geometry (positions, rooms, doors, objects, and for colours and materials the compiled scene's
attributes) does not bear out, and at any room, object, side, colour or material word that the text says
without a claim behind it.
"""

from __future__ import annotations

import math
import re

import numpy as np

COLOUR_WORDS = ("white", "black", "grey", "brown", "beige", "red", "orange", "yellow", "green", "blue", "purple", "pink")
MATERIAL_WORDS = ("wooden", "carpeted", "tiled", "stone")
# How else a version writes them (version 3): the written word -> the attribute it says.
COLOUR_SPELLINGS = {"gray": "grey"}
MATERIAL_SPELLINGS = {"hardwood": "wooden", "wood": "wooden", "tile": "tiled"}
# Version 4's size and shape words that only those claims use: the written word -> the claim's value.
# ('double' also turns, in 'double back', and 'wide' names an opening: those are checked through their claims.)
SIZE_SPELLINGS = {"single": "single", "twin": "single", "two-seater": "two-seater", "two-seat": "two-seater",
                  "three-seater": "three-seater", "three-seat": "three-seater", "tall": "tall", "short": "short",
                  "broad": "wide", "slim": "narrow"}
SHAPE_SPELLINGS = {"square": "square", "squarish": "square", "elongated": "long"}
UNITS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 9: "nine"}
TENS_WORDS = {10: "ten", 20: "twenty", 30: "thirty", 40: "forty", 50: "fifty", 60: "sixty", 70: "seventy"}


def feet_words(n: int) -> str:
    """A multiple of five in words, written independently of the generator: 15 -> 'fifteen', 25 -> 'twenty-five'."""
    if n < 10:
        return UNITS[n]
    if n == 15:
        return "fifteen"
    tens, ones = n // 10 * 10, n % 10
    return TENS_WORDS[tens] + (f"-{UNITS[ones]}" if ones else "")


def heading(p, q):
    return math.degrees(math.atan2(q[0] - p[0], q[1] - p[1]))


def wrap(a):
    return (a + 180.0) % 360.0 - 180.0


def turn_ok(claim, delta):
    a = abs(delta)
    return {
        "straight": a < 20, "around": a > 135,
        "left": -135 <= delta <= -55, "right": 55 <= delta <= 135,
        "slight left": -55 < delta <= -20, "slight right": 20 <= delta < 55,
    }[claim]


def side(a, b, x) -> str:
    cross = (b[0] - a[0]) * (x[1] - a[1]) - (b[1] - a[1]) * (x[0] - a[0])
    return "left" if cross > 0 else "right"


def seg_dist(x, a, b) -> tuple[float, float]:
    v, w = np.asarray(b[:2], float) - np.asarray(a[:2], float), np.asarray(x[:2], float) - np.asarray(a[:2], float)
    t = float(np.clip(w @ v / (v @ v), 0, 1))
    return float(np.linalg.norm(w - t * v)), t


def placement(o, scene) -> str | None:
    """'corner', 'wall', 'middle' or None for an object, from its footprint and its room's polygon."""
    if o["category"] in ("picture", "rug", "shelf"):
        return None
    lo, hi = o["bbox"]["min"], o["bbox"]["max"]
    pts = [(lo[0], lo[1]), (lo[0], hi[1]), (hi[0], lo[1]), (hi[0], hi[1])]
    poly = next(r for r in scene["rooms"] if r["id"] == o["room"])["polygon"]
    walls = []
    for a, b in zip(poly, poly[1:] + poly[:1]):
        gap = min(seg_dist(q, a, b)[0] for q in pts)
        d = np.array(b[:2], float) - np.array(a[:2], float)
        walls.append((gap, d / np.linalg.norm(d)))
    near = [d for g, d in walls if g <= 0.25]
    if any(abs(float(near[i] @ near[j])) < 0.3 for i in range(len(near)) for j in range(i + 1, len(near))):
        return "corner"
    if near:
        return "wall"
    return "middle" if all(g >= 1.0 for g, _ in walls) else None


def turn_fields_ok(c, delta, previous) -> None:
    """Version 5's fields of a turn: degrees (to the nearest 45), the clock hour (to the nearest 30 degrees), sharp
    (110 degrees or more) and again (the path's previous left / right / around turn was the same)."""
    if "degrees" in c:
        assert c["degrees"] % 45 == 0 and abs(abs(delta) - c["degrees"]) <= 22.5 + 1e-9, (c, delta)
    if "clock" in c:
        assert 1 <= c["clock"] <= 12 and abs(wrap(delta - 30 * (c["clock"] % 12))) <= 15 + 1e-9, (c, delta)
    if c.get("sharp"):
        assert abs(delta) >= 110 - 1e-9, (c, delta)
    if c.get("again"):
        assert previous == c["turn"], (c, previous)


def room_end_ok(c, scene, pos) -> None:
    """'The end of the hallway': a long room, the last edge runs mostly along it, towards the end it stops within 1.5 m of."""
    r = next(x for x in scene["rooms"] if x["id"] == c["room"])
    xs, ys = [q[0] for q in r["polygon"]], [q[1] for q in r["polygon"]]
    w, h = max(xs) - min(xs), max(ys) - min(ys)
    assert len(r["polygon"]) == 4 and max(w, h) / min(w, h) >= 2.0, c
    axis = 0 if w >= h else 1
    lo, hi = (min(xs), max(xs)) if axis == 0 else (min(ys), max(ys))
    step = pos[-1][:2] - pos[-2][:2]
    assert abs(step[axis]) >= 0.7 * float(np.linalg.norm(step)), (c, step)
    gap = hi - pos[-1][axis] if step[axis] > 0 else pos[-1][axis] - lo
    assert gap <= 1.5 + 1e-9, (c, gap)


def check_episode(e, scene, phrases, attrs: dict | None = None, nouns: dict | None = None) -> int:
    """Assert every claim of every instruction of episode ``e``; returns the number of claims checked.

    ``phrases``: every room and object phrase the generator may say (longest first). ``attrs``: the
    scene's attributes (version 2). ``nouns``: phrase -> the room type or object category it names
    (version 2's synonyms; version 1 names rooms and categories by themselves).
    """
    n_claims = 0
    vps = {v["id"]: v for v in scene["viewpoints"]}
    objs = {o["id"]: o for o in scene["objects"]}
    rtype = {r["id"]: r["type"] for r in scene["rooms"]}
    doors = {d["id"]: d for d in scene["doors"]}
    p = e["path"]
    pos = [np.array(vps[v]["position"]) for v in p]
    nouns = nouns or {}

    def rooms_of(v):
        return set(doors[vps[v]["door"]]["rooms"]) if "door" in vps[v] else {vps[v]["room"]}

    def noun_ok(c, what):
        if "noun" in c:
            assert nouns.get(c["noun"]) == what, (c, what)
            return c["noun"]
        return what.replace("_", " ") if what != "tv_stand" else "tv stand"

    door_nodes = [k for k in range(1, len(p) - 1) if "door" in vps[p[k]]]

    def delta_at(j):
        return wrap(heading(pos[j], pos[j + 1]) - heading(pos[j - 1], pos[j]))

    def previous_turn(k):  # the path's last left / right / around turn before node k
        for j in range(k - 1, 0, -1):
            for cls in ("left", "right", "around"):
                if turn_ok(cls, delta_at(j)):
                    return cls
        return None

    on_path = set().union(*(rooms_of(v) for v in p))
    for text, claims in zip(e["instructions"], e["grounding"]):
        named, said_colours, said_materials, said_sizes, said_shapes = set(), set(), set(), set(), set()
        said_tones = set()
        for c in claims:
            n_claims += 1
            k = c["kind"]
            if k in ("room", "stop_room"):
                assert c["room"] in on_path, (text, c)
                if k == "room" or "noun" in c:
                    named.add(noun_ok(c, rtype[c["room"]]))
                else:
                    named.add(rtype[c["room"]].replace("_", " "))
                if k == "stop_room":
                    assert c["room"] in rooms_of(p[-1])
            elif k == "object":
                o = objs[c["object"]]
                assert o["room"] in on_path, (text, c)
                named.add(noun_ok(c, o["category"]))
                if "colour" in c:
                    assert attrs["objects"][o["id"]] == c["colour"], (text, c)
                    said_colours.add(c["colour"])
                if "tone" in c:  # version 5: 'the dark blue sofa'
                    assert "colour" in c and attrs["tones"].get(o["id"]) == c["tone"], (text, c)
                    said_tones.add(c["tone"])
                if "part" in c:  # 'the bed with the blue duvet'
                    assert attrs["parts"][o["id"]].get(c["part"]) == c["part_colour"], (text, c)
                    said_colours.add(c["part_colour"])
                if "placement" in c:
                    assert placement(o, scene) == c["placement"], (text, c, placement(o, scene))
                if "size" in c:  # version 4: 'the double bed', against its category's sizes
                    from vlncl.data.language import OBJECT_SIZE

                    dim, (lo_word, lo), (hi_word, hi) = OBJECT_SIZE[o["category"]]
                    ext = [o["bbox"]["max"][i] - o["bbox"]["min"][i] for i in range(3)]
                    v = {"long": max(ext[:2]), "short": min(ext[:2]), "height": ext[2]}[dim]
                    assert (c["size"] == lo_word and v <= lo) or (c["size"] == hi_word and v >= hi), (text, c, v)
                    said_sizes.add(c["size"])
                if "noun" in c:  # version 2: the expression picks out exactly one object of its room
                    same = [x for x in scene["objects"] if x["room"] == o["room"] and x["category"] == o["category"]
                            and ("colour" not in c or attrs["objects"][x["id"]] == c["colour"])]
                    assert len(same) == 1, (text, c, "ambiguous reference")
            elif k == "stop_object":
                o = objs[c["object"]]
                assert o["room"] in rooms_of(p[-1]) and np.hypot(*(np.array(o["position"][:2]) - pos[-1][:2])) <= 2.5
                same = [x for x in scene["objects"] if x["room"] == o["room"] and x["category"] == o["category"]]
                assert len(same) == 1, "stop object must be unambiguous in its room"
            elif k == "side":
                o = objs[c["object"]]
                a, b = pos[c["edge"]], pos[c["edge"] + 1]
                assert side(a, b, o["position"]) == c["side"], (text, c)
                assert seg_dist(o["position"], a, b)[0] <= 1.6 + 1e-6
            elif k == "between":
                a, b = pos[c["edge"]], pos[c["edge"] + 1]
                for s, oid in (("left", c["left"]), ("right", c["right"])):
                    assert side(a, b, objs[oid]["position"]) == s, (text, c)
                    assert seg_dist(objs[oid]["position"], a, b)[0] <= 1.6 + 1e-6, (text, c)
            elif k == "turn":
                j = c["node"]
                delta = delta_at(j)
                assert turn_ok(c["turn"], delta), (text, c, delta)
                turn_fields_ok(c, delta, previous_turn(j))
            elif k == "initial_turn":
                delta = wrap(heading(pos[0], pos[1]) - math.degrees(e["heading"]))
                assert turn_ok(c["turn"], delta), (text, c, delta)
                assert not c.get("again"), (text, c)
                turn_fields_ok(c, delta, None)
            elif k == "door":
                assert "door" in vps[p[c["node"]]], (text, c)
            elif k == "door_side":
                h = e["heading"]
                ahead = pos[0] + np.array([math.sin(h), math.cos(h), 0])
                assert side(pos[0], ahead, pos[c["node"]]) == c["side"], (text, c)
            elif k == "door_kind":
                assert doors[vps[p[c["node"]]]["door"]]["kind"] == c["door_kind"], (text, c)
            elif k == "door_ordinal":
                assert door_nodes.index(c["node"]) + 1 == c["ordinal"], (text, c, door_nodes)
                if c.get("last"):  # version 5: 'the last doorway'
                    assert c["ordinal"] == len(door_nodes) >= 2, (text, c, door_nodes)
            elif k == "doors_passed":
                a, b = pos[c["edge"]], pos[c["edge"] + 1]
                through = {vps[v]["door"] for v in p if "door" in vps[v]}
                n = 0
                for d in scene["doors"]:
                    if d["id"] in through or d["kind"] != "door":
                        continue
                    dist, t = seg_dist(d["center"], a, b)
                    n += dist <= 1.5 and 0.1 < t < 0.9 and side(a, b, d["center"]) == c["side"]
                assert n == c["count"], (text, c, n)
            elif k == "distance":
                j0, j1 = c["from"], c["to"]
                for j in range(j0 + 1, j1):
                    assert turn_ok("straight", wrap(heading(pos[j], pos[j + 1]) - heading(pos[j - 1], pos[j]))), (text, c)
                run = sum(float(np.linalg.norm(pos[j + 1] - pos[j])) for j in range(j0, j1))
                assert abs(run - c["metres"]) <= 0.5 + 1e-9, (text, c, run)
                if c.get("unit") == "feet":  # version 4: to the nearest five feet, and said so in the text
                    assert c["value"] % 5 == 0 and abs(run / 0.3048 - c["value"]) <= 2.5 + 1e-9, (text, c, run / 0.3048)
                    assert re.search(rf"\b{feet_words(c['value'])} feet\b", text.lower()), (text, c)
            elif k == "room_shape":  # version 4: a rectangle's side ratio
                r = next(x for x in scene["rooms"] if x["id"] == c["room"])
                xs, ys = [q[0] for q in r["polygon"]], [q[1] for q in r["polygon"]]
                w, h = max(xs) - min(xs), max(ys) - min(ys)
                ratio = max(w, h) / min(w, h)
                assert len(r["polygon"]) == 4 and c["room"] in on_path, (text, c)
                assert (ratio >= 2.0) if c["shape"] == "long" else (c["shape"] == "square" and ratio <= 1.15), (text, c, ratio)
                said_shapes.add(c["shape"])
            elif k == "side_group":  # version 5: 'walk past the two chairs on your left'
                a, b = pos[c["edge"]], pos[c["edge"] + 1]
                seen = rooms_of(p[c["edge"]]) | rooms_of(p[c["edge"] + 1])
                n = 0
                for o in scene["objects"]:
                    if o["category"] != c["category"] or o["room"] not in seen:
                        continue
                    dist, t = seg_dist(o["position"], a, b)
                    n += dist <= 2.0 + 1e-9 and 0.05 < t < 0.95 and side(a, b, o["position"]) == c["side"]
                assert n == c["count"] >= 2 and nouns.get(c["noun"]) == c["category"], (text, c, n)
                named.update(ph for ph, cat in nouns.items() if cat == c["category"])
            elif k == "room_end":
                assert c["room"] in rooms_of(p[-1]), (text, c)
                room_end_ok(c, scene, pos)
            elif k == "room_has":
                n = sum(o["room"] == c["room"] and o["category"] == c["category"] for o in scene["objects"])
                assert n == c["count"] and c["room"] in on_path, (text, c, n)
                named.update(ph for ph, cat in nouns.items() if cat == c["category"])  # its noun, singular or plural
            elif k == "room_size":
                from vlncl.data.language import ROOM_SIZE

                r = next(x for x in scene["rooms"] if x["id"] == c["room"])
                xs, ys = [q[0] for q in r["polygon"]], [q[1] for q in r["polygon"]]
                area = 0.5 * abs(sum(xs[i] * ys[i - 1] - ys[i] * xs[i - 1] for i in range(len(xs))))
                lo, hi = ROOM_SIZE[r["type"]]
                assert (area <= lo) if c["size"] == "small" else (area >= hi), (text, c, area)
            elif k == "floor":
                assert attrs["floors"][c["room"]] == c["material"] and c["room"] in on_path, (text, c)
                said_materials.add(c["material"])
            elif k == "walls":
                assert attrs["walls"][c["room"]] == c["colour"] and c["room"] in on_path, (text, c)
                (said_materials if c["colour"] == "tiled" else said_colours).add(c["colour"])
            else:
                raise AssertionError(f"unknown claim kind {k}")
        # The text names no room or object beyond its claims (longest phrases first: 'office chair' before 'chair').
        rest = text.lower().replace("o'clock", " ")  # the clock face (version 5), not a clock on the wall
        for ph in phrases:
            if re.search(rf"\b{re.escape(ph)}\b", rest):
                assert ph in named, (text, ph)
                rest = re.sub(rf"\b{re.escape(ph)}\b", " ", rest)
        for w in ("left", "right"):
            if w in text.lower():
                assert any(c.get("side") == w or w in str(c.get("turn", "")) for c in claims), (text, w)
        for w, canon in [(w, w) for w in COLOUR_WORDS] + list(COLOUR_SPELLINGS.items()):
            if re.search(rf"\b{w}\b", text.lower()):
                assert canon in said_colours, (text, w)
        for w, canon in [(w, w) for w in MATERIAL_WORDS] + list(MATERIAL_SPELLINGS.items()):
            if re.search(rf"\b{w}\b", text.lower()):
                assert canon in said_materials, (text, w)
        # Version 4's size and shape words that no other claim says (small, large, long and narrow also size rooms
        # or objects, so they are checked through their claims above).
        for w, canon in SIZE_SPELLINGS.items():
            if re.search(rf"\b{re.escape(w)}\b", text.lower()):
                assert canon in said_sizes, (text, w)
        for w, canon in SHAPE_SPELLINGS.items():
            if re.search(rf"\b{re.escape(w)}\b", text.lower()):
                assert canon in said_shapes, (text, w)
        if re.search(r"\blong\b", text.lower()):  # a long room, or a long counter
            assert "long" in said_shapes or "long" in said_sizes, (text, "long")
        for w, canon in (("dark", "dark"), ("deep", "dark"), ("pale", "light")):  # ('light' also names lamps)
            if re.search(rf"\b{w}\b", text.lower()):
                assert canon in said_tones, (text, w)
        if re.search(r"\bdegrees?\b", text.lower()):
            assert any("degrees" in c for c in claims), (text, "degrees")
        if "o'clock" in text.lower():
            assert any("clock" in c for c in claims), (text, "o'clock")
        if re.search(r"\b(sharp|sharply|hard)\b", text.lower()):
            assert any(c.get("sharp") for c in claims), (text, "sharp")
        if re.search(r"\b(again|once more|one more time)\b", text.lower()):
            assert any(c.get("again") for c in claims), (text, "again")
        if re.search(r"\blast\b", text.lower()):
            assert any(c.get("last") for c in claims), (text, "last")
        if re.search(r"\bend of\b", text.lower()):
            assert any(c["kind"] == "room_end" for c in claims), (text, "end of")
        if " feet" in text.lower():
            assert any(c.get("unit") == "feet" for c in claims), (text, "feet")
    return n_claims
