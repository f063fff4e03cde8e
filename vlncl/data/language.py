"""Episode version 2's instructions: a richer language on the same provable ground.

Version 1 (:mod:`vlncl.data.instructions`) names rooms, object categories, turns, doorways and the
stop. Version 2 keeps every one of its guarantees (each claim is true of the path and recorded in
``grounding``) and adds claims whose words can only be grounded by looking, or by counting:

* **attributes** the renderer draws (:mod:`vlncl.data.attributes`): an object's colour ("the brown
  chair") and its parts' ("the bed with the blue duvet"), a room's floor ("the carpeted bedroom", "the
  kitchen with the tiled floor") and its painted walls ("the bedroom with blue walls");
* **a room by what it holds**: "the dining room with four chairs", "the bedroom with a wardrobe"; and by
  its size against rooms of its type ("the small bathroom": :data:`ROOM_SIZE`);
* **where an object stands**: in the corner, against the wall, in the middle of the room;
* **referring expressions unique in their room**: an object is named by its category, or by its
  colour and category where the category alone would be ambiguous, and only if that picks out exactly
  one object of its room (otherwise it is not named);
* **spatial relations**: past X on your left/right, between X and Y (X on one side of the same move,
  Y on the other), through the open-plan opening;
* **ordinals and counts**: the second doorway, past two doors on your left;
* **distances**: walk straight for about four metres (the straight run's length, to the nearest metre);
* **paraphrase variety**: several frames per claim, synonyms for verbs, rooms and objects, joiners.

Version 3 (:data:`LEX3`) says version 2's claims in a larger vocabulary. Version 4 (:data:`LEX4`) adds:

* **a room's shape** (``room_shape``): "the long hallway", "the square bedroom", from the floor polygon's sides;
* **an object's size against its category** (``size`` on ``object``): "the double bed", "the three-seater sofa",
  "the tall plant", "the small rug" (:data:`OBJECT_SIZE`: the 20th and 80th percentile on default-v3);
* **distances in feet**, to the nearest five ("for about twenty-five feet"; ``unit`` and ``value`` on ``distance``);
* more frames for the stop and for passing, and R2R's length: 14-30 words, reached by leaving out the
  sentences that say least (:func:`_within_words`) rather than by redrawing everything plainly.

Each claim's ``kind`` is one of :func:`claim_kinds` of its version; ``tests/data/test_language.py`` re-derives every
one from the geometry for every episode of the tiny set, and shows that it catches a wrong colour, a
swapped side, a wrong ordinal and an ambiguous reference.
"""

from __future__ import annotations

import numpy as np

from .attributes import PART_NOUNS
from .describe import PathDescription, SceneIndex, point_segment_distance, side_of
from .instructions import Instruction, _first_door_side, _sentence

MIN_WORDS, MAX_WORDS, TARGET_WORDS = 14, 32, 26
DOOR_PASS_DISTANCE = 1.5  # metres from a move for a doorway beside it to count as passed
BETWEEN_DISTANCE = 1.6  # both objects of "between" within this of the move (the landmark distance)

CLAIM_KINDS = ("initial_turn", "room", "object", "side", "between", "turn", "door", "door_side", "door_kind",
               "door_ordinal", "doors_passed", "distance", "floor", "walls", "room_has", "room_size", "stop_room",
               "stop_object")
CLAIM_KINDS_V4 = CLAIM_KINDS + ("room_shape",)  # version 4 also says a room's shape (and, in existing kinds, more)
CLAIM_KINDS_V5 = CLAIM_KINDS_V4 + ("side_group", "room_end")  # version 5: 'the two chairs', 'the end of the hallway'


def claim_kinds(version: int) -> tuple[str, ...]:
    """The claim kinds episode ``version``'s instructions make."""
    return CLAIM_KINDS_V5 if version >= 5 else CLAIM_KINDS_V4 if version >= 4 else CLAIM_KINDS

# Nouns: each synonym names one category only (a test checks), so a phrase never picks out another kind.
OBJECT_NOUNS = {
    "armchair": ["armchair", "easy chair"], "bathtub": ["bathtub", "tub", "bath"], "bed": ["bed"],
    "bookshelf": ["bookshelf", "bookcase"], "chair": ["chair"], "coat_rack": ["coat rack", "coat stand"],
    "coffee_table": ["coffee table"], "console_table": ["console table", "hall table"],
    "counter": ["counter", "countertop", "worktop", "kitchen counter"], "desk": ["desk", "writing desk"],
    "dining_table": ["dining table"], "fridge": ["fridge", "refrigerator"], "lamp": ["lamp", "floor lamp"],
    "nightstand": ["nightstand", "bedside table"], "office_chair": ["office chair", "desk chair"],
    "picture": ["picture", "painting", "framed picture", "artwork"],
    "plant": ["plant", "potted plant", "houseplant"],
    "rug": ["rug"], "shelf": ["shelf", "wall shelf"], "shower": ["shower", "shower stall"],
    "sink": ["sink", "washbasin"], "sofa": ["sofa", "couch"], "stove": ["stove", "cooker", "oven"],
    "toilet": ["toilet"], "tv_stand": ["tv stand", "television stand"], "wardrobe": ["wardrobe", "closet"],
    "washing_machine": ["washing machine", "washer"],
    # Generator 3's kinds (tiny-v3, default-v4); no scene of an earlier set holds one.
    "bench": ["bench", "hall bench"], "dishwasher": ["dishwasher"], "dresser": ["dresser", "chest of drawers"],
    "dryer": ["dryer", "tumble dryer"], "filing_cabinet": ["filing cabinet", "file cabinet"],
    "fireplace": ["fireplace", "hearth"], "laundry_basket": ["laundry basket", "hamper"],
    "mirror": ["mirror", "wall mirror"], "ottoman": ["ottoman", "footstool"], "piano": ["piano", "upright piano"],
    "radiator": ["radiator", "heater"], "shoe_rack": ["shoe rack", "shoe shelf"], "side_table": ["end table", "lamp table"],
    "sideboard": ["sideboard", "buffet"], "towel_rail": ["towel rail", "towel rack"],
    "trash_can": ["trash can", "bin", "wastebasket"], "wall_clock": ["clock", "wall clock"],
    # Generator 4's kinds (tiny-v4, default-v5).
    "window": ["window"], "staircase": ["staircase", "stairway", "flight of stairs"],
    "kitchen_island": ["kitchen island", "island"], "ceiling_fan": ["ceiling fan", "fan"],
    "chandelier": ["chandelier", "light fixture"], "cabinet": ["cabinet", "cupboard"],
    "umbrella_stand": ["umbrella stand"], "exercise_bike": ["exercise bike", "exercise bicycle"],
    "treadmill": ["treadmill"], "aquarium": ["aquarium", "fish tank"], "rocking_chair": ["rocking chair", "rocker"],
    "guitar": ["guitar"], "ironing_board": ["ironing board"], "bean_bag": ["bean bag", "beanbag"],
    "whiteboard": ["whiteboard"], "bicycle": ["bicycle", "bike"], "speaker": ["speaker", "loudspeaker"],
    "globe": ["globe"], "sculpture": ["sculpture", "statue"], "floor_vase": ["floor vase", "standing vase"],
    "wine_rack": ["wine rack"], "dressing_table": ["dressing table"],
}
ROOM_NOUNS = {
    "bedroom": ["bedroom"], "bathroom": ["bathroom", "washroom", "restroom"],
    "living_room": ["living room", "lounge", "sitting room", "family room"],
    "kitchen": ["kitchen"], "dining_room": ["dining room", "dining area"],
    "hallway": ["hallway", "corridor", "hall", "passage", "passageway"],
    "office": ["office", "study", "home office", "workroom"], "laundry_room": ["laundry room", "utility room"],
}
# Room size words, against the areas of rooms of the same type on default-v3 (10th and 90th percentile, m^2):
# "the small bathroom" is at most the first, "the large living room" at least the second.
ROOM_SIZE = {"living_room": (17.4, 28.2), "bedroom": (9.8, 14.8), "bathroom": (5.5, 7.5), "hallway": (12.4, 20.6),
             "dining_room": (9.7, 15.5), "kitchen": (8.9, 13.0), "office": (8.1, 11.4), "laundry_room": (6.1, 7.3)}
SMALL, LARGE = ["small", "little", "compact"], ["large", "big", "spacious", "roomy"]
WALL_GAP, CORNER_GAP, MIDDLE_GAP = 0.25, 0.35, 1.0  # metres from an object's footprint to the walls
NUMBERS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 9: "nine",
           10: "ten", 11: "eleven", 12: "twelve"}
