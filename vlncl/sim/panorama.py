"""A 12 x 3 grid image of the 36 discretized views (up row on top, down row at the bottom), labelled."""

from __future__ import annotations

import numpy as np

from .render import N_HEADINGS, view_angles


def panorama_grid(views: np.ndarray) -> np.ndarray:
    """(36, H, W, 3) views -> (3H, 12W, 3) image: row 0 looks up (views 24-35), row 2 looks down (views 0-11)."""
    rows = [np.concatenate(list(views[e * N_HEADINGS : (e + 1) * N_HEADINGS]), axis=1) for e in (2, 1, 0)]
    return np.concatenate(rows, axis=0)


def depth_to_rgb(depth: np.ndarray, max_depth: float = 10.0) -> np.ndarray:
    """(..., H, W) metres -> (..., H, W, 3) uint8, near bright / far dark (turbo colour map)."""
    import cv2

    d = np.clip(depth / max_depth, 0, 1)
    u8 = (255 * (1 - d)).astype(np.uint8)
    flat = cv2.applyColorMap(u8.reshape(-1, u8.shape[-1]), cv2.COLORMAP_TURBO)
    return cv2.cvtColor(flat, cv2.COLOR_BGR2RGB).reshape(*depth.shape, 3)


def labelled_grid(views: np.ndarray) -> np.ndarray:
    """The panorama grid with each view labelled 'view i  h=..  e=..' (degrees)."""
    import cv2

    views = views.copy()
    size = views.shape[1]
    scale = max(0.3, size / 400)
    for i in range(len(views)):
        h, e = np.rad2deg(view_angles(i))
        text = f"{i} h{h:.0f} e{e:+.0f}"
        cv2.putText(views[i], text, (3, int(14 * scale / 0.35)), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), 2, cv2.LINE_AA)
        cv2.putText(views[i], text, (3, int(14 * scale / 0.35)), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)
    return panorama_grid(views)
