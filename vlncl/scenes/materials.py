"""Surface materials and procedural textures.

Room types must look different to a camera, so each type draws its floor and
wall finishes from its own families (wood planks, tiles, carpet, paint), and
each house varies the colours. Textures are drawn with numpy from the house's
RNG and written as PNG; they are small (64-128 px) and tile in world units, so a
texture covers ``tile`` metres of surface whatever the size of the wall.
"""

from __future__ import annotations

import colorsys
from dataclasses import dataclass

import cv2
import numpy as np

# Floor finish families per room type; the house RNG picks one.
FLOOR_FAMILIES: dict[str, tuple[str, ...]] = {
    "living_room": ("wood", "wood", "carpet"),
    "kitchen": ("tiles", "tiles", "stone"),
    "dining_room": ("wood",),
    "bedroom": ("carpet", "carpet", "wood"),
    "bathroom": ("small_tiles",),
    "office": ("wood", "carpet"),
    "laundry_room": ("tiles", "stone"),
    "hallway": ("wood", "stone"),
}

# Wall finish per room type: "paint" is a flat colour, "tiles" a tiled texture.
WALL_FAMILIES: dict[str, str] = {
    "living_room": "paint",
    "kitchen": "tiles",
    "dining_room": "paint",
    "bedroom": "paint",
    "bathroom": "small_tiles",
    "office": "paint",
    "laundry_room": "paint",
    "hallway": "paint",
}

# Paint hue ranges (HLS hue in [0, 1]), lightness and saturation per room type:
# warm neutrals in living rooms, cool blues/lavenders in bedrooms, greens in offices...
PAINT: dict[str, tuple[tuple[float, float], tuple[float, float], tuple[float, float]]] = {
    "living_room": ((0.08, 0.13), (0.72, 0.82), (0.25, 0.45)),
    "dining_room": ((0.02, 0.06), (0.62, 0.72), (0.35, 0.55)),
    "bedroom": ((0.55, 0.75), (0.70, 0.80), (0.25, 0.45)),
    "office": ((0.25, 0.40), (0.66, 0.76), (0.20, 0.35)),
    "laundry_room": ((0.45, 0.52), (0.75, 0.85), (0.15, 0.30)),
    "hallway": ((0.10, 0.16), (0.82, 0.88), (0.05, 0.15)),
}


@dataclass
class Finish:
    """A surface finish: a flat colour, or a texture that repeats every ``tile`` metres."""

    name: str
    rgba: tuple[float, float, float, float]
    texture: np.ndarray | None = None  # (H, W, 3) uint8 RGB
    tile: float = 1.0
    specular: float = 0.1
    shininess: float = 0.2


def _hls(h: float, l: float, s: float) -> np.ndarray:
    return np.array(colorsys.hls_to_rgb(h % 1.0, l, s))