ORDINALS = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}
TENS = {20: "twenty", 30: "thirty", 40: "forty", 50: "fifty", 60: "sixty", 70: "seventy", 80: "eighty", 90: "ninety"}
TEENS = {13: "thirteen", 14: "fourteen", 15: "fifteen", 16: "sixteen", 17: "seventeen", 18: "eighteen", 19: "nineteen"}
FEET_PER_METRE = 1 / 0.3048
FEET_STEP = 5  # distances in feet are said to the nearest five, as people round them


def number_word(n: int) -> str:
    """1-99 in words: 'seven', 'fifteen', 'twenty-five'."""
    if n in NUMBERS:
        return NUMBERS[n]
    if n in TEENS:
        return TEENS[n]
    if 20 <= n < 100:
        tens, ones = TENS[n // 10 * 10], n % 10
        return tens if not ones else f"{tens}-{NUMBERS[ones]}"
    return str(n)


# Version 4: a room's shape from its floor polygon (the ratio of its longer to its shorter side).
LONG_ROOM, SQUARE_ROOM = 2.0, 1.15
# Version 4: an object's size against the pieces of its category on default-v3 (20th and 80th percentile of
# one dimension of its bounding box: 'long' is the longer horizontal side, 'short' the shorter, 'height'
# the height). category -> (dimension, (word at or below the first, the first), (word at or above, the second)).
OBJECT_SIZE = {
    "bed": ("short", ("single", 1.1), ("double", 1.4)),  # 0.95 m mattresses, and 1.4 m and wider
    "sofa": ("long", ("two-seater", 2.0), ("three-seater", 2.4)),  # 0.7 m a seat and 0.4 m of arms
    "bookshelf": ("height", ("short", 1.64), ("tall", 1.91)),
    "wardrobe": ("long", ("narrow", 1.18), ("wide", 1.5)),
    "coffee_table": ("long", ("small", 0.97), ("large", 1.22)),
    "counter": ("long", ("short", 1.29), ("long", 1.83)),
    "desk": ("long", ("small", 1.17), ("large", 1.51)),
    "dining_table": ("long", ("small", 1.5), ("large", 1.79)),
    "plant": ("height", ("small", 0.85), ("tall", 1.25)),
    "rug": ("long", ("small", 1.68), ("large", 2.3)),
    "tv_stand": ("long", ("small", 1.41), ("large", 1.82)),
    "picture": ("long", ("small", 0.59), ("large", 0.82)),
}

WALK = ["walk", "go", "head", "move", "proceed", "make your way", "carry on", "travel"]
EXIT = ["exit", "leave", "walk out of", "step out of", "head out of", "get out of", "go out of", "depart from"]
ENTER = ["enter", "walk into", "go into", "step into", "head into", "come into", "continue into", "make your way into",
         "proceed into", "move into", "walk inside"]
THROUGH_DOOR = ["go through the doorway", "walk through the doorway", "pass through the door", "go through the door",
                "step through the doorway"]
THROUGH_OPENING = ["go through the open-plan opening", "walk through the wide opening", "pass through the opening"]
PASS = ["walk past", "pass", "go past", "continue past", "move past", "keep walking past", "walk by", "go by",
        "pass by", "stroll past", "head past"]
STOP = ["stop", "wait", "stop walking", "come to a stop", "halt", "stand", "pause", "remain standing", "stay"]
NEXT_TO = ["next to", "by", "beside", "near", "close to", "just next to", "just by", "alongside"]
JOIN = ["then", "next,", "after that,", "now", "from there,", "once there,", "afterwards,", "at that point,",
        "from here,", "after this,", "following that,"]
STRAIGHT_ON = ["continue straight", "keep going straight", "walk straight on", "carry on straight ahead",
               "keep moving forward", "go straight ahead"]
TURN_WORDS = {
    "left": ["turn left", "take a left", "make a left", "go left", "hang a left", "turn to the left", "swing left"],
    "right": ["turn right", "take a right", "make a right", "go right", "hang a right", "turn to the right", "swing right"],
    "around": ["turn around", "turn all the way around", "do an about-face", "turn back", "reverse direction"],
    "slight left": ["bear slightly left", "veer left", "go slightly left", "angle left", "drift left"],
    "slight right": ["bear slightly right", "veer right", "go slightly right", "angle right", "drift right"],
}
START_TURN = {
    "straight": ["walk straight ahead", "go straight", "head forward", "walk forward", "move straight ahead",
                 "go forward", "start walking forward", "begin by walking straight", "walk ahead"],
    "around": ["turn around", "turn all the way around", "turn to face the other way", "turn your back to the view",
               "face the opposite direction"],
    "left": ["turn left", "turn to your left", "face left", "start by turning left", "rotate to your left"],
    "right": ["turn right", "turn to your right", "face right", "start by turning right", "rotate to your right"],
    "slight left": ["turn slightly left", "bear left", "face a little to the left"],
    "slight right": ["turn slightly right", "bear right", "face a little to the right"],
}


STOP_FRAMES = ["{stop} {next} {obj}", "{stop} when you reach {obj}", "{stop} once you are {next} {obj}",
               "your goal is {next} {obj}; {stop} there", "{stop} as soon as you get to {obj}",
               "you have arrived when you are {next} {obj}", "finish {next} {obj}",
               "{stop} {next} {obj} and you are done", "that is your destination: {stop} {next} {obj}"]


class Lexicon:
    """The words one episode version's generator draws from (version 2's are the lists above; version 3 adds to them)."""

    def __init__(self, **kw):
        self.objects: dict[str, list[str]] = kw["objects"]
        self.rooms: dict[str, list[str]] = kw["rooms"]
        self.walk, self.exit, self.enter = kw["walk"], kw["exit"], kw["enter"]
        self.through_door, self.through_opening, self.pass_ = kw["through_door"], kw["through_opening"], kw["pass_"]
        self.stop, self.next_to, self.join, self.straight_on = kw["stop"], kw["next_to"], kw["join"], kw["straight_on"]
        self.turn: dict[str, list[str]] = kw["turn"]
        self.start_turn: dict[str, list[str]] = kw["start_turn"]
        self.small, self.large = kw["small"], kw["large"]
        self.floor: dict[str, list[str]] = kw["floor"]  # floor material -> its adjectives
        self.colour: dict[str, list[str]] = kw["colour"]  # colour name -> how it is written
        self.parts: dict[str, list[str]] = kw["parts"]  # part -> its nouns
        self.side: list[str] = kw["side"]  # frames for passing a landmark on a side: {pass} {obj} {side}
        self.metres: list[str] = kw["metres"]
        self.about: list[str] = kw["about"]
        # From version 4 (empty lists and dicts: the claim is not made, and no random draw is spent on it).
        self.version: int = kw.get("version", 2)
        self.stop_frames: list[str] = kw.get("stop_frames", STOP_FRAMES)
        self.doors_pass: list[str] = kw.get("doors_pass", ["pass", "walk past", "go past"])
        self.feet: list[str] = kw.get("feet", [])  # distances also in feet
        self.shapes: dict[str, list[str]] = kw.get("shapes", {})  # room shape -> its adjectives
        self.sizes: dict[str, list[str]] = kw.get("sizes", {})  # object size word (OBJECT_SIZE) -> how it is written
        self.words: tuple[int, int, int] = kw.get("words", (MIN_WORDS, MAX_WORDS, TARGET_WORDS))  # the length fit
        # From version 5 (empty: not said).
        self.hall_enter: list[str] = kw.get("hall_enter", [])  # 'walk down the corridor'
        self.enter_turn: list[str] = kw.get("enter_turn", [])  # 'after entering {room}', then the turn
        self.room_end: list[str] = kw.get("room_end", [])  # '{stop} at the end of {room}'
        self.last: list[str] = kw.get("last", [])  # 'the last doorway'
        self.sharp: dict[str, list[str]] = kw.get("sharp", {})  # a turn of 110 degrees or more
        self.degrees: list[str] = kw.get("degrees", [])  # '{turn} {about} {n} degrees to your {side}'
        self.clock: list[str] = kw.get("clock", [])  # 'turn to your {n} o'clock'
        self.again: list[str] = kw.get("again", [])  # the path's previous turn went the same way
        self.tones: dict[str, list[str]] = kw.get("tones", {})  # 'dark', 'light' -> how they are written
        self.group: list[str] = kw.get("group", [])  # '{pass} the {n} {things} on your {side}'

    def extended(self, **more) -> "Lexicon":
        """A copy with more words: each list gets its new entries appended, each dict's lists theirs (the
        version and the length window are replaced)."""
        kw = {}
        for k, v in vars(self).items():
            add = more.pop(k, None)
            if add is None:
                kw[k] = v
            elif k in ("version", "words"):
                kw[k] = add
            elif isinstance(v, dict):
                kw[k] = {key: list(v.get(key, [])) + [w for w in add.get(key, []) if w not in v.get(key, [])]
                         for key in sorted(set(v) | set(add))}
            else:
                kw[k] = list(v) + [w for w in add if w not in v]
        if more:
            raise KeyError(f"no lexicon field {sorted(more)}")
        return Lexicon(**kw)


LEX2 = Lexicon(objects=OBJECT_NOUNS, rooms=ROOM_NOUNS, walk=WALK, exit=EXIT, enter=ENTER, through_door=THROUGH_DOOR,
               through_opening=THROUGH_OPENING, pass_=PASS, stop=STOP, next_to=NEXT_TO, join=JOIN,
               straight_on=STRAIGHT_ON, turn=TURN_WORDS, start_turn=START_TURN, small=SMALL, large=LARGE,
               floor={m: [m] for m in ("wooden", "carpeted", "tiled", "stone")},
               colour={}, parts={k: [v] for k, v in PART_NOUNS.items()}, side=["{pass} {obj} on your {side}"],
               metres=["metres"], about=["about"])

# Version 3: more of what R2R's writers say, on the same claims. Every noun still names one category (a test
# checks), every adjective stays the attribute it stands for.
LEX3 = LEX2.extended(
    objects={
        "armchair": ["recliner", "club chair"], "bathtub": ["bathing tub"], "bookshelf": ["shelving unit", "book rack"],
        "coat_rack": ["hat stand", "hat rack", "coat hanger"], "coffee_table": ["low table", "cocktail table"],
        "console_table": ["side table", "entry table"], "counter": ["work surface"],
        "desk": ["computer desk", "work desk"], "dining_table": ["dinner table", "eating table"],
        "fridge": ["freezer", "fridge freezer"], "lamp": ["standing lamp", "standard lamp", "lampstand"],
        "nightstand": ["night table", "bedside cabinet", "night stand"],
        "office_chair": ["swivel chair", "computer chair", "task chair"],
        "picture": ["photo", "photograph", "print", "poster", "wall art", "framed print"],
        "plant": ["pot plant", "indoor plant", "leafy plant"], "rug": ["mat", "area rug", "floor rug"],
        "shelf": ["ledge", "wall shelving"], "shower": ["shower cubicle", "shower enclosure", "shower cabin"],
        "sink": ["basin", "wash basin", "hand basin"], "sofa": ["settee", "loveseat"],
        "stove": ["range", "hob", "cooktop", "stovetop"], "toilet": ["loo", "lavatory", "wc"],
        "tv_stand": ["tv cabinet", "media console", "tv unit", "entertainment unit", "tv bench"],
        "wardrobe": ["armoire", "clothes cupboard", "clothes closet"],
        "washing_machine": ["laundry machine", "clothes washer"],
        "bench": ["entryway bench", "seating bench"], "dishwasher": ["dish washer", "dishwashing machine"],
        "dresser": ["chest", "bureau"], "dryer": ["clothes dryer", "drying machine"],
        "filing_cabinet": ["file drawers", "filing drawers"], "fireplace": ["mantelpiece", "fire surround"],
        "laundry_basket": ["laundry hamper", "clothes basket"], "mirror": ["looking glass"],
        "ottoman": ["pouf", "footrest"], "piano": ["keyboard instrument"], "radiator": ["heating unit"],
        "shoe_rack": ["shoe stand", "shoe storage"], "side_table": ["occasional table", "accent table"],
        "sideboard": ["credenza", "buffet cabinet"], "towel_rail": ["towel bar", "towel holder"],
        "trash_can": ["garbage can", "rubbish bin", "waste bin"], "wall_clock": ["timepiece"],
        "staircase": ["set of stairs"], "kitchen_island": ["breakfast bar"],
        "ceiling_fan": ["overhead fan"], "chandelier": ["pendant light", "hanging light"],
        "cabinet": ["storage cabinet", "storage cupboard"], "umbrella_stand": ["umbrella holder"],
        "exercise_bike": ["spin bike"], "treadmill": ["running machine"],
        "ironing_board": ["ironing table"], "bean_bag": ["floor cushion"], "whiteboard": ["dry-erase board"],
        "bicycle": ["push bike"], "speaker": ["floor speaker", "stereo speaker"],
        "globe": ["world globe"], "sculpture": ["figure"], "floor_vase": ["urn"],
        "wine_rack": ["bottle rack"], "dressing_table": ["makeup table"]},
    rooms={"living_room": ["den", "front room", "tv room"], "bedroom": ["guest room", "sleeping room"],
           "kitchen": ["cooking area"], "dining_room": ["eating area", "dining space"],
           "hallway": ["walkway"], "office": ["work room", "office space"],
           "laundry_room": ["laundry area"]},
    walk=["stroll", "wander", "amble", "continue", "keep walking", "keep going", "press on", "advance"],
    exit=["walk out of", "move out of", "make your way out of", "exit out of", "come out of"],
    enter=["wander into", "stroll into", "arrive in", "end up in", "find yourself in", "cross into"],
    through_door=["walk through the door", "head through the doorway", "cross the threshold", "use the doorway",
                  "go out the door"],
    through_opening=["cross through the open archway", "go through the wide gap", "walk through the open space"],
    pass_=["walk alongside", "skirt", "go around", "move along", "slip past", "proceed past", "carry on past"],
    stop=["stop moving", "come to a halt", "stand still", "end", "wait", "remain"],
    next_to=["directly beside", "just beside", "adjacent to", "very near", "immediately beside"],
    join=["from that point,", "subsequently,", "following this,", "when you get there,", "at this point,",
          "after doing so,", "shortly after,", "continuing on,", "after which", "and then"],
    straight_on=["go straight forward", "keep heading straight", "walk directly ahead", "continue forward",
                 "go onward", "proceed straight"],
    turn={"left": ["turn towards the left", "make a left turn", "take a left turn", "pivot left", "rotate left"],
          "right": ["turn towards the right", "make a right turn", "take a right turn", "pivot right", "rotate right"],
          "around": ["make a u-turn", "turn round", "spin around", "double back"],
          "slight left": ["turn a little left", "edge left", "curve left"],
          "slight right": ["turn a little right", "edge right", "curve right"]},
    start_turn={"straight": ["proceed forward", "move ahead", "set off forward"],
                "around": ["turn around to face behind you", "spin around"],
                "left": ["face to your left", "turn towards your left", "pivot to your left"],
                "right": ["face to your right", "turn towards your right", "pivot to your right"],
                "slight left": ["angle yourself slightly left", "shift slightly to the left"],
                "slight right": ["angle yourself slightly right", "shift slightly to the right"]},
    small=["tiny", "modest", "cramped"], large=["huge", "generous", "sizeable"],
    floor={"wooden": ["hardwood", "wood"], "tiled": ["tile"]},
    colour={"grey": ["gray"]},
    parts={"duvet": ["comforter", "bedspread", "quilt"], "pillow": ["pillowcases"], "sheet": ["bedsheets"],
           "cushion": ["throw pillows"], "shade": ["lampshade"], "pot": ["planter", "flowerpot"], "bloom": ["blooms"],
           "leaves": ["foliage"], "seat": ["seat cushion"], "coat": ["jackets"],
           "top": ["tabletop", "surface"]},
    side=["{pass} {obj}, keeping it on your {side}", "{pass} {obj}, which should be on your {side}",
          "{pass} {obj}, with it on your {side}", "{pass} {obj} to your {side}", "{pass} {obj} on the {side} side",
          "{pass} {obj} on your {side}-hand side"],
    metres=["meters", "metres"], about=["roughly", "approximately", "around", "some"], version=3,
)

# Version 4: new claims (a room's shape, an object's size against its category, distances also in feet, to the
# nearest five), more frames for the stop and for passing, and R2R's length (14-30 words, aiming at 25).
LEX4 = LEX3.extended(
    version=4, words=(14, 30, 25),
    feet=["feet"],
    shapes={"long": ["long", "elongated", "narrow"], "square": ["square", "squarish"]},
    sizes={"single": ["single", "twin"], "double": ["double"], "two-seater": ["two-seater", "two-seat"],
           "three-seater": ["three-seater", "three-seat"], "short": ["short"], "tall": ["tall"],
           "narrow": ["narrow", "slim"], "wide": ["wide", "broad"], "small": ["small", "little"],
           "large": ["large", "big"], "long": ["long"]},
    stop_frames=["your destination is {next} {obj}", "you will find your goal {next} {obj}",
                 "{stop} once you have reached {obj}", "the end point is {next} {obj}",
                 "walk up to {obj} and {stop} there", "approach {obj} and {stop}", "{stop} when you get to {obj}",
                 "keep going until you reach {obj}, then {stop}", "{stop} as you arrive at {obj}",
                 "your final position is {next} {obj}", "you should {stop} {next} {obj}",
                 "{stop} there, {next} {obj}", "go up to {obj} and {stop}", "the goal is to {stop} {next} {obj}"],
    doors_pass=["walk by", "move past", "continue past", "keep going past", "head past"],
    walk=["navigate", "cross over", "make your way over", "walk on", "go on", "head on over"],
    enter=["pass into", "go inside", "step inside", "head inside", "duck into", "slip into", "walk through into"],
    exit=["step outside of", "walk away from", "move away from"],
    pass_=["walk beyond", "go beyond", "move beyond", "head by", "saunter past", "file past"],
    join=["when that is done,", "with that done,", "now that you are there,", "as soon as you are there,",
          "once you have done that,", "having done that,", "from this spot,", "from that spot,"],
    straight_on=["go on straight", "keep on going straight", "maintain your direction",
                 "continue in the same direction", "stay on course", "carry on in a straight line"],
    stop=["come to rest", "end your walk", "stop and wait", "halt and wait", "finish your walk"],
    side=["{pass} {obj}, leaving it on your {side}", "{pass} {obj}, which you will see on your {side}",
          "{pass} {obj}, so that it is on your {side}", "{pass} {obj}, with it to your {side}"],
    start_turn={"straight": ["walk straight forward", "head straight", "set off straight ahead", "begin moving forward"],
                "around": ["turn yourself around", "about-face"],
                "left": ["begin by facing left", "swivel to your left"],
                "right": ["begin by facing right", "swivel to your right"]},
    through_door=["go out through the doorway", "walk out the door", "pass through the doorway", "exit through the door"],
    about=["close to", "just about", "maybe"],
)
# Version 5: new claims with their own words (a turn in degrees or on the clock face, a sharp turn, a turn
# 'again', several objects of a kind passed together, the end of a hallway, the last doorway), generator 4's
# things (windows, stairs, ceiling fixtures...: their nouns are in the lists above), frames that people use
# for hallways, for a turn on entering a room, and contractions.
LEX5 = LEX4.extended(
    version=5,
    hall_enter=["walk down", "head down", "go down", "follow", "walk along", "continue along", "make your way down",
                "go along", "walk the length of", "proceed down"],
    enter_turn=["after entering {room}", "once inside {room}", "upon entering {room}", "as you enter {room}",
                "on entering {room}", "once you reach {room}", "when you reach {room}", "after you get into {room}",
                "as soon as you are in {room}", "having entered {room}"],
    room_end=["{stop} at the end of {room}", "{stop} at the far end of {room}", "walk to the end of {room} and {stop}",
              "go all the way to the end of {room} and {stop} there", "{stop} when you reach the end of {room}"],
    last=["last", "final"],
    tones={"dark": ["dark", "deep"], "light": ["light", "pale"]},
    sharp={"left": ["take a sharp left", "make a sharp left turn", "turn sharply to the left", "hook a hard left"],
           "right": ["take a sharp right", "make a sharp right turn", "turn sharply to the right", "hook a hard right"]},
    degrees=["turn {about} {n} degrees to your {side}", "make a {n}-degree turn to the {side}",
             "rotate {about} {n} degrees {side}", "turn {side} by {about} {n} degrees"],
    clock=["turn to your {n} o'clock", "face your {n} o'clock", "head towards your {n} o'clock"],
    again=["again", "once more", "one more time"],
    group=["{pass} the {n} {things} on your {side}", "{pass} {n} {things} on your {side}",
           "{pass} a group of {n} {things} on your {side}", "{pass} the {n} {things}, keeping them on your {side}"],
    stop_frames=["you're done when you are {next} {obj}", "you'll find your goal {next} {obj}",
                 "that's your goal: {stop} {next} {obj}", "you've arrived once you're {next} {obj}",
                 "you'll {stop} {next} {obj}", "{stop} {next} {obj}; that's where you finish",
                 "{stop} directly {next} {obj}",
                 "make sure you {stop} {next} {obj}", "your walk ends {next} {obj}",
                 "your route ends {next} {obj}", "the journey is complete once you are {next} {obj}",
                 "your target is the spot {next} {obj}", "{stop} once you are standing {next} {obj}",
                 "you are finished when you reach {obj}", "the endpoint is {next} {obj}"],
    side=["keep going, passing {obj} on your {side}", "walk on, passing {obj} to your {side}",
          "{pass} {obj} along your {side}"],
    walk=["continue walking", "keep heading", "step", "venture", "keep moving", "wander on"],
    enter=["go on into", "walk on into", "step through into", "make your way inside", "head on into", "get into",
           "pop into", "nip into"],
    exit=["walk out from", "step out from", "head out from", "exit from", "get out from", "come out from", "vacate"],
    pass_=["walk along past", "continue by", "go along past", "pass alongside", "head along past", "brush past",
           "sweep past"],
    stop=["come to a standstill", "pause and wait", "stand and wait", "stop your walk", "hold your position",
          "stay put", "stop and stay"],
    next_to=["by the side of", "close beside", "near to", "within reach of", "nearby to"],
    join=["after that is done,", "when you have done that,", "moving on,", "from there on,", "moving along,",
          "carrying on,", "soon after,", "a little further on,", "afterward,", "later,",
          "straight after that,"],
    straight_on=["keep walking straight", "go straight on", "continue straight ahead", "head straight on",
                 "keep going forward", "stay straight", "move straight forward", "forge ahead", "proceed onwards"],
    turn={"left": ["take a left-hand turn", "go to your left", "head left"],
          "right": ["take a right-hand turn", "go to your right", "head right"],
          "around": ["turn back around", "spin round"]},
    start_turn={"straight": ["start walking straight", "step forward", "move forward", "head off straight",
                             "set out forward", "go forwards", "walk onwards"],
                "left": ["start by facing left", "turn so you face left"],
                "right": ["start by facing right", "turn so you face right"]},
    rooms={"living_room": ["living area", "sitting area", "lounge area", "great room", "parlour"],
           "kitchen": ["kitchen area"], "bedroom": ["sleeping quarters", "spare room"], "bathroom": ["powder room"],
           "dining_room": ["dinette"], "hallway": ["entry hall", "lobby"], "office": ["study area"],
           "laundry_room": ["laundry", "utility area"]},
    objects={
        "armchair": ["wingback chair"], "bathtub": ["soaking tub"], "bed": ["bedstead"], "chair": ["side chair"],
        "coat_rack": ["coat tree"], "coffee_table": ["centre table"], "console_table": ["entrance table"],
        "counter": ["benchtop"], "desk": ["workstation"], "fridge": ["icebox"], "lamp": ["reading lamp"],
        "nightstand": ["bedside locker"], "office_chair": ["rolling chair", "wheeled chair"],
        "picture": ["picture frame", "wall hanging"], "plant": ["greenery"], "shelf": ["floating shelf"],
        "shower": ["shower booth"], "sink": ["washstand"], "sofa": ["divan", "chesterfield"],
        "stove": ["cooking range"], "toilet": ["commode", "toilet bowl"], "tv_stand": ["media unit", "tv table"],
        "wardrobe": ["clothes press"], "washing_machine": ["front loader"], "dishwasher": ["dish machine"],
        "dresser": ["tallboy"], "dryer": ["drier"], "filing_cabinet": ["document cabinet"],
        "fireplace": ["chimney breast"], "laundry_basket": ["washing basket"], "ottoman": ["hassock", "foot stool"],
        "radiator": ["heating panel"], "shoe_rack": ["shoe organizer"], "sideboard": ["server"],
        "towel_rail": ["towel hanger"], "trash_can": ["dustbin"], "chandelier": ["ceiling light"],
        "whiteboard": ["marker board"], "sculpture": ["statuette"], "wine_rack": ["wine holder"],
        "guitar": ["acoustic guitar"], "kitchen_island": ["centre island"], "cabinet": ["storage unit"]},
)
LEXICONS = {lex.version: lex for lex in (LEX2, LEX3, LEX4, LEX5)}
GROUP_DISTANCE = 2.0  # metres from an edge for the objects of 'walk past the two chairs on your left'
ROOM_END_DISTANCE = 1.5  # metres from the far end of a long hallway for 'the end of the hallway'
SHARP_TURN = 110.0  # degrees: 'a sharp left'
DEGREE_WORDS = {45: ["forty-five"], 90: ["ninety"], 135: ["a hundred and thirty-five", "one hundred and thirty-five"],
                180: ["a hundred and eighty", "one hundred and eighty"]}


def room_size(idx: SceneIndex, rid: str) -> str | None:
    """'small', 'large' or None: the room's floor area against :data:`ROOM_SIZE`."""
    r = idx.rooms[rid]
    lo, hi = ROOM_SIZE.get(r["type"], (0.0, float("inf")))
    a = polygon_area(r["polygon"])
    return "small" if a <= lo else "large" if a >= hi else None


def object_dims(o: dict) -> dict[str, float]:
    """An object's bounding box as 'long' (its longer horizontal side), 'short' and 'height', in metres."""
    lo, hi = o["bbox"]["min"], o["bbox"]["max"]
    dx, dy, dz = hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]
    return {"long": max(dx, dy), "short": min(dx, dy), "height": dz}


