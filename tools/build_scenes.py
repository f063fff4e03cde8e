#!/usr/bin/env python
"""Build a scene set or a scene from a mesh: a thin wrapper over ``vlncl build-scenes``.

    python tools/build_scenes.py --set tiny --out assets/scenes/tiny
"""

import sys

from vlncl.cli import main

if __name__ == "__main__":
    sys.exit(main(["build-scenes", *sys.argv[1:]]))
