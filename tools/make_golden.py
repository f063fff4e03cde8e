#!/usr/bin/env python
"""Regenerate the golden panorama used by tests/sim/test_render.py.

    MUJOCO_GL=osmesa python tools/make_golden.py
"""

import json
import sys
from pathlib import Path

import cv2

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from golden import GOLDEN, render_golden  # noqa: E402

if __name__ == "__main__":
    grid = render_golden()
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(GOLDEN), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))
    print(json.dumps({"wrote": str(GOLDEN.relative_to(ROOT)), "shape": list(grid.shape)}))