def object_size(idx: SceneIndex, oid: str) -> str | None:
    """The size word of :data:`OBJECT_SIZE` that fits object ``oid`` against its category, or None."""
    o = idx.objects[oid]
    if o["category"] not in OBJECT_SIZE:
        return None
    dim, (lo_word, lo), (hi_word, hi) = OBJECT_SIZE[o["category"]]
    v = object_dims(o)[dim]
    return lo_word if v <= lo else hi_word if v >= hi else None


def room_shape(idx: SceneIndex, rid: str) -> str | None:
    """'long' (a rectangle at least :data:`LONG_ROOM` times as long as wide), 'square' (within :data:`SQUARE_ROOM`)
    or None; rooms that are not rectangles have none."""
    poly = idx.rooms[rid]["polygon"]
    if len(poly) != 4:
        return None
    xs, ys = [q[0] for q in poly], [q[1] for q in poly]
    a, b = max(xs) - min(xs), max(ys) - min(ys)
    if abs(polygon_area(poly) - a * b) > 1e-6 * max(a * b, 1.0):  # not axis-aligned
        return None
    r = max(a, b) / max(min(a, b), 1e-9)
    return "long" if r >= LONG_ROOM else "square" if r <= SQUARE_ROOM else None


def polygon_area(poly) -> float:
    x, y = np.array([p[0] for p in poly], float), np.array([p[1] for p in poly], float)
    return float(0.5 * abs(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1))))