def _smooth_noise(rng: np.random.Generator, shape: tuple[int, int], cells: int) -> np.ndarray:
    """Tileable value noise in [-1, 1]: a small random grid upsampled with wrap-around."""
    h, w = shape
    grid = rng.uniform(-1, 1, (cells, cells)).astype(np.float32)
    grid = np.concatenate([grid, grid[:1]], 0)
    grid = np.concatenate([grid, grid[:, :1]], 1)
    big = cv2.resize(grid, (w + w // cells, h + h // cells), interpolation=cv2.INTER_CUBIC)
    return np.clip(big[:h, :w], -1, 1)


def _to_u8(img: np.ndarray) -> np.ndarray:
    return np.clip(np.round(img * 255), 0, 255).astype(np.uint8)


def wood_texture(rng: np.random.Generator, base: np.ndarray, size: int = 128, planks: int = 6) -> np.ndarray:
    """Planks running along v, each with its own tone, grain streaks and a dark seam."""
    img = np.zeros((size, size, 3), np.float32)
    pw = size // planks
    v = np.arange(size, dtype=np.float32)[:, None]
    for p in range(planks):
        tone = base * rng.uniform(0.82, 1.12)
        u = np.arange(pw, dtype=np.float32)[None, :]
        freq = rng.uniform(0.5, 1.4)
        phase = rng.uniform(0, 2 * np.pi)
        # Grain: thin sinusoidal streaks across the plank, wobbling along its length.
        grain = 0.06 * np.sin(freq * u + 0.8 * np.sin(2 * np.pi * v / size + phase) + phase)
        img[:, p * pw : (p + 1) * pw] = tone[None, None, :] * (1 + grain[..., None])
        img[:, p * pw] *= 0.55  # seam between planks
        end = int(rng.integers(0, size))  # butt joint at a random place along the plank
        img[end, p * pw : (p + 1) * pw] *= 0.6
    return _to_u8(np.clip(img, 0, 1))


def tile_texture(rng: np.random.Generator, base: np.ndarray, grout: np.ndarray, size: int = 128, n: int = 4) -> np.ndarray:
    """An n x n grid of square tiles with slight colour variation and grout lines."""
    img = np.zeros((size, size, 3), np.float32)
    c = size // n
    for i in range(n):
        for j in range(n):
            img[i * c : (i + 1) * c, j * c : (j + 1) * c] = base * rng.uniform(0.93, 1.05)
    g = max(2, size // 48)
    for k in range(n):
        img[k * c : k * c + g, :] = grout
        img[:, k * c : k * c + g] = grout
    return _to_u8(np.clip(img, 0, 1))


def carpet_texture(rng: np.random.Generator, base: np.ndarray, size: int = 64) -> np.ndarray:
    """Soft mottled pile: low-frequency noise plus a little fine noise."""
    n = 0.07 * _smooth_noise(rng, (size, size), 8) + 0.03 * rng.uniform(-1, 1, (size, size))
    img = base[None, None, :] * (1 + n[..., None])
    return _to_u8(np.clip(img, 0, 1))


def stone_texture(rng: np.random.Generator, base: np.ndarray, grout: np.ndarray, size: int = 128) -> np.ndarray:
    """Large stone slabs (2 x 2) with veined noise."""
    img = tile_texture(rng, base, grout, size, n=2).astype(np.float32) / 255
    vein = 0.08 * _smooth_noise(rng, (size, size), 6)
    return _to_u8(np.clip(img * (1 + vein[..., None]), 0, 1))


WOODS = [(0.62, 0.44, 0.27), (0.74, 0.58, 0.40), (0.48, 0.32, 0.20), (0.80, 0.68, 0.52), (0.55, 0.40, 0.30)]


def floor_finish(room_type: str, rng: np.random.Generator, key: str) -> Finish:
    """Draw the floor finish of one room."""
    fam = FLOOR_FAMILIES[room_type][int(rng.integers(len(FLOOR_FAMILIES[room_type])))]
    if fam == "wood":
        base = np.array(WOODS[int(rng.integers(len(WOODS)))]) * rng.uniform(0.9, 1.05, 3)
        return Finish(f"{key}_wood", (1, 1, 1, 1), wood_texture(rng, base), tile=1.1, specular=0.2, shininess=0.3)
    if fam == "carpet":
        base = _hls(rng.uniform(0, 1), rng.uniform(0.35, 0.6), rng.uniform(0.1, 0.35))
        return Finish(f"{key}_carpet", (1, 1, 1, 1), carpet_texture(rng, base), tile=0.8, specular=0.0, shininess=0.0)
    if fam == "tiles":
        base = _hls(rng.uniform(0.05, 0.15), rng.uniform(0.55, 0.85), rng.uniform(0.05, 0.3))
        tex = tile_texture(rng, base, base * 0.6)
        return Finish(f"{key}_tiles", (1, 1, 1, 1), tex, tile=1.6, specular=0.3, shininess=0.5)
    if fam == "small_tiles":
        base = _hls(rng.uniform(0.45, 0.65), rng.uniform(0.7, 0.9), rng.uniform(0.05, 0.3))
        tex = tile_texture(rng, base, np.array([0.9, 0.9, 0.88]) * 0.8, n=8)
        return Finish(f"{key}_smalltiles", (1, 1, 1, 1), tex, tile=0.8, specular=0.4, shininess=0.6)
    if fam == "stone":
        base = _hls(rng.uniform(0.0, 0.15), rng.uniform(0.45, 0.7), rng.uniform(0.0, 0.15))
        tex = stone_texture(rng, base, base * 0.7)
        return Finish(f"{key}_stone", (1, 1, 1, 1), tex, tile=1.2, specular=0.3, shininess=0.4)
    raise ValueError(fam)


def wall_finish(room_type: str, rng: np.random.Generator, key: str, generator: int = 1) -> Finish:
    """Draw the wall finish of one room: paint, or tiles for kitchens and bathrooms.

    Generator 2 paints kitchen walls (in light, warm neutrals): walls tiled from floor to ceiling
    were not what kitchens look like, and their grid filled most kitchen views.
    """
    fam = WALL_FAMILIES[room_type]
    if generator >= 2 and room_type == "kitchen":
        rgb = _hls(rng.uniform(0.08, 0.16), rng.uniform(0.8, 0.9), rng.uniform(0.1, 0.3))
        return Finish(f"{key}_paint", (*np.round(rgb, 4).tolist(), 1.0), None, specular=0.05, shininess=0.1)
    if fam == "paint":
        (h0, h1), (l0, l1), (s0, s1) = PAINT[room_type]
        rgb = _hls(rng.uniform(h0, h1), rng.uniform(l0, l1), rng.uniform(s0, s1))
        return Finish(f"{key}_paint", (*np.round(rgb, 4).tolist(), 1.0), None, specular=0.05, shininess=0.1)
    if fam == "tiles":
        base = _hls(rng.uniform(0.0, 1.0), rng.uniform(0.82, 0.93), rng.uniform(0.0, 0.25))
        tex = tile_texture(rng, base, base * 0.8, n=6)
        return Finish(f"{key}_walltiles", (1, 1, 1, 1), tex, tile=0.9, specular=0.4, shininess=0.6)
    base = _hls(rng.uniform(0.45, 0.6), rng.uniform(0.75, 0.9), rng.uniform(0.1, 0.35))
    tex = tile_texture(rng, base, np.array([0.92, 0.92, 0.9]), n=8)
    return Finish(f"{key}_walltiles", (1, 1, 1, 1), tex, tile=0.8, specular=0.4, shininess=0.6)


def encode_png(img: np.ndarray) -> bytes:
    """PNG bytes of an RGB uint8 image (deterministic for a given OpenCV build)."""
    ok, buf = cv2.imencode(".png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()