def wall_gaps(idx: SceneIndex, oid: str) -> list[tuple[float, np.ndarray]]:
    """Per wall of the object's room: the gap (m) between the wall and the object's footprint, and the wall's direction."""
    o = idx.objects[oid]
    lo, hi = o["bbox"]["min"], o["bbox"]["max"]
    corners = [(lo[0], lo[1]), (lo[0], hi[1]), (hi[0], lo[1]), (hi[0], hi[1])]
    poly = idx.rooms[o["room"]]["polygon"]
    out = []
    for a, b in zip(poly, poly[1:] + poly[:1]):
        gap = min(point_segment_distance((x, y, 0.0), (a[0], a[1], 0.0), (b[0], b[1], 0.0))[0] for x, y in corners)
        d = np.array([b[0] - a[0], b[1] - a[1]], float)
        out.append((gap, d / max(np.linalg.norm(d), 1e-9)))
    return out


def placement(idx: SceneIndex, oid: str) -> str | None:
    """'corner' (against two walls that meet), 'wall' (against one), 'middle' (clear of every wall) or None."""
    if idx.objects[oid]["category"] in ("picture", "rug", "shelf", "mirror", "wall_clock", "towel_rail", "radiator",
                                        "window", "whiteboard", "ceiling_fan", "chandelier"):
        # on a wall or the floor by nature
        return None
    gaps = wall_gaps(idx, oid)
    near = [d for g, d in gaps if g <= WALL_GAP]
    if any(abs(float(a @ b)) < 0.3 for i, a in enumerate(near) for b in near[i + 1 :]):
        return "corner"
    if near:
        return "wall"
    if all(g >= MIDDLE_GAP for g, _ in gaps):
        return "middle"
    return None


def plural(noun: str) -> str:
    """'chair' -> 'chairs', 'couch' -> 'couches', 'shelf' -> 'shelves', 'bookshelf' -> 'bookshelves'."""
    if noun.endswith("shelf"):
        return noun[:-1] + "ves"
    if noun.endswith(("ch", "sh", "ss", "x")):
        return noun + "es"
    if noun.endswith("y") and noun[-2] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def noun_kinds() -> dict[str, str]:
    """Every noun phrase (plurals included) -> the object category or room type it names."""
    out = {}
    for lex in LEXICONS.values():
        for cat, ns in lex.objects.items():
            for n in ns:
                out[n] = out[plural(n)] = cat
        for t, ns in lex.rooms.items():
            for n in ns:
                out[n] = t
    return out


def phrases() -> tuple[list[str], set[str], set[str]]:
    """Every object and room phrase the generator can say (longest first), for the truth test's text check."""
    objs = {n for lex in LEXICONS.values() for ns in lex.objects.values() for n in ns}
    objs |= {plural(n) for n in objs}
    rooms = {n for lex in LEXICONS.values() for ns in lex.rooms.values() for n in ns}
    return sorted(objs | rooms, key=len, reverse=True), objs, rooms


class _Builder:
    """Sentence parts and the claims they make; knows the scene's attributes."""

    def __init__(self, idx: SceneIndex, attrs: dict, rng: np.random.Generator, lean: bool = False,
                 lex: Lexicon | None = None):
        self.idx, self.attrs, self.rng = idx, attrs, rng
        self.lex = lex or LEX2
        self.lean = lean  # a redraw for length: optional attributes left out
        self.claims: list[dict] = []

    def pick(self, options):
        return options[int(self.rng.integers(len(options)))]

    def pick1(self, options):
        """As :meth:`pick`, but a single option takes no draw (so version 2's stream of draws is unchanged
        where version 3 added a choice)."""
        return options[0] if len(options) == 1 else self.pick(options)

    def room(self, rid: str, describe: bool = False) -> str:
        """'the kitchen', or with an attribute the renders show: 'the carpeted bedroom', 'the bedroom with blue walls'."""
        noun = self.pick(self.lex.rooms[self.idx.room_type(rid)])
        self.claims.append({"kind": "room", "room": rid, "noun": noun})
        size = room_size(self.idx, rid)
        said_size = False
        if describe and size and not self.lean and self.rng.random() < 0.5:
            self.claims.append({"kind": "room_size", "room": rid, "size": size})
            noun = f"{self.pick(self.lex.small if size == 'small' else self.lex.large)} {noun}"
            said_size = True
        shape = room_shape(self.idx, rid) if describe and self.lex.shapes and not self.lean and not said_size else None
        if shape and self.rng.random() < 0.35:  # version 4: 'the long hallway', 'the square bedroom'
            self.claims.append({"kind": "room_shape", "room": rid, "shape": shape})
            noun = f"{self.pick(self.lex.shapes[shape])} {noun}"
        floor, walls = self.attrs["floors"].get(rid), self.attrs["walls"].get(rid)
        counts: dict[str, int] = {}
        for o in self.idx.objects_in(rid):
            counts[o["category"]] = counts.get(o["category"], 0) + 1
        if describe and not self.lean and self.rng.random() < 0.35:
            opts = []
            if floor:
                opts += [("floor_pre", floor), ("floor_post", floor)]
            if walls:
                opts.append(("walls", walls))
            opts += [("has", c) for c in sorted(counts) if c in OBJECT_NOUNS and c != "rug"]
            if not opts:
                return f"the {noun}"
            how, val = self.pick(opts)
            if how == "has":  # 'the dining room with four chairs', 'the bedroom with a wardrobe'
                n = counts[val]
                self.claims.append({"kind": "room_has", "room": rid, "category": val, "count": n})
                word = self.pick(self.lex.objects[val])
                what = f"{'an' if word[0] in 'aeiou' else 'a'} {word}" if n == 1 else f"{NUMBERS.get(n, str(n))} {plural(word)}"
                return f"the {noun} with {what}"
            if how == "walls":
                self.claims.append({"kind": "walls", "room": rid, "colour": val})
                return f"the {noun} with {self.colour(val)} walls"
            self.claims.append({"kind": "floor", "room": rid, "material": val})
            word = self.pick1(self.lex.floor.get(val, [val]))
            if how == "floor_pre":
                return f"the {word} {noun}" if val == word and val != "stone" else f"the {noun} with the {word} floor"
            return f"the {noun} with the {word} floor"
        return f"the {noun}"

    def colour(self, name: str) -> str:
        """How a colour name is written (version 3 also spells grey 'gray')."""
        return self.pick(self.lex.colour[name]) if name in self.lex.colour else name

    def referable(self, oid: str) -> tuple[str | None, str | None] | None:
        """How object ``oid`` can be named uniquely in its room: (colour or None, category); None if it cannot."""
        o = self.idx.objects[oid]
        same = [x for x in self.idx.objects_in(o["room"]) if x["category"] == o["category"]]
        colour = self.attrs["objects"].get(oid)
        if len(same) == 1:
            return colour, o["category"]
        if colour and sum(self.attrs["objects"].get(x["id"]) == colour for x in same) == 1:
            return colour, o["category"]
        return None

    def obj(self, oid: str, need_colour: bool = False) -> str:
        colour, cat = self.referable(oid)
        o = self.idx.objects[oid]
        unique_cat = sum(x["category"] == cat for x in self.idx.objects_in(o["room"])) == 1
        say_colour = colour is not None and (not unique_cat or need_colour or (not self.lean and self.rng.random() < 0.5))
        noun = self.pick(self.lex.objects[cat])
        claim = {"kind": "object", "object": oid, "noun": noun, **({"colour": colour} if say_colour else {})}
        size = object_size(self.idx, oid) if self.lex.sizes and not self.lean else None
        adj = ""
        if size and self.rng.random() < 0.35:  # version 4: 'the double bed', 'the tall green plant'
            claim["size"] = size
            adj = self.pick(self.lex.sizes[size]) + " "
        tone = self.attrs.get("tones", {}).get(oid) if say_colour and self.lex.tones and not self.lean else None
        if tone and self.rng.random() < 0.4:  # version 5: 'the dark blue sofa'
            claim["tone"] = tone
            adj += self.pick(self.lex.tones[tone]) + " "
        text = f"the {adj}{self.colour(colour)} {noun}" if say_colour else f"the {adj}{noun}"
        parts = self.attrs.get("parts", {}).get(oid) or {}
        cache = self.attrs.setdefault("placement", {})  # per scene: computed once per object
        where = cache[oid] if oid in cache else cache.setdefault(oid, placement(self.idx, oid))
        if where and not self.lean and self.rng.random() < 0.3:  # 'the plant in the corner'
            claim["placement"] = where
            text += {"corner": " in the corner", "wall": self.pick([" against the wall", " by the wall"]),
                     "middle": self.pick([" in the middle of the room", " in the centre of the room"])}[where]
        elif parts and not self.lean and self.rng.random() < 0.35:  # a part the renders show: 'the bed with the blue duvet'
            part = self.pick(sorted(parts))
            word = self.pick1(self.lex.parts.get(part, [PART_NOUNS[part]]))
            claim.update(part=part, part_colour=parts[part])
            plural = word.endswith("s") and word != "canvas"
            c = self.colour(parts[part])
            text += f" with {c} {word}" if plural else f" with the {c} {word}"
        self.claims.append(claim)
        return text


def _straight_runs(d: PathDescription) -> list[tuple[int, int]]:
    """(first node, last node) of each run of two or more straight edges (no turn at the nodes between)."""
    straight = {k for k, c, _ in d.turns if c == "straight"}
    runs, a = [], 0
    for k in range(1, len(d.path)):
        if k == len(d.path) - 1 or k not in straight:
            if k - a >= 2:
                runs.append((a, k))
            a = k
    return runs


def passed_doors(idx: SceneIndex, d: PathDescription) -> dict[int, list[tuple[str, str]]]:
    """Per edge, the doors (kind 'door', not walked through) beside it: (door id, side)."""
    through = {door for _, door in d.doors} | {idx.vp_door[v] for v in d.path if v in idx.vp_door}
    out: dict[int, list[tuple[str, str]]] = {}
    for k in range(len(d.path) - 1):
        p, q = idx.vp_pos[d.path[k]], idx.vp_pos[d.path[k + 1]]
        for did, door in idx.doors.items():
            if did in through or door.get("kind") != "door":
                continue
            c = np.array([door["center"][0], door["center"][1], 0.0])
            dist, t = point_segment_distance(c, p, q)
            if dist <= DOOR_PASS_DISTANCE and 0.1 < t < 0.9:
                out.setdefault(k, []).append((did, side_of(p, q, c)))
    return out


def _between(b: _Builder, d: PathDescription, marks) -> tuple[int, str, str] | None:
    """An edge with a nameable landmark on each side: (edge, left object, right object)."""
    by_edge: dict[int, dict[str, list]] = {}
    for lm in marks:
        if lm.distance <= BETWEEN_DISTANCE:
            by_edge.setdefault(lm.edge, {}).setdefault(lm.side, []).append(lm)
    for k in sorted(by_edge):
        sides = by_edge[k]
        if sides.get("left") and sides.get("right"):
            left, right = sides["left"][0], sides["right"][0]
            if b.idx.objects[left.object_id]["category"] != b.idx.objects[right.object_id]["category"]:
                return k, left.object_id, right.object_id
    return None


def _landmarks(b: _Builder, d: PathDescription):
    """Landmarks that can be named uniquely in their room, one per category, not the stop object."""
    seen, out = set(), []
    for lm in d.landmarks:
        if lm.object_id == d.stop_object or lm.category in seen or b.referable(lm.object_id) is None:
            continue
        seen.add(lm.category)
        out.append(lm)
    return out


def _stop(b: _Builder, d: PathDescription, with_room: bool | None = None) -> str:
    b.claims.append({"kind": "stop_room", "room": d.stop_room})
    if b.lex.room_end and not b.lean and room_end(b.idx, d) and b.rng.random() < 0.6:  # version 5
        b.claims.append({"kind": "room_end", "room": d.stop_room})
        return b.pick(b.lex.room_end).format(stop=b.pick(b.lex.stop), room=b.room(d.stop_room)) + "."
    if d.stop_object and b.referable(d.stop_object) is not None:
        b.claims.append({"kind": "stop_object", "object": d.stop_object})
        obj = b.obj(d.stop_object)
        frame = b.pick(b.lex.stop_frames)
        text = frame.format(stop=b.pick(b.lex.stop), next=b.pick(b.lex.next_to), obj=obj)
        closed = frame.endswith(("done", "there", "finish")) or frame.startswith(("that is", "you have"))  # no room after these
        if not closed and (with_room or (with_room is None and b.rng.random() < 0.4)):
            return f"{text} in {b.room(d.stop_room)}."
        return text + "."
    return f"{b.pick(b.lex.stop)} once you are in {b.room(d.stop_room)}."


def _turn_v5(b: _Builder, turn: str, delta: float, claim: dict, previous: str | None) -> str | None:
    """Version 5's ways to say a left or right turn (or turning around), adding their fields to ``claim``:
    in degrees (to the nearest 45), on the clock face (to the nearest hour), 'sharp' (110 degrees or more),
    and 'again' (the path's previous left / right / around turn went the same way). None: say it as before."""
    if b.lex.version < 5 or b.lean:
        return None
    a = abs(delta)
    u = b.rng.random()
    text = None
    if turn in ("left", "right") and u < 0.25:
        n = int(45 * round(a / 45))
        claim["degrees"] = n
        text = b.pick(b.lex.degrees).format(about=b.pick(b.lex.about), n=b.pick(DEGREE_WORDS[n]), side=turn)
    elif turn in ("left", "right") and u < 0.35:
        hour = int(round(delta / 30)) % 12 or 12
        claim["clock"] = hour
        text = b.pick(b.lex.clock).format(n=NUMBERS[hour])
    elif turn in ("left", "right") and a >= SHARP_TURN and u < 0.6:
        claim["sharp"] = True
        text = b.pick(b.lex.sharp[turn])
    if previous == turn and turn in ("left", "right") and b.rng.random() < 0.5:
        claim["again"] = True
        text = f"{text or b.pick(b.lex.turn[turn])} {b.pick(b.lex.again)}"
    return text


def side_groups(idx: SceneIndex, d: PathDescription) -> dict[int, list[tuple[str, str, list[str]]]]:
    """Per edge, the categories of which two or more objects stand beside it on one side, within
    :data:`GROUP_DISTANCE` (and between its first and last 5%) in the rooms seen from its ends:
    (category, side, object ids). Flat things (rugs) are left out."""
    from .describe import LANDMARK_CATEGORIES_SKIP

    out: dict[int, list[tuple[str, str, list[str]]]] = {}
    for k in range(len(d.path) - 1):
        p, q = idx.vp_pos[d.path[k]], idx.vp_pos[d.path[k + 1]]
        seen = idx.visible_rooms(d.path[k]) | idx.visible_rooms(d.path[k + 1])
        near: dict[tuple[str, str], list[str]] = {}
        for o in idx.objects.values():
            if o["category"] in LANDMARK_CATEGORIES_SKIP or o["room"] not in seen:
                continue
            x = np.array([o["position"][0], o["position"][1], 0.0])
            dist, t = point_segment_distance(x, p, q)
            if dist <= GROUP_DISTANCE and 0.05 < t < 0.95:
                near.setdefault((o["category"], side_of(p, q, x)), []).append(o["id"])
        groups = [(c, sd, ids) for (c, sd), ids in sorted(near.items()) if len(ids) >= 2 and c in OBJECT_NOUNS]
        if groups:
            out[k] = groups
    return out


def room_end(idx: SceneIndex, d: PathDescription) -> bool:
    """True if the path ends at the far end of a long room (a hallway, most often), walking along it: the last
    viewpoint is within :data:`ROOM_END_DISTANCE` of the end the last edge walks towards, and that edge runs
    mostly along the room's long side."""
    rid = d.stop_room
    if room_shape(idx, rid) != "long" or len(d.path) < 2:
        return False
    poly = idx.rooms[rid]["polygon"]
    xs, ys = [q[0] for q in poly], [q[1] for q in poly]
    axis = 0 if max(xs) - min(xs) >= max(ys) - min(ys) else 1
    lo, hi = (min(xs), max(xs)) if axis == 0 else (min(ys), max(ys))
    a, z = idx.vp_pos[d.path[-2]], idx.vp_pos[d.path[-1]]
    step = np.asarray(z[:2], float) - np.asarray(a[:2], float)
    if abs(step[axis]) < 0.7 * float(np.linalg.norm(step)):
        return False
    gap = hi - z[axis] if step[axis] > 0 else z[axis] - lo
    return bool(gap <= ROOM_END_DISTANCE)


def step_by_step(idx: SceneIndex, d: PathDescription, attrs: dict, rng, detail: int = 3, lean: bool = False,
                 lex: Lexicon | None = None) -> Instruction:
    b = _Builder(idx, attrs, rng, lean, lex)
    out = []
    first_room = d.segments[0][0]
    b.claims.append({"kind": "initial_turn", "turn": d.initial_turn})
    start = b.pick(b.lex.start_turn[d.initial_turn])
    start = _turn_v5(b, d.initial_turn, d.initial_delta, b.claims[-1], None) or start
    door_side = _first_door_side(idx, d)
    if len(d.segments) > 1:
        if door_side and rng.random() < 0.6:
            k, side = door_side
            b.claims += [{"kind": "door_side", "node": k, "side": side}, {"kind": "door", "node": k}]
            out.append(f"{start} and {b.pick(b.lex.exit)} {b.room(first_room, describe=True)} through the door on your {side}.")
        else:
            out.append(f"{start} and {b.pick(b.lex.exit)} {b.room(first_room, describe=True)}.")
    else:
        out.append(f"{start} in {b.room(first_room, describe=True)}.")
    spans = [(0, len(b.claims))]  # per sentence: the claims it makes (b.claims[first:last])
    v5 = b.lex.version >= 5
    # Version 5 also says slight turns ('veer left'), on every other draw.
    slight = v5 and not b.lean and rng.random() < 0.5
    turns = {k: c for k, c, _ in d.turns if c in ("left", "right", "around") or (slight and c.startswith("slight"))}
    marks = _landmarks(b, d)
    between = _between(b, d, marks) if rng.random() < 0.7 else None
    in_between = set(between[1:]) if between else set()
    by_edge = {lm.edge: lm for lm in marks if lm.object_id not in in_between}
    runs = {a: z for a, z in _straight_runs(d)} if rng.random() < 0.7 else {}
    doors_beside = passed_doors(idx, d)
    seg_start = {s: r for r, s, _ in d.segments[1:]}
    door_nodes = [k for k, _ in d.doors]
    cache = attrs.setdefault("groups", {})  # per scene and path: the same for every draw of the length fit
    key = tuple(d.path)
    groups = (cache[key] if key in cache else cache.setdefault(key, side_groups(idx, d))) if v5 and not b.lean else {}
    used = 0
    for k in range(1, len(d.path)):
        clause, c0 = [], len(b.claims)
        entered = None  # version 5: the room entered at this node (not through a named doorway), for 'after entering'
        turn_at = None
        if k in seg_start:
            rid = seg_start[k]
            kind = idx.doors[idx.vp_door[d.path[k]]].get("kind", "door") if k in door_nodes else None
            if kind is not None and rng.random() < (0.9 if kind == "opening" else 0.6):
                b.claims.append({"kind": "door", "node": k})
                if kind == "opening":
                    b.claims.append({"kind": "door_kind", "node": k, "door_kind": "opening"})
                    through = b.pick(b.lex.through_opening)
                elif len(door_nodes) > 1 and door_nodes.index(k) < 3 and not b.lean and rng.random() < 0.5:
                    n = door_nodes.index(k) + 1
                    b.claims.append({"kind": "door_ordinal", "node": k, "ordinal": n})
                    word = ORDINALS[n]
                    if v5 and n == len(door_nodes) and rng.random() < 0.5:  # 'the last doorway'
                        b.claims[-1]["last"] = True
                        word = b.pick(b.lex.last)
                    through = f"{b.pick(['go', 'walk', 'pass'])} through the {word} doorway"
                else:
                    through = b.pick(b.lex.through_door)
                clause.append(f"{through} into {b.room(rid, describe=True)}")
            else:
                hall = v5 and idx.room_type(rid) == "hallway" and rng.random() < 0.5
                verb = b.pick(b.lex.hall_enter if hall else b.lex.enter)  # 'walk down the corridor'
                entered = b.room(rid, describe=True)
                clause.append(f"{verb} {entered}")
        if k in turns and k < len(d.path) - 1 and not (b.lean and clause and turns[k] != "around"):
            b.claims.append({"kind": "turn", "node": k, "turn": turns[k]})
            before = [j for j in turns if j < k]
            previous = turns[max(before)] if before else None
            delta = next(x for j, _, x in d.turns if j == k)
            clause.append(_turn_v5(b, turns[k], delta, b.claims[-1], previous) or b.pick(b.lex.turn[turns[k]]))
            turn_at = len(clause) - 1
        edge = k - 1
        if edge in runs and not clause and not b.lean:
            z = runs[edge]
            run = sum(d.edge_lengths[edge:z])
            metres = int(round(run))
            if metres >= 2:
                claim = {"kind": "distance", "from": edge, "to": z, "metres": metres}
                straight, about = b.pick(b.lex.straight_on), b.pick1(b.lex.about)  # version 2's order of draws
                feet = FEET_STEP * int(round(run * FEET_PER_METRE / FEET_STEP))
                if b.lex.feet and rng.random() < 0.5:  # version 4: 'for about twenty-five feet'
                    claim.update(unit="feet", value=feet)
                    amount = f"{number_word(feet)} {b.pick1(b.lex.feet)}"
                else:
                    amount = f"{NUMBERS.get(metres, str(metres))} {b.pick1(b.lex.metres)}"
                b.claims.append(claim)
                clause.append(f"{straight} for {about} {amount}")
        if edge in groups and used < detail and rng.random() < 0.5:  # version 5: 'walk past the two chairs'
            used += 1
            cat, side, ids = groups[edge][0]
            noun = b.pick([n for n in b.lex.objects[cat] if " of " not in n] or [cat.replace("_", " ")])
            b.claims.append({"kind": "side_group", "edge": edge, "side": side, "category": cat, "count": len(ids),
                             "noun": noun})
            clause.append(b.pick(b.lex.group).format(**{"pass": b.pick(b.lex.pass_)}, n=NUMBERS.get(len(ids), str(len(ids))),
                                                     things=plural(noun), side=side))
        elif between and between[0] == edge and used < detail:
            used += 1
            _, left, right = between
            b.claims.append({"kind": "between", "edge": edge, "left": left, "right": right})
            first, second = (left, right) if rng.random() < 0.5 else (right, left)
            clause.append(f"{b.pick(['walk', 'go', 'pass'])} between {b.obj(first)} and {b.obj(second)}")
        elif edge in by_edge and used < detail and rng.random() < 0.8:
            used += 1
            lm = by_edge[edge]
            if rng.random() < 0.6:
                b.claims.append({"kind": "side", "object": lm.object_id, "edge": lm.edge, "side": lm.side})
                clause.append(b.pick1(b.lex.side).format(**{"pass": b.pick(b.lex.pass_)}, obj=b.obj(lm.object_id),
                                                         side=lm.side))
            else:
                clause.append(f"{b.pick(b.lex.pass_)} {b.obj(lm.object_id)}")
        if edge in doors_beside and len(clause) < 2 and not b.lean:
            for side in ("left", "right"):
                n = sum(s == side for _, s in doors_beside[edge])
                if n:
                    b.claims.append({"kind": "doors_passed", "edge": edge, "side": side, "count": n})
                    clause.append(f"{b.pick(b.lex.doors_pass)} {'a door' if n == 1 else NUMBERS[n] + ' doors'} "
                                  f"on your {side}")
                    break
        if v5 and entered is not None and turn_at == 1 and len(clause) == 2 and rng.random() < 0.5:
            # version 5: 'after entering the kitchen, turn left' (the turn is made where the room is entered)
            out.append(f"{b.pick(b.lex.enter_turn).format(room=entered)}, {clause[1]}.")
            spans.append((c0, len(b.claims)))
        elif clause:
            out.append((" and ".join(clause) if len(clause) < 3 else ", ".join(clause[:-1]) + " and " + clause[-1]) + ".")
            spans.append((c0, len(b.claims)))
    c0 = len(b.claims)
    out.append(_stop(b, d))
    spans.append((c0, len(b.claims)))
    out = _within_words(out, spans, b)
    return Instruction(_join(out, b), "step", b.claims)


# Claims that say more than the route's skeleton (rooms, turns, the stop): kept first when a sentence must go.
RICH = {"side", "between", "distance", "doors_passed", "door_ordinal", "door_kind", "door_side", "room_has", "room_size",
        "room_shape", "floor", "walls", "side_group", "room_end"}
RICH_FIELDS = ("colour", "size", "part", "placement", "degrees", "clock", "sharp", "again", "last", "tone")


def _within_words(out: list[str], spans: list[tuple[int, int]], b: _Builder) -> list[str]:
    """Version 4: drop middle sentences, with their claims, until the instruction fits the length window.

    As people do, who leave out part of a route: the first and the stop sentences stay, and of the others
    the one that says least for its words goes first (a plain "walk past the chair" before a turn, a turn
    before a room with its floor, a landmark or a distance). At most half of the middle sentences go;
    a draw that needs more is returned whole, and the length fit draws again, with less detail. No random
    draw is made here, and what stays is true: each claim is about the path, not about the rest of the text.
    Versions 2 and 3 keep every sentence.
    """
    if b.lex.version < 4:
        return out
    hi = b.lex.words[1] - 2  # room for the connectives that joining adds
    words = [len(x.split()) for x in out]

    def value(i):
        cs = b.claims[spans[i][0]:spans[i][1]]
        rich = sum(c["kind"] in RICH or any(k in c for k in RICH_FIELDS) for c in cs)
        return (2 * rich + len(cs)) / words[i]

    keep = list(range(len(out)))
    may_drop = (len(out) - 2) // 2
    while sum(words[i] for i in keep) > hi and len(out) - len(keep) < may_drop:
        keep.remove(min(keep[1:-1], key=lambda i: (value(i), -i)))
    if sum(words[i] for i in keep) > hi:
        return out
    gone = {j for i in set(range(len(out))) - set(keep) for j in range(*spans[i])}
    b.claims[:] = [c for j, c in enumerate(b.claims) if j not in gone]
    return [out[i] for i in keep]


def _join(sentences: list[str], b: _Builder) -> str:
    """Sentences, some of them joined by a connective ("..., then ..."), capitalised."""
    out = []
    for k, s in enumerate(sentences):
        if 0 < k < len(sentences) - 1 and b.rng.random() < 0.35 and out and out[-1].endswith("."):
            out[-1] = out[-1][:-1] + f", {b.pick(['then', 'and then', 'and'])} {s}"
        else:
            out.append(s)
    return _sentence(out)


def landmark_first(idx: SceneIndex, d: PathDescription, attrs: dict, rng, detail: int = 3, lean: bool = False,
                   lex: Lexicon | None = None) -> Instruction:
    """Objects lead: the landmarks and rooms in the order the path meets them."""
    b = _Builder(idx, attrs, rng, lean, lex)
    out = []
    marks = _landmarks(b, d)[:detail]
    events = [(lm.edge + 0.5, "mark", lm) for lm in marks] + [(s, "room", r) for r, s, _ in d.segments[1:]]
    events.sort(key=lambda e: e[0])
    lead = marks[0] if marks and marks[0].edge <= 1 and d.initial_turn in ("straight", "slight left", "slight right") else None
    spans = []
    if lead is not None:
        keep_side = rng.random() < 0.5
        out.append(f"{b.pick(b.lex.walk)} toward {b.obj(lead.object_id)} and {b.pick(b.lex.pass_)} it"
                   + (f", keeping it on your {lead.side}." if keep_side else "."))
        if keep_side:
            b.claims.append({"kind": "side", "object": lead.object_id, "edge": lead.edge, "side": lead.side})
    else:
        b.claims.append({"kind": "initial_turn", "turn": d.initial_turn})
        out.append(f"{b.pick(['starting in', 'beginning in', 'from where you stand in', 'you start in', 'while in'])} "
                   f"{b.room(d.segments[0][0], describe=True)}, {b.pick(b.lex.start_turn[d.initial_turn])}.")
    spans.append((0, len(b.claims)))
    for _, kind, item in events:
        if kind == "mark" and item is lead:
            continue
        c0, c = len(b.claims), b.pick(b.lex.join)
        if kind == "mark":
            if rng.random() < 0.4:
                b.claims.append({"kind": "side", "object": item.object_id, "edge": item.edge, "side": item.side})
                out.append(f"{c} {b.pick(b.lex.pass_)} {b.obj(item.object_id)}, which will be on your {item.side}.")
            else:
                out.append(f"{c} {b.pick(b.lex.pass_)} {b.obj(item.object_id)}.")
        else:
            out.append(f"{c} {b.pick(b.lex.enter)} {b.room(item, describe=True)}.")
        spans.append((c0, len(b.claims)))
    c0 = len(b.claims)
    out.append(_stop(b, d))
    spans.append((c0, len(b.claims)))
    out = _within_words(out, spans, b)
    return Instruction(_sentence(out), "landmark", b.claims)


def concise(idx: SceneIndex, d: PathDescription, attrs: dict, rng, detail: int = 3, lean: bool = False,
            lex: Lexicon | None = None) -> Instruction:
    b = _Builder(idx, attrs, rng, lean, lex)
    first, last = d.segments[0][0], d.stop_room
    b.claims.append({"kind": "initial_turn", "turn": d.initial_turn})
    start = b.pick(b.lex.start_turn[d.initial_turn])
    marks = _landmarks(b, d)
    via = f", {b.pick(b.lex.pass_)} {b.obj(marks[0].object_id)}" if marks and rng.random() < 0.7 else ""
    if first != last:
        out = [f"{start}, {b.pick(b.lex.exit)} {b.room(first, describe=True)}{via} and {b.pick(b.lex.walk)} to "
               f"{b.room(last, describe=True)}."]
    else:
        out = [f"{start}{via} and {b.pick(b.lex.walk)} across {b.room(first, describe=True)}."]
    out.append(_stop(b, d, with_room=False))
    return Instruction(_sentence(out), "concise", b.claims)


STYLES = {"step": step_by_step, "landmark": landmark_first, "concise": concise}


def _fit(idx, d, attrs, rng, style: str, lex: Lexicon | None = None) -> Instruction:
    """Draw an instruction of ``style`` until its length is R2R-like, adapting detail; else the nearest to 28 words."""
    best = None
    lo, hi, target = (lex or LEX2).words
    # Half of the concise instructions are plain (no optional attributes): short instructions, as humans also write.
    plain = style == "concise" and rng.random() < 0.5
    for attempt in range(24):
        ins = STYLES[style](idx, d, attrs, rng, detail=3 if attempt < 6 else (2 if attempt < 12 else 1),
                            lean=plain or attempt >= 12, lex=lex)
        if lo <= ins.words <= hi:
            return ins
        if best is None or abs(ins.words - target) < abs(best.words - target):
            best = ins
    return best


def generate(idx: SceneIndex, d: PathDescription, attrs: dict, rng: np.random.Generator, n: int = 3,
             version: int = 2) -> list[Instruction]:
    """``n`` different instructions for one path, one per style where possible (version 1's choice of styles),
    in episode ``version``'s words (:data:`LEXICONS`)."""
    from .instructions import generate as choose

    lex = LEXICONS[version]
    return choose(idx, d, rng, n, fit=lambda style: _fit(idx, d, attrs, rng, style, lex))

